// Homogeneous media between the four dialects: the coefficients each format defaults to,
// sigma_a/sigma_s <-> sigma_t/albedo, Henyey-Greenstein g <-> <phase type="hg">, and the
// shapes' interior/exterior <-> MediumInterface.
#include <doctest/doctest.h>

#include "backend/mitsuba/mitsuba_writer.hpp"
#include "frontend/mitsuba/mitsuba_lower.hpp"
#include "frontend/mitsuba/xml_tree.hpp"
#include "passes/mitsuba_to_pbrt.hpp"
#include "passes/pbrt_pipeline.hpp"
#include "passes/pbrt_to_mitsuba.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;

namespace {
const Param& param(const Plugin& p, std::string_view name) {
  const Param* q = p.params.find(name);
  REQUIRE_MESSAGE(q, "no parameter " << name);
  return *q;
}
}  // namespace

TEST_CASE("pbrt-v3 media without coefficients keep pbrt-v3's defaults in pbrt-v4") {
  auto p = test::parse_pbrt(R"(MakeNamedMedium "m" "string type" "homogeneous" "float g" 0.3
WorldBegin
WorldEnd
)", "m.pbrt", Dialect::PbrtV3);
  REQUIRE(p->ok);
  convert_pbrt(p->scene, p->diags, Dialect::PbrtV4);
  const Medium& m = p->scene.media[0];
  CHECK(param(m, "sigma_a").floats == std::vector<float>{.0011f, .0024f, .014f});
  CHECK(param(m, "sigma_s").floats == std::vector<float>{2.55f, 3.21f, 3.77f});
  // And the other way, pbrt-v4's 1 and 1 are written out for pbrt-v3.
  auto q = test::parse_pbrt("MakeNamedMedium \"m\" \"string type\" \"homogeneous\"\nWorldBegin\n", "m.pbrt", Dialect::PbrtV4);
  REQUIRE(q->ok);
  convert_pbrt(q->scene, q->diags, Dialect::PbrtV3);
  CHECK(param(q->scene.media[0], "sigma_a").floats == std::vector<float>{1, 1, 1});
}

TEST_CASE("pbrt-v4 -> Mitsuba 3: sigma_t, albedo, hg phase, interior/exterior, camera medium") {
  auto p = test::parse_pbrt(R"(MakeNamedMedium "fog" "string type" "homogeneous" "rgb sigma_a" [1 2 3] "rgb sigma_s" [3 2 1]
  "float scale" 0.5 "float g" 0.7
MediumInterface "" "fog"
Camera "perspective"
WorldBegin
MediumInterface "fog" ""
Material "interface"
Shape "sphere"
)", "m.pbrt", Dialect::PbrtV4);
  REQUIRE(p->ok);
  PassContext ctx{p->scene, p->diags};
  pbrt_to_mitsuba(ctx);
  const Scene& s = p->scene;
  REQUIRE(s.dialect == Dialect::Mitsuba3);
  const Medium& m = s.media[0];
  // sigma_t = (4, 4, 4) x 0.5: Mitsuba 3 refuses an RGB sigma_t over 1, so the peak 4 moves
  // into the scale.
  CHECK(param(m, "sigma_t").floats == std::vector<float>{1, 1, 1});
  CHECK(param(m, "albedo").floats[0] == doctest::Approx(0.75));
  CHECK(param(m, "albedo").floats[2] == doctest::Approx(0.25));
  CHECK(param(m, "scale").floats[0] == 2);
  REQUIRE(m.phase);
  CHECK(m.phase->type == "hg");
  CHECK(param(*m.phase, "g").floats[0] == doctest::Approx(0.7));
  CHECK(s.render.camera->medium == "fog");
  CHECK(s.shapes[0].inside_medium == "fog");
  CHECK(s.materials[s.shapes[0].material].type == "null");
  // Printed and read back: the phase function and the references survive.
  OutputSink out;
  write_mitsuba(s, out, {});
  SourceManager sm;
  DiagnosticEngine d;
  Scene back;
  auto x = mitsuba::load_xml_scene_text(out.str(), "m.xml", sm, d);
  REQUIRE(x);
  REQUIRE(mitsuba::lower_scene(*x, back, d));
  REQUIRE(back.media.size() == 1);
  REQUIRE(back.media[0].phase);
  CHECK(back.media[0].phase->type == "hg");
  CHECK(back.render.camera->medium == "fog");
  CHECK(back.shapes[0].inside_medium == "fog");
  // And back to pbrt: the coefficients and g return.
  PassContext c2{back, d};
  mitsuba_to_pbrt(c2);
  const Medium& pm = back.media[0];
  // (sigma_a and sigma_s times the scale are what pbrt reads)
  const float k = param(pm, "scale").floats[0];
  CHECK(param(pm, "sigma_a").floats[0] * k == doctest::Approx(0.5));
  CHECK(param(pm, "sigma_s").floats[2] * k == doctest::Approx(0.5));
  CHECK(param(pm, "sigma_a").floats[2] * k == doctest::Approx(1.5));
  CHECK(param(pm, "g").floats[0] == doctest::Approx(0.7));
}
