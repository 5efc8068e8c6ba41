#include "tests/fuzz/fuzz_targets.hpp"

#include <string>

#include "backend/mitsuba/mitsuba_writer.hpp"
#include "backend/output_sink.hpp"
#include "backend/pbrt/pbrt_writer.hpp"
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>

#include "driver/conversion_steps.hpp"
#include "driver/streamed_conversion.hpp"
#include "frontend/image/image_reader.hpp"
#include "frontend/mesh/obj_reader.hpp"
#include "frontend/mesh/ply_reader.hpp"
#include "frontend/mesh/serialized_reader.hpp"
#include "frontend/mitsuba/mitsuba_lower.hpp"
#include "frontend/mitsuba/xml_tree.hpp"
#include "frontend/pbrt/pbrt_frontend.hpp"

namespace scenec::fuzz {
namespace {

// The scene "lives" in a folder that does not exist: relative references (Include, meshes,
// images) resolve to nothing, so a run depends on its bytes only.
const std::string kFolder = "/nonexistent-scenec-fuzz/";

std::string text_of(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

// Runs the conversion passes to `to` on `scene` and prints it to a string, as the driver
// would (minus writing files).
void convert_and_print(Scene& scene, SourceManager& sm, DiagnosticEngine& diags, bool mitsuba_in, Format to) {
  Options o;
  o.to = to;
  o.threads = 1;
  const bool mitsuba_out = to == Format::Mitsuba3 || to == Format::Mitsuba06;
  o.output = kFolder + (mitsuba_out ? "out.xml" : to == Format::Lux ? "out.lxs" : "out.pbrt");
  o.input = kFolder + "in";
  PassManager pm;
  add_conversion_passes(pm, o, mitsuba_in, scene.dialect, sm, o.input, o.output);
  const Dialect source = scene.dialect;
  PassContext ctx{scene, diags};
  PhaseTimer timer;
  pm.run(ctx, timer);
  if (diags.error_count()) return;
  OutputSink out;  // a string
  if (mitsuba_out) write_mitsuba(scene, out, mitsuba_write_options(o, source));
  else write_pbrt(scene, out, pbrt_write_options(o, source));
}

pbrt::FrontendOptions frontend_options(std::optional<Dialect> force) {
  pbrt::FrontendOptions fo;
  fo.force_dialect = force;
  fo.max_include_depth = 8;
  fo.max_gzip_bytes = uint64_t(16) << 20;  // a small input must not grow into gigabytes
  return fo;
}

// pbrt (v3 or v4, decided from the text) and LuxRender: the frontend, then every conversion.
int run_pbrt_like(const uint8_t* data, size_t size, std::optional<Dialect> force, const char* name,
                  std::initializer_list<Format> targets) {
  for (Format to : targets) {
    SourceManager sm;
    DiagnosticEngine diags;
    Scene scene;
    if (!pbrt::parse_string(text_of(data, size), kFolder + name, scene, sm, diags, frontend_options(force))) return 0;
    convert_and_print(scene, sm, diags, false, to);
  }
  return 0;
}

int run_pbrt(const uint8_t* data, size_t size) {
  return run_pbrt_like(data, size, std::nullopt, "in.pbrt", {Format::PbrtV4, Format::PbrtV3, Format::Mitsuba3, Format::Lux});
}

int run_lux(const uint8_t* data, size_t size) {
  return run_pbrt_like(data, size, Dialect::Lux, "in.lxs", {Format::PbrtV4, Format::Mitsuba06, Format::Lux});
}

int run_mitsuba(const uint8_t* data, size_t size) {
  for (Format to : {Format::PbrtV4, Format::Mitsuba06, Format::Mitsuba3}) {
    SourceManager sm;
    DiagnosticEngine diags;
    auto xml = mitsuba::load_xml_scene_text(text_of(data, size), kFolder + "in.xml", sm, diags);
    if (!xml) return 0;
    Scene scene;
    if (!mitsuba::lower_scene(*xml, scene, diags, &sm)) return 0;
    convert_and_print(scene, sm, diags, true, to);
  }
  return 0;
}

// pbrt and LuxRender window by window (windows of one entity), as the driver streams a
// conversion into a file: the carried copies, the passes per window, the merge for Mitsuba,
// LuxRender's header printed last. The files go to a folder of this process's own, which
// is all a scene can reach (nothing outside it is read).
std::string stream_dir;  // removed at exit
void remove_stream_folder() {
  std::error_code ec;
  std::filesystem::remove_all(stream_dir, ec);
}
const std::string& stream_folder() {
  if (stream_dir.empty()) {
    char name[] = "/tmp/scenec-fuzz-stream-XXXXXX";
    if (!mkdtemp(name)) std::abort();
    stream_dir = std::string(name) + "/";
    std::atexit(remove_stream_folder);
  }
  return stream_dir;
}

int run_stream(const uint8_t* data, size_t size) {
  const bool lux = size > 0 && data[0] == 'L';  // one byte of the input picks the frontend
  for (Format to : {Format::PbrtV4, Format::Mitsuba3, Format::Lux}) {
    Options o;
    o.to = to;
    o.threads = 1;
    o.quiet = true;
    o.stream_window = 1;
    o.input = stream_folder() + (lux ? "in.lxs" : "in.pbrt");
    o.output = stream_folder() + (to == Format::Mitsuba3 ? "out.xml" : to == Format::Lux ? "out.lxs" : "out.pbrt");
    SourceManager sm;
    DiagnosticEngine diags;
    PhaseTimer timer;
    ProgressLine progress(true);
    AssetTally tally;
    StreamedConversion streamed(o, diags, sm, timer, o.input, o.output, progress, tally);
    pbrt::FrontendOptions fo = frontend_options(lux ? std::optional(Dialect::Lux) : std::nullopt);
    fo.windows = &streamed;
    fo.window_entities = 1;
    Scene scene;
    const bool ok = pbrt::parse_string(text_of(data + (lux ? 1 : 0), size - (lux ? 1 : 0)), o.input, scene, sm, diags, fo);
    std::string err;
    if (ok && !streamed.abandoned() && streamed.started()) streamed.finish(scene, err);
  }
  return 0;
}

int run_ply(const uint8_t* data, size_t size) {
  PlyMesh m;
  std::string err;
  read_ply_text(std::string_view(reinterpret_cast<const char*>(data), size), m, err);
  return 0;
}

int run_obj(const uint8_t* data, size_t size) {
  PlyMesh m;
  std::string err;
  read_obj_text(std::string_view(reinterpret_cast<const char*>(data), size), m, err);
  return 0;
}

int run_serialized(const uint8_t* data, size_t size) {
  for (int shape : {0, 1}) {
    PlyMesh m;
    std::string err;
    read_serialized_bytes(std::string_view(reinterpret_cast<const char*>(data), size), shape, m, err);
  }
  return 0;
}

// Every image format we read (PFM ours; EXR through OpenEXR; JPEG through libjpeg-turbo;
// PNG, TGA, BMP and Radiance HDR through stb_image), as the asset plan calls them: the
// format from the bytes.
int run_image(const uint8_t* data, size_t size) {
  Image img;
  std::string err;
  decode_image(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz", img, err);
  return 0;
}

}  // namespace

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"pbrt", run_pbrt, {".pbrt"}},
      {"lux", run_lux, {".lxs", ".lxm", ".lxo"}},
      {"stream", run_stream, {".pbrt"}},
      {"mitsuba", run_mitsuba, {".xml"}},
      {"ply", run_ply, {".ply"}},
      {"obj", run_obj, {".obj"}},
      {"serialized", run_serialized, {".serialized"}},
      {"image", run_image, {".exr", ".pfm", ".hdr", ".png", ".jpg", ".tga", ".bmp"}},
  };
  return all;
}

const Target* find_target(std::string_view name) {
  for (const Target& t : targets())
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace scenec::fuzz
