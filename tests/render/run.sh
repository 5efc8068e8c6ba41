#!/usr/bin/env bash
# The render comparison harness: a conversion is right when the converted scene, rendered in
# the target's renderer, matches the source rendered in its own renderer within noise.
#
#   bash tests/render/run.sh --cases FILE [options]     the cases a file lists (cases/*.txt)
#   bash tests/render/run.sh --all [options]            every entry scene of ../shared/corpus
#                                                       and corpus/, to every other format
#   bash tests/render/run.sh FORMAT SCENE [TARGETS]     one scene (TARGETS: a,b,c or all)
#   bash tests/render/run.sh --parse [FORMAT SCENE] [options]  every entry scene's conversion to every
#                                                       other format read by the target's renderer
#                                                       (one 1-spp render at 8 pixels; also for
#                                                       scenes whose own renderer cannot render them)
# Options: --out DIR (default build/render), --res N (longer side, default 64), --spp N
# (default 64), --timeout S (per render, default 300), --keep (keep every case's images,
# not only the failures'), --report FILE.md (the results as a document, tests/render/report.sh),
# --strict (every case must pass, or be approximated where its case line says approx=TARGETS:
# what the test suite runs), --resume (keep OUT/results.tsv and skip the scenes it already
# holds: a long sweep continued after an interruption).
#
# Per scene: a small copy is made (resolution and sample count only: tests/render/render_tool
# prep), rendered twice in its own renderer with independent noise, converted by scenec, and
# the conversion rendered twice in the target's renderer; render_tool compare gives the ratio
# of the error to the joint noise floor and the luminance ratio. Results: OUT/results.tsv.
# Exit code: 0 when no case failed, was refused by the target renderer or failed to convert
# (with --strict: when every case passed or was approximated as its line expects), 1 otherwise.
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
refs=${SCENEC_REFS:-$top/../shared/refs}
shared=$(cd "$top/.." && pwd)/shared
scenec=${SCENEC:-$top/build/scenec}
tool=${RENDER_TOOL:-$top/build/tests/render_tool}
out=$top/build/render res=64 spp=64 limit=300 keep=0 strict=0 resume=0 single=0 report="" mode="" cases=""
formats="pbrt-v3 pbrt-v4 mitsuba-0.6 mitsuba-3 lux"
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --cases) mode=cases cases=$2; shift ;;
    --all) mode=all ;;
    --parse) mode=parse single=1 res=8 spp=1 ;;
    --out) out=$2; shift ;;
    --res) res=$2; shift ;;
    --spp) spp=$2; shift ;;
    --timeout) limit=$2; shift ;;
    --keep) keep=1 ;;
    --strict) strict=1 ;;
    --resume) resume=1 ;;
    --report) report=$2; shift ;;
    -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
    -*) echo "render: unknown option $1" >&2; exit 2 ;;
    *) args+=("$1") ;;
  esac
  shift
