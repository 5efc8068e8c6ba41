#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, and runs every test (ctest), then
# the same tests once more in a build with AddressSanitizer and UndefinedBehaviorSanitizer.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/driver/install-deps.sh"
bash "$top/tests/render/install-deps.sh"
(cd "${SCENEC_BUILD_DIR:-$top/build}" && ctest --output-on-failure -j 2)
echo "--- again under ASan + UBSan ---"
SCENEC_BUILD_DIR="$top/build-asan" SCENEC_CMAKE_ARGS="-DSCENEC_SANITIZE=ON" bash "$top/driver/install-deps.sh"
cd "$top/build-asan"
# The render comparison is left out here: its time is the renderers', and the sanitizers
# see scenec's conversions in every other test.
ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ctest --output-on-failure -j 2 -E '^render$'
