#!/usr/bin/env bash
# Where a model walks: for each prompt, 4 s generated with seeds 0-7, the mean root travel in
# metres along x (the body's left at frame 0) and z (forward), and the mean body motion (pcmdm
# eval's measure: each non-root joint's RMS distance from its mean position relative to the root,
# averaged over the joints; 0 is a held pose). docs/TRAINING.md, "Session 11" and "Session 12".
# Usage: [GUIDANCE=s] scripts/lateral-travel.sh MODEL ["prompt" ...]   (default: walk to the left/right,
# walk forward; GUIDANCE is generate's --guidance, default the model's default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:?usage: scripts/lateral-travel.sh MODEL [PROMPT...]}
shift
prompts=("$@")
[ ${#prompts[@]} -gt 0 ] || prompts=("walk to the left" "walk to the right" "walk forward")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for text in "${prompts[@]}"; do
  for seed in 0 1 2 3 4 5 6 7; do
    build/pcmdm generate --model "$model" --prompt "$text:4" --seed "$seed" --guidance "${GUIDANCE:-2}" --out "$out/$seed" --quiet >/dev/null
  done
  # joints.npy is T x J x 3 float32 (little-endian, C order): read with the standard library only.
  python3 - "$text" "$out" <<'PY'
import ast, struct, sys
text, out = sys.argv[1], sys.argv[2]
dx = dz = motion = 0.0
for seed in range(8):
    b = open(f"{out}/{seed}/joints.npy", "rb").read()
    assert b[:6] == b"\x93NUMPY", "not a .npy file"
    size, start = (2, 10) if b[6] == 1 else (4, 12)
    header_len = int.from_bytes(b[8:8 + size], "little")
    header = ast.literal_eval(b[start:start + header_len].decode())
    assert header["descr"] == "<f4" and not header["fortran_order"]
    t, j, _ = header["shape"]
    values = lambda frame: struct.unpack_from("<3f", b, start + header_len + 12 * frame * j)
    first, last = values(0), values(t - 1)
    dx += (last[0] - first[0]) / 8
    dz += (last[2] - first[2]) / 8
    frames = [struct.unpack_from(f"<{3 * j}f", b, start + header_len + 12 * f * j) for f in range(t)]
    sweep = 0.0
    for k in range(1, j):
        rel = [[fr[3 * k + d] - fr[d] for d in range(3)] for fr in frames]
        mean = [sum(r[d] for r in rel) / t for d in range(3)]
        sweep += (sum((r[d] - mean[d]) ** 2 for r in rel for d in range(3)) / t) ** 0.5
    motion += sweep / (j - 1) / 8
print(f"{text:24s} x {dx:+.2f} m  forward {dz:+.2f} m  body motion {motion:.3f} m")
PY
done
