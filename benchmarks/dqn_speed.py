"""Wall-clock of ``python -m dqn.run`` next to the study's run-time row "Deep Q: 3861 s / 10000 episodes".

    python benchmarks/dqn_speed.py [--episodes 100] [--variant paper|replay] [--config NAME|PATH] [--seed 0]
    python benchmarks/dqn_speed.py --run RUN_DIR     # a run already trained, e.g. all 10000 episodes

Runs the CLI once as a user types it (a subprocess, embedded Ray, one training actor), or reads
a finished run dir, and reports from its ``metrics.csv``: seconds per episode and env steps/s
of training (the actor's own clock, summed over resumes), the process wall-clock including
Ray's start (fresh runs only), and the mean episode length, since a second per episode means
little without it (an episode lasts 40 to 1600 steps). Prints a Markdown table and writes
``benchmarks/results/dqn_speed.json`` (``dqn_speed_run.json`` with ``--run``).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from dqn.metrics import read_metrics
from dqn.summary import span

ROOT = Path(__file__).resolve().parents[1]
RESULTS = Path(__file__).parent / "results"
PAPER_SECONDS, PAPER_EPISODES = 3861.0, 10000


def run_once(args: argparse.Namespace, out: Path) -> float:
    """Runs dqn.run into out; returns the process wall-clock seconds."""
    command = [sys.executable, "-m", "dqn.run", "--episodes", str(args.episodes), "--seed", str(args.seed)]
    command += ["--out", str(out), "--no-progress"]
    command += ["--config", args.config] if args.config else ["--variant", args.variant]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    env.pop("RAY_ADDRESS", None)
    started = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"dqn.run failed:\n{done.stderr}")
    return time.perf_counter() - started


def measure(args: argparse.Namespace) -> tuple[str, list[dict[str, str]], float | None]:
    """(command, metrics rows, process seconds or None) of a fresh run, or of --run's dir."""
    if args.run:
        path = args.run / "metrics.csv"
        if not path.is_file():
            sys.exit(f"error: --run: {args.run} has no metrics.csv")
        return f"the run in {args.run}", read_metrics(path), None
    command = f"python -m dqn.run --episodes {args.episodes} --seed {args.seed} " + (
        f"--config {args.config}" if args.config else f"--variant {args.variant}"
    )
    with tempfile.TemporaryDirectory() as tmp:
        process_seconds = run_once(args, Path(tmp) / "run")
        return command, read_metrics(Path(tmp) / "run" / "metrics.csv"), process_seconds


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--variant", choices=("paper", "replay"), default="paper")
    p.add_argument("--config", help="bundled config or YAML file (overrides --variant)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--run", type=Path, help="read this finished run dir instead of training")
    args = p.parse_args()
    command, rows, process_seconds = measure(args)
    load = os.getloadavg()[0]  # other processes share the cores: the figures are only as good as this
    total = span(rows)
    per_episode = total.seconds / len(rows)
    result = {
        "command": command,
        "episodes": len(rows),
        "env_steps": total.env_steps,
        "mean_episode_length": total.mean_length,
        "train_seconds": total.seconds,
        "process_seconds": process_seconds,
        "seconds_per_episode": per_episode,
        "steps_per_second": total.steps_per_second,
        "projected_10000_episodes_seconds": per_episode * PAPER_EPISODES,
        "paper_seconds_per_episode": PAPER_SECONDS / PAPER_EPISODES,
        "paper_total_seconds": PAPER_SECONDS,
        "machine": {"cpus": os.cpu_count(), "load_average_1min": load, "python": platform.python_version()},
    }
    RESULTS.mkdir(exist_ok=True)
    out = RESULTS / ("dqn_speed_run.json" if args.run else "dqn_speed.json")
    out.write_text(json.dumps(result, indent=1))
    print(f"`{command}` ({os.cpu_count()} cores, 1-min load {load:.1f})\n")
    print("| | ours | paper |\n|---|---|---|")
    print(f"| episodes | {len(rows)} | {PAPER_EPISODES} |")
    print(f"| s / episode (training) | {per_episode:.3f} | {PAPER_SECONDS / PAPER_EPISODES:.3f} |")
    how = "measured" if len(rows) == PAPER_EPISODES else "projected"
    total_10000 = f"{per_episode * PAPER_EPISODES:.0f} ({how})"
    print(f"| total for 10000 episodes (s) | {total_10000} | {PAPER_SECONDS:.0f} |")
    print(f"| env steps / s | {total.steps_per_second:.0f} | not reported |")
    print(f"| mean episode length (steps) | {total.mean_length:.0f} | not reported |")
    if process_seconds is not None:
        print(f"| process wall-clock incl. Ray start (s) | {process_seconds:.1f} | - |")


if __name__ == "__main__":
    main()
