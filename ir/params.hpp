// Typed parameter lists: what a plugin (camera, shape, material, ...) was given.
// Every entity keeps the parameters as written, so a same-format round trip loses
// nothing, and records which ones something looked up, so that lint can report the
// ones nothing read (pbrt-v4's "unused parameter").
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ir/source_loc.hpp"

namespace scenec {

// Canonical parameter types. Spellings that mean the same thing ("color"/"rgb",
// "point"/"point3", "normal"/"normal3") map to one type; the spelling is kept for lint.
enum class ParamType : uint8_t {
  Integer, Float, Point2, Vector2, Point3, Vector3, Normal3,
  Rgb, Xyz, Spectrum, Blackbody, Bool, String, Texture,
};

std::string_view param_type_name(ParamType t);  // canonical pbrt-v4 spelling
// Number of floats per element (3 for point3), 1 for scalars.
int param_type_arity(ParamType t);
bool param_type_is_numeric(ParamType t);

struct Param {
  ParamType type = ParamType::Float;
  std::string name;
  // As written ("color") when that is not the canonical spelling; a static string (a
  // scene has a parameter per value list, so this stays small).
  std::string_view spelled_type;
  SourceLoc loc;  // of the "type name" string
  // Exactly one of these is filled, by type: Integer and Bool (0 or 1) -> ints; String and
  // Texture -> strings; Spectrum -> floats (sampled pairs) or strings (named or file);
  // every other type -> floats.
  std::vector<float> floats;
  std::vector<int32_t> ints;
  std::vector<std::string> strings;
  mutable bool looked_up = false;

  size_t value_count() const { return floats.size() + ints.size() + strings.size(); }
};

class ParamList {
 public:
  std::vector<Param>& items() { return items_; }
  const std::vector<Param>& items() const { return items_; }
  bool empty() const { return items_.empty(); }
  size_t size() const { return items_.size(); }

  // Lookups mark the parameter as used.
  const Param* find(std::string_view name) const;
  Param* find(std::string_view name);
  const Param* find(std::string_view name, ParamType type) const;
  bool has(std::string_view name) const { return find(name) != nullptr; }
  // The same lookup without marking the parameter used: for passes that observe a scene
  // (the environment-map marks, scenec diff) and must not change what is reported unused.
  const Param* peek(std::string_view name) const;

  std::optional<float> get_float(std::string_view name) const;
  std::optional<int32_t> get_int(std::string_view name) const;
  std::optional<bool> get_bool(std::string_view name) const;
  std::optional<std::string> get_string(std::string_view name) const;
  float float_or(std::string_view name, float def) const { return get_float(name).value_or(def); }

  // Lists stay exactly as long as they are (a big scene has one per shape and material):
  // growing by one reallocates a handful of parameters, never leaves slack.
  void add(Param p) {
    if (items_.size() == items_.capacity()) items_.reserve(items_.size() + 1);
    items_.push_back(std::move(p));
  }
  // Replaces the parameter of that name (any type), or adds it.
  void set(Param p);
  bool erase(std::string_view name);
  bool rename(std::string_view from, std::string_view to);

  static Param make_float(std::string name, std::vector<float> v, SourceLoc loc = {});
  static Param make_int(std::string name, std::vector<int32_t> v, SourceLoc loc = {});
  static Param make_bool(std::string name, bool v, SourceLoc loc = {});
  static Param make_string(std::string name, std::vector<std::string> v, SourceLoc loc = {});
  static Param make_typed(ParamType t, std::string name, std::vector<float> v, SourceLoc loc = {});
  // A reference to the texture named `texture`.
  static Param make_texture(std::string name, std::string texture, SourceLoc loc = {});
  // Mitsuba's <ref name=.. id=..> to an object that is not a texture (a nested BSDF).
  static Param make_ref(std::string name, std::string id, SourceLoc loc = {});

 private:
  std::vector<Param> items_;
};

}  // namespace scenec
