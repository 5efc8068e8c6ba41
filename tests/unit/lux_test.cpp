// LuxRender 1.x: its grammar, the frontend's LuxRender directives and
// conventions, and LuxRender -> LuxRender lossless in the IR (also on every corpus scene).
#include <doctest/doctest.h>

#include <filesystem>

#include <numbers>
#include <tuple>

#include "backend/mitsuba/mitsuba_writer.hpp"
#include "backend/output_sink.hpp"
#include "frontend/mitsuba/mitsuba_lower.hpp"
#include "frontend/mitsuba/xml_tree.hpp"
#include "passes/check_pbrt_params.hpp"
#include "passes/lux_to_pbrt.hpp"
#include "passes/pbrt_to_lux.hpp"
#include "passes/mitsuba_version.hpp"
#include "passes/pbrt_pipeline.hpp"
#include "passes/pbrt_to_mitsuba.hpp"
#include "passes/photometry.hpp"
#include "passes/plan_ply_meshes.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;
using namespace scenec::test;
namespace fs = std::filesystem;

namespace {
std::unique_ptr<Parsed> lux(const std::string& text) { return parse_pbrt(text, "s.lxs", Dialect::Lux); }
// A pbrt-v3 scene through pbrt-to-lux alone.
std::unique_ptr<Parsed> pbrt_as_lux(const std::string& text) {
  auto p = parse_pbrt(text, "p.pbrt", Dialect::PbrtV3);
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  PassContext ctx{p->scene, p->diags};
  pbrt_to_lux(ctx);
  return p;
}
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
Camera "perspective"
WorldBegin
MakeNamedVolume "fog" "homogeneous" "color sigma_a" [0.1 0.1 0.1] "color sigma_s" [0.5 0.5 0.5]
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
  // LuxRender's camera sits in the exterior in effect at WorldEnd.
  CHECK(s.render.camera->medium == "fog");

  // Written back as LuxRender, read again: the same IR. LuxRender reads volumes only in
  // the world block, and the camera's at the end.
  const std::string text = write_pbrt_string(s, Dialect::Lux);
  CHECK(text.find("MakeNamedVolume \"fog\" \"homogeneous\"") > text.find("WorldBegin"));
  Scene vacuum_last = s;  // the last shape outside no volume: the camera's is set again at the end
  vacuum_last.shapes.back().outside_medium.clear();
  CHECK(write_pbrt_string(vacuum_last, Dialect::Lux).find("Exterior \"\"\nShape \"sphere\"\n    \"float radius\" [ 0.5 ]\nExterior \"fog\"\nWorldEnd") != std::string::npos);
  CHECK(text.find("LightGroup \"lamps\"") != std::string::npos);
  CHECK(text.find("PortalShape") != std::string::npos);
  CHECK(text.find("VolumeIntegrator \"single\"") != std::string::npos);
  auto back = lux(text);
  REQUIRE_MESSAGE(back->ok, back->diagnostics() << text);
  CHECK(ir_difference(comparable_ir(back->scene), comparable_ir(s)) == "");
  CHECK(back->scene.render.camera->medium == "fog");
}

