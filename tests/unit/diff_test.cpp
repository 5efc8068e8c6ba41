// `scenec diff`: the differences a renderer would show are found, and equal
// scenes written differently agree.
#include <doctest/doctest.h>

#include <numbers>

#include "frontend/pbrt/pbrt_frontend.hpp"
#include "passes/diff/scene_diff.hpp"

using namespace scenec;

namespace {

SceneObservables look(const std::string& text) {
  Scene s;
  SourceManager sm;
  DiagnosticOptions o;
  DiagnosticEngine d(o);
  pbrt::FrontendOptions fo;
  fo.force_dialect = Dialect::PbrtV4;
  REQUIRE(pbrt::parse_string(text, "test.pbrt", s, sm, d, fo));
  return observe(s, ".", nullptr);
}

DiffReport compare(const std::string& a, const std::string& b, double tol = 1e-4) {
  DiffOptions o;
  o.tolerance = tol;
  auto where = [](const SourceLoc&) { return std::string("here"); };
  return diff_scenes(look(a), look(b), o, where, where);
}

double error_of(const DiffReport& r, const std::string& q) {
  for (const DiffRow& row : r.rows)
    if (row.quantity == q) return row.error;
  FAIL("no row " << q);
  return 0;
}

const std::string kCamera = "LookAt 0 1 5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 40 ]\n"
                            "Film \"rgb\" \"integer xresolution\" [ 200 ] \"integer yresolution\" [ 100 ]\n";
const std::string kWorld =
    "WorldBegin\n"
    "Material \"diffuse\" \"rgb reflectance\" [ 0.5 0.5 0.5 ]\n"
    "Shape \"trianglemesh\" \"integer indices\" [ 0 1 2 0 2 3 ] \"point3 P\" [ -1 0 -1  1 0 -1  1 0 1  -1 0 1 ]\n"
    "AttributeBegin\n  Translate 0 1.5 0\n  AreaLightSource \"diffuse\" \"rgb L\" [ 4 4 4 ]\n"
    "  Shape \"trianglemesh\" \"integer indices\" [ 0 1 2 0 2 3 ] \"point3 P\" [ -0.5 0 -0.5  -0.5 0 0.5  0.5 0 0.5  0.5 0 -0.5 ]\n"
    "AttributeEnd\n"
    "Material \"conductor\" \"float roughness\" [ 0.04 ]\n"
    "Shape \"sphere\" \"float radius\" [ 0.5 ]\n";

}  // namespace

TEST_CASE("a scene agrees with itself, and written another way") {
  CHECK(compare(kCamera + kWorld, kCamera + kWorld).ok());
  // The floor quad as a bilinear patch instead of two triangles, and the conductor's
  // roughness as microfacet alpha in u and v instead of pbrt-v4's remapped "roughness".
  std::string world = kWorld;
  const std::string quad = "Shape \"trianglemesh\" \"integer indices\" [ 0 1 2 0 2 3 ] \"point3 P\" [ -1 0 -1  1 0 -1  1 0 1  -1 0 1 ]";
  world.replace(world.find(quad), quad.size(), "Shape \"bilinearmesh\" \"point3 P\" [ -1 0 -1  1 0 -1  -1 0 1  1 0 1 ]");
  world.replace(world.find("\"float roughness\" [ 0.04 ]"), 26,
                "\"float uroughness\" [ 0.2 ] \"float vroughness\" [ 0.2 ] \"bool remaproughness\" false");
  const DiffReport r = compare(kCamera + kWorld, kCamera + world);
  CHECK(r.ok());
  CHECK(error_of(r, "material parameters") < 1e-6);
}

TEST_CASE("a mirrored camera, a wrong fov and a changed film are found") {
  const std::string mirrored = "Scale -1 1 1\n" + kCamera;
  DiffReport r = compare(kCamera + kWorld, mirrored + kWorld);
  CHECK_FALSE(r.ok());
  CHECK(error_of(r, "camera ray angle") > 0.1);
  std::string wide = kCamera;
  wide.replace(wide.find("[ 40 ]"), 6, "[ 41 ]");
  r = compare(kCamera + kWorld, wide + kWorld);
  // 1° more on the short axis: the corner rays move by about half a degree or more.
  CHECK(error_of(r, "camera ray angle") > 0.005);
  CHECK(error_of(r, "camera ray angle") < 0.03);
  CHECK(error_of(r, "film size") == 0);
  std::string film = kCamera;
  film.replace(film.find("[ 100 ]"), 7, "[ 101 ]");
  CHECK(error_of(compare(kCamera + kWorld, film + kWorld), "film size") == 1);
}

