#!/usr/bin/env python3
"""A PyTorch re-implementation of the ConvMesh generator as method-reference §2.1 and Appendix A
describe it (module names and state-dict layout of the official code, spectral norm through
torch.nn.utils.spectral_norm, BatchNorm2d without affine + per-sample γ/β), in a small
configuration. Writes, into FOLDER:
- checkpoint_latest.pth in the official layout (generator_running_avg, generator, epoch,
  iteration), after three training-mode passes that move the running statistics and u/v;
- z.npy, classes.npy and the eval-mode outputs expected_texture.npy / expected_mesh_map.npy;
- upstream_texture.npy / upstream_mesh_map.npy and expected_z_gradient.npy, the vector–Jacobian
  product of ⟨texture, upstream⟩ + ⟨mesh, upstream⟩ with respect to z, and
  expected_gradient_<name>.npy for some weights;
- expected_train_{texture,mesh_map,z_gradient}.npy: the same with batch statistics.
Run with Debian's python3 (python3-torch). Usage: reference_generator.py FOLDER
"""
import os
import sys

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn
from torch.nn.utils import spectral_norm

SLOPE = 0.2
# Weight gradients compared with ours (the spectrally normalised kernels are not: PyTorch's
# gradient is w.r.t. weight_orig, ours w.r.t. the folded kernel).
CHECKED_WEIGHTS = ["emb_class.weight", "fc.weight", "blk3b.norm2.fc_gamma.weight",
                   "blk3_mesh.norm1.fc_beta.bias", "conv_final.weight", "conv_mesh.weight",
                   "conv_mesh.bias"]


def replicate_x(x, amount):
    return F.pad(x, (amount, amount, 0, 0), mode="replicate")


class ConditionalBN(nn.Module):
    def __init__(self, channels, code):
        super().__init__()
        self.norm = nn.BatchNorm2d(channels, affine=False)
        self.fc_gamma = nn.Linear(code, channels)
        self.fc_beta = nn.Linear(code, channels)

    def forward(self, x, w):
        gamma = self.fc_gamma(w)[:, :, None, None]
        beta = self.fc_beta(w)[:, :, None, None]
        return self.norm(x) * (1 + gamma) + beta


class ResBlockUp(nn.Module):
    def __init__(self, cin, cout, code):
        super().__init__()
        middle = min(cin, cout)
        self.conv1 = spectral_norm(nn.Conv2d(cin, middle, 3, padding=(1, 0), bias=False))
        self.conv2 = spectral_norm(nn.Conv2d(middle, cout, 3, padding=(1, 0), bias=False))
        self.norm1 = ConditionalBN(middle, code)
        self.norm2 = ConditionalBN(cout, code)
        self.shortcut = spectral_norm(nn.Conv2d(cin, cout, 1, bias=False)) if cin != cout else None

    def forward(self, x, w):
        h = F.leaky_relu(self.norm1(self.conv1(replicate_x(x, 1)), w), SLOPE)
        h = F.leaky_relu(self.norm2(self.conv2(replicate_x(h, 1)), w), SLOPE)
        return h + (self.shortcut(x) if self.shortcut is not None else x)


