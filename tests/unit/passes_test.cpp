// The v3 <-> v4 conversion passes and the parameter check.
#include <doctest/doctest.h>

#include <cmath>

#include "passes/check_pbrt_params.hpp"
#include "passes/inline_spectrum_files.hpp"
#include "passes/legalize_pbrt.hpp"
#include "passes/pbrt_downgrade.hpp"
#include "passes/pbrt_pipeline.hpp"
#include "passes/pbrt_upgrade.hpp"
#include "passes/photometry.hpp"
#include "passes/roughness.hpp"
#include "passes/sun_position.hpp"
#include "passes/v3_spectra_as_rgb.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;
using namespace scenec::test;

namespace {
std::unique_ptr<Parsed> upgraded(const std::string& text) {
  auto p = parse_pbrt(text, "u.pbrt", Dialect::PbrtV3);
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  convert_pbrt(p->scene, p->diags, Dialect::PbrtV4);
  return p;
}
}  // namespace

TEST_CASE("roughness maps of pbrt-v3 and pbrt-v4") {
  CHECK(pbrt_v3_roughness_to_alpha(0.1) == doctest::Approx(0.461758).epsilon(1e-5));
  CHECK(pbrt_v3_roughness_to_alpha(0) == pbrt_v3_roughness_to_alpha(1e-3));
  CHECK(pbrt_v4_roughness_to_alpha(0.25) == 0.5);
}

TEST_CASE("upgrade keeps the look of rough materials: alpha with remaproughness false") {
  auto p = upgraded("WorldBegin\nMaterial \"metal\" \"float roughness\" 0.3\nShape \"sphere\"\n"
                    "Material \"plastic\"\nShape \"sphere\"\n");
  auto& m0 = p->scene.materials[0];
  CHECK(m0.type == "conductor");
  CHECK(*m0.params.get_float("roughness") == doctest::Approx(pbrt_v3_roughness_to_alpha(0.3)));
  CHECK(m0.params.get_bool("remaproughness") == false);
  // plastic's default roughness 0.1 differs from coateddiffuse's 0: written out.
  auto& m1 = p->scene.materials[1];
  CHECK(m1.type == "coateddiffuse");
  CHECK(*m1.params.get_float("roughness") == doctest::Approx(0.461758).epsilon(1e-5));
}

TEST_CASE("upgrade follows pbrt --upgrade's renames") {
  auto p = upgraded(
      "Film \"image\" \"float scale\" 2 \"float maxsampleluminance\" 10\nPixelFilter \"gaussian\" \"float alpha\" 2\n"
      "Sampler \"lowdiscrepancy\"\nIntegrator \"directlighting\"\nWorldBegin\n"
      "MakeNamedMaterial \"a\" \"string type\" \"matte\" \"rgb Kd\" [.5 .5 .5]\n"
      "MakeNamedMaterial \"b\" \"string type\" \"glass\" \"float index\" 1.33\n"
      "MakeNamedMaterial \"m\" \"string type\" \"mix\" \"string namedmaterial1\" \"a\" \"string namedmaterial2\" \"b\" "
      "\"rgb amount\" [.2 .2 .2]\n"
      "Texture \"t\" \"color\" \"imagemap\" \"string filename\" \"x.png\" \"bool gamma\" \"true\"\n"
      "LightSource \"infinite\" \"string mapname\" \"sky.exr\" \"rgb L\" [2 2 2]\n"
      "AreaLightSource \"area\" \"blackbody L\" [5500 3]\nShape \"sphere\"\n");
  auto& s = p->scene;
  CHECK(s.render.film->type == "rgb");
  CHECK(s.render.film->params.get_float("iso") == 200.f);
  CHECK(s.render.film->params.get_float("maxcomponentvalue") == 10.f);
  CHECK(s.render.film->params.get_int("xresolution") == 640);  // v3's default written out
  CHECK(s.render.filter->params.get_float("sigma") == doctest::Approx(0.5));
  CHECK(s.render.filter->params.get_float("xradius") == 2.f);
  CHECK(s.render.sampler->type == "paddedsobol");
  CHECK(s.render.integrator->type == "path");
  CHECK(s.render.integrator->params.get_int("maxdepth") == 1);
  CHECK(s.materials[0].type == "diffuse");
  CHECK(s.materials[0].params.has("reflectance"));
  CHECK(s.materials[1].type == "dielectric");
  CHECK(s.materials[1].params.get_float("eta") == doctest::Approx(1.33));
  auto* mats = s.materials[2].params.find("materials");
  REQUIRE(mats);
  CHECK(mats->strings == std::vector<std::string>{"b", "a"});  // operand order swapped
  CHECK(s.materials[2].params.get_float("amount") == doctest::Approx(0.2));
  CHECK(s.textures[0].params.get_string("encoding") == "sRGB");
  CHECK(s.lights[0].params.get_string("filename") == "sky.exr");
  CHECK(s.lights[0].params.get_float("scale") == 2.f);
  CHECK_FALSE(s.lights[0].params.has("L"));
  CHECK(s.area_lights[0].type == "diffuse");
  CHECK(s.area_lights[0].params.find("L")->floats.size() == 1);
  CHECK(*s.area_lights[0].params.get_float("scale") == doctest::Approx(3 * normalized_blackbody_luminance(5500)).epsilon(1e-5));
}

