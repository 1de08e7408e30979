#!/bin/bash
# The whole table of Ashton et al. (379 types: knots <= 10 crossings, links <= 9) by the default
# pipeline, timed: issue 32's benchmark (<= 2.5 h wall on 2 cores at >= 4 vertices per unit).
#   bench/atlas_table.sh [DB] [--import DIR]   (default DB: atlas-table.sqlite; resumable)
# Prints the wall time of this invocation, the rows' CPU time, the resolution reached, and the
# comparison with the reference table. Run one at a time: two side by side slow each other.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
taut=${TAUT:-$here/build/bin/taut}
db=${1:-atlas-table.sqlite}
shared=${TAUT_SHARED:-$here/../shared}
reference=$shared/data/reference_values/ashton2011_ropelength.csv
[ -f "$reference" ] || { echo "SKIP: no reference table at $reference"; exit 77; }
if [ "${2:-}" = "--import" ]; then "$taut" atlas --db "$db" --import "$3"; fi
start=$(date +%s)
TAUT_SHARED=$shared "$taut" atlas --table 'knots<=10,links<=9' --db "$db" --jobs "${JOBS:-2}"
end=$(date +%s)
echo "wall: $(( (end - start) / 60 )) min for this invocation ($(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2))"
sqlite3 "$db" "SELECT COUNT(*) || ' rows, ' || ROUND(SUM(cpu_seconds) / 3600.0, 2) || ' CPU h (' || ROUND(AVG(cpu_seconds), 1) ||
  ' s mean), ' || SUM(type_preserved) || ' types kept, least vertices per unit ' || ROUND(MIN(vertices / rop_p), 3) ||
  ', ' || SUM(termination = 'converged') || ' converged' FROM runs WHERE error = ''"
"$taut" atlas --db "$db" --summary --against "$reference" | tail -1
