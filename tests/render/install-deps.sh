#!/usr/bin/env bash
# The Debian packages LuxRender 1.6 (../shared/refs/bin/luxconsole) loads at run time, installed
# when the reference renderers are there and a package is missing (the render tests need them).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
refs=${SCENEC_REFS:-$top/../shared/refs}
[ -x "$refs/bin/luxconsole" ] || exit 0
packages="libopenimageio2.4 libboost-thread1.74.0 libboost-program-options1.74.0 libboost-filesystem1.74.0 libboost-serialization1.74.0 libboost-iostreams1.74.0 libboost-regex1.74.0 libfftw3-double3 libgomp1 libtiff6 libpng16-16 libjpeg62-turbo libopenexr-3-1-30"
bash "$top/driver/apt-install-missing.sh" $packages
