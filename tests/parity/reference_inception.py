#!/usr/bin/env python3
"""torchvision's Inception3 (models/inception.py) re-written in plain PyTorch with the same
module names, so that its state dict is a torchvision `inception_v3` state dict (AuxLogits and
fc included, for the converter to drop), and the FID feature path of the reference (pytorch-fid's
InceptionV3 block wrapper as method-reference §8 describes it: bilinear resize, align_corners=False,
2x - 1, the blocks up to Mixed_7c, global average pool). torchvision itself is not installed here.
Also the Fréchet distance in NumPy, computed independently of ours: tr sqrt(S1 S2) from the
eigenvalues of the non-symmetric product, and as a nuclear norm by SVD.

Usage: reference_inception.py make FOLDER      random weights (inception_v3.pth), test images,
                                               feature sets for the FID check
       reference_inception.py compare FOLDER   ours_features_*.npy and ours_fid.txt vs these
"""
import sys

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

REDUCED_SIZE = 107  # the parity run's input side (the real one is 299; both are checked)
FULL_SIZE = 299
FEATURE_TOLERANCE = 1e-5
FID_TOLERANCE = 1e-8
SINGULAR_TOLERANCE = 1e-6
IMAGE_SHAPES = [(80, 96), (128, 100), (40, 40)]  # (height, width): up- and down-sampling


class BasicConv2d(nn.Module):
    def __init__(self, cin, cout, **kwargs):
        super().__init__()
        self.conv = nn.Conv2d(cin, cout, bias=False, **kwargs)
        self.bn = nn.BatchNorm2d(cout, eps=0.001)

    def forward(self, x):
        return F.relu(self.bn(self.conv(x)), inplace=True)


class InceptionA(nn.Module):
    def __init__(self, cin, pool_features):
        super().__init__()
        self.branch1x1 = BasicConv2d(cin, 64, kernel_size=1)
        self.branch5x5_1 = BasicConv2d(cin, 48, kernel_size=1)
        self.branch5x5_2 = BasicConv2d(48, 64, kernel_size=5, padding=2)
        self.branch3x3dbl_1 = BasicConv2d(cin, 64, kernel_size=1)
        self.branch3x3dbl_2 = BasicConv2d(64, 96, kernel_size=3, padding=1)
        self.branch3x3dbl_3 = BasicConv2d(96, 96, kernel_size=3, padding=1)
        self.branch_pool = BasicConv2d(cin, pool_features, kernel_size=1)

    def forward(self, x):
        b1 = self.branch1x1(x)
        b5 = self.branch5x5_2(self.branch5x5_1(x))
        b3 = self.branch3x3dbl_3(self.branch3x3dbl_2(self.branch3x3dbl_1(x)))
        bp = self.branch_pool(F.avg_pool2d(x, kernel_size=3, stride=1, padding=1))
        return torch.cat([b1, b5, b3, bp], 1)


class InceptionB(nn.Module):
    def __init__(self, cin):
        super().__init__()
        self.branch3x3 = BasicConv2d(cin, 384, kernel_size=3, stride=2)
        self.branch3x3dbl_1 = BasicConv2d(cin, 64, kernel_size=1)
        self.branch3x3dbl_2 = BasicConv2d(64, 96, kernel_size=3, padding=1)
        self.branch3x3dbl_3 = BasicConv2d(96, 96, kernel_size=3, stride=2)

    def forward(self, x):
        b3 = self.branch3x3(x)
        bd = self.branch3x3dbl_3(self.branch3x3dbl_2(self.branch3x3dbl_1(x)))
        return torch.cat([b3, bd, F.max_pool2d(x, kernel_size=3, stride=2)], 1)


