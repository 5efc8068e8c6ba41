// The accuracy oracle: Bitterli's scenes exist in both formats. Every
// pair's Mitsuba file converted to pbrt-v3 must give his pbrt file's camera, fov, material
// mapping, emitters and shapes, except where DESIGN.md §3 says his mapping is wrong
// (kKnownDifferences). The largest error per quantity is printed: the README's accuracy
// table is this output.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include <fmt/format.h>

#include "frontend/mitsuba/mitsuba_lower.hpp"
#include "frontend/mitsuba/xml_tree.hpp"
#include "passes/legalize_pbrt.hpp"
#include "passes/mitsuba_to_pbrt.hpp"
#include "passes/pbrt_downgrade.hpp"
#include "passes/plan_mitsuba_meshes.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;
namespace fs = std::filesystem;

namespace {

// Where his converter and DESIGN.md disagree, DESIGN.md wins (the reasons are there).
// Material (scene/name) -> why ours differs.
// (A metal of his that is a mix of ours is the specularReflectance rule, checked apart.)
const std::map<std::string, std::string> kKnownDifferences = {
    {"bathroom/Rug", "a mask BSDF: ours cuts out with the shapes' alpha (what Mitsuba's mask does), his is uber's opacity"},
    {"bathroom/BulbGlass", "thindielectric: ours is pbrt-v3 glass (v3 has no thin dielectric), his an invisible uber"},
    {"material-testball/Material", "coating over a rough metal: ours the metal without its coat, his a substrate"},
    {"teapot/Mat", "his converter renames Mitsuba's \"Material\" to \"Mat\": compared as \"Material\""},
};
// Lights: classroom's sunsky is a distant light in both, and his Skydome.pfm, an image he
// rendered from the sky model, is an infinite light we do not make.
const std::map<std::string, int> kKnownLightDifference = {{"classroom", -1}};

// What a pbrt-v3 material is, for comparing his types with ours.
std::string material_class(const Material& m) {
  const std::string& t = m.type;
  if (t == "matte") return "diffuse";
  if (t == "metal") return "conductor";
  if (t == "glass") return "dielectric";
  if (t == "substrate" || t == "plastic" || t == "uber") return "coated";
  return t;
}

struct Errors {
  double camera = 0, fov = 0, kd = 0, roughness = 0, eta = 0, metal = 0, area_l = 0;
  size_t materials = 0, matched = 0, known = 0, spec = 0, shapes_ours = 0, shapes_his = 0, lights_ours = 0, lights_his = 0;
};

double max_abs(const Param* a, const Param* b) {
  if (!a || !b || a->floats.size() != b->floats.size()) return a || b ? INFINITY : 0;
  double m = 0;
  for (size_t i = 0; i < a->floats.size(); ++i) m = std::max(m, double(std::abs(a->floats[i] - b->floats[i])));
  return m;
}

double rel_abs(const Param* a, const Param* b) {
  if (!a || !b || a->floats.size() != b->floats.size()) return a || b ? INFINITY : 0;
  double m = 0;
  for (size_t i = 0; i < a->floats.size(); ++i)
    m = std::max(m, double(std::abs(a->floats[i] - b->floats[i])) / std::max(1e-6, double(std::abs(b->floats[i]))));
  return m;
}

}  // namespace

