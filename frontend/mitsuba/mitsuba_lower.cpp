#include "frontend/mitsuba/mitsuba_lower.hpp"

#include <charconv>
#include <filesystem>

#include <fmt/format.h>

#include "frontend/mitsuba/xml_values.hpp"
#include "ir/name_index.hpp"
#include "ir/matrix_param.hpp"
#include "ir/number_format.hpp"

namespace scenec::mitsuba {
namespace {

bool is_value_tag(std::string_view t) {
  for (std::string_view v : {"integer", "float", "boolean", "string", "rgb", "srgb", "color", "spectrum", "blackbody",
                             "point", "vector", "transform", "animation"})
    if (t == v) return true;
  return false;
}

class Lowerer {
 public:
  Lowerer(const XmlScene& x, Scene& s, DiagnosticEngine& d, const SourceManager* sm) : x_(x), s_(s), d_(d), sm_(sm) {}

  bool run() {
    s_.dialect = x_.version.is_v3_family() ? Dialect::Mitsuba3 : Dialect::Mitsuba06;
    s_.world_seen = true;
    for (const XmlNode& c : x_.root.children) top(c);
    return d_.error_count() == errors_before_;
  }

 private:
  std::string attr(const XmlNode& n, const char* name) const {
    const std::string* v = n.attribute(name);
    return v ? *v : std::string();
  }

  // Names for nested objects: the id if the file gave one, else parent_tag_index (only
  // letters, digits and '_', so that a backend can print it as an id).
  std::string entity_name(const XmlNode& n, const std::string& parent, size_t index) {
    std::string id = attr(n, "id");
    if (!id.empty()) return id;
    return fmt::format("{}{}{}_{}", parent, parent.empty() ? "" : "_", n.tag, index);
  }

