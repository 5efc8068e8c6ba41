// Before a LuxRender file is converted window by window: what the windows cannot find on
// their own. glass2 takes its index from the volumes its shapes sit in, and a shape may
// come long after the material was printed (LuxBlend writes every material first, in the
// .lxm, and the geometry after). One parse of the file, window by window and keeping
// nothing but the indices, finds them first; memory stays that of a window, time is one
// more parse.
#pragma once
#include "driver/options.hpp"
#include "frontend/pbrt/pbrt_frontend.hpp"
#include "passes/lux_to_pbrt.hpp"

namespace scenec {

// The glass2 indices of the LuxRender file `o.input`, read with `fo` (its read policy and
// dialect; the windows are the scan's own). The parse's diagnostics are not kept: the
// conversion's parse reports them. Returns false when the file did not parse.
bool scan_lux_glass2(const Options& o, pbrt::FrontendOptions fo, Glass2Indices& out);

}  // namespace scenec
