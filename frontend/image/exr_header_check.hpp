// An OpenEXR header checked against the file's size before OpenEXR opens it: OpenEXR
// allocates what a header claims before it reads a pixel (a string attribute's size; a
// block of every channel), so a few bytes could make it take gigabytes (fuzzing found one).
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace scenec {

// True when no attribute of `b` (the file, or its first bytes) claims more than the file's
// `file_size` bytes hold, and no block of pixels more than plausible_values(file_size)
// (image_bounds.hpp); otherwise false and `err` says which ("is not a readable OpenEXR
// file (...)"). What lies past `b` is left to OpenEXR.
bool exr_header_fits(std::string_view b, size_t file_size, std::string& err);

}  // namespace scenec
