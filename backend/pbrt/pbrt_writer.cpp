#include "backend/pbrt/pbrt_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "ir/joining_thread.hpp"
#include "ir/number_format.hpp"

namespace scenec {
namespace {

constexpr size_t kParallelAbove = size_t(1) << 18;  // values; below this one thread is faster

void append_quoted(std::string& out, std::string_view s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default: out += c;
    }
  }
  out += '"';
}

// Numbers of a long array, `per_line` to a line. Shortest round-trip printing is the
// expensive part of writing a big scene, so large arrays are split among threads.
template <class T, class F>
void append_numbers(std::string& out, const T* v, size_t n, size_t per_line, unsigned threads, F&& one) {
  auto chunk = [&](std::string& s, size_t b, size_t e) {
    s.reserve(s.size() + (e - b) * 12);
    for (size_t i = b; i < e; ++i) {
      one(s, v[i]);
      s += (per_line && (i + 1) % per_line == 0 && i + 1 < n) ? "\n    " : " ";
    }
  };
  if (threads < 2 || n < kParallelAbove) {
    chunk(out, 0, n);
    return;
  }
  std::vector<std::string> parts(threads);
  std::vector<std::unique_ptr<JoiningThread>> pool;
  size_t step = (n + threads - 1) / threads;
  step = (step + per_line - 1) / per_line * per_line;  // keep line breaks where one thread would put them
  for (unsigned t = 1; t < threads; ++t) {
    size_t b = std::min(n, t * step), e = std::min(n, (t + 1) * step);
    pool.push_back(std::make_unique<JoiningThread>([&, t, b, e] { chunk(parts[t], b, e); }));
  }
  chunk(out, 0, std::min(n, step));
  for (auto& th : pool) th->join();
  for (unsigned t = 1; t < threads; ++t) out += parts[t];
}

// LuxRender's spelling of a parameter type (its lexer has no rgb, point3, vector3, normal3).
std::string_view lux_type_name(ParamType t) {
  switch (t) {
    case ParamType::Rgb: return "color";
    case ParamType::Point3: return "point";
    case ParamType::Vector3: return "vector";
    case ParamType::Normal3: return "normal";
    default: return param_type_name(t);
  }
}

class Writer {
 public:
  Writer(const Scene& s, OutputSink& out, const PbrtWriteOptions& o) : s_(&s), o_(o), out_(&out), b_(&out.buffer()) {
    files_.push_back({SourceLoc::kNoFile, &out});
  }

  void run() {
    header();
    world();
    end();
  }
  // Streaming: the header once (from the first window's render options), then each window.
  void header();
  // LuxRender's and pbrt-v3's camera medium, set at the end (end()) from the last render
  // options seen.
  void set_camera_medium(const RenderOptions& r) {
    if (!v4()) camera_medium_ = r.camera ? r.camera->medium : std::string();
  }
  // The header printed elsewhere (its state is this writer's all the same).
  void header_into(OutputSink& o) {
    OutputSink* keep = out_;
    std::string* keep_b = b_;
    out_ = &o;
    b_ = &o.buffer();
    header();
    out_ = keep;
    b_ = keep_b;
  }
  void world();
  void end();
  void set_scene(const Scene& s) { s_ = &s; }
  void materials_moved(const std::vector<uint32_t>& old_to_new) {
    if (st_.material == kNone || st_.material == kUnknownMaterial) return;
    st_.material = st_.material < old_to_new.size() && old_to_new[st_.material] != kNone ? old_to_new[st_.material]
                                                                                         : kUnknownMaterial;
  }

