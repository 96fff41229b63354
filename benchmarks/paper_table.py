"""The study's run-time table, row by row, with our tools: wall-clock against the paper's.

    python benchmarks/paper_table.py [--scale F] [--workers W] [--rows ROW ...] [--out runs/paper_table]

Each row runs through our real CLI as a subprocess: the three naive policies through
``baselines.run``, Deep Q through ``dqn.run`` (one actor, as in the study: serial), and the
three ARS runs through ``ars_dist.run --config paper_alpha{alpha}`` on W rollout workers, then
the same three as the study's code most likely ran them (``paper_code_alpha{alpha}``, the
training reward clipped to [-1, 1]; ``benchmarks/study_readings.py`` runs all their experiments).
``--scale 0.1`` runs a tenth of each row's episodes (ARS: iterations) for a quick look; the
table says so. An ARS run stops early once its 100-episode check passes, as the study's did.

The paper's seconds are scaled to the count we ran. Our seconds are the run's own training
(or evaluation) clock, without Ray's start-up (the JSON has the whole subprocess's). Env steps
differ by policy (a fall ends an episode after ~100 steps, standing still lasts 1600), so
seconds per 1000 env steps is the figure that compares across rows and machines. ARS steps
count training rollouts only; its periodic evaluations run inside its clock.

A row's run dir is reused when it is complete and resumed when interrupted, so a long table
can be built over several calls; DQN and ARS runs are continued when a larger count is asked
for, and read as they stood at the count asked (``--scale 0.1`` after a full run re-reads it).
Writes ``benchmarks/results/paper_table_scale{F}.json`` and prints its table: the rows of this
call, with those of earlier calls at the same scale that it did not run again (each row keeps
the command that measured it).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rlcore.metrics import read_metrics

RESULTS = Path(__file__).parent / "results"


@dataclass(frozen=True)
class Row:
    key: str
    label: str
    tool: str  # baselines | dqn | ars
    paper_count: int
    paper_seconds: float
    arg: str  # the baseline policy, the DQN variant or the ARS config


# The study's "Algorithms and Run Times" table (serial run times on the authors' machine).
ROWS = [
    Row("random", "Random", "baselines", 1000, 181, "random"),
    Row("periodic", "Periodic (inch forward)", "baselines", 1000, 298, "periodic"),
    Row("stationary", "Stationary", "baselines", 1000, 354, "stationary"),
    Row("dqn", "Deep Q", "dqn", 10000, 3861, "paper"),
    Row("ars0.001", "ARS alpha=0.001", "ars", 1500, 1212, "paper_alpha0.001"),
    Row("ars0.02", "ARS alpha=0.02", "ars", 1500, 8428, "paper_alpha0.02"),
    Row("ars0.06", "ARS alpha=0.06", "ars", 1500, 6864, "paper_alpha0.06"),
    # The same three runs as the study's code most likely ran them (training reward clipped).
    Row("code0.001", "ARS alpha=0.001, clipped", "ars", 1500, 1212, "paper_code_alpha0.001"),
    Row("code0.02", "ARS alpha=0.02, clipped", "ars", 1500, 8428, "paper_code_alpha0.02"),
    Row("code0.06", "ARS alpha=0.06, clipped", "ars", 1500, 6864, "paper_code_alpha0.06"),
]


def command(row: Row, count: int, run_dir: Path, workers: int, seed: int) -> list[str] | None:
    """The CLI call that runs row into run_dir, or continues it to count; None when it got there."""
    if row.tool == "baselines":
        if (run_dir / "summary.json").exists():
            return None
        return [
            *("baselines.run", "--policy", row.arg, "--episodes", str(count)),
            *("--workers", str(workers), "--seed", str(seed), "--out", str(run_dir)),
        ]
    rows = _rows(run_dir, count)
    if row.tool == "dqn":
        if len(rows) >= count:
            return None
        if (run_dir / "checkpoint.pt").exists():
            return ["dqn.run", "--resume", str(run_dir), "--episodes", str(count), "--no-progress"]
        return [
            *("dqn.run", "--variant", row.arg, "--episodes", str(count), "--seed", str(seed)),
            *("--out", str(run_dir), "--no-progress"),
        ]
    if rows and (int(rows[-1]["iteration"]) >= count or _solved(rows)):
        return None
    start = (
        ["--resume", str(run_dir)]
        if (run_dir / "checkpoint.npz").exists()
        else ["--config", row.arg, "--seed", str(seed), "--out", str(run_dir)]
    )
    return ["ars_dist.run", *start, "--iterations", str(count), "--workers", str(workers), "--no-progress"]


def _rows(run_dir: Path, count: int) -> list[dict[str, str]]:
    """metrics.csv's first count rows (a run continued further is read as it stood at count)."""
    path = run_dir / "metrics.csv"
    return read_metrics(path)[:count] if path.exists() else []


def _solved(rows: list[dict[str, str]]) -> float | None:
    """The 100-episode check's mean if one passed in rows."""
    checks = [float(r["eval/solve_check_mean"]) for r in rows if r["eval/solve_check_mean"]]
    return max(checks) if checks and max(checks) >= 300 else None