done
[ -z "$mode" ] && [ ${#args[@]} -ge 2 ] && mode=one
[ "$mode" = parse ] && [ ${#args[@]} -ge 2 ] && mode=parse-one
[ -z "$mode" ] && { sed -n '2,25p' "$0" >&2; exit 2; }
if [ ! -x "$refs/bin/pbrt" ]; then
  echo "render: SKIPPED: no reference renderers at $refs"
  exit 0
fi
for f in "$scenec" "$tool"; do [ -x "$f" ] || { echo "render: $f not built" >&2; exit 2; }; done
mkdir -p "$out"
out=$(cd "$out" && pwd)
results=$out/results.tsv
if [ $resume -eq 0 ] || [ ! -s "$results" ]; then
  printf 'source\tscene\ttarget\tstatus\tratio\tlum\tlum_noise\twarnings\tseconds\tnote\n' >"$results"
fi

# --- renderers -----------------------------------------------------------------------------
ext_of() { case "$1" in pbrt-*) echo pbrt ;; mitsuba-*) echo xml ;; lux) echo lxs ;; esac; }

# render FORMAT SCENE IMAGE SEED VARIANT LOG: one render; 0 when the image was written.
render() {
  local f=$1 scene=$2 image=$3 seed=$4 variant=$5 log=$6 dir rc
  dir=$(dirname "$scene")
  rm -f "$image"
  case "$f" in
    pbrt-v4)
      # pbrt-v4 crashes now and then with a camera medium on 2 threads (a segmentation
      # fault at some seeds, never on 1 thread): a crash is rendered again on 1 thread.
      local threads
      for threads in 2 1; do
        { (cd "$dir" && timeout -k 10 "$limit" "$refs/bin/pbrt" --quiet --nthreads "$threads" --seed "$seed" --outfile "$image" "$scene") >"$log" 2>&1; } 2>/dev/null
        rc=$?
        [ "$rc" -ne 139 ] && break
      done
      [ "$threads" = 1 ] && echo "render: pbrt-v4 crashed on 2 threads; rendered again on 1" >>"$log" ;;
    pbrt-v3)
      # pbrt-v3 renders on after an error (a mesh or image it cannot read): not the scene.
      (cd "$dir" && timeout -k 10 "$limit" "$refs/bin/pbrt-v3" --quiet --nthreads 2 --outfile "$image" "$scene") >"$log" 2>&1; rc=$?
      if grep -q ": Error: " "$log"; then rm -f "$image"; fi ;;
    mitsuba-*) (cd "$dir" && timeout -k 10 "$limit" "$refs/bin/mitsuba" -m "scalar_$variant" -t 2 -o "$image" "$scene") >"$log" 2>&1; rc=$? ;;
    lux)
      # The prepared file names the image (render_tool prep --output); luxconsole exits 0
      # even when it refuses a scene, so the log is read too.
      # It renders on after an error (a mesh or image it cannot open, a texture of the wrong
      # kind): that image is not the scene's. "Duplicate registration of Queryable object" is
      # an ERROR line of every run, and harmless.
      # (It may abort on its way out, "malloc_consolidate(): invalid chunk size", once the
      # image is written: the image counts.)
      { (cd "$dir" && timeout -k 10 "$limit" "$refs/bin/luxconsole" -t 2 "$scene") >"$log" 2>&1; } 2>/dev/null; rc=$?
      if grep -E "SEVERE|ERROR" "$log" | grep -vq "Duplicate registration"; then rm -f "$image"; fi ;;
  esac
  # timeout's own codes: the renderer was stopped (LuxRender stops itself at the prepared
  # halttime, which is the same limit).
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then echo "render: timed out after $limit s" >>"$log"; fi
  [ -s "$image" ]
}

# prep FORMAT IN OUT ARGS...: a prepared copy; its edits are appended to the case log.
prep() {
  local f=$1 in=$2 o=$3
  shift 3
  "$tool" prep "$f" "$in" "$o" "$@" >>"$caselog" 2>&1
}

# render_pair FORMAT SCENE PREFIX VARIANT PREPARGS: two independent renders PREFIX-1.exr and
# PREFIX-2.exr of SCENE (already small). pbrt-v4 takes a seed; pbrt-v3 has none, so its second
# render mirrors the camera (compare flips it back); Mitsuba gets two seeds; LuxRender seeds
# itself at random.
render_pair() {
  local f=$1 scene=$2 prefix=$3 variant=$4 dir base
  shift 4
  dir=$(dirname "$scene")
  base=$(basename "$scene" ".$(ext_of "$f")")
  case "$f" in
    pbrt-v4)
      render "$f" "$scene" "$prefix-1.exr" 1 - "$prefix-1.log" && { [ $single -eq 1 ] || render "$f" "$scene" "$prefix-2.exr" 2 - "$prefix-2.log"; } ;;
    pbrt-v3)
      [ $single -eq 1 ] && { render "$f" "$scene" "$prefix-1.exr" 0 - "$prefix-1.log"; return; }
      prep "$f" "$scene" "$dir/$base.rt-m.pbrt" --mirror "$@" || return 1
      render "$f" "$scene" "$prefix-1.exr" 0 - "$prefix-1.log" && render "$f" "$dir/$base.rt-m.pbrt" "$prefix-2.exr" 0 - "$prefix-2.log" ;;
    mitsuba-*)
      local adapt=() tries=0
      [ "$f" = mitsuba-0.6 ] && adapt=(--adapt-mitsuba06)
      while :; do
        prep "$f" "$scene" "$dir/$base.rt-1.xml" --seed 1 "${adapt[@]}" "$@" && prep "$f" "$scene" "$dir/$base.rt-2.xml" --seed 2 "${adapt[@]}" "$@" || return 1
        render "$f" "$dir/$base.rt-1.xml" "$prefix-1.exr" 1 "$variant" "$prefix-1.log" && break
        # Mitsuba 0.6 ignores properties its plugins do not read; Mitsuba 3 refuses them. Those
        # it names are removed from a 0.x file, and the render tried again.
        [ "$f" = mitsuba-0.6 ] && [ $tries -lt 8 ] && grep -q "unreferenced propert" "$prefix-1.log" || return 1
        local ptype
        ptype=$(sed -n 's/.*unreferenced propert[a-z]* in [a-z]* plugin of type "\([^"]*\)".*/\1/p' "$prefix-1.log" | head -1)
        while read -r pname; do adapt+=(--drop "$ptype/$pname"); done < <(sed -n 's/^  - [a-z]* "\([^"]*\)".*/\1/p' "$prefix-1.log")
        tries=$((tries + 1))
      done
      [ $single -eq 1 ] || render "$f" "$dir/$base.rt-2.xml" "$prefix-2.exr" 2 "$variant" "$prefix-2.log" ;;
    lux)
      prep lux "$scene" "$dir/$base.rt-1.lxs" --output "${prefix}-1" --halt-seconds "$limit" "$@" &&
        prep lux "$scene" "$dir/$base.rt-2.lxs" --output "${prefix}-2" --halt-seconds "$limit" "$@" || return 1
      render lux "$dir/$base.rt-1.lxs" "$prefix-1.exr" 0 - "$prefix-1.log" && { [ $single -eq 1 ] || render lux "$dir/$base.rt-2.lxs" "$prefix-2.exr" 0 - "$prefix-2.log"; } ;;
  esac
}

