#!/usr/bin/env python3
"""Compares what metrics_parity_dump wrote with a NumPy re-implementation (float64) of the
evaluation metrics' definitions (docs/evaluation.md). Run with Debian's python3 (numpy).

Usage: metrics_parity.py FOLDER
"""
import sys

import numpy as np

TOLERANCE = 1e-5  # relative to max(1, |value|)
folder = sys.argv[1]
failures = []


def load(name):
    return np.load(f"{folder}/{name}.npy").astype(np.float64)


def load_value(name):
    hi, lo = load(name)
    return hi + lo


def compare(name, reference):
    ours = load_value(name) if np.load(f"{folder}/{name}.npy").shape == (2,) else load(name)
    error = np.max(np.abs(np.asarray(ours) - reference)) / max(1.0, np.max(np.abs(reference)))
    status = "ok" if error <= TOLERANCE else "FAIL"
    print(f"{status} {name}: relative error {error:.2e}")
    if error > TOLERANCE:
        failures.append(name)


a, b, region = load("image_a"), load("image_b"), load("region")[..., 0] > 0.5

# PSNR over region pixels and channels, peak 1.
mse = np.mean((a[region] - b[region]) ** 2)
compare("psnr", 10 * np.log10(1 / max(mse, 1e-10)))

# SSIM: 11x11 Gaussian window (sigma 1.5), clipped at the border and renormalised.
g = np.exp(-((np.arange(11) - 5) ** 2) / (2 * 1.5 ** 2))
window = np.outer(g, g)
h, w, channels = a.shape
values = []
for y, x in zip(*np.nonzero(region)):
    y0, y1, x0, x1 = max(0, y - 5), min(h, y + 6), max(0, x - 5), min(w, x + 6)
    k = window[y0 - y + 5:y1 - y + 5, x0 - x + 5:x1 - x + 5]
    k = k / k.sum()
    for c in range(channels):
        pa, pb = a[y0:y1, x0:x1, c], b[y0:y1, x0:x1, c]
        ma, mb = (k * pa).sum(), (k * pb).sum()
        va, vb = (k * pa * pa).sum() - ma ** 2, (k * pb * pb).sum() - mb ** 2
        cov = (k * pa * pb).sum() - ma * mb
        c1, c2 = 0.01 ** 2, 0.03 ** 2
        values.append((2 * ma * mb + c1) * (2 * cov + c2) / ((ma ** 2 + mb ** 2 + c1) * (va + vb + c2)))
compare("ssim", np.mean(values))

# Mask IoU (method-reference §8).
mi, mp = load("mask_a")[..., 0], load("mask_b")[..., 0]
compare("mask_iou", (mi * mp).sum() / (mi + mp - mi * mp).sum())

# Chamfer-L2 and F-score@tau from squared distances.
ab, ba = load("a_to_b"), load("b_to_a")
compare("chamfer_l2", ab.mean() + ba.mean())
for k, tau in enumerate([0.01, 0.02, 0.05]):
    p, r = np.mean(ab < tau * tau), np.mean(ba < tau * tau)
    compare(f"fscore_{k}", 0 if p + r == 0 else 2 * p * r / (p + r))

# Least-squares line of log10 y on log10 x.
xy = load("fit_points")
lx, ly = np.log10(xy[:, 0]), np.log10(xy[:, 1])
slope, intercept = np.polyfit(lx, ly, 1)
compare("fit_slope", slope)
compare("fit_intercept", intercept)
compare("fit_r_squared", np.corrcoef(lx, ly)[0, 1] ** 2)


# Alignment: X' = R_gt^T (qrot(q_rec, s_rec X) + t_rec - t_gt) / s_gt (raw q_rec, unit q_gt).
def qrot(q, v):
    w, u = q[0], q[1:]
    return v + 2 * (w * np.cross(u, v) + np.cross(u, np.cross(u, v)))


vertices, cameras = load("vertices"), load("cameras")
rec, gt = cameras
camera_space = qrot(rec[3:], rec[0] * vertices) + np.array([rec[1], rec[2], 0])
q = gt[3:] / np.linalg.norm(gt[3:])
# R^T v is the rotation by the conjugate quaternion.
aligned = qrot(np.array([q[0], -q[1], -q[2], -q[3]]), camera_space - np.array([gt[1], gt[2], 0])) / gt[0]
compare("aligned", aligned)

if failures:
    print("FAILED:", ", ".join(failures))
    sys.exit(1)
