// The asset plan: for every file the scene references (images, environment maps,
// normal maps, meshes, IES profiles) decide whether the output references it, copies it
// next to the output, or converts it for the target, and rewrite the reference to match.
// Decided here; carried out by the driver with the rest of the output (every file written
// under a temporary name, all renamed together), so a pass, not a backend, owns it.
//
// Modes (--assets):
//   reference  every reference stays as written; what the target cannot read, and what no
//              longer resolves from the output's folder, is reported
//   convert    (default) what the target reads is referenced by a path relative to the
//              output; what it cannot read, or reads in another layout or encoding
//              (an environment map for pbrt-v4, an 8-bit map pbrt-v3 takes raw), is
//              converted next to the output
//   copy       as convert, and every other file is copied next to the output too
// A file inside the input's folder keeps its relative path next to the output; any other
// goes under assets/. Nothing is planned over a file the scene reads, and nothing into the
// input's own folder unless forced.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "ir/read_policy.hpp"
#include "ir/source_manager.hpp"
#include "passes/pass_manager.hpp"

namespace scenec {

enum class AssetMode : uint8_t { Reference, Convert, Copy };

struct AssetPlanOptions {
  AssetMode mode = AssetMode::Convert;
  std::filesystem::path input_dir, output_dir;
  Dialect target = Dialect::PbrtV4;
  bool to_stdout = false;  // no output folder: references stay, conversions are reported
  bool lint = false;       // nothing is written: what a conversion would do is reported
  bool force = false;      // may write into the input's folder
  Dialect source = Dialect::PbrtV4;  // the input's dialect (as read, before any pass)
  const SourceManager* sources = nullptr;  // each Mitsuba file resolves names from its own folder
  bool per_file_folders = false;
  // Reads an image file's header (frontend/image): the plan needs formats and sizes only.
  std::function<bool(const std::string& path, ImageInfo&, std::string& err)> image_info;
  // Files outside it are referenced (rebased) but neither read, copied nor converted.
  ReadPolicy reads;
};

// Whether the target renderer reads an image file of this format (README "Assets"; from
// each renderer's image reader: pbrt-v3 imageio.cpp, pbrt-v4 util/image.cpp, Mitsuba's
// bitmap.cpp, LuxRender's FreeImage reader).
bool target_reads_image(Dialect target, ImageFormat f);

// Notes in Scene::referenced_files every file the scene names, before any pass renames one
// (the driver refuses to write an output file over one: a mesh written as
// <output>-meshes/mesh_00000.ply could be a file the input refers to).
void note_referenced_files(PassContext& ctx, const AssetPlanOptions& o);

// Keeps its decisions across the windows of a streamed conversion: a file is planned once.
class AssetPlanner {
 public:
  explicit AssetPlanner(AssetPlanOptions o);
  ~AssetPlanner();
  void run(PassContext& ctx);

 private:
  struct State;
  AssetPlanOptions o_;
  std::unique_ptr<State> st_;
};

}  // namespace scenec
