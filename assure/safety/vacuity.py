"""Vacuous acceptance criteria: ones no result could fail, or that would hold on nothing.

A criterion that cannot fail (a proportion with no limit, ``count >= 0``, ``>= -inf``), one
whose limit nearly every result meets (``min_lower: 1e-9``, ``max_upper: 0.999``), or one
that holds on zero runs or trials (an empty list counted ``<= 5``, ``min_trials: 0``) is
no evidence. ``assure requirements check`` lists each as a trace defect, and the checks
judge such a criterion no-evidence, so a file that skipped the check still cannot pass on it.
"""

from __future__ import annotations

import math

from assure.safety.criteria import OPS, coefficients
from assure.safety.requirements import LOWER_LIMITS, Proportion, Rare, Value

TRIVIAL = 0.01
"""A rate limit this close to 0 (lower limits) or 1 (upper ones) is trivially satisfiable:
``min_lower: 1e-9`` holds once a single success is seen. The semantic check beside it is the
null-policy controls (assure.safety.controls): a criterion a control meets is flagged."""


def vacuity(crit: Proportion | Value | Rare) -> list[str]:
    """Why the criterion is vacuous, one reason and its fix each (empty: it is not)."""
    if isinstance(crit, Rare):
        return _rare(crit)
    return _proportion(crit) if isinstance(crit, Proportion) else _value(crit)


def _rare(crit: Rare) -> list[str]:
    """A bound limit at or above 1 - TRIVIAL holds for nearly any estimate."""
    if crit.max_upper >= 1 - TRIVIAL:
        return [f"its limit (max_upper {crit.max_upper:g}) is within {TRIVIAL:g} of 1, so "
                "nearly any estimate holds it; fix: give the limit the requirement states"]
    return []


def _proportion(crit: Proportion) -> list[str]:
    out = []
    if crit.min_trials is None:
        out.append("states no min_trials, so one trial could hold it; fix: give the fewest "
                   f"{crit.trial_label} that show it")
    elif crit.min_trials < 1:
        out.append(f"min_trials 0 lets it hold on zero {crit.trial_label}; fix: give the "
                   "fewest that show it")
    if crit.min_runs < 1:
        out.append("min_runs 0 lets it hold on zero runs; fix: give at least 1")
    return out + _limits(crit) + _too_few(crit)


def trials_for_bound(crit: Proportion) -> int | None:
    """The fewest trials whose bound, with no event against it, meets the criterion's limit
    at each claim's level (family-wise over its required suites when grouped by suite)."""
    family = len(crit.require_suites) if "suite" in crit.group_by and crit.require_suites else 1
    tail = (1.0 - crit.confidence) / family
    if crit.max_upper is not None and crit.max_upper < 1:
        return math.ceil(math.log(tail) / math.log1p(-crit.max_upper))
    if crit.min_lower is not None and crit.min_lower > 0:
        return math.ceil(math.log(tail) / math.log(crit.min_lower))
    return None


def _too_few(crit: Proportion) -> list[str]:
    need = trials_for_bound(crit)
    if need is None or crit.min_trials is None or crit.min_trials >= need:
        return []
    return [f"min_trials {crit.min_trials} cannot give the bound it claims: even a perfect "
            f"record needs {need:,} {crit.trial_label}; fix: min_trials {need} or more"]


def _limits(crit: Proportion) -> list[str]:
    limits = crit.limits()
    if not limits:
        return ["sets no limit (max_events, max_upper, max_point, min_lower or min_point), so "
                "no result could fail it; fix: add the limit the requirement states"]
    if not any(_binds(name, value) for name, value in limits.items()):
        shown = ", ".join(f"{n} {v:g}" for n, v in limits.items())
        return [f"its limits ({shown}) hold for every rate, so no result could fail it; fix: "
                "give the limit the requirement states"]
    if not any(_binds(name, value, TRIVIAL) for name, value in limits.items()):
        shown = ", ".join(f"{n} {v:g}" for n, v in limits.items())
        return [f"its limits ({shown}) are within {TRIVIAL:g} of a rate every result meets "
                "(a lower limit at or below 1%, an upper one at or above 99%), so nearly any "
                "result holds it, a navigator's that learned nothing too; fix: give the limit "
                "the requirement states"]
    events = coefficients(crit.events)
    if crit.upper_side and not any(events.values()):
        return [f"its events '{crit.events}' are always 0, so no result could fail it; fix: "
                "count the events the requirement forbids"]
    if not crit.upper_side and _same(events, coefficients(crit.trials)):
        return [f"its events equal its trials ('{crit.trials}'), so the rate is always 1 and "
                "no result could fail it; fix: count the events the requirement asks for"]
    return []


def _binds(name: str, value: float, slack: float = 0.0) -> bool:
    """Whether some rate more than ``slack`` from the easy end could break this limit
    (rates and bounds lie in [0, 1])."""
    if name == "max_events":
        return True
    return value > slack if name in LOWER_LIMITS else value < 1 - slack


def _same(a: dict[str, int], b: dict[str, int]) -> bool:
    keys = set(a) | set(b)
    return all(a.get(k, 0) == b.get(k, 0) for k in keys)


def _value(crit: Value) -> list[str]:
    v = crit.value
    if isinstance(v, bool) or not isinstance(v, int | float):
        return []
    subject = f"count of {crit.path}" if crit.measure == "count" else crit.path
    said = f"'{subject} {crit.op} {v:g}'"
    if crit.measure == "value":
        if _always(crit.op, v):
            return [f"{said} holds for every number, so no result could fail it; fix: give "
                    "the finite threshold the requirement states"]
        return []
    if _always_count(crit.op, v):
        return [f"{said} holds for every count, so no result could fail it; fix: require "
                "what must exist (e.g. >= 1)"]
    if OPS[crit.op](0, v):
        return [f"{said} holds on an empty list, i.e. on zero runs; fix: require at least one "
                "(>= 1), or fan out over the items with '*' so an empty list is no-evidence"]
    return []


def _always(op: str, v: float) -> bool:
    """``x OP v`` holds for every number x."""
    if math.isnan(v):
        return op == "!="
    return (op in (">=", ">") and v == -math.inf) or (op in ("<=", "<") and v == math.inf)


def _always_count(op: str, v: float) -> bool:
    """``n OP v`` holds for every whole number n >= 0."""
    if op == "!=":
        # Only a whole number >= 0 can equal a count; against anything else != always holds.
        return not math.isfinite(v) or v < 0 or v != int(v)
    return {">=": v <= 0, ">": v < 0, "<=": v == math.inf, "<": v == math.inf}.get(op, False)
