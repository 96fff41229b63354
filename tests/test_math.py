"""The numerical core, tested without Ray: update, normalizer, directions, policy."""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from ars_dist.directions import direction, directions, iteration_seeds, orthogonalized
from ars_dist.normalizer import RunningStat
from ars_dist.policy import LinearPolicy, dot
from ars_dist.update import ars_step, centered_ranks, top_indices, winsorized
from rlcore.seeds import distinct_seeds, seeds

CORE = [
    "config",
    "policy",
    "normalizer",
    "directions",
    "update",
    "rollout",
    "checkpoint",
    "coordinator",
]
SHARED = ["config", "files", "seeds", "envs", "metrics", "evaluation", "cli"]


def test_core_imports_without_ray():
    modules = [f"ars_dist.{m}" for m in CORE] + [f"rlcore.{m}" for m in SHARED]
    code = "import sys; sys.modules['ray'] = None\n" + "\n".join(f"import {m}" for m in modules)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_update_matches_hand_computed_two_direction_case():
    theta = np.zeros((1, 2))
    deltas = np.array([[[1.0, 0.0]], [[0.0, 1.0]]])
    r_plus, r_minus = np.array([3.0, 1.0]), np.array([1.0, 2.0])
    # sigma = std([3, 1, 1, 2]) = sqrt(0.6875); both kept: sum = (3-1)*d1 + (1-2)*d2 = [2, -1]
    step = ars_step(theta, deltas, r_plus, r_minus, step_size=0.1, top=2, sigma_rewards="all")
    sigma = np.sqrt(0.6875)
    assert step.sigma == pytest.approx(sigma)
    np.testing.assert_allclose(step.theta, [[0.1 / (2 * sigma) * 2, -0.1 / (2 * sigma)]])
    assert list(step.top) == [0, 1]


def test_update_top_b_uses_best_directions_and_their_sigma():
    theta = np.ones((1, 2))
    deltas = np.array([[[1.0, 0.0]], [[0.0, 1.0]]])
    r_plus, r_minus = np.array([3.0, 1.0]), np.array([1.0, 2.0])
    step = ars_step(theta, deltas, r_plus, r_minus, step_size=0.1, top=1, sigma_rewards="top")
    # direction 0 has max 3 > 2; sigma over its two rewards [3, 1] is 1.
    assert step.sigma == pytest.approx(1.0)
    np.testing.assert_allclose(step.theta, [[1 + 0.1 * 2, 1.0]])
    brs = ars_step(theta, deltas, r_plus, r_minus, step_size=0.1, top=2, sigma_rewards="none")
    np.testing.assert_allclose(brs.theta, [[1 + 0.1 / 2 * 2, 1 - 0.1 / 2]])


def test_centered_ranks_span_minus_half_to_half_in_order():
    ranks = centered_ranks(np.array([3.0, -100.0, 5.0, 5.0, 0.0]))
    np.testing.assert_allclose(ranks, [0, -0.5, 0.25, 0.5, -0.25])


def test_rank_fitness_step_depends_only_on_the_order_of_the_returns():
    rng = np.random.default_rng(3)
    theta, deltas = rng.normal(size=(2, 3)), rng.normal(size=(6, 2, 3))
    r_plus, r_minus = rng.normal(size=6), rng.normal(size=6)
    step = ars_step(theta, deltas, r_plus, r_minus, 0.1, 4, "all", "ranks")
    # any increasing map of the returns, such as a fall's -100 in place of the worst, changes nothing
    bent = np.exp(np.concatenate([r_plus, r_minus]))
    bent[np.argmin(bent)] = -100.0
    same = ars_step(theta, deltas, bent[:6], bent[6:], 0.1, 4, "all", "ranks")
    np.testing.assert_array_equal(step.theta, same.theta)
    assert list(step.top) == list(top_indices(r_plus, r_minus, 4))
    ranked = centered_ranks(np.concatenate([r_plus, r_minus]))
    by_hand = ars_step(theta, deltas, ranked[:6], ranked[6:], 0.1, 4, "all")
    np.testing.assert_array_equal(step.theta, by_hand.theta)
    assert not np.array_equal(step.theta, ars_step(theta, deltas, r_plus, r_minus, 0.1, 4, "all").theta)


