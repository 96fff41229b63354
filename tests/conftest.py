"""Shared fixtures: tiny configs that run in seconds, and one embedded Ray per test module."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]

# h=4 directions, 100-step training episodes: an iteration is ~1 s on one core.
TINY = {
    "num_directions": 4,
    "top_directions": 2,
    "step_size": 0.05,
    "max_episode_steps": 100,
    "eval_every": 2,
    "eval_episodes": 2,
    "solve_episodes": 3,
    "tensorboard": False,
}


# TINY with training-only shaping, so the shaped path is inside every bit-identity check.
TINY_SHAPED = {**TINY, "reward_clip": 1.0, "fall_penalty": -10.0, "action_cost": 0.01}
# TINY_SHAPED with 2 rollouts per direction, pushes on the actions, orthogonal directions (sent
# to the workers) and a rougher training terrain from its third iteration: train_tiny's config.
TINY_REFERENCE = {
    **TINY_SHAPED,
    "phases": [
        {
            "from_iteration": 2,
            "rollouts_per_direction": 2,
            "action_noise": 0.05,
            "orthogonal_directions": True,
            "terrain_roughness": 1.5,
        }
    ],
}


def train_tiny(pool, iterations: int = 3):
    """TrainState after ``iterations`` of TINY_REFERENCE on pool: the bit-identity reference."""
    import numpy as np

    from ars_dist.checkpoint import TrainState
    from ars_dist.config import from_mapping
    from ars_dist.coordinator import Trainer

    cfg = from_mapping(TINY_REFERENCE)
    trainer = Trainer(cfg, pool, TrainState.initial(4, 24), -np.ones(4), np.ones(4))
    for _ in range(iterations):
        trainer.iterate()
    return trainer.state


@pytest.fixture
def tiny_config(tmp_path: Path):
    """Writes TINY (updated with overrides) to a YAML file and returns its path."""

    def make(**overrides) -> Path:
        path = tmp_path / f"tiny_{len(list(tmp_path.glob('tiny_*')))}.yaml"
        path.write_text(yaml.safe_dump({**TINY, **overrides}))
        return path

    return make


def _cli_env() -> dict[str, str]:
    """A user's shell: unbuffered output, and no RAY_ADDRESS, so the CLI starts its own Ray."""
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    env.pop("RAY_ADDRESS", None)
    return env


def run_cli(*args: str, cwd: Path | None = None, timeout: float = 300) -> subprocess.CompletedProcess:
    """Runs ``python -m ...`` the way a user types it; returns the completed process."""
    return subprocess.run(
        [sys.executable, "-m", *args],
        cwd=cwd or ROOT,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=_cli_env(),
    )


def start_cli(*args: str, stderr: int = subprocess.PIPE) -> subprocess.Popen:
    """Starts ``python -m ...`` as run_cli does, in the background (stdout discarded), to be
    signalled or killed by the test."""
    return subprocess.Popen(
        [sys.executable, "-m", *args],
        cwd=ROOT,
        env=_cli_env(),
        stdout=subprocess.DEVNULL,
        stderr=stderr,
        text=True,
    )


@pytest.fixture(scope="module")
def local_ray():
    """An embedded 2-CPU Ray for the module, started with the same code the CLI uses."""
    import ray

    from rlcore.cluster import connect

    connect(None, 2)
    yield ray
    ray.shutdown()


@pytest.fixture(scope="module")
def ray_address(local_ray) -> str:
    """The module's embedded Ray for CLI runs to join (``--address``): one Ray start, not one per run."""
    return local_ray.get_runtime_context().gcs_address


@pytest.fixture(scope="session")
def full_run(tmp_path_factory) -> Path:
    """A 4-iteration, 2-worker run through the training CLI, shared read-only by the test modules."""
    tmp = tmp_path_factory.mktemp("cli")
    config = tmp / "tiny.yaml"
    config.write_text(yaml.safe_dump(TINY))
    run_dir = tmp / "run"
    done = run_cli(
        "ars_dist.run", "--config", str(config), "--workers", "2", "--iterations", "4", "--out", str(run_dir)
    )
    assert done.returncode == 0, done.stderr
    assert "ARS: 100%" in done.stderr  # the progress bar
    return run_dir
