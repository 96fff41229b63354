"""A run's schedule and its end: evaluation-triggered phases, budgets, the full check's bar, result.json."""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import pytest

from ars_dist import checkpoint
from ars_dist.checkpoint import TrainState
from ars_dist.config import from_mapping
from ars_dist.coordinator import COLUMNS, Trainer
from ars_dist.directions import iteration_seeds
from ars_dist.normalizer import RunningStat
from ars_dist.policy import normalization
from ars_dist.rollout import DirectionResult, LocalPool
from ars_dist.run import summary_line
from ars_dist.sweep import Trial, row_of
from ars_dist.training import RunResult, fork_state, train, train_in
from rlcore.config import ConfigError
from rlcore.evaluation import EpisodeResult, EvalSummary
from rlcore.metrics import MetricsLog, read_metrics
from rlcore.seeds import CONFIRM, seeds
from tests.conftest import TINY_SHAPED

# The first cheap evaluation (iteration 2) starts phase 1; phase 2 waits for a mean no tiny run reaches.
TRIGGERED = {
    **TINY_SHAPED,
    "phases": [
        {"when_eval_above": -1e6, "step_size": 0.01, "reward_clip": None},
        {"when_eval_above": 1e6, "step_size": 0.5},
    ],
}


def _train(cfg, run_dir, state=None, pool=None):
    """train() of cfg in run_dir from state (default: the zero policy); returns (trainer, result)."""
    run_dir.mkdir(exist_ok=True)
    pool = pool or LocalPool(cfg.env_id)
    trainer = Trainer(cfg, pool, state or TrainState.initial(4, 24), -np.ones(4), np.ones(4))
    metrics = MetricsLog(run_dir, COLUMNS, upto=trainer.state.iteration)
    try:
        return trainer, train(trainer, run_dir, metrics)
    finally:
        metrics.close()


def test_an_evaluation_triggered_phase_begins_after_it_and_resumes_bit_identically(tmp_path):
    whole, _ = _train(from_mapping({**TRIGGERED, "iterations": 5}), tmp_path / "whole")
    assert whole.state.phase_starts == (2,)
    rows = read_metrics(tmp_path / "whole" / "metrics.csv")
    assert [float(r["train/step_size"]) for r in rows] == [0.05, 0.05, 0.01, 0.01, 0.01]
    assert [r["train/phase"] for r in rows] == ["0", "0", "1", "1", "1"]

    # Stopped right after the evaluation that started the phase, then resumed from disk.
    _train(from_mapping({**TRIGGERED, "iterations": 2}), tmp_path / "split")
    state, cfg = checkpoint.load(tmp_path / "split" / "checkpoint.npz")
    assert state.phase_starts == (2,)
    resumed, _ = _train(from_mapping({"iterations": 5}, base=cfg), tmp_path / "split", state)
    np.testing.assert_array_equal(resumed.state.theta, whole.state.theta)
    np.testing.assert_array_equal(resumed.state.obs.m2, whole.state.obs.m2)
    assert resumed.state.phase_starts == whole.state.phase_starts


# TRIGGERED with another phase 1: a config a fork at phase 1's start may continue under.
FORKED = {**TRIGGERED, "phases": [{**TRIGGERED["phases"][0], "step_size": 0.02}, TRIGGERED["phases"][1]]}
_TIMES = ("wall_seconds", "time/iteration_seconds", "time/steps_per_second", "time/coordinator_seconds")


def test_a_fork_at_a_phase_start_trains_as_its_config_from_zero_bit_for_bit(tmp_path):
    _train(from_mapping({**TRIGGERED, "iterations": 5}), tmp_path / "run")
    source = tmp_path / "run" / "phase1.npz"
    state, run_cfg = checkpoint.load(source)
    assert (state.iteration, state.phase_starts) == (2, (2,))  # the state phase 1 began at
    assert not (tmp_path / "run" / "phase2.npz").exists()  # phase 2 never began

    cfg = from_mapping({**FORKED, "iterations": 5})
    forked = fork_state(source, state, run_cfg, cfg)
    result = train_in(tmp_path / "fork", cfg, LocalPool(cfg.env_id), forked, fork=source)
    zero, from_zero = _train(cfg, tmp_path / "zero")
    end, _ = checkpoint.load(tmp_path / "fork" / "checkpoint.npz")
    np.testing.assert_array_equal(end.theta, zero.state.theta)
    np.testing.assert_array_equal(end.obs.m2, zero.state.obs.m2)
    assert (end.iteration, end.env_steps, end.phase_starts) == (5, zero.state.env_steps, (2,))
    assert result.check.episodes == from_zero.check.episodes
    rows, reference = (read_metrics(tmp_path / d / "metrics.csv") for d in ("fork", "zero"))
    assert [{k: v for k, v in r.items() if k not in _TIMES} for r in rows] == [
        {k: v for k, v in r.items() if k not in _TIMES} for r in reference
    ]  # the run's two rows before the fork, then the fork's own
    assert json.loads((tmp_path / "fork" / "fork.json").read_text())["iteration"] == 2
    assert checkpoint.load(tmp_path / "fork" / "checkpoint.npz")[1] == cfg  # --resume goes on under cfg