 private:
  // A printed material that is not in the current window (streaming): the next shape
  // prints its own.
  static constexpr uint32_t kUnknownMaterial = kNone - 1;
  void media();
  bool v4() const { return o_.target == Dialect::PbrtV4; }
  bool lux() const { return o_.target == Dialect::Lux; }
  void flush() { out_->maybe_flush(); }
  void line(std::string_view text) {
    b_->append(size_t(indent_) * 4, ' ');
    *b_ += text;
    *b_ += '\n';
  }
  void matrix(const Mat4& m) {
    b_->append(size_t(indent_) * 4, ' ');
    *b_ += "Transform [";
    // Entries 1e-12 below the matrix's largest are inversion round-off (a float renderer
    // cannot see them): print them as 0 so that converting again gives the same bytes.
    const double tiny = m.cwiseAbs().maxCoeff() * 1e-12;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) {
        *b_ += ' ';
        append_as_float((*b_), std::abs(m(r, c)) <= tiny ? 0.0 : m(r, c), o_.digits);
      }
    *b_ += " ]\n";
  }
  // Whether two matrices print the same text (matrix() below): a transform that differs
  // only below float precision is not printed again, so converting the output again gives
  // the same bytes (a small scene far from the origin, tests/hard_cases_test.sh).
  static bool prints_alike(const Mat4& a, const Mat4& b) {
    const double ta = a.cwiseAbs().maxCoeff() * 1e-12, tb = b.cwiseAbs().maxCoeff() * 1e-12;
    for (int i = 0; i < 16; ++i) {
      const double x = std::abs(a(i)) <= ta ? 0.0 : a(i), y = std::abs(b(i)) <= tb ? 0.0 : b(i);
      if (float(x) != float(y)) return false;
    }
    return true;
  }
  void set_transform(const AnimatedTransform& t) {
    if (st_.have_ctm && t == st_.ctm) return;
    if (st_.have_ctm && !t.animated() && !st_.ctm.animated() && prints_alike(t.start, st_.ctm.start)) return;
    if (!t.animated()) {
      if (t.is_identity()) line("Identity");
      else matrix(t.start);
    } else if (lux()) {  // LuxRender: a motion block with the two keyframes at their times
      b_->append(size_t(indent_) * 4, ' ');
      *b_ += "MotionBegin [ ";
      append_as_float((*b_), s_->render.shutter_open, o_.digits);
      *b_ += ' ';
      append_as_float((*b_), s_->render.shutter_close, o_.digits);
      *b_ += " ]\n";
      ++indent_;
      matrix(t.start);
      matrix(t.end());
      --indent_;
      line("MotionEnd");
    } else {
      line("ActiveTransform StartTime");
      matrix(t.start);
      line("ActiveTransform EndTime");
      matrix(t.end());
      line("ActiveTransform All");
    }
    st_.ctm = t;
    st_.have_ctm = true;
  }
  void params(const ParamList& list);
  void param(const Param& p);
  void plugin(std::string_view directive, const Plugin& p) {
    b_->append(size_t(indent_) * 4, ' ');
    *b_ += directive;
    *b_ += ' ';
    append_quoted((*b_), p.type);
    params(p.params);
    *b_ += '\n';
    flush();
  }
  void set_media(const std::string& inside, const std::string& outside) {
    if (inside == st_.inside && outside == st_.outside) return;
    if (lux()) {  // LuxRender sets each side on its own
      for (int k = 0; k < 2; ++k) {
        const std::string& want = k ? inside : outside;
        if (want == (k ? st_.inside : st_.outside)) continue;
        b_->append(size_t(indent_) * 4, ' ');
        *b_ += k ? "Interior " : "Exterior ";
        append_quoted((*b_), want);
        *b_ += '\n';
      }
      st_.inside = inside;
      st_.outside = outside;
      return;
    }
    b_->append(size_t(indent_) * 4, ' ');
    *b_ += "MediumInterface ";
    append_quoted((*b_), inside);
    *b_ += ' ';
    append_quoted((*b_), outside);
    *b_ += '\n';
    st_.inside = inside;
    st_.outside = outside;
  }
  void set_material(uint32_t m);
  void set_light_group(const std::string& g) {  // LuxRender
    if (!lux() || g == st_.group) return;
    b_->append(size_t(indent_) * 4, ' ');
    *b_ += "LightGroup ";
    append_quoted((*b_), g);
    *b_ += '\n';
    st_.group = g;
  }
  void shape(const Shape& sh);
  void material_directive(const Material& m);

  const Scene* s_;
  const PbrtWriteOptions& o_;
  // Where text goes: the main output, or (keeping includes) the file of the entity being
  // printed. files_ is the chain of open files, main first.
  struct OpenFile {
    uint32_t source_file;
    OutputSink* sink;
  };
  std::vector<OpenFile> files_;
  OutputSink* out_;
  std::string* b_;
  void route(SourceLoc loc);
  void entity(const EntityRef& e);
  void advance(const EntityRef& e);
  void world_in_parallel();
  SourceLoc entity_loc(const EntityRef& e) const;
  int indent_ = 0;
  // The graphics state as printed so far, so that only changes are written. A block
  // (AttributeBegin, ObjectBegin) saves a copy and its end restores it, as pbrt does.
  struct PrintedState {
    AnimatedTransform ctm;
    bool have_ctm = false;
    uint32_t material = kNone;
    bool reverse = false;
    std::string inside, outside;
    std::string group;  // LuxRender's LightGroup
  } st_;
  bool header_done_ = false;
  size_t windows_ = 0;  // world() calls so far
  std::string camera_medium_;  // LuxRender and pbrt-v3: set as the exterior at WorldEnd
};

