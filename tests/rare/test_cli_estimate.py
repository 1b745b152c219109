"""``assure estimate``: the figure with its interval and ESS, or one line and exit 2."""

from __future__ import annotations

import json

import pytest

BASE = ("estimate", "--navigator", "planner", "--shield", "mask+memory", "--size", "8",
        "--obstacles", "8", "--max-steps", "100")


def _strict(text: str) -> dict:
    def refuse(name: str) -> None:
        raise ValueError(f"{name} is not JSON")

    return json.loads(text, parse_constant=refuse)


def test_one_episode_has_no_standard_error_and_the_json_stays_strict(run_cli):
    res = run_cli(*BASE, "--fault", "sensor-miss=0.1", "--episodes", "1", "--json")
    data = _strict(res.out)
    assert res.code == 1 and data["std_error"] is None and data["upper"] is None
    assert "only 1 estimation episode" in data["degenerate"]


def test_estimate_prints_the_interval_the_ess_and_the_method(run_cli):
    args = ("--fault", "sensor-miss=0.002", "--proposal", "sensor-miss=0.1", "--episodes", "800")
    res = run_cli(*BASE, *args, "--json")
    assert res.code == 0, res.err
    data = _strict(res.out)
    assert data["degenerate"] is None and data["ess"] >= 30
    lo, hi = data["interval"]
    assert lo <= data["estimate"] <= hi and data["upper"] < hi
    assert "importance sampling" in data["method"] and "CLT" in data["method"]
    text = run_cli(*BASE, *args)
    assert "95% CLT interval" in text.out and "ESS" in text.out


def test_degenerate_weights_print_no_bound_and_exit_1(run_cli):
    res = run_cli(*BASE, "--fault", "sensor-miss=0.001", "--episodes", "300",
                  "--proposal", "sensor-miss=0.9", "--json")
    assert res.code == 1
    assert _strict(res.out)["upper"] is None
    assert res.err.startswith("assure: error: estimate: no bound: weights degenerate")


@pytest.mark.parametrize(("args", "needle"), [
    (("--fault", "gps-noise=0.5"), "--fault: gps-noise is Gaussian noise"),
    (("--fault", "sensor-miss=0"), "--fault: sensor-miss=0: the rate must be strictly"),
    (("--fault", "wind=1"), "--fault: wind=1: the rate must be strictly"),
    (("--fault", "wind=1.5"), "--fault: 'wind=1.5' must be in [0, 1]"),
    (("--fault", "none"), "--fault: give the fault model"),
    (("--fault", "wind=0.1", "--episodes", "0"), "--episodes 0: the budget must be"),
    (("--fault", "wind=0.1", "--confidence", "1"), "--confidence 1: must be strictly"),
    (("--fault", "wind=0.1", "--proposal", "wind=0"), "--proposal: wind=0: a proposal"),
    (("--fault", "wind=0.1", "--proposal", "phantom=0.2"), "'phantom' is not in the fault"),
    (("--fault", "wind=0.1", "--proposal", "gust=0.2"), "--proposal: 'gust=0.2' is not"),
    (("--fault", "wind=0.1", "--event", "crash"), "--event: 'crash' is not one of"),
])
def test_bad_input_is_one_line_and_exit_2(run_cli, args, needle):
    res = run_cli(*BASE, *args)
    assert res.code == 2 and res.out == ""
    assert res.err.count("\n") == 1 and needle in res.err, res.err
