#include "passes/mark_environment_maps.hpp"

namespace scenec {

namespace {

// A number looked at without marking it used: the conversion passes decide what is reported.
float peek_float(const ParamList& params, std::string_view name, float def) {
  const Param* q = params.peek(name);
  if (q && !q->floats.empty()) return q->floats[0];
  if (q && !q->ints.empty()) return float(q->ints[0]);
  return def;
}

}  // namespace

EnvMapping env_mapping_read_by(Dialect d) { return d == Dialect::PbrtV4 ? EnvMapping::EqualArea : EnvMapping::Equirect; }

float env_gamma_read_by(Dialect d) {
  // pbrt-v3 and LuxRender take 8-bit values as they are; pbrt-v4 and Mitsuba decode sRGB.
  return d == Dialect::PbrtV3 || d == Dialect::Lux ? 1.f : 0.f;
}

void mark_environment_maps(PassContext& ctx) {
  const Dialect d = ctx.scene.dialect;
  for (Light& l : ctx.scene.lights) {
    const bool mitsuba = d == Dialect::Mitsuba06 || d == Dialect::Mitsuba3;
    const bool is_env = mitsuba ? l.type == "envmap" : (l.type == "infinite" || l.type == "infinitesample" || l.type == "exinfinite");
    // A goniometric light's image is a map of directions too, read like an environment
    // map (pbrt-v3 and LuxRender: equirect; pbrt-v4: equal-area, square) in a frame whose y
    // and z are swapped by both (pbrt-v3 GonioPhotometricLight::Scale, pbrt-v4
    // GoniometricLight::Create's swapYZ): the same resampling carries it over.
    const bool is_gonio = !mitsuba && l.type == "goniometric";
    if (!is_env && !is_gonio) continue;
    const char* file = mitsuba || d == Dialect::PbrtV4 ? "filename" : "mapname";
    const Param* f = l.params.peek(file);
    if (!f && d == Dialect::PbrtV4) f = l.params.peek("mapname");  // read as v4 from an ambiguous file
    if (!f && d == Dialect::PbrtV3) f = l.params.peek("filename");
    if (!f || f->strings.empty() || f->strings[0].empty()) continue;
    l.env_mapping = env_mapping_read_by(d);
    l.env_gamma = env_gamma_read_by(d);
    if (d == Dialect::Lux && !is_gonio) {
      const Param* mp = l.params.peek("mapping");
      const std::string m = mp && !mp->strings.empty() ? mp->strings[0] : "latlong";
      l.env_mapping = m == "angular" ? EnvMapping::LuxAngular : m == "vcross" ? EnvMapping::LuxVCross : EnvMapping::Equirect;
      l.env_gamma = peek_float(l.params, "gamma", 1);
    } else if (d == Dialect::Mitsuba06) {
      // 0.6's "gamma": -1 sRGB, 0 the file's own, any other value a power law.
      const float g = peek_float(l.params, "gamma", 0);
      l.env_gamma = g == -1 ? 0.f : g;
    }
  }
}

}  // namespace scenec