// Keeping includes (the plan is passes/plan_include_files): switch the output to the file
// that holds `loc`, opening included files (and printing their Include line in the parent)
// as their first entity comes.
// Since Include is textual and the printed state carries across files, the result reads
// exactly like the flattened output.
void Writer::route(SourceLoc loc) {
  const auto& plan = s_->include_outputs;
  if (plan.empty()) return;
  std::vector<uint32_t> chain;  // included files from the outermost to loc's
  for (uint32_t f = loc.valid() ? loc.file : SourceLoc::kNoFile; f < plan.size() && !plan[f].path.empty(); f = plan[f].parent)
    chain.insert(chain.begin(), f);
  size_t common = 0;
  while (common < chain.size() && common + 1 < files_.size() && files_[common + 1].source_file == chain[common]) ++common;
  files_.resize(common + 1);
  for (size_t i = common; i < chain.size(); ++i) {
    const std::string& rel = plan[chain[i]].path;
    OutputSink* sink = o_.open_include(rel);
    b_ = &files_.back().sink->buffer();
    b_->append(size_t(indent_) * 4, ' ');
    *b_ += "Include ";
    append_quoted(*b_, rel);
    *b_ += '\n';
    files_.push_back({chain[i], sink});
  }
  out_ = files_.back().sink;
  b_ = &out_->buffer();
}

void Writer::params(const ParamList& list) {
  for (auto& p : list.items()) param(p);
}

void Writer::param(const Param& p) {
  *b_ += "\n";
  b_->append(size_t(indent_) * 4 + 4, ' ');
  std::string decl = std::string(lux() ? lux_type_name(p.type) : param_type_name(p.type));
  decl += ' ';
  decl += p.name;
  append_quoted((*b_), decl);
  *b_ += " [ ";
  const size_t n = p.value_count();
  const size_t per_line = n > 16 ? size_t(param_type_arity(p.type)) * 4 : 0;
  if (n > 16) *b_ += "\n    ";
  if (!p.floats.empty())
    append_numbers((*b_), p.floats.data(), p.floats.size(), per_line, o_.threads,
                   [d = o_.digits](std::string& s, float f) { append_float(s, f, d); });
  if (!p.ints.empty() && p.type != ParamType::Bool)
    append_numbers((*b_), p.ints.data(), p.ints.size(), n > 16 ? 12 : 0, o_.threads, [](std::string& s, int32_t i) {
      char buf[16];
      s.append(buf, std::to_chars(buf, buf + 16, i).ptr);
    });
  if (p.type == ParamType::Bool)
    for (int32_t v : p.ints) {
      // pbrt-v3 reads quoted booleans only; pbrt-v4 reads bare ones only.
      *b_ += v4() ? (v ? "true" : "false") : (v ? "\"true\"" : "\"false\"");
      *b_ += ' ';
    }
  for (auto& str : p.strings) {
    append_quoted((*b_), str);
    *b_ += ' ';
  }
  *b_ += "]";
}

