#!/usr/bin/env bash
# The asset plan end to end: scenes with images the tests make themselves,
# converted to every target; then every corpus scene that references images.
# Checks: what each target cannot read (or reads in another layout or encoding) is converted
# next to the output, every reference in the output names a file that exists and that our
# own reader reads, environment maps keep their power and their sun, modes and safety rules.
# Usage: tests/assets_test.sh SCENEC IMAGE_TOOL
set -u
scenec=$(realpath "$1")
tool=$(realpath "$2")
here=$(cd "$(dirname "$0")/.." && pwd)
corpus="$here/../shared/corpus"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
check() {  # check NAME EXPECTED_EXIT COMMAND... ; stderr+stdout in $tmp/log
  local name=$1 want=$2
  shift 2
  "$@" >"$tmp/log" 2>&1
  local got=$?
  if [ "$got" -eq "$want" ]; then ok; else bad "$name: exit $got, expected $want"; cat "$tmp/log"; fi
}
contains() { if grep -qF -- "$2" "$tmp/log"; then ok; else bad "$1: no '$2' in:"; cat "$tmp/log"; fi; }

# The files an output scene references (pbrt, LuxRender and Mitsuba spellings); the film's
# output image is named render-output in our scenes and skipped.
all_refs() {
  grep -oE '"string (filename|mapname|normalmap)" \[ "[^"]*" \]|name="filename" value="[^"]*"' "$1" |
    sed -E 's/.*\[ "(.*)" \]$/\1/; s/.*value="(.*)"$/\1/' | grep -v 'render-output'
}
# Every reference of OUT resolves next to it and is readable (images by our reader).
refs_resolve() {
  local out=$1 dir r n=0
  dir=$(dirname "$out")
  while IFS= read -r r; do
    [ -z "$r" ] && continue
    case $r in /*) p=$r ;; *) p="$dir/$r" ;; esac
    if [ ! -f "$p" ]; then echo "$out: \"$r\" does not exist"; return 1; fi
    case ${r,,} in
      *.png | *.exr | *.jpg | *.jpeg | *.hdr | *.bmp | *.tga | *.pfm)
        "$tool" info "$p" >/dev/null 2>&1 || { echo "$out: \"$r\" is not readable"; return 1; } ;;
    esac
    n=$((n + 1))
  done < <(all_refs "$out")
  return 0
}
# |a/b - 1| <= tol for the three power figures of `image_tool power`.
same_power() {
  awk -v a="$1" -v b="$2" -v tol="$3" 'BEGIN { split(a, x, " "); split(b, y, " "); for (i = 1; i <= 3; ++i) { r = x[i] / y[i] - 1; if (r < 0) r = -r; if (r > tol) exit 1 } }'
}
# The angle in degrees between the suns of two `image_tool power` lines, at most MAX.
same_sun() {
  awk -v a="$1" -v b="$2" -v m="$3" 'BEGIN { split(a, x, " "); split(b, y, " "); d = x[4]*y[4] + x[5]*y[5] + x[6]*y[6]; if (d > 1) d = 1; ang = atan2(sqrt(1 - d*d), d) * 180 / 3.14159265; if (ang > m) exit 1 }'
}

# --- A pbrt-v4 scene with an equal-area environment map and one image of each format.
mkdir -p "$tmp/v4/textures" "$tmp/shared"
"$tool" make "$tmp/v4/textures/sky.exr" 64 64
"$tool" make "$tmp/v4/textures/photo.jpg" 16 8
"$tool" make "$tmp/v4/textures/tile.bmp" 8 8
"$tool" make "$tmp/v4/textures/glow.hdr" 8 4
"$tool" make "$tmp/v4/textures/pattern.tga" 8 8
"$tool" make "$tmp/shared/outside.png" 4 4
cat >"$tmp/v4/scene.pbrt" <<'S'
LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ] "string filename" [ "render-output.exr" ]
WorldBegin
LightSource "infinite" "string filename" [ "textures/sky.exr" ]
Texture "photo" "spectrum" "imagemap" "string filename" [ "textures/photo.jpg" ]
Texture "tile" "spectrum" "imagemap" "string filename" [ "textures/tile.bmp" ]
Texture "glow" "spectrum" "imagemap" "string filename" [ "textures/glow.hdr" ]
Texture "pattern" "spectrum" "imagemap" "string filename" [ "textures/pattern.tga" ]
Texture "outside" "spectrum" "imagemap" "string filename" [ "../shared/outside.png" ]
Material "diffuse" "texture reflectance" [ "photo" ]
Shape "sphere"
Material "diffuse" "texture reflectance" [ "tile" ]
Shape "sphere" "float radius" [ 0.5 ]
Material "diffuse" "texture reflectance" [ "glow" ]
Shape "sphere" "float radius" [ 0.4 ]
Material "diffuse" "texture reflectance" [ "pattern" ]
Shape "sphere" "float radius" [ 0.3 ]
Material "diffuse" "texture reflectance" [ "outside" ]
Shape "sphere" "float radius" [ 0.2 ]
S
sky_in=$("$tool" power "$tmp/v4/textures/sky.exr" equalarea)
for t in pbrt-v3 pbrt-v4 mitsuba-0.6 mitsuba-3 lux; do
  ext=pbrt
  case $t in mitsuba*) ext=xml ;; lux) ext=lxs ;; esac
  out="$tmp/out-$t/scene.$ext"
  check "v4-to-$t" 0 "$scenec" "$tmp/v4/scene.pbrt" --to "$t" -o "$out"
  refs_resolve "$out" && ok || bad "v4 -> $t: a reference does not resolve"
  # pbrt-v4 keeps its map; every other target gets an equirect one with the same power.
  if [ "$t" = pbrt-v4 ]; then
    grep -q '"../v4/textures/sky.exr"' "$out" && ok || bad "v4 -> v4: the map is not referenced from the output's folder"
  else
    f="$tmp/out-$t/textures/sky-latlong.exr"
    if [ -f "$f" ]; then
      ok
      [ "$("$tool" info "$f" | cut -d' ' -f2)" = 64x32x3 ] && ok || bad "v4 -> $t: the equirect map is not 64x32"
      p=$("$tool" power "$f" equirect)
      same_power "$p" "$sky_in" 1e-5 && ok || bad "v4 -> $t: power $p, source $sky_in"
      same_sun "$p" "$sky_in" 8 && ok || bad "v4 -> $t: the sun moved: $p vs $sky_in"
    else
      bad "v4 -> $t: no textures/sky-latlong.exr"
    fi
  fi
done
# What each target cannot read was converted, and nothing else.
[ -f "$tmp/out-pbrt-v3/textures/photo.png" ] && [ -f "$tmp/out-pbrt-v3/textures/tile.png" ] &&
  [ -f "$tmp/out-pbrt-v3/textures/glow.exr" ] && [ ! -e "$tmp/out-pbrt-v3/textures/pattern.png" ] && ok ||
  bad "pbrt-v3: JPEG, BMP and HDR should become PNG, PNG and EXR, TGA stay"
[ -f "$tmp/out-mitsuba-3/textures/pattern.png" ] && [ ! -e "$tmp/out-mitsuba-3/textures/photo.png" ] && ok ||
  bad "Mitsuba 3: TGA should become PNG, JPEG stay"
[ "$(ls "$tmp/out-lux/textures")" = sky-latlong.exr ] && ok || bad "LuxRender reads every format: only the map converted"
[ ! -e "$tmp/out-pbrt-v4/textures" ] && ok || bad "pbrt-v4 to itself converts nothing"
# 8-bit code values survive a transcode exactly.
a=$("$tool" power "$tmp/v4/textures/tile.bmp" equirect) b=$("$tool" power "$tmp/out-pbrt-v3/textures/tile.png" equirect)
[ "$a" = "$b" ] && ok || bad "BMP -> PNG changed the values: $a vs $b"
"$tool" info "$tmp/out-pbrt-v3/textures/tile.png" | grep -q "srgb u8" && ok || bad "the PNG is not 8-bit sRGB"

# Round trip: pbrt-v3's equirect map back to pbrt-v4 keeps the power.
check v3-back-to-v4 0 "$scenec" "$tmp/out-pbrt-v3/scene.pbrt" --to pbrt-v4 -o "$tmp/back/scene.pbrt"
p=$("$tool" power "$tmp/back/textures/sky-latlong-equalarea.exr" equalarea 2>/dev/null)
same_power "$p" "$sky_in" 1e-5 && same_sun "$p" "$sky_in" 8 && ok || bad "v4 -> v3 -> v4 map: $p vs $sky_in"

# A goniometric light's image is a map of directions like an environment map: pbrt-v3's
# equirect one becomes pbrt-v4's square equal-area one, and back, with the same power.
mkdir -p "$tmp/gonio"
"$tool" make "$tmp/gonio/beam.exr" 64 32
printf 'WorldBegin\nLightSource "goniometric" "string mapname" "beam.exr" "rgb I" [1 1 1]\nWorldEnd\n' >"$tmp/gonio/s.pbrt"
check gonio-v3-to-v4 0 "$scenec" "$tmp/gonio/s.pbrt" --to pbrt-v4 -o "$tmp/gonio4/s.pbrt"
grep -q '"string filename" \[ "beam-equalarea.exr" \]' "$tmp/gonio4/s.pbrt" && ok || bad "goniometric v3 -> v4: $(grep -A2 gonio "$tmp/gonio4/s.pbrt")"
"$tool" info "$tmp/gonio4/beam-equalarea.exr" | grep -q '64x64\|64 x 64' && ok || bad "goniometric v3 -> v4: not square: $("$tool" info "$tmp/gonio4/beam-equalarea.exr")"
g_in=$("$tool" power "$tmp/gonio/beam.exr" equirect) g4=$("$tool" power "$tmp/gonio4/beam-equalarea.exr" equalarea)
same_power "$g4" "$g_in" 1e-5 && same_sun "$g4" "$g_in" 8 && ok || bad "goniometric v3 -> v4: power $g4, source $g_in"
check gonio-v4-to-v3 0 "$scenec" "$tmp/gonio4/s.pbrt" --to pbrt-v3 -o "$tmp/gonio3/s.pbrt"
g3=$("$tool" power "$tmp/gonio3/beam-equalarea-latlong.exr" equirect 2>/dev/null)
same_power "$g3" "$g_in" 1e-5 && same_sun "$g3" "$g_in" 8 && ok || bad "goniometric v3 -> v4 -> v3: power $g3, source $g_in"

# Streamed and whole conversions write the same files.
check v4-to-v3-whole 0 "$scenec" "$tmp/v4/scene.pbrt" --to pbrt-v3 -o "$tmp/whole/scene.pbrt" --stream-window 0
cmp -s "$tmp/whole/scene.pbrt" "$tmp/out-pbrt-v3/scene.pbrt" &&
  cmp -s "$tmp/whole/textures/sky-latlong.exr" "$tmp/out-pbrt-v3/textures/sky-latlong.exr" && ok ||
  bad "streamed and whole conversions differ"

# --- 8-bit environment maps: pbrt-v3 takes the values raw, Mitsuba and pbrt-v4 decode sRGB.
mkdir -p "$tmp/v3"
"$tool" make "$tmp/v3/sky.png" 64 32
printf 'WorldBegin\nLightSource "infinite" "string mapname" "sky.png"\nWorldEnd\n' >"$tmp/v3/s.pbrt"
check v3-png-map 0 "$scenec" "$tmp/v3/s.pbrt" --to pbrt-v4 -o "$tmp/v3out/s.pbrt"
p=$("$tool" power "$tmp/v3out/sky-equalarea.exr" equalarea) raw=$("$tool" power "$tmp/v3/sky.png" equirect raw)
same_power "$p" "$raw" 2e-3 && ok || bad "pbrt-v3's raw 8-bit map: power $p, expected $raw"
mkdir -p "$tmp/m3"
cp "$tmp/v3/sky.png" "$tmp/m3/sky.png"
cat >"$tmp/m3/s.xml" <<'S'
<scene version="3.0.0">
  <emitter type="envmap"><string name="filename" value="sky.png"/></emitter>
</scene>
S
check mitsuba-png-map 0 "$scenec" "$tmp/m3/s.xml" --to pbrt-v3 -o "$tmp/m3out/s.pbrt"
p=$("$tool" power "$tmp/m3out/sky-linear.exr" equirect) srgb=$("$tool" power "$tmp/m3/sky.png" equirect srgb)
same_power "$p" "$srgb" 2e-3 && ok || bad "Mitsuba's sRGB 8-bit map for pbrt-v3: power $p, expected $srgb"
check mitsuba-png-map-lux 0 "$scenec" "$tmp/m3/s.xml" --to lux -o "$tmp/m3lux/s.lxs"
[ -f "$tmp/m3lux/sky-linear.exr" ] && ok || bad "Mitsuba's sRGB map for LuxRender (raw by default) is not decoded"
check mitsuba-png-map-m06 0 "$scenec" "$tmp/m3/s.xml" --to mitsuba-0.6 -o "$tmp/m06/s.xml"
[ ! -e "$tmp/m06/sky-linear.exr" ] && ok || bad "Mitsuba 3 -> 0.6 reads the map alike: nothing to convert"

# --- Modes and safety.
check reference 0 "$scenec" "$tmp/v4/scene.pbrt" --to pbrt-v3 -o "$tmp/ref/scene.pbrt" --assets=reference
contains reference-says 'needs "textures/sky.exr" converted (equal-area octahedral map → equirectangular)'
[ "$(ls "$tmp/ref")" = scene.pbrt ] && ok || bad "--assets=reference wrote asset files"
grep -q '"textures/sky.exr"' "$tmp/ref/scene.pbrt" && ok || bad "--assets=reference changed a reference"
check stdout 0 "$scenec" "$tmp/v4/scene.pbrt" --to pbrt-v3
contains stdout-says "give -o to convert it"
check lint 0 "$scenec" --lint "$tmp/v4/scene.pbrt" --to pbrt-v3
contains lint-says "a conversion with -o writes the converted file"
check same-folder 1 "$scenec" "$tmp/v4/scene.pbrt" --to pbrt-v3 -o "$tmp/v4/scene-v3.pbrt"
contains same-folder-says "the output goes into the input's folder"
[ ! -e "$tmp/v4/scene-v3.pbrt" ] && [ ! -e "$tmp/v4/textures/sky-latlong.exr" ] && ok || bad "a refused run wrote files"
check same-folder-forced 0 "$scenec" "$tmp/v4/scene.pbrt" --to pbrt-v3 -o "$tmp/v4/scene-v3.pbrt" --force
[ -f "$tmp/v4/textures/sky-latlong.exr" ] && grep -q '"textures/sky-latlong.exr"' "$tmp/v4/scene-v3.pbrt" && ok ||
  bad "--force did not write into the input's folder"
rm -f "$tmp/v4/scene-v3.pbrt" "$tmp/v4/textures/"*-latlong.exr "$tmp/v4/textures/photo.png" "$tmp/v4/textures/tile.png" "$tmp/v4/textures/glow.exr"
check copy-outside 0 "$scenec" "$tmp/v4/scene.pbrt" --to mitsuba-3 -o "$tmp/copy0/scene.xml" --assets=copy
[ ! -e "$tmp/copy0/assets/outside.png" ] && grep -q "is outside the input's folder" "$tmp/log" && ok ||
  bad "--assets=copy read a file outside the input's folder"
check copy 0 "$scenec" "$tmp/v4/scene.pbrt" --to mitsuba-3 -o "$tmp/copy/scene.xml" --assets=copy --allow-outside
[ -f "$tmp/copy/textures/photo.jpg" ] && [ -f "$tmp/copy/assets/outside.png" ] && [ -f "$tmp/copy/textures/pattern.png" ] &&
  ok || bad "--assets=copy: not every file next to the output"
refs_resolve "$tmp/copy/scene.xml" && ! grep -q '\.\./' "$tmp/copy/scene.xml" && ok || bad "--assets=copy left a reference outside"
contains copy-summary "next to scene.xml:"
check quiet 0 "$scenec" "$tmp/v4/scene.pbrt" --to pbrt-v3 -o "$tmp/q/scene.pbrt" -q
[ ! -s "$tmp/log" ] && ok || { bad "-q printed:"; cat "$tmp/log"; }
check no-tty 0 "$scenec" "$tmp/v4/scene.pbrt" --to pbrt-v3 -o "$tmp/nt/scene.pbrt"
! grep -q $'\r' "$tmp/log" && ok || bad "a progress line was printed to a file"
# On a terminal (script(1) gives the run one) a progress line shows, and is erased; -q hides it.
if command -v script >/dev/null; then
  script -qec "$scenec $tmp/v3/s.pbrt --to pbrt-v4 -o $tmp/tty/s.pbrt" /dev/null >"$tmp/log" 2>&1
  grep -q 'scenec: \[0/1\] converting sky.png' "$tmp/log" && grep -q $'\r\033\[K' "$tmp/log" && ok || { bad "no progress line on a terminal:"; cat -v "$tmp/log"; }
  script -qec "$scenec $tmp/v3/s.pbrt --to pbrt-v4 -o $tmp/tty2/s.pbrt -q" /dev/null >"$tmp/log" 2>&1
  ! grep -q 'converting' "$tmp/log" && ok || bad "-q showed a progress line"
fi
# A broken image is reported, not converted, and the scene is still written.
printf 'not an image' >"$tmp/v3/broken.png"
printf 'WorldBegin\nLightSource "infinite" "string mapname" "broken.png"\nWorldEnd\n' >"$tmp/v3/b.pbrt"
check broken-image 0 "$scenec" "$tmp/v3/b.pbrt" --to pbrt-v4 -o "$tmp/bout/b.pbrt"
contains broken-image-says 'cannot read image "broken.png"'

# --- Every corpus scene that references images, to every target: whatever is written
# references only files that exist and that our reader reads. (Scenes whose images are
# not in the corpus are checked too: their references must stay as they were, rebased.)
# Under the sanitizers (tests/run.sh's second pass sets ASAN_OPTIONS) every fourth scene goes
# to one target, in turn, so that the pass stays within CI's time; the normal build does every
# scene to all four.
if [ -d "$corpus" ]; then
  n=0 scenes=0
  targets_all="pbrt-v3 pbrt-v4 mitsuba-3 lux"
  [ -n "${ASAN_OPTIONS:-}" ] && echo "assets: sanitizer build: every fourth corpus scene, to one target in turn"
  while IFS= read -r f; do
    case $f in *.pbrt) grep -q WorldBegin "$f" || continue ;; *.xml) grep -q '<scene' "$f" || continue ;; esac
    scenes=$((scenes + 1))
    targets=$targets_all
    if [ -n "${ASAN_OPTIONS:-}" ]; then
      [ $((scenes % 4)) -eq 0 ] || continue
      set -- $targets_all
      shift $((scenes / 4 % 4))
      targets=$1
    fi
    for t in $targets; do
      ext=pbrt
      case $t in mitsuba*) ext=xml ;; lux) ext=lxs ;; esac
      out="$tmp/corpus/$scenes-$t/scene.$ext"
      "$scenec" "$f" --to "$t" -o "$out" -q --allow-outside >/dev/null 2>&1  # corpus scenes share ../ folders
      [ -f "$out" ] || continue
      n=$((n + 1))
      # Files the source itself lacks stay missing (the conversion said so); every other
      # reference is readable: what scenec wrote decoded whole, the rest by its header.
      files=() dir=${out%/*}
      while IFS= read -r r; do
        case $r in /*) p=$r ;; *) p="$dir/$r" ;; esac
        [ -f "$p" ] && files+=("$p")
        # pbrt-v3 reads no JPEG, BMP or HDR: each must have been converted.
        if [ "$t" = pbrt-v3 ] && [ -f "$p" ]; then
          case ${r,,} in *.jpg | *.jpeg | *.bmp | *.hdr) bad "$f -> $t: pbrt-v3 cannot read \"$r\"" ;; esac
        fi
      done < <(all_refs "$out")
      [ ${#files[@]} -eq 0 ] || "$tool" check "$tmp/corpus" "${files[@]}" >"$tmp/check" || { bad "$f -> $t:"; cat "$tmp/check"; }
      rm -rf "$tmp/corpus/$scenes-$t"
    done
  done < <(grep -rlE --include=*.pbrt --include=*.xml --include=*.lxs '\.(png|exr|jpg|jpeg|JPG|hdr|bmp|tga|pfm)"' "$corpus" | sort)
  echo "assets: $scenes corpus scenes with images, $n outputs checked"
  [ "$n" -gt 0 ] && ok || bad "no corpus output was checked"
else
  echo "assets: ../shared/corpus not found: corpus scenes skipped"
fi
echo "assets: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
