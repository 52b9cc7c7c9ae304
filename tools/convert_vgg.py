#!/usr/bin/env python3
"""Converts the standard torchvision `vgg19` state dict (e.g. `vgg19-dcbb9e9d.pth`, a plain
state dict or a dict holding one under "state_dict") into the meshinv VGG-19 feature model used
by the feature-level Chamfer texture loss: the five convolutions up to relu3_1
(`features.{0,2,5,7,10}.{weight,bias}`, method-reference §5.3), float32, safetensors, with
`architecture = vgg19_features_relu3_1` in the metadata. Every other entry (deeper layers, the
classifier) is dropped.

Runs with Debian's python3 (python3-torch, numpy); the meshinv tool itself never imports torch.

Usage: convert_vgg.py VGG19_STATE_DICT.pth OUTPUT.safetensors
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from convert_checkpoint import checked_tensor, convert_state_dict_file  # noqa: E402

ARCHITECTURE = "vgg19_features_relu3_1"
# torchvision vgg19.features index, input and output channels of each convolution up to relu3_1.
LAYERS = [(0, 3, 64), (2, 64, 64), (5, 64, 128), (7, 128, 128), (10, 128, 256)]


def convert_state(state):
    tensors = []
    for index, in_channels, out_channels in LAYERS:
        for suffix, shape in (("weight", (out_channels, in_channels, 3, 3)),
                              ("bias", (out_channels,))):
            name = f"features.{index}.{suffix}"
            tensors.append((name, checked_tensor(state, name, shape, "vgg19")))
    return {"architecture": ARCHITECTURE}, tensors


def main():
    convert_state_dict_file("convert_vgg", __doc__.split("\n\n")[0], convert_state)


if __name__ == "__main__":
    main()
