#!/usr/bin/env bash
# Builds the libjpeg-turbo that Debian ships with the sanitizers and libFuzzer's coverage, as a
# static library in PREFIX, for the fuzz build to link instead of Debian's libjpeg
# (uninstrumented: a read past a buffer inside its Huffman decoder would go unseen, and the
# image target could not see its branches). Prints nothing on success; the fuzz build then
# takes it through -DJPEG_INCLUDE_DIR=PREFIX/include -DJPEG_LIBRARY=PREFIX/lib/libjpeg.a.
#   bash tests/fuzz/build_libjpeg.sh PREFIX
set -euo pipefail
prefix=$1
# Debian 12's source package libjpeg-turbo 1:2.1.5-2: the upstream tarball, checked against the
# SHA-256 its .dsc lists. Debian's four patches touch the build date, RPATH, a man page and
# the SIMD start-up; none is in the C decoder.
version=2.1.5
sha256=254f3642b04e309fee775123133c6464181addc150499561020312ec61c1bf7c
source "$(dirname "$0")/debian_source.sh"
debian_dev_is build_libjpeg libjpeg62-turbo-dev "$version" || exit 1
[ -f "$prefix/lib/libjpeg.a" ] && exit 0
work="$prefix.src"
rm -rf "$work/libjpeg-turbo-$version"
debian_source build_libjpeg libj/libjpeg-turbo "libjpeg-turbo_$version.orig.tar.gz" "$sha256" "$work" || exit 1
# The same instrumentation as our own code in build-fuzz (CMakeLists.txt, SCENEC_FUZZ).
# Without SIMD: the sanitizers cannot see into assembly, so the C paths (IDCT, upsampling,
# colour conversion) are fuzzed in its place; Huffman decoding and markers are C in both.
# The libjpeg 6.2 API, as Debian's libjpeg62-turbo.
flags="-g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
CC=clang cmake -S "$work/libjpeg-turbo-$version" -B "$work/build" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS="$flags" -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_INSTALL_LIBDIR=lib -DENABLE_SHARED=OFF -DENABLE_STATIC=ON -DWITH_SIMD=0 -DWITH_TURBOJPEG=OFF \
  -DWITH_JPEG8=OFF -DWITH_JPEG7=OFF >/dev/null
cmake --build "$work/build" -j "$(nproc)" --target jpeg-static >/dev/null
mkdir -p "$prefix/lib" "$prefix/include"
cp "$work/build/libjpeg.a" "$prefix/lib/"
cp "$work/libjpeg-turbo-$version/jpeglib.h" "$work/libjpeg-turbo-$version/jerror.h" \
   "$work/libjpeg-turbo-$version/jmorecfg.h" "$work/build/jconfig.h" "$prefix/include/"
rm -rf "$work"
