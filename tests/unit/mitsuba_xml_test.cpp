// The Mitsuba XML stage: includes, defaults and $substitution, ids and refs, and the
// located errors.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "frontend/mitsuba/xml_tree.hpp"
#include "tests/support/test_support.hpp"

using namespace scenec;
using namespace scenec::mitsuba;
namespace fs = std::filesystem;

namespace {
struct Loaded {
  SourceManager sm;
  DiagnosticEngine diags;
  std::unique_ptr<XmlScene> scene;
  std::string text() const { return diags.render_text(sm); }
};
std::unique_ptr<Loaded> load(std::string xml, XmlOptions o = {}) {
  auto l = std::make_unique<Loaded>();
  l->scene = load_xml_scene_text(std::move(xml), "s.xml", l->sm, l->diags, o);
  return l;
}
void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}
}  // namespace

TEST_CASE("versions, single quotes, ids") {
  auto l = load("<?xml version='1.0'?>\n<scene version='2.0.0'>\n  <bsdf type='diffuse' id='white'/>\n"
                "  <shape type='sphere'><ref id='white'/></shape>\n</scene>\n");
  REQUIRE_MESSAGE(l->scene, l->text());
  CHECK(l->scene->version.major == 2);
  CHECK(l->scene->version.is_v3_family());
  CHECK(l->scene->ids.count("white") == 1);
  REQUIRE(l->scene->root.children.size() == 2);
  CHECK(l->scene->root.children[1].children[0].tag == "ref");
  auto old = load("<scene version=\"0.5.0\"><integrator type=\"path\"/></scene>");
  REQUIRE(old->scene);
  CHECK_FALSE(old->scene->version.is_v3_family());
}

TEST_CASE("a version number past int's range is a located error, not an exception (fuzzing)") {
  auto l = load("<scene version=\"33333333333333333333.0.0\">\n  <integrator type=\"path\"/>\n</scene>\n");
  CHECK_FALSE(l->scene);
  CHECK(l->text().find("s.xml:1:1: error: scene version \"33333333333333333333.0.0\" is not of the form 0.6.0") != std::string::npos);
}

TEST_CASE("<default>, $name and -D") {
  const char* xml = "<scene version=\"3.0.0\">\n  <default name=\"spp\" value=\"16\"/>\n"
                    "  <sampler type=\"independent\"><integer name=\"sample_count\" value=\"$spp\"/></sampler>\n"
                    "  <integrator type=\"path\"><integer name=\"max_depth\" value=\"${depth}\"/></integrator>\n</scene>\n";
  auto missing = load(xml);
  CHECK_FALSE(missing->scene);
  CHECK(missing->text().find("s.xml:4:27: error: parameter $depth is not defined (give a <default> or -Ddepth=value)") !=
        std::string::npos);
  XmlOptions o;
  o.defines["depth"] = "5";
  o.defines["spp"] = "64";  // -D beats <default>
  auto l = load(xml, o);
  REQUIRE_MESSAGE(l->scene, l->text());
  CHECK(*l->scene->root.children[0].children[0].attribute("value") == "64");
  CHECK(*l->scene->root.children[1].children[0].attribute("value") == "5");
}

TEST_CASE("located errors: unknown tags, malformed XML, duplicate ids, dangling refs") {
  auto u = load("<scene version=\"0.6.0\">\n  <shape type=\"obj\"><flaot name=\"x\" value=\"1\"/></shape>\n</scene>");
  CHECK_FALSE(u->scene);
  CHECK(u->text().find("s.xml:2:21: error: unknown tag <flaot>") != std::string::npos);
  auto m = load("<scene version=\"0.6.0\">\n  <shape type=\"obj\">\n</scene>");
  CHECK_FALSE(m->scene);
  CHECK(m->text().find("error: malformed XML") != std::string::npos);
  auto d = load("<scene version=\"0.6.0\">\n<bsdf type=\"diffuse\" id=\"a\"/>\n<bsdf type=\"diffuse\" id=\"a\"/>\n</scene>");
  CHECK_FALSE(d->scene);
  CHECK(d->text().find("s.xml:3:1: error: id \"a\" is defined twice") != std::string::npos);
  CHECK(d->text().find("s.xml:2:1: note: first defined here") != std::string::npos);
  auto r = load("<scene version=\"0.6.0\">\n<shape type=\"sphere\"><ref id=\"nope\"/></shape>\n</scene>");
  CHECK_FALSE(r->scene);
  CHECK(r->text().find("s.xml:2:22: error: <ref id=\"nope\"> names nothing") != std::string::npos);
  auto n = load("<scene>\n</scene>");
  CHECK(n->text().find("s.xml:1:1: error: <scene> has no version attribute") != std::string::npos);
  auto w = load("<shape version=\"0.6.0\"/>");
  CHECK(w->text().find("error: the root element is <shape>, not <scene>") != std::string::npos);
}