# Mitsuba renders spectrally against pbrt-v4 and LuxRender (both spectral), in RGB otherwise.
variant_for() { case "$1" in pbrt-v4|lux) echo spectral ;; *) echo rgb ;; esac; }

# --- the tree the renders read ---------------------------------------------------------------
# Scenes refer to files around them (../geometry, common/meshes): each collection is mirrored
# with symbolic links under OUT/tree, and the prepared and converted files are written there,
# beside the originals, which are never written.
tree_path() {
  local p coll root
  p=$(realpath "$1")
  case "$p" in
    "$shared"/corpus/*) root=$shared/corpus; coll=${p#"$root"/}; coll=${coll%%/*}; mirror=shared ;;
    "$top"/corpus/*) root=$top/corpus; coll=${p#"$root"/}; coll=${coll%%/*}; mirror=corpus ;;
    *) root=$(dirname "$p"); coll=""; mirror=other/$(echo "$root" | tr '/' '_') ;;
  esac
  local src=$root/$coll dst=$out/tree/$mirror
  [ -z "$coll" ] && src=$root
  # Mirrored once; again (adding what is missing) when a file came after the mirror was made.
  local want
  if [ -z "$coll" ]; then want="$dst/$(basename "$src")/${p#"$root"/}"; else want="$dst/${p#"$root"/}"; fi
  if [ ! -d "$dst/$coll" ] || [ ! -e "$want" ]; then
    mkdir -p "$dst"
    cp -rsn "$src" "$dst/" 2>/dev/null || { mkdir -p "$dst/$coll"; cp -rsn "$src"/. "$dst/$coll"/; }
  fi
  if [ -z "$coll" ]; then echo "$dst/$(basename "$src")/${p#"$root"/}"; else echo "$dst/${p#"$root"/}"; fi
}

# --- one scene, its cases ----------------------------------------------------------------------
# scene_label SCENE: the scene as the results name it (corpus/... for both corpora).
scene_label() {
  local l=${1#"$shared"/}
  echo "${l#"$top"/}"
}
# done_before LABEL: with --resume, whether the results already hold the scene.
done_before() {
  [ $resume -eq 1 ] && awk -F'\t' -v s="$1" '$2 == s { found = 1 } END { exit !found }' "$results"
}
# case_setup FORMAT SCENE LABEL: the case folder (d, caselog) and the scene's place in the
# mirrored tree (ts, tdir, ext, base, orig), without the copies of an earlier run.
case_setup() {
  local id
  id=$(echo "$3" | tr '/ ' '__')
  d=$out/cases/$id
  rm -rf "$d"
  mkdir -p "$d"
  caselog=$d/case.log
  ts=$(tree_path "$2")
  tdir=$(dirname "$ts")
  ext=$(ext_of "$1")
  base=$(basename "$ts")
  base=${base%.*}
  orig=$ts
  # The copies and conversions of an earlier run beside it (the mirrored tree persists).
  rm -rf "$tdir/$base".rt[0-9-]*
}
counted_fail=0
record() { # source scene target status ratio lum noise warnings seconds note
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$@" >>"$results"
  printf 'render: %-11s %-58s -> %-11s %-14s ratio %-7s lum %-7s %s\n' "$1" "$2" "$3" "$4" "$5" "$6" "${10}"
}

run_scene() {
  local f=$1 scene=$2 targets=$3 opts=$4 label expect=""
  label=$(scene_label "$scene")
  done_before "$label" && return
  rres=$res
  local rspp=$spp
  for o in $opts; do
    case "$o" in res=*) rres=${o#res=} ;; spp=*) rspp=${o#spp=} ;; approx=*) expect=${o#approx=} ;; esac
  done
  [ "$targets" = all ] && targets=$(echo $formats | tr ' ' '\n' | grep -vx "$f" | paste -sd, -)
  case_setup "$f" "$scene" "$label"
  local t
  for t in ${targets//,/ }; do
    local want=pass
    [[ ",$expect," == *",$t,"* || "$expect" == all ]] && want=approximated
    run_case "$f" "$label" "$t" "$want" "$rspp"
  done
  if [ $keep -eq 0 ] && ! awk -F'\t' -v s="$label" '$2 == s && $4 != "pass" { bad = 1 } END { exit !bad }' "$results"; then
    rm -f "$d"/*.exr
  fi
}

# source_copy SPP: the copy scenec converts, the scene with only its size and sample count
# changed; prints its path.
source_copy() {
  local c=$tdir/$base.rt$1.$ext
  if [ ! -e "$c" ]; then prep "$f" "$orig" "$c" --res "$rres" --spp "$1" || return 1; fi
  echo "$c"
}

# source_renders SPP VARIANT: the copy rendered twice (per Mitsuba variant); prints the
# images' prefix, fails when the source does not render.
source_renders() {
  local key=$2 c
  [[ "$f" == mitsuba-* ]] || key=own
  local sp=$d/source-$key-$1
  echo "$sp"
  if [ ! -e "$sp.done" ]; then
    if c=$(source_copy "$1") && render_pair "$f" "$c" "$sp" "$2" --srgb-primaries; then echo ok >"$sp.done"; else echo failed >"$sp.done"; fi
  fi
  [ "$(cat "$sp.done")" = ok ]
}

# convert SPP TARGET: scenec's conversion of the copy, once per target; prints its path.
convert() {
  local c t=$2 tfile=$tdir/$base.rt$1-to-$2.$(ext_of "$2")
  echo "$tfile"
  if [ ! -e "$d/$t-$1.exit" ]; then
    c=$(source_copy "$1") || return 1
    # --force: converted images go beside the copy, in the mirrored tree (no input is ever
    # overwritten; that is checked by scenec whatever the flag).
    "$scenec" "$c" --from "$f" --to "$t" -o "$tfile" --allow-outside --force >"$d/$t-$1.diag" 2>&1
    echo $? >"$d/$t-$1.exit"
  fi
  [ "$(cat "$d/$t-$1.exit")" = 0 ]
}

# baseline SPP: the colour models' share for a case between pbrt-v3 (RGB) and a spectral
# renderer: the scene's Mitsuba 3 conversion rendered in scalar_rgb and scalar_spectral.
# Prints the four images, or nothing when the conversion or a render fails.
baseline() {
  local m p=$d/baseline-$1
  m=$(convert "$1" mitsuba-3) || return 0
  if [ ! -e "$p.done" ]; then
    if render_pair mitsuba-3 "$m" "$p-rgb" rgb && render_pair mitsuba-3 "$m" "$p-spectral" spectral; then
      echo ok >"$p.done"
    else
      echo failed >"$p.done"
    fi
  fi
  [ "$(cat "$p.done")" = ok ] && echo "$p-rgb-1.exr $p-rgb-2.exr $p-spectral-1.exr $p-spectral-2.exr"
}

# image_warnings DIAG: the conversion's reports of what it dropped or approximated, less
# those that change only the noise (a sampler for another: "the same image, other noise")
# and those about the output file's encoding (an LDR film's tonemapping and gamma): the
# renders compared are linear radiance.
image_warnings() {
  grep -E "\[-W(approximated|unsupported)\]" "$1" | grep -vE "other noise|ldrfilm|\"gamma\" of film|tonemapping"
}

# first_error LOG...: the first line of the logs that says what went wrong.
# Without colour codes, LuxRender's time stamps, or this run's tree: the results read the
# same from one run to the next.
first_error() {
  grep -hiE "error|severe|fatal|exception|unknown|not found|couldn't|cannot|timed out" "$@" 2>/dev/null | grep -v "Duplicate registration" |
    sed -e 's/\x1b\[[0-9;]*m//g' -e 's/\[Lux [^]]*\] //' -e "s|$out/tree/[a-z]*/||g" -e "s|$shared/|../shared/|g" | head -1 | cut -c1-200
}

