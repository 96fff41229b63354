"""benchmarks/study_readings.py: how it reads a run and judges the study's claims from runs under way."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from tests.conftest import ROOT


@pytest.fixture
def readings(monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT / "benchmarks"))
    import study_readings

    return study_readings


def write_run(path: Path, evals: dict[int, float], last: int, check: tuple[int, float] | None = None) -> Path:
    """A metrics.csv with rows 1..last, an evaluation at the given iterations, one 100-episode check."""
    path.mkdir(parents=True)
    columns = ["iteration", "env_steps", "wall_seconds", "eval/reward_mean", "eval/solve_check_mean"]
    with open(path / "metrics.csv", "w", newline="") as f:
        w = csv.DictWriter(f, columns)
        w.writeheader()
        for i in range(1, last + 1):
            chk = check[1] if check and check[0] == i else ""
            w.writerow(
                {
                    "iteration": i,
                    "env_steps": 1000 * i,
                    "wall_seconds": i,
                    "eval/reward_mean": evals.get(i, ""),
                    "eval/solve_check_mean": chk,
                }
            )
    return path


def test_a_run_is_read_as_it_stands(readings, tmp_path):
    run = write_run(tmp_path / "r", {10: -5.0, 20: 120.0, 30: 305.0}, 35, check=(30, 301.5))
    r = readings.read_experiment(run, "code", "0.06", 0, budget=1500)
    assert (r.iterations, r.env_steps, r.first_walks, r.first_threshold, r.solved_at) == (
        35,
        35000,
        20,
        30,
        30,
    )
    assert r.best_evaluation == 305.0 and r.mean_evaluation == pytest.approx(140.0)
    assert r.complete  # solved: the run stopped there
    assert readings.read_experiment(tmp_path / "missing", "code", "0.06", 0, budget=1500) is None


def experiment(readings, **kw):
    base = dict(
        reading="code",
        alpha="0.06",
        seed=0,
        run_dir="d",
        iterations=100,
        env_steps=1,
        training_seconds=1.0,
        mean_evaluation=-1.0,
        best_evaluation=-1.0,
        first_walks=None,
        first_threshold=None,
        solved_at=None,
        complete=False,
    )
    return readings.Experiment(**{**base, **kw})


def test_claims_stay_open_until_the_runs_decide_them(readings):
    e = lambda **kw: experiment(readings, **kw)  # noqa: E731
    sharp_rise = readings.CLAIMS[2].judge  # "alpha = 0.06: a sharp rise at about iteration 100"
    assert sharp_rise([e(iterations=100), e(iterations=90)]) == "open"
    assert sharp_rise([e(iterations=100), None]) == "open"
    assert sharp_rise([e(iterations=160), e(iterations=90)]) == "not reproduced"
    assert sharp_rise([e(first_walks=120), e(first_walks=140)]) == "reproduced"
    assert sharp_rise([e(first_walks=120), e(first_walks=200)]) == "not reproduced"
    stalls = readings.CLAIMS[
        0
    ].judge  # "alpha = 0.001: above zero, never walks": needs whole runs, a walk disproves it at once
    assert stalls([e(mean_evaluation=3.0, best_evaluation=9.0)] * 2) == "open"
    assert stalls([e(mean_evaluation=3.0, best_evaluation=9.0, complete=True)] * 2) == "reproduced"
    assert stalls([e(best_evaluation=150.0), e()]) == "not reproduced"
    assert stalls([e(mean_evaluation=-4.0, best_evaluation=-1.0, complete=True)] * 2) == ("not reproduced")
    several_solve = readings.CLAIMS[4].judge
    assert several_solve([e(solved_at=300), e(solved_at=500), e(), e(), e()]) == "reproduced"
    assert several_solve([e(solved_at=300), e(), e(), e(), None]) == "open"
    assert several_solve([e(solved_at=300, complete=True)] + [e(complete=True)] * 4) == "not reproduced"


def test_the_figures_leave_out_a_run_that_has_no_evaluation_yet(readings, tmp_path):
    walked = write_run(tmp_path / "a", {10: -5.0, 20: 120.0}, 25)
    begun = write_run(tmp_path / "b", {}, 3)
    runs = [
        readings.read_experiment(d, "code", "0.06", s, budget=1500) for s, d in enumerate((walked, begun))
    ]
    assert runs[1] is not None and runs[1].mean_evaluation is None
    experiments = {
        reading: {"0.06": runs if reading == "code" else [None, None]} for reading in readings.READINGS
    }
    assert readings.figure(tmp_path, "0.06", experiments) == tmp_path / "study_alpha0.06.png"
    assert (tmp_path / "study_alpha0.06.png").stat().st_size > 0
    assert readings.figure(tmp_path, "0.06", {r: {"0.06": [None, None]} for r in readings.READINGS}) is None