  // One value tag (<float name=.. value=..>) as an IR parameter; false if it is not one.
  bool value(const XmlNode& v, ParamList& out) {
    Param p;
    p.name = attr(v, "name");
    p.loc = v.loc;
    const std::string val = attr(v, "value");
    auto numbers = [&](size_t want, std::string_view text = {}) {
      std::string bad;
      auto n = parse_numbers(text.empty() ? std::string_view(val) : text, &bad);
      if (!n || (want && n->size() != want)) {
        d_.error(Group::Invalid, v.loc, p.name,
                 fmt::format("<{} name=\"{}\"> value \"{}\" is not {} number{}{}", v.tag, p.name, val,
                             want ? std::to_string(want) : "a list of", want == 1 ? "" : "s",
                             bad.empty() ? "" : fmt::format(" (\"{}\" is not a finite single-precision number)", bad)));
        return false;
      }
      for (double x : *n) p.floats.push_back(float(x));
      return true;
    };
    if (v.tag == "float") { p.type = ParamType::Float; if (!numbers(1)) return true; }
    else if (v.tag == "integer") {
      p.type = ParamType::Integer;
      int32_t i;
      if (!parse_int(val, i)) { d_.error(Group::Invalid, v.loc, p.name, fmt::format("<integer name=\"{}\"> value \"{}\" is not an integer", p.name, val)); return true; }
      p.ints.push_back(i);
    } else if (v.tag == "boolean") {
      p.type = ParamType::Bool;
      auto b = parse_boolean(val);
      if (!b) { d_.error(Group::Invalid, v.loc, p.name, fmt::format("<boolean name=\"{}\"> value \"{}\" is neither true nor false", p.name, val)); return true; }
      p.ints.push_back(*b);
    } else if (v.tag == "string") { p.type = ParamType::String; p.strings.push_back(val); }
    else if (v.tag == "rgb" || v.tag == "srgb" || v.tag == "color") {
      p.type = ParamType::Rgb;
      if (v.tag != "rgb") p.spelled_type = v.tag == "srgb" ? "srgb" : "color";
      if (!val.empty() && val[0] == '#') {  // Mitsuba 0.6 accepts #rrggbb
        for (int k = 0; k < 3 && val.size() == 7; ++k) {
          unsigned byte = 0;  // unsigned: from_chars then takes no sign
          const char* from = val.data() + 1 + 2 * k;
          if (auto r = std::from_chars(from, from + 2, byte, 16); r.ec == std::errc() && r.ptr == from + 2)
            p.floats.push_back(float(byte) / 255.f);
        }
        if (p.floats.size() != 3) {
          d_.error(Group::Invalid, v.loc, p.name, fmt::format("<{}> value \"{}\" is not #rrggbb (six hexadecimal digits)", v.tag, val));
          return true;
        }
      } else {
        if (!numbers(0)) return true;
        if (p.floats.size() == 1) p.floats = {p.floats[0], p.floats[0], p.floats[0]};
        if (p.floats.size() != 3) { d_.error(Group::Invalid, v.loc, p.name, fmt::format("<{}> needs one or three values", v.tag)); return true; }
      }
    } else if (v.tag == "spectrum") {
      p.type = ParamType::Spectrum;
      if (const std::string* f = v.attribute("filename")) p.strings.push_back(*f);
      else if (val.find(':') != std::string::npos) {  // "400:0.1, 500:0.2"
        p.spelled_type = "wavelengths";  // pairs, not a list of values
        std::string flat = val;
        for (char& c : flat) if (c == ':') c = ' ';
        if (!numbers(0, flat)) return true;
      } else if (!numbers(0)) return true;
    } else if (v.tag == "blackbody") {
      p.type = ParamType::Blackbody;
      bool ok = true;
      std::string t = attr(v, "temperature");
      float temp;
      if (!t.empty() && t.back() == 'K') t.pop_back();
      if (!parse_float(t, temp)) ok = false;
      if (!ok) { d_.error(Group::Invalid, v.loc, p.name, "<blackbody> needs a temperature"); return true; }
      p.floats.push_back(temp);
      if (const std::string* sc = v.attribute("scale")) { float f; if (parse_float(*sc, f)) p.floats.push_back(f); }
    } else if (v.tag == "point" || v.tag == "vector") {
      p.type = v.tag == "point" ? ParamType::Point3 : ParamType::Vector3;
      if (!val.empty()) { if (!numbers(3)) return true; }
      else for (const char* c : {"x", "y", "z"}) { float f = 0; parse_float(attr(v, c), f); p.floats.push_back(f); }
    } else if (v.tag == "transform") {
      // A named transform other than the plugin's to_world (e.g. a texture's to_uv).
      p = make_matrix_param(p.name, compose_transform(v, d_), p.loc);
    } else if (v.tag == "animation") {
      d_.warning(Group::Unsupported, v.loc, "animation",
                 fmt::format("<animation name=\"{}\">: only an object's toWorld can be animated here: dropped", p.name));
      return true;
    } else {
      return false;
    }
    out.add(std::move(p));
    return true;
  }

  bool is_to_world(const XmlNode& c) const {
    std::string n = attr(c, "name");
    return (c.tag == "transform" || c.tag == "animation") && (n == "toWorld" || n == "to_world");
  }

  // toWorld as a <transform> or, in Mitsuba 0.6, an <animation> of <transform time="t">
  // keyframes. The IR holds two ends at the scene's transform times (pbrt's TransformTimes),
  // so the first and last keyframes are kept: Mitsuba 0.6 and pbrt both interpolate
  // translation, rotation (slerp) and scale between them.
  AnimatedTransform to_world_of(const XmlNode& c) {
    if (c.tag == "transform") {
      Mat4 m = compose_transform(c, d_);
      return AnimatedTransform(m, m);
    }
    std::vector<std::pair<double, Mat4>> keys;
    for (const XmlNode& k : c.children) {
      float t = 0;
      if (k.tag != "transform" || !parse_float(attr(k, "time"), t)) {
        d_.error(Group::Invalid, k.loc, "animation", "<animation> holds <transform time=\"...\"> keyframes only");
        continue;
      }
      if (!keys.empty() && t <= keys.back().first) {
        d_.error(Group::Invalid, k.loc, "animation", "<animation> keyframe times must increase (Mitsuba 0.6 refuses others)");
        continue;
      }
      keys.emplace_back(t, compose_transform(k, d_));
    }
    if (keys.empty()) {
      d_.error(Group::Invalid, c.loc, "animation", "<animation> without keyframes");
      return {};
    }
    if (keys.size() > 2)
      d_.warning(Group::Approximated, c.loc, "animation",
                 fmt::format("<animation> with {} keyframes: the first (time {}) and the last (time {}) are kept, "
                             "the motion between them becomes one interpolation", keys.size(), keys.front().first,
                             keys.back().first));
    RenderOptions& r = s_.render;
    const double t0 = keys.front().first, t1 = keys.back().first;
    if (keys.size() > 1) {
      if (r.transform_times_given && (r.shutter_open != t0 || r.shutter_close != t1))
        d_.warning(Group::Approximated, c.loc, "animation",
                   fmt::format("<animation> keyframes at {}..{}, an earlier one at {}..{}: the IR keeps one time range, "
                               "the earlier one", t0, t1, r.shutter_open, r.shutter_close));
      else {
        r.shutter_open = t0;
        r.shutter_close = t1;
        r.transform_times_given = true;
        r.transform_times_loc = c.loc;
      }
    }
    return AnimatedTransform(keys.front().second, keys.back().second);
  }

