#include "ir/ir_printer.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "ir/number_format.hpp"

namespace scenec {
namespace {

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') { out += '\\'; out += char(c); }
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20) out += fmt::format("\\u{:04x}", c);
    else out += char(c);
  }
  return out + "\"";
}

// One printer for both syntaxes: the text form is an indented outline, the JSON form
// the same tree as objects. Each `field` call writes one key/value line.
class Printer {
 public:
  Printer(const SourceManager* sm, const IrPrintOptions& o) : sm_(sm), o_(o) {}

  std::string take() { return std::move(out_); }

  void open(std::string_view kind, std::string_view header, SourceLoc loc) {
    if (o_.json) {
      comma();
      indent();
      out_ += fmt::format("{{\"kind\": {}", quote(kind));
      if (!header.empty()) out_ += fmt::format(", \"name\": {}", quote(header));
      if (o_.locations && loc.valid() && sm_) {
        LineCol lc = sm_->line_col(loc);
        out_ += fmt::format(", \"file\": {}, \"line\": {}, \"column\": {}", quote(sm_->entry(loc.file).display_name),
                            lc.line, lc.col);
      }
      ++depth_;
      first_.push_back(false);
    } else {
      indent();
      out_ += kind;
      if (!header.empty()) out_ += fmt::format(" {}", header);
      if (o_.locations && loc.valid() && sm_) out_ += fmt::format("  @{}", sm_->format(loc));
      out_ += '\n';
      ++depth_;
    }
  }
  void close() {
    --depth_;
    if (o_.json) {
      if (first_.back()) out_ += "]";
      first_.pop_back();
      out_ += "}";
    }
  }
  // A key with an already formatted value (text: `key value`; JSON: `"key": value`).
  void field(std::string_view key, std::string_view text_value, std::string_view json_value) {
    if (o_.json) {
      out_ += fmt::format(", {}: {}", quote(key), json_value);
    } else {
      indent();
      out_ += fmt::format("{} {}\n", key, text_value);
    }
  }
  void field(std::string_view key, std::string_view s) { field(key, quote(s), quote(s)); }
  void flag(std::string_view key, bool v) {
    if (v) field(key, "true", "true");
  }
  void matrix(std::string_view key, const Mat4& m) {
    std::string t = "[", j = "[";
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        std::string v;
        if (o_.float_matrices) append_as_float(v, m(r, c));
        else append_double(v, m(r, c));
        t += v;
        j += v;
        if (c < 3) { t += ' '; j += ", "; }
      }
      if (r < 3) { t += "; "; j += ", "; }
    }
    field(key, t + "]", j + "]");
  }
  void transform(std::string_view key, const AnimatedTransform& t) {
    if (t.is_identity()) {
      field(key, "identity", "\"identity\"");
    } else if (!t.animated()) {
      matrix(key, t.start);
    } else {
      matrix(std::string(key) + ".start", t.start);
      matrix(std::string(key) + ".end", t.end());
    }
  }
  void params(const ParamList& list) {
    std::vector<const Param*> sorted;
    for (auto& p : list.items()) sorted.push_back(&p);
    std::stable_sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->name < b->name; });
    for (auto* p : sorted) param(*p);
  }

 private:
  void param(const Param& p) {
    std::string key = fmt::format("{} {}", param_type_name(p.type), p.name);
    std::string t, j;
    size_t n = p.value_count();
    if (!o_.full_arrays && n > o_.summarize_above && !p.floats.empty()) {
      // Count and per-component bounds.
      int k = param_type_arity(p.type);
      std::vector<float> lo(size_t(k), std::numeric_limits<float>::infinity()), hi(size_t(k), -lo[0]);
      for (size_t i = 0; i < p.floats.size(); ++i) {
        lo[i % size_t(k)] = std::min(lo[i % size_t(k)], p.floats[i]);
        hi[i % size_t(k)] = std::max(hi[i % size_t(k)], p.floats[i]);
      }
      t = fmt::format("<{} values, min [{}], max [{}]>", n, floats(lo, " "), floats(hi, " "));
      j = fmt::format("{{\"count\": {}, \"min\": [{}], \"max\": [{}]}}", n, floats(lo, ", "), floats(hi, ", "));
    } else if (!o_.full_arrays && n > o_.summarize_above && !p.ints.empty()) {
      auto [mn, mx] = std::minmax_element(p.ints.begin(), p.ints.end());
      t = fmt::format("<{} values, min {}, max {}>", n, *mn, *mx);
      j = fmt::format("{{\"count\": {}, \"min\": {}, \"max\": {}}}", n, *mn, *mx);
    } else {
      std::vector<std::string> vals;
      for (float f : p.floats) { std::string s; append_float(s, f); vals.push_back(s); }
      for (int32_t i : p.ints) vals.push_back(p.type == ParamType::Bool ? (i ? "true" : "false") : std::to_string(i));
      for (auto& s : p.strings) vals.push_back(quote(s));
      t = "[" + join(vals, " ") + "]";
      j = "[" + join(vals, ", ") + "]";
    }
    if (!p.spelled_type.empty() && !o_.json && !o_.canonical) t += fmt::format("  (written \"{}\")", p.spelled_type);
    field(key, t, j);
  }
  static std::string floats(const std::vector<float>& v, std::string_view sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) { if (i) s += sep; append_float(s, v[i]); }
    return s;
  }
  static std::string join(const std::vector<std::string>& v, std::string_view sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) { if (i) s += sep; s += v[i]; }
    return s;
  }
  void indent() { out_.append(size_t(depth_) * 2, ' '); }
  void comma() {
    if (first_.empty()) return;
    out_ += first_.back() ? ",\n" : ", \"items\": [\n";
    first_.back() = true;
  }

  const SourceManager* sm_;
  const IrPrintOptions& o_;
  std::string out_;
  int depth_ = 0;
  std::vector<bool> first_;  // JSON: whether the open object already has items
  friend std::string print_ir(const Scene&, const SourceManager*, const IrPrintOptions&);
};

