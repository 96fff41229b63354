"""The CLIs as a user runs them: subprocesses, real Ray, real files."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numpy as np
import pytest

from ars_dist.coordinator import COLUMNS
from rlcore.metrics import read_metrics
from tests.conftest import run_cli


def test_a_run_writes_config_metrics_and_checkpoints(full_run):
    names = {p.name for p in full_run.iterdir()}
    assert {"config.yaml", "metrics.csv", "checkpoint.npz", "best.npz"} <= names
    rows = read_metrics(full_run / "metrics.csv")
    assert [int(r["iteration"]) for r in rows] == [1, 2, 3, 4]
    assert list(rows[0]) == list(COLUMNS)
    assert [r["eval/reward_mean"] != "" for r in rows] == [False, True, False, True]
    assert int(rows[-1]["env_steps"]) > int(rows[0]["env_steps"]) > 0
    with np.load(full_run / "checkpoint.npz", allow_pickle=False) as ck:
        assert ck["theta"].shape == (4, 24) and ck["obs_mean"].shape == (24,) and ck["obs_std"].shape == (24,)
        assert int(ck["iteration"]) == 4
    assert "num_directions: 4" in (full_run / "config.yaml").read_text()


def test_resume_and_a_fork_continue_to_the_total_bit_identically(
    full_run, tmp_path, tiny_config, ray_address
):
    run_dir, fork_dir = tmp_path / "run", tmp_path / "fork"
    config = str(tiny_config())
    first = run_cli(
        "ars_dist.run", "--config", config, "--iterations", "2", "--out", str(run_dir), "--no-progress"
    )
    assert first.returncode == 0, first.stderr
    # A fork under the run's own config is a resume into a new run dir (tests/test_schedule.py
    # forks under another one); it runs before the resume moves the checkpoint on.
    fork = ["--fork", str(run_dir / "checkpoint.npz"), "--config", config, "--out", str(fork_dir)]
    forked = run_cli("ars_dist.run", *fork, "--iterations", "4", "--workers", "1", "--address", ray_address)
    assert forked.returncode == 0, forked.stderr
    resume = ["--resume", str(run_dir), "--iterations", "4", "--workers", "1"]
    second = run_cli("ars_dist.run", *resume, "--address", ray_address)  # on a running Ray, as on a cluster
    assert second.returncode == 0, second.stderr
    for done in (run_dir, fork_dir):
        with np.load(done / "checkpoint.npz") as a, np.load(full_run / "checkpoint.npz") as b:
            for key in ("theta", "obs_mean", "obs_std", "obs_m2", "env_steps"):
                np.testing.assert_array_equal(a[key], b[key])
        assert [int(r["iteration"]) for r in read_metrics(done / "metrics.csv")] == [1, 2, 3, 4]


def test_more_workers_than_cores_runs_with_a_warning(tmp_path, tiny_config):
    workers = str((os.cpu_count() or 1) + 1)
    args = [
        "--config",
        str(tiny_config()),
        "--iterations",
        "1",
        "--out",
        str(tmp_path / "r"),
        "--no-progress",
    ]
    done = run_cli("ars_dist.run", *args, "--workers", workers)
    assert done.returncode == 0, done.stderr
    assert f"--workers {workers} is more than the" in done.stderr


def test_evaluate_scores_a_run_on_the_pool(full_run, tmp_path, ray_address):
    out = tmp_path / "eval.json"
    args = ["--episodes", "3", "--workers", "2", "--json", str(out), "--address", ray_address]
    done = run_cli("ars_dist.evaluate", str(full_run), *args)
    assert done.returncode == 0, done.stderr
    assert (
        "3 episodes, mean" in done.stdout and "not solved (the verdict needs >= 100 episodes)" in done.stdout
    )
    assert out.exists() and '"episodes"' in out.read_text()


def test_evaluate_scores_the_walker_on_the_hardcore_course(ray_address):
    hardcore = ["--env", "BipedalWalkerHardcore-v3", "--address", ray_address]
    walker = "pretrained:BipedalWalker-v3_last_mile"  # it falls on every Hardcore episode
    done = run_cli("ars_dist.evaluate", walker, *hardcore, "--episodes", "2", "--workers", "2")
    assert done.returncode == 0, done.stderr
    # The normal course's walker meets the first obstacle and falls (it scores ~-86 there).
    assert "2 episodes, mean -" in done.stdout and "falls 100%" in done.stdout, done.stdout


def _snapshot(folder: Path) -> dict[str, str]:
    return {
        str(p): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*")) if p.is_file()
    }


BAD_RUNS = [
    (["--workers", "0"], "--workers: must be >= 1"),
    (["--iterations", "x"], "--iterations: expected a whole number"),
    (["--config", "nope"], "neither a bundled config"),
    (
        ["--config", "{cfg:num_directions: 3\ntop_directions: 5}"],
        "top_directions: must be in [1, num_directions=3]",
    ),
    (["--config", "{cfg:num_directionz: 3}"], "unknown key 'num_directionz'"),
    (["--config", "{cfg:step_size: -1}"], "step_size: must be > 0"),
    (["--config", "{cfg:num_directions: eight}"], "num_directions: expected int"),
    (["--config", "{cfg:env_id: NoSuchEnv-v9}"], "env_id: cannot make 'NoSuchEnv-v9'"),
    (["--config", "{cfg:env_id: CartPole-v1}"], "Discrete action space"),
    (["--config", "{cfg:num_directions: [3}"], "malformed YAML"),
    (
        ["--config", "{cfg:env_id: MountainCarContinuous-v0\nmirror: true}"],
        "mirror: MountainCarContinuous-v0 has no known left-right mirror",
    ),
    (
        ["--config", "{cfg:phases: [{when_eval_above: 100, fitness: rank}]}"],
        "phases[0]: fitness: must be one of returns, ranks, winsorized, got 'rank'",
    ),
    (
        ["--config", "{cfg:phases: [{when_eval_above: 100, winsor_k: 0}]}"],
        "phases[0]: winsor_k: must be > 0, got 0",
    ),
    (["--resume", "{run}", "--seed", "3"], "--resume continues a run with its own config"),
    (["--resume", "{run}", "--init", "{run}"], "--resume continues a run with its own config"),
    (["--init", "{tmp}/nothing.npz"], "no such checkpoint file"),
    (["--init", "pretrained:nope"], "pretrained:nope: no such shipped policy"),
    (["--init", "{corrupt}"], "corrupt or truncated checkpoint"),
    (
        ["--init", "{run}", "--config", "{cfg:env_id: MountainCarContinuous-v0}"],
        "init: {run}/best.npz holds theta (4, 24)",
    ),
    (["--resume", "{run}", "--iterations", "1"], "--iterations: 1 is below the 4"),
    (["--resume", "{run}", "--fork", "{run}/checkpoint.npz"], "drop --config, --seed, --init, --out and"),
    (["--fork", "{run}/checkpoint.npz", "--seed", "3"], "--fork continues its run with the run's seed"),
    (["--fork", "{tmp}/nothing.npz"], "no such checkpoint file"),
    (["--fork", "{corrupt}/checkpoint.npz"], "corrupt or truncated checkpoint"),
    (
        ["--fork", "{run}/checkpoint.npz", "--config", "{cfg:num_directions: 8}"],
        "--fork: num_directions is 8, the run's is 4; a fork must agree with its run until iteration 4",
    ),
    (["--resume", "{tmp}/nothing"], "no such checkpoint file"),
    (["--resume", "{corrupt}"], "corrupt or truncated checkpoint"),
    (["--out", "{run}"], "already holds a run (checkpoint.npz)"),
    (["--out", "/proc/ars_dist_test"], "--out: cannot write to /proc/ars_dist_test"),
    (["--address", "127.0.0.1:1", "--out", "{tmp}/new/run"], "--address: cannot reach Ray at '127.0.0.1:1'"),
]


@pytest.mark.parametrize(("args", "message"), BAD_RUNS, ids=[m for _, m in BAD_RUNS])
def test_bad_input_is_one_line_exit_2_and_changes_nothing(full_run, tmp_path, args, message):
    corrupt = tmp_path / "corrupt"
    corrupt.mkdir()
    (corrupt / "checkpoint.npz").write_bytes((full_run / "checkpoint.npz").read_bytes()[:200])
    resolved = []
    for a in args:
        if a.startswith("{cfg:"):
            path = tmp_path / "bad.yaml"
            path.write_text(a[5:-1])
            a = str(path)
        resolved.append(a.format(run=full_run, tmp=tmp_path, corrupt=corrupt))
    message = message.format(run=full_run)
    before = _snapshot(full_run), _snapshot(tmp_path)
    done = run_cli("ars_dist.run", *resolved, cwd=tmp_path)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), done.stderr
    assert message in lines[0]
    assert (_snapshot(full_run), _snapshot(tmp_path)) == before
    assert not (tmp_path / "runs").exists()


@pytest.mark.parametrize(
    ("target", "extra", "message"),
    [
        ("{tmp}/missing.npz", [], "no such checkpoint file"),
        ("pretrained:nope", [], "pretrained:nope: no such shipped policy (shipped: BipedalWalker-v3, "),
        ("{tmp}", [], "run dir holds no checkpoint (solved.npz, best.npz, checkpoint.npz)"),
        ("{run}", ["--episodes", "0"], "--episodes: must be >= 1"),
        ("{run}", ["--video", "x.avi"], "--video: x.avi must end in .gif or .mp4"),
        ("{run}", ["--env", "Pendulum-v1"], "theta (4, 24) does not fit Pendulum-v1: (1, 3)"),
        ("{run}", ["--env", "Nope-v0"], "env_id: cannot make 'Nope-v0'"),
    ],
)
def test_evaluate_bad_input(full_run, tmp_path, target, extra, message):
    done = run_cli("ars_dist.evaluate", target.format(tmp=tmp_path, run=full_run), *extra, cwd=tmp_path)
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2 and len(lines) == 1 and message in lines[0], done.stderr


def test_init_zero_starts_from_the_zero_policy_where_the_config_names_a_checkpoint(tmp_path, tiny_config):
    from ars_dist import run

    config = str(tiny_config(init="pretrained", policy_bias=True))  # the shipped walker's shape
    named, _, _ = run.prepare(run.parser().parse_args(["--config", config, "--out", str(tmp_path / "a")]))
    assert named.init == "pretrained"
    args = run.parser().parse_args(["--config", config, "--init", "zero", "--out", str(tmp_path / "b")])
    cfg, state, _ = run.prepare(args)
    assert cfg.init is None and state is None
