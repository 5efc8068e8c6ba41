#!/usr/bin/env bash
# Limits: each hostile or broken input gets a located error (file:line:col) and
# exit code 1, or converts; never a crash, a hang or a file written from it. Inputs are
# generated here. (Include depth and cycles, gzip expansion and 100,000 nested blocks in
# the parser are also unit tests: tests/unit/frontend_test.cpp.)
# Usage: tests/limits_test.sh SCENEC
set -u
scenec=$(realpath "$1")
tmp=$(mktemp -d)
trap 'umount "$tmp/full" 2>/dev/null; rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
pass=0
fail=0
# expect NAME EXIT TEXT FILE [ARGS]: converting FILE (to pbrt-v4 unless ARGS say) exits
# EXIT within 60 s and prints TEXT; a failed conversion leaves no output.
expect() {
  local name=$1 want=$2 text=$3 f=$4
  shift 4
  [ $# -eq 0 ] && set -- --to pbrt-v4
  rm -rf out
  timeout 60 "$scenec" "$f" "$@" -o out/scene.out >log 2>&1
  local got=$?
  if [ "$got" -ne "$want" ]; then fail=$((fail + 1)); echo "FAIL $name: exit $got, expected $want"; head -5 log | cut -c1-300; return; fi
  if ! grep -qF -- "$text" log; then fail=$((fail + 1)); echo "FAIL $name: no '$text' in:"; head -5 log | cut -c1-300; return; fi
  if [ "$want" -ne 0 ] && [ -e out ]; then fail=$((fail + 1)); echo "FAIL $name: a failed run left $(ls -R out)"; return; fi
  pass=$((pass + 1))
}

# Mesh arrays that do not match their type or each other.
printf 'WorldBegin\nShape "trianglemesh" "integer indices" [0 1 2] "point P" [0 0 0 1 0 0 0 1]\n' >p.pbrt
expect p-not-triples 1 "p.pbrt:2:48: error: point3 parameter 'P' has 8 values, not a multiple of 3" p.pbrt
printf 'WorldBegin\nShape "trianglemesh" "integer indices" [0 1 5] "point P" [0 0 0 1 0 0 0 1 0]\n' >idx.pbrt
for t in pbrt-v4 mitsuba-3 lux; do
  expect "indices-out-of-range-$t" 1 'idx.pbrt:2:22: error: "indices" value 5 (number 2) is out of range: the mesh has 3 vertices' idx.pbrt --to $t
done
printf 'WorldBegin\nShape "trianglemesh" "integer indices" [0 1 2 0] "point P" [0 0 0 1 0 0 0 1 0]\n' >faces.pbrt
expect indices-not-faces 1 'faces.pbrt:2:22: error: "indices" has 4 values, not whole faces of 3' faces.pbrt
printf 'WorldBegin\nShape "trianglemesh" "integer indices" [0 1 2] "point P" [0 0 0 1 0 0 0 1 0] "point2 uv" [0 0 1 1]\n' >uv.pbrt
expect uv-per-vertex 1 'uv.pbrt:2:78: error: "uv" has 4 values for 3 vertices (want 6)' uv.pbrt
printf 'WorldBegin\nShape "trianglemesh" "integer indices" [0 1 2] "point P" [0 0 0 1 0 0 0 1 0] "normal N" [0 0 1]\n' >n.pbrt
expect normals-per-vertex 1 'n.pbrt:2:78: error: "N" has 3 values for 3 vertices (want 9)' n.pbrt
printf 'WorldBegin\nShape "bilinearmesh" "point3 P" [0 0 0 1 0 0 0 1 0 1 1 0] "integer indices" [0 1 2 4]\n' >blp.pbrt
expect bilinear-out-of-range 1 'is out of range: the mesh has 4 vertices' blp.pbrt

# Numbers: integers out of range, floats beyond single precision, NaN and infinity.
printf 'Film "image" "integer xresolution" [ 3000000000 ]\nWorldBegin\n' >int.pbrt
expect integer-range 1 "int.pbrt:1:38: error: integer parameter 'xresolution' given the non-integer value 3000000000" int.pbrt
printf 'WorldBegin\nShape "sphere" "float radius" [ 1e39 ]\n' >f.pbrt
expect float-overflow 1 "f.pbrt:2:33: error: number 1e39 overflows a float in parameter 'radius'" f.pbrt
printf 'WorldBegin\nShape "sphere" "float radius" [ nan ]\n' >nan.pbrt
expect pbrt-nan 1 "nan.pbrt:2:33: error:" nan.pbrt
printf 'Translate 0 1e39 0\nWorldBegin\n' >tr.pbrt
expect transform-overflow 1 "tr.pbrt:1:" tr.pbrt
for v in nan inf -inf 1e39; do
  printf '<scene version="3.0.0">\n<shape type="sphere"><float name="radius" value="%s"/></shape></scene>\n' "$v" >"m$v.xml"
  expect "mitsuba-$v" 1 "m$v.xml:2:22: error: <float name=\"radius\"> value \"$v\" is not 1 number" "m$v.xml"
done
printf '<scene version="3.0.0">\n<shape type="sphere"><transform name="to_world"><translate x="1e39"/></transform></shape></scene>\n' >mt.xml
expect mitsuba-attribute-range 1 'mt.xml:2:49: error: <translate> attribute x="1e39" is not a finite single-precision number' mt.xml

# Nesting: 100,000 nested attribute blocks convert to every target (no recursion in the
# parser or the passes); left open, they are one warning with a count, not 100,000.
awk 'BEGIN { print "WorldBegin"; for (i = 0; i < 100000; ++i) print "AttributeBegin"; print "Shape \"sphere\""; for (i = 0; i < 100000; ++i) print "AttributeEnd" }' >deep.pbrt
for t in pbrt-v3 pbrt-v4 mitsuba-3 lux; do expect "deep-attributes-$t" 0 "" deep.pbrt --to $t; done
head -n 100002 deep.pbrt >open.pbrt
expect unclosed-blocks 0 "and 99992 more blocks have no matching end, the outermost here" open.pbrt
[ "$(grep -c 'warning' log)" -le 12 ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL unclosed blocks: $(grep -c warning log) warnings"; }
# XML deeper than 1000 elements: an error at the element, not a stack overflow.
awk 'BEGIN { printf "<scene version=\"3.0.0\">"; for (i = 0; i < 100000; ++i) printf "<shape type=\"shapegroup\">"; for (i = 0; i < 100000; ++i) printf "</shape>"; print "</scene>" }' >deep.xml
expect xml-depth 1 "error: XML nesting deeper than 1000 elements" deep.xml
# An attribute of 30 MB (a file name): refused at its element, and no message echoes it.
awk 'BEGIN { printf "<scene version=\"3.0.0\"><shape type=\"ply\"><string name=\"filename\" value=\""; for (i = 0; i < 300000; ++i) printf "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"; print "\"/></shape></scene>" }' >attr.xml
expect xml-long-attribute 1 "attr.xml:1:42: error: attribute value of <string> is 30000000 bytes long" attr.xml
[ "$(wc -c <log)" -lt 4000 ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL xml-long-attribute: $(wc -c <log) bytes of diagnostics"; }

# Files a scene refers to that are not files: a located error or warning, not a hang.
mkfifo fifo
printf 'WorldBegin\nInclude "fifo"\n' >fifo.pbrt
expect include-fifo 1 'fifo.pbrt:2:9: error:' fifo.pbrt
printf '<scene version="3.0.0">\n<include filename="fifo"/></scene>\n' >fifo.xml
expect xml-include-fifo 1 'not a regular file' fifo.xml
printf 'WorldBegin\nShape "plymesh" "string filename" "/dev/zero"\n' >zero.pbrt
expect plymesh-device 0 'zero.pbrt:2:' zero.pbrt --to mitsuba-3

# Paths: nothing outside the input's folder tree is read unless --allow-outside; a symlink
# inside the tree that points out of it is outside; what is written stays in the output's
# folder (an outside file copied goes to assets/).
mkdir -p tree/sub elsewhere
printf 'Shape "sphere"\n' >elsewhere/secret.pbrt
printf 'WorldBegin\nInclude "../elsewhere/secret.pbrt"\n' >tree/up.pbrt
expect include-outside 1 'up.pbrt:2:9: error: "../elsewhere/secret.pbrt" is outside the input'"'"'s folder' tree/up.pbrt
expect include-outside-allowed 0 "" tree/up.pbrt --to pbrt-v4 --allow-outside
ln -s ../../elsewhere tree/sub/link
printf 'WorldBegin\nInclude "sub/link/secret.pbrt"\n' >tree/linked.pbrt
expect include-symlink-out 1 'is outside the input'"'"'s folder' tree/linked.pbrt
printf 'WorldBegin\nInclude "/etc/hostname"\n' >tree/abs.pbrt
expect include-absolute 1 'abs.pbrt:2:9: error: "/etc/hostname" is outside' tree/abs.pbrt
printf '<scene version="3.0.0"><include filename="../elsewhere/x.xml"/></scene>\n' >tree/up.xml
expect xml-include-outside 1 'is outside the input'"'"'s folder' tree/up.xml
printf 'P6\n1 1\n255\nabc' >elsewhere/t.ppm
printf 'WorldBegin\nTexture "t" "spectrum" "imagemap" "string filename" "%s"\nMaterial "matte" "texture Kd" "t"\nShape "sphere"\n' "$tmp/elsewhere/t.ppm" >tree/tex.pbrt
expect image-outside 0 'is outside the input'"'"'s folder' tree/tex.pbrt --to pbrt-v4 --assets=copy
expect image-outside-copied 0 "" tree/tex.pbrt --to pbrt-v4 --assets=copy --allow-outside
[ -f out/assets/t.ppm ] && grep -q '"assets/t.ppm"' out/scene.out && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL: an outside file copied with --allow-outside is not in out/assets/"; ls -R out; }

# An input is never overwritten: not the scene, not an included file, not through a
# symlink or a path with ".."; whole, streamed or to another format.
mkdir -p ow/sub
printf 'WorldBegin\nInclude "inc.pbrt"\n' >ow/a.pbrt
printf 'Shape "sphere"\n' >ow/inc.pbrt
ln -s a.pbrt ow/link.pbrt
cp ow/a.pbrt a.orig
cp ow/inc.pbrt inc.orig
for o in ow/a.pbrt ow/sub/../a.pbrt ow/link.pbrt ow/inc.pbrt "$tmp/ow/./inc.pbrt"; do
  for args in "--to pbrt-v4" "--to pbrt-v4 --stream-window 1" "--to mitsuba-3" "--to lux"; do
    # shellcheck disable=SC2086
    timeout 60 "$scenec" ow/a.pbrt $args -o "$o" -q >log 2>&1
    if [ $? -eq 3 ] && grep -q "is an input of this conversion" log; then pass=$((pass + 1)); else
      fail=$((fail + 1)); echo "FAIL overwrite: -o $o $args was not refused"; cat log; fi
  done
done
cmp -s ow/a.pbrt a.orig && cmp -s ow/inc.pbrt inc.orig && [ -L ow/link.pbrt ] && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL overwrite: an input changed"; }

# Deterministic output: the same bytes with any thread count, whole or streamed, to every
# target (big meshes are printed by several threads; windows by a worker thread).
awk 'BEGIN { print "LookAt 0 0 5 0 0 0 0 1 0\nCamera \"perspective\"\nWorldBegin"
  for (m = 0; m < 12; ++m) { printf "AttributeBegin\nMaterial \"matte\" \"rgb Kd\" [0.%d 0.5 0.5]\nShape \"trianglemesh\" \"point P\" [", m
    for (i = 0; i < 3000; ++i) printf " %.7g %.7g %.7g", i * 0.001, sin(i + m), m * 0.1
    printf " ] \"integer indices\" ["; for (i = 0; i + 2 < 3000; i += 3) printf " %d %d %d", i, i + 1, i + 2; print " ]\nAttributeEnd" } }' >threads.pbrt
for t in pbrt-v4 pbrt-v3 mitsuba-3 lux; do
  same=1
  for args in "-j 1" "-j 2" "-j 7" "-j 2 --stream-window 1" "-j 1 --stream-window 0"; do
    rm -rf "det/$args"
    # shellcheck disable=SC2086
    "$scenec" threads.pbrt --to $t -o "det/$args/scene.out" -q $args || same=0
    [ "$args" = "-j 1" ] || diff -r "det/-j 1" "det/$args" >/dev/null || { same=0; echo "FAIL determinism $t: $args differs from -j 1"; }
  done
  [ "$same" = 1 ] && pass=$((pass + 1)) || fail=$((fail + 1))
done

# Memory that runs out (a 35 MB mesh under a 150 MB address-space limit) is exit code 5 and
# a message, and no file is left behind: the exception unwinds to main, also from the
# window worker and the printing threads. Before, std::bad_alloc aborted (134) and left
# the temporary output. Not under the sanitizers: they reserve terabytes of address space.
if [ -z "${ASAN_OPTIONS:-}" ]; then
  awk 'BEGIN { print "LookAt 0 0 5 0 0 0 0 1 0\nCamera \"perspective\"\nWorldBegin"
    printf "Shape \"trianglemesh\" \"point3 P\" ["; for (i = 0; i < 3000000; ++i) printf "%d 0 1 ", i
    print "] \"integer indices\" [0 1 2]" }' >big.pbrt
  printf 'WorldBegin\nShape "sphere"\n' >small.pbrt
  for t in pbrt-v4 mitsuba-3 lux; do
    for args in "-j 1" "-j 2" "-j 2 --stream-window 0"; do
      rm -rf out
      # shellcheck disable=SC2086
      (ulimit -v 150000; timeout 60 "$scenec" big.pbrt --to $t $args -o out/scene.out) >log 2>&1
      got=$?
      left=$(find out -type f 2>/dev/null | wc -l)
      if [ "$got" -eq 5 ] && grep -qF "scenec: error: out of memory (no output file is left behind)" log && [ "$left" -eq 0 ]; then
        pass=$((pass + 1))
      else
        fail=$((fail + 1)); echo "FAIL out-of-memory $t $args: exit $got, $left files left:"; head -3 log
      fi
    done
    # The limit leaves room for a small scene: the failure above is the mesh's.
    if (ulimit -v 150000; "$scenec" small.pbrt --to $t -q -o small/scene.out) >log 2>&1; then pass=$((pass + 1)); else
      fail=$((fail + 1)); echo "FAIL out-of-memory: a small scene fails under the limit too"; head -3 log; fi
  done
fi

# A disk that fills up (a 64 KB tmpfs; needs root and a kernel that lets it mount): exit 3,
# the file and the reason, and nothing left behind (no file, no folder made for them), also
# for the meshes written beside.
mkdir -p full
if mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
  awk 'BEGIN { print "WorldBegin"; printf "Shape \"trianglemesh\" \"point3 P\" ["; for (i = 0; i < 30000; ++i) printf "%d 0 1 ", i
    print "] \"integer indices\" [0 1 2]" }' >mid.pbrt
  for t in pbrt-v4 mitsuba-3 lux; do
    "$scenec" mid.pbrt --to $t -q -o full/out/scene.out >log 2>&1
    got=$?
    left=$(find full -mindepth 1 | wc -l)
    if [ "$got" -eq 3 ] && grep -qF "No space left on device" log && [ "$left" -eq 0 ]; then pass=$((pass + 1)); else
      fail=$((fail + 1)); echo "FAIL disk-full $t: exit $got, $left files and folders left:"; head -3 log; find full; fi
    rm -rf full/out
  done
  umount full
else
  echo "limits: no tmpfs could be mounted (not root?): a full disk not tested"
fi

echo "limits: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
