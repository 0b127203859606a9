#!/usr/bin/env python3
"""The connected components of the grain-grain contact graph in frames of a run file: how
many grains touch no other grain, and how large the biggest clusters of touching grains
are. Islands of touching grains that sleep and wake together can only sleep where such
clusters are small (docs/performance.md, section 4.2).

    python3 bench/contact_components.py RUN.h5 [FRAME ...]

Without FRAME: ten frames spread over the run. Contacts with walls and the intruder do not
join grains. Needs h5py (Debian: python3-h5py).
"""
import sys


def components(n, edges):
    """Sizes of the components of n vertices joined by the edges (i, j), largest first."""
    parent = list(range(n))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i, j in edges:
        ri, rj = root(i), root(j)
        if ri != rj:
            parent[max(ri, rj)] = min(ri, rj)
    sizes = {}
    for i in range(n):
        r = root(i)
        sizes[r] = sizes.get(r, 0) + 1
    return sorted(sizes.values(), reverse=True)


def main(argv):
    if len(argv) < 2:
        sys.exit("usage: contact_components.py RUN.h5 [FRAME ...]")
    try:
        import h5py
    except ImportError:
        sys.exit("contact_components.py: needs h5py (apt-get install python3-h5py)")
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
        a, b = body_a[s:e], body_b[s:e]
        pairs = [(int(i), int(j)) for i, j in zip(a, b) if 0 <= i < grains and 0 <= j < grains]
        sizes = components(grains, pairs)
        free = sum(1 for x in sizes if x == 1)
        second = sizes[1] if len(sizes) > 1 else 0
        print(f"{k},{times[k]:.6g},{grains},{len(pairs)},{free},{sizes[0]},{second},{sizes[0] / grains:.3f}")


if __name__ == "__main__":
    main(sys.argv)
