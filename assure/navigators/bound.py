"""Foreign code (plugins, ONNX graphs, imported models) run under a time bound per call.

What a navigator from outside does is not assure's code: it may hang (an ONNX ``Loop`` of
2^62 iterations, a plugin that sleeps), raise ``SystemExit`` (which would end the command
with exit 0 having written nothing) or ``KeyboardInterrupt`` of its own. :func:`call_bounded`
runs one call so that each of these becomes a :class:`ForeignFailure` (an InputError: exit
2, one line), and a call that runs past MAX_NAVIGATOR_CALL_S is stopped.

The bound is kept by one watchdog thread per process: it interrupts the main thread with
SIGALRM (Python code), and calls the navigator's ``cancel`` hook (onnxruntime's
``RunOptions.terminate``: a graph running in C never returns to Python). A bound against
accidents and hostile models, not a sandbox: a plugin is code running in this process.
"""

from __future__ import annotations

import _signal
import math
import os
import signal
import threading
import time
from collections.abc import Callable
from typing import Any, TypeVar

from assure import limits
from assure.errors import InputError

T = TypeVar("T")
POLL_S = 0.05
"""How often the watchdog looks at the clock: the bound is kept within this."""


class ForeignFailure(InputError):
    """Foreign code failed, hung or tried to end the process (exit 2, one line)."""


class CallTimeout(BaseException):
    """Raised in the main thread when a bounded call runs out of time.

    A BaseException, so a plugin's own ``except Exception`` does not swallow it."""


_IDLE: tuple[int, float, Callable[[], Any] | None] = (0, math.inf, None)


class _Watchdog:
    """The per-process thread that stops a call once its deadline has passed.

    ``current`` is the running call's (token, deadline, cancel), set and read as one tuple
    (one store: the thread never sees half of a call's bookkeeping); ``fired_for`` the token
    of the call it last stopped. A stop meant for a call that has since ended is ignored."""

    def __init__(self) -> None:
        self.pid = os.getpid()
        self.current = _IDLE
        self.fired_for = -1
        self.tokens = 0
        self.main = threading.main_thread().ident
        threading.Thread(target=self._watch, name="assure-call-bound", daemon=True).start()

    def _watch(self) -> None:
        while True:
            time.sleep(POLL_S)
            token, deadline, cancel = self.current
            if time.monotonic() > deadline:
                self.fired_for = token
                self._stop(cancel)

    def _stop(self, cancel: Callable[[], Any] | None) -> None:
        if cancel is not None:
            try:
                cancel()
            except Exception:  # noqa: S110 - the signal below is the other way out
                pass
        if self.main is not None and signal.getsignal(signal.SIGALRM) is _on_alarm:
            signal.pthread_kill(self.main, signal.SIGALRM)


_watchdog: _Watchdog | None = None
_user_interrupt: bool | None = None
"""None: SIGINT not watched (every KeyboardInterrupt counts as the user's); else whether
a real Ctrl-C has come."""


def _on_alarm(signum: int, frame: Any) -> None:
    """Raise CallTimeout into the foreign code of the call that ran out of time.

    Not in call_bounded's own frame (its bookkeeping after the call returned: a graph that
    onnxruntime stopped comes back there, and the alarm sent with the stop must not escape
    its except and finally clauses as a traceback), nor for a call that has ended."""
    dog = _watchdog
    if dog is None or frame is not None and frame.f_code is call_bounded.__code__:
        return
    token, deadline, _ = dog.current
    if dog.fired_for == token and deadline < math.inf:
        raise CallTimeout


def _armed() -> _Watchdog:
    """This process's watchdog (a forked worker starts its own) with SIGALRM handled."""
    global _watchdog
    if _watchdog is None or _watchdog.pid != os.getpid():
        _watchdog = _Watchdog()
    # _signal's getsignal: the same handler, without signal's enum conversion (which was
    # the largest part of the guard's cost per step); installed only where none is yet.
    if threading.current_thread() is threading.main_thread() and \
            _signal.getsignal(signal.SIGALRM) == signal.SIG_DFL:
        signal.signal(signal.SIGALRM, _on_alarm)
    return _watchdog


def watch_interrupts() -> None:
    """Tell a real Ctrl-C (SIGINT) from a KeyboardInterrupt that foreign code raises.

    Called by the CLI; without it every KeyboardInterrupt counts as the user's."""
    global _user_interrupt

    def on_sigint(signum: int, frame: Any) -> None:
        global _user_interrupt
        _user_interrupt = True
        raise KeyboardInterrupt

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, on_sigint)
        _user_interrupt = False


def _is_users() -> bool:
    return _user_interrupt is None or _user_interrupt


BOUND_ENV = "ASSURE_NAVIGATOR_CALL_S"
"""Sets a shorter (or longer) bound, in seconds, than MAX_NAVIGATOR_CALL_S."""


def call_bound() -> float:
    """The bound of one call: $ASSURE_NAVIGATOR_CALL_S, else MAX_NAVIGATOR_CALL_S."""
    text = os.environ.get(BOUND_ENV)
    if text is None:
        return limits.MAX_NAVIGATOR_CALL_S
    try:
        value = limits.ascii_float(text)
    except ValueError:
        raise InputError(f"${BOUND_ENV} {text!r}: not a number of seconds") from None
    return limits.check_positive(value, f"${BOUND_ENV}", limits.MAX_BUDGET_S)


def call_bounded(what: str, fn: Callable[..., T], *args: Any,
                 cancel: Callable[[], Any] | None = None) -> T:
    """``fn(*args)`` within MAX_NAVIGATOR_CALL_S; ``what`` names the call in errors.

    Exceptions of ``fn`` pass through (callers name them); ``SystemExit``, a
    ``KeyboardInterrupt`` the user did not send, and running out of time become a
    ForeignFailure."""
    dog = _armed()
    outer = dog.current
    bound = call_bound()
    dog.tokens += 1
    token = dog.tokens
    late = (f"{what}: still running after {bound:g} s, the bound of one navigator call "
            "(docs/limits.md); make it return sooner")
    try:
        try:
            dog.current = (token, time.monotonic() + bound, cancel)
            return fn(*args)
        finally:
            dog.current = outer  # one store: from here on no stop is meant for this call
    except CallTimeout:
        raise ForeignFailure(late) from None
    except SystemExit as exc:
        raise ForeignFailure(f"{what}: raised SystemExit({exc.code!r}) (foreign code may not "
                             "end the process); raise an exception instead") from None
    except KeyboardInterrupt:
        if _is_users():
            raise
        raise ForeignFailure(f"{what}: raised KeyboardInterrupt without a Ctrl-C; raise an "
                             "exception instead") from None
    except Exception:
        if dog.fired_for == token:  # onnxruntime's error on terminate: the bound stopped it
            raise ForeignFailure(late) from None
        raise
