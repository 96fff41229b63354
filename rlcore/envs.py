"""Gymnasium envs as every job uses them: made with one-line errors, reset from a fresh world,
and one episode of any policy.

A rollout is a pure function of (policy, env seed): every episode starts from a fresh Box2D
world, because BipedalWalker keeps one ``b2World`` for its life and its episodes otherwise
depend on the episodes it ran before (``tests/test_rollout.py::test_history_does_not_change_a_rollout``
shows the difference and its cure). The step loop runs on ``env.unwrapped`` with the env's own
``max_episode_steps`` applied here, which is what gymnasium's TimeLimit does, minus ~10 us of
wrapper overhead per step.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any, NamedTuple, Protocol

import gymnasium as gym
import numpy as np

from rlcore.config import ConfigError

# MuJoCo renders (render_mode="rgb_array", for --video) through EGL unless told otherwise: it
# needs no display, and MuJoCo picks its GL backend once, when it is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")

# BipedalWalker's reward on the step it falls (hull touches the ground or leaves the map); it
# also terminates at the flag, which is no fall. Other envs (MuJoCo's locomotion tasks) terminate
# only when they fall (leave their healthy range), so there every termination is a fall.
FALL_REWARDS = {"BipedalWalker": -100.0}


class Mirror(NamedTuple):
    """A left-right symmetry of an env: swapping its legs permutes actions and observations.

    Attributes:
        actions: the action index each action maps to under the swap (a permutation, an involution).
        observations: the same for observation features.
    """

    actions: tuple[int, ...]
    observations: tuple[int, ...]


# BipedalWalker's legs: observations 4-8 are leg 1's hip angle, hip speed, knee angle, knee speed
# and ground contact, 9-13 leg 2's (0-3 the hull's, 14-23 the lidar's, which the swap leaves
# alone); actions are hip 1, knee 1, hip 2, knee 2. The legs are the same bodies on the same
# hip joint, so the swap is an exact symmetry of the dynamics (only the start tilts them apart,
# by +-0.05 rad).
_BIPEDAL = Mirror((2, 3, 0, 1), (0, 1, 2, 3, 9, 10, 11, 12, 13, 4, 5, 6, 7, 8, *range(14, 24)))
MIRRORS = {"BipedalWalker-v3": _BIPEDAL, "BipedalWalkerHardcore-v3": _BIPEDAL}


BIPEDAL_WALKER = "gymnasium.envs.box2d.bipedal_walker:BipedalWalker"  # gymnasium's entry point

# The observation that is the hull's angle (radians, upright 0), which a posture cost in
# training charges: BipedalWalker's reward counts the angle only by its change over a step (a
# potential), so a gait that walks leaning far over pays nothing for it.
HULL_ANGLES = {"BipedalWalker-v3": 0, "BipedalWalkerHardcore-v3": 0}


def hull_angle(env_id: str) -> int | None:
    """The index of the env's hull angle in its observation, if we know it (:data:`HULL_ANGLES`)."""
    return HULL_ANGLES.get(env_id)


def mirror(env_id: str) -> Mirror | None:
    """The env's left-right mirror, if we know one (:data:`MIRRORS`)."""
    return MIRRORS.get(env_id)


def fall_reward(env: gym.Env) -> float | None:
    """The reward env gives on the step it falls, if it marks falls that way (None: every
    termination before the time limit is a fall)."""
    for cls in type(env.unwrapped).__mro__:
        if cls.__name__ in FALL_REWARDS:
            return FALL_REWARDS[cls.__name__]
    return None


class Policy(Protocol):
    """What a rollout needs of a policy: ``reset(seed)`` at the start of each episode (with the
    episode's env seed, so a stochastic policy can be a pure function of it) and ``act(obs)``."""

    def reset(self, seed: int) -> None: ...

    def act(self, obs: np.ndarray) -> np.ndarray: ...


class Episode(NamedTuple):
    """One episode: env return, training (shaped) return, length, whether it fell."""

    reward: float
    train_reward: float
    steps: int
    fell: bool


