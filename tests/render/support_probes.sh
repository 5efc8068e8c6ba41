#!/usr/bin/env bash
# The support table's ✓ marks, backed by renders: for every row of `scenec --support-table`
# whose kind can be seen in an image (materials, textures, shapes, lights), a one-plugin
# scene in the row's format (tests/render/support/stage.FORMAT with the plugin as
# tests/render/support/probes.txt places it), rendered by tests/render/run.sh against its
# conversion to every target the table marks ✓ (and ≈ with --approximated, for the measured
# error of an approximation).
#   bash tests/render/support_probes.sh [--out DIR] [--report FILE.md] [--only FORMAT]
#        [--approximated] [--no-render] [--report-only] [run.sh options: --res N --spp N --timeout S
#        --keep --resume]
# --report-only writes the document from OUT/run/results.tsv as it is (a sweep merged with
# the cases rendered again after a fix).
# Writes OUT/probes/FORMAT/KIND-PLUGIN.EXT, OUT/cases.txt, the renders under OUT/run, and
# with --report a document: per probe and target the table's mark and the render's result,
# the probes not rendered and why. Exit code: run.sh's (0 when no case failed).
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
scenec=${SCENEC:-$top/build/scenec}
out=$top/build/render-support report="" only="" marks="✓" norender=0 reportonly=0 pass=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift ;;
    --report) report=$2; shift ;;
    --only) only=$2; shift ;;
    --approximated) marks="✓≈" ;;
    --no-render) norender=1 ;;
    --report-only) reportonly=1 ;;
    --res|--spp|--timeout) pass+=("$1" "$2"); shift ;;
    --keep|--resume) pass+=("$1") ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "support_probes: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
probes=$out/probes
rm -rf "$probes"
mkdir -p "$probes/textures"
cp "$top/corpus/render/textures/grid.png" "$probes/textures/"

# The files probes read: a tetrahedron with uv (no normals: made-up ones would disagree
# with its faces, which renderers resolve differently), as PLY and OBJ.
cat >"$probes/probe.ply" <<'EOF'
ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
property float u
property float v
element face 4
property list uchar int vertex_indices
end_header
0 1 0 0.5 1
-1 -0.5 0.6 0 0
1 -0.5 0.6 1 0
0 -0.5 -1 0.5 0.5
3 0 1 2
3 0 2 3
3 0 3 1
3 1 3 2
EOF
cat >"$probes/probe.obj" <<'EOF'
v 0 1 0
v -1 -0.5 0.6
v 1 -0.5 0.6
v 0 -0.5 -1
vt 0.5 1
vt 0 0
vt 1 0
vt 0.5 0.5
f 1/1 2/2 3/3
f 1/1 3/3 4/4
f 1/1 4/4 2/2
f 2/2 4/4 3/3
EOF

# The stage's own lights, per format: a constant environment and a point light.
stage_lights() {
  case "$1" in
    pbrt-v3) printf '%s\n' 'LightSource "infinite" "rgb L" [ 0.3 0.3 0.3 ]' 'LightSource "point" "point from" [ 2 3 4 ] "rgb I" [ 20 20 20 ]' ;;
    pbrt-v4) printf '%s\n' 'LightSource "infinite" "rgb L" [ 0.3 0.3 0.3 ]' 'LightSource "point" "point3 from" [ 2 3 4 ] "rgb I" [ 20 20 20 ]' ;;
    lux) printf '%s\n' 'LightSource "infinite" "color L" [ 0.3 0.3 0.3 ]' 'LightSource "point" "point from" [ 2 3 4 ] "color L" [ 20 20 20 ]' ;;
    mitsuba-*) printf '%s\n' '  <emitter type="constant">' '    <rgb name="radiance" value="0.3, 0.3, 0.3"/>' '  </emitter>' \
      '  <emitter type="point">' '    <point name="position" x="2" y="3" z="4"/>' '    <rgb name="intensity" value="20, 20, 20"/>' '  </emitter>' ;;
  esac
}
ext_of() { case "$1" in pbrt-*) echo pbrt ;; mitsuba-*) echo xml ;; lux) echo lxs ;; esac; }

