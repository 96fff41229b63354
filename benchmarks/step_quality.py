"""How much of one iteration's ARS step is signal, and what a change of the config does to that.

    python benchmarks/step_quality.py SOURCE [SOURCE ...] [--draws 12]
                                      [--vs KEY=V1,V2,... ...] [--json FILE]

Each SOURCE is a checkpoint (.npz: a run's ``phase1.npz`` is its state when phase 1 began) or
``zero:CONFIG`` (the zero policy under that config, e.g. ``zero:default``). From it the script
takes ``--draws`` training steps exactly as the run would there (the config in force at its
phases, through the trainer and its in-process pool), each on another iteration's seeds (new
directions and terrains), then the same draws under each change ``--vs`` names (every
combination of its values, laid over that config; default ``orthogonal_directions=true``).
For two independent draws g1, g2 of a step, E[cos(g1, g2)] is about |E g|^2 / E|g|^2: the share
of a step that is the expected step rather than the draw's noise. It prints that mean cosine
over all pairs of draws, the config's and each change's, and each change's gain: the mean over
pairs of the cosine of two of its draws less that of the same two draws under the config (with
the std error of the mean over the disjoint pairs), and how long its steps are against the
config's (mean norms). A cleaner step may be a shorter one, and the share says nothing of how
far a step goes: it screens a change's noise cheaply, on draws the seeds of a run cannot blur,
before any run, and does not replace one.
Writes ``benchmarks/results/step_quality.json`` (or ``--json FILE``).
"""

from __future__ import annotations

import dataclasses
import json
import sys
from itertools import combinations
from pathlib import Path
from typing import Any

import numpy as np

from ars_dist import checkpoint
from ars_dist.checkpoint import TrainState
from ars_dist.config import ARSConfig, from_mapping, load_config
from ars_dist.coordinator import Trainer
from ars_dist.rollout import LocalPool
from ars_dist.sweep import parse_grid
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
    no_restart = dataclasses.replace(flat, restart_env_steps=None, restart_phase=1)
    return dataclasses.replace(state, phase_starts=()), no_restart


def steps(state: TrainState, cfg: ARSConfig, draws: int) -> np.ndarray:
    """(draws, n_act * n_obs) the steps the trainer takes from state on draws iterations' seeds."""
    info = describe_env(cfg.env_id)
    pool = LocalPool(cfg.env_id)
    out = []
    try:
        for k in range(draws):
            draw = dataclasses.replace(state, iteration=FIRST_ITERATION + k)
            trainer = Trainer(cfg, pool, draw, info.low, info.high)
            trainer.iterate()
            out.append((trainer.state.theta - state.theta).ravel())
    finally:
        pool.close()
    return np.array(out)


def cosines(g: np.ndarray) -> dict[tuple[int, int], float]:
    unit = g / np.linalg.norm(g, axis=1, keepdims=True)
    return {(a, b): float(unit[a] @ unit[b]) for a, b in combinations(range(len(g)), 2)}


def compare(source: str, draws: int, changes: list[dict[str, Any]]) -> dict:
    """The row of one source: the config's share of signal and each change's, paired draw for draw."""
    state, cfg = start(source)
    variants = [from_mapping(change, base=cfg, source="--vs") for change in changes]
    base_steps = steps(state, cfg, draws)
    base, length = cosines(base_steps), float(np.linalg.norm(base_steps, axis=1).mean())
    row: dict[str, Any] = {
        "source": source,
        "iteration": state.iteration,
        "h": cfg.num_directions,
        "b": cfg.top,
        "noise_std": cfg.noise_std,
        "fitness": cfg.fitness,
        "theta_size": int(state.theta.size),
        "share": float(np.mean(list(base.values()))),
        "length": length,
        "changes": [],
    }
    for change, variant in zip(changes, variants, strict=True):
        other_steps = steps(state, variant, draws)
        other = cosines(other_steps)
        gains = np.array([other[p] - base[p] for p in base])
        disjoint = np.array([other[(a, a + 1)] - base[(a, a + 1)] for a in range(0, draws - 1, 2)])
        row["changes"].append(
            {
                "change": change,
                "share": float(np.mean(list(other.values()))),
                "gain": float(gains.mean()),
                "gain_stderr": float(disjoint.std(ddof=1) / np.sqrt(len(disjoint))),
                "length_ratio": float(np.linalg.norm(other_steps, axis=1).mean()) / length,
            }
        )
    return row


def main(argv: list[str] | None = None) -> int:
    p = OneLineParser(prog="python benchmarks/step_quality.py", description=__doc__.splitlines()[0])
    p.add_argument("sources", nargs="+", metavar="SOURCE", help="checkpoints, or zero:CONFIG")
    p.add_argument(
        "--draws", type=positive_int, default=12, metavar="K", help="steps per config (default 12)"
    )
    p.add_argument(
        "--vs",
        nargs="+",
        default=["orthogonal_directions=true"],
        metavar="KEY=V1,V2,...",
        help="the changes to compare, every combination (default: orthogonal_directions=true)",
    )
    p.add_argument("--json", type=Path, default=RESULTS / "step_quality.json", help="where the rows go")
    args = p.parse_args(argv)
    if args.draws < 4:
        return fail(f"--draws: needs at least 4 to pair them, got {args.draws}")
    rows = []
    try:
        changes = parse_grid(args.vs, "--vs")
        for source in args.sources:
            row = compare(source, args.draws, changes)
            rows.append(row)
            print(
                f"{source} (iteration {row['iteration']}, h {row['h']}, b {row['b']}, "
                f"d {row['theta_size']}): mean cosine of two draws' steps {row['share']:.3f}, "
                f"mean step length {row['length']:.3g}",
                flush=True,
            )
            for c in row["changes"]:
                change = ", ".join(f"{k}={v}" for k, v in c["change"].items())
                print(
                    f"  {change}: {c['share']:.3f}, gain {c['gain']:+.3f} (+/- {c['gain_stderr']:.3f}), "
                    f"steps {c['length_ratio']:.2f}x as long"
                )
    except (ConfigError, checkpoint.CheckpointError) as exc:
        return fail(str(exc))
    args.json.parent.mkdir(parents=True, exist_ok=True)
    command = " ".join(["python benchmarks/step_quality.py", *(argv or sys.argv[1:])])
    record = {"command": command, "rows": rows}
    args.json.write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
