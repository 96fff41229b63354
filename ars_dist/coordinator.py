"""The ARS training loop: seeds out, scalars and statistics back, the update on the coordinator.

An iteration is a pure function of (theta, normalizer state, the env seeds it replays, config,
iteration number): the pool may run the directions on any workers in any order, results are
put back in direction order before anything is computed from them.
"""

from __future__ import annotations

import dataclasses
import functools
import logging
import time
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np

from ars_dist import checkpoint
from ars_dist.checkpoint import TrainState
from ars_dist.config import ARSConfig
from ars_dist.directions import directions, iteration_seeds, orthogonalized
from ars_dist.normalizer import RunningStat
from ars_dist.policy import LinearPolicy, linear_policy, normalization
from ars_dist.rollout import DirectionParams, DirectionResult, RewardShaping
from ars_dist.update import Step, ars_step
from rlcore.envs import Mirror, Policy, mirror
from rlcore.evaluation import EpisodeResult, EvalSummary, evaluate_policy
from rlcore.seeds import seeds

log = logging.getLogger("ars_dist")


class Pool(Protocol):
    """What the coordinator needs from a worker pool (LocalPool or the Ray WorkerPool)."""

    num_workers: int

    def run_directions(
        self, params: DirectionParams, tasks: list[tuple[int, int, int]]
    ) -> list[DirectionResult]: ...

    def run_episodes(self, policy: Policy, seeds: list[int]) -> list[EpisodeResult]: ...


class TrainingError(RuntimeError):
    """Training cannot go on (e.g. theta became non-finite); the last good checkpoint stays."""


# The columns of an ARS run's metrics.csv, in order.
COLUMNS = (
    "iteration",
    "env_steps",
    "wall_seconds",
    "train/reward_mean",
    "train/reward_max",
    "train/raw_reward_mean",
    "train/sigma",
    "train/step_size",
    "train/noise_std",
    "train/update_skipped",
    "train/falls",
    "train/replayed",
    "train/phase",
    "train/restarts",
    "eval/reward_mean",
    "eval/reward_std",
    "eval/reward_min",
    "eval/steps_mean",
    "eval/solve_check_mean",
    "eval/solve_check_falls",
    "eval/confirm_check_mean",
    "eval/confirm_check_falls",
    "time/iteration_seconds",
    "time/steps_per_second",
    "time/coordinator_seconds",
)


