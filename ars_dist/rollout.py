"""ARS's rollouts: the +/- episodes of each noise direction, with training-only reward shaping.

Episodes are :func:`rlcore.envs.rollout`: a pure function of (policy, env seed), every one from a
fresh Box2D world.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import gymnasium as gym
import numpy as np

from ars_dist.config import ARSConfig
from ars_dist.directions import direction
from ars_dist.normalizer import RunningStat
from ars_dist.policy import LinearPolicy, NoisyPolicy
from rlcore.envs import Mirror, Policy, hull_angle, rollout
from rlcore.evaluation import EpisodeResult, EpisodeRunner
from rlcore.fastwalker import FastBipedalWalker, make_fast_walker
from rlcore.seeds import REPEAT, seeds


class DirectionResult(NamedTuple):
    """The +/- rollouts of one direction, as a worker returns them.

    Attributes:
        direction_index: the direction's position i in the iteration (0..h-1).
        r_plus, r_minus: training returns of theta + v*delta_i and theta - v*delta_i.
        raw_plus, raw_minus: the same episodes' unmodified env returns.
        steps: env steps of both rollouts.
        obs_stat: statistics of the observations both rollouts saw (None: V1, not collected).
        falls: the direction's episodes (both sides) that ended in a fall.
    """

    direction_index: int
    r_plus: float
    r_minus: float
    raw_plus: float
    raw_minus: float
    steps: int
    obs_stat: RunningStat | None
    falls: int = 0


@dataclass(frozen=True)
class RewardShaping:
    """Training-only changes to the step reward; evaluation never applies them."""

    fall_penalty: float | None = None
    clip: float | None = None
    shift: float = 0.0
    action_cost: float = 0.0
    hull_angle_cost: float = 0.0
    hull_angle: int = 0  # the hull angle's index in the observation

    @classmethod
    def from_config(cls, cfg: ARSConfig) -> RewardShaping | None:
        if not cfg.shaped:
            return None
        index = hull_angle(cfg.env_id)  # None only where validation refuses a hull_angle_cost
        return cls(
            cfg.fall_penalty,
            cfg.reward_clip,
            cfg.reward_shift,
            cfg.action_cost,
            cfg.hull_angle_cost,
            0 if index is None else index,
        )

    def __call__(self, reward: float, fell: bool, action: np.ndarray, obs: np.ndarray) -> float:
        """A step's training reward: the step of a fall gets fall_penalty (unclipped), other steps
        are clipped; then the shift, action_cost times the action's L1 norm off and
        hull_angle_cost times the square of the hull angle the step ends in."""
        if self.fall_penalty is not None and fell:
            reward = self.fall_penalty
        elif self.clip is not None:
            reward = min(max(reward, -self.clip), self.clip)
        if self.action_cost:
            reward -= self.action_cost * float(np.abs(action).sum())
        if self.hull_angle_cost:
            reward -= self.hull_angle_cost * float(obs[self.hull_angle]) ** 2
        return reward + self.shift


@dataclass(frozen=True)
class DirectionParams:
    """What every direction task of an iteration shares: put in the object store once.

    Attributes:
        theta: (n_act, n_obs) float64.
        obs_mean, obs_std: (n_obs,) frozen normalizer snapshot of the iteration.
        noise_std: v of this iteration.
        collect_obs: whether workers return observation statistics (V2).
        max_steps: training episode cap (None: the env's own limit).
        shaping: training-only reward shaping (None: the env's reward).
        fast_env: step BipedalWalker's bit-identical faster class (:mod:`rlcore.fastwalker`).
        mirror: make every direction symmetric under this mirror (None: no symmetry).
        rollouts: episodes per side of a direction, r+ and r- their means (rollouts_per_direction).
        action_noise: std of the pushes added to every action (0: none).
        deltas: (h, n_act, n_obs) the iteration's unit directions, when the coordinator made
            them (orthogonal_directions); None: each task's from its direction seed.
        terrain_roughness: the training terrains' grass, times gymnasium's roughness (1: the
            real course; otherwise on the fast env, :class:`rlcore.fastwalker.FastBipedalWalker`).
    """

    theta: np.ndarray
    obs_mean: np.ndarray
    obs_std: np.ndarray
    noise_std: float
    collect_obs: bool
    max_steps: int | None = None
    shaping: RewardShaping | None = None
    fast_env: bool = False
    mirror: Mirror | None = None
    rollouts: int = 1
    action_noise: float = 0.0
    deltas: np.ndarray | None = None
    terrain_roughness: float = 1.0


def _mean(values: list[float]) -> float:
    """The mean, and a single value exactly itself (so one rollout per direction keeps its bits)."""
    return values[0] if len(values) == 1 else sum(values) / len(values)


class DirectionRunner(EpisodeRunner):
    """One environment and the two kinds of work an ARS worker does with it (no Ray here).

    Args:
        env_id: gymnasium id.
    """

    def __init__(self, env_id: str):
        super().__init__(env_id)
        self._obs = np.empty((self.info.max_episode_steps, self.info.n_obs))
        self._env_id = env_id
        self._fast: gym.Env | None = None

    def training_env(self, fast: bool) -> gym.Env:
        """The env training rollouts step: gymnasium's, or the bit-identical faster BipedalWalker."""
        if not fast:
            return self.env
        if self._fast is None:
            try:
                self._fast = make_fast_walker(self._env_id)
            except ValueError:  # not a BipedalWalker: gymnasium's own class it is
                self._fast = self.env
        return self._fast

    def close(self) -> None:
        if self._fast is not None and self._fast is not self.env:
            self._fast.close()
        super().close()

    def run_directions(
        self, params: DirectionParams, tasks: list[tuple[int, int, int]]
    ) -> list[DirectionResult]:
        """Runs the +/- rollouts of each (index, direction seed, env seed) task."""
        results = []
        env = self.training_env(params.fast_env)
        if isinstance(env.unwrapped, FastBipedalWalker):
            env.unwrapped.roughness = params.terrain_roughness
        elif params.terrain_roughness != 1:
            raise ValueError(f"terrain_roughness needs the fast BipedalWalker, not {self._env_id}")
        max_steps = min(params.max_steps or self.info.max_episode_steps, self.info.max_episode_steps)
        for index, direction_seed, env_seed in tasks:
            if params.deltas is None:
                unit = direction(direction_seed, params.theta.shape, params.mirror)
            else:
                unit = params.deltas[index]
            delta = params.noise_std * unit
            env_seeds = [env_seed, *(int(s) for s in seeds(env_seed, REPEAT, 0, params.rollouts - 1))]
            returns, raws, steps, stat, falls = [], [], 0, None, 0
            for theta in (params.theta + delta, params.theta - delta):
                linear = LinearPolicy(theta, params.obs_mean, params.obs_std, self.low, self.high)
                noise = params.action_noise
                policy: Policy = NoisyPolicy(linear, noise, max_steps) if noise else linear
                buffer = self._obs if params.collect_obs else None
                episodes = []
                for seed in env_seeds:
                    ep = rollout(env, policy, seed, max_steps, params.shaping, buffer)
                    episodes.append(ep)
                    steps += ep.steps
                    falls += ep.fell
                    if params.collect_obs:
                        part = RunningStat.of(self._obs[: ep.steps])
                        stat = part if stat is None else stat.merge(part)
                returns.append(_mean([ep.train_reward for ep in episodes]))
                raws.append(_mean([ep.reward for ep in episodes]))
            results.append(
                DirectionResult(index, returns[0], returns[1], raws[0], raws[1], steps, stat, falls)
            )
        return results


class LocalPool:
    """Runs every task in this process, in order; the reference the Ray pool must match bit for bit."""

    num_workers = 1

    def __init__(self, env_id: str):
        self.runner = DirectionRunner(env_id)

    def run_directions(
        self, params: DirectionParams, tasks: list[tuple[int, int, int]]
    ) -> list[DirectionResult]:
        return self.runner.run_directions(params, tasks)

    def run_episodes(self, policy: Policy, seeds: list[int]) -> list[EpisodeResult]:
        return self.runner.run_episodes(policy, seeds)

    def close(self) -> None:
        self.runner.close()
