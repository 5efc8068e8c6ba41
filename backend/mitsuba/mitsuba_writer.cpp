#include "backend/mitsuba/mitsuba_writer.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "ir/matrix_param.hpp"
#include "ir/number_format.hpp"

namespace scenec {
namespace {

void append_escaped(std::string& out, std::string_view s) {
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
}

class Writer {
 public:
  Writer(const Scene& s, OutputSink& out, const MitsubaWriteOptions& o) : s_(s), o_(o), out_(out), b_(out.buffer()) {}

  void run() {
    b_ += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
    if (!o_.header_comment.empty()) {
      b_ += "<!-- ";
      // "--" may not appear inside an XML comment.
      std::string c = o_.header_comment;
      for (size_t i; (i = c.find("--")) != std::string::npos;) c.replace(i, 2, "- -");
      b_ += c;
      b_ += " -->\n";
    }
    b_ += fmt::format("<scene version=\"{}\">\n", v3() ? "3.0.0" : "0.6.0");
    ++indent_;
    const RenderOptions& r = s_.render;
    // Media first: the sensor may sit in one, and a <ref> must follow what it names.
    for (const EntityRef& e : s_.order)
      if (e.kind == EntityRef::Kind::Medium) medium(s_.media[e.index]);
    if (r.integrator) {
      open("integrator", *r.integrator, {});
      if (r.inner_integrator) {
        open("integrator", *r.inner_integrator, {});
        close("integrator");
      }
      close("integrator");
    }
    if (r.camera) sensor(*r.camera);
    for (const EntityRef& e : s_.order) entity(e);
    --indent_;
    b_ += "</scene>\n";
    out_.maybe_flush();
  }

 private:
  bool v3() const { return o_.target == Dialect::Mitsuba3; }
  const char* to_world_name() const { return v3() ? "to_world" : "toWorld"; }
  void pad() { b_.append(size_t(indent_) * 4, ' '); }

  // <tag type="..." [id="..."]> and the parameters; the caller adds children and close().
  void open(std::string_view tag, const Plugin& p, std::string_view id) {
    pad();
    b_ += '<';
    b_ += tag;
    b_ += " type=\"";
    append_escaped(b_, p.type);
    b_ += '"';
    if (!id.empty()) {
      b_ += " id=\"";
      append_escaped(b_, id);
      b_ += '"';
    }
    b_ += ">\n";
    just_opened_ = b_.size();
    ++indent_;
    current_ = &p;
    for (const Param& q : p.params.items()) param(q);
  }
  void close(std::string_view tag) {
    --indent_;
    if (b_.size() == just_opened_) {  // nothing inside: <tag type=".."/>
      b_.resize(b_.size() - 2);
      b_ += "/>\n";
      just_opened_ = std::string::npos;
      out_.maybe_flush();
      return;
    }
    pad();
    b_ += "</";
    b_ += tag;
    b_ += ">\n";
    out_.maybe_flush();
  }

  void numbers(const std::vector<float>& v, size_t from, size_t to, std::string_view sep) {
    for (size_t i = from; i < to; ++i) {
      if (i > from) b_ += sep;
      append_float(b_, v[i], o_.digits);
    }
  }
  // `exact`: in double precision. The camera's to_world is the inverse of pbrt's
  // world-to-camera matrix; printed at float precision, each conversion back and forth would
  // move it by an ulp (renderers still read what they read; scenec's own round trips are then
  // stable: tests/hard_cases_test.sh).
  void matrix(const Mat4& m, bool exact = false) {
    pad();
    b_ += "<matrix value=\"";
    // Every entry as it is, tiny ones too: reading the file back gives the same matrix.
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        if (r || c) b_ += ' ';
        // A double within a few ulps of a float value is that value (1.0000000000000002 is 1).
        const double v = m(r, c);
        if (exact && std::abs(v - double(float(v))) > 8 * std::numeric_limits<double>::epsilon() * std::abs(v)) append_double(b_, v, o_.digits);
        else append_as_float(b_, v, o_.digits);
      }
    b_ += "\"/>\n";
  }
  void transform(std::string_view name, const Mat4& m, bool exact = false) {
    pad();
    b_ += "<transform name=\"";
    b_ += name;
    b_ += "\">\n";
    ++indent_;
    matrix(m, exact);
    --indent_;
    pad();
    b_ += "</transform>\n";
  }
  // Mitsuba 0.6 animates toWorld with keyframes at the scene's transform times; Mitsuba 3
  // has no <animation>, so the start stands for both there (the version and conversion
  // passes report that before the scene gets here).
  void to_world(const AnimatedTransform& t, const Mat4& post = Mat4::Identity(), bool exact = false) {
    if (t.animated() && !v3()) {
      pad();
      b_ += fmt::format("<animation name=\"{}\">\n", to_world_name());
      ++indent_;
      for (int k = 0; k < 2; ++k) {
        pad();
        b_ += "<transform time=\"";
        append_as_float(b_, float(k ? s_.render.shutter_close : s_.render.shutter_open), o_.digits);
        b_ += "\">\n";
        ++indent_;
        matrix((k ? t.end() : t.start) * post, exact);
        --indent_;
        pad();
        b_ += "</transform>\n";
      }
      --indent_;
      pad();
      b_ += "</animation>\n";
      return;
    }
    if (t.is_identity() && post == Mat4::Identity()) return;
    transform(to_world_name(), t.start * post, exact);
  }
  void ref(std::string_view name, std::string_view id) {
    pad();
    b_ += "<ref";
    if (!name.empty()) {
      b_ += " name=\"";
      append_escaped(b_, name);
      b_ += '"';
    }
    b_ += " id=\"";
    append_escaped(b_, id);
    b_ += "\"/>\n";
  }
  void tag_open(std::string_view tag, std::string_view name) {
    pad();
    b_ += '<';
    b_ += tag;
    b_ += " name=\"";
    append_escaped(b_, name);
    b_ += '"';
  }

