"""The DQN agent: network, action table, target-network protocol, TD step, determinism, CLI, resume."""

from __future__ import annotations

import argparse
import hashlib
import itertools
import json
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

from ars_dist.rollout import LocalPool
from dqn import checkpoint, evaluate
from dqn.actions import action_index, action_table
from dqn.agent import Agent
from dqn.config import DQNConfig, from_mapping, load_config
from dqn.metrics import COLUMNS, read_metrics
from dqn.network import QNetwork, numpy_layers
from dqn.policy import GreedyPolicy
from dqn.replay import Batch
from dqn.run import main as run_main
from tests.conftest import run_cli

torch.set_num_threads(1)
# Short episodes: an episode is ~40 ms, a CLI run is dominated by starting Ray.
TINY = {"max_episode_steps": 40, "episodes": 4, "batch_episodes": 2, "checkpoint_every": 2}
TINY_REPLAY = {
    **TINY,
    "variant": "replay",
    "learning_starts": 10,
    "replay_batch_size": 8,
    "target_update_steps": 25,
}


def tiny(**values) -> DQNConfig:
    return from_mapping({**TINY, **values})


def test_network_shapes_and_activations():
    net = QNetwork(24, 81, 55, torch.Generator().manual_seed(0))
    shapes = [tuple(p.shape) for p in net.parameters()]
    assert shapes == [(55, 24), (55,), (55, 55), (55,), (81, 55), (81,)]
    x = torch.randn(7, 24, generator=torch.Generator().manual_seed(1))
    (w1, b1), (w2, b2), (w3, b3) = [(layer.weight, layer.bias) for layer in net.linears()]
    expected = torch.tanh(torch.tanh(x @ w1.T + b1) @ w2.T + b2) @ w3.T + b3
    assert net(x).shape == (7, 81) and net(x[0]).shape == (81,)
    torch.testing.assert_close(net(x), expected)
    # tanh hidden layers saturate: a huge input cannot push Q past sum|w3| + |b3|; the output is linear.
    bound = w3.abs().sum(1) + b3.abs()
    assert (net(1e6 * x).abs() <= bound + 1e-4).all()
    greedy = GreedyPolicy(numpy_layers(net), bins=3)
    np.testing.assert_allclose(
        greedy.q_values(x[0].numpy()), net(x[0]).detach().numpy(), rtol=1e-5, atol=1e-6
    )
    assert greedy.act(x[0].numpy()).tolist() == action_table(3)[int(net(x[0]).argmax())].tolist()


def test_action_table_is_the_documented_grid():
    table = action_table(3)
    assert table.shape == (81, 4) and table.dtype == np.float32
    assert len({tuple(row) for row in table}) == 81
    assert {tuple(row) for row in table} == set(itertools.product((-1.0, 0.0, 1.0), repeat=4))
    assert table[0].tolist() == [-1, -1, -1, -1] and table[1].tolist() == [-1, -1, -1, 0]
    assert table[40].tolist() == [0, 0, 0, 0] and table[80].tolist() == [1, 1, 1, 1]
    for k, digits in enumerate(itertools.product(range(3), repeat=4)):
        assert action_index(digits, 3) == k
    fine = action_table(5)
    assert fine.shape == (625, 4) and len({tuple(r) for r in fine}) == 625
    assert sorted(set(fine[:, 0].tolist())) == [-1.0, -0.5, 0.0, 0.5, 1.0]


def _params(net: torch.nn.Module) -> list[torch.Tensor]:
    return [p.detach().clone() for p in net.parameters()]


def _same(a: list[torch.Tensor], b: list[torch.Tensor]) -> bool:
    return all(torch.equal(x, y) for x, y in zip(a, b, strict=True))


