// Spectrum files ("spectrum L" "EqualEnergy.spd") become the sampled values they hold.
// LuxRender and Mitsuba have no spectrum files (LuxRender refuses the parameter, Mitsuba's
// spectrum element takes values only), and a pbrt output written into another folder would
// not find the file: inlining keeps every value. The file is read by the caller's `read`
// (under the read policy); a file that cannot be read or is not a list of wavelength-value
// pairs is reported and its reference kept. Named spectra (pbrt-v4's "metal-Cu-eta") are
// not files and stay as they are.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "passes/pass_manager.hpp"

namespace scenec {

using ReadText = std::function<bool(const std::string& path, std::string& text, std::string& error)>;

// Runs on pbrt-v3 and pbrt-v4 scenes; `input_dir` is where relative names resolve (pbrt
// resolves them against the folder of the scene file it was started on).
void inline_spectrum_files(PassContext& ctx, const std::filesystem::path& input_dir, const ReadText& read);

// The numbers of a spectrum file as pbrt reads them: whitespace-separated, '#' starts a
// comment to the end of the line; false (with `error`) when a token is not a number or the
// count is odd.
bool parse_spectrum_file(const std::string& text, std::vector<float>& pairs, std::string& error);

}  // namespace scenec
