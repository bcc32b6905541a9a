"""The DQN: it learns a tiny task whose optimal Q is known, its parts against slow references, seeding."""

from dataclasses import replace

import numpy as np
import pytest
import torch

from shipstudy.agents import corridor, dqn, plots as agent_plots, replay

CORRIDOR_LENGTH, STEP_COST, GAMMA = 6, 0.01, 0.9


def corridor_config(**kw) -> dqn.DQNConfig:
    base = dict(total_steps=2400, n_envs=8, hidden=(32,), learning_starts=160, buffer_size=4000, batch_size=64,
                train_frequency=2, target_update_interval=160, gamma=GAMMA, learning_rate=3e-3,
                temperature_start=1.0, temperature_end=0.02, seed=0)
    return dqn.DQNConfig(**{**base, **kw})


def exact_corridor_q() -> np.ndarray:
    """Optimal Q of the corridor by value iteration on its (deterministic) model, ``(length, 3)``."""
    L = CORRIDOR_LENGTH
    v = np.zeros(L)
    for _ in range(500):
        q = np.empty((L, 3))
        for s in range(L):
            for a in range(3):
                s2 = min(max(s + a - 1, 0), L - 1)
                q[s, a] = 1.0 if s2 == L - 1 else -STEP_COST + GAMMA * v[s2]
        v = q.max(axis=1)
    return q


@pytest.mark.parametrize("n_step, exploration", [(1, "boltzmann"), (3, "epsilon")])
def test_dqn_learns_the_corridor_optimal_policy_and_values(n_step, exploration):
    env = corridor.Corridor(n_envs=8, length=CORRIDOR_LENGTH, step_cost=STEP_COST)
    result = dqn.train(env, corridor_config(n_step=n_step, exploration=exploration,
                                            epsilon_end=0.05), progress=False)
    cells = np.arange(CORRIDOR_LENGTH - 1, dtype=np.float32)[:, None]  # the last cell is terminal
    q = result.q_network.q_values(cells)
    exact = exact_corridor_q()[:-1]
    assert (q.argmax(axis=1) == 2).all()  # "right" everywhere
    np.testing.assert_allclose(q[:, 2], exact[:, 2], atol=0.08)  # the value of the optimal action
    assert np.isfinite(result.losses["loss"]).all() and len(result.losses["loss"]) > 0
    assert result.episodes["success"][-20:].all()


def test_same_seed_same_network_other_seed_differs():
    def weights(seed):
        env = corridor.Corridor(n_envs=4, length=CORRIDOR_LENGTH)
        res = dqn.train(env, corridor_config(total_steps=400, n_envs=4, learning_starts=40, seed=seed),
                        progress=False)
        return np.concatenate([p.detach().numpy().ravel() for p in res.q_network.parameters()])

    a, b, c = weights(1), weights(1), weights(2)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_checkpoint_round_trip_gives_the_same_q_values():
    env = corridor.Corridor(n_envs=4)
    res = dqn.train(env, corridor_config(total_steps=200, n_envs=4, learning_starts=40), progress=False)
    arrays = dqn.to_arrays(res)
    net = dqn.q_network_from_arrays(arrays)
    x = np.linspace(-1, 8, 40, dtype=np.float32)[:, None]
    np.testing.assert_array_equal(net.q_values(x), res.q_network.q_values(x))
    assert set(dqn.curves_from_arrays(arrays, "episode")) == set(res.episodes)


def test_observation_scaling_maps_the_box_to_unit_interval():
    net = dqn.QNetwork(2, 3, (4,), obs_low=np.array([0.0, -180.0]), obs_high=np.array([4200.0, 180.0]))
    x = torch.tensor([[0.0, -180.0], [4200.0, 180.0], [2100.0, 0.0]])
    np.testing.assert_allclose(((x - net.centre) / net.half_range).numpy(), [[-1, -1], [1, 1], [0, 0]])


