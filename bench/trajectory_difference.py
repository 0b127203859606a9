#!/usr/bin/env python3
"""How far two runs of the same state drift apart: for each stored frame time the RMS and
the largest distance between the same grain in two run files, and the grain that is
farthest off.

    python3 bench/trajectory_difference.py A.h5 B.h5

The runs must hold the same grains; their frames are matched by time (the nearest frame of
B to each frame of A, within half a frame interval), so runs at different time steps
compare. Positions are float32 in the run file: differences below about 1e-8 m are not
resolved. docs/validation.md, section 3, uses it on runs of the front snapshot
(bench/front_snapshot.py) at several time steps. Needs h5py (Debian: python3-h5py).
"""
import sys


def frames(path, h5py):
    try:
        f = h5py.File(path, "r")
        return f["frames/time"][:], f["frames/position"][:].astype(float)
    except (OSError, KeyError) as e:
        sys.exit(f"trajectory_difference.py: {path}: not a run file with frames ({e})")


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: trajectory_difference.py A.h5 B.h5")
    try:
        import h5py
        import numpy as np
    except ImportError:
        sys.exit("trajectory_difference.py: needs h5py and numpy (apt-get install python3-h5py)")
    ta, xa = frames(argv[1], h5py)
    tb, xb = frames(argv[2], h5py)
    if xa.shape[1] != xb.shape[1]:
        sys.exit(f"trajectory_difference.py: {argv[1]} has {xa.shape[1]} bodies, {argv[2]} {xb.shape[1]}: not the same state")
    half = 0.5 * (ta[1] - ta[0]) if len(ta) > 1 else 0.0
    print("time_s,rms_m,max_m,farthest_body")
    for k, t in enumerate(ta):
        j = int(np.argmin(np.abs(tb - t)))
        if abs(tb[j] - t) > half:
            continue
        d = np.sqrt(((xa[k] - xb[j]) ** 2).sum(axis=1))
        far = int(np.argmax(d))
        print(f"{t:.6g},{np.sqrt((d ** 2).mean()):.4g},{d[far]:.4g},{far}")


if __name__ == "__main__":
    main(sys.argv)
