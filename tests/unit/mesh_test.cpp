// Inline meshes to binary PLY (--mesh-format=ply) and back through our PLY reader.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <zlib.h>

#include "backend/mesh/ply_writer.hpp"
#include "frontend/mesh/obj_reader.hpp"
#include "frontend/mesh/serialized_reader.hpp"
#include "tests/support/test_support.hpp"
#include "frontend/mesh/ply_reader.hpp"
#include "passes/mesh_normals.hpp"
#include "passes/plan_ply_meshes.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;
using namespace scenec::test;
namespace fs = std::filesystem;

TEST_CASE("plan_ply_meshes moves big inline meshes out, small ones stay") {
  auto p = parse_pbrt(
      "WorldBegin\nShape \"trianglemesh\" \"integer indices\" [0 1 2 0 2 3] \"point3 P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n"
      "  \"normal N\" [0 0 1 0 0 1 0 0 1 0 0 1] \"point2 uv\" [0 0 1 0 1 1 0 1] \"texture alpha\" \"a\"\n"
      "Shape \"trianglemesh\" \"integer indices\" [0 1 2] \"point3 P\" [0 0 0 1 0 0 0 1 0]\n"
      "Texture \"a\" \"float\" \"constant\"\n",
      "m.pbrt", Dialect::PbrtV4);
  PassContext ctx{p->scene, p->diags};
  plan_ply_meshes(ctx, {"out-meshes", 2});
  auto& s = p->scene;
  REQUIRE(s.mesh_assets.size() == 1);
  CHECK(s.shapes[0].type == "plymesh");
  CHECK(s.shapes[0].params.get_string("filename") == "out-meshes/mesh_00000.ply");
  CHECK(s.shapes[0].params.has("alpha"));  // stays on the shape
  CHECK_FALSE(s.shapes[0].params.has("P"));
  CHECK(s.shapes[1].type == "trianglemesh");  // one triangle: below the threshold
  CHECK(s.mesh_assets[0].indices == std::vector<int32_t>{0, 1, 2, 0, 2, 3});
}

TEST_CASE("binary PLY written by us reads back bit for bit") {
  MeshAsset m;
  m.P = {0.1f, -2.5f, 1e-7f, 3, 4, 5, -0.3333333f, 1e20f, 7};
  m.N = {0, 0, 1, 0, 1, 0, 1, 0, 0};
  m.uv = {0, 0, 1, 0, 0.5f, 1};
  m.indices = {0, 1, 2};
  fs::path dir = fs::temp_directory_path() / "scenec-test-ply";
  fs::create_directories(dir);
  std::string path = (dir / "m.ply").string(), err;
  OutputSink out;
  REQUIRE(out.open(path, err));
  write_ply(m, out);
  REQUIRE(out.commit(err));
  PlyMesh back;
  REQUIRE_MESSAGE(read_ply(path, back, err), err);
  CHECK(back.P == m.P);
  CHECK(back.N == m.N);
  CHECK(back.uv == m.uv);
  CHECK(back.indices == m.indices);
}

TEST_CASE("the PLY reader: ascii, big-endian, quads fanned, bad files refused") {
  PlyMesh a;
  std::string err;
  REQUIRE(read_ply_text("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n",
                        a, err));
  CHECK(a.indices == std::vector<int32_t>{0, 1, 2, 0, 2, 3});
  std::string be = "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                   "property float z\nend_header\n";
  be += std::string("\x3f\x80\x00\x00\x40\x00\x00\x00\x40\x40\x00\x00", 12);  // 1 2 3
  PlyMesh b;
  REQUIRE(read_ply_text(be, b, err));
  CHECK(b.P == std::vector<float>{1, 2, 3});
  PlyMesh c;
  CHECK_FALSE(read_ply_text("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n0\n3 0 1 5\n",
                            c, err));
  CHECK(err == "face index 1 out of range (the mesh has 1 vertices)");
  PlyMesh d;
  CHECK_FALSE(read_ply_text("ply\nformat binary_little_endian 1.0\nelement vertex 99999999\nproperty float x\nend_header\n", d, err));
  CHECK_FALSE(read_ply_text("not a ply", d, err));
  // Lists read as doubles: a count or an index past int's range is an error, not undefined
  // behaviour (fuzzing, UBSan: a count of 2.27e9 was converted to int).
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nelement face 1\n";
  PlyMesh e;
  CHECK_FALSE(read_ply_text(head + "property list uint int vertex_indices\nend_header\n0\n0\n0\n3000000000 0 1 2\n", e, err));
  CHECK(err == "face 0: a list of 3000000000 values in a 142-byte file");
  CHECK_FALSE(read_ply_text(head + "property list uchar float vertex_indices\nend_header\n0\n0\n0\n3 0 1 1e10\n", e, err));
  CHECK(err == "face 0: list value 10000000000 is out of range");
}

TEST_CASE(".serialized: counts the data does not hold are refused without allocating them") {
  // Two billion vertices claimed in a few bytes (fuzzing: 18 GB allocated, then bad_alloc).
  std::string raw(4 + 8 + 8, '\0');
  const uint64_t nv = (uint64_t(1) << 31) - 1, nf = 1;
  std::memcpy(raw.data() + 4, &nv, 8);
  std::memcpy(raw.data() + 12, &nf, 8);
  std::string z(compressBound(uLong(raw.size())), '\0');
  uLongf zn = uLongf(z.size());
  REQUIRE(compress(reinterpret_cast<Bytef*>(z.data()), &zn, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size())) == Z_OK);
  const std::string file = std::string("\x1c\x04\x03\x00", 4) + z.substr(0, zn);
  PlyMesh m;
  std::string err;
  CHECK_FALSE(read_serialized_bytes(file, 0, m, err));
  CHECK(err == "truncated vertex positions");
  CHECK(m.P.capacity() <= (size_t(1) << 21));  // one step of the reader, not 6.4 billion floats
}

