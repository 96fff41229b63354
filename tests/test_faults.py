"""Faults on real processes: hung and repeatedly dying workers, a killed driver, a crash mid-save."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from ars_dist import checkpoint
from ars_dist.checkpoint import TrainState
from ars_dist.config import from_mapping
from ars_dist.coordinator import Trainer
from ars_dist.policy import LinearPolicy
from ars_dist.pool import WorkerPool
from ars_dist.rollout import LocalPool
from rlcore.cluster import descendants
from rlcore.pool import PoolError
from tests.conftest import TINY, run_cli, start_cli


class HangOncePolicy(LinearPolicy):
    """The zero policy, except that the first process to play it hangs in its first episode.

    A marker file records that the hang happened, so the worker that replaces the hung one
    plays normally: the pool must time the hung worker out and re-run its episode elsewhere.
    """

    def __init__(self, marker: Path):
        super().__init__(np.zeros((4, 24)), np.zeros(24), np.ones(24), -np.ones(4), np.ones(4))
        self.marker = str(marker)

    def reset(self, seed: int) -> None:
        try:
            fd = os.open(self.marker, os.O_CREAT | os.O_EXCL)
        except FileExistsError:
            return
        os.close(fd)
        time.sleep(3600)


def test_a_hung_worker_is_timed_out_and_its_episode_rerun(local_ray, tmp_path, caplog):
    # Workers cannot import this test module: ship HangOncePolicy's class by value.
    local_ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])
    pool = WorkerPool(2, "BipedalWalker-v3", task_timeout=5)
    try:
        seeds = [11, 12, 13, 14]
        started = time.monotonic()
        ours = pool.run_episodes(HangOncePolicy(tmp_path / "hung"), seeds)
        assert time.monotonic() - started < 60
        plain = LinearPolicy(np.zeros((4, 24)), np.zeros(24), np.ones(24), -np.ones(4), np.ones(4))
        assert ours == LocalPool("BipedalWalker-v3").run_episodes(plain, seeds)
        assert pool.failures == 1
        assert any("longer than 5 s" in r.getMessage() for r in caplog.records)
    finally:
        pool.close()


def test_worker_deaths_beyond_the_budget_stop_with_a_clear_error(local_ray):
    pool = WorkerPool(1, "BipedalWalker-v3", max_failures=1)
    policy = LinearPolicy(np.zeros((4, 24)), np.zeros(24), np.ones(24), -np.ones(4), np.ones(4))
    try:
        os.kill(pool.pids()[0], signal.SIGKILL)
        assert len(pool.run_episodes(policy, [1])) == 1  # the first death is survived
        assert pool.failures == 1
        os.kill(pool.pids()[0], signal.SIGKILL)
        with pytest.raises(PoolError, match=r"failed 2 times \(budget 1\)"):
            pool.run_episodes(policy, [1])
    finally:
        pool.close()


def test_a_crash_while_saving_keeps_the_previous_checkpoint(tmp_path, monkeypatch):
    path = tmp_path / "checkpoint.npz"
    cfg = from_mapping({"num_directions": 4})
    first = TrainState.initial(4, 24)
    first.iteration = 1
    checkpoint.save(path, first, cfg)

    def crash(fd: int) -> None:
        raise OSError("simulated power loss")

    second = TrainState(np.ones((4, 24)), first.obs, iteration=2)
    monkeypatch.setattr(os, "fsync", crash)
    with pytest.raises(OSError, match="simulated"):
        checkpoint.save(path, second, cfg)
    monkeypatch.undo()
    (tmp_path / ".checkpoint.npz.tmp").write_bytes(b"torn")  # what a crash mid-write leaves
    state, _ = checkpoint.load(path)
    assert state.iteration == 1 and not state.theta.any()
    checkpoint.save(path, second, cfg)  # the next save replaces the torn temporary file
    assert checkpoint.load(path)[0].iteration == 2


def _lines(path: Path) -> list[str]:
    return path.read_text().splitlines() if path.exists() else []


def _running(pid: int) -> bool:
    """pid exists and is not a zombie (a zombie has exited; only its parent has not reaped it)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return False


