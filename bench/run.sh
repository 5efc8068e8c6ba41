#!/usr/bin/env bash
# Speed and memory of scenec against the ceiling (split on white space + from_chars), on the
# two generated scenes. Prints a table; asserts nothing.
#   bash bench/run.sh [WORKDIR] [MESH_MB=300] [BLOCKS=100000]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-/tmp/scenec-bench}
mesh_mb=${2:-300}
blocks=${3:-100000}
bash "$top/driver/install-deps.sh" >/dev/null
b="$top/build"
mkdir -p "$work"
[ -s "$work/meshes.pbrt" ] || "$b/bench/gen_scenes" meshes "$work/meshes.pbrt" "$mesh_mb"
[ -s "$work/blocks.pbrt" ] || "$b/bench/gen_scenes" blocks "$work/blocks.pbrt" "$blocks"

# run LABEL CMD...: best wall time of 3 runs and its peak memory, as "seconds mib"
run() {
  local best="" mem=""
  for _ in 1 2 3; do
    local line
    line=$("$b/bench/measure" x -- "$@" 2>/dev/null | tail -n 1)
    local s m
    s=$(echo "$line" | awk -F'\t' '{print $2+0}')
    m=$(echo "$line" | awk -F'\t' '{print $3+0}')
    if [ -z "$best" ] || awk "BEGIN{exit !($s < $best)}"; then best=$s; mem=$m; fi
  done
  echo "$best $mem"
}

printf '%-8s %-34s %9s %9s %11s %9s %8s\n' scene job seconds MB/s "peak MiB" "x ceiling" target
for scene in meshes blocks; do
  f="$work/$scene.pbrt"
  mb=$(awk -v s="$(stat -c %s "$f")" 'BEGIN{printf "%.1f", s/1e6}')
  read -r c cm < <(run "$b/bench/ceiling" "$f")
  row() {  # row JOB TARGET SECONDS MIB
    printf '%-8s %-34s %9.3f %9.1f %11.1f %9.2f %8s\n' "$scene" "$1" "$3" "$(awk "BEGIN{print $mb/$3}")" "$4" \
      "$(awk "BEGIN{print $3/$c}")" "$2"
  }
  row "ceiling ($mb MB)" "" "$c" "$cm"
  read -r t m < <(run "$b/scenec" --lint "$f" --to pbrt-v4 -q)
  row "lint (parse only)" "$([ $scene = meshes ] && echo '<= 1.3')" "$t" "$m"
  read -r t m < <(run "$b/scenec" "$f" --to pbrt-v4 -o "$work/$scene-v4.pbrt" -q)
  row "v3 -> v4, text to text" "$([ $scene = meshes ] && echo '<= 2.5' || echo '<= 6')" "$t" "$m"
  read -r t m < <(run "$b/scenec" "$f" --to pbrt-v4 -o "$work/$scene-v4.pbrt" -q -j 1)
  row "v3 -> v4, text to text, 1 thread" "" "$t" "$m"
  if [ $scene = meshes ]; then
    rm -rf "$work/ply"
    read -r t m < <(run "$b/scenec" "$f" --to pbrt-v4 -o "$work/ply/$scene-v4.pbrt" --mesh-format=ply -q)
    row "v3 -> v4, meshes to binary PLY" "<= 1.5" "$t" "$m"
    # Mitsuba reads no inline meshes: every mesh becomes a PLY file. Window by window the
    # memory is that of a window; whole, that of every mesh.
    rm -rf "$work/m3"
    read -r t m < <(run "$b/scenec" "$f" --to mitsuba-3 -o "$work/m3/$scene.xml" -q)
    row "v3 -> Mitsuba 3 (PLY), streamed" "" "$t" "$m"
    rm -rf "$work/m3"
    read -r t m < <(run "$b/scenec" "$f" --to mitsuba-3 -o "$work/m3/$scene.xml" -q --stream-window 0)
    row "v3 -> Mitsuba 3 (PLY), whole" "" "$t" "$m"
    rm -rf "$work/lux"
    read -r t m < <(run "$b/scenec" "$f" --to lux -o "$work/lux/$scene.lxs" -q --mesh-format=ply)
    row "v3 -> LuxRender, meshes to PLY" "" "$t" "$m"
    rm -rf "$work/lux"
    read -r t m < <(run "$b/scenec" "$f" --to lux -o "$work/lux/$scene.lxs" -q)
    row "v3 -> LuxRender, inline, streamed" "" "$t" "$m"
    rm -rf "$work/lux"
    read -r t m < <(run "$b/scenec" "$f" --to lux -o "$work/lux/$scene.lxs" -q --stream-window 0)
    row "v3 -> LuxRender, inline, whole" "" "$t" "$m"
    # The LuxRender file back: streamed (with the glass2 scan) and whole.
    read -r t m < <(run "$b/scenec" "$work/lux/$scene.lxs" --to pbrt-v4 -o "$work/lux-v4.pbrt" -q)
    row "LuxRender -> v4, streamed" "" "$t" "$m"
    read -r t m < <(run "$b/scenec" "$work/lux/$scene.lxs" --to pbrt-v4 -o "$work/lux-v4.pbrt" -q --stream-window 0)
    row "LuxRender -> v4, whole" "" "$t" "$m"
  fi
done
# Meshes that a conversion from Mitsuba reads itself (OBJ): each is written as PLY and
# freed as it comes, so only the largest is held.
mkdir -p "$work/objs"
[ -s "$work/objs/objs.xml" ] || "$b/bench/gen_scenes" objs "$work/objs/objs.xml" "$((mesh_mb / 3))"
mb=$(du -sm "$work/objs" | cut -f1)
rm -rf "$work/objs-out"
read -r t m < <(run "$b/scenec" "$work/objs/objs.xml" --to pbrt-v4 -o "$work/objs-out/objs.pbrt" -q)
printf '%-8s %-34s %9.3f %9.1f %11.1f %9s %8s\n' objs "Mitsuba 3 OBJ ($mb MB) -> v4 PLY" "$t" "$(awk "BEGIN{print $mb/$t}")" "$m" "" ""
echo "Memory target: text to text below the input's size (pbrt --upgrade: 1.6x on meshes)."
echo
echo "Phases of v3 -> v4 (--time-passes), meshes:"
"$b/scenec" "$work/meshes.pbrt" --to pbrt-v4 -o "$work/meshes-v4.pbrt" -q --time-passes 2>&1 | sed -n '5,$p'
echo "Phases of v3 -> v4 (--time-passes), blocks:"
"$b/scenec" "$work/blocks.pbrt" --to pbrt-v4 -o "$work/blocks-v4.pbrt" -q --time-passes 2>&1 | sed -n '5,$p'
