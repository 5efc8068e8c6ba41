// OpenEXR headers that would make OpenEXR allocate far more than the file could hold are
// refused before OpenEXR opens them (frontend/image/exr_header_check.cpp, exr_header_fits), and
// real tiled and scanline files, written by OpenEXR itself, still read.
#include <doctest/doctest.h>

#include <ImfHeader.h>
#include <ImfRgbaFile.h>
#include <ImfStdIO.h>
#include <ImfTiledRgbaFile.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "frontend/image/image_reader.hpp"

using namespace scenec;
namespace fs = std::filesystem;

namespace {

void put32(std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }
void attribute(std::string& s, const char* name, const char* type, const std::string& value) {
  s += name;
  s += '\0';
  s += type;
  s += '\0';
  put32(s, uint32_t(value.size()));
  s += value;
}

// A single-part header, as OpenEXR's file layout describes it, followed by an offset table
// that points nowhere: `channels` half channels (R, G, B and others), a data window of w x h,
// and tiles of tile x tile pixels when tile > 0.
std::string exr_header(int channels, int w, int h, int compression, int tile) {
  std::string s = "\x76\x2f\x31\x01";
  put32(s, 2 | (tile > 0 ? 0x200 : 0));
  std::vector<std::string> names = {"B", "G", "R"};
  for (int i = 3; i < channels; ++i) names.push_back(fmt::format("c{:04}", i));
  std::string ch;
  for (const std::string& n : names) {
    ch += n;
    ch += '\0';
    put32(ch, 1);  // half
    put32(ch, 0);  // pLinear and reserved
    put32(ch, 1);
    put32(ch, 1);
  }
  ch += '\0';
  attribute(s, "channels", "chlist", ch);
  attribute(s, "compression", "compression", std::string(1, char(compression)));
  std::string box;
  for (uint32_t v : {0u, 0u, uint32_t(w - 1), uint32_t(h - 1)}) put32(box, v);
  attribute(s, "dataWindow", "box2i", box);
  attribute(s, "displayWindow", "box2i", box);
  attribute(s, "lineOrder", "lineOrder", std::string(1, '\0'));
  const std::string one("\x00\x00\x80\x3f", 4);  // 1.0f
  attribute(s, "pixelAspectRatio", "float", one);
  attribute(s, "screenWindowCenter", "v2f", std::string(8, '\0'));
  attribute(s, "screenWindowWidth", "float", one);
  if (tile > 0) {
    std::string td;
    put32(td, uint32_t(tile));
    put32(td, uint32_t(tile));
    td += '\0';  // one level
    attribute(s, "tiles", "tiledesc", td);
  }
  s += '\0';
  const uint64_t offset = s.size() + 8;
  s.append(reinterpret_cast<const char*>(&offset), 8);
  return s + std::string(64, '\0');
}

}  // namespace

TEST_CASE("an EXR header whose blocks could not fit in the file is refused before OpenEXR opens it") {
  struct Case {
    const char* what;
    std::string bytes;
  } cases[] = {
      // 200 half channels in tiles of 2048 x 2048: 1.6 GB per tile (it took 1.7 GB to refuse)
      {"tiles", exr_header(200, 2048, 2048, 0, 2048)},
      // 300 half channels, 65535 wide, DWAB's 256 lines a block: 10 GB
      {"scanlines", exr_header(300, 65535, 256, 9, 0)},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    REQUIRE(c.bytes.size() < 8000);
    Image out;
    std::string err;
    CHECK_FALSE(decode_image(c.bytes, "big-block.exr", out, err));
    CHECK_MESSAGE(err.find("more than its") != std::string::npos, err);
    // A header read (the asset plan) opens the file through OpenEXR too.
    const fs::path f = fs::temp_directory_path() / fmt::format("scenec-big-block-{}.exr", ::getpid());
    std::ofstream(f, std::ios::binary) << c.bytes;
    ImageInfo info;
    CHECK_FALSE(read_image_info(f.string(), info, err));
    CHECK_MESSAGE(err.find("more than its") != std::string::npos, err);
    fs::remove(f);
  }
  // The same headers with few channels: their blocks fit, but their chunks are empty (the
  // offset table points at zeros). OpenEXR 3.1 read the tiled one as uninitialized memory
  // (NaN and noise) without an error.
  for (const std::string& empty : {exr_header(3, 64, 64, 0, 64), exr_header(3, 64, 64, 3, 64), exr_header(3, 512, 16, 3, 0)}) {
    Image out;
    std::string err;
    CHECK_FALSE(decode_image(empty, "empty-chunks.exr", out, err));
    CHECK_MESSAGE(err.find("missing or empty") != std::string::npos, err);
  }
}