TEST_CASE("upgrade replaces or reports the v3 plugins v4 dropped") {
  auto p = upgraded("Integrator \"whitted\"\nWorldBegin\nShape \"cone\"\nShape \"sphere\" \"rgb Kd\" [1 0 0]\n"
                    "Texture \"u\" \"color\" \"uv\"\n");
  auto& s = p->scene;
  CHECK(s.render.integrator->type == "path");
  REQUIRE(s.shapes.size() == 2);  // the cone is a mesh now, and said so
  CHECK(s.shapes[0].type == "trianglemesh");
  CHECK(p->diagnostics().find("pbrt-v4 has no \"cone\" shape: tessellated to a trianglemesh") != std::string::npos);
  // The shape's Kd override moved into a material of its own.
  CHECK(s.materials[s.shapes[1].material].type == "diffuse");
  CHECK(s.materials[s.shapes[1].material].params.has("reflectance"));
  CHECK(s.textures[0].type == "constant");
  CHECK(p->diagnostics().find("pbrt-v4 has no uv texture") != std::string::npos);
}

TEST_CASE("downgrade maps v4 materials and defaults to v3") {
  auto p = parse_pbrt("WorldBegin\nMaterial \"conductor\" \"float roughness\" 0.04\nShape \"sphere\"\n"
                      "Material \"coateddiffuse\" \"float eta\" 1.5\nShape \"sphere\"\n"
                      "MakeNamedMaterial \"a\" \"string type\" \"diffuse\"\nMakeNamedMaterial \"b\" \"string type\" \"diffuse\"\n"
                      "MakeNamedMaterial \"m\" \"string type\" \"mix\" \"string materials\" [\"a\" \"b\"]\n",
                      "d.pbrt", Dialect::PbrtV4);
  REQUIRE(p->ok);
  PassContext ctx{p->scene, p->diags};
  pbrt_downgrade(ctx);
  auto& s = p->scene;
  CHECK(s.render.film->params.get_int("xresolution") == 1280);
  CHECK(s.render.filter->type == "gaussian");
  CHECK(s.render.filter->params.get_float("xwidth") == 1.5f);
  CHECK(s.materials[0].type == "metal");
  CHECK(*s.materials[0].params.get_float("roughness") == doctest::Approx(0.2));
  CHECK(s.materials[0].params.get_bool("remaproughness") == false);
  CHECK(s.materials[1].type == "substrate");
  CHECK(s.materials[1].params.find("Ks")->floats[0] == doctest::Approx(0.04));
  CHECK(s.materials[4].params.get_string("namedmaterial1") == "b");
}

TEST_CASE("unused parameters are reported like pbrt-v4 does") {
  auto p = parse_pbrt("WorldBegin\nShape \"sphere\" \"float radius\" 1 \"float radus\" 2\n", "p.pbrt", Dialect::PbrtV4);
  PassContext ctx{p->scene, p->diags};
  check_pbrt_params(ctx);
  std::string t = p->diagnostics();
  CHECK(t.find("p.pbrt:2:33: warning: \"radus\": unused parameter (pbrt-v4 shape \"sphere\" does not read it) "
               "[-Wunused-parameter]") != std::string::npos);
  CHECK(t.find("\"radius\"") == std::string::npos);
}

