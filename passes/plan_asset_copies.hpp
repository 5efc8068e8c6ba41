// The asset plan, first part (issue #5): with --assets=copy, every file the scene
// references (images, environment maps, normal maps, PLY meshes, IES profiles) is copied
// next to the output, under the same relative path when it lies in the input's folder,
// and under assets/ otherwise (the reference is rewritten). Decided here, carried out by
// the driver with the rest of the output (written under temporary names, renamed together).
#pragma once
#include <filesystem>

#include "passes/pass_manager.hpp"

namespace scenec {

void plan_asset_copies(PassContext& ctx, const std::filesystem::path& input_dir, const std::filesystem::path& output_dir);

}  // namespace scenec