def test_winsorized_returns_raise_only_the_low_outliers_to_a_robust_floor():
    returns = np.array([300.0, 302.0, 298.0, 304.0, 150.0])  # median 300, MAD 2
    floor = 300.0 - 3 * 1.4826 * 2
    np.testing.assert_allclose(winsorized(returns), [300, 302, 298, 304, floor])
    assert winsorized(returns, k=100.0)[-1] == 150.0
    same = np.array([5.0, 5.0, 5.0, -100.0])  # MAD 0: no scale to floor by, left as they are
    np.testing.assert_array_equal(winsorized(same), same)


def test_winsorized_fitness_is_the_paper_step_on_winsorized_returns():
    rng = np.random.default_rng(4)
    theta, deltas = rng.normal(size=(2, 3)), rng.normal(size=(6, 2, 3))
    r_plus, r_minus = 300 + rng.normal(size=6), 300 + rng.normal(size=6)
    r_minus[2] = 120.0  # a fall on direction 2's - side
    step = ars_step(theta, deltas, r_plus, r_minus, 0.1, 4, "all", "winsorized")
    floored = winsorized(np.concatenate([r_plus, r_minus]))
    assert floored[8] > 290 and np.array_equal(np.delete(floored, 8), np.delete(np.r_[r_plus, r_minus], 8))
    by_hand = ars_step(theta, deltas, floored[:6], floored[6:], 0.1, 4, "all")
    np.testing.assert_array_equal(step.theta, by_hand.theta)
    assert step.sigma == by_hand.sigma < ars_step(theta, deltas, r_plus, r_minus, 0.1, 4, "all").sigma / 10
    further = ars_step(theta, deltas, r_plus, r_minus, 0.1, 4, "all", "winsorized", winsor_k=50.0)
    lower = winsorized(np.concatenate([r_plus, r_minus]), k=50.0)
    assert lower[8] < floored[8]  # a floor further down leaves the fall more of its weight
    np.testing.assert_array_equal(
        further.theta, ars_step(theta, deltas, lower[:6], lower[6:], 0.1, 4, "all").theta
    )


def test_update_skips_when_all_rewards_equal():
    theta = np.full((2, 3), 0.5)
    step = ars_step(theta, np.ones((4, 2, 3)), np.zeros(4), np.zeros(4), 0.1, 2, "all")
    assert step.skipped and step.sigma == 0.0
    assert step.theta is theta


def test_top_indices_ties_keep_index_order():
    assert list(top_indices(np.array([1.0, 5.0, 5.0, 0.0]), np.array([2.0, 0.0, 0.0, 5.0]), 3)) == [1, 2, 3]


def test_normalizer_merge_equals_numpy_on_concatenated_data():
    rng = np.random.default_rng(0)
    parts = [rng.normal(size=(n, 5)) * rng.uniform(0.1, 10, 5) + 3 for n in (1, 7, 200, 33)]
    merged = RunningStat.empty(5)
    for p in parts:
        merged = merged.merge(RunningStat.of(p))
    data = np.concatenate(parts)
    assert merged.count == len(data)
    np.testing.assert_allclose(merged.mean, data.mean(axis=0), rtol=1e-12)
    np.testing.assert_allclose(merged.std, data.std(axis=0), rtol=1e-10)


def test_normalizer_guards_zero_and_undefined_std():
    assert (RunningStat.empty(3).std == 1).all()
    stat = RunningStat.of(np.array([[1.0, 2.0], [1.0, 4.0]]))
    np.testing.assert_allclose(stat.std, [1.0, 1.0])


def test_directions_are_pure_functions_of_seeds():
    d, e = iteration_seeds(7, 3, 5)
    d2, e2 = iteration_seeds(7, 3, 5)
    assert (d == d2).all() and (e == e2).all()
    assert len(set(d.tolist()) | set(e.tolist())) == 10
    assert not (iteration_seeds(7, 4, 5)[0] == d).all()
    assert not (seeds(7, 1, 3, 5) == d).all()
    np.testing.assert_array_equal(direction(d[0], (4, 24)), direction(d[0], (4, 24)))
    assert directions(d, (4, 24)).shape == (5, 4, 24)


