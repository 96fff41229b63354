"""The ARS update step (the study's Algorithm 2; Mania et al. 2018, Algorithm 1 V1/V2 and -t).

r = the returns, or with ``fitness: ranks`` their centered ranks (Salimans et al. 2017), or with
    ``fitness: winsorized`` the returns with the low outliers (falls) raised to a robust floor
sigma = std of the rewards named by ``sigma_rewards``
keep the b directions with the largest max(r+_i, r-_i)
theta <- theta + alpha / (b * sigma) * sum_i (r+_i - r-_i) * delta_i
    (with ``momentum`` beta > 0, theta <- theta + velocity, velocity <- beta * velocity +
    (1 - beta) * that step)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ars_dist.policy import dot


@dataclass(frozen=True)
class Step:
    """Result of one update.

    Attributes:
        theta: (n_act, n_obs) the new weights (the old ones when skipped).
        velocity: (n_act, n_obs) the averaged step that moved theta (the old one when skipped).
        sigma: std of the rewards that normalize the step (1.0 for 'none').
        top: (b,) indices of the directions used, best first.
        skipped: True when sigma was 0 (every reward equal) and theta was left unchanged.
    """

    theta: np.ndarray
    velocity: np.ndarray
    sigma: float
    top: np.ndarray
    skipped: bool


def top_indices(r_plus: np.ndarray, r_minus: np.ndarray, top: int) -> np.ndarray:
    """The ``top`` directions by max(r+, r-), best first; ties keep index order (stable)."""
    return np.argsort(-np.maximum(r_plus, r_minus), kind="stable")[:top]


FITNESS_CHOICES = ("returns", "ranks", "winsorized")
WINSOR_K = 3.0  # robust stds below the median where a winsorized return is floored


def centered_ranks(values: np.ndarray) -> np.ndarray:
    """The ranks of values scaled to [-0.5, 0.5] (ties by order of appearance): only the order
    of the returns is kept, so one fall's -100 weighs no more than any other worst return."""
    ranks = np.empty(len(values))
    ranks[np.argsort(values, kind="stable")] = np.arange(len(values))
    return ranks / max(len(values) - 1, 1) - 0.5


def winsorized(values: np.ndarray, k: float = WINSOR_K) -> np.ndarray:
    """values with those below median - k * 1.4826 * MAD raised to that floor (values as they are
    when the MAD is 0). 1.4826 * MAD is the std of normal data, found without the outliers: a
    fall's -100 among returns a few points apart then counts as a bad episode of k stds, so it
    neither sets the step's sigma nor outweighs every other direction's difference."""
    median = np.median(values)
    mad = np.median(np.abs(values - median))
    return values if mad == 0 else np.maximum(values, median - k * 1.4826 * mad)


def fitness_values(
    r_plus: np.ndarray, r_minus: np.ndarray, fitness: str, winsor_k: float = WINSOR_K
) -> tuple[np.ndarray, np.ndarray]:
    """(r+, r-) as the update weighs them: the returns, or all 2h of them as centered ranks
    ('ranks') or :func:`winsorized` at ``winsor_k`` ('winsorized')."""
    if fitness == "returns":
        return r_plus, r_minus
    if fitness not in FITNESS_CHOICES:
        raise ValueError(f"fitness: unknown {fitness!r}")
    both = np.concatenate([r_plus, r_minus])
    both = centered_ranks(both) if fitness == "ranks" else winsorized(both, winsor_k)
    return both[: len(r_plus)], both[len(r_plus) :]


def ars_step(
    theta: np.ndarray,
    deltas: np.ndarray,
    r_plus: np.ndarray,
    r_minus: np.ndarray,
    step_size: float,
    top: int,
    sigma_rewards: str = "all",
    fitness: str = "returns",
    winsor_k: float = WINSOR_K,
    momentum: float = 0.0,
    velocity: np.ndarray | None = None,
) -> Step:
    """One ARS update.

    Args:
        theta: (n_act, n_obs) float64 current weights.
        deltas: (h, n_act, n_obs) float64 directions (unscaled by v).
        r_plus, r_minus: (h,) returns of theta + v*delta_i and theta - v*delta_i.
        step_size: alpha.
        top: b, the number of directions kept.
        sigma_rewards: 'all' (std of all 2h rewards, the study), 'top' (the 2b kept,
            Mania et al.'s ARS) or 'none' (basic random search, sigma = 1).
        fitness: 'returns' (the paper), or r+ and r- replaced before the selection, sigma and the
            step by the centered ranks of all 2h returns ('ranks') or by the 2h returns
            :func:`winsorized` ('winsorized', ``winsor_k`` robust stds below the median).
        momentum: beta; 0 (the paper) moves theta by this iteration's step alone.
        velocity: the previous iteration's averaged step (default: zeros).
    """
    r_plus, r_minus = fitness_values(r_plus, r_minus, fitness, winsor_k)
    best = top_indices(r_plus, r_minus, top)
    if sigma_rewards == "all":
        sigma = float(np.concatenate([r_plus, r_minus]).std())
    elif sigma_rewards == "top":
        sigma = float(np.concatenate([r_plus[best], r_minus[best]]).std())
    elif sigma_rewards == "none":
        sigma = 1.0
    else:
        raise ValueError(f"sigma_rewards: unknown {sigma_rewards!r}")
    velocity = np.zeros_like(theta) if velocity is None else velocity
    if sigma == 0.0:
        return Step(theta, velocity, sigma, best, skipped=True)
    weights = r_plus[best] - r_minus[best]
    gradient = dot(weights, deltas[best])  # not BLAS: the same bits on every CPU
    step = step_size / (top * sigma) * gradient
    if momentum > 0:  # else the paper's step, bit for bit
        step = momentum * velocity + (1 - momentum) * step
    return Step(theta + step, step, sigma, best, skipped=False)
