// Mitsuba 0.6 <-> 3 (passes/mitsuba_version.cpp): the renaming rule both ways and the
// replacements whose numbers matter.
#include <doctest/doctest.h>

#include <cmath>

#include "backend/mitsuba/mitsuba_writer.hpp"
#include "frontend/mitsuba/mitsuba_lower.hpp"
#include "frontend/mitsuba/xml_tree.hpp"
#include "passes/mitsuba_plugins.hpp"
#include "passes/mitsuba_version.hpp"

using namespace scenec;

namespace {
struct Converted {
  SourceManager sm;
  DiagnosticEngine diags;
  Scene scene;
  std::string text;  // the diagnostics
};
std::unique_ptr<Converted> convert(const std::string& xml, Dialect to) {
  auto c = std::make_unique<Converted>();
  auto x = mitsuba::load_xml_scene_text(xml, "s.xml", c->sm, c->diags);
  REQUIRE(x);
  REQUIRE(mitsuba::lower_scene(*x, c->scene, c->diags));
  PassContext ctx{c->scene, c->diags};
  convert_mitsuba_version(ctx, to);
  check_mitsuba_plugins(c->scene, to, c->diags);
  c->text = c->diags.render_text(c->sm);
  return c;
}
const Param& param(const Plugin& p, std::string_view name) {
  const Param* q = p.params.find(name);
  REQUIRE_MESSAGE(q, "no parameter " << name);
  return *q;
}
}  // namespace

TEST_CASE("property names: camelCase <-> snake_case as Mitsuba 3's upgrade, acronyms both ways") {
  CHECK(mitsuba_snake_case("specularReflectance") == "specular_reflectance");
  CHECK(mitsuba_snake_case("toWorld") == "to_world");
  CHECK(mitsuba_snake_case("intIOR") == "int_ior");
  CHECK(mitsuba_snake_case("alphaU") == "alpha_u");
  CHECK(mitsuba_snake_case("luminanceAlpha") == "luminance_alpha");
  CHECK(mitsuba_snake_case("radius") == "radius");
  for (std::string_view camel : {"specularReflectance", "toWorld", "intIOR", "extIOR", "alphaU", "maxDepth", "fovAxis",
                                 "sampleCount", "radius", "toUV"})
    CHECK(mitsuba_camel_case(mitsuba_snake_case(camel)) == camel);
}

TEST_CASE("0.6 -> 3: Bitterli's fatal trio, phong, mixture weights, uv offsets, srgb, media") {
  auto c = convert(R"(<scene version="0.5.0">
    <integrator type="path"><boolean name="strictNormals" value="true"/><integer name="maxDepth" value="5"/></integrator>
    <sensor type="perspective"><sampler type="sobol"><integer name="sampleCount" value="16"/></sampler>
      <film type="ldrfilm"><integer name="width" value="64"/><boolean name="banner" value="false"/></film></sensor>
    <texture type="bitmap" id="t"><string name="filename" value="a.png"/>
      <float name="uscale" value="4"/><float name="uoffset" value="0.5"/></texture>
    <bsdf type="phong" id="p"><float name="exponent" value="98"/><srgb name="diffuseReflectance" value="0.5, 0.5, 0.5"/></bsdf>
    <bsdf type="mixturebsdf" id="m"><string name="weights" value="0.2 0.6"/><bsdf type="diffuse"/><bsdf type="conductor"/></bsdf>
    <medium type="homogeneous" id="f"><rgb name="sigmaA" value="1, 2, 3"/><rgb name="sigmaS" value="3, 2, 1"/></medium>
  </scene>)", Dialect::Mitsuba3);
  const Scene& s = c->scene;
  CHECK(s.dialect == Dialect::Mitsuba3);
  CHECK(s.render.integrator->params.find("strict_normals") == nullptr);
  CHECK(param(*s.render.integrator, "max_depth").ints[0] == 5);
  CHECK(s.render.sampler->type == "ldsampler");
  CHECK(param(*s.render.sampler, "sample_count").ints[0] == 16);
  CHECK(s.render.film->type == "hdrfilm");
  CHECK(s.render.film->params.find("banner") == nullptr);
  CHECK(c->text.find("\"banner\"") == std::string::npos);  // false is what Mitsuba 3 does: no message
  CHECK(c->text.find("no ldrfilm") != std::string::npos);
  // uv' = s uv + o: translate(o) . scale(s), not Mitsuba 3's scale(s) . translate(o).
  const Param& uv = param(s.textures[0], "to_uv");
  REQUIRE(uv.floats.size() == 16);
  CHECK(uv.floats[0] == 4);
  CHECK(uv.floats[3] == 0.5f);
  CHECK(uv.floats[5] == 1);
  const Material& phong = s.materials[s.find_material("p")];
  CHECK(phong.type == "roughplastic");
  CHECK(param(phong, "alpha").floats[0] == doctest::Approx(std::sqrt(2.0 / 100)).epsilon(1e-6));
  // srgb 0.5 decoded to linear: ((0.5 + 0.055) / 1.055)^2.4.
  CHECK(param(phong, "diffuse_reflectance").floats[0] == doctest::Approx(0.21404).epsilon(1e-4));
  CHECK(param(phong, "diffuse_reflectance").spelled_type.empty());
  const Material& mix = s.materials[s.find_material("m")];
  CHECK(mix.type == "blendbsdf");
  CHECK(param(mix, "weight").floats[0] == doctest::Approx(0.75));  // the second of two gets w
  CHECK(c->text.find("absorption lost") != std::string::npos);     // 0.2 + 0.6 < 1
  const Medium& f = s.media[0];
  // sigma_t (4, 4, 4): Mitsuba 3 reads an RGB sigma_t as at most 1, the peak goes to the scale.
  CHECK(param(f, "sigma_t").floats == std::vector<float>{1, 1, 1});
  CHECK(param(f, "scale").floats[0] == 4);
  CHECK(param(f, "albedo").floats[0] == doctest::Approx(0.75));
  CHECK(param(f, "albedo").floats[2] == doctest::Approx(0.25));
}