def test_orthogonal_directions_are_orthogonal_in_blocks_of_thetas_size_and_keep_their_norms():
    deltas = directions(distinct_seeds(3, 10), (2, 3))  # h = 10 > d = 6: blocks of 6 and 4
    ortho = orthogonalized(deltas)
    flat, norms = ortho.reshape(10, 6), np.linalg.norm(deltas.reshape(10, 6), axis=1)
    np.testing.assert_allclose(np.linalg.norm(flat, axis=1), norms)
    for block in (flat[:6], flat[6:]):
        gram = block @ block.T
        np.testing.assert_allclose(gram, np.diag(np.diag(gram)), atol=1e-12)
    assert abs(flat[0] @ flat[6]) > 1e-3  # the blocks are independent
    np.testing.assert_allclose(ortho[[0, 6]], deltas[[0, 6]], rtol=1e-15)  # a block's first is its draw
    np.testing.assert_array_equal(orthogonalized(deltas), ortho)


def test_linear_policy_equals_normalized_formula():
    rng = np.random.default_rng(1)
    theta, mean, std = rng.normal(size=(4, 24)), rng.normal(size=24), rng.uniform(0.5, 2, 24)
    policy = LinearPolicy(theta, mean, std, -np.ones(4), np.ones(4))
    for _ in range(10):
        s = rng.normal(size=24) * 3
        expected = np.clip(theta @ ((s - mean) / std), -1, 1)
        np.testing.assert_allclose(policy.act(s), expected, rtol=1e-12, atol=1e-12)


def test_episode_seeds_are_distinct_words_of_the_seed_sequence():
    drawn = distinct_seeds(5, 200)
    assert len(set(drawn.tolist())) == 200
    np.testing.assert_array_equal(drawn, np.random.SeedSequence(5).generate_state(200, dtype=np.uint32))


def test_dot_is_tensordot():
    rng = np.random.default_rng(3)
    w, x, deltas = rng.normal(size=(4, 24)), rng.normal(size=24), rng.normal(size=(16, 4, 24))
    np.testing.assert_allclose(dot(w, x), w @ x, rtol=1e-12, atol=1e-12)
    weights = x[:16]
    np.testing.assert_allclose(dot(weights, deltas), np.tensordot(weights, deltas, 1), rtol=1e-12, atol=1e-12)
    assert dot(w, x).shape == (4,) and dot(weights, deltas).shape == (4, 24)


# The policy's action, the update and orthogonal directions, on random inputs of the walker's sizes,
# as one digest.
_DIGEST = """
import hashlib
import numpy as np
from ars_dist.policy import LinearPolicy
from ars_dist.directions import orthogonalized
from ars_dist.update import ars_step

rng = np.random.default_rng(0)
out = []
for _ in range(20):
    theta, mean, std = rng.normal(size=(4, 24)), rng.normal(size=24), rng.uniform(0.01, 2, size=24)
    policy = LinearPolicy(theta, mean, std, -np.ones(4), np.ones(4))
    out += [policy.act(obs) for obs in rng.normal(size=(50, 24))]
    deltas, r = rng.normal(size=(32, 4, 24)), rng.normal(size=(2, 32)) * 100
    out.append(ars_step(theta, deltas, r[0], r[1], 0.02, 16, "all", "returns").theta)
    out.append(orthogonalized(deltas))
print(hashlib.sha256(b"".join(a.tobytes() for a in out)).hexdigest())
"""


# An SSE-only and an AVX BLAS kernel without FMA, and numpy's own loops at the x86-64-v2 level,
# each against what this CPU gets by default (on other CPUs or BLAS builds some are no change).
OTHER_CPUS = [{"OPENBLAS_CORETYPE": "Nehalem"}, {"OPENBLAS_CORETYPE": "Sandybridge"}]
OTHER_CPUS += [{"NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4"}]


