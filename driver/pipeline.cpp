#include "driver/pipeline.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "backend/mitsuba/mitsuba_writer.hpp"
#include "backend/output_sink.hpp"
#include "backend/pbrt/pbrt_writer.hpp"
#include "driver/asset_files.hpp"
#include "driver/conversion_steps.hpp"
#include "driver/lux_scan.hpp"
#include "driver/streamed_conversion.hpp"
#include "frontend/mitsuba/mitsuba_lower.hpp"
#include "frontend/mitsuba/xml_tree.hpp"
#include "frontend/pbrt/pbrt_frontend.hpp"
#include "ir/ir_printer.hpp"
#include "passes/pass_manager.hpp"

namespace scenec {
namespace fs = std::filesystem;
namespace {

bool is_pbrt(Format f) { return f == Format::Pbrt || f == Format::PbrtV3 || f == Format::PbrtV4; }

void print_diagnostics(const DiagnosticEngine& diags, const SourceManager& sm, const Options& o) {
  if (o.diagnostics_json) {
    std::cerr << diags.render_json(sm);
    return;
  }
  std::string text = diags.render_text(sm, isatty(2) != 0);
  std::cerr << text;
  if (!o.quiet) std::cerr << diags.summary();
}

// One try at the conversion. A streamed try that the file turns out not to allow
// (StreamedConversion::abandoned) is thrown away and the conversion runs again whole.
class Run {
 public:
  Run(const Options& o, Format src, bool stream) : o_(o), src_(src), stream_(stream), diags_(o.diag) {
    diags_.options().show_notes = o.verbose;  // e.g. "read as pbrt-v3": with -v
  }
  ~Run() {
    // The scene and the file table live until the process exits: like a compiler driver
    // (clang's -disable-free), we do not spend time freeing a big scene just before exit.
    // Sanitizer builds free them, so that leak checks stay meaningful.
#ifndef SCENEC_FREE_AT_EXIT
    if (!abandoned_) {
      (void)scene_.release();
      (void)sm_.release();
    }
#endif
  }
  // nullopt: abandoned, run again without streaming.
  std::optional<int> go();

 private:
  int io_fail(const std::string& path, const std::string& err) {
    print_diagnostics(diags_, *sm_, o_);
    if (path.empty() || path == "-")
      std::cerr << fmt::format("scenec: error: cannot write standard output: {}\n", err);
    else
      std::cerr << fmt::format("scenec: error: cannot write \"{}\": {}\n", path, err);
    return kExitIo;
  }
  int done() {
    progress_.finish();
    print_diagnostics(diags_, *sm_, o_);
    if (!o_.quiet && (tally_.copied || tally_.converted))
      std::cerr << fmt::format("scenec: next to {}: {} converted and {} copied file{} ({:.1f} MB)\n",
                               fs::path(o_.output).filename().string(), tally_.converted, tally_.copied,
                               tally_.converted + tally_.copied == 1 ? "" : "s", double(tally_.bytes) / 1e6);
    if (o_.time_passes) std::cerr << timer_.report();
    return diags_.error_count() ? kExitInputErrors : kExitOk;
  }
  int whole_scene(bool mitsuba_in);