void Writer::material_directive(const Material& m) {
  b_->append(size_t(indent_) * 4, ' ');
  if (m.named()) {
    *b_ += "MakeNamedMaterial ";
    append_quoted((*b_), m.name);
    *b_ += "\n";
    b_->append(size_t(indent_) * 4 + 4, ' ');
    *b_ += "\"string type\" [ ";
    append_quoted((*b_), m.type);
    *b_ += " ]";
  } else {
    *b_ += "Material ";
    append_quoted((*b_), m.type);
  }
  params(m.params);
  *b_ += '\n';
}

void Writer::set_material(uint32_t m) {
  if (m == st_.material) return;
  if (m == kNone) {
    // The renderer's default material: pbrt-v3 and LuxRender matte, pbrt-v4 diffuse, all 0.5.
    line(v4() ? "Material \"diffuse\"" : "Material \"matte\"");
  } else if (s_->materials[m].named()) {
    b_->append(size_t(indent_) * 4, ' ');
    *b_ += "NamedMaterial ";
    append_quoted((*b_), s_->materials[m].name);
    *b_ += '\n';
  } else {
    material_directive(s_->materials[m]);
  }
  st_.material = m;
}

void Writer::shape(const Shape& sh) {
  const bool block = sh.area_light != kNone;
  // An area light cannot be unset once given, so an emitter goes in its own block and the
  // state printed before it is the state after it.
  std::optional<PrintedState> saved;
  if (block) {
    saved = st_;
    line("AttributeBegin");
    ++indent_;
  }
  set_transform(sh.object_to_world);
  set_material(sh.material);
  set_media(sh.inside_medium, sh.outside_medium);
  if (sh.reverse_orientation != st_.reverse) {
    line("ReverseOrientation");
    st_.reverse = sh.reverse_orientation;
  }
  if (block) {
    set_light_group(s_->area_lights[sh.area_light].group);
    plugin("AreaLightSource", s_->area_lights[sh.area_light]);
  }
  plugin(sh.portal && lux() ? "PortalShape" : "Shape", sh);
  if (block) {
    --indent_;
    line("AttributeEnd");
    st_ = std::move(*saved);
  }
}

SourceLoc Writer::entity_loc(const EntityRef& e) const {
  switch (e.kind) {
    case EntityRef::Kind::Texture: return s_->textures[e.index].loc;
    case EntityRef::Kind::Material: return s_->materials[e.index].loc;
    case EntityRef::Kind::Medium: return {};
    case EntityRef::Kind::Light: return s_->lights[e.index].loc;
    case EntityRef::Kind::Shape: return s_->shapes[e.index].loc;
    case EntityRef::Kind::Object: return s_->objects[e.index].loc;
    case EntityRef::Kind::Instance: return s_->instances[e.index].loc;
  }
  return {};
}

void Writer::entity(const EntityRef& e) {
  switch (e.kind) {
    case EntityRef::Kind::Texture: {
      const Texture& t = s_->textures[e.index];
      set_transform(t.object_to_world);
      b_->append(size_t(indent_) * 4, ' ');
      *b_ += "Texture ";
      append_quoted((*b_), t.name);
      *b_ += t.cls == Texture::Class::Float     ? " \"float\" "
             : t.cls == Texture::Class::Fresnel ? " \"fresnel\" "
             : lux()                            ? " \"color\" "
                                                : " \"spectrum\" ";
      append_quoted((*b_), t.type);
      params(t.params);
      *b_ += '\n';
      break;
    }
    case EntityRef::Kind::Material:
      // Named materials are defined where they were; anonymous ones are printed where a
      // shape needs them.
      if (s_->materials[e.index].named()) material_directive(s_->materials[e.index]);
      break;
    case EntityRef::Kind::Medium: break;  // printed with the header (media())
    case EntityRef::Kind::Light: {
      const Light& l = s_->lights[e.index];
      set_transform(l.light_to_world);
      set_media(st_.inside, l.medium);
      set_light_group(l.group);
      plugin("LightSource", l);
      break;
    }
    case EntityRef::Kind::Shape: shape(s_->shapes[e.index]); break;
    case EntityRef::Kind::Object: {
      const ObjectDef& od = s_->objects[e.index];
      PrintedState saved = st_;
      *b_ += "ObjectBegin ";
      append_quoted((*b_), od.name);
      *b_ += '\n';
      ++indent_;
      for (auto& sh : od.shapes) shape(sh);
      --indent_;
      line("ObjectEnd");
      st_ = std::move(saved);
      break;
    }
    case EntityRef::Kind::Instance: {
      const Instance& in = s_->instances[e.index];
      set_transform(in.instance_to_world);
      *b_ += "ObjectInstance ";
      append_quoted((*b_), s_->objects[in.object].name);
      *b_ += '\n';
      break;
    }
  }
}

