#!/usr/bin/env bash
# Speed against error: every scene of corpus/ and of ../shared/corpus (when
# present) converted to each other format; the conversion's wall time, and `scenec diff` of
# the source and the output (largest relative difference over every quantity but film size
# and material class; material classes that differ and items on one side only are counted
# apart). Bitterli's Mitsuba scenes are also diffed against his own pbrt files. The trades
# scenec offers: mesh format, number of digits, and per conversion whether
# --materials=exact (exact-only material mapping) would have converted it. Corpus scenes
# share files across folders (../geometry/...): they are converted with --allow-outside.
# Beside scenec diff's error, the renderers' own where the render comparison has rendered the
# case (tests/render/run.sh --all; its results.tsv, RENDER_RESULTS, default
# build/render/results.tsv): the error over the joint noise floor and the luminance ratio of
# the converted scene rendered in the target's renderer against the source in its own.
# Writes bench/results/speed-vs-error.{csv,md,svg}; asserts nothing.
#   [RENDER_RESULTS=FILE] bash bench/speed_vs_error.sh [MAX_SCENES]
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
scenec="$top/build/scenec"
out="$top/bench/results"
max=${1:-100000}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
csv="$out/speed-vs-error.csv"
echo "scene,from,to,seconds,input_bytes,max_error,worst_quantity,material_mismatches,unmatched,material_param_error,diff_exit,exact_materials_ok,render_status,render_ratio,render_lum" >"$csv"
renders=${RENDER_RESULTS:-$top/build/render/results.tsv}

# render_of LABEL TARGET: the render comparison's status, ratio and luminance for a case
# ("-" where it has not rendered it). Labels are the harness's: corpus/... for both corpora.
render_of() {
  if [ ! -f "$renders" ]; then echo "-,-,-"; return; fi
  awk -F'\t' -v s="$1" -v t="$2" '$2 == s && $3 == t { printf "%s,%s,%s", $4, $5, $6; found = 1; exit }
    END { if (!found) printf "-,-,-" }' "$renders"
}

# The figures of one diff report (our JSON: one quantity per line).
figures() {
  awk '
    /"quantity":/ {
      q = $0; sub(/.*"quantity": "/, "", q); sub(/".*/, "", q)
      e = $0; sub(/.*"error": /, "", e); sub(/,.*/, "", e)
      if (q == "material class") { mm = e + 0; next }
      if (q == "film size") next
      if (e == "null") e = 1e30
      if (q == "material parameters") mp = e + 0
      if (e + 0 > worst) { worst = e + 0; wq = q }
    }
    /"only_in_a": \[/ { n = gsub(/", "/, "&"); if ($0 ~ /\[\]/) n = -1; un += n + 1 }
    /"only_in_b": \[/ { n = gsub(/", "/, "&"); if ($0 ~ /\[\]/) n = -1; un += n + 1 }
    END { printf "%.3g,%s,%d,%d,%.3g", worst + 0, wq, mm, un, mp + 0 }' "$1"
}

format_of() {
  case $1 in
    *.xml) grep -q 'version="0\.' "$1" && echo mitsuba-0.6 || echo mitsuba-3 ;;
    *.lxs) echo lux ;;
    *) echo pbrt ;;
  esac
}

scenes() {
  find "$top/corpus" -name '*.pbrt'
  if [ -d "$top/../shared/corpus" ]; then
    find "$top/../shared/corpus" \( -name '*.pbrt' -o -name '*.lxs' \) | while read -r f; do grep -q WorldBegin "$f" && echo "$f"; done
    find "$top/../shared/corpus" -name '*.xml' | while read -r f; do grep -q '<scene' "$f" && echo "$f"; done
  fi
}

