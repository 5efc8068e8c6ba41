#!/usr/bin/env bash
# Installs the Debian packages scenec builds with, if any is missing, and builds it.
# Used by the quick start (driver/quickstart.sh) and the test command (tests/run.sh).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
packages="build-essential cmake ninja-build git gzip tao-pegtl-dev libpugixml-dev libeigen3-dev doctest-dev libspdlog-dev libfmt-dev libcli11-dev zlib1g-dev libopenexr-dev libstb-dev libjpeg62-turbo-dev"
bash "$top/driver/apt-install-missing.sh" $packages
[ -n "${SCENEC_DEPS_ONLY:-}" ] && exit 0  # tests/fuzz/run.sh builds with clang itself
build="${SCENEC_BUILD_DIR:-$top/build}"
cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${SCENEC_CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j "$(nproc)"
