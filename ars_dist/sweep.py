"""``python -m ars_dist.sweep``: configs x seeds as trials on Ray Tune, each a full training run.

    python -m ars_dist.sweep --config default --seeds 0-9 --out runs/sweep [--grid step_size=0.02,0.04]
                             [--iterations N] [--max-env-steps S] [--workers-per-trial 1] [--address ADDR]
    python -m ars_dist.sweep --resume runs/sweep
    python -m ars_dist.sweep --status runs/sweep   # where each trial stands, while it runs or after a stop

Every trial is the run ``python -m ars_dist.run --config C --seed S`` would make (same code, same
run dir contents, the same final theta bit for bit) with its own pool of
``--workers-per-trial`` rollout actors inside the placement group Tune reserves for it, so
trials run side by side as the cluster's CPUs allow (two 1-worker trials on 2 cores). Run dirs
go to ``OUT/runs/{config}__seed{S}``; Tune's experiment state to ``OUT/tune``, which
``--resume`` restores: finished trials stay finished, interrupted ones continue from their
own checkpoints. At the end one row per trial goes to ``OUT/results.csv``, ``.json`` and
``.md``.
"""

from __future__ import annotations

import argparse
import csv
import io
import itertools
import json
import logging
import sys
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import yaml

from ars_dist import checkpoint
from ars_dist.config import FIELDS, ARSConfig, from_mapping
from rlcore.cli import OneLineParser, check_new_run_dir, fail, key_help, positive_int
from rlcore.config import ConfigError, read_config_file
from rlcore.envs import describe_env
from rlcore.files import atomic_write_bytes
from rlcore.metrics import read_metrics

log = logging.getLogger("ars_dist")
SPEC = "sweep.json"
COLUMNS = (
    "config",
    "seed",
    "status",
    "solved",
    "iteration",
    "env_steps",
    "restarts",
    "training_seconds",
    "best_eval",
    "check_mean",
    "check_falls",
    "answer",
)


@dataclass(frozen=True)
class Trial:
    """One config and seed: its label, its resolved config values and its run dir (under OUT)."""

    config: str
    seed: int
    values: dict[str, Any]
    run_dir: str

    @property
    def name(self) -> str:
        return f"{self.config}__seed{self.seed}"


def parse_seeds(items: list[str]) -> list[int]:
    """Seeds from items like ``0 1 2`` or ``0-9`` (inclusive); one-line ConfigError otherwise."""
    seeds: list[int] = []
    for item in items:
        first, dash, last = item.partition("-")
        try:
            low, high = int(first), int(last if dash else first)
        except ValueError:
            raise ConfigError(f"--seeds: expected whole numbers or ranges like 0-9, got {item!r}") from None
        if low < 0 or high < low:
            raise ConfigError(f"--seeds: {item!r} is not a range of seeds >= 0 (low-high)")
        seeds += [s for s in range(low, high + 1) if s not in seeds]
    return seeds


def parse_grid(items: list[str], flag: str = "--grid") -> list[dict[str, Any]]:
    """Every combination of ``KEY=V1,V2,...`` items (values read as YAML scalars), in order;
    errors name flag, the command-line flag the items came from."""
    axes: list[tuple[str, list[Any]]] = []
    for item in items:
        key, eq, values = item.partition("=")
        if not eq or not key or not values:
            raise ConfigError(f"{flag}: expected KEY=V1,V2,..., got {item!r}")
        if key not in FIELDS or key in ("seed", "phases"):
            raise ConfigError(f"{flag}: {key!r} is not a config key a grid can vary")
        if key in (k for k, _ in axes):
            raise ConfigError(f"{flag}: {key!r} is given twice")
        try:
            parsed = [yaml.safe_load(v) for v in values.split(",")]
        except yaml.YAMLError:
            raise ConfigError(f"{flag}: cannot read the values of {key!r}: {values!r}") from None
        axes.append((key, parsed))
    return [
        dict(zip([k for k, _ in axes], combo, strict=True))
        for combo in itertools.product(*[v for _, v in axes])
    ]