# run_case SOURCE LABEL TARGET EXPECT SPP: one case. A case whose mean luminance moves by
# more than 1% between two renders of a side cannot decide the 3% criterion: it is rendered
# again with 4 times the samples, up to 16 times.
run_case() {
  local f=$1 label=$2 t=$3 expect=$4 n=$5 start=$SECONDS
  local variant sp tfile note="" status wcount=0 m ratio=- lum=- noise=- tries=0
  # Mitsuba renders spectrally against pbrt-v4 and LuxRender (both spectral), in RGB otherwise.
  variant=rgb
  case "$f/$t" in */pbrt-v4|*/lux|pbrt-v4/*|lux/*) variant=spectral ;; esac
  while :; do
    if ! sp=$(source_renders "$n" "$variant"); then
      record "$f" "$label" "$t" unrenderable - - - - $((SECONDS - start)) "source does not render: $(first_error "$sp"-*.log "$caselog" || echo no image)"
      [ $strict -eq 1 ] && counted_fail=1
      return
    fi
    if ! tfile=$(convert "$n" "$t"); then
      wcount=$(image_warnings "$d/$t-$n.diag" | wc -l)
      record "$f" "$label" "$t" "convert-error" - - - "$wcount" $((SECONDS - start)) "scenec exit $(cat "$d/$t-$n.exit"): $(grep -m1 error: "$d/$t-$n.diag" | cut -c1-160)"
      counted_fail=1
      return
    fi
    wcount=$(image_warnings "$d/$t-$n.diag" | wc -l)
    local tp=$d/target-$t-$n
    if ! render_pair "$t" "$tfile" "$tp" "$variant"; then
      record "$f" "$label" "$t" refused - - - "$wcount" $((SECONDS - start)) "target renderer: $(first_error "$tp"-*.log || echo no image)"
      counted_fail=1
      return
    fi
    local flags=() b=""
    [ "$f" = pbrt-v3 ] && flags+=(--mirror-s2)
    [ "$t" = pbrt-v3 ] && flags+=(--mirror-t2)
    case "$f/$t" in pbrt-v3/pbrt-v4|pbrt-v3/lux|pbrt-v4/pbrt-v3|lux/pbrt-v3) b=$(baseline "$n") ;; esac
    [ -n "$b" ] && flags+=(--baseline $b)
    m=$("$tool" compare "$sp-1.exr" "$sp-2.exr" "$tp-1.exr" "$tp-2.exr" "${flags[@]}" --png "$d/$t.png")
    echo "$t at $n spp: $m" >>"$caselog"
    if echo "$m" | grep -q " lum_s=0 "; then
      record "$f" "$label" "$t" unrenderable - - - "$wcount" $((SECONDS - start)) "the source renders black"
      return
    fi
    noise=$(echo "$m" | awk '{ for (i = 1; i <= NF; i++) { split($i, a, "="); v[a[1]] = a[2] } printf "%.3g\n", sqrt(v["lum_noise_s"]^2 + v["lum_noise_t"]^2) }')
    if awk -v x="$noise" 'BEGIN { exit !(x > 0.01) }' && [ $tries -lt 2 ]; then
      tries=$((tries + 1)) n=$((n * 4))
      continue
    fi
    break
  done
  ratio=$(echo "$m" | sed -n 's/^ratio=\([^ ]*\) .*/\1/p')
  lum=$(echo "$m" | sed -n 's/.* lum=\([^ ]*\) .*/\1/p')
  if [ -z "$ratio" ]; then
    status=fail note="compare: $m"
  elif awk -v r="$ratio" -v l="$lum" 'BEGIN { exit !(r <= 1.5 && l >= 0.97 && l <= 1.03) }'; then
    status=pass
  elif awk -v x="$noise" 'BEGIN { exit !(x > 0.01) }'; then
    status=undecided note="the mean luminance moves by $noise between renders at $n spp"
  elif [ "$wcount" -gt 0 ]; then
    status=approximated note="$(image_warnings "$d/$t-$n.diag" | head -1 | sed 's/^[^ ]* //' | cut -c1-160)"
  else
    status=fail
  fi
  [ $n -ne $5 ] && note="${note:+$note; }$n spp"
  [ -n "$b" ] && note="${note:+$note; }RGB vs spectral baseline $(echo "$m" | sed -n 's/.* baseline=\([^ ]*\) .*/\1/p') (raw ratio $(echo "$m" | sed -n 's/.* ratio_raw=\([^ ]*\) .*/\1/p'))"
  [ "$status" = fail ] && counted_fail=1
  # --strict: a case passes, or is approximated where its line expects it.
  if [ $strict -eq 1 ] && [ "$status" != pass ] && [ "$status" != "$expect" ]; then
    counted_fail=1
    note="${note:+$note; }expected: $expect"
  fi
  record "$f" "$label" "$t" "$status" "$ratio" "$lum" "$noise" "$wcount" $((SECONDS - start)) "$note"
}

