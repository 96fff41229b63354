"""The study's three ARS runs under two readings of its code: its figures and a table of its claims.

    python benchmarks/study_readings.py [--iterations 1500] [--report] [--out runs/study_readings]

Two readings of the same runs (h = m = 16, v = 0.03, alpha 0.001, 0.02 or 0.06, V2):
``paper`` is the bundled ``paper_alpha{A}`` configs, trained on the unmodified reward, and
``code`` the ``paper_code_alpha{A}`` configs, whose training clips each step's reward to
[-1, 1] as the tutorial ARS script the study's hyperparameters come from does. Evaluation is
the unmodified reward in both. Each alpha runs the study's number of experiments (seeds 0 and
1 for 0.001 and 0.06, 0-2 for 0.02), each a trial of ``python -m ars_dist.sweep`` with one
worker (two side by side on 2 cores) that stops at --iterations or when its 100-episode check
passes (mean >= 300). The runs are two sweeps in OUT (``two_experiments``, then
``three_experiments``); run the same command again to continue a stopped one. ``--report``
runs nothing and reads the run dirs as they stand, so the figures and the table can be drawn
from runs still under way (the table says which claims are still open).

Draws ``OUT/study_alpha{A}.png`` (the 10-episode evaluation per iteration, averaged over the
experiments with a min-max band, both readings side by side, as the study's three figures; the
mean ends where a reading's shortest run does, a solved one, and each run is drawn whole too),
prints the claims table and writes ``benchmarks/results/study_readings.json``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

from time_to_solve import RESULTS, run_sweep

from rlcore.metrics import read_metrics

READINGS = {"paper": "paper_alpha{}", "code": "paper_code_alpha{}"}
LABELS = {"paper": "unmodified reward (our paper_alpha)", "code": "clipped reward (paper_code_alpha)"}
EXPERIMENTS = {"0.001": 2, "0.02": 3, "0.06": 2}  # the study's figures average this many runs
SWEEPS = {"two_experiments": ["0.06", "0.001"], "three_experiments": ["0.02"]}
THRESHOLD = 300.0
WALKS = 100.0  # a 10-episode evaluation of 100 covers about a third of the course


@dataclass(frozen=True)
class Experiment:
    """What one run shows, read from its metrics.csv."""

    reading: str
    alpha: str
    seed: int
    run_dir: str
    iterations: int  # run so far
    env_steps: int
    training_seconds: float
    mean_evaluation: float | None  # of all its 10-episode evaluations
    best_evaluation: float | None
    first_walks: int | None  # first iteration with an evaluation >= WALKS
    first_threshold: int | None  # first iteration with an evaluation >= THRESHOLD
    solved_at: int | None  # iteration of a passing 100-episode check
    complete: bool  # reached the iteration budget or solved


def config_name(reading: str, alpha: str) -> str:
    return READINGS[reading].format(alpha)


def run_dir(out: Path, sweep: str, reading: str, alpha: str, seed: int) -> Path:
    return out / sweep / "runs" / f"{config_name(reading, alpha)}__seed{seed}"


def read_experiment(path: Path, reading: str, alpha: str, seed: int, budget: int) -> Experiment | None:
    """The run in path as it stands; None when it has not started."""
    metrics = path / "metrics.csv"
    rows = read_metrics(metrics) if metrics.exists() else []
    if not rows:
        return None
    evals = [(int(r["iteration"]), float(r["eval/reward_mean"])) for r in rows if r["eval/reward_mean"]]
    passed = [
        int(r["iteration"])
        for r in rows
        if r["eval/solve_check_mean"] and float(r["eval/solve_check_mean"]) >= THRESHOLD
    ]
    last = rows[-1]

    def first(bar: float) -> int | None:
        return next((i for i, e in evals if e >= bar), None)

    values = [e for _, e in evals]
    return Experiment(
        reading,
        alpha,
        seed,
        str(path),
        int(last["iteration"]),
        int(last["env_steps"]),
        float(last["wall_seconds"]),
        sum(values) / len(values) if values else None,
        max(values) if values else None,
        first(WALKS),
        first(THRESHOLD),
        passed[0] if passed else None,
        int(last["iteration"]) >= budget or bool(passed),
    )


Judge = Callable[[list[Experiment | None]], str]  # a claim's verdict on its runs as they stand


def every(holds: Callable[[Experiment], bool], decided: Callable[[Experiment], bool]) -> Judge:
    """A claim about every run: 'not reproduced' once a run's final answer breaks it, 'reproduced'
    once every run's answer is final and holds, else 'open'. decided(run): its answer is final."""

    def judge(runs: list[Experiment | None]) -> str:
        started = [r for r in runs if r is not None]
        if any(decided(r) and not holds(r) for r in started):
            return "not reproduced"
        if len(started) == len(runs) and all(decided(r) for r in started):
            return "reproduced"
        return "open"

    return judge


