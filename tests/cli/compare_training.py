"""Compares two `meshinv train` work folders within float summation-order tolerance: every loss of
log.csv (relative difference) and every tensor of checkpoint.safetensors (weights, EMA,
discriminators, Adam moments: ‖a − b‖ / max(‖a‖, ‖b‖)). Exits 1, naming the worst entry, when they
differ by more; prints the largest differences.

Why a norm and not the largest component: Adam with β1 = 0 steps each weight by about ±lr, the
sign of its gradient, so a component whose gradient is near zero may step the other way after a
rounding difference; the norm weighs such a flip by its share of the tensor, while a real fault
(a gradient from one rank's share alone, unsynchronised batch statistics) moves whole tensors.

Left out, with their Adam moments: biases whose exact gradient is 0, so that what either run
computes for them is rounding noise, which Adam (β1 = 0) normalises into steps of up to ±lr:
- the PatchGAN's layer 1–3 biases: an InstanceNorm follows each of those layers and removes them;
- the UV discriminators' output biases while every output lies in (−1, 1), as early in training:
  their gradient is the sum of the hinge gradients over all cells, −1 for the real half plus +1
  for the fake half.
Adam keeps one moment per parameter in the order weight, bias per layer (the UV discriminators:
the texture D's 5 layers, then the mesh D's 4, as the small configuration has them).
Usage: compare_training.py WORK_A WORK_B [loss tolerance, default 1e-4] [tensor tolerance, 1e-2]"""
import csv
import json
import struct
import sys

import numpy as np


def read_safetensors(path):
    data = open(path, "rb").read()
    length = struct.unpack("<Q", data[:8])[0]
    header = json.loads(data[8:8 + length])
    metadata = header.pop("__metadata__", {})
    tensors = {}
    for name, entry in header.items():
        begin, end = entry["data_offsets"]
        tensors[name] = np.frombuffer(data[8 + length + begin:8 + length + end], dtype="<f4")
    return metadata, tensors


NOISE_DRIVEN_BIASES = {  # bias → its Adam moments' index
    **{f"patch/patch_d.conv{k}.bias": ("patch", 2 * k + 1) for k in (1, 2, 3)},
    "uv/texture_d.output.bias": ("uv", 9),
    "uv/mesh_d.output.bias": ("uv", 17),
}


def noise_driven(tensors):
    names = set()
    for bias, (network, index) in NOISE_DRIVEN_BIASES.items():
        for moment in ("first", "second"):
            name = f"adam_{network}/{moment}/{index}"
            if tensors[name].size != tensors[bias].size:
                sys.exit(f"{name} is not the moment of {bias}: another layer count?")
            names.add(name)
        names.add(bias)
    return names


def main():
    work_a, work_b = sys.argv[1], sys.argv[2]
    loss_tolerance = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-4
    tensor_tolerance = float(sys.argv[4]) if len(sys.argv) > 4 else 1e-2
    rows_a = list(csv.reader(open(f"{work_a}/log.csv")))
    rows_b = list(csv.reader(open(f"{work_b}/log.csv")))
    if len(rows_a) != len(rows_b) or rows_a[0] != rows_b[0]:
        sys.exit(f"the logs differ in length or header: {len(rows_a)} vs {len(rows_b)} lines")
    worst_loss = 0.0
    for a, b in zip(rows_a[1:], rows_b[1:]):
        if a[:2] != b[:2]:
            sys.exit(f"log lines differ in iteration or step kind: {a[:2]} vs {b[:2]}")
        for x, y in zip(map(float, a[2:]), map(float, b[2:])):
            worst_loss = max(worst_loss, abs(x - y) / max(abs(x), abs(y), 1e-3))
    meta_a, tensors_a = read_safetensors(f"{work_a}/checkpoint.safetensors")
    meta_b, tensors_b = read_safetensors(f"{work_b}/checkpoint.safetensors")
    if meta_a["iteration"] != meta_b["iteration"] or tensors_a.keys() != tensors_b.keys():
        sys.exit("the checkpoints hold other iterations or tensors")
    worst_tensor, worst_name = 0.0, ""
    left_out = noise_driven(tensors_a)
    for name, a in tensors_a.items():
        if name in left_out:
            continue
        b = tensors_b[name]
        a, b = a.astype(np.float64), b.astype(np.float64)
        scale = max(float(np.linalg.norm(a)), float(np.linalg.norm(b)), 1e-12)
        difference = float(np.linalg.norm(a - b)) / scale
        if difference > worst_tensor:
            worst_tensor, worst_name = difference, name
    print(f"largest relative differences: loss {worst_loss:.3g}, tensor {worst_tensor:.3g} "
          f"({worst_name}), over {len(rows_a) - 1} iterations and {len(tensors_a)} tensors")
    if worst_loss > loss_tolerance or worst_tensor > tensor_tolerance:
        sys.exit(f"beyond the tolerances: losses {loss_tolerance}, tensors {tensor_tolerance}")


main()
