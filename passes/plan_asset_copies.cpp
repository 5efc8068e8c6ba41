#include "passes/plan_asset_copies.hpp"

#include <map>

#include <fmt/format.h>

#include "passes/plugin_walk.hpp"

namespace scenec {
namespace fs = std::filesystem;

namespace {

// Parameters that name a file the renderer reads (a film's "filename" is one it writes).
bool names_an_input_file(PluginCategory c, const Param& q) {
  if (q.type != ParamType::String || q.strings.empty() || q.strings[0].empty()) return false;
  if (c == PluginCategory::Film || c == PluginCategory::Camera || c == PluginCategory::Integrator ||
      c == PluginCategory::Sampler || c == PluginCategory::Filter || c == PluginCategory::Accelerator)
    return false;
  return q.name == "filename" || q.name == "mapname" || q.name == "normalmap" || q.name == "iesname";
}

}  // namespace

void plan_asset_copies(PassContext& ctx, const fs::path& input_dir, const fs::path& output_dir) {
  Scene& s = ctx.scene;
  const bool same_folder = input_dir.lexically_normal() == output_dir.lexically_normal();
  std::map<std::string, std::string> planned;  // source -> its name next to the output
  std::map<std::string, std::string> taken;    // name next to the output -> source
  auto is_mesh_asset = [&](const std::string& f) {
    for (const MeshAsset& m : s.mesh_assets)
      if (m.path == f) return true;
    return false;
  };
  for_each_plugin(s, [&](PluginCategory c, Plugin& p, const Material*) {
    for (Param& q : p.params.items()) {
      if (!names_an_input_file(c, q) || is_mesh_asset(q.strings[0])) continue;
      const fs::path written(q.strings[0]);
      const fs::path from = (written.is_absolute() ? written : input_dir / written).lexically_normal();
      std::error_code ec;
      if (!fs::is_regular_file(from, ec)) {
        ctx.diags.warning(Group::Io, q.loc, q.strings[0],
                          fmt::format("\"{}\" is not a file here ({}): not copied, the reference is kept", q.strings[0],
                                      from.string()));
        continue;
      }
      if (auto it = planned.find(from.string()); it != planned.end()) {
        q.strings[0] = it->second;
        continue;
      }
      // The same relative path when the file lies in the input's folder; else assets/<name>.
      const fs::path rel = written.is_absolute() ? fs::path() : written.lexically_normal();
      const bool inside = !rel.empty() && *rel.begin() != "..";
      std::string to = inside ? rel.generic_string() : ("assets/" + from.filename().string());
      for (int n = 2; taken.count(to) && taken[to] != from.string(); ++n)
        to = fmt::format("assets/{}-{}{}", from.stem().string(), n, from.extension().string());
      taken[to] = from.string();
      planned[from.string()] = to;
      if (to != q.strings[0]) q.strings[0] = to;
      if (!same_folder || !inside) s.asset_copies.push_back({from.string(), to, q.loc});
    }
  });
  if (!s.asset_copies.empty())
    ctx.diags.note(Group::Io, {}, "assets",
                   fmt::format("{} referenced file{} copied next to the output", s.asset_copies.size(),
                               s.asset_copies.size() == 1 ? "" : "s"));
}

}  // namespace scenec