def plan(args: argparse.Namespace) -> list[Trial]:
    """The trials of the flags, each config validated; raises ConfigError before anything is written."""
    seeds = parse_seeds(args.seeds)
    grid = parse_grid(args.grid or [])
    budget = {"iterations": args.iterations, "max_env_steps": args.max_env_steps}
    trials = []
    for name in args.config:
        values, source = read_config_file(name, "ars_dist")
        label = Path(name).stem if name.endswith((".yaml", ".yml")) else name
        for point in grid:
            # A value's "/" (a path to init from) would nest the run dir: "_" stands in for it.
            tag = ",".join([label, *(f"{k}={v}".replace("/", "_") for k, v in point.items())])
            base = from_mapping(values, source=source)
            if point:
                try:
                    base = from_mapping(point, base=base, source="--grid")
                except ConfigError as exc:
                    raise ConfigError(f"--grid {tag}: {exc}") from None
            # An unusable init is refused here; a usable one made absolute (trials run in dirs of their own).
            if base.init is not None:
                info = describe_env(base.env_id)
                try:
                    checkpoint.initial_state(base, info.n_act, info.n_obs)
                except ConfigError as exc:
                    raise ConfigError(f"{tag}: init: {exc}") from None
                init = str(checkpoint.resolve(base.init).resolve())
                base = from_mapping({"init": init}, base=base, source="--grid")
            for seed in seeds:
                flags = {"seed": seed, **{k: v for k, v in budget.items() if v is not None}}
                cfg = from_mapping(flags, base=base, source="flags")
                # Absolute: Tune runs each trial in a working dir of its own.
                run_dir = str(args.out.resolve() / "runs" / f"{tag}__seed{seed}")
                trials.append(Trial(tag, seed, cfg.to_dict(), run_dir))
    names = [t.name for t in trials]
    twice = next((n for n in names if names.count(n) > 1), None)
    if twice is not None:
        raise ConfigError(
            f"--config/--grid: two trials would both be {twice!r} (a config or value given twice)"
        )
    for env_id in {t.values["env_id"] for t in trials}:
        describe_env(env_id)
    return trials


def run_trial(config: dict[str, Any]) -> None:
    """The Tune trainable: one training run in its run dir, new or resumed, reported per iteration."""
    from ray import tune

    from ars_dist.pool import WorkerPool
    from ars_dist.training import train_in

    spec = config["spec"]
    trial = Trial(**spec["trial"])
    cfg = from_mapping(trial.values, source=f"trial {trial.name}")
    run_dir = Path(trial.run_dir)
    state = None
    if (run_dir / "checkpoint.npz").is_file():
        state, stored = checkpoint.load(run_dir / "checkpoint.npz")
        if stored != cfg:
            raise ConfigError(f"{run_dir}: holds a run of another config than trial {trial.name}")
    pool = WorkerPool(spec["workers"], cfg.env_id, directions_per_task=cfg.directions_per_task)
    try:

        def report(row: dict[str, Any]) -> None:
            tune.report({k: v for k, v in row.items() if isinstance(v, int | float)})

        train_in(run_dir, cfg, pool, state, report)
    finally:
        pool.close()


def row_of(trial: Trial, status: str) -> dict[str, Any]:
    """A trial's row of the results table, read from its run dir's result.json; for a run that
    has not ended, its progress so far from metrics.csv (no check, so solved stays empty)."""
    row: dict[str, Any] = dict.fromkeys(COLUMNS, None) | {"config": trial.config, "seed": trial.seed}
    row["status"] = status
    path = Path(trial.run_dir) / "result.json"
    metrics = Path(trial.run_dir) / "metrics.csv"
    rows = read_metrics(metrics) if metrics.is_file() else []
    if rows:  # how often the run went back to its start (restart_env_steps)
        row["restarts"] = int(rows[-1].get("train/restarts") or 0)
    if not path.is_file() and rows:
        evals = [float(r["eval/reward_mean"]) for r in rows if r.get("eval/reward_mean")]
        row |= {
            "iteration": int(rows[-1]["iteration"]),
            "env_steps": int(rows[-1]["env_steps"]),
            "training_seconds": round(float(rows[-1]["wall_seconds"]), 1),
            "best_eval": round(max(evals), 2) if evals else None,
        }
    if path.is_file():
        result = json.loads(path.read_text())
        row |= {
            "solved": result["solved"],
            "iteration": result["iteration"],
            "env_steps": result["env_steps"],
            "training_seconds": round(result["wall_seconds"], 1),
            "best_eval": round(result["best_eval"], 2),
            "check_mean": round(result["check"]["mean"], 2),
            "check_falls": round(result["check"]["fall_fraction"], 3),
            "answer": str(Path(trial.run_dir) / result["answer"]),
        }
    return row


