// The directives of the PBRT family (and of LuxRender 1.x, which shares pbrt-v1's syntax)
// and the arguments each takes before its parameter list. The grammar only knows the keywords; this table is what the frontend checks.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace scenec::pbrt {

enum class Directive : uint8_t {
  None,
  // transforms
  Identity, Translate, Scale, Rotate, LookAt, ConcatTransform, Transform, CoordinateSystem,
  CoordSysTransform, ActiveTransform, TransformTimes,
  // render options
  Camera, Film, Sampler, PixelFilter, Integrator, Accelerator, ColorSpace, Option,
  MakeNamedMedium, MediumInterface,
  // pbrt-v2 render options still found in real files
  SurfaceIntegrator, VolumeIntegrator, Renderer,
  // blocks
  WorldBegin, WorldEnd, AttributeBegin, AttributeEnd, TransformBegin, TransformEnd,
  ObjectBegin, ObjectEnd, ObjectInstance,
  // world
  Attribute, Shape, LightSource, AreaLightSource, Material, MakeNamedMaterial, NamedMaterial,
  Texture, ReverseOrientation,
  // files
  Include, Import,
  // LuxRender 1.x only (its grammar alone has these keywords)
  LightGroup, MakeNamedVolume, Exterior, Interior, MotionBegin, MotionEnd, MotionInstance, PortalShape,
  PortalInstance, SearchPath, Volume,
};

// What follows the keyword: `numbers` numbers (bracketed or not when `bracketed_ok`),
// or between `min_strings` and `max_strings` strings, then a parameter list if `params`.
struct DirectiveSpec {
  std::string_view name;
  uint8_t numbers = 0;
  bool bracketed_ok = false;
  uint8_t min_strings = 0;
  uint8_t max_strings = 0;
  bool params = false;
  bool bare_word = false;  // ActiveTransform StartTime|EndTime|All
};

std::optional<Directive> directive_from_keyword(std::string_view kw);
const DirectiveSpec& directive_spec(Directive d);

}  // namespace scenec::pbrt
