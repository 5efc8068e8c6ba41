#!/usr/bin/env bash
# Streaming (--stream-window): converting the world window by window must give what
# converting the whole scene gives. Every pbrt scene of corpus/ and ../shared/corpus is
# converted to both versions whole and with windows of one entity (the hardest case:
# every definition is carried across windows); the exit code, the diagnostics and the
# output must agree: byte for byte, or (where media defined in the world move to the start
# of their window) as the same canonical IR. Then the special cases. Corpus scenes share
# files across folders (../geometry/...): read with --allow-outside.
set -u
scenec=$(realpath "$1")
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
same_bytes=0
same_ir=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }

compare() {  # compare SCENE TARGET [extra args]: whole vs windows of 1
  local f=$1 to=$2
  shift 2
  rm -rf "$tmp/W" "$tmp/S"
  mkdir -p "$tmp/W" "$tmp/S"
  (cd "$(dirname "$f")" && "$scenec" "$f" --to "$to" -o "$tmp/W/out.pbrt" --stream-window 0 --allow-outside "$@" 2>&1 |
    sed "s|$tmp/[WS]/||g" >"$tmp/w.out"; exit "${PIPESTATUS[0]}")
  local we=$?
  (cd "$(dirname "$f")" && "$scenec" "$f" --to "$to" -o "$tmp/S/out.pbrt" --stream-window 1 --allow-outside "$@" 2>&1 |
    sed "s|$tmp/[WS]/||g" >"$tmp/s.out"; exit "${PIPESTATUS[0]}")
  local se=$?
  if [ "$we" -ne "$se" ]; then bad "$f -> $to: exit $se streamed, $we whole"; cat "$tmp/s.out"; return; fi
  if ! cmp -s "$tmp/w.out" "$tmp/s.out"; then bad "$f -> $to: diagnostics differ"; diff "$tmp/w.out" "$tmp/s.out" | head -5; return; fi
  if [ "$we" -ne 0 ]; then
    [ -z "$(ls -A "$tmp/S")" ] && ok || bad "$f -> $to: a failed streamed run left files: $(ls "$tmp/S")"
    return
  fi
  # Every file (the scene, PLY meshes) byte for byte.
  if diff -r "$tmp/W" "$tmp/S" >/dev/null; then
    same_bytes=$((same_bytes + 1))
    ok
    return
  fi
  "$scenec" --emit-ir --ir-canonical --ir-no-locations --from "$to" "$tmp/W/out.pbrt" -o "$tmp/w.ir" 2>/dev/null
  "$scenec" --emit-ir --ir-canonical --ir-no-locations --from "$to" "$tmp/S/out.pbrt" -o "$tmp/s.ir" 2>/dev/null
  if [ -s "$tmp/w.ir" ] && cmp -s "$tmp/w.ir" "$tmp/s.ir"; then
    same_ir=$((same_ir + 1))
    ok
  else
    bad "$f -> $to: streamed output differs"
    diff "$tmp/w.ir" "$tmp/s.ir" | head -8
  fi
}

lint_compare() {  # lint_compare SCENE: the same diagnostics and exit code with and without windows
  local f=$1
  (cd "$(dirname "$f")" && "$scenec" --lint "$f" --to pbrt-v4 --stream-window 0 --allow-outside >"$tmp/lw.out" 2>&1; echo "exit $?" >>"$tmp/lw.out")
  (cd "$(dirname "$f")" && "$scenec" --lint "$f" --to pbrt-v4 --stream-window 1 --allow-outside >"$tmp/ls.out" 2>&1; echo "exit $?" >>"$tmp/ls.out")
  cmp -s "$tmp/lw.out" "$tmp/ls.out" && ok || { bad "$f: lint differs when streamed"; diff "$tmp/lw.out" "$tmp/ls.out" | head -5; }
}

scenes=$(find "$here/corpus" -name '*.pbrt' | sort)
if [ -d "$here/../shared/corpus" ]; then
  scenes="$scenes $(find "$here/../shared/corpus" -name '*.pbrt' -size -20M | sort)"
