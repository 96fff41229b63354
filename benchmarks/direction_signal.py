"""How much of an ARS direction's score is the direction, and how much the terrain it drew.

    python benchmarks/direction_signal.py [SOURCE] [--sets 4] [--directions 32] [--top 16]
                                          [--noise 0.03] [--seed 0]

SOURCE is a checkpoint (.npz), a run dir (its answer) or ``pretrained`` (the default). The
same h directions (noise ``--noise``) are rolled out, + and - on one env seed as in training,
on ``--sets`` sets of h fresh env seeds each (the terrains an iteration would draw), with the
unmodified reward and gymnasium's own episode limit. Reports, per set, the perturbed
policies' mean return and falls, the std of all 2h returns (``sigma_rewards: all``, the
study's step), of the 2b selected by max(r+, r-) (``top``, Mania et al.'s) and of the episodes
without a fall, and which share of the step's squared weights (r+ - r-)^2 a selected pair with
a fall carries; across sets, how well one set's r+ - r- predicts another's (the correlation
over directions: the signal's reliability), over all pairs and over the pairs with no fall in
either set, and how much two sets' top-b selections overlap (b/h by chance). A step scales
with 1/sigma, so sigma_all / sigma_top is how much smaller the study's step is than Mania et
al.'s on that set. Writes ``benchmarks/results/direction_signal.json``.
"""

from __future__ import annotations

import json
import sys
from itertools import combinations
from pathlib import Path

import numpy as np

from ars_dist import checkpoint
from ars_dist.directions import directions
from ars_dist.policy import linear_policy
from ars_dist.update import fitness_values, top_indices
from rlcore.cli import fail, policy_parser, positive_int
from rlcore.config import ConfigError
from rlcore.envs import describe_env, make_env, rollout
from rlcore.seeds import distinct_seeds

RESULTS = Path(__file__).parent / "results"
ESTIMATORS = ("returns", "ranks", "winsorized", "upright")


def rollouts(source: Path, sets: int, h: int, noise: float, seed: int) -> dict[str, np.ndarray]:
    """(sets, h) returns and falls of theta +/- noise * delta_i on each set's env seeds, and the
    (h, n_act, n_obs) deltas."""
    state, cfg = checkpoint.load(source)
    info = describe_env(cfg.env_id)
    env = make_env(cfg.env_id)
    deltas = directions(distinct_seeds(seed, h), state.theta.shape)
    env_seeds = distinct_seeds(seed + 1, sets * h).reshape(sets, h)
    out = {k: np.zeros((sets, h)) for k in ("plus", "minus")} | {
        k: np.zeros((sets, h), bool) for k in ("fell_plus", "fell_minus")
    }
    for sign, key in ((1.0, "plus"), (-1.0, "minus")):
        policies = [
            linear_policy(cfg, state.theta + sign * noise * d, state.obs, info.low, info.high) for d in deltas
        ]
        for s in range(sets):
            for i, policy in enumerate(policies):
                episode = rollout(env, policy, int(env_seeds[s, i]), info.max_episode_steps)
                out[key][s, i], out[f"fell_{key}"][s, i] = episode.reward, episode.fell
    env.close()
    return out | {"deltas": deltas}


def per_set(r: dict[str, np.ndarray], s: int, top: int) -> dict:
    plus, minus = r["plus"][s], r["minus"][s]
    fell = r["fell_plus"][s] | r["fell_minus"][s]
    best = top_indices(plus, minus, top)
    both = np.concatenate([plus, minus])
    upright = np.concatenate([plus[~r["fell_plus"][s]], minus[~r["fell_minus"][s]]])
    squares = (plus[best] - minus[best]) ** 2
    sigma_all, sigma_top = float(both.std()), float(np.concatenate([plus[best], minus[best]]).std())
    return {
        "mean": float(both.mean()),
        "falls": int(r["fell_plus"][s].sum() + r["fell_minus"][s].sum()),
        "sigma_all": sigma_all,
        "sigma_top": sigma_top,
        "sigma_upright": float(upright.std()),
        "sigma_all_over_top": sigma_all / sigma_top,
        "selected_with_a_fall": int(fell[best].sum()),
        "their_share_of_the_step": float(squares[fell[best]].sum() / squares.sum()),
    }


