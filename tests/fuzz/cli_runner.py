"""Run the real ``assure`` CLI in a fresh process per call, cheaply.

A cold ``assure`` start imports numpy, scipy and torch (about a second of CPU); a fuzz
suite of hundreds of calls would take minutes. So one server process imports
``assure.cli`` once, then forks a child per call: the child is a new process with its own
working directory, stdout/stderr files, exit code and wall-clock bound, and runs exactly
what the console script runs (``sys.exit(main())``, an uncaught exception printing its
traceback). ``tests/fuzz/test_fuzz_cli.py`` also checks a few calls through the installed
``assure`` script itself, so the two stay the same.
"""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

SERVER = r'''
import importlib, json, os, signal, sys, time, traceback
import assure.cli

# Import once what the commands import (some lazily), so each forked call starts warm.
assure.cli.build_parser()
for name in ("assure.scenarios", "assure.campaign.run", "assure.training.artifact",
             "assure.training.loop", "assure.shield", "assure.safety", "assure.distinct"):
    importlib.import_module(name)
# The ONNX checks import onnx (its ml_dtypes: about a second of CPU a call), if installed.
# Not onnxruntime: its import starts a thread, and a forked child must not inherit one.
try:
    importlib.import_module("onnx")
except ImportError:
    pass

def child(req):
    os.chdir(req["cwd"])
    for fd, name in ((1, "stdout"), (2, "stderr")):
        f = os.open(req[name], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        os.dup2(f, fd)
        os.close(f)
    os.environ.update(req.get("env", {}))
    sys.argv = ["assure", *req["argv"]]
    code = 1
    try:
        code = assure.cli.main(req["argv"])
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except BaseException:
        traceback.print_exc()
        code = 1
    sys.stdout.flush(); sys.stderr.flush()
    os._exit(code)

for line in sys.stdin:
    req = json.loads(line)
    t0 = time.monotonic()
    pid = os.fork()
    if pid == 0:
        child(req)
    code, timed_out = None, False
    while code is None:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            code = os.waitstatus_to_exitcode(status)
        elif time.monotonic() - t0 > req["timeout"]:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            code, timed_out = -9, True
        else:
            time.sleep(0.005)
    print(json.dumps({"code": code, "timed_out": timed_out,
                      "seconds": time.monotonic() - t0}), flush=True)
'''


@dataclass
class Run:
    code: int
    out: str
    err: str
    timed_out: bool
    seconds: float


class CliServer:
    """A long-lived server that runs ``assure ARGS`` in a forked child per call."""

    def __init__(self, workdir: Path) -> None:
        self.workdir = workdir
        self.n_calls = 0
        self.proc = subprocess.Popen([sys.executable, "-c", SERVER], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, text=True)

    def run(self, argv: list[str], cwd: Path, timeout: float = 30.0,
            env: dict[str, str] | None = None) -> Run:
        self.n_calls += 1
        out, err = (self.workdir / f"call{self.n_calls}.{n}" for n in ("out", "err"))
        req = {"argv": argv, "cwd": str(cwd), "stdout": str(out), "stderr": str(err),
               "timeout": timeout, "env": env or {}}
        self.proc.stdin.write(json.dumps(req) + "\n")
        self.proc.stdin.flush()
        reply = json.loads(self.proc.stdout.readline())
        return Run(reply["code"], out.read_text(errors="replace"),
                   err.read_text(errors="replace"), reply["timed_out"], reply["seconds"])

    def close(self) -> None:
        self.proc.stdin.close()
        self.proc.wait(timeout=30)
        self.proc.stdout.close()