void print_plugin(Printer& pr, std::string_view kind, const Plugin& p, std::string header = {}) {
  pr.open(kind, header.empty() ? fmt::format("\"{}\"", p.type) : header, p.loc);
}

void print_shape(Printer& pr, const Scene& s, const Shape& sh, bool canonical) {
  print_plugin(pr, "shape", sh);
  pr.transform("object_to_world", sh.object_to_world);
  if (canonical && sh.material != kNone && !s.materials[sh.material].named()) {
    const Material& m = s.materials[sh.material];
    print_plugin(pr, "material", m);
    pr.params(m.params);
    pr.close();
  } else if (sh.material != kNone) {
    const Material& m = s.materials[sh.material];
    pr.field("material", m.named() ? fmt::format("\"{}\"", m.name) : fmt::format("#{}", sh.material),
             m.named() ? fmt::format("\"{}\"", m.name) : fmt::format("{}", sh.material));
  }
  if (canonical && sh.area_light != kNone) {
    print_plugin(pr, "area_light", s.area_lights[sh.area_light]);
    if (!s.area_lights[sh.area_light].group.empty()) pr.field("light_group", s.area_lights[sh.area_light].group);
    pr.params(s.area_lights[sh.area_light].params);
    pr.close();
  } else if (sh.area_light != kNone) pr.field("area_light", fmt::format("#{}", sh.area_light), std::to_string(sh.area_light));
  pr.flag("reverse_orientation", sh.reverse_orientation);
  pr.flag("portal", sh.portal);
  if (!sh.inside_medium.empty()) pr.field("inside_medium", sh.inside_medium);
  if (!sh.outside_medium.empty()) pr.field("outside_medium", sh.outside_medium);
  pr.params(sh.params);
  pr.close();
}

}  // namespace

