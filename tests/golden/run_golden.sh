#!/usr/bin/env bash
# Golden tests: each tests/golden/<case>/ holds input.pbrt, input.xml (Mitsuba) or input.lxs
# (LuxRender) and, per target T of pbrt-v3, pbrt-v4, mitsuba-0.6, mitsuba-3, lux,
# expected.T.pbrt, expected.T.xml or expected.T.lxs
# (the output; PLY meshes written beside it are not compared) and expected.T.diag (the
# diagnostics).
# Run:     tests/golden/run_golden.sh build/scenec
# Update:  tests/golden/run_golden.sh build/scenec --update   (then review `git diff tests/golden`)
set -u
scenec=$(realpath "$1")
update=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for dir in "$here"/*/; do
  case=$(basename "$dir")
  input=input.pbrt
  [ -f "$dir/input.xml" ] && input=input.xml
  targets="pbrt-v3 pbrt-v4 mitsuba-0.6 mitsuba-3 lux"
  [ -f "$dir/input.lxs" ] && input=input.lxs
  for target in $targets; do
    ext=pbrt
    case $target in mitsuba*) ext=xml ;; lux) ext=lxs ;; esac
    # Run from a copy of the case folder, writing into a folder beside it, so that locations
    # in diagnostics and the references rebased to the output's folder (../case/...) are
    # the same on every machine.
    rm -rf "$tmp/case" "$tmp/out" && cp -r "$dir" "$tmp/case" && mkdir "$tmp/out"
    (cd "$tmp/case" && "$scenec" "$input" --to "$target" -o "$tmp/out/out.$ext" 2>"$tmp/diag"; echo "exit $?" >>"$tmp/diag")
    mv "$tmp/out/out.$ext" "$tmp/out.$ext" 2>/dev/null
    [ -f "$tmp/out.$ext" ] || : >"$tmp/out.$ext"
    if [ "$update" = "--update" ]; then
      cp "$tmp/out.$ext" "$dir/expected.$target.$ext"
      cp "$tmp/diag" "$dir/expected.$target.diag"
      echo "updated $case ($target)"
      continue
    fi
    if diff -u "$dir/expected.$target.$ext" "$tmp/out.$ext" >"$tmp/d1" && diff -u "$dir/expected.$target.diag" "$tmp/diag" >"$tmp/d2"; then
      pass=$((pass + 1))
    else
      fail=$((fail + 1))
      echo "FAIL $case ($target):"
      cat "$tmp/d1" "$tmp/d2" 2>/dev/null | head -40
    fi
    rm -f "$tmp/out.$ext"
  done
done
echo "golden: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
