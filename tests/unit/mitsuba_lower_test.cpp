// Mitsuba XML lowered into the IR: lossless, camera in the IR's
// frame. Bitterli's Cornell box exists in both formats: its camera must come out equal.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "backend/mitsuba/mitsuba_writer.hpp"
#include "frontend/mitsuba/mitsuba_lower.hpp"
#include "ir/ir_printer.hpp"
#include "passes/mitsuba_version.hpp"
#include "frontend/mesh/obj_reader.hpp"
#include "frontend/mesh/serialized_reader.hpp"
#include "passes/legalize_pbrt.hpp"
#include "passes/plan_mitsuba_meshes.hpp"
#include "passes/mitsuba_to_pbrt.hpp"
#include "ir/image.hpp"
#include "passes/pbrt_downgrade.hpp"
#include "passes/sun_position.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;
using namespace scenec::mitsuba;
namespace fs = std::filesystem;

namespace {
struct Lowered {
  SourceManager sm;
  DiagnosticEngine diags;
  Scene scene;
  bool ok = false;
};
std::unique_ptr<Lowered> lower_text(std::string xml) {
  auto l = std::make_unique<Lowered>();
  auto x = load_xml_scene_text(std::move(xml), "s.xml", l->sm, l->diags);
  l->ok = x && lower_scene(*x, l->scene, l->diags);
  return l;
}
// Lowered and converted by mitsuba_to_pbrt (it must lower).
std::unique_ptr<Lowered> lower_as_pbrt(std::string xml) {
  auto l = lower_text(std::move(xml));
  REQUIRE_MESSAGE(l->ok, l->diags.render_text(l->sm));
  PassContext ctx{l->scene, l->diags};
  mitsuba_to_pbrt(ctx);
  return l;
}
std::string write_mitsuba_string(const Scene& s, Dialect d) {
  OutputSink out;
  MitsubaWriteOptions o;
  o.target = d;
  write_mitsuba(s, out, o);
  return out.str();
}
// What a same-format round trip must keep: the canonical IR without locations, matrices
// at float precision (what the renderer reads).
std::string canonical(const Scene& s) {
  IrPrintOptions o;
  o.canonical = o.float_matrices = true;
  o.locations = false;
  return print_ir(s, nullptr, o);
}
}  // namespace

TEST_CASE("values: spectra, srgb, hex colors, blackbody, points; nested objects become entities") {
  auto l = lower_text(R"(<scene version="3.0.0">
  <emitter type="point">
    <spectrum name="intensity" value="400:0.1, 500:0.2"/>
    <point name="position" x="1" y="2" z="3"/>
  </emitter>
  <emitter type="constant"><blackbody name="radiance" temperature="5000K"/></emitter>
  <bsdf type="twosided" id="paint">
    <bsdf type="diffuse">
      <texture type="checkerboard" name="reflectance">
        <srgb name="color0" value="#ff0000"/>
      </texture>
    </bsdf>
  </bsdf>
  <shape type="sphere"><ref id="paint"/><boolean name="flip_normals" value="true"/></shape>
</scene>)");
  REQUIRE_MESSAGE(l->ok, l->diags.render_text(l->sm));
  auto& s = l->scene;
  CHECK(s.dialect == Dialect::Mitsuba3);
  CHECK(s.lights[0].params.find("intensity")->floats == std::vector<float>{400, 0.1f, 500, 0.2f});
  CHECK(s.lights[0].params.find("position")->floats == std::vector<float>{1, 2, 3});
  CHECK(s.lights[1].params.find("radiance")->floats == std::vector<float>{5000});
  REQUIRE(s.materials.size() == 2);
  CHECK(s.materials[1].name == "paint");
  CHECK(s.materials[1].params.get_string("bsdf") == s.materials[0].name);
  const Param* refl = s.materials[0].params.find("reflectance");
  REQUIRE(refl);
  CHECK(refl->type == ParamType::Texture);
  REQUIRE(s.textures.size() == 1);
  CHECK(s.textures[0].name == refl->strings[0]);
  const Param* c0 = s.textures[0].params.find("color0");
  CHECK(c0->spelled_type == "srgb");
  CHECK(c0->floats == std::vector<float>{1, 0, 0});
  CHECK(s.materials[s.shapes[0].material].name == "paint");
  CHECK(s.shapes[0].params.get_bool("flip_normals") == true);
}

