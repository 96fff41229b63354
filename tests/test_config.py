"""Config loading and validation: every bad value is refused with a message naming the field."""

from __future__ import annotations

import pytest

from ars_dist.config import ARSConfig, bundled_names, from_mapping, load_config
from rlcore.config import ConfigError


def test_defaults_and_bundled_configs_load():
    assert {"default", "paper_alpha0.001", "paper_alpha0.02", "paper_alpha0.06"} <= set(bundled_names())
    for name in bundled_names():
        assert isinstance(load_config(name), ARSConfig)
    paper = load_config("paper_alpha0.06")
    assert (paper.num_directions, paper.top_directions, paper.noise_std, paper.step_size) == (
        16,
        16,
        0.03,
        0.06,
    )
    assert paper.normalize_observations and paper.sigma_rewards == "all" and not paper.shaped
    for alpha in ("0.001", "0.02", "0.06"):
        code, study = load_config(f"paper_code_alpha{alpha}"), load_config(f"paper_alpha{alpha}")
        assert code.reward_clip == 1.0 and code.shaped and study.reward_clip is None
        assert code == ARSConfig(**{**vars(study), "reward_clip": 1.0}), alpha


def test_a_file_sets_a_subset_and_flags_override(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("num_directions: 8\nstep_size: 1\n")
    cfg = load_config(str(path), {"iterations": 5, "seed": None})
    assert (cfg.num_directions, cfg.step_size, cfg.iterations, cfg.seed) == (8, 1.0, 5, 0)
    assert isinstance(cfg.step_size, float)


@pytest.mark.parametrize(
    ("values", "message"),
    [
        ({"num_direction": 3}, "unknown key 'num_direction'"),
        ({"num_directions": "8"}, "num_directions: expected int, got str"),
        ({"num_directions": 2.5}, "num_directions: expected int"),
        ({"normalize_observations": 1}, "normalize_observations: expected bool"),
        ({"num_directions": 0}, "num_directions: must be >= 1"),
        ({"num_directions": 4, "top_directions": 5}, "top_directions: must be in [1, num_directions=4]"),
        ({"step_size": 0}, "step_size: must be > 0"),
        ({"noise_std": -0.1}, "noise_std: must be > 0"),
        ({"sigma_rewards": "some"}, "sigma_rewards: must be one of all, top, none"),
        ({"step_size_decay": 1.5}, "step_size_decay: must be in (0, 1]"),
        ({"max_episode_steps": 0}, "max_episode_steps: must be >= 1 or null"),
        ({"reward_clip": 0}, "reward_clip: must be > 0"),
        ({"seed": -1}, "seed: must be in [0, 2**63)"),
        ({"max_env_steps": 0}, "max_env_steps: must be >= 1 or null"),
        ({"obs_std_floor": -0.1}, "obs_std_floor: must be >= 0"),
        ({"check_mean": 290}, "check_mean: must be >= solve_threshold=300.0"),
        ({"check_max_falls": 1.5}, "check_max_falls: must be in [0, 1]"),
        ({"confirm_episodes": -1}, "confirm_episodes: must be >= 0"),
        ({"rollouts_per_direction": 0}, "rollouts_per_direction: must be >= 1"),
        (
            {"phases": [{"from_iteration": 2, "rollouts_per_direction": 0}]},
            "rollouts_per_direction: must be >= 1",
        ),
        ({"hull_angle_cost": -0.1}, "hull_angle_cost: must be >= 0"),
        (
            {"mirror": True, "phases": [{"from_iteration": 2, "orthogonal_directions": True}]},
            "orthogonal_directions: not with mirror",
        ),
        ({"phases": [{"from_iteration": 2, "action_noise": -0.1}]}, "action_noise: must be >= 0"),
        ({"phases": [{"from_iteration": 2, "terrain_roughness": 0}]}, "terrain_roughness: must be > 0"),
        (
            {"fast_env": False, "phases": [{"from_iteration": 2, "terrain_roughness": 1.5}]},
            "terrain_roughness: needs fast_env and a BipedalWalker env, got fast_env=False",
        ),
        (
            {"env_id": "MountainCarContinuous-v0", "terrain_roughness": 1.5},
            "terrain_roughness: needs fast_env and a BipedalWalker env, got fast_env=True and Mountain",
        ),
        ({"mirror": True, "policy_bias": True}, "policy_bias: not with mirror"),
        (
            {"env_id": "Hopper-v5", "phases": [{"when_eval_above": 5, "hull_angle_cost": 0.5}]},
            "hull_angle_cost: Hopper-v5 has no known hull angle (rlcore.envs.HULL_ANGLES has "
            "BipedalWalker-v3, BipedalWalkerHardcore-v3)",
        ),
    ],
)
def test_bad_values_name_the_field(values, message):
    with pytest.raises(ConfigError) as err:
        from_mapping(values)
    assert message in str(err.value)


@pytest.mark.parametrize(
    ("text", "message"),
    [("num_directions: [1, 2\n", "malformed YAML"), ("- 1\n- 2\n", "expected a mapping")],
)
def test_bad_files_are_refused(tmp_path, text, message):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=message):
        load_config(str(path))


def test_unknown_config_name():
    with pytest.raises(ConfigError, match="neither a bundled config"):
        load_config("no_such_config")


