// The PBRT frontend's graphics state and its lowering into the IR.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "frontend/pbrt/pbrt_frontend.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;
using namespace scenec::test;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("scenec-test-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}
}  // namespace

TEST_CASE("CTM, attribute blocks and transform blocks") {
  auto p = parse_pbrt(
      "WorldBegin\nTranslate 1 0 0\nAttributeBegin\n Scale 2 2 2\n Material \"matte\"\n Shape \"sphere\"\nAttributeEnd\n"
      "TransformBegin\n Translate 0 5 0\n Material \"glass\"\nTransformEnd\nShape \"disk\"\n");
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  auto& s = p->scene;
  REQUIRE(s.shapes.size() == 2);
  CHECK(s.shapes[0].object_to_world.start(0, 0) == 2);
  CHECK(s.shapes[0].object_to_world.start(0, 3) == 1);
  // TransformEnd restores only the transform (pbrt-v3): the glass material stays.
  CHECK(s.shapes[1].object_to_world.start(1, 3) == 0);
  CHECK(s.shapes[1].object_to_world.start(0, 3) == 1);
  CHECK(s.materials[s.shapes[1].material].type == "glass");
  CHECK(s.dialect == Dialect::PbrtV3);
}

TEST_CASE("named coordinate systems, camera included") {
  auto p = parse_pbrt("LookAt 0 0 5 0 0 0 0 1 0\nCamera \"perspective\"\nWorldBegin\nCoordSysTransform \"camera\"\n"
                      "LightSource \"point\"\n");
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  // The light sits at the camera: its transform is camera->world.
  auto& m = p->scene.lights[0].light_to_world.start;
  CHECK(m(2, 3) == doctest::Approx(5));
  CHECK(m == p->scene.render.camera->camera_to_world.start);
}

TEST_CASE("ActiveTransform and TransformTimes keep both ends of a motion") {
  auto p = parse_pbrt("TransformTimes 0 2\nWorldBegin\nActiveTransform EndTime\nTranslate 0 1 0\nActiveTransform All\n"
                      "Shape \"sphere\"\n");
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  auto& t = p->scene.shapes[0].object_to_world;
  CHECK(t.animated());
  CHECK(t.start(1, 3) == 0);
  CHECK(t.end()(1, 3) == 1);
  CHECK(p->scene.render.shutter_close == 2);
}

TEST_CASE("ReverseOrientation, area lights, media and instances") {
  auto p = parse_pbrt(
      "MakeNamedMedium \"fog\" \"string type\" \"homogeneous\"\nMediumInterface \"\" \"fog\"\nCamera \"perspective\"\n"
      "WorldBegin\nAttributeBegin\nReverseOrientation\nAreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\n"
      "MediumInterface \"fog\" \"\"\nShape \"disk\"\nAttributeEnd\nObjectBegin \"o\"\nShape \"sphere\"\nObjectEnd\n"
      "Translate 1 0 0\nObjectInstance \"o\"\n");
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  auto& s = p->scene;
  CHECK(s.render.camera->medium == "fog");
  REQUIRE(s.shapes.size() == 1);
  CHECK(s.shapes[0].reverse_orientation);
  CHECK(s.shapes[0].area_light == 0);
  CHECK(s.shapes[0].inside_medium == "fog");
  CHECK(s.shapes[0].outside_medium.empty());
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].shapes.size() == 1);
  REQUIRE(s.instances.size() == 1);
  CHECK(s.instances[0].instance_to_world.start(0, 3) == 1);
}

TEST_CASE("pbrt-v3 scopes named materials and textures; redefinitions get unique names") {
  auto p = parse_pbrt(
      "WorldBegin\nMakeNamedMaterial \"m\" \"string type\" \"matte\"\nAttributeBegin\n"
      "MakeNamedMaterial \"m\" \"string type\" \"glass\"\nNamedMaterial \"m\"\nShape \"sphere\"\nAttributeEnd\n"
      "NamedMaterial \"m\"\nShape \"disk\"\n");
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  auto& s = p->scene;
  CHECK(s.materials[s.shapes[0].material].type == "glass");
  CHECK(s.materials[s.shapes[0].material].name == "m-renamed-2");
  CHECK(s.materials[s.shapes[1].material].type == "matte");
  CHECK(p->diagnostics().find("named material \"m\" is defined again") != std::string::npos);
}

