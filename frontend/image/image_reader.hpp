// Reads the image files scenes reference: OpenEXR through OpenEXR, PFM with our
// own reader (a header and raw floats), JPEG through libjpeg-turbo (jpeg_decoder.hpp), and
// PNG, TGA, BMP and Radiance HDR (and JPEG headers) through stb_image. The format is taken from the file's bytes, not its name. 8- and 16-bit files
// keep their code values (Image::Encoding::Srgb); EXR, PFM and HDR are linear floats.
#pragma once
#include <string>
#include <string_view>

#include "ir/image.hpp"

namespace scenec {

// Largest image we decode, in pixels: a corrupt header must not make us allocate terabytes.
inline constexpr long long kMaxImagePixels = 1LL << 28;

bool read_image_info(const std::string& path, ImageInfo& info, std::string& err);
bool read_image(const std::string& path, Image& out, std::string& err, ImageFormat* format = nullptr);
// The same from bytes in memory (`name` only labels errors).
bool decode_image(std::string_view bytes, std::string_view name, Image& out, std::string& err, ImageFormat* format = nullptr);

}  // namespace scenec
