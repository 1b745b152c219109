"""Learned-policy inference: this tree against another commit, and the alternatives that
were measured before choosing the shipped forward pass.

    python benchmarks/policy_inference.py --against COMMIT [--policy policies/ppo-lstm-16]
        [--episodes 2000] [--size 32 --obstacles 256] [--repeats 3]
    python benchmarks/policy_inference.py --alternatives [same options]

Evaluates ``--episodes`` random layouts unshielded (sampled moves, seed 0), best of
``--repeats``, one thread, timing ``evaluate_config`` alone (imports and loading apart).

``--against COMMIT``: the same evaluation by COMMIT's code (a git worktree of it) and by
this tree's, each in a fresh process, alternating; prints both times, the ratio (the
issue's target: at least 3x) and how many episodes end with another outcome or length
(the target: none).

``--alternatives``: in this process, on this tree's world, the policy's forward pass as
``modules`` (the SB3 modules on every row at every step, finished episodes included: the
old PolicyNavigator), ``shipped`` (:class:`assure.training.policy.PolicyNavigator`: bare
kernels on the running rows, :mod:`assure.training.actor`), a numpy float32 forward pass
and ONNX Runtime (an export of the same policy), the last two on the running rows too.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch as th
from worktree import ROOT, checkout, describe

from assure.evaluation.runner import evaluate_config
from assure.navigators.base import Navigator
from assure.training.artifact import load_policy
from assure.training.policy import PolicyNavigator
from assure.world.gridbatch import View

SNIPPET = """
import json, sys, time
import torch
torch.set_num_threads(1)
from assure.evaluation.runner import evaluate_config
from assure.navigators.registry import make_navigator
policy, size, k, n = sys.argv[1], *map(int, sys.argv[2:5])
nav = make_navigator(policy)
t0 = time.perf_counter()
cols = evaluate_config(nav, size, k, n, seed=0).columns
print(json.dumps({"s": time.perf_counter() - t0, "outcome": cols["outcome"].tolist(),
                  "steps": cols["steps"].tolist()}))
"""


class ModuleNavigator(PolicyNavigator):
    """The previous PolicyNavigator.distribution: the modules on every row."""

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        policy = self.policy
        with th.no_grad():
            obs = th.as_tensor(view.obs, dtype=th.float32)
            features = policy.extract_features(obs, policy.pi_features_extractor)
            if self.recurrent:
                out, state = policy.lstm_actor(features.unsqueeze(0), state)
                features = out.squeeze(0)
            logits = policy.action_net(policy.mlp_extractor.forward_actor(features))
            probs = th.softmax(logits, dim=-1).double().numpy()
        return probs, state


class NumpyNavigator(PolicyNavigator):
    """The same network in numpy float32, on the running rows (measured, not shipped)."""

    def __init__(self, policy: Any, name: str) -> None:
        super().__init__(policy, name)
        sd = {k: v.detach().numpy() for k, v in policy.state_dict().items()}
        self.w_ih, self.w_hh = sd["lstm_actor.weight_ih_l0"].T.copy(), \
            sd["lstm_actor.weight_hh_l0"].T.copy()
        self.b = sd["lstm_actor.bias_ih_l0"] + sd["lstm_actor.bias_hh_l0"]
        net = policy.mlp_extractor.policy_net
        self.mlp = [(sd[f"mlp_extractor.policy_net.{i}.weight"].T.copy(),
                     sd[f"mlp_extractor.policy_net.{i}.bias"]) for i in range(0, len(net), 2)]
        self.head = sd["action_net.weight"].T.copy(), sd["action_net.bias"]

    def initial_state(self, n: int, view: View) -> Any:
        hidden = self.w_hh.shape[0]
        return np.zeros((n, hidden), np.float32), np.zeros((n, hidden), np.float32)

    def reset_state(self, state: Any, index: np.ndarray, view: View) -> Any:
        h, c = state[0].copy(), state[1].copy()
        h[index] = c[index] = 0.0
        return h, c

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        rows = np.flatnonzero(view.active) if view.active is not None else \
            np.arange(len(view.obs))
        h, c = state[0].copy(), state[1].copy()
        gates = view.obs[rows] @ self.w_ih + h[rows] @ self.w_hh + self.b
        n = self.w_hh.shape[0]
        sig = 1.0 / (1.0 + np.exp(-gates[:, np.r_[0:2 * n, 3 * n:4 * n]]))
        i, f, o = sig[:, :n], sig[:, n:2 * n], sig[:, 2 * n:]
        c[rows] = f * c[rows] + i * np.tanh(gates[:, 2 * n:3 * n])
        h[rows] = o * np.tanh(c[rows])
        x = h[rows]
        for w, b in self.mlp:
            x = np.tanh(x @ w + b)
        logits = x @ self.head[0] + self.head[1]
        e = np.exp(logits - logits.max(axis=1, keepdims=True))
        probs = np.zeros((len(view.obs), 4))
        probs[rows] = e / e.sum(axis=1, keepdims=True)
        return probs, (h, c)


class RunningRows(Navigator):
    """Another navigator asked for the running rows only (ONNX Runtime, measured)."""

    def __init__(self, inner: Navigator) -> None:
        self.inner, self.name = inner, inner.name

    def initial_state(self, n: int, view: View) -> Any:
        return self.inner.initial_state(n, view)

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        rows = np.flatnonzero(view.active) if view.active is not None else \
            np.arange(len(view.obs))
        sub = View(view.obs[rows], view.position[rows], view.goal[rows], view.size)
        h, c = state[0].copy(), state[1].copy()
        p, (h_r, c_r) = self.inner.distribution(sub, (h[:, rows], c[:, rows]))
        h[:, rows], c[:, rows] = h_r, c_r
        probs = np.zeros((len(view.obs), 4))
        probs[rows] = p
        return probs, (h, c)


def timed(navigator: Navigator, args: argparse.Namespace) -> tuple[float, dict[str, np.ndarray]]:
    t0 = time.perf_counter()
    result = evaluate_config(navigator, args.size, args.obstacles, args.episodes, seed=0)
    return time.perf_counter() - t0, result.columns


def navigators(args: argparse.Namespace, tmp: Path) -> dict[str, Navigator]:
    policy, _ = load_policy(args.policy)
    out: dict[str, Navigator] = {"modules": ModuleNavigator(policy, args.policy),
                                 "shipped": PolicyNavigator(policy, args.policy)}
    if args.alternatives:
        out["numpy"] = NumpyNavigator(policy, args.policy)
        try:
            from assure.navigators.onnx_navigator import load_onnx_navigator
            from assure.training.export_onnx import export_onnx

            path = tmp / "policy.onnx"
            export_onnx(args.policy, path)
            out["onnxruntime"] = RunningRows(load_onnx_navigator(path))
        except ImportError:
            print("onnxruntime: not installed (pip install 'assure[onnx]'); skipped")
    return out


def in_process(tree: Path, args: argparse.Namespace) -> dict:
    """One timed evaluation by the code in ``tree``, in a fresh process."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    policy = str((ROOT / args.policy).resolve())
    out = subprocess.run([sys.executable, "-c", SNIPPET, policy, str(args.size),
                          str(args.obstacles), str(args.episodes)], env=env, cwd=tree,
                         check=True, capture_output=True, text=True)
    return json.loads(out.stdout.splitlines()[-1])