TEST_CASE("bad values are located errors") {
  auto l = lower_text("<scene version=\"0.6.0\">\n<shape type=\"sphere\">\n  <float name=\"radius\" value=\"big\"/>\n</shape>\n</scene>");
  CHECK_FALSE(l->ok);
  CHECK(l->diags.render_text(l->sm).find("s.xml:3:3: error: <float name=\"radius\"> value \"big\" is not 1 number") !=
        std::string::npos);
}

TEST_CASE("Bitterli's Cornell box: the same camera, shapes, emitter from Mitsuba as from his pbrt file") {
  std::string root = scenec::test::shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus not found: skipped");
    return;
  }
  fs::path dir = fs::path(root) / "bitterli-pbr_scene_converter" / "test_files";
  Lowered l;
  auto x = load_xml_scene((dir / "mitsuba" / "cornell-box.xml").string(), l.sm, l.diags);
  REQUIRE(x);
  REQUIRE(lower_scene(*x, l.scene, l.diags));
  auto p = scenec::test::parse_pbrt_file((dir / "pbrt" / "cornell-box.pbrt").string(), Dialect::PbrtV3);
  REQUIRE(p->ok);
  Mat4 a = l.scene.render.camera->camera_to_world.start, b = p->scene.render.camera->camera_to_world.start;
  CHECK((a - b).cwiseAbs().maxCoeff() < 1e-4);
  CHECK(l.scene.shapes.size() == 8);
  const Shape& light = l.scene.shapes[7];
  REQUIRE(light.area_light != kNone);
  CHECK(l.scene.area_lights[light.area_light].params.find("radiance")->floats == std::vector<float>{17, 12, 4});
  CHECK(l.scene.materials[light.material].name == "Light");
  CHECK(l.scene.render.film->params.get_int("width") == 1024);
}

TEST_CASE("shared corpus: every Mitsuba scene lowers into the IR") {
  std::string root = scenec::test::shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus not found: skipped");
    return;
  }
  size_t n = 0, ok = 0, converted = 0, same = 0, other_version = 0;
  for (auto& e : fs::recursive_directory_iterator(root)) {
    std::string ps = e.path().generic_string();
    if (!e.is_regular_file() || e.path().extension() != ".xml" || ps.find("/include/") != std::string::npos ||
        ps.find("/fragments/") != std::string::npos)
      continue;
    Lowered l;
    XmlOptions o;
    // What these scenes expect on the command line (mitsuba-data docs, the ToF renderer).
    o.defines = {{"spp", "4"}, {"samples", "4"}, {"tMin", "0"}, {"tMax", "10"}, {"tRes", "0.1"}};
    auto x = load_xml_scene(e.path().string(), l.sm, l.diags, o);
    if (!x) {
      bool not_a_scene = l.diags.render_text(l.sm).find("not <scene>") != std::string::npos;
      if (!not_a_scene) FAIL_CHECK(ps << ": " << l.diags.render_text(l.sm));
      continue;
    }
    ++n;
    if (!lower_scene(*x, l.scene, l.diags, &l.sm)) {
      FAIL_CHECK(ps << ": " << l.diags.render_text(l.sm));
      continue;
    }
    ++ok;
    // Written back in its own version, it reads back to the same IR; in the other
    // version, it reads back.
    {
      std::string xml = write_mitsuba_string(l.scene, l.scene.dialect);
      auto back = lower_text(xml);
      CHECK_MESSAGE(back->ok, ps << " -> itself: " << back->diags.render_text(back->sm));
      if (back->ok && canonical(back->scene) == canonical(l.scene)) ++same;
      else if (back->ok) {
        std::string a = canonical(l.scene), b = canonical(back->scene);
        size_t i = 0;
        while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
        FAIL_CHECK(ps << ": round trip differs at: " << a.substr(i > 80 ? i - 80 : 0, 160) << "\n---\n"
                      << b.substr(i > 80 ? i - 80 : 0, 160));
      }
      Scene other = l.scene;
      DiagnosticEngine d;
      PassContext ctx{other, d};
      const Dialect to = l.scene.dialect == Dialect::Mitsuba3 ? Dialect::Mitsuba06 : Dialect::Mitsuba3;
      convert_mitsuba_version(ctx, to);
      auto converted_back = lower_text(write_mitsuba_string(other, to));
      CHECK_MESSAGE(converted_back->ok, ps << " -> " << dialect_name(to) << ": " << converted_back->diags.render_text(converted_back->sm));
      if (converted_back->ok) ++other_version;
    }
    // And on to pbrt-v4 and pbrt-v3: the output must parse.
    for (Dialect target : {Dialect::PbrtV4, Dialect::PbrtV3}) {
      Scene copy = l.scene;
      DiagnosticEngine d;
      PassContext ctx{copy, d};
      mitsuba_to_pbrt(ctx);
      // OBJ meshes: most are absent from the corpus (reported as errors; the shapes go).
      plan_mitsuba_meshes(ctx, l.sm, "meshes", [](const std::string& type, const std::string& path, int index, MeshAsset& m,
                                               std::string& err) {
        PlyMesh mesh;
        if (!(type == "obj" ? read_obj(path, mesh, err) : read_serialized(path, index, mesh, err))) return false;
        m.P = std::move(mesh.P);
        m.indices = std::move(mesh.indices);
        return true;
      });
      if (target == Dialect::PbrtV3) pbrt_downgrade(ctx);
      legalize_pbrt(ctx);
      auto back = scenec::test::parse_pbrt(scenec::test::write_pbrt_string(copy, target), ps + ".pbrt", target);
      CHECK_MESSAGE(back->ok, ps << " -> " << dialect_name(target) << ": " << back->diagnostics());
      if (back->ok) ++converted;
    }
  }
  MESSAGE(n << " Mitsuba scenes, " << ok << " lowered, " << same << " same-version round trips equal, " << other_version
             << " written in the other version and read back, " << converted << " conversions to pbrt re-parsed");
  CHECK(n > 100);
  CHECK(ok == n);
}

