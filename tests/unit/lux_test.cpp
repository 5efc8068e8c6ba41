// LuxRender 1.x (issue #4, first part): its grammar, the frontend's LuxRender directives and
// conventions, and LuxRender -> LuxRender lossless in the IR (also on every corpus scene).
#include <doctest/doctest.h>

#include <filesystem>

#include "tests/support/test_support.hpp"

using namespace scenec;
using namespace scenec::test;
namespace fs = std::filesystem;

namespace {
std::unique_ptr<Parsed> lux(const std::string& text) { return parse_pbrt(text, "s.lxs", Dialect::Lux); }
}  // namespace

TEST_CASE("LuxRender LookAt is x-mirrored relative to pbrt's; Transform means the same") {
  auto l = lux("LookAt 1 2 3  0 0 0  0 0 1\nCamera \"perspective\"\nWorldBegin\nWorldEnd\n");
  auto p = parse_pbrt("Scale -1 1 1\nLookAt 1 2 3  0 0 0  0 0 1\nCamera \"perspective\"\nWorldBegin\nWorldEnd\n", "p.pbrt",
                      Dialect::PbrtV3);
  REQUIRE_MESSAGE(l->ok, l->diagnostics());
  REQUIRE(p->ok);
  CHECK(l->scene.dialect == Dialect::Lux);
  CHECK((l->scene.render.camera->camera_to_world.start - p->scene.render.camera->camera_to_world.start).cwiseAbs().maxCoeff() <
        1e-12);
  auto t = lux("Transform [1 0 0 0  0 1 0 0  0 0 1 0  1 2 3 1]\nCamera \"perspective\"\nWorldBegin\nWorldEnd\n");
  CHECK(t->scene.render.camera->camera_to_world.start(0, 3) == -1);  // the inverse of the world->camera CTM
}

TEST_CASE("LuxRender directives: volumes, Exterior/Interior, light groups, portals, motion, integrators, renderer") {
  auto l = lux(R"(Renderer "sampler"
SurfaceIntegrator "path" "integer maxdepth" [7]
VolumeIntegrator "single" "float stepsize" [0.5]
MakeNamedVolume "fog" "homogeneous" "color sigma_a" [0.1 0.1 0.1] "color sigma_s" [0.5 0.5 0.5]
WorldBegin
Exterior "fog"
LightGroup "sky"
LightSource "sun" "vector sundir" [0 0 1]
AttributeBegin
  LightGroup "lamps"
  AreaLightSource "area" "color L" [1 1 1] "float power" [0]
  Interior "fog"
  Shape "sphere"
AttributeEnd
PortalShape "trianglemesh" "integer indices" [0 1 2] "point P" [0 0 0 1 0 0 0 1 0]
MotionBegin [0 1]
  Transform [1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1]
  Transform [1 0 0 0  0 1 0 0  0 0 1 0  1 0 0 1]
MotionEnd
Shape "sphere" "float radius" [0.5]
WorldEnd
)");
  REQUIRE_MESSAGE(l->ok, l->diagnostics());
  const Scene& s = l->scene;
  CHECK(s.render.renderer->type == "sampler");
  CHECK(s.render.integrator->type == "path");
  CHECK(s.render.volume_integrator->type == "single");
  REQUIRE(s.media.size() == 1);
  CHECK(s.media[0].type == "homogeneous");
  CHECK(s.lights[0].group == "sky");
  CHECK(s.lights[0].medium == "fog");
  REQUIRE(s.shapes.size() == 3);
  CHECK(s.area_lights[s.shapes[0].area_light].group == "lamps");
  CHECK(s.shapes[0].inside_medium == "fog");
  CHECK(s.shapes[0].outside_medium == "fog");
  CHECK(s.shapes[1].portal);
  CHECK(s.shapes[1].inside_medium.empty());  // AttributeEnd restored it
  CHECK(s.shapes[2].object_to_world.animated());
  CHECK(s.shapes[2].object_to_world.end()(0, 3) == 1);
  CHECK(s.render.transform_times_given);

  // Written back as LuxRender, read again: the same IR.
  const std::string text = write_pbrt_string(s, Dialect::Lux);
  CHECK(text.find("MakeNamedVolume \"fog\" \"homogeneous\"") != std::string::npos);
  CHECK(text.find("LightGroup \"lamps\"") != std::string::npos);
  CHECK(text.find("PortalShape") != std::string::npos);
  CHECK(text.find("VolumeIntegrator \"single\"") != std::string::npos);
  auto back = lux(text);
  REQUIRE_MESSAGE(back->ok, back->diagnostics() << text);
  CHECK(ir_difference(comparable_ir(back->scene), comparable_ir(s)) == "");
}

TEST_CASE("LuxRender values: a bare name where a value goes is a texture; octal escapes; fresnel textures") {
  auto l = lux(R"(WorldBegin
Texture "wood" "color" "imagemap" "string filename" ["a\101b.png"]
Texture "n" "fresnel" "preset" "string name" ["gold"]
MakeNamedMaterial "m" "string type" ["matte"] "color Kd" "wood"
WorldEnd
)");
  REQUIRE_MESSAGE(l->ok, l->diagnostics());
  CHECK(l->scene.textures[0].params.get_string("filename") == "aAb.png");
  CHECK(l->scene.textures[1].cls == Texture::Class::Fresnel);
  const Param* kd = l->scene.materials[0].params.find("Kd");
  REQUIRE(kd);
  CHECK(kd->type == ParamType::Texture);
  CHECK(kd->strings[0] == "wood");
  // pbrt's grammar knows none of LuxRender's own directives.
  auto p = parse_pbrt("WorldBegin\nLightGroup \"x\"\nWorldEnd\n", "p.pbrt");
  CHECK_FALSE(p->ok);
}

TEST_CASE("shared corpus: every LuxRender scene parses and is a fixed point of LuxRender -> LuxRender") {
  const std::string root = shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus is absent: skipped");
    return;
  }
  size_t scenes = 0, same = 0;
  for (auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".lxs") continue;
    ++scenes;
    CAPTURE(e.path().string());
    auto a = parse_pbrt_file(e.path().string(), Dialect::Lux);
    REQUIRE_MESSAGE(a->ok, a->diagnostics());
    const std::string text = write_pbrt_string(a->scene, Dialect::Lux);
    // Read back from the scene's folder (its Includes are flattened, its files stay where they are).
    auto b = parse_pbrt(text, (e.path().parent_path() / "roundtrip.lxs").string(), Dialect::Lux);
    REQUIRE_MESSAGE(b->ok, b->diagnostics());
    const std::string diff = ir_difference(comparable_ir(a->scene), comparable_ir(b->scene));
    CHECK_MESSAGE(diff == "", diff);
    same += diff.empty() && write_pbrt_string(b->scene, Dialect::Lux) == text;
  }
  MESSAGE("LuxRender corpus: " << scenes << " scenes, " << same << " read back to the same IR and print the same bytes");
  CHECK(scenes >= 20);
  CHECK(same == scenes);
}
