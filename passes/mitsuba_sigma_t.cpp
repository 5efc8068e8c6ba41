#include "passes/mitsuba_sigma_t.hpp"

#include <algorithm>

namespace scenec {

void fold_sigma_t_peak(ParamList& params, SourceLoc loc) {
  Param* t = params.find("sigma_t");
  if (!t || t->type != ParamType::Rgb || t->floats.size() != 3) return;
  const float peak = std::max({t->floats[0], t->floats[1], t->floats[2]});
  if (!(peak > 1)) return;
  for (float& v : t->floats) v /= peak;
  const float scale = params.get_float("scale").value_or(1);
  params.set(ParamList::make_float("scale", {scale * peak}, loc));
}

}  // namespace scenec