else
  echo "stream: ../shared/corpus is absent: only corpus/ is swept"
fi
# Under the sanitizers (tests/run.sh's second pass sets ASAN_OPTIONS) every third scene is
# swept, to one target in turn, so that the pass stays within CI's time; the normal build
# sweeps every scene to both targets, and the special cases below run in both builds.
[ -n "${ASAN_OPTIONS:-}" ] && echo "stream: sanitizer build: every third corpus scene, to one target in turn"
# LuxRender scenes stream too (the header printed last, glass2's indices scanned first).
[ -d "$here/../shared/corpus" ] && scenes="$scenes $(find "$here/../shared/corpus" -name '*.lxs' -size -20M | sort)"
n=0
k=0
for f in $scenes; do
  # Files that only an Include pulls in are fragments of a scene, not scenes.
  case $f in *.pbrt) grep -qE '^[[:space:]]*WorldBegin' "$f" || continue ;; esac
  k=$((k + 1))
  if [ -n "${ASAN_OPTIONS:-}" ]; then
    [ $((k % 3)) -eq 0 ] || continue
    n=$((n + 1))
    case $((k / 3 % 4)) in
      0) compare "$f" pbrt-v4; lint_compare "$f" ;;
      1) compare "$f" pbrt-v3 ;;
      2) compare "$f" mitsuba-3 ;;
      3) compare "$f" lux ;;
    esac
    continue
  fi
  n=$((n + 1))
  compare "$f" pbrt-v4
  compare "$f" pbrt-v3
  compare "$f" mitsuba-3
  compare "$f" lux
  lint_compare "$f"
done
echo "stream: $n scenes: $same_bytes byte-identical, $same_ir identical as IR"

# A version sign after the first window: the streamed try is abandoned and the whole
# file converted again; the result and the warning are the ones the whole conversion gives.
{
  echo 'WorldBegin'
  for i in 1 2 3 4 5 6; do echo "Material \"matte\"  Shape \"sphere\" \"float radius\" $i"; done
  for i in 1 2 3 4 5 6 7 8; do echo "Material \"diffuse\"  Shape \"sphere\" \"float radius\" $i"; done
} >"$tmp/mixed.pbrt"
compare "$tmp/mixed.pbrt" pbrt-v4
compare "$tmp/mixed.pbrt" pbrt-v3
grep -q "mixed-version\|mixes pbrt-v3 and pbrt-v4" "$tmp/s.out" && ok || bad "mixed file: no mixed-version warning"

# Named materials, textures, media and objects defined early and used late; an anonymous
# material that stays current across windows; an area light across windows.
cat >"$tmp/carry.pbrt" <<'SCENE'
MakeNamedMedium "fog" "string type" "homogeneous" "rgb sigma_a" [0.1 0.1 0.1]
LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective" "float fov" 40
WorldBegin
Texture "checks" "spectrum" "checkerboard" "float uscale" 4 "rgb tex1" [1 0 0]
MakeNamedMaterial "red" "string type" "matte" "texture Kd" "checks"
ObjectBegin "ball"
  Shape "sphere" "float radius" 0.5
ObjectEnd
Material "plastic" "rgb Kd" [0.2 0.3 0.4]
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [4 4 4]
  Shape "disk" "float radius" 1
  Translate 1 0 0
  Shape "disk" "float radius" 2
AttributeEnd
Shape "sphere" "float radius" 1
Translate 0 1 0
Shape "sphere" "float radius" 2
NamedMaterial "red"
Shape "sphere" "float radius" 3
ObjectInstance "ball"
MakeNamedMedium "smoke" "string type" "homogeneous" "rgb sigma_s" [0.5 0.5 0.5]
MediumInterface "smoke" "fog"
Shape "sphere" "float radius" 4
ObjectInstance "ball"
SCENE
compare "$tmp/carry.pbrt" pbrt-v4
compare "$tmp/carry.pbrt" pbrt-v3
# To Mitsuba the windows are merged after the pbrt passes: the carried definitions must
# not appear twice, and the shapes must keep their materials, emitters and instances.
compare "$tmp/carry.pbrt" mitsuba-3
compare "$tmp/carry.pbrt" mitsuba-0.6
compare "$tmp/carry.pbrt" lux

