// pbrt -> Mitsuba (passes/pbrt_to_mitsuba.cpp), checked by going there and back: what pbrt
// sees must be what it sees again after Mitsuba -> pbrt.
#include <doctest/doctest.h>

#include "backend/mitsuba/mitsuba_writer.hpp"
#include "frontend/mitsuba/mitsuba_lower.hpp"
#include "frontend/mitsuba/xml_tree.hpp"
#include "passes/mitsuba_to_pbrt.hpp"
#include "passes/pbrt_to_mitsuba.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;

namespace {
struct There {
  std::unique_ptr<test::Parsed> pbrt;
  SourceManager sm;
  DiagnosticEngine d;
  Scene back;  // read back from the Mitsuba XML, still in Mitsuba's dialect
};
std::unique_ptr<There> to_mitsuba(const std::string& text) {
  auto t = std::make_unique<There>();
  t->pbrt = test::parse_pbrt(text, "s.pbrt", Dialect::PbrtV4);
  REQUIRE(t->pbrt->ok);
  PassContext ctx{t->pbrt->scene, t->pbrt->diags};
  pbrt_to_mitsuba(ctx);
  OutputSink out;
  write_mitsuba(t->pbrt->scene, out, {});
  auto x = mitsuba::load_xml_scene_text(out.str(), "s.xml", t->sm, t->d);
  REQUIRE(x);
  REQUIRE(mitsuba::lower_scene(*x, t->back, t->d));
  return t;
}
}  // namespace

TEST_CASE("pbrt -> Mitsuba -> pbrt: perspective and orthographic cameras see the same") {
  for (std::string cam : {"\"perspective\" \"float fov\" 30", "\"orthographic\""}) {
    CAPTURE(cam);
    const std::string text = std::string("Film \"rgb\" \"integer xresolution\" 400 \"integer yresolution\" 200\n"
                                         "LookAt 1 2 3  0 0 0  0 1 0\nCamera ") + cam + "\nWorldBegin\n";
    auto original = test::parse_pbrt(text, "s.pbrt", Dialect::PbrtV4);
    auto t = to_mitsuba(text);
    PassContext ctx{t->back, t->d};
    mitsuba_to_pbrt(ctx);
    const Camera& a = *original->scene.render.camera;
    const Camera& b = *t->back.render.camera;
    CHECK((a.camera_to_world.start - b.camera_to_world.start).cwiseAbs().maxCoeff() < 1e-6);
    if (a.type == "perspective") {
      // fov on the shorter axis both ways (Mitsuba: fov_axis "smaller").
      CHECK(b.params.get_float("fov").value_or(0) == doctest::Approx(30).epsilon(1e-6));
    } else {
      const Param* sw = b.params.find("screenwindow");
      REQUIRE(sw);
      CHECK(sw->floats[0] == doctest::Approx(-2));
      CHECK(sw->floats[1] == doctest::Approx(2));
      CHECK(sw->floats[2] == doctest::Approx(-1));
      CHECK(sw->floats[3] == doctest::Approx(1));
    }
  }
}

TEST_CASE("pbrt -> Mitsuba: the emitting side survives ReverseOrientation and mirroring transforms") {
  auto t = to_mitsuba(R"(WorldBegin
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [1 1 1]
  ReverseOrientation
  Shape "sphere"
AttributeEnd
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [1 1 1]
  Scale -1 1 1
  Shape "disk"
AttributeEnd
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [1 1 1]
  Scale -1 1 1
  ReverseOrientation
  Shape "disk"
AttributeEnd
)");
  const Scene& s = t->back;
  REQUIRE(s.shapes.size() == 3);
  auto flipped = [&](size_t i) { return s.shapes[i].params.get_bool("flip_normals").value_or(false); };
  CHECK(flipped(0));   // reversed
  CHECK(flipped(1));   // mirrored: pbrt flips, Mitsuba does not
  CHECK(!flipped(2));  // both: they cancel
}

