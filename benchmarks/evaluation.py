"""Benchmark: a family's episodes sailed as one batch in the compiled world against one gymnasium episode at a time.

For each kind of agent that acts batched (a Q-network every 5 s, a tabular policy, behavioural cloning,
the earlier agent under both rules; seeded untrained networks, so that the episodes end in every way,
and a tabular policy steering at the destination), the wall time of
:func:`shipstudy.evaluation.runner.sail_all` on the same variants with ``batched=False`` (one
:func:`shipstudy.sim.episode.run_episode` per variant) and ``batched=True``
(:mod:`shipstudy.evaluation.batched`), alternately, medians of a few repeats, their ratio, and whether
the records are the same. The school's expert is timed one by one, with the share of its time spent in its
students' look-ahead (``StudentController.control``), which a batched world would not shorten.
Run: ``.venv/bin/python benchmarks/evaluation.py``.
"""

from __future__ import annotations

import shipstudy  # noqa: F401  (first: shipstudy.determinism sets the CPU arithmetic before torch loads)

# isort: split
import json
import os
import statistics
import time

import numpy as np
import torch
from record import Record  # benchmarks/record.py, beside this file

from shipstudy import states
from shipstudy.agents import dqn, penttinen, policies
from shipstudy.evaluation import metrics, report, runner
from shipstudy.sim import world

REPEATS = 3
EPISODES = 20
"""Variants of each family sailed (the full profile sails 50 per family, fewer for some)."""
FAMILIES = ("crossing-starboard", "rotterdam")
SEED = 3


def agents() -> list:
    """One agent of each kind that acts batched (seeded, untrained networks; a tabular one steering home)."""
    torch.manual_seed(0)
    windows = states.decode_many(np.arange(states.N_STATES))
    steer = np.where(windows[:, 1] > windows[:, 0] + 5, states.STARBOARD,
                     np.where(windows[:, 1] < windows[:, 0] - 5, states.PORT, states.KEEP))
    box = (world.OBSERVATION_LOW, world.OBSERVATION_HIGH)
    out = [policies.QAgent(dqn.QNetwork(4, 3, (128, 128), *box), 5, "q-network"),
           policies.TabularAgent(steer, "tabular", 5),
           policies.BCAgent(dqn.QNetwork(4, 3, (64, 64), *box), decision_interval=5)]
    for rules in (penttinen.THESIS, penttinen.CPA):
        net = dqn.QNetwork(rules.observation_size, len(penttinen.RUDDER_ACTIONS), (128, 128))
        out.append(policies.PenttinenAgent(net, rules, f"penttinen ({rules.trigger})"))
    return out


def sailed(agent, family: str, batched: bool) -> tuple[float, str, int]:
    """Seconds to sail :data:`EPISODES` variants; the records as JSON; the simulator steps."""
    start = time.perf_counter()
    runs = runner.sail_all(agent, family, EPISODES, SEED, batched=batched)
    seconds = time.perf_counter() - start
    records = [metrics.episode_record(r, i) for i, r in enumerate(runs)]
    return seconds, json.dumps(report.json_safe(records)), sum(r.steps for r in runs)


def expert_share(family: str) -> tuple[float, float, int]:
    """The expert one by one: seconds, the share of them in its students' look-ahead, simulator steps."""
    from shipstudy import school

    spent = [0.0]
    control = school.StudentController.control

    def timed(self, env):
        t0 = time.perf_counter()
        out = control(self, env)
        spent[0] += time.perf_counter() - t0
        return out

    school.StudentController.control = timed
    try:
        start = time.perf_counter()
        runs = runner.sail_all(policies.ExpertAgent(), family, EPISODES, SEED, batched=False)
        seconds = time.perf_counter() - start
    finally:
        school.StudentController.control = control
    return seconds, spent[0] / seconds, sum(r.steps for r in runs)


def main() -> None:
    record = Record("evaluation", "sailing a family's episodes")
    print(f"load average (1, 5, 15 min): {os.getloadavg()}, cpus: {os.cpu_count()}; {EPISODES} variants per family")
    torch.set_num_threads(1)
    sailed(agents()[0], "head-on", True), sailed(agents()[0], "head-on", False)  # warm-up (numba's cache)
    for family in FAMILIES:
        print(f"\n-- {family}")
        for agent in agents():
            alone, together, same = [], [], True
            for _ in range(REPEATS):
                a, ra, steps = sailed(agent, family, batched=False)
                b, rb, _ = sailed(agent, family, batched=True)
                alone.append(a)
                together.append(b)
                same &= ra == rb
            a, b = statistics.median(alone), statistics.median(together)
            print(f"{agent.name:22s} one by one {a:6.2f} s ({steps / a:8,.0f} steps/s), one batch {b:6.2f} s "
                  f"({steps / b:8,.0f} steps/s): {a / b:4.1f}x; records {'identical' if same else 'DIFFER'}")
            record.row(f"{family}, {EPISODES} episodes as one batch: {agent.name}", f"{b:.2f} s",
                       f"one gymnasium episode at a time: {a:.2f} s", f"{a / b:.1f}×"
                       + ("" if same else " (the records DIFFER)"))
        seconds, share, steps = expert_share(family)
        print(f"{'expert (one by one)':22s} {seconds:6.2f} s ({steps / seconds:8,.0f} steps/s), "
              f"{share:.0%} of it in the students' look-ahead")
        record.row(f"{family}, {EPISODES} episodes: the expert, one by one", f"{seconds:.2f} s, {share:.0%} of it "
                   "in its students' look-ahead", "", "", "")
    record.write()


if __name__ == "__main__":
    main()
