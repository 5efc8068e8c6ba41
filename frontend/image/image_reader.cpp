#include "frontend/image/image_reader.hpp"

#include "frontend/image/exr_chunk_check.hpp"
#include "frontend/image/exr_header_check.hpp"
#include "frontend/image/image_bounds.hpp"
#include "frontend/image/jpeg_decoder.hpp"
#include "frontend/image/stb_input_checks.hpp"

#include <bit>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <fmt/format.h>
#include <stb/stb_image.h>

namespace scenec {

namespace {

bool starts_with(std::string_view bytes, std::string_view magic) { return bytes.substr(0, magic.size()) == magic; }

ImageFormat sniff(std::string_view b) {
  if (b.size() >= 4 && static_cast<unsigned char>(b[0]) == 0x76 && static_cast<unsigned char>(b[1]) == 0x2f &&
      static_cast<unsigned char>(b[2]) == 0x31 && static_cast<unsigned char>(b[3]) == 0x01)
    return ImageFormat::Exr;
  if (starts_with(b, "PF") || starts_with(b, "Pf")) return ImageFormat::Pfm;
  if (starts_with(b, "\x89PNG")) return ImageFormat::Png;
  if (starts_with(b, "\xff\xd8")) return ImageFormat::Jpeg;
  if (starts_with(b, "BM")) return ImageFormat::Bmp;
  if (starts_with(b, "#?RADIANCE") || starts_with(b, "#?RGBE")) return ImageFormat::Hdr;
  // TGA has no magic number: its header's colour-map type (0 or 1) and image type
  // (1-3 uncompressed, 9-11 run-length) are what stb_image tests too. Anything else is
  // refused here, so that stb never sees the formats we do not read (PNM, PSD, GIF, PIC):
  // fuzzing found a signed overflow in its PNM header parser.
  if (b.size() >= 18) {
    const auto map = static_cast<unsigned char>(b[1]), type = static_cast<unsigned char>(b[2]);
    if (map <= 1 && (type == 1 || type == 2 || type == 3 || type == 9 || type == 10 || type == 11)) return ImageFormat::Tga;
  }
  return ImageFormat::Unknown;
}

bool read_bytes(const std::string& path, std::string& bytes, std::string& err, size_t limit = size_t(-1)) {
  // A scene's image must be a regular file: "/dev/stdin" or a FIFO would block.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    return (err = "is not a regular file", false);
  std::ifstream in(path, std::ios::binary);
  if (!in) return (err = "cannot be opened", false);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<long long>(in.tellg());
  if (size < 0) return (err = "cannot be read", false);
  in.seekg(0);
  bytes.resize(std::min<size_t>(size_t(size), limit));
  in.read(bytes.data(), std::streamsize(bytes.size()));
  if (!in && !in.eof()) return (err = "cannot be read", false);
  return true;
}

// --- PFM: "PF" (RGB) or "Pf" (grey), width, height, scale (< 0: little-endian), one
// whitespace character, then float rows from the bottom of the image to its top.
struct PfmHeader {
  int width = 0, height = 0, channels = 0;
  bool little_endian = true;
  size_t data_offset = 0;
};

bool parse_pfm_header(std::string_view b, PfmHeader& h, std::string& err) {
  h.channels = b[1] == 'F' ? 3 : 1;
  size_t pos = 2;
  auto token = [&](std::string_view& out) {
    while (pos < b.size() && std::isspace(static_cast<unsigned char>(b[pos]))) ++pos;
    const size_t start = pos;
    while (pos < b.size() && !std::isspace(static_cast<unsigned char>(b[pos]))) ++pos;
    out = b.substr(start, pos - start);
    return !out.empty();
  };
  std::string_view w, hh, s;
  if (!token(w) || !token(hh) || !token(s) || pos >= b.size()) return (err = "has a truncated PFM header", false);
  long long wi = 0, hi = 0;
  double scale = 0;
  if (std::from_chars(w.data(), w.data() + w.size(), wi).ec != std::errc() ||
      std::from_chars(hh.data(), hh.data() + hh.size(), hi).ec != std::errc() ||
      std::from_chars(s.data(), s.data() + s.size(), scale).ec != std::errc() || scale == 0)
    return (err = "has an invalid PFM header", false);
  if (!size_ok(wi, hi, h.channels, err)) return false;
  h.width = int(wi);
  h.height = int(hi);
  h.little_endian = scale < 0;
  h.data_offset = pos + 1;  // the single whitespace character after the scale
  return true;
}

bool decode_pfm(std::string_view b, Image& out, std::string& err) {
  PfmHeader h;
  if (!parse_pfm_header(b, h, err)) return false;
  const size_t n = size_t(h.width) * size_t(h.height) * size_t(h.channels);
  if (b.size() - h.data_offset < n * 4) return (err = "is shorter than its PFM header says", false);
  out.width = h.width;
  out.height = h.height;
  out.channels = h.channels;
  out.encoding = Image::Encoding::Linear;
  out.precision = Image::Precision::Float;
  out.pixels.resize(n);
  const bool swap = h.little_endian != (std::endian::native == std::endian::little);
  const size_t row = size_t(h.width) * size_t(h.channels);
  for (int y = 0; y < h.height; ++y) {
    const char* src = b.data() + h.data_offset + size_t(h.height - 1 - y) * row * 4;  // bottom row first
    for (size_t i = 0; i < row; ++i) {
      uint32_t u;
      std::memcpy(&u, src + 4 * i, 4);
      if (swap) u = __builtin_bswap32(u);
      std::memcpy(&out.pixels[size_t(y) * row + i], &u, 4);
    }
  }
  return true;
}

// --- OpenEXR: R, G, B (and A), or Y (and A); the data window; any pixel type, read as float.
struct ExrChannels {
  std::vector<std::string> names;
  Image::Precision precision = Image::Precision::Half;
};

bool pick_exr_channels(const Imf::Header& header, ExrChannels& c, std::string& err) {
  const Imf::ChannelList& list = header.channels();
  auto has = [&](const char* n) { return list.findChannel(n) != nullptr; };
  if (has("R") && has("G") && has("B"))
    c.names = {"R", "G", "B"};
  else if (has("Y"))
    c.names = {"Y"};
  else
    return (err = "has no R, G, B or Y channels", false);
  if (has("A")) c.names.push_back("A");
  for (const std::string& n : c.names)
    if (list.findChannel(n)->type != Imf::HALF) c.precision = Image::Precision::Float;
  return true;
}

// What may reach OpenEXR (decoding, or reading a header), as stb_may_read for stb_image.
bool exr_may_open(std::string_view b, size_t file_size, std::string& err) {
  static const bool limited = [] {
    Imf::Header::setMaxImageSize(65536, 65536);
    Imf::Header::setMaxTileSize(2048, 2048);
    return true;
  }();
  return limited && exr_header_fits(b, file_size, err);
}

bool decode_exr(std::string_view b, Image& out, std::string& err) {
  if (!exr_may_open(b, b.size(), err) || !exr_chunks_present(b, err)) return false;
  try {
    Imf::StdISStream stream;
    stream.str(std::string(b));
    Imf::InputFile file(stream);
    const Imath::Box2i dw = file.header().dataWindow();
    const long long w = (long long)dw.max.x - dw.min.x + 1, h = (long long)dw.max.y - dw.min.y + 1;
    ExrChannels ch;
    if (!pick_exr_channels(file.header(), ch, err) || !size_ok(w, h, int(ch.names.size()), err) ||
        !plausible_size(w, h, int(ch.names.size()), b.size(), err))
      return false;
    out.width = int(w);
    out.height = int(h);
    out.channels = int(ch.names.size());
    out.encoding = Image::Encoding::Linear;
    out.precision = ch.precision;
    out.pixels.assign(size_t(w) * size_t(h) * size_t(out.channels), 0.f);
    Imf::FrameBuffer fb;
    const size_t xs = sizeof(float) * size_t(out.channels), ys = xs * size_t(w);
    for (size_t i = 0; i < ch.names.size(); ++i)
      fb.insert(ch.names[i], Imf::Slice::Make(Imf::FLOAT, out.pixels.data() + i, dw, xs, ys));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
  } catch (const std::exception& e) {
    return (err = fmt::format("is not a readable OpenEXR file ({})", e.what()), false);
  }
  return true;
}

// --- stb_image: PNG, JPEG, TGA, BMP, Radiance HDR.
bool decode_stb(std::string_view b, ImageFormat f, Image& out, std::string& err) {
  if (b.size() > size_t(INT32_MAX)) return (err = "is too large", false);
  std::string png_copy;
  bool copied = false;
  if (f == ImageFormat::Png) {  // the format decode_image sniffed
    if (!png_chunks_ok(b, png_copy, copied, err)) return false;
    if (copied) b = png_copy;
  }
  const auto* data = reinterpret_cast<const stbi_uc*>(b.data());
  const int len = int(b.size());
  int w = 0, h = 0, c = 0;
  if (!stbi_info_from_memory(data, len, &w, &h, &c))
    return (err = fmt::format("is not an image scenec reads ({})", stbi_failure_reason()), false);
  if (!size_ok(w, h, c, err) || !plausible_size(w, h, c, b.size(), err)) return false;
  out.width = w;
  out.height = h;
  out.channels = c;
  const size_t n = size_t(w) * size_t(h) * size_t(c);
  out.pixels.resize(n);
  if (stbi_is_hdr_from_memory(data, len)) {
    std::unique_ptr<float, void (*)(void*)> px(stbi_loadf_from_memory(data, len, &w, &h, &c, 0), stbi_image_free);
    if (!px) return (err = fmt::format("cannot be decoded ({})", stbi_failure_reason()), false);
    std::memcpy(out.pixels.data(), px.get(), n * sizeof(float));
    out.encoding = Image::Encoding::Linear;
    out.precision = Image::Precision::Float;
  } else if (stbi_is_16_bit_from_memory(data, len)) {
    std::unique_ptr<stbi_us, void (*)(void*)> px(stbi_load_16_from_memory(data, len, &w, &h, &c, 0), stbi_image_free);
    if (!px) return (err = fmt::format("cannot be decoded ({})", stbi_failure_reason()), false);
    for (size_t i = 0; i < n; ++i) out.pixels[i] = float(px.get()[i]) / 65535.f;
    out.encoding = Image::Encoding::Srgb;
    out.precision = Image::Precision::U16;
  } else {
    std::unique_ptr<stbi_uc, void (*)(void*)> px(stbi_load_from_memory(data, len, &w, &h, &c, 0), stbi_image_free);
    if (!px) return (err = fmt::format("cannot be decoded ({})", stbi_failure_reason()), false);
    for (size_t i = 0; i < n; ++i) out.pixels[i] = float(px.get()[i]) / 255.f;
    out.encoding = Image::Encoding::Srgb;
    out.precision = Image::Precision::U8;
  }
  return true;
}

}  // namespace

bool decode_image(std::string_view bytes, std::string_view name, Image& out, std::string& err, ImageFormat* format) {
  out = Image{};
  const ImageFormat f = sniff(bytes);
  if (format) *format = f;
  auto fits = [](long long w, long long h, int c, size_t file_bytes, std::string& e) {
    return size_ok(w, h, c, e) && plausible_size(w, h, c, file_bytes, e);
  };
  bool ok = f == ImageFormat::Exr    ? decode_exr(bytes, out, err)
            : f == ImageFormat::Pfm  ? decode_pfm(bytes, out, err)
            : f == ImageFormat::Jpeg ? decode_jpeg(bytes, out, err, fits)
                                     : stb_may_read(bytes, f, /*whole=*/true, err) && decode_stb(bytes, f, out, err);
  if (!ok) err = fmt::format("{} {}", name, err);
  return ok;
}

bool read_image(const std::string& path, Image& out, std::string& err, ImageFormat* format) {
  std::string bytes;
  if (!read_bytes(path, bytes, err)) return (err = path + " " + err, false);
  return decode_image(bytes, path, out, err, format);
}

bool read_image_info(const std::string& path, ImageInfo& info, std::string& err) {
  std::string head;
  // Enough for any header we read (JPEG's size can follow 64 KiB of metadata).
  if (!read_bytes(path, head, err, 1 << 18)) return (err = path + " " + err, false);
  info = ImageInfo{};
  info.format = sniff(head);
  if (info.format == ImageFormat::Exr) {
    std::error_code ec;
    const auto file_size = std::filesystem::file_size(path, ec);
    if (!exr_may_open(head, ec ? head.size() : size_t(file_size), err)) return (err = path + " " + err, false);
    try {
      Imf::InputFile file(path.c_str());
      const Imath::Box2i dw = file.header().dataWindow();
      ExrChannels ch;
      if (!pick_exr_channels(file.header(), ch, err)) return (err = path + " " + err, false);
      info.width = dw.max.x - dw.min.x + 1;
      info.height = dw.max.y - dw.min.y + 1;
      info.channels = int(ch.names.size());
      info.precision = ch.precision;
    } catch (const std::exception& e) {
      return (err = fmt::format("{} is not a readable OpenEXR file ({})", path, e.what()), false);
    }
  } else if (info.format == ImageFormat::Pfm) {
    PfmHeader h;
    if (!parse_pfm_header(head, h, err)) return (err = path + " " + err, false);
    info.width = h.width;
    info.height = h.height;
    info.channels = h.channels;
    info.precision = Image::Precision::Float;
  } else {
    const auto* data = reinterpret_cast<const stbi_uc*>(head.data());
    if (!stb_may_read(head, info.format, /*whole=*/false, err)) return (err = path + " " + err, false);
    if (!stbi_info_from_memory(data, int(head.size()), &info.width, &info.height, &info.channels))
      return (err = fmt::format("{} is not an image scenec reads ({})", path, stbi_failure_reason()), false);
    info.precision = stbi_is_hdr_from_memory(data, int(head.size()))       ? Image::Precision::Float
                     : stbi_is_16_bit_from_memory(data, int(head.size())) ? Image::Precision::U16
                                                                            : Image::Precision::U8;
  }
  if (!size_ok(info.width, info.height, info.channels, err)) return (err = path + " " + err, false);
  return true;
}

}  // namespace scenec
