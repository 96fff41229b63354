"""Every seed of every job, from one registry of streams.

A seed is a pure function of ``(master seed, stream, index)`` through ``np.random.SeedSequence``
spawn keys: no generator state exists to save or restore, so resumed runs and any assignment
of work to workers see the same numbers. Each purpose has its own stream, listed here so that
no two purposes ever share one.
"""

from __future__ import annotations

import numpy as np

# ARS: an iteration's directions and training envs, its cheap evaluation, its full check, the
# final check of a run's answer, the confirmation of a passed full check; a direction's further
# training episodes (rollouts_per_direction > 1) and a training episode's action noise, seeded from
# its env seed.
TRAIN, EVAL, SOLVE, FINAL, CONFIRM, REPEAT, ACTION_NOISE = 0, 1, 2, 3, 4, 5, 6
# DQN: network initialization; an episode's env and exploration.
DQN_INIT, DQN_EPISODE = 10, 11


def seeds(seed: int, stream: int, index: int, count: int) -> np.ndarray:
    """count uint32 seeds of one stream (a constant above) at one index (an iteration, an episode)."""
    return np.random.SeedSequence(seed, spawn_key=(stream, index)).generate_state(count, dtype=np.uint32)


def distinct_seeds(seed: int, count: int) -> np.ndarray:
    """count distinct uint32 episode seeds of SeedSequence(seed), in draw order.

    The first count words of the sequence unless two collide (p ~ 1e-4 for 1000 seeds): then
    later words stand in for the repeats, so "100 consecutive episodes" are 100 different ones.
    """
    drawn = np.random.SeedSequence(seed).generate_state(count + count // 64 + 8, dtype=np.uint32)
    _, first = np.unique(drawn, return_index=True)
    distinct = drawn[np.sort(first)]
    if len(distinct) < count:  # would need ~count/64 collisions; never silent all the same
        raise RuntimeError(f"SeedSequence({seed}) gave only {len(distinct)} distinct seeds")
    return distinct[:count]
