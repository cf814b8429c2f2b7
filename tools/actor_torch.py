#!/usr/bin/python3
"""The actor of an aprl run rebuilt in plain PyTorch from final/actor.safetensors (either learner).

usage: /usr/bin/python3 tools/actor_torch.py RUN/final/actor.safetensors OBSERVATIONS.csv
prints tanh(mu(s)), the deterministic action, for each observation (one per CSV line), as CSV.
"""
import json, struct, sys
import numpy as np
import torch
from torch import nn


def load(path):  # safetensors: 8-byte header length, JSON header, row-major float32 data
    with open(path, "rb") as f:
        header = json.loads(f.read(struct.unpack("<Q", f.read(8))[0]))
        data = f.read()
    header.pop("__metadata__", None)
    return {name: torch.from_numpy(np.frombuffer(data, np.float32, int(np.prod(t["shape"])),
                                                 t["data_offsets"][0]).reshape(t["shape"]).copy())
            for name, t in header.items()}


def actor(t):
    def renorm(name):  # CrossQ's batch renormalisation acts with its running statistics: BatchNorm1d, eval
        norm = nn.BatchNorm1d(t[name + ".weight"].numel(), eps=1e-3)
        norm.load_state_dict({k: t[name + "." + k] for k in ("weight", "bias", "running_mean", "running_var")},
                             strict=False)
        return [norm]
    layers = renorm("actor.input_renorm") if "actor.input_renorm.weight" in t else []
    i = 0
    while f"actor.{i}.weight" in t:
        linear = nn.Linear(t[f"actor.{i}.weight"].shape[1], t[f"actor.{i}.weight"].shape[0])
        linear.load_state_dict({"weight": t[f"actor.{i}.weight"], "bias": t[f"actor.{i}.bias"]})
        layers.append(linear)
        if f"actor.{i + 1}.weight" in t:  # a hidden block: ReLU, then CrossQ's renormalisation
            layers += [nn.ReLU()] + (renorm(f"actor.{i}.renorm") if f"actor.{i}.renorm.weight" in t else [])
        i += 1
    return nn.Sequential(*layers).eval()


if __name__ == "__main__":
    net = actor(load(sys.argv[1]))
    obs = torch.from_numpy(np.loadtxt(sys.argv[2], delimiter=",", ndmin=2, dtype=np.float32))
    with torch.no_grad():
        head = net(obs)  # the mean of the tanh-Gaussian, then its log-std
        action = torch.tanh(head[:, : head.shape[1] // 2])
    np.savetxt(sys.stdout, action.numpy(), delimiter=",", fmt="%.9g")