# --- the real clients' reading: --parse --------------------------------------------------------
# A file the target renderer refuses is a failure even where the scene cannot be rendered
# here (its meshes or images were not collected): each conversion is read by the target's
# renderer in a 1-spp render of 8 pixels. Statuses: parses; refused (the target renderer
# stopped with an error that is not a missing file, or the source renders and the
# target does not); missing-files (neither side renders, the target, or scenec where it
# must read a mesh, for want of a file the source lacks too: not counted); both-refused
# (neither side renders, for what the scene holds: no integrator, no light; not counted);
# undecided (timed out); convert-error. A scene the harness cannot make its small copy of is
# unrenderable.
# What the scene holds, not its conversion: neither renderer renders a scene without an
# integrator (Mitsuba's command line) or without lights (LuxRender).
scene_content_re="no integrator specified|no light sources defined|nothing to render"
# A scene without lights renders black in pbrt and Mitsuba and is refused by LuxRender: the
# scene's content, whether or not the source rendered (black).
no_light_re="no light sources defined in scene"
missing_file_re="not found|missing textures|unable to create camera|error reading pfm|can't fopen|unable to read from|couldn't open|could not open|cannot open|unable to open|failed to open|no such file|does not exist|error hashing file|error reading ply|can't open|file .* not exist"

