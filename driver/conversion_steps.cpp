#include "driver/conversion_steps.hpp"

#include <fstream>
#include <iterator>

#include <memory>

#include <fmt/format.h>

#include "backend/mesh/ply_writer.hpp"
#include "frontend/image/image_reader.hpp"
#include "frontend/mesh/obj_reader.hpp"
#include "frontend/mesh/serialized_reader.hpp"
#include "passes/plugin_walk.hpp"
#include "passes/check_mesh_arrays.hpp"
#include "passes/check_pbrt_params.hpp"
#include "passes/legalize_pbrt.hpp"
#include "passes/check_mitsuba_params.hpp"
#include "passes/lux_to_pbrt.hpp"
#include "passes/inline_ply_meshes.hpp"
#include "passes/inline_spectrum_files.hpp"
#include "passes/mark_environment_maps.hpp"
#include "passes/plan_assets.hpp"
#include "passes/pbrt_to_lux.hpp"
#include "passes/mitsuba_to_pbrt.hpp"
#include "passes/mitsuba_plugins.hpp"
#include "passes/mitsuba_version.hpp"
#include "passes/pbrt_downgrade.hpp"
#include "passes/pbrt_pipeline.hpp"
#include "passes/plan_include_files.hpp"
#include "passes/plan_mitsuba_meshes.hpp"
#include "passes/pbrt_to_mitsuba.hpp"
#include "passes/plan_ply_meshes.hpp"
#include "passes/v3_spectra_as_rgb.hpp"