def symmetrize(x):
    n = x.shape[3]
    flipped = torch.flip(x, [3])
    return torch.cat([flipped[..., n // 2:], x, flipped[..., : n // 2]], dim=3)


def adjust_poles(x):
    top = x[:, :, :1].mean(dim=3, keepdim=True).expand_as(x[:, :, :1])
    bottom = x[:, :, -1:].mean(dim=3, keepdim=True).expand_as(x[:, :, -1:])
    return torch.cat([top, x[:, :, 1:-1], bottom], dim=2)


class Generator(nn.Module):
    def __init__(self, latent, classes, mesh_resolution, widths):
        super().__init__()
        code = 2 * latent
        self.base = (widths[0], mesh_resolution // 4, mesh_resolution // 8)
        self.emb_class = nn.Embedding(classes, latent)
        self.fc = nn.Linear(code, widths[0] * self.base[1] * self.base[2])
        self.blk1 = ResBlockUp(widths[0], widths[1], code)
        self.blk2 = ResBlockUp(widths[1], widths[2], code)
        self.blk3a = ResBlockUp(widths[2], widths[3], code)
        self.blk3b = ResBlockUp(widths[3], widths[4], code)
        self.blk4 = ResBlockUp(widths[4], widths[5], code)
        self.blk5 = ResBlockUp(widths[5], widths[6], code)
        self.blk6 = ResBlockUp(widths[6], widths[7], code)
        self.conv_final = nn.Conv2d(widths[7], 3, 5, padding=(2, 0))
        self.blk3_mesh = ResBlockUp(widths[2], widths[8], code)
        self.conv_mesh = nn.Conv2d(widths[8], 3, 5, padding=(2, 0))
        nn.init.zeros_(self.conv_mesh.weight)
        nn.init.zeros_(self.conv_mesh.bias)

    def forward(self, z, classes):
        w = torch.cat([z, self.emb_class(classes[:, 0])], dim=1)
        x = self.fc(w).view(-1, *self.base)
        up = lambda t: F.interpolate(t, scale_factor=2, mode="nearest")
        x = up(self.blk2(up(self.blk1(x, w)), w))
        t = x
        for block in (self.blk3a, self.blk3b, self.blk4, self.blk5):
            t = up(block(t, w))
        t = F.leaky_relu(self.blk6(t, w), SLOPE)
        texture = symmetrize(torch.tanh(self.conv_final(replicate_x(t, 2))))
        m = F.leaky_relu(self.blk3_mesh(x, w), SLOPE)
        mesh = symmetrize(adjust_poles(self.conv_mesh(replicate_x(m, 2))))
        return texture, mesh


def main():
    folder = sys.argv[1]
    os.makedirs(folder, exist_ok=True)
    torch.set_num_threads(1)
    torch.manual_seed(5)
    latent, classes = 8, 5
    # blk5 and blk6 (16 channels at 64 × 32 and 128 × 64) are large enough for our Winograd
    # path, conv_final (16 → 3) takes the direct few-output kernel: both are checked here.
    generator = Generator(latent, classes, 8, [16, 16, 12, 12, 8, 16, 16, 16, 6])
    with torch.no_grad():
        generator.conv_mesh.weight.normal_(0, 0.05)
        generator.conv_mesh.bias.normal_(0, 0.05)
    generator.train()
    with torch.no_grad():
        for _ in range(3):
            generator(torch.randn(4, latent), torch.randint(0, classes, (4, 1)))
    generator.eval()
    state = generator.state_dict()
    torch.save({"generator_running_avg": state, "generator": state, "epoch": 0, "iteration": 0},
               f"{folder}/checkpoint_latest.pth")

    z = torch.randn(3, latent, requires_grad=True)
    labels = torch.tensor([[0], [2], [4]])
    texture, mesh = generator(z, labels)
    upstream_texture = torch.randn_like(texture)
    upstream_mesh = torch.randn_like(mesh)
    loss = (texture * upstream_texture).sum() + (mesh * upstream_mesh).sum()
    parameters = dict(generator.named_parameters())
    gradients = torch.autograd.grad(loss, [z] + [parameters[n] for n in CHECKED_WEIGHTS])
    z_gradient = gradients[0]
    save = lambda name, t: np.save(f"{folder}/{name}.npy", t.detach().numpy())
    for name, gradient in zip(CHECKED_WEIGHTS, gradients[1:]):
        save(f"expected_gradient_{name}", gradient)
    # Batch statistics (training), with the spectral norms still folding the stored u, v.
    for module in generator.modules():
        if isinstance(module, nn.BatchNorm2d):
            module.train()
    train_texture, train_mesh = generator(z, labels)
    (train_z_gradient,) = torch.autograd.grad((train_texture * upstream_texture).sum()
                                              + (train_mesh * upstream_mesh).sum(), z)
    save("expected_train_texture", train_texture)
    save("expected_train_mesh_map", train_mesh)
    save("expected_train_z_gradient", train_z_gradient)
    save("z", z)
    np.save(f"{folder}/classes.npy", labels[:, 0].numpy().astype(np.int64))
    save("expected_texture", texture)
    save("expected_mesh_map", mesh)
    save("upstream_texture", upstream_texture)
    save("upstream_mesh_map", upstream_mesh)
    save("expected_z_gradient", z_gradient)
    print(f"wrote {folder}: {len(state)} state-dict entries, texture {tuple(texture.shape)}, "
          f"mesh {tuple(mesh.shape)}")


if __name__ == "__main__":
    main()
