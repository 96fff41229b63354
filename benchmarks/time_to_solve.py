"""Env steps and wall-clock until a config solves BipedalWalker-v3, per seed, on ``ars_dist.sweep``.

    python benchmarks/time_to_solve.py [--seeds 0-9] [--config default] [--workers-per-trial 2]
                                       [--max-env-steps 25000000] [--out runs/time_to_solve/default]
                                       [--json benchmarks/results/time_to_solve.json]

Each seed is one trial of ``python -m ars_dist.sweep`` (the run ``python -m ars_dist.run --config
C --seed S`` makes, bit for bit) that stops when its full check passes or at the env-step
budget. With the default 2 workers per trial on 2 cores the trials run one after another, so
each one's training seconds are those of a 2-worker run, the way ``make run`` trains. An OUT
that holds the same sweep is resumed (or just read, when it is done). Prints the per-seed
table, the median over all seeds (an unsolved seed counts as slower than any solved one), the
issue's targets and how many solved answers hold the bar on 100 fresh episodes (``python -m
ars_dist.evaluate RUN --episodes 100 --seed 7``), draws every seed's learning curve into
``OUT/curves.png`` and writes ``benchmarks/results/time_to_solve.json`` (the README's
headline; ``--json`` writes another file, for a sweep on other seeds).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

RESULTS = Path(__file__).parent / "results"
# The goal of the "every seed walks" issue, checked on what the sweep measured.
TARGETS = {"solved_share": 0.9, "max_env_steps": 25e6, "median_env_steps": 10e6, "median_minutes": 12.0}
CHECK_MEAN, CHECK_FALLS = 310.0, 0.02
# Every solved answer is also scored on episodes no check has seen:
# `python -m ars_dist.evaluate RUN --episodes 100 --seed 7`.
FRESH_SEED, FRESH_EPISODES = 7, 100


def median_to_solve(rows: list[dict]) -> dict[str, float] | None:
    """The median seed's env steps and training seconds, unsolved seeds counting as slowest.

    None when the median seed did not solve within the budget.
    """
    order = sorted(rows, key=lambda r: (not r["solved"], r["env_steps"]))
    n = len(order)
    middle = order[(n - 1) // 2 : n // 2 + 1]  # one seed for odd n, two for even n
    if not all(r["solved"] for r in middle):
        return None
    return {k: statistics.mean(float(r[k]) for r in middle) for k in ("env_steps", "training_seconds")}


def verdicts(rows: list[dict], median: dict[str, float] | None) -> dict[str, bool]:
    solved = [r for r in rows if r["solved"]]
    return {
        f"at least {TARGETS['solved_share']:.0%} of seeds solved": len(solved)
        >= TARGETS["solved_share"] * len(rows),
        "each solve within 25 M env steps": all(r["env_steps"] <= TARGETS["max_env_steps"] for r in solved),
        "median at most 10 M env steps": median is not None
        and median["env_steps"] <= TARGETS["median_env_steps"],
        "median at most 12 minutes of training": median is not None
        and median["training_seconds"] <= 60 * TARGETS["median_minutes"],
        f"every solved check mean >= {CHECK_MEAN:g} with falls <= {CHECK_FALLS:.0%}": all(
            r["check_mean"] >= CHECK_MEAN and r["check_falls"] <= CHECK_FALLS for r in solved
        ),
    }


def table(record: dict) -> str:
    """The per-seed table, the median and the targets met or missed, in Markdown."""
    rows, median, args = record["rows"], record["median"], record["args"]
    solved = sum(r["solved"] for r in rows)
    lines = [
        f"Config `{args['config']}`, {args['workers_per_trial']} workers per seed, budget "
        f"{args['max_env_steps'] / 1e6:g} M env steps: **{solved} of {len(rows)} seeds solved**.",
        "",
        "| seed | solved | iteration | env steps | restarts | training min | full check (and confirmation) "
        f"| falls | {FRESH_EPISODES} fresh episodes (--seed {FRESH_SEED}) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        fresh = f"{r['fresh_mean']:.1f}, {100 * r['fresh_falls']:.3g}% falls" if "fresh_mean" in r else "-"
        lines.append(
            f"| {r['seed']} | {'yes' if r['solved'] else 'no'} | {r['iteration']} | {r['env_steps']:,} | "
            f"{r.get('restarts', '-')} | {r['training_seconds'] / 60:.1f} | {r['check_mean']:.1f} | "
            f"{100 * r['check_falls']:.3g}% | {fresh} |"
        )
    if median is None:
        lines.append(f"| median of {len(rows)} | not solved by the median seed | | | | | | | |")
    else:
        minutes = median["training_seconds"] / 60
        lines.append(f"| median of {len(rows)} | | | {median['env_steps']:,.0f} | | {minutes:.1f} | | | |")
    lines.append("")
    lines += [f"- {target}: {'met' if met else 'MISSED'}" for target, met in record["targets"].items()]
    lines.append(f"- {holding(rows)}")
    return "\n".join(lines) + "\n"


def holding(rows: list[dict]) -> str:
    """How many solved answers hold the check's bar on fresh episodes (a check passed often
    enough passes a walker a little below its bar: docs/calibration.md, V2)."""
    fresh = [r for r in rows if "fresh_mean" in r]
    held = sum(r["fresh_mean"] >= CHECK_MEAN and r["fresh_falls"] <= CHECK_FALLS for r in fresh)
    return (
        f"solved answers at mean >= {CHECK_MEAN:g} with falls <= {CHECK_FALLS:.0%} on {FRESH_EPISODES} "
        f"fresh episodes: {held} of {len(fresh)}"
    )


def score_fresh(rows: list[dict], out: Path) -> None:
    """Adds fresh_mean and fresh_falls to each solved row: its answer on FRESH_EPISODES fresh
    episodes, by ``python -m ars_dist.evaluate`` (kept in OUT/fresh/, so a sweep read again
    does not run them again)."""
    for r in rows:
        if not r["solved"]:
            continue
        run = out / "runs" / f"{r['config']}__seed{r['seed']}"
        path = out / "fresh" / f"{run.name}.json"
        if not path.exists():
            path.parent.mkdir(exist_ok=True)
            flags = ["--episodes", str(FRESH_EPISODES), "--seed", str(FRESH_SEED), "--json", str(path)]
            subprocess.run([sys.executable, "-m", "ars_dist.evaluate", str(run), *flags], check=True)
        summary = json.loads(path.read_text())
        r["fresh_mean"], r["fresh_falls"] = summary["mean"], summary["fall_fraction"]


def sweep_command(args: argparse.Namespace) -> list[str]:
    """The sweep to run: a new one, or --resume of OUT when it holds this very sweep.

    args: config (a name, or a list of them), seeds, workers_per_trial, out, and the per-trial
    budget: max_env_steps and/or iterations (either may be None or absent).
    """
    configs = [args.config] if isinstance(args.config, str) else list(args.config)
    budget = {k: getattr(args, k, None) for k in ("max_env_steps", "iterations")}
    budget = {k: v for k, v in budget.items() if v is not None}
    spec_path = args.out / "sweep.json"
    if not spec_path.exists():
        flags = ["--config", *configs, "--seeds", *map(str, args.seeds)]
        flags += ["--workers-per-trial", str(args.workers_per_trial)]
        for key, value in budget.items():
            flags += ["--" + key.replace("_", "-"), str(value)]
        return [*flags, "--out", str(args.out)]
    spec = json.loads(spec_path.read_text())
    planned = sorted(t["seed"] for t in spec["trials"])
    wanted = sorted(s for _ in configs for s in args.seeds)
    same_budget = all({t["values"][k] for t in spec["trials"]} == {v} for k, v in budget.items())
    if (planned, same_budget, spec["workers_per_trial"]) != (wanted, True, args.workers_per_trial):
        sys.exit(f"error: --out: {args.out} holds another sweep (seeds {planned}); choose another --out")
    return ["--resume", str(args.out)]


def run_sweep(args: argparse.Namespace) -> list[dict]:
    """Runs, continues or just reads the sweep of args in args.out; its rows. Exits on its error or Ctrl-C."""
    try:
        code = subprocess.run([sys.executable, "-m", "ars_dist.sweep", *sweep_command(args)]).returncode
    except KeyboardInterrupt:  # the sweep below checkpoints its trials and says so
        sys.exit(f"interrupted: run the same command to continue the sweep in {args.out}")
    if code:
        sys.exit(code)  # the sweep printed its own one-line error
    return json.loads((args.out / "results.json").read_text())


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", nargs="+", default=["0-9"], help="seeds or ranges (default 0-9)")
    p.add_argument("--config", default="default")
    p.add_argument("--workers-per-trial", type=int, default=2)
    p.add_argument("--max-env-steps", type=int, default=25_000_000, help="budget per seed")
    p.add_argument("--out", type=Path, help="sweep dir (default runs/time_to_solve/CONFIG)")
    p.add_argument("--json", type=Path, default=RESULTS / "time_to_solve.json", help="results file")
    args = p.parse_args()
    from ars_dist.sweep import parse_seeds

    args.seeds = parse_seeds(args.seeds)
    args.out = args.out or Path("runs/time_to_solve") / Path(args.config).stem
    rows = run_sweep(args)
    score_fresh(rows, args.out)
    median = median_to_solve(rows)
    targets = verdicts(rows, median)
    record = {
        "args": {**vars(args), "out": str(args.out), "json": str(args.json)},
        "rows": rows,
        "median": median,
        "targets": targets,
    }
    print("\n" + table(record))
    dirs = [str(args.out / "runs" / f"{r['config']}__seed{r['seed']}") for r in rows]
    labels = [f"seed {r['seed']}" for r in rows]
    subprocess.run(
        [
            sys.executable,
            "-m",
            "ars_dist.plot",
            *dirs,
            "--out",
            str(args.out / "curves.png"),
            "--x",
            "env_steps",
            "--label",
            *labels,
        ],
        check=True,
    )
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(record, indent=1))


if __name__ == "__main__":
    main()
