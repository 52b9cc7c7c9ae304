#!/usr/bin/env python3
"""PyTorch CPU peer of bench/generator_bench.cpp: the same official-size ConvMesh generator
(tests/parity/reference_generator.py, 13.06 M parameters, 512² texture, eval mode) with Debian's
torch 1.13 (oneDNN), forward and forward + VJP to z at batch 1 and 8, on N threads (default 2).
Prints ms per call (median of the repetitions) and GFLOP/s from the same FLOP count as ours.
With `conv` as the second argument, the single convolutions of generator_bench's BM_Conv and
BM_ConvInputGradient instead (replicate x padding by F.pad, zero y padding by the conv, batch 1).

Run with glibc's allocator tuned as our benchmark tunes it (build-notes pitfall 7):
  MALLOC_MMAP_MAX_=0 MALLOC_TRIM_THRESHOLD_=1073741824 /usr/bin/python3 bench/generator_torch_peer.py
"""
import os
import statistics
import sys
import time

import torch

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "parity"))
import reference_generator as ref  # noqa: E402

THREADS = int(sys.argv[1]) if len(sys.argv) > 1 else 2
FORWARD_GFLOP_PER_SAMPLE = 66.55  # Generator::forward_flops_per_sample() of the official config


def timed(function, repetitions, clock=time.perf_counter, summary=statistics.median):
    function()  # warm-up: allocations, oneDNN primitive cache
    times = []
    for _ in range(repetitions):
        start = clock()
        function()
        times.append(clock() - start)
    return summary(times)


# generator_bench's BM_Conv shapes: in, out, kernel, height, width.
CONV_SHAPES = [(128, 128, 3, 256, 128), (256, 256, 3, 64, 32), (128, 64, 3, 512, 256),
               (64, 3, 5, 512, 256)]


def conv_main():
    torch.set_num_threads(THREADS)
    torch.manual_seed(1)
    print(f"torch {torch.__version__}, {THREADS} threads, single convolutions, batch 1")
    for cin, cout, k, h, w in CONV_SHAPES:
        conv = torch.nn.Conv2d(cin, cout, k, padding=(k // 2, 0), bias=False)
        x = torch.randn(1, cin, h, w)
        pad = k // 2
        gflop = 2.0 * cout * cin * k * k * h * w * 1e-9

        def forward():
            with torch.no_grad():
                conv(torch.nn.functional.pad(x, (pad, pad, 0, 0), mode="replicate"))

        code = x.clone().requires_grad_(True)
        y = conv(torch.nn.functional.pad(code, (pad, pad, 0, 0), mode="replicate"))
        upstream = torch.randn_like(y)
        for p in conv.parameters():
            p.requires_grad_(False)

        def input_gradient():
            out = conv(torch.nn.functional.pad(code, (pad, pad, 0, 0), mode="replicate"))
            torch.autograd.grad([out], [code], [upstream])

        # Minimum process CPU time (all threads), as generator_bench's figures on a shared
        # machine are read; the input gradient's run includes a forward (autograd needs the
        # graph), which is subtracted.
        cpu = dict(clock=time.process_time, summary=min)
        seconds = timed(forward, 10, **cpu)
        backward_seconds = timed(input_gradient, 10, **cpu) - seconds
        print(f"conv {cin}->{cout} {k}x{k} at {h}x{w}: forward {seconds * 1e3:7.2f} ms CPU "
              f"({gflop / seconds:6.1f} GFLOP/s), input gradient {backward_seconds * 1e3:7.2f} ms")


def main():
    if len(sys.argv) > 2 and sys.argv[2] == "conv":
        conv_main()
        return
    torch.set_num_threads(THREADS)
    torch.manual_seed(1)
    generator = ref.Generator(64, 200, 32, [512, 512, 256, 256, 256, 128, 128, 64, 64]).eval()
    print(f"torch {torch.__version__}, {THREADS} threads, "
          f"{sum(p.numel() for p in generator.parameters()) / 1e6:.2f} M parameters")
    for batch in (1, 8):
        z = torch.randn(batch, 64)
        labels = (torch.arange(batch) * 17 % 200)[:, None]
        repetitions = 5 if batch == 1 else 3

        def forward():
            with torch.no_grad():
                generator(z, labels)

        def forward_vjp():
            code = z.clone().requires_grad_(True)
            texture, mesh = generator(code, labels)
            torch.autograd.grad([texture, mesh], [code],
                                [torch.ones_like(texture), torch.ones_like(mesh)])

        for name, function, factor in (("forward", forward, 1), ("forward+VJP(z)", forward_vjp, 2)):
            seconds = timed(function, repetitions)
            gflops = factor * FORWARD_GFLOP_PER_SAMPLE * batch / seconds
            print(f"{name:16s} batch {batch}: {seconds * 1e3:9.1f} ms  {gflops:6.1f} GFLOP/s")


if __name__ == "__main__":
    main()