parse_scene() {
  local f=$1 scene=$2 targets label t start=$SECONDS c src_err="" sp tfile err
  label=$(scene_label "$scene")
  done_before "$label" && return
  targets=$(echo $formats | tr ' ' '\n' | grep -vx "$f" | paste -sd' ' -)
  rres=$res
  case_setup "$f" "$scene" "$label"
  sp=$d/source
  if ! c=$(source_copy "$spp"); then
    # The harness cannot make its small copy (no sensor in the main file, a crop window):
    # there is nothing to convert.
    for t in $targets; do
      record "$f" "$label" "$t" unrenderable - - - - 0 "the harness cannot prepare it: $(tail -1 "$caselog")"
    done
    return
  elif ! render_pair "$f" "$c" "$sp" rgb; then
    src_err=$(first_error "$sp"-*.log "$caselog")
    src_err=${src_err:-no image}
  fi
  for t in $targets; do
    start=$SECONDS
    if ! tfile=$(convert "$spp" "$t"); then
      err="scenec exit $(cat "$d/$t-$spp.exit"): $(grep -m1 error: "$d/$t-$spp.diag" | cut -c1-160)"
      # scenec reads the meshes it must convert (an OBJ into PLY for pbrt): a file the
      # source lacks too stops it, as it stops the source's renderer.
      if [ -n "$src_err" ] && grep -m1 error: "$d/$t-$spp.diag" | grep -qiE "$missing_file_re"; then
        record "$f" "$label" "$t" missing-files - - - - $((SECONDS - start)) "$err; source: $src_err"
      else
        record "$f" "$label" "$t" convert-error - - - - $((SECONDS - start)) "$err"
        counted_fail=1
      fi
      continue
    fi
    local tp=$d/target-$t
    if render_pair "$t" "$tfile" "$tp" rgb; then
      record "$f" "$label" "$t" parses - - - - $((SECONDS - start)) "${src_err:+the source does not render: $src_err}"
      continue
    fi
    err=$(first_error "$tp"-*.log)
    err=${err:-no image}
    if echo "$err" | grep -q "timed out"; then
      record "$f" "$label" "$t" undecided - - - - $((SECONDS - start)) "$err"
    elif [ -n "$src_err" ] && grep -qiE "$missing_file_re" "$tp"-*.log; then
      record "$f" "$label" "$t" missing-files - - - - $((SECONDS - start)) "target: $err; source: $src_err"
    elif { [ -n "$src_err" ] && grep -qiE "$scene_content_re" "$tp"-*.log; } || grep -qiE "$no_light_re" "$tp"-*.log; then
      record "$f" "$label" "$t" both-refused - - - - $((SECONDS - start)) "target: $err; source: $src_err"
    else
      record "$f" "$label" "$t" refused - - - - $((SECONDS - start)) "target renderer: $err${src_err:+; the source does not render either: $src_err}"
      counted_fail=1
    fi
  done
  rm -f "$d"/*.exr
}

# --- which scenes ------------------------------------------------------------------------------
# An entry scene: a pbrt file with WorldBegin, a LuxRender .lxs, a Mitsuba file whose <scene>
# holds a <sensor> (fragments for <include> have none). Its format is what scenec detects.
detect() {
  "$scenec" --emit-ir --ir-no-locations "$1" 2>/dev/null | sed -n 's/^  dialect "\(.*\)"$/\1/p' | head -1
}
entry_scenes() {
  for root in "$shared/corpus" "$top/corpus"; do
    [ -d "$root" ] || continue
    find "$root" -type f \( -name '*.pbrt' -o -name '*.lxs' -o -name '*.xml' \) | sort | while read -r p; do
      case "$p" in
        *.pbrt) grep -q "^[[:space:]]*WorldBegin" "$p" || continue ;;
        *.xml) grep -q "<sensor" "$p" && grep -q "<scene" "$p" || continue ;;
      esac
      echo "$p"
    done
  done
}

case "$mode" in
  one) run_scene "${args[0]}" "$(realpath "${args[1]}")" "${args[2]:-all}" "" ;;
  parse-one) parse_scene "${args[0]}" "$(realpath "${args[1]}")" ;;
  cases)
    while read -r f p t rest; do
      case "$f" in ''|\#*) continue ;; esac
      p=${p/#@shared/$shared}
      [[ "$p" = /* ]] || p=$top/$p
      if [ ! -e "$p" ]; then echo "render: SKIPPED $p: not found"; continue; fi
      run_scene "$f" "$p" "$t" "$rest"
    done <"$cases" ;;
  all|parse)
    while read -r p; do
      f=$(detect "$p")
      case " $formats " in *" $f "*) ;; *)
        [ $resume -eq 1 ] && grep -qF "	${p#"$shared"/}	" "$results" && continue
        printf '%s\t%s\t-\tunrenderable\t-\t-\t-\t-\t0\t%s\n' "${f:-?}" "${p#"$shared"/}" "scenec cannot read it as a scene of a known format" >>"$results"; continue ;; esac
      if [ "$mode" = parse ]; then parse_scene "$f" "$p"; else run_scene "$f" "$p" all ""; fi
    done < <(entry_scenes) ;;
esac
default_command="bash tests/render/run.sh --all --report docs/render-results.md"
[ "$mode" = parse ] && default_command="bash tests/render/run.sh --parse --report docs/render-parse.md"
[ -n "$report" ] && bash "$(dirname "$0")/report.sh" "$results" "${report_command:-$default_command}" >"$report"
awk -F'\t' 'NR > 1 { n[$4]++ } END { s = ""; for (k in n) s = s " " k " " n[k]; print "render: cases:" s }' "$results"
exit $counted_fail
