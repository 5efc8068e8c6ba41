#include "passes/plan_assets.hpp"

#include <set>

#include <fmt/format.h>

#include "passes/mark_environment_maps.hpp"
#include "passes/plugin_walk.hpp"

namespace scenec {
namespace fs = std::filesystem;

bool target_reads_image(Dialect t, ImageFormat f) {
  switch (t) {
    case Dialect::PbrtV3:  // core/imageio.cpp ReadImage: by extension
      return f == ImageFormat::Exr || f == ImageFormat::Tga || f == ImageFormat::Png || f == ImageFormat::Pfm;
    case Dialect::PbrtV4:  // util/image.cpp Image::Read: OpenEXR, lodepng, PFM, and stb_image
      return f != ImageFormat::Unknown;
    case Dialect::Mitsuba06:
    case Dialect::Mitsuba3:
      // bitmap.cpp detects formats by their bytes; a TGA only by its version-2 footer, which
      // not every writer adds: TGA files are converted.
      return f != ImageFormat::Unknown && f != ImageFormat::Tga;
    case Dialect::Lux:  // core/exrio.cpp: FreeImage reads all of these
      return f != ImageFormat::Unknown;
  }
  return false;
}

namespace {

enum class Role : uint8_t { EnvMap, Image, Mesh, Other };

// Parameters that name a file the renderer reads (a film's "filename" is one it writes).
bool names_an_input_file(PluginCategory c, const Param& q) {
  if (q.type != ParamType::String || q.strings.empty() || q.strings[0].empty()) return false;
  if (c == PluginCategory::Film || c == PluginCategory::Camera || c == PluginCategory::Integrator ||
      c == PluginCategory::Sampler || c == PluginCategory::Filter || c == PluginCategory::Accelerator)
    return false;
  return q.name == "filename" || q.name == "mapname" || q.name == "normalmap" || q.name == "iesname";
}

Role role_of(PluginCategory c, const Param& q, const Light* light) {
  if (light && light->env_mapping != EnvMapping::None && (q.name == "filename" || q.name == "mapname")) return Role::EnvMap;
  if (q.name == "iesname") return Role::Other;
  if (c == PluginCategory::Shape) return Role::Mesh;
  if (image_format_from_name(q.strings[0]) != ImageFormat::Unknown) return Role::Image;
  return c == PluginCategory::FloatTexture || c == PluginCategory::SpectrumTexture || q.name == "normalmap" ? Role::Image
                                                                                                            : Role::Other;
}

// A folder as an absolute, normal path without a trailing separator ("" is the current one).
fs::path absolute_folder(const fs::path& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir.empty() ? fs::path(".") : dir, ec).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

// The file a name means to the source renderer: search paths first (Mitsuba's <path>,
// LuxRender's SearchPath), then the referring file's folder (Mitsuba) or the input's.
fs::path resolve_reference(const Scene& s, const AssetPlanOptions& o, const fs::path& in_dir, const std::string& written,
                           SourceLoc loc) {
  std::error_code ec;
  const fs::path w(written);
  if (w.is_absolute()) return w.lexically_normal();
  for (const std::string& dir : s.search_paths)
    if (fs::is_regular_file(fs::path(dir) / w, ec)) return fs::absolute(fs::path(dir) / w, ec).lexically_normal();
  fs::path base = in_dir;
  if (o.per_file_folders && o.sources && loc.valid()) base = absolute_folder(reference_folder(o.sources->entry(loc.file).path));
  return (base / w).lexically_normal();
}

bool linear_gamma(float g) { return g == 0 || g == 1; }

// Whether two readers see the same values in a file: 8-bit values by the same curve; float
// values both as stored (a gamma of 0 or 1) or by the same power.
bool same_decoding(float a, float b, bool is_float) { return a == b || (is_float && linear_gamma(a) && linear_gamma(b)); }

std::string describe_gamma(float g, bool is_float) {
  if (g == 0) return is_float ? "linear" : "sRGB-decoded";
  if (g == 1) return "as stored";
  return fmt::format("raised to {}", g);
}

}  // namespace

struct AssetPlanner::State {
  std::map<std::string, std::string> decided;  // role + source -> the reference written
  std::map<std::string, std::string> taken;    // a name next to the output -> its key
  std::set<std::string> sources;               // every file read, never written over
  bool refused = false;                        // the same-folder error was given
};

void note_referenced_files(PassContext& ctx, const AssetPlanOptions& o) {
  Scene& s = ctx.scene;
  const fs::path in_dir = absolute_folder(o.input_dir);
  std::set<std::string> seen;
  for_each_plugin(s, [&](PluginCategory c, Plugin& p, const Material*) {
    for (const Param& q : p.params.items()) {
      if (!names_an_input_file(c, q)) continue;
      std::error_code ec;
      const fs::path from = resolve_reference(s, o, in_dir, q.strings[0], q.loc);
      const fs::path real = fs::weakly_canonical(from, ec);
      if (seen.insert((ec ? from : real).string()).second) s.referenced_files.push_back((ec ? from : real).string());
    }
  });
}

AssetPlanner::AssetPlanner(AssetPlanOptions o) : o_(std::move(o)), st_(std::make_unique<State>()) {}
AssetPlanner::~AssetPlanner() = default;

void AssetPlanner::run(PassContext& ctx) {
  Scene& s = ctx.scene;
  DiagnosticEngine& d = ctx.diags;
  std::error_code ec;
  const fs::path in_dir = absolute_folder(o_.input_dir);
  const fs::path out_dir = absolute_folder(o_.output_dir);
  const bool same_folder = in_dir == out_dir || fs::equivalent(in_dir, out_dir, ec);
  const bool can_write = !o_.to_stdout && !o_.lint && o_.mode != AssetMode::Reference;
  std::set<std::string_view> generated;  // meshes the passes write next to the output
  for (const MeshAsset& m : s.mesh_assets) generated.insert(m.path);
  auto is_generated = [&](const std::string& f) { return generated.count(f) > 0; };
  auto resolve = [&](const std::string& written, SourceLoc loc) { return resolve_reference(s, o_, in_dir, written, loc); };
  // The name a new file gets next to the output: its place under the input's folder when
  // it lies there, else assets/; `stem_suffix` and `ext` describe a converted file.
  auto place = [&](const fs::path& from, const std::string& key, const std::string& stem_suffix, const std::string& ext) {
    const fs::path rel = from.lexically_relative(in_dir);
    const bool inside = !rel.empty() && *rel.begin() != "..";
    const fs::path dir = inside ? rel.parent_path() : fs::path("assets");
    const std::string stem = from.stem().string() + stem_suffix, e = ext.empty() ? from.extension().string() : ext;
    std::string to = (dir / (stem + e)).generic_string();
    for (int n = 2;; ++n) {
      auto it = st_->taken.find(to);
      const fs::path dst = (out_dir / to).lexically_normal();
      const bool over_a_source = st_->sources.count(dst.string()) && dst != from;
      if ((it == st_->taken.end() || it->second == key) && !over_a_source) break;
      to = (dir / fmt::format("{}-{}{}", stem, n, e)).generic_string();
    }
    st_->taken[to] = key;
    return to;
  };
  auto refuse_same_folder = [&](SourceLoc loc) {
    if (!same_folder || o_.force) return false;
    if (!st_->refused)
      d.error(Group::Io, loc, "assets",
              fmt::format("the output goes into the input's folder ({}), where converted or copied files would be "
                          "written next to the scene's own: give -o in another folder, --assets=reference, or --force",
                          in_dir.string()));
    st_->refused = true;
    return true;
  };

  // Every referenced file, with its role; what it becomes is decided once per file.
  for_each_plugin(s, [&](PluginCategory c, Plugin& p, const Material*) {
    const Light* light = nullptr;
    if (c == PluginCategory::Light)
      for (const Light& l : s.lights)
        if (&l == &p) light = &l;
    for (Param& q : p.params.items()) {
      if (!names_an_input_file(c, q) || is_generated(q.strings[0])) continue;
      const std::string written = q.strings[0];
      const Role role = role_of(c, q, light);
      const fs::path from = resolve(written, q.loc);
      const std::string key = fmt::format("{}|{}|{}", int(role), light ? light->env_gamma : 0.f, from.string());
      if (auto it = st_->decided.find(key); it != st_->decided.end()) {
        q.strings[0] = it->second;
        continue;
      }
      st_->sources.insert(from.string());
      std::string& decided = st_->decided[key];
      decided = written;
      // Still the same file, named from the output's folder (convert and copy modes).
      // Beside the input, a name still means the same file unless the source renderer found
      // it elsewhere (a Mitsuba <path> search folder, an included file's own folder).
      auto rebase = [&] {
        const bool same_file = same_folder && (out_dir / written).lexically_normal() == from;
        if (o_.mode != AssetMode::Reference && !o_.to_stdout && !o_.lint && !same_file && fs::path(written).is_relative())
          decided = q.strings[0] = from.lexically_relative(out_dir).generic_string();
      };
      if (!o_.reads.allows(from)) {
        d.warning(Group::Io, q.loc, written, o_.reads.refusal(written, from) + "; referenced as it is");
        rebase();
        continue;
      }
      if (!fs::is_regular_file(from, ec)) {
        d.warning(Group::Io, q.loc, written, fmt::format("\"{}\" is not a file here: referenced as it is", written));
        rebase();
        continue;
      }

      // What the target needs done to an image.
      Scene::AssetConversion conv;
      std::string why;
      // An image the target cannot take as it is gets `conv` filled; one that has to stay
      // as it is (unreadable, a layout we do not resample) is reported and referenced.
      auto decide = [&] {
        ImageInfo info;
        std::string err;
        if (!o_.image_info || !o_.image_info(from.string(), info, err)) {
          d.warning(Group::Io, q.loc, written, fmt::format("cannot read image \"{}\": {}; the reference is kept", written, err));
          return;
        }
        const bool readable = target_reads_image(o_.target, info.format);
        if (role == Role::EnvMap && o_.source != o_.target) {
          const EnvMapping want = env_mapping_read_by(o_.target);
          const float want_gamma = env_gamma_read_by(o_.target);
          const bool cross_or_probe = light->env_mapping == EnvMapping::LuxAngular || light->env_mapping == EnvMapping::LuxVCross;
          if (cross_or_probe) {
            d.warning(Group::Unsupported, q.loc, written,
                      fmt::format("the {} environment map \"{}\" is not resampled (scenec resamples equirect and "
                                  "equal-area maps): referenced as it is, the target reads it as {}",
                                  env_mapping_name(light->env_mapping), written, env_mapping_name(want)));
            return;
          }
          if (light->env_mapping != want) why = fmt::format("{} map → {}", env_mapping_name(light->env_mapping), env_mapping_name(want));
          if (!same_decoding(light->env_gamma, want_gamma, info.is_float()))
            why += fmt::format("{}values {} → {}", why.empty() ? "" : ", ", describe_gamma(light->env_gamma, info.is_float()),
                               describe_gamma(want_gamma, info.is_float()));
          if (!readable) why += fmt::format("{}{} → OpenEXR", why.empty() ? "" : ", ", image_format_name(info.format));
          if (light->env_mapping == EnvMapping::EqualArea && want != EnvMapping::EqualArea && info.width != info.height) {
            d.warning(Group::Invalid, q.loc, written, fmt::format("the equal-area map \"{}\" is not square ({}x{}): not resampled",
                                                                  written, info.width, info.height));
            return;
          }
          if (!why.empty()) {
            conv.format = ImageFormat::Exr;
            conv.from_mapping = light->env_mapping;
            conv.to_mapping = want;
            conv.gamma = light->env_gamma;
          }
        } else if (!readable) {
          if (info.precision == Image::Precision::U16) {
            d.warning(Group::Unsupported, q.loc, written,
                      fmt::format("{} cannot read the 16-bit {} file \"{}\", and scenec writes 8-bit or float images "
                                  "only: referenced as it is", dialect_name(o_.target), image_format_name(info.format), written));
            return;
          }
          conv.format = info.is_float() ? ImageFormat::Exr : ImageFormat::Png;
          conv.gamma = -1;  // the stored values: 8-bit code values stay code values
          why = fmt::format("{} → {}", image_format_name(info.format), image_format_name(conv.format));
        }
      };
      if (role == Role::EnvMap || role == Role::Image) decide();

      if (conv.format != ImageFormat::Unknown) {
        if (!can_write) {
          const char* because = o_.lint        ? "; a conversion with -o writes the converted file"
                                : o_.to_stdout ? ": referenced as it is (the scene goes to standard output; give -o to convert it)"
                                               : ": referenced as it is (--assets=reference)";
          d.warning(o_.lint ? Group::Approximated : Group::Unsupported, q.loc, written,
                    fmt::format("{} needs \"{}\" converted ({}){}", dialect_name(o_.target), written, why, because));
        } else if (!refuse_same_folder(q.loc)) {
          const std::string suffix = conv.from_mapping != conv.to_mapping
                                         ? (conv.to_mapping == EnvMapping::EqualArea ? "-equalarea" : "-latlong")
                                         : (conv.gamma >= 0 && conv.from_mapping != EnvMapping::None ? "-linear" : "");
          conv.from = from.string();
          conv.to = place(from, key, suffix, std::string(image_format_extension(conv.format)));
          conv.loc = q.loc;
          s.asset_conversions.push_back(conv);
          decided = q.strings[0] = conv.to;
          d.note(Group::Approximated, q.loc, written, fmt::format("\"{}\" is converted for {} ({}) as \"{}\"", written,
                                                                    dialect_name(o_.target), why, conv.to));
          continue;
        }
      }

      // Referenced as it is, or copied.
      if (o_.lint) continue;
      if (o_.mode == AssetMode::Copy && !o_.to_stdout) {
        const fs::path rel = from.lexically_relative(in_dir);
        const bool inside = !rel.empty() && *rel.begin() != "..";
        if (same_folder && inside) continue;  // already next to the output
        if (refuse_same_folder(q.loc)) continue;
        const std::string to = place(from, key, "", "");
        s.asset_copies.push_back({from.string(), to, q.loc});
        decided = q.strings[0] = to;
      } else if (o_.mode == AssetMode::Convert) {
        rebase();
      } else if (!same_folder && !o_.to_stdout && fs::path(written).is_relative()) {
        d.warning(Group::Unsupported, q.loc, "relative-path",
                  fmt::format("\"{}\" is kept as written (--assets=reference) and resolves against the output's folder, "
                              "not the input's",
                              written));
      }
    }
  });
}

}  // namespace scenec
