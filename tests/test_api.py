"""The public Python API: a walker in a plain gymnasium loop, training and evaluation without the CLI."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import ars_dist
from ars_dist.rollout import LocalPool
from rlcore.seeds import distinct_seeds
from tests.conftest import TINY


def test_everything_in_all_is_there():
    assert sorted(ars_dist.__all__) == sorted(n for n in ars_dist.__all__ if hasattr(ars_dist, n))
    assert {"load_policy", "train", "evaluate", "load_config", "ARSConfig"} <= set(ars_dist.__all__)


def test_the_pretrained_walker_walks_in_a_plain_gymnasium_loop():
    policy = ars_dist.load_policy("pretrained")
    env = gym.make("BipedalWalker-v3")
    obs, _ = env.reset(seed=1)
    total, steps, done = 0.0, 0, False
    while not done:
        obs, reward, terminated, truncated, _ = env.step(policy.act(obs))
        total += float(reward)
        steps += 1
        done = terminated or truncated
    (ours,) = LocalPool("BipedalWalker-v3").run_episodes(policy, [1])
    assert (total, steps) == (ours.reward, ours.steps)  # the same episode as our own evaluation
    assert total > 250 and terminated and steps < 1600  # it reaches the end of the course in time


def test_a_run_dir_means_its_answer(full_run):
    obs = np.linspace(-1, 1, 24)
    by_dir, by_file = ars_dist.load_policy(full_run), ars_dist.load_policy(full_run / "best.npz")
    np.testing.assert_array_equal(by_dir.act(obs), by_file.act(obs))
    with pytest.raises(ars_dist.ConfigError, match="no such checkpoint file"):
        ars_dist.load_policy(full_run / "missing.npz")


def test_train_from_python_is_the_cli_run_and_evaluate_scores_it(full_run, tmp_path, local_ray):
    # local_ray: in a process that already runs Ray, as a notebook does, both use that Ray
    result = ars_dist.train(dict(TINY), workers=2, iterations=4, out=tmp_path / "run")
    assert result.iteration == 4 and not result.solved and result.answer == "best.npz"
    with np.load(tmp_path / "run" / "checkpoint.npz") as a, np.load(full_run / "checkpoint.npz") as b:
        for key in ("theta", "obs_mean", "obs_m2", "env_steps"):
            np.testing.assert_array_equal(a[key], b[key])  # full_run: the same config via the CLI
    with pytest.raises(ars_dist.ConfigError, match="already holds a run"):
        ars_dist.train(dict(TINY), iterations=1, out=tmp_path / "run")

    summary = ars_dist.evaluate(tmp_path / "run", episodes=3, workers=2, seed=4)
    policy = ars_dist.load_policy(tmp_path / "run")
    expected = LocalPool("BipedalWalker-v3").run_episodes(policy, [int(s) for s in distinct_seeds(4, 3)])
    assert list(summary.episodes) == expected and not summary.solved
    assert local_ray.is_initialized()  # the caller's Ray is left running