def against(args: argparse.Namespace) -> None:
    with checkout(args.against) as old_tree:
        trees = {"old": old_tree, "new": ROOT}
        best, runs = {"old": float("inf"), "new": float("inf")}, {}
        for _ in range(args.repeats):
            for name, tree in trees.items():
                runs[name] = in_process(tree, args)
                best[name] = min(best[name], runs[name]["s"])
    old, new = runs["old"], runs["new"]
    differ = sum(a != b or s != t for a, b, s, t in zip(old["outcome"], new["outcome"],
                                                         old["steps"], new["steps"], strict=True))
    print(f"{args.policy}, {args.episodes} episodes of {args.size}/{args.obstacles}, unshielded, "
          f"sampled, seed 0; best of {args.repeats}, alternating")
    print(f"  old ({describe(args.against)}): {best['old']:.2f} s")
    print(f"  new (this tree): {best['new']:.2f} s")
    print(f"  ratio {best['old'] / best['new']:.2f}x (target >= 3); episodes ending with "
          f"another outcome or length: {differ} (target 0)")


def alternatives(args: argparse.Namespace) -> None:
    th.set_num_threads(1)
    with tempfile.TemporaryDirectory() as tmp:
        navs = navigators(args, Path(tmp))
        best = {name: float("inf") for name in navs}
        columns: dict[str, dict[str, np.ndarray]] = {}
        for _ in range(args.repeats):
            for name, nav in navs.items():
                secs, columns[name] = timed(nav, args)
                best[name] = min(best[name], secs)
    ref = columns["modules"]
    print(f"{args.policy}, {args.episodes} episodes of {args.size}/{args.obstacles}, "
          f"unshielded, sampled, seed 0; best of {args.repeats}")
    for name, secs in best.items():
        cols = columns[name]
        differ = int(((cols["outcome"] != ref["outcome"]) | (cols["steps"] != ref["steps"])).sum())
        print(f"  {name:<12} {secs:7.2f} s  {best['modules'] / secs:5.2f}x  "
              f"episodes ending otherwise than under modules: {differ}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", metavar="COMMIT")
    parser.add_argument("--alternatives", action="store_true")
    parser.add_argument("--policy", default="policies/ppo-lstm-16")
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--size", type=int, default=32)
    parser.add_argument("--obstacles", type=int, default=256)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    if not (args.against or args.alternatives):
        parser.error("give --against COMMIT or --alternatives")
    if args.against:
        against(args)
    if args.alternatives:
        alternatives(args)


if __name__ == "__main__":
    main()
