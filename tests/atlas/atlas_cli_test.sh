#!/usr/bin/env bash
# End-to-end test of `taut atlas` (issue 8): 20 minimal stick knots and one malformed file,
#  1. with a local pool (--jobs 2): 20 rows whose type is preserved, the bad file's row refused
#     with its FILE:LINE message, exit code 2;
#  2. the same under `mpirun -np 3 ... --mpi`: identical rows up to the timing column;
#  3. kill -9 in the middle of a longer atlas, then the same command again: it completes, with
#     exactly one row per input;
#  4. --summary --against the published table.
#   atlas_cli_test.sh TAUT SHARED_DIR WORKDIR PUBLISHED_CSV
set -uo pipefail
taut=$1
sticks=${TAUT_SHARED:-$2}/data/stick_knots_mit/mseq_knots_le10
work=$3
published=$4
if [ ! -d "$sticks" ]; then
  echo "SKIP: $sticks is absent (set TAUT_SHARED to the shared folder)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work/in"
for k in 3_1 4_1 5_1 5_2 6_1 6_2 6_3 7_1 7_2 7_3 7_4 7_5 7_6 7_7 8_1 8_2 8_3 8_4 8_5 8_6; do
  cp "$sticks/$k.txt" "$work/in/"
done
printf '0 0 0\n1 0 zero\n0 1 0\n' > "$work/in/bad.txt"
fail=0
check() { if eval "$2"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
rows() { "$taut" atlas --db "$1" --summary --format csv | tail -n +2 | grep -v '^[0-9]* runs'; }
# The columns that must agree between runs: all but CPU seconds (8th).
stable() { rows "$1" | cut -d, -f1-7,9- | sort; }

"$taut" atlas "$work/in" --db "$work/local.sqlite" --jobs 2 --max-steps-per-run 300 --coarsen 1 --resolution 0 > "$work/local.out" 2>&1
code=$?
cat "$work/local.out"
check "local pool exits 2 (one input refused)" "[ $code -eq 2 ]"
check "21 rows" "[ \$(rows $work/local.sqlite | wc -l) -eq 21 ]"
check "20 rows with the type preserved" "[ \$(rows $work/local.sqlite | grep -c ',yes$') -eq 20 ]"
check "the bad file's row names FILE:LINE" "rows $work/local.sqlite | grep -q 'bad.txt:2'"

if command -v mpirun > /dev/null; then
  # (LeakSanitizer, in an ASan build, reports OpenMPI's own allocations at exit.)
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0} OMPI_MCA_rmaps_base_oversubscribe=1 mpirun --allow-run-as-root --oversubscribe -np 3 \
    "$taut" atlas "$work/in" --db "$work/mpi.sqlite" --mpi --max-steps-per-run 300 --coarsen 1 --resolution 0 > "$work/mpi.out" 2>&1
  tail -3 "$work/mpi.out"
  check "mpirun -np 3 gives the same rows" "diff <(stable $work/local.sqlite) <(stable $work/mpi.sqlite)"
else
  echo "FAIL mpirun is not installed (scripts/install-deps.sh installs openmpi-bin)"
  fail=1
fi

# kill -9 mid-atlas: runs of 1500 steps (checkpoints every 1000), killed after some rows. The runs
# are one stage each (--coarsen 1 --resolution 0): this tests the atlas, not the strategy.
"$taut" atlas "$work/in" --db "$work/killed.sqlite" --jobs 2 --max-steps-per-run 1500 --coarsen 1 --resolution 0 > "$work/killed1.out" 2>&1 &
pid=$!
for _ in $(seq 1 100); do
  sleep 0.2
  [ "$(grep -c 'steps' "$work/killed1.out")" -ge 3 ] && break
done
kill -9 $pid
wait $pid 2> /dev/null
before=$(rows "$work/killed.sqlite" | wc -l)
echo "killed with $before rows written"
"$taut" atlas "$work/in" --db "$work/killed.sqlite" --jobs 2 --max-steps-per-run 1500 --coarsen 1 --resolution 0 > "$work/killed2.out" 2>&1
head -1 "$work/killed2.out"
check "rows survived the kill" "[ $before -ge 1 ] && [ $before -lt 21 ]"
check "the re-run skipped them" "grep -q \"$before done earlier\" $work/killed2.out"
check "completed with one row per input" "[ \$(rows $work/killed.sqlite | wc -l) -eq 21 ] && [ \$(rows $work/killed.sqlite | cut -d, -f1 | sort -u | wc -l) -eq 21 ]"

"$taut" atlas --db "$work/local.sqlite" --summary --against "$published" > "$work/summary.txt"
tail -1 "$work/summary.txt"
check "the summary compares 19 knots with the published table" "grep -q '19 compared with the published table' $work/summary.txt"
# A stick polygon that meets itself fails its row and the atlas goes on; a re-run with other
# settings makes rows of its own from runs of its own (not the old results from shared folders).
mkdir -p "$work/in2"
cp "$sticks/3_1.txt" "$work/in2/"
printf '0 0 0\n1 1 0\n1 0 0\n0 1 0\n' > "$work/in2/bowtie.txt"
"$taut" atlas "$work/in2" --db "$work/two.sqlite" --max-steps-per-run 100 --coarsen 1 --resolution 0 > "$work/two1.out" 2>&1
code=$?
check "a self-intersecting stick is refused in its row, exit 2" "[ $code -eq 2 ] && grep -q 'bowtie.*refused' $work/two1.out"
check "and the other input is tightened" "grep -q '^3_1 ' $work/two1.out && ! grep -q '^3_1 .*\(failed\|refused\)' $work/two1.out"
"$taut" atlas "$work/in2" --db "$work/two.sqlite" --max-steps-per-run 200 --coarsen 1 --resolution 0 > "$work/two2.out" 2>&1
steps1=$(grep '^3_1 ' "$work/two1.out" | grep -o '[0-9]* steps')
steps2=$(grep '^3_1 ' "$work/two2.out" | grep -o '[0-9]* steps')
check "other settings, other runs ($steps1, then $steps2)" "[ \"$steps1\" = '100 steps' ] && [ \"$steps2\" = '200 steps' ]"

"$taut" atlas --db "$work/none.sqlite" --summary 2> /dev/null
code=$?
check "a missing database is exit 2" "[ $code -eq 2 ]"
check "and is not created" "[ ! -e $work/none.sqlite ]"
exit $fail
