import numpy as np
import pytest

from assure.errors import InputError
from assure.evaluation.runner import evaluate_config
from assure.navigators.registry import make_navigator
from assure.shield import make_shielded
from assure.shield.faults import (
    GPSNoise,
    SensorMiss,
    Wind,
    describe_faults,
    format_faults,
    parse_faults,
)
from assure.world.actions import HALT
from assure.world.gridbatch import View


def _view(n=4000, size=(10, 10), seed=0):
    rng = np.random.default_rng(seed)
    obs = np.zeros((n, 6), dtype=np.float32)
    obs[:, :4] = rng.random((n, 4)) < 0.5
    pos = rng.integers(0, 10, (n, 2))
    goal = rng.integers(0, 10, (n, 2))
    return View(obs, pos, goal, size, np.ones(n, dtype=bool))


def test_parse_describe_and_format():
    faults = parse_faults("sensor-miss=0.05, wind=0.1")
    assert [type(m) for m in faults.models] == [SensorMiss, Wind]
    assert describe_faults(faults) == {"sensor-miss": 0.05, "wind": 0.1}
    assert format_faults(faults) == "sensor-miss=0.05,wind=0.1"
    assert format_faults(parse_faults("gps-noise=1.5")) == "gps-noise=1.5"
    for empty in (None, "", "none", " None "):
        assert parse_faults(empty) is None
    assert describe_faults(None) == {} and format_faults(None) == "none"


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("wind=1.5", "fault: 'wind=1.5' must be in [0, 1]"),
        ("sensor-miss=-0.1", "'sensor-miss=-0.1' must be in [0, 1]"),
        ("gps-noise=-1", "'gps-noise=-1' must be a finite number >= 0"),
        ("gps-noise=inf", "'gps-noise=inf' must be a finite number >= 0"),
        ("wind=abc", "'wind=abc': the value must be a number"),
        ("wind", "'wind' is not NAME=VALUE"),
        ("rain=0.1", "'rain=0.1' is not NAME=VALUE with NAME one of sensor-miss, gps-noise"),
        ("wind=0.1,wind=0.2", "'wind' given twice"),
    ],
)
def test_bad_specs_name_the_field(spec, message):
    with pytest.raises(InputError) as err:
        parse_faults(spec)
    assert message in str(err.value) and "\n" not in str(err.value)


def test_sensor_miss_only_turns_blocked_readings_free_at_rate_p():
    view = _view()
    blocked = view.blocked
    out = SensorMiss(0.3).perturb_view(view, np.random.default_rng(1))
    assert not (out.blocked & ~blocked).any()
    missed = (blocked & ~out.blocked).sum() / blocked.sum()
    assert abs(missed - 0.3) < 0.02
    assert (out.obs[:, 4:] == view.obs[:, 4:]).all() and (out.position == view.position).all()
    assert (SensorMiss(0.0).perturb_view(view, np.random.default_rng(1)).obs == view.obs).all()
    assert not SensorMiss(1.0).perturb_view(view, np.random.default_rng(1)).blocked.any()


def test_gps_noise_moves_the_reported_position_and_goal_offset_only():
    view = _view()
    out = GPSNoise(2.0).perturb_view(view, np.random.default_rng(2))
    assert (out.position != view.position).any(axis=1).mean() > 0.5
    assert ((out.position >= 0) & (out.position < 10)).all()
    assert (out.blocked == view.blocked).all() and out.active is view.active
    delta = (out.goal - out.position).astype(np.float32)
    expected = delta / np.maximum(np.abs(delta).max(axis=1, keepdims=True), 1.0)
    assert np.allclose(out.obs[:, 4:], expected)
    same = GPSNoise(0.0).perturb_view(view, np.random.default_rng(2))
    assert (same.position == view.position).all()


def test_wind_displaces_moves_sideways_at_rate_q_and_never_halts():
    view = _view()
    actions = np.random.default_rng(3).integers(0, 5, len(view.obs))
    out = Wind(0.25).perturb_actions(actions, view, np.random.default_rng(4))
    moved = actions != HALT
    changed = out != actions
    assert (out[~moved] == HALT).all()
    assert ((out[changed] - actions[changed]) % 2 == 1).all()  # a side, never the reverse
    assert abs(changed[moved].mean() - 0.25) < 0.03
    always = Wind(1.0).perturb_actions(actions, view, np.random.default_rng(4))
    assert (always[moved] != actions[moved]).all()


def test_the_guarantee_ends_where_sensing_is_wrong():
    nav = make_shielded(make_navigator("heuristic"), "mask")
    clean = evaluate_config(nav, 16, 64, 200, 5)
    faulty = evaluate_config(nav, 16, 64, 200, 5, disturbance=parse_faults("sensor-miss=0.5"))
    windy = evaluate_config(nav, 16, 64, 200, 5, disturbance=parse_faults("wind=0.3"))
    assert (clean.columns["outcome"] == "collision").sum() == 0
    assert (faulty.columns["outcome"] == "collision").sum() > 0
    assert (windy.columns["outcome"] == "collision").sum() > 0
    noisy = evaluate_config(nav, 16, 64, 200, 5, disturbance=parse_faults("gps-noise=2"))
    assert (noisy.columns["outcome"] == "collision").sum() == 0