PHASED = {
    "num_directions": 8,
    "step_size": 0.04,
    "reward_clip": 1.0,
    "phases": [
        {"from_iteration": 5, "step_size": 0.02, "reward_clip": None},
        {"from_iteration": 9, "max_episode_steps": 900},
    ],
}


def test_phases_accumulate_from_their_first_iteration():
    cfg = from_mapping(PHASED)
    assert cfg.advance((), 4) == () and cfg.at(()) == (from_mapping({**PHASED, "phases": []}), 0)
    assert cfg.advance((), 5) == (5,) and cfg.advance((5,), 8) == (5,)
    at5, start5 = cfg.at((5,))
    assert (at5.step_size, at5.reward_clip, at5.max_episode_steps, start5) == (0.02, None, None, 5)
    assert cfg.advance((5,), 9) == (5, 9) == cfg.scheduled_starts(20)
    at20, start20 = cfg.at((5, 9))
    assert (at20.step_size, at20.reward_clip, at20.max_episode_steps, start20) == (0.02, None, 900, 9)


TRIGGERED = {
    "reward_clip": 1.0,
    "phases": [
        {"when_eval_above": 200, "reward_clip": None},
        {"when_eval_above": 250, "step_size": 0.01},
        {"from_iteration": 30, "max_episode_steps": 900},
    ],
}


def test_a_phase_begins_when_the_evaluation_reaches_its_mean_and_phases_begin_in_order():
    cfg = from_mapping(TRIGGERED)
    assert cfg.advance((), 40) == ()  # the fixed phase waits for the two before it
    assert cfg.advance((), 10, eval_mean=199.9) == ()
    assert cfg.advance((), 10, eval_mean=200.0) == (10,)
    assert cfg.advance((10,), 12, eval_mean=260.0) == (10, 12)
    assert cfg.advance((10, 12), 20) == (10, 12) and cfg.advance((10, 12), 30) == (10, 12, 30)
    assert cfg.advance((), 50, eval_mean=300.0) == (50, 50, 50)  # one evaluation may start several
    at, start = cfg.at((10, 12))
    assert (at.reward_clip, at.step_size, at.max_episode_steps, start) == (None, 0.01, None, 12)
    assert cfg.phases[0] == {"when_eval_above": 200.0, "reward_clip": None}


def test_a_check_triggered_phase_needs_the_full_checks_mean_and_at_most_its_falls():
    cfg = from_mapping(
        {"check_max_falls": 0.02, "phases": [{"when_check_above": 300, "fall_penalty": -10.0}]}
    )
    assert cfg.check_due((), 299.9) is False and cfg.check_due((), 300.0) is True
    assert cfg.advance((), 7, eval_mean=400.0) == ()  # the cheap evaluation alone never starts it
    assert cfg.advance((), 7, 305.0, check=(299.9, 0.0)) == ()
    assert cfg.advance((), 7, 305.0, check=(300.0, 0.03)) == ()
    assert cfg.advance((), 7, 305.0, check=(300.0, 0.02)) == (7,)
    assert cfg.check_due((7,), 400.0) is False  # no phase left to wait on a check
    assert cfg.phases[0] == {"when_check_above": 300.0, "fall_penalty": -10.0}


def test_phases_survive_json_and_yaml_round_trips(tmp_path):
    from ars_dist.config import from_json
    from rlcore.config import dump_yaml

    cfg = from_mapping(PHASED)
    assert from_json(cfg.to_json()) == cfg
    dump_yaml(cfg, tmp_path / "c.yaml")
    assert load_config(str(tmp_path / "c.yaml")) == cfg


@pytest.mark.parametrize(
    ("phases", "message"),
    [
        ({"from_iteration": 3}, "phases: expected a list"),
        (
            [{"step_size": 0.1}],
            "phases[0]: needs exactly one of from_iteration, when_eval_above, when_check_above",
        ),
        ([{"from_iteration": 0}], "phases[0]: from_iteration must be an int >= 1"),
        ([{"from_iteration": 3, "when_eval_above": 1}], "phases[0]: needs exactly one of"),
        ([{"when_eval_above": "high"}], "phases[0]: when_eval_above must be a number"),
        ([{"when_check_above": None}], "phases[0]: when_check_above must be a number"),
        ([{"from_iteration": 3, "seed": 1}], "phases[0]: 'seed' cannot change in a phase"),
        ([{"from_iteration": 3, "step_size": "big"}], "phases[0]: step_size: expected float"),
        (
            [{"from_iteration": 3, "top_directions": 99}],
            "phases[0]: top_directions: must be in [1, num_directions=16]",
        ),
        ([{"from_iteration": 5}, {"from_iteration": 5}], "phases: from_iteration must increase"),
    ],
)
def test_bad_phases_are_refused(phases, message):
    with pytest.raises(ConfigError) as err:
        from_mapping({"phases": phases})
    assert message in str(err.value)


@pytest.mark.parametrize("trigger", ["when_eval_above", "when_check_above"])
def test_an_evaluation_trigger_needs_the_evaluation(trigger):
    with pytest.raises(ConfigError, match=f"{trigger} needs the cheap evaluation"):
        from_mapping({"eval_every": 0, "phases": [{trigger: 100, "step_size": 0.1}]})
