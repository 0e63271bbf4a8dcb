#!/usr/bin/env python3
"""A model folder with a training checkpoint's live weights instead of their moving average
(docs/TRAINING.md, "Session 23").

`pcmdm train --ema D` saves the moving average as the run's model; the live weights are only in the
checkpoints (`denoiser.*`, `text.*`, beside `ema.*` and the optimiser's moments). This copies the
tensors the model file has (same names, dtypes and shapes) from the checkpoint, writes them as a
safetensors model with the checksum `pcmdm` verifies (CRC-32 over each name and its bytes, in name
order; src/train/checkpoint_integrity.cpp), and copies model.json, so that `pcmdm eval --model OUT`
samples from the live weights. Plain Python: no numpy or safetensors package on the project's
machines.

usage: scripts/raw-weights.py CHECKPOINT MODEL_DIR OUT_DIR
  CHECKPOINT  a run's checkpoint-NNNNNNNN.safetensors
  MODEL_DIR   the same run's folder (its model.json and model.safetensors give the layout)
  OUT_DIR     the new model folder (created; files written to a temporary name, then renamed)
"""
import json
import os
import struct
import sys
import zlib


def fail(message):
    sys.exit("raw-weights.py: error: " + message)


def read_safetensors(path):
    try:
        blob = open(path, "rb").read()
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")
    if len(blob) < 8:
        fail(f"{path}: not a safetensors file (shorter than its 8-byte header size)")
    n = struct.unpack("<Q", blob[:8])[0]
    if 8 + n > len(blob):
        fail(f"{path}: header size {n} runs past the end of the file")
    try:
        header = json.loads(blob[8:8 + n])
    except ValueError:
        fail(f"{path}: header is not JSON")
    tensors = {}
    for name, t in header.items():
        if name == "__metadata__":
            continue
        begin, end = t["data_offsets"]
        if not 0 <= begin <= end <= len(blob) - 8 - n:
            fail(f"{path}: tensor '{name}' lies outside the file")
        tensors[name] = (t["dtype"], t["shape"], blob[8 + n + begin:8 + n + end])
    return header.get("__metadata__", {}), tensors


def write_atomically(path, data):
    tmp = path + ".tmp"
    try:
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        fail(f"cannot write {path}: {e.strerror}")


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__.split("\n\n")[-1].rstrip())
    checkpoint, model_dir, out_dir = sys.argv[1:]
    _, live = read_safetensors(checkpoint)
    model_meta, model = read_safetensors(os.path.join(model_dir, "model.safetensors"))
    for name, (dtype, shape, _) in model.items():
        if name not in live:
            fail(f"{checkpoint} has no tensor '{name}' (is it this run's checkpoint?)")
        if live[name][:2] != (dtype, shape):
            fail(f"'{name}' is {live[name][0]} {live[name][1]} in the checkpoint, {dtype} {shape} in the model")

    header, body, crc = {}, bytearray(), 0
    for name in sorted(model):  # the byte order of std::map<std::string, ...>, as pcmdm writes
        dtype, shape, data = live[name]
        crc = zlib.crc32(data, zlib.crc32(name.encode(), crc))
        header[name] = {"dtype": dtype, "shape": shape, "data_offsets": [len(body), len(body) + len(data)]}
        body += data
    header["__metadata__"] = dict(model_meta, **{"pcmdm.crc32": str(crc)})
    encoded = json.dumps(header, separators=(",", ":")).encode()
    encoded += b" " * (-len(encoded) % 8)

    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        fail(f"cannot create {out_dir}: {e.strerror}")
    write_atomically(os.path.join(out_dir, "model.safetensors"), struct.pack("<Q", len(encoded)) + encoded + body)
    try:
        card = open(os.path.join(model_dir, "model.json"), "rb").read()
    except OSError as e:
        fail(f"cannot read {os.path.join(model_dir, 'model.json')}: {e.strerror}")
    write_atomically(os.path.join(out_dir, "model.json"), card)
    print(f"wrote {out_dir}: {len(model)} tensors, the live weights of {checkpoint}")


if __name__ == "__main__":
    main()
