#include "backend/image/image_writer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <Imath/half.h>
#include <fmt/format.h>
#include <stb/stb_image_write.h>

namespace scenec {

namespace {

bool encode_exr(const Image& im, std::string& bytes, std::string& err) {
  static const char* const kRgba[] = {"R", "G", "B", "A"};
  static const char* const kYa[] = {"Y", "A"};
  const char* const* names = im.colour_channels() == 3 ? kRgba : kYa;
  const Imf::PixelType type = im.precision == Image::Precision::Float ? Imf::FLOAT : Imf::HALF;
  try {
    Imf::Header header(im.width, im.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (int c = 0; c < im.channels; ++c) header.channels().insert(names[c], Imf::Channel(type));
    Imf::StdOSStream stream;
    Imf::OutputFile file(stream, header);
    // OpenEXR converts between pixel types when reading, not when writing: half channels
    // are written from a half buffer.
    Imf::FrameBuffer fb;
    std::vector<Imath::half> halves;
    if (type == Imf::HALF) {
      halves.assign(im.pixels.begin(), im.pixels.end());
      const size_t xs = sizeof(Imath::half) * size_t(im.channels), ys = xs * size_t(im.width);
      for (int c = 0; c < im.channels; ++c) fb.insert(names[c], Imf::Slice(Imf::HALF, (char*)(halves.data() + c), xs, ys));
    } else {
      const size_t xs = sizeof(float) * size_t(im.channels), ys = xs * size_t(im.width);
      for (int c = 0; c < im.channels; ++c)
        fb.insert(names[c], Imf::Slice(Imf::FLOAT, (char*)(im.pixels.data() + c), xs, ys));
    }
    file.setFrameBuffer(fb);
    file.writePixels(im.height);
    bytes = stream.str();
  } catch (const std::exception& e) {
    return (err = fmt::format("OpenEXR: {}", e.what()), false);
  }
  return true;
}

// Little-endian PFM, rows from the bottom up; 1 channel as "Pf", 3 as "PF" (alpha is not
// in the format: refused).
bool encode_pfm(const Image& im, std::string& bytes, std::string& err) {
  if (im.channels != 1 && im.channels != 3) return (err = "PFM holds 1 or 3 channels", false);
  bytes = fmt::format("{}\n{} {}\n-1\n", im.channels == 3 ? "PF" : "Pf", im.width, im.height);
  const size_t row = size_t(im.width) * size_t(im.channels), head = bytes.size();
  bytes.resize(head + row * size_t(im.height) * 4);
  for (int y = 0; y < im.height; ++y)
    for (size_t i = 0; i < row; ++i) {
      uint32_t u;
      std::memcpy(&u, &im.pixels[size_t(im.height - 1 - y) * row + i], 4);
      if constexpr (std::endian::native != std::endian::little) u = __builtin_bswap32(u);
      std::memcpy(&bytes[head + (size_t(y) * row + i) * 4], &u, 4);
    }
  return true;
}

void append(void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size)); }

std::vector<unsigned char> code_values(const Image& im) {
  std::vector<unsigned char> v(im.pixels.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<unsigned char>(std::lround(std::clamp(im.pixels[i], 0.f, 1.f) * 255.f));
  return v;
}

}  // namespace

bool encode_image(const Image& im, ImageFormat format, std::string& bytes, std::string& err) {
  bytes.clear();
  if (im.width <= 0 || im.height <= 0 || im.channels < 1 || im.channels > 4 ||
      im.pixels.size() != size_t(im.width) * size_t(im.height) * size_t(im.channels))
    return (err = "the image is empty or inconsistent", false);
  const bool float_format = format == ImageFormat::Exr || format == ImageFormat::Pfm || format == ImageFormat::Hdr;
  if (float_format && im.encoding != Image::Encoding::Linear)
    return (err = fmt::format("{} stores linear values; the image holds sRGB code values", image_format_name(format)), false);
  if (!float_format && (im.encoding != Image::Encoding::Srgb || im.precision != Image::Precision::U8))
    return (err = fmt::format("{} stores 8-bit code values; the image holds {}", image_format_name(format),
                              im.encoding == Image::Encoding::Linear ? "linear values" : "16-bit values"),
            false);
  switch (format) {
    case ImageFormat::Exr: return encode_exr(im, bytes, err);
    case ImageFormat::Pfm: return encode_pfm(im, bytes, err);
    case ImageFormat::Hdr:
      if (!stbi_write_hdr_to_func(append, &bytes, im.width, im.height, im.channels, im.pixels.data()))
        return (err = "stb_image_write could not encode Radiance HDR", false);
      return true;
    case ImageFormat::Png:
    case ImageFormat::Jpeg:
    case ImageFormat::Tga:
    case ImageFormat::Bmp: {
      const std::vector<unsigned char> v = code_values(im);
      const int w = im.width, h = im.height, c = im.channels;
      const int ok = format == ImageFormat::Png    ? stbi_write_png_to_func(append, &bytes, w, h, c, v.data(), w * c)
                     : format == ImageFormat::Jpeg ? stbi_write_jpg_to_func(append, &bytes, w, h, c, v.data(), 95)
                     : format == ImageFormat::Tga  ? stbi_write_tga_to_func(append, &bytes, w, h, c, v.data())
                                                   : stbi_write_bmp_to_func(append, &bytes, w, h, c, v.data());
      if (!ok) return (err = fmt::format("stb_image_write could not encode {}", image_format_name(format)), false);
      return true;
    }
    case ImageFormat::Unknown: break;
  }
  return (err = "no image format chosen", false);
}

}  // namespace scenec