class Trainer:
    """ARS on a pool of workers.

    Args:
        cfg: validated config.
        pool: runs direction and evaluation tasks.
        state: where to start (a fresh zero policy or a loaded checkpoint).
        low, high: (n_act,) action bounds of the env.
    """

    def __init__(self, cfg: ARSConfig, pool: Pool, state: TrainState, low: np.ndarray, high: np.ndarray):
        self.cfg = cfg
        self.pool = pool
        self.state = state
        self.low, self.high = low, high
        self.mirror = mirror(cfg.env_id) if cfg.mirror else None
        self.solved = False
        self.check: EvalSummary | None = None  # the full check that passed, once one has

    def budget_spent(self) -> bool:
        """Whether the run has done its iterations or reached its env-step budget."""
        done = self.state.iteration >= self.cfg.iterations
        return done or (self.cfg.max_env_steps is not None and self.state.env_steps >= self.cfg.max_env_steps)

    def finished(self) -> bool:
        return self.budget_spent() or (self.solved and self.cfg.stop_when_solved)

    def policy(self, state: TrainState | None = None) -> LinearPolicy:
        """The policy of state (default: the current one), normalized with its statistics."""
        state = state or self.state
        return linear_policy(self.cfg, state.theta, state.obs, self.low, self.high)

    def begin_phases(self, eval_mean: float | None = None, check: tuple[float, float] | None = None) -> None:
        """Starts every next training phase whose trigger holds now (see :meth:`ARSConfig.advance`)."""
        state = self.state
        begun = self.cfg.advance(state.phase_starts, state.iteration, eval_mean, check)
        for k in range(len(state.phase_starts), len(begun)):
            changes = ", ".join(f"{key}={v}" for key, v in self.cfg.phases[k].items())
            log.info(
                "iteration %d: training phase %d of %d begins (%s)",
                begun[k],
                k + 1,
                len(self.cfg.phases),
                changes,
            )
        state.phase_starts = begun

    def restart_if_due(self) -> None:
        """Restarts the run from its start when phase ``restart_phase`` is overdue (``restart_env_steps``)."""
        cfg, state = self.cfg, self.state
        if cfg.restart_env_steps is None or state.restarts >= cfg.max_restarts:
            return
        if len(state.phase_starts) >= cfg.restart_phase:
            return
        if state.env_steps - state.restarted_at < cfg.restart_env_steps:
            return
        start = checkpoint.initial_state(cfg, len(state.theta), len(state.obs.mean))
        log.info(
            "iteration %d: phase %d had not begun within %d env steps; restart %d of %d from the start",
            state.iteration,
            cfg.restart_phase,
            cfg.restart_env_steps,
            state.restarts + 1,
            cfg.max_restarts,
        )
        self.state = dataclasses.replace(
            state,
            theta=start.theta,
            velocity=start.velocity,
            obs=start.obs,
            phase_starts=(),
            restarts=state.restarts + 1,
            restarted_at=state.env_steps,
            replay_seeds=(),
        )

    def start_from_answer(self, answer: Callable[[], TrainState | None]) -> bool:
        """Begins the latest phase begun as a new run from answer() (the run's answer so far; None:
        the current state) when that phase asks for it (``from_answer``) and has not had it yet;
        returns whether it did. The iteration, env-step and restart counters go on."""
        state = self.state
        starts = [s for k, s in enumerate(state.phase_starts) if self.cfg.phases[k].get("from_answer")]
        if not starts or starts[-1] <= state.origin:
            return False
        source = answer() or state
        log.info(
            "iteration %d: the phase begins as a new run from the answer so far (iteration %d)",
            state.iteration,
            source.iteration,
        )
        self.state = dataclasses.replace(
            state,
            theta=source.theta.copy(),
            velocity=np.zeros_like(source.theta),
            obs=source.obs,
            best_eval=float("-inf"),
            replay_seeds=(),
            origin=starts[-1],
        )
        return True

    def iterate(self) -> dict[str, Any]:
        """Runs one iteration (Algorithm 2, one pass of its outer loop); returns its metrics row."""
        started = time.perf_counter()
        self.begin_phases()
        state, i = self.state, self.state.iteration
        cfg, step_size, noise_std = self._schedule()
        direction_seeds, env_seeds = iteration_seeds(cfg.seed, i - state.origin, cfg.num_directions)
        replayed = state.replay_seeds[: cfg.replay_falls]
        env_seeds[: len(replayed)] = replayed
        deltas = directions(direction_seeds, state.theta.shape, self.mirror)
        if cfg.orthogonal_directions:
            deltas = orthogonalized(deltas)
        results, pool_seconds = self._rollouts(
            cfg, noise_std, direction_seeds, env_seeds, deltas if cfg.orthogonal_directions else None
        )
        step = self._update(cfg, results, deltas, step_size)
        steps = sum(r.steps for r in results)
        self.state = dataclasses.replace(
            state,
            theta=step.theta,
            velocity=step.velocity,
            obs=_merged_stats(state.obs, results, i, self.mirror),
            iteration=i + 1,
            env_steps=state.env_steps + steps,
            replay_seeds=tuple(int(env_seeds[r.direction_index]) for r in results if r.falls),
        )
        elapsed = time.perf_counter() - started
        rewards = np.array([r.r_plus for r in results] + [r.r_minus for r in results])
        return {
            "iteration": i + 1,
            "env_steps": self.state.env_steps,
            "train/reward_mean": float(rewards.mean()),
            "train/reward_max": float(rewards.max()),
            "train/raw_reward_mean": float(np.mean([[r.raw_plus, r.raw_minus] for r in results])),
            "train/sigma": step.sigma,
            "train/step_size": step_size,
            "train/noise_std": noise_std,
            "train/update_skipped": int(step.skipped),
            "train/falls": sum(r.falls for r in results),
            "train/replayed": len(replayed),
            "train/phase": len(state.phase_starts),
            "train/restarts": state.restarts,
            "time/iteration_seconds": elapsed,
            "time/steps_per_second": steps / elapsed,
            "time/coordinator_seconds": elapsed - pool_seconds,
        }

    def _schedule(self) -> tuple[ARSConfig, float, float]:
        """The config in force at this iteration, and its (decayed) alpha and v."""
        cfg, start = self.cfg.at(self.state.phase_starts)
        since = self.state.iteration - start
        return cfg, cfg.step_size * cfg.step_size_decay**since, cfg.noise_std * cfg.noise_std_decay**since

    def _update(
        self, cfg: ARSConfig, results: list[DirectionResult], deltas: np.ndarray, step_size: float
    ) -> Step:
        """The ARS step of the iteration's rollouts along its (h, n_act, n_obs) unit directions;
        refuses a non-finite theta."""
        i = self.state.iteration
        r_plus = np.array([r.r_plus for r in results])
        r_minus = np.array([r.r_minus for r in results])
        step = ars_step(
            self.state.theta,
            deltas,
            r_plus,
            r_minus,
            step_size,
            cfg.top,
            cfg.sigma_rewards,
            cfg.fitness,
            cfg.winsor_k,
            cfg.momentum,
            self.state.velocity,
        )
        if step.skipped:
            log.warning("iteration %d: all %d rewards equal (sigma = 0), update skipped", i, 2 * len(results))
        if not np.isfinite(step.theta).all():
            raise TrainingError(f"iteration {i}: theta became non-finite; stopping before saving it")
        return step

    def _rollouts(
        self,
        cfg: ARSConfig,
        noise_std: float,
        direction_seeds: np.ndarray,
        env_seeds: np.ndarray,
        deltas: np.ndarray | None = None,
    ) -> tuple[list[DirectionResult], float]:
        """The +/- rollouts of every direction on the pool, in direction order, and their seconds
        (the workers draw each direction from its seed, or take it from deltas when given)."""
        mean, std = normalization(cfg, self.state.obs)
        shaping = RewardShaping.from_config(cfg)
        params = DirectionParams(
            self.state.theta,
            mean,
            std,
            noise_std,
            cfg.normalize_observations,
            cfg.max_episode_steps,
            shaping,
            cfg.fast_env,
            self.mirror,
            cfg.rollouts_per_direction,
            cfg.action_noise,
            deltas,
            cfg.terrain_roughness,
        )
        tasks = [(k, int(d), int(e)) for k, (d, e) in enumerate(zip(direction_seeds, env_seeds, strict=True))]
        started = time.perf_counter()
        results = sorted(self.pool.run_directions(params, tasks), key=lambda r: r.direction_index)
        seconds = time.perf_counter() - started
        returned = [r.direction_index for r in results]
        if returned != list(range(cfg.num_directions)):
            raise TrainingError(f"iteration {self.state.iteration}: the pool returned directions {returned}")
        return results, seconds

    def evaluate(self, stream: int, episodes: int, state: TrainState | None = None) -> EvalSummary:
        """Evaluates the policy of state (default: the current one) on fresh seeds of (stream,
        iteration counted from the state's origin)."""
        state = state or self.state
        episode_seeds = seeds(self.cfg.seed, stream, state.iteration - state.origin, episodes)
        return evaluate_policy(self.pool, self.policy(state), episode_seeds, self.cfg.threshold)


def _merged_stats(
    obs: RunningStat, results: list[DirectionResult], iteration: int, mirror: Mirror | None = None
) -> RunningStat:
    """obs merged with the statistics of every direction's rollouts, in direction order; with a
    mirror, the iteration's statistics merged with their mirror image first (so they stay
    symmetric and count each observation twice)."""
    parts = [r.obs_stat for r in results if r.obs_stat is not None]
    if mirror is not None and parts:
        new = functools.reduce(RunningStat.merge, parts)
        parts = [new.merge(new.permuted(mirror.observations))]
    for part in parts:
        obs = obs.merge(part)
    if not (np.isfinite(obs.mean).all() and np.isfinite(obs.m2).all()):
        raise TrainingError(
            f"iteration {iteration}: observation statistics became non-finite; stopping before saving"
        )
    return obs