TEST_CASE("LuxRender volumes and Exterior/Interior before WorldBegin are errors (LuxRender ignores them there)") {
  for (const char* d : {"MakeNamedVolume \"fog\" \"homogeneous\"", "Exterior \"\"", "Interior \"\""}) {
    auto l = lux(std::string(d) + "\nWorldBegin\nWorldEnd\n");
    CHECK_MESSAGE(!l->ok, d);
    CHECK(l->diagnostics().find("s.lxs:1:1: error: this directive belongs inside the world block") != std::string::npos);
  }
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

namespace {
std::unique_ptr<Parsed> lux_as_pbrt(const std::string& text) {
  auto l = lux(text);
  REQUIRE_MESSAGE(l->ok, l->diagnostics());
  PassContext ctx{l->scene, l->diags};
  lux_to_pbrt(ctx);
  return l;
}
std::unique_ptr<Parsed> lux_as_pbrt_file(const std::string& path) {
  auto l = parse_pbrt_file(path, Dialect::Lux);
  REQUIRE_MESSAGE(l->ok, l->diagnostics());
  PassContext ctx{l->scene, l->diags};
  lux_to_pbrt(ctx);
  return l;
}
}  // namespace

TEST_CASE("LuxRender -> pbrt: area light power and efficacy, power 0, point L as I, gain as scale") {
  auto l = lux_as_pbrt(R"(WorldBegin
AttributeBegin
  AreaLightSource "area" "color L" [1 1 1]
  Shape "sphere" "float radius" [2]
AttributeEnd
AttributeBegin
  AreaLightSource "area" "color L" [0.5 0.5 0.5] "float power" [0] "float gain" [3]
  Shape "sphere"
AttributeEnd
LightSource "point" "color L" [2 2 2] "float gain" [0.5]
WorldEnd
)");
  const Scene& s = l->scene;
  CHECK(s.dialect == Dialect::PbrtV3);
  // Default 100 W at 17 lm/W over the sphere's 16 pi: scale = 1700 / (16 pi * pi * 1).
  const AreaLight& a = s.area_lights[s.shapes[0].area_light];
  CHECK(a.type == "diffuse");
  CHECK(a.params.find("scale")->floats[0] == doctest::Approx(1700 / (16 * std::numbers::pi * std::numbers::pi)).epsilon(1e-5));
  // power 0: L as given, times gain.
  const AreaLight& b = s.area_lights[s.shapes[1].area_light];
  CHECK(b.params.find("L")->floats[0] == 0.5f);
  CHECK(b.params.find("scale")->floats[0] == 3);
  const Light& p = s.lights[0];
  CHECK(p.type == "point");
  CHECK(p.params.find("I")->floats[0] == 2);
  CHECK(p.params.find("scale")->floats[0] == 0.5f);
}

TEST_CASE("LuxRender -> pbrt: one area light on shapes of other areas is renormalized by each shape's own area") {
  // LuxRender makes one light per primitive and scales each by its own area.
  auto l = lux_as_pbrt(R"(WorldBegin
AttributeBegin
  AreaLightSource "area" "color L" [1 1 1]
  Shape "sphere" "float radius" [1]
  Shape "sphere" "float radius" [2]
  Shape "sphere" "float radius" [1]
AttributeEnd
AttributeBegin
  AreaLightSource "area" "color L" [1 1 1] "float power" [0]
  Shape "sphere" "float radius" [1]
  Shape "sphere" "float radius" [2]
AttributeEnd
WorldEnd
)");
  const Scene& s = l->scene;
  auto scale = [&](size_t shape) { return s.area_lights[s.shapes[shape].area_light].params.find("scale")->floats[0]; };
  const double pi2 = std::numbers::pi * std::numbers::pi;
  CHECK(scale(0) == doctest::Approx(1700 / (4 * pi2)).epsilon(1e-5));
  CHECK(scale(1) == doctest::Approx(1700 / (16 * pi2)).epsilon(1e-5));
  CHECK(s.shapes[2].area_light == s.shapes[0].area_light);  // the same area: the same light
  // Without power the light does not depend on the shape: one light.
  CHECK(s.shapes[3].area_light == s.shapes[4].area_light);
  CHECK(s.area_lights.size() == 3);
}

TEST_CASE("LuxRender -> pbrt: materials (matte's 0.9 default, roughness as alpha, mix weights, metals), the colored checker, the screen window") {
  auto l = lux_as_pbrt(R"(Camera "perspective" "float fov" [30] "float screenwindow" [-1 1 -0.5 0.5]
WorldBegin
Texture "c" "float" "checkerboard" "float tex1" [0] "float tex2" [1] "float uscale" [4]
Texture "colors" "color" "mix" "texture amount" "c" "color tex1" [1 0 0] "color tex2" [0 0 1]
MakeNamedMaterial "a" "string type" ["matte"]
MakeNamedMaterial "b" "string type" ["glossy"] "color Kd" "colors" "float uroughness" [0.2] "float vroughness" [0.2]
MakeNamedMaterial "m" "string type" ["mix"] "string namedmaterial1" ["a"] "string namedmaterial2" ["b"] "float amount" [0.25]
MakeNamedMaterial "g" "string type" ["metal"] "string name" ["gold"]
WorldEnd
)");
  const Scene& s = l->scene;
  CHECK(s.render.camera->params.find("screenwindow")->floats == std::vector<float>{-1, 1, -0.5f, 0.5f});
  const Material& a = s.materials[s.find_material("a")];
  CHECK(a.params.find("Kd")->floats == std::vector<float>{0.9f, 0.9f, 0.9f});
  const Material& b = s.materials[s.find_material("b")];
  CHECK(b.type == "substrate");
  CHECK(b.params.get_float("uroughness") == doctest::Approx(0.2));
  CHECK(b.params.get_bool("remaproughness") == false);
  CHECK(b.params.find("Kd")->type == ParamType::Texture);
  // LuxRender weighs namedmaterial2 by amount, pbrt-v3 namedmaterial1: swapped.
  const Material& m = s.materials[s.find_material("m")];
  CHECK(m.params.get_string("namedmaterial1") == "b");
  CHECK(m.params.get_string("namedmaterial2") == "a");
  CHECK(m.params.get_float("amount") == 0.25f);
  const Material& g = s.materials[s.find_material("g")];
  CHECK(g.type == "metal");
  CHECK(g.params.find("eta")->floats[2] == doctest::Approx(1.508));
  // The colored checker: LuxRender's float checkerboard driving a colour mix becomes pbrt's
  // colour checkerboard, each cell the mix at the float checker's value there.
  const Texture& c = s.textures[s.find_texture("c")];
  CHECK(c.type == "checkerboard");
  CHECK(c.params.get_float("uscale") == 4);
  const Texture& colors = s.textures[s.find_texture("colors")];
  CHECK(colors.type == "checkerboard");
  CHECK(colors.cls == Texture::Class::Spectrum);
  // The float checker is 0 in its tex1 cells, where the mix gives its tex1 colour (red), and 1
  // in its tex2 cells, where the mix gives tex2 (blue).
  CHECK(colors.params.find("tex1")->floats == std::vector<float>{1, 0, 0});
  CHECK(colors.params.find("tex2")->floats == std::vector<float>{0, 0, 1});
  CHECK(colors.params.get_float("uscale") == 4);
}

TEST_CASE("shared corpus: every LuxRender scene converts to pbrt-v3, pbrt-v4, Mitsuba 0.6 and Mitsuba 3, and the output reads back") {
  const std::string root = shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus is absent: skipped");
    return;
  }
  size_t scenes = 0, outputs = 0;
  for (auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".lxs") continue;
    ++scenes;
    CAPTURE(e.path().string());
    for (Dialect target : {Dialect::PbrtV3, Dialect::PbrtV4, Dialect::Mitsuba06, Dialect::Mitsuba3}) {
      CAPTURE(dialect_name(target));
      auto p = parse_pbrt_file(e.path().string(), Dialect::Lux);
      REQUIRE(p->ok);
      PassManager pm;
      pm.add("check-lux-params", check_and_drop_unread_params);
      pm.add("lux-to-pbrt", [](PassContext& c) { lux_to_pbrt(c); });
      const bool mitsuba = target == Dialect::Mitsuba06 || target == Dialect::Mitsuba3;
      add_pbrt_conversion_passes(pm, Dialect::PbrtV3, mitsuba ? Dialect::PbrtV4 : target, !mitsuba);
      if (mitsuba) {
        pm.add("prepare", prepare_meshes_for_mitsuba);
        pm.add("ply", [](PassContext& c) { plan_ply_meshes(c, {"meshes", 0}); });
        pm.add("to-mitsuba", [](PassContext& c) { pbrt_to_mitsuba(c, true); });
        pm.add("version", [target](PassContext& c) { convert_mitsuba_version(c, target); });
      }
      PassContext ctx{p->scene, p->diags};
      PhaseTimer timer;
      pm.run(ctx, timer);
      REQUIRE(p->scene.dialect == target);
      const fs::path beside = e.path().parent_path() / "converted";
      bool ok;
      std::string why;
      if (mitsuba) {
        OutputSink out;
        MitsubaWriteOptions o;
        o.target = target;
        write_mitsuba(p->scene, out, o);
        SourceManager sm;
        DiagnosticEngine d;
        Scene back;
        auto x = mitsuba::load_xml_scene_text(out.str(), beside.string() + ".xml", sm, d);
        ok = x && mitsuba::lower_scene(*x, back, d);
        why = d.render_text(sm);
      } else {
        auto back = parse_pbrt(write_pbrt_string(p->scene, target), beside.string() + ".pbrt", target);
        ok = back->ok;
        why = back->diagnostics();
      }
      CHECK_MESSAGE(ok, why);
      outputs += ok;
    }
  }
  MESSAGE("LuxRender corpus: " << scenes << " scenes, " << outputs << " of " << 4 * scenes << " outputs read back");
  CHECK(outputs == 4 * scenes);
}

