"""OS conditions and hostile names: a closed stdout, a deleted working directory, Ctrl-C at
any moment, names holding newlines, ANSI escapes or control characters, names too long.
Each ends in (at most) one stderr line, never a traceback, and XML stays well-formed."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from assure.errors import printable
from assure.gate.junit import _xml_safe
from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite

ASSURE = [sys.executable, "-c", "import sys; from assure.cli import main; sys.exit(main())"]


def _env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(Path(__file__).parents[2])}


def test_a_closed_stdout_ends_quietly(tmp_path: Path) -> None:
    big = tmp_path / "big.json"
    save_suite(big, sample_layouts((64, 64), 100, 200, 1).layouts())
    proc = subprocess.Popen([*ASSURE, "layout", "show", str(big)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env=_env())
    proc.stdout.readline()
    proc.stdout.close()  # `| head -1`
    err = proc.stderr.read().decode()
    proc.stderr.close()
    assert proc.wait(timeout=120) == 141 and err == "", err


def test_a_deleted_working_directory_is_one_line(tmp_path: Path) -> None:
    gone = tmp_path / "gone"
    gone.mkdir()
    script = f"cd {gone} && rmdir {gone} && exec \"$@\""
    res = subprocess.run(["sh", "-c", script, "sh", *ASSURE, "layout", "check", "x.json"],
                         capture_output=True, text=True, env=_env(), timeout=120)
    assert res.returncode == 2 and res.stderr.count("\n") == 1, res.stderr
    assert "working directory no longer exists" in res.stderr


@pytest.mark.parametrize("delay_s", [0.3, 1.0, 3.0])
def test_ctrl_c_at_any_moment_is_no_traceback(delay_s: float) -> None:
    # Sent once Python itself has started (its own start-up is out of assure's reach): in
    # the imports, in the navigator's load, or in the evaluation.
    ready = "import sys; sys.stderr.write('ready\\n'); sys.stderr.flush(); "
    proc = subprocess.Popen([sys.executable, "-c", ready + ASSURE[2], "evaluate",
                             "--navigator", "heuristic", "--size", "64", "--obstacles", "400",
                             "--episodes", "100000"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=_env())
    assert proc.stderr.readline() == b"ready\n"
    time.sleep(delay_s)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert "Traceback" not in err.decode(), err.decode()
    assert proc.returncode in (130, -signal.SIGINT), proc.returncode


@pytest.mark.parametrize("name", ["a\nb.json", "\x1b[31mred.json", "tab\there\x07.json"])
def test_names_are_echoed_escaped(run_cli, tmp_path: Path, name: str) -> None:
    res = run_cli("layout", "check", str(tmp_path / name))
    assert res.code == 2 and res.err.count("\n") == 1, res.err
    assert "\x1b" not in res.err and "\x07" not in res.err
    assert printable(name) in res.err


def test_printable_escapes_as_repr_does() -> None:
    assert printable("ok name") == "ok name"
    assert printable("a\nb\x1b[0m") == "a\\nb\\x1b[0m"


def test_a_too_long_input_name_is_one_line(run_cli) -> None:
    res = run_cli("layout", "check", "y" * 5000 + ".json")
    assert res.code == 2 and res.err.count("\n") == 1 and len(res.err) < 600, res.err


def test_xml_holds_any_name() -> None:
    root = ET.Element("testsuite", name="assure.gate[policies/\x1b[31mppo\x00@mask]")
    ET.SubElement(root, "failure", message="row \x07").text = "\x0b\x0c and é"
    _xml_safe(root)
    parsed = ET.fromstring(ET.tostring(root, encoding="utf-8"))
    assert parsed.get("name") == "assure.gate[policies/\\x1b[31mppo\\x00@mask]"
    assert parsed[0].text == "\\x0b\\x0c and é"
    json.dumps(parsed.attrib)
