// The properties each Mitsuba plugin reads (passes/schema/mitsuba-{0.6,3}.params), checked
// against a scene in that Mitsuba dialect. Mitsuba 0.6 warns about a property its plugin
// does not read and ignores it; Mitsuba 3 refuses the whole scene ("unreferenced property").
#pragma once
#include "ir/diagnostics.hpp"
#include "ir/scene.hpp"

namespace scenec {

enum class UnreadProperty : uint8_t {
  Keep,        // a Mitsuba input written back in its own version, or linted: reported, kept
  DropInput,   // a Mitsuba input converted elsewhere: what its renderer ignores is not converted
  DropOutput,  // a conversion's Mitsuba output: removed, since the target ignores or refuses it
};

// Checks every plugin's parameters (and the media's phase functions) against what
// `version`'s plugin of that name reads. Plugins `version` lacks are check_mitsuba_plugins'.
void check_mitsuba_params(Scene& scene, Dialect version, DiagnosticEngine& diags, UnreadProperty what);

}  // namespace scenec
