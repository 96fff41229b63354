"""FastBipedalWalker against gymnasium's own BipedalWalker, step by step, bit for bit.

Each test steps a gymnasium env and a fast one in lockstep on the same actions through the same
sequence of resets on the same env objects (a BipedalWalker's world outlives its episodes), and
compares every observation (``np.array_equal``), reward (``==`` and type), terminated, truncated
and info. Over 200 episodes in all: zero, uniformly random (outside [-1, 1] and special values),
random and perturbed linear policies, and the shipped last-mile walker, on both terrains, with
episodes that run to the time limit, end at the far end, fall, or are cut short by a reset.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, NamedTuple

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.envs.box2d import bipedal_walker as bw
from gymnasium.envs.box2d.bipedal_walker import BipedalWalker

from rlcore import fastwalker
from rlcore.fastwalker import ENTRY_POINT, FastBipedalWalker, make_fast_walker

PRETRAINED = (
    Path(__file__).resolve().parents[1] / "ars_dist" / "pretrained" / "BipedalWalker-v3_last_mile.npz"
)
IDS = {False: "BipedalWalker-v3", True: "BipedalWalkerHardcore-v3"}
Policy = Callable[[np.ndarray], Any]


class Episode(NamedTuple):
    """One episode to replay: reset seed (None continues the env's generator), policy, step cap."""

    seed: int | None
    policy: Policy
    max_steps: int = 10_000


class Replay(NamedTuple):
    """(steps, terminated, truncated) of each episode replayed, and the first difference or None."""

    outcomes: list[tuple[int, bool, bool]]
    difference: str | None


def replay(reference: gym.Env, fast: gym.Env, episodes: Iterable[Episode]) -> Replay:
    """Steps both envs in lockstep on the reference's actions; stops at the first difference."""
    outcomes: list[tuple[int, bool, bool]] = []

    def differ(where: str, a: Any, b: Any) -> Replay:
        return Replay(outcomes, f"episode {len(outcomes)} {where}: {a!r} != {b!r}")

    for episode in episodes:
        (obs, info), (obs_fast, info_fast) = reference.reset(seed=episode.seed), fast.reset(seed=episode.seed)
        if not same_obs(obs, obs_fast) or info != info_fast:
            return differ("reset", (obs, info), (obs_fast, info_fast))
        steps, terminated, truncated = 0, False, False
        while not (terminated or truncated) and steps < episode.max_steps:
            action = episode.policy(obs)
            obs, reward, terminated, truncated, info = reference.step(action)
            got = fast.step(action)
            steps += 1
            if not same_obs(obs, got[0]):
                return differ(f"step {steps} obs", obs, got[0])
            if type(reward) is not type(got[1]) or reward != got[1]:
                return differ(f"step {steps} reward", reward, got[1])
            if (terminated, truncated, info) != got[2:] or type(got[2]) is not bool:
                return differ(f"step {steps} flags", (terminated, truncated, info), got[2:])
        outcomes.append((steps, bool(terminated), bool(truncated)))
    return Replay(outcomes, None)


def same_obs(a: np.ndarray, b: np.ndarray) -> bool:
    return a.dtype == b.dtype == np.float32 and a.shape == b.shape == (24,) and np.array_equal(a, b)


def pair(hardcore: bool, wrapped: bool) -> tuple[gym.Env, gym.Env]:
    """(gymnasium's, ours): as gym.make builds them, or the bare classes."""
    if wrapped:
        return gym.make(IDS[hardcore], render_mode=None), make_fast_walker(IDS[hardcore])
    return BipedalWalker(hardcore=hardcore), FastBipedalWalker(hardcore=hardcore)


def seeds(key: int, count: int) -> list[int]:
    return [int(s) for s in np.random.SeedSequence(key).generate_state(count)]


def pretrained(dtype: type = np.float64, noise: float = 0.0, key: int = 0) -> Policy:
    with np.load(PRETRAINED, allow_pickle=False) as ck:
        theta, mean, std = ck["theta"], ck["obs_mean"], ck["obs_std"]
    theta = theta + noise * np.random.default_rng(key).standard_normal(theta.shape)
    return lambda obs: np.clip(theta @ ((obs - mean) / std), -1, 1).astype(dtype, copy=False)


def linear(scale: float, key: int, clip: bool, dtype: type) -> Policy:
    theta = scale * np.random.default_rng(key).standard_normal((4, 24))
    if clip:
        return lambda obs: np.clip(theta @ obs, -1, 1).astype(dtype, copy=False)
    return lambda obs: (theta @ obs).astype(dtype, copy=False)


# Exact zeros of both signs, the clip bounds, beyond them, tiny and subnormal magnitudes.
SPECIAL = np.array([0.0, -0.0, 1.0, -1.0, 1.5, -3.0, 1e-40, -1e-30, 0.9999999, np.inf, -np.inf])


def uniform(key: int, dtype: type, bound: float = 2.0) -> Policy:
    rng = np.random.default_rng(key)

    def act(obs: np.ndarray) -> np.ndarray:
        action = rng.uniform(-bound, bound, 4)
        special = rng.random(4) < 0.15
        action[special] = rng.choice(SPECIAL, 4)[special]
        return action.astype(dtype)

    return act


def constant(action: list[float], dtype: type) -> Policy:
    fixed: np.ndarray = np.array(action, dtype)
    return lambda obs: fixed


@pytest.mark.parametrize("hardcore", [False, True])
def test_zero_actions_fall(hardcore: bool) -> None:
    """No torque: the walker kneels and its hull touches the ground after ~115 steps (-100)."""
    reference, fast = pair(hardcore, wrapped=True)
    dtypes = [np.float32, np.float64] * 3
    episodes = [Episode(s, constant([0.0] * 4, dtype)) for s, dtype in zip(seeds(1, 6), dtypes, strict=True)]
    got = replay(reference, fast, episodes)
    assert got.difference is None, got.difference
    assert all(100 < steps < 200 and terminated for steps, terminated, _ in got.outcomes), got.outcomes


@pytest.mark.parametrize("hardcore", [False, True])
def test_a_split_stance_runs_to_the_time_limit(hardcore: bool) -> None:
    reference, fast = pair(hardcore, wrapped=True)
    stances = [constant([0.5, 0.5, -0.5, 0.5], dtype) for dtype in (np.float32, np.float64)]
    got = replay(reference, fast, [Episode(s, p) for s, p in zip(seeds(10, 2), stances, strict=True)])
    assert got.difference is None, got.difference
    assert got.outcomes == [(2000 if hardcore else 1600, False, True)] * 2


def test_a_slowed_pretrained_walker_runs_to_the_time_limit() -> None:
    """With half its hip torque the pretrained walker is still on its way at step 1600 (seeds 0, 4)."""
    reference, fast = pair(False, wrapped=True)
    walker, half_hips = pretrained(), np.array([0.5, 1.0, 0.5, 1.0])
    got = replay(reference, fast, [Episode(s, lambda obs: half_hips * walker(obs)) for s in range(5)])
    assert got.difference is None, got.difference
    assert [got.outcomes[k] for k in (0, 4)] == [(1600, False, True)] * 2, got.outcomes


def test_pretrained_walker_normal_terrain() -> None:
    reference, fast = pair(False, wrapped=True)
    dtypes = [np.float64, np.float32] * 3
    episodes = [Episode(s, pretrained(d)) for s, d in zip(seeds(2, 6), dtypes, strict=True)]
    got = replay(reference, fast, episodes)
    assert got.difference is None, got.difference
    # It walks to the far end (terminated, no fall) in ~1450-1500 steps: long episodes.
    assert all(steps > 1300 and terminated for steps, terminated, _ in got.outcomes), got.outcomes


@pytest.mark.parametrize("hardcore", [False, True])
def test_perturbed_pretrained_walkers(hardcore: bool) -> None:
    """ARS's own use: the pretrained theta plus noise of a few scales, on each terrain."""
    reference, fast = pair(hardcore, wrapped=True)
    scales = [0.0, 0.03, 0.1, 0.3] * (4 if hardcore else 2)
    policies = [pretrained(np.float64, noise, key=i) for i, noise in enumerate(scales)]
    episodes = [Episode(s, p) for s, p in zip(seeds(3, len(scales)), policies, strict=True)]
    got = replay(reference, fast, episodes)
    assert got.difference is None, got.difference
    assert len(got.outcomes) == len(scales)


@pytest.mark.parametrize("hardcore", [False, True])
def test_uniform_random_actions_with_many_seeds(hardcore: bool) -> None:
    """50 episodes in a row on one env pair; some resets continue the generator, some are cut."""
    reference, fast = pair(hardcore, wrapped=False)
    episodes = []
    for i, s in enumerate(seeds(4 + hardcore, 50)):
        seed = None if i % 10 == 9 else (i if i < 5 else s)
        episodes.append(Episode(seed, uniform(s, [np.float32, np.float64][i % 2]), max_steps=400))
    got = replay(reference, fast, episodes)
    assert got.difference is None, got.difference
    assert any(terminated for _, terminated, _ in got.outcomes)  # falls: the -100 branch ran
    assert sum(steps for steps, _, _ in got.outcomes) > 1500


@pytest.mark.parametrize("hardcore", [False, True])
def test_random_linear_policies(hardcore: bool) -> None:
    reference, fast = pair(hardcore, wrapped=False)
    episodes = []
    for i, s in enumerate(seeds(6 + hardcore, 40)):
        scale = [0.03, 0.1, 0.3, 1.0, 3.0][i % 5]
        policy = linear(scale, s, clip=i % 4 != 3, dtype=[np.float64, np.float32][i % 2])
        episodes.append(Episode(s, policy, max_steps=300))
    got = replay(reference, fast, episodes)
    assert got.difference is None, got.difference
    assert len(got.outcomes) == 40


def test_hardcore_walks_fall_and_time_limit_on_the_bare_classes() -> None:
    """The hardcore flag passed to the classes directly, and TimeLimit's truncation on pretrained."""
    reference, fast = pair(True, wrapped=False)
    got = replay(reference, fast, [Episode(s, pretrained(np.float32)) for s in seeds(8, 6)])
    assert got.difference is None, got.difference
    assert any(terminated for _, terminated, _ in got.outcomes)
    reference = gym.make(IDS[False], max_episode_steps=700)
    fast = gym.wrappers.TimeLimit(make_fast_walker(IDS[False]), 700)  # the shorter limit wins
    got = replay(reference, fast, [Episode(s, pretrained()) for s in seeds(9, 2)])
    assert got.difference is None, got.difference
    assert got.outcomes == [(700, False, True)] * 2


def test_nan_actions_fail_the_same_way() -> None:
    for cls in (BipedalWalker, FastBipedalWalker):
        env = cls()
        env.reset(seed=0)
        with pytest.raises(AssertionError, match="LengthSquared"):
            for _ in range(5):
                env.step(np.array([np.nan, 0.5, 0.0, 0.0], np.float32))


def test_box2d_rounds_the_exact_torque_like_numpy_float32() -> None:
    """The torque claim on its own: Box2D's cast of 80 * c (exact) equals numpy's float32 80 * c."""
    env = FastBipedalWalker()
    env.reset(seed=0)
    joint = env.joints[0]
    c = np.random.default_rng(0).random(20_000, dtype=np.float32)
    c = np.concatenate(
        [c, np.array([0, 1, 1e-40, 0.5, 0.9999999], np.float32), np.nextafter(c[:100], np.float32(1))]
    )
    for value in c:
        joint.maxMotorTorque = float(80 * np.clip(np.abs(value), 0, 1))
        numpy_way = joint.GetMaxMotorTorque()
        joint.maxMotorTorque = 80.0 * min(abs(float(value)), 1.0)
        assert joint.GetMaxMotorTorque() == numpy_way


def test_make_fast_walker_is_gym_make_with_our_class() -> None:
    for hardcore, env_id in IDS.items():
        reference, fast = gym.make(env_id, render_mode=None), make_fast_walker(env_id)
        assert type(fast.unwrapped) is FastBipedalWalker and fast.unwrapped.hardcore is hardcore
        assert fast.spec == dataclasses.replace(reference.spec, entry_point=ENTRY_POINT)  # type: ignore[type-var]
        assert fast.spec is not None and fast.spec.max_episode_steps == (2000 if hardcore else 1600)
        chain, chain_fast = str(reference), str(fast)
        assert chain_fast == chain.replace("<BipedalWalker<", "<FastBipedalWalker<")
    with pytest.raises(ValueError, match="not gymnasium's BipedalWalker"):
        make_fast_walker("CartPole-v1")


def test_lists_int_arrays_and_a_render_mode_take_gymnasiums_step() -> None:
    as_list: Policy = lambda obs: [0.5, -0.25, 1, -2]  # noqa: E731
    as_ints: Policy = lambda obs: np.array([1, 0, -1, 3])  # noqa: E731
    got = replay(*pair(False, wrapped=False), [Episode(0, as_list, 50), Episode(1, as_ints, 50)])
    assert got.difference is None, got.difference
    reference = gym.make(IDS[False], render_mode="rgb_array")
    fast = make_fast_walker(IDS[False], render_mode="rgb_array")
    got = replay(reference, fast, [Episode(3, uniform(3, np.float32), 60)])
    assert got.difference is None, got.difference


def test_float_actions_take_the_fast_path(monkeypatch: pytest.MonkeyPatch) -> None:
    """Else every comparison above would only compare gymnasium's step with itself."""
    calls, gym_step = [], BipedalWalker.step

    def counted(env: BipedalWalker, action: np.ndarray) -> tuple:
        calls.append(action)
        return gym_step(env, action)

    monkeypatch.setattr(BipedalWalker, "step", counted)
    env = FastBipedalWalker()
    env.reset(seed=0)
    for dtype in (np.float32, np.float64) * 20:
        env.step(np.full(4, 0.3, dtype))
    assert len(calls) == 1 and calls[0].dtype == np.int64  # only reset's own step, on int zeros


# The comparison is not vacuous: a one-ulp change anywhere is reported.


def _next_obs(out: tuple) -> tuple:
    out[0][20] = np.nextafter(out[0][20], np.float32(2))
    return out


class _Changed(FastBipedalWalker):
    """Ours with change applied to what step number `at` returns (reset's own step is step 0)."""

    def __init__(self, at: int, change: Callable[[tuple], tuple]) -> None:
        super().__init__()
        self.at, self.change, self.steps = at, change, -1

    def step(self, action: np.ndarray) -> tuple[np.ndarray, Any, bool, bool, dict]:
        out = super().step(action)
        self.steps += 1
        return self.change(out) if self.steps == self.at else out  # type: ignore[return-value]


@pytest.mark.parametrize(
    ("at", "change", "where"),
    [
        (40, _next_obs, "step 40 obs"),
        (30, lambda out: (out[0], np.nextafter(out[1], np.inf), *out[2:]), "step 30 reward"),
        (1, lambda out: (out[0], float(out[1]), *out[2:]), "step 1 reward"),  # a float, not np.float32
        (20, lambda out: (*out[:2], True, *out[3:]), "step 20 flags"),
    ],
)
def test_the_comparison_reports_a_one_ulp_difference(at: int, change: Callable, where: str) -> None:
    got = replay(BipedalWalker(), _Changed(at, change), [Episode(5, pretrained(np.float32))])
    assert got.difference is not None and f"episode 0 {where}:" in got.difference, got.difference


def test_the_comparison_reports_a_one_ulp_torque_change(monkeypatch: pytest.MonkeyPatch) -> None:
    # One float32 ulp more torque at full throttle: the physics drifts and a later step differs.
    monkeypatch.setattr(fastwalker, "_TORQUE", float(np.nextafter(np.float32(80), np.float32(81))))
    got = replay(BipedalWalker(), FastBipedalWalker(), [Episode(5, pretrained(np.float32))])
    assert got.difference is not None and "obs" in got.difference, got.difference


def test_training_on_the_fast_env_is_bit_identical_to_gymnasiums():
    """Two iterations of a shaped config: the same theta and statistics with and without fast_env."""
    from ars_dist.checkpoint import TrainState
    from ars_dist.config import from_mapping
    from ars_dist.coordinator import Trainer
    from ars_dist.rollout import LocalPool
    from tests.conftest import TINY_SHAPED

    states = []
    for fast in (False, True):
        cfg = from_mapping({**TINY_SHAPED, "fast_env": fast})
        pool = LocalPool(cfg.env_id)
        trainer = Trainer(cfg, pool, TrainState.initial(4, 24), -np.ones(4), np.ones(4))
        for _ in range(2):
            trainer.iterate()
        assert isinstance(pool.runner.training_env(fast).unwrapped, FastBipedalWalker) is fast
        states.append(trainer.state)
    np.testing.assert_array_equal(states[0].theta, states[1].theta)
    np.testing.assert_array_equal(states[0].obs.m2, states[1].obs.m2)
    assert states[0].env_steps == states[1].env_steps


def test_roughness_scales_the_grass_and_keeps_every_other_draw() -> None:
    """terrain_roughness's env side: k times the grass's slope steps, the start pad, the clouds
    and the initial push (every draw after the terrain) as gymnasium's, and 1.0 gymnasium's."""
    reference, fast = gym.make(IDS[False]), make_fast_walker(IDS[False])
    walker, pad = fast.unwrapped, bw.TERRAIN_STARTPAD
    assert walker.roughness == 1.0
    for k in (2.0, 1.0):
        walker.roughness = k
        (obs, _), (obs_ref, _) = fast.reset(seed=5), reference.reset(seed=5)
        y, y_ref = np.array(walker.terrain_y), np.array(reference.unwrapped.terrain_y)
        if k == 1.0:
            assert np.array_equal(y, y_ref)
        else:
            assert np.array_equal(y[: pad + 1], y_ref[: pad + 1]) and not np.array_equal(y, y_ref)
            assert 1.5 < np.std(np.diff(y[pad:])) / np.std(np.diff(y_ref[pad:])) < 2.5
        assert walker.cloud_poly == reference.unwrapped.cloud_poly
        assert np.array_equal(obs, obs_ref)  # the same push, on the same flat start pad
    hardcore = make_fast_walker(IDS[True])
    hardcore.unwrapped.roughness = 2.0
    hardcore.reset(seed=5)  # stumps, stairs and pits draw integers: the scaled generator passes them on
    assert len(hardcore.unwrapped.terrain_y) == bw.TERRAIN_LENGTH