def test_a_fork_may_move_the_next_phase_to_a_bar_no_evaluation_had_reached(tmp_path):
    """Phase 2 at a bar between the evaluation that began phase 1 and the next one: the fork at
    phase 1's start begins it where the config from zero does, and trains as it bit for bit."""
    _train(from_mapping({**TRIGGERED, "iterations": 5}), tmp_path / "run")
    evals = [
        float(r["eval/reward_mean"])
        for r in read_metrics(tmp_path / "run" / "metrics.csv")
        if r["eval/reward_mean"]
    ]
    assert evals[1] > evals[0]  # iterations 2 and 4
    bar = (evals[0] + evals[1]) / 2
    cfg = from_mapping(
        {**TRIGGERED, "iterations": 7}
        | {"phases": [TRIGGERED["phases"][0], {"when_eval_above": bar, "step_size": 0.5}]}
    )
    source = tmp_path / "run" / "phase1.npz"
    state, run_cfg = checkpoint.load(source)
    train_in(
        tmp_path / "fork", cfg, LocalPool(cfg.env_id), fork_state(source, state, run_cfg, cfg), fork=source
    )
    zero, _ = _train(cfg, tmp_path / "zero")
    end, _ = checkpoint.load(tmp_path / "fork" / "checkpoint.npz")
    assert end.phase_starts == zero.state.phase_starts == (2, 4)
    np.testing.assert_array_equal(end.theta, zero.state.theta)
    np.testing.assert_array_equal(end.obs.m2, zero.state.obs.m2)

    reached = from_mapping({**TRIGGERED, "phases": [TRIGGERED["phases"][0], {"when_eval_above": evals[0]}]})
    with pytest.raises(
        ConfigError, match="phase 2's trigger"
    ):  # the evaluation that began phase 1 reached it
        fork_state(source, state, run_cfg, reached)


@pytest.mark.parametrize(
    ("change", "begun", "iteration", "refusal"),
    [
        ({"step_size": 0.02}, (2,), 2, "step_size is 0.02, the run's is 0.05"),
        ({"seed": 1}, (2,), 2, "seed is 1"),
        ({"phases": [{"when_eval_above": 5.0, "step_size": 0.01}]}, (2,), 2, "phase 1's trigger"),
        ({"phases": FORKED["phases"]}, (2,), 5, "phase 1, which the run has trained in, differs"),
        ({"phases": [TRIGGERED["phases"][0], {"when_eval_above": 0.0}]}, (2,), 5, "phase 2's trigger"),
        ({"phases": []}, (2,), 2, "phase 1 has begun in the run, and the config has no phase 1"),
    ],
)
def test_a_fork_is_refused_where_its_config_could_have_changed_the_run_before_it(
    change, begun, iteration, refusal
):
    run_cfg = from_mapping(TRIGGERED)
    # The run's best evaluation so far 0.0: every when_eval_above bar up to it has been reached.
    conflict = run_cfg.fork_conflict(from_mapping({**TRIGGERED, **change}), begun, iteration, 0.0)
    assert conflict is not None and refusal in conflict


@pytest.mark.parametrize(
    "change",
    [
        {"iterations": 9, "max_env_steps": 4000},  # the budget
        {"phases": FORKED["phases"]},  # phase 1 at its start: nothing has run under it yet
        {"phases": [TRIGGERED["phases"][0], {"from_iteration": 7, "step_size": 0.5}]},  # not yet due
        {"phases": TRIGGERED["phases"][:1]},  # no next phase: the run began none either
        {"phases": [TRIGGERED["phases"][0], {"when_eval_above": 1.0, "step_size": 0.5}]},  # above 0.0
    ],
)
def test_a_fork_may_change_the_budget_and_what_has_not_acted_yet(change):
    conflict = from_mapping(TRIGGERED).fork_conflict(from_mapping({**TRIGGERED, **change}), (2,), 2, 0.0)
    assert conflict is None