@pytest.mark.parametrize("tool", ["ars_dist.run", "dqn.run"])
def test_sigterm_stops_a_run_like_ctrl_c_and_leaves_no_ray_behind(tmp_path, tool):
    """`kill` and `ray job stop` send SIGTERM: the run says how to resume and shuts its Ray down."""
    run_dir = tmp_path / "run"
    config = tmp_path / "tiny.yaml"
    if tool == "ars_dist.run":
        config.write_text(yaml.safe_dump(TINY))
        args = ["--config", str(config), "--iterations", "1000"]
    else:  # short episodes and chunks, so its first metrics row comes within a second of training
        config.write_text(yaml.safe_dump({"max_episode_steps": 40, "batch_episodes": 2}))
        args = ["--config", str(config), "--episodes", "100000", "--seed", "0"]
    metrics = run_dir / "metrics.csv"
    driver = start_cli(tool, *args, "--out", str(run_dir), "--no-progress")
    ray_processes: set[int] = set()
    try:
        started = time.monotonic()
        # Training has begun once metrics.csv has a row.
        while time.monotonic() - started < 120 and len(_lines(metrics)) < 2:
            ray_processes |= descendants(driver.pid)
            time.sleep(0.2)
        ray_processes |= descendants(driver.pid)
        driver.send_signal(signal.SIGTERM)
        _, stderr = driver.communicate(timeout=60)
        assert driver.returncode == 130, stderr
        assert f"interrupted; continue with: python -m {tool} --resume {run_dir}" in stderr
        deadline = time.monotonic() + 30
        while any(map(_running, ray_processes)) and time.monotonic() < deadline:
            time.sleep(0.2)
        assert ray_processes and not [pid for pid in ray_processes if _running(pid)]
    finally:
        driver.kill()
        for pid in ray_processes:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)


def test_a_killed_driver_resumes_bit_identically(tmp_path, ray_address):
    iterations = 12
    config = tmp_path / "tiny.yaml"
    config.write_text(yaml.safe_dump(TINY))
    run_dir = tmp_path / "run"
    args = ["--config", str(config), "--iterations", str(iterations), "--out", str(run_dir), "--no-progress"]
    driver = start_cli("ars_dist.run", *args, stderr=subprocess.DEVNULL)
    started, ray_processes = time.monotonic(), set()
    try:
        while time.monotonic() - started < 120:
            ray_processes |= descendants(driver.pid)
            ck = run_dir / "checkpoint.npz"
            if ck.exists() and checkpoint.load(ck)[0].iteration >= 3:
                break
            time.sleep(0.2)
        ray_processes |= descendants(driver.pid)
        driver.send_signal(signal.SIGKILL)
        driver.wait(30)
    finally:
        for pid in ray_processes:  # the killed driver cannot stop the Ray it started
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
    done_before = checkpoint.load(run_dir / "checkpoint.npz")[0].iteration
    assert 3 <= done_before < iterations
    resumed = run_cli("ars_dist.run", "--resume", str(run_dir), "--no-progress", "--address", ray_address)
    assert resumed.returncode == 0, resumed.stderr
    cfg = from_mapping({**TINY, "iterations": iterations})
    trainer = Trainer(cfg, LocalPool(cfg.env_id), TrainState.initial(4, 24), -np.ones(4), np.ones(4))
    for _ in range(iterations):
        trainer.iterate()
    final, _ = checkpoint.load(run_dir / "checkpoint.npz")
    np.testing.assert_array_equal(final.theta, trainer.state.theta)
    np.testing.assert_array_equal(final.obs.m2, trainer.state.obs.m2)
    rows = (run_dir / "metrics.csv").read_text().splitlines()[1:]
    assert [int(r.split(",")[0]) for r in rows] == list(range(1, iterations + 1))
