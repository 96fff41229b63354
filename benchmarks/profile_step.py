"""Where a rollout step spends its time: our worker's episode loop under cProfile, by part.

    python benchmarks/profile_step.py [--episodes 20] [--checkpoint PATH]

Runs ``ars_dist.rollout.rollout`` (exactly the loop a worker runs) with the shipped last-mile
walker (``pretrained:BipedalWalker-v3_last_mile``), first without a profiler (the real
microseconds per step) and then under cProfile, and splits the profiled time into: Box2D's
physics step (``b2World.Step``), the 10 lidar ray casts (``RayCast`` and its Python callback),
the env clipping each motor's scalar action with ``np.clip``, the rest of the env's Python
``step`` (building the observation, the reward, contact bookkeeping), the policy
(``LinearPolicy.act``), the fresh world and reset per episode, and our loop itself. cProfile
slows Python calls more than C calls, so read the shares as a ranking, and the unprofiled
microseconds per step as the total. Writes ``benchmarks/results/profile_step.json``.
"""

from __future__ import annotations

import argparse
import cProfile
import json
import os
import platform
import pstats
import time
from pathlib import Path

from ars_dist import checkpoint
from ars_dist.checkpoint import LAST_MILE, pretrained_path
from ars_dist.policy import LinearPolicy
from rlcore.envs import describe_env, make_env, rollout

RESULTS = Path(__file__).parent / "results"

# part -> (function name, file suffix, time kind): "tt" = own time, "ct" = including callees.
# C functions show up as "<built-in method ...b2World_Step>" in file "~".
PARTS = {
    "Box2D physics (b2World.Step)": ("b2World_Step", "~", "tt"),
    "lidar ray casts (RayCast + callback)": ("b2World_RayCast", "~", "tt"),
    "np.clip of each motor's action inside env.step": ("clip", "fromnumeric.py", "ct"),
    "policy (LinearPolicy.act)": ("act", "policy.py", "ct"),
    "new world + reset per episode": ("fresh_reset", "rollout.py", "ct"),
}
IN_ENV_STEP = [k for k in PARTS if "policy" not in k and "reset" not in k]


def run(env, policy: LinearPolicy, episodes: int) -> int:
    steps = 0
    for seed in range(episodes):
        steps += rollout(env, policy, seed, max_steps=1600).steps
    return steps


def seconds(stats: pstats.Stats, name: str, file_suffix: str, kind: str) -> float:
    total = 0.0
    for (file, _, func), (_, _, tt, ct, _) in stats.stats.items():  # type: ignore[attr-defined]
        if (func == name or func.endswith(name + ">")) and file.endswith(file_suffix):
            total += tt if kind == "tt" else ct
    return total


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--checkpoint", type=Path, default=pretrained_path(LAST_MILE))
    args = p.parse_args()
    state, cfg = checkpoint.load(args.checkpoint)
    env = make_env(cfg.env_id)
    info = describe_env(cfg.env_id)
    policy = LinearPolicy(state.theta, state.obs.mean, state.obs.std, info.low, info.high)
    run(env, policy, 2)  # warm-up
    started = time.perf_counter()
    steps = run(env, policy, args.episodes)
    us_per_step = 1e6 * (time.perf_counter() - started) / steps

    profiler = cProfile.Profile()
    profiler.enable()
    run(env, policy, args.episodes)
    profiler.disable()
    stats = pstats.Stats(profiler)
    total = seconds(stats, "run", "profile_step.py", "ct")
    env_step = seconds(stats, "step", "bipedal_walker.py", "ct")
    parts = {name: seconds(stats, *spec) for name, spec in PARTS.items()}
    # The ray-cast callback is a Python method of the env; count it with the casts.
    callback = seconds(stats, "ReportFixture", "bipedal_walker.py", "tt")
    parts["lidar ray casts (RayCast + callback)"] += callback
    parts["rest of the env's Python step"] = env_step - sum(parts[k] for k in IN_ENV_STEP)
    parts["our episode loop (rollout)"] = (
        total
        - env_step
        - sum(parts[k] for k in ("policy (LinearPolicy.act)", "new world + reset per episode"))
    )
    print(f"\n{steps} steps in {args.episodes} episodes, unprofiled: {us_per_step:.1f} us/step\n")
    print("| part | share of profiled time | us/step (scaled to unprofiled) |\n|---|---|---|")
    shares = {k: v / total for k, v in sorted(parts.items(), key=lambda kv: -kv[1])}
    for name, share in shares.items():
        print(f"| {name} | {share:.1%} | {share * us_per_step:.1f} |")
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "profile_step.json").write_text(
        json.dumps(
            {
                "command": "python benchmarks/profile_step.py --episodes " + str(args.episodes),
                "steps": steps,
                "us_per_step": us_per_step,
                "shares": shares,
                "machine": {"cpus": os.cpu_count(), "python": platform.python_version()},
            },
            indent=1,
        )
    )


if __name__ == "__main__":
    main()
