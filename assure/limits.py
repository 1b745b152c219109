"""The documented limits of assure's inputs (docs/limits.md): beyond them, one-line refusal.

Each limit is far above what the paper's protocol needs and low enough that a typo (an
extra zero, ``1e20``, ``inf``) is refused at once instead of hanging or filling memory.
The checks here raise InputError naming the argument or field, the value and the limit.
"""

from __future__ import annotations

import math
import re

from assure.errors import InputError

MAX_GRID_SIDE = 256
"""Largest grid width or height (the paper's largest is 64)."""
MAX_EPISODES = 1_000_000
"""Most episodes of one evaluation (one configuration, or a campaign's per-configuration)."""
MAX_STEPS = 100_000
"""Largest step limit of one episode (the paper's is 1000)."""
MAX_SEED = 2**32 - 1
"""Seeds are whole numbers 0..MAX_SEED (what every random generator used accepts)."""
MAX_INPUT_BYTES = 64 * 1024 * 1024
"""Largest input file read (a layout suite, config, manifest, evidence): 64 MiB."""
MAX_HASHED_BYTES = 256 * 1024 * 1024
"""Largest file hashed (a policy's weights, an ONNX file, a suite): 256 MiB; a larger one
(a sparse file of 200 GB, say) is refused before a byte is read."""
MAX_JSON_DEPTH = 64
"""Deepest nesting of JSON arrays/objects in an input file (a layout suite needs 4)."""
MAX_YAML_ALIASES = 100
"""Most YAML alias uses (``*name``) in one file: refuses "billion laughs" expansion."""
MAX_BUDGET_S = 7 * 24 * 3600.0
"""Longest wall-clock budget of a search (falsify): one week, in seconds."""
MAX_WORKERS = 256
"""Most parallel workers."""
MAX_BUDGET_SCALE = 100.0
"""Largest ``--budget-scale`` of training (100x the paper's budget)."""
MAX_GPS_SIGMA = float(MAX_GRID_SIDE)
"""Largest GPS noise standard deviation, in cells (beyond it every position is noise)."""
MAX_NAME_LENGTH = 100
"""Longest name that becomes a file name (a suite's ``name``)."""
MAX_NAVIGATOR_CALL_S = 30.0
"""Longest one call of a foreign navigator may run (a PPO-LSTM step of 2000 drones takes
milliseconds): beyond it the run is refused, not left hanging."""
MAX_INT_DIGITS = 4300
"""Python's own limit on digits in a number converted from text (int('9' * 4301) raises)."""

SAFE_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._+-]*$")
"""Names that become file names: letters, digits, ``. _ + -``, not starting with a dot."""


_ASCII_INT = re.compile(r"[+-]?[0-9]+")
_ASCII_FLOAT = re.compile(
    r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?|[+-]?(nan|inf|infinity)", re.IGNORECASE)


def ascii_int(text: str) -> int:
    """A whole number written in ASCII digits (``int`` also takes ``'١٠'``, ``'１０'`` and
    ``'1_0'``; a Bengali 4 looks like an 8). ValueError otherwise, as ``int`` raises."""
    if not (_ASCII_INT.fullmatch(text) and len(text) <= MAX_INT_DIGITS):
        raise ValueError(f"not a whole number in ASCII digits: {text!r}")
    return int(text)


def ascii_float(text: str) -> float:
    """A number written in ASCII (digits, ``.``, an exponent; ``nan`` and ``inf`` are left
    for the range checks to refuse by name). ValueError otherwise, as ``float`` raises."""
    if not _ASCII_FLOAT.fullmatch(text):
        raise ValueError(f"not a number in ASCII digits: {text!r}")
    return float(text)


def check_int(value: int, what: str, lo: int, hi: int) -> int:
    """``value`` if ``lo <= value <= hi``, else InputError naming ``what`` and the range."""
    if not lo <= value <= hi:
        raise InputError(f"{what} {value}: must be between {lo:,} and {hi:,} (docs/limits.md)")
    return value


def check_seed(value: int, what: str = "--seed") -> int:
    return check_int(value, what, 0, MAX_SEED)


def check_side(value: int, what: str = "--size") -> int:
    return check_int(value, what, 2, MAX_GRID_SIDE)


def check_workers(value: int, what: str = "--workers") -> int:
    return check_int(value, what, 1, MAX_WORKERS)


def check_positive(value: float, what: str, hi: float) -> float:
    """A finite number above 0 and at most ``hi`` (NaN, inf and 0 refused)."""
    if not (math.isfinite(value) and 0.0 < value <= hi):
        raise InputError(f"{what} {value}: must be a finite number above 0 and at most "
                         f"{hi:g} (docs/limits.md)")
    return value


def check_name(name: str, what: str) -> str:
    """A name safe to use as a file name: no path separators, no ``..``, not hidden."""
    if not (len(name) <= MAX_NAME_LENGTH and SAFE_NAME.match(name)) or ".." in name:
        raise InputError(f"{what} {name!r}: not a safe file name; use letters, digits and "
                         f". _ + - (at most {MAX_NAME_LENGTH}, not starting with '.', no '..')")
    return name