def nstep_reference(steps, n, gamma):
    """Per-environment lists: every pending (obs, action) collects ``gamma^k r``; slow and plain."""
    pending, out = {}, []
    for obs, act, rew, nxt, ended, term, learn, disc in steps:
        for i in range(len(act)):
            if not learn[i]:
                continue
            queue = pending.setdefault(i, [])
            queue.append([obs[i].tolist(), int(act[i]), 0.0, 1.0])
            for p in queue:
                p[2] += p[3] * rew[i]
                p[3] *= gamma if disc is None else disc[i]
            if ended[i]:
                out += [(p[0], p[1], p[2], nxt[i].tolist(), bool(term[i]), p[3]) for p in queue]
                pending[i] = []
            elif len(queue) == n:
                p = queue.pop(0)
                out.append((p[0], p[1], p[2], nxt[i].tolist(), False, p[3]))
    return out


@pytest.mark.parametrize("n, own_discounts", [(1, False), (3, False), (3, True)])
def test_nstep_collector_matches_the_plain_reference(n, own_discounts):
    rng = np.random.default_rng(0)
    B, gamma = 5, 0.9
    steps = []
    for _ in range(150):
        ended = rng.uniform(size=B) < 0.15
        disc = gamma ** rng.integers(1, 6, B) if own_discounts else None  # steps of 1-5 seconds
        steps.append((rng.normal(size=(B, 2)).astype(np.float32), rng.integers(0, 3, B), rng.normal(size=B),
                      rng.normal(size=(B, 2)).astype(np.float32), ended, ended & (rng.uniform(size=B) < 0.5),
                      rng.uniform(size=B) < 0.8, disc))
    collector = replay.NStepCollector(n, gamma, B, 2)
    got = []
    for s in steps:
        got += list(zip(*[x.tolist() for x in collector.push(*s)]))
    want = nstep_reference(steps, n, gamma)
    key = lambda t: (t[0], t[1])  # noqa: E731
    got, want = sorted(got, key=key), sorted(want, key=key)
    assert len(got) == len(want) > 100
    for g, w in zip(got, want):
        np.testing.assert_allclose(g[0], w[0])
        assert g[1] == w[1] and g[4] == w[4]
        np.testing.assert_allclose([g[2], g[5]], [w[2], w[5]], rtol=1e-9)
        np.testing.assert_allclose(g[3], w[3])


def test_boltzmann_samples_the_softmax_and_epsilon_the_mixture():
    rng = np.random.default_rng(0)
    q = np.tile([[1.0, 0.0, -1.0]], (200_000, 1))
    freq = np.bincount(dqn.explore(q, 0.5, "boltzmann", rng), minlength=3) / len(q)
    softmax = np.exp(q[0] / 0.5) / np.exp(q[0] / 0.5).sum()
    np.testing.assert_allclose(freq, softmax, atol=0.005)
    freq = np.bincount(dqn.explore(q, 0.3, "epsilon", rng), minlength=3) / len(q)
    np.testing.assert_allclose(freq, [0.7 + 0.1, 0.1, 0.1], atol=0.005)
    with pytest.raises(ValueError, match="exploration"):
        dqn.explore(q, 0.1, "greedy", rng)


def test_exploration_schedules_end_points():
    cfg = dqn.DQNConfig(total_steps=1000, exploration_fraction=0.5, temperature_start=1.0, temperature_end=0.01)
    assert dqn.exploration_value(cfg, 0) == pytest.approx(1.0)
    assert dqn.exploration_value(cfg, 250) == pytest.approx(0.1)  # geometric: halfway in log
    assert dqn.exploration_value(cfg, 500) == pytest.approx(0.01) == dqn.exploration_value(cfg, 900)
    eps = dqn.DQNConfig(total_steps=1000, exploration="epsilon", epsilon_start=1.0, epsilon_end=0.0)
    assert dqn.exploration_value(eps, 250) == pytest.approx(0.5)


