"""``python -m ars_dist.run``: train ARS on an embedded local Ray, or as a job on a Ray cluster.

Every flag and config value is checked before anything is written or Ray is started; bad input
exits with status 2 and one line on stderr naming what is wrong.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from ars_dist import checkpoint
from ars_dist.checkpoint import TrainState
from ars_dist.config import ARSConfig, bundled_names, from_mapping, load_config
from ars_dist.coordinator import TrainingError
from ars_dist.policy import theta_shape
from ars_dist.training import RunResult, fork_state, new_run_dir, train_in
from rlcore.cli import OneLineParser, fail, key_help, positive_int
from rlcore.config import ConfigError
from rlcore.envs import describe_env

FITNESS_WORDS = {
    "ranks": "as centered ranks",
    "winsorized": "winsorized at {k:g} robust stds below the median",
}

log = logging.getLogger("ars_dist")


def parser() -> argparse.ArgumentParser:
    p = OneLineParser(
        prog="python -m ars_dist.run",
        description=__doc__.splitlines()[0],
        epilog="config keys (a YAML file sets any of them; docs/configs.md):\n" + key_help(ARSConfig),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "--config",
        metavar="NAME|PATH",
        help=f"bundled config ({', '.join(bundled_names())}) or a YAML file; default: default",
    )
    p.add_argument(
        "--workers", type=positive_int, default=2, metavar="N", help="rollout worker actors (default 2)"
    )
    p.add_argument(
        "--iterations",
        type=positive_int,
        metavar="N",
        help="the run's total iterations (overrides the config)",
    )
    p.add_argument(
        "--max-env-steps",
        type=positive_int,
        metavar="S",
        help="the run's env-step budget (overrides the config)",
    )
    p.add_argument("--seed", type=int, metavar="S", help="master seed (overrides the config)")
    p.add_argument(
        "--init",
        metavar="CHECKPOINT",
        help="start a new run from a checkpoint's theta and statistics (.npz, run dir or "
        "'pretrained[:NAME]'); 'zero': the zero policy, even where the config names a checkpoint",
    )
    p.add_argument(
        "--out", type=Path, metavar="DIR", help="run directory (default runs/{env}__ars__{seed}__{time})"
    )
    p.add_argument(
        "--resume", type=Path, metavar="RUN_DIR", help="continue the run in RUN_DIR from its checkpoint"
    )
    p.add_argument(
        "--fork",
        type=Path,
        metavar="CHECKPOINT",
        help="continue a run's checkpoint (a phaseK.npz: the state at which phase K began) under "
        "--config, which must agree with the run until then; a new run in --out",
    )
    p.add_argument(
        "--address",
        metavar="ADDR",
        help="join a Ray cluster (auto, host:port, ray://...); default: embedded local Ray",
    )
    p.add_argument(
        "--startup-timeout",
        type=positive_int,
        default=120,
        metavar="S",
        help="seconds to wait for the cluster to start all workers before failing (default 120)",
    )
    p.add_argument(
        "--task-timeout",
        type=positive_int,
        default=300,
        metavar="S",
        help="seconds a rollout task may run before its worker counts as hung and is replaced (default 300)",
    )
    p.add_argument(
        "--max-worker-failures",
        type=positive_int,
        default=20,
        metavar="N",
        help="worker deaths and timeouts survived before the run stops with its last checkpoint (default 20)",
    )
    p.add_argument("--no-progress", action="store_true", help="log one line per evaluation instead of a bar")
    return p


def prepare(args: argparse.Namespace) -> tuple[ARSConfig, TrainState | None, Path]:
    """Resolves config, starting state and run dir from the flags; writes nothing but the run dir."""
    if args.resume is not None:
        if args.config or args.seed is not None or args.out or args.init or args.fork:
            raise ConfigError(
                "--resume continues a run with its own config: "
                "drop --config, --seed, --init, --out and --fork"
            )
        state, cfg = checkpoint.load(args.resume / "checkpoint.npz")
        if args.iterations is not None and args.iterations < state.iteration:
            raise ConfigError(
                f"--iterations: {args.iterations} is below the {state.iteration} the run has already done"
            )
        budget = {"iterations": args.iterations, "max_env_steps": args.max_env_steps}
        cfg = from_mapping({k: v for k, v in budget.items() if v is not None}, base=cfg, source="flags")
        return cfg, state, args.resume
    if args.fork is not None:
        if args.seed is not None or args.init:
            raise ConfigError("--fork continues its run with the run's seed and init: drop --seed and --init")
        state, run_cfg = checkpoint.load(args.fork)
        budget = {"iterations": args.iterations, "max_env_steps": args.max_env_steps}
        flags = {**budget, "seed": run_cfg.seed, "init": run_cfg.init}
        cfg = load_config(args.config, flags)
        return cfg, fork_state(args.fork, state, run_cfg, cfg), new_run_dir(cfg, args.out)
    zero = args.init == "zero"
    init = None if zero else args.init and str(checkpoint.resolve(args.init).resolve())  # an absolute file
    flags = {
        "iterations": args.iterations,
        "max_env_steps": args.max_env_steps,
        "seed": args.seed,
        "init": init,
    }
    cfg = load_config(args.config, flags)
    if zero:  # the flags' None means "the config's"; zero means none at all
        cfg = from_mapping({"init": None}, base=cfg, source="flags")
    return cfg, None, new_run_dir(cfg, args.out)


class _TqdmHandler(logging.Handler):
    def emit(self, record: logging.LogRecord) -> None:
        from tqdm import tqdm

        tqdm.write(f"{record.levelname.lower()}: {self.format(record)}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    handler = _TqdmHandler()
    logging.basicConfig(level=logging.INFO, handlers=[handler], format="%(message)s")
    try:
        cfg, state, run_dir = prepare(args)
    except ConfigError as exc:
        return fail(str(exc))
    info = describe_env(cfg.env_id)
    if state is not None and state.theta.shape != theta_shape(cfg, info.n_act, info.n_obs):
        return fail(
            f"--resume: checkpoint theta {state.theta.shape} does not fit {cfg.env_id}, "
            f"which needs {theta_shape(cfg, info.n_act, info.n_obs)}"
        )

    from ars_dist.pool import WorkerPool
    from rlcore.pool import PoolError, ray_pool

    options = {"ready_timeout": args.startup_timeout, "max_failures": args.max_worker_failures}
    options |= {"task_timeout": args.task_timeout, "directions_per_task": cfg.directions_per_task}
    try:
        with ray_pool(args.address, args.workers, cfg.env_id, WorkerPool, **options) as (pool, where):
            log.info(
                "run dir %s; %d workers on %s; training reward shaping: %s%s%s",
                run_dir,
                args.workers,
                where,
                _shaping(cfg),
                "; policy held symmetric under the env's leg swap (mirror)" if cfg.mirror else "",
                "; the update weighs the returns "
                + FITNESS_WORDS[cfg.fitness].format(k=cfg.winsor_k)
                + " (fitness)"
                if cfg.fitness != "returns"
                else "",
            )
            with _progress(cfg, state, args.no_progress) as on_iteration:
                result = train_in(run_dir, cfg, pool, state, on_iteration, args.fork)
    except ConfigError as exc:
        return fail(str(exc))
    except (TrainingError, PoolError) as exc:
        last = run_dir / "checkpoint.npz"
        return fail(f"{exc} (last good checkpoint: {last})" if last.is_file() else str(exc))
    except KeyboardInterrupt:
        print(f"\ninterrupted; continue with: python -m ars_dist.run --resume {run_dir}", file=sys.stderr)
        return 130
    print(summary_line(result, run_dir))
    return 0


def _shaping(cfg: ARSConfig) -> str:
    noise = f", action_noise={cfg.action_noise}" if cfg.action_noise else ""
    noise += f", terrain_roughness={cfg.terrain_roughness}" if cfg.terrain_roughness != 1 else ""
    if not cfg.shaped:
        return "none" + noise
    return (
        f"fall_penalty={cfg.fall_penalty}, reward_clip={cfg.reward_clip}, reward_shift={cfg.reward_shift}, "
        f"action_cost={cfg.action_cost}, hull_angle_cost={cfg.hull_angle_cost}{noise}"
    )


def summary_line(result: RunResult, run_dir: Path) -> str:
    """One line on how a run ended and what its answer scores."""
    check = result.check
    return (
        f"{'solved' if result.solved else 'not solved'} after {result.iteration} iterations, "
        f"{result.env_steps} env steps, {result.wall_seconds:.0f} s; best evaluation {result.best_eval:.1f}; "
        f"{run_dir / result.answer} over {len(check.episodes)} episodes: mean {check.mean:.1f}, "
        f"falls {100 * check.fall_fraction:.3g}%"  # 1 of a solved run's 200 episodes: 0.5%
    )


class _progress:
    """A tqdm bar (iteration, best/last evaluation, mean training reward, env steps/s) or log lines."""

    def __init__(self, cfg: ARSConfig, state: TrainState | None, plain: bool):
        self.cfg, self.plain = cfg, plain
        self.bar = None
        self.done = state.iteration if state else 0
        self.best = state.best_eval if state else float("-inf")

    def __enter__(self):
        if not self.plain:
            from tqdm import tqdm

            self.bar = tqdm(total=self.cfg.iterations, initial=self.done, desc="ARS", unit="it")
        return self.update

    def update(self, row: dict) -> None:
        last = row.get("eval/reward_mean")
        if last is not None:
            self.best = max(self.best, last)
        text = {
            "best": f"{self.best:.1f}",
            "eval": "-" if last is None else f"{last:.1f}",
            "train": f"{row['train/reward_mean']:.1f}",
            "max": f"{row['train/reward_max']:.1f}",
            "steps/s": f"{row['time/steps_per_second']:.0f}",
        }
        if self.bar is not None:
            self.bar.set_postfix(text, refresh=False)
            self.bar.update(1)
        elif last is not None:
            log.info("iteration %d: %s", row["iteration"], ", ".join(f"{k} {v}" for k, v in text.items()))

    def __exit__(self, *exc: object) -> None:
        if self.bar is not None:
            self.bar.close()


if __name__ == "__main__":
    sys.exit(main())
