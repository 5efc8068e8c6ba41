#include "ir/image.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace scenec {

ImageFormat image_format_from_name(std::string_view path) {
  const size_t dot = path.rfind('.');
  if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) return ImageFormat::Unknown;
  std::string ext(path.substr(dot + 1));
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "exr") return ImageFormat::Exr;
  if (ext == "hdr" || ext == "rgbe" || ext == "pic") return ImageFormat::Hdr;
  if (ext == "pfm") return ImageFormat::Pfm;
  if (ext == "png") return ImageFormat::Png;
  if (ext == "jpg" || ext == "jpeg") return ImageFormat::Jpeg;
  if (ext == "tga") return ImageFormat::Tga;
  if (ext == "bmp") return ImageFormat::Bmp;
  return ImageFormat::Unknown;
}

std::string_view image_format_name(ImageFormat f) {
  switch (f) {
    case ImageFormat::Exr: return "OpenEXR";
    case ImageFormat::Hdr: return "Radiance HDR";
    case ImageFormat::Pfm: return "PFM";
    case ImageFormat::Png: return "PNG";
    case ImageFormat::Jpeg: return "JPEG";
    case ImageFormat::Tga: return "TGA";
    case ImageFormat::Bmp: return "BMP";
    case ImageFormat::Unknown: break;
  }
  return "unknown";
}

std::string_view image_format_extension(ImageFormat f) {
  switch (f) {
    case ImageFormat::Exr: return ".exr";
    case ImageFormat::Hdr: return ".hdr";
    case ImageFormat::Pfm: return ".pfm";
    case ImageFormat::Png: return ".png";
    case ImageFormat::Jpeg: return ".jpg";
    case ImageFormat::Tga: return ".tga";
    case ImageFormat::Bmp: return ".bmp";
    case ImageFormat::Unknown: break;
  }
  return "";
}

std::string_view env_mapping_name(EnvMapping m) {
  switch (m) {
    case EnvMapping::Equirect: return "equirectangular";
    case EnvMapping::EqualArea: return "equal-area octahedral";
    case EnvMapping::LuxAngular: return "angular (light probe)";
    case EnvMapping::LuxVCross: return "vertical cross";
    case EnvMapping::None: break;
  }
  return "none";
}

float srgb_to_linear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float v) {
  return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
}

Image linearized(const Image& im) {
  Image out = im;
  if (im.encoding == Image::Encoding::Linear) return out;
  out.encoding = Image::Encoding::Linear;
  // Decoded 8-bit values need more than 8 bits to stay distinct near black.
  out.precision = im.precision == Image::Precision::U8 ? Image::Precision::Half : Image::Precision::Float;
  const int colour = im.colour_channels();
  for (size_t i = 0; i < out.pixels.size(); ++i)
    if (int(i % size_t(im.channels)) < colour) out.pixels[i] = srgb_to_linear(out.pixels[i]);
  return out;
}

}  // namespace scenec
