// Mitsuba 0.6 <-> Mitsuba 3. Mitsuba 3's own upgrade only renames
// camelCase properties to snake_case; Mitsuba 3.8 then refuses what it cannot load
// (Bitterli's Cornell box: `ldrfilm`, the `sobol` sampler, `strictNormals`). This pass
// renames too, and replaces every plugin and parameter the other version lacks by its
// nearest equivalent, with a diagnostic saying how; what has no equivalent is reported
// as dropped. Both directions.
#pragma once
#include "passes/pass_manager.hpp"

namespace scenec {

// Property names: camelCase (0.6) to snake_case (3) and back ("intIOR" <-> "int_ior").
std::string mitsuba_snake_case(std::string_view camel);
std::string mitsuba_camel_case(std::string_view snake);

void convert_mitsuba_version(PassContext& ctx, Dialect target);

}  // namespace scenec
