#!/usr/bin/env python3
"""Recomputes meshinv's geometry conventions with PyTorch the way the reference code does
(ConvMesh MeshTemplate / utils as described in method-reference sections 1 and 3) and compares
them with what geometry_parity_dump wrote. Run with Debian's python3 (python3-torch).

Usage: geometry_parity.py FOLDER
"""
import sys

import numpy as np
import torch
import torch.nn.functional as F

TOLERANCE = 1e-5
folder = sys.argv[1]
failures = []


def load(name):
    return torch.from_numpy(np.load(f"{folder}/{name}.npy")).double()


def compare(name, ours, reference, tolerance=TOLERANCE):
    error = (ours.double() - reference.double()).abs().max().item()
    status = "ok" if error <= tolerance else "FAIL"
    print(f"{status:4} {name}: max |ours - torch| = {error:.3g}")
    if error > tolerance:
        failures.append(name)


def circpad(x, amount):
    return torch.cat([x[..., -amount:], x, x[..., :amount]], dim=-1)


def qrot(q, v):
    qvec = q[..., 1:].expand_as(v)
    uv = torch.cross(qvec, v, dim=-1)
    uuv = torch.cross(qvec, uv, dim=-1)
    return v + 2 * (q[..., :1] * uv + uuv)


def reference_vertices(prefix, rings, mesh_map):
    """Reference pipeline: topology UVs, circular padding + x remap + grid_sample, local frames,
    symmetry, displacement."""
    v0 = load(prefix + "vertices")
    faces = load(prefix + "faces").long()
    face_uvs = load(prefix + "face_uvs").long()
    uvs = load(prefix + "uvs")
    n = v0.shape[0]
    # Topology map: mean of corner UVs scaled by (32, rings), u == 32 wrapped to 0.
    scaled = uvs[face_uvs] * torch.tensor([32.0, float(rings)], dtype=torch.float64)
    scaled[..., 0] = torch.where(scaled[..., 0] >= 32 - 1e-6, torch.zeros_like(scaled[..., 0]), scaled[..., 0])
    total = torch.zeros(n, 2, dtype=torch.float64).index_add_(0, faces.reshape(-1), scaled.reshape(-1, 2))
    count = torch.zeros(n, dtype=torch.float64).index_add_(0, faces.reshape(-1), torch.ones(faces.numel(), dtype=torch.float64))
    topo = total / count[:, None] / torch.tensor([32.0, float(rings)], dtype=torch.float64)
    grid = torch.stack([2 * topo[:, 0] - 1, -(2 * topo[:, 1] - 1)], dim=-1)
    # Symmetry split.
    neg = torch.nonzero(v0[:, 0] < -1e-4)[:, 0]
    zero = torch.nonzero(v0[:, 0].abs() < 1e-4)[:, 0]
    mirrored = v0[neg] * torch.tensor([-1.0, 1.0, 1.0], dtype=torch.float64)
    pos = torch.cdist(mirrored, v0).argmin(dim=1)
    nonneg = torch.cat([pos, zero])
    # Sampling as the reference: circpad by one column, remap x, grid_sample(align_corners=True).
    width = mesh_map.shape[-1]
    delta, expansion = 1 / (2 * width), (width + 1) / width
    g = grid[nonneg].clone()
    g[:, 0] = (g[:, 0] + 1 + 2 * delta - expansion) / expansion
    sampled = F.grid_sample(circpad(mesh_map[None], 1), g[None, None], mode="bilinear",
                            align_corners=True)[0, :, 0].t()
    # Local frames; t = b = 0 at the poles.
    normal = F.normalize(v0, dim=1)
    tangent = F.normalize(torch.cross(normal, torch.tensor([[0.0, 1.0, 0.0]], dtype=torch.float64).expand_as(normal), dim=1), dim=1)
    poles = torch.tensor([v0[:, 1].argmin().item(), v0[:, 1].argmax().item()])
    tangent[poles] = 0
    bitangent = torch.cross(normal, tangent, dim=1)
    frames = torch.stack([normal, tangent, bitangent], dim=1)[nonneg]  # (257, 3 axes, 3)
    displacement_nonneg = (sampled[:, :, None] * frames).sum(dim=1)
    mask = torch.ones_like(displacement_nonneg)
    mask[len(pos):, 0] = 0
    displacement_nonneg = displacement_nonneg * mask
    displacement = torch.zeros(n, 3, dtype=torch.float64)
    displacement[nonneg] = displacement_nonneg
    displacement[neg] = displacement_nonneg[: len(pos)] * torch.tensor([-1.0, 1.0, 1.0], dtype=torch.float64)
    return v0 + displacement


