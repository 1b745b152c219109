"""Build what an evaluation runs from names: navigator + shield mode (+ risk model), faults.

The CLI's flags for the shield's parts are assure.commands.shield_args'."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from assure.evaluation.runner import Disturbance
from assure.navigators.base import Navigator
from assure.navigators.registry import content_sha256, make_navigator
from assure.shield.modes import ShieldMode
from assure.shield.risk import RiskOptions
from assure.shield.route import RouteOptions


def build_navigator(
    name: str, shield: str | ShieldMode = "off", risk: RiskOptions | None = None,
    route: RouteOptions | None = None, *, reuse: bool = False,
) -> Navigator:
    """The navigator, wrapped in the runtime shield unless ``shield`` is off; ``risk`` is
    the risk part's disturbance model and delta, ``route`` the route part's pricing (their
    defaults when None). ``reuse``: a learned navigator this process already loaded and
    checked from the same content is taken again (:func:`loaded_navigator`)."""
    inner = loaded_navigator(name) if reuse else make_navigator(name)
    return ShieldMode.parse(shield).wrap(inner, risk=risk, route=route)


_LOADED: dict[tuple[str, str], Navigator] = {}
"""Learned navigators this process loaded, by (path, content hash): a campaign worker runs
many units of one policy, and building and contract-checking it for each was repeated work."""


def loaded_navigator(name: str) -> Navigator:
    """``make_navigator(name)``, built and contract-checked once per process per content.

    The content is checked at every call, as a fresh load would check it (a policy
    folder's signature and every file's sha256, an ONNX file's sha256), so a file changed
    between calls is refused or loaded anew, never flown from the old copy. Only policy
    folders and ONNX files are kept: their navigators hold no per-episode memory on the
    object. Baselines are built afresh (they cost nothing), and plugins too: their code is
    not ours to trust with a second run on the same object."""
    digest = content_sha256(name)
    if digest is None:
        return make_navigator(name)
    key = (str(Path(name)), digest)
    if key not in _LOADED:
        _LOADED[key] = make_navigator(name)
    return _LOADED[key]


def build_disturbance(spec: str | None, label: str = "fault"
                      ) -> tuple[Disturbance | None, dict[str, Any]]:
    """The fault models of a fault spec (None for none) and their settings; a bad spec is
    an InputError naming the spec ``label`` (assure.shield.faults.parse_faults)."""
    if not spec or spec == "none":
        return None, {}
    from assure.shield.faults import describe_faults, parse_faults

    disturbance = parse_faults(spec, label)
    return disturbance, describe_faults(disturbance)