TEST_CASE("tiled and scanline EXRs written by OpenEXR read back") {
  struct Case {
    int w, h, tile;  // tile 0: scanlines
    Imf::Compression compression;
    Imf::LevelMode levels = Imf::ONE_LEVEL;
  } cases[] = {{100, 50, 64, Imf::ZIP_COMPRESSION}, {8, 8, 256, Imf::PIZ_COMPRESSION}, {33, 17, 16, Imf::NO_COMPRESSION},
               {300, 20, 0, Imf::DWAB_COMPRESSION}, {40, 40, 0, Imf::PIZ_COMPRESSION},
               {37, 21, 8, Imf::ZIP_COMPRESSION, Imf::MIPMAP_LEVELS}, {37, 21, 8, Imf::NO_COMPRESSION, Imf::RIPMAP_LEVELS}};
  for (const Case& c : cases) {
    CAPTURE(c.w);
    CAPTURE(c.tile);
    std::vector<Imf::Rgba> px(size_t(c.w) * size_t(c.h));
    for (int y = 0; y < c.h; ++y)
      for (int x = 0; x < c.w; ++x) px[size_t(y) * size_t(c.w) + size_t(x)] = Imf::Rgba(float(x) / 8, float(y) / 4, 0.5f, 1.f);
    Imf::StdOSStream os;
    Imf::Header header(c.w, c.h);
    header.compression() = c.compression;
    if (c.tile > 0) {
      Imf::TiledRgbaOutputFile file(os, header, Imf::WRITE_RGB, c.tile, c.tile, c.levels);
      // Every level (the reduced ones hold the same pattern's corner: we read level 0 only).
      for (int ly = 0; ly < file.numYLevels(); ++ly)
        for (int lx = 0; lx < file.numXLevels(); ++lx) {
          if (c.levels == Imf::MIPMAP_LEVELS && lx != ly) continue;
          file.setFrameBuffer(px.data(), 1, size_t(c.w));
          file.writeTiles(0, file.numXTiles(lx) - 1, 0, file.numYTiles(ly) - 1, lx, ly);
        }
    } else {
      Imf::RgbaOutputFile file(os, header, Imf::WRITE_RGB);
      file.setFrameBuffer(px.data(), 1, size_t(c.w));
      file.writePixels(c.h);
    }
    const std::string bytes = os.str();
    Image out;
    std::string err;
    REQUIRE_MESSAGE(decode_image(bytes, "real.exr", out, err), err);
    REQUIRE(out.width == c.w);
    REQUIRE(out.height == c.h);
    REQUIRE(out.channels == 3);
    double worst = 0;
    for (int y = 0; y < c.h; ++y)
      for (int x = 0; x < c.w; ++x) {
        // DWAB is lossy; the others keep the half values exactly.
        worst = std::max({worst, double(std::abs(out.at(x, y, 0) - float(x) / 8) / (1 + float(x) / 8)),
                          double(std::abs(out.at(x, y, 1) - float(y) / 4) / (1 + float(y) / 4))});
      }
    CHECK(worst < (c.compression == Imf::DWAB_COMPRESSION ? 0.05 : 1e-3));
  }
}
