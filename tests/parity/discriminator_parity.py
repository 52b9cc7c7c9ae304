#!/usr/bin/env python3
"""Rebuilds the discriminators of discriminator_parity_dump in PyTorch from method-reference §2.2
(UV: positional channels, spectral-normalised convs with circular x / zero y padding, LeakyReLU
0.2, projection term) and §2.3 (pix2pix NLayerDiscriminator with InstanceNorm), loads the dumped
weights and compares outputs, and the u, v after PyTorch's training-mode power iteration.

Usage: discriminator_parity.py FOLDER
"""
import math
import sys

import numpy as np
import torch
import torch.nn.functional as F

TOLERANCE = 1e-4
folder = sys.argv[1]
failures = []


def load(name):
    return torch.from_numpy(np.load(f"{folder}/{name}.npy")).double()


def compare(label, ours, expected):
    error = float((torch.from_numpy(ours).double() - expected).abs().max())
    scale = max(1.0, float(expected.abs().max()))
    status = "ok" if error <= TOLERANCE * scale else "FAIL"
    print(f"{status:4} {label}: max |ours - torch| = {error:.3g} (scale {scale:.3g})")
    if status == "FAIL":
        failures.append(label)


def positional(h, w):
    r = torch.arange(h, dtype=torch.float64)[:, None].expand(h, w)
    c = torch.arange(w, dtype=torch.float64)[None, :].expand(h, w)
    return torch.stack([torch.cos(math.pi * r / h), torch.sin(math.pi * r / h),
                        torch.cos(-math.pi + 2 * math.pi * c / w),
                        torch.sin(-math.pi + 2 * math.pi * c / w)])


def spectral_conv(prefix, stride):
    w = load(f"{prefix}.weight_orig")
    conv = torch.nn.Conv2d(w.shape[1], w.shape[0], w.shape[2], stride=stride,
                           padding=(1 if w.shape[2] == 4 else w.shape[2] // 2, 0)).double()
    conv = torch.nn.utils.spectral_norm(conv)
    with torch.no_grad():
        conv.weight_orig.copy_(w)
        conv.weight_u.copy_(load(f"{prefix}.weight_u"))
        conv.weight_v.copy_(load(f"{prefix}.weight_v"))
        conv.bias.copy_(load(f"{prefix}.bias"))
    return conv


def uv_discriminator(name, strides, classes):
    x = load(f"{name}.input")
    h = torch.cat([x, positional(x.shape[2], x.shape[3])[None].expand(x.shape[0], -1, -1, -1)], 1)
    convs = [spectral_conv(f"{name}.conv{i}", s) for i, s in enumerate(strides)]
    convs.append(spectral_conv(f"{name}.output", 1))
    for conv in convs[:-1]:
        pad = conv.padding[0]
        h = F.leaky_relu(conv(F.pad(h, (pad, pad, 0, 0), mode="circular")), 0.2)
    out = convs[-1](F.pad(h, (2, 2, 0, 0), mode="circular"))
    if classes:
        embedding = load(f"{name}.embedding.weight")[torch.tensor(classes)]
        out = out + (h * embedding[:, :, None, None]).sum(1, keepdim=True)
    compare(f"{name} output", np.load(f"{folder}/{name}.output.npy"), out.detach())
    for i, conv in enumerate(convs):
        prefix = f"{name}.conv{i}" if i + 1 < len(convs) else f"{name}.output"
        compare(f"{prefix} u after one power iteration",
                np.load(f"{folder}/after.{prefix}.weight_u.npy"), conv.weight_u)
        compare(f"{prefix} v after one power iteration",
                np.load(f"{folder}/after.{prefix}.weight_v.npy"), conv.weight_v)


def patch_discriminator():
    layers = []
    for i in range(5):
        w = load(f"patch_d.conv{i}.weight")
        conv = torch.nn.Conv2d(w.shape[1], w.shape[0], 4, stride=2 if i < 3 else 1, padding=1).double()
        with torch.no_grad():
            conv.weight.copy_(w)
            conv.bias.copy_(load(f"patch_d.conv{i}.bias"))
        layers.append(conv)
        if 1 <= i <= 3:
            layers.append(torch.nn.InstanceNorm2d(w.shape[0], affine=False))
        if i < 4:
            layers.append(torch.nn.LeakyReLU(0.2))
    out = torch.nn.Sequential(*layers)(load("patch_d.input"))
    compare("PatchGAN output", np.load(f"{folder}/patch_d.output.npy"), out.detach())


with torch.no_grad():
    uv_discriminator("texture_d", [1, 2, 2], [1, 2])
    uv_discriminator("stride_d", [2, 2], [])
    uv_discriminator("mesh_d", [1, 2, 2], [])
    patch_discriminator()
if failures:
    print("FAILED:", ", ".join(failures))
    sys.exit(1)
print("discriminators match the PyTorch re-implementation")
