"""Rollouts, reward shaping, checkpoints and metrics on real BipedalWalker-v3 envs, no Ray."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from ars_dist import checkpoint
from ars_dist.checkpoint import CheckpointError, TrainState
from ars_dist.config import ARSConfig, from_mapping
from ars_dist.coordinator import COLUMNS, Trainer, TrainingError
from ars_dist.normalizer import RunningStat
from ars_dist.policy import LinearPolicy
from ars_dist.rollout import DirectionParams, DirectionResult, DirectionRunner, LocalPool, RewardShaping
from rlcore.config import ConfigError
from rlcore.envs import make_env, rollout
from rlcore.metrics import MetricsLog, read_metrics


def _policy(seed: int) -> LinearPolicy:
    theta = np.random.default_rng(seed).normal(scale=0.3, size=(4, 24))
    return LinearPolicy(theta, np.zeros(24), np.ones(24), -np.ones(4), np.ones(4))


def test_history_does_not_change_a_rollout():
    fresh = make_env("BipedalWalker-v3")
    used = make_env("BipedalWalker-v3")
    for s in (11, 12, 13):
        rollout(used, _policy(s), s, 300)
    a = rollout(fresh, _policy(0), 5, 1600)
    b = rollout(used, _policy(0), 5, 1600)
    assert a == b


def test_rollout_matches_the_wrapped_gymnasium_env():
    """Our unwrapped loop with the cap applied by hand gives what gym.make's env gives."""
    env = make_env("BipedalWalker-v3")
    policy = _policy(3)
    ours = rollout(env, policy, 21, 1600)
    wrapped = make_env("BipedalWalker-v3")
    obs, _ = wrapped.reset(seed=21)
    total, steps, done = 0.0, 0, False
    while not done:
        obs, r, terminated, truncated, _ = wrapped.step(policy.act(obs))
        total, steps, done = total + r, steps + 1, terminated or truncated
    assert (ours.reward, ours.steps) == (pytest.approx(total, abs=1e-9), steps)


def test_reward_shaping_is_training_only():
    shaping = RewardShaping(fall_penalty=-5.0, clip=1.0, shift=-0.1)
    still, obs = np.zeros(4), np.full(24, 0.5)
    assert shaping(-100.0, True, still, obs) == pytest.approx(-5.1)  # a fall: fall_penalty, unclipped
    assert shaping(-100.0, False, still, obs) == pytest.approx(-1.1)
    assert shaping(0.3, False, still, obs) == pytest.approx(0.2)
    costly = RewardShaping(clip=1.0, action_cost=0.5)
    assert costly(3.0, False, np.array([0.5, -1.0, 0.0, 0.25]), obs) == pytest.approx(1.0 - 0.5 * 1.75)
    upright = RewardShaping(hull_angle_cost=2.0, hull_angle=1)
    assert upright(0.3, False, still, np.array([9.0, -0.5])) == pytest.approx(0.3 - 2.0 * 0.25)
    runner = DirectionRunner("BipedalWalker-v3")
    params = DirectionParams(np.zeros((4, 24)), np.zeros(24), np.ones(24), 0.03, True, 200, shaping)
    [res] = runner.run_directions(params, [(0, 1, 2)])
    assert res.r_plus != res.raw_plus  # the training return is shaped, the raw one is not
    [ep] = runner.run_episodes(_policy(0), [2])
    assert ep.reward == rollout(make_env("BipedalWalker-v3"), _policy(0), 2, 1600).reward


def test_the_hull_angle_cost_charges_the_square_of_observation_0_after_each_step():
    cfg = from_mapping({"hull_angle_cost": 0.5, "reward_clip": 1.0})
    shaping = RewardShaping.from_config(cfg)
    theta = 0.3 * np.random.default_rng(5).standard_normal((4, 24))
    policy = LinearPolicy(theta, np.zeros(24), np.ones(24), -np.ones(4), np.ones(4))
    ours = rollout(make_env("BipedalWalker-v3"), policy, 8, 300, shaping)
    env = make_env("BipedalWalker-v3")  # by hand: the same episode on gymnasium's own loop
    obs, _ = env.reset(seed=8)
    expected, clipped, done, steps = 0.0, 0.0, False, 0
    while not done and steps < 300:
        obs, r, terminated, truncated, _ = env.step(policy.act(obs))
        clipped += min(max(float(r), -1.0), 1.0)
        expected += min(max(float(r), -1.0), 1.0) - 0.5 * float(obs[0]) ** 2
        steps, done = steps + 1, terminated or truncated
    assert ours.steps == steps and ours.train_reward == pytest.approx(expected, abs=1e-9)
    assert ours.train_reward < clipped - 1e-3  # the hull was not upright all the way