// What printing `e` would do to the printed state, without printing it: lets the world be
// split into pieces printed at the same time, each starting from the state the pieces
// before it leave (so the output is byte for byte the sequential one).
void Writer::advance(const EntityRef& e) {
  switch (e.kind) {
    case EntityRef::Kind::Texture: st_.ctm = s_->textures[e.index].object_to_world; st_.have_ctm = true; break;
    case EntityRef::Kind::Light:
      st_.ctm = s_->lights[e.index].light_to_world;
      st_.have_ctm = true;
      st_.outside = s_->lights[e.index].medium;
      if (lux()) st_.group = s_->lights[e.index].group;
      break;
    case EntityRef::Kind::Shape: {
      const Shape& sh = s_->shapes[e.index];
      if (sh.area_light != kNone) break;  // printed in a block that restores the state
      st_.ctm = sh.object_to_world;
      st_.have_ctm = true;
      st_.material = sh.material;
      st_.inside = sh.inside_medium;
      st_.outside = sh.outside_medium;
      st_.reverse = sh.reverse_orientation;
      break;
    }
    case EntityRef::Kind::Instance: st_.ctm = s_->instances[e.index].instance_to_world; st_.have_ctm = true; break;
    case EntityRef::Kind::Material:  // named: a definition, no state; anonymous: printed with its shape
    case EntityRef::Kind::Medium:
    case EntityRef::Kind::Object: break;  // ObjectEnd restores the state
  }
}

// Rounds of about `round_weight` values: the first half printed here, the second half by
// a helper into its own buffer, then appended; memory stays bounded by a round.
void Writer::world_in_parallel() {
  const auto& order = s_->order;
  auto weight = [&](const EntityRef& e) {
    const ParamList* p = nullptr;
    switch (e.kind) {
      case EntityRef::Kind::Shape: p = &s_->shapes[e.index].params; break;
      case EntityRef::Kind::Texture: p = &s_->textures[e.index].params; break;
      case EntityRef::Kind::Material: p = &s_->materials[e.index].params; break;
      case EntityRef::Kind::Light: p = &s_->lights[e.index].params; break;
      case EntityRef::Kind::Object: {
        size_t w = 16;
        for (auto& sh : s_->objects[e.index].shapes)
          for (auto& q : sh.params.items()) w += q.value_count();
        return w;
      }
      default: return size_t(16);
    }
    size_t w = 16;
    for (auto& q : p->items()) w += q.value_count();
    return w;
  };
  PbrtWriteOptions helper_opts = o_;
  helper_opts.threads = 1;
  for (size_t i = 0; i < order.size();) {
    size_t total = 0, j = i;
    while (j < order.size() && total < o_.round_weight) total += weight(order[j++]);
    size_t half = 0, m = i;
    while (m < j && half * 2 < total) half += weight(order[m++]);
    if (m == j && j - i > 1) --m;  // one entity heavier than the rest: keep both sides busy
    // The state the first half leaves.
    PrintedState start = st_;
    for (size_t k = i; k < m; ++k) advance(order[k]);
    PrintedState second = st_;
    st_ = std::move(start);
    OutputSink piece;
    Writer helper(*s_, piece, helper_opts);
    helper.st_ = std::move(second);
    JoiningThread t([&] {
      for (size_t k = m; k < j; ++k) helper.entity(order[k]);
    });
    for (size_t k = i; k < m; ++k) {
      entity(order[k]);
      flush();
    }
    t.join();
    *b_ += piece.str();
    st_ = std::move(helper.st_);
    flush();
    i = j;
  }
}