def markdown(rows: list[dict[str, Any]]) -> str:
    """The results table in Markdown."""
    head = ["config", "seed", "status", "solved", "iteration", "env steps", "restarts", "training s"]
    head += ["best eval", "check mean", "falls"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        cells = [r["config"], r["seed"], r["status"], r["solved"], r["iteration"], r["env_steps"]]
        cells += [r["restarts"], r["training_seconds"], r["best_eval"], r["check_mean"], r["check_falls"]]
        lines.append("| " + " | ".join("-" if c is None else str(c) for c in cells) + " |")
    return "\n".join(lines) + "\n"


def write_results(out: Path, rows: list[dict[str, Any]]) -> None:
    """OUT/results.csv, results.json and results.md, each written atomically."""
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=COLUMNS)
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_bytes(out / "results.csv", text.getvalue().encode())
    atomic_write_bytes(out / "results.json", json.dumps(rows, indent=1).encode())
    atomic_write_bytes(out / "results.md", markdown(rows).encode())


def parser() -> argparse.ArgumentParser:
    p = OneLineParser(
        prog="python -m ars_dist.sweep",
        description=__doc__.splitlines()[0],
        epilog="config keys a --grid can vary (docs/configs.md):\n" + key_help(ARSConfig),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "--config", nargs="+", metavar="NAME|PATH", help="bundled configs or YAML files (default: default)"
    )
    p.add_argument(
        "--seeds", nargs="+", default=["0"], metavar="S", help="seeds: 0 1 2 or ranges like 0-9 (default 0)"
    )
    p.add_argument(
        "--grid", nargs="+", metavar="KEY=V1,V2", help="config keys to vary: every combination is a config"
    )
    p.add_argument(
        "--iterations", type=positive_int, metavar="N", help="per-trial budget in iterations (overrides)"
    )
    p.add_argument(
        "--max-env-steps", type=positive_int, metavar="S", help="per-trial budget in env steps (overrides)"
    )
    p.add_argument(
        "--workers-per-trial",
        type=positive_int,
        default=1,
        metavar="N",
        help="rollout actors per trial (default 1)",
    )
    p.add_argument("--out", type=Path, metavar="DIR", help="sweep directory (default runs/sweep__{time})")
    p.add_argument("--resume", type=Path, metavar="DIR", help="restore the stopped sweep in DIR")
    p.add_argument(
        "--status",
        type=Path,
        metavar="DIR",
        help="print where each trial of the sweep in DIR stands (running or stopped); runs nothing",
    )
    p.add_argument(
        "--address",
        metavar="ADDR",
        help="join a Ray cluster (auto, host:port, ray://...); default: embedded Ray",
    )
    return p


def prepare(args: argparse.Namespace) -> tuple[Path, list[Trial], int]:
    """(out, trials, workers per trial) of a new sweep, or of the one to restore; writes nothing."""
    for flag in ("resume", "status"):
        if getattr(args, flag) is not None:
            given = [f for f in ("config", "grid", "iterations", "max_env_steps", "out") if getattr(args, f)]
            if given or args.seeds != ["0"] or args.workers_per_trial != 1 or (args.resume and args.status):
                raise ConfigError(f"--{flag} takes the sweep as it was planned: drop the other sweep flags")
            return read_spec(getattr(args, flag), f"--{flag}")
    import time

    args.config = args.config or ["default"]
    args.out = args.out or Path("runs") / f"sweep__{time.strftime('%Y%m%d-%H%M%S')}"
    trials = plan(args)
    check_new_run_dir(args.out, held=(SPEC, "tune", "runs"), what="a sweep", hint=f"use --resume {args.out}")
    return args.out, trials, args.workers_per_trial


def write_spec(out: Path, trials: list[Trial], workers: int, argv: list[str]) -> None:
    """OUT/sweep.json: the planned trials, which --resume and --status read back."""
    out.mkdir(parents=True, exist_ok=True)
    spec = {"trials": [asdict(t) for t in trials], "workers_per_trial": workers, "argv": argv}
    atomic_write_bytes(out / SPEC, json.dumps(spec, indent=1).encode())


def read_spec(out: Path, flag: str) -> tuple[Path, list[Trial], int]:
    """(out, trials, workers per trial) of the sweep planned in out; one-line ConfigError if none."""
    try:
        spec = json.loads((out / SPEC).read_text())
        return out, [Trial(**t) for t in spec["trials"]], int(spec["workers_per_trial"])
    except (OSError, ValueError, KeyError, TypeError):
        raise ConfigError(f"{flag}: {out} holds no readable sweep ({SPEC})") from None


