#!/usr/bin/env python3
"""Where the bow is in each Bandai dataset-1 bow take (docs/TRAINING.md, "Session 20").

The head's height above the hips, by forward kinematics over the chain Root-Hips-Spine-Chest-Neck-
Head (every joint of these files has 6 channels: position, then Z X Y rotation in degrees); the bow
is the frames where the head drops by more than 30 % of the take's deepest drop. Plain Python:
no numpy on the project's machines.

usage: scripts/bow-timing.py [GLOB]   (default: ../shared/data/bandai/ds1/data/dataset-1_bow_*.bvh)
"""
import glob
import math
import os
import sys


def rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "X":
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == "Y":
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def frames(path):
    lines = open(path).read().split("\n")
    start = next(k for k, l in enumerate(lines) if l.strip().startswith("Frames:"))
    return [list(map(float, l.split())) for l in lines[start + 2:] if l.strip()]


def head_above_hips(row):
    r, p, hips = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0.0, 0.0, 0.0], None
    for j in range(6):  # Root, Hips, Spine, Chest, Neck, Head
        c = row[6 * j:6 * j + 6]
        p = [a + b for a, b in zip(p, apply(r, c[0:3]))]
        if j == 1:
            hips = p[:]
        r = matmul(r, matmul(rotation("Z", c[3]), matmul(rotation("X", c[4]), rotation("Y", c[5]))))
    return p[1] - hips[1]  # Y up, centimetres


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    pattern = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        here, "..", "..", "shared", "data", "bandai", "ds1", "data", "dataset-1_bow_*.bvh")
    paths = sorted(glob.glob(pattern))
    if not paths:
        sys.exit(f"bow-timing.py: error: no file matches {pattern}")
    for path in paths:
        height = [head_above_hips(row) for row in frames(path)]
        drop = [max(height) - h for h in height]
        deepest = max(drop)
        bowed = [t for t, d in enumerate(drop) if d > 0.3 * deepest]
        name = os.path.basename(path).replace("dataset-1_", "").replace("_001.bvh", "")
        print(f"{name:24s} frames {len(height):4d}  bow {bowed[0]:4d}..{bowed[-1]:4d}  deepest {deepest:5.1f} cm")


if __name__ == "__main__":
    main()