TEST_CASE("OBJ: polygons fanned, corners deduplicated, negative indices, located errors") {
  PlyMesh m;
  std::string err;
  REQUIRE_MESSAGE(read_obj_text("# a quad and a triangle\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                "vn 0 0 1\ng part\nusemtl x\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4/-4/-1 -2/-2/-1 -1/-1/-1\n",
                                m, err),
                  err);
  CHECK(m.indices == std::vector<int32_t>{0, 1, 2, 0, 2, 3, 0, 2, 3});
  CHECK(m.P.size() == 12);  // four distinct corners
  CHECK(m.N.size() == 12);
  CHECK(m.uv.size() == 8);
  PlyMesh bad;
  CHECK_FALSE(read_obj_text("v 0 0 0\nv 1 0 0\nf 1 2 3\n", bad, err));
  CHECK(err == "line 3: face corner \"3\": vertex index out of range");
  CHECK_FALSE(read_obj_text("v 0 0\n", bad, err));
  CHECK(err == "line 1: a vertex needs three numbers");
}

TEST_CASE(".serialized: one mesh and one of several, from the shared corpus") {
  std::string root = scenec::test::shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus not found: skipped");
    return;
  }
  PlyMesh m;
  std::string err;
  REQUIRE_MESSAGE(read_serialized(root + "/mitsuba-data/tests/serialized/rectangle_normals_uv.serialized", 0, m, err), err);
  CHECK(m.P.size() == 12);
  CHECK(m.indices.size() == 6);
  CHECK(m.N.size() == 12);
  CHECK(m.uv.size() == 8);
  PlyMesh third;
  REQUIRE_MESSAGE(read_serialized(root + "/mitsuba06-example-scenes/scenes/matpreview/matpreview.serialized", 2, third, err), err);
  CHECK(third.P.size() / 3 == 29439);
  CHECK(third.indices.size() / 3 == 57152);
  PlyMesh none;
  CHECK_FALSE(read_serialized(root + "/mitsuba06-example-scenes/scenes/matpreview/matpreview.serialized", 3, none, err));
  CHECK(err == "shape_index 3 is out of range (the file holds 3 meshes)");
  CHECK_FALSE(read_serialized_bytes("not a mesh", 0, none, err));
}

TEST_CASE("ply_has_polygons: a binary file of triangles is told by its size, a quad by its faces, ascii by reading it") {
  const fs::path dir = fs::temp_directory_path() / "scenec-ply-polygons";
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return (dir / name).string();
  };
  auto binary = [](int corners) {
    std::string h = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face " + std::to_string(corners == 3 ? 2 : 1) + "\nproperty list uchar uint vertex_indices\nend_header\n";
    const float P[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    h.append(reinterpret_cast<const char*>(P), sizeof P);
    auto face = [&](std::vector<uint32_t> f) {
      h.push_back(char(f.size()));
      h.append(reinterpret_cast<const char*>(f.data()), f.size() * 4);
    };
    if (corners == 3) face({0, 1, 2}), face({0, 2, 3});
    else face({0, 1, 2, 3});
    return h;
  };
  bool polygons = true;
  std::string err;
  REQUIRE(ply_has_polygons(write("tri.ply", binary(3)), polygons, err));
  CHECK_FALSE(polygons);
  REQUIRE(ply_has_polygons(write("quad.ply", binary(4)), polygons, err));
  CHECK(polygons);
  REQUIRE(ply_has_polygons(write("a.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                          "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"),
                           polygons, err));
  CHECK(polygons);
  CHECK_FALSE(ply_has_polygons((dir / "none.ply").string(), polygons, err));
  fs::remove_all(dir);
}

TEST_CASE("Mitsuba's vertex normals for a mesh without any: angle-weighted face normals") {
  // A regular tetrahedron about the origin, faces wound outwards: every vertex normal points
  // along its vertex, by symmetry.
  const std::vector<float> P = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
  const std::vector<int32_t> I = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
  const auto N = angle_weighted_vertex_normals(P, I);
  REQUIRE(N.size() == 12);
  for (int v = 0; v < 4; ++v)
    for (int k = 0; k < 3; ++k) CHECK(N[3 * v + k] == doctest::Approx(P[3 * v + k] / std::sqrt(3.0f)).epsilon(1e-5));
  // A right-angled corner of two faces: the 90-degree face counts more than the 45-degree one.
  const std::vector<float> Q = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const auto M = angle_weighted_vertex_normals(Q, {0, 1, 2, 1, 2, 3});
  CHECK(M[2] == doctest::Approx(1));  // vertex 0 only in the xy face: +z
  CHECK(M[3 * 1 + 0] > 0);            // vertex 1 in both: between +z and (1, 1, 1)
  const auto lonely = angle_weighted_vertex_normals(Q, {});
  CHECK(lonely[2] == 1);  // no face: (0, 0, 1), as Mitsuba
}
