"""``python -m ars_dist.evaluate``: score a trained policy on the unmodified reward, in parallel.

    python -m ars_dist.evaluate RUN_DIR_OR_CHECKPOINT --episodes 100 --workers 2 [--video walk.gif]
        [--env BipedalWalkerHardcore-v3]

A run dir means its answer: ``solved.npz``, else ``best.npz``, else ``checkpoint.npz``;
``pretrained`` means the policy that ships in the package. Prints mean, std, min and max of
the returns and gymnasium's verdict: solved = mean >= 300 (the run's solve_threshold) over 100
consecutive episodes.
``--env`` scores it on another env of the same sizes (the normal walker on the Hardcore course).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ars_dist import checkpoint
from rlcore.cli import OneLineParser, fail, positive_int
from rlcore.config import ConfigError
from rlcore.evaluation import evaluate_policy, report
from rlcore.files import atomic_write_bytes
from rlcore.seeds import distinct_seeds
from rlcore.video import record_video


def parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog="python -m ars_dist.evaluate", description=__doc__.splitlines()[0])
    p.add_argument(
        "target",
        metavar="RUN_DIR_OR_CHECKPOINT",
        help="a run dir, a .npz checkpoint, or 'pretrained[:NAME]' (a shipped policy)",
    )
    p.add_argument(
        "--episodes", type=positive_int, default=100, metavar="N", help="evaluation episodes (default 100)"
    )
    p.add_argument(
        "--workers", type=positive_int, default=2, metavar="N", help="rollout worker actors (default 2)"
    )
    p.add_argument("--seed", type=int, default=0, metavar="S", help="seed of the episode seeds (default 0)")
    p.add_argument(
        "--env", metavar="ENV_ID", help="evaluate on this env (same sizes); default: the trained one"
    )
    p.add_argument("--address", metavar="ADDR", help="join a Ray cluster; default: embedded local Ray")
    p.add_argument(
        "--video", type=Path, metavar="FILE", help="also render one episode to FILE.gif or FILE.mp4"
    )
    p.add_argument(
        "--json", type=Path, metavar="FILE", help="also write the per-episode returns and summary as JSON"
    )
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.video is not None and args.video.suffix.lower() not in (".gif", ".mp4"):
        return fail(f"--video: {args.video} must end in .gif or .mp4")
    if args.seed < 0:
        return fail(f"--seed: must be >= 0, got {args.seed}")
    try:
        path = checkpoint.resolve(args.target)
        policy, env_id, threshold = checkpoint.load_policy(path, args.env)
    except ConfigError as exc:
        return fail(str(exc))
    from rlcore.pool import PoolError, ray_pool

    episode_seeds = distinct_seeds(args.seed, args.episodes)
    try:
        with ray_pool(args.address, args.workers, env_id) as (pool, _):
            summary = evaluate_policy(pool, policy, episode_seeds, threshold)
    except (ConfigError, PoolError) as exc:
        return fail(str(exc))
    print(report(summary, path))
    if args.json is not None:
        atomic_write_bytes(args.json, json.dumps(summary.to_record(checkpoint=str(path)), indent=1).encode())
    if args.video is not None:
        total, steps = record_video(policy, env_id, int(episode_seeds[0]), args.video)
        print(f"{args.video}: one episode, return {total:.1f} in {steps} steps")
    return 0


if __name__ == "__main__":
    sys.exit(main())