TEST_CASE("pbrt -> LuxRender: power 0 keeps L, I as L, scale as gain, the colour checker as a float one driving a mix, mix weights, defaults") {
  auto p = pbrt_as_lux(R"(WorldBegin
Texture "c" "spectrum" "checkerboard" "rgb tex1" [1 0 0] "rgb tex2" [0 0 1] "float uscale" [4]
MakeNamedMaterial "a" "string type" "matte"
MakeNamedMaterial "b" "string type" "glass" "float eta" 1.33
MakeNamedMaterial "m" "string type" "mix" "string namedmaterial1" "a" "string namedmaterial2" "b" "rgb amount" [0.25 0.25 0.25]
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [2 2 2] "rgb scale" [3 3 3]
  Shape "sphere"
AttributeEnd
LightSource "point" "rgb I" [5 5 5] "rgb scale" [1 0.5 0.5]
WorldEnd
)");
  const Scene& s = p->scene;
  CHECK(s.dialect == Dialect::Lux);
  const AreaLight& a = s.area_lights[0];
  CHECK(a.type == "area");
  CHECK(a.params.get_float("power") == 0);  // else LuxRender renormalizes it to 1700 lm
  CHECK(a.params.get_float("gain") == 3);
  const Light& l = s.lights[0];
  CHECK(l.params.find("L")->floats == std::vector<float>{5, 2.5f, 2.5f});  // a coloured scale goes into L
  CHECK_FALSE(l.params.find("gain"));
  CHECK(s.materials[s.find_material("a")].params.find("Kd")->floats[0] == 0.5f);  // pbrt's default written out
  CHECK(s.materials[s.find_material("b")].params.get_float("index") == doctest::Approx(1.33));
  const Material& m = s.materials[s.find_material("m")];
  CHECK(m.params.get_string("namedmaterial1") == "b");  // LuxRender weighs namedmaterial2 by amount
  CHECK(m.params.get_float("amount") == 0.25f);
  const Texture& c = s.textures[s.find_texture("c")];
  CHECK(c.type == "mix");
  const Texture& checks = s.textures[s.find_texture("c_checks")];
  CHECK(checks.cls == Texture::Class::Float);
  CHECK(checks.params.get_float("uscale") == 4);
  // Where the checker is 1 (pbrt's tex1 cells) the mix gives its tex2: pbrt's tex1 colour.
  CHECK(c.params.find("tex2")->floats == std::vector<float>{1, 0, 0});
  // Printed as LuxRender, the float checker comes before the mix that reads it.
  const std::string text = write_pbrt_string(s, Dialect::Lux);
  CHECK(text.find("c_checks") < text.find("\"mix\""));
  auto back = lux(text);
  CHECK_MESSAGE(back->ok, back->diagnostics());
}

