// What a renderer would see of a scene, for `scenec diff`: the camera's primary
// rays, every shape's world-space surface (bounds, area, centroid, emitting side), every
// emitter's placement and strength, environment-map orientation and each shape's material,
// all from a scene in pbrt-v4's vocabulary (the diff lowers both scenes there first).
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ir/scene.hpp"

namespace scenec {

struct CameraObservables {
  std::string type;
  Vec3 position = Vec3::Zero();
  std::optional<Vec3> position_end;  // an animated camera's position at the shutter's close
  // Primary ray directions (perspective) or origins (orthographic) at a 9×9 grid of image
  // points from the top-left to the bottom-right pixel centre region, row by row.
  std::vector<Vec3> rays;
  int width = 0, height = 0;
};

struct MaterialObservables {
  std::string type;  // pbrt-v4 material name ("" for the default diffuse)
  // Normalized numeric parameters: reflectances as rgb, roughness as microfacet alpha,
  // eta and k; named by their pbrt-v4 parameter.
  std::vector<std::pair<std::string, std::vector<double>>> values;
};

struct ShapeObservables {
  std::string type;  // as in the scene (a sphere, a trianglemesh...)
  SourceLoc loc;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // world bounds
  double area = 0;
  Vec3 centroid = Vec3::Zero();  // area-weighted
  std::optional<Vec3> centroid_end;  // animated: the centroid under the end transform
  // Area lights: the area-weighted mean of the emitting side's world normal (zero for a
  // two-sided emitter), the radiance luminance and the power L·A·π (×2 two-sided).
  bool emits = false;
  Vec3 emit_normal = Vec3::Zero();
  double radiance = 0, power = 0;
  // World-space vertices of a mesh (trianglemesh, plymesh, bilinearmesh) up to 200,000,
  // compared one by one when both scenes have the same count (meshes correspond).
  std::vector<Vec3> vertices;
  MaterialObservables material;
  bool exact = true;  // false: the surface was tessellated for the figures
};

struct LightObservables {
  std::string kind;  // point, spot, distant, infinite, infinite-map, goniometric, projection
  SourceLoc loc;
  Vec3 position = Vec3::Zero(), direction = Vec3::Zero();
  double strength = 0;  // radiance or intensity luminance × scale (0 when not RGB)
  // Environment maps: the world directions of pbrt's light-frame axes +x, +y, +z (the
  // directions of fixed texels in either map layout).
  std::array<Vec3, 3> axes{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};

struct SceneObservables {
  std::optional<CameraObservables> camera;
  std::vector<ShapeObservables> shapes;
  std::vector<LightObservables> lights;
  std::vector<std::string> skipped;  // what could not be measured (curves, a missing mesh file...)
};

// Reads a PLY mesh a shape references (positions and indices): the diff's frontend hook.
using MeshLoader = std::function<bool(const std::string& path, std::vector<float>& P, std::vector<int32_t>& indices,
                                      std::vector<float>& N, std::string& err)>;

// `scene` must be in pbrt-v4's vocabulary; `folder` resolves relative mesh names.
SceneObservables observe(const Scene& scene, const std::string& folder, const MeshLoader& load_mesh);

}  // namespace scenec