def test_paper_target_is_frozen_within_a_batch_and_synced_at_its_start(monkeypatch):
    agent = Agent(tiny(batch_episodes=2, learning_rate=0.05))
    synced_at, sync = [], agent.sync_target
    monkeypatch.setattr(agent, "sync_target", lambda: (synced_at.append(agent.episode), sync()))
    start = _params(agent.q)
    agent.train(1)
    assert _same(_params(agent.target), start) and not _same(_params(agent.q), start)
    agent.train(1)  # still batch 0: Q_ stays the copy from the batch start
    assert _same(_params(agent.target), start)
    end_of_batch = _params(agent.q)
    agent.train(1)  # batch 1 starts: Q_ <- Q, then stays put while Q learns
    assert _same(_params(agent.target), end_of_batch) and not _same(_params(agent.q), end_of_batch)
    agent.train(2)
    assert synced_at == [0, 2, 4]
    assert not any(p.requires_grad for p in agent.target.parameters())


def test_replay_target_syncs_every_target_update_steps(monkeypatch):
    agent = Agent(from_mapping(TINY_REPLAY))
    synced_at, sync = [], agent.sync_target
    monkeypatch.setattr(agent, "sync_target", lambda: (synced_at.append(agent.env_steps), sync()))
    steps = sum(r.length for r in agent.train(3))
    assert synced_at == list(range(25, steps + 1, 25))
    assert agent.grad_steps == steps - 9  # the first step once the buffer holds learning_starts=10


def _transition(agent: Agent, done: float, reward: float = 1.0) -> Batch:
    g = torch.Generator().manual_seed(3)
    return Batch(
        torch.randn(1, 24, generator=g),
        torch.tensor([5]),
        torch.tensor([reward]),
        torch.randn(1, 24, generator=g),
        torch.tensor([done]),
    )


@pytest.mark.parametrize("done", [1.0, 0.0])
def test_a_td_step_is_the_studys_update_and_moves_q_toward_the_target(done):
    agent = Agent(tiny(optimizer="sgd", learning_rate=0.01, gamma=0.9))
    agent.target.output.bias.data += 2.0  # Q_ differs from Q, so the test sees which one bootstraps
    batch = _transition(agent, done)
    target = 1.0 + (1 - done) * 0.9 * float(agent.target(batch.next_obs).max())
    assert float(agent.td_target(batch)) == pytest.approx(target, rel=1e-6)
    q_sa = agent.q(batch.obs)[0, 5]
    grads = torch.autograd.grad(q_sa, list(agent.q.parameters()))
    before, error = _params(agent.q), target - q_sa.item()
    loss = agent.learn(batch)
    assert loss == pytest.approx(0.5 * error**2, rel=1e-5)
    # theta <- theta + alpha * (r + gamma * max Q_(s', a') - Q(s, a)) * grad Q(s, a)
    for new, old, grad in zip(agent.q.parameters(), before, grads, strict=True):
        torch.testing.assert_close(new.detach(), old + 0.01 * error * grad)
    assert abs(target - agent.q(batch.obs)[0, 5].item()) < abs(error)


@pytest.mark.parametrize("values", [TINY, TINY_REPLAY], ids=["paper", "replay"])
def test_seeded_runs_are_reproducible(values):
    runs = [Agent(from_mapping({**values, "seed": seed, "double_dqn": True})) for seed in (7, 7, 8)]
    rows = [[row[:-1] for row in agent.train(3)] for agent in runs]  # all but wall_seconds
    assert rows[0] == rows[1] and rows[0] != rows[2]
    assert _same(_params(runs[0].q), _params(runs[1].q)) and not _same(_params(runs[0].q), _params(runs[2].q))
    assert _same(_params(runs[0].target), _params(runs[1].target))