# The table's rows: FORMAT KIND PLUGIN TARGETS (the targets marked with one of $marks,
# comma-separated, '-' for none) ALL (target=mark pairs).
"$scenec" --support-table >"$out/table.md" || { echo "support_probes: scenec --support-table failed" >&2; exit 2; }
awk -v marks="$marks" '
  /^#### From / { t = substr($0, 11); f = t == "pbrt-v3" ? "pbrt-v3" : t == "pbrt-v4" ? "pbrt-v4" : t == "Mitsuba 0.6" ? "mitsuba-0.6" : t == "Mitsuba 3" ? "mitsuba-3" : t == "LuxRender" ? "lux" : ""; next }
  /^\| kind \|/ { n = split($0, h, "|"); for (i = 4; i < n; i++) { g = h[i]; gsub(/ /, "", g); col[i] = g }; next }
  /^\| [a-z]/ && f != "" {
    n = split($0, c, "|"); k = c[2]; sub(/^ /, "", k); sub(/ $/, "", k); gsub(/ /, "-", k)
    p = c[3]; gsub(/[ `]/, "", p)
    ts = ""; all = ""
    for (i = 4; i < n; i++) {
      m = c[i]; gsub(/ /, "", m)
      all = all (all == "" ? "" : ",") col[i] "=" m
      if (index(marks, m) > 0) ts = ts (ts == "" ? "" : ",") col[i]
    }
    printf "%s\t%s\t%s\t%s\t%s\n", f, k, p, (ts == "" ? "-" : ts), all
  }' "$out/table.md" >"$out/rows.tsv"

# snippet FORMAT KIND PLUGIN: "SLOT<TAB>TEXT" from probes.txt (the plugin's own line, else
# the kind's default); nothing when the kind has no probe.
snippet() {
  awk -v f="$1" -v k="$2" -v p="$3" '
    /^#/ || NF == 0 { next }
    {
      bar = index($0, " | "); head = substr($0, 1, bar - 1); text = substr($0, bar + 3)
      split(head, w, " ")
      if (w[1] != f || w[2] != k) next
      if (w[3] == p) own = w[4] "\t" text
      else if (w[3] == "*") dflt = w[4] "\t" text
    }
    END { if (own != "") print own; else if (dflt != "") print dflt }' "$here/support/probes.txt"
}

: >"$out/cases.txt"
: >"$out/not-rendered.tsv"
while IFS=$'\t' read -r f k p ts all; do
  [ -n "$only" ] && [ "$f" != "$only" ] && continue
  [ "$ts" = - ] && continue
  s=$(snippet "$f" "$k" "$p")
  if [ -z "$s" ]; then
    printf '%s\t%s\t%s\t%s\n' "$f" "$k" "$p" "no render probe for this kind (it is not seen in an image on its own)" >>"$out/not-rendered.tsv"
    continue
  fi
  slot=${s%%$'\t'*} text=${s#*$'\t'}
  if [[ "$text" == skip:* ]]; then
    printf '%s\t%s\t%s\t%s\n' "$f" "$k" "$p" "${text#skip: }" >>"$out/not-rendered.tsv"
    continue
  fi
  if [ ! -d "$probes/$f" ]; then
    # The files a probe reads, beside it (relative names resolve against its folder).
    mkdir -p "$probes/$f"
    cp -r "$probes/probe.ply" "$probes/probe.obj" "$probes/textures" "$probes/$f/"
  fi
  scene=$probes/$f/$k-$p.$(ext_of "$f")
  lights=$(stage_lights "$f")
  [ "$slot" = lights ] && lights=$text text=""
  NAME=$p TEXT=$text LIGHTS=$lights awk '
    function expand(s) { gsub(/\\n/, "\n", s); gsub(/@NAME@/, ENVIRON["NAME"], s); return s }
    $0 == "@PROBE@" { t = expand(ENVIRON["TEXT"]); if (t != "") print "  " t; next }
    $0 == "@LIGHTS@" { print expand(ENVIRON["LIGHTS"]); next }
    { print }' "$here/support/stage.$f" >"$scene"
  echo "$f $scene $ts" >>"$out/cases.txt"
done <"$out/rows.tsv"
echo "support_probes: $(wc -l <"$out/cases.txt") probes, $(wc -l <"$out/not-rendered.tsv") rows not rendered"

[ $norender -eq 1 ] && exit 0
rc=0
if [ $reportonly -eq 0 ]; then
  bash "$here/run.sh" --cases "$out/cases.txt" --out "$out/run" "${pass[@]}"
  rc=$?
fi

if [ -n "$report" ]; then
  {
    echo "# The support table's marks, rendered"
    echo
    echo "Generated by \`bash tests/render/support_probes.sh --report $report\`. Each probe is a one-plugin"
    echo "scene (tests/render/support/: a grey backdrop, a constant environment and a point light, the"
    echo "plugin at the origin) rendered in its own renderer and, converted by scenec, in the renderer of each"
    echo "target the support table marks ✓. A case passes at ratio ≤ 1.5 (error over the joint noise floor) and"
    echo "luminance within ±3 % (docs/render-tests.md)."
    echo
    awk -F'\t' 'NR > 1 { n[$4]++; t++ } END { printf "Cases: %d;", t; for (s in n) printf " %s %d", s, n[s]; print "." }' "$out/run/results.tsv"
    echo
    echo "| source | kind | plugin | target | mark | status | ratio | luminance | note |"
    echo "|---|---|---|---|---|---|---|---|---|"
    awk -F'\t' 'FNR == NR { mark[$1, $2, $3] = $5; next }
      FNR > 1 {
        n = split($2, parts, "/"); file = parts[n]; sub(/\.[a-z]+$/, "", file)
        k = file; sub(/-[^-]*$/, "", k); p = substr(file, length(k) + 2)
        split(mark[$1, k, p], pairs, ","); m = "?"
        for (i in pairs) { split(pairs[i], kv, "="); if (kv[1] == $3) m = kv[2] }
        gsub(/\|/, "\\|", $10)
        printf "| %s | %s | `%s` | %s | %s | %s | %s | %s | %s |\n", $1, k, p, $3, m, $4, $5, $6, $10
      }' "$out/rows.tsv" "$out/run/results.tsv"
    echo
    echo "## Rows not rendered"
    echo
    echo "| source | kind | plugin | why |"
    echo "|---|---|---|---|"
    awk -F'\t' '{ printf "| %s | %s | `%s` | %s |\n", $1, $2, $3, $4 }' "$out/not-rendered.tsv"
  } >"$report"
fi
exit $rc
