// The steps of a conversion that both ways of running it share: the whole scene at once
// (driver/pipeline.cpp) and window by window (driver/streamed_conversion.cpp).
#pragma once
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "backend/output_sink.hpp"
#include "backend/mitsuba/mitsuba_writer.hpp"
#include "backend/pbrt/pbrt_writer.hpp"
#include "driver/options.hpp"
#include "ir/read_policy.hpp"
#include "ir/scene.hpp"
#include "ir/source_manager.hpp"
#include "passes/lux_to_pbrt.hpp"
#include "passes/pass_manager.hpp"

namespace scenec {

// Which passes: all of them (a whole scene), or those of a streamed conversion: per window,
// then once over what the windows left. pbrt to pbrt or LuxRender runs everything per
// window; pbrt to Mitsuba runs the pbrt passes and writes the meshes per window, and
// converts once (merges_windows: printed whole, without the mesh data written as PLY).
enum class PassStage { Whole, Window, Merged };

// The passes from the source (pbrt in `source`, or Mitsuba) to what `o` asks for.
// `lux_glass2`: a LuxRender file's glass2 indices, scanned before a streamed conversion
// (the windows cannot find them: driver/lux_scan.hpp).
void add_conversion_passes(PassManager& pm, const Options& o, bool mitsuba_in, Dialect source, SourceManager& sm,
                           const std::filesystem::path& input, const std::filesystem::path& out_path,
                           PassStage stage = PassStage::Whole, const Glass2Indices* lux_glass2 = nullptr);

// Writes the meshes passes moved into files (Scene::mesh_assets) under temporary names;
// the sinks go to `files`, to be published with the scene. Released meshes were written
// already (write_mesh_asset, as they were planned).
bool write_mesh_asset(const MeshAsset& mesh, const std::filesystem::path& out_dir,
                      std::vector<std::unique_ptr<OutputSink>>& files, std::string& error);
bool write_mesh_assets(const Scene& scene, const std::filesystem::path& out_dir,
                       std::vector<std::unique_ptr<OutputSink>>& files, std::string& error);

// The file of `sm` that `p` is, if any (an output must never overwrite an input).
bool is_an_input(const SourceManager& sm, const std::filesystem::path& p);
// Whether the scene or a file beside it would be written over a file the input refers to
// (Scene::referenced_files, collected over every window); `err` says which.
bool writes_over_a_reference(const OutputSink& scene, const std::vector<std::unique_ptr<OutputSink>>& files,
                              const std::set<std::string>& referenced, std::string& err);

// The folder a file is in ("." for a bare name).
std::filesystem::path folder_of(const std::filesystem::path& file);
// The dialect `o` converts to (the source's own without --to).
Dialect target_dialect(const Options& o, Dialect source);

PbrtWriteOptions pbrt_write_options(const Options& o, Dialect source_dialect);
MitsubaWriteOptions mitsuba_write_options(const Options& o, Dialect source_dialect);

// Streamed, whether the windows are merged and printed whole at the end (pbrt to Mitsuba,
// whose XML is one tree) rather than printed one by one (pbrt to pbrt or LuxRender).
bool merges_windows(const Options& o);

// Where the conversion may read: the input's folder tree, or anywhere with --allow-outside.
ReadPolicy read_policy(const Options& o, const std::filesystem::path& input);

// --to mitsuba, mitsuba-0.6 or mitsuba-3 ("mitsuba" writes Mitsuba 3).
bool is_mitsuba_target(const Options& o);
Dialect mitsuba_target(const Options& o);

}  // namespace scenec