TEST_CASE("light spectra keep their brightness across pbrt-v4's luminance normalization") {
  // A constant spectrum has luminance 1 by construction; a blackbody normalized to peak 1 less.
  CHECK(sampled_spectrum_luminance({300, 1, 900, 1}) == doctest::Approx(1));
  CHECK(sampled_spectrum_luminance({300, 2, 900, 2}) == doctest::Approx(2));
  double y6500 = normalized_blackbody_luminance(6500), y2000 = normalized_blackbody_luminance(2000);
  CHECK(y6500 > 0.7);
  CHECK(y6500 < 1);
  CHECK(y2000 < y6500);  // a 2000 K peak lies in the infrared
  auto p = upgraded("WorldBegin\nLightSource \"point\" \"blackbody I\" [6500 2]\n"
                    "LightSource \"point\" \"spectrum I\" [400 3 700 3]\n");
  CHECK(p->scene.lights[0].params.get_float("scale") == doctest::Approx(2 * y6500).epsilon(1e-5));
  CHECK(p->scene.lights[1].params.get_float("scale") == doctest::Approx(3).epsilon(1e-3));
  // And back: v4's blackbody becomes [T, 1/luminance] in v3.
  auto q = parse_pbrt("WorldBegin\nLightSource \"point\" \"blackbody I\" [6500]\n", "d.pbrt", Dialect::PbrtV4);
  convert_pbrt(q->scene, q->diags, Dialect::PbrtV3);
  CHECK(q->scene.lights[0].params.find("I")->floats[1] == doctest::Approx(1 / y6500).epsilon(1e-5));
}

TEST_CASE("pbrt-v4's exposure-time image scale is balanced across versions") {
  // v3 ignores the shutter's length; v4 multiplies the image by it (film.cpp imagingRatio).
  auto up = upgraded("Camera \"perspective\" \"float shutteropen\" 0 \"float shutterclose\" 0.25\n"
                     "Film \"image\" \"float scale\" 2\nWorldBegin\n");
  CHECK(*up->scene.render.film->params.get_float("iso") == doctest::Approx(800));  // 100 * 2 / 0.25
  auto plain = upgraded("Camera \"perspective\"\nWorldBegin\n");
  CHECK_FALSE(plain->scene.render.film->params.get_float("iso"));

  auto p = parse_pbrt("Camera \"perspective\" \"float shutteropen\" 0.5 \"float shutterclose\" 1\n"
                      "Film \"rgb\" \"float iso\" 400\nWorldBegin\n", "d.pbrt", Dialect::PbrtV4);
  REQUIRE(p->ok);
  PassContext ctx{p->scene, p->diags};
  pbrt_downgrade(ctx);
  CHECK(*p->scene.render.film->params.get_float("scale") == doctest::Approx(2));  // 400 / 100 * 0.5
  CHECK_FALSE(p->scene.render.film->params.get_float("iso"));
}

TEST_CASE("sun position (PSA): the solstice noon at Greenwich, a morning, and each Mitsuba frame") {
  constexpr double kDeg = 180 / 3.14159265358979323846;
  SunTime g;
  g.latitude = 51.4769, g.longitude = 0, g.timezone = 0, g.year = 2010, g.month = 6, g.day = 21, g.hour = 12;
  SunAngles noon = sun_angles(g);
  // Elevation at the June solstice noon: 90 - latitude + 23.44 = 61.96 degrees, in the south.
  CHECK(90 - noon.zenith * kDeg == doctest::Approx(61.96).epsilon(0.002));
  CHECK(noon.azimuth * kDeg == doctest::Approx(180).epsilon(0.01));
  g.hour = 6;
  SunAngles morning = sun_angles(g);
  CHECK(morning.azimuth * kDeg > 60);
  CHECK(morning.azimuth * kDeg < 90);  // east-north-east
  // The frames: south (azimuth pi) at 60 degrees from the zenith.
  SunAngles south{60 / kDeg, 180 / kDeg};
  Eigen::Vector3d v06 = sun_direction_local(south, false), v3 = sun_direction_local(south, true);
  CHECK(v06.y() == doctest::Approx(0.5));  // 0.6: +y up, south +z
  CHECK(v06.z() == doctest::Approx(std::sqrt(0.75)));
  CHECK(v3.z() == doctest::Approx(0.5));  // 3: +z up, south +x
  CHECK(v3.x() == doctest::Approx(std::sqrt(0.75)));
}