# An error in a late window: nothing is written, the exit code is that of the whole run.
{ cat "$tmp/carry.pbrt"; echo 'NamedMaterial "nowhere"'; } >"$tmp/late-error.pbrt"
compare "$tmp/late-error.pbrt" pbrt-v4
grep -q 'named material "nowhere" is not defined' "$tmp/s.out" && ok || bad "late error not reported"

# Big entities use a worker thread: its output is the one-thread output.
{
  echo 'WorldBegin'
  for m in 1 2 3 4 5 6; do
    printf 'Shape "trianglemesh" "integer indices" [0 1 2] "point P" ['
    for i in $(seq 1 400); do printf ' %d.5 %d.25 0' "$i" "$m"; done
    echo ' ]'
  done
} >"$tmp/meshes.pbrt"
"$scenec" "$tmp/meshes.pbrt" --to pbrt-v4 -o "$tmp/j1.pbrt" --stream-window 2 -j 1 2>/dev/null
"$scenec" "$tmp/meshes.pbrt" --to pbrt-v4 -o "$tmp/j2.pbrt" --stream-window 2 -j 2 2>/dev/null
"$scenec" "$tmp/meshes.pbrt" --to pbrt-v4 -o "$tmp/j0.pbrt" --stream-window 0 2>/dev/null
cmp -s "$tmp/j1.pbrt" "$tmp/j2.pbrt" && cmp -s "$tmp/j1.pbrt" "$tmp/j0.pbrt" && ok || bad "threaded streaming differs from one thread"
# Meshes to PLY: one numbering across windows, the same files as the whole conversion.
compare "$tmp/meshes.pbrt" pbrt-v4 --mesh-format=ply --ply-min-triangles 1
[ "$(ls "$tmp/S/out-meshes" | wc -l)" -eq 6 ] && ok || bad "streamed PLY meshes: $(ls "$tmp/S/out-meshes")"
# Meshes in object definitions between world meshes, to Mitsuba (every mesh a PLY file):
# numbered in declaration order, as the whole conversion numbers them, and each window's
# meshes written with it (the merge phase is there: the conversion did stream).
{
  echo 'WorldBegin'
  for m in 1 2 3; do
    echo "ObjectBegin \"o$m\""
    printf 'Shape "trianglemesh" "integer indices" [0 1 2] "point P" [0 0 0 1 0 0 0 %d 0]\n' "$m"
    echo 'ObjectEnd'
    printf 'Shape "trianglemesh" "integer indices" [0 1 2] "point P" [0 0 %d 1 0 0 0 1 0]\n' "$m"
    echo "ObjectInstance \"o$m\""
  done
  echo 'ObjectInstance "o1"'
} >"$tmp/objects.pbrt"
compare "$tmp/objects.pbrt" mitsuba-3
[ "$(ls "$tmp/S/out-meshes" | wc -l)" -eq 6 ] && ok || bad "streamed Mitsuba meshes: $(ls "$tmp/S/out-meshes")"
grep -c '<ref id="o1"' "$tmp/S/out.pbrt" | grep -qx 2 && ok || bad "streamed Mitsuba instances: $(grep -c 'instance' "$tmp/S/out.pbrt")"
"$scenec" "$tmp/objects.pbrt" --to mitsuba-3 -o "$tmp/S/t.xml" --stream-window 1 --time-passes 2>&1 | grep -q merge-windows &&
  ok || bad "pbrt -> Mitsuba did not stream"