def at_least_two_solve(runs: list[Experiment | None]) -> str:
    started = [r for r in runs if r is not None]
    if sum(r.solved_at is not None for r in started) >= 2:
        return "reproduced"
    done = len(started) == len(runs) and all(r.complete for r in started)
    return "not reproduced" if done else "open"


@dataclass(frozen=True)
class Claim:
    text: str
    alphas: tuple[str, ...]
    rule: str  # how we judge it, in words
    judge: Judge


CLAIMS = [
    Claim(
        "alpha = 0.001: the average reward stays above zero (one step to stay upright, then still), "
        "but the walker never takes sequential steps",
        ("0.001",),
        f"every run's mean evaluation > 0 and best evaluation < {WALKS:g} over its iterations",
        every(  # a walk disproves it at once; the rest needs the whole run
            lambda r: (
                r.best_evaluation is not None and r.best_evaluation < WALKS and (r.mean_evaluation or 0) > 0
            ),
            lambda r: r.complete or (r.best_evaluation or 0) >= WALKS,
        ),
    ),
    Claim(
        "alpha = 0.02: the walker takes multiple steps and keeps its balance (its onset varies widely)",
        ("0.02",),
        f"every run reaches an evaluation >= {WALKS:g}",
        every(lambda r: r.first_walks is not None, lambda r: r.complete or r.first_walks is not None),
    ),
    Claim(
        "alpha = 0.06: a sharp rise in reward at about iteration 100",
        ("0.06",),
        f"every run's first evaluation >= {WALKS:g} by iteration 150",
        every(
            lambda r: r.first_walks is not None and r.first_walks <= 150,
            lambda r: r.complete or r.iterations > 150 or r.first_walks is not None,
        ),
    ),
    Claim(
        "alpha = 0.06: clears the reward threshold in fewer than 400 iterations",
        ("0.06",),
        f"every run has an evaluation >= {THRESHOLD:g} before iteration 400",
        every(
            lambda r: r.first_threshold is not None and r.first_threshold < 400,
            lambda r: r.complete or r.iterations >= 400 or r.first_threshold is not None,
        ),
    ),
    Claim(
        "several runs with alpha in [0.01, 0.06] solve (100-episode mean >= 300)",
        ("0.02", "0.06"),
        "at least 2 of the 5 runs at alpha 0.02 and 0.06 pass their 100-episode check",
        at_least_two_solve,
    ),
]


def describe(r: Experiment | None, seed: int) -> str:
    """One run in a table cell: best and mean evaluation, when it first walked, where it ended."""
    if r is None:
        return f"s{seed}: not started"
    best = "-" if r.best_evaluation is None else f"{r.best_evaluation:.0f}"
    mean = "-" if r.mean_evaluation is None else f"{r.mean_evaluation:.0f}"
    walk = f"never {WALKS:g}" if r.first_walks is None else f"{WALKS:g} at {r.first_walks}"
    end = f"solved at {r.solved_at}" if r.solved_at is not None else f"{r.iterations} it."
    return f"s{seed}: best {best}, mean {mean}, {walk}, {end}"