TEST_CASE("oracle: Bitterli's Cornell box converted Mitsuba -> pbrt-v3 matches his pbrt file") {
  std::string root = scenec::test::shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus not found: skipped");
    return;
  }
  fs::path dir = fs::path(root) / "bitterli-pbr_scene_converter" / "test_files";
  Lowered l;
  auto x = load_xml_scene((dir / "mitsuba" / "cornell-box.xml").string(), l.sm, l.diags);
  REQUIRE(x);
  REQUIRE(lower_scene(*x, l.scene, l.diags));
  PassContext ctx{l.scene, l.diags};
  mitsuba_to_pbrt(ctx);
  pbrt_downgrade(ctx);
  legalize_pbrt(ctx);
  // Through text and back, as a user would get it.
  auto ours = scenec::test::parse_pbrt(scenec::test::write_pbrt_string(l.scene, Dialect::PbrtV3), "ours.pbrt", Dialect::PbrtV3);
  auto his = scenec::test::parse_pbrt_file((dir / "pbrt" / "cornell-box.pbrt").string(), Dialect::PbrtV3);
  REQUIRE(ours->ok);
  REQUIRE(his->ok);
  const Scene &a = ours->scene, &b = his->scene;
  CHECK(*a.render.camera->params.get_float("fov") == doctest::Approx(*b.render.camera->params.get_float("fov")).epsilon(1e-6));
  CHECK((a.render.camera->camera_to_world.start - b.render.camera->camera_to_world.start).cwiseAbs().maxCoeff() < 1e-4);
  CHECK(a.render.integrator->params.get_int("maxdepth") == 64);  // his 65 keeps Mitsuba's count (DESIGN.md)
  REQUIRE(a.shapes.size() == b.shapes.size());
  double max_p = 0;
  for (size_t i = 0; i < a.shapes.size(); ++i) {
    CAPTURE(i);
    const auto& pa = a.shapes[i].params.find("P")->floats;
    const auto& pb = b.shapes[i].params.find("P")->floats;
    REQUIRE(pa.size() == pb.size());
    if (pa.size() == 12) {  // rectangles: the same vertices in the same order
      for (size_t k = 0; k < pa.size(); ++k) max_p = std::max(max_p, double(std::abs(pa[k] - pb[k])));
    } else {  // cubes: his vertex order differs; compare the bounds
      for (int c = 0; c < 3; ++c) {
        float lo_a = 1e9f, hi_a = -1e9f, lo_b = 1e9f, hi_b = -1e9f;
        for (size_t k = size_t(c); k < pa.size(); k += 3) lo_a = std::min(lo_a, pa[k]), hi_a = std::max(hi_a, pa[k]);
        for (size_t k = size_t(c); k < pb.size(); k += 3) lo_b = std::min(lo_b, pb[k]), hi_b = std::max(hi_b, pb[k]);
        max_p = std::max({max_p, double(std::abs(lo_a - lo_b)), double(std::abs(hi_a - hi_b))});
      }
    }
    const Material& ma = a.materials[a.shapes[i].material];
    const Material& mb = b.materials[b.shapes[i].material];
    CHECK(ma.type == mb.type);
    CHECK(ma.params.find("Kd")->floats == mb.params.find("Kd")->floats);
  }
  CHECK(max_p < 1e-5);
  const Shape& la = a.shapes.back();
  REQUIRE(la.area_light != kNone);
  CHECK(a.area_lights[la.area_light].params.find("L")->floats == std::vector<float>{17, 12, 4});
  MESSAGE("Cornell box: largest vertex difference " << max_p);
}