TEST_CASE("<include> splices a file in; cycles and missing files are located errors") {
  fs::path d = fs::temp_directory_path() / "scenec-test-xml";
  fs::remove_all(d);
  write(d / "main.xml", "<scene version=\"3.0.0\">\n  <include filename=\"parts/a.xml\"/>\n  <shape type=\"sphere\"/>\n</scene>\n");
  write(d / "parts/a.xml", "<scene version=\"3.0.0\">\n  <include filename=\"b.xml\"/>\n</scene>\n");  // relative to a.xml
  write(d / "parts/b.xml", "<scene version=\"3.0.0\"><bsdf type=\"diffuse\" id=\"w\"/></scene>\n");
  Loaded l;
  l.scene = load_xml_scene((d / "main.xml").string(), l.sm, l.diags);
  REQUIRE_MESSAGE(l.scene, l.text());
  REQUIRE(l.scene->root.children.size() == 2);
  CHECK(l.scene->root.children[0].tag == "bsdf");
  CHECK(l.sm.format(l.scene->root.children[0].loc) == "b.xml:1:24");
  write(d / "c1.xml", "<scene version=\"3.0.0\">\n<include filename=\"c2.xml\"/>\n</scene>");
  write(d / "c2.xml", "<scene version=\"3.0.0\">\n<include filename=\"c1.xml\"/>\n</scene>");
  Loaded c;
  c.scene = load_xml_scene((d / "c1.xml").string(), c.sm, c.diags);
  CHECK_FALSE(c.scene);
  CHECK(c.text().find("c2.xml:2:1: error: <include> cycle: \"c1.xml\" includes itself") != std::string::npos);
  write(d / "m.xml", "<scene version=\"3.0.0\">\n<include filename=\"none.xml\"/>\n</scene>");
  Loaded m;
  m.scene = load_xml_scene((d / "m.xml").string(), m.sm, m.diags);
  CHECK(m.text().find("m.xml:2:1: error: cannot read included file \"none.xml\"") != std::string::npos);
}

TEST_CASE("shared corpus: every Mitsuba scene reads into one tree") {
  std::string root = scenec::test::shared_corpus_dir();
  if (root.empty()) {
    MESSAGE("../shared/corpus not found: skipped");
    return;
  }
  size_t scenes = 0, ok = 0, missing = 0;
  for (auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().extension() != ".xml") continue;
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    // Fragments meant to be included (MANIFEST.md: entry points are outside include/ and
    // fragments/ folders) refer to ids their includer defines.
    std::string ps = e.path().generic_string();
    if (ss.str().find("<scene") == std::string::npos || ps.find("/include/") != std::string::npos ||
        ps.find("/fragments/") != std::string::npos)
      continue;
    ++scenes;
    Loaded l;
    l.scene = load_xml_scene(e.path().string(), l.sm, l.diags);
    if (l.scene) {
      ++ok;
      continue;
    }
    bool absent = false;
    for (auto& d : l.diags.all())
      if (d.group == Group::Io || d.message.find("is not defined (give a <default>") != std::string::npos) absent = true;
    if (absent) ++missing;
    else FAIL_CHECK(e.path().string() << ": " << l.text());
  }
  std::cout << "[corpus] " << scenes << " Mitsuba XML files; " << ok << " read; " << missing
            << " need files or -D parameters that are not in the corpus\n";
  CHECK(scenes > 0);
}

TEST_CASE("<alias>: a second name for an object, resolved before lowering") {
  scenec::SourceManager sm;
  scenec::DiagnosticEngine d;
  auto x = scenec::mitsuba::load_xml_scene_text(R"(<scene version="0.6.0">
    <bsdf type="diffuse" id="wood"/>
    <alias id="wood" as="floor"/>
    <shape type="sphere"><ref id="floor"/></shape>
  </scene>)", "a.xml", sm, d);
  REQUIRE(x);
  CHECK(d.error_count() == 0);
  const auto& shape = x->root.children.back();
  CHECK(*shape.children[0].attribute("id") == "wood");
  auto bad = scenec::mitsuba::load_xml_scene_text(R"(<scene version="0.6.0"><alias id="nothing" as="x"/></scene>)", "b.xml", sm, d);
  CHECK(!bad);
  CHECK(d.render_text(sm).find("<alias id=\"nothing\"> names nothing") != std::string::npos);
}
