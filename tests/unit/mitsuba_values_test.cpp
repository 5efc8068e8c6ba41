// Mitsuba values and transforms, and the first piece of the accuracy oracle:
// Bitterli's scenes exist in both formats; his pbrt camera must equal the one
// DESIGN.md's rule gives from his Mitsuba camera: world->camera = diag(-1,1,1)·toWorld⁻¹,
// and pbrt fov = A > 1 ? 2·atan(tan(fx/2)/A) : fx.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "frontend/mitsuba/xml_values.hpp"
#include "frontend/pbrt/transform_ops.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;
using namespace scenec::mitsuba;
namespace fs = std::filesystem;

namespace {
XmlNode transform_of(std::initializer_list<XmlNode> ops) {
  XmlNode t;
  t.tag = "transform";
  t.children = ops;
  return t;
}
XmlNode op(std::string tag, std::vector<std::pair<std::string, std::string>> attrs) {
  XmlNode n;
  n.tag = std::move(tag);
  n.attributes = std::move(attrs);
  return n;
}
const XmlNode* child(const XmlNode& n, std::string_view tag, std::string_view name = {}) {
  for (auto& c : n.children)
    if (c.tag == tag && (name.empty() || (c.attribute("name") && *c.attribute("name") == name))) return &c;
  return nullptr;
}
}  // namespace

TEST_CASE("number lists, booleans") {
  CHECK(parse_numbers("0.63, 0.065, 0.05") == std::vector<double>{0.63, 0.065, 0.05});
  CHECK(parse_numbers("1e-007 2") == std::vector<double>{1e-7, 2});
  std::string bad;
  CHECK_FALSE(parse_numbers("1 x 3", &bad));
  CHECK(bad == "x");
  CHECK(parse_boolean("True") == true);
  CHECK_FALSE(parse_boolean("yes"));
}

TEST_CASE("<transform> children apply in document order; <matrix> is row-major") {
  DiagnosticEngine d;
  Mat4 m = compose_transform(transform_of({op("translate", {{"x", "1"}}), op("scale", {{"value", "2"}})}), d);
  CHECK(m(0, 3) == 2);  // translated first, then scaled: (0,0,0) -> (1,0,0) -> (2,0,0)
  Mat4 r = compose_transform(transform_of({op("matrix", {{"value", "1 0 0 5  0 1 0 6  0 0 1 7  0 0 0 1"}})}), d);
  CHECK(r(0, 3) == 5);
  CHECK(r(2, 3) == 7);
  Mat4 q = compose_transform(transform_of({op("rotate", {{"z", "1"}, {"angle", "90"}})}), d);
  CHECK(q(0, 0) == 0);
  CHECK(q(1, 0) == 1);  // x -> y
  CHECK(d.error_count() == 0);
  compose_transform(transform_of({op("rotate", {{"angle", "90"}}), op("translate", {{"x", "a"}})}), d);
  CHECK(d.error_count() == 2);
}

TEST_CASE("Mitsuba lookat = pbrt Scale -1 1 1 + LookAt (DESIGN.md §3)") {
  Vec3 o(3.69558, -3.46243, 3.25463), t(3.04072, -2.85176, 2.80939), u(-0.317366, 0.312466, 0.895346);
  auto m = mitsuba_look_at(o, t, u);
  auto w = pbrt::look_at_matrix(o, t, u);
  REQUIRE(m);
  REQUIRE(w);
  Mat4 flip = Mat4::Identity();
  flip(0, 0) = -1;
  Mat4 pbrt_from_mitsuba = flip * m->inverse();  // world->camera
  Mat4 pbrt_direct = flip * *w;                  // Scale -1 1 1, then LookAt
  CHECK((pbrt_from_mitsuba - pbrt_direct).cwiseAbs().maxCoeff() < 1e-12);
  CHECK_FALSE(mitsuba_look_at(o, o, u));
}

TEST_CASE("oracle: Bitterli's cameras, Mitsuba -> pbrt-v3, against his pbrt files") {
  std::string root = scenec::test::shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus not found: skipped");
    return;
  }
  fs::path dir = fs::path(root) / "bitterli-pbr_scene_converter" / "test_files";
  double max_matrix = 0, max_fov = 0;
  int pairs = 0;
  for (auto& e : fs::directory_iterator(dir / "mitsuba")) {
    std::string stem = e.path().stem().string();
    std::string pbrt_name = stem == "modern_living_room" ? "modern-living-room" : stem;
    fs::path pbrt_file = dir / "pbrt" / (pbrt_name + ".pbrt");
    if (!fs::exists(pbrt_file)) continue;  // veach-ajar: Mitsuba only
    CAPTURE(stem);
    SourceManager sm;
    DiagnosticEngine diags;
    auto xml = load_xml_scene(e.path().string(), sm, diags);
    REQUIRE_MESSAGE(xml, diags.render_text(sm));
    const XmlNode* sensor = child(xml->root, "sensor");
    REQUIRE(sensor);
    const XmlNode* tw = child(*sensor, "transform", "toWorld");
    if (!tw) tw = child(*sensor, "transform", "to_world");
    REQUIRE(tw);
    Mat4 to_world = compose_transform(*tw, diags);
    Mat4 flip = Mat4::Identity();
    flip(0, 0) = -1;
    Mat4 expected = flip * to_world.inverse();
    // Film size and fov axis decide pbrt's fov.
    const XmlNode* film = child(*sensor, "film");
    double width = 768, height = 576;
    if (film) {
      if (auto* w = child(*film, "integer", "width")) width = std::stod(*w->attribute("value"));
      if (auto* h = child(*film, "integer", "height")) height = std::stod(*h->attribute("value"));
    }
    double fx = std::stod(*child(*sensor, "float", "fov")->attribute("value"));
    const XmlNode* axis = child(*sensor, "string", "fovAxis");
    REQUIRE_MESSAGE((!axis || *axis->attribute("value") == "x"), "only fov_axis x is in these files");
    double a = width / height, deg = std::numbers::pi / 180;
    double expected_fov = a > 1 ? 2 * std::atan(std::tan(fx * deg / 2) / a) / deg : fx;

    auto p = scenec::test::parse_pbrt_file(pbrt_file.string(), Dialect::PbrtV3);
    REQUIRE(p->scene.render.camera);
    Mat4 his = p->scene.render.camera->camera_to_world.start.inverse();
    double err = (his - expected).cwiseAbs().maxCoeff();
    double his_fov = *p->scene.render.camera->params.get_float("fov");
    CHECK(err < 1e-4);
    CHECK(std::abs(his_fov - expected_fov) < 1e-4);
    max_matrix = std::max(max_matrix, err);
    max_fov = std::max(max_fov, std::abs(his_fov - expected_fov));
    ++pairs;
  }
  std::cout << "[oracle] " << pairs << " Bitterli pairs: largest camera matrix error " << max_matrix
            << ", largest fov error " << max_fov << " deg\n";
  CHECK(pairs >= 9);
}
