#include "frontend/pbrt/pbrt_version.hpp"

#include <array>
#include <unordered_map>
#include <vector>
#include <string_view>

#include <fmt/format.h>

namespace scenec::pbrt {
namespace {

struct NameSign {
  std::string_view category, name;
  Dialect dialect;
};

// Plugin names that exist in only one version (pbrt-v3 src/*, pbrt-v4 src/pbrt/*.cpp).
constexpr std::array kPluginSigns{
    NameSign{"material", "matte", Dialect::PbrtV3}, NameSign{"material", "plastic", Dialect::PbrtV3},
    NameSign{"material", "uber", Dialect::PbrtV3}, NameSign{"material", "substrate", Dialect::PbrtV3},
    NameSign{"material", "glass", Dialect::PbrtV3}, NameSign{"material", "metal", Dialect::PbrtV3},
    NameSign{"material", "mirror", Dialect::PbrtV3}, NameSign{"material", "translucent", Dialect::PbrtV3},
    NameSign{"material", "kdsubsurface", Dialect::PbrtV3}, NameSign{"material", "fourier", Dialect::PbrtV3},
    NameSign{"material", "disney", Dialect::PbrtV3},
    NameSign{"material", "diffuse", Dialect::PbrtV4}, NameSign{"material", "coateddiffuse", Dialect::PbrtV4},
    NameSign{"material", "coatedconductor", Dialect::PbrtV4}, NameSign{"material", "conductor", Dialect::PbrtV4},
    NameSign{"material", "dielectric", Dialect::PbrtV4}, NameSign{"material", "thindielectric", Dialect::PbrtV4},
    NameSign{"material", "diffusetransmission", Dialect::PbrtV4}, NameSign{"material", "measured", Dialect::PbrtV4},
    NameSign{"material", "interface", Dialect::PbrtV4},
    NameSign{"film", "image", Dialect::PbrtV3}, NameSign{"film", "rgb", Dialect::PbrtV4},
    NameSign{"film", "gbuffer", Dialect::PbrtV4}, NameSign{"film", "spectral", Dialect::PbrtV4},
    NameSign{"sampler", "lowdiscrepancy", Dialect::PbrtV3}, NameSign{"sampler", "02sequence", Dialect::PbrtV3},
    NameSign{"sampler", "maxmindist", Dialect::PbrtV3}, NameSign{"sampler", "random", Dialect::PbrtV3},
    NameSign{"sampler", "zsobol", Dialect::PbrtV4}, NameSign{"sampler", "paddedsobol", Dialect::PbrtV4},
    NameSign{"sampler", "pmj02bn", Dialect::PbrtV4}, NameSign{"sampler", "independent", Dialect::PbrtV4},
    NameSign{"integrator", "directlighting", Dialect::PbrtV3}, NameSign{"integrator", "whitted", Dialect::PbrtV3},
    NameSign{"integrator", "simplepath", Dialect::PbrtV4}, NameSign{"integrator", "randomwalk", Dialect::PbrtV4},
    NameSign{"integrator", "lightpath", Dialect::PbrtV4}, NameSign{"integrator", "simplevolpath", Dialect::PbrtV4},
    NameSign{"camera", "environment", Dialect::PbrtV3}, NameSign{"camera", "spherical", Dialect::PbrtV4},
    NameSign{"shape", "cone", Dialect::PbrtV3}, NameSign{"shape", "paraboloid", Dialect::PbrtV3},
    NameSign{"shape", "hyperboloid", Dialect::PbrtV3}, NameSign{"shape", "heightfield", Dialect::PbrtV3},
    NameSign{"shape", "nurbs", Dialect::PbrtV3}, NameSign{"shape", "bilinearmesh", Dialect::PbrtV4},
    NameSign{"arealight", "area", Dialect::PbrtV3},
    NameSign{"texture", "uv", Dialect::PbrtV3}, NameSign{"texture", "directionmix", Dialect::PbrtV4},
    NameSign{"medium", "uniformgrid", Dialect::PbrtV4}, NameSign{"medium", "rgbgrid", Dialect::PbrtV4},
    NameSign{"medium", "nanovdb", Dialect::PbrtV4}, NameSign{"medium", "cloud", Dialect::PbrtV4},
    NameSign{"medium", "heterogeneous", Dialect::PbrtV3},
};

void check(VersionSigns& signs, std::string_view category, const Plugin& p) {
  if (p.carried) return;  // counted in the window that defined it
  // Every material and shape passes here: a map lookup, not a scan of the table.
  static const auto by_name = [] {
    std::unordered_map<std::string_view, std::vector<std::pair<std::string_view, Dialect>>> m;  // name -> (category, version)
    for (auto& s : kPluginSigns) m[s.name].push_back({s.category, s.dialect});
    return m;
  }();
  auto it = by_name.find(std::string_view(p.type));
  if (it == by_name.end()) return;
  for (auto& [cat, dialect] : it->second)
    if (cat == category) signs.add(dialect, p.loc, [&] { return fmt::format("{} '{}'", category, p.type); });
}

// Parameter names that exist in only one version.
void check_params(VersionSigns& signs, const Plugin& p) {
  if (p.carried) return;
  for (auto& q : p.params.items()) {
    if (q.name == "xwidth" || q.name == "ywidth" || q.name == "mapname")
      signs.add(Dialect::PbrtV3, q.loc, [&] { return fmt::format("parameter '{}'", q.name); });
    else if (q.name == "xradius" || q.name == "yradius")
      signs.add(Dialect::PbrtV4, q.loc, [&] { return fmt::format("parameter '{}'", q.name); });
  }
}

}  // namespace

void collect_plugin_signs(const Scene& scene, VersionSigns& signs) {
  auto& r = scene.render;
  if (r.camera) check(signs, "camera", *r.camera);
  if (r.film) { check(signs, "film", *r.film); }
  if (r.sampler) check(signs, "sampler", *r.sampler);
  if (r.integrator) check(signs, "integrator", *r.integrator);
  if (r.filter) check_params(signs, *r.filter);
  for (auto& m : scene.materials) check(signs, "material", m);
  for (auto& t : scene.textures) check(signs, "texture", t);
  for (auto& m : scene.media) check(signs, "medium", m);
  for (auto& a : scene.area_lights) check(signs, "arealight", a);
  for (auto& l : scene.lights) check_params(signs, l);
  auto shapes = [&](const auto& v) {
    for (auto& s : v) check(signs, "shape", s);
  };
  shapes(scene.shapes);
  for (auto& o : scene.objects) shapes(o.shapes);
}

Dialect decide_dialect(const VersionSigns& signs, std::optional<Dialect> forced, DiagnosticEngine& diags) {
  const VersionSign* first[2] = {signs.v3.first ? &*signs.v3.first : nullptr, signs.v4.first ? &*signs.v4.first : nullptr};
  size_t count[2] = {signs.v3.count, signs.v4.count};
  if (forced == Dialect::Lux) return Dialect::Lux;  // LuxRender has its own grammar: no pbrt version to tell
  if (forced) {
    int other = *forced == Dialect::PbrtV3 ? 1 : 0;
    if (first[other])
      diags.warning(Group::Assumption, first[other]->loc, "forced-version",
                    fmt::format("read as {} as requested, but {} is {} syntax", dialect_name(*forced),
                                first[other]->what, dialect_name(first[other]->dialect)));
    return *forced;
  }
  if (count[0] && count[1]) {
    Dialect d = count[1] > count[0] ? Dialect::PbrtV4 : Dialect::PbrtV3;
    int i = d == Dialect::PbrtV3 ? 0 : 1;
    diags.warning(Group::Assumption, first[1 - i]->loc, "mixed-version",
                  fmt::format("file mixes pbrt-v3 and pbrt-v4 syntax ({} here; {} at {}); read as {} "
                              "({} signs against {}); use --from to choose",
                              first[1 - i]->what, first[i]->what, "its first use", dialect_name(d),
                              count[i], count[1 - i]));
    return d;
  }
  if (count[1]) return Dialect::PbrtV4;
  if (count[0]) return Dialect::PbrtV3;
  // A warning, not a note: the issue asks that an ambiguous file say what was assumed.
  diags.warning(Group::Assumption, {}, "ambiguous-version",
             "nothing in the file is specific to pbrt-v3 or pbrt-v4; read as pbrt-v3 (use --from to choose)");
  return Dialect::PbrtV3;
}

}  // namespace scenec::pbrt