def test_a_fork_of_a_solved_run_is_refused(tmp_path):
    cfg = from_mapping(
        {**TINY_SHAPED, "normalize_observations": False, "check_mean": 310.0, "iterations": 4}
        | {"phases": [{"when_eval_above": 300.0, "step_size": 0.01}]}
    )
    _train(cfg, tmp_path / "run", pool=_ScriptedPool(0))  # phase 1 and the pass at one evaluation
    source = tmp_path / "run" / "phase1.npz"
    state, run_cfg = checkpoint.load(source)
    with pytest.raises(ConfigError, match="shows the run solved by iteration 2"):
        fork_state(source, state, run_cfg, run_cfg)


def test_a_run_stops_at_its_env_step_budget_and_checks_its_answer(tmp_path):
    trainer, result = _train(from_mapping({**TINY_SHAPED, "max_env_steps": 1500}), tmp_path)
    assert trainer.state.env_steps >= 1500 > trainer.state.env_steps - 4 * 2 * 100
    rows = read_metrics(tmp_path / "metrics.csv")
    assert rows[-1]["eval/reward_mean"] != ""  # the last iteration is evaluated
    record = json.loads((tmp_path / "result.json").read_text())
    assert record["solved"] is False and record["answer"] == "best.npz"
    assert record["iteration"] == trainer.state.iteration and record["env_steps"] == trainer.state.env_steps
    assert len(record["check"]["episodes"]) == TINY_SHAPED["solve_episodes"] == len(result.check.episodes)
    best, _ = checkpoint.load(tmp_path / "best.npz")
    assert record["answer_iteration"] == best.iteration


class _ScriptedPool:
    """Rollouts that return fixed rewards; evaluation episodes score 320, some of them falls."""

    num_workers = 1

    def __init__(self, falls_per_100: int):
        self.falls = falls_per_100

    def run_directions(self, params, tasks):
        return [DirectionResult(i, float(i), 0.0, float(i), 0.0, 20, None) for i, _, _ in tasks]

    def run_episodes(self, policy, seeds):
        return [EpisodeResult(int(s), 320.0, 900, k % 100 < self.falls) for k, s in enumerate(seeds)]


@pytest.mark.parametrize(("falls", "solved"), [(3, False), (2, True)])
def test_the_full_check_passes_only_within_its_share_of_falls(tmp_path, falls, solved):
    cfg = from_mapping(
        {**TINY_SHAPED, "normalize_observations": False, "solve_episodes": 100, "check_mean": 310.0}
        | {"check_max_falls": 0.02, "iterations": 4}
    )
    trainer, result = _train(cfg, tmp_path, pool=_ScriptedPool(falls))
    assert trainer.solved is solved and result.solved is solved
    assert (tmp_path / "solved.npz").exists() is solved
    assert trainer.state.iteration == (2 if solved else 4)  # stops at the first passing check
    rows = read_metrics(tmp_path / "metrics.csv")
    assert float(rows[1]["eval/solve_check_falls"]) == falls / 100
    assert result.answer == ("solved.npz" if solved else "best.npz")


class _LowOnSomeSeeds(_ScriptedPool):
    """Evaluation episodes score 320 and never fall, except on the given seeds: 200."""

    def __init__(self, low_seeds):
        self.low = {int(s) for s in low_seeds}

    def run_episodes(self, policy, seeds):
        return [EpisodeResult(int(s), 200.0 if int(s) in self.low else 320.0, 900, False) for s in seeds]


def test_a_passed_check_must_hold_on_its_confirmation_and_a_resumed_run_reports_the_same(tmp_path):
    cfg = from_mapping(
        {**TINY_SHAPED, "normalize_observations": False, "check_mean": 310.0, "confirm_episodes": 30}
        | {"iterations": 6}
    )
    # The first full check (iteration 2) passes; its confirmation's episodes score 200.
    pool = _LowOnSomeSeeds(seeds(cfg.seed, CONFIRM, 2, 30))
    trainer, result = _train(cfg, tmp_path, pool=pool)
    assert result.solved and trainer.state.iteration == 4  # the check at 4 and its confirmation pass
    rows = read_metrics(tmp_path / "metrics.csv")
    assert [r["eval/confirm_check_mean"] for r in rows] == ["", "200", "", "320"]
    assert len(result.check.episodes) == TINY_SHAPED["solve_episodes"] + 30 and result.check.mean == 320
    solved, _ = checkpoint.load(tmp_path / "solved.npz")
    assert solved.iteration == 4

    # Resumed when solved, the run trains no further and checks its answer again: the same episodes.
    again = Trainer(cfg, pool, trainer.state, -np.ones(4), np.ones(4))
    again.solved = True
    metrics = MetricsLog(tmp_path, COLUMNS, upto=4)
    try:
        resumed = train(again, tmp_path, metrics)
    finally:
        metrics.close()
    assert resumed.check.episodes == result.check.episodes and again.state.iteration == 4