TEST_CASE("Include follows relative paths from the main file's folder, gzip too") {
  fs::path d = temp_dir("include");
  write(d / "main.pbrt", "WorldBegin\nInclude \"sub/a.pbrt\"\nShape \"disk\"\n");
  write(d / "sub/a.pbrt", "Include \"sub/b.pbrt\"\n");  // relative to main.pbrt's folder, as pbrt does
  write(d / "sub/b.pbrt", "Shape \"sphere\"\n");
  auto p = parse_pbrt_file((d / "main.pbrt").string());
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  CHECK(p->scene.shapes.size() == 2);
  CHECK(p->sm.size() == 3);
  // gzip
  std::string cmd = "gzip -c " + (d / "sub/b.pbrt").string() + " > " + (d / "sub/c.pbrt.gz").string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  write(d / "gz.pbrt", "WorldBegin\nInclude \"sub/c.pbrt.gz\"\n");
  auto g = parse_pbrt_file((d / "gz.pbrt").string());
  REQUIRE_MESSAGE(g->ok, g->diagnostics());
  CHECK(g->scene.shapes.size() == 1);
}

TEST_CASE("a parameter list may continue after an Include (pbrt-v4-scenes smoke-plume)") {
  fs::path d = temp_dir("continue");
  write(d / "main.pbrt", "WorldBegin\nInclude \"m.pbrt\"\n  \"float g\" [0.5]\nMediumInterface \"smoke\" \"\"\n");
  write(d / "m.pbrt", "MakeNamedMedium \"smoke\" \"string type\" \"homogeneous\"\n");
  auto p = parse_pbrt_file((d / "main.pbrt").string());
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  REQUIRE(p->scene.media.size() == 1);
  CHECK(p->scene.media[0].params.get_float("g") == 0.5f);
}

TEST_CASE("Include cycles and missing files are located errors") {
  fs::path d = temp_dir("cycle");
  write(d / "a.pbrt", "WorldBegin\nInclude \"b.pbrt\"\n");
  write(d / "b.pbrt", "Include \"a.pbrt\"\n");
  auto p = parse_pbrt_file((d / "a.pbrt").string());
  CHECK_FALSE(p->ok);
  CHECK(p->diagnostics().find("b.pbrt:1:9: error: Include cycle: \"a.pbrt\" includes itself") != std::string::npos);
  CHECK(p->diagnostics().find("a.pbrt:2:1: note: included from here") != std::string::npos);
  write(d / "m.pbrt", "WorldBegin\nInclude \"nothere.pbrt\"\n");
  auto m = parse_pbrt_file((d / "m.pbrt").string());
  CHECK_FALSE(m->ok);
  CHECK(m->diagnostics().find("m.pbrt:2:9: error: cannot read included file \"nothere.pbrt\"") != std::string::npos);
}

TEST_CASE("version detection") {
  CHECK(parse_pbrt("WorldBegin\nMaterial \"matte\"\nWorldEnd\n")->scene.dialect == Dialect::PbrtV3);
  CHECK(parse_pbrt("WorldBegin\nMaterial \"diffuse\"\n")->scene.dialect == Dialect::PbrtV4);
  CHECK(parse_pbrt("Film \"rgb\"\nWorldBegin\n")->scene.dialect == Dialect::PbrtV4);
  CHECK(parse_pbrt("WorldBegin\nShape \"sphere\" \"bool x\" true\n")->scene.dialect == Dialect::PbrtV4);
  CHECK(parse_pbrt("# pbrt-v4 scene\nWorldBegin\nShape \"sphere\"\n")->scene.dialect == Dialect::PbrtV4);
  auto amb = parse_pbrt("WorldBegin\nShape \"sphere\"\n");
  CHECK(amb->scene.dialect == Dialect::PbrtV3);
  CHECK(amb->diagnostics().find("nothing in the file is specific to pbrt-v3 or pbrt-v4; read as pbrt-v3") !=
        std::string::npos);
  auto forced = parse_pbrt("WorldBegin\nMaterial \"matte\"\n", "f.pbrt", Dialect::PbrtV4);
  CHECK(forced->scene.dialect == Dialect::PbrtV4);
  CHECK(forced->diagnostics().find("read as pbrt-v4 as requested, but material 'matte' is pbrt-v3 syntax") !=
        std::string::npos);
}

