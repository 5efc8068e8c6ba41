#include "frontend/image/exr_header_check.hpp"

#include "frontend/image/image_bounds.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

namespace scenec {

namespace {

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

}  // namespace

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

}  // namespace scenec
