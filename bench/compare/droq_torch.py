#!/usr/bin/python3
"""Plain Python PyTorch twin of one aprl agent update, for `aprl bench`.

What it measures (float32, CPU, Debian python3-torch 1.13, torch + standard library only):
  * "env_step": one environment step of DroQ updates as aprl does it
    (spec/reference_behaviour.md §6.1-§6.4): sample 5120 = 20 x 256 transitions
    from a replay buffer held in torch tensors, then 20 x (critic step on slice k
    + Polyak 0.005 target update), then one actor step, one temperature step and
    one dynamics-model step on slice 19.
  * "critic_update": one critic step + Polyak update on one 256 slice (the slice
    is drawn before the clock starts).
Obs 59, action 12, batch 256, utd 20; 2 critics with Dropout(0.01) + LayerNorm,
dropout active in every critic call; Adam(3e-4) everywhere, critic gradients
clipped to global norm 100. The code is written the way a typical PyTorch user
writes DroQ (nn.Sequential, torch.optim.Adam, autograd), with no tuning.

How `aprl bench` uses it: it starts `python3 bench/compare/droq_torch.py --serve
[--threads N]`, waits for the line {"ready": true, "torch_version": ..., "threads": N},
then alternates its own timings with commands written to this script's stdin:
  env_step K       -> {"env_step_ms": [t1, ..., tK]}
  critic_update K  -> {"critic_update_ms": [t1, ..., tK]}
  quit (or EOF)    -> exit 0
Each reply is one JSON line, flushed; times are wall ms (time.perf_counter).
Other modes: --reps R (one-shot, prints medians and all times as one JSON object)
and --check (200 env steps on synthetic data; exit 1 unless the dynamics loss
falls by >= 50% and the critic loss stays finite).
"""
import argparse
import copy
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
    print("droq_torch.py needs Debian's python3-torch (run it with /usr/bin/python3)", file=sys.stderr)
    sys.exit(2)

OBS, ACT, BATCH, UTD = 59, 12, 256, 20
HIDDEN, LR, GAMMA, TAU = 256, 3e-4, 0.99, 0.005
TARGET_ENTROPY, INIT_ALPHA, GRAD_CLIP = -float(ACT), 0.1, 100.0
PENALTY_C, SOFT_LIMIT = 10.0, 0.5
BUFFER_SIZE = 10_000


class Actor(nn.Module):
    def __init__(self):
        super().__init__()
        self.trunk = nn.Sequential(nn.Linear(OBS, HIDDEN), nn.ReLU(),
                                   nn.Linear(HIDDEN, HIDDEN), nn.ReLU())
        self.mean = nn.Linear(HIDDEN, ACT)
        self.log_std = nn.Linear(HIDDEN, ACT)

    def sample(self, obs):
        """Reparameterised tanh-Gaussian sample and its log-prob (from the pre-tanh u)."""
        h = self.trunk(obs)
        mu, log_std = self.mean(h), self.log_std(h).clamp(-20.0, 2.0)
        std = log_std.exp()
        u = mu + std * torch.randn_like(mu)
        log_prob = (-0.5 * ((u - mu) / std) ** 2 - log_std - 0.5 * math.log(2 * math.pi)).sum(-1)
        log_prob = log_prob - (2 * (math.log(2) - u - F.softplus(-2 * u))).sum(-1)
        return torch.tanh(u), log_prob


def critic_net():
    return nn.Sequential(
        nn.Linear(OBS + ACT, HIDDEN), nn.Dropout(0.01), nn.LayerNorm(HIDDEN, eps=1e-6), nn.ReLU(),
        nn.Linear(HIDDEN, HIDDEN), nn.Dropout(0.01), nn.LayerNorm(HIDDEN, eps=1e-6), nn.ReLU(),
        nn.Linear(HIDDEN, 1))


