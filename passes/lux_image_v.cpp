#include "passes/lux_image_v.hpp"

#include <fmt/format.h>

namespace scenec {

void mirror_image_t(Texture& t, DiagnosticEngine& d) {
  const std::string mapping = t.params.get_string("mapping").value_or("uv");
  const float vdelta = t.params.get_float("vdelta").value_or(0);
  if (mapping == "uv") {
    const float vscale = t.params.get_float("vscale").value_or(1);
    t.params.set(ParamList::make_float("vscale", {-vscale}, t.loc));
  } else if (mapping == "planar") {
    Param* v2 = t.params.find("v2");
    std::vector<float> v = v2 && v2->floats.size() == 3 ? v2->floats : std::vector<float>{0, 1, 0};
    for (float& x : v) x = -x;
    t.params.set(ParamList::make_typed(ParamType::Vector3, "v2", std::move(v), t.loc));
  } else {
    d.warning(Group::Approximated, t.loc, mapping,
              fmt::format("a {} mapping cannot turn the image upside down: LuxRender and pbrt-v3 read it mirrored in t", mapping));
    return;
  }
  t.params.set(ParamList::make_float("vdelta", {1 - vdelta}, t.loc));
  // Written here: not parameters the source left unread.
  for (const char* n : {"vscale", "vdelta", "v2"}) t.params.find(n);
}

}  // namespace scenec
