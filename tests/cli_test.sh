#!/usr/bin/env bash
# The command line: exit codes, lint, --emit-ir, -W flags, output safety.
set -u
scenec=$(realpath "$1")
here=$(cd "$(dirname "$0")/.." && pwd)
scene="$here/corpus/cornell-v3/cornell.pbrt"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
check() {  # check NAME EXPECTED_EXIT COMMAND... ; stdout+stderr in $tmp/out
  local name=$1 want=$2
  shift 2
  "$@" >"$tmp/out" 2>&1
  local got=$?
  if [ "$got" -eq "$want" ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $name: exit $got, expected $want"; cat "$tmp/out"; fi
}
contains() {  # contains NAME TEXT : the last command's output contains TEXT
  if grep -qF -- "$2" "$tmp/out"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL $1: no '$2' in:"; cat "$tmp/out"; fi
}

check convert 0 "$scenec" "$scene" --to pbrt-v4 -o "$tmp/a.pbrt"
[ -s "$tmp/a.pbrt" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: no output written"; }
check lint 0 "$scenec" --lint "$scene" --to pbrt-v4
contains lint-message "plastic -> coateddiffuse"
[ ! -e "$tmp/lint.pbrt" ] && pass=$((pass + 1))
check werror 1 "$scenec" "$scene" --to pbrt-v4 -o "$tmp/b.pbrt" -Werror
contains werror-flag "[-Werror=approximated]"
[ ! -e "$tmp/b.pbrt" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: -Werror still wrote output"; }
check wno 0 "$scenec" "$scene" --to pbrt-v4 -o "$tmp/c.pbrt" -Wno-approximated
if grep -q warning "$tmp/out"; then fail=$((fail + 1)); echo "FAIL: -Wno-approximated printed a warning"; else pass=$((pass + 1)); fi
check json-diag 0 "$scenec" --lint "$scene" --to pbrt-v4 --diagnostics-format=json
contains json-diag '"group": "approximated"'
check emit-ir 0 "$scenec" --emit-ir "$scene"
contains emit-ir 'shape "sphere"'
check emit-ir-json 0 "$scenec" --emit-ir=json "$scene"
contains emit-ir-json '"kind": "scene"'
check no-target 2 "$scenec" "$scene"
check bad-flag 2 "$scenec" "$scene" --to pbrt-v4 -Wbogus
contains bad-flag "unknown warning group 'bogus'"
check missing 3 "$scenec" "$tmp/none.pbrt" --to pbrt-v4
contains missing "cannot read"
# `-` is standard input (pbrt and Mitsuba, told by content); -o with a trailing / names a folder.
"$scenec" - --to pbrt-v4 -q <"$scene" >"$tmp/stdin.pbrt" 2>&1 && "$scenec" "$scene" --to pbrt-v4 -q -o "$tmp/file.pbrt" &&
  diff <(tail -n +2 "$tmp/stdin.pbrt") <(tail -n +2 "$tmp/file.pbrt") >/dev/null && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL: - as the input did not convert as the file does"; head -3 "$tmp/stdin.pbrt"; }
printf '<scene version="3.0.0"><shape type="sphere"/></scene>\n' | "$scenec" - --to pbrt-v4 -q >"$tmp/out" 2>&1
contains stdin-mitsuba 'Shape "sphere"'
# A piped input's relative references resolve against the working folder, a redirected
# file's against its own folder (they resolved against /dev, and were not found).
mkdir -p "$tmp/pipe"
printf 'Shape "sphere"\n' >"$tmp/pipe/inc.pbrt"
printf 'WorldBegin\nInclude "inc.pbrt"\n' >"$tmp/pipe/main.txt"
(cd "$tmp/pipe" && cat main.txt | "$scenec" - --to pbrt-v4 -q >"$tmp/out" 2>&1)
contains stdin-include-from-working-folder 'Shape "sphere"'
(cd / && "$scenec" - --to pbrt-v4 -q <"$tmp/pipe/main.txt" >"$tmp/out" 2>&1)
contains stdin-redirect-include-from-its-folder 'Shape "sphere"'
(cd "$tmp/pipe" && "$scenec" <(cat main.txt) --to pbrt-v4 -q >"$tmp/out" 2>&1)
contains process-substitution-include 'Shape "sphere"'
printf '<scene version="3.0.0"><shape type="sphere"/></scene>\n' >"$tmp/pipe/inc.xml"
(cd "$tmp/pipe" && printf '<scene version="3.0.0"><include filename="inc.xml"/></scene>\n' | "$scenec" - --to pbrt-v4 -q >"$tmp/out" 2>&1)
contains stdin-mitsuba-include 'Shape "sphere"'
check output-trailing-slash 2 "$scenec" "$scene" --to pbrt-v4 -o "$tmp/new-folder/"
contains output-trailing-slash-says 'names a folder; give the scene'"'"'s file name'
[ ! -e "$tmp/new-folder" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: -o folder/ made the folder"; }
# A folder given as the input is an I/O error, not a format that cannot be told (exit 4).
mkdir -p "$tmp/a-folder"
check input-folder 3 "$scenec" "$tmp/a-folder" --to pbrt-v4
contains input-folder-says 'a-folder": is a directory'
check diff-input-folder 3 "$scenec" diff "$tmp/a-folder" "$scene"
contains diff-input-folder-says 'a-folder": is a directory'
check diff-missing 3 "$scenec" diff "$tmp/none" "$scene"
contains diff-missing-says 'none": no such file'
check pbrt-to-lux 0 "$scenec" "$scene" --to lux -o "$tmp/x.lxs"
grep -q '"float power" \[ 0 \]' "$tmp/x.lxs" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: pbrt -> lux area light without power 0"; }
check unknown-format 2 "$scenec" "$scene" --to povray -o "$tmp/x.pov"
# LuxRender: read and written back (conversions to and from it are still to come).
printf 'LookAt 0 -5 1  0 0 1  0 0 1
Camera "perspective" "float fov" [40]
WorldBegin
LightGroup "sun"
LightSource "sun" "vector sundir" [0 0 1]
Material "matte" "color Kd" [0.5 0.5 0.5]
Shape "sphere"
WorldEnd
' >"$tmp/s.lxs"
check lux-to-lux 0 "$scenec" "$tmp/s.lxs" --to lux -o "$tmp/t.lxs"
grep -q 'LightGroup "sun"' "$tmp/t.lxs" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: lux -> lux lost the light group"; }
check lux-lint 0 "$scenec" --lint "$tmp/s.lxs" --to lux
check lux-split 0 "$scenec" "$tmp/s.lxs" --to lux --includes=split -o "$tmp/split.lxs"
[ -e "$tmp/split.lxm" ] && [ -s "$tmp/split.lxo" ] && grep -q 'Include "split.lxo"' "$tmp/split.lxs" && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL: --includes=split did not write split.lxs + .lxm + .lxo"; }
check lux-split-reads 0 "$scenec" "$tmp/split.lxs" --to pbrt-v4 -o "$tmp/split.pbrt"
check split-needs-lux 2 "$scenec" "$tmp/s.lxs" --to pbrt-v4 --includes=split -o "$tmp/x.pbrt"
check lux-to-pbrt 0 "$scenec" "$tmp/s.lxs" --to pbrt-v4 -o "$tmp/t.pbrt"
contains lux-to-pbrt "the sun -> a distant light"
grep -q 'LightSource "distant"' "$tmp/t.pbrt" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: lux -> pbrt-v4 lost the sun"; }
check lux-to-mitsuba 0 "$scenec" "$tmp/s.lxs" --to mitsuba-3 -o "$tmp/t.xml"
printf 'WorldBegin
Shape "sphere" "float radius" [1] "string name" ["a\\q"]
WorldEnd
' >"$tmp/bad.lxs"
check lux-bad-escape 1 "$scenec" "$tmp/bad.lxs" --to lux -o "$tmp/u.lxs"
contains lux-bad-escape "bad.lxs:2:"
# --assets=copy: referenced files next to the output (same relative path inside the input's
# folder, assets/ otherwise, the reference rewritten), nothing written when the run fails.
mkdir -p "$tmp/ain/textures" "$tmp/aout"
printf 'PNG' >"$tmp/ain/textures/red.png"
printf 'PNG2' >"$tmp/shared.png"
printf 'WorldBegin\nTexture "t" "spectrum" "imagemap" "string filename" "textures/red.png"\nTexture "u" "spectrum" "imagemap" "string filename" "../shared.png"\nTexture "w" "spectrum" "imagemap" "string filename" "missing.png"\nMaterial "matte" "texture Kd" "t"\nShape "sphere"\n' >"$tmp/ain/s.pbrt"
# A file outside the input's folder is not read by default: referenced, reported.
check assets-outside 0 "$scenec" "$tmp/ain/s.pbrt" --to pbrt-v4 -o "$tmp/aout0/s.pbrt" --assets=copy
contains assets-outside-says '"../shared.png" is outside the input'"'"'s folder'
[ ! -e "$tmp/aout0/assets/shared.png" ] && grep -q '"../shared.png"' "$tmp/aout0/s.pbrt" && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL: a file outside the input's folder was copied"; }
# A name that cannot be resolved is refused for what it is, not as "outside": a symlink loop
# and a name longer than the system takes (both said "outside the input's folder" before).
mkdir -p "$tmp/unres"
ln -s loop "$tmp/unres/loop"
printf 'WorldBegin\nInclude "loop"\n' >"$tmp/unres/a.pbrt"
check include-symlink-loop 1 "$scenec" "$tmp/unres/a.pbrt" --to pbrt-v4 -o "$tmp/unres/a4.pbrt"
contains include-symlink-loop-says '"loop" cannot be resolved (Too many levels of symbolic links): not read'
printf '<scene version="3.0.0"><include filename="loop"/></scene>\n' >"$tmp/unres/m.xml"
check mitsuba-include-symlink-loop 1 "$scenec" "$tmp/unres/m.xml" --to pbrt-v4 -o "$tmp/unres/m4.pbrt"
contains mitsuba-include-symlink-loop-says '"loop" cannot be resolved (Too many levels of symbolic links): not read'
long=$(printf 'x%.0s' $(seq 300))
printf 'WorldBegin\nTexture "t" "spectrum" "imagemap" "string filename" "%s.png"\nShape "sphere"\n' "$long" >"$tmp/unres/t.pbrt"
check texture-name-too-long 0 "$scenec" "$tmp/unres/t.pbrt" --to pbrt-v4 -o "$tmp/unres/t4/t.pbrt" --assets=copy
contains texture-name-too-long-says 'cannot be resolved (File name too long): not read; referenced as it is'
check assets-copy 0 "$scenec" "$tmp/ain/s.pbrt" --to pbrt-v4 -o "$tmp/aout/s.pbrt" --assets=copy --allow-outside
cmp -s "$tmp/ain/textures/red.png" "$tmp/aout/textures/red.png" && cmp -s "$tmp/shared.png" "$tmp/aout/assets/shared.png" &&
  grep -q '"assets/shared.png"' "$tmp/aout/s.pbrt" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: --assets=copy did not copy or rewrite"; }
contains assets-missing '"missing.png" is not a file here'
check assets-copy-mitsuba 0 "$scenec" "$tmp/ain/s.pbrt" --to mitsuba-3 -o "$tmp/aout/m/s.xml" --assets=copy
[ -s "$tmp/aout/m/textures/red.png" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: --assets=copy to Mitsuba"; }
check assets-needs-o 2 "$scenec" "$tmp/ain/s.pbrt" --to pbrt-v4 --assets=copy
# --mesh-format=inline undoes --mesh-format=ply: the same IR as converting the original.
mkdir -p "$tmp/inl"
check mesh-to-ply 0 "$scenec" "$scene" --to pbrt-v4 -o "$tmp/inl/a.pbrt" --mesh-format=ply --ply-min-triangles 0
check mesh-inline 0 "$scenec" "$tmp/inl/a.pbrt" --to pbrt-v4 -o "$tmp/inl/b.pbrt" --mesh-format=inline
if ! grep -q plymesh "$tmp/inl/b.pbrt" && "$scenec" "$tmp/inl/b.pbrt" --emit-ir --ir-canonical --ir-no-locations >"$tmp/inl/b.ir" &&
  "$scenec" "$tmp/a.pbrt" --emit-ir --ir-canonical --ir-no-locations >"$tmp/inl/c.ir" && cmp -s "$tmp/inl/b.ir" "$tmp/inl/c.ir"; then
  pass=$((pass + 1))
else
  fail=$((fail + 1)); echo "FAIL: --mesh-format=inline did not give back the inline meshes"
fi
check mesh-inline-lux 0 "$scenec" "$tmp/inl/a.pbrt" --to lux -o "$tmp/inl/b.lxs" --mesh-format=inline
check mesh-inline-mitsuba 2 "$scenec" "$tmp/inl/a.pbrt" --to mitsuba-3 -o "$tmp/inl/b.xml" --mesh-format=inline
check mitsuba-needs-o 2 "$scenec" "$scene" --to mitsuba-3
contains mitsuba-needs-o "needs -o"
cp "$scene" "$tmp/in.pbrt"
check overwrite 3 "$scenec" "$tmp/in.pbrt" --to pbrt-v4 -o "$tmp/in.pbrt"
contains overwrite "refusing to overwrite"
cmp -s "$scene" "$tmp/in.pbrt" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: the input was changed"; }
# An output that is there and is not a file is refused before anything is written: the
# rename into place would have put a regular file in place of a FIFO or a device (run as
# root, -o /dev/null replaced /dev/null). A character device is made here, not /dev's used.
mkfifo "$tmp/out-fifo"
check output-fifo 3 timeout 20 "$scenec" "$scene" --to pbrt-v4 -o "$tmp/out-fifo"
contains output-fifo "cannot write \"$tmp/out-fifo\": it is not a regular file"
[ -p "$tmp/out-fifo" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: the FIFO was replaced"; }
ln -s "$tmp/out-fifo" "$tmp/out-fifo-link"
check output-fifo-link 3 timeout 20 "$scenec" "$scene" --to mitsuba-3 -o "$tmp/out-fifo-link"
[ -p "$tmp/out-fifo" ] && [ -L "$tmp/out-fifo-link" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: the link or the FIFO was replaced"; }
if mknod "$tmp/null" c 1 3 2>/dev/null; then
  check output-device 3 "$scenec" "$scene" --to lux -o "$tmp/null"
  [ -c "$tmp/null" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: the device was replaced"; }
else
  echo "cli: not root, no device made: -o onto a device not tested"
fi
# An input behind a folder the user cannot enter: a located I/O error, not an exception
# (std::filesystem::exists threw). Needs root, to run scenec as nobody.
if [ "$(id -u)" -eq 0 ] && su nobody -s /bin/sh -c "test -x '$scenec'" 2>/dev/null; then
  mkdir -p "$tmp/locked/in" && printf 'WorldBegin\n' >"$tmp/locked/in/a" && chmod 755 "$tmp" && chmod 700 "$tmp/locked"
  check unreadable-folder 3 su nobody -s /bin/sh -c "'$scenec' '$tmp/locked/in/a' --to pbrt-v4"
  contains unreadable-folder "cannot read \"$tmp/locked/in/a\": Permission denied"
else
  echo "cli: not root (or nobody cannot run scenec): an unreadable input folder not tested"
fi
# A file beside the output may not be written over a file the input refers to: here the
# input names s-meshes/mesh_00000.ply, where -o s.pbrt puts its first generated mesh (it
# was overwritten, and both shapes then named the new mesh). Re-running a conversion over
# its own earlier output is still allowed.
mkdir -p "$tmp/ref"
printf 'WorldBegin\nShape "trianglemesh" "integer indices" [0 1 2] "point3 P" [0 0 0 1 0 0 0 1 0]\n' >"$tmp/ref/m.pbrt"
check ref-first 0 "$scenec" "$tmp/ref/m.pbrt" --to pbrt-v4 --mesh-format=ply --ply-min-triangles 1 -q -o "$tmp/ref/s.pbrt"
check ref-rerun 0 "$scenec" "$tmp/ref/m.pbrt" --to pbrt-v4 --mesh-format=ply --ply-min-triangles 1 -q -o "$tmp/ref/s.pbrt"
cp "$tmp/ref/s-meshes/mesh_00000.ply" "$tmp/ref/keep.ply"
printf 'WorldBegin\nShape "plymesh" "string filename" "s-meshes/mesh_00000.ply"\nShape "trianglemesh" "integer indices" [0 1 2] "point3 P" [0 0 0 1 0 0 0 2 0]\n' >"$tmp/ref/two.pbrt"
for args in "--to pbrt-v4 --mesh-format=ply -o $tmp/ref/s.pbrt" "--to pbrt-v4 --mesh-format=ply --stream-window 1 -o $tmp/ref/s.pbrt" "--to mitsuba-3 -o $tmp/ref/s.xml"; do
  # shellcheck disable=SC2086
  check "ref-over-input $args" 3 "$scenec" "$tmp/ref/two.pbrt" --ply-min-triangles 1 $args
  contains "ref-over-input $args" "s-meshes/mesh_00000.ply\" is a file the input refers to; refusing to write over it"
  cmp -s "$tmp/ref/keep.ply" "$tmp/ref/s-meshes/mesh_00000.ply" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: $args overwrote the input's mesh"; }
done
check output-folder 3 "$scenec" "$scene" --to pbrt-v4 -o "$tmp"
contains output-folder "it is a folder"
check output-empty 2 "$scenec" "$scene" --to pbrt-v4 -o ""
contains output-empty "-o needs a file name"
[ -z "$(find "$tmp" -name '*scenec-tmp*')" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: temporary files left"; }
# A run that fails leaves no folder it made either: streamed, an error in the last window
# comes after the scene's folder and the meshes' were made. A folder that was there stays.
{ echo 'WorldBegin'; for i in 1 2 3 4; do echo "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 $i] \"integer indices\" [0 1 2]"; done
  echo 'NamedMaterial "nowhere"'; } >"$tmp/late.pbrt"
mkdir -p "$tmp/was-there"
for out in "$tmp/made/deeper/s.pbrt" "$tmp/was-there/s.pbrt" "$tmp/was-there/made/s.pbrt"; do
  check "late-error $out" 1 "$scenec" "$tmp/late.pbrt" --to pbrt-v4 --stream-window 1 --mesh-format=ply --ply-min-triangles 1 -q -o "$out"
done
[ ! -e "$tmp/made" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: a failed run left the folders it made:"; find "$tmp/made"; }
[ -d "$tmp/was-there" ] && [ -z "$(ls -A "$tmp/was-there")" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: was-there/ is gone or not empty"; }
head -n -1 "$tmp/late.pbrt" >"$tmp/late-fixed.pbrt"  # the same without the error: its folders stay
check late-fixed 0 "$scenec" "$tmp/late-fixed.pbrt" --to pbrt-v4 --stream-window 1 --mesh-format=ply --ply-min-triangles 1 -q -o "$tmp/made/deeper/s.pbrt"
[ -f "$tmp/made/deeper/s.pbrt" ] && [ -f "$tmp/made/deeper/s-meshes/mesh_00000.ply" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: late-fixed wrote no scene and meshes"; }
rm -rf "$tmp/made"
printf 'WorldBegin\nShape "sphere"\nShape "plymesh" "string filename" "C:\\x.ply"\n' >"$tmp/bad.pbrt"
check syntax 1 "$scenec" "$tmp/bad.pbrt" --to pbrt-v4 -o "$tmp/bad-out.pbrt"
contains syntax "bad.pbrt:3:38: error: unknown escape sequence"
[ ! -e "$tmp/bad-out.pbrt" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: a failed run left output"; }
check time-passes 0 "$scenec" "$scene" --to pbrt-v4 -o "$tmp/d.pbrt" --time-passes
contains time-passes "pbrt-upgrade"
printf 'WorldBegin\nShape "trianglemesh" "integer indices" [0 1 2 0 2 3] "point3 P" [0 0 0 1 0 0 1 1 0 0 1 0]\n' >"$tmp/mesh.pbrt"
check ply 0 "$scenec" "$tmp/mesh.pbrt" --to pbrt-v4 -o "$tmp/plyout/s.pbrt" --mesh-format=ply --ply-min-triangles 1
[ -s "$tmp/plyout/s-meshes/mesh_00000.ply" ] && grep -q '"s-meshes/mesh_00000.ply"' "$tmp/plyout/s.pbrt" && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL: no PLY written or referenced"; }
check ply-needs-o 2 "$scenec" "$tmp/mesh.pbrt" --to pbrt-v4 --mesh-format=ply
# --includes=keep writes each included file anew, and the result reads like the flattened one.
mkdir -p "$tmp/inc/sub" "$tmp/keep" "$tmp/flat"
printf 'Camera "perspective"\nWorldBegin\nInclude "sub/mats.pbrt"\nAttributeBegin\nTranslate 1 0 0\nInclude "sub/geo.pbrt"\nAttributeEnd\nInclude "sub/geo.pbrt"\nWorldEnd\n' >"$tmp/inc/main.pbrt"
printf 'MakeNamedMaterial "red" "string type" "matte" "rgb Kd" [1 0 0]\n' >"$tmp/inc/sub/mats.pbrt"
printf 'NamedMaterial "red"\nShape "sphere"\n' >"$tmp/inc/sub/geo.pbrt"
check includes-keep 0 "$scenec" "$tmp/inc/main.pbrt" --to pbrt-v4 -o "$tmp/keep/main.pbrt" --includes=keep
[ -f "$tmp/keep/sub/mats.pbrt" ] && [ -f "$tmp/keep/sub/geo.pbrt" ] && [ -f "$tmp/keep/sub/geo-2.pbrt" ] &&
  grep -q 'Include "sub/geo.pbrt"' "$tmp/keep/main.pbrt" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: included files not kept"; }
check includes-flat 0 "$scenec" "$tmp/inc/main.pbrt" --to pbrt-v4 -o "$tmp/flat/main.pbrt"
"$scenec" --emit-ir --ir-no-locations "$tmp/keep/main.pbrt" >"$tmp/keep.ir" 2>/dev/null
"$scenec" --emit-ir --ir-no-locations "$tmp/flat/main.pbrt" >"$tmp/flat.ir" 2>/dev/null
cmp -s "$tmp/keep.ir" "$tmp/flat.ir" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: kept includes read differently"; diff "$tmp/keep.ir" "$tmp/flat.ir"; }
check includes-needs-o 2 "$scenec" "$tmp/inc/main.pbrt" --to pbrt-v4 --includes=keep
printf '<scene version="3.0.0">\n  <shape type="sphere"><float name="radius" value="2"/></shape>\n</scene>\n' >"$tmp/m.xml"
check mitsuba-emit-ir 0 "$scenec" --emit-ir "$tmp/m.xml"
contains mitsuba-emit-ir 'float radius [2]'
check mitsuba-convert 0 "$scenec" "$tmp/m.xml" --to pbrt-v4 -o "$tmp/m.pbrt"
grep -q 'Shape "sphere"' "$tmp/m.pbrt" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: Mitsuba sphere not converted"; }
check mitsuba-to-mitsuba 0 "$scenec" "$tmp/m.xml" --to mitsuba-0.6 -o "$tmp/m2.xml"
grep -q '<scene version="0.6.0">' "$tmp/m2.xml" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: no 0.6.0 scene written"; }
check pbrt-to-mitsuba 0 "$scenec" "$scene" --to mitsuba-3 -o "$tmp/p/p.xml"
grep -q '<shape type="ply">' "$tmp/p/p.xml" && [ -s "$tmp/p/p-meshes/mesh_00000.ply" ] && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL: pbrt meshes not written as PLY for Mitsuba"; }
# Mitsuba OBJ shapes become PLY next to the output, with Mitsuba's v flip.
mkdir -p "$tmp/obj/meshes" "$tmp/objout"
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0.25\nvt 1 0.25\nvt 1 1\nf 1/1 2/2 3/3\n' >"$tmp/obj/meshes/t.obj"
printf '<scene version="3.0.0">\n<shape type="obj"><string name="filename" value="meshes/t.obj"/></shape>\n</scene>\n' >"$tmp/obj/s.xml"
check obj-to-ply 0 "$scenec" "$tmp/obj/s.xml" --to pbrt-v4 -o "$tmp/objout/s.pbrt"
[ -s "$tmp/objout/s-meshes/mesh_00000.ply" ] && grep -q '"s-meshes/mesh_00000.ply"' "$tmp/objout/s.pbrt" && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL: OBJ not converted to PLY"; }
# <path value="..."/> adds a folder to Mitsuba's file resolver (searched first).
mkdir -p "$tmp/pathtest/common/meshes" "$tmp/pathtest/scenes/deep" "$tmp/pathout"
cp "$tmp/obj/meshes/t.obj" "$tmp/pathtest/common/meshes/t.obj"
printf '<scene version="3.0.0">\n<path value="../../common"/>\n<shape type="obj"><string name="filename" value="meshes/t.obj"/></shape>\n</scene>\n' >"$tmp/pathtest/scenes/deep/s.xml"
check mitsuba-path-outside 1 "$scenec" "$tmp/pathtest/scenes/deep/s.xml" --to pbrt-v4 -o "$tmp/pathout/s.pbrt"
contains mitsuba-path-outside-says "not read (--allow-outside reads it)"
check mitsuba-path 0 "$scenec" "$tmp/pathtest/scenes/deep/s.xml" --to pbrt-v4 -o "$tmp/pathout/s.pbrt" --allow-outside
[ -s "$tmp/pathout/s-meshes/mesh_00000.ply" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: <path> did not find the mesh"; }
printf '<scene version="3.0.0">\n<shape type="obj"><string name="filename" value="none.obj"/></shape>\n</scene>\n' >"$tmp/obj/m.xml"
check obj-missing 1 "$scenec" "$tmp/obj/m.xml" --to pbrt-v4 -o "$tmp/objout/m.pbrt"
contains obj-missing 'm.xml:2:1: error: cannot read mesh "none.obj"'
check version 0 "$scenec" --version
check help 0 "$scenec" --help
# scenec diff: the cornell box against its conversion to every target agrees; a mirrored
# camera does not; exit codes.
for t in pbrt-v3 mitsuba-3 mitsuba-0.6 lux; do
  ext=pbrt
  case $t in mitsuba*) ext=xml ;; lux) ext=lxs ;; esac
  "$scenec" "$scene" --to "$t" -o "$tmp/diff/c.$ext" -q
  check "diff-$t" 0 "$scenec" diff "$scene" "$tmp/diff/c.$ext"
  contains "diff-$t-agree" "the scenes agree within the tolerances"
done
sed 's/^LookAt/Scale -1 1 1\nLookAt/' "$scene" >"$tmp/diff/mirrored.pbrt"
check diff-mirrored 1 "$scenec" diff "$scene" "$tmp/diff/mirrored.pbrt"
contains diff-mirrored-says "| camera ray angle |"
check diff-json 1 "$scenec" diff "$scene" "$tmp/diff/mirrored.pbrt" --json
contains diff-json '"agree": false'
check diff-missing 3 "$scenec" diff "$scene" "$tmp/none.pbrt"
check diff-usage 2 "$scenec" diff "$scene"

# Files a scene refers to must be regular files: an Include or an image that is a FIFO or
# a device is an error, not a hang (reading /dev/stdin or a FIFO blocks; /dev/zero never
# ends). The input itself may be a pipe.
mkfifo "$tmp/fifo"
printf 'WorldBegin\nInclude "%s"\n' "$tmp/fifo" >"$tmp/fifo-include.pbrt"
check include-fifo 1 timeout 20 "$scenec" --lint "$tmp/fifo-include.pbrt" --to pbrt-v4
contains include-fifo-says "not a regular file"
printf 'WorldBegin\nInclude "/dev/zero"\n' >"$tmp/zero-include.pbrt"
check include-device 1 timeout 20 "$scenec" --lint "$tmp/zero-include.pbrt" --to pbrt-v4
printf 'WorldBegin\nTexture "t" "spectrum" "imagemap" "string filename" "%s"\n' "$tmp/fifo" >"$tmp/fifo-image.pbrt"
check image-fifo 0 timeout 20 "$scenec" "$tmp/fifo-image.pbrt" --to mitsuba-3 -o "$tmp/fifo-out/s.xml"
contains image-fifo-says "is not a file here"
check input-pipe 0 "$scenec" <(cat "$scene") --to pbrt-v4 -o "$tmp/from-pipe.pbrt" -q
cmp -s <(grep -v '^#' "$tmp/a.pbrt") <(grep -v '^#' "$tmp/from-pipe.pbrt") && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: a piped input converts differently"; }

# --materials=exact: every material without an exact equivalent is an error (with its
# place), even with -q, and nothing is written; a scene whose materials all carry exactly
# gives the same bytes as without the switch; other approximations stay warnings.
check exact-materials 1 "$scenec" "$scene" --to mitsuba-3 -o "$tmp/exact/c.xml" --materials=exact -q
contains exact-materials-place "cornell.pbrt:"
contains exact-materials-says "(--materials=exact: no exact equivalent)"
[ ! -e "$tmp/exact" ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: --materials=exact wrote $(ls -R "$tmp/exact")"; }
printf 'LookAt 0 0 5 0 0 0 0 1 0\nCamera "perspective" "float fov" 40 "float lensradius" 0.1\nWorldBegin\nMaterial "matte" "rgb Kd" [0.5 0.2 0.2]\nShape "sphere" "float radius" 1\nLightSource "spot" "rgb I" [1 1 1]\n' >"$tmp/matte.pbrt"
check exact-ok 0 "$scenec" "$tmp/matte.pbrt" --to mitsuba-3 -o "$tmp/exact-ok/a.xml" --materials=exact
"$scenec" "$tmp/matte.pbrt" --to mitsuba-3 -o "$tmp/exact-ok/b.xml" -q
cmp -s "$tmp/exact-ok/a.xml" "$tmp/exact-ok/b.xml" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: --materials=exact changed an exact output"; }
grep -q "warning:" "$tmp/out" && ! grep -q "error:" "$tmp/out" && pass=$((pass + 1)) ||
  { fail=$((fail + 1)); echo "FAIL: --materials=exact: a non-material approximation should stay a warning:"; cat "$tmp/out"; }
check exact-bad 2 "$scenec" "$scene" --to mitsuba-3 --lint --materials=approximate

# --digits N: at most N significant digits in every number written; reading the output and
# writing it again with the same N changes nothing; the default is the shortest exact text.
check digits 0 "$scenec" "$scene" --to pbrt-v4 -o "$tmp/d4.pbrt" --digits 4 -q
if grep -v '^#' "$tmp/d4.pbrt" | grep -oE '[-+]?[0-9]*\.?[0-9]+(e[-+]?[0-9]+)?' | sed 's/e.*//; s/[-+.]//g; s/^0*//' | awk 'length($0) > 4 { bad = 1 } END { exit bad }'; then
  pass=$((pass + 1))
else
  fail=$((fail + 1)); echo "FAIL: --digits 4 wrote a number with more digits"
fi
"$scenec" "$tmp/d4.pbrt" --to pbrt-v4 -o "$tmp/d4b.pbrt" --digits 4 -q
cmp -s <(grep -v '^#' "$tmp/d4.pbrt") <(grep -v '^#' "$tmp/d4b.pbrt") && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: --digits 4 not stable"; }
"$scenec" "$scene" --to pbrt-v4 -o "$tmp/d0.pbrt" --digits 0 -q
cmp -s "$tmp/a.pbrt" "$tmp/d0.pbrt" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: --digits 0 is not the default"; }
! cmp -s "$tmp/a.pbrt" "$tmp/d4.pbrt" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: --digits 4 changed nothing"; }
check digits-range 2 "$scenec" "$scene" --to pbrt-v4 --digits 40
# A symlink (or file) already under the temporary name scenec would pick (the pid is no
# secret) is neither written through nor removed: the file it points at kept its bytes.
mkdir -p "$tmp/planted"
echo keep >"$tmp/planted/victim"
( ln -s victim "$tmp/planted/out.pbrt.scenec-tmp-$BASHPID"; exec "$scenec" "$scene" --to pbrt-v4 -q -o "$tmp/planted/out.pbrt" )
if [ $? -eq 0 ] && [ "$(cat "$tmp/planted/victim")" = keep ] && grep -q '^WorldBegin' "$tmp/planted/out.pbrt" &&
  [ "$(find "$tmp/planted" -name '*scenec-tmp*' -type l | wc -l)" -eq 1 ]; then pass=$((pass + 1)); else
  fail=$((fail + 1)); echo "FAIL: a planted temporary name was written through (victim: $(cat "$tmp/planted/victim" | head -c 40))"; fi
# What goes to standard output must arrive: with it full (/dev/full) or closed, a run is exit 3
# and says so (it was exit 0, the scene lost: the buffer's flush was not checked).
stdout_fails() {  # stdout_fails NAME full|closed COMMAND...
  local name=$1 how=$2 text="Bad file descriptor"
  shift 2
  if [ "$how" = full ]; then
    text="No space left on device"
    "$@" >/dev/full 2>"$tmp/out"
  else
    "$@" >&- 2>"$tmp/out"
  fi
  local got=$?
  if [ "$got" -eq 3 ] && grep -q "cannot write standard output: .*$text" "$tmp/out"; then pass=$((pass + 1)); else
    fail=$((fail + 1)); echo "FAIL $name: exit $got with standard output $how"; cat "$tmp/out"; fi
}
for how in full closed; do
  if [ "$how" = full ] && [ ! -c /dev/full ]; then echo "cli: no /dev/full here: its 4 checks skipped"; continue; fi
  stdout_fails "convert-stdout-$how" "$how" "$scenec" "$scene" --to pbrt-v4 -q
  stdout_fails "emit-ir-stdout-$how" "$how" "$scenec" --emit-ir "$scene"
  stdout_fails "diff-stdout-$how" "$how" "$scenec" diff "$scene" "$scene"
  stdout_fails "help-stdout-$how" "$how" "$scenec" --help
done
echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
