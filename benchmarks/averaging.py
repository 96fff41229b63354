"""Is the average of a run's last iterates a better answer than its last iterate? (calibration.md: AV)

    python benchmarks/averaging.py [--seeds 200 201] [--out runs/averaging] [--workers 2] [--every 10]

For each seed, trains the ``default`` config from the zero policy in ``OUT/s{SEED}`` (``train_in``,
what ``python -m ars_dist.run --seed SEED`` runs, bit for bit on any number of workers), keeping
every iteration's checkpoint in ``OUT/s{SEED}/thetas/``; a run dir that holds ``result.json`` is
not trained again, and a stopped one continues. Then, every --every iterations from the first
cheap evaluation >= 280 (phase 2) to the run's end, it scores three policies on the same 100
fresh episodes (``distinct_seeds(11, 100)``, the unmodified reward): the iterate itself, the
exponential moving average of the iterates (rate 0.1) since that first evaluation, and the mean
of the last 20 iterates. The averages are of each iterate's own linear map (``W = theta / std``
and ``c = -W @ mean``), so each keeps the normalization it was trained with. Scores are kept in
``OUT/s{SEED}/averages.jsonl`` (the same command continues) and summed up in
``benchmarks/results/averaging.json``.
"""

from __future__ import annotations

import copy
import json
import shutil
import sys
from pathlib import Path

import numpy as np

from ars_dist import checkpoint
from ars_dist.config import load_config
from ars_dist.policy import LinearPolicy, linear_policy
from ars_dist.training import train_in
from rlcore.cli import OneLineParser, positive_int
from rlcore.envs import describe_env
from rlcore.evaluation import evaluate_policy
from rlcore.metrics import read_metrics
from rlcore.seeds import distinct_seeds

RESULTS = Path(__file__).parent / "results"
FROM_EVAL = 280.0
EMA_RATE = 0.1
WINDOW = 20
CANDIDATES = ("iterate", "ema", "last20")


def train_keeping(seed: int, run_dir: Path, workers: int) -> None:
    """The default config's run of seed in run_dir (continued, if stopped), every checkpoint kept."""
    from ars_dist.pool import WorkerPool
    from rlcore.pool import ray_pool

    cfg, state = load_config("default", {"seed": seed}), None
    if (run_dir / "checkpoint.npz").is_file():
        state, cfg = checkpoint.load(run_dir / "checkpoint.npz")
    kept = run_dir / "thetas"

    def keep(row: dict) -> None:
        kept.mkdir(exist_ok=True)
        shutil.copy(run_dir / "checkpoint.npz", kept / f"{row['iteration']:05d}.npz")

    options = {"directions_per_task": cfg.directions_per_task}
    with ray_pool(None, workers, cfg.env_id, WorkerPool, **options) as (pool, _):
        train_in(run_dir, cfg, pool, state, keep)


def candidates(policies: list[LinearPolicy]) -> dict[str, LinearPolicy]:
    """The iterate (the last of policies, which run from the first evaluation >= FROM_EVAL), the
    moving average of their maps and the mean of the last WINDOW maps."""
    weights, bias = policies[0].weights, policies[0].bias
    for p in policies[1:]:
        weights = (1 - EMA_RATE) * weights + EMA_RATE * p.weights
        bias = (1 - EMA_RATE) * bias + EMA_RATE * p.bias
    last = policies[-WINDOW:]
    maps = {
        "ema": (weights, bias),
        "last20": (np.mean([p.weights for p in last], axis=0), np.mean([p.bias for p in last], axis=0)),
    }
    out = {"iterate": policies[-1]}
    for name, (w, c) in maps.items():
        out[name] = copy.copy(policies[-1])
        out[name].weights, out[name].bias = w, c
    return out


def score(run_dir: Path, every: int, workers: int) -> list[dict]:
    """The candidates' scores every `every` iterations of run_dir from its first evaluation >= FROM_EVAL."""
    rows = read_metrics(run_dir / "metrics.csv")
    evals = [r for r in rows if r.get("eval/reward_mean") not in (None, "")]
    start = next(int(r["iteration"]) for r in evals if float(r["eval/reward_mean"]) >= FROM_EVAL)
    end = int(rows[-1]["iteration"])
    cache = run_dir / "averages.jsonl"
    done = (
        {rec["t"]: rec for rec in map(json.loads, cache.read_text().splitlines())} if cache.is_file() else {}
    )
    _, cfg = checkpoint.load(run_dir / "checkpoint.npz")
    info = describe_env(cfg.env_id)
    episode_seeds = distinct_seeds(11, 100)
    states = [checkpoint.load(run_dir / "thetas" / f"{t:05d}.npz")[0] for t in range(start, end + 1)]
    policies = [linear_policy(cfg, s.theta, s.obs, info.low, info.high) for s in states]
    todo = [t for t in range(start, end + 1, every) if t not in done]
    if todo:
        from rlcore.pool import ray_pool

        with ray_pool(None, workers, cfg.env_id) as (pool, _):
            for t in todo:
                rec: dict = {"t": t, "env_steps": states[t - start].env_steps}
                for name, policy in candidates(policies[: t - start + 1]).items():
                    s = evaluate_policy(pool, policy, episode_seeds, cfg.threshold)
                    rec[name] = [round(s.mean, 1), s.fall_fraction]
                print(json.dumps(rec), flush=True)
                with cache.open("a") as fh:
                    fh.write(json.dumps(rec) + "\n")
                done[t] = rec
    return [done[t] for t in range(start, end + 1, every)]


def main() -> int:
    p = OneLineParser(prog="python benchmarks/averaging.py", description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, nargs="+", default=[200, 201], metavar="S", help="default: 200 201")
    p.add_argument("--out", type=Path, default=Path("runs/averaging"), help="default: runs/averaging")
    p.add_argument("--workers", type=positive_int, default=2, metavar="N", help="default: 2")
    p.add_argument("--every", type=positive_int, default=10, metavar="N", help="default: 10")
    args = p.parse_args()
    record: dict = {"command": " ".join(["python benchmarks/averaging.py", *sys.argv[1:]]), "seeds": {}}
    for seed in args.seeds:
        run_dir = args.out / f"s{seed}"
        if not (run_dir / "result.json").is_file():
            train_keeping(seed, run_dir, args.workers)
        points = score(run_dir, args.every, args.workers)
        means = {name: float(np.mean([pt[name][0] for pt in points])) for name in CANDIDATES}
        result = json.loads((run_dir / "result.json").read_text())
        record["seeds"][str(seed)] = {
            **{k: result[k] for k in ("solved", "iteration", "env_steps")},
            "points": points,
            "mean": means,
        }
        print(
            f"seed {seed}: {len(points)} points; mean score "
            + ", ".join(f"{k} {v:.1f}" for k, v in means.items())
        )
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "averaging.json").write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
