#!/usr/bin/env bash
# taut's STL in a standard tool: ADMesh (Debian's admesh) reads the tube of a trefoil, finds one
# part and nothing to repair (no disconnected or degenerate facets, no edge to fix, no facet to
# reverse), and measures the volume taut reports.   stl_admesh_test.sh TAUT WORKDIR
set -euo pipefail
taut=$1
work=$2
if ! command -v admesh > /dev/null; then
  echo "SKIP: admesh is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
made=$("$taut" mesh builtin:trefoil:200 -o "$work/t.stl" --radius 0.3 --sides 12)
echo "$made"
ours=$(sed -n 's/.*volume \([0-9.]*\).*/\1/p' <<< "$made")
report=$(admesh "$work/t.stl")
field() { sed -n "s/^$1 *: *\([0-9.]*\).*/\1/p" <<< "$report" | head -1; }
fail=0
expect() { if [ "$2" != "$3" ]; then echo "FAIL: $1 is $2, expected $3"; fail=1; else echo "ok   $1 = $2"; fi; }
expect "Number of parts" "$(field 'Number of parts')" 1
expect "Total disconnected facets" "$(sed -n 's/^Total disconnected facets *: *\([0-9]*\).*/\1/p' <<< "$report")" 0
for f in "Degenerate facets" "Edges fixed" "Facets removed" "Facets added" "Facets reversed" "Backwards edges"; do
  expect "$f" "$(field "$f")" 0
done
theirs=$(sed -n 's/.*Volume *: *\([0-9.]*\).*/\1/p' <<< "$report")
if awk -v a="$ours" -v b="$theirs" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-4 * a) }'; then
  echo "ok   volume $theirs (taut: $ours)"
else
  echo "FAIL: admesh's volume $theirs, taut's $ours"
  fail=1
fi
rm -rf "$work"
exit $fail
