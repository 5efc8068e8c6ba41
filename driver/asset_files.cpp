#include "driver/asset_files.hpp"

#include <cmath>
#include <fstream>
#include <iterator>

#include "backend/image/image_writer.hpp"
#include "driver/conversion_steps.hpp"
#include "frontend/image/image_reader.hpp"
#include "passes/envmap_resample.hpp"

namespace scenec {
namespace fs = std::filesystem;

namespace {

// The values the source renderer sees (Scene::AssetConversion::gamma).
Image decoded(Image im, float gamma) {
  if (gamma < 0) return im;
  if (gamma == 0) return linearized(im);
  const bool was_float = im.encoding == Image::Encoding::Linear;
  const int colour = im.colour_channels();
  for (size_t i = 0; i < im.pixels.size(); ++i)
    if (int(i % size_t(im.channels)) < colour && (gamma != 1 || !was_float)) im.pixels[i] = std::pow(std::max(im.pixels[i], 0.f), gamma);
  im.encoding = Image::Encoding::Linear;
  if (!was_float) im.precision = im.precision == Image::Precision::U8 ? Image::Precision::Half : Image::Precision::Float;
  return im;
}

bool publish(const fs::path& to, const std::string& bytes, std::vector<std::unique_ptr<OutputSink>>& files, std::string& err) {
  auto sink = std::make_unique<OutputSink>();  // it makes the folder
  if (!sink->open(to.string(), err)) return (err = to.string() + ": " + err, false);
  sink->write(bytes);
  if (!sink->close(err)) return (err = to.string() + ": " + err, false);
  files.push_back(std::move(sink));
  return true;
}

}  // namespace

bool convert_image_asset(const Scene::AssetConversion& c, std::string& bytes, std::string& err) {
  Image im;
  if (!read_image(c.from, im, err)) return false;
  im = decoded(std::move(im), c.gamma);
  if (c.from_mapping == EnvMapping::Equirect && c.to_mapping == EnvMapping::EqualArea)
    im = equirect_to_equal_area(im);
  else if (c.from_mapping == EnvMapping::EqualArea && c.to_mapping == EnvMapping::Equirect)
    im = equal_area_to_equirect(im);
  if (!encode_image(im, c.format, bytes, err)) return (err = c.from + ": " + err, false);
  return true;
}

bool copy_assets(const Scene& scene, const SourceManager& sm, const fs::path& out_dir,
                 std::vector<std::unique_ptr<OutputSink>>& files, std::string& err, ProgressLine& progress,
                 AssetTally& tally) {
  std::error_code ec;
  size_t n = 0;
  for (const Scene::AssetCopy& a : scene.asset_copies) {
    progress.update(++n, scene.asset_copies.size(), "copying " + fs::path(a.from).filename().string());
    const fs::path to = out_dir / a.to;
    if (fs::equivalent(a.from, to, ec)) continue;  // already there
    if (is_an_input(sm, to)) return (err = to.string() + " is an input of this conversion", false);
    if (!fs::is_regular_file(a.from, ec)) return (err = a.from + ": not a regular file", false);
    std::ifstream in(a.from, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) return (err = a.from + ": cannot be read", false);
    if (!publish(to, bytes, files, err)) return false;
    ++tally.copied;
    tally.bytes += bytes.size();
  }
  return true;
}

bool write_asset_conversions(const Scene& scene, const SourceManager& sm, const fs::path& out_dir,
                             std::vector<std::unique_ptr<OutputSink>>& files, std::string& err, ProgressLine& progress,
                             AssetTally& tally) {
  std::error_code ec;
  size_t n = 0;
  for (const Scene::AssetConversion& c : scene.asset_conversions) {
    progress.update(n++, scene.asset_conversions.size(), "converting " + fs::path(c.from).filename().string());
    const fs::path to = out_dir / c.to;
    if (is_an_input(sm, to) || fs::equivalent(c.from, to, ec)) return (err = to.string() + " is an input of this conversion", false);
    std::string bytes;
    if (!convert_image_asset(c, bytes, err) || !publish(to, bytes, files, err)) return false;
    ++tally.converted;
    tally.bytes += bytes.size();
  }
  progress.update(n, n, "assets converted");
  return true;
}

}  // namespace scenec
