"""Atomic, versioned checkpoints made of arrays only: ``np.load(path, allow_pickle=False)`` reads them.

Arrays: ``theta`` (n_act, n_obs); ``obs_mean``, ``obs_std`` (n_obs,) such that
``action = clip(theta @ ((s - obs_mean) / obs_std), -1, 1)`` (with ``policy_bias``, theta is
(n_act, n_obs + 1) and its last column is added before the clip); the normalizer's ``obs_count``
and ``obs_m2``; the counters ``iteration``, ``env_steps``, ``wall_seconds``, ``best_eval``;
``phase_starts`` (the iteration each training phase begun so far began at), ``restarts`` and
``restarted_at`` (how often the run restarted, and at how many env steps last),
``replay_seeds`` (the env seeds the next iteration replays, see ``replay_falls``), ``velocity``
(the averaged step of ``momentum``), ``origin`` (the iteration a ``from_answer`` phase began
a new run at), ``config``
(the run's config as JSON) and ``format_version``. Random state needs no saving:
every seed is a pure function of (config seed, iteration), see :mod:`ars_dist.directions`.
"""

from __future__ import annotations

import io
import zipfile
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from ars_dist.config import ARSConfig, from_json
from ars_dist.normalizer import RunningStat
from ars_dist.policy import LinearPolicy, linear_policy, normalization, theta_shape
from rlcore.envs import describe_env, reward_threshold
from rlcore.files import CheckpointError, atomic_write_bytes, stored_config

# 2 added phase_starts, restarts and restarted_at (the last two default to 0 when absent);
# version 1 files (fixed-iteration phases only, never restarted) still load. replay_seeds came
# later within version 2: a file without it replays nothing; so did velocity (absent: zeros)
# and origin (absent: 0).
FORMAT_VERSION = 2
SUPPORTED = (1, 2)
_KEYS_2 = ("phase_starts", "restarts", "restarted_at", "replay_seeds", "velocity", "origin")
_KEYS = (
    "format_version theta obs_mean obs_std obs_count obs_m2 iteration env_steps wall_seconds best_eval config"
).split()


PRETRAINED = "pretrained"
# The walker that shipped before the default trained one: its long, steady episodes are what
# the throughput benchmarks and the fast step's tests measure with (docs/reproducing.md).
LAST_MILE = "BipedalWalker-v3_last_mile"
# A run dir's files, in the order that names its answer: the policy that passed the full
# check, else the best cheap evaluation, else the latest state.
ANSWERS = ("solved.npz", "best.npz", "checkpoint.npz")


@dataclass
class TrainState:
    """Everything an iteration depends on, plus the run's counters.

    Attributes:
        theta: (n_act, n_obs) float64 policy weights.
        obs: running observation statistics (frozen during an iteration).
        iteration: iterations completed.
        env_steps: training env steps so far (evaluation excluded).
        wall_seconds: training wall-clock so far, summed over resumes.
        best_eval: best cheap-evaluation mean so far (-inf: none yet).
        phase_starts: the iteration at which each training phase begun so far began.
        restarts: how often the run has restarted from its start (see ``restart_env_steps``).
        restarted_at: env_steps at the last restart (0: never restarted).
        replay_seeds: env seeds of the last iteration's directions that fell (``replay_falls``).
        velocity: (n_act, n_obs) the last averaged step (``momentum``); None: zeros.
        origin: the iteration at which a ``from_answer`` phase began a new run from the answer so
            far (0: none has); seeds, evaluations and their schedule count iterations from it.
    """

    theta: np.ndarray
    obs: RunningStat
    iteration: int = 0
    env_steps: int = 0
    wall_seconds: float = 0.0
    best_eval: float = float("-inf")
    phase_starts: tuple[int, ...] = ()
    restarts: int = 0
    restarted_at: int = 0
    replay_seeds: tuple[int, ...] = ()
    velocity: np.ndarray = None  # type: ignore[assignment]  # set to zeros by __post_init__
    origin: int = 0

    def __post_init__(self) -> None:
        if self.velocity is None:
            self.velocity = np.zeros_like(self.theta)

    @classmethod
    def initial(cls, n_act: int, n_obs: int) -> TrainState:
        return cls(np.zeros((n_act, n_obs)), RunningStat.empty(n_obs))