TEST_CASE("a light's blackbody as RGB: luminance 1, white near 6500 K, red when cooler; pbrt-v4's power factor") {
  for (double T : {2000.0, 4000.0, 6500.0, 10000.0}) {
    CAPTURE(T);
    const auto c = blackbody_rgb(T);
    CHECK(0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2] == doctest::Approx(1).epsilon(1e-3));  // the matrices' rounding
  }
  const auto d65 = blackbody_rgb(6500), warm = blackbody_rgb(2000);
  CHECK(std::abs(d65[0] - 1) < 0.06);
  CHECK(std::abs(d65[2] - 1) < 0.06);
  CHECK(warm[0] > warm[1]);
  CHECK(warm[1] > warm[2]);
  Light point;
  point.type = "point";
  point.params.add(ParamList::make_float("power", {100}));
  CHECK(pbrt_v4_power_factor(point).value() == doctest::Approx(100 / (4 * 3.14159265358979)));
  Light spot;
  spot.type = "spot";
  spot.params.add(ParamList::make_float("power", {10}));
  spot.params.add(ParamList::make_float("coneangle", {30}));
  spot.params.add(ParamList::make_float("conedeltaangle", {0}));
  // A hard-edged cone: k_e is its solid angle, 2 pi (1 - cos 30 degrees).
  CHECK(pbrt_v4_power_factor(spot).value() == doctest::Approx(10 / (2 * 3.14159265358979 * (1 - std::cos(3.14159265358979 / 6)))));
  Light distant;
  distant.type = "distant";
  distant.params.add(ParamList::make_float("power", {10}));
  CHECK_FALSE(pbrt_v4_power_factor(distant).has_value());
}

TEST_CASE("pbrt-v3 -> v4: a gray spectrum windy or wrinkled texture is a float one scaling white (pbrt-v4 has them as float only)") {
  auto p = test::parse_pbrt("WorldBegin\nTexture \"w\" \"spectrum\" \"wrinkled\" \"float roughness\" [0.7]\n"
                            "Material \"matte\" \"texture Kd\" \"w\"\nShape \"sphere\"\nWorldEnd\n",
                            "s.pbrt", Dialect::PbrtV3);
  REQUIRE(p->ok);
  PassContext ctx{p->scene, p->diags};
  pbrt_upgrade(ctx);
  const Scene& s = p->scene;
  const uint32_t w = s.find_texture("w"), f = s.find_texture("w-pattern");
  REQUIRE(w != kNone);
  REQUIRE(f != kNone);
  CHECK(s.textures[w].type == "scale");
  CHECK(s.textures[w].params.find("scale")->strings[0] == "w-pattern");
  CHECK(s.textures[f].cls == Texture::Class::Float);
  CHECK(s.textures[f].type == "wrinkled");
  CHECK(s.textures[f].params.get_float("roughness") == 0.7f);
  // The pattern is defined before the texture that uses it.
  auto position = [&](uint32_t texture) {
    for (size_t i = 0; i < s.order.size(); ++i)
      if (s.order[i].kind == EntityRef::Kind::Texture && s.order[i].index == texture) return i;
    return s.order.size();
  };
  CHECK(position(f) < position(w));
  CHECK(position(w) < s.order.size());
  CHECK(p->diagnostics().find("pbrt-v4 has no spectrum texture") == std::string::npos);
}

TEST_CASE("spectrum files: pbrt's numbers, comments skipped, pairs required; a sampled spectrum's sRGB colour keeps its luminance") {
  std::vector<float> v;
  std::string err;
  REQUIRE(parse_spectrum_file("# header\n400 0.5 # blue\n500\t0.75\r\n600,1e0\n", v, err));
  CHECK(v == std::vector<float>{400, 0.5f, 500, 0.75f, 600, 1});
  CHECK_FALSE(parse_spectrum_file("400 0.5 500\n", v, err));
  CHECK(err.find("3 numbers") != std::string::npos);
  CHECK_FALSE(parse_spectrum_file("400 x\n", v, err));
  CHECK(err.find("\"x\" is not a number") != std::string::npos);
  CHECK_FALSE(parse_spectrum_file("# nothing\n", v, err));
  for (const std::vector<float>& s : {std::vector<float>{400, 1, 700, 1}, std::vector<float>{400, 0.1f, 550, 2, 700, 0.3f}}) {
    const auto c = sampled_spectrum_rgb(s);
    CHECK(0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2] == doctest::Approx(sampled_spectrum_luminance(s)).epsilon(2e-3));
  }
  const auto red = sampled_spectrum_rgb({400, 0, 600, 0, 650, 1, 700, 1});
  CHECK(red[0] > 5 * red[2]);
}

