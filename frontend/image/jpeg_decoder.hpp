// JPEG pixels through libjpeg-turbo (Debian's libjpeg62-turbo), not stb_image: Debian's stb
// (2022-09) shifts its bit buffer by 32 and more on corrupt entropy-coded data (UBSan, found
// by fuzzing; upstream stb fixed its bit reader later), while libjpeg-turbo is the decoder
// every browser and OSS-Fuzz exercises. Headers are still read by stb_image (its marker
// parser, behind jpeg_huffman_tables_ok).
#pragma once
#include <string>
#include <string_view>

#include "ir/image.hpp"

namespace scenec {

// Decodes a baseline or progressive JPEG into 1 (grey) or 3 (RGB) channels of 8-bit code
// values (Image::Encoding::Srgb). A file libjpeg only warns about (truncated or corrupt
// data, which it would fill with grey) is an error too: no image is made up.
// `size_ok(w, h, c, err)` checks the size the header claims before anything is allocated.
bool decode_jpeg(std::string_view bytes, Image& out, std::string& err, bool (*size_ok)(long long, long long, int, size_t, std::string&));

}  // namespace scenec
