// The support table: what becomes of every plugin of every source
// format in every target, found by converting a one-plugin scene with the same passes the
// command line runs and reading the diagnostics: converted exactly (no diagnostic),
// approximated (-Wapproximated) or not carried (-Wunsupported). Generated from the code,
// so it cannot go stale; tests/support_table_test.sh checks that the README holds it.
#pragma once
#include <string>

namespace scenec {

std::string support_table_markdown();
// The same for every parameter of every plugin (passes/schema/support-parameters.md).
std::string support_parameters_markdown();

}  // namespace scenec