  const Options& o_;
  Format src_;
  bool stream_;
  DiagnosticEngine diags_;
  std::unique_ptr<SourceManager> sm_ = std::make_unique<SourceManager>();
  std::unique_ptr<Scene> scene_ = std::make_unique<Scene>();
  PhaseTimer timer_;
  ProgressLine progress_{o_.quiet};
  AssetTally tally_;
  fs::path input_, out_path_;
  bool abandoned_ = false;
};

std::optional<int> Run::go() {
  std::error_code ec;
  input_ = fs::absolute(o_.input, ec);
  out_path_ = o_.output.empty() ? fs::path() : fs::absolute(o_.output, ec);
  const bool mitsuba_in = src_ == Format::Mitsuba || src_ == Format::Mitsuba06 || src_ == Format::Mitsuba3;
  StreamedConversion streamed(o_, diags_, *sm_, timer_, input_, out_path_, progress_, tally_);
  pbrt::FrontendOptions fo;
  if (src_ == Format::PbrtV3) fo.force_dialect = Dialect::PbrtV3;
  if (src_ == Format::PbrtV4) fo.force_dialect = Dialect::PbrtV4;
  if (src_ == Format::Lux) fo.force_dialect = Dialect::Lux;
  fo.reads = read_policy(o_, input_);
  Glass2Indices lux_glass2;
  if (stream_ && src_ == Format::Lux && o_.to && *o_.to != Format::Lux) {
    timer_.time("scan-glass2", [&] { return scan_lux_glass2(o_, fo, lux_glass2); });
    streamed.set_lux_glass2(&lux_glass2);
  }
  if (stream_) {
    fo.windows = &streamed;
    fo.window_entities = o_.stream_window;
  }
  bool ok;
  if (mitsuba_in) {
    mitsuba::XmlOptions xo;
    xo.defines = o_.defines;
    xo.reads = fo.reads;
    auto xml = timer_.time("parse", [&] { return mitsuba::load_xml_scene(o_.input, *sm_, diags_, xo); });
    ok = xml && timer_.time("lower", [&] { return mitsuba::lower_scene(*xml, *scene_, diags_, sm_.get()); });
  } else {
    ok = timer_.time("parse", [&] { return pbrt::parse_file(o_.input, *scene_, *sm_, diags_, fo); });
  }
  if (streamed.abandoned()) {
    abandoned_ = true;
    return std::nullopt;
  }
  bool io_error = false;
  for (auto& d : diags_.all())
    if (d.severity == Severity::Error && d.group == Group::Io && !d.loc.valid()) io_error = true;
  if (!ok) {
    print_diagnostics(diags_, *sm_, o_);
    return io_error ? kExitIo : kExitInputErrors;
  }
  if (streamed.started()) {
    std::string err;
    if (!streamed.finish(*scene_, err)) return io_fail(o_.output, err);
    return done();
  }
  return whole_scene(mitsuba_in);
}

int Run::whole_scene(bool mitsuba_in) {
  Scene& scene = *scene_;
  SourceManager& sm = *sm_;
  const Dialect source_dialect = scene.dialect;
  const bool writing = !o_.lint && !o_.emit_ir;
  PassManager pm;
  add_conversion_passes(pm, o_, mitsuba_in, scene.dialect, sm, input_, out_path_);
  PassContext ctx{scene, diags_};
  // Every file is written under a temporary name; all are renamed into place only when
  // every one was written (a failed run leaves nothing behind). Meshes a pass reads from
  // files of their own (Mitsuba's OBJ and .serialized) are written as they come and freed,
  // so that only the largest is ever held.
  std::vector<std::unique_ptr<OutputSink>> files;
  std::string mesh_error;
  if (writing)
    ctx.mesh_planned = [&](MeshAsset& a) {
      if (!mesh_error.empty() || diags_.error_count()) return;
      timer_.time("write-meshes", [&] { return write_mesh_asset(a, out_path_.parent_path(), files, mesh_error); });
      if (mesh_error.empty()) a.release();
    };
  pm.run(ctx, timer_);
  if (!mesh_error.empty()) return io_fail(o_.output, mesh_error);

  if (o_.emit_ir) {
    IrPrintOptions po;
    po.json = *o_.emit_ir == "json";
    po.full_arrays = o_.ir_full_arrays;
    po.locations = !o_.ir_no_locations;
    po.canonical = po.float_matrices = o_.ir_canonical;
    std::string text = timer_.time("emit-ir", [&] { return print_ir(scene, &sm, po); });
    OutputSink out;
    std::string err;
    if (!out.open(o_.output.empty() ? "-" : o_.output, err)) return io_fail(o_.output, err);
    out.write(text);
    if (!out.commit(err)) return io_fail(o_.output, err);
  } else if (writing && diags_.error_count() == 0) {
    // Never overwrite an input.
    if (!o_.output.empty() && is_an_input(sm, o_.output)) {
      print_diagnostics(diags_, sm, o_);
      std::cerr << fmt::format("scenec: error: the output \"{}\" is an input of this conversion; refusing to overwrite it\n",
                               o_.output);
      return kExitIo;
    }
    std::string err;
    bool ok = timer_.time("write-meshes", [&] { return write_mesh_assets(scene, out_path_.parent_path(), files, err); }) &&
              timer_.time("write-assets", [&] {
                return copy_assets(scene, sm, out_path_.parent_path(), files, err, progress_, tally_) &&
                       write_asset_conversions(scene, sm, out_path_.parent_path(), files, err, progress_, tally_);
              });
    if (!ok) return io_fail(o_.output, err);
    OutputSink out;
    if (!out.open(o_.output.empty() ? "-" : o_.output, err)) return io_fail(o_.output, err);
    const std::set<std::string> referenced(scene.referenced_files.begin(), scene.referenced_files.end());
    auto commit = [&] {
      return !writes_over_a_reference(out, files, referenced, err) && timer_.time("commit", [&] { return commit_together(out, files, err); });
    };
    if (is_mitsuba_target(o_)) {
      const MitsubaWriteOptions mo = mitsuba_write_options(o_, source_dialect);
      timer_.time("write", [&] { write_mitsuba(scene, out, mo); return 0; });
      if (!commit()) return io_fail(o_.output, err);
      return done();
    }
    PbrtWriteOptions wo = pbrt_write_options(o_, source_dialect);
    std::string include_error;
    if (o_.includes == "split") {  // LuxRender's scene.lxs + scene.lxm + scene.lxo
      for (const char* ext : {".lxm", ".lxo"}) {
        fs::path p = out_path_;
        p.replace_extension(ext);
        if (is_an_input(sm, p)) return io_fail(p.string(), "it is an input of this conversion");
        auto sink = std::make_unique<OutputSink>();
        if (!sink->open(p.string(), err)) return io_fail(p.string(), err);
        (std::string(ext) == ".lxm" ? wo.lux_materials : wo.lux_geometry) = sink.get();
        (std::string(ext) == ".lxm" ? wo.lux_materials_name : wo.lux_geometry_name) = p.filename().string();
        files.push_back(std::move(sink));
      }
    }
    if (o_.includes == "keep") {
      wo.open_include = [&](const std::string& rel) -> OutputSink* {
        fs::path p = out_path_.parent_path() / rel;
        if (is_an_input(sm, p)) include_error = p.string() + " is an input of this conversion";
        auto sink = std::make_unique<OutputSink>();
        std::string e;
        if (!include_error.empty() || !sink->open(p.string(), e)) {
          if (include_error.empty()) include_error = p.string() + ": " + e;
          sink = std::make_unique<OutputSink>();  // print into memory; nothing is published
        }
        files.push_back(std::move(sink));
        return files.back().get();
      };
    }
    timer_.time("write", [&] { write_pbrt(scene, out, wo); return 0; });
    if (!include_error.empty()) return io_fail(o_.output, include_error);
    if (!commit()) return io_fail(o_.output, err);
  }
  return done();
}

}  // namespace

int run_pipeline(const Options& o) {
  std::optional<Format> src = o.from ? o.from : detect_format(o.input);
  if (!src) {
    if (const std::string why = unreadable_input(o.input); !why.empty()) {
      std::cerr << fmt::format("scenec: error: cannot read \"{}\": {}\n", o.input, why);
      return kExitIo;
    }
    std::cerr << fmt::format("scenec: error: cannot tell the format of \"{}\"; give --from ({})\n", o.input,
                             "pbrt-v3|pbrt-v4|mitsuba-0.6|mitsuba-3|lux");
    return kExitUnsupported;
  }
  const bool mitsuba_in = *src == Format::Mitsuba || *src == Format::Mitsuba06 || *src == Format::Mitsuba3;
  const bool mitsuba_out = o.to && (*o.to == Format::Mitsuba || *o.to == Format::Mitsuba06 || *o.to == Format::Mitsuba3);
  if (mitsuba_out && !mitsuba_in && o.output.empty() && !o.lint && !o.emit_ir) {
    std::cerr << "scenec: error: converting pbrt to Mitsuba needs -o: triangle meshes are written as PLY files next to it\n";
    return kExitUsage;
  }
  // Streaming needs a file to write (a failed run must leave nothing, which standard
  // output cannot promise) and one output scene (--includes=keep plans files from the
  // whole scene); lint streams too. --emit-ir prints the whole scene.
  std::error_code ec;
  const bool writes_one_file = o.to && !o.output.empty() && o.output != "-" && o.includes == "flatten" &&
                               !fs::equivalent(o.input, o.output, ec);  // that refusal is the whole-scene path's
  const bool stream = (is_pbrt(*src) || *src == Format::Lux) && !o.emit_ir && o.stream_window > 0 && (o.lint || writes_one_file);
  if (stream)
    if (auto code = Run(o, *src, true).go()) return *code;
  return *Run(o, *src, false).go();
}

}  // namespace scenec