TEST_CASE("gzip input that expands beyond the limit is a located error, for the file and for an Include") {
  fs::path d = temp_dir("gzip-limit");
  std::string big = "WorldBegin\n";
  while (big.size() < (size_t(2) << 20)) big += "# padding that compresses to almost nothing ..........................\n";
  write(d / "big.pbrt", big);
  REQUIRE(std::system(("gzip -c " + (d / "big.pbrt").string() + " > " + (d / "big.pbrt.gz").string()).c_str()) == 0);
  write(d / "main.pbrt", "WorldBegin\nInclude \"big.pbrt.gz\"\n");
  for (const char* f : {"big.pbrt.gz", "main.pbrt"}) {
    auto p = std::make_unique<Parsed>();
    pbrt::FrontendOptions o;
    o.max_gzip_bytes = size_t(1) << 20;  // 1 MiB; the file expands to 2
    p->ok = pbrt::parse_file((d / f).string(), p->scene, p->sm, p->diags, o);
    CHECK_FALSE(p->ok);
    CHECK_MESSAGE(p->diagnostics().find("expands beyond the limit of 1048576 bytes") != std::string::npos, p->diagnostics());
    if (std::string(f) == "main.pbrt") CHECK(p->diagnostics().find("main.pbrt:2:9") != std::string::npos);
  }
}

TEST_CASE("100,000 nested AttributeBegin blocks do not overflow the stack") {
  std::string s = "WorldBegin\n";
  for (int i = 0; i < 100000; ++i) s += "AttributeBegin\n";
  s += "Shape \"sphere\"\n";
  for (int i = 0; i < 100000; ++i) s += "AttributeEnd\n";
  auto p = parse_pbrt(std::move(s));
  CHECK(p->ok);
  CHECK(p->scene.shapes.size() == 1);
}

TEST_CASE("Include nesting is limited") {
  fs::path d = temp_dir("depth");
  for (int i = 0; i < 70; ++i) write(d / ("f" + std::to_string(i) + ".pbrt"), "Include \"f" + std::to_string(i + 1) + ".pbrt\"\n");
  write(d / "f70.pbrt", "Shape \"sphere\"\n");
  write(d / "main.pbrt", "WorldBegin\nInclude \"f0.pbrt\"\n");
  auto p = parse_pbrt_file((d / "main.pbrt").string());
  CHECK_FALSE(p->ok);
  CHECK(p->diagnostics().find("error: Include nesting deeper than 64 files") != std::string::npos);
}

TEST_CASE("Import: what the imported file does to the graphics state stays inside it (pbrt-v4)") {
  fs::path d = temp_dir("import");
  write(d / "main.pbrt", "WorldBegin\nImport \"i.pbrt\"\nShape \"disk\"\nNamedMaterial \"m\"\nShape \"sphere\"\n");
  write(d / "i.pbrt", "Translate 5 0 0\nMakeNamedMaterial \"m\" \"string type\" \"diffuse\"\nNamedMaterial \"m\"\nShape \"sphere\"\n");
  auto p = parse_pbrt_file((d / "main.pbrt").string());
  REQUIRE_MESSAGE(p->ok, p->diagnostics());
  auto& s = p->scene;
  REQUIRE(s.shapes.size() == 3);
  CHECK(s.shapes[0].object_to_world.start(0, 3) == 5);  // inside the import
  CHECK(s.shapes[1].object_to_world.start(0, 3) == 0);  // the Translate did not leak
  CHECK(s.shapes[1].material == kNone);                  // nor did the NamedMaterial
  CHECK(s.materials[s.shapes[2].material].name == "m");  // but the definition did
  CHECK(s.dialect == Dialect::PbrtV4);
  auto early = parse_pbrt("Import \"i.pbrt\"\nWorldBegin\n", (d / "x.pbrt").string());
  CHECK(early->diagnostics().find("error: Import is only allowed inside the world block") != std::string::npos);
}
