#!/usr/bin/env bash
# The fast render cases (tests/render/cases/fast.txt) in the test suite: every case must pass,
# or be reported approximated where its line says so. Skipped when ../shared/refs is absent.
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
refs=${SCENEC_REFS:-$top/../shared/refs}
if [ ! -x "$refs/bin/pbrt" ]; then
  echo "render: SKIPPED: no reference renderers at $refs (the render comparison needs ../shared/refs)"
  exit 0
fi
export SCENEC=$1 RENDER_TOOL=$2
out=${3:-$(dirname "$1")/render-fast}
report_command="bash tests/render/run.sh --strict --cases tests/render/cases/fast.txt --report FILE" bash "$here/run.sh" --strict --cases "$here/cases/fast.txt" --out "$out" --report "$out/results.md"