  // A plugin's parameters and nested objects. Nested objects become entities, referred to
  // by a "ref" string parameter named by the child's name attribute (or its tag).
  void plugin_body(const XmlNode& n, Plugin& p, const std::string& self, AnimatedTransform* to_world, Shape* shape) {
    p.type = attr(n, "type");
    p.loc = n.loc;
    size_t index = 0;
    for (const XmlNode& c : n.children) {
      if (to_world && is_to_world(c)) {
        *to_world = to_world_of(c);
        continue;
      }
      if (is_value_tag(c.tag) && value(c, p.params)) continue;
      if (c.tag == "ref") {
        std::string target = attr(c, "id");
        if (shape && is_material_ref(target)) {
          shape->material = materials_.find(target);
          continue;
        }
        const std::string rname = attr(c, "name");
        if (shape && (rname == "interior" || rname == "exterior") && media_.find(target) != kNone) {
          (rname == "exterior" ? shape->outside_medium : shape->inside_medium) = target;
          continue;
        }
        if (textures_.find(target) != kNone) {  // the same parameter a nested <texture> gives
          p.params.add(ParamList::make_texture(rname, target, c.loc));
          continue;
        }
        // A reference to an object the IR keeps inside its user (an area emitter, a sampler,
        // a film...): lowered here as if it were written here.
        auto it = x_.ids.find(target);
        if (it != x_.ids.end() && lowered_where_used(*it->second)) {
          nested(n, *it->second, p, self, index, shape, rname);
          continue;
        }
        // An unnamed <ref> to a BSDF reads like a nested <bsdf>: named "bsdf".
        add_ref(p, !rname.empty() ? rname : is_material_ref(target) ? "bsdf" : "ref", target, c.loc);
        continue;
      }
      nested(n, c, p, self, index, shape, attr(c, "name"));
    }
  }

  // Objects that exist only inside the object using them (no IR entity of their own).
  static bool lowered_where_used(const XmlNode& n) {
    return n.tag == "sampler" || n.tag == "film" || n.tag == "rfilter" ||
           (n.tag == "emitter" && n.attribute("type") && *n.attribute("type") == "area");
  }

