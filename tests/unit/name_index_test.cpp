// NameIndex (ir/name_index.hpp): the same answers as Scene::find_* (the last of equal names,
// kNone for none), elements appended after it was made included, and reset() after a rename.
#include <doctest/doctest.h>

#include <string>

#include "ir/name_index.hpp"

using namespace scenec;

namespace {
Material named(const std::string& n) {
  Material m;
  m.name = n;
  return m;
}
}  // namespace

TEST_CASE("NameIndex answers as Scene::find_material, appends included") {
  Scene s;
  for (const char* n : {"a", "b", "a", ""}) s.materials.push_back(named(n));
  NameIndex<Material> idx(s.materials);
  for (const char* n : {"a", "b", "", "c"}) CHECK(idx.find(n) == s.find_material(n));
  CHECK(idx.find("a") == 2);  // the last of equal names, as pbrt's redefinition
  CHECK(idx.find("c") == kNone);
  s.materials.push_back(named("c"));  // after the index was made
  s.materials.push_back(named("b"));
  CHECK(idx.find("c") == 4);
  CHECK(idx.find("b") == 5);
  for (int i = 0; i < 1000; ++i) s.materials.push_back(named("m" + std::to_string(i)));
  for (int i = 0; i < 1000; i += 37) CHECK(idx.find("m" + std::to_string(i)) == s.find_material("m" + std::to_string(i)));
}

TEST_CASE("NameIndex after a rename: reset() makes it answer for the new names") {
  Scene s;
  s.textures.resize(3);
  s.textures[0].name = "x";
  s.textures[1].name = "y";
  s.textures[2].name = "z";
  NameIndex<Texture> idx(s.textures);
  CHECK(idx.find("y") == 1);
  s.textures[1].name = "w";
  idx.reset();
  CHECK(idx.find("w") == 1);
  CHECK(idx.find("y") == kNone);
  CHECK(idx.find("z") == s.find_texture("z"));
}
