#include "driver/diff_command.hpp"

#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "driver/conversion_steps.hpp"
#include "driver/options.hpp"
#include "frontend/mesh/ply_reader.hpp"
#include "frontend/mitsuba/mitsuba_lower.hpp"
#include "frontend/mitsuba/xml_tree.hpp"
#include "frontend/pbrt/pbrt_frontend.hpp"
#include "passes/diff/scene_diff.hpp"

namespace scenec {
namespace fs = std::filesystem;

namespace {

struct Loaded {
  Scene scene;
  SourceManager sm;
  size_t warnings = 0, errors = 0;
};

// The scene as pbrt-v4 would hold it: parsed, then through the conversion passes to
// pbrt-v4 (as `--lint --to pbrt-v4` runs them: nothing is written).
bool load(const std::string& path, const std::optional<Format>& from, const std::map<std::string, std::string>& defines,
          bool verbose, Loaded& out) {
  std::optional<Format> src = from ? from : detect_format(path);
  if (!src) {
    if (const std::string why = unreadable_input(path); !why.empty())
      std::cerr << fmt::format("scenec: error: cannot read \"{}\": {}\n", path, why);
    else
      std::cerr << fmt::format("scenec: error: cannot tell the format of \"{}\"\n", path);
    return false;
  }
  DiagnosticOptions dopt;
  DiagnosticEngine diags(dopt);
  const bool mitsuba_in = *src == Format::Mitsuba || *src == Format::Mitsuba06 || *src == Format::Mitsuba3;
  bool ok;
  if (mitsuba_in) {
    mitsuba::XmlOptions xo;
    xo.defines = defines;
    auto xml = mitsuba::load_xml_scene(path, out.sm, diags, xo);
    ok = xml && mitsuba::lower_scene(*xml, out.scene, diags, &out.sm);
  } else {
    pbrt::FrontendOptions fo;
    if (*src == Format::PbrtV3) fo.force_dialect = Dialect::PbrtV3;
    if (*src == Format::PbrtV4) fo.force_dialect = Dialect::PbrtV4;
    if (*src == Format::Lux) fo.force_dialect = Dialect::Lux;
    ok = pbrt::parse_file(path, out.scene, out.sm, diags, fo);
  }
  if (ok) {
    Options o;
    o.allow_outside = true;  // a comparison reads what both scenes refer to, wherever it is
    o.input = path;
    o.to = Format::PbrtV4;
    o.lint = true;
    PassManager pm;
    std::error_code ec;
    add_conversion_passes(pm, o, mitsuba_in, out.scene.dialect, out.sm, fs::absolute(path, ec), {});
    PassContext ctx{out.scene, diags};
    PhaseTimer timer;
    pm.run(ctx, timer);
  }
  // A scene that parses is compared even when a pass could not carry something (a mesh
  // file missing from the corpus): what is missing is counted, and shown with -v.
  for (const Diagnostic& d : diags.all()) {
    out.warnings += d.severity == Severity::Warning;
    out.errors += d.severity == Severity::Error;
  }
  if (verbose || !ok) std::cerr << diags.render_text(out.sm, false);
  return ok;
}

bool read_mesh(const std::string& path, std::vector<float>& P, std::vector<int32_t>& idx, std::vector<float>& N, std::string& err) {
  PlyMesh m;
  if (!read_ply(path, m, err)) return false;
  P = std::move(m.P), idx = std::move(m.indices), N = std::move(m.N);
  return true;
}

}  // namespace

int run_diff(int argc, char** argv) {
  CLI::App app{"scenec diff: what a renderer would see differently in two scenes", "scenec diff"};
  std::string a, b, from_a, from_b;
  DiffOptions dopt;
  bool json = false, verbose = false;
  std::vector<std::string> defines;
  app.add_option("A", a, "the first scene")->required();
  app.add_option("B", b, "the second scene")->required();
  app.add_option("--tolerance", dopt.tolerance,
                 "relative tolerance: lengths per scene size, radiance, power and area per magnitude, angles in radians "
                 "(default 1e-4)");
  app.add_flag("--json", json, "print the report as JSON");
  app.add_option("--from-a", from_a, "the format of A (pbrt-v3, pbrt-v4, mitsuba-0.6, mitsuba-3, lux)");
  app.add_option("--from-b", from_b, "the format of B");
  app.add_option("-D", defines, "name=value: a Mitsuba parameter");
  app.add_flag("-v,--verbose", verbose, "print the lowering's diagnostics");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage;
  }
  std::map<std::string, std::string> defs;
  for (const std::string& d : defines)
    if (auto eq = d.find('='); eq != std::string::npos) defs[d.substr(0, eq)] = d.substr(eq + 1);
  auto format = [](const std::string& f) -> std::optional<Format> { return f.empty() ? std::nullopt : format_from_name(f); };
  for (const std::string* f : {&from_a, &from_b})
    if (!f->empty() && !format_from_name(*f)) {
      std::cerr << fmt::format("scenec: error: unknown format \"{}\"\n", *f);
      return kExitUsage;
    }
  auto sa = std::make_unique<Loaded>(), sb = std::make_unique<Loaded>();
  if (!load(a, format(from_a), defs, verbose, *sa) || !load(b, format(from_b), defs, verbose, *sb)) return kExitIo;
  auto folder = [](const std::string& p) { return folder_of(fs::path(p)).string(); };
  const SceneObservables oa = observe(sa->scene, folder(a), read_mesh), ob = observe(sb->scene, folder(b), read_mesh);
  const DiffReport r = diff_scenes(oa, ob, dopt, [&](const SourceLoc& l) { return l.valid() ? sa->sm.format(l) : std::string("A"); },
                                   [&](const SourceLoc& l) { return l.valid() ? sb->sm.format(l) : std::string("B"); });
  DiffReport report = r;
  for (const auto* l : {sa.get(), sb.get()})
    if (l->errors)
      report.notes.push_back(fmt::format("{}: {} error{} while lowering to pbrt-v4 (e.g. missing mesh files; -v shows them): "
                                         "what they concern is not compared",
                                         l == sa.get() ? "A" : "B", l->errors, l->errors == 1 ? "" : "s"));
  std::cout << (json ? diff_json(report) : diff_table(report));
  return report.ok() ? kExitOk : kExitInputErrors;
}

}  // namespace scenec
