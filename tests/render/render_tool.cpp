// The render harness's helper (tests/render/run.sh calls it):
//   render_tool prep FORMAT IN OUT [--res N] [--spp N] [--seed N] [--mirror] [--output BASE]
//                    [--halt-seconds N] [--adapt-mitsuba06] [--srgb-primaries] [--drop TYPE/NAME]...
//       writes a copy of scene IN prepared for a comparison render (scene_prep.hpp) and prints
//       one line per edit; exit 1 with the reason when the scene cannot be prepared.
//       FORMAT: pbrt-v3 pbrt-v4 mitsuba-0.6 mitsuba-3 lux
//   render_tool compare S1 S2 T1 T2 [--mirror-s2] [--mirror-t2] [--png FILE] [--baseline B1 B2 C1 C2]
//       prints the comparison (image_compare.hpp) as key=value pairs on one line; with --png,
//       the averages side by side with their difference; --baseline: the colour models' share
//       (Mitsuba's scalar_rgb renders B, scalar_spectral renders C of the same scene).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "backend/image/image_writer.hpp"
#include "frontend/image/image_reader.hpp"
#include "tests/render/image_compare.hpp"
#include "tests/render/scene_prep.hpp"

namespace render {

bool parse_scene_format(const std::string& name, SceneFormat& out) {
  if (name == "pbrt-v3") out = SceneFormat::PbrtV3;
  else if (name == "pbrt-v4") out = SceneFormat::PbrtV4;
  else if (name == "mitsuba-0.6") out = SceneFormat::Mitsuba06;
  else if (name == "mitsuba-3") out = SceneFormat::Mitsuba3;
  else if (name == "lux") out = SceneFormat::Lux;
  else return false;
  return true;
}

}  // namespace render

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: render_tool prep FORMAT IN OUT [--res N] [--spp N] [--seed N] [--mirror] [--output BASE] "
               "[--halt-seconds N] [--adapt-mitsuba06] [--srgb-primaries] [--drop TYPE/NAME]...\n"
               "       render_tool compare S1 S2 T1 T2 [--mirror-s2] [--mirror-t2] [--png FILE] [--baseline B1 B2 C1 C2]\n");
  return 2;
}

int prep(int argc, char** argv) {
  if (argc < 3) return usage();
  render::SceneFormat f;
  if (!render::parse_scene_format(argv[0], f)) return usage();
  render::PrepOptions o;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--res") o.resolution = std::atoi(next());
    else if (a == "--spp") o.spp = std::atoi(next());
    else if (a == "--seed") o.seed = std::atoi(next());
    else if (a == "--mirror") o.mirror = true;
    else if (a == "--output") o.output = next();
    else if (a == "--halt-seconds") o.halt_seconds = std::atoi(next());
    else if (a == "--adapt-mitsuba06") o.adapt_mitsuba06 = true;
    else if (a == "--srgb-primaries") o.srgb_primaries = true;
    else if (a == "--drop") o.drop.push_back(next());
    else return usage();
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) return std::fprintf(stderr, "render_tool: cannot read %s\n", argv[1]), 1;
  std::stringstream ss;
  ss << in.rdbuf();
  const bool xml = f == render::SceneFormat::Mitsuba06 || f == render::SceneFormat::Mitsuba3;
  const render::PrepResult r = xml ? render::prep_mitsuba(ss.str(), f, o) : render::prep_pbrt_like(ss.str(), f, o);
  if (!r.error.empty()) return std::printf("cannot prepare: %s\n", r.error.c_str()), 1;
  std::ofstream out(argv[2], std::ios::binary);
  out << r.text;
  if (!out.flush()) return std::fprintf(stderr, "render_tool: cannot write %s\n", argv[2]), 1;
  for (const std::string& e : r.edits) std::printf("%s\n", e.c_str());
  return 0;
}

bool load(const char* path, bool mirror, scenec::Image& out, long& nonfinite) {
  scenec::Image im;
  std::string err;
  if (!scenec::read_image(path, im, err)) {
    std::printf("cannot read %s: %s\n", path, err.c_str());
    return false;
  }
  out = render::as_rgb(im, nonfinite);
  if (mirror) out = render::mirrored_x(out);
  return true;
}

int compare(int argc, char** argv) {
  if (argc < 4) return usage();
  bool mirror_s2 = false, mirror_t2 = false;
  std::string png;
  std::vector<std::string> baseline_files;
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mirror-s2") mirror_s2 = true;
    else if (a == "--mirror-t2") mirror_t2 = true;
    else if (a == "--png" && i + 1 < argc) png = argv[++i];
    else if (a == "--baseline" && i + 4 < argc) baseline_files.assign(argv + i + 1, argv + i + 5), i += 4;
    else return usage();
  }
  scenec::Image s1, s2, t1, t2, b[4];
  long nonfinite = 0, ignored = 0;
  if (!load(argv[0], false, s1, nonfinite) || !load(argv[1], mirror_s2, s2, nonfinite) ||
      !load(argv[2], false, t1, nonfinite) || !load(argv[3], mirror_t2, t2, nonfinite))
    return 1;
  const scenec::Image* baseline[4] = {&b[0], &b[1], &b[2], &b[3]};
  for (size_t k = 0; k < baseline_files.size(); ++k)
    if (!load(baseline_files[k].c_str(), false, b[k], ignored)) return 1;
  render::Comparison c;
  std::string err;
  if (!render::compare(s1, s2, t1, t2, baseline_files.empty() ? nullptr : baseline, c, err))
    return std::printf("%s\n", err.c_str()), 1;
  c.nonfinite = nonfinite;
  std::printf(
      "ratio=%.4g lum=%.4g error=%.4g floor=%.4g ratio_raw=%.4g baseline=%.4g lum_baseline=%.4g lum_s=%.6g lum_t=%.6g "
      "lum_noise_s=%.3g lum_noise_t=%.3g mean_s=%.5g,%.5g,%.5g mean_t=%.5g,%.5g,%.5g size=%dx%d nonfinite=%ld\n",
      c.ratio, c.lum_ratio, c.error, c.floor, c.ratio_raw, c.baseline, c.lum_baseline, c.lum_source, c.lum_target,
      c.lum_noise_source, c.lum_noise_target, c.mean_source[0], c.mean_source[1], c.mean_source[2], c.mean_target[0],
      c.mean_target[1], c.mean_target[2], c.width, c.height, c.nonfinite);
  if (!png.empty()) {
    const scenec::Image pic = render::side_by_side(render::average(s1, s2), render::average(t1, t2));
    std::string bytes;
    if (!scenec::encode_image(pic, scenec::ImageFormat::Png, bytes, err)) return std::printf("png: %s\n", err.c_str()), 1;
    std::ofstream(png, std::ios::binary) << bytes;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  if (cmd == "prep") return prep(argc - 2, argv + 2);
  if (cmd == "compare") return compare(argc - 2, argv + 2);
  return usage();
}