TEST_CASE("3 -> 0.6: blendbsdf, to_uv, raw, samplers; unknown plugins are reported") {
  auto c = convert(R"(<scene version="3.0.0">
    <sensor type="perspective"><sampler type="orthogonal"/></sensor>
    <texture type="checkerboard" id="c"><transform name="to_uv"><scale x="2" y="3"/><translate x="0.25"/></transform></texture>
    <texture type="bitmap" id="b"><string name="filename" value="a.exr"/><boolean name="raw" value="true"/></texture>
    <bsdf type="blendbsdf" id="m"><float name="weight" value="0.25"/><bsdf type="diffuse"/><bsdf type="conductor"/></bsdf>
    <bsdf type="principled" id="p"/>
  </scene>)", Dialect::Mitsuba06);
  const Scene& s = c->scene;
  CHECK(s.render.sampler->type == "stratified");
  const Texture& chk = s.textures[0];
  CHECK(param(chk, "uscale").floats[0] == 2);
  CHECK(param(chk, "vscale").floats[0] == 3);
  CHECK(param(chk, "uoffset").floats[0] == 0.25f);
  CHECK(chk.params.find("toUV") == nullptr);
  CHECK(param(s.textures[1], "gamma").floats[0] == 1);
  const Material& mix = s.materials[s.find_material("m")];
  CHECK(mix.type == "mixturebsdf");
  CHECK(param(mix, "weights").strings[0] == "0.75, 0.25");
  CHECK(c->text.find("has no principled BSDF") != std::string::npos);
}

TEST_CASE("0.6 -> 3 -> 0.6 keeps what both versions have") {
  const std::string xml = R"(<scene version="0.6.0">
    <sensor type="perspective"><float name="fov" value="40"/><string name="fovAxis" value="y"/></sensor>
    <bsdf type="roughconductor" id="g"><string name="material" value="Au"/><float name="alphaU" value="0.1"/>
      <float name="alphaV" value="0.2"/></bsdf>
    <shape type="sphere"><float name="radius" value="2"/><ref id="g"/></shape>
  </scene>)";
  auto there = convert(xml, Dialect::Mitsuba3);
  OutputSink out;
  MitsubaWriteOptions o;
  o.target = Dialect::Mitsuba3;
  write_mitsuba(there->scene, out, o);
  auto back = convert(out.str(), Dialect::Mitsuba06);
  const Material& m = back->scene.materials[0];
  CHECK(m.type == "roughconductor");
  CHECK(param(m, "alphaU").floats[0] == doctest::Approx(0.1));
  CHECK(param(m, "alphaV").floats[0] == doctest::Approx(0.2));
  CHECK(param(*back->scene.render.camera, "fovAxis").strings[0] == "y");
  CHECK(back->text.empty());
}

