// The folders a conversion makes for its output (`-o out/s.pbrt`, `s-meshes/`, an image's
// folder), noted as they are made, so that a run which fails can remove those it left empty:
// a failed run leaves nothing behind, no file and no folder.
#pragma once
#include <filesystem>
#include <system_error>

namespace scenec {

// Makes `dir` and any missing parents (as std::filesystem::create_directories), noting each
// folder this call made. False, with `ec` set, when one cannot be made.
bool make_output_folder(const std::filesystem::path& dir, std::error_code& ec);

// Removes, deepest first, the folders make_output_folder made that are empty now. Called when
// a run fails: its files were removed already (a sink that is not published removes its
// temporary file), so its folders hold nothing of ours.
void remove_empty_output_folders();

}  // namespace scenec