TEST_CASE("Mitsuba -> pbrt: fov axes, filters, conductors, checkerboard, and what is reported") {
  auto conv = [](const std::string& body, const char* film = "<film type=\"hdrfilm\"><integer name=\"width\" value=\"200\"/>"
                                                             "<integer name=\"height\" value=\"100\"/></film>") {
    auto l = lower_text(std::string("<scene version=\"3.0.0\">\n<sensor type=\"perspective\">") + film + body + "</sensor>\n</scene>");
    REQUIRE(l->ok);
    PassContext ctx{l->scene, l->diags};
    mitsuba_to_pbrt(ctx);
    return l;
  };
  auto fov = [&](const std::string& axis) {
    auto l = conv("<float name=\"fov\" value=\"60\"/><string name=\"fov_axis\" value=\"" + axis + "\"/>");
    return double(*l->scene.render.camera->params.get_float("fov"));
  };
  const double t = std::tan(30 * std::numbers::pi / 180), deg = 180 / std::numbers::pi;  // aspect 2
  CHECK(fov("x") == doctest::Approx(2 * std::atan(t / 2) * deg));
  CHECK(fov("y") == doctest::Approx(60));
  CHECK(fov("smaller") == doctest::Approx(60));
  CHECK(fov("larger") == doctest::Approx(2 * std::atan(t / 2) * deg));
  CHECK(fov("diagonal") == doctest::Approx(2 * std::atan(t / std::sqrt(5.0)) * deg));

  auto l = lower_as_pbrt(R"(<scene version="3.0.0">
  <bsdf type="conductor" id="mirror"><string name="material" value="none"/></bsdf>
  <bsdf type="roughconductor" id="gold"><string name="material" value="Au"/><float name="alpha" value="0.2"/></bsdf>
  <bsdf type="diffuse" id="checks">
    <texture type="checkerboard" name="reflectance"><float name="uscale" value="3"/>
      <rgb name="color0" value="0"/><rgb name="color1" value="1"/></texture>
  </bsdf>
  <shape type="obj"><string name="filename" value="x.obj"/></shape>
  <shape type="sphere"><float name="radius" value="2"/><ref id="gold"/><float name="bogus" value="1"/></shape>
</scene>)");
  auto& s = l->scene;
  CHECK(s.materials[0].type == "conductor");
  CHECK(s.materials[0].params.find("reflectance")->floats == std::vector<float>{1, 1, 1});
  CHECK(s.materials[1].params.get_string("eta") == "metal-Au-eta");
  CHECK(s.materials[1].params.get_float("uroughness") == 0.2f);
  CHECK(s.textures[0].params.get_float("uscale") == 6.f);  // 2 checks per unit in Mitsuba
  CHECK(s.textures[0].params.find("tex1")->floats == std::vector<float>{0, 0, 0});
  REQUIRE(s.shapes.size() == 2);
  CHECK(s.shapes[0].type == "obj");  // left for plan_mitsuba_meshes
  std::string t2 = l->diags.render_text(l->sm);
  CHECK(t2.find("\"bogus\" of shape \"sphere\" has no pbrt equivalent: dropped") != std::string::npos);
  CHECK(t2.find("beckmann alpha used as GGX alpha") != std::string::npos);
  CHECK(t2.find("black from behind") == std::string::npos);  // a closed sphere shows no back
  // A rectangle shows its back; a black diffuse (an emitter's) is black from both sides.
  auto r = lower_as_pbrt(R"(<scene version="3.0.0">
  <bsdf type="diffuse" id="black"><rgb name="reflectance" value="0"/></bsdf>
  <bsdf type="diffuse" id="grey"><rgb name="reflectance" value="0.5"/></bsdf>
  <shape type="rectangle"><ref id="black"/></shape>
  <shape type="rectangle"><ref id="grey"/></shape>
</scene>)");
  CHECK(r->diags.warning_count() == 1);
  CHECK(r->diags.render_text(r->sm).find(":5:3: warning: a Mitsuba BSDF not wrapped in twosided") != std::string::npos);
}

