#!/usr/bin/env python3
# Needs Debian python3-torch (apt-get install python3-torch); run with /usr/bin/python3.
"""Anchor: what a PyTorch OpenAI-ES (Salimans et al. 2017, as their released code updates)
pays on this CPU for the same policy network and iteration as erl2d's ES learner
(rl/es_learner.h, `erl2d bench es`). One thread.

One update: the noise of every antithetic pair (one standard normal per weight, float32),
centred ranks of the 2 x pairs returns, g = sum_i (F+_i - F-_i) eps_i / (2 pairs), then Adam
(lr 0.01, eps 1e-8) on -g + 0.005 theta. Inference: one observation at a time through the tanh
MLP, normalised first (as a rollout step). Prints updates_per_s and infer_steps_per_s as JSON with
--json; use them as the denominators of ratios measured in the same run as erl2d's."""
import argparse, json, time
import torch, torch.nn as nn

p = argparse.ArgumentParser()
p.add_argument("--obs", type=int, default=24)
p.add_argument("--act", type=int, default=8)
p.add_argument("--hidden", type=int, default=64)
p.add_argument("--pairs", type=int, default=2)
p.add_argument("--repeats", type=int, default=200)
p.add_argument("--json", action="store_true")
a = p.parse_args()
torch.set_num_threads(1); torch.manual_seed(0)

net = nn.Sequential(nn.Linear(a.obs, a.hidden), nn.Tanh(), nn.Linear(a.hidden, a.hidden), nn.Tanh(),
                    nn.Linear(a.hidden, a.act))
theta = torch.nn.utils.parameters_to_vector(net.parameters()).detach().clone().requires_grad_(True)
opt = torch.optim.Adam([theta], lr=0.01, eps=1e-8)
n = 2 * a.pairs
returns = torch.randn(n, dtype=torch.float64)

def centred_ranks(x):
    r = torch.empty(len(x), dtype=torch.float64)
    r[torch.argsort(x, stable=True)] = torch.arange(len(x), dtype=torch.float64)
    return r / (len(x) - 1) - 0.5

def update():
    eps = torch.randn(a.pairs, theta.numel())
    shaped = centred_ranks(returns)
    w = shaped[0::2] - shaped[1::2]
    g = (w[:, None] * eps.double()).sum(0) / n
    opt.zero_grad()
    theta.grad = (-g + 0.005 * theta.detach().double()).float()
    opt.step()

for _ in range(10): update()  # warm-up
t0 = time.perf_counter()
for _ in range(a.repeats): update()
upd = a.repeats / (time.perf_counter() - t0)

mean, var = torch.zeros(a.obs), torch.ones(a.obs)
x = torch.randn(1, a.obs); k = 3000
with torch.no_grad():
    torch.nn.utils.vector_to_parameters(theta.detach(), net.parameters())
    t0 = time.perf_counter()
    for _ in range(k):
        net(((x - mean) / torch.sqrt(var + 1e-8)).clamp(-10, 10))
inf = k / (time.perf_counter() - t0)
out = {"torch": torch.__version__, "updates_per_s": upd, "infer_steps_per_s": inf, "parameters": theta.numel()}
print(json.dumps(out) if a.json else f"torch {torch.__version__}: {upd:.1f} ES updates/s, {inf:.0f} inference steps/s "
      f"({theta.numel()} weights, {a.pairs} pairs)")