def across_sets(r: dict[str, np.ndarray], top: int) -> dict:
    d = r["plus"] - r["minus"]
    fell = r["fell_plus"] | r["fell_minus"]
    pairs = list(combinations(range(len(d)), 2))
    upright = [~fell[a] & ~fell[b] for a, b in pairs]
    tops = [set(top_indices(r["plus"][s], r["minus"][s], top).tolist()) for s in range(len(d))]
    return {
        "reliability_all_pairs": float(np.mean([np.corrcoef(d[a], d[b])[0, 1] for a, b in pairs])),
        "reliability_upright_pairs": float(
            np.mean([np.corrcoef(d[a][m], d[b][m])[0, 1] for (a, b), m in zip(pairs, upright, strict=True)])
        ),
        "top_overlap": float(np.mean([len(tops[a] & tops[b]) / top for a, b in pairs])),
        "top_overlap_by_chance": top / d.shape[1],
    }


def step_weights(
    plus: np.ndarray, minus: np.ndarray, fell: np.ndarray, top: int, estimator: str
) -> np.ndarray:
    """(h,) the weight of each direction in one update's sum (0 if not selected), by estimator:
    'returns' the paper's r+ - r-, 'ranks' and 'winsorized' on the 2h returns transformed as
    the update's ``fitness`` does, 'upright' the paper's with every pair that had a fall left out."""
    if estimator != "upright":
        plus, minus = fitness_values(plus, minus, estimator)
    weights = np.zeros(len(plus))
    best = top_indices(plus, minus, top)
    weights[best] = (plus - minus)[best]
    if estimator == "upright":
        weights[fell] = 0.0
    return weights


def reproducibility(r: dict[str, np.ndarray], top: int) -> dict[str, float]:
    """Per estimator, the mean cosine between the update directions of two sets of env seeds:
    near 1, an iteration's step is the direction's; near 0, the terrains' and falls' draw."""
    flat = r["deltas"].reshape(len(r["deltas"]), -1)
    fell = r["fell_plus"] | r["fell_minus"]
    out = {}
    for estimator in ESTIMATORS:
        steps = [
            step_weights(r["plus"][s], r["minus"][s], fell[s], top, estimator) @ flat
            for s in range(len(fell))
        ]
        out[estimator] = float(
            np.mean([a @ b / np.sqrt((a @ a) * (b @ b)) for a, b in combinations(steps, 2)])
        )
    return out


def main(argv: list[str] | None = None) -> int:
    p = policy_parser("python benchmarks/direction_signal.py", __doc__.splitlines()[0])
    p.add_argument("--sets", type=positive_int, default=4, metavar="K", help="sets of env seeds (default 4)")
    p.add_argument("--directions", type=positive_int, default=32, metavar="H", help="h (default 32)")
    p.add_argument("--top", type=positive_int, default=16, metavar="B", help="b (default 16)")
    p.add_argument("--noise", type=float, default=0.03, metavar="V", help="v (default 0.03)")
    p.add_argument("--seed", type=int, default=0, help="draws the directions and env seeds (default 0)")
    args = p.parse_args(argv)
    if args.sets < 2:
        return fail(f"--sets: needs at least 2 to compare sets, got {args.sets}")
    if args.top > args.directions:
        return fail(f"--top: must be at most --directions ({args.directions}), got {args.top}")
    if not args.noise > 0:
        return fail(f"--noise: must be > 0, got {args.noise}")
    try:
        path = checkpoint.resolve(args.source)
        r = rollouts(path, args.sets, args.directions, args.noise, args.seed)
    except ConfigError as exc:
        return fail(str(exc))
    record = {"source": str(path), "args": {k: v for k, v in vars(args).items() if k != "source"}}
    record |= {"sets": [per_set(r, s, args.top) for s in range(args.sets)], **across_sets(r, args.top)}
    record["step_reproducibility"] = reproducibility(r, args.top)
    for k, row in enumerate(record["sets"]):
        print(
            f"set {k}: mean {row['mean']:.1f}, {row['falls']} falls in {2 * args.directions}; sigma all "
            f"{row['sigma_all']:.1f}, top {row['sigma_top']:.1f}, upright {row['sigma_upright']:.1f}; "
            f"{row['selected_with_a_fall']} selected pairs fell, "
            f"{100 * row['their_share_of_the_step']:.0f}% of the step's squares"
        )
    print(
        f"r+ - r- from one set to another: correlation {record['reliability_all_pairs']:.2f} over all "
        f"pairs, {record['reliability_upright_pairs']:.2f} over pairs with no fall; top-{args.top} "
        f"overlap {record['top_overlap']:.2f} (chance {record['top_overlap_by_chance']:.2f})"
    )
    cosines = ", ".join(f"{k} {v:.2f}" for k, v in record["step_reproducibility"].items())
    print(f"the update's direction from one set to another (mean cosine): {cosines}")
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "direction_signal.json").write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