TEST_CASE("pbrt -> LuxRender: plastic and uber Ks scale a Fresnel term, glossy's Ks is the reflectance; no specular part is matte") {
  auto p = pbrt_as_lux(R"(WorldBegin
MakeNamedMaterial "plastic" "string type" "plastic" "rgb Kd" [0.5 0.5 0.5] "rgb Ks" [0.5 0.25 1]
MakeNamedMaterial "uber" "string type" "uber" "rgb Ks" [1 1 1] "float index" 2 "rgb Kr" [0.3 0.3 0.3]
MakeNamedMaterial "flat" "string type" "uber" "rgb Kd" [0.6 0.6 0.6] "rgb Ks" [0 0 0] "float roughness" 0.3
MakeNamedMaterial "substrate" "string type" "substrate"
WorldEnd
)");
  const Scene& s = p->scene;
  auto material = [&](const char* n) -> const Material& { return s.materials[s.find_material(n)]; };
  // pbrt-v3's plastic: Ks x FresnelDielectric(1.5): 0.04 Ks at normal incidence.
  CHECK(material("plastic").type == "glossy");
  const auto& ks = material("plastic").params.find("Ks")->floats;
  REQUIRE(ks.size() == 3);
  CHECK(ks[0] == doctest::Approx(0.02));
  CHECK(ks[1] == doctest::Approx(0.01));
  CHECK(ks[2] == doctest::Approx(0.04));
  // uber with its own index: ((2-1)/(2+1))^2 = 1/9; its Kr layer is reported dropped.
  CHECK(material("uber").params.find("Ks")->floats[0] == doctest::Approx(1.0 / 9));
  CHECK(p->diagnostics().find("uber's \"Kr\"") != std::string::npos);
  // No specular part: the diffuse base alone, LuxRender's matte.
  CHECK(material("flat").type == "matte");
  CHECK(material("flat").params.find("Kd")->floats[0] == 0.6f);
  CHECK_FALSE(material("flat").params.find("uroughness"));
  // substrate's Ks is already Schlick's reflectance; its defaults are 0.5 (substrate.cpp).
  CHECK(material("substrate").params.find("Ks")->floats[0] == 0.5f);
  CHECK(material("substrate").params.find("Kd")->floats[0] == 0.5f);
}

