"""The risk part's declared disturbance model in its canonical text form, and back.

A shield with the ``risk`` part masks moves by their collision probability under an assumed
disturbance model (assure.shield.risk). That assumption is part of what flies, so it is
declared with the shield and carried as one canonical text (what unit keys and run records
hold): ``<assume>;delta=<delta>;fallback=<fallback>``.

Example:
    >>> risk_text("sensor-miss=0.01,wind=0.05", 0.06, None)
    'wind=0.05,sensor-miss=0.01;delta=0.06;fallback=least-risky'
    >>> risk_record('wind=0.05,sensor-miss=0;delta=0.06;fallback=halt')
    {'assume': 'wind=0.05,sensor-miss=0', 'delta': 0.06, 'fallback': 'halt'}
"""

from __future__ import annotations

from typing import Any

from assure.shield.risk import RiskOptions, parse_assume


def risk_text(assume: str, delta: float, fallback: str | None) -> str:
    """The canonical declaration (what unit keys and run records hold); InputError if bad."""
    opt = parse_assume(assume, delta, fallback or "least-risky")
    return f"{opt.assumption};delta={opt.delta!r};fallback={opt.fallback}"


def risk_options(text: str) -> RiskOptions | None:
    """The risk part's options from a canonical declaration ('' : none)."""
    if not text:
        return None
    record = risk_record(text)
    if record is None:
        return None
    return parse_assume(record["assume"], record["delta"], record["fallback"])


def risk_record(text: str) -> dict[str, Any] | None:
    """A canonical declaration as results.json holds it (None for '')."""
    if not text:
        return None
    assume, delta, fallback = text.split(";")
    return {"assume": assume, "delta": float(delta.removeprefix("delta=")),
            "fallback": fallback.removeprefix("fallback=")}