class InceptionC(nn.Module):
    def __init__(self, cin, channels_7x7):
        super().__init__()
        c7 = channels_7x7
        self.branch1x1 = BasicConv2d(cin, 192, kernel_size=1)
        self.branch7x7_1 = BasicConv2d(cin, c7, kernel_size=1)
        self.branch7x7_2 = BasicConv2d(c7, c7, kernel_size=(1, 7), padding=(0, 3))
        self.branch7x7_3 = BasicConv2d(c7, 192, kernel_size=(7, 1), padding=(3, 0))
        self.branch7x7dbl_1 = BasicConv2d(cin, c7, kernel_size=1)
        self.branch7x7dbl_2 = BasicConv2d(c7, c7, kernel_size=(7, 1), padding=(3, 0))
        self.branch7x7dbl_3 = BasicConv2d(c7, c7, kernel_size=(1, 7), padding=(0, 3))
        self.branch7x7dbl_4 = BasicConv2d(c7, c7, kernel_size=(7, 1), padding=(3, 0))
        self.branch7x7dbl_5 = BasicConv2d(c7, 192, kernel_size=(1, 7), padding=(0, 3))
        self.branch_pool = BasicConv2d(cin, 192, kernel_size=1)

    def forward(self, x):
        b1 = self.branch1x1(x)
        b7 = self.branch7x7_3(self.branch7x7_2(self.branch7x7_1(x)))
        bd = self.branch7x7dbl_1(x)
        for layer in (self.branch7x7dbl_2, self.branch7x7dbl_3, self.branch7x7dbl_4,
                      self.branch7x7dbl_5):
            bd = layer(bd)
        bp = self.branch_pool(F.avg_pool2d(x, kernel_size=3, stride=1, padding=1))
        return torch.cat([b1, b7, bd, bp], 1)


class InceptionD(nn.Module):
    def __init__(self, cin):
        super().__init__()
        self.branch3x3_1 = BasicConv2d(cin, 192, kernel_size=1)
        self.branch3x3_2 = BasicConv2d(192, 320, kernel_size=3, stride=2)
        self.branch7x7x3_1 = BasicConv2d(cin, 192, kernel_size=1)
        self.branch7x7x3_2 = BasicConv2d(192, 192, kernel_size=(1, 7), padding=(0, 3))
        self.branch7x7x3_3 = BasicConv2d(192, 192, kernel_size=(7, 1), padding=(3, 0))
        self.branch7x7x3_4 = BasicConv2d(192, 192, kernel_size=3, stride=2)

    def forward(self, x):
        b3 = self.branch3x3_2(self.branch3x3_1(x))
        b7 = self.branch7x7x3_4(self.branch7x7x3_3(self.branch7x7x3_2(self.branch7x7x3_1(x))))
        return torch.cat([b3, b7, F.max_pool2d(x, kernel_size=3, stride=2)], 1)


class InceptionE(nn.Module):
    def __init__(self, cin):
        super().__init__()
        self.branch1x1 = BasicConv2d(cin, 320, kernel_size=1)
        self.branch3x3_1 = BasicConv2d(cin, 384, kernel_size=1)
        self.branch3x3_2a = BasicConv2d(384, 384, kernel_size=(1, 3), padding=(0, 1))
        self.branch3x3_2b = BasicConv2d(384, 384, kernel_size=(3, 1), padding=(1, 0))
        self.branch3x3dbl_1 = BasicConv2d(cin, 448, kernel_size=1)
        self.branch3x3dbl_2 = BasicConv2d(448, 384, kernel_size=3, padding=1)
        self.branch3x3dbl_3a = BasicConv2d(384, 384, kernel_size=(1, 3), padding=(0, 1))
        self.branch3x3dbl_3b = BasicConv2d(384, 384, kernel_size=(3, 1), padding=(1, 0))
        self.branch_pool = BasicConv2d(cin, 192, kernel_size=1)

    def forward(self, x):
        b1 = self.branch1x1(x)
        s = self.branch3x3_1(x)
        b3 = torch.cat([self.branch3x3_2a(s), self.branch3x3_2b(s)], 1)
        d = self.branch3x3dbl_2(self.branch3x3dbl_1(x))
        bd = torch.cat([self.branch3x3dbl_3a(d), self.branch3x3dbl_3b(d)], 1)
        bp = self.branch_pool(F.avg_pool2d(x, kernel_size=3, stride=1, padding=1))
        return torch.cat([b1, b3, bd, bp], 1)


class InceptionAux(nn.Module):
    """Only for the state dict's names and shapes: the converter must drop it."""

    def __init__(self, cin, num_classes):
        super().__init__()
        self.conv0 = BasicConv2d(cin, 128, kernel_size=1)
        self.conv1 = BasicConv2d(128, 768, kernel_size=5)
        self.fc = nn.Linear(768, num_classes)


