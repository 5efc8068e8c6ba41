#!/usr/bin/env bash
# Fills SEEDS with one fuzz target's starting inputs: the files of corpus/, tests/ and
# ../shared/corpus with the target's endings (`fuzz_replay --list`), up to 1 MiB (libFuzzer cuts
# them to -max_len), each named by its content's hash (so that two scene.pbrt do not collide
# and copies are kept once). `stream` also takes the LuxRender files, behind the `L` that picks
# its LuxRender frontend; `image` also takes small images of every format we read, written by
# image_tool, since the corpora's images are mostly large.
#   bash tests/fuzz/seeds.sh BUILD_DIR TARGET SEEDS
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
b=$1 t=$2 seeds=$3
mkdir -p "$seeds"
endings_of() { "$b/tests/fuzz_replay" --list | awk -v t="$1" '$1 == t { $1 = ""; print }'; }
# copy ENDING PREFIX: every such file, behind PREFIX (empty or `L`).
copy() {
  for dir in "$top/corpus" "$top/tests" "$top/../shared/corpus"; do
    [ -d "$dir" ] || continue
    # -size counts in whole units, rounded up: -1024k is "at most 1023 KiB", where -1M would
    # be "empty" (a mistake this script once made: the fuzzers started from nothing).
    find "$dir" -name "*$1" -type f -size -1024k -not -path '*/regressions/*' -print0 |
      while IFS= read -r -d '' f; do
        h=$( { printf '%s' "$2"; cat "$f"; } | sha1sum | cut -c1-16)
        [ -e "$seeds/$h$1" ] || { printf '%s' "$2"; cat "$f"; } >"$seeds/$h$1"
      done
  done
}
for e in $(endings_of "$t"); do copy "$e" ""; done
if [ "$t" = stream ]; then
  for e in $(endings_of lux); do copy "$e" L; done
fi
if [ "$t" = image ]; then
  for e in $(endings_of image); do
    for size in "1 1" "3 2" "16 8"; do
      "$b/tests/image_tool" make "$seeds/made-${size/ /x}$e" $size >/dev/null
    done
  done
fi
echo "fuzz $t: $(find "$seeds" -type f | wc -l) seeds"
