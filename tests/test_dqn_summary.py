"""python -m dqn.summary: block statistics of a run's metrics.csv, checked against a hand-made run."""

from __future__ import annotations

import pytest

from dqn.metrics import COLUMNS
from dqn.summary import blocks, main, read_run

# episode, return, length, epsilon, loss, wall_seconds
ROWS = [
    (1, -100.0, 50, 1.0, 0.2, 1.0),
    (2, 20.0, 150, 1.0, 0.1, 4.0),
    (3, -50.0, 100, 0.5, 0.1, 5.0),
    (4, 10.0, 1600, 0.5, 0.1, 21.0),
    (5, -5.0, 1600, 0.25, 0.1, 37.0),
]


@pytest.fixture
def run_dir(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / "config.yaml").write_text("variant: replay\nbins: 5\n")
    lines = [",".join(COLUMNS)] + [",".join(map(str, row)) for row in ROWS]
    (run / "metrics.csv").write_text("\n".join(lines) + "\n")
    return run


def test_blocks_summarize_each_span_of_episodes(run_dir):
    run = read_run(run_dir)
    assert (run.variant, run.bins, len(run.rows)) == ("replay", 5, 5)
    first, second, last = blocks(run.rows, 2)
    assert (first.first, first.last, first.epsilon, first.best) == (1, 2, 1.0, 20.0)
    assert first.mean_return == first.median_return == -40.0
    assert first.mean_length == 100.0 and first.positive == 0.5
    assert first.env_steps == 200 and first.seconds == 4.0 and first.steps_per_second == 50.0
    # The second block's seconds start where the first block's wall clock ended.
    assert (second.env_steps, second.seconds, second.steps_per_second) == (1700, 17.0, 100.0)
    assert (last.first, last.last, last.epsilon, last.positive, last.seconds) == (5, 5, 0.25, 0.0, 16.0)


def test_the_cli_prints_blocks_and_totals(run_dir, capsys):
    assert main([str(run_dir), "--block", "2"]) == 0
    out = capsys.readouterr().out
    assert "| run | replay, 5 bins | 1-2 | 1.00 | -40.0 | 100 | 20.0 | 50.0% | 50 |" in out
    assert "| run | 5 | -5.0 | 3500 | 37 | 7.400 | 95 |" in out


def test_a_dir_that_is_not_a_dqn_run_is_one_line_exit_2(tmp_path, capsys):
    assert main([str(tmp_path)]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert lines == [f"error: {tmp_path}: no metrics.csv and config.yaml (not a dqn run dir)"]