TEST_CASE("Mitsuba -> pbrt-v4 BSDFs: specular reflectance as a mix, mixtures, coats, masks, principled") {
  auto l = lower_as_pbrt(R"(<scene version="0.6.0">
    <bsdf type="conductor" id="dim"><string name="material" value="Au"/><float name="specularReflectance" value="0.4"/></bsdf>
    <bsdf type="mixturebsdf" id="mx"><string name="weights" value="0.3, 0.7"/>
      <bsdf type="diffuse" id="a"/><bsdf type="plastic" id="b"/></bsdf>
    <bsdf type="coating" id="coat"><float name="intIOR" value="1.6"/>
      <bsdf type="roughconductor" id="base"><string name="material" value="Ag"/><float name="alpha" value="0.2"/></bsdf></bsdf>
    <bsdf type="mask" id="leaf"><float name="opacity" value="0.25"/><bsdf type="diffuse" id="leafbase"/></bsdf>
    <shape type="sphere"><ref id="dim"/></shape>
    <shape type="sphere"><ref id="leaf"/></shape>
  </scene>)");
  const Scene& s = l->scene;
  auto mat = [&](std::string_view name) -> const Material& {
    uint32_t i = s.find_material(name);
    REQUIRE_MESSAGE(i != kNone, "no material " << name);
    return s.materials[i];
  };
  // Reflection scaled by 0.4: pick the conductor with probability 0.4, else black.
  const Material& dim = mat("dim");
  CHECK(dim.type == "mix");
  CHECK(dim.params.find("materials")->strings == std::vector<std::string>{"dim_black", "dim_conductor"});
  CHECK(dim.params.find("amount")->floats[0] == doctest::Approx(0.4));
  CHECK(mat("dim_black").params.find("reflectance")->floats == std::vector<float>{0, 0, 0});
  CHECK(mat("dim_conductor").type == "conductor");
  const Material& mx = mat("mx");
  CHECK(mx.type == "mix");
  CHECK(mx.params.find("amount")->floats[0] == doctest::Approx(0.7));
  CHECK(mx.params.find("materials")->strings == std::vector<std::string>{"a", "b"});
  const Material& coat = mat("coat");
  CHECK(coat.type == "coatedconductor");
  CHECK(coat.params.find("interface.eta")->floats[0] == doctest::Approx(1.6 / 1.000277));
  CHECK(coat.params.find("conductor.uroughness")->floats[0] == doctest::Approx(0.2));
  CHECK(coat.params.find("conductor.eta")->strings[0] == "metal-Ag-eta");
  // The mask becomes the shape's alpha over the wrapped BSDF.
  const Shape& leaf = s.shapes[1];
  CHECK(s.materials[leaf.material].name == "leafbase");
  REQUIRE(leaf.params.find("alpha"));
  CHECK(leaf.params.find("alpha")->floats[0] == doctest::Approx(0.25));
  // Definitions come before their uses.
  std::vector<std::string> names;
  for (const EntityRef& e : s.order)
    if (e.kind == EntityRef::Kind::Material && !s.materials[e.index].type.empty()) names.push_back(s.materials[e.index].name);
  auto pos = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) - names.begin(); };
  CHECK(pos("dim_black") < pos("dim"));
  CHECK(pos("dim_conductor") < pos("dim"));
}

