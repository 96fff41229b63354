"""Deterministic noise directions and an iteration's seeds.

Everything random in an iteration derives from ``(seed, stream, iteration)`` (see
:mod:`rlcore.seeds`): no generator state exists to save or restore, so a resumed run and any
assignment of directions to workers see the same numbers.
"""

from __future__ import annotations

import numpy as np

from ars_dist.policy import dot
from rlcore.envs import Mirror
from rlcore.seeds import TRAIN, seeds


def iteration_seeds(seed: int, iteration: int, num_directions: int) -> tuple[np.ndarray, np.ndarray]:
    """(direction seeds, env seeds) of one training iteration, each (h,) uint32.

    The + and - rollouts of direction i both use env seed i.
    """
    both = seeds(seed, TRAIN, iteration, 2 * num_directions)
    return both[:num_directions], both[num_directions:]


def direction(direction_seed: int, shape: tuple[int, ...], mirror: Mirror | None = None) -> np.ndarray:
    """delta_i: standard normal noise of theta's shape, float64, a pure function of its seed.

    With a mirror, delta's symmetric part, (delta + mirrored(delta)) / sqrt(2): every weight still
    has unit variance, and it equals the weight it maps to.
    """
    delta = np.random.default_rng(int(direction_seed)).standard_normal(shape)
    if mirror is None:
        return delta
    return (delta + mirrored(delta, mirror)) / np.sqrt(2.0)


def directions(
    direction_seeds: np.ndarray, shape: tuple[int, ...], mirror: Mirror | None = None
) -> np.ndarray:
    """(h, *shape) stack of the directions of direction_seeds."""
    return np.stack([direction(s, shape, mirror) for s in direction_seeds])


def orthogonalized(deltas: np.ndarray) -> np.ndarray:
    """deltas (h, *shape) made orthogonal, each keeping its own norm (Choromanski et al. 2018).

    Gram-Schmidt in order within blocks of theta's size d (h > d directions cannot all be
    orthogonal; each block is, as in the paper's orthogonal ensembles), then every direction
    scaled back to the norm of the Gaussian it came from. Each is still standard normal on its
    own (a uniform direction times a chi(d) length), but the h of an iteration span h
    dimensions, so their step carries none of the noise of directions that overlap (a share
    that grows with h / d). Sums by :func:`ars_dist.policy.dot`, not BLAS, so the bits are the
    same on every CPU.
    """
    flat = deltas.reshape(len(deltas), -1)
    d = flat.shape[1]
    norms = np.sqrt(np.add.reduce(flat * flat, axis=1))
    basis = np.empty_like(flat)
    for i, row in enumerate(flat):
        v = row.copy()
        for j in range(i - i % d, i):
            v -= dot(basis[j], v) * basis[j]
        basis[i] = v / np.sqrt(dot(v, v))
    return (basis * norms[:, None]).reshape(deltas.shape)


def mirrored(theta: np.ndarray, mirror: Mirror) -> np.ndarray:
    """The weights of the mirror image of theta's policy: theta[actions][:, observations].

    theta is symmetric when ``mirrored(theta) == theta``; then the policy acts on a mirrored
    observation with the mirrored action.
    """
    return theta[list(mirror.actions)][:, list(mirror.observations)]
