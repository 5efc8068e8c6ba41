// The Mitsuba frontend's last stage: the expanded XML tree lowered into the IR
// in the Mitsuba dialect, losslessly. Plugins keep Mitsuba's type and parameter names (as
// the file wrote them: camelCase in 0.x, snake_case in 2/3); objects nested in others
// (a bsdf in a twosided, a texture in a bsdf) become entities of their own with derived
// names, referred to by a string parameter spelled "ref". Only the camera is put in the
// IR's canonical frame here (its IR field is defined so): Mitsuba's camera +x points to
// the image left, so camera_to_world = to_world · diag(-1, 1, 1). Translating the
// vocabulary to pbrt's is a pass's job.
#pragma once
#include "frontend/mitsuba/xml_tree.hpp"
#include "ir/scene.hpp"

namespace scenec::mitsuba {

// Returns false when something could not be lowered (reported in `diags`).
// `sm` (the files read) resolves <path> folders relative to the file that names them;
// without it they stay as written.
bool lower_scene(const XmlScene& xml, Scene& scene, DiagnosticEngine& diags, const SourceManager* sm = nullptr);

}  // namespace scenec::mitsuba
