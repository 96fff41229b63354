"""A training run in a run dir: the loop around the Trainer, evaluations, checks, the answer.

``train_in`` is what ``python -m ars_dist.run``, a sweep trial and ``ars_dist.train`` each run:
iterate, evaluate every ``eval_every`` iterations, start phases, restart when due, checkpoint
every iteration, and at the end check the run's answer and write ``result.json``.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import math
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ars_dist import checkpoint
from ars_dist.checkpoint import TrainState
from ars_dist.config import ARSConfig
from ars_dist.coordinator import COLUMNS, Pool, Trainer
from rlcore.cli import check_new_run_dir
from rlcore.config import ConfigError, dump_yaml
from rlcore.envs import describe_env
from rlcore.evaluation import EvalSummary
from rlcore.files import atomic_write_bytes
from rlcore.metrics import MetricsLog, read_metrics
from rlcore.seeds import CONFIRM, EVAL, FINAL, SOLVE

log = logging.getLogger("ars_dist")


# The files that mean a run dir is in use.
RUN_FILES = ("checkpoint.npz", "metrics.csv", "config.yaml")


def new_run_dir(cfg: ARSConfig, out: Path | None, hint: str = "") -> Path:
    """The dir of a new run of cfg (default ``runs/{env}__ars__{seed}__{time}``), checked before use.

    Raises:
        ConfigError: the env or cfg.init is unusable, or out holds a run or cannot be written.
    """
    run_dir = out or Path("runs") / f"{cfg.env_id}__ars__{cfg.seed}__{time.strftime('%Y%m%d-%H%M%S')}"
    info = describe_env(cfg.env_id)  # refuses unknown or discrete-action envs before anything is written
    checkpoint.initial_state(cfg, info.n_act, info.n_obs)  # refuses a bad init likewise
    check_new_run_dir(run_dir, RUN_FILES, hint=hint)
    return run_dir


def train_in(
    run_dir: Path,
    cfg: ARSConfig,
    pool: Pool,
    state: TrainState | None = None,
    on_iteration: Callable[[dict[str, Any]], None] | None = None,
    fork: Path | None = None,
) -> RunResult:
    """Trains cfg in run_dir on pool: a new run (state None: from cfg.init or zero) or a resumed one.

    A new run creates run_dir and writes ``config.yaml``; a resumed run that had passed its
    full check stays solved (with ``stop_when_solved`` it trains no further). A fork (state from
    :func:`fork_state`, fork the checkpoint it came from) also writes the run's metrics rows up
    to the fork, ``fork.json`` (where it came from), the run's ``best.npz`` when it is from
    before the fork (the answer a from_answer phase begins from; the fork's first evaluation
    replaces it) and its first checkpoint.
    """
    info = describe_env(cfg.env_id)
    if state is None or fork is not None:
        run_dir.mkdir(parents=True, exist_ok=True)
        dump_yaml(cfg, run_dir / "config.yaml")
    if state is None:
        state = checkpoint.initial_state(cfg, info.n_act, info.n_obs)
    elif fork is not None:
        if (fork.parent / "metrics.csv").is_file():  # MetricsLog keeps the rows up to the fork
            shutil.copyfile(fork.parent / "metrics.csv", run_dir / "metrics.csv")
        record = {"source": str(fork.resolve()), "iteration": state.iteration, "env_steps": state.env_steps}
        atomic_write_bytes(run_dir / "fork.json", json.dumps(record, indent=1).encode())
        best = fork.parent / "best.npz"  # the run's answer as of the fork, if it is from before it
        if best.is_file() and checkpoint.load(best)[0].iteration <= state.iteration:
            shutil.copyfile(best, run_dir / "best.npz")
        checkpoint.save(run_dir / "checkpoint.npz", state, cfg)
    trainer = Trainer(cfg, pool, state, info.low, info.high)
    trainer.solved = (run_dir / "solved.npz").is_file()
    metrics = MetricsLog(run_dir, COLUMNS, upto=state.iteration, tensorboard=cfg.tensorboard)
    try:
        return train(trainer, run_dir, metrics, on_iteration)
    finally:
        metrics.close()


def train(
    trainer: Trainer,
    run_dir: Path,
    metrics: MetricsLog,
    on_iteration: Callable[[dict[str, Any]], None] | None = None,
) -> RunResult:
    """Iterates until the budget is spent or the full check passes; then checks the run's answer.

    Writes metrics and ``checkpoint.npz`` (the latest state) every iteration, ``best.npz``
    (the best cheap evaluation so far, and the policy that passed the full check when one
    does), ``solved.npz`` and at the end ``result.json`` (see :func:`finish`).
    """
    cfg = trainer.cfg
    _begin_phases(trainer, run_dir)  # a run resumed or forked where a phase is due begins it first
    _save_phase_starts(trainer.state, run_dir, cfg)
    while not trainer.finished():
        started = time.perf_counter()
        row = trainer.iterate()
        i = trainer.state.iteration - trainer.state.origin
        if cfg.eval_every and (i % cfg.eval_every == 0 or trainer.budget_spent()):
            _evaluate_into(trainer, row, run_dir)
        trainer.restart_if_due()
        _begin_phases(trainer, run_dir)
        trainer.state.wall_seconds += time.perf_counter() - started
        row["wall_seconds"] = trainer.state.wall_seconds
        # The row first: a stop between the two leaves a row after the checkpoint, which resume
        # drops and writes again; the other order could leave a checkpoint without its row.
        metrics.write(row)
        _save_phase_starts(trainer.state, run_dir, cfg)
        checkpoint.save(run_dir / "checkpoint.npz", trainer.state, cfg)
        if on_iteration is not None:
            on_iteration(row)
    return finish(trainer, run_dir)


def _begin_phases(trainer: Trainer, run_dir: Path) -> None:
    """Begins the phases due before the next iteration (as it would), a from_answer one from the
    run's answer so far (solved.npz, else best.npz; the latest state before any), so the
    checkpoint saved next holds the state the phase begins from."""

    def answer() -> TrainState | None:
        files = [run_dir / name for name in checkpoint.ANSWERS[:2] if (run_dir / name).is_file()]
        return checkpoint.load(files[0])[0] if files else None

    trainer.begin_phases()
    trainer.start_from_answer(answer)


def _save_phase_starts(state: TrainState, run_dir: Path, cfg: ARSConfig) -> None:
    """``phaseK.npz``: the state at which phase K (from 1) began, for each phase just begun (no
    iteration has run under it yet; a from_answer phase's once it has started from the answer),
    the latest attempt's after a restart: what ``--fork`` continues under a config that changes
    phase K or later (see :func:`fork_state`). Written before the checkpoint, so a resumed
    iteration writes it again."""
    for k, start in enumerate(state.phase_starts):
        if start == state.iteration:
            checkpoint.save(run_dir / f"phase{k + 1}.npz", state, cfg)


def fork_state(source: Path, state: TrainState, run_cfg: ARSConfig, cfg: ARSConfig) -> TrainState:
    """The state a fork of checkpoint source (state, saved by a run of run_cfg) under cfg starts from.

    A fork continues the run's state, seeds and counters under another config, which must agree
    with run_cfg on everything that acted before (:meth:`ARSConfig.fork_conflict`): the fork then
    trains, checks and stops exactly as cfg run from zero would (tests/test_schedule.py). Only its
    best.npz starts afresh (the best cheap evaluation since the fork).

    Raises:
        ConfigError: cfg disagrees with the run, or the run was solved by the checkpoint.
    """
    conflict = run_cfg.fork_conflict(
        cfg, state.phase_starts, state.iteration, _best_eval_so_far(source, state)
    )
    if conflict is not None:
        raise ConfigError(
            f"--fork: {conflict}; a fork must agree with its run until iteration {state.iteration}"
        )
    solved = source.parent / "solved.npz"
    if solved.is_file() and checkpoint.load(solved)[0].iteration <= state.iteration:
        raise ConfigError(
            f"--fork: {solved} shows the run solved by iteration {state.iteration}, where it forks"
        )
    return dataclasses.replace(state, best_eval=float("-inf"))


def _best_eval_so_far(source: Path, state: TrainState) -> float:
    """The best cheap evaluation of source's run up to state, through any fork before it: a fork's
    own best_eval counts from the fork, its metrics.csv holds the rows of the run it came from."""
    metrics = source.parent / "metrics.csv"
    rows = read_metrics(metrics) if metrics.is_file() else []
    evals = [
        float(r["eval/reward_mean"])
        for r in rows
        if r["eval/reward_mean"] and int(r["iteration"]) <= state.iteration
    ]
    return max([state.best_eval, *evals])


def _evaluate_into(trainer: Trainer, row: dict[str, Any], run_dir: Path) -> None:
    """The cheap evaluation, best.npz, the phases it starts and the full check (at check_mean, or
    when the next phase waits on one: when_check_above)."""
    cfg, state = trainer.cfg, trainer.state
    summary = trainer.evaluate(EVAL, cfg.eval_episodes)
    row.update(
        {
            "eval/reward_mean": summary.mean,
            "eval/reward_std": summary.std,
            "eval/reward_min": summary.min,
            "eval/steps_mean": summary.steps_mean,
        }
    )
    if summary.mean > state.best_eval or math.isinf(state.best_eval):
        state.best_eval = summary.mean
        checkpoint.save(run_dir / "best.npz", state, cfg)
    trainer.begin_phases(summary.mean)
    solve_due = summary.mean >= cfg.pass_mean and not trainer.solved
    if solve_due or cfg.check_due(trainer.state.phase_starts, summary.mean):
        full = trainer.evaluate(SOLVE, cfg.solve_episodes)
        row["eval/solve_check_mean"] = full.mean
        row["eval/solve_check_falls"] = full.fall_fraction
        log.info(
            "iteration %d: cheap evaluation %.1f, full check over %d episodes %.1f (falls %.0f%%)",
            state.iteration,
            summary.mean,
            cfg.solve_episodes,
            full.mean,
            100 * full.fall_fraction,
        )
        trainer.begin_phases(summary.mean, (full.mean, full.fall_fraction))
        if not trainer.solved and cfg.check_passes(full):
            confirmed, check = _confirm(trainer, full, row)
            if confirmed:
                checkpoint.save(run_dir / "solved.npz", state, cfg)
                checkpoint.save(run_dir / "best.npz", state, cfg)
                trainer.solved, trainer.check = True, check


def _confirm(
    trainer: Trainer, full: EvalSummary, row: dict[str, Any] | None = None, state: TrainState | None = None
) -> tuple[bool, EvalSummary]:
    """Whether a passed full check holds on confirm_episodes other fresh episodes (always, when the
    config asks for none), and the episodes of both."""
    cfg = trainer.cfg
    if not cfg.confirm_episodes:
        return True, full
    again = trainer.evaluate(CONFIRM, cfg.confirm_episodes, state)
    if row is not None:
        row["eval/confirm_check_mean"] = again.mean
        row["eval/confirm_check_falls"] = again.fall_fraction
    log.info(
        "iteration %d: confirmation over %d other episodes %.1f (falls %.0f%%)",
        (state or trainer.state).iteration,
        cfg.confirm_episodes,
        again.mean,
        100 * again.fall_fraction,
    )
    return cfg.check_passes(again), EvalSummary(full.episodes + again.episodes, full.threshold)


@dataclass(frozen=True)
class RunResult:
    """How a run ended, and the full check of its answer (the policy a user should take).

    Attributes:
        solved: whether a full check passed (mean >= check_mean, falls <= check_max_falls), and
            its confirmation when the config asks for one.
        iteration, env_steps, wall_seconds, best_eval: the run's counters at its end.
        answer: the run dir's file holding the answer: solved.npz, else best.npz (the best
            cheap evaluation), else checkpoint.npz.
        answer_iteration: the iteration of the answer.
        check: the answer's full check: the one that passed (with its confirmation's episodes),
            or one on episodes of its own.
    """

    solved: bool
    iteration: int
    env_steps: int
    wall_seconds: float
    best_eval: float
    answer: str
    answer_iteration: int
    check: EvalSummary

    def to_record(self) -> dict[str, Any]:
        counters = (
            "solved",
            "iteration",
            "env_steps",
            "wall_seconds",
            "best_eval",
            "answer",
            "answer_iteration",
        )
        return {**{k: getattr(self, k) for k in counters}, "check": self.check.to_record()}


def finish(trainer: Trainer, run_dir: Path) -> RunResult:
    """The run's answer and its full check, also written to ``run_dir/result.json``."""
    cfg = trainer.cfg
    answer = checkpoint.resolve(run_dir).name
    state, _ = checkpoint.load(run_dir / answer)
    if answer == "solved.npz":
        # A resumed solved run checks its answer again: the same episodes, so the same figures.
        check = (
            trainer.check
            or _confirm(trainer, trainer.evaluate(SOLVE, cfg.solve_episodes, state), state=state)[1]
        )
    else:
        check = trainer.evaluate(FINAL, cfg.solve_episodes, state)
    final = trainer.state
    result = RunResult(
        trainer.solved,
        final.iteration,
        final.env_steps,
        final.wall_seconds,
        final.best_eval,
        answer,
        state.iteration,
        check,
    )
    atomic_write_bytes(run_dir / "result.json", json.dumps(result.to_record(), indent=1).encode())
    return result