void Writer::media() {
  for (auto& m : s_->media) {
    if (m.carried || m.type.empty()) continue;  // printed in an earlier window, or dropped by a pass
    set_transform(m.medium_to_world);
    b_->append(size_t(indent_) * 4, ' ');
    if (lux()) {  // MakeNamedVolume "name" "type" params
      *b_ += "MakeNamedVolume ";
      append_quoted((*b_), m.name);
      *b_ += ' ';
      append_quoted((*b_), m.type);
      params(m.params);
      *b_ += '\n';
      continue;
    }
    *b_ += "MakeNamedMedium ";
    append_quoted((*b_), m.name);
    *b_ += "\n";
    b_->append(size_t(indent_) * 4 + 4, ' ');
    *b_ += "\"string type\" [ ";
    append_quoted((*b_), m.type);
    *b_ += " ]";
    params(m.params);
    *b_ += '\n';
  }
}

void Writer::header() {
  for (size_t i = 0, j; i < o_.header_comment.size(); i = j + 1) {
    j = o_.header_comment.find('\n', i);
    if (j == std::string::npos) j = o_.header_comment.size();
    *b_ += "# ";
    b_->append(o_.header_comment, i, j - i);
    *b_ += '\n';
  }
  const RenderOptions& r = s_->render;
  if (v4() && r.color_space) {
    *b_ += "ColorSpace ";
    append_quoted((*b_), *r.color_space);
    *b_ += '\n';
  }
  if (v4())
    for (auto& p : r.options.items()) {
      *b_ += "Option";
      param(p);
      *b_ += '\n';
    }
  if (r.transform_times_given && !lux()) {  // LuxRender gives the times in each MotionBegin
    *b_ += "TransformTimes ";
    append_as_float((*b_), r.shutter_open, o_.digits);
    *b_ += ' ';
    append_as_float((*b_), r.shutter_close, o_.digits);
    *b_ += '\n';
  }
  // Media first: the camera may sit in one, and MakeNamedMedium is allowed anywhere.
  // LuxRender ignores MakeNamedVolume and Exterior before WorldBegin (context.cpp's
  // VERIFY_WORLD) and gives its camera the exterior in effect at WorldEnd: its media
  // follow WorldBegin and the camera's volume is set at the end (end()).
  if (!lux()) media();
  if (r.camera) {
    set_transform(r.camera->camera_to_world.inverse());
    if (!v4()) camera_medium_ = r.camera->medium;
    if (!lux() && !r.camera->medium.empty()) set_media("", r.camera->medium);
    plugin("Camera", *r.camera);
  }
  if (r.film) plugin("Film", *r.film);
  if (r.filter) plugin("PixelFilter", *r.filter);
  if (r.sampler) plugin("Sampler", *r.sampler);
  if (r.integrator) plugin(lux() ? "SurfaceIntegrator" : "Integrator", *r.integrator);
  if (lux() && r.volume_integrator) plugin("VolumeIntegrator", *r.volume_integrator);
  if (lux() && r.renderer) plugin("Renderer", *r.renderer);
  if (r.accelerator) plugin("Accelerator", *r.accelerator);
  *b_ += "\nWorldBegin\n";
  // WorldBegin resets the transform, not the media.
  st_.ctm = AnimatedTransform{};
  st_.have_ctm = true;
  set_media("", "");
  if (o_.lux_materials && o_.lux_geometry) {
    for (const std::string* name : {&o_.lux_materials_name, &o_.lux_geometry_name}) {
      *b_ += "Include ";
      append_quoted((*b_), *name);
      *b_ += '\n';
    }
  }
  header_done_ = true;
}

