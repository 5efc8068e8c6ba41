#!/usr/bin/env bash
# Every fuzz target over the inputs fuzzing kept (tests/fuzz/regressions/<target>/: each one
# crashed, hung or leaked once, and was fixed) and over its seeds: the scenes and files of
# corpus/, tests/ and ../shared/corpus (when present) with the target's file endings, up to
# 200 KB each (under the sanitizers 64 KB, to stay within CI's time). A crash or a sanitizer
# report fails the test.
# Usage: tests/fuzz/replay_test.sh FUZZ_REPLAY
set -u
replay=$(realpath "$1")
here=$(cd "$(dirname "$0")/../.." && pwd)
max=200k
[ -n "${ASAN_OPTIONS:-}" ] && max=64k
fail=0
while read -r name endings; do
  files=()
  for e in $endings; do
    for dir in "$here/corpus" "$here/tests" "$here/../shared/corpus"; do
      [ -d "$dir" ] || continue
      while IFS= read -r f; do files+=("$f"); done < <(find "$dir" -name "*$e" -size -"$max" -not -path '*/regressions/*' | sort)
    done
  done
  [ -d "$here/tests/fuzz/regressions/$name" ] && files+=("$here/tests/fuzz/regressions/$name")
  if [ ${#files[@]} -eq 0 ]; then echo "fuzz $name: no inputs"; continue; fi
  if ! timeout 600 "$replay" "$name" "${files[@]}"; then
    echo "FAIL fuzz target $name crashed on one of its inputs"
    fail=1
  fi
done < <("$replay" --list)
[ "$fail" -eq 0 ]
