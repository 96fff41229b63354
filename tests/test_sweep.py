"""The sweep on Ray Tune as a user runs it: trials equal to CLI runs, restore after a stop, bad flags."""

from __future__ import annotations

import json
import shutil
import signal
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from ars_dist.config import load_config
from ars_dist.rollout import LocalPool
from ars_dist.sweep import parse_grid, parse_seeds
from ars_dist.training import train_in
from rlcore.config import ConfigError
from rlcore.metrics import read_metrics
from tests.conftest import TINY, run_cli, start_cli

KEYS = ("theta", "obs_mean", "obs_std", "obs_m2", "env_steps", "iteration")


def _same_run(a: Path, b: Path) -> None:
    with np.load(a / "checkpoint.npz") as x, np.load(b / "checkpoint.npz") as y:
        for key in KEYS:
            np.testing.assert_array_equal(x[key], y[key], err_msg=key)


def test_seeds_and_grids_parse():
    assert parse_seeds(["0-3", "7", "2"]) == [0, 1, 2, 3, 7]
    assert parse_grid(["num_directions=8,16", "reward_clip=null,1"]) == [
        {"num_directions": 8, "reward_clip": None},
        {"num_directions": 8, "reward_clip": 1},
        {"num_directions": 16, "reward_clip": None},
        {"num_directions": 16, "reward_clip": 1},
    ]
    assert parse_grid([]) == [{}]


def test_a_two_trial_sweep_equals_the_cli_runs_bit_for_bit(full_run, tmp_path):
    config = tmp_path / "tiny.yaml"
    config.write_text(yaml.safe_dump(TINY))
    out = tmp_path / "sweep"
    done = run_cli(  # a relative --out, as users type it: Tune runs trials in dirs of its own
        "ars_dist.sweep",
        "--config",
        str(config),
        "--seeds",
        "0-1",
        "--iterations",
        "4",
        "--out",
        "sweep",
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr
    _same_run(out / "runs" / "tiny__seed0", full_run)  # full_run: the same config, seed 0, 2 workers
    rows = json.loads((out / "results.json").read_text())
    assert [(r["config"], r["seed"], r["status"], r["iteration"], r["restarts"]) for r in rows] == [
        ("tiny", 0, "done", 4, 0),
        ("tiny", 1, "done", 4, 0),
    ]
    result = json.loads((full_run / "result.json").read_text())
    assert rows[0]["check_mean"] == round(result["check"]["mean"], 2)
    assert rows[0]["env_steps"] == result["env_steps"] != rows[1]["env_steps"]
    assert (out / "results.csv").read_text().startswith("config,seed,status,solved,iteration,env_steps")
    assert (
        "| tiny | 1 | done | False | 4 |" in (out / "results.md").read_text()
        and "| tiny | 1 |" in done.stdout
    )


def test_a_stopped_sweep_resumes_and_its_trials_equal_uninterrupted_runs(tmp_path):
    config = tmp_path / "tiny.yaml"
    # evaluations (2 episodes of up to 1,600 steps) are most of TINY's time: fewer of them here
    config.write_text(yaml.safe_dump({**TINY, "eval_every": 10}))
    out = tmp_path / "sweep"
    # 2 workers a trial: one trial at a time, so the second has not begun when the sweep stops;
    # enough iterations that a trial is still running when Tune gets to a signal
    n = 40
    args = ["--config", str(config), "--seeds", "0-1", "--iterations", str(n), "--workers-per-trial", "2"]
    args += ["--out", str(out)]
    first = out / "runs" / "tiny__seed0" / "metrics.csv"

    def stop_at(flags: list[str], more: int, sig: signal.Signals) -> None:
        """Runs the sweep with flags until seed 0's trial logs `more` iterations more, then sends sig."""
        iterations = (len(read_metrics(first)) if first.exists() else 0) + more
        driver = start_cli("ars_dist.sweep", *flags)
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not (first.exists() and len(read_metrics(first)) >= iterations):
            time.sleep(0.2)
        driver.send_signal(sig)
        _, stderr = driver.communicate(timeout=120)
        assert driver.returncode == 130, stderr
        assert f"continue with: python -m ars_dist.sweep --resume {out}" in stderr
        assert len(read_metrics(first)) < n and not (out / "results.json").exists()

    stop_at(args, 4, signal.SIGTERM)
    assert not (out / "runs" / "tiny__seed1" / "metrics.csv").exists()
    # Stopped again once restored, by Ctrl-C, which Tune takes itself: it returns its results,
    # in which seed 1's trial (not begun, or begun as Tune stops) has reported nothing
    stop_at(["--resume", str(out)], 2, signal.SIGINT)
    resumed = run_cli("ars_dist.sweep", "--resume", str(out))
    assert resumed.returncode == 0, resumed.stderr
    assert "Failed to fetch metrics" not in resumed.stderr  # Tune's warning for the trial not begun
    rows = json.loads((out / "results.json").read_text())
    assert [(r["seed"], r["status"], r["iteration"]) for r in rows] == [
        (0, "done", n),
        (1, "done", n),
    ]
    reference = tmp_path / "uninterrupted"  # in-process: the CLI's equal (the test above, test_pool)
    cfg = load_config(str(config), {"seed": 0, "iterations": n})
    train_in(reference, cfg, LocalPool(cfg.env_id))
    _same_run(out / "runs" / "tiny__seed0", reference)
    assert [int(r["iteration"]) for r in read_metrics(first)] == list(range(1, n + 1))


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--grid", "num_directions"], "error: --grid: expected KEY=V1,V2,..., got 'num_directions'"),
        (
            ["--grid", "num_directionz=4,8"],
            "error: --grid: 'num_directionz' is not a config key a grid can vary",
        ),
        (["--grid", "seed=1,2"], "error: --grid: 'seed' is not a config key"),
        (["--grid", "step_size=0.1,-1"], "error: --grid tiny,step_size=-1: step_size: must be > 0, got -1.0"),
        (
            ["--grid", "num_directions=a"],
            "error: --grid tiny,num_directions=a: num_directions: expected int",
        ),
        (["--seeds", "x"], "error: --seeds: expected whole numbers or ranges like 0-9, got 'x'"),
        (["--seeds", "5-2"], "error: --seeds: '5-2' is not a range"),
        (["--workers-per-trial", "0"], "error: --workers-per-trial: must be >= 1, got 0"),
        (["--config", "nope"], "error: --config: 'nope' is neither a bundled config"),
    ],
)
def test_bad_sweep_flags_are_one_line_and_touch_nothing(tmp_path, flags, message):
    config = tmp_path / "tiny.yaml"
    config.write_text(yaml.safe_dump(TINY))
    out = tmp_path / "sweep"
    args = ["--config", str(config), *flags] if "--config" not in flags else flags
    done = run_cli("ars_dist.sweep", *args, "--out", str(out))
    assert done.returncode == 2, done.stderr
    assert done.stderr.startswith(message) and len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert not out.exists()