void Writer::world() {
  if (!header_done_) header();
  // A later window's media (the first window's are in the header); LuxRender's are all
  // here, in the world block (with its split layout, in the materials file).
  if ((windows_++ > 0 || lux()) && !(o_.lux_materials && o_.lux_geometry)) media();
  // Two threads pay off for big entities (meshes); for many small ones the two halves
  // contend for memory and the copy of the second half eats the gain (measured on the
  // benchmark's 100k-block scene): print those on one thread.
  size_t values = 0;
  for (auto& sh : s_->shapes)
    for (auto& q : sh.params.items()) values += q.value_count();
  const bool big_entities = !s_->shapes.empty() && values / s_->shapes.size() >= o_.parallel_min_values;
  if (o_.lux_materials && o_.lux_geometry) {
    // LuxRender's split: definitions first (they precede their uses there too), then the
    // rest. Definitions change only the transform, so the geometry file prints its first one.
    auto part = [&](OutputSink* sink, bool definitions) {
      out_ = sink;
      b_ = &sink->buffer();
      for (const EntityRef& e : s_->order) {
        const bool def = e.kind == EntityRef::Kind::Texture || e.kind == EntityRef::Kind::Material;
        if (def != definitions) continue;
        entity(e);
        flush();
      }
      out_->maybe_flush();
    };
    OutputSink* main = out_;
    out_ = o_.lux_materials;
    b_ = &out_->buffer();
    media();
    part(o_.lux_materials, true);
    st_.have_ctm = false;
    part(o_.lux_geometry, false);
    out_ = main;
    b_ = &main->buffer();
    return;
  }
  if (!s_->include_outputs.empty() || o_.threads < 2 || !big_entities) {
    for (const EntityRef& e : s_->order) {
      route(entity_loc(e));
      entity(e);
      flush();
    }
  } else {
    world_in_parallel();
  }
  flush();
}

void Writer::end() {
  route({});
  // LuxRender and pbrt-v3 make the camera at WorldEnd, in the medium then current (pbrt-v3's
  // MakeCamera calls CreateMediumInterface there): the camera's medium is set last.
  if (!v4() && !camera_medium_.empty()) set_media(st_.inside, camera_medium_);
  if (!v4()) *b_ += "WorldEnd\n";
}

}  // namespace

void write_pbrt(const Scene& scene, OutputSink& out, const PbrtWriteOptions& opts) {
  Writer w(scene, out, opts);
  w.run();
}

struct PbrtStreamWriter::Impl {
  Scene empty;
  Writer w;
  OutputSink* out;
  // The header printed last: the last window's render options (every window has the
  // same as read, and the passes convert them alike; but LuxRender's camera volume is known
  // only at WorldEnd, and the last window carries every medium, which LuxRender's volume
  // integrator depends on), with the first window's media (those the header prints).
  OutputSink* body = nullptr;
  Scene head;
  bool first = true;
  Impl(OutputSink& o, OutputSink* b, const PbrtWriteOptions& opts) : w(empty, b ? *b : o, opts), out(&o), body(b) {}
};

PbrtStreamWriter::PbrtStreamWriter(OutputSink& out, const PbrtWriteOptions& opts)
    : opts_(opts), impl_(std::make_unique<Impl>(out, nullptr, opts_)) {}
PbrtStreamWriter::PbrtStreamWriter(OutputSink& out, OutputSink& body, const PbrtWriteOptions& opts)
    : opts_(opts), impl_(std::make_unique<Impl>(out, &body, opts_)) {}
PbrtStreamWriter::~PbrtStreamWriter() = default;

void PbrtStreamWriter::window(const Scene& w) {
  impl_->w.set_scene(w);
  if (impl_->body) {
    if (impl_->first) {
      impl_->first = false;
      for (const Medium& m : w.media)
        if (!m.carried) impl_->head.media.push_back(m);
      OutputSink discarded;  // printed again at the end; printed now for the state it leaves
      impl_->w.header_into(discarded);
    }
    impl_->head.render = w.render;
    impl_->w.set_camera_medium(w.render);
  }
  impl_->w.world();
  impl_->w.set_scene(impl_->empty);  // the window is about to go
}

void PbrtStreamWriter::materials_moved(const std::vector<uint32_t>& old_to_new) { impl_->w.materials_moved(old_to_new); }

bool PbrtStreamWriter::finish(std::string& error) {
  impl_->w.end();
  if (!impl_->body) return true;
  Writer(impl_->head, *impl_->out, opts_).header();
  return impl_->body->close(error) && impl_->out->append_contents_of(*impl_->body, error);
}

}  // namespace scenec