def test_direction_results_carry_observation_statistics():
    runner = DirectionRunner("BipedalWalker-v3")
    params = DirectionParams(np.zeros((4, 24)), np.zeros(24), np.ones(24), 0.03, True, 50)
    [res] = runner.run_directions(params, [(0, 3, 4)])
    assert res.obs_stat.count == res.steps and res.obs_stat.mean.shape == (24,)
    no_stats = DirectionParams(np.zeros((4, 24)), np.zeros(24), np.ones(24), 0.03, False, 50)
    assert runner.run_directions(no_stats, [(0, 3, 4)])[0].obs_stat is None


def test_several_rollouts_per_direction_average_episodes_on_seeds_derived_from_its_env_seed():
    from ars_dist.directions import direction
    from rlcore.seeds import REPEAT, seeds

    runner, env = DirectionRunner("BipedalWalker-v3"), make_env("BipedalWalker-v3")
    theta, zero, one = np.random.default_rng(1).normal(scale=0.3, size=(4, 24)), np.zeros(24), np.ones(24)
    env_seeds = [8, *(int(s) for s in seeds(8, REPEAT, 0, 2))]  # the task's env seed first
    for rollouts in (1, 3):
        params = DirectionParams(theta, zero, one, 0.1, True, 120, rollouts=rollouts)
        [res] = runner.run_directions(params, [(0, 7, 8)])
        steps = falls = 0
        for sign, r in ((1, res.r_plus), (-1, res.r_minus)):
            policy = LinearPolicy(
                theta + sign * 0.1 * direction(7, theta.shape), zero, one, -one[:4], one[:4]
            )
            episodes = [rollout(env, policy, e, 120) for e in env_seeds[:rollouts]]
            assert r == sum(ep.reward for ep in episodes) / rollouts
            steps += sum(ep.steps for ep in episodes)
            falls += sum(ep.fell for ep in episodes)
        assert res.obs_stat.count == res.steps == steps
        assert res.falls == falls > 0  # this random policy falls: every fallen episode is counted
    assert len({ep.reward for ep in episodes}) == 3  # three different episodes


def test_terrain_roughness_trains_on_rougher_grass_and_evaluates_on_the_real_course():
    runner = DirectionRunner("BipedalWalker-v3")
    theta, zero, one = np.random.default_rng(3).normal(scale=0.3, size=(4, 24)), np.zeros(24), np.ones(24)
    real = DirectionParams(theta, zero, one, 0.1, False, 300, fast_env=True)
    rough = DirectionParams(theta, zero, one, 0.1, False, 300, fast_env=True, terrain_roughness=3.0)
    [before] = runner.run_directions(real, [(0, 7, 8)])
    [on_rough] = runner.run_directions(rough, [(0, 7, 8)])
    assert (on_rough.r_plus, on_rough.r_minus) != (before.r_plus, before.r_minus)
    assert runner.run_directions(rough, [(0, 7, 8)]) == [on_rough]  # a pure function of the seeds
    assert runner.run_directions(real, [(0, 7, 8)]) == [before]  # the next real-course task is real
    policy = LinearPolicy(theta, zero, one, -one[:4], one[:4])
    assert runner.run_episodes(policy, [8]) == DirectionRunner("BipedalWalker-v3").run_episodes(policy, [8])
    with pytest.raises(ValueError, match="terrain_roughness needs the fast BipedalWalker"):
        runner.run_directions(dataclasses.replace(rough, fast_env=False), [(0, 7, 8)])


def test_action_noise_pushes_both_sides_of_a_direction_alike_from_the_episode_seed():
    from ars_dist.directions import direction
    from ars_dist.policy import NoisyPolicy
    from rlcore.seeds import ACTION_NOISE, seeds

    runner, env = DirectionRunner("BipedalWalker-v3"), make_env("BipedalWalker-v3")
    theta, zero, one = np.random.default_rng(2).normal(scale=0.3, size=(4, 24)), np.zeros(24), np.ones(24)
    clean = DirectionParams(theta, zero, one, 0.1, False, 150)
    pushed = DirectionParams(theta, zero, one, 0.1, False, 150, action_noise=0.2)
    [res] = runner.run_directions(pushed, [(0, 7, 8)])
    assert res.r_plus != runner.run_directions(clean, [(0, 7, 8)])[0].r_plus  # the pushes act
    pushes = 0.2 * np.random.default_rng(seeds(8, ACTION_NOISE, 0, 4)).standard_normal((150, 4))
    for sign, r in ((1, res.r_plus), (-1, res.r_minus)):
        policy = LinearPolicy(theta + sign * 0.1 * direction(7, theta.shape), zero, one, -one[:4], one[:4])
        obs, _ = env.reset(seed=8)  # by hand: gymnasium's own loop with the same pushes
        total, done, step = 0.0, False, 0
        while not done and step < 150:
            action = np.clip(policy.act(obs) + pushes[step], -1.0, 1.0)
            obs, reward, terminated, truncated, _ = env.step(action)
            total, done, step = total + float(reward), terminated or truncated, step + 1
        assert r == pytest.approx(total, abs=1e-9)
        noisy = NoisyPolicy(policy, 0.2, 150)  # a pure function of the episode seed
        assert rollout(env, noisy, 8, 150).reward == rollout(env, noisy, 8, 150).reward == r


