// Mitsuba 3 reads a homogeneous medium's RGB sigma_t as a reflectance and refuses a component
// over 1 ("Invalid RGB reflectance value"; its scale multiplies sigma_t): the largest
// component is moved into the scale, which leaves sigma_t x scale as it was.
#pragma once
#include "ir/params.hpp"

namespace scenec {

// `params` holds "sigma_t" (RGB) and perhaps "scale"; both are rewritten when needed.
void fold_sigma_t_peak(ParamList& params, SourceLoc loc);

}  // namespace scenec