TEST_CASE("spectrum files are inlined for conversions; an unreadable one is reported and kept") {
  auto p = test::parse_pbrt("WorldBegin\nLightSource \"point\" \"spectrum I\" \"lamp.spd\"\n"
                            "LightSource \"point\" \"spectrum I\" \"missing.spd\"\n"
                            "Material \"conductor\" \"spectrum eta\" \"metal-Cu-eta\"\nShape \"sphere\"\n",
                            "s.pbrt", Dialect::PbrtV4);
  REQUIRE(p->ok);
  PassContext ctx{p->scene, p->diags};
  inline_spectrum_files(ctx, "/scenes", [](const std::string& path, std::string& text, std::string& err) {
    if (path != "/scenes/lamp.spd") return (err = "cannot open", false);
    text = "400 1\n700 2\n";
    return true;
  });
  const Scene& s = p->scene;
  CHECK(s.lights[0].params.find("I")->floats == std::vector<float>{400, 1, 700, 2});
  CHECK(s.lights[0].params.find("I")->strings.empty());
  CHECK(s.lights[1].params.find("I")->strings == std::vector<std::string>{"missing.spd"});
  CHECK(s.materials[0].params.find("eta")->strings == std::vector<std::string>{"metal-Cu-eta"});  // a named spectrum, not a file
  CHECK(p->diagnostics().find("spectrum file \"missing.spd\" cannot be read (cannot open)") != std::string::npos);
}

TEST_CASE("pbrt-v3's spectra as the colours it renders: a flat 0.5 is pinkish, an albedo above 1 stays a spectrum") {
  auto p = test::parse_pbrt("WorldBegin\nLightSource \"point\" \"spectrum I\" [ 360 2 830 2 ]\n"
                            "Material \"matte\" \"spectrum Kd\" [ 400 0.5 700 0.5 ]\nShape \"sphere\"\n"
                            "Material \"matte\" \"spectrum Kd\" [ 400 1 700 1 ]\nShape \"sphere\"\n"
                            "Material \"metal\" \"spectrum eta\" [ 400 1.5 700 1.5 ]\nShape \"sphere\"\n",
                            "s.pbrt", Dialect::PbrtV3);
  REQUIRE(p->ok);
  v3_spectra_as_rgb(p->scene, p->diags);
  const Param* I = p->scene.lights[0].params.find("I");
  REQUIRE(I);
  CHECK(I->type == ParamType::Rgb);
  // Equal energy against sRGB's D65 white: red above green above blue, luminance kept.
  CHECK(I->floats[0] > I->floats[1]);
  CHECK(I->floats[1] > I->floats[2]);
  CHECK(0.2126 * I->floats[0] + 0.7152 * I->floats[1] + 0.0722 * I->floats[2] == doctest::Approx(2).epsilon(5e-3));
  const Param* kd = p->scene.materials[0].params.find("Kd");
  CHECK(kd->type == ParamType::Rgb);
  CHECK(kd->floats[0] == doctest::Approx(0.5 * I->floats[0] / 2).epsilon(1e-4));
  const Param* white = p->scene.materials[1].params.find("Kd");
  CHECK(white->type == ParamType::Spectrum);  // (1.2, 0.95, 0.91): no target takes it as an albedo
  CHECK(p->diags.warning_count() == 1);
  CHECK(p->scene.materials[2].params.find("eta")->type == ParamType::Rgb);  // not an albedo: 1.8 in red is fine
}

TEST_CASE("LuxRender's blackbody light in lumens: as rendered, 64,584 times an RGB (1, 1, 1) light at 6500 K") {
  // Measured with luxconsole: a 6500 K blackbody point light against "color L" [1 1 1].
  CHECK(lux_blackbody_luminance(6500) == doctest::Approx(64584).epsilon(0.01));
  // Below about 4025 K the Wien peak lies past 720 nm: LuxRender divides by its value at 720
  // nm, pbrt-v3 by the true peak, so LuxRender's is the brighter relative to pbrt-v3's.
  const double hot = lux_blackbody_luminance(6500) / normalized_blackbody_luminance(6500);
  const double cool = lux_blackbody_luminance(3000) / normalized_blackbody_luminance(3000);
  CHECK(hot == doctest::Approx(kLuxIlluminantScale).epsilon(0.01));
  CHECK(cool > 1.2 * hot);
}