std::string print_ir(const Scene& s, const SourceManager* sm, const IrPrintOptions& o) {
  Printer pr(sm, o);
  pr.open("scene", {}, {});
  pr.field("dialect", dialect_name(s.dialect));
  if (!o.json) pr.flag("world", s.world_seen);
  const RenderOptions& r = s.render;
  if (r.color_space) pr.field("color_space", *r.color_space);
  if (r.transform_times_given) {
    std::string a, b;
    append_double(a, r.shutter_open);
    append_double(b, r.shutter_close);
    pr.field("transform_times", a + " " + b, "[" + a + ", " + b + "]");
  }
  if (r.camera) {
    print_plugin(pr, "camera", *r.camera);
    pr.transform("camera_to_world", r.camera->camera_to_world);
    if (!r.camera->medium.empty()) pr.field("medium", r.camera->medium);
    pr.params(r.camera->params);
    pr.close();
  }
  auto opt = [&](std::string_view kind, const std::optional<Plugin>& p) {
    if (!p) return;
    print_plugin(pr, kind, *p);
    pr.params(p->params);
    pr.close();
  };
  opt("film", r.film);
  opt("filter", r.filter);
  opt("sampler", r.sampler);
  opt("integrator", r.integrator);
  opt("inner_integrator", r.inner_integrator);
  opt("volume_integrator", r.volume_integrator);
  opt("renderer", r.renderer);
  opt("accelerator", r.accelerator);
  if (!r.options.empty()) {
    pr.open("options", {}, {});
    pr.params(r.options);
    pr.close();
  }
  for (size_t i = 0; i < s.area_lights.size() && !o.canonical; ++i) {
    print_plugin(pr, "area_light", s.area_lights[i], fmt::format("#{} \"{}\"", i, s.area_lights[i].type));
    if (!s.area_lights[i].group.empty()) pr.field("light_group", s.area_lights[i].group);
    pr.params(s.area_lights[i].params);
    pr.close();
  }
  std::vector<EntityRef> order = s.order;
  if (o.canonical) {
    std::stable_sort(order.begin(), order.end(), [](const EntityRef& a, const EntityRef& b) { return a.kind < b.kind; });
    std::erase_if(order, [&](const EntityRef& e) {
      return e.kind == EntityRef::Kind::Material && !s.materials[e.index].named();
    });
  }
  for (const EntityRef& e : order) {
    switch (e.kind) {
      case EntityRef::Kind::Texture: {
        const Texture& t = s.textures[e.index];
        print_plugin(pr, "texture", t,
                     fmt::format("\"{}\" {} \"{}\"", t.name, t.cls == Texture::Class::Float ? "float" : t.cls == Texture::Class::Fresnel ? "fresnel" : "spectrum", t.type));
        pr.transform("object_to_world", t.object_to_world);
        pr.params(t.params);
        pr.close();
        break;
      }
      case EntityRef::Kind::Material: {
        const Material& m = s.materials[e.index];
        print_plugin(pr, "material", m,
                     m.named() ? fmt::format("\"{}\" \"{}\"", m.name, m.type) : fmt::format("#{} \"{}\"", e.index, m.type));
        pr.params(m.params);
        pr.close();
        break;
      }
      case EntityRef::Kind::Medium: {
        const Medium& m = s.media[e.index];
        print_plugin(pr, "medium", m, fmt::format("\"{}\" \"{}\"", m.name, m.type));
        pr.transform("medium_to_world", m.medium_to_world);
        pr.params(m.params);
        if (m.phase) {
          print_plugin(pr, "phase", *m.phase);
          pr.params(m.phase->params);
          pr.close();
        }
        pr.close();
        break;
      }
      case EntityRef::Kind::Light: {
        const Light& l = s.lights[e.index];
        print_plugin(pr, "light", l);
        pr.transform("light_to_world", l.light_to_world);
        if (!l.medium.empty()) pr.field("medium", l.medium);
        if (!l.group.empty()) pr.field("light_group", l.group);
        pr.params(l.params);
        pr.close();
        break;
      }
      case EntityRef::Kind::Shape: print_shape(pr, s, s.shapes[e.index], o.canonical); break;
      case EntityRef::Kind::Object: {
        const ObjectDef& od = s.objects[e.index];
        pr.open("object", fmt::format("\"{}\"", od.name), od.loc);
        for (auto& sh : od.shapes) print_shape(pr, s, sh, o.canonical);
        pr.close();
        break;
      }
      case EntityRef::Kind::Instance: {
        const Instance& in = s.instances[e.index];
        pr.open("instance", fmt::format("\"{}\"", s.objects[in.object].name), in.loc);
        pr.transform("instance_to_world", in.instance_to_world);
        pr.close();
        break;
      }
    }
  }
  for (const MeshAsset& m : s.mesh_assets) {
    pr.open("mesh_asset", fmt::format("\"{}\"", m.path), m.loc);
    pr.field("vertices", std::to_string(m.P.size() / 3), std::to_string(m.P.size() / 3));
    pr.field("triangles", std::to_string(m.indices.size() / 3), std::to_string(m.indices.size() / 3));
    pr.flag("normals", !m.N.empty());
    pr.flag("uv", !m.uv.empty());
    pr.close();
  }
  pr.close();
  std::string out = pr.take();
  if (o.json) out += "\n";
  return out;
}

}  // namespace scenec