def test_the_summary_line_counts_a_fall_in_200_episodes():
    episodes = tuple(EpisodeResult(k, 320.0, 900, k == 0) for k in range(200))
    result = RunResult(True, 9, 1000, 5.0, 320.0, "solved.npz", 8, EvalSummary(episodes))
    assert summary_line(result, Path("r")).endswith("r/solved.npz over 200 episodes: mean 320.0, falls 0.5%")


def test_the_std_floor_is_what_the_policy_and_the_checkpoint_divide_by(tmp_path):
    rng = np.random.default_rng(3)
    obs = RunningStat.of(rng.normal(size=(50, 24)) * np.r_[np.ones(14), np.full(10, 0.01)])
    cfg = from_mapping({"obs_std_floor": 0.1})
    _, std = normalization(cfg, obs)
    np.testing.assert_array_equal(std, np.maximum(obs.std, 0.1))
    assert std[14:].min() == 0.1 and (std[:14] == obs.std[:14]).all()
    checkpoint.save(tmp_path / "c.npz", TrainState(np.ones((4, 24)), obs), cfg)
    with np.load(tmp_path / "c.npz", allow_pickle=False) as ck:
        np.testing.assert_array_equal(ck["obs_std"], std)
    v1 = from_mapping({"normalize_observations": False})
    assert (normalization(v1, obs)[1] == 1).all() and (normalization(v1, obs)[0] == 0).all()


def test_a_format_1_checkpoint_loads_with_its_fixed_phases_begun(tmp_path):
    cfg = from_mapping({"phases": [{"from_iteration": 3, "step_size": 0.01}, {"from_iteration": 9}]})
    checkpoint.save(tmp_path / "new.npz", TrainState(np.ones((4, 24)), RunningStat.empty(24), 5), cfg)
    with np.load(tmp_path / "new.npz", allow_pickle=False) as ck:
        arrays = {k: ck[k] for k in ck.files if k not in ("phase_starts", "restarts", "restarted_at")}
    arrays["format_version"] = np.int64(1)
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    (tmp_path / "old.npz").write_bytes(buffer.getvalue())
    state, _ = checkpoint.load(tmp_path / "old.npz")
    assert state.iteration == 5 and state.phase_starts == (3,) and state.restarts == 0


def test_a_new_run_can_start_from_another_runs_theta_and_statistics(tmp_path):
    _train(from_mapping({**TINY_SHAPED, "iterations": 2}), tmp_path / "source")
    cfg = from_mapping({**TINY_SHAPED, "iterations": 1, "seed": 5, "init": str(tmp_path / "source")})
    best, _ = checkpoint.load(tmp_path / "source" / "best.npz")
    start = checkpoint.initial_state(cfg, 4, 24)
    assert start.iteration == 0 and start.env_steps == 0 and start.phase_starts == ()
    np.testing.assert_array_equal(start.theta, best.theta)
    assert start.obs.count == best.obs.count and np.array_equal(start.obs.m2, best.obs.m2)
    trainer, _ = _train(cfg, tmp_path / "warm", start)
    assert trainer.state.iteration == 1 and trainer.state.obs.count > best.obs.count
    with pytest.raises(
        checkpoint.CheckpointError, match=r"init: .* holds theta \(4, 24\); MountainCarContinuous-v0 needs"
    ):
        checkpoint.initial_state(
            from_mapping({"env_id": "MountainCarContinuous-v0", "init": str(tmp_path / "source")}), 1, 3
        )


# Phase 1 begins at iteration 5 as a new run from the answer so far (the better of the cheap
# evaluations at iterations 2 and 4), on the unmodified reward.
FROM_ANSWER = {**TINY_SHAPED, "phases": [{"from_iteration": 5, "from_answer": True, "reward_clip": None}]}
_COUNTERS = ("iteration", "env_steps", "train/phase", *_TIMES)


