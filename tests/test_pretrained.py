"""The policy that ships in the package: a numpy-only checkpoint that solves BipedalWalker-v3."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from ars_dist.checkpoint import LAST_MILE, CheckpointError, pretrained_path, resolve, shipped
from ars_dist.config import from_json, load_config
from ars_dist.policy import theta_shape
from rlcore.seeds import distinct_seeds
from tests.conftest import run_cli

# Three walkers ship (docs/reproducing.md has the commands): `pretrained`, the default on seed 1
# from the zero policy (`make run ARGS="--seed 1"`); `pretrained:LAST_MILE`, `first_default` on
# seed 0 and then `last_mile --seed 300` from that walker (which shipped at the default's path
# before; its stored init names it so); and `pretrained:HARDCORE`, `hardcore` on seed 0 from
# the last-mile walker. Each maps to (config, seed, how its stored init ends).
NOT_THETA = {"iterations", "max_env_steps", "init", "directions_per_task", "fast_env", "tensorboard"}
HARDCORE = "BipedalWalkerHardcore-v3"
TRAINED_BY = {
    "BipedalWalker-v3": ("default", 1, None),
    LAST_MILE: ("last_mile", 300, "ars_dist/pretrained/BipedalWalker-v3.npz"),
    HARDCORE: ("hardcore", 0, f"pretrained:{LAST_MILE}"),
}


def test_the_shipped_policies_and_their_names():
    assert shipped() == sorted(TRAINED_BY)
    assert resolve("pretrained") == pretrained_path() == pretrained_path("BipedalWalker-v3")
    assert resolve(f"pretrained:{LAST_MILE}") == pretrained_path(LAST_MILE)
    with pytest.raises(CheckpointError, match="pretrained:x: no such shipped policy"):
        resolve("pretrained:x")


@pytest.mark.parametrize("name", sorted(TRAINED_BY))
def test_a_shipped_walker_is_plain_arrays_trained_by_a_bundled_config(name):
    config, seed, init = TRAINED_BY[name]
    bundled = load_config(config, {"seed": seed})
    with np.load(pretrained_path(name), allow_pickle=False) as ck:
        assert ck["theta"].shape == theta_shape(bundled, 4, 24)
        assert ck["obs_mean"].shape == ck["obs_std"].shape == (24,)
        stored = str(ck["config"])
    trained_with = from_json(stored)
    if init is None:
        assert trained_with.init is None
    else:  # a shipped walker: a path to it, as it was then, or its name
        assert str(trained_with.init).endswith(init)
    # Everything that shapes theta is that config's: all but the budget, the start (checked
    # above) and how the work is split and logged (bit-identical either way).
    for key in {f.name for f in dataclasses.fields(bundled)} - NOT_THETA:
        assert getattr(trained_with, key) == getattr(bundled, key), key


@pytest.mark.slow
@pytest.mark.timeout(4 * 3600)  # the suite's 600 s would stop it
def test_the_default_on_seed_1_trains_the_shipped_walker(tmp_path):
    """The default on seed 1 with 2 workers (`make run ARGS="--seed 1"`) ends with the shipped
    walker, bit for bit (5-12 minutes on 2 cores: `make test-all`)."""
    args = ["--workers", "2", "--seed", "1", "--out", str(tmp_path / "run")]
    done = run_cli("ars_dist.run", *args, timeout=4 * 3600)
    assert done.returncode == 0, done.stderr
    with np.load(tmp_path / "run" / "solved.npz") as ours, np.load(pretrained_path()) as shipped_walker:
        for key in ("theta", "obs_mean", "obs_std", "iteration", "env_steps"):
            assert np.array_equal(ours[key], shipped_walker[key]), key


def test_pretrained_solves_over_100_episodes_on_the_pool():
    done = run_cli("ars_dist.evaluate", "pretrained", "--episodes", "100", "--workers", "2")
    assert done.returncode == 0, done.stderr
    assert "100 episodes" in done.stdout and ": SOLVED" in done.stdout, done.stdout


def test_a_finished_course_is_progress_less_the_torque_charge(tmp_path, monkeypatch):
    """benchmarks/gait.py's account of a return: for the shipped walker, return + torque charge is
    the course's progress term (130 / SCALE per unit, ~364), whatever the gait's speed."""
    import benchmarks.gait as gait

    monkeypatch.setattr(gait, "RESULTS", tmp_path)
    assert gait.main(["pretrained", "--episodes", "3", "--seed", "5"]) == 0
    [r] = json.loads((tmp_path / "gait.json").read_text())["results"]
    assert r["falls"] == r["time_outs"] == 0
    assert 355 < r["return_plus_charge"] < 370 and r["torque_charge"] > 20
    assert r["torque_charge_per_step"] == pytest.approx(r["torque_charge"] / r["steps"], rel=0.05)
    assert r["course_reached_min"] > 0.99  # at the flag
    assert abs(r["hull_angle_mean"]) < 0.6  # it leans 0.26 rad (WZHR's walkers ~0.6)
    assert 0 < r["saturated_share"] < 0.2 and 0 < r["excess_per_step"] < 0.2  # rarely past the clip
    # --json sends a probe elsewhere, leaving the committed account alone
    probe = tmp_path / "probe" / "gait.json"
    assert gait.main(["pretrained", "--episodes", "1", "--seed", "5", "--json", str(probe)]) == 0
    assert json.loads(probe.read_text())["episodes"] == 1
    assert json.loads((tmp_path / "gait.json").read_text())["episodes"] == 3


def test_the_spread_of_checks_of_a_walker_that_never_fails_is_small():
    import benchmarks.check_spread as check_spread
    from ars_dist.checkpoint import load_policy
    from rlcore.evaluation import EpisodeRunner

    policy, env_id, threshold = load_policy(pretrained_path(LAST_MILE))
    runner = EpisodeRunner(env_id)
    sets = check_spread.check_sets(runner, policy, 2, 2, threshold)
    runner.close()
    assert [e.seed for e in sets[1].episodes] == [int(s) for s in distinct_seeds(1001, 2)]
    record = check_spread.spread(sets, 310.0, 0.02)
    assert [r["set"] for r in record["sets"]] == ["--seed 1000", "--seed 1001"]
    assert record["pooled"]["episodes"] == 4 and record["pooled"]["short_of_the_end"] == 0
    assert record["sets_passing"] == 2 and record["set_mean_std"] < 2
    assert check_spread.spread(sets, 330.0, 0.02)["sets_passing"] == 0
    assert check_spread.main([f"pretrained:{LAST_MILE}", "--max-falls", "3"]) == 2


def test_the_account_on_hardcore_shows_where_the_walker_falls(tmp_path, monkeypatch):
    import benchmarks.gait as gait

    monkeypatch.setattr(gait, "RESULTS", tmp_path)
    walker = f"pretrained:{LAST_MILE}"  # it falls on every Hardcore episode (the default's may not)
    assert gait.main([walker, "--episodes", "2", "--env", "BipedalWalkerHardcore-v3"]) == 0
    [r] = json.loads((tmp_path / "gait_BipedalWalkerHardcore-v3.json").read_text())["results"]
    assert r["falls"] == 2 and 0 < r["course_reached"] < 0.5  # at one of the first obstacles
    assert sum(t["falls"] for t in r["obstacles"].values()) == 2  # each fall put at an obstacle or on grass
    assert gait.main(["pretrained", "--env", "Hopper-v5"]) == 2


def test_the_hardcore_walker_crosses_what_the_normal_courses_walkers_fall_at():
    """On the first 3 courses of --seed 0 the shipped walkers of the normal course fall at their
    first obstacle; the Hardcore walker gets past several, of every kind, more than twice as far
    (0.24 of the course against 0.06 and 0.08)."""
    import benchmarks.gait as gait

    seeds = distinct_seeds(0, 3)
    ours = gait.gait(f"pretrained:{HARDCORE}", seeds, HARDCORE)

    def crossed(result: dict) -> int:
        return sum(t.get("crossed", 0) for t in result["obstacles"].values())  # grass has none

    assert crossed(ours) >= 6
    for kind in ("stump", "pit", "stairs up", "stairs down"):
        assert ours["obstacles"][kind]["crossed"] >= 1, kind
    for walker in ("pretrained", f"pretrained:{LAST_MILE}"):
        theirs = gait.gait(walker, seeds, HARDCORE)
        assert crossed(theirs) == 0, walker
        assert ours["course_reached"] > 2 * theirs["course_reached"], walker


def test_the_account_on_a_rougher_grass(tmp_path, monkeypatch):
    import benchmarks.gait as gait

    monkeypatch.setattr(gait, "RESULTS", tmp_path)
    assert gait.main(["pretrained", "--episodes", "2", "--seed", "5", "--terrain-roughness", "3"]) == 0
    record = json.loads((tmp_path / "gait_roughness3.json").read_text())
    assert record["terrain_roughness"] == 3
    [real] = [gait.gait("pretrained", distinct_seeds(5, 2))]
    assert record["results"][0]["return"] != real["return"]  # other terrains, from the same seeds
    assert gait.main(["pretrained", "--terrain-roughness", "0"]) == 2


@pytest.mark.parametrize(
    ("policy_name", "env_id", "finished", "fell"),
    [
        ("pretrained", "BipedalWalker-v3", True, False),  # at the flag
        (f"pretrained:{LAST_MILE}", "BipedalWalkerHardcore-v3", False, True),  # at the first obstacles
        ("stationary", "BipedalWalkerHardcore-v3", False, False),  # upright to the time limit
    ],
)
def test_a_finished_episode_is_one_at_the_end_of_the_course(policy_name, env_id, finished, fell):
    """The normal course's walker reaches its end; on Hardcore the last-mile walker falls, and
    the study's stationary policy stands upright until the time limit: neither finishes, so
    finished is not the same as not fallen."""
    from ars_dist.checkpoint import load_policy
    from baselines.policies import StationaryPolicy
    from rlcore.evaluation import EpisodeRunner, EvalSummary, report

    shipped_walker = policy_name.startswith("pretrained")
    policy = load_policy(resolve(policy_name), env_id)[0] if shipped_walker else StationaryPolicy()
    runner = EpisodeRunner(env_id)
    summary = EvalSummary(tuple(runner.run_episodes(policy, [11, 12])))
    runner.close()
    assert [(e.finished, e.fell) for e in summary.episodes] == [(finished, fell)] * 2
    assert all(e.steps < runner.info.max_episode_steps for e in summary.episodes) == (finished or fell)
    assert ("reached the end 100%" in report(summary, pretrained_path())) == finished