def test_a_sweep_dir_is_not_overwritten_and_resume_needs_a_sweep(tmp_path):
    out = tmp_path / "sweep"
    out.mkdir()
    (out / "sweep.json").write_text("{}")
    before = (out / "sweep.json").read_text()
    done = run_cli("ars_dist.sweep", "--out", str(out))
    assert done.returncode == 2 and "already holds a sweep (sweep.json); use --resume" in done.stderr
    bad = run_cli("ars_dist.sweep", "--resume", str(out))
    assert bad.returncode == 2 and f"--resume: {out} holds no readable sweep" in bad.stderr
    both = run_cli("ars_dist.sweep", "--resume", str(out), "--seeds", "3")
    assert both.returncode == 2 and "--resume takes the sweep as it was planned: drop" in both.stderr
    assert (out / "sweep.json").read_text() == before and sorted(p.name for p in out.iterdir()) == [
        "sweep.json"
    ]


def test_a_grid_over_checkpoint_paths_names_flat_run_dirs_and_refuses_two_equal_trials(tmp_path):
    from ars_dist.checkpoint import pretrained_path
    from ars_dist.sweep import parser, plan

    config = tmp_path / "tiny.yaml"
    config.write_text(yaml.safe_dump({**TINY, "policy_bias": True}))  # the shipped walker's shape
    flags = ["--config", str(config), "--out", str(tmp_path / "sweep"), "--grid"]
    [trial] = plan(parser().parse_args([*flags, "init=pretrained"]))
    assert trial.name == "tiny,init=pretrained__seed0" and trial.values["init"] == str(pretrained_path())
    walker = tmp_path / "a" / "best.npz"
    walker.parent.mkdir()
    shutil.copy(pretrained_path(), walker)
    [trial] = plan(parser().parse_args([*flags, f"init={walker}"]))
    assert trial.name == f"tiny,init={str(walker).replace('/', '_')}__seed0"
    assert Path(trial.run_dir).parent == (tmp_path / "sweep" / "runs").resolve()
    with pytest.raises(ConfigError, match=r"init: .*missing\.npz"):  # before anything is written
        plan(parser().parse_args([*flags, f"init={walker.parent / 'missing.npz'}"]))
    with pytest.raises(ConfigError, match="two trials would both be 'tiny__seed0'"):
        plan(parser().parse_args(["--config", str(config), str(config), "--out", "sweep"]))


