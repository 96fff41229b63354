"""Evaluation episodes of any policy, their summary and gymnasium's verdict.

Evaluation always runs the unmodified env reward and the env's own episode limit; the same
code scores ARS policies, the naive baselines and the DQN's greedy policy.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple, Protocol

import numpy as np

from rlcore.envs import Policy, env_info, make_env, rollout


class EpisodeResult(NamedTuple):
    """An evaluation episode, with the env seed that reproduces it."""

    seed: int
    reward: float
    steps: int
    fell: bool
    finished: bool = False  # ended by the env before its limit without a fall: the end of the course


class EpisodePool(Protocol):
    """Anything that runs evaluation episodes (a pool of Ray actors, or in-process)."""

    def run_episodes(self, policy: Policy, seeds: list[int]) -> list[EpisodeResult]: ...


class EpisodeRunner:
    """One environment and the evaluation episodes a worker plays on it (no Ray here).

    Jobs with more kinds of work (ARS's direction rollouts) subclass it.

    Args:
        env_id: gymnasium id.
    """

    def __init__(self, env_id: str):
        self.env = make_env(env_id)
        self.info = env_info(self.env)
        self.low, self.high = self.info.low, self.info.high

    def run_episodes(self, policy: Policy, seeds: list[int]) -> list[EpisodeResult]:
        """Evaluation episodes: unmodified reward, the env's own episode limit."""
        results = []
        for seed in seeds:
            ep = rollout(self.env, policy, seed, self.info.max_episode_steps)
            finished = not ep.fell and ep.steps < self.info.max_episode_steps
            results.append(EpisodeResult(int(seed), ep.reward, ep.steps, ep.fell, finished))
        return results

    def close(self) -> None:
        self.env.close()


@dataclass(frozen=True)
class EvalSummary:
    """Returns of evaluation episodes (unmodified reward) and the gymnasium verdict."""

    episodes: tuple[EpisodeResult, ...]
    threshold: float = 300.0

    @property
    def returns(self) -> np.ndarray:
        return np.array([e.reward for e in self.episodes])

    @property
    def mean(self) -> float:
        return float(self.returns.mean())

    @property
    def std(self) -> float:
        return float(self.returns.std())

    @property
    def min(self) -> float:
        return float(self.returns.min())

    @property
    def max(self) -> float:
        return float(self.returns.max())

    @property
    def steps_mean(self) -> float:
        return float(np.mean([e.steps for e in self.episodes]))

    @property
    def fall_fraction(self) -> float:
        return float(np.mean([e.fell for e in self.episodes]))

    @property
    def finished_fraction(self) -> float:
        return float(np.mean([e.finished for e in self.episodes]))

    @property
    def positive_fraction(self) -> float:
        return float(np.mean(self.returns > 0))

    @property
    def solved(self) -> bool:
        """Gymnasium's criterion: mean return >= threshold over 100 consecutive episodes."""
        return len(self.episodes) >= 100 and self.mean >= self.threshold

    def to_record(self, **extra: Any) -> dict[str, Any]:
        """A JSON-ready record: extra fields, the statistics and every episode (its fields above)."""
        stats = (
            *("mean", "std", "min", "max", "fall_fraction", "finished_fraction"),
            *("positive_fraction", "steps_mean", "solved"),
        )
        return {
            **extra,
            **{k: getattr(self, k) for k in stats},
            "episodes": [e._asdict() for e in self.episodes],
        }


def evaluate_policy(
    pool: EpisodePool, policy: Policy, episode_seeds: np.ndarray, threshold: float = 300.0
) -> EvalSummary:
    """Runs one episode per seed on the pool, unmodified reward, the env's own episode limit."""
    return EvalSummary(tuple(pool.run_episodes(policy, [int(s) for s in episode_seeds])), threshold)


def report(summary: EvalSummary, path: Path) -> str:
    """One line: the statistics of an evaluation of the policy at path, and the verdict."""
    verdict = "SOLVED" if summary.solved else "not solved"
    need = "" if len(summary.episodes) >= 100 else " (the verdict needs >= 100 episodes)"
    # Only envs with an end to reach (BipedalWalker's course) have finished episodes.
    finished = f", reached the end {summary.finished_fraction:.0%}" if summary.finished_fraction else ""
    return (
        f"{path}: {len(summary.episodes)} episodes, mean {summary.mean:.1f}, std {summary.std:.1f}, "
        f"min {summary.min:.1f}, max {summary.max:.1f}, falls {summary.fall_fraction:.0%}{finished}, "
        f"mean length {summary.steps_mean:.0f} steps: {verdict}{need}"
    )