def test_replay_buffer_overwrites_the_oldest():
    buf = replay.ReplayBuffer(4, 1)
    for k in range(3):
        x = np.full((2, 1), k, np.float32)
        buf.add(x, np.full(2, k), np.full(2, k), x, np.zeros(2), np.ones(2))
    assert buf.size == 4
    assert sorted(buf.actions.tolist()) == [1, 1, 2, 2]


def test_learning_curve_bins_by_step():
    episodes = {"step": np.array([10, 20, 60, 90, 100]), "return": np.array([1.0, 3.0, 5.0, 7.0, 9.0]),
                "success": np.array([0, 1, 1, 1, 0], bool), "collided": np.array([1, 0, 0, 0, 0], bool),
                "left_channel": np.zeros(5, bool)}
    c = agent_plots.learning_curve(episodes, n_bins=2)  # bins (0, 50], (50, 100]
    assert c["step"].tolist() == [50, 100] and c["episodes"].tolist() == [2, 3]
    np.testing.assert_allclose(c["return"], [2.0, 7.0])
    np.testing.assert_allclose(c["success"], [0.5, 2 / 3])
    np.testing.assert_allclose(c["collision"], [0.5, 0.0])


def test_validation_keeps_the_best_network():
    seen, scores = [], iter([0.2, 0.9, 0.5, 0.9 - 1e-9, 0.3, 0.0, 0.0])

    def validate(net):
        seen.append({k: v.clone() for k, v in net.state_dict().items()})
        return next(scores)

    env = corridor.Corridor(n_envs=4)
    res = dqn.train(env, corridor_config(total_steps=400, n_envs=4, learning_starts=40, validation_interval=80),
                    progress=False, validate=validate)
    assert len(seen) == len(res.validation["score"]) == 5  # every 80 of 400 learner steps (the last at the end)
    np.testing.assert_allclose(res.validation["score"], [0.2, 0.9, 0.5, 0.9 - 1e-9, 0.3])
    np.testing.assert_array_equal(res.validation["step"], [80, 160, 240, 320, 400])
    for k, v in res.q_network.state_dict().items():
        torch.testing.assert_close(v, seen[1][k])  # the second validation scored best
        torch.testing.assert_close(res.last_network.state_dict()[k], seen[-1][k])
    assert not all(torch.equal(v, seen[-1][k]) for k, v in res.q_network.state_dict().items())
    again = dqn.train(env, corridor_config(total_steps=400, n_envs=4, learning_starts=40, validation_interval=80),
                      progress=False, validate=lambda net: 1.0)  # every one ties: the last is kept
    assert again.last_network is None and again.validation["score"].tolist() == [1.0] * 5


def joint_pass_td_update(q_net, target, optimizer, batch, config):
    """The textbook update: Q(s, .) and Q(s', .) in one pass with gradients, the plain Adam and clipping."""
    obs, actions, rewards, next_obs, terminal, discount = batch
    n = len(actions)
    q_both = q_net(torch.cat([obs, next_obs]))
    with torch.no_grad():
        next_value = target(next_obs).gather(1, q_both[n:].argmax(dim=1, keepdim=True)).squeeze(1)
        next_value = torch.where(terminal > 0, torch.full_like(next_value, config.terminal_value), next_value)
        td_target = rewards + discount * next_value
    q = q_both[:n].gather(1, actions.unsqueeze(1)).squeeze(1)
    loss = torch.nn.functional.smooth_l1_loss(q, td_target)
    optimizer.zero_grad()
    loss.backward()
    torch.nn.utils.clip_grad_norm_(q_net.parameters(), config.max_grad_norm, foreach=False)
    optimizer.step()


