#!/usr/bin/env python3
"""Compares what geometry_parity_dump wrote with reference_geometry.py (the reference code's
conventions re-implemented in PyTorch, in float64). Run with Debian's python3 (python3-torch).

Usage: geometry_parity.py FOLDER
"""
import sys

import numpy as np
import torch

import reference_geometry as ref

TOLERANCE = 1e-5
folder = sys.argv[1]
failures = []


def load(name):
    return torch.from_numpy(np.load(f"{folder}/{name}.npy")).double()


def compare(name, ours, reference, tolerance=TOLERANCE):
    error = (ours.double() - reference.double()).abs().max().item()
    status = "ok" if error <= tolerance else "FAIL"
    print(f"{status:4} {name}: max |ours - torch| = {error:.3g} (tolerance {tolerance:.3g})")
    if error > tolerance:
        failures.append(name)


for rings in (16, 31):
    prefix = f"template{rings}_"
    template = ref.ReferenceTemplate(load(prefix + "vertices"), load(prefix + "faces").long(),
                                     load(prefix + "face_uvs").long(), load(prefix + "uvs"), rings)
    mesh_map = load(prefix + "mesh_map").requires_grad_(True)
    vertices = template.vertices(mesh_map)
    compare(f"{rings} rings: mesh map -> vertices", load(prefix + "deformed"), vertices)
    upstream = load(prefix + "ndc_upstream")
    (map_gradient,) = torch.autograd.grad((vertices * upstream).sum(), mesh_map)
    compare(f"{rings} rings: mesh map gradient", load(prefix + "mesh_map_grad"), map_gradient)

    deformed = load(prefix + "deformed").requires_grad_(True)
    for tag in ("raw", "normalized"):
        camera = load(prefix + "camera").requires_grad_(True)
        ndc = ref.project(camera, deformed, normalize_quaternion=tag == "normalized")
        compare(f"{rings} rings: projection ({tag} quaternion)", load(prefix + "ndc_" + tag), ndc)
        grad_vertices, grad_camera = torch.autograd.grad((ndc * upstream).sum(), [deformed, camera])
        compare(f"{rings} rings: projection vertex gradient ({tag})",
                load(prefix + "ndc_grad_vertices_" + tag), grad_vertices)
        # A sum over all vertices: relative to its size.
        compare(f"{rings} rings: projection camera gradient ({tag})",
                load(prefix + "ndc_grad_camera_" + tag), grad_camera,
                TOLERANCE * grad_camera.abs().max().item())

texture = load("texture").requires_grad_(True)
samples = ref.sample_texture(texture, load("texture_uvs"))
compare("texture sampling", load("texture_samples"), samples)
(texture_gradient,) = torch.autograd.grad((samples * load("texture_upstream")).sum(), texture)
compare("texture sampling gradient", load("texture_grad"), texture_gradient)

half = load("half_map")
compare("symmetrize half map", load("half_map_symmetrized"), ref.symmetrize_texture(half), 0.0)
compare("adjust poles", load("half_map_pole_adjusted"), ref.adjust_poles(half))

if failures:
    print(f"{len(failures)} comparisons failed: {failures}")
    sys.exit(1)
print("all geometry conventions match the PyTorch re-implementation")