TEST_CASE("pbrt -> LuxRender: a homogeneous medium keeps pbrt-v3's coloured defaults, folds scale in, reports a preset") {
  auto p = pbrt_as_lux(R"(WorldBegin
MakeNamedMedium "plain" "string type" "homogeneous"
MakeNamedMedium "scaled" "string type" "homogeneous" "rgb sigma_a" [1 2 3] "float scale" 2 "float g" 0.5
MakeNamedMedium "milk" "string type" "homogeneous" "string preset" "Wholemilk"
WorldEnd
)");
  const Scene& s = p->scene;
  // pbrt-v3's api.cpp MakeMedium: sigma_a (.0011, .0024, .014), sigma_s (2.55, 3.21, 3.77).
  CHECK(s.media[0].params.find("sigma_a")->floats == std::vector<float>{.0011f, .0024f, .014f});
  CHECK(s.media[0].params.find("sigma_s")->floats == std::vector<float>{2.55f, 3.21f, 3.77f});
  CHECK(s.media[1].params.find("sigma_a")->floats == std::vector<float>{2, 4, 6});
  CHECK(s.media[1].params.find("g")->floats == std::vector<float>{0.5f, 0.5f, 0.5f});
  CHECK(p->diagnostics().find("medium preset \"Wholemilk\" is not converted") != std::string::npos);
}

TEST_CASE("LuxRender -> pbrt: glass2 takes its index from its shapes' interior volume; metal2 from its fresnel texture") {
  auto l = lux_as_pbrt(R"(WorldBegin
MakeNamedVolume "water" "clear" "float fresnel" [1.33] "color absorption" [0 0 0]
Texture "au" "fresnel" "preset" "string name" ["gold"]
Texture "red" "fresnel" "fresnelcolor" "color Kr" [0.8 0.2 0.2]
MakeNamedMaterial "g2" "string type" ["glass2"]
MakeNamedMaterial "m1" "string type" ["metal2"] "texture fresnel" ["au"]
MakeNamedMaterial "m2" "string type" ["metal2"] "texture fresnel" ["red"]
NamedMaterial "g2"
Interior "water"
Shape "sphere"
WorldEnd
)");
  const Scene& s = l->scene;
  const Material& g = s.materials[s.find_material("g2")];
  CHECK(g.type == "glass");
  CHECK(g.params.get_float("index") == doctest::Approx(1.33));
  const Material& m1 = s.materials[s.find_material("m1")];
  CHECK(m1.type == "metal");
  CHECK(m1.params.find("eta")->floats[2] == doctest::Approx(1.508));  // LuxRender's gold at 450 nm
  const Material& m2 = s.materials[s.find_material("m2")];
  const float k = m2.params.find("k")->floats[0];
  CHECK(k * k / (4 + k * k) == doctest::Approx(0.8));  // the reflectance of eta 1, k at normal incidence
  CHECK(s.media[0].params.find("sigma_s")->floats[0] == 0);
}

