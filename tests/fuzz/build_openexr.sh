#!/usr/bin/env bash
# Builds the OpenEXR that Debian ships (its upstream source, which Debian 12 patches not at
# all) with the sanitizers and libFuzzer's coverage, as a static library in PREFIX, for the fuzz
# build to link instead of Debian's libOpenEXR (uninstrumented: an out-of-bounds read inside it
# would go unseen, and the fuzzer could not see its branches). Prints nothing on success; the
# fuzz build then finds it through -DOpenEXR_DIR=PREFIX/lib/cmake/OpenEXR.
#   bash tests/fuzz/build_openexr.sh PREFIX
set -euo pipefail
prefix=$1
# Debian 12's source package openexr 3.1.5-5: the upstream tarball, checked against the
# SHA-256 its .dsc lists (the .debian.tar.xz has no patches).
version=3.1.5
sha256=93925805c1fc4f8162b35f0ae109c4a75344e6decae5a240afdfce25f8a433ec
source "$(dirname "$0")/debian_source.sh"
debian_dev_is build_openexr libopenexr-dev "$version" || exit 1
[ -f "$prefix/lib/cmake/OpenEXR/OpenEXRConfig.cmake" ] && exit 0
work="$prefix.src"
rm -rf "$work/openexr-$version"
debian_source build_openexr o/openexr "openexr_$version.orig.tar.gz" "$sha256" "$work" || exit 1
# The same instrumentation as our own code in build-fuzz (CMakeLists.txt, SCENEC_FUZZ).
flags="-g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
CC=clang CXX=clang++ cmake -S "$work/openexr-$version" -B "$work/build" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DBUILD_SHARED_LIBS=OFF -DBUILD_TESTING=OFF -DOPENEXR_BUILD_TOOLS=OFF -DOPENEXR_INSTALL_TOOLS=OFF \
  -DOPENEXR_INSTALL_EXAMPLES=OFF -DOPENEXR_INSTALL_PKG_CONFIG=OFF -DDOCS=OFF >/dev/null
cmake --build "$work/build" -j "$(nproc)" >/dev/null
cmake --install "$work/build" >/dev/null
rm -rf "$work"
