#!/usr/bin/env python3
"""The ablation table of docs/results.md from the evaluate folders that bench/ablations_val.sh
writes: per variant and metric, the variant's mean over the items it shares with the baseline,
the mean paired difference (variant − baseline) and the paired wins / losses of the variant
(ties count for neither; for Chamfer-L2 lower is better). Standard library only.

Usage: ablation_table.py OUT [VARIANT...]   (default: every OUT/*/items/ but baseline's)
"""
import json
import os
import sys

# (column, how to read it from an item's metrics, higher is better)
METRICS = [
    ("mask IoU (input)", lambda m: m["mask_iou_input"], True),
    ("mask IoU (GT)", lambda m: m["mask_iou_ground_truth"], True),
    ("Chamfer-L2 ↓", lambda m: m["chamfer_l2"], False),
    ("F@0.02", lambda m: next(f["fscore"] for f in m["fscores"] if f["threshold"] == 0.02), True),
    ("3D IoU*", lambda m: m["voxel_iou"]["iou"], True),
    ("view PSNR", lambda m: m["novel_views"]["psnr"], True),
    ("view SSIM", lambda m: m["novel_views"]["ssim"], True),
    ("view IoU", lambda m: m["novel_views"]["mask_iou"], True),
]


def items(folder):
    """The done items of an evaluate folder (items/*/item.json: also those of a run stopped
    before it wrote report.json)."""
    found = {}
    for item in sorted(os.listdir(os.path.join(folder, "items"))):
        path = os.path.join(folder, "items", item, "item.json")
        if os.path.exists(path):
            record = json.load(open(path))
            found[record["id"]] = record["metrics"]
    return found


def main():
    out = sys.argv[1]
    variants = sys.argv[2:] or sorted(
        d for d in os.listdir(out)
        if d != "baseline" and os.path.isdir(os.path.join(out, d, "items")))
    baseline = items(os.path.join(out, "baseline"))
    header = "| variant | items | " + " | ".join(name for name, _, _ in METRICS) + " |"
    print(header)
    print("|" + "---|" * (len(METRICS) + 2))
    means = []
    for name, read, _ in METRICS:
        values = [read(m) for m in baseline.values()]
        means.append(f"{sum(values) / len(values):.4g}")
    print(f"| baseline (reference objective) | {len(baseline)} | " + " | ".join(means) + " |")
    for variant in variants:
        ours = items(os.path.join(out, variant))
        common = sorted(set(ours) & set(baseline))
        if not common:
            print(f"| {variant} | 0 | " + " | ".join("not run" for _ in METRICS) + " |")
            continue
        cells = []
        for name, read, higher in METRICS:
            a = [read(ours[i]) for i in common]
            b = [read(baseline[i]) for i in common]
            wins = sum((x > y) if higher else (x < y) for x, y in zip(a, b))
            losses = sum((x < y) if higher else (x > y) for x, y in zip(a, b))
            diff = sum(x - y for x, y in zip(a, b)) / len(common)
            cells.append(f"{sum(a) / len(a):.4g} ({diff:+.3g}; {wins}–{losses})")
        print(f"| {variant} | {len(common)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