class EnvInfo(NamedTuple):
    """What a job needs to know of an env: sizes, action bounds, episode limit."""

    n_obs: int
    low: np.ndarray
    high: np.ndarray
    max_episode_steps: int

    @property
    def n_act(self) -> int:
        return len(self.low)


def env_info(env: gym.Env) -> EnvInfo:
    space = env.action_space
    assert isinstance(space, gym.spaces.Box) and env.spec is not None and env.spec.max_episode_steps
    n_obs = int(np.prod(env.observation_space.shape or (0,)))
    return EnvInfo(
        n_obs, space.low.astype(np.float64), space.high.astype(np.float64), env.spec.max_episode_steps
    )


def describe_env(env_id: str) -> EnvInfo:
    """Makes env_id once to check it and read its EnvInfo (raises ConfigError if unusable)."""
    env = make_env(env_id)
    try:
        return env_info(env)
    finally:
        env.close()


def is_bipedal_walker(env_id: str) -> bool:
    """Whether env_id is registered with gymnasium's BipedalWalker class as its entry point."""
    try:
        return gym.spec(env_id).entry_point == BIPEDAL_WALKER
    except gym.error.Error:
        return False


def reward_threshold(env_id: str) -> float:
    """The mean return gymnasium's spec of env_id counts as solved (raises ConfigError if none)."""
    try:
        spec = gym.spec(env_id)
    except gym.error.Error as exc:
        raise ConfigError(f"env_id: cannot make {env_id!r}: {exc}") from None
    if spec.reward_threshold is None:
        raise ConfigError(f"solve_threshold: {env_id} has no reward_threshold in gymnasium; set one")
    return float(spec.reward_threshold)


def make_env(env_id: str, render_mode: str | None = None) -> gym.Env:
    """gym.make with the errors a user can cause turned into ConfigErrors."""
    try:
        env = gym.make(env_id, render_mode=render_mode)
    except gym.error.Error as exc:
        raise ConfigError(f"env_id: cannot make {env_id!r}: {exc}") from None
    if not isinstance(env.action_space, gym.spaces.Box):
        env.close()
        kind = type(env.action_space).__name__
        raise ConfigError(f"env_id: {env_id!r} has a {kind} action space; it needs a continuous Box")
    if env.spec is None or env.spec.max_episode_steps is None:
        env.close()
        raise ConfigError(f"env_id: {env_id!r} has no max_episode_steps; it needs finite episodes")
    return env


def fresh_reset(env: gym.Env, seed: int) -> np.ndarray:
    """Resets env with seed from a new Box2D world (if it has one); returns the first observation."""
    inner: Any = env.unwrapped
    world = getattr(inner, "world", None)
    if world is not None and hasattr(inner, "_destroy"):
        import Box2D

        if isinstance(world, Box2D.b2World):
            inner._destroy()
            inner.world = Box2D.b2World(gravity=world.gravity)
    obs, _ = env.reset(seed=int(seed))
    return obs


def rollout(
    env: gym.Env,
    policy: Policy,
    seed: int,
    max_steps: int,
    shaping: Callable[[float, bool, np.ndarray, np.ndarray], float] | None = None,
    obs_buffer: np.ndarray | None = None,
) -> Episode:
    """Runs one episode of at most max_steps; fills obs_buffer[:steps] with the observations acted on.

    Args:
        shaping: training only: maps (step reward, fell on this step, action, the observation
            the step ended in) to the step's training reward.
    """
    inner = env.unwrapped
    fall = fall_reward(env)
    obs = fresh_reset(env, seed)
    policy.reset(seed)
    reward = train_reward = 0.0
    fell = False
    steps = 0
    while steps < max_steps:
        if obs_buffer is not None:
            obs_buffer[steps] = obs
        action = policy.act(obs)
        obs, r_, terminated, truncated, _ = inner.step(action)
        r = float(r_)
        steps += 1
        reward += r
        fell = terminated and (fall is None or r == fall)
        train_reward += shaping(r, fell, action, obs) if shaping is not None else r
        if terminated or truncated:
            break
    return Episode(float(reward), float(train_reward), steps, fell)
