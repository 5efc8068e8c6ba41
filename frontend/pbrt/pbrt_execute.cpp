// What each PBRT directive does to the graphics state and the scene (pbrt-v3 core/api.cpp,
// pbrt-v4 scene.cpp BasicSceneBuilder): transforms compose, blocks save and restore,
// definitions enter the name tables, and shapes, lights and instances are emitted into
// the IR with the state resolved.
#include <fmt/format.h>

#include "frontend/pbrt/pbrt_parser.hpp"
#include "frontend/pbrt/transform_ops.hpp"

namespace scenec::pbrt {
namespace {

std::optional<AttributeTarget> attribute_target(std::string_view s) {
  if (s == "shape") return AttributeTarget::Shape;
  if (s == "light") return AttributeTarget::Light;
  if (s == "material") return AttributeTarget::Material;
  if (s == "medium") return AttributeTarget::Medium;
  if (s == "texture") return AttributeTarget::Texture;
  return std::nullopt;
}

// A redefined name gets the first free "<name>-renamed-<n>" (pbrt --upgrade's spelling),
// so that every definition keeps its own name in the IR and in pbrt-v4 output.
template <class Taken>
std::string unused_name(const std::string& name, Taken&& taken) {
  for (int i = 2;; ++i) {
    std::string alt = fmt::format("{}-renamed-{}", name, i);
    if (!taken(alt)) return alt;
  }
}

}  // namespace

void Parser::apply_transform(const Mat4& m, bool concat) {
  GraphicsState& g = gs_.top();
  if (motion_key_ >= 0) {  // LuxRender motion block: each transform is the next keyframe
    if (motion_key_ > 1) {
      diags_.error(Group::Invalid, directive_loc_, {}, "MotionBegin gives two times: a third transform has no time");
      return;
    }
    g.active = uint8_t(1 << motion_key_);
    ++motion_key_;
  }
  if (g.active == 3 && !g.ctm.animated()) {  // the usual case: one product, not two
    g.ctm.set_static(concat ? Mat4(g.ctm.start * m) : m);
    return;
  }
  Mat4 s = g.ctm.start, e = g.ctm.end();
  if (g.active & 1) s = concat ? Mat4(s * m) : m;
  if (g.active & 2) e = concat ? Mat4(e * m) : m;
  g.ctm.set(s, e);
}

Plugin Parser::take_plugin() {
  Plugin p;
  p.type = strings_.empty() ? std::string() : strings_[0];
  p.params = std::move(params_);
  params_ = ParamList();
  p.loc = directive_loc_;
  return p;
}

void Parser::world_only(SourceLoc l) {
  if (!in_world_ && !first_world_directive_.valid()) first_world_directive_ = l;
}

void Parser::options_only(SourceLoc l) {
  if (in_world_)
    diags_.error(Group::Invalid, l, std::string(directive_spec(directive_).name),
                 fmt::format("{} is a render option and must come before WorldBegin", directive_spec(directive_).name));
}

void Parser::apply_attribute_defaults(ParamList& params, AttributeTarget t) {
  for (auto& d : gs_.top().attribute_defaults[size_t(t)].items())
    if (!params.has(d.name)) params.add(d);
  for (auto& p : params.items()) p.looked_up = false;  // has() above is not a use
}

// Texture references resolve when they are made (pbrt-v3 scopes textures by attribute
// block); the IR names the unique texture they meant.
void Parser::resolve_texture_refs(ParamList& params) {
  for (auto& p : params.items()) {
    if (p.type != ParamType::Texture || p.strings.empty()) continue;
    const std::string& name = p.strings[0];
    uint32_t f = gs_.float_textures.lookup_any(name);
    uint32_t s = gs_.spectrum_textures.lookup_any(name);
    if (f == kNone && s == kNone) {
      diags_.error(Group::Invalid, p.loc, name, fmt::format("texture \"{}\" is not defined", name));
      continue;
    }
    // Float and spectrum textures are separate namespaces; when both have the name, the
    // plugin's parameter type decides, which the name alone does not tell: keep it.
    if (f != kNone && s == kNone) p.strings[0] = scene_.textures[f].name;
    else if (s != kNone && f == kNone) p.strings[0] = scene_.textures[s].name;
  }
}

void Parser::push_state(BlockKind k, SourceLoc l) { gs_.push(k, l); }
void Parser::pop_state(BlockKind k, SourceLoc l) { gs_.pop(k, l, diags_); }

void Parser::add_shape(Plugin p) {
  GraphicsState& g = gs_.top();
  Shape s;
  static_cast<Plugin&>(s) = std::move(p);
  apply_attribute_defaults(s.params, AttributeTarget::Shape);
  resolve_texture_refs(s.params);
  s.object_to_world = g.ctm;
  s.material = g.material;
  s.area_light = g.area_light;
  s.reverse_orientation = g.reverse_orientation;
  s.inside_medium = g.inside_medium;
  s.outside_medium = g.outside_medium;
  if (current_object_ != kNone) {
    if (s.area_light != kNone)
      diags_.warning(Group::Unsupported, s.loc, "instanced-area-light",
                     "area lights are not supported with object instancing (pbrt ignores this one)");
    scene_.objects[current_object_].shapes.push_back(std::move(s));
    return;
  }
  if (opts_.windows)
    for (auto& q : s.params.items()) window_values_ += q.value_count();
  scene_.shapes.push_back(std::move(s));
  order(EntityRef::Kind::Shape, scene_.shapes.size() - 1);
}

void Parser::execute() {
  const SourceLoc l = directive_loc_;
  GraphicsState& g = gs_.top();
  executed_ = true;
  auto n = [&](size_t i) { return numbers_[i]; };
  switch (directive_) {
    case Directive::None: return;
    case Directive::Identity: apply_transform(Mat4::Identity(), false); return;
    case Directive::Translate: apply_transform(translate_matrix(n(0), n(1), n(2)), true); return;
    case Directive::Scale: apply_transform(scale_matrix(n(0), n(1), n(2)), true); return;
    case Directive::Rotate: {
      auto m = rotate_matrix(n(0), Vec3(n(1), n(2), n(3)));
      if (!m) {
        diags_.warning(Group::Invalid, l, "rotate-axis", "Rotate about a zero-length axis is ignored");
        return;
      }
      apply_transform(*m, true);
      return;
    }
    case Directive::LookAt: {
      auto m = look_at_matrix({n(0), n(1), n(2)}, {n(3), n(4), n(5)}, {n(6), n(7), n(8)});
      if (!m) {
        diags_.warning(Group::Invalid, l, "lookat",
                       "LookAt: the up vector is parallel to the view direction (or the eye is at the target); "
                       "pbrt uses the identity, and so do we");
        return;
      }
      // LuxRender's LookAt is x-mirrored relative to pbrt's (LuxRays: right = dir x up;
      // DESIGN.md §3): the IR keeps pbrt's frame.
      if (lux()) m->row(0) *= -1;
      apply_transform(*m, true);
      return;
    }
    case Directive::ConcatTransform:
    case Directive::Transform:
      apply_transform(matrix_from_pbrt(numbers_.data()), directive_ == Directive::ConcatTransform);
      return;
    case Directive::CoordinateSystem: named_coordsys_[strings_[0]] = g.ctm; return;
    case Directive::CoordSysTransform: {
      auto it = named_coordsys_.find(strings_[0]);
      if (it == named_coordsys_.end()) {
        diags_.warning(Group::Invalid, string_locs_[0], strings_[0],
                       fmt::format("coordinate system \"{}\" is not defined; CoordSysTransform ignored", strings_[0]));
        return;
      }
      // Both ends are replaced, whatever ActiveTransform says (pbrt-v3 and v4 do so).
      g.ctm = it->second;
      return;
    }
    case Directive::ActiveTransform:
      g.active = bare_word_ == "StartTime" ? 1 : bare_word_ == "EndTime" ? 2 : 3;
      return;
    case Directive::TransformTimes:
      options_only(l);
      scene_.render.shutter_open = n(0);
      scene_.render.shutter_close = n(1);
      scene_.render.transform_times_given = true;
      scene_.render.transform_times_loc = l;
      return;

    case Directive::Camera: {
      options_only(l);
      Camera c;
      static_cast<Plugin&>(c) = take_plugin();
      bool singular = std::abs(g.ctm.start.determinant()) < 1e-300 || std::abs(g.ctm.end().determinant()) < 1e-300;
      if (singular) {
        diags_.error(Group::Invalid, l, "camera", "the transform at Camera is singular: the camera cannot be placed");
        return;
      }
      c.camera_to_world = g.ctm.inverse();
      c.medium = g.outside_medium;
      named_coordsys_["camera"] = c.camera_to_world;
      if (scene_.render.camera)
        diags_.warning(Group::Redefinition, l, "camera", "a second Camera replaces the first");
      scene_.render.camera = std::move(c);
      return;
    }
    case Directive::Film:
    case Directive::Sampler:
    case Directive::PixelFilter:
    case Directive::Integrator:
    case Directive::Accelerator: {
      options_only(l);
      auto& slot = directive_ == Directive::Film       ? scene_.render.film
                   : directive_ == Directive::Sampler  ? scene_.render.sampler
                   : directive_ == Directive::PixelFilter ? scene_.render.filter
                   : directive_ == Directive::Integrator ? scene_.render.integrator
                                                          : scene_.render.accelerator;
      if (slot)
        diags_.warning(Group::Redefinition, l, std::string(directive_spec(directive_).name),
                       fmt::format("a second {} replaces the first", directive_spec(directive_).name));
      slot = take_plugin();
      return;
    }
    case Directive::SurfaceIntegrator: {
      options_only(l);
      if (!lux())
        diags_.warning(Group::Deprecated, l, "SurfaceIntegrator",
                       "SurfaceIntegrator is pbrt-v2 syntax; read as Integrator");
      scene_.render.integrator = take_plugin();
      return;
    }
    case Directive::VolumeIntegrator:
    case Directive::Renderer:
      if (lux()) {
        options_only(l);
        (directive_ == Directive::Renderer ? scene_.render.renderer : scene_.render.volume_integrator) = take_plugin();
        return;
      }
      diags_.warning(Group::Unsupported, l, std::string(directive_spec(directive_).name),
                     fmt::format("{} is pbrt-v2 syntax with no pbrt-v3 or pbrt-v4 equivalent; dropped",
                                 directive_spec(directive_).name));
      return;
    case Directive::ColorSpace:
      signs_.add(Dialect::PbrtV4, l, "ColorSpace");
      scene_.render.color_space = strings_[0];
      scene_.render.color_space_loc = l;
      return;
    case Directive::Option:
      signs_.add(Dialect::PbrtV4, l, "Option");
      for (auto& p : params_.items()) scene_.render.options.set(std::move(p));
      params_ = ParamList();
      return;
    case Directive::MakeNamedMedium: {
      Medium m;
      static_cast<Plugin&>(m) = take_plugin();
      m.name = strings_[0];
      apply_attribute_defaults(m.params, AttributeTarget::Medium);
      auto t = m.params.get_string("type");
      if (!t) {
        diags_.error(Group::Invalid, l, m.name, fmt::format("medium \"{}\" has no \"string type\"", m.name));
        return;
      }
      m.type = *t;
      m.params.erase("type");
      m.medium_to_world = g.ctm;
      if (medium_names_.find(m.name) != kNone)
        diags_.warning(Group::Redefinition, l, m.name, fmt::format("medium \"{}\" is defined again; the new one replaces it", m.name));
      scene_.media.push_back(std::move(m));
      order(EntityRef::Kind::Medium, scene_.media.size() - 1);
      return;
    }
    case Directive::MediumInterface:
      g.inside_medium = strings_[0];
      g.outside_medium = strings_.size() > 1 ? strings_[1] : strings_[0];
      for (size_t i = 0; i < strings_.size(); ++i)
        if (!strings_[i].empty() && medium_names_.find(strings_[i]) == kNone)
          diags_.error(Group::Invalid, string_locs_.size() > i ? string_locs_[i] : l, strings_[i],
                       fmt::format("medium \"{}\" is not defined", strings_[i]));
      return;

    case Directive::WorldBegin:
      if (in_world_) diags_.error(Group::Invalid, l, "WorldBegin", "a second WorldBegin");
      if (first_world_directive_.valid())
        diags_.error(Group::Invalid, first_world_directive_, "world-before-WorldBegin",
                     "this directive belongs inside the world block, after WorldBegin");
      in_world_ = true;
      scene_.world_seen = true;
      world_begin_loc_ = l;
      g.ctm = AnimatedTransform{};
      g.active = 3;
      named_coordsys_["world"] = g.ctm;
      return;
    case Directive::WorldEnd:
      signs_.add(Dialect::PbrtV3, l, "WorldEnd");
      // LuxRender's camera sits in the exterior volume in effect at WorldEnd (its
      // Context::WorldEnd), not in the one at Camera (Exterior is a world directive there).
      if (lux() && scene_.render.camera) scene_.render.camera->medium = g.outside_medium;
      if (lux() && render_as_read_ && render_as_read_->camera) render_as_read_->camera->medium = g.outside_medium;  // later windows
      return;
    case Directive::AttributeBegin: world_only(l); push_state(BlockKind::Attribute, l); return;
    case Directive::AttributeEnd: pop_state(BlockKind::Attribute, l); return;
    case Directive::TransformBegin:
      signs_.add(Dialect::PbrtV3, l, "TransformBegin");
      push_state(BlockKind::Transform, l);
      return;
    case Directive::TransformEnd: pop_state(BlockKind::Transform, l); return;
    case Directive::ObjectBegin: {
      world_only(l);
      if (current_object_ != kNone) {
        diags_.error(Group::Invalid, l, "ObjectBegin", "ObjectBegin inside another ObjectBegin");
        return;
      }
      push_state(BlockKind::Object, l);
      std::string name = strings_[0];
      if (object_names_.find(name) != kNone) {
        diags_.warning(Group::Redefinition, string_locs_[0], name,
                       fmt::format("object \"{}\" is defined again; later instances use the new one", name));
      }
      scene_.objects.push_back(ObjectDef{name, l, {}});
      current_object_ = uint32_t(scene_.objects.size() - 1);
      order(EntityRef::Kind::Object, current_object_);
      return;
    }
    case Directive::ObjectEnd:
      if (current_object_ == kNone) {
        diags_.error(Group::Invalid, l, "ObjectEnd", "ObjectEnd without ObjectBegin");
        return;
      }
      current_object_ = kNone;
      pop_state(BlockKind::Object, l);
      return;
    case Directive::ObjectInstance: {
      world_only(l);
      if (current_object_ != kNone) {
        diags_.error(Group::Invalid, l, "ObjectInstance", "ObjectInstance inside an ObjectBegin block");
        return;
      }
      uint32_t o = object_names_.find(strings_[0]);
      if (o == kNone) {
        diags_.error(Group::Invalid, string_locs_[0], strings_[0], fmt::format("object \"{}\" is not defined", strings_[0]));
        return;
      }
      scene_.instances.push_back(Instance{o, g.ctm, l});
      order(EntityRef::Kind::Instance, scene_.instances.size() - 1);
      return;
    }

    case Directive::Attribute: {
      signs_.add(Dialect::PbrtV4, l, "Attribute");
      auto t = attribute_target(strings_[0]);
      if (!t) {
        diags_.error(Group::Invalid, string_locs_[0], strings_[0],
                     fmt::format("unknown Attribute target \"{}\" (shape, light, material, medium or texture)", strings_[0]));
        return;
      }
      for (auto& p : params_.items()) g.attribute_defaults[size_t(*t)].set(std::move(p));
      params_ = ParamList();
      return;
    }
    case Directive::Shape: world_only(l); add_shape(take_plugin()); return;
    case Directive::LightSource: {
      world_only(l);
      Light li;
      static_cast<Plugin&>(li) = take_plugin();
      apply_attribute_defaults(li.params, AttributeTarget::Light);
      li.light_to_world = g.ctm;
      li.medium = g.outside_medium;
      li.group = g.light_group;
      scene_.lights.push_back(std::move(li));
      order(EntityRef::Kind::Light, scene_.lights.size() - 1);
      return;
    }
    case Directive::AreaLightSource: {
      world_only(l);
      AreaLight a;
      static_cast<Plugin&>(a) = take_plugin();
      apply_attribute_defaults(a.params, AttributeTarget::Light);
      a.group = g.light_group;
      scene_.area_lights.push_back(std::move(a));
      g.area_light = uint32_t(scene_.area_lights.size() - 1);
      return;
    }
    case Directive::Material:
    case Directive::MakeNamedMaterial: {
      world_only(l);
      Material m;
      static_cast<Plugin&>(m) = take_plugin();
      apply_attribute_defaults(m.params, AttributeTarget::Material);
      resolve_texture_refs(m.params);
      if (directive_ == Directive::MakeNamedMaterial) {
        std::string name = m.type;
        auto t = m.params.get_string("type");
        m.params.erase("type");
        m.type = t.value_or("");
        if (!t)
          diags_.warning(Group::Invalid, l, name,
                         fmt::format("named material \"{}\" has no \"string type\" (pbrt reads it as no material)", name));
        m.name = name;
        if (material_names_.find(name) != kNone) {
          diags_.warning(Group::Redefinition, l, name, fmt::format("named material \"{}\" is defined again", name));
          m.name = unused_name(name, [&](const std::string& n) { return material_names_.find(n) != kNone; });
        }
      }
      // Mix operands name other materials: point them at the unique names in scope.
      for (auto& p : m.params.items())
        if (p.type == ParamType::String &&
            (p.name == "namedmaterial1" || p.name == "namedmaterial2" || p.name == "materials"))
          for (auto& s : p.strings) {
            uint32_t i = gs_.materials.lookup_any(s);
            if (i != kNone) s = scene_.materials[i].name;
            else if (!s.empty())
              diags_.error(Group::Invalid, p.loc, s, fmt::format("mix operand \"{}\" is not a named material", s));
          }
      scene_.materials.push_back(std::move(m));
      uint32_t idx = uint32_t(scene_.materials.size() - 1);
      order(EntityRef::Kind::Material, idx);
      if (directive_ == Directive::MakeNamedMaterial) gs_.materials.bind(strings_[0], idx);
      else g.material = idx;
      return;
    }
    case Directive::NamedMaterial: {
      world_only(l);
      uint32_t i = gs_.materials.lookup_any(strings_[0]);
      if (i == kNone) {
        diags_.error(Group::Invalid, string_locs_[0], strings_[0],
                     fmt::format("named material \"{}\" is not defined", strings_[0]));
        return;
      }
      g.material = i;
      return;
    }
    case Directive::Texture: {
      world_only(l);
      Texture t;
      t.name = strings_[0];
      std::string cls = strings_[1];
      t.type = strings_[2];
      t.params = std::move(params_);
      params_ = ParamList();
      t.loc = l;
      if (cls == "float") t.cls = Texture::Class::Float;
      else if (cls == "spectrum") t.cls = Texture::Class::Spectrum;
      else if (cls == "color" || cls == "rgb") {
        signs_.add(Dialect::PbrtV3, string_locs_[1], "texture class 'color'");
        t.cls = Texture::Class::Spectrum;
      } else if (lux() && cls == "fresnel") {
        t.cls = Texture::Class::Fresnel;
      } else {
        diags_.error(Group::Invalid, string_locs_[1], cls,
                     fmt::format("texture class \"{}\" is neither \"float\" nor \"spectrum\"", cls));
        return;
      }
      apply_attribute_defaults(t.params, AttributeTarget::Texture);
      resolve_texture_refs(t.params);
      t.object_to_world = g.ctm;
      ScopedNames& names = t.cls == Texture::Class::Float ? gs_.float_textures : gs_.spectrum_textures;
      if (names.lookup_any(t.name) != kNone) {
        diags_.warning(Group::Redefinition, l, t.name, fmt::format("texture \"{}\" is defined again", t.name));
        t.name = unused_name(t.name, [&](const std::string& n) { return names.lookup_any(n) != kNone; });
      }
      scene_.textures.push_back(std::move(t));
      uint32_t idx = uint32_t(scene_.textures.size() - 1);
      names.bind(strings_[0], idx);
      names.bind(scene_.textures[idx].name, idx);
      order(EntityRef::Kind::Texture, idx);
      return;
    }
    case Directive::ReverseOrientation: g.reverse_orientation = !g.reverse_orientation; return;
    case Directive::Include:
    case Directive::Import: return;  // done when the file name arrived

    // LuxRender
    case Directive::LightGroup: g.light_group = strings_[0]; return;
    case Directive::MakeNamedVolume: {
      world_only(l);  // LuxRender ignores it before WorldBegin
      Medium m;
      static_cast<Plugin&>(m) = take_plugin();
      m.name = strings_[0];
      m.type = strings_[1];
      m.medium_to_world = g.ctm;
      if (medium_names_.find(m.name) != kNone)
        diags_.warning(Group::Redefinition, l, m.name, fmt::format("volume \"{}\" is defined again; the new one replaces it", m.name));
      scene_.media.push_back(std::move(m));
      order(EntityRef::Kind::Medium, scene_.media.size() - 1);
      return;
    }
    case Directive::Exterior:
    case Directive::Interior:
      world_only(l);
      // LuxRender's "" (or an undefined name) is the world's default volume.
      if (!strings_[0].empty() && medium_names_.find(strings_[0]) == kNone)
        diags_.error(Group::Invalid, string_locs_.empty() ? l : string_locs_[0], strings_[0],
                     fmt::format("volume \"{}\" is not defined", strings_[0]));
      (directive_ == Directive::Exterior ? g.outside_medium : g.inside_medium) = strings_[0];
      return;
    case Directive::MotionBegin:
      // MotionBegin [t0 t1]: the next transforms are the keyframes at t0 and t1.
      if (motion_key_ >= 0) diags_.error(Group::Syntax, l, {}, "MotionBegin inside MotionBegin");
      scene_.render.shutter_open = n(0);
      scene_.render.shutter_close = n(1);
      scene_.render.transform_times_given = true;
      scene_.render.transform_times_loc = l;
      motion_key_ = 0;
      g.active = 1;
      return;
    case Directive::MotionEnd:
      if (motion_key_ < 0) diags_.error(Group::Syntax, l, {}, "MotionEnd without MotionBegin");
      motion_key_ = -1;
      g.active = 3;
      return;
    case Directive::PortalShape: {
      world_only(l);
      add_shape(take_plugin());
      Shape& sh = current_object_ != kNone ? scene_.objects[current_object_].shapes.back() : scene_.shapes.back();
      sh.portal = true;
      return;
    }
    case Directive::MotionInstance:
    case Directive::PortalInstance:
    case Directive::Volume:
      diags_.warning(Group::Unsupported, l, std::string(directive_spec(directive_).name),
                     fmt::format("{} is not read yet: dropped", directive_spec(directive_).name));
      return;
    case Directive::SearchPath:
      scene_.search_paths.insert(scene_.search_paths.begin(), strings_[0]);
      return;
  }
}

}  // namespace scenec::pbrt
