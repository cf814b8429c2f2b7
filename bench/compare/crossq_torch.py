#!/usr/bin/python3
"""Plain Python PyTorch twin of one aprl environment step of CrossQ updates, for `aprl bench`.

What it measures (float32, CPU, Debian python3-torch 1.13, torch + standard library only):
  * "env_step": the mean time of one environment step of CrossQ updates
    (spec/crossq.md), measured as the wall time of 3 consecutive environment
    steps divided by 3, i.e. one full policy-delay cycle per sample, so every
    sample holds exactly one actor step. One environment step is: sample 256
    transitions from a replay buffer held in torch tensors (update ratio 1), one
    critic step, then, on every third critic step (a counter that runs across
    environment steps), one actor step and one temperature step, and finally one
    dynamics-model step on the same 256 transitions.
    Critic step: a' ~ pi(.|s') from the actor in eval mode (no grad); ONE forward
    pass of each critic in training mode over the concatenated 512-row batch
    [(s, a); (s', a')]; the output is split; y = r + 0.99 * mask *
    (min_k Q_k(s', a') - alpha * log pi(a'|s')), detached; loss = 0.5 * sum_k
    mean (y - Q_k(s, a))^2; one Adam step on both critics. No target networks,
    no gradient clipping.
    Actor step: actor in training mode on s, critics in eval mode and frozen;
    loss = mean(alpha * log pi - mean_k Q_k(s, a~) + 10 * sum_i max(0, |a_i| - 0.5)).
    Temperature step and dynamics step exactly as in droq_torch.py.
  * "critic_update": one critic step (actor sample, joint pass, Adam) on one 256
    batch (the batch is drawn before the clock starts).
Obs 59, action 12, batch 256; 2 critics 256-256 and an actor 256-256, all with
BatchRenorm1d (momentum 0.99, eps 1e-3, r_max 3, d_max 5) on the input and after
each hidden ReLU; no dropout, no LayerNorm. Actor, critics and temperature use
Adam(lr 1e-3, betas (0.5, 0.999)); the dynamics model (obs + f(obs, act),
256-256) uses Adam(3e-4). Batch renormalisation is plain batch normalisation
(r = 1, d = 0) for the first --renorm-warmup BRN training passes (default
5000); timing starts after 3 warm-up environment steps, so with the default the
timed steps are in the warm-up phase; --renorm-warmup 0 times renormalisation
(the cost is nearly the same). The code is written the way a typical PyTorch
user writes CrossQ (nn.Module, torch.optim.Adam, autograd), with no tuning.

How `aprl bench` uses it: it starts `python3 bench/compare/crossq_torch.py --serve
[--threads N]`, waits for the line
{"ready": true, "torch_version": ..., "threads": N, "algorithm": "crossq"},
then alternates its own timings with commands written to this script's stdin:
  env_step K       -> {"env_step_ms": [t1, ..., tK]}   (each t = 3 env steps / 3)
  critic_update K  -> {"critic_update_ms": [t1, ..., tK]}
  quit (or EOF)    -> exit 0
Each reply is one JSON line, flushed; times are wall ms (time.perf_counter).
Other modes: --reps R (one-shot, prints medians and all times as one JSON object)
and --check (a numerical self-test of BatchRenorm1d, then 200 env steps on
synthetic data; exit 1 unless the self-test passes, the dynamics loss falls by
>= 50% and the critic loss stays finite).
"""
import argparse
import json
import math
import statistics
import sys
import time

try:
    import torch
    import torch.nn as nn
    import torch.nn.functional as F
except ImportError:
    print("crossq_torch.py needs Debian's python3-torch (run it with /usr/bin/python3)", file=sys.stderr)
    sys.exit(2)

import droq_torch
from droq_torch import (OBS, ACT, BATCH, HIDDEN, GAMMA, TARGET_ENTROPY, INIT_ALPHA,
                        PENALTY_C, SOFT_LIMIT, make_buffer, sample)

CRITIC_LR = ACTOR_LR = ALPHA_LR = 1e-3
BETAS = (0.5, 0.999)
DYN_LR = droq_torch.LR  # 3e-4, default betas, as in droq_torch.py
POLICY_DELAY = 3
WARMUP = 5000  # BRN training passes of plain batch norm before renormalisation switches on
BRN_MOMENTUM, BRN_EPS, R_MAX, D_MAX = 0.99, 1e-3, 3.0, 5.0


