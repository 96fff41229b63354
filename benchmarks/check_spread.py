"""How far one 100-episode check of a policy can be from another: its score on several sets of fresh episodes.

    python benchmarks/check_spread.py [SOURCE] [--sets 10] [--episodes 100] [--workers 2]
                                      [--bar 310] [--max-falls 0.02]

SOURCE is a checkpoint (.npz), a run dir (its answer) or ``pretrained`` (the default). Set k is
the episodes of ``python -m ars_dist.evaluate SOURCE --episodes N --seed 1000+k`` (gymnasium's
own class and limit, the unmodified reward), seeds no run checks with. Prints each set's mean,
falls and episodes that end short of the end of the course by the time limit, the figures
over all sets pooled, the spread of the set means, and how many sets would pass a check at the
bar (mean >= --bar, falls <= --max-falls). A walker that falls or stalls in a few percent of
episodes has a wide spread, so a run that checks it again and again passes it sooner or
later. Writes ``benchmarks/results/check_spread.json``.
"""

from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

from ars_dist import checkpoint
from rlcore.cli import fail, policy_parser, positive_int
from rlcore.config import ConfigError
from rlcore.envs import Policy
from rlcore.evaluation import EpisodePool, EvalSummary, evaluate_policy
from rlcore.pool import ray_pool
from rlcore.seeds import distinct_seeds

RESULTS = Path(__file__).parent / "results"
FIRST_SEED = 1000


def short_of_the_end(summary: EvalSummary) -> float:
    """The share of episodes that ran out of time before the end of the course (not falls)."""
    return sum(not (e.fell or e.finished) for e in summary.episodes) / len(summary.episodes)


def row(name: str, summary: EvalSummary) -> dict:
    return {
        "set": name,
        "episodes": len(summary.episodes),
        "mean": round(summary.mean, 2),
        "falls": summary.fall_fraction,
        "short_of_the_end": short_of_the_end(summary),
    }


def check_sets(
    pool: EpisodePool, policy: Policy, sets: int, episodes: int, threshold: float
) -> list[EvalSummary]:
    """The policy on sets of episodes, set k those of ``distinct_seeds(FIRST_SEED + k, episodes)``."""
    return [
        evaluate_policy(pool, policy, distinct_seeds(FIRST_SEED + k, episodes), threshold)
        for k in range(sets)
    ]


def spread(sets: list[EvalSummary], bar: float, max_falls: float) -> dict:
    """Each set's row, the pooled row, the std of the set means and how many sets pass the bar."""
    means = [s.mean for s in sets]
    return {
        "sets": [row(f"--seed {FIRST_SEED + k}", s) for k, s in enumerate(sets)],
        "pooled": row("pooled", EvalSummary(tuple(e for s in sets for e in s.episodes), sets[0].threshold)),
        "set_mean_std": statistics.stdev(means) if len(means) > 1 else 0.0,
        "sets_passing": sum(s.mean >= bar and s.fall_fraction <= max_falls for s in sets),
    }


def main(argv: list[str] | None = None) -> int:
    p = policy_parser("python benchmarks/check_spread.py", __doc__.splitlines()[0])
    p.add_argument("--sets", type=positive_int, default=10, metavar="K", help="sets of episodes (default 10)")
    p.add_argument("--episodes", type=positive_int, default=100, metavar="N", help="episodes per set (100)")
    p.add_argument("--workers", type=positive_int, default=2, metavar="N", help="rollout workers (default 2)")
    p.add_argument("--bar", type=float, default=310.0, help="a check's mean bar (default 310)")
    p.add_argument("--max-falls", type=float, default=0.02, help="a check's falls bar (default 0.02)")
    args = p.parse_args(argv)
    if not 0 <= args.max_falls <= 1:
        return fail(f"--max-falls: must be in [0, 1], got {args.max_falls}")
    try:
        path = checkpoint.resolve(args.source)
        policy, env_id, threshold = checkpoint.load_policy(path)
    except ConfigError as exc:
        return fail(str(exc))
    with ray_pool(None, args.workers, env_id) as (pool, _):
        sets = check_sets(pool, policy, args.sets, args.episodes, threshold)
    record = {"source": str(path), "args": {k: v for k, v in vars(args).items() if k != "source"}}
    record |= spread(sets, args.bar, args.max_falls)
    for r in [*record["sets"], record["pooled"]]:
        print(
            f"{r['set']:>12}: {r['episodes']} episodes, mean {r['mean']:.1f}, falls {100 * r['falls']:.3g}%, "
            f"short of the end {100 * r['short_of_the_end']:.3g}%"
        )
    means = [s.mean for s in sets]
    print(
        f"{path}: set means {min(means):.1f}-{max(means):.1f} (std {record['set_mean_std']:.1f}); "
        f"{record['sets_passing']} of {len(sets)} sets pass mean >= {args.bar:g} "
        f"with falls <= {args.max_falls:.0%}"
    )
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "check_spread.json").write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
