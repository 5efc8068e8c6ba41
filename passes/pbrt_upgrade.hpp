// pbrt-v3 -> pbrt-v4: everything `pbrt --upgrade` does (pbrt-v4 parser.cpp,
// FormattingParserTarget), and better where it falls short: roughness keeps its look
// (alpha written with remaproughness false), defaults that changed between the versions
// are written out (film resolution, pixel filter, material roughness), and the v3 plugins
// v4 dropped are replaced by their nearest v4 plugin or reported.
#pragma once
#include "passes/pass_manager.hpp"

namespace scenec {

void pbrt_upgrade(PassContext& ctx);

}  // namespace scenec