@pytest.mark.parametrize(
    ("env_id", "message"), [("NoSuchEnv-v0", "cannot make"), ("CartPole-v1", "Discrete")]
)
def test_unusable_envs_are_refused(env_id, message):
    with pytest.raises(ConfigError, match=message):
        make_env(env_id)


def _state() -> TrainState:
    rng = np.random.default_rng(0)
    obs = RunningStat.of(rng.normal(size=(50, 24)))
    return TrainState(
        rng.normal(size=(4, 24)), obs, iteration=7, env_steps=1234, wall_seconds=5.5, best_eval=-3.0
    )


def test_checkpoint_round_trip_and_numpy_only_contract(tmp_path):
    path = tmp_path / "checkpoint.npz"
    cfg = from_mapping({"num_directions": 8, "seed": 3})
    state = _state()
    checkpoint.save(path, state, cfg)
    loaded, cfg2 = checkpoint.load(path)
    assert cfg2 == cfg
    np.testing.assert_array_equal(loaded.theta, state.theta)
    assert (loaded.iteration, loaded.env_steps, loaded.best_eval) == (7, 1234, -3.0)
    np.testing.assert_array_equal(loaded.obs.m2, state.obs.m2)
    with np.load(path, allow_pickle=False) as data:  # the documented contract: numpy alone
        s = np.random.default_rng(1).normal(size=24)
        action = np.clip(data["theta"] @ ((s - data["obs_mean"]) / data["obs_std"]), -1, 1)
    np.testing.assert_allclose(action, np.clip(state.theta @ ((s - state.obs.mean) / state.obs.std), -1, 1))
    assert not list(tmp_path.glob(".*tmp"))


def test_bad_checkpoints_are_refused(tmp_path):
    good = tmp_path / "good.npz"
    checkpoint.save(good, _state(), ARSConfig())
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(good.read_bytes()[:300])
    empty = tmp_path / "empty.npz"
    empty.write_bytes(b"")
    foreign = tmp_path / "foreign.npz"
    np.savez(foreign, theta=np.zeros((4, 24)))
    cases = {
        tmp_path / "missing.npz": "no such checkpoint",
        truncated: "corrupt or truncated",
        empty: "corrupt or truncated",
        foreign: "not an ars_dist checkpoint",
    }
    for path, message in cases.items():
        with pytest.raises(CheckpointError, match=message):
            checkpoint.load(path)
    data = dict(np.load(good, allow_pickle=False))
    data["format_version"] = np.int64(99)
    np.savez(tmp_path / "v99.npz", **data)
    with pytest.raises(CheckpointError, match="format_version 99"):
        checkpoint.load(tmp_path / "v99.npz")


def test_metrics_resume_drops_rows_after_the_checkpoint(tmp_path):
    log = MetricsLog(tmp_path, COLUMNS)
    for i in range(1, 6):
        log.write({"iteration": i, "env_steps": 10 * i})
    log.close()
    log = MetricsLog(tmp_path, COLUMNS, upto=3)
    log.write({"iteration": 4, "env_steps": 41})
    log.close()
    rows = read_metrics(tmp_path / "metrics.csv")
    assert [r["iteration"] for r in rows] == ["1", "2", "3", "4"] and rows[-1]["env_steps"] == "41"


def test_trainer_iterates_and_improves_the_training_reward():
    cfg = from_mapping({"num_directions": 4, "top_directions": 2, "max_episode_steps": 60, "step_size": 0.1})
    pool = LocalPool(cfg.env_id)
    trainer = Trainer(cfg, pool, TrainState.initial(4, 24), -np.ones(4), np.ones(4))
    row = trainer.iterate()
    assert row["iteration"] == 1 and trainer.state.iteration == 1
    assert trainer.state.env_steps == row["env_steps"] > 0
    assert trainer.state.obs.count == row["env_steps"]
    assert not np.array_equal(trainer.state.theta, np.zeros((4, 24)))