TEST_CASE("Mitsuba 0.6 <animation>: two keyframes become the IR's two ends and round-trip; bad ones are errors") {
  auto l = lower_text(R"(<scene version="0.6.0">
  <shape type="sphere">
    <animation name="toWorld">
      <transform time="0.5"><translate x="1"/></transform>
      <transform time="2"><translate x="3"/></transform>
    </animation>
  </shape>
</scene>)");
  REQUIRE_MESSAGE(l->ok, l->diags.render_text(l->sm));
  const AnimatedTransform& t = l->scene.shapes[0].object_to_world;
  CHECK(t.animated());
  CHECK(t.start(0, 3) == 1);
  CHECK(t.end()(0, 3) == 3);
  CHECK(l->scene.render.shutter_open == 0.5);
  CHECK(l->scene.render.shutter_close == 2);
  auto back = lower_text(write_mitsuba_string(l->scene, Dialect::Mitsuba06));
  REQUIRE(back->ok);
  CHECK(canonical(back->scene) == canonical(l->scene));

  auto bad = lower_text(R"(<scene version="0.6.0"><shape type="sphere"><animation name="toWorld">
    <transform time="1"/><transform time="1"/></animation></shape></scene>)");
  CHECK_FALSE(bad->ok);
  CHECK(bad->diags.render_text(bad->sm).find("must increase") != std::string::npos);
}