def test_a_from_answer_phase_trains_as_a_new_run_from_the_answer_bit_for_bit(tmp_path):
    whole, result = _train(from_mapping({**FROM_ANSWER, "iterations": 9}), tmp_path / "run")
    assert whole.state.origin == 5
    # The same thing in two runs: four iterations, then a new run from their answer.
    _train(from_mapping({**TINY_SHAPED, "iterations": 4}), tmp_path / "first")
    cfg = from_mapping({**TINY_SHAPED, "reward_clip": None, "iterations": 4, "init": str(tmp_path / "first")})
    second, reference = _train(cfg, tmp_path / "second", checkpoint.initial_state(cfg, 4, 24))

    answer, _ = checkpoint.load(tmp_path / "first" / "best.npz")
    began, _ = checkpoint.load(tmp_path / "run" / "phase1.npz")  # the answer the phase began from
    np.testing.assert_array_equal(began.theta, answer.theta)
    assert (began.iteration, began.origin, began.best_eval) == (5, 5, float("-inf"))
    np.testing.assert_array_equal(whole.state.theta, second.state.theta)
    np.testing.assert_array_equal(whole.state.obs.m2, second.state.obs.m2)
    assert result.check.episodes == reference.check.episodes
    assert result.answer_iteration == 5 + reference.answer_iteration
    rows, two = (read_metrics(tmp_path / d / "metrics.csv") for d in ("run", "second"))
    assert [r["train/phase"] for r in rows] == ["0"] * 5 + ["1"] * 4
    assert [{k: v for k, v in r.items() if k not in _COUNTERS} for r in rows[5:]] == [
        {k: v for k, v in r.items() if k not in _COUNTERS} for r in two
    ]

    # Stopped right where the phase began: the checkpoint holds the answer, and the resumed run
    # goes on as the whole one did.
    _train(from_mapping({**FROM_ANSWER, "iterations": 5}), tmp_path / "split")
    state, stored = checkpoint.load(tmp_path / "split" / "checkpoint.npz")
    np.testing.assert_array_equal(state.theta, answer.theta)
    resumed, _ = _train(from_mapping({"iterations": 9}, base=stored), tmp_path / "split", state)
    np.testing.assert_array_equal(resumed.state.theta, whole.state.theta)
    assert resumed.state.origin == 5


def test_a_fork_where_a_from_answer_phase_is_due_begins_it_from_the_runs_answer(tmp_path):
    """A run without phases forked at its end under a config whose from_answer phase begins
    there: the fork starts from the run's answer (seed 1's is its evaluation at iteration 2, not
    its latest state) and trains as that config from zero does."""
    _train(from_mapping({**TINY_SHAPED, "iterations": 4, "seed": 1}), tmp_path / "run")
    source = tmp_path / "run" / "checkpoint.npz"
    state, run_cfg = checkpoint.load(source)
    phases = [{**FROM_ANSWER["phases"][0], "from_iteration": 4}]
    cfg = from_mapping({**FROM_ANSWER, "phases": phases, "iterations": 8, "seed": 1})
    forked = fork_state(source, state, run_cfg, cfg)
    result = train_in(tmp_path / "fork", cfg, LocalPool(cfg.env_id), forked, fork=source)
    zero, from_zero = _train(cfg, tmp_path / "zero")
    end, _ = checkpoint.load(tmp_path / "fork" / "checkpoint.npz")
    np.testing.assert_array_equal(end.theta, zero.state.theta)
    assert (end.origin, zero.state.origin) == (4, 4)
    assert result.check.episodes == from_zero.check.episodes
    began, _ = checkpoint.load(tmp_path / "fork" / "phase1.npz")
    answer, _ = checkpoint.load(tmp_path / "run" / "best.npz")
    assert answer.iteration == 2
    np.testing.assert_array_equal(began.theta, answer.theta)