namespace scenec {
namespace fs = std::filesystem;

namespace {

// A mesh as read, moved into a mesh asset.
void move_into(PlyMesh& mesh, MeshAsset& m) {
  m.P = std::move(mesh.P);
  m.N = std::move(mesh.N);
  m.uv = std::move(mesh.uv);
  m.indices = std::move(mesh.indices);
}

// A PLY file read into a mesh asset, under the read policy.
ReadMesh ply_reader(const ReadPolicy& reads) {
  return [reads](const std::string& path, MeshAsset& m, std::string& err) {
    if (!reads.allows(path)) return (err = reads.refusal(path, path), false);
    PlyMesh mesh;
    if (!read_ply(path, mesh, err)) return false;
    move_into(mesh, m);
    return true;
  };
}

}  // namespace

void add_conversion_passes(PassManager& pm, const Options& o, bool mitsuba_in, Dialect source, SourceManager& sm,
                           const fs::path& input, const fs::path& out_path, PassStage stage,
                           const Glass2Indices* lux_glass2) {
  const bool writing = !o.lint && !o.emit_ir;
  // A streamed conversion's passes: pbrt to Mitsuba splits before "pbrt-to-mitsuba"; pbrt
  // to pbrt runs everything per window (and nothing after).
  const bool per_window = stage != PassStage::Merged;
  if (stage == PassStage::Merged && !merges_windows(o)) return;
  const Dialect input_dialect = source;
  // Nothing outside the input's folder tree is read unless --allow-outside.
  const ReadPolicy reads = read_policy(o, input);
  // The files the input names, before any pass renames one: none may be written over.
  if (writing && per_window) {
    AssetPlanOptions no;
    no.input_dir = folder_of(input);
    no.sources = &sm;
    no.per_file_folders = mitsuba_in;
    pm.add("note-referenced-files", [no](PassContext& c) { note_referenced_files(c, no); });
  }
  if (per_window) pm.add("note-input-dialect", [input_dialect](PassContext& c) { c.scene.read_from = input_dialect; });
  // How the source renderer reads its environment maps, before any pass renames them.
  if (o.to && !o.emit_ir && per_window) pm.add("mark-environment-maps", mark_environment_maps);
  // Inline meshes a renderer would reject (indices out of range...): errors, before anything.
  if (!mitsuba_in && per_window) pm.add("check-mesh-arrays", check_mesh_arrays);
  // PLY meshes inlined first, in the source's vocabulary (pbrt's and LuxRender's "plymesh").
  if (o.mesh_format == "inline" && mitsuba_in && per_window) {
    pm.add("inline-ply-meshes", [](PassContext& c) {
      c.diags.warning(Group::Unsupported, {}, "mesh-format",
                      "--mesh-format=inline: a Mitsuba scene's meshes are written as PLY files (inlining them is not done yet)");
    });
  } else if (o.mesh_format == "inline" && per_window) {
    pm.add("inline-ply-meshes", [dir = folder_of(input), reads](PassContext& c) {
      inline_ply_meshes(c, dir, ply_reader(reads));
    });
  }
  // pbrt's spectrum files as the values they hold, for every target (only pbrt reads the
  // files, and only beside the scene).
  if (o.to && per_window && (source == Dialect::PbrtV3 || source == Dialect::PbrtV4)) {
    pm.add("inline-spectrum-files", [dir = folder_of(input), reads](PassContext& c) {
      inline_spectrum_files(c, dir, [reads](const std::string& path, std::string& text, std::string& err) {
        if (!reads.allows(path)) return (err = reads.refusal(path, path), false);
        LoadResult r = load_file(path, uint64_t(64) << 20);
        if (!r.buffer) return (err = r.error, false);
        text = std::string(r.buffer->text());
        return true;
      });
    });
  }
  // pbrt-v3 renders every sampled spectrum as its RGB: the other targets get that colour.
  if (o.to && per_window && source == Dialect::PbrtV3 && o.to != Format::PbrtV3)
    pm.add("v3-spectra-as-rgb", [](PassContext& c) { v3_spectra_as_rgb(c.scene, c.diags); });
  // LuxRender to another format: first in pbrt-v3's vocabulary (LuxRender grew out of
  // pbrt), then on as a pbrt-v3 scene.
  if (source == Dialect::Lux && o.to && o.to != Format::Lux) {
    if (per_window) {
      pm.add("check-lux-params", check_and_drop_unread_params);
      pm.add("lux-to-pbrt", [lux_glass2](PassContext& c) { lux_to_pbrt(c, lux_glass2); });
    }
    source = Dialect::PbrtV3;
  }
  // pbrt and Mitsuba go to LuxRender through pbrt-v3 (LuxRender grew out of pbrt).
  const bool to_lux = o.to == Format::Lux && source != Dialect::Lux;
  const Dialect target = o.to == Format::PbrtV3 || to_lux ? Dialect::PbrtV3 : Dialect::PbrtV4;
  // A Mitsuba input: the properties its own renderer does not read, reported; when
  // converted to another version or format they are not converted (Mitsuba ignores them).
  if (mitsuba_in) {
    const bool same = is_mitsuba_target(o) ? mitsuba_target(o) == source : !o.to;
    const UnreadProperty what = same ? UnreadProperty::Keep : UnreadProperty::DropInput;
    pm.add("check-mitsuba-input-params", [source, what](PassContext& c) { check_mitsuba_params(c.scene, source, c.diags, what); });
  }
  // A Mitsuba output: what the conversion wrote that the target's plugins do not read.
  auto check_output = [&pm](Dialect t) {
    pm.add("check-mitsuba-plugins", [t](PassContext& c) { check_mitsuba_plugins(c.scene, t, c.diags); });
    pm.add("check-mitsuba-output-params", [t](PassContext& c) { check_mitsuba_params(c.scene, t, c.diags, UnreadProperty::DropOutput); });
  };
  if (source == Dialect::Lux) {
    // LuxRender written back as LuxRender: as read, checked against LuxRender's parameter
    // tables (conversions to and from it).
    pm.add("check-lux-params", check_pbrt_params);
  } else if (mitsuba_in && is_mitsuba_target(o)) {
    const Dialect t = mitsuba_target(o);
    if (source != t) {
      pm.add("mitsuba-version", [t](PassContext& c) { convert_mitsuba_version(c, t); });
      check_output(t);
    } else {
      pm.add("check-mitsuba-plugins", [t](PassContext& c) { check_mitsuba_plugins(c.scene, t, c.diags); });
    }
  } else if (is_mitsuba_target(o)) {
    // pbrt -> Mitsuba: in pbrt-v4's vocabulary first, meshes to PLY, then Mitsuba 3's.
    const Dialect t = mitsuba_target(o);
    if (per_window) {
      add_pbrt_conversion_passes(pm, source, Dialect::PbrtV4, /*legalize=*/false);
      // Mitsuba 3 reads PLY triangles only: a file with polygons becomes a mesh of triangles,
      // written by plan-ply-meshes below.
      if (writing)
        pm.add("triangulate-ply-for-mitsuba", [dir = folder_of(input), reads](PassContext& c) {
          inline_ply_meshes(
              c, dir,
              ply_reader(reads),
              [reads](const std::string& path, bool& wanted, std::string& err) {
                if (!reads.allows(path)) return (err = reads.refusal(path, path), false);
                return ply_has_polygons(path, wanted, err);
              });
        });
      pm.add("prepare-meshes-for-mitsuba", prepare_meshes_for_mitsuba);
      PlyPlanOptions po;
      po.folder = (o.output.empty() ? std::string("scene") : out_path.stem().string()) + "-meshes";
      po.min_triangles = 0;  // Mitsuba reads no inline meshes
      pm.add("plan-ply-meshes", [po, next = std::make_shared<size_t>(0)](PassContext& c) {
        *next = plan_ply_meshes(c, po, *next);
      });
    }
    if (stage == PassStage::Window) return;
    pm.add("pbrt-to-mitsuba", [v3 = source == Dialect::PbrtV3](PassContext& c) { pbrt_to_mitsuba(c, v3); });
    // A PLY file without normals: pbrt renders its faces flat, Mitsuba would smooth them.
    pm.add("ply-face-normals", [dir = folder_of(input), reads](PassContext& c) {
      auto fix = [&](Shape& sh) {
        if (sh.type != "ply" || sh.params.has("face_normals")) return;
        const auto f = sh.params.get_string("filename");
        if (!f) return;
        for (const MeshAsset& a : c.scene.mesh_assets)
          if (a.path == *f) return;  // written by us: pbrt-to-mitsuba knows its normals
        const fs::path p = fs::path(*f).is_absolute() ? fs::path(*f) : dir / *f;
        bool normals = true;
        std::string err;
        if (reads.allows(p) && ply_has_normals(p.string(), normals, err) && !normals)
          sh.params.add(ParamList::make_bool("face_normals", true, sh.loc));
      };
      for_each_shape(c.scene, fix);
    });
    if (t == Dialect::Mitsuba06) pm.add("mitsuba-version", [t](PassContext& c) { convert_mitsuba_version(c, t); });
    check_output(t);
  } else if (mitsuba_in) {
    if (o.to) {
      pm.add("mitsuba-to-pbrt", mitsuba_to_pbrt);
      const std::string folder = (o.output.empty() ? std::string("scene") : out_path.stem().string()) + "-meshes";
      pm.add("plan-mitsuba-meshes", [&sm, folder, reads](PassContext& c) {
        plan_mitsuba_meshes(c, sm, folder, [reads](const std::string& type, const std::string& path, int index, MeshAsset& m,
                                                    std::string& err) {
          if (!reads.allows(path)) return (err = reads.refusal(path, path), false);
          PlyMesh mesh;
          if (!(type == "obj"   ? read_obj(path, mesh, err)
                : type == "ply" ? read_ply(path, mesh, err)
                                : read_serialized(path, index, mesh, err)))
            return false;
          move_into(mesh, m);
          return true;
        }, [reads](const std::string& path, bool& normals, std::string& err) {
          return reads.allows(path) && ply_has_normals(path, normals, err);  // unknown: the file is kept
        });
      });
      if (target == Dialect::PbrtV3) pm.add("pbrt-downgrade", pbrt_downgrade);
      pm.add("legalize-pbrt", legalize_pbrt);
    }
  } else if (o.to) {
    if (per_window) add_pbrt_conversion_passes(pm, source, target);
  } else {
    pm.add("check-pbrt-params", check_pbrt_params);
  }
  auto plan_ply = [&] {
    if (!writing || o.mesh_format != "ply" || o.output.empty() || is_mitsuba_target(o)) return;
    PlyPlanOptions po;
    po.folder = out_path.stem().string() + "-meshes";
    po.min_triangles = o.ply_min_triangles;
    // One numbering for the whole conversion, however many windows it takes.
    pm.add("plan-ply-meshes", [po, next = std::make_shared<size_t>(0)](PassContext& c) {
      *next = plan_ply_meshes(c, po, *next);
    });
  };
  if (to_lux) {
    // Meshes to PLY before pbrt-to-lux, which makes LuxRender "mesh" shapes of the
    // trianglemeshes. Streamed, this runs per window.
    plan_ply();
    pm.add("pbrt-to-lux", pbrt_to_lux);
    pm.add("check-lux-output", check_and_drop_unread_params);  // nothing LuxRender does not read is written
  } else if (per_window) {
    plan_ply();
  }
  if (writing || (o.lint && o.to)) {
    // Last: the references are final, and the meshes the passes write are known.
    AssetPlanOptions ao;
    ao.mode = o.assets == "reference" ? AssetMode::Reference : o.assets == "copy" ? AssetMode::Copy : AssetMode::Convert;
    ao.input_dir = folder_of(input);
    ao.output_dir = folder_of(out_path);
    ao.source = input_dialect;
    ao.target = target_dialect(o, input_dialect);
    ao.to_stdout = o.output.empty();
    ao.lint = o.lint;
    ao.force = o.force;
    ao.sources = &sm;
    ao.per_file_folders = mitsuba_in;
    ao.image_info = read_image_info;
    ao.reads = reads;
    pm.add("plan-assets", [planner = std::make_shared<AssetPlanner>(std::move(ao))](PassContext& c) { planner->run(c); });
  }
  if (writing && o.includes == "keep")
    pm.add("plan-include-files", [&sm](PassContext& c) { plan_include_files(c.scene, sm); });
}

bool write_mesh_asset(const MeshAsset& m, const fs::path& out_dir, std::vector<std::unique_ptr<OutputSink>>& files,
                      std::string& err) {
  fs::path p = out_dir / m.path;
  auto sink = std::make_unique<OutputSink>();
  if (!sink->open(p.string(), err)) return (err = p.string() + ": " + err, false);
  write_ply(m, *sink);
  if (!sink->close(err)) return (err = p.string() + ": " + err, false);
  files.push_back(std::move(sink));
  return true;
}

bool write_mesh_assets(const Scene& scene, const fs::path& out_dir, std::vector<std::unique_ptr<OutputSink>>& files,
                       std::string& err) {
  for (const MeshAsset& m : scene.mesh_assets)
    if (!m.released && !write_mesh_asset(m, out_dir, files, err)) return false;  // released: written already
  return true;
}

fs::path folder_of(const fs::path& file) {
  fs::path dir = reference_folder(file.string());
  return dir.empty() ? fs::path(".") : dir;
}

Dialect target_dialect(const Options& o, Dialect source) {
  if (!o.to) return source;
  switch (*o.to) {
    case Format::PbrtV3: return Dialect::PbrtV3;
    case Format::Lux: return Dialect::Lux;
    case Format::Mitsuba06: return Dialect::Mitsuba06;
    case Format::Mitsuba:
    case Format::Mitsuba3: return Dialect::Mitsuba3;
    default: return Dialect::PbrtV4;
  }
}

ReadPolicy read_policy(const Options& o, const fs::path& input) {
  return o.allow_outside ? ReadPolicy::anywhere() : ReadPolicy::inside(folder_of(fs::absolute(input)));
}

bool merges_windows(const Options& o) { return is_mitsuba_target(o); }

bool is_mitsuba_target(const Options& o) {
  return o.to && (*o.to == Format::Mitsuba || *o.to == Format::Mitsuba06 || *o.to == Format::Mitsuba3);
}

Dialect mitsuba_target(const Options& o) { return o.to == Format::Mitsuba06 ? Dialect::Mitsuba06 : Dialect::Mitsuba3; }

bool writes_over_a_reference(const OutputSink& scene, const std::vector<std::unique_ptr<OutputSink>>& files,
                              const std::set<std::string>& referenced, std::string& err) {
  auto over = [&](const OutputSink& f) {
    if (f.path().empty() || f.path() == "-") return false;
    std::error_code ec;
    const fs::path real = fs::weakly_canonical(fs::absolute(f.path(), ec), ec);
    if (ec || !referenced.count(real.string())) return false;
    err = fmt::format("\"{}\" is a file the input refers to; refusing to write over it (give -o another name or folder)", f.path());
    return true;
  };
  if (over(scene)) return true;
  for (const auto& f : files)
    if (over(*f)) return true;
  return false;
}

bool is_an_input(const SourceManager& sm, const fs::path& p) {
  std::error_code ec;
  for (size_t i = 0; i < sm.size(); ++i)
    if (fs::equivalent(sm.entry(i).path, p, ec)) return true;
  return false;
}

PbrtWriteOptions pbrt_write_options(const Options& o, Dialect source_dialect) {
  PbrtWriteOptions wo;
  wo.target = o.to == Format::PbrtV3 ? Dialect::PbrtV3 : o.to == Format::Lux ? Dialect::Lux : Dialect::PbrtV4;
  wo.threads = o.threads;
  wo.digits = o.digits;
  wo.header_comment = fmt::format("{} scene, converted by scenec {} from {} ({}).", dialect_name(wo.target), SCENEC_VERSION,
                                  fs::path(o.input).filename().string(), dialect_name(source_dialect));
  return wo;
}

MitsubaWriteOptions mitsuba_write_options(const Options& o, Dialect source_dialect) {
  MitsubaWriteOptions mo;
  mo.target = mitsuba_target(o);
  mo.digits = o.digits;
  mo.header_comment = fmt::format("{} scene, converted by scenec {} from {} ({}).", dialect_name(mo.target), SCENEC_VERSION,
                                  fs::path(o.input).filename().string(), dialect_name(source_dialect));
  return mo;
}

}  // namespace scenec
