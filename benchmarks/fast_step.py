"""Single-process env steps/s of gymnasium's BipedalWalker and of rlcore.fastwalker's, side by side.

    python benchmarks/fast_step.py [--repeats 5] [--episodes 5]

Each repeat runs the same episodes (env seeds 0..episodes-1, at most 1600 steps, the shipped
last-mile walker, ``pretrained:BipedalWalker-v3_last_mile``, so episodes are ~1480 steps long)
on a fresh env of each class, alternating the classes episode by episode (gymnasium first on
even repeats, ours first on odd ones), so that the other jobs of a shared machine slow both
alike. Two rates per repeat: env steps per second of ``env.step`` alone, and of the whole loop
(reset, policy, step) as a rollout worker runs it. The ratio of the medians, and each repeat's
own ratio, are the result; absolute rates depend on the machine's load. Each repeat also checks
that both classes gave the same steps and the same return. Writes
``benchmarks/results/fast_step.json``.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
from gymnasium.envs.box2d.bipedal_walker import BipedalWalker

from rlcore.fastwalker import FastBipedalWalker

ROOT = Path(__file__).resolve().parents[1]
RESULTS = Path(__file__).parent / "results"
PRETRAINED = ROOT / "ars_dist" / "pretrained" / "BipedalWalker-v3_last_mile.npz"
MAX_STEPS = 1600
CLASSES = {"gymnasium": BipedalWalker, "fast": FastBipedalWalker}


def episode(env: BipedalWalker, seed: int, policy: tuple[np.ndarray, ...]) -> tuple[int, float, float, float]:
    """One episode: steps, return, seconds in env.step, seconds of the whole loop."""
    theta, mean, std = policy
    clock = time.perf_counter
    steps, total, in_step = 0, 0.0, 0.0
    started = clock()
    obs, _ = env.reset(seed=seed)
    for _ in range(MAX_STEPS):
        action = np.clip(theta @ ((obs - mean) / std), -1, 1)
        before = clock()
        obs, reward, terminated, _, _ = env.step(action)
        in_step += clock() - before
        steps += 1
        total += float(reward)
        if terminated:
            break
    return steps, total, in_step, clock() - started


def run(order: list[str], episodes: int, policy: tuple[np.ndarray, ...]) -> dict[str, dict[str, float]]:
    """The episodes on a fresh env of each class, alternating classes episode by episode."""
    envs = {name: CLASSES[name]() for name in order}
    sums = {name: np.zeros(4) for name in order}  # steps, return, step seconds, loop seconds
    for seed in range(episodes):
        for name in order:
            sums[name] += episode(envs[name], seed, policy)
    for env in envs.values():
        env.close()
    return {
        name: {"steps": s[0], "return": s[1], "step_rate": s[0] / s[2], "loop_rate": s[0] / s[3]}
        for name, s in sums.items()
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--episodes", type=int, default=5)
    args = p.parse_args()
    with np.load(PRETRAINED, allow_pickle=False) as ck:
        policy = (ck["theta"], ck["obs_mean"], ck["obs_std"])
    run(list(CLASSES), 1, policy)  # warm-up: imports, caches
    rates: dict[str, dict[str, list[float]]] = {n: {"step_rate": [], "loop_rate": []} for n in CLASSES}
    steps = None
    for repeat in range(args.repeats):
        order = list(CLASSES) if repeat % 2 == 0 else list(reversed(CLASSES))
        runs = run(order, args.episodes, policy)
        if runs["gymnasium"]["steps"] != runs["fast"]["steps"] or (
            runs["gymnasium"]["return"] != runs["fast"]["return"]
        ):
            sys.exit(f"the two classes disagree: {runs}")
        steps = int(runs["fast"]["steps"])
        for name, got in runs.items():
            for kind in ("step_rate", "loop_rate"):
                rates[name][kind].append(got[kind])
        print(
            f"repeat {repeat + 1}/{args.repeats} ({steps} steps): "
            + ", ".join(f"{n} {runs[n]['step_rate']:.0f} steps/s" for n in CLASSES),
            flush=True,
        )
    medians = {n: {k: statistics.median(v) for k, v in kinds.items()} for n, kinds in rates.items()}
    ratio = {k: medians["fast"][k] / medians["gymnasium"][k] for k in ("step_rate", "loop_rate")}
    # Each repeat's own ratio: both classes ran back to back, so under the same load.
    paired = [f / g for f, g in zip(rates["fast"]["step_rate"], rates["gymnasium"]["step_rate"], strict=True)]
    print("\n| class | env.step steps/s (median) | whole loop steps/s (median) |\n|---|---|---|")
    for name in CLASSES:
        print(f"| {name} | {medians[name]['step_rate']:.0f} | {medians[name]['loop_rate']:.0f} |")
    print(
        f"\nratio fast / gymnasium: env.step {ratio['step_rate']:.3f}x, whole loop {ratio['loop_rate']:.3f}x"
    )
    print("env.step ratio per repeat: " + ", ".join(f"{r:.3f}" for r in paired))
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "fast_step.json").write_text(
        json.dumps(
            {
                "command": f"python benchmarks/fast_step.py --repeats {args.repeats}"
                f" --episodes {args.episodes}",
                "steps_per_run": steps,
                "rates": rates,
                "medians": medians,
                "ratio": ratio,
                "step_ratio_per_repeat": paired,
                "step_ratio_median_of_repeats": statistics.median(paired),
                "python": platform.python_version(),
                "gymnasium": gym.__version__,
                "numpy": np.__version__,
            },
            indent=1,
        )
    )


if __name__ == "__main__":
    main()