def pretrained_path(name: str = "BipedalWalker-v3") -> Path:
    """A policy that ships in the package: ``ars_dist/pretrained/{name}.npz``."""
    return Path(str(resources.files("ars_dist") / PRETRAINED / f"{name}.npz"))


def shipped() -> list[str]:
    """The names of the policies that ship in the package."""
    return sorted(p.stem for p in pretrained_path().parent.glob("*.npz"))


def resolve(source: str | Path) -> Path:
    """The checkpoint file a source names: a .npz, a run dir (its answer, see ANSWERS),
    'pretrained' (the walker the default trains) or 'pretrained:NAME' (another shipped policy)."""
    text = str(source)
    if text == PRETRAINED:
        return pretrained_path()
    if text.startswith(PRETRAINED + ":"):
        name = text.removeprefix(PRETRAINED + ":")
        if name not in shipped():
            raise CheckpointError(f"{text}: no such shipped policy (shipped: {', '.join(shipped())})")
        return pretrained_path(name)
    path = Path(source)
    if path.is_dir():
        for name in ANSWERS:
            if (path / name).is_file():
                return path / name
        raise CheckpointError(f"{path}: run dir holds no checkpoint ({', '.join(ANSWERS)})")
    return path


def save(path: Path, state: TrainState, cfg: ARSConfig) -> None:
    """Atomically writes state and cfg to path (a ``.npz``)."""
    buffer = io.BytesIO()
    np.savez(
        buffer,
        format_version=np.int64(FORMAT_VERSION),
        theta=state.theta,
        obs_mean=state.obs.mean,
        obs_std=normalization(cfg, state.obs)[1],
        obs_count=np.int64(state.obs.count),
        obs_m2=state.obs.m2,
        iteration=np.int64(state.iteration),
        env_steps=np.int64(state.env_steps),
        wall_seconds=np.float64(state.wall_seconds),
        best_eval=np.float64(state.best_eval),
        phase_starts=np.array(state.phase_starts, dtype=np.int64),
        restarts=np.int64(state.restarts),
        restarted_at=np.int64(state.restarted_at),
        replay_seeds=np.array(state.replay_seeds, dtype=np.int64),
        velocity=state.velocity,
        origin=np.int64(state.origin),
        config=np.array(cfg.to_json()),
    )
    atomic_write_bytes(Path(path), buffer.getvalue())