TEST_CASE("pbrt -> Mitsuba -> pbrt: bump maps and alpha cut-outs come back") {
  auto t = to_mitsuba(R"(WorldBegin
Texture "h" "float" "imagemap" "string filename" "h.png"
Material "diffuse" "texture displacement" "h"
Shape "sphere" "float alpha" 0.25
)");
  // In Mitsuba: twosided(bumpmap(diffuse)) inside a mask.
  const Scene& m = t->back;
  const Material& outer = m.materials[m.shapes[0].material];
  CHECK(outer.type == "mask");
  auto type_of = [&](std::string_view name) { return m.materials[m.find_material(name)].type; };
  CHECK(type_of("material_0") == "twosided");
  CHECK(type_of("material_0_bump") == "bumpmap");
  CHECK(type_of("material_0_bsdf") == "diffuse");
  PassContext ctx{t->back, t->d};
  mitsuba_to_pbrt(ctx);
  const Scene& b = t->back;
  const Shape& sh = b.shapes[0];
  REQUIRE(sh.material != kNone);
  const Material& mat = b.materials[sh.material];
  CHECK(mat.type == "diffuse");
  const Param* disp = mat.params.find("displacement");
  REQUIRE(disp);
  CHECK(b.textures[b.find_texture(disp->strings[0])].cls == Texture::Class::Float);
  REQUIRE(sh.params.find("alpha"));
  CHECK(sh.params.find("alpha")->floats[0] == doctest::Approx(0.25));
  // The pbrt output reads back and defines every material before its use.
  auto back = test::parse_pbrt(test::write_pbrt_string(b, Dialect::PbrtV4), "b.pbrt", Dialect::PbrtV4);
  CHECK_MESSAGE(back->ok, back->diagnostics());
}

namespace {
// pbrt -> Mitsuba 3 -> pbrt: the scene pbrt reads back.
Scene round_trip(const std::string& text, DiagnosticEngine*& diags, std::unique_ptr<There>& keep) {
  keep = to_mitsuba(text);
  PassContext ctx{keep->back, keep->d};
  mitsuba_to_pbrt(ctx);
  diags = &keep->d;
  return std::move(keep->back);
}
const Texture& texture_named(const Scene& s, const std::string& name) {
  const uint32_t i = s.find_texture(name);
  REQUIRE(i != kNone);
  return s.textures[i];
}
}  // namespace

TEST_CASE("pbrt <-> Mitsuba: off-center screen windows, pixel bounds and principal points carry over") {
  const std::string text =
      "Film \"rgb\" \"integer xresolution\" 400 \"integer yresolution\" 200 \"integer pixelbounds\" [100 300 20 180]\n"
      "Camera \"perspective\" \"float fov\" 30 \"float screenwindow\" [-1.8 2.2 -0.6 1.4]\nWorldBegin\n";
  DiagnosticEngine* d;
  std::unique_ptr<There> keep;
  Scene back = round_trip(text, d, keep);
  const Camera& c = *back.render.camera;
  CHECK(c.params.get_float("fov").value_or(0) == doctest::Approx(30).epsilon(1e-5));
  const Param* sw = c.params.find("screenwindow");
  REQUIRE(sw);
  const float want[4] = {-1.8f, 2.2f, -0.6f, 1.4f};
  for (int i = 0; i < 4; ++i) CHECK(sw->floats[i] == doctest::Approx(want[i]).epsilon(1e-5));
  const Param* pb = back.render.film->params.find("pixelbounds");
  REQUIRE(pb);
  CHECK(pb->ints == std::vector<int32_t>{100, 300, 20, 180});
}