n=0
while IFS= read -r f; do
  n=$((n + 1))
  [ "$n" -gt "$max" ] && break
  from=$(format_of "$f")
  for t in pbrt-v3 pbrt-v4 mitsuba-3 mitsuba-0.6 lux; do
    [ "$from" = "$t" ] && continue
    ext=pbrt
    case $t in mitsuba*) ext=xml ;; lux) ext=lxs ;; esac
    o="$tmp/$n-$t/scene.$ext"
    s=$(date +%s%N)
    timeout 120 "$scenec" "$f" --to "$t" -o "$o" -q --allow-outside >/dev/null 2>&1
    e=$(date +%s%N)
    [ -f "$o" ] || continue
    timeout 120 "$scenec" diff "$f" "$o" --json >"$tmp/d.json" 2>/dev/null
    rc=$?
    # The other end of the material trade: would exact-only mapping have converted it?
    timeout 120 "$scenec" "$f" --to "$t" --lint --materials=exact -q --allow-outside >/dev/null 2>&1 && exact=1 || exact=0
    rel=${f#"$top/"}
    echo "\"$rel\",$from,$t,$(awk -v a="$s" -v b="$e" 'BEGIN{printf "%.4f", (b - a) / 1e9}'),$(stat -c %s "$f"),$(figures "$tmp/d.json"),$rc,$exact,$(render_of "${rel#../shared/}" "$t")" >>"$csv"
    rm -rf "$tmp/$n-$t"
  done
done < <(scenes | sort)

# Bitterli's own pairs: our Mitsuba -> pbrt-v4 against his pbrt file.
pairs="$out/bitterli-pairs.csv"
echo "scene,max_error_ours_vs_his,worst_quantity,material_mismatches,unmatched,material_param_error" >"$pairs"
b="$top/../shared/corpus/bitterli-pbr_scene_converter/test_files"
if [ -d "$b" ]; then
  for m in "$b"/mitsuba/*.xml; do
    p="$b/pbrt/$(basename "$m" .xml).pbrt"
    [ -f "$p" ] || continue
    "$scenec" "$m" --to pbrt-v4 -o "$tmp/pair/ours.pbrt" -q --allow-outside >/dev/null 2>&1 || continue
    "$scenec" diff "$tmp/pair/ours.pbrt" "$p" --json >"$tmp/d.json" 2>/dev/null
    echo "$(basename "$m" .xml),$(figures "$tmp/d.json")" >>"$pairs"
  done
fi

# Trades between speed and fidelity that scenec offers, both ends of each, on a generated
# mesh scene and the Cornell box: inline meshes kept in the text (default) or moved to
# binary PLY files; numbers printed exactly (default: the shortest text that reads back as
# the same float) or with 6 or 4 significant digits. Best of 3 runs.
trades="$out/trades.csv"
echo "trade,setting,scene,to,seconds,output_bytes,max_error" >"$trades"
"$top/build/bench/gen_scenes" meshes "$tmp/meshes.pbrt" 20 >/dev/null 2>&1
trade() {  # trade NAME SETTING SCENE TARGET ARGS...
  local name=$1 setting=$2 f=$3 t=$4 best="" ext=pbrt
  shift 4
  case $t in mitsuba*) ext=xml ;; esac
  for _ in 1 2 3; do
    rm -rf "$tmp/trade"
    local s e
    s=$(date +%s%N)
    "$scenec" "$f" --to "$t" -o "$tmp/trade/scene.$ext" -q "$@" >/dev/null 2>&1
    e=$(date +%s%N)
    local secs
    secs=$(awk -v a="$s" -v b="$e" 'BEGIN{printf "%.4f", (b - a) / 1e9}')
    if [ -z "$best" ] || awk "BEGIN{exit !($secs < $best)}"; then best=$secs; fi
  done
  local bytes
  bytes=$(du -sb "$tmp/trade" | cut -f1)
  "$scenec" diff "$f" "$tmp/trade/scene.$ext" --json >"$tmp/d.json" 2>/dev/null
  echo "$name,$setting,$(basename "$f"),$t,$best,$bytes,$(figures "$tmp/d.json" | cut -d, -f1)" >>"$trades"
}
for f in "$tmp/meshes.pbrt" "$top/corpus/cornell-v3/cornell.pbrt"; do
  trade mesh-format "keep (default)" "$f" pbrt-v4 --mesh-format=keep
  trade mesh-format ply "$f" pbrt-v4 --mesh-format=ply --ply-min-triangles 0
  for t in pbrt-v4 mitsuba-3; do
    trade digits "exact (default)" "$f" "$t"
    trade digits 6 "$f" "$t" --digits 6
    trade digits 4 "$f" "$t" --digits 4
  done
done

# The Markdown summary: per direction, how many, median time, median and worst error.
awk -F, 'NR > 1 {
    k = $2 " → " $3; c[k]++; t[k, c[k]] = $4; er[k, c[k]] = $6; mm[k] += $8; un[k] += $9; tt[k] += $4
    if ($6 + 0 > w[k]) { w[k] = $6 + 0; wn[k] = $1 " (" $7 ")" }
    # The renders: decided cases only (a source its renderer cannot render has no figure).
    if ($14 != "-" && $14 != "") {
      rn[k]++; if ($13 == "pass") rp[k]++; else if ($13 == "approximated") ra[k]++
      if ($14 + 0 > rw[k]) rw[k] = $14 + 0
      if (rl[k] == "" || ($15 - 1)^2 > (rl[k] - 1)^2) rl[k] = $15
    }
  }
  function median(arr, k, n,   i, j, v, x) { for (i = 1; i <= n; ++i) v[i] = arr[k, i] + 0
    for (i = 2; i <= n; ++i) { x = v[i]; for (j = i - 1; j > 0 && v[j] > x; --j) v[j + 1] = v[j]; v[j + 1] = x }
    return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }
  END {
    print "| direction | scenes | total s | median s | median error | largest error (where) | material classes differing | items on one side | rendered: pass / approximated / other | worst render ratio | worst render luminance |"
    print "|---|---|---|---|---|---|---|---|---|---|---|"
    for (k in c) printf "| %s | %d | %.2f | %.4f | %.2g | %.2g %s | %d | %d | %s | %s | %s |\n", k, c[k], tt[k], median(t, k, c[k]), median(er, k, c[k]), w[k], wn[k], mm[k], un[k],
      (rn[k] ? sprintf("%d / %d / %d", rp[k], ra[k], rn[k] - rp[k] - ra[k]) : "–"), (rn[k] ? sprintf("%.3g", rw[k]) : "–"), (rn[k] ? rl[k] : "–")
  }' "$csv" | sort >"$out/speed-vs-error.md.body"
{
  echo "# Speed against error"
  echo
  echo "Generated by \`bash bench/speed_vs_error.sh\` ($(date -u +%Y-%m-%d), $(nproc) cores). Time: the conversion's wall time."
  echo "Error: \`scenec diff\` of source and output, the largest relative difference over every quantity"
  echo "(lengths per scene size, angles in radians) except film size and material class, which are counted apart"
  echo "with the items found on one side only. Rows per direction; every run is in speed-vs-error.csv."
  echo "Rendered: the cases the render comparison (tests/render/run.sh --all) rendered on both sides; ratio: error over"
  echo "the joint noise floor (a case passes at 1.5 or less and luminance within ±3 %); see docs/render-results.md."
  echo
  head -2 "$out/speed-vs-error.md.body" | tail -0
  grep '^| direction' "$out/speed-vs-error.md.body"
  grep '^|---' "$out/speed-vs-error.md.body"
  grep -v '^| direction\|^|---' "$out/speed-vs-error.md.body"
  echo
  echo "Bitterli's Mitsuba scenes converted by us against his own pbrt files:"
  echo
  echo "| scene | largest error | quantity | material classes differing | items on one side |"
  echo "|---|---|---|---|---|"
  tail -n +2 "$pairs" | awk -F, '{ printf "| %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5 }'
  echo
  echo "Trades, both ends of each (defaults are the faithful ends): inline meshes kept in the scene text"
  echo "(\`--mesh-format=keep\`) or written as binary PLY files (\`--mesh-format=ply --ply-min-triangles 0\`);"
  echo "numbers printed exactly or with \`--digits 6\` / \`--digits 4\`. meshes.pbrt is a generated scene of 20 MB."
  echo "Seconds: best of 3; bytes: the output folder."
  echo
  echo "| trade | setting | scene | to | seconds | output bytes | largest error |"
  echo "|---|---|---|---|---|---|---|"
  tail -n +2 "$trades" | awk -F, '{ printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7 }'
  echo
  echo "Material mapping: \`--materials=nearest\` (default) converts every material to the nearest one the target has"
  echo "(each reported as approximated); \`--materials=exact\` refuses a conversion with any material that has no exact"
  echo "equivalent. Per direction: conversions made with nearest, how many exact-only would make, and what nearest"
  echo "changed in them (material classes differing after lowering both to pbrt-v4, largest material-parameter difference)."
  echo
  echo "| direction | converted (nearest) | converted (exact-only) | material classes differing | largest material-parameter error |"
  echo "|---|---|---|---|---|"
  awk -F, 'NR > 1 { k = $2 " → " $3; c[k]++; x[k] += $12; mm[k] += $8; if ($10 + 0 > mp[k]) mp[k] = $10 + 0 }
    END { for (k in c) printf "| %s | %d | %d | %d | %.2g |\n", k, c[k], x[k], mm[k], mp[k] }' "$csv" | sort
} >"$out/speed-vs-error.md"
rm -f "$out/speed-vs-error.md.body"

# The plot: time against error, log-log, one colour per target.
awk -F, 'BEGIN {
    W = 720; H = 480; L = 70; R = 150; T = 30; B = 50
    col["pbrt-v3"] = "#1f77b4"; col["pbrt-v4"] = "#2ca02c"; col["mitsuba-3"] = "#d62728"; col["mitsuba-0.6"] = "#ff7f0e"; col["lux"] = "#9467bd"
    printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" font-size=\"12\">\n", W, H
    printf "<rect width=\"%d\" height=\"%d\" fill=\"white\"/>\n", W, H
    x0 = -3; x1 = 2; y0 = -12; y1 = 1  # log10 seconds, log10 error (0 plotted at 1e-12)
    for (e = x0; e <= x1; ++e) { x = L + (e - x0) / (x1 - x0) * (W - L - R); printf "<line x1=\"%g\" y1=\"%d\" x2=\"%g\" y2=\"%d\" stroke=\"#ddd\"/><text x=\"%g\" y=\"%d\" text-anchor=\"middle\">1e%d s</text>\n", x, T, x, H - B, x, H - B + 18, e }
    for (e = y0; e <= y1; e += 2) { y = H - B - (e - y0) / (y1 - y0) * (H - T - B); printf "<line x1=\"%d\" y1=\"%g\" x2=\"%d\" y2=\"%g\" stroke=\"#ddd\"/><text x=\"%d\" y=\"%g\" text-anchor=\"end\">1e%d</text>\n", L, y, W - R, y, L - 6, y + 4, e }
    printf "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">conversion time</text>\n", (L + W - R) / 2, H - 10
    printf "<text x=\"15\" y=\"%d\" transform=\"rotate(-90 15 %d)\" text-anchor=\"middle\">largest relative difference (scenec diff)</text>\n", H / 2, H / 2
    i = 0; for (k in col) { printf "<circle cx=\"%d\" cy=\"%d\" r=\"4\" fill=\"%s\"/><text x=\"%d\" y=\"%d\">%s</text>\n", W - R + 20, T + 20 + 20 * i, col[k], W - R + 30, T + 24 + 20 * i, k; ++i }
  }
  NR > 1 {
    t = $4 + 0; e = $6 + 0; if (t < 1e-3) t = 1e-3; if (e < 1e-12) e = 1e-12; if (e > 10) e = 10
    x = L + (log(t) / log(10) - x0) / (x1 - x0) * (W - L - R); y = H - B - (log(e) / log(10) - y0) / (y1 - y0) * (H - T - B)
    printf "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.5\" fill=\"%s\" fill-opacity=\"0.6\"/>\n", x, y, col[$3]
  }
  END { print "</svg>" }' "$csv" >"$out/speed-vs-error.svg"
echo "wrote $csv, $out/speed-vs-error.md, $out/speed-vs-error.svg ($(($(wc -l <"$csv") - 1)) runs)"