TEST_CASE("oracle: Bitterli's LuxRender scenes converted to pbrt-v3 have the camera of his pbrt files") {
  const std::string root = shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus is absent: skipped");
    return;
  }
  const fs::path dir = fs::path(root) / "bitterli-pbr_scene_converter";
  double worst = 0;
  size_t pairs = 0;
  for (const char* scene : {"teapot", "veach-mis", "veach-bidir", "classroom"}) {
    CAPTURE(scene);
    const fs::path lxs = dir / "src" / (std::string(scene) + ".lxs"), pbrt = dir / "test_files" / "pbrt" / (std::string(scene) + ".pbrt");
    if (!fs::exists(lxs) || !fs::exists(pbrt)) continue;
    auto l = lux_as_pbrt_file(lxs.string());
    auto p = parse_pbrt_file(pbrt.string(), Dialect::PbrtV3);
    REQUIRE(p->ok);
    // World -> camera, entry by entry (his files print 6 significant digits).
    const Mat4 a = l->scene.render.camera->camera_to_world.start.inverse(), b = p->scene.render.camera->camera_to_world.start.inverse();
    const double err = (a - b).cwiseAbs().maxCoeff();
    CHECK(err < 1e-4);
    // The fov: LuxRender's, like pbrt's, spans the shorter image axis (DESIGN.md §3), so it
    // carries over as it is. His LuxRender files are not his pbrt files here: where the
    // image is wide, his exporter scaled the fov by H/W linearly (teapot: 35 x 9/16 =
    // 19.6875) instead of through the tangent (20.114 in his pbrt and Mitsuba files), so
    // they see 2 to 6 % less. Known difference: not ours.
    const float ours = l->scene.render.camera->params.float_or("fov", 90);
    auto raw = parse_pbrt_file(lxs.string(), Dialect::Lux);
    CHECK(ours == raw->scene.render.camera->params.float_or("fov", 90));
    const float his_pbrt = p->scene.render.camera->params.float_or("fov", 90);
    CHECK(std::abs(ours - his_pbrt) / his_pbrt < 0.07);
    worst = std::max(worst, err);
    ++pairs;
  }
  MESSAGE("[oracle] " << pairs << " Bitterli LuxRender/pbrt pairs: largest camera matrix error " << worst);
  CHECK(pairs == 4);
}

TEST_CASE("LuxRender's distant light: irradiance L gain / (2 pi (1 - cos theta)), theta 0 a cone of 2^-16 (measured in luxconsole)") {
  const double cone0 = 2 * std::numbers::pi * std::ldexp(1.0, -16);
  // pbrt -> LuxRender: the gain makes the irradiance pbrt's L (scale 2 kept in it).
  auto p = pbrt_as_lux("WorldBegin\nLightSource \"distant\" \"rgb L\" [1 1 1] \"float scale\" [2]\nWorldEnd\n");
  REQUIRE(p->scene.lights.size() == 1);
  CHECK(p->scene.lights[0].params.get_float("gain").value_or(0) == doctest::Approx(2 * cone0).epsilon(1e-6));
  // LuxRender -> pbrt: divided back; a cone of 2 degrees is its own 1 - cos, and approximated.
  auto l = lux_as_pbrt("WorldBegin\nLightSource \"distant\" \"color L\" [1 1 1]\n"
                       "LightSource \"distant\" \"color L\" [1 1 1] \"float theta\" [2]\nWorldEnd\n");
  REQUIRE(l->scene.lights.size() == 2);
  CHECK(l->scene.lights[0].params.find("scale")->floats[0] == doctest::Approx(1 / cone0).epsilon(1e-6));
  const double cone2 = 2 * std::numbers::pi * (1 - std::cos(2 * std::numbers::pi / 180));
  CHECK(l->scene.lights[1].params.find("scale")->floats[0] == doctest::Approx(1 / cone2).epsilon(1e-4));
  CHECK(l->diagnostics().find("a distant light of 2 degrees") != std::string::npos);
}

