#!/usr/bin/env python3
"""Converts an official ConvMesh / MeshInversion generator checkpoint (`checkpoint_latest.pth`)
into a meshinv generator model (safetensors, configuration in the metadata).

It reads the `generator_running_avg` state dict (what the official inference code loads,
method-reference §9), folds every spectral norm with the stored u and v exactly as PyTorch's
eval mode does (W = weight_orig / (u · (weight_orig.reshape(out, -1) @ v)), no power
iteration), drops the `num_batches_tracked` counters, infers the configuration from the tensor
shapes and writes the tensors under the reference's names (`blkN.convK.weight`, ...).

Runs with Debian's python3 (python3-torch, numpy); the meshinv tool itself never imports torch.

Usage: convert_checkpoint.py CHECKPOINT OUTPUT.safetensors [--state-dict generator_running_avg]
"""
import argparse
import math
import os
import sys

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from safetensors_file import write_safetensors  # noqa: E402

ARCHITECTURE = "convmesh_generator"
BLOCKS = ["blk1", "blk2", "blk3a", "blk3b", "blk4", "blk5", "blk6"]
MESH_BLOCK = "blk3_mesh"
TEXTURE_TO_MESH = 16  # four upsampling texture blocks (method-reference §2.1)


class ConversionError(Exception):
    pass


def fold_spectral_norm(state, prefix):
    """weight_orig / sigma with the stored u, v (PyTorch's eval-mode spectral norm), float32."""
    try:
        weight = state[prefix + ".weight_orig"]
        u = state[prefix + ".weight_u"]
        v = state[prefix + ".weight_v"]
    except KeyError as missing:
        raise ConversionError(f"spectral-normalised {prefix} lacks {missing}")
    matrix = weight.reshape(weight.shape[0], -1)
    sigma = torch.dot(u, torch.mv(matrix, v))
    if not torch.isfinite(sigma) or sigma == 0:
        raise ConversionError(f"{prefix}: spectral norm sigma is {sigma.item()}")
    return weight / sigma


def convert_state(state):
    """Returns (config metadata, ordered list of (name, float32 array))."""
    used = set()

    def take(name):
        if name not in state:
            raise ConversionError(f"state dict has no {name}")
        used.add(name)
        return state[name].detach().to(torch.float32)

    tensors = []
    conditional = "emb_class.weight" in state
    if conditional:
        tensors.append(("emb_class.weight", take("emb_class.weight")))
    fc_weight = take("fc.weight")
    tensors += [("fc.weight", fc_weight), ("fc.bias", take("fc.bias"))]

    widths = []

    def block(name):
        for conv in ("conv1", "conv2", "shortcut"):
            prefix = f"{name}.{conv}"
            if conv == "shortcut" and prefix + ".weight_orig" not in state:
                continue
            for suffix in (".weight_orig", ".weight_u", ".weight_v"):
                used.add(prefix + suffix)
            folded = fold_spectral_norm(state, prefix)
            tensors.append((prefix + ".weight", folded))
            if conv == "conv2":
                widths.append(folded.shape[0])
        for norm in ("norm1", "norm2"):
            prefix = f"{name}.{norm}"
            for buffer in ("running_mean", "running_var"):
                tensors.append((f"{prefix}.norm.{buffer}", take(f"{prefix}.norm.{buffer}")))
            if f"{prefix}.norm.num_batches_tracked" in state:
                used.add(f"{prefix}.norm.num_batches_tracked")
            for fc in ("fc_gamma", "fc_beta"):
                for p in ("weight", "bias"):
                    tensors.append((f"{prefix}.{fc}.{p}", take(f"{prefix}.{fc}.{p}")))

    for name in BLOCKS:
        block(name)
    tensors += [("conv_final.weight", take("conv_final.weight")),
                ("conv_final.bias", take("conv_final.bias"))]
    block(MESH_BLOCK)
    tensors += [("conv_mesh.weight", take("conv_mesh.weight")),
                ("conv_mesh.bias", take("conv_mesh.bias"))]

    unexpected = sorted(set(state) - used)
    if unexpected:
        raise ConversionError(f"unexpected state-dict entries: {', '.join(unexpected[:5])}")

    base_width = state["blk1.conv1.weight_orig"].shape[1]
    code_dim = fc_weight.shape[1]
    latent_dim = code_dim // 2 if conditional else code_dim
    base_cells = fc_weight.shape[0] // base_width  # (M/4)·(M/8) = M²/32
    mesh_resolution = int(round(math.sqrt(32 * base_cells)))
    if mesh_resolution * mesh_resolution != 32 * base_cells:
        raise ConversionError(f"fc output {fc_weight.shape[0]} does not give a square mesh map")
    metadata = {
        "architecture": ARCHITECTURE,
        "latent_dim": str(latent_dim),
        "class_count": str(state["emb_class.weight"].shape[0] if conditional else 0),
        "mesh_resolution": str(mesh_resolution),
        "texture_resolution": str(TEXTURE_TO_MESH * mesh_resolution),
        "widths": ",".join(str(w) for w in [base_width] + widths),
        # The reference's canonical frame: its novel-view pose R0 = Rz(60°)·Ry(−90°)
        # (method-reference §8) shows an up +z, front +y object side-on (core/prior/model_axes.h).
        "up_axis": "+z",
        "front_axis": "+y",
    }
    for name, tensor in tensors:
        if not torch.isfinite(tensor).all():
            raise ConversionError(f"{name} holds non-finite values")
    return metadata, [(name, tensor.contiguous().numpy()) for name, tensor in tensors]