  // An object nested in `n` (or referenced from it): `name` is its name attribute there.
  void nested(const XmlNode& n, const XmlNode& c, Plugin& p, const std::string& self, size_t& index, Shape* shape,
              const std::string& name) {
    {
      std::string child = entity_name(c, self, index++);
      if (c.tag == "bsdf") {
        uint32_t m = material(c, child);
        if (shape) shape->material = m;
        else add_ref(p, name.empty() ? "bsdf" : name, s_.materials[m].name, c.loc);
      } else if (c.tag == "texture") {
        texture(c, child);
        p.params.add(ParamList::make_texture(name, child, c.loc));
      } else if (c.tag == "emitter" && shape) {
        AreaLight a;
        plugin_body(c, a, child, nullptr, nullptr);
        s_.area_lights.push_back(std::move(a));
        shape->area_light = uint32_t(s_.area_lights.size() - 1);
      } else if (c.tag == "medium" && shape) {
        medium(c, child);
        (name == "exterior" ? shape->outside_medium : shape->inside_medium) = child;
      } else if (c.tag == "phase" && medium_) {
        medium_->phase = Plugin{};
        Medium* m = medium_;
        medium_ = nullptr;  // a phase function nests nothing we read
        plugin_body(c, *m->phase, child, nullptr, nullptr);
        medium_ = m;
      } else if (c.tag == "integrator" && n.tag == "integrator" && !s_.render.inner_integrator) {
        // moment, aov and stokes render the integrator they hold (one level of them).
        s_.render.inner_integrator = Plugin{};
        plugin_body(c, *s_.render.inner_integrator, child, nullptr, nullptr);
      } else if (c.tag == "sampler" || c.tag == "film" || c.tag == "rfilter") {
        auto& slot = c.tag == "sampler" ? s_.render.sampler : c.tag == "film" ? s_.render.film : s_.render.filter;
        slot = Plugin{};
        plugin_body(c, *slot, child, nullptr, nullptr);
      } else {
        // phase functions, volumes, nested emitters of non-shapes, ...: kept as entities
        // of the medium table would be wrong; say what is not read yet.
        d_.warning(Group::Unsupported, c.loc, c.tag,
                   fmt::format("<{}> nested in <{}> is not read yet: dropped", c.tag, n.tag));
      }
    }
  }

  bool is_material_ref(const std::string& id) { return materials_.find(id) != kNone; }

  void add_ref(Plugin& p, const std::string& name, const std::string& target, SourceLoc loc) {
    p.params.add(ParamList::make_ref(name, target, loc));
  }

  uint32_t material(const XmlNode& n, const std::string& name) {
    Material m;
    m.name = name;
    plugin_body(n, m, name, nullptr, nullptr);
    s_.materials.push_back(std::move(m));
    uint32_t i = uint32_t(s_.materials.size() - 1);
    s_.order.push_back({EntityRef::Kind::Material, i});
    return i;
  }
  void texture(const XmlNode& n, const std::string& name) {
    Texture t;
    t.name = name;
    t.cls = Texture::Class::Spectrum;
    plugin_body(n, t, name, &t.object_to_world, nullptr);
    s_.textures.push_back(std::move(t));
    s_.order.push_back({EntityRef::Kind::Texture, uint32_t(s_.textures.size() - 1)});
  }
  void medium(const XmlNode& n, const std::string& name) {
    if (media_.find(name) != kNone) return;
    Medium m;
    m.name = name;
    Medium* outer = medium_;
    medium_ = &m;
    plugin_body(n, m, name, &m.medium_to_world, nullptr);
    medium_ = outer;
    s_.media.push_back(std::move(m));
    s_.order.push_back({EntityRef::Kind::Medium, uint32_t(s_.media.size() - 1)});
  }

