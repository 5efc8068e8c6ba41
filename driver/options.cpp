#include "driver/options.hpp"

#include <cstring>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace scenec {
namespace {

constexpr const char* kFormats = "pbrt-v3|pbrt-v4|mitsuba-0.6|mitsuba-3|lux";

bool parse_format(const std::string& s, std::optional<Format>& out, const char* what) {
  auto f = format_from_name(s);
  if (!f) {
    std::cerr << fmt::format("scenec: error: unknown {} format '{}' (expected {})\n", what, s, kFormats);
    return false;
  }
  out = f;
  return true;
}

}  // namespace

std::optional<int> parse_options(int argc, char** argv, Options& o) {
  // -W flags are compiler-style single-dash words, which CLI11 does not parse: take them first.
  std::vector<std::string> rest;
  rest.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-Werror") { o.diag.werror = true; continue; }
    if (a.rfind("-Werror=", 0) == 0 || a.rfind("-Wno-", 0) == 0 || (a.rfind("-W", 0) == 0 && a.size() > 2)) {
      bool off = a.rfind("-Wno-", 0) == 0;
      bool err = a.rfind("-Werror=", 0) == 0;
      std::string name = a.substr(off ? 5 : err ? 8 : 2);
      if (name == "all" && !err) {
        if (off) for (auto g : {Group::Unsupported, Group::Approximated, Group::UnusedParameter, Group::Deprecated,
                                Group::Assumption, Group::Redefinition}) o.diag.disabled.insert(g);
        else o.diag.disabled.clear();
        continue;
      }
      auto g = group_from_name(name);
      if (!g) {
        std::cerr << fmt::format("scenec: error: unknown warning group '{}' in '{}' (groups: unsupported, approximated, "
                                 "unused-parameter, deprecated, invalid, assumption, redefinition)\n", name, a);
        return kExitUsage;
      }
      if (err) o.diag.werror_groups.insert(*g);
      else if (off) o.diag.disabled.insert(*g);
      else o.diag.disabled.erase(*g);
      continue;
    }
    if (a.rfind("-D", 0) == 0 && a.size() > 2) {  // -Dname=value
      rest.push_back("--define");
      rest.push_back(a.substr(2));
      continue;
    }
    rest.push_back(a);
  }

  CLI::App app{"scenec: a compiler for physically-based rendering scenes (pbrt-v3/v4, Mitsuba 0.6/3, LuxRender 1.x)",
               "scenec"};
  app.set_version_flag("--version", std::string("scenec ") + SCENEC_VERSION);
  std::string to, from, emit, diag_format = "text";
  std::vector<std::string> defines;
  std::string materials = "nearest";
  app.add_option("input", o.input, "input scene file (- for standard input)")->required();
  app.add_option("-o,--output", o.output, "output file (default: standard output)");
  app.add_option("--to", to, std::string("target format: ") + kFormats);
  app.add_option("--from", from, std::string("source format, overriding detection: pbrt|") + kFormats);
  app.add_flag("--lint", o.lint, "report every unsupported or approximated construct for --to; write nothing");
  // A flag with an optional "=value", so that `--emit-ir scene.pbrt` never takes the input
  // for the format.
  app.add_flag("--emit-ir{text}", emit, "print the IR instead of converting: --emit-ir or --emit-ir=json");
  app.add_flag("--ir-full-arrays", o.ir_full_arrays, "with --emit-ir: print large arrays whole, not summarized");
  app.add_flag("--ir-no-locations", o.ir_no_locations, "with --emit-ir: leave out source locations");
  app.add_flag("--ir-canonical", o.ir_canonical,
               "with --emit-ir: for comparing scenes: entities grouped by kind, anonymous materials inside their "
               "shapes, matrices at float precision, no spellings");
  app.add_option("--diagnostics-format", diag_format, "text or json")->check(CLI::IsMember({"text", "json"}));
  app.add_flag("--time-passes", o.time_passes, "print the time of each phase and pass to stderr");
  app.add_flag("-q,--quiet", o.quiet, "print errors only");
  app.add_flag("-v,--verbose", o.verbose, "print notes too");
  app.add_option("-j,--threads", o.threads, "threads for formatting large arrays (default 2)");
  app.add_option("--mesh-format", o.mesh_format,
                 "keep: meshes as in the source; ply: inline triangle meshes to binary PLY files next to the output; "
                 "inline: PLY meshes into the scene text (pbrt and LuxRender)")
      ->check(CLI::IsMember({"keep", "ply", "inline"}));
  app.add_option("--materials", materials,
                 "nearest (default): a material the target has no exact equivalent for becomes the nearest one, "
                 "reported as approximated; exact: every such material is an error (each reported, nothing written)")
      ->check(CLI::IsMember({"nearest", "exact"}));
  app.add_option("--assets", o.assets,
                 "convert (default): files the target reads are referenced from the output's folder, those it cannot "
                 "read (or reads in another layout, like pbrt-v4's environment maps) are converted next to the output; "
                 "copy: as convert, and every other referenced file is copied next to the output; reference: every "
                 "reference stays as written, what would need converting is reported")
      ->check(CLI::IsMember({"reference", "convert", "copy"}));
  app.add_flag("--force", o.force, "write converted or copied files even into the input's own folder");
  app.add_option("--includes", o.includes,
                 "flatten: one output file (default); keep: each included file rewritten as its own file; split (--to lux): "
                 "LuxRender's .lxs + .lxm (textures, materials) + .lxo (lights, geometry)")
      ->check(CLI::IsMember({"flatten", "keep", "split"}));
  app.add_option("--ply-min-triangles", o.ply_min_triangles,
                 "with --mesh-format=ply: meshes with fewer triangles stay inline (default 64)");
  app.add_flag("--allow-outside", o.allow_outside,
               "read files the scene refers to outside the input's folder tree (by default they are not read: "
               "an Include there is an error, an image or mesh there is referenced but not converted or copied)");
  app.add_option("--digits", o.digits,
                 "significant digits of every number written (1-9; default: the shortest text that reads back "
                 "as the same float, the faithful end; fewer give a smaller file that reads back rounded)")
      ->check(CLI::Range(0, 17));
  app.add_option("--stream-window", o.stream_window,
                 "pbrt to pbrt or Mitsuba: convert the world in windows of N entities, never holding the "
                 "whole scene's meshes (default 4096; 0: read the whole scene first)");
  app.add_option("--define", defines, "-Dname=value: a Mitsuba scene parameter");
  app.footer(
      "Warnings: -W<group> / -Wno-<group> / -Werror / -Werror=<group>; groups: unsupported, approximated,\n"
      "unused-parameter, deprecated, invalid, assumption, redefinition, all.\n"
      "Exit codes: 0 ok, 1 errors in the input (or -Werror), 2 usage, 3 file I/O, 4 unsupported format.");
  try {
    // CLI11 wants a reversed vector of the arguments after the program name.
    std::vector<std::string> rev(rest.rbegin(), rest.rend() - 1);
    app.parse(rev);
  } catch (const CLI::CallForHelp& e) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::CallForVersion& e) {
    std::cout << "scenec " << SCENEC_VERSION << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::cerr << "scenec: error: " << e.what() << "\n(see scenec --help)\n";
    return kExitUsage;
  }
  if (!to.empty() && !parse_format(to, o.to, "target")) return kExitUsage;
  if (!from.empty() && !parse_format(from, o.from, "source")) return kExitUsage;
  if (app.count("--emit-ir")) {
    if (emit.empty()) emit = "text";
    if (emit != "text" && emit != "json") {
      std::cerr << fmt::format("scenec: error: --emit-ir={} (expected text or json)\n", emit);
      return kExitUsage;
    }
    o.emit_ir = emit;
  }
  o.diagnostics_json = diag_format == "json";
  if (app.count("--output") && o.output.empty()) {  // not standard output: that is `-o -` or no -o
    std::cerr << "scenec: error: -o needs a file name (- for standard output)\n";
    return kExitUsage;
  }
  if (o.output.size() > 1 && o.output.back() == '/') {  // it would be made a folder, then fail to be renamed into
    std::cerr << fmt::format("scenec: error: -o {} names a folder; give the scene's file name\n", o.output);
    return kExitUsage;
  }
  // `-` reads standard input, as compilers do: as a pipe (read once and kept), whose
  // relative references resolve against the working folder.
  if (o.input == "-") o.input = "/dev/stdin";
  for (auto& d : defines) {
    auto eq = d.find('=');
    if (eq == std::string::npos) {
      std::cerr << fmt::format("scenec: error: -D{} needs the form -Dname=value\n", d);
      return kExitUsage;
    }
    o.defines[d.substr(0, eq)] = d.substr(eq + 1);
  }
  if (o.lint && !o.to) {
    std::cerr << "scenec: error: --lint needs --to TARGET (what would the scene be checked against?)\n";
    return kExitUsage;
  }
  if (!o.lint && !o.emit_ir && !o.to) {
    // Infer the target from the output's extension where it says enough.
    auto ends = [&](std::string_view s) { return o.output.size() >= s.size() && o.output.ends_with(s); };
    if (ends(".pbrt")) o.to = Format::PbrtV4;
    else if (ends(".xml")) o.to = Format::Mitsuba3;
    else if (ends(".lxs")) o.to = Format::Lux;
    else {
      std::cerr << "scenec: error: no target: give --to (" << kFormats << ")\n";
      return kExitUsage;
    }
  }
  if (o.assets == "copy" && o.output.empty() && !o.lint && !o.emit_ir) {
    std::cerr << "scenec: error: --assets=copy needs -o: the files are copied next to the output\n";
    return kExitUsage;
  }
  if (o.includes == "split" && o.to != Format::Lux) {
    std::cerr << "scenec: error: --includes=split is LuxRender's .lxs/.lxm/.lxo layout: it needs --to lux\n";
    return kExitUsage;
  }
  if (o.includes != "flatten" && o.output.empty() && !o.lint && !o.emit_ir) {
    std::cerr << "scenec: error: --includes=keep needs -o: the included files go next to the output\n";
    return kExitUsage;
  }
  if (o.mesh_format == "inline" && (o.to == Format::Mitsuba || o.to == Format::Mitsuba06 || o.to == Format::Mitsuba3)) {
    std::cerr << "scenec: error: --mesh-format=inline: Mitsuba has no inline meshes\n";
    return kExitUsage;
  }
  if (o.mesh_format == "ply" && o.output.empty() && !o.lint) {
    std::cerr << "scenec: error: --mesh-format=ply needs -o: the PLY files go next to the output\n";
    return kExitUsage;
  }
  o.diag.exact_materials = materials == "exact";
  if (o.quiet) {
    for (auto g : {Group::Unsupported, Group::Approximated, Group::UnusedParameter, Group::Deprecated, Group::Assumption,
                   Group::Redefinition, Group::Io})
      o.diag.disabled.insert(g);
  }
  return std::nullopt;
}

}  // namespace scenec