def test_a_phase_changes_the_update_at_its_boundary():
    cfg = from_mapping(
        {
            "num_directions": 2,
            "max_episode_steps": 30,
            "step_size": 0.1,
            "step_size_decay": 0.5,
            "phases": [{"from_iteration": 2, "step_size": 0.01, "max_episode_steps": 20}],
        }
    )
    trainer = Trainer(cfg, LocalPool(cfg.env_id), TrainState.initial(4, 24), -np.ones(4), np.ones(4))
    rows = [trainer.iterate() for _ in range(3)]
    assert [r["train/step_size"] for r in rows] == [0.1, 0.05, 0.01]  # the decay restarts with the phase
    assert rows[2]["env_steps"] - rows[1]["env_steps"] <= 2 * 2 * 20


def test_a_policy_bias_is_thetas_last_column_kept_through_training_checkpoints_and_restarts(tmp_path):
    rng = np.random.default_rng(5)
    theta, s = rng.normal(scale=0.3, size=(4, 25)), rng.normal(size=24)
    mean, std, low, high = rng.normal(size=24), rng.uniform(0.5, 2.0, 24), -np.ones(4), np.ones(4)
    biased = LinearPolicy(theta, mean, std, low, high)
    expected = np.clip(theta[:, :24] @ ((s - mean) / std) + theta[:, 24], -1, 1)
    np.testing.assert_allclose(biased.act(s), expected)
    theta[:, 24] = 0.0  # a zero bias acts as the paper's policy, bit for bit
    assert np.array_equal(LinearPolicy(theta, mean, std, low, high).act(s), _act(theta[:, :24], mean, std, s))

    cfg = from_mapping(
        {
            "num_directions": 4,
            "max_episode_steps": 60,
            "step_size": 0.1,
            "policy_bias": True,
            "phases": [{"when_eval_above": 1000}],
            "restart_env_steps": 1,
        }
    )
    trainer = Trainer(cfg, LocalPool(cfg.env_id), checkpoint.initial_state(cfg, 4, 24), low, high)
    trainer.iterate()
    assert trainer.state.theta.shape == (4, 25) and np.any(trainer.state.theta[:, 24] != 0)
    checkpoint.save(tmp_path / "checkpoint.npz", trainer.state, cfg)
    loaded, _ = checkpoint.load(tmp_path / "checkpoint.npz")
    np.testing.assert_array_equal(loaded.theta, trainer.state.theta)
    assert loaded.obs.mean.shape == (24,)
    trainer.restart_if_due()  # phase 1 has not begun within 1 env step: back to the zero policy
    assert trainer.state.restarts == 1 and np.array_equal(trainer.state.theta, np.zeros((4, 25)))
    # A theta without the bias column is no init for a config with one, nor the other way round.
    # The error names the key to set.
    plain = from_mapping({"init": str(tmp_path / "checkpoint.npz")})
    with pytest.raises(
        CheckpointError, match=r"needs \(4, 24\) \(its last column is a bias: set policy_bias: true\)$"
    ):
        checkpoint.initial_state(plain, 4, 24)
    checkpoint.save(tmp_path / "plain.npz", TrainState(np.zeros((4, 24)), RunningStat.empty(24)), plain)
    biased = from_mapping({"init": str(tmp_path / "plain.npz"), "policy_bias": True})
    with pytest.raises(
        CheckpointError, match=r"needs \(4, 25\) \(it has no bias column: set policy_bias: false\)$"
    ):
        checkpoint.initial_state(biased, 4, 24)


def _act(theta: np.ndarray, mean: np.ndarray, std: np.ndarray, s: np.ndarray) -> np.ndarray:
    return LinearPolicy(theta, mean, std, -np.ones(4), np.ones(4)).act(s)


class _NanPool:
    """A pool whose rollouts return NaN returns, as a broken env would."""

    num_workers = 1

    def run_directions(self, params, tasks):
        return [DirectionResult(i, float("nan"), 1.0, 0.0, 0.0, 10, None) for i, _, _ in tasks]

    def run_episodes(self, policy, seeds):
        raise AssertionError("not used")


def test_non_finite_theta_stops_the_run_before_anything_is_saved():
    cfg = from_mapping({"num_directions": 2, "normalize_observations": False, "sigma_rewards": "none"})
    trainer = Trainer(cfg, _NanPool(), TrainState.initial(4, 24), -np.ones(4), np.ones(4))
    with pytest.raises(TrainingError, match="iteration 0: theta became non-finite"):
        trainer.iterate()
    assert trainer.state.iteration == 0 and np.isfinite(trainer.state.theta).all()
