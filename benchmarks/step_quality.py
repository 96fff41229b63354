"""How much of one iteration's ARS step is signal: independent directions against orthogonal ones.

    python benchmarks/step_quality.py SOURCE [SOURCE ...] [--draws 12] [--directions H --top B]
                                      [--json FILE]

Each SOURCE is a checkpoint (.npz: a run's ``phase1.npz`` is its state when phase 1 began) or
``zero:CONFIG`` (the zero policy under that config, e.g. ``zero:default``). From it the script
takes ``--draws`` training steps exactly as the run would there (the config in force at its
phases, through the trainer and its in-process pool), each on another iteration's seeds (new
directions and terrains), once with the paper's independent Gaussian directions and once with
the same draws orthogonalized (``orthogonal_directions``), the env seeds shared. For two
independent draws g1, g2 of a step, E[cos(g1, g2)] is about |E g|^2 / E|g|^2: the share of a
step that is the expected step rather than the draw's noise. It prints that mean cosine over
all pairs of draws for each kind of direction, and the mean over pairs of the cosine of two
orthogonal draws less that of the same two Gaussian draws (with the std error of the mean over
the disjoint pairs). Writes ``benchmarks/results/step_quality.json`` (or ``--json FILE``).
"""

from __future__ import annotations

import dataclasses
import json
import sys
from itertools import combinations
from pathlib import Path

import numpy as np

from ars_dist import checkpoint
from ars_dist.checkpoint import TrainState
from ars_dist.config import ARSConfig, load_config
from ars_dist.coordinator import Trainer
from ars_dist.rollout import LocalPool
from rlcore.cli import OneLineParser, fail, positive_int
from rlcore.config import ConfigError
from rlcore.envs import describe_env

RESULTS = Path(__file__).parent / "results"
FIRST_ITERATION = 10**6  # the draws' iterations: seeds no run of a few thousand iterations has used


def start(source: str) -> tuple[TrainState, ARSConfig]:
    """The state and config of SOURCE, the config flattened to its phases begun (no phases left)."""
    if source.startswith("zero:"):
        cfg = load_config(source.removeprefix("zero:"))
        info = describe_env(cfg.env_id)
        state = checkpoint.initial_state(cfg, info.n_act, info.n_obs)
    else:
        state, cfg = checkpoint.load(checkpoint.resolve(source))
    flat, _ = cfg.at(state.phase_starts)
    return dataclasses.replace(state, phase_starts=()), dataclasses.replace(flat, restart_env_steps=None)


def steps(state: TrainState, cfg: ARSConfig, draws: int, orthogonal: bool) -> np.ndarray:
    """(draws, n_act * n_obs) the steps the trainer takes from state on draws iterations' seeds."""
    cfg = dataclasses.replace(cfg, orthogonal_directions=orthogonal)
    info = describe_env(cfg.env_id)
    pool = LocalPool(cfg.env_id)
    out = []
    try:
        for k in range(draws):
            trainer = Trainer(
                cfg, pool, dataclasses.replace(state, iteration=FIRST_ITERATION + k), info.low, info.high
            )
            trainer.iterate()
            out.append((trainer.state.theta - state.theta).ravel())
    finally:
        pool.close()
    return np.array(out)


def cosines(g: np.ndarray) -> dict[tuple[int, int], float]:
    unit = g / np.linalg.norm(g, axis=1, keepdims=True)
    return {(a, b): float(unit[a] @ unit[b]) for a, b in combinations(range(len(g)), 2)}


def compare(source: str, draws: int, directions: int | None, top: int | None) -> dict:
    state, cfg = start(source)
    if directions is not None:
        cfg = dataclasses.replace(cfg, num_directions=directions, top_directions=top or directions)
    gaussian, orthogonal = (cosines(steps(state, cfg, draws, o)) for o in (False, True))
    gains = np.array([orthogonal[p] - gaussian[p] for p in gaussian])
    disjoint = np.array([orthogonal[(a, a + 1)] - gaussian[(a, a + 1)] for a in range(0, draws - 1, 2)])
    return {
        "source": source,
        "iteration": state.iteration,
        "h": cfg.num_directions,
        "b": cfg.top,
        "noise_std": cfg.noise_std,
        "fitness": cfg.fitness,
        "theta_size": int(state.theta.size),
        "gaussian": float(np.mean(list(gaussian.values()))),
        "orthogonal": float(np.mean(list(orthogonal.values()))),
        "gain": float(gains.mean()),
        "gain_stderr": float(disjoint.std(ddof=1) / np.sqrt(len(disjoint))) if len(disjoint) > 1 else None,
    }


def main(argv: list[str] | None = None) -> int:
    p = OneLineParser(prog="python benchmarks/step_quality.py", description=__doc__.splitlines()[0])
    p.add_argument("sources", nargs="+", metavar="SOURCE", help="checkpoints, or zero:CONFIG")
    p.add_argument("--draws", type=positive_int, default=12, metavar="K", help="steps per kind (default 12)")
    p.add_argument("--directions", type=positive_int, metavar="H", help="h instead of the config's")
    p.add_argument("--top", type=positive_int, metavar="B", help="b with --directions (default: H)")
    p.add_argument("--json", type=Path, default=RESULTS / "step_quality.json", help="where the rows go")
    args = p.parse_args(argv)
    if args.draws < 4:
        return fail(f"--draws: needs at least 4 to pair them, got {args.draws}")
    if args.top is not None and (args.directions is None or args.top > args.directions):
        return fail("--top: needs --directions, and at most that many")
    rows = []
    try:
        for source in args.sources:
            row = compare(source, args.draws, args.directions, args.top)
            rows.append(row)
            print(
                f"{source} (iteration {row['iteration']}, h {row['h']}, b {row['b']}, "
                f"d {row['theta_size']}): "
                f"mean cosine of two draws' steps: Gaussian {row['gaussian']:.3f}, orthogonal "
                f"{row['orthogonal']:.3f}, gain {row['gain']:+.3f} (+/- {row['gain_stderr']:.3f})",
                flush=True,
            )
    except (ConfigError, checkpoint.CheckpointError) as exc:
        return fail(str(exc))
    RESULTS.mkdir(exist_ok=True)
    record = {
        "command": " ".join(["python benchmarks/step_quality.py", *(argv or sys.argv[1:])]),
        "rows": rows,
    }
    args.json.write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
