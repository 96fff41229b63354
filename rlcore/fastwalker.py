"""A faster BipedalWalker whose every float is gymnasium 1.4.0's own, bit for bit.

``FastBipedalWalker`` subclasses gymnasium's ``BipedalWalker`` and overrides only ``step`` (and
``reset``, to clear one cache, and ``_generate_terrain``, for the option below). Terrain, bodies,
contact listener, reset and rendering are gymnasium's code. Box2D's physics step and the 10 lidar
ray casts are Box2D's own calls in the same order with the same float32 arguments; what changed is
the Python around them:

* The per-motor ``np.clip(np.abs(a), 0, 1)`` and ``np.sign(a)`` on numpy scalars (about 3 us
  each) become ``min(abs(x), 1.0)`` and comparisons on ``action.tolist()``. Exact: ``tolist`` gives
  each element's exact value as a Python float; ``abs``, ``min`` with 1.0 and the sign are exact in
  any precision. The motor speed ``float(4 * np.sign(a))`` is one of +-4.0, +-6.0 or +0.0 (numpy's
  sign of -0.0 is +0.0, so is ours). The torque ``float(80 * clip)`` is a product that is exact in
  float64 (24-bit mantissa times 80 = 5 * 2**4), which Box2D stores as float32: gymnasium rounds
  it to float32 in numpy and Box2D's setter then casts an exact float32; we hand Box2D the exact
  product and its setter's cast rounds it once, to the same float32 (round to nearest both ways).
  For float64 actions both sides compute the same float64 product.
* The torque cost keeps gymnasium's numpy types: ``reward -= (0.00035 * 80) * dtype(clip)`` per
  motor in order, ``dtype`` being the action's (numpy float32 arithmetic for float32 actions, as
  in gymnasium, where ``np.clip`` returns a numpy scalar of that dtype and value). The reward's
  type is therefore also gymnasium's (``np.float32``, ``np.float64``, or the int -100 on a fall).
* The lidar: one ray-cast callback created once instead of 10 per reset. Its filter is
  gymnasium's (``fixture.filterData.categoryBits & 1``) but cached per fixture (keyed by the
  fixture's C pointer, which is what SWIG's ``__hash__`` returns) for the episode, since
  BipedalWalker never changes a fixture's filter; the cache is cleared at every reset because
  Box2D reuses freed fixtures' memory. The cast end points ``sin(1.5 * i / 10.0) * LIDAR_RANGE``
  are precomputed with the same expression. The callback no longer stores the hit point (only
  rendering reads it), and ``self.lidar`` is not updated by fast steps.
* Box2D getters and setters are called as the C functions behind pybox2d's properties, and
  constants are precomputed with gymnasium's own expressions, so every float64 intermediate is the
  same; the observation is still a list of Python floats turned into ``np.array(state, float32)``.

A training-only option, ``roughness`` (1.0: gymnasium's terrain), scales the grass's random
slope steps when reset generates the terrain (:class:`_ScaledUniform`); at 1.0 the terrain is
gymnasium's own, bit for bit.

Anything unusual takes gymnasium's own ``step``: a render mode (rendering reads ``self.lidar``), an
action that is not a plain 1-D ndarray of 4 native float32 or float64 values (reset's int64 zeros,
lists), or an action holding a NaN. Both steps read and write the same env state, so they mix.
Nothing had to be left inexact; ``tests/test_fastwalker.py`` replays 240 episodes of both classes
step by step and finds no difference in any observation, reward (value and type) or flag.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, cast

import gymnasium as gym
import numpy as np
from Box2D import _Box2D, b2
from gymnasium.envs.box2d import bipedal_walker as bw

from rlcore.envs import is_bipedal_walker

# The C functions behind pybox2d's properties: the same Box2D calls, minus the property layer.
_WORLD_STEP = _Box2D.b2World_Step
_RAY_CAST = _Box2D.b2World_RayCast
_BODY_ANGLE = _Box2D.b2Body___GetAngle
_BODY_ANGULAR_VELOCITY = _Box2D.b2Body___GetAngularVelocity
_BODY_VELOCITY = _Box2D.b2Body___GetLinearVelocity
_BODY_POSITION = _Box2D.b2Body___GetPosition
_VEC_X = _Box2D.b2Vec2_x_get
_VEC_Y = _Box2D.b2Vec2_y_get
_JOINT_ANGLE = _Box2D.b2RevoluteJoint___GetJointAngle
_JOINT_SPEED = _Box2D.b2RevoluteJoint___GetJointSpeed
_SET_MOTOR_SPEED = _Box2D.b2RevoluteJoint___SetMotorSpeed
_SET_MAX_TORQUE = _Box2D.b2RevoluteJoint___SetMaxMotorTorque
_FIXTURE_KEY = _Box2D.b2Fixture___hash__
_FIXTURE_FILTER = _Box2D.b2Fixture___GetFilterData
_FILTER_CATEGORY = _Box2D.b2Filter_categoryBits_get

# gymnasium's step arguments and constants, computed with its own expressions.
_DT, _VELOCITY_ITERATIONS, _POSITION_ITERATIONS = 1.0 / bw.FPS, 6 * 30, 2 * 30
_LIDAR_OFFSETS = tuple(
    (math.sin(1.5 * i / 10.0) * bw.LIDAR_RANGE, math.cos(1.5 * i / 10.0) * bw.LIDAR_RANGE) for i in range(10)
)
_VX_SCALE, _VY_SCALE = bw.VIEWPORT_W / bw.SCALE, bw.VIEWPORT_H / bw.SCALE
_SCROLL_OFFSET = bw.VIEWPORT_W / bw.SCALE / 5
_END_X = (bw.TERRAIN_LENGTH - bw.TERRAIN_GRASS) * bw.TERRAIN_STEP
_COST = 0.00035 * bw.MOTORS_TORQUE
_HIP, _KNEE, _TORQUE = float(bw.SPEED_HIP), float(bw.SPEED_KNEE), float(bw.MOTORS_TORQUE)
_FAST_DTYPES = (np.dtype(np.float32), np.dtype(np.float64))
_SHAPE = (4,)

ENTRY_POINT = "rlcore.fastwalker:FastBipedalWalker"


class _LidarCallback(b2.rayCastCallback):
    """gymnasium's LidarCallback with its fixture filter cached; one per env, reused by every ray."""

    def __init__(self) -> None:
        super().__init__()
        self.fraction = 1.0
        self.ground: dict[int, bool] = {}  # fixture pointer -> whether the lidar sees it

    def ReportFixture(self, fixture: Any, point: Any, normal: Any, fraction: float) -> float:
        key = _FIXTURE_KEY(fixture)
        seen = self.ground.get(key)
        if seen is None:
            seen = self.ground[key] = (_FILTER_CATEGORY(_FIXTURE_FILTER(fixture)) & 1) != 0
        if not seen:
            return -1
        self.fraction = fraction
        return fraction


