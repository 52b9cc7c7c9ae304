#!/usr/bin/env python3
"""PyTorch CPU peer for the geometry benchmarks, in one run: times the reference pipeline
(tests/parity/reference_geometry.py, float32, precomputed like the reference's MeshTemplate) and
our geometry_bench on the same templates, and prints the ratios.

Usage: bench/geometry_torch_peer.py BUILD_DIR      (Debian's python3 with python3-torch)
"""
import json
import os
import subprocess
import sys
import tempfile
import timeit

import numpy as np
import torch

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "parity"))
import reference_geometry as ref  # noqa: E402

build = sys.argv[1]
torch.set_num_threads(1)


def best_microseconds(function, repeats=7):
    number = 200
    return min(timeit.repeat(function, number=number, repeat=repeats)) / number * 1e6


ours = json.loads(subprocess.run(
    [f"{build}/bench/geometry_bench", "--benchmark_format=json",
     "--benchmark_filter=DecodeMeshMap.*Precomputed"], check=True, capture_output=True, text=True).stdout)
ours_us = {b["name"]: b["real_time"] for b in ours["benchmarks"]}

with tempfile.TemporaryDirectory() as folder:
    subprocess.run([f"{build}/tests/geometry_parity_dump", folder], check=True)
    print(f"{'template':10} {'pass':28} {'PyTorch 1 thread':>17} {'meshinv':>10} {'speed-up':>9}")
    for rings in (16, 31):
        def load(name):
            return torch.from_numpy(np.load(f"{folder}/template{rings}_{name}.npy"))
        template = ref.ReferenceTemplate(load("vertices"), load("faces").long(), load("face_uvs").long(),
                                         load("uvs"), rings)
        mesh_map = load("mesh_map")
        with torch.no_grad():
            forward = best_microseconds(lambda: template.vertices(mesh_map))
        upstream = torch.randn_like(template.v0)
        leaf = mesh_map.clone().requires_grad_(True)

        def forward_backward():
            (template.vertices(leaf) * upstream).sum().backward()
        both = best_microseconds(forward_backward)
        ours_forward = ours_us[f"BM_DecodeMeshMap_Precomputed/{rings}"]
        ours_both = ours_forward + ours_us[f"BM_DecodeMeshMapAdjoint_Precomputed/{rings}"]
        for name, theirs, mine in (("mesh map -> vertices", forward, ours_forward),
                                   ("forward + backward", both, ours_both)):
            print(f"{rings:>2} rings   {name:28} {theirs:14.1f} us {mine:7.1f} us {theirs / mine:8.1f}x")