def claims_table(experiments: dict[str, dict[str, list[Experiment | None]]]) -> tuple[str, list[dict]]:
    """The Markdown table of the study's claims, each judged under both readings, and its rows."""
    lines = ["| the study's claim | how we judge it | " + " | ".join(LABELS[k] for k in READINGS) + " |"]
    lines.append("|---|---|" + "---|" * len(READINGS))
    rows = []
    for claim in CLAIMS:
        cells: list[str] = []
        row: dict[str, object] = {"claim": claim.text, "rule": claim.rule}
        for reading in READINGS:
            runs = [r for a in claim.alphas for r in experiments[reading][a]]
            judged = claim.judge(runs)
            told = [
                (f"alpha {a} " if len(claim.alphas) > 1 else "") + describe(r, seed)
                for a in claim.alphas
                for seed, r in enumerate(experiments[reading][a])
            ]
            row[reading] = {"verdict": judged, "runs": told}
            cells.append(f"**{judged}**: " + "; ".join(told))
        rows.append(row)
        lines.append(f"| {claim.text} | {claim.rule} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n", rows


def figure(out: Path, alpha: str, experiments: dict[str, dict[str, list[Experiment | None]]]) -> Path | None:
    """OUT/study_alpha{A}.png from the runs that have been evaluated; None when none has."""
    dirs, labels = [], []
    for reading in READINGS:
        for r in experiments[reading][alpha]:
            if r is not None and r.mean_evaluation is not None:  # a run just begun has no curve yet
                dirs.append(r.run_dir)
                labels.append(LABELS[reading])
    if not dirs:
        return None
    path = out / f"study_alpha{alpha}.png"
    title = f"ARS alpha = {alpha}, mean of {EXPERIMENTS[alpha]} experiments (min-max band)"
    cmd = [sys.executable, "-m", "ars_dist.plot", *dirs, "--label", *labels, "--each", "--out", str(path)]
    subprocess.run([*cmd, "--title", title], check=True)
    return path


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--iterations", type=int, default=1500, help="budget per run (the study's 1500)")
    p.add_argument("--report", action="store_true", help="run nothing: read the runs as they stand")
    p.add_argument("--out", type=Path, default=Path("runs/study_readings"))
    args = p.parse_args()
    if args.iterations < 1:
        p.error(f"--iterations must be >= 1, got {args.iterations}")
    if not args.report:
        for sweep, alphas in SWEEPS.items():
            n = EXPERIMENTS[alphas[0]]
            configs = [config_name(reading, a) for a in alphas for reading in READINGS]
            spec = argparse.Namespace(
                config=configs,
                seeds=list(range(n)),
                workers_per_trial=1,
                iterations=args.iterations,
                max_env_steps=None,
                out=args.out / sweep,
            )
            run_sweep(spec)
    where = {a: sweep for sweep, alphas in SWEEPS.items() for a in alphas}
    experiments = {
        reading: {
            a: [
                read_experiment(run_dir(args.out, where[a], reading, a, s), reading, a, s, args.iterations)
                for s in range(n)
            ]
            for a, n in EXPERIMENTS.items()
        }
        for reading in READINGS
    }
    figures = [str(f) for a in EXPERIMENTS if (f := figure(args.out, a, experiments)) is not None]
    text, rows = claims_table(experiments)
    print("\n" + text)
    record = {
        "command": "python benchmarks/study_readings.py " + " ".join(sys.argv[1:]),
        "iterations": args.iterations,
        "claims": rows,
        "experiments": [
            asdict(r)
            for by_alpha in experiments.values()
            for runs in by_alpha.values()
            for r in runs
            if r is not None
        ],
        "figures": figures,
    }
    RESULTS.mkdir(exist_ok=True)
    path = RESULTS / "study_readings.json"
    path.write_text(json.dumps(record, indent=1))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