class Inception3(nn.Module):
    def __init__(self, num_classes=1000):
        super().__init__()
        self.Conv2d_1a_3x3 = BasicConv2d(3, 32, kernel_size=3, stride=2)
        self.Conv2d_2a_3x3 = BasicConv2d(32, 32, kernel_size=3)
        self.Conv2d_2b_3x3 = BasicConv2d(32, 64, kernel_size=3, padding=1)
        self.Conv2d_3b_1x1 = BasicConv2d(64, 80, kernel_size=1)
        self.Conv2d_4a_3x3 = BasicConv2d(80, 192, kernel_size=3)
        self.Mixed_5b = InceptionA(192, pool_features=32)
        self.Mixed_5c = InceptionA(256, pool_features=64)
        self.Mixed_5d = InceptionA(288, pool_features=64)
        self.Mixed_6a = InceptionB(288)
        self.Mixed_6b = InceptionC(768, channels_7x7=128)
        self.Mixed_6c = InceptionC(768, channels_7x7=160)
        self.Mixed_6d = InceptionC(768, channels_7x7=160)
        self.Mixed_6e = InceptionC(768, channels_7x7=192)
        self.AuxLogits = InceptionAux(768, num_classes)
        self.Mixed_7a = InceptionD(768)
        self.Mixed_7b = InceptionE(1280)
        self.Mixed_7c = InceptionE(2048)
        self.fc = nn.Linear(2048, num_classes)

    def pool3(self, images, size):
        """The reference's FID features of images (N, 3, H, W) in [0, 1]."""
        x = F.interpolate(images, size=(size, size), mode="bilinear", align_corners=False)
        x = 2 * x - 1
        x = self.Conv2d_2b_3x3(self.Conv2d_2a_3x3(self.Conv2d_1a_3x3(x)))
        x = F.max_pool2d(x, kernel_size=3, stride=2)
        x = self.Conv2d_4a_3x3(self.Conv2d_3b_1x1(x))
        x = F.max_pool2d(x, kernel_size=3, stride=2)
        for block in (self.Mixed_5b, self.Mixed_5c, self.Mixed_5d, self.Mixed_6a, self.Mixed_6b,
                      self.Mixed_6c, self.Mixed_6d, self.Mixed_6e, self.Mixed_7a, self.Mixed_7b,
                      self.Mixed_7c):
            x = block(x)
        return F.adaptive_avg_pool2d(x, (1, 1)).flatten(1)


def randomise(model):
    """He-scaled convolutions and batch norms away from the identity, so that activations stay
    O(1) through the 94 layers and every folded term matters."""
    for module in model.modules():
        if isinstance(module, nn.Conv2d):
            fan_in = module.in_channels * module.kernel_size[0] * module.kernel_size[1]
            nn.init.normal_(module.weight, std=(2.0 / fan_in) ** 0.5)
        elif isinstance(module, nn.BatchNorm2d):
            nn.init.uniform_(module.weight, 0.7, 1.3)
            nn.init.uniform_(module.bias, -0.2, 0.2)
            module.running_mean.uniform_(-0.2, 0.2)
            module.running_var.uniform_(0.6, 1.5)
            module.num_batches_tracked.fill_(1000)


def frechet_distance(a, b, trace_root_form):
    """FID of two feature sets (rows are samples) in float64 NumPy, tr sqrt(S1 S2) either from
    the eigenvalues of the non-symmetric product S1 S2 ("product", the reference's sqrtm in
    spirit) or as the nuclear norm (sum of singular values, by SVD) of K = A1 A2^T with
    A = (X - mean) / sqrt(N - 1) ("nuclear")."""
    mu1, mu2 = a.mean(0), b.mean(0)
    s1, s2 = np.cov(a, rowvar=False), np.cov(b, rowvar=False)
    if trace_root_form == "product":
        eigenvalues = np.linalg.eigvals(s1 @ s2)
        trace_root = np.sqrt(np.clip(eigenvalues.real, 0, None)).sum()
    else:
        a1 = (a - mu1) / np.sqrt(len(a) - 1)
        a2 = (b - mu2) / np.sqrt(len(b) - 1)
        trace_root = np.linalg.svd(a1 @ a2.T, compute_uv=False).sum()
    return float(((mu1 - mu2) ** 2).sum() + np.trace(s1) + np.trace(s2) - 2 * trace_root)


