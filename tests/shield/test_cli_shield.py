"""`assure evaluate` with the shield parts: the risk figures, and bad input in one line."""

import json

import pytest

BASE = ("evaluate", "--navigator", "heuristic", "--size", "10", "--obstacles", "12",
        "--episodes", "20", "--max-steps", "100")


def test_risk_prints_its_model_delta_and_bound(run_cli):
    res = run_cli(*BASE, "--shield", "risk+mask", "--assume", "wind=0.1", "--risk-delta",
                  "0.2", "--fault", "wind=0.1", "--json")
    assert res.code == 0, res.err
    data = json.loads(res.out)
    assert data["shield"] == "mask+risk" and data["risk_assume"] == "wind=0.1,sensor-miss=0"
    assert data["risk_delta"] == 0.2 and 0 < data["risk_bound"] < 1
    text = run_cli(*BASE, "--shield", "mask+risk").out
    assert "analytic bound 1-(1-delta)^L" in text


def test_confirm_reports_hovers_in_the_records(run_cli, tmp_path):
    rec = tmp_path / "r.jsonl"
    res = run_cli(*BASE, "--shield", "mask+memory+confirm", "--records", str(rec))
    assert res.code == 0, res.err
    rows = [json.loads(line) for line in rec.read_text().splitlines()]
    assert sum(r["hovers"] for r in rows) > 0


def test_route_takes_the_assumed_model_and_reports_replans(run_cli, tmp_path):
    rec = tmp_path / "r.jsonl"
    res = run_cli(*BASE, "--shield", "route+mask", "--assume", "wind=0.1", "--json",
                  "--records", str(rec))
    assert res.code == 0, res.err
    data = json.loads(res.out)
    assert data["shield"] == "mask+route" and data["risk_assume"] == "wind=0.1,sensor-miss=0"
    assert "risk_bound" not in data  # no delta without the risk part
    rows = [json.loads(line) for line in rec.read_text().splitlines()]
    assert all(r["route_replans"] >= 1 for r in rows)
    heavy = run_cli(*BASE, "--shield", "mask+route", "--route-weight", "300", "--json")
    assert heavy.code == 0, heavy.err


@pytest.mark.parametrize(("args", "needle"), [
    (("--shield", "mask+route+route"), "part 'route' is given twice"),
    (("--shield", "mask+route", "--route-weight", "-1"), "--route-weight: route weight -1.0"),
    (("--shield", "mask+route", "--route-weight", "nan"), "must be a finite number >= 0"),
    (("--shield", "mask+risk", "--route-weight", "120"), "--route-weight: only with a shield"),
    (("--shield", "mask+route", "--assume", "wind=-0.1"), "--assume: wind=-0.1 must be in"),
    (("--shield", "mask+route", "--risk-delta", "0.02"), "--risk-delta: only with a shield"),
    (("--shield", "mask+risk+route", "--risk-delta", "1"), "--risk-delta: 1.0 must be in (0, 1)"),
    (("--shield", "mask+wings"), "--shield: shield 'mask+wings': 'wings' is not a shield part"),
    (("--shield", "mask+rta+rta"), "part 'rta' is given twice"),
    (("--shield", "memory"), "every shield part builds on 'mask'"),
    (("--shield", "mask+risk", "--assume", "wind=1"), "--assume: wind=1.0 must be in [0, 1)"),
    (("--shield", "mask+risk", "--assume", "rain=0.1"), "--assume: 'rain=0.1'"),
    (("--shield", "mask+risk", "--assume", "wind=0.1,wind=0.2"), "at most once"),
    (("--shield", "mask+risk", "--risk-delta", "0"), "--risk-delta: 0.0 must be in (0, 1)"),
    (("--shield", "mask+risk", "--risk-delta", "1.5"), "must be in (0, 1)"),
    (("--shield", "mask", "--risk-delta", "0.1"), "--risk-delta: only with a shield that has"),
    (("--assume", "wind=0.1"), "--assume: only with a shield that has the risk part"),
])
def test_bad_shield_input_is_one_line_and_exit_2(run_cli, args, needle):
    res = run_cli(*BASE, *args)
    assert res.code == 2
    assert needle in res.err and len(res.err.strip().splitlines()) == 1


@pytest.mark.parametrize("command", [
    ("evaluate", "--navigator", "heuristic", "--size", "8", "--obstacles", "4"),
    ("falsify", "--navigator", "heuristic", "--size", "6", "--out", "never.json"),
])
def test_shield_is_one_parser_on_every_command(run_cli, command, tmp_path) -> None:
    """The same refusal, in one line, wherever --shield is taken; the help names the parts
    instead of listing every one of the modes."""
    res = run_cli(*command, "--shield", "mask+bogus")
    assert res.code == 2 and len(res.err.strip().splitlines()) == 1
    assert "'bogus' is not a shield part; parts are mask, memory, confirm" in res.err
    assert not (tmp_path / "never.json").exists()
    helped = " ".join(run_cli(command[0], "--help").out.split())  # argparse wraps lines
    assert "mask, memory, confirm, risk, route, rta" in helped
    assert "mask+confirm+risk+route+rta" not in helped  # no list of the 33 modes
