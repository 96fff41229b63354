"""benchmarks/paper_table.py: a call that measures some rows keeps the rows of earlier calls."""

from __future__ import annotations

import json

from tests.conftest import ROOT


def row(label: str, tool: str, seconds: float, **extra: object) -> dict:
    return {"row": label, "tool": tool, "seconds": seconds, **extra}


def test_rows_measured_again_replace_the_earlier_ones_and_the_rest_stay(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT / "benchmarks"))
    import paper_table

    path = tmp_path / "paper_table_scale0.1.json"
    earlier = [row("Random", "baselines", 59.2), row("ARS alpha=0.06", "ars", 704.7)]
    # the record as earlier versions wrote it: one command and one workers count for every row
    path.write_text(
        json.dumps({"command": "python benchmarks/paper_table.py --scale 0.1", "workers": 2, "rows": earlier})
    )
    now = "python benchmarks/paper_table.py --scale 0.1 --rows ars0.06 code0.06"
    ours = [
        row("ARS alpha=0.06, clipped", "ars", 500.0, command=now, workers=1),
        row("ARS alpha=0.06", "ars", 690.0, command=now, workers=1),
    ]

    rows = paper_table.with_earlier_rows(ours, path)

    assert [(r["row"], r["seconds"], r["workers"]) for r in rows] == [
        ("Random", 59.2, 2),  # kept from the earlier call
        ("ARS alpha=0.06", 690.0, 1),  # measured again
        ("ARS alpha=0.06, clipped", 500.0, 1),  # new, in the table's order
    ]
    assert rows[0]["command"] == "python benchmarks/paper_table.py --scale 0.1"
    assert {r["command"] for r in rows[1:]} == {now}
    assert "on 1 or 2 workers" in paper_table.table(
        [
            {
                **r,
                "count": 1,
                "asked": 1,
                "paper_seconds_scaled": 1.0,
                "ratio": 1.0,
                "env_steps": 1000,
                "steps_per_second": 1.0,
                "seconds_per_1000_steps": 1.0,
                "result": "-",
            }
            for r in rows
        ],
        0.1,
    )
    assert paper_table.with_earlier_rows(ours, tmp_path / "none.json") == [ours[1], ours[0]]