TEST_CASE("a flipped emitter, a moved shape, a brighter light are found") {
  std::string flipped = kWorld;
  flipped.replace(flipped.find("  AreaLightSource"), 0, "  ReverseOrientation\n");
  DiffReport r = compare(kCamera + kWorld, kCamera + flipped);
  CHECK(error_of(r, "emitting side") == doctest::Approx(std::numbers::pi));
  CHECK(error_of(r, "area light power") == 0);

  std::string moved = kWorld;
  moved.replace(moved.find("Shape \"sphere\""), 0, "Translate 0.01 0 0\n");
  r = compare(kCamera + kWorld, kCamera + moved);
  const double e = error_of(r, "shape centroid");
  CHECK(e > 1e-3);
  CHECK_FALSE(r.ok());
  CHECK(compare(kCamera + kWorld, kCamera + moved, 1e-2).ok());

  std::string bright = kWorld;
  bright.replace(bright.find("[ 4 4 4 ]"), 9, "[ 8 8 8 ]");
  r = compare(kCamera + kWorld, kCamera + bright);
  CHECK(error_of(r, "area light radiance") == doctest::Approx(0.5));
  CHECK(error_of(r, "area light power") == doctest::Approx(0.5));
}

TEST_CASE("items on one side only, material classes, environment orientation") {
  DiffReport r = compare(kCamera + kWorld, kCamera + kWorld + "Shape \"sphere\" \"float radius\" [ 0.1 ]\n");
  CHECK(r.only_a.empty());
  CHECK(r.only_b.size() == 1);
  CHECK_FALSE(r.ok());

  std::string dielectric = kWorld;
  dielectric.replace(dielectric.find("\"conductor\""), 11, "\"dielectric\"");
  r = compare(kCamera + kWorld, kCamera + dielectric);
  CHECK(error_of(r, "material class") == 1);

  const std::string env = "LightSource \"infinite\" \"string filename\" [ \"sky.exr\" ]\n";
  r = compare(kCamera + kWorld + env, kCamera + kWorld + "Rotate 90 0 0 1\n" + env);
  CHECK(error_of(r, "environment map orientation") == doctest::Approx(std::numbers::pi / 2));
}

TEST_CASE("the report prints as a table and as JSON") {
  const DiffReport r = compare(kCamera + kWorld, "Scale -1 1 1\n" + kCamera + kWorld);
  const std::string t = diff_table(r), j = diff_json(r);
  CHECK(t.find("| camera ray angle |") != std::string::npos);
  CHECK(t.find("**over**") != std::string::npos);
  CHECK(j.find("\"agree\": false") != std::string::npos);
  CHECK(j.find("\"quantity\": \"camera ray angle\"") != std::string::npos);
}

TEST_CASE("mesh vertices: compared one by one, or nearest-first when the order differs") {
  // The floor quad written from another corner: the same surface.
  std::string rotated = kWorld;
  const std::string floor = "\"integer indices\" [ 0 1 2 0 2 3 ] \"point3 P\" [ -1 0 -1  1 0 -1  1 0 1  -1 0 1 ]";
  rotated.replace(rotated.find(floor), floor.size(), "\"integer indices\" [ 0 1 2 0 2 3 ] \"point3 P\" [ 1 0 -1  1 0 1  -1 0 1  -1 0 -1 ]");
  DiffReport r = compare(kCamera + kWorld, kCamera + rotated);
  CHECK(error_of(r, "mesh vertices") == 0);
  CHECK(r.ok());
  // One corner pulled in by 0.05: area and centroid move a little, the vertex by 0.05.
  std::string moved = kWorld;
  moved.replace(moved.find(floor), floor.size(), "\"integer indices\" [ 0 1 2 0 2 3 ] \"point3 P\" [ -1 0 -1  1 0 -1  0.95 0 1  -1 0 1 ]");
  r = compare(kCamera + kWorld, kCamera + moved, 0.1);
  CHECK(error_of(r, "mesh vertices") * r.scene_size == doctest::Approx(0.05).epsilon(1e-6));
}
