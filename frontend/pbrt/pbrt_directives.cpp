#include "frontend/pbrt/pbrt_directives.hpp"

#include <array>
#include <vector>
#include <unordered_map>

namespace scenec::pbrt {
namespace {

struct Row {
  Directive d;
  DirectiveSpec spec;
};

// name, numbers, bracketed_ok, min_strings, max_strings, params, bare_word
const std::array kTable{
    Row{Directive::Identity, {"Identity"}},
    Row{Directive::Translate, {"Translate", 3}},
    Row{Directive::Scale, {"Scale", 3}},
    Row{Directive::Rotate, {"Rotate", 4}},
    Row{Directive::LookAt, {"LookAt", 9}},
    Row{Directive::ConcatTransform, {"ConcatTransform", 16, true}},
    Row{Directive::Transform, {"Transform", 16, true}},
    Row{Directive::CoordinateSystem, {"CoordinateSystem", 0, false, 1, 1}},
    Row{Directive::CoordSysTransform, {"CoordSysTransform", 0, false, 1, 1}},
    Row{Directive::ActiveTransform, {"ActiveTransform", 0, false, 0, 0, false, true}},
    Row{Directive::TransformTimes, {"TransformTimes", 2}},
    Row{Directive::Camera, {"Camera", 0, false, 1, 1, true}},
    Row{Directive::Film, {"Film", 0, false, 1, 1, true}},
    Row{Directive::Sampler, {"Sampler", 0, false, 1, 1, true}},
    Row{Directive::PixelFilter, {"PixelFilter", 0, false, 1, 1, true}},
    Row{Directive::Integrator, {"Integrator", 0, false, 1, 1, true}},
    Row{Directive::Accelerator, {"Accelerator", 0, false, 1, 1, true}},
    Row{Directive::ColorSpace, {"ColorSpace", 0, false, 1, 1}},
    Row{Directive::Option, {"Option", 0, false, 0, 0, true}},
    Row{Directive::MakeNamedMedium, {"MakeNamedMedium", 0, false, 1, 1, true}},
    Row{Directive::MediumInterface, {"MediumInterface", 0, false, 1, 2}},
    Row{Directive::SurfaceIntegrator, {"SurfaceIntegrator", 0, false, 1, 1, true}},
    Row{Directive::VolumeIntegrator, {"VolumeIntegrator", 0, false, 1, 1, true}},
    Row{Directive::Renderer, {"Renderer", 0, false, 1, 1, true}},
    Row{Directive::WorldBegin, {"WorldBegin"}},
    Row{Directive::WorldEnd, {"WorldEnd"}},
    Row{Directive::AttributeBegin, {"AttributeBegin"}},
    Row{Directive::AttributeEnd, {"AttributeEnd"}},
    Row{Directive::TransformBegin, {"TransformBegin"}},
    Row{Directive::TransformEnd, {"TransformEnd"}},
    Row{Directive::ObjectBegin, {"ObjectBegin", 0, false, 1, 1}},
    Row{Directive::ObjectEnd, {"ObjectEnd"}},
    Row{Directive::ObjectInstance, {"ObjectInstance", 0, false, 1, 1}},
    Row{Directive::Attribute, {"Attribute", 0, false, 1, 1, true}},
    Row{Directive::Shape, {"Shape", 0, false, 1, 1, true}},
    Row{Directive::LightSource, {"LightSource", 0, false, 1, 1, true}},
    Row{Directive::AreaLightSource, {"AreaLightSource", 0, false, 1, 1, true}},
    Row{Directive::Material, {"Material", 0, false, 1, 1, true}},
    Row{Directive::MakeNamedMaterial, {"MakeNamedMaterial", 0, false, 1, 1, true}},
    Row{Directive::NamedMaterial, {"NamedMaterial", 0, false, 1, 1}},
    Row{Directive::Texture, {"Texture", 0, false, 3, 3, true}},
    Row{Directive::ReverseOrientation, {"ReverseOrientation"}},
    Row{Directive::Include, {"Include", 0, false, 1, 1}},
    Row{Directive::Import, {"Import", 0, false, 1, 1}},
    Row{Directive::LightGroup, {"LightGroup", 0, false, 1, 1}},
    Row{Directive::MakeNamedVolume, {"MakeNamedVolume", 0, false, 2, 2, true}},
    Row{Directive::Exterior, {"Exterior", 0, false, 1, 1}},
    Row{Directive::Interior, {"Interior", 0, false, 1, 1}},
    Row{Directive::MotionBegin, {"MotionBegin", 2, true}},
    Row{Directive::MotionEnd, {"MotionEnd"}},
    Row{Directive::MotionInstance, {"MotionInstance", 0, false, 1, 2}},
    Row{Directive::PortalShape, {"PortalShape", 0, false, 1, 1, true}},
    Row{Directive::PortalInstance, {"PortalInstance", 0, false, 1, 1}},
    Row{Directive::SearchPath, {"SearchPath", 0, false, 1, 1}},
    Row{Directive::Volume, {"Volume", 0, false, 1, 1, true}},
};

}  // namespace

std::optional<Directive> directive_from_keyword(std::string_view kw) {
  // Called for every directive: buckets by length and last letter, which leave at most a
  // few names to compare (cheaper than hashing the whole word).
  static const auto buckets = [] {
    std::array<std::vector<const Row*>, 64> b;
    for (auto& r : kTable) b[(r.spec.name.size() * 8 + size_t(r.spec.name.back())) & 63].push_back(&r);
    return b;
  }();
  if (kw.empty()) return std::nullopt;
  for (const Row* r : buckets[(kw.size() * 8 + size_t(kw.back())) & 63])
    if (r->spec.name == kw) return r->d;
  return std::nullopt;
}

const DirectiveSpec& directive_spec(Directive d) {
  // Called for every token: an array indexed by the enum, built once.
  static const auto by_directive = [] {
    std::array<DirectiveSpec, size_t(Directive::Volume) + 1> a{};
    a[size_t(Directive::None)] = DirectiveSpec{"<none>"};
    for (auto& r : kTable) a[size_t(r.d)] = r.spec;
    return a;
  }();
  return by_directive[size_t(d)];
}

}  // namespace scenec::pbrt
