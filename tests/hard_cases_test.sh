#!/usr/bin/env bash
# The numerical hard cases of corpus/hard-cases: each converted to every other
# format and back to pbrt-v4, and `scenec diff` of the source and the round trip must agree
# within the tolerance (default 1e-5: float precision printed, read back in double; a case
# states its own bound in a "# diff-tolerance:" line, with why). A case's "# expect T: diag
# TEXT" lines name a diagnostic the conversion to T must give, and "# expect T: differs Q" a
# quantity allowed (and required) to differ: what T cannot express. Converting an output
# again to the same format changes nothing but the header line, and so does a second round trip.
# Usage: tests/hard_cases_test.sh SCENEC
set -u
scenec=$(realpath "$1")
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
# The same file but the header comment (it names the input).
same_body() { cmp -s <(grep -v 'converted by scenec' "$1") <(grep -v 'converted by scenec' "$2"); }

for f in "$here"/corpus/hard-cases/*.pbrt; do
  n=$(basename "$f" .pbrt)
  tol=$(sed -n 's/^# diff-tolerance: \([0-9.e+-]*\).*/\1/p' "$f")
  tol=${tol:-1e-5}
  for t in pbrt-v3 mitsuba-3 mitsuba-0.6 lux; do
    ext=pbrt
    case $t in mitsuba*) ext=xml ;; lux) ext=lxs ;; esac
    d="$tmp/$n/$t"
    mkdir -p "$d"
    if ! "$scenec" "$f" --to "$t" -o "$d/o.$ext" 2>"$d/diag"; then bad "$n -> $t: the conversion failed"; cat "$d/diag"; continue; fi
    expected_diff=""
    while IFS= read -r line; do
      pat=$(echo "$line" | sed -n 's/^# expect \([^:]*\): .*/\1/p')
      # shellcheck disable=SC2254
      case $t in $pat) ;; *) continue ;; esac
      what=$(echo "$line" | sed -n 's/^# expect [^:]*: \([a-z]*\) "\(.*\)"$/\1/p')
      text=$(echo "$line" | sed -n 's/^# expect [^:]*: \([a-z]*\) "\(.*\)"$/\2/p')
      if [ "$what" = diag ]; then
        grep -qF -- "$text" "$d/diag" && ok || { bad "$n -> $t: no diagnostic \"$text\""; cat "$d/diag"; }
      else
        expected_diff="$expected_diff|$text"
      fi
    done < <(grep '^# expect ' "$f")
    "$scenec" "$d/o.$ext" --to pbrt-v4 -o "$d/back.pbrt" -q || { bad "$n -> $t -> pbrt-v4 failed"; continue; }
    "$scenec" diff "$f" "$d/back.pbrt" --json --tolerance "$tol" >"$d/diff.json"
    # Every quantity within tolerance except the expected ones, which must differ; nothing on
    # one side only.
    if awk -v expect="$expected_diff" '
        /"quantity":/ {
          q = $0; sub(/.*"quantity": "/, "", q); sub(/".*/, "", q)
          k = ($0 ~ /"ok": true/)
          if (index(expect "|", "|" q "|")) { if (k) { print "expected to differ: " q; bad = 1 } }
          else if (!k) { print "over tolerance: " $0; bad = 1 }
        }
        /"only_in_a": \[[^]]/ || /"only_in_b": \[[^]]/ { print "unmatched: " $0; bad = 1 }
        END { exit bad }' "$d/diff.json" >"$d/why"; then
      ok
    else
      bad "$n -> $t -> pbrt-v4 does not match the source (tolerance $tol):"
      cat "$d/why"
    fi
    # No drift: the output converted again to its own format, and a second round trip (in
    # the same folder, so that references read alike).
    "$scenec" "$d/o.$ext" --to "$t" -o "$d/again.$ext" -q && same_body "$d/o.$ext" "$d/again.$ext" && ok ||
      { bad "$n -> $t: converting the output again changed it:"; diff "$d/o.$ext" "$d/again.$ext" | head -8; }
    "$scenec" "$d/back.pbrt" --to "$t" -o "$d/o2.$ext" -q && "$scenec" "$d/o2.$ext" --to pbrt-v4 -o "$d/back2.pbrt" -q &&
      same_body "$d/back.pbrt" "$d/back2.pbrt" && ok ||
      { bad "$n -> $t: a second round trip drifted:"; diff "$d/back.pbrt" "$d/back2.pbrt" | head -8; }
  done
done
echo "hard cases: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
