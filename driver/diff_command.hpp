// `scenec diff A B`: two scenes in any of the formats, lowered to pbrt-v4's vocabulary by
// the conversion passes, compared by what a renderer would see (passes/diff).
#pragma once

namespace scenec {

// argv[0] is "diff". Exit: 0 the scenes agree within the tolerances, 1 they differ,
// 2 a bad command line, 3 a scene cannot be read.
int run_diff(int argc, char** argv);

}  // namespace scenec
