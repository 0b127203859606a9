#!/usr/bin/python3
"""Time-step convergence of the basal rules on a row of grains pushed by the intruder.

Ten 4 mm grains in a touching row along y = 0 of a 60 x 20 mm cell, pushed from the left by
the intruder at 10 mm/s: each grain is launched out of its rest by the one behind, slides,
and is stopped again, over and over, with no randomness anywhere. For each rule (and each
creep crossing) the script runs the row at a ladder of time steps and prints, at a few
times, the largest difference of any grain's x from the run at the finest step
(docs/validation.md, section 3). Needs h5py (Debian: python3-h5py).

    python3 bench/pushed_row.py [CHAINSCOPE] [-o TABLE.csv] [--speed V] [--reference DT]

--speed runs the intruder at V m/s instead of 0.010, over the same travel: the run's length
and the times of the table scale by 0.010 / V. --reference takes another finest step.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

SCENE = """[cell]
width = 0.060
height = 0.020
[grains]
file = "row.csv"
[intruder]
start = [-0.020, 0.0]
end = [0.0, 0.0]
speed = {speed}
[speed]
sleep = false
[run]
duration = {duration}
frame_interval = {frame_interval}
"""
SPEED = 0.010  # m/s: the intruder speed that TIMES and the run length are given for

VARIANTS = [("coulomb", []), ("creep, step", ["basal.creep_crossing=step"]),
            ("creep, path", ["basal.creep_crossing=path"])]
RULE = {"coulomb": "coulomb", "creep, step": "creep", "creep, path": "creep"}
REFERENCE_DT = "4e-7"
LADDER = ["8e-7", "1.6e-6", "3.2e-6", "6.4e-6", "1.28e-5", "auto"]
TIMES = [0.005, 0.010, 0.015, 0.019, 0.030, 0.045]


def run(binary, work, variant, dt, times=TIMES):
    out = os.path.join(work, f"{variant.replace(', ', '-')}-{dt}.h5")
    sets = [f"basal.rule={RULE[variant]}", f"run.dt={dt}"] + dict(VARIANTS)[variant]
    cmd = [binary, "simulate", os.path.join(work, "row.toml"), "-o", out]
    for s in sets:
        cmd += ["--set", s]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"pushed_row.py: {' '.join(cmd)} failed (exit {done.returncode}):\n{done.stderr}")
    with h5py.File(out, "r") as f:
        t = f["frames/time"][:]
        x = f["frames/position"][:, :10, 0]
    return np.array([[np.interp(tt, t, x[:, g]) for g in range(10)] for tt in times])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("chainscope", nargs="?", default="build/release/chainscope")
    parser.add_argument("-o", "--output", help="CSV of the table (a new file)")
    parser.add_argument("--speed", type=float, default=SPEED, help="the intruder's speed, m/s (default 0.010)")
    parser.add_argument("--reference", default=REFERENCE_DT, help="the finest time step, s (default 4e-7)")
    args = parser.parse_args()
    if not args.speed > 0:
        sys.exit(f"pushed_row.py: --speed {args.speed}: give a speed above 0 m/s")
    scale = SPEED / args.speed
    times = [t * scale for t in TIMES]
    if not os.access(args.chainscope, os.X_OK):
        sys.exit(f"pushed_row.py: no chainscope binary at {args.chainscope} (build it, or name it)")
    if args.output and os.path.exists(args.output):
        sys.exit(f"pushed_row.py: -o {args.output}: exists; give a new file name")
    if args.output and not os.path.isdir(os.path.dirname(os.path.abspath(args.output))):
        sys.exit(f"pushed_row.py: -o {args.output}: no such folder")
    rows = []
    with tempfile.TemporaryDirectory() as work:
        with open(os.path.join(work, "row.toml"), "w") as f:
            f.write(SCENE.format(speed=args.speed, duration=0.05 * scale, frame_interval=0.0001 * scale))
        with open(os.path.join(work, "row.csv"), "w") as f:
            f.write("x,y,r\n")
            for k in range(10):
                f.write(f"{-0.010 + 0.004 * k:.6f},0.0,0.002\n")
        for variant, _ in VARIANTS:
            ref = run(args.chainscope, work, variant, args.reference, times)
            for dt in LADDER:
                x = run(args.chainscope, work, variant, dt, times)
                rows.append([variant, dt] + [float(np.abs(x[i] - ref[i]).max()) for i in range(len(times))])
    header = ["variant", "dt"] + [f"dx_um_t{t:g}" for t in times]
    print(f"largest |x - x(dt = {args.reference} s)| of the ten grains, um, at t (s) =")
    print(f"{'variant':12s} {'dt':>8s} " + " ".join(f"{t:>8g}" for t in times))
    for r in rows:
        print(f"{r[0]:12s} {r[1]:>8s} " + " ".join(f"{v * 1e6:8.3f}" for v in r[2:]))
    if args.output:
        with open(args.output, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            for r in rows:
                w.writerow(r[:2] + [f"{v * 1e6:.4f}" for v in r[2:]])


if __name__ == "__main__":
    main()
