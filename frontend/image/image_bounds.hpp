// How large an image a file may claim: what every decoder checks a header against before it
// allocates the pixels (image_reader.cpp, and exr_header_check.cpp for OpenEXR's blocks).
#pragma once
#include <cstddef>
#include <string>

namespace scenec {

// The most values (pixels times channels) a file of `file_bytes` bytes can encode.
double plausible_values(size_t file_bytes);
// False, with `err` saying why, when w x h x c is more than plausible_values(file_bytes).
bool plausible_size(long long w, long long h, int c, size_t file_bytes, std::string& err);
// False, with `err`, for a size that is not positive, more than 4 channels, or more pixels
// than kMaxImagePixels (image_reader.hpp).
bool size_ok(long long w, long long h, int c, std::string& err);

}  // namespace scenec