def test_a_from_answer_phase_before_any_evaluation_goes_on_from_the_latest_state(tmp_path):
    phases = [{"from_iteration": 1, "from_answer": True}]
    _train(from_mapping({**TINY_SHAPED, "iterations": 2, "phases": phases}), tmp_path / "run")
    reference, _ = _train(from_mapping({**TINY_SHAPED, "iterations": 1}), tmp_path / "one")
    began, _ = checkpoint.load(tmp_path / "run" / "phase1.npz")  # no evaluation before iteration 2
    assert (began.iteration, began.origin) == (1, 1)
    np.testing.assert_array_equal(began.theta, reference.state.theta)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            {"phases": [{"from_iteration": 2, "from_answer": 1}]},
            r"phases\[0\]: from_answer must be true or false",
        ),
        (
            {"eval_every": 0, "phases": [{"from_iteration": 2, "from_answer": True}]},
            r"phases: from_answer needs the cheap evaluation",
        ),
        ({"from_answer": True}, r"from_answer"),
    ],
)
def test_a_bad_from_answer_is_refused(change, message):
    with pytest.raises(ConfigError, match=message):
        from_mapping(change)


def test_a_checkpoint_whose_origin_is_past_its_iteration_is_refused(tmp_path):
    cfg = from_mapping({})
    checkpoint.save(
        tmp_path / "bad.npz", TrainState(np.ones((4, 24)), RunningStat.empty(24), 3, origin=4), cfg
    )
    with pytest.raises(checkpoint.CheckpointError, match=r"origin 4 is not in \[0, iteration=3\]"):
        checkpoint.load(tmp_path / "bad.npz")


def test_a_phase_may_change_the_number_of_directions():
    cfg = from_mapping(
        {**TINY_SHAPED, "iterations": 3, "eval_every": 0}
        | {"phases": [{"from_iteration": 1, "num_directions": 8, "top_directions": 8}]}
    )
    pool = LocalPool(cfg.env_id)
    trainer = Trainer(cfg, pool, TrainState.initial(4, 24), -np.ones(4), np.ones(4))
    calls = []
    run = pool.run_directions
    pool.run_directions = lambda params, tasks: calls.append(len(tasks)) or run(params, tasks)  # type: ignore[method-assign]
    for _ in range(3):
        trainer.iterate()
    assert calls == [4, 8, 8]
    with pytest.raises(ConfigError, match=r"phases\[0\]: top_directions: must be in \[1, num_directions=2\]"):
        from_mapping({"phases": [{"from_iteration": 1, "num_directions": 2, "top_directions": 3}]})


# Phase 1 waits on a full check: the first cheap evaluation (iteration 2) calls for one, and its
# mean is above -1e6 with falls within the bar; phase 2's check bar no tiny run reaches.
CHECKED = {
    **TINY_SHAPED,
    "phases": [
        {"when_check_above": -1e6, "step_size": 0.01},
        {"when_check_above": 1e6, "step_size": 0.5},
    ],
}


def test_a_check_triggered_phase_begins_after_its_full_check_and_resumes_bit_identically(tmp_path):
    whole, result = _train(from_mapping({**CHECKED, "iterations": 5}), tmp_path / "whole")
    assert whole.state.phase_starts == (2,) and not result.solved
    rows = read_metrics(tmp_path / "whole" / "metrics.csv")
    assert [float(r["train/step_size"]) for r in rows] == [0.05, 0.05, 0.01, 0.01, 0.01]
    # The full check ran at iteration 2 only: phase 2's bar is above every cheap evaluation.
    assert [bool(r["eval/solve_check_mean"]) for r in rows] == [False, True, False, False, False]

    _train(from_mapping({**CHECKED, "iterations": 2}), tmp_path / "split")
    state, cfg = checkpoint.load(tmp_path / "split" / "checkpoint.npz")
    assert state.phase_starts == (2,)
    resumed, _ = _train(from_mapping({"iterations": 5}, base=cfg), tmp_path / "split", state)
    np.testing.assert_array_equal(resumed.state.theta, whole.state.theta)
    assert resumed.state.phase_starts == whole.state.phase_starts


def test_a_check_with_too_many_falls_does_not_begin_the_phase(tmp_path):
    # The tiny policy falls in every episode of its checks: above a falls bar of 50%.
    trainer, _ = _train(from_mapping({**CHECKED, "iterations": 4, "check_max_falls": 0.5}), tmp_path / "run")
    rows = read_metrics(tmp_path / "run" / "metrics.csv")
    assert [r["eval/solve_check_falls"] for r in rows] == ["", "1", "", "1"]  # a check at each evaluation
    assert trainer.state.phase_starts == ()
    assert [float(r["train/step_size"]) for r in rows] == [0.05] * 4