for rings in (16, 31):
    prefix = f"template{rings}_"
    mesh_map = load(prefix + "mesh_map").requires_grad_(True)
    vertices = reference_vertices(prefix, rings, mesh_map)
    compare(f"{rings} rings: mesh map -> vertices", load(prefix + "deformed"), vertices)
    upstream = load(prefix + "ndc_upstream")
    (vertex_gradient,) = torch.autograd.grad((vertices * upstream).sum(), mesh_map)
    compare(f"{rings} rings: mesh map gradient", load(prefix + "mesh_map_grad"), vertex_gradient)

    deformed = load(prefix + "deformed").requires_grad_(True)
    for tag in ("raw", "normalized"):
        camera = load(prefix + "camera").requires_grad_(True)
        q = camera[3:] if tag == "raw" else camera[3:] / camera[3:].norm()
        cam = qrot(q[None], camera[0] * deformed) + torch.stack([camera[1], camera[2], camera[1] * 0])
        ndc = cam * torch.tensor([1.0, -1.0, -1.0], dtype=torch.float64)
        compare(f"{rings} rings: projection ({tag} quaternion)", load(prefix + "ndc_" + tag), ndc)
        grad_vertices, grad_camera = torch.autograd.grad((ndc * upstream).sum(), [deformed, camera])
        compare(f"{rings} rings: projection vertex gradient ({tag})",
                load(prefix + "ndc_grad_vertices_" + tag), grad_vertices, 1e-4)
        compare(f"{rings} rings: projection camera gradient ({tag})",
                load(prefix + "ndc_grad_camera_" + tag), grad_camera, 1e-5 * grad_camera.abs().max().item())

# Texture sampling as the fragment shader: u' = (u + 1/2W)/((W+1)/W) on the circpadded texture.
texture = load("texture").requires_grad_(True)
uvs = load("texture_uvs")
width = texture.shape[-1]
u_prime = (uvs[:, 0] + 1 / (2 * width)) / ((width + 1) / width)
grid = torch.stack([2 * u_prime - 1, -(2 * uvs[:, 1] - 1)], dim=-1)
samples = F.grid_sample(circpad(texture[None], 1), grid[None, None], mode="bilinear",
                        align_corners=True)[0, :, 0].t()
compare("texture sampling", load("texture_samples"), samples)
(texture_gradient,) = torch.autograd.grad((samples * load("texture_upstream")).sum(), texture)
compare("texture sampling gradient", load("texture_grad"), texture_gradient)

half = load("half_map")
n = half.shape[-1]
flipped = torch.flip(half, dims=[-1])
full = torch.cat([flipped[..., n // 2:], half, flipped[..., : n // 2]], dim=-1)
compare("symmetrize half map", load("half_map_symmetrized"), full, 0.0)
adjusted = half.clone()
adjusted[:, 0, :] = half[:, 0, :].mean(dim=-1, keepdim=True)
adjusted[:, -1, :] = half[:, -1, :].mean(dim=-1, keepdim=True)
compare("adjust poles", load("half_map_pole_adjusted"), adjusted)

if failures:
    print(f"{len(failures)} comparisons failed: {failures}")
    sys.exit(1)
print("all geometry conventions match the PyTorch re-implementation")
