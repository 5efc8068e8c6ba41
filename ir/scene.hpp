// The typed scene model every frontend lowers into and every backend prints from.
// Plugins (a camera, a shape, a material...) are a type name plus a typed parameter list
// in the vocabulary of `Scene::dialect`; normalization and legalization passes translate
// that vocabulary between formats. Transforms are resolved (no graphics state is left):
// each entity carries the transform the renderer would apply to it.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ir/chunked_vector.hpp"
#include "ir/image.hpp"
#include "ir/params.hpp"
#include "ir/source_loc.hpp"
#include "ir/transform.hpp"

namespace scenec {

enum class Dialect : uint8_t { PbrtV3, PbrtV4, Mitsuba06, Mitsuba3, Lux };
constexpr size_t kDialectCount = 5;
std::string_view dialect_name(Dialect d);

constexpr uint32_t kNone = UINT32_MAX;

// Anything built from a directive like `Shape "sphere" "float radius" 1`.
struct Plugin {
  std::string type;
  ParamList params;
  SourceLoc loc;  // of the directive keyword
  // Streaming conversion (frontend/pbrt/stream_window.hpp): defined in an earlier window
  // and printed there; present again only so that references to it resolve. Backends do
  // not print it again and version detection does not count it.
  bool carried = false;
};

struct Camera : Plugin {
  // pbrt's camera frame: +z forward, +y up, +x to the image right (DESIGN.md §2).
  AnimatedTransform camera_to_world;
  std::string medium;  // the medium the camera sits in ("" for none)
};

struct Texture : Plugin {
  enum class Class : uint8_t { Float, Spectrum, Fresnel } cls = Class::Spectrum;  // Fresnel: LuxRender's IOR textures
  std::string name;  // unique in the scene
  AnimatedTransform object_to_world;  // the CTM at definition (3D textures use it)
};

struct Material : Plugin {
  std::string name;  // unique in the scene; empty for an anonymous `Material`
  bool named() const { return !name.empty(); }
};

struct Medium : Plugin {
  std::string name;
  AnimatedTransform medium_to_world;
  // Mitsuba: the phase function nested in the medium (pbrt gives its "g" as a parameter).
  std::optional<Plugin> phase;
};

struct Light : Plugin {
  AnimatedTransform light_to_world;
  std::string medium;  // the outside medium at the light
  std::string group;   // LuxRender's LightGroup ("": the default group)
  // An environment map's image as the source renderer reads it, set before any
  // conversion (passes/mark_environment_maps): its layout, and what its values mean:
  // env_gamma 0 = the file's own encoding (8-bit values sRGB-decoded, floats linear);
  // g > 0 = every value raised to g (pbrt-v3 reads 8-bit maps raw: 1; LuxRender's "gamma").
  // The asset plan compares them with the target's.
  EnvMapping env_mapping = EnvMapping::None;
  float env_gamma = 0;
};

struct AreaLight : Plugin {
  std::string group;  // LuxRender's LightGroup
};

struct Shape : Plugin {
  AnimatedTransform object_to_world;
  uint32_t material = kNone;    // index into Scene::materials; kNone = the renderer's default
  uint32_t area_light = kNone;  // index into Scene::area_lights
  bool reverse_orientation = false;
  bool portal = false;  // LuxRender's PortalShape: an opening for the environment light, not a surface
  std::string inside_medium, outside_medium;
};

// A mesh a pass moved out of the scene text into a file of its own (binary PLY): the
// backend writes it next to the output, the shape refers to it by `path`.
struct MeshAsset {
  std::string path;  // relative to the output scene's folder
  std::vector<float> P, N, uv;
  std::vector<int32_t> indices;
  SourceLoc loc;  // of the shape it came from
  // Written out already (a streamed conversion writes each window's meshes at once and
  // frees their data, so that memory stays bounded by a window): the arrays are empty, and
  // whether the file has normals is remembered here.
  bool released = false;
  bool released_with_normals = false;
  bool has_normals() const { return released ? released_with_normals : !N.empty(); }
  void release() {
    released_with_normals = has_normals();
    released = true;
    // Moved-from, not `= {}`: assigning an empty list keeps the capacity.
    std::vector<float>().swap(P), std::vector<float>().swap(N), std::vector<float>().swap(uv);
    std::vector<int32_t>().swap(indices);
  }
};

// Keeping includes (--includes=keep): for every file read, where its entities are printed.
// Index = the source file id of SourceLoc; the main file has an empty path.
struct IncludeOutput {
  std::string path;                    // relative to the output scene's folder
  uint32_t parent = SourceLoc::kNoFile;  // the file that includes it
};

struct ObjectDef {
  std::string name;  // unique in the scene
  SourceLoc loc;
  std::vector<Shape> shapes;  // transforms are the CTMs at definition
  bool carried = false;       // as Plugin::carried; a carried object keeps no shapes
};

struct Instance {
  uint32_t object = kNone;
  AnimatedTransform instance_to_world;  // applied on top of the shapes' transforms
  SourceLoc loc;
};

// The declaration order of world entities: definitions come before their uses, and a
// backend that prints in this order keeps that property.
struct EntityRef {
  enum class Kind : uint8_t { Texture, Material, Medium, Light, Shape, Object, Instance } kind;
  uint32_t index;
};

struct RenderOptions {
  std::optional<Camera> camera;
  std::optional<Plugin> film, filter, sampler, integrator, accelerator;
  std::optional<Plugin> volume_integrator, renderer;  // LuxRender (its SurfaceIntegrator is `integrator`)
  // Mitsuba: the integrator nested in `integrator` (moment, aov and stokes render another one).
  std::optional<Plugin> inner_integrator;
  std::optional<std::string> color_space;
  SourceLoc color_space_loc;
  ParamList options;  // pbrt-v4 `Option` values
  double shutter_open = 0, shutter_close = 1;  // TransformTimes
  bool transform_times_given = false;
  SourceLoc transform_times_loc;
};

struct Scene {
  Dialect dialect = Dialect::PbrtV4;
  // The dialect the input was written in; `dialect` follows the conversion's steps. For
  // the passes whose mapping depends on the source renderer's behaviour, not on the words.
  Dialect read_from = Dialect::PbrtV4;
  // A streamed conversion's window number (0: the first window, or a whole scene). For a
  // pass that adds one entity for the whole scene: it does so in window 0 only.
  uint32_t window = 0;
  RenderOptions render;
  std::vector<Texture> textures;
  std::vector<Material> materials;
  std::vector<Medium> media;
  std::vector<Light> lights;
  std::vector<AreaLight> area_lights;
  ChunkedVector<Shape> shapes;  // the biggest list: elements never move as it grows
  std::vector<ObjectDef> objects;
  std::vector<Instance> instances;
  std::vector<EntityRef> order;
  std::vector<MeshAsset> mesh_assets;
  // Every file the input names (images, meshes, IES profiles), resolved as its renderer
  // resolves it, absolute and with links resolved: noted before any pass renames one, so
  // that no file of the output is written over one (passes/plan_assets).
  std::vector<std::string> referenced_files;
  // Files the scene references that the asset plan copies next to the output:
  // `from` as found, `to` relative to the output scene's folder (what the scene now says).
  struct AssetCopy {
    std::string from, to;
    SourceLoc loc;
  };
  std::vector<AssetCopy> asset_copies;
  // Image files the plan converts for the target: read `from`, decode its values
  // as the source renderer does (`gamma`, as Light::env_gamma), resample it from one layout
  // to the other when they differ, and write `format` at `to` (relative to the output's folder).
  struct AssetConversion {
    std::string from, to;
    ImageFormat format = ImageFormat::Unknown;
    EnvMapping from_mapping = EnvMapping::None, to_mapping = EnvMapping::None;
    float gamma = 0;  // < 0: keep the stored values (8-bit code values stay code values)
    SourceLoc loc;
  };
  std::vector<AssetConversion> asset_conversions;
  std::vector<IncludeOutput> include_outputs;  // empty: print one flattened file
  // Mitsuba's <path>: folders searched for relative file names before the referring
  // file's own folder, the latest first (absolute paths).
  std::vector<std::string> search_paths;
  bool world_seen = false;  // a WorldBegin was read (fragments have none)

  // Removes the shapes a pass emptied the type of (it could not express them), in the
  // world and in object definitions, keeping `order` consistent.
  void drop_untyped_shapes();

  uint32_t find_material(std::string_view name) const;
  uint32_t find_texture(std::string_view name) const;
  uint32_t find_object(std::string_view name) const;
  const Medium* find_medium(std::string_view name) const;
};

}  // namespace scenec
