#!/usr/bin/env python3
"""PyTorch CPU peer for the pixel-level Chamfer texture loss, in one run: times the reference's
formulation (tests/parity/reference_losses.py: full float64 distance matrices for colours and
positions, the spatial weight, min over the target, mean; then autograd's backward to the
predicted colours) on 8192 x 8192 points, and our loss_bench on the same problem, and prints
the ratios. The reference's extra argmin for its visualisation is left out (in PyTorch's favour).

Usage: bench/loss_torch_peer.py BUILD_DIR      (Debian's python3 with python3-torch)
"""
import json
import os
import subprocess
import sys
import time

# Each fresh page costs ~15 us on this VM (docs/build-notes): without this glibc returns the 0.5 GB
# matrices to the system after every call and PyTorch pays ~2 s of page faults per matrix. Keeping
# freed memory in the heap is the tuning the other PyTorch figures in docs/performance.md use.
if os.environ.get("MALLOC_MMAP_MAX_") != "0":
    os.environ.update(MALLOC_MMAP_MAX_="0", MALLOC_TRIM_THRESHOLD_=str(1 << 40),
                      MALLOC_TOP_PAD_=str(1 << 30))
    os.execv(sys.executable, [sys.executable] + sys.argv)

import torch  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "parity"))
import reference_losses as ref  # noqa: E402

build = sys.argv[1]
POINTS = 8192


def random_points(generator):
    pixels = torch.randint(0, 256, (POINTS, 2), generator=generator).double()
    positions = torch.stack([pixels[:, 0] / 128 - 1, -(pixels[:, 1] / 128 - 1)], dim=1)
    colours = torch.rand(POINTS, 3, generator=generator, dtype=torch.float64) * 2 - 1
    return positions, colours.float()


generator = torch.Generator().manual_seed(1)
pred_pos, pred_colours = random_points(generator)
target_pos, target_colours = random_points(generator)
everything = torch.arange(POINTS)


def forward_backward():
    colours = pred_colours.clone().requires_grad_(True)
    loss = ref.chamfer_texture(colours, pred_pos, target_colours, target_pos, everything, everything,
                               both=False)
    loss.backward()
    return colours.grad


def best_ms(function, repeats):
    function()  # warm-up: first-touch page faults of the 0.5 GB matrices
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times) * 1e3


ours = json.loads(subprocess.run(
    [f"{build}/bench/loss_bench", "--benchmark_format=json", "--benchmark_repetitions=5",
     "--benchmark_report_aggregates_only=true", "--benchmark_filter=ChamferTexturePixel8192"],
    check=True, capture_output=True, text=True).stdout)
# The median of the repetitions (the machine is shared and noisy); PyTorch gets its best of 3.
ours_ms = {}
for b in ours["benchmarks"]:
    name = b["run_name"]
    if b.get("aggregate_name") == "median":
        ours_ms[name] = b["real_time"]

print(f"{'threads':8} {'PyTorch (full matrix)':>22} {'meshinv':>10} {'speed-up':>9}")
for threads in (1, 2):
    torch.set_num_threads(threads)
    theirs = best_ms(forward_backward, repeats=3)
    mine = ours_ms[f"BM_ChamferTexturePixel8192/{threads}/real_time"]
    print(f"{threads:<8} {theirs:19.0f} ms {mine:7.1f} ms {theirs / mine:8.0f}x")
