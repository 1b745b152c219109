"""Numbers that used to be read as something else: non-ASCII digits, coerced config values,
NaN thresholds, numbers beyond Python's digit limit. Each is one line, exit 2."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from assure.limits import ascii_float, ascii_int

EVAL = ["evaluate", "--navigator", "heuristic", "--size", "8", "--obstacles", "4"]


def _one_line(res) -> str:
    assert res.code == 2, (res.code, res.err)
    assert res.err.count("\n") == 1 and res.err.startswith("assure: error: "), res.err
    return res.err


@pytest.mark.parametrize("text", ["١٠", "１０", "1_0", "৪", " 10\u00a0", "10\n"])
def test_numeric_arguments_take_ascii_digits_only(run_cli, text: str) -> None:
    # int() reads each as a number: Arabic-Indic 10, full-width 10, 1_0 and Bengali 4
    # (which looks like an 8) all ran.
    err = _one_line(run_cli(*EVAL, "--episodes", text))
    assert "argument --episodes: invalid int value" in err


@pytest.mark.parametrize("spec", ["wind=١", "wind=０.1", "sensor-miss=0_1"])
def test_fault_values_take_ascii_digits_only(run_cli, spec: str) -> None:
    assert "ASCII digits" in _one_line(run_cli(*EVAL, "--episodes", "2", "--fault", spec))


def test_ascii_parsers_take_what_a_person_writes() -> None:
    assert ascii_int("12") == 12 and ascii_int("-3") == -3 and ascii_int("+4") == 4
    assert ascii_float("0.5") == 0.5 and ascii_float("1e-3") == 0.001 and ascii_float(".5") == 0.5
    for bad in ("١٠", "1_0", "0x10", "", "1e3"):
        with pytest.raises(ValueError):
            ascii_int(bad)


@pytest.mark.parametrize(("key", "value"), [
    ("episodes", True),       # YAML's `on` / `yes`: ran 1 episode
    ("seed", True),           # `seed: yes` was seed 1
    ("seed", "7"),
    ("max_steps", 60.0),
])
def test_the_campaign_config_coerces_nothing(run_cli, tmp_path: Path, key, value) -> None:
    cfg = {"name": "t", "seed": 1, "max_steps": 60, "navigators": [{"name": "heuristic"}],
           "paper": {"episodes": 4, "configurations": [[8, 4]]}}
    if key == "episodes":
        cfg["paper"]["episodes"] = value
    else:
        cfg[key] = value
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(cfg))
    err = _one_line(run_cli("run-campaign", "--config", str(path), "--out",
                            str(tmp_path / "out")))
    assert "valid integer, not" in err and repr(value) in err
    assert not (tmp_path / "out").exists()


def test_a_nan_threshold_is_refused(run_cli, tmp_path: Path) -> None:
    text = Path("assure/data/requirements.yaml").read_text()
    marker = "        value: 1\n"
    assert marker in text
    path = tmp_path / "r.yaml"
    path.write_text(text.replace(marker, "        value: .nan\n", 1))
    assert "NaN" in _one_line(run_cli("requirements", "check", str(path)))


@pytest.mark.parametrize(("name", "text"), [
    ("layout.json", '{"size": [8, 8], "seed": ' + "9" * 5000 + "}"),
    ("suite.jsonl", '{"size": [8, 8], "seed": ' + "9" * 5000 + "}\n"),
])
def test_a_number_beyond_the_digit_limit_in_json(run_cli, tmp_path: Path, name, text) -> None:
    path = tmp_path / name
    path.write_text(text)
    assert "4,300 digits" in _one_line(run_cli("layout", "check", str(path)))


@pytest.mark.parametrize("command", [["run-campaign", "--config"], ["requirements", "check"],
                                     ["ffa", "check"], ["scenarios", "generate", "--suite"]])
def test_a_number_beyond_the_digit_limit_in_yaml(run_cli, tmp_path: Path, command) -> None:
    path = tmp_path / "big.yaml"
    path.write_text("seed: " + "9" * 5000 + "\n")
    extra = ["--out", str(tmp_path / "o.json")] if command[0] == "scenarios" else []
    assert "4,300 digits" in _one_line(run_cli(*command, str(path), *extra))
