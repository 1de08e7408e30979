#!/usr/bin/python3
"""Relaxes the 249 knot drawings of the KnotInfo subset (issue 31's benchmark).

Each knot is drawn from its DT code (12 vertices per crossing passage) and relaxed by
`taut relax --vertices 12c` (6 per passage; c the crossing number), one process per knot, one
core each (-j jobs side by side). Reports, against Ashton et al.'s Rop_p (the reference CSV):
types kept, the median and worst ratio after relaxing (and drawn), the CPU seconds per knot.
Then Sobolev against L2 on three knots: the energy L2 reaches in N steps and what Sobolev reaches
in N/10.

    bench/relax_table.py [--taut build/bin/taut] [-j 2] [--shared ../shared]
"""
import argparse
import csv
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

LINE = re.compile(r"energy (\S+) -> (\S+) in (\d+) .*Rop_p (\S+) -> (\S+), (\d+) -> (\d+) vertices")


def relax(taut, spec, out, extra):
    """One `taut relax` run: (energy before, after, steps, Rop_p before, after, kept, CPU s)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([taut, "relax", spec, "-o", out, "--force"] + extra, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    m = LINE.search(p.stdout)
    if p.returncode not in (0, 1) or not m:
        raise RuntimeError(f"{spec}: {p.stdout}{p.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    e0, e1, steps, r0, r1 = (float(m.group(i)) for i in range(1, 6))
    return e0, e1, int(steps), r0, r1, "invariants preserved" in p.stdout, cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--taut", default="build/bin/taut")
    ap.add_argument("-j", type=int, default=2)
    ap.add_argument("--shared", default=os.environ.get("TAUT_SHARED", "../shared"))
    ap.add_argument("--relax-args", default="", help="more arguments of taut relax, e.g. '--steps 200'")
    a = ap.parse_args()
    knots = os.path.join(a.shared, "data/knotinfo_subset/knotinfo_le10.csv")
    table_csv = os.path.join(a.shared, "data/reference_values/ashton2011_ropelength.csv")
    if not (os.path.exists(knots) and os.path.exists(table_csv)):
        sys.exit(f"relax_table: the reference data is not in {a.shared} (set TAUT_SHARED)")
    table = {r["type"]: float(r["rop_p"]) for r in csv.DictReader(open(table_csv))}
    rows = [r for r in csv.DictReader(open(knots)) if r["DT Notation"] not in ("?", "")]
    tmp = tempfile.mkdtemp(prefix="relax-table-")

    def one(r):
        dt = "dt:" + r["DT Notation"].strip("[]").replace(";", " ")
        c = int(r["Crossing Number"])
        res = relax(a.taut, dt, os.path.join(tmp, r["Name"] + ".vect"), ["--vertices", str(12 * c)] + a.relax_args.split())
        return r["Name"], res

    # Threads only wait on the child processes; each child is one core.
    with ThreadPoolExecutor(a.j) as pool:
        results = list(pool.map(one, rows))
    ratio = {n: res[4] / table[n] for n, res in results}
    drawn = [res[3] / table[n] for n, res in results]
    kept = sum(res[5] for _, res in results)
    cpu = [res[6] for _, res in results]
    worst = sorted(ratio.items(), key=lambda kv: -kv[1])[:5]
    print(f"{len(results)} knots, {kept} types kept")
    print(f"Rop_p / table: median {statistics.median(ratio.values()):.3f}, worst {worst[0][1]:.3f} "
          f"({', '.join(f'{n} {v:.2f}' for n, v in worst)}), above 2x: {sum(v > 2 for v in ratio.values())}, "
          f"above 4x: {sum(v > 4 for v in ratio.values())}; drawn: median {statistics.median(drawn):.2f}")
    slow = sorted(((res[6], n, res[2]) for n, res in results), reverse=True)[:3]
    print(f"CPU s per knot (drawing, relaxing, both identifications): mean {statistics.mean(cpu):.2f}, "
          f"median {statistics.median(cpu):.2f}, max {max(cpu):.2f} "
          f"({', '.join(f'{n} {t:.2f} s, {k} steps' for t, n, k in slow)})")

    print("Sobolev against L2 (same curve, the energy of taut relax):")
    for name, dt in (("3_1", "4 6 2"), ("7_2", "4 10 14 12 2 8 6"), ("8_17", "6 8 12 14 4 16 2 10")):
        out = os.path.join(tmp, "m.vect")
        l2 = relax(a.taut, "dt:" + dt, out, ["--metric", "l2", "--steps", "1000", "--tolerance", "0"])
        sob = relax(a.taut, "dt:" + dt, out, ["--steps", "100", "--tolerance", "0"])
        print(f"  {name}: L2 {l2[2]} steps E {l2[1]:.6g} ({l2[6]:.2f} CPU s); "
              f"Sobolev {sob[2]} steps E {sob[1]:.6g} ({sob[6]:.2f} CPU s)")


if __name__ == "__main__":
    main()
