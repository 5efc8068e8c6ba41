#include "frontend/image/image_reader.hpp"

#include "frontend/image/exr_chunk_check.hpp"
#include "frontend/image/jpeg_decoder.hpp"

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

// A compressed image cannot hold more values than its bytes could possibly encode: deflate
// (PNG, EXR's ZIP) tops out near 1032:1, a flat JPEG at a few hundred pixels per byte, RLE
// (TGA, HDR) at 128 pixels per run. Beyond 4096 values per byte of file the header lies,
// and decoding would allocate gigabytes for a few bytes (fuzzing found a 25-byte one).
// Fuzzing builds (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, the macro libFuzzer projects
// share) allow 64 values per byte: zero-filling up to 4096 per byte of a 4 KB input was
// most of each image run's time (perf: 60%), and no decoding path needs images that large.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr double kValuesPerByte = 64.0, kValuesFree = double(1 << 16);
#else
constexpr double kValuesPerByte = 4096.0, kValuesFree = double(1 << 20);
#endif
double plausible_values(size_t file_bytes) { return kValuesPerByte * double(file_bytes) + kValuesFree; }
bool plausible_size(long long w, long long h, int c, size_t file_bytes, std::string& err) {
  const double values = double(w) * double(h) * double(c);
  if (values > plausible_values(file_bytes))
    return (err = fmt::format("claims {}x{} pixels, more than its {} bytes can hold", w, h, file_bytes), false);
  return true;
}

