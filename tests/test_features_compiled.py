"""The compiled feature kernel against the NumPy features and the per-ship reference (thesis §3.3, §4.2.1).

Five ways to the features of a situation must agree: the compiled kernel
(:func:`shipstudy.features_compiled.observe_fast`), the NumPy path (:func:`shipstudy.features.observe`), the
transition sampler's kernel (:mod:`shipstudy.mdp.transition_sampler`), the students' perception
(:func:`shipstudy.school.perception.predicted_features`) and the plain-Python per-ship reference
(:func:`shipstudy.features.observe_reference`): the max-D_CPA angle and the state exactly, the
D_CPA and the destination angle to 1e-9.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from shipstudy import features, features_compiled, geo, states
from shipstudy.mdp import sampling, transitions
from shipstudy.school.perception import predicted_features
from shipstudy.sim import world as W

N_SITUATIONS = 10_000
N_SHIPS = 4
ATOL = 1e-9
"""Agreement of the continuous features [m, deg]: NumPy's own SIMD ``arctan2`` differs from the
C library's in the last bit, and the reference takes ``math.hypot`` for ``sqrt(x^2 + y^2)``."""


def _edge_cases(rng, sit: dict, start: int, size: int) -> None:
    """Overwrite blocks of ``size`` situations from ``start`` with the edge cases, in place."""
    blocks = iter(range(start, start + 9 * size, size))
    b = next(blocks)  # no ships at all (every slot padding)
    sit["valid"][b:b + size] = False
    b = next(blocks)  # every ship at rest
    sit["ov"][b:b + size] = 0.0
    b = next(blocks)  # exact ties: own heading north, one ship dead ahead at rest or slower on the
    s = slice(b, b + size)  # same course (exact zero east speed): a trace symmetric to the bit
    sit["heading"][s], sit["own"][s] = 0.0, rng.integers(-3000, 3000, (size, 2)).astype(float)
    sit["others"][s, 0] = sit["own"][s] + np.stack([np.zeros(size), rng.integers(300, 6000, size)], -1)
    sit["oh"][s, 0], sit["ov"][s, 0] = 0.0, rng.choice([0.0, 3.0, 6.0], size)
    sit["valid"][s, 0], sit["valid"][s, 1:] = True, False
    b = next(blocks)  # plateaus: ships astern on the own course, slower than cos(20 deg) x the own
    s = slice(b, b + size)  # speed, so TCPA < 0 on every trace heading
    astern = -geo.heading_vector(sit["heading"][s], 1.0)[:, None, :] * rng.uniform(500, 4000, (size, N_SHIPS, 1))
    sit["others"][s] = sit["own"][s, None, :] + astern
    sit["oh"][s] = sit["heading"][s, None]
    sit["ov"][s] = rng.uniform(0.0, 0.9, (size, N_SHIPS)) * sit["speed"][s, None]
    b = next(blocks)  # far ships: the whole trace capped (a plateau at DCPA_CAP)
    sit["others"][b:b + size] = sit["own"][b:b + size, None, :] + rng.choice([-1, 1], (size, N_SHIPS, 2)) * 3e4
    b = next(blocks)  # a ship on the own position, and one alongside on the own course and speed
    s = slice(b, b + size)
    sit["others"][s, 0], sit["others"][s, 1] = sit["own"][s], sit["own"][s] + [100.0, 0.0]
    sit["oh"][s, 1], sit["ov"][s, 1] = sit["heading"][s], sit["speed"][s]
    b = next(blocks)  # own ship at rest: every trace heading sees the same
    sit["speed"][b:b + size] = 0.0
    b = next(blocks)  # destination on the own position; headings at the wrap at north
    s = slice(b, b + size)
    sit["dest"][s] = sit["own"][s]
    sit["heading"][s] = rng.choice([0.0, 1e-12, 359.9999999999, 360.0 - 1e-13, 180.0], size)
    b = next(blocks)  # D_CPA on a window edge: a ship at rest exactly astern of a ship heading north
    s = slice(b, b + size)
    sit["heading"][s], sit["own"][s] = 0.0, rng.integers(-3000, 3000, (size, 2)).astype(float)
    edges = (states.DCPA_VALUES[1:] + states.DCPA_VALUES[:-1]) / 2
    sit["others"][s, 0] = sit["own"][s] - np.stack([np.zeros(size), rng.choice(edges, size)], -1)
    sit["ov"][s, 0], sit["valid"][s, 0], sit["valid"][s, 1:] = 0.0, True, False