# To LuxRender with --mesh-format=ply the meshes leave with their window too (LuxRender's
# plymesh reads them); numbered as the whole conversion numbers them.
compare "$tmp/objects.pbrt" lux --mesh-format=ply --ply-min-triangles 0
[ "$(ls "$tmp/S/out-meshes" | wc -l)" -eq 6 ] && ok || bad "streamed LuxRender meshes: $(ls "$tmp/S/out-meshes")"
grep -q '"plymesh"' "$tmp/S/out.pbrt" && ! grep -q '"mesh"' "$tmp/S/out.pbrt" && ok || bad "LuxRender --mesh-format=ply left inline meshes"

# To LuxRender the world is printed window by window and the header at the end: a medium
# first met in a late window still gives the header its volume integrator, and the
# temporary copy of the world is gone. The windows are not merged (memory stays a window's).
# (volpath: pbrt's path integrator renders no media, and LuxRender then gets none.)
{
  echo 'Integrator "volpath"'
  echo 'WorldBegin'
  for i in 1 2 3 4; do echo "Shape \"sphere\" \"float radius\" $i"; done
  echo 'MakeNamedMedium "late" "string type" "homogeneous" "rgb sigma_a" [0.1 0.1 0.1]'
  echo 'MediumInterface "late" ""'
  echo 'Shape "sphere"'
} >"$tmp/late-medium.pbrt"
compare "$tmp/late-medium.pbrt" lux
sed '/^WorldBegin/q' "$tmp/S/out.pbrt" | grep -q '^VolumeIntegrator "multi"' && ok || bad "late medium: no VolumeIntegrator in the LuxRender header"
[ "$(ls -A "$tmp/S")" = "out.pbrt" ] && ok || bad "streamed LuxRender left files: $(ls -A "$tmp/S")"
"$scenec" "$tmp/late-medium.pbrt" --to lux -o "$tmp/S/t.lxs" --stream-window 1 --time-passes 2>&1 | grep -q merge-windows &&
  bad "pbrt -> LuxRender merged its windows" || ok

# LuxRender, window by window: glass2 materials printed long before the shapes that give
# their index (a named one, and an anonymous one in an included file: the scan and the
# conversion must name it alike), and the camera's volume given at the end of the world.
cat >"$tmp/glass2-inc.lxo" <<'SCENE'
Material "glass2"
Interior "oil"
Shape "sphere" "float radius" [0.25]
SCENE
cat >"$tmp/glass2.lxs" <<'SCENE'
LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective"
WorldBegin
MakeNamedVolume "water" "clear" "float fresnel" [1.33]
MakeNamedVolume "oil" "clear" "float fresnel" [1.47]
MakeNamedMaterial "g" "string type" ["glass2"]
Shape "sphere" "float radius" [1]
Shape "sphere" "float radius" [2]
Shape "sphere" "float radius" [3]
Include "glass2-inc.lxo"
NamedMaterial "g"
Interior "water"
Shape "sphere" "float radius" [4]
Exterior "water"
WorldEnd
SCENE
for to in pbrt-v4 mitsuba-3; do compare "$tmp/glass2.lxs" $to; done
"$scenec" "$tmp/glass2.lxs" --to pbrt-v4 -o "$tmp/S/g.pbrt" --stream-window 1 -q
grep -A4 'MakeNamedMaterial "g"' "$tmp/S/g.pbrt" | grep -q '"float eta" \[ 1.33 \]' && ok || bad "streamed glass2: not the index of its shape's volume"
grep -B3 -A3 'radius" \[ 0.25 \]' "$tmp/S/g.pbrt" | grep -q '"float eta" \[ 1.47 \]' && ok || bad "streamed anonymous glass2 (included): not the index of its shape's volume"
sed '/^WorldBegin/q' "$tmp/S/g.pbrt" | grep -q 'MediumInterface "" "water"' && ok || bad "streamed LuxRender camera: not in the volume given at WorldEnd"
"$scenec" "$tmp/glass2.lxs" --to pbrt-v4 -o "$tmp/S/g.pbrt" --stream-window 1 --time-passes 2>&1 | grep -q scan-glass2 &&
  ok || bad "LuxRender -> pbrt-v4 did not stream"

echo "stream: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