def dynamics_net():
    """Residual dynamics model f: the prediction is obs + f(cat(obs, act))."""
    return nn.Sequential(nn.Linear(OBS + ACT, HIDDEN), nn.ReLU(),
                         nn.Linear(HIDDEN, HIDDEN), nn.ReLU(),
                         nn.Linear(HIDDEN, OBS))


class DroQ:
    def __init__(self):
        self.actor = Actor()
        self.critics = nn.ModuleList([critic_net(), critic_net()])
        self.targets = copy.deepcopy(self.critics)
        self.dynamics = dynamics_net()
        self.log_alpha = torch.tensor(math.log(INIT_ALPHA), requires_grad=True)
        for p in self.targets.parameters():
            p.requires_grad_(False)
        # train() mode everywhere: dropout is active in every critic call, targets included.
        for m in (self.actor, self.critics, self.targets, self.dynamics):
            m.train()
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=LR)
        self.critic_opt = torch.optim.Adam(self.critics.parameters(), lr=LR)
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=LR)
        self.dyn_opt = torch.optim.Adam(self.dynamics.parameters(), lr=LR)

    def q_values(self, nets, obs, act):
        x = torch.cat([obs, act], dim=-1)
        return [net(x).squeeze(-1) for net in nets]

    def critic_step(self, obs, act, rew, mask, next_obs):
        alpha = self.log_alpha.exp().detach()
        with torch.no_grad():
            next_act, next_log_prob = self.actor.sample(next_obs)
            q1_t, q2_t = self.q_values(self.targets, next_obs, next_act)
            y = rew + GAMMA * mask * (torch.min(q1_t, q2_t) - alpha * next_log_prob)
        q1, q2 = self.q_values(self.critics, obs, act)
        loss = 0.5 * (((q1 - y) ** 2).mean() + ((q2 - y) ** 2).mean())
        self.critic_opt.zero_grad()
        loss.backward()
        nn.utils.clip_grad_norm_(self.critics.parameters(), GRAD_CLIP)
        self.critic_opt.step()
        with torch.no_grad():
            for p, tp in zip(self.critics.parameters(), self.targets.parameters()):
                tp.mul_(1.0 - TAU).add_(p, alpha=TAU)
        return loss.item()

    def actor_step(self, obs):
        alpha = self.log_alpha.exp().detach()
        for p in self.critics.parameters():
            p.requires_grad_(False)
        act, log_prob = self.actor.sample(obs)
        q1, q2 = self.q_values(self.critics, obs, act)
        penalty = PENALTY_C * (act.abs() - SOFT_LIMIT).clamp(min=0).sum(-1)
        loss = (alpha * log_prob - 0.5 * (q1 + q2) + penalty).mean()
        self.actor_opt.zero_grad()
        loss.backward()
        self.actor_opt.step()
        for p in self.critics.parameters():
            p.requires_grad_(True)
        return -log_prob.mean().item()  # entropy estimate H

    def temperature_step(self, entropy):
        loss = self.log_alpha.exp() * (entropy - TARGET_ENTROPY)
        self.alpha_opt.zero_grad()
        loss.backward()
        self.alpha_opt.step()

    def dynamics_step(self, obs, act, next_obs):
        pred = obs + self.dynamics(torch.cat([obs, act], dim=-1))
        loss = F.mse_loss(pred, next_obs)
        self.dyn_opt.zero_grad()
        loss.backward()
        self.dyn_opt.step()
        return loss.item()


def make_buffer(synthetic_dynamics):
    obs = torch.randn(BUFFER_SIZE, OBS)
    act = torch.rand(BUFFER_SIZE, ACT) * 2 - 1
    if synthetic_dynamics:  # --check: a learnable world
        w = torch.randn(ACT, OBS)
        next_obs = obs + 0.1 * torch.tanh(act @ w)
        rew = -(act ** 2).sum(-1)
        mask = torch.ones(BUFFER_SIZE)
    else:
        next_obs = torch.randn(BUFFER_SIZE, OBS)
        rew = torch.randn(BUFFER_SIZE)
        mask = (torch.rand(BUFFER_SIZE) > 0.02).float()
    return obs, act, rew, mask, next_obs