class BatchRenorm1d(nn.Module):
    """Batch renormalisation (Ioffe 2017) over dim 0 of a (batch, features) input."""

    def __init__(self, num_features, warmup=WARMUP, momentum=BRN_MOMENTUM, eps=BRN_EPS,
                 r_max=R_MAX, d_max=D_MAX):
        super().__init__()
        self.warmup, self.momentum, self.eps = warmup, momentum, eps
        self.r_max, self.d_max = r_max, d_max
        self.weight = nn.Parameter(torch.ones(num_features))
        self.bias = nn.Parameter(torch.zeros(num_features))
        self.register_buffer("running_mean", torch.zeros(num_features))
        self.register_buffer("running_var", torch.ones(num_features))
        self.register_buffer("steps", torch.tensor(0, dtype=torch.long))

    def forward(self, x):
        if not self.training:
            x_hat = (x - self.running_mean) / (self.running_var + self.eps).sqrt()
            return self.weight * x_hat + self.bias
        var_b, mu_b = torch.var_mean(x, dim=0, unbiased=False)
        sigma_b = (var_b + self.eps).sqrt()
        x_hat = (x - mu_b) / sigma_b
        if int(self.steps) >= self.warmup:
            with torch.no_grad():  # r and d are constants for autograd (stop-gradient)
                sigma_r = (self.running_var + self.eps).sqrt()
                r = (sigma_b / sigma_r).clamp(1.0 / self.r_max, self.r_max)
                d = ((mu_b - self.running_mean) / sigma_r).clamp(-self.d_max, self.d_max)
            x_hat = x_hat * r + d
        with torch.no_grad():  # after r and d: they use the statistics before this update
            self.running_mean.mul_(self.momentum).add_(mu_b, alpha=1.0 - self.momentum)
            self.running_var.mul_(self.momentum).add_(var_b, alpha=1.0 - self.momentum)
            self.steps += 1
        return self.weight * x_hat + self.bias


class Actor(droq_torch.Actor):
    """droq_torch.py's Actor (mean / log-std heads, tanh-Gaussian sample()) with a BRN trunk."""

    def __init__(self, warmup):
        super().__init__()
        self.trunk = nn.Sequential(
            BatchRenorm1d(OBS, warmup), nn.Linear(OBS, HIDDEN), nn.ReLU(), BatchRenorm1d(HIDDEN, warmup),
            nn.Linear(HIDDEN, HIDDEN), nn.ReLU(), BatchRenorm1d(HIDDEN, warmup))


def critic_net(warmup):
    return nn.Sequential(
        BatchRenorm1d(OBS + ACT, warmup),
        nn.Linear(OBS + ACT, HIDDEN), nn.ReLU(), BatchRenorm1d(HIDDEN, warmup),
        nn.Linear(HIDDEN, HIDDEN), nn.ReLU(), BatchRenorm1d(HIDDEN, warmup),
        nn.Linear(HIDDEN, 1))


class CrossQ:
    def __init__(self, warmup=WARMUP):
        self.actor = Actor(warmup)
        self.critics = nn.ModuleList([critic_net(warmup), critic_net(warmup)])
        self.dynamics = droq_torch.dynamics_net()
        self.log_alpha = torch.tensor(math.log(INIT_ALPHA), requires_grad=True)
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=ACTOR_LR, betas=BETAS)
        self.critic_opt = torch.optim.Adam(self.critics.parameters(), lr=CRITIC_LR, betas=BETAS)
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=ALPHA_LR, betas=BETAS)
        self.dyn_opt = torch.optim.Adam(self.dynamics.parameters(), lr=DYN_LR)
        self.critic_steps = 0  # policy-delay counter, across environment steps

    # Same code as droq_torch.py (they only use self.log_alpha/alpha_opt, self.dynamics/dyn_opt).
    temperature_step = droq_torch.DroQ.temperature_step
    dynamics_step = droq_torch.DroQ.dynamics_step

    def critic_step(self, obs, act, rew, mask, next_obs):
        alpha = self.log_alpha.exp().detach()
        self.actor.eval()
        with torch.no_grad():
            next_act, next_log_prob = self.actor.sample(next_obs)
        self.critics.train()
        n = obs.shape[0]
        x = torch.cat([torch.cat([obs, act], dim=-1), torch.cat([next_obs, next_act], dim=-1)], dim=0)
        qs = [net(x).squeeze(-1) for net in self.critics]  # one joint pass per critic
        q_now = [q[:n] for q in qs]
        q_next = [q[n:].detach() for q in qs]
        y = rew + GAMMA * mask * (torch.min(q_next[0], q_next[1]) - alpha * next_log_prob)
        loss = 0.5 * sum(((q - y) ** 2).mean() for q in q_now)
        self.critic_opt.zero_grad()
        loss.backward()
        self.critic_opt.step()
        return loss.item()

    def actor_step(self, obs):
        alpha = self.log_alpha.exp().detach()
        self.actor.train()
        self.critics.eval()
        for p in self.critics.parameters():
            p.requires_grad_(False)
        act, log_prob = self.actor.sample(obs)
        x = torch.cat([obs, act], dim=-1)
        q = torch.stack([net(x).squeeze(-1) for net in self.critics]).mean(0)
        penalty = PENALTY_C * (act.abs() - SOFT_LIMIT).clamp(min=0).sum(-1)
        loss = (alpha * log_prob - q + penalty).mean()
        self.actor_opt.zero_grad()
        loss.backward()
        self.actor_opt.step()
        for p in self.critics.parameters():
            p.requires_grad_(True)
        return -log_prob.mean().item()  # entropy estimate H


