#!/usr/bin/python3
"""The PyTorch peer of bench/bench_training.cpp: the same detectors, data size, batches, loss
and optimiser, so the two epoch times can be compared in one run. Also measures the machine's
single-precision GEMM rate through numpy (OpenBLAS sgemm) as the roofline for GFLOP/s."""
import sys
import time

import numpy as np
import torch

threads = int(sys.argv[1]) if len(sys.argv) > 1 else 2
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
torch.set_num_threads(threads)
torch.manual_seed(0)
print(f"torch={torch.__version__} threads={torch.get_num_threads()} "
      f"blas={np.__config__.get_info('blas_opt_info').get('libraries', ['?']) if hasattr(np.__config__, 'get_info') else '?'}")

def median(times):
    times = sorted(times)
    return times[len(times) // 2]

# Roofline: sgemm 2048^3 through numpy/OpenBLAS.
a = np.random.rand(2048, 2048).astype(np.float32)
b = np.random.rand(2048, 2048).astype(np.float32)
a @ b
ts = []
for _ in range(5):
    t0 = time.perf_counter()
    a @ b
    ts.append(time.perf_counter() - t0)
print(f"sgemm 2048 gflops={2 * 2048**3 / median(ts) / 1e9:.1f}")

trajectories, length = 200, 200
for F in (256, 2048):
    x = torch.randn(trajectories, length, F)
    y = torch.zeros(trajectories, length)
    y[1::2, length // 2 + 1:] = 1.0
    for kind in ("mlp", "lstm"):
        if kind == "mlp":
            net = torch.nn.Sequential(torch.nn.Linear(F, 256), torch.nn.ReLU(), torch.nn.Linear(256, 1))
            params = list(net.parameters())
        else:
            lstm = torch.nn.LSTM(F, 256, batch_first=True)
            head = torch.nn.Linear(256, 1)
            params = list(lstm.parameters()) + list(head.parameters())
        opt = torch.optim.Adam(params, lr=1e-3)
        flat_x = x.reshape(-1, F)
        flat_y = y.reshape(-1)
        weight = torch.full((trajectories * length,), 1.0 / length)

        def epoch():
            if kind == "mlp":
                order = torch.randperm(flat_x.shape[0])
                for start in range(0, flat_x.shape[0], 512):
                    idx = order[start:start + 512]
                    w = weight[idx] / weight[idx].sum()
                    logits = net(flat_x[idx]).squeeze(-1)
                    loss = (torch.nn.functional.binary_cross_entropy_with_logits(logits, flat_y[idx], reduction="none") * w).sum()
                    opt.zero_grad()
                    loss.backward()
                    opt.step()
            else:
                order = torch.randperm(trajectories)
                for start in range(0, trajectories, 16):
                    idx = order[start:start + 16]
                    out, _ = lstm(x[idx])
                    logits = head(out).squeeze(-1)
                    loss = torch.nn.functional.binary_cross_entropy_with_logits(logits, y[idx], reduction="none").mean(dim=1).mean()
                    opt.zero_grad()
                    loss.backward()
                    opt.step()

        ts = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            epoch()
            ts.append(time.perf_counter() - t0)
        print(f"train {kind} F={F} epoch_ms median={1000 * median(ts):.1f}")
        sys.stdout.flush()