def sample(buffer, n):
    idx = torch.randint(0, BUFFER_SIZE, (n,))
    return [x[idx] for x in buffer]


def env_step(agent, buffer):
    """One environment step of updates; returns (mean critic loss, dynamics loss)."""
    batch = sample(buffer, UTD * BATCH)
    critic_losses = []
    for k in range(UTD):
        obs, act, rew, mask, next_obs = [x[k * BATCH:(k + 1) * BATCH] for x in batch]
        critic_losses.append(agent.critic_step(obs, act, rew, mask, next_obs))
    entropy = agent.actor_step(obs)
    agent.temperature_step(entropy)
    dyn_loss = agent.dynamics_step(obs, act, next_obs)
    return sum(critic_losses) / UTD, dyn_loss


def time_env_steps(agent, buffer, k):
    times = []
    for _ in range(k):
        t0 = time.perf_counter()
        env_step(agent, buffer)
        times.append((time.perf_counter() - t0) * 1e3)
    return times


def time_critic_updates(agent, buffer, k):
    times = []
    for _ in range(k):
        batch = sample(buffer, BATCH)
        t0 = time.perf_counter()
        agent.critic_step(*batch)
        times.append((time.perf_counter() - t0) * 1e3)
    return times


def check(agent):
    buffer = make_buffer(synthetic_dynamics=True)
    losses = [env_step(agent, buffer) for _ in range(200)]
    first = statistics.mean(d for _, d in losses[:5])
    last = statistics.mean(d for _, d in losses[-5:])
    critic_ok = all(math.isfinite(c) for c, _ in losses)
    ok = critic_ok and last <= 0.5 * first
    print(json.dumps({"check": "pass" if ok else "fail", "dynamics_loss_first5": first,
                      "dynamics_loss_last5": last, "critic_loss_last": losses[-1][0],
                      "critic_loss_finite": critic_ok, "log_alpha": agent.log_alpha.item()}))
    return 0 if ok else 1


def serve(agent, buffer, env_timer=None, critic_timer=None):
    env_timer = env_timer or time_env_steps
    critic_timer = critic_timer or time_critic_updates
    while True:
        line = sys.stdin.readline()
        if not line:  # EOF
            return 0
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "quit":
            return 0
        if parts[0] in ("env_step", "critic_update") and len(parts) == 2 and parts[1].isdigit():
            timer = env_timer if parts[0] == "env_step" else critic_timer
            reply = {parts[0] + "_ms": timer(agent, buffer, int(parts[1]))}
        else:
            reply = {"error": "unknown command: " + line.strip()}
        print(json.dumps(reply), flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--serve", action="store_true", help="answer timing commands on stdin")
    mode.add_argument("--reps", type=int, help="one-shot: time this many of each measurement")
    mode.add_argument("--check", action="store_true", help="sanity self-check: the twin trains")
    parser.add_argument("--threads", type=int, help="torch.set_num_threads (default: torch's)")
    args = parser.parse_args()

    if args.threads:
        torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    agent = DroQ()
    if args.check:
        return check(agent)

    buffer = make_buffer(synthetic_dynamics=False)
    for _ in range(3):  # warm-up
        env_step(agent, buffer)
    info = {"torch_version": torch.__version__, "threads": torch.get_num_threads()}
    if args.serve:
        print(json.dumps({"ready": True, **info}), flush=True)
        return serve(agent, buffer)
    env_ms = time_env_steps(agent, buffer, args.reps)
    critic_ms = time_critic_updates(agent, buffer, args.reps)
    print(json.dumps({**info, "reps": args.reps,
                      "env_step_ms": {"median": statistics.median(env_ms), "times": env_ms},
                      "critic_update_ms": {"median": statistics.median(critic_ms), "times": critic_ms}}),
          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