TEST_CASE("a #rrggbb colour takes six hexadecimal digits and nothing else") {
  for (const char* bad : {"#zz0000", "#-1ffff", "#+1ffff", "#1z2233", "#12345"}) {
    auto l = lower_text(fmt::format(R"(<scene version="0.6.0">
  <bsdf type="diffuse"><srgb name="reflectance" value="{}"/></bsdf>
</scene>)", bad));
    CHECK_FALSE(l->ok);
    CHECK_MESSAGE(l->diags.render_text(l->sm).find(fmt::format("s.xml:2:24: error: <srgb> value \"{}\" is not #rrggbb", bad)) != std::string::npos,
                  l->diags.render_text(l->sm));
  }
  auto good = lower_text(R"(<scene version="0.6.0"><bsdf type="diffuse" id="d"><srgb name="reflectance" value="#FF8000"/></bsdf></scene>)");
  REQUIRE(good->ok);
  const auto& f = good->scene.materials[good->scene.find_material("d")].params.find("reflectance")->floats;
  CHECK(f == std::vector<float>{1.f, 128 / 255.f, 0.f});
}

TEST_CASE("Mitsuba 0.6 <srgb> is gamma-encoded: to pbrt it is decoded, as to Mitsuba 3") {
  auto l = lower_as_pbrt(R"(<scene version="0.6.0">
  <bsdf type="diffuse" id="d"><srgb name="reflectance" value="#18455c"/></bsdf>
  <bsdf type="diffuse" id="e"><srgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
</scene>)");
  const auto& d = l->scene.materials[l->scene.find_material("d")].params.find("reflectance")->floats;
  REQUIRE(d.size() == 3);
  CHECK(d[0] == doctest::Approx(srgb_to_linear(0x18 / 255.f)));  // 0.0091, not 0.094
  CHECK(d[2] == doctest::Approx(srgb_to_linear(0x5c / 255.f)));
  CHECK(l->scene.materials[l->scene.find_material("e")].params.find("reflectance")->floats[0] == doctest::Approx(0.2140).epsilon(1e-3));
}

TEST_CASE("Mitsuba conductors: 0.6 defaults to copper, Mitsuba 3 to a perfect mirror; a lone eta or k keeps the rest") {
  auto pbrt_of = [](const std::string& xml) {
    auto l = lower_text(xml);
    REQUIRE(l->ok);
    PassContext ctx{l->scene, l->diags};
    mitsuba_to_pbrt(ctx);
    return std::move(l->scene.materials[0].params);
  };
  ParamList v06 = pbrt_of(R"(<scene version="0.6.0"><bsdf type="conductor" id="c"/></scene>)");
  CHECK(v06.get_string("eta") == "metal-Cu-eta");
  ParamList v3 = pbrt_of(R"(<scene version="3.0.0"><bsdf type="conductor" id="c"/></scene>)");
  REQUIRE(v3.find("reflectance"));
  CHECK(v3.find("reflectance")->floats == std::vector<float>{1, 1, 1});
  ParamList k_only = pbrt_of(R"(<scene version="3.0.0"><bsdf type="conductor" id="c"><rgb name="k" value="2"/></bsdf></scene>)");
  CHECK(k_only.find("eta")->floats == std::vector<float>{0, 0, 0});
  ParamList k06 = pbrt_of(R"(<scene version="0.6.0"><bsdf type="conductor" id="c"><rgb name="k" value="2"/></bsdf></scene>)");
  CHECK(k06.get_string("eta") == "metal-Cu-eta");
}

TEST_CASE("Mitsuba sun: the default place and time give the sun's direction, through toWorld, as a pbrt distant light") {
  auto l = lower_as_pbrt(R"(<scene version="0.6.0"><emitter type="sun">
    <transform name="toWorld"><rotate x="1" angle="-90"/></transform></emitter></scene>)");
  const Light& sun = l->scene.lights[0];
  CHECK(sun.type == "distant");
  CHECK(sun.light_to_world.is_identity());
  const Param* from = sun.params.find("from");
  REQUIRE(from);
  // Tokyo, 2010-07-10 15:00 in 0.6's frame (y up), rotated -90 degrees about x: (x, y, z) -> (x, z, -y).
  const Eigen::Vector3d local = sun_direction_local(sun_angles(SunTime{}), false);
  CHECK(from->floats[0] == doctest::Approx(local.x()).epsilon(1e-5));
  CHECK(from->floats[2] == doctest::Approx(-local.y()).epsilon(1e-5));
  CHECK(from->floats[1] == doctest::Approx(local.z()).epsilon(1e-5));
}

TEST_CASE("Mitsuba -> pbrt: a point or vector given as a <float> is a located error, not a read past it") {
  // A sphere's center, a cylinder's ends and a directional emitter's direction were read as
  // three floats whatever they held (fuzzing: ASan, a heap-buffer-overflow).
  for (const char* body : {"<shape type=\"sphere\"><float name=\"center\" value=\"0.05\"/></shape>",
                           "<shape type=\"cylinder\"><float name=\"p0\" value=\"1\"/></shape>",
                           "<shape type=\"cylinder\"><float name=\"p1\" value=\"1\"/></shape>",
                           "<emitter type=\"directional\"><float name=\"direction\" value=\"1\"/></emitter>"}) {
    CAPTURE(body);
    auto l = lower_text(std::string("<scene version=\"3.0.0\">\n") + body + "\n</scene>");
    REQUIRE(l->ok);
    PassContext ctx{l->scene, l->diags};
    mitsuba_to_pbrt(ctx);
    REQUIRE(l->diags.error_count() == 1);
    CHECK(l->diags.all()[0].message.find("needs a point or vector (three values), not 1 value") != std::string::npos);
    CHECK(l->diags.all()[0].loc.valid());  // located
  }
  // Three values still convert.
  auto l = lower_text("<scene version=\"3.0.0\"><shape type=\"sphere\"><point name=\"center\" x=\"1\" y=\"2\" z=\"3\"/></shape></scene>");
  REQUIRE(l->ok);
  PassContext ctx{l->scene, l->diags};
  mitsuba_to_pbrt(ctx);
  CHECK(l->diags.error_count() == 0);
}

TEST_CASE("Mitsuba 3's direct integrator counts a delta light once per emitter sample; Mitsuba 0.6's averages") {
  auto convert = [](const char* version, const char* samples) {
    auto l = lower_as_pbrt(fmt::format(R"(<scene version="{}">
  <integrator type="direct"><integer name="{}" value="4"/></integrator>
  <emitter type="point"><rgb name="intensity" value="10"/></emitter>
  <shape type="sphere"/>
</scene>)",
                                       version, samples));
    return l->scene.lights[0].params.float_or("scale", 1);
  };
  CHECK(convert("3.0.0", "emitter_samples") == 4);
  CHECK(convert("3.0.0", "shading_samples") == 4);
  CHECK(convert("0.6.0", "emitterSamples") == 1);
}