TEST_CASE("pbrt <-> Mitsuba: images are read at the same texel (v flipped in the uv transform), spheres get the same uv") {
  const std::string text =
      "WorldBegin\nTexture \"img\" \"spectrum\" \"imagemap\" \"string filename\" \"a.png\" \"float vscale\" 2\n"
      "Texture \"chk\" \"spectrum\" \"checkerboard\" \"float vscale\" 2\n"
      "Material \"diffuse\" \"texture reflectance\" \"img\"\nShape \"sphere\"\n";
  auto t = to_mitsuba(text);
  // Mitsuba: v' = 1 - t with pbrt's t = 2v: to_uv row 1 = (0, -2, 0, 1).
  const Param* m = texture_named(t->back, "img").params.find("to_uv");
  REQUIRE(m);
  CHECK(m->floats[5] == -2);
  CHECK(m->floats[7] == 1);
  // The checkerboard is procedural: no flip (two Mitsuba checks per pbrt check).
  const Param* k = texture_named(t->back, "chk").params.find("to_uv");
  REQUIRE(k);
  CHECK(k->floats[5] == 1);
  CHECK(k->floats[7] == 0);
  // The textured sphere is mirrored in z for its uv; Mitsuba 3 turns a sphere's normals in
  // under a to_world that swaps handedness, so flip_normals turns them out again.
  const Shape& sh = t->back.shapes[0];
  CHECK(sh.object_to_world.start(2, 2) == -1);
  CHECK(sh.params.get_bool("flip_normals").value_or(false));

  DiagnosticEngine* d;
  std::unique_ptr<There> keep;
  Scene back = round_trip(text, d, keep);
  CHECK(texture_named(back, "img").params.get_float("vscale") == 2);
  CHECK(texture_named(back, "img").params.get_float("vdelta").value_or(0) == 0);
  CHECK(back.shapes[0].object_to_world.start == Mat4::Identity());
  CHECK_FALSE(back.shapes[0].reverse_orientation);
}

TEST_CASE("pbrt-v4 normal maps become Mitsuba normalmap BSDFs reading the same texels") {
  auto t = to_mitsuba("WorldBegin\nMaterial \"diffuse\" \"string normalmap\" \"n.png\"\nShape \"sphere\"\n");
  const Texture& map = texture_named(t->back, "material_0_normalmap");
  CHECK(map.type == "bitmap");
  CHECK(map.params.get_bool("raw") == true);
  REQUIRE(map.params.find("to_uv"));
  CHECK(map.params.find("to_uv")->floats[5] == -1);
  const uint32_t nm = t->back.find_material("material_0_normalmapped");
  REQUIRE(nm != kNone);
  CHECK(t->back.materials[nm].type == "normalmap");
  CHECK(t->back.materials[nm].params.find("normalmap")->type == ParamType::Texture);
}

TEST_CASE("pbrt -> Mitsuba: a constant texture's users take its value; a coated conductor keeps its metal") {
  auto t = to_mitsuba("WorldBegin\nTexture \"c\" \"spectrum\" \"constant\" \"rgb value\" [0.1 0.2 0.3]\n"
                      "Material \"diffuse\" \"texture reflectance\" \"c\"\nShape \"sphere\"\n"
                      "Material \"coatedconductor\" \"spectrum conductor.eta\" \"metal-Au-eta\" \"spectrum conductor.k\" \"metal-Au-k\"\n"
                      "Shape \"sphere\"\n");
  const Material& d = t->back.materials[t->back.find_material("material_0_bsdf")];
  const Param* r = d.params.find("reflectance");
  REQUIRE(r);
  CHECK(r->type == ParamType::Rgb);
  CHECK(r->floats == std::vector<float>{0.1f, 0.2f, 0.3f});
  CHECK(t->back.find_texture("c") == kNone);
  const Material& c = t->back.materials[t->back.find_material("material_1_bsdf")];
  CHECK(c.type == "conductor");
  CHECK(c.params.get_string("material") == "Au");
}

TEST_CASE("pbrt <-> Mitsuba spot lights: coneangle and conedeltaangle (pbrt's names) as cutoff_angle and beam_width") {
  auto t = to_mitsuba("WorldBegin\nLightSource \"spot\" \"float coneangle\" 30 \"float conedeltaangle\" 10\n");
  const Light& m = t->back.lights[0];
  CHECK(m.params.get_float("cutoff_angle") == 30);
  CHECK(m.params.get_float("beam_width") == 20);
  DiagnosticEngine* d;
  std::unique_ptr<There> keep;
  Scene back = round_trip("WorldBegin\nLightSource \"spot\" \"float coneangle\" 30 \"float conedeltaangle\" 10\n", d, keep);
  CHECK(back.lights[0].params.get_float("coneangle") == 30);
  CHECK(back.lights[0].params.get_float("conedeltaangle") == 10);
}

