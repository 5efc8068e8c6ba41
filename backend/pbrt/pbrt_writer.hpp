// The pbrt-v3, pbrt-v4 and LuxRender 1.x backend: prints the IR as one pbrt (or .lxs) file.
// It prints; it does not decide (legalization passes have already put the scene in the
// target's vocabulary). Only syntax differs by target here: bool spelling, type names and
// the directives each accepts (LuxRender: SurfaceIntegrator, MakeNamedVolume,
// Exterior/Interior, LightGroup, PortalShape).
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend/output_sink.hpp"
#include "ir/scene.hpp"

namespace scenec {

struct PbrtWriteOptions {
  Dialect target = Dialect::PbrtV4;
  std::string header_comment;  // printed first as `# ...` lines
  unsigned threads = 2;        // for formatting large arrays and pieces of the world
  int digits = 0;              // significant digits of every number (0: shortest that reads back exactly)
  size_t round_weight = size_t(1) << 19;  // values per round of parallel printing
  size_t parallel_min_values = 256;        // mean values per shape below which one thread prints
  // With Scene::include_outputs planned (--includes=keep): opens the output of an included
  // file, given its path relative to the main output. Its entities are printed there, and
  // `Include "path"` where it began.
  std::function<OutputSink*(const std::string& relative_path)> open_include;
  // LuxRender's usual layout: textures and named materials printed into `lux_materials`,
  // lights and geometry into `lux_geometry`, and the main file includes both after
  // WorldBegin (by these names, relative to it).
  OutputSink* lux_materials = nullptr;
  OutputSink* lux_geometry = nullptr;
  std::string lux_materials_name, lux_geometry_name;
};

void write_pbrt(const Scene& scene, OutputSink& out, const PbrtWriteOptions& opts);

// Streaming (pbrt::WindowSink): the same printer fed one window of the world at a time.
// The output is the one write_pbrt gives for the whole scene, except that media defined
// after the first window are printed where their window begins.
class PbrtStreamWriter {
 public:
  PbrtStreamWriter(OutputSink& out, const PbrtWriteOptions& opts);
  // A header that depends on every window (LuxRender's volume integrator, which
  // passes/pbrt_to_lux.cpp sets where there are media; a LuxRender camera's volume, known
  // at WorldEnd): the world goes to `body` as the windows come, and finish() prints the
  // header (the last window's render options) into `out`, then what `body` holds.
  PbrtStreamWriter(OutputSink& out, OutputSink& body, const PbrtWriteOptions& opts);
  ~PbrtStreamWriter();
  void window(const Scene& w);  // the first one prints the header from its render options
  void materials_moved(const std::vector<uint32_t>& old_to_new);
  // Returns false with `error` set when the body cannot be closed or read back.
  bool finish(std::string& error);

 private:
  struct Impl;
  PbrtWriteOptions opts_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scenec
