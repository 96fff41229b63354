"""A video of one episode of any policy, rendered headless."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from rlcore.envs import Policy, fresh_reset, make_env


def _follow(env: Any) -> None:
    """Points a MuJoCo env's free camera at its first body (the torso), so a runner stays in view.

    Gymnasium renders MuJoCo's v5 tasks through a free camera whose `trackbodyid` has no effect,
    so HalfCheetah runs out of the frame within a few seconds. Box2D envs are left as they are.
    """
    inner = env.unwrapped
    viewer = getattr(getattr(inner, "mujoco_renderer", None), "viewer", None)
    if viewer is not None:
        viewer.cam.lookat[:] = inner.data.xpos[1]


def record_video(policy: Policy, env_id: str, seed: int, path: Path) -> tuple[float, int]:
    """Renders one episode headless to path (.gif or .mp4) through the wrapped gymnasium env."""
    import imageio.v2 as imageio

    env = make_env(env_id, render_mode="rgb_array")
    obs = fresh_reset(env, seed)
    policy.reset(seed)
    frames: list[Any] = [env.render()]
    total, steps, done = 0.0, 0, False
    while not done:
        obs, reward, terminated, truncated, _ = env.step(policy.act(obs))
        total += float(reward)
        steps += 1
        done = terminated or truncated
        _follow(env)
        frames.append(env.render())
    env.close()
    fps = env.metadata.get("render_fps", 50)
    if path.suffix.lower() == ".gif":
        # ~17 frames per second of the env's time at half size (BipedalWalker's 50 fps: every 3rd
        # frame; Hopper's 125: every 8th) keeps a 1600-step walk to a few MB.
        every = max(1, round(3 * fps / 50))
        small: list[Any] = [np.asarray(f)[::2, ::2] for f in frames[::every]]
        imageio.mimsave(path, small, duration=1000 * every / fps, loop=0)
    else:
        imageio.mimsave(path, frames, fps=fps, macro_block_size=1)
    return total, steps
