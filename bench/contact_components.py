#!/usr/bin/env python3
"""The connected components of the grain-grain contact graph in frames of a run file: how
many grains touch no other grain, and how large the biggest clusters of touching grains
are. Islands of touching grains that sleep and wake together can only sleep where such
clusters are small (docs/performance.md, section 4.2).

    python3 bench/contact_components.py RUN.h5 [FRAME ...]

Without FRAME: ten frames spread over the run. Contacts with walls and the intruder do not
join grains. Needs h5py and SciPy (Debian: python3-h5py python3-scipy).
"""
import sys

try:
    import h5py
    import numpy as np
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
except ImportError as e:
    sys.exit(f"contact_components.py: needs h5py, NumPy and SciPy (apt-get install python3-h5py python3-scipy): {e}")


def components(n, a, b):
    """Sizes of the components of n vertices joined by the edges (a[k], b[k]), largest first."""
    graph = coo_matrix((np.ones(len(a), dtype=np.int8), (a, b)), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    return sorted(np.bincount(label).tolist(), reverse=True)


def main(argv):
    if len(argv) < 2:
        sys.exit("usage: contact_components.py RUN.h5 [FRAME ...]")
    try:
        f = h5py.File(argv[1], "r")
        offset = f["frames/contact_offset"][:]
        times = f["frames/time"][:]
        kind = f["bodies/kind"][:]
        body_a, body_b = f["contacts/body_a"], f["contacts/body_b"]
    except (OSError, KeyError) as e:
        sys.exit(f"contact_components.py: {argv[1]}: not a run file with frames and contacts ({e})")
    grains = int((kind == 0).sum())
    frames = len(times)
    try:
        wanted = [int(x) for x in argv[2:]] or sorted({round(k * (frames - 1) / 9) for k in range(10)})
    except ValueError:
        sys.exit(f"contact_components.py: FRAME must be whole numbers, got {' '.join(argv[2:])}")
    for k in wanted:
        if not 0 <= k < frames:
            sys.exit(f"contact_components.py: frame {k} is not in the run (0 .. {frames - 1})")
    print("frame,time_s,grains,grain_contacts,free_grains,largest,second,in_largest")
    for k in wanted:
        s, e = int(offset[k]), int(offset[k + 1])
        a, b = body_a[s:e].astype(np.int64), body_b[s:e].astype(np.int64)
        between_grains = (a >= 0) & (a < grains) & (b >= 0) & (b < grains)
        a, b = a[between_grains], b[between_grains]
        sizes = components(grains, a, b)
        free = sum(1 for x in sizes if x == 1)
        second = sizes[1] if len(sizes) > 1 else 0
        print(f"{k},{times[k]:.6g},{grains},{len(a)},{free},{sizes[0]},{second},{sizes[0] / grains:.3f}")


if __name__ == "__main__":
    main(sys.argv)
