#!/usr/bin/env python3
"""Per-joint sweep of a motion: each joint's RMS distance (m) from its own mean position relative to
the root, over the first --frames frames at 30 fps, averaged over the inputs. It is `pcmdm eval`'s
body motion (docs/EVALUATION.md) before the mean over joints, so it shows *which* joints move.

Inputs: joints.npy files written by `pcmdm generate` (T x J x 3, metres, Y up; names from --model's
model.json) or BVH files (forward kinematics here; --bvh-unit converts to metres, Bandai: 0.01).
Standard library only (no numpy on the development machines). Its BVH reader is a second, minimal
one beside src/io/bvh.h (which `pcmdm` uses): an analysis aid, not a path any command depends on.

  scripts/joint-sweep.py --model models/default runs/bow-0/joints.npy runs/bow-1/joints.npy
  scripts/joint-sweep.py ../shared/data/bandai/ds1/data/dataset-1_bow_*_00[1-2].bvh
"""
import argparse
import ast
import array
import json
import math
import sys


def load_npy(path):
    b = open(path, "rb").read()
    if b[:6] != b"\x93NUMPY":
        sys.exit(f"{path}: not a .npy file")
    header_len = int.from_bytes(b[8:10], "little")
    h = ast.literal_eval(b[10:10 + header_len].decode())
    if h["descr"] not in ("<f4", "<f8") or len(h["shape"]) != 3 or h["shape"][2] != 3:
        sys.exit(f"{path}: expected a T x J x 3 float array, got {h['descr']} {h['shape']}")
    a = array.array("f" if h["descr"] == "<f4" else "d")
    a.frombytes(b[10 + header_len:])
    t, j, _ = h["shape"]
    return [[[a[(f * j + k) * 3 + d] for d in range(3)] for k in range(j)] for f in range(t)]


def rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return {"X": [[1, 0, 0], [0, c, -s], [0, s, c]],
            "Y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
            "Z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def load_bvh(path, unit):
    """Joint positions per frame (end sites left out), resampled to 30 fps, and the joint names."""
    tokens = open(path).read().split()
    i, joints, stack = 0, [], []
    while tokens[i] != "MOTION":
        t = tokens[i]
        if t in ("ROOT", "JOINT", "End"):
            joints.append({"name": tokens[i + 1], "parent": stack[-1] if stack else -1, "end": t == "End",
                           "channels": []})
            i += 2
        elif t == "{":
            stack.append(len(joints) - 1)
            i += 1
        elif t == "}":
            stack.pop()
            i += 1
        elif t == "OFFSET":
            joints[-1]["offset"] = [float(x) for x in tokens[i + 1:i + 4]]
            i += 4
        elif t == "CHANNELS":
            n = int(tokens[i + 1])
            joints[-1]["channels"] = tokens[i + 2:i + 2 + n]
            i += 2 + n
        else:
            i += 1
    n_frames, frame_time = int(tokens[i + 2]), float(tokens[i + 5])
    i += 6
    n_channels = sum(len(j["channels"]) for j in joints)
    keep = [k for k, j in enumerate(joints) if not j["end"]]
    step = max(1, round(1 / 30 / frame_time))
    frames = []
    for f in range(n_frames):
        values = [float(x) for x in tokens[i:i + n_channels]]
        i += n_channels
        if f % step:
            continue
        pos, rot, c = {}, {}, 0
        for k, j in enumerate(joints):
            v = values[c:c + len(j["channels"])]
            c += len(j["channels"])
            t, r = list(j["offset"]), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
            for name, x in zip(j["channels"], v):
                if name.endswith("position"):
                    t["XYZ".index(name[0])] = x
                else:
                    r = matmul(r, rotation(name[0], x))
            if j["parent"] < 0:
                pos[k], rot[k] = t, r
            else:
                p = j["parent"]
                pos[k] = [a + b for a, b in zip(pos[p], apply(rot[p], t))]
                rot[k] = matmul(rot[p], r)
        frames.append([[x * unit for x in pos[k]] for k in keep])
    return frames, [joints[k]["name"] for k in keep]


def sweep(frames, root):
    """Each joint's RMS distance from its mean position relative to the root joint."""
    n, out = len(frames), []
    for j in range(len(frames[0])):
        rel = [[f[j][d] - f[root][d] for d in range(3)] for f in frames]
        mean = [sum(r[d] for r in rel) / n for d in range(3)]
        out.append(math.sqrt(sum(sum((r[d] - mean[d]) ** 2 for d in range(3)) for r in rel) / n))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("inputs", nargs="+", help="joints.npy or .bvh files")
    ap.add_argument("--model", help="model folder whose model.json names the joints of joints.npy inputs")
    ap.add_argument("--frames", type=int, default=90, help="frames from the start (30 fps)")
    ap.add_argument("--bvh-unit", type=float, default=0.01, help="metres per BVH unit (Bandai: cm)")
    ap.add_argument("--root", default="Hips", help="the joint the others are measured from")
    a = ap.parse_args()
    names, total = None, None
    for path in a.inputs:
        if path.endswith(".bvh"):
            frames, these = load_bvh(path, a.bvh_unit)
        else:
            if not a.model:
                sys.exit("joints.npy inputs need --model (for the joint names)")
            frames = load_npy(path)
            these = json.load(open(a.model + "/model.json"))["skeleton"]["names"]
        frames = frames[:a.frames]
        if names is not None and these != names:
            sys.exit(f"{path}: another skeleton than the first input's")
        names = these
        if a.root not in names or len(frames) < 2:
            sys.exit(f"{path}: no joint {a.root} or fewer than 2 frames")
        s = sweep(frames, names.index(a.root))
        total = s if total is None else [x + y for x, y in zip(total, s)]
    for name, v in zip(names, total):
        if name != a.root:
            print(f"{name:12s} {v / len(a.inputs):.3f}")


if __name__ == "__main__":
    try:
        main()
    except (OSError, ValueError, IndexError, KeyError, SyntaxError) as e:  # unreadable or malformed input
        sys.exit(f"joint-sweep.py: error: {type(e).__name__}: {e}")
