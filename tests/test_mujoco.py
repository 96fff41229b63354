"""Beyond the walker: the same rollouts, falls, thresholds and Ray pool on a MuJoCo task."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the MuJoCo extra is not installed (pip install -e .[mujoco])")

from ars_dist.checkpoint import TrainState
from ars_dist.config import from_mapping
from ars_dist.coordinator import Trainer
from ars_dist.policy import LinearPolicy
from ars_dist.pool import WorkerPool
from ars_dist.rollout import LocalPool
from rlcore.config import ConfigError
from rlcore.envs import describe_env, make_env, rollout
from tests.conftest import TINY

ENV = "Hopper-v5"
# TINY on Hopper with the shaping Mania et al. train it with (the survival bonus taken off each
# step) and a fall penalty, so the shaped path is inside the bit-identity check.
HOPPER = {**TINY, "env_id": ENV, "reward_shift": -1.0, "fall_penalty": -5.0}


def _policy(seed: int) -> LinearPolicy:
    theta = np.random.default_rng(seed).normal(scale=0.3, size=(3, 11))
    return LinearPolicy(theta, np.zeros(11), np.ones(11), -np.ones(3), np.ones(3))


def test_a_hopper_rollout_does_not_depend_on_history():
    fresh, used = make_env(ENV), make_env(ENV)
    for s in (11, 12, 13):
        rollout(used, _policy(s), s, 300)
    assert rollout(fresh, _policy(0), 5, 1000) == rollout(used, _policy(0), 5, 1000)


def test_a_hopper_that_terminates_before_the_limit_fell_on_its_last_step():
    flags: list[bool] = []

    def record(reward: float, fell: bool, action: np.ndarray, obs: np.ndarray) -> float:
        flags.append(fell)
        return reward

    ep = rollout(make_env(ENV), _policy(1), 3, 1000, record)
    assert ep.steps < 1000 and ep.fell  # a random linear hopper falls within a second or two
    assert flags == [False] * (ep.steps - 1) + [True]


def test_the_solve_threshold_defaults_to_the_envs():
    assert from_mapping({"env_id": ENV}).solve_threshold == 3800.0  # gymnasium's Hopper-v5 spec
    assert from_mapping({"env_id": ENV, "solve_threshold": 3120}).solve_threshold == 3120.0
    with pytest.raises(ConfigError, match="Walker2d-v5 has no reward_threshold in gymnasium; set one"):
        from_mapping({"env_id": "Walker2d-v5"})


def _train(pool, iterations: int = 3) -> TrainState:
    cfg = from_mapping(HOPPER)
    info = describe_env(ENV)
    trainer = Trainer(cfg, pool, TrainState.initial(info.n_act, info.n_obs), info.low, info.high)
    for _ in range(iterations):
        trainer.iterate()
    return trainer.state


@pytest.mark.parametrize("workers", [1, 2])
def test_hopper_on_1_and_2_workers_is_bit_identical_to_in_process(local_ray, workers):
    reference = _train(LocalPool(ENV))
    pool = WorkerPool(workers, ENV)
    try:
        state = _train(pool)
    finally:
        pool.close()
    assert np.array_equal(state.theta, reference.theta) and np.any(state.theta != 0)
    assert np.array_equal(state.obs.mean, reference.obs.mean)
    assert (state.env_steps, state.iteration) == (reference.env_steps, reference.iteration)


def test_a_mujoco_video_keeps_the_runner_in_view_at_about_17_frames_a_second(tmp_path):
    from PIL import Image, ImageSequence

    from rlcore.video import _follow, record_video

    env = make_env(ENV, render_mode="rgb_array")
    env.reset(seed=0)
    env.render()  # the viewer exists from the first frame on
    for _ in range(50):
        env.step(np.ones(3))
    _follow(env)
    inner = env.unwrapped
    assert np.allclose(inner.mujoco_renderer.viewer.cam.lookat, inner.data.xpos[1])  # the torso
    env.close()
    _, steps = record_video(_policy(3), ENV, 7, tmp_path / "hop.gif")
    with Image.open(tmp_path / "hop.gif") as gif:
        frames = sum(1 for _ in ImageSequence.Iterator(gif))
    assert frames == len(range(0, steps + 1, 8))  # Hopper renders at 125 fps: every 8th frame