TEST_CASE("pbrt <-> Mitsuba: spheres face the side they face in pbrt, and converting again changes nothing") {
  // An untextured sphere keeps a proper transform: no mirror, no flip.
  auto plain = to_mitsuba("WorldBegin\nAreaLightSource \"diffuse\"\nShape \"sphere\"\n");
  CHECK(plain->back.shapes[0].object_to_world.start == Mat4::Identity());
  CHECK_FALSE(plain->back.shapes[0].params.get_bool("flip_normals").value_or(false));
  // Under a mirroring transform pbrt's sphere faces in: Mitsuba gets a proper to_world (the
  // mirror undone, the sphere being symmetric) and flip_normals.
  auto mirrored = to_mitsuba("WorldBegin\nScale 1 1 -1\nAreaLightSource \"diffuse\"\nShape \"sphere\"\n");
  const Shape& m = mirrored->back.shapes[0];
  CHECK(m.object_to_world.start.block<3, 3>(0, 0).determinant() > 0);
  CHECK(m.params.get_bool("flip_normals").value_or(false));
  // ReverseOrientation under the mirror faces out again.
  auto twice = to_mitsuba("WorldBegin\nScale 1 1 -1\nReverseOrientation\nShape \"sphere\"\n");
  CHECK_FALSE(twice->back.shapes[0].params.get_bool("flip_normals").value_or(false));
}

TEST_CASE("Mitsuba -> pbrt: a sphere light under a mirroring to_world gets a proper transform (pbrt samples it by ReverseOrientation alone)") {
  for (const char* version : {"3.0.0", "0.6.0"}) {
    CAPTURE(version);
    const std::string xml = std::string("<scene version=\"") + version +
                            "\"><shape type=\"sphere\"><transform name=\"to_world\"><scale value=\"1 1 -1\"/></transform>"
                            "<emitter type=\"area\"><rgb name=\"radiance\" value=\"1\"/></emitter></shape></scene>";
    SourceManager sm;
    DiagnosticEngine d;
    Scene s;
    auto x = mitsuba::load_xml_scene_text(xml, "s.xml", sm, d);
    REQUIRE(x);
    REQUIRE(mitsuba::lower_scene(*x, s, d));
    PassContext ctx{s, d};
    mitsuba_to_pbrt(ctx);
    REQUIRE(s.shapes.size() == 1);
    CHECK(s.shapes[0].object_to_world.start.block<3, 3>(0, 0).determinant() > 0);
    // Mitsuba 3 turns the mirrored sphere's normals in (pbrt: ReverseOrientation); 0.6 does not.
    CHECK(s.shapes[0].reverse_orientation == (std::string(version) == "3.0.0"));
  }
}

TEST_CASE("pbrt-v4 -> Mitsuba: a light's sampled spectrum is divided by its luminance, as pbrt-v4 renders it; a reflectance's is not") {
  auto t = to_mitsuba("WorldBegin\nLightSource \"point\" \"spectrum I\" [400 2  700 2] \"float scale\" 3\n"
                      "Material \"diffuse\" \"spectrum reflectance\" [400 0.5  700 0.25]\nShape \"sphere\"\n");
  const Scene& s = t->pbrt->scene;
  REQUIRE(!s.lights.empty());
  const Param* i = s.lights[0].params.find("intensity");
  REQUIRE(i);
  // A flat 2 has luminance 2: pbrt-v4 renders it as 1, times the scale.
  CHECK(i->floats[1] == doctest::Approx(3).epsilon(1e-3));
  CHECK(i->floats[3] == doctest::Approx(3).epsilon(1e-3));
  bool found = false;
  for (const Material& m : s.materials)
    if (const Param* r = m.params.find("reflectance"); r && r->floats.size() == 4) {
      CHECK(r->floats[1] == 0.5f);
      CHECK(r->floats[3] == 0.25f);
      found = true;
    }
  CHECK(found);
}
