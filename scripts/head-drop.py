#!/usr/bin/env python3
"""How far the head drops in each segment of a `pcmdm generate` output (docs/TRAINING.md, "Session 21").

Reads OUT/joints.npy (frames x joints x 3, float32, metres, Y up) and OUT/segments.json, and prints
per segment the head's height above the hips at its first frame, its lowest and at its last frame:
a bow drops and comes back; a held lean drops and stays. The joints "Head" and "Hips" are found by
name in segments.json's joint_names (Bandai's skeleton). Plain Python: no numpy on the project's
machines.

After the outputs, one summary line per prompt over all of them (docs/TRAINING.md, "Session 24"):
how many of its segments bend (the head comes 0.07 m or more below its height at the stream's
first frame, where the body stands) and how many of those are back up at the segment's end
(within 0.05 m of that height): a bow bends and comes back up, a held lean bends only.

usage: scripts/head-drop.py OUT [OUT...]
"""
import ast
import json
import os
import struct
import sys


def load_npy(path):
    if not os.path.isfile(path):
        sys.exit(f"{path}: no such file (write it with pcmdm generate --out)")
    data = open(path, "rb").read()
    if data[:6] != b"\x93NUMPY":
        sys.exit(f"{path}: not an .npy file")
    header_len = struct.unpack("<H", data[8:10])[0]
    header = ast.literal_eval(data[10:10 + header_len].decode())
    if header["descr"] != "<f4" or header["fortran_order"] or len(header["shape"]) != 3:
        sys.exit(f"{path}: expected a C-order float32 array of frames x joints x 3")
    frames, joints, _ = header["shape"]
    values = struct.unpack(f"<{frames * joints * 3}f", data[10 + header_len:10 + header_len + 12 * frames * joints])
    return frames, joints, values


BEND_M, BACK_UP_M = 0.07, 0.05
summary = {}
for out in sys.argv[1:] or sys.exit(__doc__):
    frames, joints, v = load_npy(out + "/joints.npy")
    if not os.path.isfile(out + "/segments.json"):
        sys.exit(f"{out}/segments.json: no such file (write it with pcmdm generate --out)")
    meta = json.load(open(out + "/segments.json"))
    names = meta.get("joint_names", [])
    if "Head" not in names or "Hips" not in names:
        sys.exit(f"{out}/segments.json: no Head and Hips in joint_names")
    HIPS, HEAD = names.index("Hips"), names.index("Head")
    segments = meta["segments"]
    height = [v[(t * joints + HEAD) * 3 + 1] - v[(t * joints + HIPS) * 3 + 1] for t in range(frames)]
    print(out)
    standing = height[0]
    for s in segments:
        first, n = s["first_frame"], s["n_frames"]
        part = height[first:first + n]
        low = min(range(n), key=lambda t: part[t])
        print(f"  {s['text']:24s} head above hips: first {part[0]:.2f} m, lowest {part[low]:.2f} "
              f"(frame {low}), last {part[-1]:.2f}")
        bends = part[low] <= standing - BEND_M
        back_up = bends and part[-1] >= standing - BACK_UP_M
        tally = summary.setdefault(s["text"], [0, 0, 0])
        tally[0] += 1
        tally[1] += bends
        tally[2] += back_up

for text, (n, bends, back_up) in summary.items():
    print(f"{text}: bends in {bends} of {n}, of those back up by the segment's end: {back_up}")
