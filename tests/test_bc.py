"""Behavioural cloning at the ship DQNs' decision interval: the config, the training box, the agent's hold."""

import gymnasium as gym
import numpy as np
import pytest
import torch
from conftest import write_dataset

import shipstudy
from shipstudy import config, states
from shipstudy.agents import bc, dqn, policies, task, training_situations
from shipstudy.demos import demonstrations
from shipstudy.errors import InputError
from shipstudy.sim import episode, world


def constant_net(p) -> dqn.QNetwork:
    """A classifier whose probabilities are ``p`` ``(3,)`` everywhere (zero weights, log-p biases)."""
    net = dqn.QNetwork(4, 3, (4,), world.OBSERVATION_LOW, world.OBSERVATION_HIGH)
    with torch.no_grad():
        for w in net.parameters():
            w.zero_()
        net.mlp[-1].bias.copy_(torch.log(torch.as_tensor(p, dtype=torch.float32)))
    return net


def test_config_takes_the_ship_dqns_decision_interval_and_records_it():
    cfg = bc.BCConfig()
    assert cfg.decision_interval == task.ShipTask().decision_interval == 5
    assert cfg.to_dict()["decision_interval"] == 5
    assert bc.BCConfig(**{**cfg.to_dict(), "decision_interval": 3.0}).decision_interval == 3
    for bad in (0, -5, 2.5, True):
        with pytest.raises(InputError, match="bc.decision_interval"):
            bc.BCConfig(decision_interval=bad)


def test_the_classifier_scales_by_the_experts_box_and_clips_into_it():
    rng = np.random.default_rng(0)
    phi = np.c_[rng.uniform(-15, 15, 3000), rng.uniform(-50, 50, 3000), rng.uniform(100, 4200, 3000),
                rng.uniform(-20, 20, 3000)].astype(np.float32)
    actions = np.where(phi[:, 1] < -10, 0, np.where(phi[:, 1] > 10, 2, 1))
    net, _ = bc.train_bc(phi, actions, bc.BCConfig(epochs=3), seed=0)
    np.testing.assert_allclose((net.centre - net.half_range).numpy(), phi.min(axis=0), rtol=1e-6)
    np.testing.assert_allclose((net.centre + net.half_range).numpy(), phi.max(axis=0), rtol=1e-6)
    outside = np.array([[27.0, 150.0, 0.0, -20.0], [-27.0, -120.0, 4200.0, 20.0]], np.float32)
    edge = bc.in_support(net, outside)
    np.testing.assert_allclose(edge, np.clip(outside, phi.min(axis=0), phi.max(axis=0)), rtol=1e-5)
    agent = policies.BCAgent(net, greedy=True)
    for x, e in zip(outside, edge):  # the agent meets a situation outside the box as its edge
        np.testing.assert_allclose(agent.probabilities(x), agent.probabilities(e))
        assert not np.allclose(net.q_values(x[None]), net.q_values(e[None]))
    with pytest.raises(ValueError, match="as many actions"):
        bc.train_bc(phi, actions[:-1], bc.BCConfig(epochs=1), seed=0)


def test_greedy_agent_decides_every_interval_as_the_q_agent_does():
    rng = np.random.default_rng(1)
    net = dqn.QNetwork(4, 3, (8,), world.OBSERVATION_LOW, world.OBSERVATION_HIGH)  # random weights: varied decisions
    obs = rng.uniform(world.OBSERVATION_LOW, world.OBSERVATION_HIGH, (37, 4)).astype(np.float32)
    clone = policies.BCAgent(net, greedy=True, decision_interval=5)
    reference = policies.QAgent(net, decision_interval=5)
    acts = [clone.act(x) for x in obs]
    assert acts == [reference.act(x) for x in obs]
    assert acts[::5] == net.greedy(obs[::5]).tolist()
    assert all(a == states.KEEP for i, a in enumerate(acts) if i % 5)
    clone.t = 3  # mid-interval; a new episode decides at once
    clone.reset(gym.make(shipstudy.ENV_ID))
    assert clone.act(obs[1]) == int(net.greedy(obs[1:2])[0])
    with pytest.raises(ValueError, match="decision_interval"):
        policies.BCAgent(net, decision_interval=0)


def test_drawn_decisions_follow_the_cloned_probabilities_and_keep_between():
    agent = policies.BCAgent(constant_net([0.3, 0.2, 0.5]), seed=0, decision_interval=3)
    acts = np.array([agent.act(np.zeros(4)) for _ in range(9000)])
    assert (acts[np.arange(9000) % 3 != 0] == states.KEEP).all()
    np.testing.assert_allclose(np.bincount(acts[::3], minlength=3) / 3000, [0.3, 0.2, 0.5], atol=0.03)


def test_the_agent_holds_the_rudder_window_between_decisions_at_sea():
    sc = training_situations.encounter(np.random.default_rng(3), n_vessels=1)
    sc.max_steps = 120
    env = gym.make(shipstudy.ENV_ID)
    obs, _ = env.reset(seed=4, options={"scenario": sc})
    agent = policies.BCAgent(constant_net([0.4, 0.2, 0.4]), decision_interval=5)
    agent.reset(env)
    rudder = [float(env.unwrapped.world.own_rudder[0])]
    for _ in range(sc.max_steps):
        obs, _, term, trunc, _ = episode.step(env, agent, obs)
        rudder.append(float(env.unwrapped.world.own_rudder[0]))
        if term or trunc:
            break
    moved = np.flatnonzero(np.diff(rudder) != 0)  # step k moved the rudder
    assert len(moved) >= 5 and (moved % 5 == 0).all()


def test_build_learns_the_actions_over_the_decision_interval(tmp_path, monkeypatch):
    root = write_dataset(tmp_path / "school", {f"run_{i:03d}": (9.0, 8.0) for i in range(1, 6)}, n_samples=130)
    prof = config.profile("quick")
    real, asked = demonstrations.expert_samples, []

    def samples(prof, split="train", mirror=False, delta=1):
        asked.append(delta)
        return real(prof, split, mirror, delta=delta, dataset_dir=root, path=tmp_path / f"demos-{delta}.npz")

    monkeypatch.setattr(demonstrations, "expert_samples", samples)
    cfg = bc.BCConfig(epochs=2, decision_interval=4)
    arrays, meta = bc.build({"bc": cfg.to_dict(), "seed": 0}, prof, progress=False)
    assert asked == [4, 4]
    _, train_acts, _ = real(prof, "train", True, delta=4, dataset_dir=root, path=tmp_path / "demos-4.npz")
    held_phi, held_acts, _ = real(prof, "held_out", delta=4, dataset_dir=root, path=tmp_path / "demos-4.npz")
    assert meta["samples"] == len(train_acts) == 2 * 4 * (130 - 4)
    assert meta["held_out_keep_share"] == pytest.approx(np.mean(held_acts == states.KEEP))
    net = dqn.q_network_from_arrays(arrays)
    assert meta["held_out_accuracy"] == pytest.approx(np.mean(net.greedy(bc.in_support(net, held_phi)) == held_acts))
    assert arrays["loss/epoch_loss"].shape == (2,)
