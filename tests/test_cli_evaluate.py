import json

import pytest

from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite


def test_evaluate_json_has_the_promised_keys(run_cli):
    res = run_cli("evaluate", "--navigator", "heuristic", "--size", "16", "--obstacles", "16",
                  "--episodes", "40", "--seed", "3", "--json")
    assert res.code == 0, res.err
    data = json.loads(res.out)
    for key in ("navigator", "episodes", "successes", "collisions", "timeouts", "halted",
                "solvable", "mean_reward", "mean_length", "median_length", "spl"):
        assert key in data
    assert data["episodes"] == 40 and data["deterministic"] is False
    assert data["successes"] + data["collisions"] + data["timeouts"] + data["halted"] == 40


def test_evaluate_is_reproducible_and_deterministic_flag_is_reported(run_cli):
    args = ("evaluate", "--navigator", "random", "--size", "8", "--obstacles", "6",
            "--episodes", "30", "--seed", "1", "--max-steps", "50", "--json")
    a, b = json.loads(run_cli(*args).out), json.loads(run_cli(*args).out)
    assert a == b
    det = json.loads(run_cli(*args, "--deterministic").out)
    assert det["deterministic"] is True


def test_evaluate_a_suite_and_write_records(run_cli, tmp_path):
    suite = save_suite(tmp_path / "s.jsonl", sample_layouts((8, 8), 4, 12, 0).layouts())
    records = tmp_path / "rec.jsonl"
    res = run_cli("evaluate", "--navigator", "planner", "--suite", str(suite),
                  "--records", str(records), "--json")
    assert res.code == 0, res.err
    lines = [json.loads(x) for x in records.read_text().splitlines()]
    assert len(lines) == 12 and {"layout", "outcome", "steps", "reward", "optimal"} <= set(lines[0])


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--navigator", "nope", "--size", "8", "--obstacles", "2"], "navigator 'nope'"),
        (["--navigator", "heuristic", "--size", "8", "--obstacles", "-1"], "obstacles -1"),
        (["--navigator", "heuristic", "--size", "4", "--obstacles", "15"], "at most 14"),
        (["--navigator", "heuristic", "--size", "8", "--obstacles", "2", "--episodes", "-3"],
         "--episodes -3"),
        (["--navigator", "heuristic", "--size", "8"], "--obstacles: required"),
        (["--navigator", "heuristic", "--suite", "missing.json"], "missing.json: no such file"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(run_cli, args, needle, tmp_path):
    records = tmp_path / "out.jsonl"
    res = run_cli("evaluate", *args, "--records", str(records))
    assert res.code == 2
    assert needle in res.err and "Traceback" not in res.err
    assert len(res.err.strip().splitlines()) == 1
    assert not records.exists()


def test_layout_check_and_show(run_cli, tmp_path):
    path = tmp_path / "one.json"
    path.write_text(json.dumps({"size": [3, 2], "obstacles": [[1, 1]], "start": [0, 0],
                                "goal": [2, 1], "id": "tiny"}))
    res = run_cli("layout", "check", str(path))
    assert res.code == 0 and "1 valid layout" in res.out
    shown = run_cli("layout", "show", str(path)).out.splitlines()
    assert shown[1:5] == ["+---+", "|.#G|", "|S..|", "+---+"]


def test_layout_check_refuses_a_bad_file(run_cli, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"size": [3, 3], "obstacles": [[0, 0]], "start": [0, 0], "goal": [1, 1]}')
    res = run_cli("layout", "check", str(path))
    assert res.code == 2 and "field 'start' [0, 0] is on an obstacle" in res.err
    path.write_text("{oops")
    assert "not valid JSON" in run_cli("layout", "check", str(path)).err