def test_td_update_is_the_joint_pass_bit_for_bit():
    cfg = dqn.DQNConfig(max_grad_norm=0.5)  # small enough that clipping acts
    nets = []
    for update, foreach in ((dqn.td_update, True), (joint_pass_td_update, False)):
        torch.manual_seed(0)
        q = dqn.QNetwork(4, 3, (64, 64), np.zeros(4, np.float32), np.ones(4, np.float32))
        target = dqn.QNetwork(4, 3, (64, 64), np.zeros(4, np.float32), np.ones(4, np.float32))
        opt = torch.optim.Adam(q.parameters(), lr=1e-2, foreach=foreach)
        g = torch.Generator().manual_seed(1)
        for _ in range(100):
            batch = (torch.rand(128, 4, generator=g), torch.randint(0, 3, (128,), generator=g),
                     torch.randn(128, generator=g), torch.rand(128, 4, generator=g),
                     (torch.rand(128, generator=g) < 0.1).float(), torch.full((128,), 0.95))
            update(q, target, opt, batch, cfg)
        nets.append(torch.cat([p.detach().flatten() for p in q.parameters()]))
    assert not torch.equal(nets[0], torch.cat([p.detach().flatten() for p in target.parameters()]))
    assert torch.equal(nets[0], nets[1])


# --- the ensemble: several learners as one batched computation ------------------------------------------------


class LateCorridor(corridor.Corridor):
    """The corridor whose first ``late`` steps are not learned from (``info["learn"]`` False), so that its
    learner's replay buffer fills later than another's."""

    def __init__(self, late: int, **kw):
        super().__init__(**kw)
        self.late, self.t = late, 0

    def step(self, actions):
        out = super().step(actions)
        self.t += 1
        out[4]["learn"] = np.full(self.n_envs, self.t > self.late)
        return out


def same_training(a: dqn.TrainResult, b: dqn.TrainResult) -> None:
    """Weights, curves, losses and validations equal bit for bit (and the last network, if kept)."""
    x, y = dqn.to_arrays(a), dqn.to_arrays(b)
    assert x.keys() == y.keys()
    for key in x:
        np.testing.assert_array_equal(x[key], y[key], err_msg=key)
    assert (a.last_network is None) == (b.last_network is None)
    if a.last_network is not None:
        for k, v in a.last_network.state_dict().items():
            assert torch.equal(v, b.last_network.state_dict()[k]), k