TEST_CASE("0.6 -> 3: what else Mitsuba 3 refuses in real 0.x scenes (DESIGN.md's list)") {
  auto c = convert(R"(<scene version="0.5.0">
    <bsdf type="conductor" id="c"><rgb name="eta" value="2, 2, 2"/><rgb name="k" value="3, 3, 3"/><float name="extEta" value="1.5"/></bsdf>
    <bsdf type="roughdiffuse" id="r"><float name="alpha" value="0.3"/></bsdf>
    <bsdf type="diffuse" id="s"><spectrum name="reflectance" value="0.1 0.2 0.3 0.4"/></bsdf>
    <emitter type="sunsky"><float name="sunRadiusScale" value="18"/></emitter>
  </scene>)", Dialect::Mitsuba3);
  const Scene& s = c->scene;
  const Material& cond = s.materials[s.find_material("c")];
  CHECK(cond.params.find("ext_eta") == nullptr);
  CHECK(param(cond, "eta").floats[0] == doctest::Approx(2 / 1.5));
  CHECK(param(cond, "k").floats[0] == doctest::Approx(3 / 1.5));
  CHECK(s.materials[s.find_material("r")].type == "diffuse");
  const Param& spec = param(s.materials[s.find_material("s")], "reflectance");
  CHECK(spec.spelled_type == "wavelengths");
  REQUIRE(spec.floats.size() == 8);
  CHECK(spec.floats[0] == doctest::Approx(360 + 470 * 0.125));  // the first of 4 bins' center
  CHECK(spec.floats[1] == doctest::Approx(0.1));
  CHECK(s.lights[0].params.find("sun_radius_scale") == nullptr);
  CHECK(c->text.find("will refuse") == std::string::npos);
}

TEST_CASE("bump strength: 0.6's scale texture <-> Mitsuba 3's bumpmap scale") {
  auto up = convert(R"(<scene version="0.6.0"><bsdf type="bumpmap" id="b">
    <texture type="scale"><float name="scale" value="0.05"/><texture type="bitmap"><string name="filename" value="h.png"/></texture></texture>
    <bsdf type="diffuse"/></bsdf></scene>)", Dialect::Mitsuba3);
  const Material& b = up->scene.materials[up->scene.find_material("b")];
  CHECK(param(b, "scale").floats[0] == doctest::Approx(0.05));
  CHECK(up->text.find("scale texture") == std::string::npos);  // nothing lost, nothing refused
  CHECK(up->text.find("will refuse") == std::string::npos);
  for (const EntityRef& e : up->scene.order)
    if (e.kind == EntityRef::Kind::Texture) CHECK(up->scene.textures[e.index].type == "bitmap");

  auto down = convert(R"(<scene version="3.0.0"><texture type="bitmap" id="h"><string name="filename" value="h.png"/></texture>
    <bsdf type="bumpmap" id="b"><ref id="h"/><float name="scale" value="0.05"/><bsdf type="diffuse"/></bsdf></scene>)",
                      Dialect::Mitsuba06);
  const Material& d = down->scene.materials[down->scene.find_material("b")];
  CHECK_FALSE(d.params.find("scale"));
  const Texture& s = down->scene.textures[down->scene.find_texture("b_height")];
  CHECK(s.type == "scale");
  CHECK(param(s, "scale").floats[0] == doctest::Approx(0.05));
}

TEST_CASE("0.6 <-> 3: a sphere under a mirroring toWorld faces out in 0.6 and in in 3: flip_normals changes") {
  const char* six = "<scene version=\"0.6.0\"><shape type=\"sphere\"><transform name=\"toWorld\"><scale x=\"-1\"/></transform></shape></scene>";
  auto up = convert(six, Dialect::Mitsuba3);
  CHECK(up->scene.shapes[0].params.get_bool("flip_normals") == true);
  const char* three = "<scene version=\"3.0.0\"><shape type=\"sphere\"><transform name=\"to_world\"><scale x=\"-1\"/></transform>"
                      "<boolean name=\"flip_normals\" value=\"true\"/></shape></scene>";
  auto down = convert(three, Dialect::Mitsuba06);
  CHECK_FALSE(down->scene.shapes[0].params.get_bool("flipNormals").has_value());
  // A proper toWorld: nothing changes.
  auto plain = convert("<scene version=\"0.6.0\"><shape type=\"sphere\"/></scene>", Dialect::Mitsuba3);
  CHECK_FALSE(plain->scene.shapes[0].params.get_bool("flip_normals").has_value());
}
