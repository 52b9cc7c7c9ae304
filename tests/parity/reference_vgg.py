#!/usr/bin/env python3
"""The reference's VGG-19 feature extractor (MI lib/utils/vgg_feat.py as method-reference §5.3
describes it) in plain PyTorch, with torchvision's `vgg19` layout (`features.N`), and the parity
check of our C++ VggFeatures against it. torchvision itself is not installed here: the layers are
the same nn.Conv2d / nn.ReLU / nn.MaxPool2d that torchvision stacks.

Usage: reference_vgg.py make FOLDER      random-weight vgg19 state dict (torchvision layout, with
                                         a deeper layer the converter must drop), image, mask,
                                         upstream gradient
       reference_vgg.py compare FOLDER   our features and image gradient vs autograd
"""
import sys

import numpy as np
import torch
import torch.nn as nn

MEAN = [0.485, 0.456, 0.406]
STD = [0.229, 0.224, 0.225]
SIZE = 48
TOLERANCE = 1e-5


def features_to_relu3_1():
    layers = [nn.Conv2d(3, 64, 3, padding=1), nn.ReLU(), nn.Conv2d(64, 64, 3, padding=1), nn.ReLU(),
              nn.MaxPool2d(2, 2), nn.Conv2d(64, 128, 3, padding=1), nn.ReLU(),
              nn.Conv2d(128, 128, 3, padding=1), nn.ReLU(), nn.MaxPool2d(2, 2),
              nn.Conv2d(128, 256, 3, padding=1), nn.ReLU(),
              nn.Conv2d(256, 256, 3, padding=1)]  # features.12: beyond relu3_1
    return nn.Sequential(*layers)


def vgg_feat(features, image, mask):
    """image (1, 3, H, W) in [-1, 1], mask (1, 1, H, W)."""
    mean = torch.tensor(MEAN, dtype=image.dtype).view(-1, 1, 1)
    std = torch.tensor(STD, dtype=image.dtype).view(-1, 1, 1)
    x = (image / 2.0 + 0.5 - mean) / std * mask
    return features[:12](x)


def make(folder):
    torch.manual_seed(5)
    model = nn.Module()
    model.features = features_to_relu3_1()
    for module in model.features:
        if isinstance(module, nn.Conv2d):  # He-like scale keeps activations O(1) through 5 layers
            nn.init.normal_(module.weight, std=(2.0 / (9 * module.in_channels)) ** 0.5)
            nn.init.uniform_(module.bias, -0.1, 0.1)
    torch.save(model.state_dict(), f"{folder}/vgg19.pth")
    image = torch.rand(SIZE, SIZE, 3) * 2 - 1
    yy, xx = torch.meshgrid(torch.arange(SIZE), torch.arange(SIZE), indexing="ij")
    mask = (((xx - 22.0) / 18) ** 2 + ((yy - 25.0) / 15) ** 2 < 1).float()[..., None]
    upstream = torch.randn(256, SIZE // 4, SIZE // 4)
    for name, array in (("image", image), ("mask", mask), ("upstream", upstream)):
        np.save(f"{folder}/{name}.npy", array.numpy())


def compare(folder):
    model = nn.Module()
    model.features = features_to_relu3_1()
    model.load_state_dict(torch.load(f"{folder}/vgg19.pth"))
    model = model.double()

    def load(name):
        return torch.from_numpy(np.load(f"{folder}/{name}.npy")).double()

    image = load("image").permute(2, 0, 1)[None].clone().requires_grad_(True)
    mask = load("mask").permute(2, 0, 1)[None]
    features = vgg_feat(model.features, image, mask)[0]
    (gradient,) = torch.autograd.grad((features * load("upstream")).sum(), image)
    failures = 0
    for name, ours, reference in (("relu3_1 features", load("ours_features"), features),
                                  ("image gradient", load("ours_image_gradient"),
                                   gradient[0].permute(1, 2, 0))):
        error = ((ours - reference).abs().max() / reference.abs().max()).item()
        status = "ok" if error <= TOLERANCE else "FAIL"
        failures += error > TOLERANCE
        print(f"{status:4} {name}: max |ours - torch| / max |torch| = {error:.3g}")
    if failures:
        sys.exit(1)
    print("VGG-19 features match the PyTorch re-implementation")


if __name__ == "__main__":
    {"make": make, "compare": compare}[sys.argv[1]](sys.argv[2])