@pytest.mark.parametrize("n_step, exploration, steps", [(1, "boltzmann", 2400), (3, "epsilon", 800)])
def test_each_ensemble_member_is_the_single_learner_bit_for_bit(n_step, exploration, steps):
    from shipstudy.agents import ensemble

    configs = [corridor_config(seed=s, n_step=n_step, exploration=exploration, epsilon_end=0.05, max_grad_norm=0.5,
                               validation_interval=steps // 6, total_steps=steps) for s in (0, 1, 2)]
    validate = lambda net: float(net.q_values(np.arange(5, dtype=np.float32)[:, None])[:, 2].min())  # noqa: E731
    make = lambda: corridor.Corridor(n_envs=8, length=CORRIDOR_LENGTH, step_cost=STEP_COST)  # noqa: E731
    alone = [dqn.train(make(), c, progress=False, validate=validate) for c in configs]
    together = ensemble.train([make() for _ in configs], configs, progress=False, validates=[validate] * 3)
    for a, b in zip(alone, together):
        same_training(a, b)
    cells = np.arange(CORRIDOR_LENGTH - 1, dtype=np.float32)[:, None]
    for res in together if steps >= 2400 else []:  # each learns the corridor (its exact Q, by value iteration)
        q = res.q_network.q_values(cells)
        assert (q.argmax(axis=1) == 2).all()
        np.testing.assert_allclose(q[:, 2], exact_corridor_q()[:-1, 2], atol=0.08)
    first = [dqn.to_arrays(r)["q/mlp.0.weight"] for r in together]
    assert not np.array_equal(first[0], first[1])  # the members are not one network three times


def test_an_ensemble_member_whose_buffer_fills_later_waits_as_it_would_alone():
    from shipstudy.agents import ensemble

    configs = [corridor_config(seed=s, total_steps=800, batch_size=64, learning_starts=16) for s in (3, 4)]
    envs = lambda: [corridor.Corridor(n_envs=8, length=CORRIDOR_LENGTH), LateCorridor(30, n_envs=8)]  # noqa: E731
    alone = [dqn.train(env, c, progress=False) for env, c in zip(envs(), configs)]
    assert alone[1].losses["step"][0] > alone[0].losses["step"][0]  # the late one starts learning later
    for a, b in zip(alone, ensemble.train(envs(), configs, progress=False)):
        same_training(a, b)


def test_stacked_adam_and_clipping_are_torch_adam_on_each_member_bit_for_bit():
    from shipstudy.agents import ensemble

    torch.manual_seed(0)
    nets = [dqn.QNetwork(4, 3, (16, 8)) for _ in range(3)]
    q = ensemble.Ensemble(nets)
    alone = [list(n.parameters()) for n in nets]
    optimizers = [torch.optim.Adam(ps, lr=1e-2, foreach=True) for ps in alone]
    adam, g = ensemble.StackedAdam(q.flat, lr=1e-2), torch.Generator().manual_seed(1)
    for it in range(60):
        members = [0, 1, 2] if it % 3 else [0, 2]  # member 1 skips every third step
        grad = torch.randn(q.flat.shape, generator=g) * 3
        grad[1] *= it % 3 > 0
        for m in members:
            for p, v in zip(alone[m], q.views(grad)):
                p.grad = v[m].clone()
            torch.nn.utils.clip_grad_norm_(alone[m], 1.0, foreach=True)
            optimizers[m].step()
        ensemble.clip_grad_norms(q.views(grad), grad, members, 1.0)
        adam.step(grad, members)
    for m in range(3):
        for p, v in zip(alone[m], q.views(q.flat)):
            assert torch.equal(v[m], p.detach())
        assert torch.equal(q.network(m)(torch.ones(2, 4)), nets[m](torch.ones(2, 4)))
    assert adam.steps.tolist() == [60, 40, 60]


def test_an_ensemble_refuses_members_that_differ_in_more_than_the_seed():
    from shipstudy.agents import ensemble

    envs = [corridor.Corridor(n_envs=4), corridor.Corridor(n_envs=4)]
    with pytest.raises(ValueError, match="more than the seed"):
        ensemble.train(envs, [corridor_config(n_envs=4), corridor_config(n_envs=4, batch_size=32)], progress=False)
    with pytest.raises(ValueError, match="environments differ"):
        ensemble.train([corridor.Corridor(n_envs=4), corridor.Corridor(n_envs=8)],
                       [corridor_config(n_envs=4, seed=0), corridor_config(n_envs=4, seed=1)], progress=False)


def test_trainings_give_back_the_callers_thread_count():
    """The DQN, its ensemble and behavioural cloning train on one torch thread and leave the caller's
    count as it was (:func:`shipstudy.threads.torch_threads`), also when a training fails."""
    from shipstudy import threads
    from shipstudy.agents import bc, ensemble

    before = torch.get_num_threads()
    try:
        torch.set_num_threads(3)
        seen = []
        cfg = corridor_config(total_steps=80, n_envs=4, learning_starts=8, batch_size=8)
        dqn.train(corridor.Corridor(n_envs=4), cfg, progress=False,
                  validate=lambda net: seen.append(torch.get_num_threads()) or 0.0)
        assert seen == [1] and torch.get_num_threads() == 3
        ensemble.train([corridor.Corridor(n_envs=4), corridor.Corridor(n_envs=4)], [cfg, replace(cfg, seed=1)],
                       progress=False)
        assert torch.get_num_threads() == 3
        bc.train_bc(np.random.default_rng(0).normal(size=(20, 4)), np.arange(20) % 3, bc.BCConfig(epochs=1), 0)
        assert torch.get_num_threads() == 3
        with pytest.raises(RuntimeError, match="inside"):
            with threads.torch_threads(1):
                assert torch.get_num_threads() == 1
                raise RuntimeError("inside")
        assert torch.get_num_threads() == 3
    finally:
        torch.set_num_threads(before)