TEST_CASE("pbrt -> LuxRender: sampled spectra become irregulardata textures (lights' divided by 683 x 106.857), the infinite light's its colour") {
  auto p = pbrt_as_lux(
      "WorldBegin\n"
      "LightSource \"point\" \"spectrum I\" [400 1  700 2]\n"
      "LightSource \"infinite\" \"spectrum L\" [300 0.5  800 0.5]\n"
      "Material \"matte\" \"spectrum Kd\" [400 0.2  500 0.4  700 0.6]\n"
      "Shape \"sphere\"\n"
      "AttributeBegin\nAreaLightSource \"diffuse\" \"spectrum L\" [400 3  700 3]\nShape \"disk\"\nAttributeEnd\n"
      "Material \"matte\" \"spectrum Kd\" \"metal-Cu-eta\"\nShape \"sphere\"\nWorldEnd\n");
  const Scene& s = p->scene;
  auto texture_of = [&](const Plugin& e, const char* name) -> const Texture* {
    const Param* q = e.params.find(name);
    REQUIRE(q);
    REQUIRE(q->type == ParamType::Texture);
    const uint32_t t = s.find_texture(q->strings[0]);
    REQUIRE(t != kNone);
    return &s.textures[t];
  };
  const float k = 683.0f * 106.856895f;
  const Texture* point = texture_of(s.lights[0], "L");
  CHECK(point->type == "irregulardata");
  CHECK(point->params.find("wavelengths")->floats == std::vector<float>{400, 700});
  CHECK(point->params.find("data")->floats[1] == doctest::Approx(2 / k));
  // LuxRender's infinite light reads a colour only: the spectrum's, at its luminance (flat 0.5).
  const Param* inf = s.lights[1].params.find("L");
  REQUIRE(inf);
  CHECK(inf->type == ParamType::Rgb);
  CHECK(0.2126 * inf->floats[0] + 0.7152 * inf->floats[1] + 0.0722 * inf->floats[2] == doctest::Approx(0.5).epsilon(0.01));
  // A reflectance is a ratio: its values stay.
  const Texture* kd = texture_of(s.materials[0], "Kd");
  CHECK(kd->params.find("data")->floats == std::vector<float>{0.2f, 0.4f, 0.6f});
  CHECK(texture_of(s.area_lights[0], "L")->params.find("data")->floats[0] == doctest::Approx(3 / k));
  // Every texture is declared before what reads it.
  for (const EntityRef& e : s.order)
    if (e.kind == EntityRef::Kind::Light) {
      auto pos = [&](EntityRef::Kind kind, uint32_t i) {
        return std::find_if(s.order.begin(), s.order.end(), [&](const EntityRef& r) { return r.kind == kind && r.index == i; });
      };
      CHECK(pos(EntityRef::Kind::Texture, s.find_texture(point->name)) < pos(EntityRef::Kind::Light, 0));
      break;
    }
  // A named spectrum has no LuxRender form: dropped, and said.
  const Param* named = s.materials[1].params.find("Kd");
  CHECK((!named || named->type != ParamType::Spectrum));
  CHECK(p->diagnostics().find("spectrum \"Kd\" (\"metal-Cu-eta\") has no LuxRender form") != std::string::npos);
}

TEST_CASE("LuxRender mix by a float texture: pbrt-v3 gets a spectrum mix of black and white by it, pbrt-v4 the float texture itself") {
  const std::string text = "WorldBegin\nTexture \"f\" \"float\" \"checkerboard\"\n"
                           "MakeNamedMaterial \"a\" \"string type\" [\"matte\"]\nMakeNamedMaterial \"b\" \"string type\" [\"mirror\"]\n"
                           "MakeNamedMaterial \"m\" \"string type\" [\"mix\"] \"texture amount\" [\"f\"] "
                           "\"string namedmaterial1\" [\"a\"] \"string namedmaterial2\" [\"b\"]\nWorldEnd\n";
  auto l = lux(text);
  REQUIRE(l->ok);
  PassContext ctx{l->scene, l->diags};
  lux_to_pbrt(ctx);
  Scene& s = l->scene;
  const uint32_t m = s.find_material("m"), w = s.find_texture("f-spectrum");
  REQUIRE(m != kNone);
  REQUIRE(w != kNone);
  CHECK(s.textures[w].cls == Texture::Class::Spectrum);
  CHECK(s.textures[w].type == "mix");
  CHECK(s.textures[w].params.find("amount")->strings[0] == "f");
  CHECK(s.materials[m].params.find("amount")->strings[0] == "f-spectrum");
  const std::string v3 = write_pbrt_string(s, Dialect::PbrtV3);
  CHECK(v3.find("Texture \"f-spectrum\" \"spectrum\" \"mix\"") < v3.find("MakeNamedMaterial \"m\""));
  convert_pbrt(s, l->diags, Dialect::PbrtV4);
  CHECK(s.materials[s.find_material("m")].params.find("amount")->strings[0] == "f");
}

