#!/usr/bin/env python3
"""A grain file (grains.file, docs/scene.md, section 4) from one frame of a run file, for
benchmarking a phase of a run.

    python3 bench/front_snapshot.py RUN.h5 FRAME OUT.csv

Writes the grains' centres, radii, velocities and angular velocities of frame FRAME
(float32 in the run file, so the packing is that frame to about 1e-7 relative) and prints
the `--set` options that continue the run from there: the intruder at its position in
that frame, the rest of the scene as in the run. docs/performance.md, section 4.2, uses frame 80
of the base case run to t = 80 s with a frame a second (the compacted front).
Needs h5py (Debian: python3-h5py). Refuses to overwrite OUT.csv.
"""
import os
import sys


def main(argv):
    if len(argv) != 4:
        sys.exit("usage: front_snapshot.py RUN.h5 FRAME OUT.csv")
    run, frame_text, out = argv[1:]
    try:
        import h5py
    except ImportError:
        sys.exit("front_snapshot.py: needs h5py (apt-get install python3-h5py)")
    if os.path.exists(out):
        sys.exit(f"front_snapshot.py: {out} exists; not overwritten")
    try:
        frame = int(frame_text)
    except ValueError:
        sys.exit(f"front_snapshot.py: FRAME = {frame_text!r} must be a frame index (0, 1, ...)")
    try:
        f = h5py.File(run, "r")
    except OSError as e:
        sys.exit(f"front_snapshot.py: cannot read {run} as a run file: {e}")
    with f:
        needed = ["bodies/kind", "bodies/radius", "frames/position", "frames/velocity", "frames/angular_velocity",
                  "frames/time"]
        missing = [d for d in needed if d not in f]
        if missing:
            sys.exit(f"front_snapshot.py: {run} is not a chainscope run file (no /{', /'.join(missing)})")
        frames = f["frames/position"].shape[0]
        if not 0 <= frame < frames:
            sys.exit(f"front_snapshot.py: FRAME = {frame} is outside the run's frames 0..{frames - 1}")
        kind = f["bodies/kind"][:]
        radius = f["bodies/radius"][:]
        pos = f["frames/position"][frame]
        vel = f["frames/velocity"][frame]
        omega = f["frames/angular_velocity"][frame]
        time = f["frames/time"][frame]
    grains = [k for k in range(len(kind)) if kind[k] == 0]
    intruders = [k for k in range(len(kind)) if kind[k] != 0]
    lines = ["x,y,r,vx,vy,omega\n"]
    for k in grains:
        lines.append(f"{pos[k][0]:.9g},{pos[k][1]:.9g},{radius[k]:.9g},{vel[k][0]:.9g},{vel[k][1]:.9g},{omega[k]:.9g}\n")
    try:
        o = open(out, "x")
    except OSError as e:
        sys.exit(f"front_snapshot.py: cannot create {out}: {e.strerror}")
    try:
        with o:
            o.writelines(lines)
    except OSError as e:
        os.remove(out)  # ours, created above: leave no partial file
        sys.exit(f"front_snapshot.py: writing {out} failed ({e.strerror}); nothing written")
    print(f"{len(grains)} grains of frame {frame} (t = {time:.6g} s) written to {out}")
    sets = [f"--set grains.file={os.path.abspath(out)}"]
    if intruders:
        x, y = pos[intruders[0]]
        sets.append(f"--set 'intruder.start=[{x:.6g},{y:.6g}]'")
    print("continue with: chainscope simulate SCENE " + " ".join(sets) + " --set run.duration=0.5")


if __name__ == "__main__":
    main(sys.argv)
