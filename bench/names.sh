#!/usr/bin/env bash
# Name lookups: conversions of scenes with N named definitions, each used by name (pbrt:
# materials, media, objects; Mitsuba: bsdfs referring to each other), at N and 2N and 4N.
# Lookups by hash keep the time linear: each doubling about doubles it (a linear search per
# lookup made it 4x: 100,000 chained Mitsuba bsdfs took 57 s). Prints a table; asserts nothing.
#   bash bench/names.sh [WORKDIR] [N=25000]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-/tmp/scenec-bench-names}
n=${2:-25000}
bash "$top/driver/install-deps.sh" >/dev/null
b="$top/build"
mkdir -p "$work"
printf '%-26s %-12s %8s %9s %10s\n' scene target N seconds "x previous"
for kind in names refs; do
  ext=pbrt; [ $kind = refs ] && ext=xml
  for target in pbrt-v4 mitsuba-3 lux; do
    prev=""
    for k in 1 2 4; do
      count=$((n * k))
      f="$work/$kind-$count.$ext"
      [ -s "$f" ] || "$b/bench/gen_scenes" $kind "$f" $count
      s=$("$b/bench/measure" x -- "$b/scenec" "$f" --to $target -o "$work/out-$kind-$count-$target" -q 2>/dev/null |
          tail -n 1 | awk -F'\t' '{print $2+0}')
      ratio=$([ -n "$prev" ] && awk "BEGIN{printf \"%.2f\", $s/$prev}" || echo "")
      printf '%-26s %-12s %8d %9.3f %10s\n' "$kind ($ext)" $target $count "$s" "$ratio"
      prev=$s
    done
  done
done