# No tiny run reaches a cheap mean of 1e6: the first phase never begins, so the run restarts
# every 1500 env steps (of up to 100-step episodes: every two or three iterations), twice.
RESTARTING = {
    **TINY_SHAPED,
    "restart_env_steps": 1500,
    "max_restarts": 2,
    "phases": [{"when_eval_above": 1e6, "step_size": 0.01}],
}


def test_a_run_without_a_walker_restarts_from_its_start_and_resumes_exactly(tmp_path):
    whole, _ = _train(from_mapping({**RESTARTING, "iterations": 9}), tmp_path / "whole")
    rows = read_metrics(tmp_path / "whole" / "metrics.csv")
    restarts = [int(r["train/restarts"]) for r in rows]
    assert restarts[0] == 0 and restarts[-1] == 2 and whole.state.restarts == 2
    first = restarts.index(1)  # the iteration after the restart starts again from the zero policy
    assert first >= 2 and int(rows[first - 1]["env_steps"]) >= 1500 > int(rows[first - 2]["env_steps"])
    assert whole.state.restarted_at >= int(rows[first - 1]["env_steps"])

    _train(from_mapping({**RESTARTING, "iterations": first}), tmp_path / "split")
    state, cfg = checkpoint.load(tmp_path / "split" / "checkpoint.npz")
    assert state.restarts == 1 and not state.theta.any() and state.obs.count == 0
    resumed, _ = _train(from_mapping({"iterations": 9}, base=cfg), tmp_path / "split", state)
    np.testing.assert_array_equal(resumed.state.theta, whole.state.theta)
    assert (resumed.state.restarts, resumed.state.restarted_at) == (2, whole.state.restarted_at)


def test_restarts_need_a_phase_to_wait_for():
    with pytest.raises(ConfigError, match="restart_env_steps: needs phases"):
        from_mapping({"restart_env_steps": 1000})


# Phase 1 begins at the first cheap evaluation (every 2 iterations); phase 2 never does, so with
# restart_phase 2 the attempt restarts after 1500 env steps, once, phases and all.
PLATEAU = {
    **TINY_SHAPED,
    "restart_env_steps": 1500,
    "restart_phase": 2,
    "max_restarts": 1,
    "phases": [{"when_eval_above": -1e6, "step_size": 0.01}, {"when_eval_above": 1e6}],
}


def test_a_run_that_plateaus_below_a_later_phase_restarts_with_its_phases(tmp_path):
    whole, _ = _train(from_mapping({**PLATEAU, "iterations": 9}), tmp_path / "whole")
    rows = read_metrics(tmp_path / "whole" / "metrics.csv")
    phases = [int(r["train/phase"]) for r in rows]
    restarts = [int(r["train/restarts"]) for r in rows]
    first = restarts.index(1)
    assert phases[first] == 0 and 1 in phases[:first] and phases[-1] == 1  # phase 1 again after it
    assert restarts[-1] == whole.state.restarts == 1 and len(whole.state.phase_starts) == 1
    assert row_of(Trial("plateau", 0, {}, str(tmp_path / "whole")), "done")["restarts"] == 1  # a sweep's row

    _train(from_mapping({**PLATEAU, "iterations": first}), tmp_path / "split")
    state, cfg = checkpoint.load(tmp_path / "split" / "checkpoint.npz")
    assert state.restarts == 1 and state.phase_starts == () and not state.theta.any()
    resumed, _ = _train(from_mapping({"iterations": 9}, base=cfg), tmp_path / "split", state)
    np.testing.assert_array_equal(resumed.state.theta, whole.state.theta)
    assert resumed.state.phase_starts == whole.state.phase_starts
    with pytest.raises(ConfigError, match=r"restart_phase: must be in \[1, 2\]"):
        from_mapping({**PLATEAU, "restart_phase": 3})


class _FallingPool(_ScriptedPool):
    """Rollouts where the directions on odd env seeds fall once; it records every task it ran."""

    def __init__(self):
        super().__init__(0)
        self.tasks: list[list[tuple[int, int, int]]] = []

    def run_directions(self, params, tasks):
        self.tasks.append(list(tasks))
        results = super().run_directions(params, tasks)
        return [r._replace(falls=e % 2) for r, (_, _, e) in zip(results, tasks, strict=True)]


