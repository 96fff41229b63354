"""The Python API: train, evaluate and use ARS policies without the command line.

Each call is what the matching CLI does (``python -m ars_dist.run``, ``python -m ars_dist.evaluate``),
the same run dirs and the same numbers, on an embedded local Ray (or a cluster at ``address``,
or a Ray this process has already started).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ars_dist import checkpoint
from ars_dist.config import ARSConfig, from_mapping, load_config
from ars_dist.policy import LinearPolicy
from ars_dist.training import RunResult, new_run_dir, train_in
from rlcore.evaluation import EvalSummary, evaluate_policy
from rlcore.seeds import distinct_seeds


def load_policy(source: str | Path = "pretrained") -> LinearPolicy:
    """The policy of a checkpoint (.npz), of a run dir (its answer) or a shipped one.

    ``"pretrained"`` is the walker the default trains on seed 1; ``"pretrained:NAME"`` another
    policy in ``ars_dist/pretrained/`` (``NAME.npz``).

    ``policy.act(obs)`` maps an observation of the env to an action within its bounds, so it
    drops into a plain gymnasium loop; it is deterministic, and ``policy.reset(seed)`` is a no-op.

    Raises:
        rlcore.config.ConfigError: the source is missing, corrupt or does not fit its env.
    """
    policy, _, _ = checkpoint.load_policy(checkpoint.resolve(source))
    return policy


def _config(config: str | Path | ARSConfig | Mapping[str, Any], overrides: dict[str, Any]) -> ARSConfig:
    if isinstance(config, ARSConfig):
        return from_mapping(overrides, base=config, source="arguments") if overrides else config
    if isinstance(config, Mapping):
        return from_mapping({**config, **overrides}, source="arguments")
    return load_config(str(config), overrides)


def train(
    config: str | Path | ARSConfig | Mapping[str, Any] = "default",
    *,
    workers: int = 2,
    seed: int | None = None,
    iterations: int | None = None,
    out: str | Path | None = None,
    address: str | None = None,
) -> RunResult:
    """Trains a new run: a bundled config's name, a YAML path, an ARSConfig or a mapping of keys.

    Args:
        workers: rollout worker actors (one CPU each).
        seed, iterations: override the config's.
        out: the new run dir (default ``runs/{env}__ars__{seed}__{time}``); refused if it holds a run.
        address: a Ray cluster to join (default: the Ray this process runs, else an embedded one).

    Returns:
        How the run ended: ``solved``, the counters, ``answer`` (the file in out that holds the
        policy to use; ``load_policy(out)`` loads it) and the 100-episode ``check`` of that answer.
    """
    from ars_dist.pool import WorkerPool
    from rlcore.pool import ray_pool

    overrides = {k: v for k, v in {"seed": seed, "iterations": iterations}.items() if v is not None}
    cfg = _config(config, overrides)
    run_dir = new_run_dir(cfg, Path(out) if out else None, hint="choose another out")
    with ray_pool(address, workers, cfg.env_id, WorkerPool, directions_per_task=cfg.directions_per_task) as (
        pool,
        _,
    ):
        return train_in(run_dir, cfg, pool)


def evaluate(
    source: str | Path = "pretrained",
    *,
    episodes: int = 100,
    workers: int = 2,
    seed: int = 0,
    address: str | None = None,
    env_id: str | None = None,
) -> EvalSummary:
    """Scores a policy (see :func:`load_policy`) over distinct episode seeds on the unmodified reward.

    The same episodes as ``python -m ars_dist.evaluate SOURCE --episodes N --seed S``; the
    summary has ``mean``, ``std``, ``fall_fraction``, every episode and gymnasium's ``solved``.
    ``env_id`` scores it on another env of the same sizes (default: the one it was trained on).
    """
    from rlcore.pool import ray_pool

    policy, env_id, threshold = checkpoint.load_policy(checkpoint.resolve(source), env_id)
    with ray_pool(address, workers, env_id) as (pool, _):
        return evaluate_policy(pool, policy, distinct_seeds(seed, episodes), threshold)
