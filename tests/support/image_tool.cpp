// A small image tool for the asset tests (tests/assets_test.sh): writes test images in any
// format scenec reads, and reads files back with scenec's own reader.
//   image_tool make FILE W H           a sky: a gradient plus one bright "sun" texel
//   image_tool info FILE               "FORMAT WxHxC linear|srgb u8|u16|half|float"
//   image_tool power FILE equirect|equalarea [raw|srgb]
//                                      the map's power per channel and the sun's direction,
//                                      8-bit values taken raw or sRGB-decoded
//   image_tool check DIR FILE...       every FILE exists and is readable: files under DIR (what
//                                      a conversion wrote) decoded whole, images elsewhere by
//                                      their header, PLY meshes by our PLY reader; prints each
//                                      failure, exits 1 if any
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "backend/image/image_writer.hpp"
#include "frontend/image/image_reader.hpp"
#include "frontend/mesh/ply_reader.hpp"
#include "passes/envmap_resample.hpp"

using namespace scenec;

namespace {

int usage() {
  std::fprintf(stderr, "usage: image_tool make FILE W H | info FILE | power FILE equirect|equalarea [raw|srgb]\n");
  return 2;
}

int make(const std::string& path, int w, int h) {
  const ImageFormat f = image_format_from_name(path);
  const bool is_float = f == ImageFormat::Exr || f == ImageFormat::Hdr || f == ImageFormat::Pfm;
  Image im;
  im.width = w;
  im.height = h;
  im.channels = 3;
  im.encoding = is_float ? Image::Encoding::Linear : Image::Encoding::Srgb;
  im.precision = is_float ? Image::Precision::Float : Image::Precision::U8;
  im.pixels.resize(size_t(w) * size_t(h) * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float t = (float(y) + 0.5f) / float(h), s = (float(x) + 0.5f) / float(w);
      const float v[3] = {0.2f + 0.6f * (1 - t), 0.3f + 0.5f * s, 0.6f};
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = is_float ? v[c] : std::round(v[c] * 255) / 255;
    }
  for (int c = 0; c < 3; ++c) im.at(w / 3, h / 5, c) = is_float ? 500.f : 1.f;
  std::string bytes, err;
  if (!encode_image(im, f, bytes, err)) return std::fprintf(stderr, "%s\n", err.c_str()), 1;
  std::ofstream(path, std::ios::binary) << bytes;
  return 0;
}

}  // namespace

int check(const std::string& dir, int n, char** files) {
  int failed = 0;
  for (int i = 0; i < n; ++i) {
    const std::string f = files[i];
    std::string err;
    bool ok = true;
    const bool written = f.rfind(dir, 0) == 0;
    if (!std::ifstream(f).good()) {
      ok = false, err = "does not exist";
    } else if (image_format_from_name(f) != ImageFormat::Unknown) {
      Image im;
      ImageInfo info;
      ok = written ? read_image(f, im, err) : read_image_info(f, info, err);
    } else if (f.size() > 4 && f.compare(f.size() - 4, 4, ".ply") == 0 && written) {
      PlyMesh m;
      ok = read_ply(f, m, err);
    }
    if (!ok) std::printf("%s: %s\n", f.c_str(), err.c_str()), ++failed;
  }
  return failed ? 1 : 0;
}

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string cmd = argv[1], path = argv[2];
  if (cmd == "check") return check(path, argc - 3, argv + 3);
  if (cmd == "make" && argc == 5) return make(path, std::atoi(argv[3]), std::atoi(argv[4]));
  Image im;
  std::string err;
  ImageFormat f;
  if (!read_image(path, im, err, &f)) return std::fprintf(stderr, "%s\n", err.c_str()), 1;
  if (cmd == "info") {
    static const char* const kPrecision[] = {"u8", "u16", "half", "float"};
    std::printf("%s %dx%dx%d %s %s\n", std::string(image_format_name(f)).c_str(), im.width, im.height, im.channels,
                im.encoding == Image::Encoding::Linear ? "linear" : "srgb", kPrecision[int(im.precision)]);
    return 0;
  }
  if (cmd == "power" && argc >= 4) {
    const EnvMapping m = std::strcmp(argv[3], "equalarea") == 0 ? EnvMapping::EqualArea : EnvMapping::Equirect;
    if (argc >= 5 && std::strcmp(argv[4], "srgb") == 0) im = linearized(im);
    const auto p = envmap_power(im, m);
    const Vec3 d = envmap_brightest_direction(im, m);
    std::printf("%.9g %.9g %.9g %.6f %.6f %.6f\n", p[0], p[1], p[2], d.x(), d.y(), d.z());
    return 0;
  }
  return usage();
}
