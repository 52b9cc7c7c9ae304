#!/usr/bin/env python3
"""Converts the standard torchvision `inception_v3` state dict (e.g.
`inception_v3_google-0cc3c7bd.pth`, a plain state dict or a dict holding one under "state_dict")
into the meshinv FID feature model (core/evaluation/inception_features.h): every BasicConv2d up to
Mixed_7c (`<layer>.conv.weight`, `<layer>.bn.{weight,bias,running_mean,running_var}`), float32,
safetensors, with `architecture = torchvision_inception_v3_pool3` in the metadata. The
classifier (`fc.*`), the auxiliary head (`AuxLogits.*`) and `num_batches_tracked` are dropped;
the batch norms are kept as they are (meshinv folds them when it loads the file).

Runs with Debian's python3 (python3-torch, numpy); the meshinv tool itself never imports torch.

Usage: convert_inception.py INCEPTION_V3_STATE_DICT.pth OUTPUT.safetensors
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from convert_checkpoint import (ConversionError, checked_tensor,  # noqa: E402
                                convert_state_dict_file)

ARCHITECTURE = "torchvision_inception_v3_pool3"
DROPPED_PREFIXES = ("fc.", "AuxLogits.")


def basic_convs():
    """(name, in, out, kernel_h, kernel_w) of every BasicConv2d of torchvision's Inception3 up
    to Mixed_7c, in forward order (torchvision/models/inception.py)."""
    layers = [("Conv2d_1a_3x3", 3, 32, 3, 3), ("Conv2d_2a_3x3", 32, 32, 3, 3),
              ("Conv2d_2b_3x3", 32, 64, 3, 3), ("Conv2d_3b_1x1", 64, 80, 1, 1),
              ("Conv2d_4a_3x3", 80, 192, 3, 3)]

    def block_a(name, cin, pool):
        return [(f"{name}.branch1x1", cin, 64, 1, 1), (f"{name}.branch5x5_1", cin, 48, 1, 1),
                (f"{name}.branch5x5_2", 48, 64, 5, 5), (f"{name}.branch3x3dbl_1", cin, 64, 1, 1),
                (f"{name}.branch3x3dbl_2", 64, 96, 3, 3), (f"{name}.branch3x3dbl_3", 96, 96, 3, 3),
                (f"{name}.branch_pool", cin, pool, 1, 1)]

    def block_b(name, cin):
        return [(f"{name}.branch3x3", cin, 384, 3, 3), (f"{name}.branch3x3dbl_1", cin, 64, 1, 1),
                (f"{name}.branch3x3dbl_2", 64, 96, 3, 3), (f"{name}.branch3x3dbl_3", 96, 96, 3, 3)]

    def block_c(name, cin, c7):
        return [(f"{name}.branch1x1", cin, 192, 1, 1), (f"{name}.branch7x7_1", cin, c7, 1, 1),
                (f"{name}.branch7x7_2", c7, c7, 1, 7), (f"{name}.branch7x7_3", c7, 192, 7, 1),
                (f"{name}.branch7x7dbl_1", cin, c7, 1, 1),
                (f"{name}.branch7x7dbl_2", c7, c7, 7, 1), (f"{name}.branch7x7dbl_3", c7, c7, 1, 7),
                (f"{name}.branch7x7dbl_4", c7, c7, 7, 1),
                (f"{name}.branch7x7dbl_5", c7, 192, 1, 7), (f"{name}.branch_pool", cin, 192, 1, 1)]

    def block_d(name, cin):
        return [(f"{name}.branch3x3_1", cin, 192, 1, 1), (f"{name}.branch3x3_2", 192, 320, 3, 3),
                (f"{name}.branch7x7x3_1", cin, 192, 1, 1),
                (f"{name}.branch7x7x3_2", 192, 192, 1, 7),
                (f"{name}.branch7x7x3_3", 192, 192, 7, 1),
                (f"{name}.branch7x7x3_4", 192, 192, 3, 3)]

    def block_e(name, cin):
        return [(f"{name}.branch1x1", cin, 320, 1, 1), (f"{name}.branch3x3_1", cin, 384, 1, 1),
                (f"{name}.branch3x3_2a", 384, 384, 1, 3), (f"{name}.branch3x3_2b", 384, 384, 3, 1),
                (f"{name}.branch3x3dbl_1", cin, 448, 1, 1),
                (f"{name}.branch3x3dbl_2", 448, 384, 3, 3),
                (f"{name}.branch3x3dbl_3a", 384, 384, 1, 3),
                (f"{name}.branch3x3dbl_3b", 384, 384, 3, 1),
                (f"{name}.branch_pool", cin, 192, 1, 1)]

    layers += block_a("Mixed_5b", 192, 32) + block_a("Mixed_5c", 256, 64)
    layers += block_a("Mixed_5d", 288, 64) + block_b("Mixed_6a", 288)
    for name, c7 in (("Mixed_6b", 128), ("Mixed_6c", 160), ("Mixed_6d", 160), ("Mixed_6e", 192)):
        layers += block_c(name, 768, c7)
    layers += block_d("Mixed_7a", 768) + block_e("Mixed_7b", 1280) + block_e("Mixed_7c", 2048)
    return layers


def convert_state(state):
    tensors, expected = [], set()
    for layer, cin, cout, kh, kw in basic_convs():
        entries = [("conv.weight", (cout, cin, kh, kw))]
        entries += [(f"bn.{s}", (cout,)) for s in ("weight", "bias", "running_mean", "running_var")]
        for suffix, shape in entries:
            name = f"{layer}.{suffix}"
            expected.add(name)
            tensors.append((name, checked_tensor(state, name, shape, "inception_v3")))
    for name in state:
        if name in expected or name.startswith(DROPPED_PREFIXES) or name.endswith(
                ".num_batches_tracked"):
            continue
        raise ConversionError(f"unexpected entry {name} (not a torchvision inception_v3?)")
    return {"architecture": ARCHITECTURE}, tensors


def main():
    convert_state_dict_file("convert_inception", __doc__.split("\n\n")[0], convert_state)


if __name__ == "__main__":
    main()
