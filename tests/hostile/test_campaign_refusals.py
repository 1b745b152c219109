"""Campaign configs that used to write outside --out, give silently wrong evidence, leave
files behind or end in a traceback: each is refused in one line, before anything is made."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from assure.campaign.lock import StoreLock
from assure.campaign.run import run_campaign
from assure.errors import InputError
from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite


def _config(tmp_path: Path, **over) -> Path:
    save_suite(tmp_path / "tiny.json", sample_layouts((8, 8), 4, 6, 5).layouts())
    cfg = {"name": "t", "root": ".", "seed": 1, "max_steps": 60, "chunk": 10,
           "navigators": [{"name": "heuristic"}],
           "paper": {"episodes": 6, "configurations": [[8, 4]]},
           "suites": [{"name": "tiny", "file": "tiny.json"}], "output": "out", **over}
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def _refused(tmp_path: Path, needle: str, **over) -> None:
    out = tmp_path / "o"
    with pytest.raises(InputError, match=needle):
        run_campaign(_config(tmp_path, **over), out=out)
    assert not out.exists(), f"a refused campaign left {list(out.rglob('*'))}"


def test_a_suite_name_cannot_escape_out(tmp_path: Path) -> None:
    _refused(tmp_path, "not a safe file name",
             suites=[{"name": "../../../escape", "file": "tiny.json"}])
    assert not list(tmp_path.parent.glob("escape.json"))


@pytest.mark.parametrize(("over", "needle"), [
    ({"navigators": [{"name": "heuristic"}, {"name": "heuristic"}]}, "listed twice"),
    ({"suites": [{"name": "a", "file": "tiny.json"}, {"name": "a", "file": "tiny.json"}]},
     "listed twice"),
    ({"faults": {"navigators": ["planner"], "settings": ["wind=0.1"]}},
     "not one of the campaign's navigators"),
    ({"paper": {"episodes": 6, "configurations": [[8, 4], [8, 4]]}}, "listed twice"),
    ({"falsification": {"navigators": ["heuristic", "heuristic"], "budget_s": 1}},
     "listed twice"),
])
def test_silently_wrong_evidence_is_refused(tmp_path: Path, over: dict, needle: str) -> None:
    _refused(tmp_path, needle, **over)


@pytest.mark.parametrize(("over", "needle"), [
    ({"navigators": [{"name": "policies/none"}]}, "optional"),
    ({"backend": "cloud"}, "backend"),
    ({"requirements": "missing.yaml"}, "no such"),
    ({"faults": {"navigators": ["heuristic"], "settings": ["wind=2"]}}, "wind=2"),
    ({"faults": {"navigators": ["heuristic"], "settings": ["wind=0.1"],
                 "shields": ["mask+risk"]}}, "declare the disturbance model"),
    ({"faults": {"navigators": ["heuristic"], "settings": ["wind=0.1"], "suites": ["nope"]}},
     "not one of the campaign's suites"),
    ({"suites": [{"name": "tiny", "file": "missing.json"}]}, "no such"),
    ({"seed": -1}, "seed"),
    ({"paper": {"episodes": 10**12, "configurations": [[8, 4]]}}, "episodes"),
    ({"paper": {"episodes": 6, "configurations": [[100000, 4]]}}, "grid size"),
    ({"workers": 0}, "workers"),
    ({"falsification": {"navigators": ["heuristic"], "budget_s": float("inf")}}, "budget_s"),
])
def test_a_refused_campaign_leaves_no_file(tmp_path: Path, over: dict, needle: str) -> None:
    _refused(tmp_path, needle, **over)


def _refuse_late(*_args, **_kw):
    raise InputError("refused after the store was made")


def test_a_run_refused_mid_way_removes_what_it_made(tmp_path: Path, monkeypatch) -> None:
    from assure.campaign import analyses

    monkeypatch.setattr(analyses, "coverage", _refuse_late)
    with pytest.raises(InputError, match="after the store"):
        run_campaign(_config(tmp_path), out=tmp_path / "o")
    assert not (tmp_path / "o").exists()  # store, suites/ and the folder itself gone


def test_a_refusal_in_an_old_out_keeps_the_old_files(tmp_path: Path, monkeypatch) -> None:
    from assure.campaign import analyses

    cfg = _config(tmp_path)
    run_campaign(cfg, out=tmp_path / "o")
    (tmp_path / "o" / "mine.txt").write_text("the user's")
    before = sorted(p.name for p in (tmp_path / "o").iterdir())
    monkeypatch.setattr(analyses, "coverage", _refuse_late)
    with pytest.raises(InputError):
        run_campaign(cfg, out=tmp_path / "o")
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == before


def test_a_junk_store_is_refused_in_one_line(tmp_path: Path) -> None:
    out = tmp_path / "o"
    out.mkdir()
    (out / "campaign.sqlite").write_bytes(b"not a database at all" * 100)
    with pytest.raises(InputError, match="not a campaign store"):
        run_campaign(_config(tmp_path), out=out)


def test_cli_workers_zero_is_refused(run_cli, tmp_path: Path) -> None:
    res = run_cli("run-campaign", "--config", str(_config(tmp_path)), "--out",
                  str(tmp_path / "o"), "--workers", "0")
    assert res.code == 2 and "--workers 0" in res.err and not (tmp_path / "o").exists()


def test_a_second_campaign_on_the_same_store_is_refused_naming_the_holder(
        tmp_path: Path) -> None:
    out = tmp_path / "o"
    out.mkdir()
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time; from pathlib import Path; "
         "from assure.campaign.lock import StoreLock; "
         "StoreLock(Path(sys.argv[1])).acquire(); print('held', flush=True); time.sleep(60)",
         str(out / "campaign.sqlite")], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(InputError, match=f"pid {holder.pid}"):
            run_campaign(_config(tmp_path), out=out)
        assert not (out / "campaign.sqlite").exists()
    finally:
        holder.kill()
        holder.wait()
        holder.stdout.close()
    run_campaign(_config(tmp_path), out=out)  # the kernel dropped the dead holder's lock


def test_the_lock_is_released_on_close(tmp_path: Path) -> None:
    lock = StoreLock(tmp_path / "campaign.sqlite")
    lock.acquire()
    with pytest.raises(InputError, match=f"pid {os.getpid()}"):
        StoreLock(tmp_path / "campaign.sqlite").acquire()
    lock.release()
    again = StoreLock(tmp_path / "campaign.sqlite")
    again.acquire()
    again.release()