TEST_CASE("oracle: every Bitterli pair, Mitsuba -> pbrt-v3 against his pbrt file") {
  std::string root = test::shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus not found: skipped");
    return;
  }
  const fs::path dir = fs::path(root) / "bitterli-pbr_scene_converter" / "test_files";
  const std::pair<const char*, const char*> pairs[] = {
      {"bathroom", "bathroom"}, {"classroom", "classroom"}, {"coffee", "coffee"}, {"cornell-box", "cornell-box"},
      {"material-testball", "material-testball"}, {"modern_living_room", "modern-living-room"}, {"staircase", "staircase"},
      {"teapot", "teapot"}, {"veach-bidir", "veach-bidir"}, {"veach-mis", "veach-mis"}};
  Errors all;
  std::string table = "| scene | camera | fov ° | materials (same class) | Kd | roughness | eta | metal eta/k | area L (rel.) | shapes ours/his | lights ours/his |\n"
                      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (auto [xml, pbrt] : pairs) {
    const std::string scene_name = pbrt;
    CAPTURE(scene_name);
    if (!fs::exists(dir / "mitsuba" / (std::string(xml) + ".xml"))) continue;
    SourceManager sm;
    DiagnosticEngine d;
    Scene ours;
    auto x = mitsuba::load_xml_scene((dir / "mitsuba" / (std::string(xml) + ".xml")).string(), sm, d);
    REQUIRE(x);
    REQUIRE(mitsuba::lower_scene(*x, ours, d));
    PassContext ctx{ours, d};
    mitsuba_to_pbrt(ctx);
    // His meshes are not in the corpus: a one-triangle stand-in keeps every shape.
    plan_mitsuba_meshes(ctx, sm, "meshes", [](const std::string&, const std::string&, int, MeshAsset& m, std::string&) {
      m.P = {0, 0, 0, 1, 0, 0, 0, 1, 0};
      m.indices = {0, 1, 2};
      return true;
    });
    pbrt_downgrade(ctx);
    legalize_pbrt(ctx);
    auto his = test::parse_pbrt_file((dir / "pbrt" / (std::string(pbrt) + ".pbrt")).string(), Dialect::PbrtV3);
    // modern-living-room includes "models/.pbrt", which does not exist: what parsed stands.
    const Scene& b = his->scene;
    Errors e;
    if (ours.render.camera && b.render.camera) {
      e.camera = (ours.render.camera->camera_to_world.start - b.render.camera->camera_to_world.start).cwiseAbs().maxCoeff();
      e.fov = std::abs(double(ours.render.camera->params.float_or("fov", 90)) - b.render.camera->params.float_or("fov", 90));
    }
    for (const Material& hm : b.materials) {
      if (!hm.named()) continue;
      ++e.materials;
      const std::string key = std::string(pbrt) + "/" + hm.name;
      uint32_t i = ours.find_material(key == "teapot/Mat" ? "Material" : hm.name);
      if (kKnownDifferences.count(key) && key != "teapot/Mat") {
        ++e.known;
        continue;
      }
      // DESIGN.md §3: a specularReflectance s != 1 is a mix of the metal with black at s
      // (his files drop it): compare his metal with our mix's metal.
      if (i != kNone && hm.type == "metal" && ours.materials[i].type == "mix") {
        ++e.spec;
        auto part = ours.materials[i].params.get_string("namedmaterial1");
        i = part ? ours.find_material(*part) : kNone;
        CHECK_MESSAGE(i != kNone, hm.name << ": the mix has no metal");
        if (i == kNone) continue;
      }
      CHECK_MESSAGE(i != kNone, "no material " << hm.name << " in ours");
      if (i == kNone) continue;
      const Material& om = ours.materials[i];
      const bool same = material_class(om) == material_class(hm);
      CHECK_MESSAGE(same, hm.name << ": his " << hm.type << ", ours " << om.type);
      if (!same) continue;
      ++e.matched;
      auto cmp = [&](std::string_view n, double& worst, bool relative = false) {
        const Param* pa = om.params.find(n);
        const Param* pb = hm.params.find(n);
        if (!pa || !pb || pa->type == ParamType::Texture || pb->type == ParamType::Texture) return;
        const double err = relative ? rel_abs(pa, pb) : max_abs(pa, pb);
        CHECK_MESSAGE(err < 1e-4, hm.name << " " << n << " differs by " << err);
        worst = std::max(worst, err);
      };
      cmp("Kd", e.kd);
      cmp("uroughness", e.roughness);
      cmp("vroughness", e.roughness);
      cmp("index", e.eta);
      cmp("eta", hm.type == "metal" ? e.metal : e.eta);
      cmp("k", e.metal);
    }
    // Area lights, shape by shape in file order.
    std::vector<const Param*> la, lb;
    for (const Shape& s : ours.shapes)
      if (s.area_light != kNone) la.push_back(ours.area_lights[s.area_light].params.find("L"));
    for (const Shape& s : b.shapes)
      if (s.area_light != kNone) lb.push_back(b.area_lights[s.area_light].params.find("L"));
    CHECK_MESSAGE(la.size() == lb.size(), "area lights: ours " << la.size() << ", his " << lb.size());
    for (size_t k = 0; k < std::min(la.size(), lb.size()); ++k) e.area_l = std::max(e.area_l, rel_abs(la[k], lb[k]));
    CHECK(e.area_l < 1e-4);
    e.shapes_ours = ours.shapes.size();
    e.shapes_his = b.shapes.size();
    e.lights_ours = ours.lights.size();
    e.lights_his = b.lights.size();
    CHECK(e.matched == e.materials - e.known);
    if (his->ok) CHECK_MESSAGE(e.shapes_ours == e.shapes_his, "shapes: ours " << e.shapes_ours << ", his " << e.shapes_his);
    const auto known_lights = kKnownLightDifference.find(pbrt);
    CHECK(int(e.lights_ours) - int(e.lights_his) == (known_lights == kKnownLightDifference.end() ? 0 : known_lights->second));
    CHECK(e.camera < 1e-4);
    CHECK(e.fov < 1e-4);
    std::string extra;
    if (e.spec) extra += fmt::format(", {} as metal + black mix", e.spec);
    if (e.known) extra += fmt::format(", {} known", e.known);
    if (!extra.empty()) extra = " (" + extra.substr(2) + ")";
    table += fmt::format("| {} | {:.1e} | {:.1e} | {}/{}{} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {}/{}{} | {}/{} |\n", pbrt,
                         e.camera, e.fov, e.matched, e.materials - e.known, extra, e.kd, e.roughness, e.eta, e.metal, e.area_l,
                         e.shapes_ours, e.shapes_his, his->ok ? "" : " (his file includes a missing file)", e.lights_ours,
                         e.lights_his);
    all.camera = std::max(all.camera, e.camera);
    all.fov = std::max(all.fov, e.fov);
    all.kd = std::max(all.kd, e.kd);
    all.roughness = std::max(all.roughness, e.roughness);
    all.eta = std::max(all.eta, e.eta);
    all.metal = std::max(all.metal, e.metal);
    all.area_l = std::max(all.area_l, e.area_l);
  }
  table += fmt::format("| **largest** | {:.1e} | {:.1e} | | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | | |\n", all.camera, all.fov, all.kd,
                       all.roughness, all.eta, all.metal, all.area_l);
  std::cout << "[oracle] Bitterli pairs, Mitsuba -> pbrt-v3 against his pbrt files:\n" << table;
}
