// Tessellated quadrics: vertices on the surface, unit normals, and every triangle facing
// the way pbrt's quadric faces (dp/du x dp/dv), so emitting sides are kept.
#include <doctest/doctest.h>

#include <cmath>

#include "ir/transform.hpp"
#include "passes/tessellate.hpp"

using namespace scenec;

namespace {
void check_orientation(const Tessellation& t) {
  const auto& P = t.params.find("P")->floats;
  const auto& N = t.params.find("N")->floats;
  const auto& I = t.params.find("indices")->ints;
  auto v = [&](const std::vector<float>& a, int i) { return Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]); };
  size_t bad = 0;
  for (size_t k = 0; k < I.size(); k += 3) {
    Vec3 p0 = v(P, I[k]), p1 = v(P, I[k + 1]), p2 = v(P, I[k + 2]);
    Vec3 ng = (p0 - p2).cross(p1 - p2);  // pbrt's triangle geometric normal
    if (ng.norm() < 1e-12) continue;      // degenerate at a pole
    Vec3 ns = v(N, I[k]) + v(N, I[k + 1]) + v(N, I[k + 2]);
    if (ng.dot(ns) <= 0) ++bad;
  }
  CHECK(bad == 0);
  for (size_t i = 0; i < N.size() / 3; ++i) CHECK(v(N, int(i)).norm() == doctest::Approx(1).epsilon(1e-5));
}
}  // namespace

TEST_CASE("cone: on the surface, facing outwards and up") {
  ParamList p;
  p.add(ParamList::make_float("radius", {2}));
  p.add(ParamList::make_float("height", {3}));
  auto t = tessellate("cone", p, {});
  REQUIRE(t);
  const auto& P = t->params.find("P")->floats;
  for (size_t i = 0; i < P.size(); i += 3) {
    double lhs = (P[i] * P[i] + P[i + 1] * P[i + 1]) / 4, rhs = std::pow((3 - P[i + 2]) / 3, 2);
    CHECK(lhs == doctest::Approx(rhs).epsilon(1e-5));
  }
  check_orientation(*t);
  // At (2, 0, 0) the quadric's normal is (h, 0, r) normalized.
  const auto& N = t->params.find("N")->floats;
  CHECK(N[0] == doctest::Approx(3 / std::sqrt(13.0)).epsilon(1e-5));
  CHECK(N[2] == doctest::Approx(2 / std::sqrt(13.0)).epsilon(1e-5));
}

TEST_CASE("paraboloid and hyperboloid face as pbrt's do; a partial sweep stays partial") {
  ParamList none;
  auto par = tessellate("paraboloid", none, {});
  REQUIRE(par);
  check_orientation(*par);
  const auto& N = par->params.find("N")->floats;
  // z = x^2 + y^2 at r = 0.25: normal along (2x, 0, -1).
  CHECK(N[3 * 65] == doctest::Approx(0.447214).epsilon(1e-5));
  CHECK(N[3 * 65 + 2] == doctest::Approx(-0.894427).epsilon(1e-5));
  auto hyp = tessellate("hyperboloid", none, {});
  REQUIRE(hyp);
  check_orientation(*hyp);
  ParamList half;
  half.add(ParamList::make_float("phimax", {90}));
  auto q = tessellate("cone", half, {});
  REQUIRE(q);
  for (size_t i = 0; i < q->params.find("P")->floats.size(); i += 3) {
    CHECK(q->params.find("P")->floats[i] >= -1e-6);
    CHECK(q->params.find("P")->floats[i + 1] >= -1e-6);
  }
}

TEST_CASE("heightfield becomes pbrt-v3's own triangles") {
  ParamList p;
  p.add(ParamList::make_int("nu", {3}));
  p.add(ParamList::make_int("nv", {2}));
  p.add(ParamList::make_float("Pz", {0, 1, 2, 3, 4, 5}));
  auto t = tessellate("heightfield", p, {});
  REQUIRE(t);
  CHECK(t->params.find("indices")->ints == std::vector<int32_t>{0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4});
  CHECK(t->params.find("P")->floats[3 * 4 + 2] == 4);
  ParamList bad;
  bad.add(ParamList::make_int("nu", {3}));
  CHECK_FALSE(tessellate("heightfield", bad, {}));
  CHECK_FALSE(tessellate("nurbs", bad, {}));
}

TEST_CASE("sphere: on the surface, facing outwards; zmin and zmax cut it as pbrt's do") {
  ParamList p;
  p.add(ParamList::make_float("radius", {0.5}));
  auto t = tessellate("sphere", p, {});
  REQUIRE(t);
  check_orientation(*t);
  const auto& P = t->params.find("P")->floats;
  const auto& N = t->params.find("N")->floats;
  double zlo = 1, zhi = -1;
  for (size_t i = 0; i < P.size(); i += 3) {
    const Vec3 q(P[i], P[i + 1], P[i + 2]);
    CHECK(q.norm() == doctest::Approx(0.5).epsilon(1e-5));
    CHECK(Vec3(N[i], N[i + 1], N[i + 2]).dot(q) > 0.49);  // outwards, as pbrt's sphere
    zlo = std::min(zlo, q.z()), zhi = std::max(zhi, q.z());
  }
  CHECK(zlo == doctest::Approx(-0.5));
  CHECK(zhi == doctest::Approx(0.5));
  ParamList cap = p;
  cap.add(ParamList::make_float("zmin", {0.25}));
  auto c = tessellate("sphere", cap, {});
  REQUIRE(c);
  check_orientation(*c);
  for (size_t i = 2; i < c->params.find("P")->floats.size(); i += 3) CHECK(c->params.find("P")->floats[i] >= 0.25 - 1e-6);
  ParamList none;
  none.add(ParamList::make_float("radius", {0}));
  CHECK_FALSE(tessellate("sphere", none, {}));
}

TEST_CASE("pbrt-v4 bilinear patches: a parallelogram is its two triangles (same winding and uv), a curved one a grid") {
  ParamList flat;
  flat.add(ParamList::make_typed(ParamType::Point3, "P", {0, 0, 0, 2, 0, 0, 0, 1, 0, 2, 1, 0}));
  auto t = tessellate("bilinearmesh", flat, {});
  REQUIRE(t);
  CHECK(t->exact);
  CHECK(t->params.find("indices")->ints == std::vector<int32_t>{0, 1, 3, 0, 3, 2});
  // Vertex 3 of the grid is p11 = (2, 1, 0), with uv (1, 1).
  CHECK(t->params.find("P")->floats[9] == 2);
  CHECK(t->params.find("uv")->floats[6] == 1);
  // (p10 - p00) x (p11 - p00) points along +z, as the patch's dp/du x dp/dv.
  ParamList curved;
  curved.add(ParamList::make_typed(ParamType::Point3, "P", {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1}));
  auto c = tessellate("bilinearmesh", curved, {});
  REQUIRE(c);
  CHECK_FALSE(c->exact);
  CHECK(c->params.find("P")->floats.size() == 81 * 3);
  // The patch's center, p(0.5, 0.5) = (0.5, 0.5, 0.25), is vertex 40 of the 9 x 9 grid.
  CHECK(c->params.find("P")->floats[40 * 3 + 2] == doctest::Approx(0.25));
  ParamList none;
  CHECK_FALSE(tessellate("bilinearmesh", none, {}));
}
