// Lint of the input, as pbrt itself would judge it: plugins the version does not have,
// and parameters no plugin reads ("unused parameter", pbrt-v4's rule), using the tables
// of passes/pbrt_schema. Runs on the scene in its source dialect, before conversion.
#pragma once
#include "passes/pass_manager.hpp"

namespace scenec {

void check_pbrt_params(PassContext& ctx);
// The same, for an input converted to another format: what its renderer does not read is
// also removed, so that no conversion carries it (or reports it a second time).
void check_and_drop_unread_params(PassContext& ctx);

}  // namespace scenec
