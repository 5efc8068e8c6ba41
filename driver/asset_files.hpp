// Carries out the asset plan (passes/plan_assets): copies and converted images, each
// written under a temporary name into `files`, to be published with the scene.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "backend/output_sink.hpp"
#include "driver/progress_line.hpp"
#include "ir/scene.hpp"
#include "ir/source_manager.hpp"

namespace scenec {

// What was written, for the summary line.
struct AssetTally {
  size_t copied = 0, converted = 0;
  uint64_t bytes = 0;
};

bool copy_assets(const Scene& scene, const SourceManager& sm, const std::filesystem::path& out_dir,
                 std::vector<std::unique_ptr<OutputSink>>& files, std::string& err, ProgressLine& progress,
                 AssetTally& tally);
bool write_asset_conversions(const Scene& scene, const SourceManager& sm, const std::filesystem::path& out_dir,
                             std::vector<std::unique_ptr<OutputSink>>& files, std::string& err, ProgressLine& progress,
                             AssetTally& tally);

// One conversion, in memory: read, decode as the source renderer does, resample, encode.
bool convert_image_asset(const Scene::AssetConversion& c, std::string& bytes, std::string& err);

}  // namespace scenec
