// Encodes an Image as a file's bytes: OpenEXR through OpenEXR (half or float
// channels, as the image's precision asks), PFM with our own writer, and PNG, JPEG, TGA,
// BMP and Radiance HDR through stb_image_write. The caller writes the bytes (atomically,
// with the rest of the output). It does not choose formats: the asset plan does.
#pragma once
#include <string>

#include "ir/image.hpp"

namespace scenec {

// Float formats (EXR, PFM, HDR) take linear images; 8-bit ones (PNG, JPEG, TGA, BMP) take
// 8-bit code values and write them unchanged. Anything else is an error, not a silent
// re-encoding.
bool encode_image(const Image& im, ImageFormat format, std::string& bytes, std::string& err);

}  // namespace scenec