def random_situations(n: int = N_SITUATIONS, seed: int = 0) -> dict:
    """Random situations with up to :data:`N_SHIPS` ships (padded), the last ones edge cases."""
    rng = np.random.default_rng(seed)
    own = rng.uniform(-5000, 5000, (n, 2))
    sit = dict(
        rudder=rng.uniform(-35, 35, n), own=own, heading=rng.uniform(0, 360, n),
        speed=rng.choice([9.26, 5.0, 12.0], n, p=[0.8, 0.1, 0.1]), dest=rng.uniform(-9000, 9000, (n, 2)),
        others=own[:, None, :] + rng.uniform(-6000, 6000, (n, N_SHIPS, 2)),
        oh=rng.uniform(0, 360, (n, N_SHIPS)),
        ov=np.where(rng.random((n, N_SHIPS)) < 0.2, 0.0, rng.uniform(1, 12, (n, N_SHIPS))),
        valid=rng.random((n, N_SHIPS)) < 0.8)
    _edge_cases(rng, sit, start=n // 2, size=n // 20)
    return sit


def reference(sit: dict, i: int) -> tuple[float, ...]:
    others = [(tuple(sit["others"][i, j]), sit["oh"][i, j], sit["ov"][i, j])
              for j in range(sit["others"].shape[1]) if sit["valid"][i, j]]
    return features.observe_reference(sit["rudder"][i], sit["own"][i], sit["heading"][i], sit["speed"][i],
                               sit["dest"][i], others)


def assert_same_features(obs: np.ndarray, expected: np.ndarray, what: str) -> None:
    """The max-D_CPA angle and the state exactly, the other features to :data:`ATOL`."""
    np.testing.assert_array_equal(obs[:, 3], expected[:, 3], err_msg=f"{what}: max-D_CPA angle")
    np.testing.assert_array_equal(states.encode_observation(obs), states.encode_observation(expected),
                                  err_msg=f"{what}: state")
    np.testing.assert_allclose(obs[:, :3], expected[:, :3], rtol=0, atol=ATOL, err_msg=what)


@pytest.fixture(scope="module")
def situations():
    sit = random_situations()
    numpy_obs = features.observe(sit["rudder"], sit["own"], sit["heading"], sit["speed"], sit["dest"],
                          sit["others"], sit["oh"], sit["ov"], sit["valid"])
    return sit, numpy_obs


# --- five ways, one answer ------------------------------------------------------------------------


def test_compiled_kernel_equals_numpy_and_reference(situations):
    sit, numpy_obs = situations
    fast = features_compiled.observe_fast(sit["rudder"], sit["own"], sit["heading"], sit["speed"], sit["dest"],
                          sit["others"], sit["oh"], sit["ov"], sit["valid"])
    ref = np.array([reference(sit, i) for i in range(N_SITUATIONS)])
    assert_same_features(fast, numpy_obs, "compiled vs NumPy")
    assert_same_features(ref, numpy_obs, "reference vs NumPy")
    np.testing.assert_array_equal(fast[:, 2], numpy_obs[:, 2])  # the D_CPA to the bit
    np.testing.assert_array_equal(features_compiled.encode_fast(fast), states.encode_observation(fast))
    # The cases are not trivial, and the edge cases are there.
    angle = numpy_obs[:, 3]
    assert (numpy_obs[:, 2] < features.DCPA_CAP).mean() > 0.3 and (angle != 0).mean() > 0.3
    assert len(np.unique(states.encode_observation(numpy_obs))) > 500
    b = N_SITUATIONS // 2
    size = N_SITUATIONS // 20
    assert (numpy_obs[b:b + size, 2] == features.DCPA_CAP).all() and (angle[b:b + size] == 0).all()  # no ships
    ties = angle[b + 2 * size:b + 3 * size]
    assert (ties == 20.0).mean() > 0.5 and (ties == -20.0).sum() == 0  # starboard wins the tie
    assert (angle[b + 3 * size:b + 5 * size] == 0).all()  # plateaus: ships behind, ships far
    on_edge = numpy_obs[b + 8 * size:b + 9 * size, 2]
    assert np.isin(on_edge, (states.DCPA_VALUES[1:] + states.DCPA_VALUES[:-1]) / 2).all()


def test_compiled_trace_equals_numpy_trace(situations):
    sit, _ = situations
    _, numpy_trace = features.dcpa_trace(sit["own"], sit["heading"], sit["speed"], sit["others"], sit["oh"],
                                  sit["ov"], sit["valid"])
    vel = geo.heading_vector(sit["oh"], sit["ov"])
    trace = np.empty(features_compiled.N_TRACE)
    for i in range(0, N_SITUATIONS, 7):
        features_compiled.dcpa_trace(*sit["own"][i], sit["heading"][i], sit["speed"][i], sit["others"][i], vel[i],
                     sit["valid"][i], features_compiled.channel_array(None), trace)
        # the own velocity rotated onto each heading: rounding apart, exact at 0 deg
        np.testing.assert_allclose(trace, numpy_trace[i], rtol=0, atol=ATOL, err_msg=str(i))
        assert trace[20] == numpy_trace[i, 20]


def test_students_perception_equals_numpy(situations):
    sit, numpy_obs = situations
    feats = predicted_features(sit["own"], sit["heading"], sit["speed"], sit["dest"],
                               np.arange(N_SITUATIONS), sit["others"], sit["oh"], sit["ov"], sit["valid"])
    assert_same_features(np.column_stack([sit["rudder"], feats]), numpy_obs, "perception vs NumPy")
    # Shared ships: 9 candidate positions per group of other ships, as a student predicts them.
    group = np.repeat(np.arange(N_SITUATIONS // 9), 9)
    shared = predicted_features(sit["own"][:len(group)], sit["heading"][:len(group)], 9.26,
                                sit["dest"][:len(group)], group, sit["others"], sit["oh"], sit["ov"],
                                sit["valid"])
    ref = features.observe(0.0, sit["own"][:len(group)], sit["heading"][:len(group)], 9.26,
                    sit["dest"][:len(group)], sit["others"][group], sit["oh"][group], sit["ov"][group],
                    sit["valid"][group])
    assert_same_features(np.column_stack([np.zeros(len(group)), shared]), ref, "grouped perception")


def test_transition_kernel_equals_numpy_and_reference_before_and_after_the_step():
    sits = sampling.Situations.concatenate([sampling.draw_situations(np.random.default_rng(3), N_SITUATIONS // 2, d)
                                     for d in ("plain", "stratified")])
    n = len(sits)
    # Edge cases: ships on the destination, 3 m short of it (arriving in the step) and at rest
    # far away; headings at the wrap at north, rudders at the limits moved beyond them.
    sits.others_pos[:500, 0] = sits.destination[:500]
    sits.others_pos[:500, 1] = sits.destination[:500] - [3.0, 0.0]
    sits.heading[500:1000] = np.random.default_rng(4).choice([0.0, 359.9999999, 1e-12], 500)
    sits.rudder_index[1000:1200], sits.action[1000:1200] = 0, states.PORT
    sits.rudder_index[1200:1400], sits.action[1200:1400] = 6, states.STARBOARD
    s0, s1, feats = transitions.transition_states(sits, with_features=True)
    world = sits.to_world()
    after = W.step(world, sits.next_rudder())
    for k, w in enumerate((world, after)):
        numpy_obs = W.observe(w)
        assert_same_features(feats[:, k], numpy_obs, f"transition kernel vs NumPy, step {k}")
        np.testing.assert_array_equal((s0, s1)[k], states.encode_observation(numpy_obs))
        fast = features_compiled.observe_fast(w.own_rudder, w.own_pos, w.own_heading, w.own_speed, w.destination,
                              w.others_pos, w.others_heading, w.others_speed, w.valid)
        assert_same_features(feats[:, k], fast, f"transition kernel vs compiled, step {k}")
        for i in range(0, n, 10):
            sit = dict(rudder=w.own_rudder, own=w.own_pos, heading=w.own_heading, speed=w.own_speed,
                       dest=w.destination, others=w.others_pos, oh=w.others_heading,
                       ov=w.others_speed, valid=w.valid)
            assert_same_features(np.array([reference(sit, i)]), feats[i:i + 1, k], f"reference, {i}")


def test_observe_fast_broadcasts_like_observe():
    one = (6.0, np.zeros(2), 0.0, 9.26, [1000.0, 1000.0], [[1000.0, 2000.0]], [270.0], [6.0])
    assert features_compiled.observe_fast(*one).shape == (4,)
    np.testing.assert_allclose(features_compiled.observe_fast(*one), features.observe(*one), rtol=0, atol=ATOL)
    alone = (0.0, np.zeros(2), 30.0, 9.26, [0.0, 1000.0], np.zeros((0, 2)), np.zeros(0), np.zeros(0))
    np.testing.assert_allclose(features_compiled.observe_fast(*alone), [0.0, -30.0, features.DCPA_CAP, 0.0], atol=1e-12)
    rng = np.random.default_rng(1)  # leading axes (2, 3), a scalar own speed, ships shared per row
    grid = (rng.uniform(-9, 9, (2, 3)), rng.uniform(-500, 500, (2, 3, 2)), rng.uniform(0, 360, (2, 3)),
            9.26, [0.0, 5000.0], rng.uniform(-3000, 3000, (2, 1, 5, 2)), rng.uniform(0, 360, (2, 1, 5)),
            np.full((2, 1, 5), 6.0))
    fast, ref = features_compiled.observe_fast(*grid), features.observe(*grid)
    assert fast.shape == ref.shape == (2, 3, 4)
    np.testing.assert_array_equal(fast[..., 3], ref[..., 3])
    np.testing.assert_allclose(fast, ref, rtol=0, atol=ATOL)


# --- the pieces by hand ----------------------------------------------------------------------------


def test_dcpa_by_hand():
    none = np.zeros((0, 2))
    assert features_compiled.dcpa(0.0, 0.0, 0.0, 10.0, none, none, np.zeros(0, bool)) == features.DCPA_CAP
    ahead = np.array([[100.0, 1000.0]])  # head-on on a 100 m offset: passes at 100 m after 50 s
    assert features_compiled.dcpa(0.0, 0.0, 0.0, 10.0, ahead, np.array([[0.0, -10.0]]), np.ones(1, bool)) == 100.0
    assert (features_compiled.dcpa(0.0, 0.0, 0.0, 10.0, ahead, np.array([[0.0, -10.0]]), np.zeros(1, bool))
            == features.DCPA_CAP)
    behind = np.array([[0.0, -1000.0]])  # diverging: TCPA < 0 clipped to 0, the distance now
    assert features_compiled.dcpa(0.0, 0.0, 0.0, 10.0, behind, np.array([[0.0, -10.0]]), np.ones(1, bool)) == 1000.0
    far = np.array([[0.0, 30000.0]])  # meets after 1500 s: at 900 s still 12 km apart, capped
    assert (features_compiled.dcpa(0.0, 0.0, 0.0, 10.0, far, np.array([[0.0, -10.0]]), np.ones(1, bool))
            == features.DCPA_CAP)
    alongside = np.array([[300.0, -300.0]])  # the same velocity: TCPA 0, the distance now
    assert (features_compiled.dcpa(0.0, 0.0, 5.0, 5.0, alongside, np.array([[5.0, 5.0]]), np.ones(1, bool))
            == np.hypot(300, 300))


def test_max_dcpa_angle_rules_by_hand():
    a = features.TRACE_ANGLES
    two_peaks = 500 - 10 * np.minimum(np.abs(a + 12), np.abs(a - 15))
    two_peaks[a == -12], two_peaks[a == 15] = 1000, 900
    near_low = two_peaks.copy()
    near_low[a == 5] = 700  # a nearer peak below 0.8 x the highest: dropped
    cases = [(np.full(41, 4200.0), 0.0), (two_peaks, -12.0), (near_low, -12.0), (a + 100.0, 20.0),
             (100.0 - a, -20.0), (1000 - np.abs(np.abs(a) - 8) * 10, 8.0),
             (np.where(a >= 3, 50.0, 10.0), 3.0)]  # a plateau: its nearest point
    for trace, expected in cases:
        assert features_compiled.max_dcpa_angle(trace) == features.max_dcpa_angle(a, trace) == expected


def symmetric_features() -> tuple[bool, ...]:
    """Which features are binned symmetrically, read from the public grid: those whose window values
    are their own negatives reversed, checked against the features :func:`states.mirror_state` negates."""
    symmetric = tuple(bool(np.array_equal(v, -v[::-1])) for v in states.FEATURE_VALUES)
    every = np.arange(states.N_STATES)
    negated = states.decode_many(states.mirror_state(every)) == -states.decode_many(every)
    assert symmetric == tuple(negated.all(axis=0)) == (True, True, False, True)  # D_CPA alone is not mirrored
    return symmetric


def test_state_index_on_every_window_edge():
    values = []
    for vals, sym in zip(states.FEATURE_VALUES, symmetric_features()):
        edges = states.window_edges(vals, sym)
        edges = np.concatenate([edges, -edges]) if sym else edges
        values.append(np.concatenate([edges, np.nextafter(edges, np.inf), np.nextafter(edges, -np.inf),
                                      vals, [0.0, -0.0, 1e9, -1e9]]))
    rng = np.random.default_rng(0)
    obs = np.stack([rng.choice(v, 20_000) for v in values], axis=-1)
    np.testing.assert_array_equal(features_compiled.encode_fast(obs), states.encode_observation(obs))
    with pytest.raises(ValueError, match="NaN"):
        features_compiled.state_index(0.0, np.nan, 0.0, 0.0)


def test_destination_angle_by_hand():
    assert features_compiled.destination_angle(0.0, 0.0, 0.0, 1000.0, 0.0) == 90.0
    assert features_compiled.destination_angle(0.0, 0.0, 0.0, 0.0, -1000.0) == 180.0  # 180 is in (-180, 180]
    assert features_compiled.destination_angle(0.0, 0.0, 90.0, 1000.0, 1000.0) == -45.0
    assert features_compiled.destination_angle(5.0, 5.0, 30.0, 5.0, 5.0) == -30.0  # on the destination: bearing 0


# --- numba's cache follows the kernels ------------------------------------------------------------


def test_a_caller_is_compiled_again_when_a_kernel_it_calls_changes(tmp_path):
    # numba keys a cached function on its own file: without refresh_caches, caller.g would keep
    # the old dep.f compiled into it (numba issue #1833).
    (tmp_path / "dep.py").write_text("from numba import njit\n\n@njit(cache=True)\ndef f(x):\n    return x + 1\n")
    (tmp_path / "caller.py").write_text(textwrap.dedent("""
        from pathlib import Path
        from numba import njit
        from shipstudy import numba_cache
        import dep

        @njit(cache=True)
        def g(x):
            return dep.f(x) * 10

        numba_cache.refresh_caches(globals(), numba_cache.fingerprint(Path(dep.__file__)))
    """))
    root = Path(features_compiled.__file__).resolve().parent.parent

    def run() -> str:
        code = f"import sys; sys.path[:0] = [{str(tmp_path)!r}, {str(root)!r}]; import caller; print(caller.g(1))"
        return subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                              check=True).stdout.strip()

    assert run() == "20"
    assert run() == "20"  # from the cache
    (tmp_path / "dep.py").write_text((tmp_path / "dep.py").read_text().replace("x + 1", "x + 2"))
    assert run() == "30"