bool size_ok(long long w, long long h, int c, std::string& err) {
  if (w <= 0 || h <= 0 || c <= 0 || c > 4) return (err = fmt::format("has an invalid size {}x{}x{}", w, h, c), false);
  if (w > kMaxImagePixels / h)  // w * h could overflow (fuzzing found a PFM of 1e16 x 1e12)
    return (err = fmt::format("is {}x{} pixels, more than scenec decodes ({})", w, h, kMaxImagePixels), false);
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

// What one header says about the buffers OpenEXR allocates when it opens the file, before
// it reads any pixel: one block (a tile, or the scanlines compressed together) of every
// channel, whichever channels we then read.
struct ExrBlock {
  double bytes_per_pixel = 0;  // all channels (a subsampled channel counts its share)
  int64_t width = 0, height = 0;  // data window
  int64_t tile_x = 0, tile_y = 0;  // tiled files only
  int compression = 0;

  // Scanlines per block, as OpenEXR's compressors take them (ImfCompressor.cpp).
  static int lines_of(int compression) {
    switch (compression) {
      case 0: case 1: case 2: return 1;  // none, RLE, ZIPS
      case 3: case 5: return 16;  // ZIP, PXR24
      case 4: case 6: case 7: case 8: return 32;  // PIZ, B44, B44A, DWAA
      default: return 256;  // DWAB (and anything later: the most)
    }
  }
  double bytes() const {
    if (tile_x > 0) return bytes_per_pixel * double(tile_x) * double(tile_y);  // a whole tile, however small the image
    return bytes_per_pixel * double(width) * double(std::min<int64_t>(height, lines_of(compression)));
  }
};

// Reads the attributes ExrBlock needs from one attribute's value (OpenEXR's file layout).
void note_exr_attribute(std::string_view name, std::string_view type, std::string_view v, ExrBlock& blk) {
  auto i32 = [&](size_t at) {
    int32_t x = 0;
    if (at + 4 <= v.size()) std::memcpy(&x, v.data() + at, 4);
    return x;
  };
  if (name == "channels" && type == "chlist") {
    for (size_t q = 0; q < v.size() && v[q] != '\0';) {  // name, type, pLinear + 3 reserved, x and y sampling
      const size_t end = v.find('\0', q);
      if (end == std::string_view::npos || end + 17 > v.size()) break;
      const int32_t pixel_type = i32(end + 1), xs = i32(end + 9), ys = i32(end + 13);
      const double size = pixel_type == 1 ? 2 : 4;  // half, or uint and float (OpenEXR refuses others)
      blk.bytes_per_pixel += size / double(std::max(1, xs)) / double(std::max(1, ys));
      q = end + 17;
    }
  } else if (name == "dataWindow" && type == "box2i" && v.size() >= 16) {
    blk.width = int64_t(i32(8)) - i32(0) + 1;
    blk.height = int64_t(i32(12)) - i32(4) + 1;
  } else if (name == "tiles" && type == "tiledesc" && v.size() >= 8) {
    uint32_t x, y;
    std::memcpy(&x, v.data(), 4);
    std::memcpy(&y, v.data() + 4, 4);
    blk.tile_x = x;
    blk.tile_y = y;
  } else if (name == "compression" && type == "compression" && !v.empty()) {
    blk.compression = static_cast<unsigned char>(v[0]);
  }
}

// OpenEXR allocates what a header claims before reading it: a string attribute's value as
// its size field says (a 932-byte file took 1.9 GB: fuzzing), and a block of every channel
// from the data window, the compression and the tile size (a 4.4 KB file of 200 channels
// with 2048x2048 tiles took 1.7 GB). Every attribute's size is checked against the file's
// (`file_size`: `b` may be its first bytes only), and a block against what the file could
// hold (as plausible_size for the image), before OpenEXR opens it; OpenEXR's own limits
// bound the rest, far above any real scene's maps (16k environment maps; tiles of 32 to
// 256 pixels).
bool exr_header_fits(std::string_view b, size_t file_size, std::string& err) {
  size_t p = 8;  // magic number and version field
  const bool multipart = b.size() > 5 && (static_cast<unsigned char>(b[5]) & 0x10);
  auto string_at = [&](std::string_view& out) {  // a null-terminated name
    const size_t end = b.find('\0', p);
    if (end == std::string_view::npos) return false;
    out = b.substr(p, end - p);
    p = end + 1;
    return true;
  };
  for (;;) {  // headers (one, or a multi-part file's, up to an empty one)
    std::string_view name, type;
    if (!string_at(name)) return true;  // past what we have: OpenEXR reports the rest
    if (name.empty()) return true;
    ExrBlock blk;
    while (!name.empty()) {  // the attributes of one header
      if (!string_at(type) || p + 4 > b.size()) return true;
      int32_t size;
      std::memcpy(&size, b.data() + p, 4);
      p += 4;
      if (size < 0 || size_t(size) > file_size - std::min(file_size, p))
        return (err = fmt::format("is not a readable OpenEXR file (attribute \"{}\" claims {} bytes in a {}-byte file)", name, size, file_size), false);
      if (p + size_t(size) > b.size()) return true;  // past what we have
      note_exr_attribute(name, type, b.substr(p, size_t(size)), blk);
      p += size_t(size);
      if (!string_at(name)) return true;
    }
    // A block of scanlines holds at most the whole image, so the image's bound applies to it;
    // a tile may be larger than the image, but a real file's tiles are small (OpenEXR writes
    // 64x64 by default).
    if ((blk.tile_x > 0 || (blk.width > 0 && blk.height > 0)) && blk.bytes() / 4 > plausible_values(file_size))
      return (err = fmt::format("is not a readable OpenEXR file (a block of its {:g}-byte pixels claims {:.0f} bytes, more than its {} bytes can hold)",
                                blk.bytes_per_pixel, blk.bytes(), file_size), false);
    if (!multipart) return true;
  }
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

// Debian's stb_image (2022-09) writes past its Huffman table for a JPEG DHT segment whose
// code counts add up to more than 256 (later stb refuses it: "bad DHT header"); fuzzing
// found it. Every DHT of the file is checked before stb sees it, scans included (a
// progressive JPEG has tables between them).
bool jpeg_huffman_tables_ok(std::string_view b) {
  // Past the end stb reads zeros, and so does this.
  auto at = [&](size_t i) { return i < b.size() ? static_cast<unsigned char>(b[i]) : 0; };
  size_t i = 2;  // after SOI
  while (i + 4 <= b.size()) {
    if (at(i) != 0xFF || at(i + 1) == 0xFF) {  // entropy-coded data, or fill bytes
      ++i;
      continue;
    }
    const unsigned char m = at(i + 1);
    if (m == 0x00 || m == 0x01 || (m >= 0xD0 && m <= 0xD8)) {  // stuffing, TEM, RSTn, SOI: no length
      i += 2;
      continue;
    }
    if (m == 0xD9) return true;  // EOI
    const size_t len = size_t(at(i + 2)) << 8 | at(i + 3);
    if (len < 2) return true;  // stb reports it
    if (m == 0xC4) {  // a truncated one too: stb reads it
      for (size_t p = i + 4, end = i + 2 + len; p < end;) {
        if (p + 17 > end) return false;
        size_t codes = 0;
        for (size_t k = 1; k <= 16; ++k) codes += at(p + k);
        if (codes > 256) return false;
        p += 17 + codes;
      }
    }
    if (i + 2 + len > b.size()) return true;  // truncated
    i += 2 + len;
  }
  return true;
}

// Radiance HDR: Debian's stb (2022-09) loops forever on a run-length-encoded scanline with a
// dump of length zero (stbi__hdr_load), which is also what it reads past the end of a
// truncated file: zeros (a file cut elsewhere decodes with black pixels). Walks the
// scanlines as stb does and refuses both; whatever else stb would refuse, or read without
// run-length encoding (bounded), is left to it.
bool hdr_runs_ok(std::string_view b) {
  auto at = [&](size_t i) -> unsigned { return i < b.size() ? static_cast<unsigned char>(b[i]) : 0u; };
  size_t p = 0;
  // stb's stbi__hdr_gettoken: up to a newline, kept as a C string of at most 1023 characters,
  // so a line that starts with a NUL is an empty line to stb (fuzzing found a header ended
  // that way, whose image we did not check and stb never finished).
  auto line = [&] {
    const size_t from = p;
    while (p < b.size() && b[p] != '\n') ++p;
    std::string l(b.substr(from, std::min<size_t>(p - from, 1023)));
    if (p < b.size()) ++p;
    return l.substr(0, l.find('\0'));
  };
  line();  // the signature (#?RADIANCE or #?RGBE)
  while (p < b.size() && !line().empty()) {}  // header lines, up to an empty one
  const std::string res = line();  // "-Y height +X width", the only layout stb reads
  if (res.rfind("-Y ", 0) != 0) return true;
  char* end = nullptr;
  const long height = std::strtol(res.c_str() + 3, &end, 10);
  while (*end == ' ') ++end;
  if (std::strncmp(end, "+X ", 3) != 0) return true;
  const long width = std::strtol(end + 3, nullptr, 10);
  if (width < 8 || width >= 32768) return true;  // stb reads such an image flat
  for (long j = 0; j < height; ++j) {
    const unsigned c1 = at(p), c2 = at(p + 1), len = at(p + 2);
    p += 3;
    if (c1 != 2 || c2 != 2 || (len & 0x80)) return true;  // the rest is read flat (also past the end)
    if (long(len << 8 | at(p++)) != width) return true;    // stb refuses it
    for (int k = 0; k < 4; ++k)
      for (long i = 0; i < width;) {
        unsigned count = at(p++);
        if (count > 128) {  // a run: one value
          count -= 128;
          ++p;
        } else if (count == 0) {
          return false;
        } else {  // a dump: `count` values
          p += count;
        }
        if (long(count) > width - i) return true;  // stb refuses it
        i += count;
      }
    if (p > b.size()) return false;  // truncated: stb would fill the rest with zeros
  }
  return true;
}

// What may reach stb_image: only the formats we read, no JPEG whose Huffman tables it would
// overrun, and (when decoding: `whole` is the whole file) no HDR it would never finish.
bool stb_may_read(std::string_view b, ImageFormat f, bool whole, std::string& err) {
  if (f == ImageFormat::Unknown) return (err = "is not an image scenec reads (OpenEXR, PFM, PNG, JPEG, TGA, BMP, Radiance HDR)", false);
  if (f == ImageFormat::Jpeg && !jpeg_huffman_tables_ok(b))
    return (err = "is not a valid JPEG file (a Huffman table of more than 256 codes)", false);
  if (f == ImageFormat::Hdr && whole && !hdr_runs_ok(b))
    return (err = "is not a valid Radiance HDR file (a run-length-encoded scanline ends early, or has a dump of length 0)", false);
  return true;
}

// What a PNG must be before Debian's stb_image decodes it (the whole file):
// - No chunk may claim more bytes than the file has left: stb grows its IDAT buffer to the
//   claim before reading (an 85-byte file asked for 2 GB: fuzzing).
// - stb copies a first IDAT chunk that is empty into a buffer it has not allocated yet:
//   memcpy to a null pointer (fuzzing, UBSan), which lets a compiler drop stb's later checks
//   of that pointer. An empty IDAT holds nothing, so `copy` gets the file without the empty
//   ones before the first with data (`copied` is then true): the same image.
bool png_chunks_ok(std::string_view b, std::string& copy, bool& copied, std::string& err) {
  auto be32 = [&](size_t i) {
    return uint32_t(uint8_t(b[i])) << 24 | uint32_t(uint8_t(b[i + 1])) << 16 | uint32_t(uint8_t(b[i + 2])) << 8 | uint32_t(uint8_t(b[i + 3]));
  };
  copied = false;
  std::vector<size_t> empty;  // where the empty IDAT chunks before the first with data start
  bool data_seen = false;
  for (size_t p = 8; p < b.size();) {  // length, type, data, CRC
    // A cut chunk header: stb reads zeros past the end, and a length of 0x40000000 from
    // three bytes and a zero (what fuzzing found).
    if (b.size() - p < 12) return (err = "is not a valid PNG file (it ends inside a chunk)", false);
    const uint32_t len = be32(p);
    const std::string_view type = b.substr(p + 4, 4);
    if (len > b.size() - p - 12)
      return (err = fmt::format("is not a valid PNG file (a chunk claims {} bytes, more than the file has left)", len), false);
    if (type == "IEND") break;
    if (type == "IDAT" && !data_seen) {
      if (len > 0) data_seen = true;
      else empty.push_back(p);
    }
    p += 12 + len;
  }
  if (empty.empty()) return true;
  copied = true;
  copy.clear();
  size_t from = 0;
  for (size_t at : empty) {
    copy.append(b.substr(from, at - from));
    from = at + 12;
  }
  copy.append(b.substr(from));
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
