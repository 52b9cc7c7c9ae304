#!/usr/bin/env python3
"""Compares what loss_parity_dump wrote with reference_losses.py (the reference's loss formulas
re-implemented in PyTorch, float64, on the subsample indices the C++ side drew). Run with
Debian's python3 (python3-torch).

Usage: loss_parity.py FOLDER
"""
import sys

import numpy as np
import torch

import reference_losses as ref

TOLERANCE = 1e-5  # relative: to |value|, and to max |gradient| for gradients
folder = sys.argv[1]
failures = []


def load(name):
    return torch.from_numpy(np.load(f"{folder}/{name}.npy")).double()


def load_value(name):
    hi, lo = np.load(f"{folder}/{name}.npy").astype(np.float64)
    return hi + lo


def compare(name, ours, reference):
    ours, reference = torch.as_tensor(ours).double(), torch.as_tensor(reference).double()
    scale = reference.abs().max().item()
    error = (ours - reference).abs().max().item() / max(scale, 1e-300)
    status = "ok" if error <= TOLERANCE else "FAIL"
    print(f"{status:4} {name}: max |ours - torch| / max |torch| = {error:.3g}")
    if error > TOLERANCE:
        failures.append(name)


def chw(image):  # (H, W, C) -> (C, H, W)
    return image.permute(2, 0, 1).contiguous()


for tag in ("pixel_subsampled", "pixel_full", "pixel_reverse_subsampled", "pixel_reverse_full"):
    rendered = chw(load(f"{tag}_rendered")).requires_grad_(True)
    idx_a, idx_b = load(f"{tag}_prediction_subset").long(), load(f"{tag}_target_subset").long()
    to_target, to_prediction = load(f"{tag}_directions").tolist()
    assert to_target == 1  # the render -> photo direction keeps the reference's weight
    value = ref.chamfer_texture_pixel(rendered, load(f"{tag}_rendered_mask")[..., 0],
                                      chw(load(f"{tag}_target")), load(f"{tag}_target_mask")[..., 0],
                                      idx_a, idx_b, reverse_weight=to_prediction)
    (gradient,) = torch.autograd.grad(value, rendered)
    print(f"     {tag}: {len(idx_a)} x {len(idx_b)} points")
    compare(f"{tag}: L_pix", load_value(f"{tag}_value"), value)
    compare(f"{tag}: d L_pix / d rendered", chw(load(f"{tag}_gradient")), gradient)

for tag in ("feature_full", "feature_subsampled"):
    rendered = load(f"{tag}_rendered").requires_grad_(True)
    idx_a, idx_b = load(f"{tag}_prediction_subset").long(), load(f"{tag}_target_subset").long()
    value = ref.chamfer_texture_feature(rendered, load(f"{tag}_rendered_mask")[..., 0],
                                        load(f"{tag}_target"), load(f"{tag}_target_mask")[..., 0],
                                        idx_a, idx_b)
    (gradient,) = torch.autograd.grad(value, rendered)
    print(f"     {tag}: {len(idx_a)} x {len(idx_b)} points")
    compare(f"{tag}: L_feat", load_value(f"{tag}_value"), value)
    compare(f"{tag}: d L_feat / d features", load(f"{tag}_gradient"), gradient)

ndc = load("mask_ndc").requires_grad_(True)
value = ref.chamfer_mask(ndc[:, :2], load("mask_target_mask")[..., 0])
(gradient,) = torch.autograd.grad(value, ndc)
compare("L_mask", load_value("mask_value"), value)
compare("d L_mask / d ndc", load("mask_gradient"), gradient)

vertices = load("smoothness_vertices").requires_grad_(True)
value = ref.loss_flat(vertices, load("smoothness_faces").long())
(gradient,) = torch.autograd.grad(value, vertices)
compare("L_flat", load_value("smoothness_value"), value)
compare("d L_flat / d vertices", load("smoothness_gradient"), gradient)

z = load("latent_z").requires_grad_(True)
value = ref.latent_loss(z)
(gradient,) = torch.autograd.grad(value, z)
compare("L_z", load_value("latent_value"), value)
compare("d L_z / d z", load("latent_gradient"), gradient)

soft = load("baseline_soft_mask")[..., 0].requires_grad_(True)
mask = load("baseline_target_mask")[..., 0]
for name, function in (("iou", ref.iou_mask_loss), ("l1_mask", ref.l1_mask_loss)):
    value = function(soft, mask)
    (gradient,) = torch.autograd.grad(value, soft)
    compare(f"baseline {name}", load_value(f"baseline_{name}_value"), value)
    compare(f"baseline {name} gradient", load(f"baseline_{name}_gradient")[..., 0], gradient)
rendered = chw(load("baseline_rendered")).requires_grad_(True)
value = ref.l1_texture_loss(rendered, chw(load("baseline_target")), mask)
(gradient,) = torch.autograd.grad(value, rendered)
compare("baseline l1_texture", load_value("baseline_l1_texture_value"), value)
compare("baseline l1_texture gradient", chw(load("baseline_l1_texture_gradient")), gradient)

if failures:
    print(f"{len(failures)} comparisons failed: {failures}")
    sys.exit(1)
print("all inversion losses match the PyTorch re-implementation")