def _speed(x: float, top: float) -> float:
    """float(top * np.sign(x)) for a non-NaN x (numpy's sign of -0.0 is +0.0)."""
    return top if x > 0 else -top if x < 0 else 0.0


class _ScaledUniform:
    """An env's generator whose ``uniform`` draws come out times k, every other call its own.

    While BipedalWalker generates its terrain, its one ``uniform`` draw is the grass's slope step
    (``velocity += uniform(-1, 1) / SCALE`` for each grass cell past the start pad; stumps, stairs
    and pits draw ``integers`` and ``random``), so k scales how rough the grass is and leaves the
    number and order of draws, and so everything drawn after the terrain, as they were.
    """

    def __init__(self, rng: np.random.Generator, k: float):
        self.rng, self.k = rng, k

    def uniform(self, low: float, high: float) -> float:
        return self.k * float(self.rng.uniform(low, high))

    def __getattr__(self, name: str) -> Any:
        return getattr(self.rng, name)


class FastBipedalWalker(bw.BipedalWalker):
    """gymnasium's BipedalWalker with a faster ``step`` that returns the very same floats.

    Attributes:
        roughness: training only: how rough the grass of the next reset's terrain is, times
            gymnasium's (1.0: gymnasium's terrain, bit for bit).
    """

    def __init__(self, render_mode: str | None = None, hardcore: bool = False) -> None:
        super().__init__(render_mode=render_mode, hardcore=hardcore)
        self._lidar_callback = _LidarCallback()
        self.roughness = 1.0

    def _generate_terrain(self, hardcore: bool) -> None:
        if self.roughness == 1.0:
            return super()._generate_terrain(hardcore)
        rng = self.np_random
        self._np_random = cast(Any, _ScaledUniform(rng, self.roughness))
        try:
            super()._generate_terrain(hardcore)
        finally:
            self._np_random = rng

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        # Box2D reuses the memory of the fixtures reset destroys: forget what was cached of them.
        self._lidar_callback.ground.clear()
        return super().reset(seed=seed, options=options)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, Any, bool, bool, dict]:
        if (
            type(action) is not np.ndarray
            or action.dtype not in _FAST_DTYPES
            or action.shape != _SHAPE
            or self.render_mode is not None
        ):
            return super().step(action)
        x0, x1, x2, x3 = action.tolist()
        if x0 != x0 or x1 != x1 or x2 != x2 or x3 != x3:  # NaN: leave its propagation to gymnasium
            return super().step(action)
        hull = self.hull
        assert hull is not None
        j0, j1, j2, j3 = self.joints
        c0, c1, c2, c3 = min(abs(x0), 1.0), min(abs(x1), 1.0), min(abs(x2), 1.0), min(abs(x3), 1.0)
        _SET_MOTOR_SPEED(j0, _speed(x0, _HIP))
        _SET_MAX_TORQUE(j0, _TORQUE * c0)
        _SET_MOTOR_SPEED(j1, _speed(x1, _KNEE))
        _SET_MAX_TORQUE(j1, _TORQUE * c1)
        _SET_MOTOR_SPEED(j2, _speed(x2, _HIP))
        _SET_MAX_TORQUE(j2, _TORQUE * c2)
        _SET_MOTOR_SPEED(j3, _speed(x3, _KNEE))
        _SET_MAX_TORQUE(j3, _TORQUE * c3)

        world = self.world
        _WORLD_STEP(world, _DT, _VELOCITY_ITERATIONS, _POSITION_ITERATIONS)

        pos = _BODY_POSITION(hull)
        px, py = _VEC_X(pos), _VEC_Y(pos)
        vel = _BODY_VELOCITY(hull)
        legs = self.legs
        angle = _BODY_ANGLE(hull)
        state = [
            angle,
            2.0 * _BODY_ANGULAR_VELOCITY(hull) / bw.FPS,
            0.3 * _VEC_X(vel) * _VX_SCALE / bw.FPS,
            0.3 * _VEC_Y(vel) * _VY_SCALE / bw.FPS,
            _JOINT_ANGLE(j0),
            _JOINT_SPEED(j0) / bw.SPEED_HIP,
            _JOINT_ANGLE(j1) + 1.0,
            _JOINT_SPEED(j1) / bw.SPEED_KNEE,
            1.0 if legs[1].ground_contact else 0.0,
            _JOINT_ANGLE(j2),
            _JOINT_SPEED(j2) / bw.SPEED_HIP,
            _JOINT_ANGLE(j3) + 1.0,
            _JOINT_SPEED(j3) / bw.SPEED_KNEE,
            1.0 if legs[3].ground_contact else 0.0,
        ]
        # The hull's position passed as a tuple is converted to the very same float32 b2Vec2.
        callback, p1, append = self._lidar_callback, (px, py), state.append
        for dx, dy in _LIDAR_OFFSETS:
            callback.fraction = 1.0
            _RAY_CAST(world, callback, p1, (px + dx, py - dy))
            append(callback.fraction)

        self.scroll = px - _SCROLL_OFFSET
        shaping = 130 * px / bw.SCALE
        shaping -= 5.0 * abs(angle)
        reward: Any = 0
        if self.prev_shaping is not None:
            reward = shaping - self.prev_shaping
        self.prev_shaping = shaping
        # Same numpy scalar arithmetic as gymnasium's `0.00035 * MOTORS_TORQUE * np.clip(...)`.
        scalar = action.dtype.type
        reward -= _COST * scalar(c0)
        reward -= _COST * scalar(c1)
        reward -= _COST * scalar(c2)
        reward -= _COST * scalar(c3)

        terminated = False
        if self.game_over or px < 0:
            reward = -100
            terminated = True
        if px > _END_X:
            terminated = True
        return np.array(state, dtype=np.float32), reward, terminated, False, {}


def make_fast_walker(env_id: str, render_mode: str | None = None) -> gym.Env:
    """``gym.make(env_id, render_mode=...)`` with a FastBipedalWalker inside.

    The env's registered spec is reused with only its entry point replaced, so the id, kwargs
    (``hardcore=True`` for the hardcore id), ``max_episode_steps`` (1600 / 2000) and the wrappers
    ``gym.make`` applies (PassiveEnvChecker, OrderEnforcing, TimeLimit) are the registered ones.

    Args:
        env_id: "BipedalWalker-v3" or "BipedalWalkerHardcore-v3" (any id registered with
            gymnasium's BipedalWalker as entry point).
        render_mode: passed to the env, as gym.make does.

    Returns:
        The wrapped env; ``env.unwrapped`` is a FastBipedalWalker.

    Raises:
        ValueError: if env_id is not a gymnasium BipedalWalker.
    """
    spec = gym.spec(env_id)
    if not is_bipedal_walker(env_id):
        raise ValueError(f"{env_id!r} is not gymnasium's BipedalWalker (entry point {spec.entry_point!r})")
    return gym.make(dataclasses.replace(spec, entry_point=ENTRY_POINT), render_mode=render_mode)
