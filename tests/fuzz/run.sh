#!/usr/bin/env bash
# Fuzzes every target (or those named) for SECONDS each with libFuzzer, under AddressSanitizer
# and UndefinedBehaviorSanitizer: installs clang and its runtime if missing, builds into
# build-fuzz/ (with an instrumented OpenEXR and libjpeg-turbo: tests/fuzz/build_openexr.sh,
# build_libjpeg.sh), seeds each target from corpus/, tests/ and ../shared/corpus
# (tests/fuzz/seeds.sh), and keeps what it finds in tests/fuzz/regressions/<target>/ (the
# test suite replays those: tests/fuzz/replay_test.sh).
# Prints the executions per target.
#   bash tests/fuzz/run.sh [SECONDS=300] [TARGET...]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
secs=${1:-300}
shift || true
missing=""
for p in clang libclang-rt-14-dev curl ca-certificates; do  # curl: tests/fuzz/build_openexr.sh, build_libjpeg.sh
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing >/dev/null
fi
SCENEC_DEPS_ONLY=1 bash "$top/driver/install-deps.sh"  # the libraries
b="$top/build-fuzz"
# OpenEXR and libjpeg-turbo built from Debian's source with the same instrumentation
# (stb_image is compiled into the fuzz binaries: tests/fuzz/stb_instrumented.cpp); Debian's
# own library where that fails.
libs=()
if bash "$top/tests/fuzz/build_openexr.sh" "$b/openexr"; then
  libs+=(-DOpenEXR_DIR="$b/openexr/lib/cmake/OpenEXR")
fi
if bash "$top/tests/fuzz/build_libjpeg.sh" "$b/libjpeg"; then
  libs+=(-DJPEG_INCLUDE_DIR="$b/libjpeg/include" -DJPEG_LIBRARY="$b/libjpeg/lib/libjpeg.a")
fi
CXX=clang++ cmake -S "$top" -B "$b" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCENEC_FUZZ=ON "${libs[@]}" >/dev/null
cmake --build "$b" -j "$(nproc)" >/dev/null
# A quarantine of 32 MB, not ASan's 256: freed memory is reused sooner instead of fresh pages
# being faulted in for every allocation (fuzz_stream replays its corpus 1.3x faster). A
# use after free is still caught unless 32 MB were freed in between, far more than one
# input's run frees.
export ASAN_OPTIONS="${ASAN_OPTIONS:-quarantine_size_mb=32}"
targets=("$@")
[ ${#targets[@]} -eq 0 ] && mapfile -t targets < <("$b/tests/fuzz_replay" --list | cut -d' ' -f1)
for t in "${targets[@]}"; do
  work="$b/fuzz-corpus/$t"
  seeds="$b/fuzz-seeds/$t"
  mkdir -p "$work" "$top/tests/fuzz/regressions/$t"
  bash "$top/tests/fuzz/seeds.sh" "$b" "$t" "$seeds"
  log="$b/fuzz-$t.log"
  # Images: inputs up to 4 KB. A header may claim up to 4096 values per byte of file (what
  # compression allows), and zero-filling those for 64 KB inputs held the rate at 430/s
  # (fuzzing builds now allow 64 per byte: frontend/image/image_bounds.cpp).
  # stream: 8 KB (each input is three conversions written to files: 87/s at 64 KB, 136/s at 8).
  max_len=65536
  [ "$t" = image ] && max_len=4096
  [ "$t" = stream ] && max_len=8192
  "$b/tests/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 \
    -artifact_prefix="$top/tests/fuzz/regressions/$t/" "$work" "$seeds" "$top/tests/fuzz/regressions/$t" >"$log" 2>&1 || true
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)
  found=$(find "$top/tests/fuzz/regressions/$t" -type f | wc -l || true)
  echo "fuzz $t: ${runs:-?} executions in $secs s; $found kept inputs in tests/fuzz/regressions/$t (log: $log)"
done