TEST_CASE("loopsubdiv levels: pbrt's 3 by default, LuxRender's nsubdivlevels 0 by default (then the plain mesh)") {
  auto p = pbrt_as_lux("WorldBegin\nShape \"loopsubdiv\" \"integer indices\" [0 1 2] \"point P\" [0 0 0 1 0 0 0 1 0]\nWorldEnd\n");
  REQUIRE(p->scene.shapes.size() == 1);
  CHECK(p->scene.shapes[0].params.get_int("nsubdivlevels") == 3);
  CHECK_FALSE(p->scene.shapes[0].params.has("levels"));
  for (auto [given, type, levels] : {std::tuple{"\"integer nlevels\" [2]", "loopsubdiv", 2}, std::tuple{"", "trianglemesh", 0}}) {
    auto l = lux(std::string("WorldBegin\nShape \"loopsubdiv\" \"integer triindices\" [0 1 2] \"point P\" [0 0 0 1 0 0 0 1 0] ") + given +
                 "\nWorldEnd\n");
    REQUIRE(l->ok);
    PassContext ctx{l->scene, l->diags};
    lux_to_pbrt(ctx);
    const Shape& sh = l->scene.shapes[0];
    CHECK(sh.type == type);
    CHECK(sh.params.has("indices"));
    if (levels > 0) CHECK(sh.params.get_int("levels") == levels);
  }
}

TEST_CASE("LuxRender -> pbrt: glass index and cauchyb given as constant float textures; a blackbody light in lumens") {
  auto l = lux_as_pbrt(R"(WorldBegin
Texture "n" "float" "constant" "float value" [1.33]
Texture "b" "float" "constant" "float value" [0.05]
Texture "hot" "color" "blackbody" "float temperature" [6500]
LightSource "point" "texture L" ["hot"] "float gain" [2]
Material "glass" "texture index" "n" "texture cauchyb" "b"
Shape "sphere"
)");
  REQUIRE(l->scene.materials.size() == 1);
  CHECK(l->scene.materials[0].params.float_or("index", 0) == doctest::Approx(1.33));
  CHECK(l->diags.render_text(l->sm).find("dispersion (cauchyb)") != std::string::npos);
  const Param* I = l->scene.lights[0].params.find("I");
  REQUIRE(I);
  CHECK(I->type == ParamType::Blackbody);
  // pbrt-v3's normalized blackbody times this scale has LuxRender's luminance of it.
  CHECK(I->floats[1] * normalized_blackbody_luminance(6500) == doctest::Approx(lux_blackbody_luminance(6500)).epsilon(1e-4));
  CHECK(l->diags.render_text(l->sm).find("has no pbrt equivalent") == std::string::npos);  // the texture is not reported
}

TEST_CASE("pbrt -> LuxRender: a camera in the world's medium gets a black sphere of that medium around it") {
  auto p = pbrt_as_lux(R"(MakeNamedMedium "fog" "string type" "homogeneous" "rgb sigma_a" [0.1 0.1 0.1] "rgb sigma_s" [0.4 0.3 0.4]
MediumInterface "" "fog"
Translate 0 0 -5
Camera "perspective"
Integrator "volpath"
WorldBegin
MediumInterface "" "fog"
Shape "sphere"
)");
  REQUIRE(p->scene.shapes.size() == 2);
  const Shape& s = p->scene.shapes[1];
  CHECK(s.type == "sphere");
  CHECK(s.inside_medium == "fog");
  CHECK(s.outside_medium.empty());
  CHECK(s.params.float_or("radius", 0) == doctest::Approx(40 / 0.4));  // the least sigma_t, green's
  CHECK(s.object_to_world.start(2, 3) == doctest::Approx(5));           // around the camera
  // A fog inside a shape with vacuum outside is not the world's: no sphere, reported.
  auto q = pbrt_as_lux(R"(MakeNamedMedium "fog" "string type" "homogeneous"
MediumInterface "" "fog"
Camera "perspective"
Integrator "volpath"
WorldBegin
MediumInterface "fog" ""
Shape "sphere" "float radius" [10]
)");
  CHECK(q->scene.shapes.size() == 1);
  CHECK(q->diags.render_text(q->sm).find("LuxRender gives rays that leave the scene no medium") != std::string::npos);
  // pbrt's path integrator renders no media: LuxRender gets none either.
  auto r = pbrt_as_lux(R"(MakeNamedMedium "fog" "string type" "homogeneous"
MediumInterface "" "fog"
Camera "perspective"
Integrator "path"
WorldBegin
MediumInterface "fog" ""
Shape "sphere" "float radius" [10]
)");
  CHECK(r->scene.shapes.size() == 1);
  CHECK(r->scene.shapes[0].inside_medium.empty());
  CHECK(!r->scene.render.volume_integrator);
}
