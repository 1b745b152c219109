"""JSON text that every parser accepts (RFC 8259): no NaN, no Infinity.

Python's ``json`` writes ``NaN`` and ``Infinity`` by default, which JavaScript's
``JSON.parse`` and many CI tools reject, refusing the whole file. assure writes every JSON
file and every ``--json`` output through :func:`dumps`: a non-finite number becomes
``null`` (a value that is undefined, such as SPL over no solvable layout), and an encoder
asked for anything else non-finite fails rather than emit it.

Example:
    >>> dumps({"spl": float("nan"), "bound": float("inf"), "n": [1, 2.5]}, sort_keys=True)
    '{"bound": null, "n": [1, 2.5], "spl": null}'
"""

from __future__ import annotations

import json
import math
from typing import Any


def finite(value: Any) -> Any:
    """``value`` with every non-finite float (at any depth) replaced by None."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [finite(v) for v in value]
    return value


def dumps(obj: Any, **kwargs: Any) -> str:
    """``json.dumps`` of ``finite(obj)``, refusing NaN and Infinity (``allow_nan=False``)."""
    if not _is_finite(obj):
        obj = finite(obj)
    return json.dumps(obj, allow_nan=False, **kwargs)


def _is_finite(obj: Any) -> bool:
    """Whether ``obj`` holds no non-finite float: the C encoder (compact) refuses one and is
    some ten times faster than walking it in Python (results.json holds millions of values)."""
    try:
        json.dumps(obj, allow_nan=False)
    except (ValueError, TypeError):  # TypeError: not JSON at all, which the write then names
        return False
    return True