def env_step(agent, buffer):
    """One environment step of updates; returns (critic loss, dynamics loss)."""
    obs, act, rew, mask, next_obs = sample(buffer, BATCH)
    critic_loss = agent.critic_step(obs, act, rew, mask, next_obs)
    agent.critic_steps += 1
    if agent.critic_steps % POLICY_DELAY == 0:
        entropy = agent.actor_step(obs)
        agent.temperature_step(entropy)
    dyn_loss = agent.dynamics_step(obs, act, next_obs)
    return critic_loss, dyn_loss


def time_env_steps(agent, buffer, k):
    """k samples, each the mean time of POLICY_DELAY consecutive environment steps."""
    times = []
    for _ in range(k):
        t0 = time.perf_counter()
        for _ in range(POLICY_DELAY):
            env_step(agent, buffer)
        times.append((time.perf_counter() - t0) * 1e3 / POLICY_DELAY)
    return times


def brn_self_test():
    """Numerical checks of BatchRenorm1d against the formulas; returns a dict of failures (empty: ok)."""
    failures = {}
    gen = torch.Generator().manual_seed(1)
    n, f = 64, 7
    x = torch.randn(n, f, generator=gen) * 2.0 + 3.0

    def close(name, a, b, tol=1e-4):
        err = (a - b).abs().max().item()
        if not err <= tol:  # also catches NaN
            failures[name] = err

    def randomise(m):
        with torch.no_grad():
            m.weight.copy_(torch.rand(f, generator=gen) + 0.5)
            m.bias.copy_(torch.randn(f, generator=gen))
            m.running_mean.copy_(torch.randn(f, generator=gen) * 4.0)
            m.running_var.copy_(torch.rand(f, generator=gen) * 9.0 + 0.01)

    var_b, mu_b = x.var(0, unbiased=False), x.mean(0)

    # Eval mode: the running statistics, and no state change.
    m = BatchRenorm1d(f, warmup=0)
    randomise(m)
    rm, rv = m.running_mean.clone(), m.running_var.clone()
    m.eval()
    y = m(x)
    close("eval_formula", y, m.weight.detach() * (x - rm) / (rv + BRN_EPS).sqrt() + m.bias.detach())
    close("eval_no_update", torch.cat([m.running_mean, m.running_var]), torch.cat([rm, rv]), 0.0)
    if int(m.steps) != 0:
        failures["eval_steps"] = int(m.steps)

    # Training mode in the warm-up: plain batch norm (biased variance), gradients included.
    m = BatchRenorm1d(f, warmup=5)
    randomise(m)
    rm, rv = m.running_mean.clone(), m.running_var.clone()
    xg = x.clone().requires_grad_(True)
    m.train()
    y = m(xg)
    xr = x.clone().requires_grad_(True)
    w, b = m.weight.detach().clone().requires_grad_(True), m.bias.detach().clone().requires_grad_(True)
    y_ref = F.batch_norm(xr, None, None, w, b, training=True, eps=BRN_EPS)
    close("warmup_is_batch_norm", y, y_ref)
    g = torch.randn(n, f, generator=gen)
    (y * g).sum().backward()
    (y_ref * g).sum().backward()
    close("warmup_grad_x", xg.grad, xr.grad)
    close("warmup_grad_weight", m.weight.grad, w.grad)
    close("warmup_running_mean", m.running_mean, 0.99 * rm + 0.01 * mu_b, 1e-5)
    close("warmup_running_var", m.running_var, 0.99 * rv + 0.01 * var_b, 1e-5)
    if int(m.steps) != 1:
        failures["warmup_steps"] = int(m.steps)

    # Training mode after the warm-up: renormalisation with r, d from the pre-update running
    # statistics, clipped (the random running statistics make some features clip) and stop-gradient.
    m = BatchRenorm1d(f, warmup=0)
    randomise(m)
    with torch.no_grad():
        m.running_var[0], m.running_mean[1] = 0.01, -20.0  # force r = r_max and d = d_max
    rm, rv = m.running_mean.clone(), m.running_var.clone()
    xg = x.clone().requires_grad_(True)
    m.train()
    y = m(xg)
    sigma_b, sigma_r = (var_b + BRN_EPS).sqrt(), (rv + BRN_EPS).sqrt()
    r = (sigma_b / sigma_r).clamp(1 / R_MAX, R_MAX)
    d = ((mu_b - rm) / sigma_r).clamp(-D_MAX, D_MAX)
    if not (r[0].item() == R_MAX and d[1].item() == D_MAX):
        failures["renorm_test_setup"] = [r[0].item(), d[1].item()]
    xr = x.clone().requires_grad_(True)
    mu_x, var_x = xr.mean(0), xr.var(0, unbiased=False)
    y_ref = m.weight.detach() * ((xr - mu_x) / (var_x + BRN_EPS).sqrt() * r + d) + m.bias.detach()
    close("renorm_formula", y, y_ref)
    g = torch.randn(n, f, generator=gen)
    (y * g).sum().backward()
    (y_ref * g).sum().backward()
    close("renorm_grad_x", xg.grad, xr.grad, 1e-3)
    close("renorm_running_mean", m.running_mean, 0.99 * rm + 0.01 * mu_b, 1e-5)
    close("renorm_running_var", m.running_var, 0.99 * rv + 0.01 * var_b, 1e-5)
    return failures


