#!/usr/bin/env python3
"""Compares generator_parity_dump's outputs (OURS) with the reference outputs of a folder
(EXPECTED): expected_texture.npy, expected_mesh_map.npy and, where present, expected_vertices.npy,
expected_z_gradient.npy, expected_gradient_<weight>.npy and expected_train_*.npy. Checks the
exact u-symmetry and pole constancy of our maps too.
Exits 77 (skipped) when OURS holds no outputs because the reference data was unavailable.

With --bf16 (OURS from `generator_parity_dump ... bf16`) the tolerances are bf16's, relative to
each output's largest value: the Winograd products in bf16 cannot meet fp32's (docs/performance.md,
"bf16 products"); it prints the max and mean errors.

Usage: generator_parity.py EXPECTED OURS [--bf16]
"""
import os
import sys

import numpy as np

expected_folder, ours_folder = sys.argv[1], sys.argv[2]
BF16 = "--bf16" in sys.argv[3:]
# fp32: the bar (the oracle README's noise floor is ~2e-6). bf16: measured max errors
# 0.3 % (mesh map) to 1.4 % (texture) of each output's largest value, with room.
TOLERANCE = 4e-2 if BF16 else 1e-4
if not os.path.exists(f"{ours_folder}/texture.npy"):
    print(f"SKIPPED: {ours_folder}/texture.npy not found (reference data not available)")
    sys.exit(77)
failures = []


def compare(name, ours, expected, tolerance=TOLERANCE):
    if ours.shape != expected.shape:
        print(f"FAIL {name}: shape {ours.shape} vs expected {expected.shape}")
        failures.append(name)
        return
    difference = np.abs(ours.astype(np.float64) - expected)
    error = difference.max()
    if BF16:
        tolerance = TOLERANCE * max(1e-30, np.abs(expected).max())
    status = "ok" if error <= tolerance else "FAIL"
    print(f"{status:4} {name}: max |ours - expected| = {error:.3g} (tolerance {tolerance:.3g}), "
          f"mean {difference.mean():.3g}, largest |expected| {np.abs(expected).max():.3g}")
    if error > tolerance:
        failures.append(name)


def check(name, condition):
    print(f"{'ok' if condition else 'FAIL':4} {name}")
    if not condition:
        failures.append(name)


texture = np.load(f"{ours_folder}/texture.npy")
mesh = np.load(f"{ours_folder}/mesh_map.npy")
compare("texture", texture, np.load(f"{expected_folder}/expected_texture.npy"))
compare("mesh map", mesh, np.load(f"{expected_folder}/expected_mesh_map.npy"))
for label, maps in (("texture", texture), ("mesh map", mesh)):
    width = maps.shape[3]
    mirrored = maps[..., [(width // 2 - 1 - j) % width for j in range(width)]]
    check(f"{label}: column j equals column (W/2 - 1 - j) mod W exactly", np.array_equal(maps, mirrored))
check("mesh map: pole rows constant across the width",
      np.all(mesh[:, :, [0, -1], :] == mesh[:, :, [0, -1], :1]))
if os.path.exists(f"{expected_folder}/expected_vertices.npy"):
    expected_vertices = np.load(f"{expected_folder}/expected_vertices.npy")
    compare("vertices", np.load(f"{ours_folder}/vertices.npy"), expected_vertices)
    compare("vertices of the expected mesh map", np.load(f"{ours_folder}/vertices_from_expected.npy"),
            expected_vertices)
if os.path.exists(f"{expected_folder}/expected_z_gradient.npy"):
    expected = np.load(f"{expected_folder}/expected_z_gradient.npy")
    # A sum over every texel: relative to its size.
    compare("z gradient (VJP)", np.load(f"{ours_folder}/z_gradient.npy"), expected,
            TOLERANCE * max(1.0, np.abs(expected).max()))
for name in sorted(os.listdir(expected_folder)):
    if name.startswith("expected_gradient_"):
        expected = np.load(f"{expected_folder}/{name}")
        ours = np.load(f"{ours_folder}/{name[len('expected_'):]}").reshape(expected.shape)
        compare(name[len("expected_"):-4], ours, expected, TOLERANCE * max(1.0, np.abs(expected).max()))
if os.path.exists(f"{expected_folder}/expected_train_texture.npy"):
    compare("texture, batch statistics", np.load(f"{ours_folder}/train_texture.npy"),
            np.load(f"{expected_folder}/expected_train_texture.npy"))
    compare("mesh map, batch statistics", np.load(f"{ours_folder}/train_mesh_map.npy"),
            np.load(f"{expected_folder}/expected_train_mesh_map.npy"))
    expected = np.load(f"{expected_folder}/expected_train_z_gradient.npy")
    compare("z gradient, batch statistics", np.load(f"{ours_folder}/train_z_gradient.npy"), expected,
            TOLERANCE * max(1.0, np.abs(expected).max()))
if failures:
    sys.exit(f"generator parity failed: {', '.join(failures)}")
print("generator parity: all checks passed")