def progress(trials: list[Trial]) -> list[dict[str, Any]]:
    """Every trial's row as its run dir stands: done, unfinished (running or stopped) or not begun."""
    rows = [row_of(t, "") for t in trials]
    for r in rows:  # only result.json says solved; metrics.csv alone, an iteration
        begun = "not begun" if r["iteration"] is None else "unfinished"
        r["status"] = "done" if r["solved"] is not None else begun
    return rows


def sweep(out: Path, trials: list[Trial], workers: int, resume: bool) -> list[dict[str, Any]]:
    """Runs (or restores) the trials on Tune in the connected Ray; returns the results rows."""
    from ray import tune

    trainable = tune.with_resources(run_trial, tune.PlacementGroupFactory([{}] + [{"CPU": 1}] * workers))
    storage = str(out.resolve())
    if resume and tune.Tuner.can_restore(out.resolve() / "tune"):
        # Restoring, Tune reads every trial's metrics and warns, with a traceback line each, for
        # every trial that had not begun; our rows come from the run dirs, so that is no news.
        logging.getLogger("ray.tune.analysis.experiment_analysis").setLevel(logging.ERROR)
        tuner = tune.Tuner.restore(storage + "/tune", trainable, resume_unfinished=True, restart_errored=True)
    else:
        specs = [{"trial": asdict(t), "workers": workers} for t in trials]
        tuner = tune.Tuner(
            trainable,
            param_space={"spec": tune.grid_search(specs)},
            run_config=tune.RunConfig(name="tune", storage_path=storage, verbose=0, callbacks=[_lines()]),
            tune_config=tune.TuneConfig(reuse_actors=False),
        )
    grid = tuner.fit()  # Ctrl-C: Tune saves its state and returns, with the stopped trials in it
    # A restored trial that has not reported yet comes back with no config: its row is its run dir's.
    reported = [((r.config or {}).get("spec"), r.error) for r in (grid[k] for k in range(len(grid)))]
    failed = {Trial(**spec["trial"]).name for spec, error in reported if spec and error}
    rows = [row_of(t, "ERROR" if t.name in failed else "done") for t in trials]
    for r in rows:  # a trial ends with its result.json; one without it was stopped or not begun
        if r["status"] == "done" and r["solved"] is None:
            r["status"] = "unfinished"
    return rows


def _lines() -> Any:
    """A Tune callback that prints one line as each trial ends."""
    from ray import tune

    class Lines(tune.Callback):
        def on_trial_complete(self, iteration: int, trials: list, trial: Any, **info: Any) -> None:
            t = Trial(**trial.config["spec"]["trial"])
            row = row_of(t, "done")
            verdict = "solved" if row["solved"] else "not solved"
            print(
                f"{t.name}: {verdict} at iteration {row['iteration']}, {row['env_steps']} env steps, "
                f"{row['restarts']} restarts, {row['training_seconds']} s; "
                f"check {row['check_mean']} (falls {row['check_falls']})",
                flush=True,
            )

        def on_trial_error(self, iteration: int, trials: list, trial: Any, **info: Any) -> None:
            print(f"{Trial(**trial.config['spec']['trial']).name}: failed (see {trial.path})", flush=True)

    return Lines()


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s: %(message)s")
    try:
        out, trials, workers = prepare(args)
    except ConfigError as exc:
        return fail(str(exc))
    if args.status is not None:
        rows = progress(trials)
        print(markdown(rows), end="")
        print(f"{sum(r['status'] == 'done' for r in rows)} of {len(rows)} trials done; sweep dir {out}")
        return 0
    from rlcore.cluster import connect

    try:
        where = connect(args.address, workers)
    except ConfigError as exc:
        return fail(str(exc))
    if args.resume is None:
        write_spec(out, trials, workers, sys.argv[1:])
    print(f"{len(trials)} trials, {workers} rollout workers each, on {where}; sweep dir {out}", flush=True)
    import ray

    ended: list[dict[str, Any]] | None = None  # None: interrupted before Tune could take the signal
    try:
        ended = sweep(out, trials, workers, resume=args.resume is not None)
    except KeyboardInterrupt:
        pass
    finally:
        ray.shutdown()  # before Tune's exit hook, which would wait on a Ray with trials still running
    if ended is None or any(r["status"] == "unfinished" for r in ended):
        print(f"\ninterrupted; continue with: python -m ars_dist.sweep --resume {out}", file=sys.stderr)
        return 130
    write_results(out, ended)
    print(markdown(ended), end="")
    print(f"results: {out / 'results.md'}, {out / 'results.csv'}, {out / 'results.json'}")
    return 0 if all(r["status"] == "done" for r in ended) else 1


if __name__ == "__main__":
    sys.exit(main())