@pytest.mark.parametrize("cpu", OTHER_CPUS, ids=lambda env: "-".join(env.values()))
def test_training_arithmetic_is_the_same_bits_on_any_cpu(cpu):
    """A run is bit-identical on any machine (a cluster's nodes may differ), so the policy and
    the update must not depend on the kernels numpy and its BLAS pick for the CPU."""

    def digest(**env: str) -> str:
        done = subprocess.run(
            [sys.executable, "-c", _DIGEST], capture_output=True, text=True, env={**os.environ, **env}
        )
        assert done.returncode == 0, done.stderr
        return done.stdout.strip()

    assert digest(**cpu) == digest()


def test_the_averaged_answers_of_benchmarks_averaging_average_the_maps():
    import benchmarks.averaging as averaging

    rng = np.random.default_rng(0)
    low, high = -np.ones(2), np.ones(2)

    def random_policy() -> LinearPolicy:
        return LinearPolicy(rng.normal(size=(2, 3)), rng.normal(size=3), rng.uniform(0.5, 2, 3), low, high)

    policies = [random_policy()]
    same = averaging.candidates(policies * 5)
    obs = rng.normal(size=3)
    for name in ("iterate", "ema", "last20"):
        np.testing.assert_allclose(same[name].act(obs), policies[0].act(obs), rtol=1e-12)
    more = [random_policy() for _ in range(24)]
    policies += more
    got = averaging.candidates(policies)
    assert got["iterate"] is policies[-1]
    np.testing.assert_allclose(got["last20"].weights, np.mean([p.weights for p in policies[-20:]], axis=0))
    np.testing.assert_allclose(got["last20"].bias, np.mean([p.bias for p in policies[-20:]], axis=0))
    ema = 0.9**24 * policies[0].bias + sum(0.1 * 0.9 ** (24 - k) * p.bias for k, p in enumerate(more, 1))
    np.testing.assert_allclose(got["ema"].bias, ema)
    assert policies[-1].weights is not got["ema"].weights  # the iterate is left as it was


def test_benchmarks_direction_signal_splits_a_step_into_its_falls_and_the_rest():
    import benchmarks.direction_signal as signal

    # two sets of 4 directions (b = 2): set 0's best pair (direction 2) fell on its - side;
    # set 1 has no fall, and its r+ - r- are set 0's upright ones
    r = {
        "plus": np.array([[300.0, 290.0, 305.0, 280.0], [301.0, 292.0, 299.0, 281.0]]),
        "minus": np.array([[296.0, 293.0, 150.0, 284.0], [297.0, 295.0, 299.0, 285.0]]),
        "fell_plus": np.zeros((2, 4), bool),
        "fell_minus": np.array([[False, False, True, False], [False] * 4]),
    }
    fell = signal.per_set(r, 0, 2)
    assert fell["falls"] == 1 and fell["selected_with_a_fall"] == 1
    assert fell["their_share_of_the_step"] == pytest.approx(155**2 / (155**2 + 4**2))
    assert fell["sigma_all"] == pytest.approx(np.r_[r["plus"][0], r["minus"][0]].std())
    assert fell["sigma_top"] == pytest.approx(np.std([305.0, 300.0, 150.0, 296.0]))
    assert fell["sigma_upright"] == pytest.approx(np.r_[r["plus"][0], r["minus"][0][[0, 1, 3]]].std())
    upright = signal.per_set(r, 1, 2)
    assert upright["selected_with_a_fall"] == 0 and upright["their_share_of_the_step"] == 0
    across = signal.across_sets(r, 2)
    assert across["reliability_upright_pairs"] == pytest.approx(1.0)  # directions 0, 1, 3: 4, -3, -4
    assert across["reliability_all_pairs"] < 0.5
    assert across["top_overlap"] == 1.0 and across["top_overlap_by_chance"] == 0.5
    # orthonormal directions: a step's cosine is its weights'; set 0's fall takes over its step
    steps = signal.reproducibility(r | {"deltas": np.eye(4).reshape(4, 2, 2)}, 2)
    assert steps["upright"] == pytest.approx(1.0)
    assert steps["returns"] == pytest.approx(4 / np.hypot(4, 155))
    assert signal.main(["pretrained", "--sets", "1"]) == 2
    assert signal.main(["pretrained", "--top", "40"]) == 2