  bool repeated(const std::string& name) const {
    size_t n = 0;
    for (const Param& q : current_->params.items()) n += q.name == name;
    return n > 1;
  }

  void param(const Param& p) {
    switch (p.type) {
      case ParamType::Float:
        if (auto m = matrix_param_value(p)) {
          transform(p.name, *m);
          return;
        }
        tag_open("float", p.name);
        b_ += " value=\"";
        numbers(p.floats, 0, p.floats.size(), " ");
        b_ += "\"/>\n";
        return;
      case ParamType::Integer:
        for (int32_t i : p.ints) {
          tag_open("integer", p.name);
          b_ += fmt::format(" value=\"{}\"/>\n", i);
        }
        return;
      case ParamType::Bool:
        for (int32_t i : p.ints) {
          tag_open("boolean", p.name);
          b_ += i ? " value=\"true\"/>\n" : " value=\"false\"/>\n";
        }
        return;
      case ParamType::String:
        for (const std::string& v : p.strings) {
          if (p.spelled_type == "ref") {
            // Unnamed when the name says nothing or repeats (blendbsdf's two "bsdf"s):
            // Mitsuba 3 refuses a property name given twice.
            ref(p.name == "ref" || repeated(p.name) ? std::string_view() : std::string_view(p.name), v);
            continue;
          }
          tag_open("string", p.name);
          b_ += " value=\"";
          append_escaped(b_, v);
          b_ += "\"/>\n";
        }
        return;
      case ParamType::Texture:
        for (const std::string& v : p.strings) ref(p.name, v);
        return;
      case ParamType::Rgb:
        tag_open(p.spelled_type == "srgb" && !v3() ? "srgb" : "rgb", p.name);
        b_ += " value=\"";
        numbers(p.floats, 0, p.floats.size(), ", ");
        b_ += "\"/>\n";
        return;
      case ParamType::Spectrum:
        tag_open("spectrum", p.name);
        if (!p.strings.empty()) {
          b_ += " filename=\"";
          append_escaped(b_, p.strings[0]);
          b_ += "\"/>\n";
          return;
        }
        b_ += " value=\"";
        if (p.spelled_type == "wavelengths") {
          for (size_t i = 0; i + 1 < p.floats.size(); i += 2) {
            if (i) b_ += ", ";
            append_float(b_, p.floats[i], o_.digits);
            b_ += ':';
            append_float(b_, p.floats[i + 1], o_.digits);
          }
        } else {
          numbers(p.floats, 0, p.floats.size(), ", ");
        }
        b_ += "\"/>\n";
        return;
      case ParamType::Blackbody:
        tag_open("blackbody", p.name);
        b_ += " temperature=\"";
        if (!p.floats.empty()) append_float(b_, p.floats[0], o_.digits);
        b_ += '"';
        if (p.floats.size() > 1) {
          b_ += " scale=\"";
          append_float(b_, p.floats[1], o_.digits);
          b_ += '"';
        }
        b_ += "/>\n";
        return;
      case ParamType::Point3:
      case ParamType::Vector3:
      case ParamType::Normal3:
        for (size_t i = 0; i + 2 < p.floats.size(); i += 3) {
          tag_open(p.type == ParamType::Point3 ? "point" : "vector", p.name);
          b_ += " x=\"";
          append_float(b_, p.floats[i], o_.digits);
          b_ += "\" y=\"";
          append_float(b_, p.floats[i + 1], o_.digits);
          b_ += "\" z=\"";
          append_float(b_, p.floats[i + 2], o_.digits);
          b_ += "\"/>\n";
        }
        return;
      case ParamType::Point2:
      case ParamType::Vector2:
      case ParamType::Xyz:
        // Not Mitsuba types: the conversion passes turn them into others.
        tag_open("float", p.name);
        b_ += " value=\"";
        numbers(p.floats, 0, p.floats.size(), ", ");
        b_ += "\"/>\n";
        return;
    }
  }

