"""``assure distinct``: exit 0 when distinct, 1 when not, 2 on bad input (one line)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from assure.world.sampling import CHUNK, sample_layouts
from assure.world.suite import save_suite

SPEC = {"sampler": "assure.world.sampling.LayoutStream", "chunk": CHUNK,
        "lessons": [{"lesson": 0, "size": [12, 12], "n_obstacles": 16, "seed": 8,
                     "n_layouts": 600}]}


@pytest.fixture
def files(tmp_path: Path) -> dict[str, Path]:
    (tmp_path / "policy").mkdir()
    (tmp_path / "policy" / "training_set.json").write_text(json.dumps(SPEC))
    copies = sample_layouts((12, 12), 16, 600, 8).layouts()[100:103]
    fresh = sample_layouts((12, 12), 16, 40, 9).layouts()
    save_suite(tmp_path / "leaky.json", copies + fresh)
    save_suite(tmp_path / "clean.jsonl", fresh)
    return {"policy": tmp_path / "policy", "leaky": tmp_path / "leaky.json",
            "clean": tmp_path / "clean.jsonl", "dir": tmp_path}


def test_distinct_exits_0(run_cli, files) -> None:
    res = run_cli("distinct", "--train", str(files["policy"]), "--test", str(files["clean"]))
    assert res.code == 0, res.err
    assert "verdict: distinct" in res.out


def test_duplicates_exit_1_with_json(run_cli, files) -> None:
    out = files["dir"] / "report.json"
    res = run_cli("distinct", "--train", str(files["policy"]), "--test", str(files["leaky"]),
                  "--json", "--out", str(out))
    assert res.code == 1
    report = json.loads(res.out)
    assert report["kinds"]["exact"]["test_layouts"] == 3
    assert report["verdict"] == "not distinct"
    assert json.loads(out.read_text()) == report


def test_thresholds_file_can_allow_it(run_cli, files) -> None:
    path = files["dir"] / "thr.yaml"
    path.write_text("max_exact_fraction: 0.1\n")
    res = run_cli("distinct", "--train", str(files["policy"]), "--test", str(files["leaky"]),
                  "--thresholds", str(path))
    assert res.code == 0, res.out


@pytest.mark.parametrize(
    ("mutate", "needle"),
    [
        (lambda f: ["--train", str(f["dir"] / "nope.json"), "--test", str(f["clean"])],
         "no such file"),
        (lambda f: ["--train", str(f["policy"]), "--test", str(f["dir"] / "nope.json")],
         "no such file"),
        (lambda f: ["--train", str(f["policy"]), "--test", str(f["policy"] / "training_set.json")],
         "missing field"),
        (lambda f: ["--train", str(f["policy"]), "--test", str(f["clean"]), "--limit", "0"],
         "limit"),
    ],
)
def test_bad_input_exits_2_in_one_line(run_cli, files, mutate, needle) -> None:
    res = run_cli("distinct", *mutate(files))
    assert res.code == 2
    assert needle in res.err and res.err.count("\n") == 1 and "Traceback" not in res.err


def test_bad_thresholds_file_exits_2(run_cli, files) -> None:
    path = files["dir"] / "thr.yaml"
    path.write_text("max_exact: 0.1\n")
    res = run_cli("distinct", "--train", str(files["policy"]), "--test", str(files["clean"]),
                  "--thresholds", str(path))
    assert res.code == 2 and "unknown field 'max_exact'" in res.err
    path.write_text("max_exact_fraction: 3\n")
    res = run_cli("distinct", "--train", str(files["policy"]), "--test", str(files["clean"]),
                  "--thresholds", str(path))
    assert res.code == 2 and "max_exact_fraction" in res.err