def test_the_env_seeds_that_fell_are_replayed_next_iteration_and_survive_a_resume(tmp_path):
    base = {**TINY_SHAPED, "num_directions": 6, "top_directions": 3, "iterations": 5, "eval_every": 0}
    cfg = from_mapping({**base, "phases": [{"from_iteration": 2, "replay_falls": 2}]})
    pool = _FallingPool()
    trainer, _ = _train(cfg, tmp_path / "whole", pool=pool)
    envs = [[e for _, _, e in tasks] for tasks in pool.tasks]
    fresh = [[int(e) for e in iteration_seeds(cfg.seed, i, 6)[1]] for i in range(5)]
    fell = [[e for e in es if e % 2] for es in envs]
    assert envs[:2] == fresh[:2] and fell[0]  # before the phase: fresh seeds, though some fell
    for i in range(2, 5):
        replayed = fell[i - 1][:2]
        assert envs[i] == replayed + fresh[i][len(replayed) :]  # the fallen terrains first
    rows = read_metrics(tmp_path / "whole" / "metrics.csv")
    assert [int(r["train/falls"]) for r in rows] == [len(f) for f in fell]
    assert [int(r["train/replayed"]) for r in rows] == [0, 0] + [min(2, len(f)) for f in fell[1:4]]

    _train(from_mapping({"iterations": 3}, base=cfg), tmp_path / "split", pool=_FallingPool())
    state, stored = checkpoint.load(tmp_path / "split" / "checkpoint.npz")
    assert state.replay_seeds == tuple(fell[2])
    resumed_pool = _FallingPool()
    resumed, _ = _train(from_mapping({"iterations": 5}, base=stored), tmp_path / "split", state, resumed_pool)
    assert [[e for _, _, e in t] for t in resumed_pool.tasks] == envs[3:]
    np.testing.assert_array_equal(resumed.state.theta, trainer.state.theta)
    with pytest.raises(ConfigError, match=r"replay_falls: must be in \[0, num_directions=6\], got 7"):
        from_mapping({**base, "replay_falls": 7})


def test_momentum_resumes_with_its_velocity_and_a_restart_forgets_it(tmp_path):
    cfg = from_mapping({**RESTARTING, "iterations": 9, "momentum": 0.5})
    whole, _ = _train(cfg, tmp_path / "whole")
    plain, _ = _train(from_mapping({**RESTARTING, "iterations": 9}), tmp_path / "plain")
    assert not np.array_equal(whole.state.theta, plain.state.theta)
    rows = read_metrics(tmp_path / "whole" / "metrics.csv")
    first = [int(r["train/restarts"]) for r in rows].index(1)

    _train(from_mapping({"iterations": first - 1}, base=cfg), tmp_path / "split")
    state, stored = checkpoint.load(tmp_path / "split" / "checkpoint.npz")
    assert state.velocity.any() and state.restarts == 0  # saved with the checkpoint
    resumed, _ = _train(from_mapping({"iterations": 9}, base=stored), tmp_path / "split", state)
    np.testing.assert_array_equal(resumed.state.theta, whole.state.theta)
    np.testing.assert_array_equal(resumed.state.velocity, whole.state.velocity)

    _train(from_mapping({"iterations": first}, base=cfg), tmp_path / "restarted")
    state, _ = checkpoint.load(tmp_path / "restarted" / "checkpoint.npz")
    assert state.restarts == 1 and not state.velocity.any()  # a restart forgets the velocity
    with pytest.raises(ConfigError, match=r"momentum: must be in \[0, 1\), got 1.0"):
        from_mapping({**RESTARTING, "momentum": 1.0})
    with pytest.raises(ConfigError, match=r"momentum: must be in \[0, 1\), got -0.5"):
        from_mapping({**TRIGGERED, "phases": [{"when_eval_above": 0, "momentum": -0.5}]})


def test_a_checkpoint_without_a_velocity_loads_it_as_zeros_and_a_wrong_one_is_refused(tmp_path):
    cfg = from_mapping(TINY_SHAPED)
    state = TrainState.initial(4, 24)
    checkpoint.save(tmp_path / "c.npz", state, cfg)
    with np.load(tmp_path / "c.npz") as data:
        arrays = {k: data[k] for k in data.files if k != "velocity"}
    np.savez(tmp_path / "old.npz", **arrays)
    loaded, _ = checkpoint.load(tmp_path / "old.npz")
    assert loaded.velocity.shape == (4, 24) and not loaded.velocity.any()
    np.savez(tmp_path / "bad.npz", **arrays, velocity=np.zeros((4, 23)))
    with pytest.raises(checkpoint.CheckpointError, match=r"velocity has shape \(4, 23\), theta \(4, 24\)"):
        checkpoint.load(tmp_path / "bad.npz")