def test_status_shows_where_each_trial_stands_and_writes_nothing(full_run, tmp_path):
    from ars_dist.sweep import parser, plan, write_spec

    config = tmp_path / "tiny.yaml"
    config.write_text(yaml.safe_dump(TINY))
    out = tmp_path / "sweep"
    trials = plan(parser().parse_args(["--config", str(config), "--seeds", "0-2", "--out", str(out)]))
    write_spec(out, trials, 1, [])
    shutil.copytree(full_run, trials[0].run_dir)  # a finished run (4 iterations)
    stopped = Path(trials[1].run_dir)  # what a run stopped after its first 2 iterations leaves
    stopped.mkdir(parents=True)
    lines = (full_run / "metrics.csv").read_text().splitlines(keepends=True)
    (stopped / "metrics.csv").write_text("".join(lines[:3]))
    before = sorted(p for p in out.rglob("*"))
    done = run_cli("ars_dist.sweep", "--status", str(out))
    assert done.returncode == 0, done.stderr
    rows = {line.split(" | ")[1]: line for line in done.stdout.splitlines() if line.startswith("| tiny")}
    result = json.loads((full_run / "result.json").read_text())
    assert rows["0"].startswith(f"| tiny | 0 | done | False | 4 | {result['env_steps']} | 0 |")
    second = read_metrics(stopped / "metrics.csv")[-1]
    assert rows["1"].startswith(f"| tiny | 1 | unfinished | - | 2 | {second['env_steps']} | 0 |")
    assert rows["2"] == "| tiny | 2 | not begun | - | - | - | - | - | - | - | - |"
    assert "1 of 3 trials done" in done.stdout and sorted(out.rglob("*")) == before
    bad = run_cli("ars_dist.sweep", "--status", str(tmp_path))
    assert bad.returncode == 2
    assert bad.stderr == f"error: --status: {tmp_path} holds no readable sweep (sweep.json)\n"


def test_seed_errors_are_config_errors():
    with pytest.raises(ConfigError):
        parse_seeds(["-1"])


def test_time_to_solve_scores_each_solved_answer_on_fresh_episodes(tmp_path):
    from benchmarks.time_to_solve import holding, score_fresh, table

    rows = [
        {"config": "default", "seed": s, "solved": solved, "iteration": 9, "env_steps": 10, "restarts": s}
        | {"training_seconds": 60.0, "check_mean": 311.0, "check_falls": 0.005}
        for s, solved in ((0, True), (1, False), (2, True))
    ]
    (tmp_path / "fresh").mkdir()
    for seed, mean, falls in ((0, 312.5, 0.01), (2, 305.0, 0.03)):  # what ars_dist.evaluate --json wrote
        (tmp_path / "fresh" / f"default__seed{seed}.json").write_text(
            json.dumps({"mean": mean, "fall_fraction": falls})
        )
    score_fresh(rows, tmp_path)
    assert [r.get("fresh_mean") for r in rows] == [312.5, None, 305.0]
    assert holding(rows).endswith("on 100 fresh episodes: 1 of 2")
    args = {"config": "default", "workers_per_trial": 2, "max_env_steps": 25_000_000}
    text = table({"rows": rows, "median": None, "targets": {}, "args": args})
    assert "| 0 | yes | 9 | 10 | 0 | 1.0 | 311.0 | 0.5% | 312.5, 1% falls |" in text
    assert "| 1 | no | 9 | 10 | 1 | 1.0 | 311.0 | 0.5% | - |" in text