  void top(const XmlNode& n) {
    size_t index = top_index_++;
    std::string name = entity_name(n, "", index);
    if (!attr(n, "id").empty() && lowered_where_used(n)) {
      // A definition for <ref>s (an area emitter, a sampler...): lowered where it is used.
      return;
    }
    if (n.tag == "sensor" || n.tag == "camera") {
      Camera c;
      AnimatedTransform to_world;
      plugin_body(n, c, name, &to_world, nullptr);
      Mat4 flip = Mat4::Identity();
      flip(0, 0) = -1;  // Mitsuba's camera +x is the image left; the IR's is the right
      c.camera_to_world = AnimatedTransform(to_world.start * flip, to_world.end() * flip);
      // A medium referenced from the sensor, under any name (Mitsuba 0.6's and 3's sensors
      // take any medium child as the one they sit in; "exterior" is usual, none is common):
      // the medium the camera sits in.
      for (auto it = c.params.items().begin(); it != c.params.items().end(); ++it)
        if (it->spelled_type == "ref" && !it->strings.empty() && media_.find(it->strings[0]) != kNone) {
          c.medium = it->strings[0];
          c.params.items().erase(it);
          break;
        }
      s_.render.camera = std::move(c);
    } else if (n.tag == "integrator") {
      s_.render.integrator = Plugin{};
      plugin_body(n, *s_.render.integrator, name, nullptr, nullptr);
    } else if (n.tag == "bsdf") {
      material(n, name);
    } else if (n.tag == "texture") {
      texture(n, name);
    } else if (n.tag == "medium") {
      medium(n, name);
    } else if (n.tag == "emitter" || n.tag == "luminaire") {
      Light l;
      plugin_body(n, l, name, &l.light_to_world, nullptr);
      s_.lights.push_back(std::move(l));
      s_.order.push_back({EntityRef::Kind::Light, uint32_t(s_.lights.size() - 1)});
    } else if (n.tag == "shape" && attr(n, "type") == "shapegroup") {
      // An object definition: its shapes, instanced by <shape type="instance">.
      ObjectDef od{name, n.loc, {}};
      size_t index = 0;
      for (const XmlNode& c : n.children) {
        if (c.tag != "shape") {
          d_.warning(Group::Unsupported, c.loc, c.tag, fmt::format("<{}> in a shapegroup is ignored (Mitsuba reads shapes only)", c.tag));
          continue;
        }
        Shape sh;
        plugin_body(c, sh, entity_name(c, name, index++), &sh.object_to_world, &sh);
        od.shapes.push_back(std::move(sh));
      }
      s_.objects.push_back(std::move(od));
      s_.order.push_back({EntityRef::Kind::Object, uint32_t(s_.objects.size() - 1)});
    } else if (n.tag == "shape" && attr(n, "type") == "instance") {
      Instance in;
      in.loc = n.loc;
      for (const XmlNode& c : n.children) {
        if (is_to_world(c)) {
          in.instance_to_world = to_world_of(c);
        } else if (c.tag == "ref" && s_.find_object(attr(c, "id")) != kNone) {
          in.object = s_.find_object(attr(c, "id"));
        } else {
          d_.warning(Group::Unsupported, c.loc, c.tag, fmt::format("<{}> in an instance is ignored", c.tag));
        }
      }
      if (in.object == kNone) {
        d_.error(Group::Invalid, n.loc, "instance", "an instance needs a <ref> to a shapegroup");
        return;
      }
      s_.instances.push_back(std::move(in));
      s_.order.push_back({EntityRef::Kind::Instance, uint32_t(s_.instances.size() - 1)});
    } else if (n.tag == "shape") {
      Shape sh;
      plugin_body(n, sh, name, &sh.object_to_world, &sh);
      s_.shapes.push_back(std::move(sh));
      s_.order.push_back({EntityRef::Kind::Shape, uint32_t(s_.shapes.size() - 1)});
    } else if (n.tag == "ref") {
      d_.warning(Group::Unsupported, n.loc, "ref", "a top-level <ref> is not read yet: dropped");
    } else if (n.tag == "alias") {
      // Resolved by the XML stage: references through it name the object itself.
    } else if (n.tag == "path") {
      // Mitsuba prepends the folder to its file resolver, relative to the file that says it.
      std::filesystem::path dir(attr(n, "value"));
      if (dir.is_relative() && n.loc.valid() && sm_)
        dir = reference_folder(sm_->entry(n.loc.file).path) / dir;
      s_.search_paths.insert(s_.search_paths.begin(), dir.lexically_normal().string());
    } else if (n.tag == "null") {
      d_.note(Group::Unsupported, n.loc, n.tag, "<null> is not used yet");
    } else {
      d_.warning(Group::Unsupported, n.loc, n.tag, fmt::format("top-level <{}> is not read yet: dropped", n.tag));
    }
  }

  const XmlScene& x_;
  Scene& s_;
  // The scene's definitions by name: every <ref> is looked up, and lowering only appends.
  NameIndex<Material> materials_{s_.materials};
  NameIndex<Texture> textures_{s_.textures};
  NameIndex<Medium> media_{s_.media};
  DiagnosticEngine& d_;
  const SourceManager* sm_;
  size_t top_index_ = 0;
  Medium* medium_ = nullptr;  // the medium whose body is being lowered
  size_t errors_before_ = d_.error_count();
};

}  // namespace

bool lower_scene(const XmlScene& xml, Scene& scene, DiagnosticEngine& diags, const SourceManager* sm) {
  Lowerer l(xml, scene, diags, sm);
  return l.run();
}

}  // namespace scenec::mitsuba