def check(agent):
    brn_failures = brn_self_test()
    buffer = make_buffer(synthetic_dynamics=True)
    n_steps = 200
    losses = [env_step(agent, buffer) for _ in range(n_steps)]
    first = statistics.mean(d for _, d in losses[:5])
    last = statistics.mean(d for _, d in losses[-5:])
    critic_ok = all(math.isfinite(c) for c, _ in losses)
    # One BRN training pass per critic step (critics) and per actor step (actor).
    brn_steps = {"critic": int(agent.critics[0][0].steps), "actor": int(agent.actor.trunk[0].steps)}
    steps_ok = brn_steps == {"critic": n_steps, "actor": n_steps // POLICY_DELAY}
    ok = not brn_failures and steps_ok and critic_ok and last <= 0.5 * first
    print(json.dumps({"check": "pass" if ok else "fail", "algorithm": "crossq",
                      "brn_self_test": brn_failures or "pass", "brn_steps": brn_steps,
                      "renorm_warmup": agent.actor.trunk[0].warmup,
                      "dynamics_loss_first5": first, "dynamics_loss_last5": last,
                      "critic_loss_last": losses[-1][0], "critic_loss_finite": critic_ok,
                      "log_alpha": agent.log_alpha.item()}))
    return 0 if ok else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--serve", action="store_true", help="answer timing commands on stdin")
    mode.add_argument("--reps", type=int, help="one-shot: time this many of each measurement")
    mode.add_argument("--check", action="store_true", help="sanity self-check: BRN and the twin trains")
    parser.add_argument("--threads", type=int, help="torch.set_num_threads (default: torch's)")
    parser.add_argument("--renorm-warmup", type=int, default=WARMUP,
                        help="BRN training passes of plain batch norm before renormalisation (default %(default)s)")
    args = parser.parse_args()

    if args.threads:
        torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    agent = CrossQ(warmup=args.renorm_warmup)
    if args.check:
        return check(agent)

    buffer = make_buffer(synthetic_dynamics=False)
    for _ in range(POLICY_DELAY):  # warm-up: one full policy-delay cycle
        env_step(agent, buffer)
    info = {"torch_version": torch.__version__, "threads": torch.get_num_threads(), "algorithm": "crossq"}
    if args.serve:
        print(json.dumps({"ready": True, **info}), flush=True)
        return droq_torch.serve(agent, buffer, time_env_steps, droq_torch.time_critic_updates)
    env_ms = time_env_steps(agent, buffer, args.reps)
    critic_ms = droq_torch.time_critic_updates(agent, buffer, args.reps)
    print(json.dumps({**info, "renorm_warmup": args.renorm_warmup, "reps": args.reps,
                      "env_step_ms": {"median": statistics.median(env_ms), "times": env_ms},
                      "critic_update_ms": {"median": statistics.median(critic_ms), "times": critic_ms}}),
          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