def load(path: Path) -> tuple[TrainState, ARSConfig]:
    """Reads a checkpoint written by :func:`save`, refusing anything else with a one-line error."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint file")
    try:
        with np.load(path, allow_pickle=False) as data:
            missing = [k for k in _KEYS if k not in data.files]
            if missing:
                raise CheckpointError(f"{path}: not an ars_dist checkpoint (missing {', '.join(missing)})")
            arrays = {k: data[k] for k in _KEYS}
            later = {k: data[k] for k in _KEYS_2 if k in data.files}
    except CheckpointError:
        raise
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise CheckpointError(f"{path}: corrupt or truncated checkpoint ({exc.__class__.__name__})") from None
    version = int(arrays["format_version"])
    cfg = stored_config(path, version, SUPPORTED, str(arrays["config"]), from_json)
    if version >= 2 and "phase_starts" not in later:
        raise CheckpointError(f"{path}: not an ars_dist checkpoint (missing phase_starts)")
    theta = arrays["theta"].astype(np.float64)
    n_obs = theta.shape[-1] - int(cfg.policy_bias) if theta.ndim == 2 else -1
    for key in ("obs_mean", "obs_std", "obs_m2"):
        if arrays[key].shape != (n_obs,):
            raise CheckpointError(f"{path}: {key} has shape {arrays[key].shape}, theta {theta.shape}")
    velocity = later.get("velocity", np.zeros_like(theta)).astype(np.float64)
    if velocity.shape != theta.shape:
        raise CheckpointError(f"{path}: velocity has shape {velocity.shape}, theta {theta.shape}")
    if not all(
        np.isfinite(a).all()
        for a in (theta, velocity, *(arrays[k] for k in ("obs_mean", "obs_std", "obs_m2")))
    ):
        raise CheckpointError(f"{path}: holds non-finite values")
    obs = RunningStat(int(arrays["obs_count"]), arrays["obs_mean"].astype(np.float64), arrays["obs_m2"])
    iteration = int(arrays["iteration"])
    origin = int(later.get("origin", 0))
    if not 0 <= origin <= iteration:
        raise CheckpointError(f"{path}: origin {origin} is not in [0, iteration={iteration}]")
    starts = later.get("phase_starts")
    if starts is None:  # format 1: only fixed-iteration phases existed
        phase_starts = cfg.scheduled_starts(iteration)
    elif starts.ndim != 1 or len(starts) > len(cfg.phases) or list(starts) != sorted(starts):
        raise CheckpointError(f"{path}: phase_starts {starts.tolist()} do not fit the stored config's phases")
    else:
        phase_starts = tuple(int(s) for s in starts)
    state = TrainState(
        theta,
        obs,
        iteration,
        int(arrays["env_steps"]),
        float(arrays["wall_seconds"]),
        float(arrays["best_eval"]),
        phase_starts,
        int(later.get("restarts", 0)),
        int(later.get("restarted_at", 0)),
        tuple(int(s) for s in later.get("replay_seeds", ())),
        velocity,
        origin,
    )
    return state, cfg


def initial_state(cfg: ARSConfig, n_act: int, n_obs: int) -> TrainState:
    """Iteration 0 of a new run: the zero policy, or the theta and statistics of cfg.init."""
    shape = theta_shape(cfg, n_act, n_obs)
    if cfg.init is None:
        return TrainState(np.zeros(shape), RunningStat.empty(n_obs))
    path = resolve(cfg.init)
    source, _ = load(path)
    if source.theta.shape != shape:
        raise CheckpointError(
            f"init: {path} holds theta {source.theta.shape}; {cfg.env_id} needs {shape}"
            + _bias_hint(source.theta.shape, shape)
        )
    return TrainState(source.theta.copy(), source.obs)


def _bias_hint(found: tuple[int, ...], needed: tuple[int, int]) -> str:
    """What to set when two thetas differ by the bias column alone (``policy_bias``)."""
    if found == (needed[0], needed[1] + 1):
        return " (its last column is a bias: set policy_bias: true)"
    if found == (needed[0], needed[1] - 1):
        return " (it has no bias column: set policy_bias: false)"
    return ""


def load_policy(path: Path, env_id: str | None = None) -> tuple[LinearPolicy, str, float]:
    """The policy of a checkpoint, the env id it runs on and the mean that counts as solved there.

    env_id: another env with the same observation and action sizes (BipedalWalkerHardcore-v3
    for a walker of the normal course; its threshold is then gymnasium's for that env); default:
    the env the checkpoint was trained on, with the run's solve_threshold.
    """
    state, cfg = load(path)
    target = env_id or cfg.env_id
    info = describe_env(target)
    shape = theta_shape(cfg, info.n_act, info.n_obs)
    if state.theta.shape != shape:
        raise CheckpointError(f"{path}: theta {state.theta.shape} does not fit {target}: {shape}")
    threshold = cfg.threshold if target == cfg.env_id else reward_threshold(target)
    return linear_policy(cfg, state.theta, state.obs, info.low, info.high), target, threshold