def test_checkpoint_round_trip_resumes_bit_identically(tmp_path):
    cfg = from_mapping(TINY_REPLAY)
    whole, first = Agent(cfg), Agent(cfg)
    expected = [row[:-1] for row in whole.train(4)[2:]]
    first.train(2)
    checkpoint.save(tmp_path / "c.pt", first.state_dict(), cfg)
    state, loaded_cfg = checkpoint.load(tmp_path / "c.pt")  # weights_only=True inside
    second = Agent(loaded_cfg)
    second.load_state_dict(state)
    assert [row[:-1] for row in second.train(2)] == expected
    assert _same(_params(second.q), _params(whole.q)) and second.env_steps == whole.env_steps
    assert not list(tmp_path.glob(".*.tmp"))


def test_the_greedy_policy_pickles_and_runs_on_the_shared_pool():
    agent = Agent(tiny())
    policy = pickle.loads(pickle.dumps(GreedyPolicy(numpy_layers(agent.q), 3)))
    pool = LocalPool("BipedalWalker-v3")
    episodes = pool.run_episodes(policy, [1, 1])
    assert episodes[0] == episodes[1] and 0 < episodes[0].steps <= 1600


@pytest.fixture(scope="module")
def cli_run(ray_address, tmp_path_factory) -> Path:
    """A 2-episode run through the CLI, then --resume to 4: real Ray, one actor."""
    tmp = tmp_path_factory.mktemp("dqn")
    config = tmp / "tiny.yaml"
    config.write_text(yaml.safe_dump(TINY))
    run_dir = tmp / "run"
    first = run_cli(
        "dqn.run", "--config", str(config), "--episodes", "2", "--out", str(run_dir), "--address", ray_address
    )
    assert first.returncode == 0, first.stderr
    assert "DQN: 100%" in first.stderr and "training actor pid" in first.stderr
    second = run_cli(
        "dqn.run", "--resume", str(run_dir), "--episodes", "4", "--no-progress", "--address", ray_address
    )
    assert second.returncode == 0, second.stderr
    assert "4 episodes (2 this session" in second.stdout
    return run_dir


def test_the_cli_trains_resumes_and_matches_an_in_process_run(cli_run):
    assert {p.name for p in cli_run.iterdir()} >= {"config.yaml", "metrics.csv", "checkpoint.pt"}
    rows = read_metrics(cli_run / "metrics.csv")
    assert tuple(rows[0]) == COLUMNS and [int(r["episode"]) for r in rows] == [1, 2, 3, 4]
    assert 0 < int(rows[0]["length"]) <= 40 and float(rows[3]["wall_seconds"]) > float(
        rows[0]["wall_seconds"]
    )
    stored = torch.load(cli_run / "checkpoint.pt", weights_only=True)
    reference = Agent(tiny())
    reference.train(4)
    for name, tensor in reference.q.state_dict().items():
        assert torch.equal(stored["agent"]["q"][name], tensor), name
    assert load_config(str(cli_run / "config.yaml")) == tiny(episodes=2)  # as the run was started
    assert json.loads(stored["config"])["episodes"] == 4


def test_evaluate_scores_the_greedy_policy_on_the_worker_pool(cli_run, tmp_path, capsys):
    from ars_dist.pool import WorkerPool

    out = tmp_path / "eval.json"
    args = evaluate.parser().parse_args([str(cli_run), "--episodes", "2", "--json", str(out)])
    path = evaluate.resolve(args.target)
    policy, cfg = evaluate.load_policy(path)
    pool = WorkerPool(2, cfg.env_id)  # Ray workers unpickle the numpy policy
    assert evaluate.score(args, path, policy, cfg, pool) == 0
    pool.close()
    assert "2 episodes, mean" in capsys.readouterr().out
    record = json.loads(out.read_text())
    assert record["variant"] == "paper" and len(record["episodes"]) == 2


def _snapshot(folder: Path) -> dict[str, str]:
    return {
        str(p): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*")) if p.is_file()
    }