def test_momentum_averages_the_steps_and_zero_is_the_paper_step():
    rng = np.random.default_rng(5)
    theta, deltas = rng.normal(size=(2, 3)), rng.normal(size=(6, 2, 3))
    r_plus, r_minus = rng.normal(size=6), rng.normal(size=6)
    paper = ars_step(theta, deltas, r_plus, r_minus, 0.1, 4, "all")
    np.testing.assert_array_equal(paper.theta, theta + paper.velocity)  # the step it took
    zero = ars_step(theta, deltas, r_plus, r_minus, 0.1, 4, "all", momentum=0.0, velocity=np.ones((2, 3)))
    np.testing.assert_array_equal(zero.theta, paper.theta)  # beta 0 ignores the velocity
    before = rng.normal(size=(2, 3))
    step = ars_step(theta, deltas, r_plus, r_minus, 0.1, 4, "all", momentum=0.75, velocity=before)
    expected = 0.75 * before + 0.25 * paper.velocity
    np.testing.assert_allclose(step.velocity, expected, rtol=1e-12)
    np.testing.assert_array_equal(step.theta, theta + step.velocity)
    flat = ars_step(theta, deltas, np.ones(6), np.ones(6), 0.1, 4, "all", momentum=0.75, velocity=before)
    assert flat.skipped and flat.theta is theta and flat.velocity is before  # sigma 0: nothing moves


def test_benchmarks_step_quality_pairs_each_draw_with_the_same_draw_under_a_change(tmp_path):
    import yaml

    import benchmarks.step_quality as quality
    from tests.conftest import TINY

    config = tmp_path / "tiny.yaml"
    config.write_text(yaml.safe_dump({**TINY, "max_episode_steps": 30}))
    state, cfg = quality.start(f"zero:{config}")
    one = dataclasses.replace(cfg, num_directions=1, top_directions=1)
    # one direction is its own orthogonal set: the same draws give the same steps
    orthogonal = dataclasses.replace(one, orthogonal_directions=True)
    np.testing.assert_allclose(quality.steps(state, orthogonal, 2), quality.steps(state, one, 2), rtol=1e-12)
    gaussian = quality.steps(state, cfg, 2)
    assert not np.allclose(gaussian[0], gaussian[1])
    assert not np.allclose(
        quality.steps(state, dataclasses.replace(cfg, orthogonal_directions=True), 2), gaussian
    )
    out = tmp_path / "quality.json"
    argv = [f"zero:{config}", "--draws", "4", "--vs", "top_directions=1,4", "--json", str(out)]
    assert quality.main(argv) == 0
    (row,) = json.loads(out.read_text())["rows"]
    assert (row["h"], row["b"], row["theta_size"]) == (4, 2, 96)
    assert [c["change"] for c in row["changes"]] == [{"top_directions": 1}, {"top_directions": 4}]
    for c in row["changes"]:
        assert c["gain"] == pytest.approx(c["share"] - row["share"])  # the same pairs, paired
    assert row["length"] > 0 and row["changes"][0]["length_ratio"] != 1.0
    assert quality.main([f"zero:{config}", "--draws", "2"]) == 2
    assert quality.main([f"zero:{config}", "--vs", "top_directions=9"]) == 2  # b > h: refused


def test_benchmarks_step_quality_flattens_the_default_and_names_its_flag_in_a_bad_change(capsys):
    import benchmarks.step_quality as quality
    from ars_dist.config import from_mapping

    assert quality.main(["zero:default", "--vs", "no_such_key=1"]) == 2
    assert capsys.readouterr().err == "error: --vs: 'no_such_key' is not a config key a grid can vary\n"
    # the default (phases, restarts) flattens to the config of its first phase, which a change validates on
    _, default = quality.start("zero:default")
    assert (default.phases, default.reward_clip) == ((), 1.0)
    assert from_mapping({"top_directions": 8}, base=default, source="--vs").top == 8