  void sensor(const Camera& c) {
    open("sensor", c, {});
    Mat4 flip = Mat4::Identity();
    flip(0, 0) = -1;  // the IR's camera +x is the image right, Mitsuba's the left
    to_world(c.camera_to_world, flip, /*exact=*/true);
    if (!c.medium.empty()) ref("exterior", c.medium);
    const RenderOptions& r = s_.render;
    if (r.sampler) {
      open("sampler", *r.sampler, {});
      close("sampler");
    }
    auto filter = [&] {
      if (!r.filter) return;
      open("rfilter", *r.filter, {});
      close("rfilter");
    };
    if (r.film) {
      open("film", *r.film, {});
      filter();
      close("film");
    } else {
      filter();  // no film: in the sensor itself (Mitsuba 3; the 0.6 pass adds a film)
    }
    close("sensor");
  }

  void medium(const Medium& m) {
    open("medium", m, m.name);
    to_world(m.medium_to_world);
    if (m.phase) {
      open("phase", *m.phase, {});
      close("phase");
    }
    close("medium");
  }

  void shape(const Shape& sh) {
    open("shape", sh, {});
    to_world(sh.object_to_world);
    if (sh.material != kNone) ref({}, s_.materials[sh.material].name);
    if (!sh.inside_medium.empty()) ref("interior", sh.inside_medium);
    if (!sh.outside_medium.empty()) ref("exterior", sh.outside_medium);
    if (sh.area_light != kNone) {
      open("emitter", s_.area_lights[sh.area_light], {});
      close("emitter");
    }
    close("shape");
  }

  void entity(const EntityRef& e) {
    switch (e.kind) {
      case EntityRef::Kind::Texture: {
        const Texture& t = s_.textures[e.index];
        open("texture", t, t.name);
        to_world(t.object_to_world);
        close("texture");
        return;
      }
      case EntityRef::Kind::Material: {
        const Material& m = s_.materials[e.index];
        open("bsdf", m, m.name);
        close("bsdf");
        return;
      }
      case EntityRef::Kind::Medium: return;  // printed first
      case EntityRef::Kind::Light: {
        const Light& l = s_.lights[e.index];
        open("emitter", l, {});
        to_world(l.light_to_world);
        close("emitter");
        return;
      }
      case EntityRef::Kind::Shape: shape(s_.shapes[e.index]); return;
      case EntityRef::Kind::Object: {
        const ObjectDef& od = s_.objects[e.index];
        pad();
        b_ += "<shape type=\"shapegroup\" id=\"";
        append_escaped(b_, od.name);
        b_ += "\">\n";
        ++indent_;
        for (const Shape& sh : od.shapes) shape(sh);
        close("shape");
        return;
      }
      case EntityRef::Kind::Instance: {
        const Instance& in = s_.instances[e.index];
        pad();
        b_ += "<shape type=\"instance\">\n";
        ++indent_;
        to_world(in.instance_to_world);
        ref({}, s_.objects[in.object].name);
        close("shape");
        return;
      }
    }
  }

  const Scene& s_;
  const MitsubaWriteOptions& o_;
  OutputSink& out_;
  std::string& b_;
  int indent_ = 0;
  size_t just_opened_ = std::string::npos;  // the buffer's size right after the last open()
  const Plugin* current_ = nullptr;           // whose parameters are being printed
};

}  // namespace

void write_mitsuba(const Scene& scene, OutputSink& out, const MitsubaWriteOptions& opts) {
  Writer w(scene, out, opts);
  w.run();
}

}  // namespace scenec