BAD = [
    (["--episodes", "0"], "--episodes: must be >= 1"),
    (["--variant", "rainbow"], "--variant: invalid choice: 'rainbow'"),
    (["--config", "nope"], "neither a bundled config"),
    (["--config", "{cfg:bins: 1}"], "bins: must be in [2, 8]"),
    (["--config", "{cfg:learning_rate: -1}"], "learning_rate: must be > 0"),
    (["--config", "{cfg:gama: 0.9}"], "unknown key 'gama'"),
    (["--config", "{cfg:variant: rainbow}"], "variant: must be one of paper, replay"),
    (["--config", "{cfg:hidden: 5.5}"], "hidden: expected int, got float"),
    (["--config", "{cfg:epsilon_min: 0.5\nepsilon_start: 0.1}"], "epsilon_min: must be <= epsilon_start"),
    (["--config", "{cfg:env_id: CartPole-v1}"], "Discrete action space"),
    (["--config", "{cfg:bins: [3}"], "malformed YAML"),
    (["--resume", "{run}", "--seed", "3"], "--resume continues a run with its own config"),
    (["--resume", "{run}", "--episodes", "1"], "--episodes: 1 is below the 4"),
    (["--resume", "{tmp}/nothing"], "no such checkpoint file"),
    (["--resume", "{corrupt}"], "corrupt or truncated checkpoint"),
    (["--resume", "{foreign}"], "not a dqn checkpoint"),
    (["--resume", "{pickled}"], "holds objects other than tensors and plain data; refused"),
    (["--out", "{run}"], "already holds a run"),
]


def _resolve(args: list[str], run: Path, tmp: Path) -> list[str]:
    (tmp / "corrupt").mkdir()
    (tmp / "corrupt" / "checkpoint.pt").write_bytes((run / "checkpoint.pt").read_bytes()[:300])
    for name, content in (
        ("foreign", {"theta": torch.zeros(3)}),
        ("pickled", {"agent": argparse.Namespace()}),
    ):
        (tmp / name).mkdir()
        torch.save(content, tmp / name / "checkpoint.pt")
    out = []
    for a in args:
        if a.startswith("{cfg:"):
            (tmp / "bad.yaml").write_text(a[5:-1])
            a = str(tmp / "bad.yaml")
        folders = {name: tmp / name for name in ("corrupt", "foreign", "pickled")}
        out.append(a.format(run=run, tmp=tmp, **folders))
    return out


@pytest.mark.parametrize(("args", "message"), BAD, ids=[m for _, m in BAD])
def test_bad_input_is_one_line_exit_2_and_changes_nothing(
    cli_run, tmp_path, monkeypatch, capsys, args, message
):
    # In process (the subprocess wiring is the test below): each case costs milliseconds, not a Python start.
    monkeypatch.chdir(tmp_path)
    argv = _resolve(args, cli_run, tmp_path)
    before = _snapshot(cli_run), _snapshot(tmp_path)
    try:
        code = run_main(argv)
    except SystemExit as exit_:
        code = exit_.code
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0], lines
    assert (_snapshot(cli_run), _snapshot(tmp_path)) == before and not (tmp_path / "runs").exists()


def test_bad_input_through_the_cli(tmp_path, monkeypatch):
    # From another folder `-m dqn.run` needs the checkout on the path until the editable install maps dqn.
    monkeypatch.setenv("PYTHONPATH", str(Path(__file__).resolve().parents[1]))
    done = run_cli("dqn.run", "--config", "nope", cwd=tmp_path)
    assert done.returncode == 2 and done.stderr.strip().splitlines() == [
        "error: --config: 'nope' is neither a bundled config (paper, replay) nor a YAML file"
    ]
    done = run_cli("dqn.evaluate", str(tmp_path), cwd=tmp_path)
    assert done.returncode == 2 and "no such checkpoint file" in done.stderr


def test_the_greedy_policy_needs_neither_torch_nor_ray():
    code = "import sys; sys.modules['torch'] = sys.modules['ray'] = None; import dqn.policy"
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=Path(__file__).resolve().parents[1], capture_output=True
    )
    assert done.returncode == 0, done.stderr.decode()