def measured(row: Row, run_dir: Path, count: int) -> dict[str, Any]:
    """Episodes (iterations), env steps and our clock's seconds, read from what the run wrote."""
    if row.tool == "baselines":
        summary = json.loads((run_dir / "summary.json").read_text())["policies"][0]
        return {
            "count": summary["episodes"],
            "env_steps": round(summary["steps_mean"] * summary["episodes"]),
            "seconds": summary["wall_seconds"],
            "result": f"mean return {summary['mean']:.1f}",
        }
    rows = _rows(run_dir, count)
    if row.tool == "dqn":
        tail = [float(r["return"]) for r in rows[-100:]]
        return {
            "count": len(rows),
            "env_steps": sum(int(r["length"]) for r in rows),
            "seconds": float(rows[-1]["wall_seconds"]),
            "result": f"mean return of the last {len(tail)} episodes {sum(tail) / len(tail):.1f}",
        }
    evals = [float(r["eval/reward_mean"]) for r in rows if r["eval/reward_mean"]]
    solved = _solved(rows)
    result = f"best evaluation {max(evals):.1f}" if evals else "no evaluation"
    if solved is not None:
        result = f"solved (100-episode mean {solved:.1f})"
    return {
        "count": int(rows[-1]["iteration"]),
        "env_steps": int(rows[-1]["env_steps"]),
        "seconds": float(rows[-1]["wall_seconds"]),
        "result": result,
        "solved": solved is not None,
    }


def run_row(row: Row, count: int, out: Path, workers: int, seed: int) -> dict[str, Any]:
    # A baseline run is one evaluation of count episodes; DQN and ARS runs continue to a larger count.
    name = f"{row.key}__{count}" if row.tool == "baselines" else row.key
    run_dir = out / f"{name}__seed{seed}"
    cmd = command(row, count, run_dir, workers, seed)
    process_seconds = None
    if cmd is not None:
        print("$ python -m " + " ".join(cmd), flush=True)
        started = time.monotonic()
        subprocess.run([sys.executable, "-m", *cmd], check=True)
        process_seconds = time.monotonic() - started
    ours = measured(row, run_dir, count)
    paper = row.paper_seconds * ours["count"] / row.paper_count
    return {
        "row": row.label,
        "tool": row.tool,
        "run_dir": str(run_dir),
        "asked": count,
        **ours,
        "process_seconds": process_seconds,  # None: reused from an earlier call
        "paper_seconds_scaled": paper,
        "ratio": ours["seconds"] / paper,
        "steps_per_second": ours["env_steps"] / ours["seconds"],
        "seconds_per_1000_steps": 1000 * ours["seconds"] / ours["env_steps"],
    }


def table(results: list[dict[str, Any]], scale: float) -> str:
    unit = {"baselines": "episodes", "dqn": "episodes", "ars": "iterations"}
    workers = " or ".join(str(w) for w in sorted({r["workers"] for r in results if r["tool"] != "dqn"}))
    lines = [
        f"Paper table at scale {scale:g}"
        + (" (a reduced run, not the paper's counts)" if scale != 1 else "")
        + f"; baselines and ARS on {workers} workers, Deep Q on one actor",
        "",
        "| row | run | our s | paper s (same count) | ours / paper | env steps | steps/s "
        "| s / 1000 steps | reached |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        lines.append(
            f"| {r['row']} | {r['count']} of {r['asked']} {unit[r['tool']]} | {r['seconds']:.1f} "
            f"| {r['paper_seconds_scaled']:.1f} | {r['ratio']:.2f} | {r['env_steps']:,} "
            f"| {r['steps_per_second']:.0f} | {r['seconds_per_1000_steps']:.3f} | {r['result']} |"
        )
    return "\n".join(lines)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scale", type=float, default=1.0, help="fraction of each row's count (default 1)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--rows", nargs="+", choices=[r.key for r in ROWS], default=[r.key for r in ROWS])
    p.add_argument("--out", type=Path, default=Path("runs/paper_table"))
    args = p.parse_args()
    if not 0 < args.scale <= 1:
        p.error(f"--scale must be in (0, 1], got {args.scale:g}")
    command = "python benchmarks/paper_table.py " + " ".join(sys.argv[1:])
    results = [
        {
            **run_row(row, max(1, round(row.paper_count * args.scale)), args.out, args.workers, args.seed),
            "command": command,
            "workers": args.workers,
        }
        for row in ROWS
        if row.key in args.rows
    ]
    RESULTS.mkdir(exist_ok=True)
    path = RESULTS / f"paper_table_scale{args.scale:g}.json"
    rows = with_earlier_rows(results, path)
    print("\n" + table(rows, args.scale))
    record = {
        "command": command,
        "scale": args.scale,
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version()},
        "rows": rows,
    }
    path.write_text(json.dumps(record, indent=1))
    print(f"\nwrote {path}")


def with_earlier_rows(results: list[dict[str, Any]], path: Path) -> list[dict[str, Any]]:
    """results and the rows of path (an earlier call at this scale) they do not replace, in ROWS's order."""
    earlier: list[dict[str, Any]] = []
    if path.exists():
        record = json.loads(path.read_text())
        call = {"command": record["command"], "workers": record.get("workers")}  # a row's own keys win
        earlier = [{**call, **r} for r in record["rows"]]
    by_label = {r["row"]: r for r in earlier} | {r["row"]: r for r in results}
    order = {row.label: i for i, row in enumerate(ROWS)}
    return sorted(by_label.values(), key=lambda r: order.get(r["row"], len(order)))


if __name__ == "__main__":
    main()
