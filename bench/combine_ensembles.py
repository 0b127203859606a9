#!/usr/bin/env python3
"""Combines the run tables of several `chainscope bench --seeds N --first-seed K` runs
(disjoint seed ranges, e.g. one per core) into one paired ensemble summary: the same
statistics and bars as the summary bench prints (apps/bench_command.cpp), over every seed.

    python3 bench/combine_ensembles.py bench/results/cpp-2core-ensemble-a.csv bench/results/cpp-2core-ensemble-b.csv

A seed must appear once, with its reference and its "all skips" row; anything else is an
error (exit 1) naming the file and the seed.
"""
import csv
import math
import sys

OBSERVABLES = [("drag", "drag_mean"), ("z", "z_mean"), ("rho", "rho_mean"),
               ("length_over_dg", "length_over_dg"), ("breaks", "breaks")]


def mean_and_stderr(values):
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan")
    var = sum((x - mean) ** 2 for x in values) / (n - 1)
    return mean, math.sqrt(var / n)


def main(paths):
    if not paths:
        sys.exit("usage: combine_ensembles.py ENSEMBLE.csv ...")
    pairs = {}  # seed -> {"reference": row, "skips": row}
    for path in paths:
        try:
            f = open(path, newline="")
        except OSError as e:
            sys.exit(f"{path}: cannot read ({e.strerror})")
        with f:
            reader = csv.DictReader(f)
            missing = [c for c in ["variant", "seed"] + [c for _, c in OBSERVABLES] if c not in (reader.fieldnames or [])]
            if missing:
                sys.exit(f"{path}: not a bench ensemble table (no column {', '.join(missing)})")
            for row in reader:
                side = "reference" if row["variant"].startswith("reference") else \
                       "skips" if row["variant"].startswith("all skips") else None
                if side is None:
                    sys.exit(f"{path}: variant '{row['variant']}' is neither a reference nor 'all skips' row")
                seed = int(row["seed"])
                slot = pairs.setdefault(seed, {})
                if side in slot:
                    sys.exit(f"{path}: seed {seed} has a second {side} row (seed ranges must be disjoint)")
                slot[side] = row
    unpaired = [s for s, p in pairs.items() if len(p) != 2]
    if unpaired:
        sys.exit(f"seeds without both a reference and an 'all skips' row: {sorted(unpaired)}")
    seeds = sorted(pairs)
    print(f"ensemble of {len(seeds)} seeds ({seeds[0]}..{seeds[-1]}), paired (all skips - reference, same packing):")
    print(f"{'observable':<15} {'reference':>11} {'se':>9} {'all skips':>11} {'se':>9} {'difference':>11} {'se':>9} "
          f"{'higher in':>9} {'bar':>9} {'within':>6}")
    for name, column in OBSERVABLES:
        ref = [float(pairs[s]["reference"][column]) for s in seeds]
        var = [float(pairs[s]["skips"][column]) for s in seeds]
        diff = [v - r for r, v in zip(ref, var)]
        rm, rse = mean_and_stderr(ref)
        vm, vse = mean_and_stderr(var)
        dm, dse = mean_and_stderr(diff)
        bar = max(0.02 * abs(rm), rse) if name == "drag" else 0.01 if name in ("z", "rho") else float("nan")
        within = "-" if math.isnan(bar) else ("yes" if abs(dm) < bar else "NO")
        higher = sum(1 for d in diff if d > 0)
        print(f"{name:<15} {rm:>11.5g} {rse:>9.3g} {vm:>11.5g} {vse:>9.3g} {dm:>+11.4g} {dse:>9.3g} "
              f"{higher:>4} of {len(seeds):<2} {bar:>9.3g} {within:>6}")


if __name__ == "__main__":
    main(sys.argv[1:])
