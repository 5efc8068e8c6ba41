#include "driver/support_table.hpp"

#include <fmt/format.h>

#include "driver/conversion_steps.hpp"
#include "passes/mitsuba_plugins.hpp"
#include "passes/pass_manager.hpp"
#include "passes/pbrt_schema.hpp"

namespace scenec {
namespace {

struct Source {
  Dialect dialect;
  const char* title;
};

constexpr PluginCategory kCategories[] = {
    PluginCategory::Camera, PluginCategory::Film,   PluginCategory::Filter,          PluginCategory::Sampler,
    PluginCategory::Integrator, PluginCategory::Shape, PluginCategory::Light,        PluginCategory::AreaLight,
    PluginCategory::Material, PluginCategory::SpectrumTexture, PluginCategory::Medium};

bool is_mitsuba(Dialect d) { return d == Dialect::Mitsuba06 || d == Dialect::Mitsuba3; }

// The kinds of plugin a table lists for a source; LuxRender's float textures are their own
// plugins (its checkerboard is one only).
std::vector<PluginCategory> categories(Dialect d) {
  std::vector<PluginCategory> v(std::begin(kCategories), std::end(kCategories));
  if (d == Dialect::Lux) v.insert(v.end() - 1, PluginCategory::FloatTexture);
  return v;
}

std::vector<std::string> plugins(Dialect d, PluginCategory c) {
  std::vector<std::string> out;
  if (is_mitsuba(d)) {
    if (c == PluginCategory::AreaLight) return {"area"};
    for (auto n : mitsuba_plugins(d, c))
      if (!(c == PluginCategory::Light && n == "area") && !(c == PluginCategory::Shape && (n == "shapegroup" || n == "instance")))
        out.emplace_back(n);
  } else {
    out = plugin_names(d, c);
  }
  return out;
}

// The tables' rows come from these formats, their columns are these formats.
constexpr Source kSources[] = {{Dialect::PbrtV3, "pbrt-v3"},      {Dialect::PbrtV4, "pbrt-v4"}, {Dialect::Mitsuba06, "Mitsuba 0.6"},
                               {Dialect::Mitsuba3, "Mitsuba 3"}, {Dialect::Lux, "LuxRender"}};
constexpr Dialect kTargets[] = {Dialect::PbrtV3, Dialect::PbrtV4, Dialect::Mitsuba06, Dialect::Mitsuba3, Dialect::Lux};

// A table's head for a source: its title, the row columns, one column per target.
std::string table_head(const std::string& heading, std::string_view rows, size_t row_columns,
                       const std::vector<Dialect>& ts) {
  std::string out = fmt::format("\n{}\n\n| {} |", heading, rows);
  for (Dialect t : ts) out += fmt::format(" {} |", dialect_name(t));
  out += "\n|";
  for (size_t i = 0; i < row_columns + ts.size(); ++i) out += "---|";
  return out + "\n";
}

std::string_view cell(char mark) { return mark == 'y' ? " ✓ |" : mark == '~' ? " ≈ |" : " ✗ |"; }

std::string notes_block(const std::string& notes) {
  return notes.empty() ? std::string() : "\n<details><summary>notes</summary>\n\n" + notes + "\n</details>\n";
}

// The target columns for a source: every other format.
std::vector<Dialect> targets_for(Dialect source) {
  std::vector<Dialect> ts;
  for (Dialect t : kTargets)
    if (t != source) ts.push_back(t);
  return ts;
}

// A scene holding one plugin (and a shape to carry a material or an area light), at `at`.
Scene probe(Dialect d, PluginCategory c, const std::string& type, SourceLoc at, const Param* extra = nullptr) {
  Scene s;
  s.dialect = d;
  s.world_seen = true;
  auto shape = [&](uint32_t material, uint32_t area) {
    Shape sh;
    sh.type = "sphere";
    sh.material = material;
    sh.area_light = area;
    s.shapes.push_back(std::move(sh));
    s.order.push_back({EntityRef::Kind::Shape, uint32_t(s.shapes.size() - 1)});
  };
  Plugin p;
  p.type = type;
  p.loc = at;
  if (extra) p.params.add(*extra);
  switch (c) {
    case PluginCategory::Camera: {
      Camera cam;
      static_cast<Plugin&>(cam) = p;
      s.render.camera = std::move(cam);
      break;
    }
    case PluginCategory::Film: s.render.film = p; break;
    case PluginCategory::Filter: s.render.filter = p; break;
    case PluginCategory::Sampler: s.render.sampler = p; break;
    case PluginCategory::Integrator: s.render.integrator = p; break;
    case PluginCategory::Shape: {
      Shape sh;
      static_cast<Plugin&>(sh) = p;
      // The least data that makes the shape a surface.
      if (type == "trianglemesh" || type == "loopsubdiv" || type == "bilinearmesh" || type == "mesh" ||
          type == "waldtrianglemesh" || type == "barytrianglemesh") {
        const std::vector<int32_t> face = type == "bilinearmesh" ? std::vector<int32_t>{0, 1, 2, 3} : std::vector<int32_t>{0, 1, 2};
        // The probed parameter itself, when it is one of the mesh's arrays, gets values that
        // fit these 4 vertices and 1 face (else the mesh check rejects the probe).
        auto fit = [&](const char* name, std::vector<float> f, std::vector<int32_t> i) {
          for (Param& q : sh.params.items())
            if (q.name == name && q.type != ParamType::Texture) {
              if (!f.empty()) q.floats = f;
              if (!i.empty()) q.ints = i;
            }
        };
        fit("P", {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, {});
        fit("indices", {}, face);
        fit("triindices", {}, {0, 1, 2});
        fit("quadindices", {}, {0, 1, 2, 3});
        fit("uv", {0, 0, 1, 0, 0, 1, 1, 1}, {});
        fit("st", {0, 0, 1, 0, 0, 1, 1, 1}, {});
        fit("N", {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, {});
        fit("S", {1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0}, {});
        fit("faceIndices", {}, {0});
        if (!sh.params.peek("P")) sh.params.add(ParamList::make_typed(ParamType::Point3, "P", {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, at));
        if (!sh.params.peek("indices")) sh.params.add(ParamList::make_int("indices", face, at));
        for (Param& q : sh.params.items())
          if (q.name == "P" || q.name == "indices") q.looked_up = false;
      }
      s.shapes.push_back(std::move(sh));
      s.order.push_back({EntityRef::Kind::Shape, 0});
      break;
    }
    case PluginCategory::Light: {
      Light l;
      static_cast<Plugin&>(l) = p;
      s.lights.push_back(std::move(l));
      s.order.push_back({EntityRef::Kind::Light, 0});
      break;
    }
    case PluginCategory::AreaLight: {
      AreaLight a;
      static_cast<Plugin&>(a) = p;
      s.area_lights.push_back(std::move(a));
      shape(kNone, 0);
      break;
    }
    case PluginCategory::Material: {
      Material m;
      static_cast<Plugin&>(m) = p;
      m.name = "probe";
      s.materials.push_back(std::move(m));
      s.order.push_back({EntityRef::Kind::Material, 0});
      shape(0, kNone);
      break;
    }
    case PluginCategory::FloatTexture:
    case PluginCategory::SpectrumTexture: {
      Texture t;
      static_cast<Plugin&>(t) = p;
      t.cls = c == PluginCategory::FloatTexture ? Texture::Class::Float : Texture::Class::Spectrum;
      t.name = "probe";
      s.textures.push_back(std::move(t));
      s.order.push_back({EntityRef::Kind::Texture, 0});
      break;
    }
    case PluginCategory::Medium: {
      Medium m;
      static_cast<Plugin&>(m) = p;
      m.name = "probe";
      s.media.push_back(std::move(m));
      s.order.push_back({EntityRef::Kind::Medium, 0});
      break;
    }
    default: break;
  }
  return s;
}

struct Verdict {
  char mark;  // 'y' exact, '~' approximated, 'n' not carried
  std::string message;
};

// Runs the command line's passes for `from` -> `to` on `s`; the diagnostics.
void run_passes(Scene& s, Dialect from, Dialect to, DiagnosticEngine& d) {
  SourceManager sm;
  sm.add("probe", "probe", make_string_buffer("probe\nparameter\n"));  // file 0: where the probes "are"
  Options o;
  o.lint = true;
  o.input = "probe";
  o.to = to == Dialect::PbrtV3      ? Format::PbrtV3
         : to == Dialect::PbrtV4    ? Format::PbrtV4
         : to == Dialect::Mitsuba06 ? Format::Mitsuba06
         : to == Dialect::Lux       ? Format::Lux
                                    : Format::Mitsuba3;
  PassManager pm;
  add_conversion_passes(pm, o, is_mitsuba(from), from, sm, "probe", {});
  PassContext ctx{s, d};
  PhaseTimer timer;
  pm.run(ctx, timer);
}

// Whether `key` names a plugin of kind `c` in any of the formats.
bool is_plugin_name(PluginCategory c, const std::string& key) {
  for (Dialect d : {Dialect::PbrtV3, Dialect::PbrtV4, Dialect::Lux})
    if (find_plugin_schema(d, c, key)) return true;
  for (Dialect d : {Dialect::Mitsuba06, Dialect::Mitsuba3})
    for (auto n : mitsuba_plugins(d, c))
      if (n == key) return true;
  return false;
}

Verdict convert(Dialect from, Dialect to, PluginCategory c, const std::string& type) {
  const SourceLoc at{0, 1};
  Scene s = probe(from, c, type, at);
  DiagnosticEngine d;
  run_passes(s, from, to, d);
  Verdict v{'y', {}};
  for (const Diagnostic& x : d.all()) {
    // Notes say nothing about the plugin; a file the probe cannot provide (a mesh to read)
    // is not the conversion's doing.
    if (x.loc != at || x.severity == Severity::Note || x.group == Group::Io) continue;
    // The plugin not carried: the diagnostic is about it, or about the plugin it became on
    // the way (kdsubsurface -> subsurface, which the target lacks).
    const bool plugin_level = x.key == type || is_plugin_name(c, x.key);
    if (x.group == Group::Unsupported && plugin_level) {
      v = {'n', x.message};
    } else if (x.group == Group::Unsupported && v.mark == 'y') {
      v = {'n', x.message};  // a part of it dropped
    } else if (x.group == Group::Approximated && v.mark == 'y') {
      v = {'~', x.message};
    }
  }
  return v;
}

// A value of a schema parameter's type for a probe: its default where the table gives a
// usable one (so that the probe asks for nothing unusual), else a plain value.
std::optional<Param> probe_param(const SchemaParam& sp, SourceLoc at) {
  if (sp.name == "-") return std::nullopt;  // nested objects: the plugin rows cover them
  std::string_view type = sp.type;
  if (type.starts_with("texture|")) type.remove_prefix(8);
  type = type.substr(0, type.find('|'));
  std::string def = sp.default_value.substr(0, sp.default_value.find(' '));
  std::vector<float> nums;
  for (std::string_view rest = sp.default_value; !rest.empty();) {
    size_t a = rest.find_first_not_of(" [],(");
    if (a == std::string_view::npos) break;
    rest.remove_prefix(a);
    size_t b = rest.find_first_of(" [],()");
    char* end = nullptr;
    std::string tok(rest.substr(0, b));
    float f = std::strtof(tok.c_str(), &end);
    if (end != tok.c_str() && *end == 0) nums.push_back(f);
    else break;
    rest.remove_prefix(b == std::string_view::npos ? rest.size() : b);
  }
  auto num = [&](float fallback) { return nums.empty() ? fallback : nums[0]; };
  // Arrays ("[4] ..." in the table): windows and bounds, as [0, 1] x [0, 1] (or pixels 0..1).
  if (sp.default_value.starts_with("[") && (type == "float" || type == "integer")) {
    const int n = std::atoi(sp.default_value.c_str() + 1);
    std::vector<float> v;
    for (int i = 0; i < n; ++i) v.push_back(n == 4 ? float(i % 2) : 0.5f);
    if (type == "integer") {
      std::vector<int32_t> iv(v.begin(), v.end());
      return ParamList::make_int(sp.name, iv, at);
    }
    return ParamList::make_float(sp.name, v, at);
  }
  if (type == "float") return ParamList::make_float(sp.name, {num(0.5f)}, at);
  if (type == "integer") return ParamList::make_int(sp.name, {int32_t(num(1))}, at);
  if (type == "bool" || type == "boolean") return ParamList::make_bool(sp.name, def != "false", at);
  if (type == "string") {
    std::string v = def.empty() || def == "-" ? "probe" : def;
    if (size_t a = sp.default_value.find('('); a != std::string::npos && sp.default_value.find('|', a) != std::string::npos) {
      std::string_view list(sp.default_value);
      list = list.substr(a + 1, list.find(')', a) - a - 1);
      if (list.find(v) == std::string_view::npos) v = std::string(list.substr(0, list.find('|')));
    }
    return ParamList::make_string(sp.name, {v}, at);
  }
  if (type == "spectrum" || type == "rgb" || type == "color") return ParamList::make_typed(ParamType::Rgb, sp.name, {0.5f, 0.5f, 0.5f}, at);
  auto three = [&](ParamType t) {
    std::vector<float> v = nums.size() >= 3 ? std::vector<float>(nums.begin(), nums.begin() + 3) : std::vector<float>{0, 0, 1};
    return ParamList::make_typed(t, sp.name, v, at);
  };
  if (type == "point" || type == "point3") return three(ParamType::Point3);
  if (type == "vector" || type == "vector3") return three(ParamType::Vector3);
  if (type == "normal" || type == "normal3") return three(ParamType::Normal3);
  if (type == "point2") return ParamList::make_typed(ParamType::Point2, sp.name, {0, 0}, at);
  if (type == "vector2") return ParamList::make_typed(ParamType::Vector2, sp.name, {0, 0}, at);
  return std::nullopt;  // textures, transforms, nested objects: covered by the plugin rows
}

const PluginSchema* schema_of(Dialect d, PluginCategory c, const std::string& type) {
  if (is_mitsuba(d) && c == PluginCategory::AreaLight) c = PluginCategory::Light;
  return find_plugin_schema(d, c, type);
}

}  // namespace

// One row per parameter of every plugin (from the plugin tables), with the same probes.
std::string support_parameters_markdown() {
  std::string out =
      "# What becomes of every parameter\n\nGenerated by `scenec --support-parameters` (do not edit; "
      "`tests/support_table_test.sh` checks it). For each plugin parameter in the plugin tables "
      "(`passes/schema/*.params`), a one-plugin scene with that parameter set (to its default where the table "
      "gives one) is converted with the command line's passes, and the diagnostics about the parameter decide: "
      "✓ converts exactly (no diagnostic), ≈ approximated (how: the note), ✗ not carried (why: the note), "
      "– the plugin itself is not carried (see the README's plugin table). Parameters that name textures or "
      "nested objects are covered by the plugin table.\n";
  const SourceLoc plugin_at{0, 1}, param_at{0, 2};
  for (const Source& src : kSources) {
    const std::vector<Dialect> ts = targets_for(src.dialect);
    out += table_head(fmt::format("## From {}", src.title), "kind | plugin | parameter", 3, ts);
    std::string notes;
    for (PluginCategory c : categories(src.dialect)) {
      const std::string kind = is_mitsuba(src.dialect) ? std::string(mitsuba_tag(c)) : std::string(category_name(c));
      for (const std::string& type : plugins(src.dialect, c)) {
        const PluginSchema* schema = schema_of(src.dialect, c, type);
        if (!schema) continue;
        std::vector<Verdict> plugin_verdict;
        for (Dialect t : ts) plugin_verdict.push_back(convert(src.dialect, t, c, type));
        for (const SchemaParam& sp : schema->params) {
          auto value = probe_param(sp, param_at);
          if (!value) continue;
          out += fmt::format("| {} | `{}` | `{}` |", kind, type, sp.name);
          for (size_t i = 0; i < ts.size(); ++i) {
            if (plugin_verdict[i].mark == 'n') {
              out += " – |";
              continue;
            }
            Scene s = probe(src.dialect, c, type, plugin_at, &*value);
            DiagnosticEngine d;
            run_passes(s, src.dialect, ts[i], d);
            Verdict v{'y', {}};
            for (const Diagnostic& x : d.all()) {
              if (x.severity == Severity::Note || x.group == Group::Io || (x.key != sp.name && x.loc != param_at)) continue;
              if (x.group == Group::Approximated) {
                if (v.mark == 'y') v = {'~', x.message};
              } else if (v.mark != 'n') {
                v = {'n', x.message};
              }
            }
            out += cell(v.mark);
            if (v.mark != 'y') notes += fmt::format("- {} `{}` `{}` → {}: {}\n", kind, type, sp.name, dialect_name(ts[i]), v.message);
          }
          out += "\n";
        }
      }
    }
    out += notes_block(notes);
  }
  return out;
}

std::string support_table_markdown() {
  std::string out =
      "Generated by `scenec --support-table` from one-plugin scenes converted with the command line's passes "
      "(default parameters; file-based shapes judged on everything but reading the file): ✓ converts exactly, "
      "≈ approximated (how: the note), ✗ not carried (why: the note). Parameters the mapping does not use are "
      "reported one by one when a scene has them.\n";
  for (const Source& src : kSources) {
    const std::vector<Dialect> ts = targets_for(src.dialect);
    out += table_head(fmt::format("#### From {}", src.title), "kind | plugin", 2, ts);
    std::string notes;
    for (PluginCategory c : categories(src.dialect)) {
      const std::string kind = is_mitsuba(src.dialect) ? std::string(mitsuba_tag(c)) : std::string(category_name(c));
      for (const std::string& type : plugins(src.dialect, c)) {
        out += fmt::format("| {} | `{}` |", c == PluginCategory::AreaLight && is_mitsuba(src.dialect) ? "emitter (on a shape)" : kind, type);
        for (Dialect t : ts) {
          Verdict v = convert(src.dialect, t, c, type);
          out += cell(v.mark);
          if (v.mark != 'y')
            notes += fmt::format("- {} `{}` → {}: {}\n", kind, type, dialect_name(t), v.message);
        }
        out += "\n";
      }
    }
    out += notes_block(notes);
  }
  return out;
}

}  // namespace scenec