def make(folder):
    torch.manual_seed(10)
    model = Inception3()
    randomise(model)
    torch.save(model.state_dict(), f"{folder}/inception_v3.pth")
    for k, (h, w) in enumerate(IMAGE_SHAPES):
        np.save(f"{folder}/image_{k}.npy", torch.rand(h, w, 3).numpy())
    rng = np.random.default_rng(3)
    # Fewer samples than dimensions (the evaluation's case), and more (the statistics form).
    mixing = rng.normal(size=(64, 64))
    for name, rows, shift in (("few_a", 12, 0.0), ("few_b", 10, 0.3), ("many_a", 90, 0.0),
                              ("many_b", 80, 0.2)):
        np.save(f"{folder}/{name}.npy",
                (rng.normal(size=(rows, 64)) @ mixing * 0.1 + shift).astype(np.float32))


def compare(folder):
    model = Inception3()
    model.load_state_dict(torch.load(f"{folder}/inception_v3.pth"))
    model = model.double().eval()
    failures = 0

    def check(name, error, tolerance):
        nonlocal failures
        status = "ok" if error <= tolerance else "FAIL"
        failures += error > tolerance
        print(f"{status:4} {name}: {error:.3g} (tolerance {tolerance:g})")

    images = [torch.from_numpy(np.load(f"{folder}/image_{k}.npy")).double().permute(2, 0, 1)[None]
              for k in range(len(IMAGE_SHAPES))]
    with torch.no_grad():
        for suffix, size, count in (("reduced", REDUCED_SIZE, len(images)), ("full", FULL_SIZE, 1)):
            reference = torch.cat([model.pool3(i, size) for i in images[:count]]).numpy()
            ours = np.load(f"{folder}/ours_features_{suffix}.npy")
            error = np.abs(ours - reference).max() / np.abs(reference).max()
            check(f"pool3 features at {size}², {count} images, max |ours - torch| / max |torch|",
                  error, FEATURE_TOLERANCE)
    ours_fid = np.loadtxt(f"{folder}/ours_fid.txt")
    sets = {n: np.load(f"{folder}/{n}.npy").astype(np.float64)
            for n in ("few_a", "few_b", "many_a", "many_b")}
    # With N < d, Σ1·Σ2 (or √Σ1·Σ2·√Σ1) has d − N + 1 zero eigenvalues that a d × d solver
    # returns as noise of ~1e-16 of the largest; their square roots add ~1e-9 each, so the d × d
    # forms (numpy's product, our statistics form) are checked more loosely there. That noise is
    # why evaluate uses the sample form.
    cases = [("N < d, sample form", "few_a", "few_b", ours_fid[0], "nuclear", FID_TOLERANCE),
             ("N < d, sample form", "few_a", "few_b", ours_fid[0], "product", SINGULAR_TOLERANCE),
             ("N < d, statistics form", "few_a", "few_b", ours_fid[1], "nuclear",
              SINGULAR_TOLERANCE),
             ("N > d, automatic (statistics form)", "many_a", "many_b", ours_fid[2], "product",
              FID_TOLERANCE),
             ("N > d, automatic (statistics form)", "many_a", "many_b", ours_fid[2], "nuclear",
              FID_TOLERANCE),
             ("a set against itself", "many_a", "many_a", ours_fid[3], "product", FID_TOLERANCE)]
    for name, a, b, value, form, tolerance in cases:
        reference = frechet_distance(sets[a], sets[b], form)
        error = abs(value - reference) / max(abs(reference), 1.0)
        check(f"FID {name}: ours {value:.10g}, numpy ({form}) {reference:.10g}, relative error",
              error, tolerance)
    if failures:
        sys.exit(1)
    print("Inception-v3 pool3 features and FID match the PyTorch / NumPy re-implementation")


if __name__ == "__main__":
    {"make": make, "compare": compare}[sys.argv[1]](sys.argv[2])