def checked_tensor(state, name, shape, architecture):
    """state[name] as a contiguous float32 array, or ConversionError naming the entry when it is
    missing (not an `architecture` state dict?), of another shape or not finite."""
    if name not in state:
        raise ConversionError(f"state dict has no {name} (not a torchvision {architecture}?)")
    tensor = state[name].detach().to(torch.float32)
    if tuple(tensor.shape) != shape:
        raise ConversionError(f"{name} has shape {tuple(tensor.shape)}, expected {shape}")
    if not torch.isfinite(tensor).all():
        raise ConversionError(f"{name} holds non-finite values")
    return tensor.contiguous().numpy()


def convert_state_dict_file(tool, description, convert_state):
    """The command line shared by the converters of torchvision state dicts (VGG, Inception):
    `tool STATE_DICT.pth OUTPUT.safetensors`, a plain state dict or a dict holding one under
    "state_dict"; `convert_state(state)` gives (metadata, tensors) or raises ConversionError."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("state_dict")
    parser.add_argument("output")
    args = parser.parse_args()
    try:
        state = torch.load(args.state_dict, map_location="cpu")
    except Exception as error:  # torch raises many types for a bad file
        sys.exit(f"{tool}: {args.state_dict}: cannot load ({error})")
    if isinstance(state, dict) and "state_dict" in state:
        state = state["state_dict"]
    if not isinstance(state, dict):
        sys.exit(f"{tool}: {args.state_dict}: not a state dict")
    try:
        metadata, tensors = convert_state(state)
    except ConversionError as error:
        sys.exit(f"{tool}: {args.state_dict}: {error}")
    write_safetensors(args.output, metadata, tensors)
    print(f"wrote {args.output}: {len(tensors)} tensors, "
          f"{sum(a.size for _, a in tensors)} parameters")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("checkpoint")
    parser.add_argument("output")
    parser.add_argument("--state-dict", default="generator_running_avg",
                        help="checkpoint key of the generator (default: generator_running_avg)")
    args = parser.parse_args()
    try:
        checkpoint = torch.load(args.checkpoint, map_location="cpu")
    except Exception as error:  # torch raises many types for a bad file
        sys.exit(f"convert_checkpoint: {args.checkpoint}: cannot load ({error})")
    if not isinstance(checkpoint, dict) or args.state_dict not in checkpoint:
        sys.exit(f"convert_checkpoint: {args.checkpoint}: no '{args.state_dict}' entry")
    try:
        metadata, tensors = convert_state(checkpoint[args.state_dict])
    except ConversionError as error:
        sys.exit(f"convert_checkpoint: {args.checkpoint}: {error}")
    write_safetensors(args.output, metadata, tensors)
    count = sum(a.size for name, a in tensors if "running" not in name)
    print(f"wrote {args.output}: {len(tensors)} tensors, {count} parameters, "
          + ", ".join(f"{k}={v}" for k, v in metadata.items()))


if __name__ == "__main__":
    main()
