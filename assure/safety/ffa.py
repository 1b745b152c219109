"""The functional failure analysis (FFA) as data: functions x guidewords -> deviations.

Hodge et al. (2020), Sect. 6.1: each system function is taken in turn with the guidewords
*not provided*, *provided when not required* and *provided incorrectly*; each deviation's
worst credible effect is a hazard (or none), and hazardous deviations yield requirements.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal, get_args

from pydantic import Field

from assure.fileio import sha256_file
from assure.safety.marked_yaml import load_marked
from assure.safety.schema import Strict, fail, validate

Guideword = Literal["not provided", "provided when not required", "provided incorrectly"]
GUIDEWORDS: tuple[Guideword, ...] = get_args(Guideword)
Severity = Literal["catastrophic", "hazardous", "major", "minor", "none"]
NON_HAZARDOUS = ("none", "minor")
"""Severities a row may carry without naming a hazard."""
ID_PATTERN = r"^[A-Z][A-Z0-9]*(-[A-Z0-9]+)*$"


class Hazard(Strict):
    """A hazard state of the system that could lead to harm."""

    id: str = Field(pattern=ID_PATTERN)
    """Short id, e.g. ``H-COLLISION``."""
    name: str
    """What the hazard is, in a few words."""
    description: str = ""
    """Longer explanation: when it arises and what harm follows."""
    severity: Severity
    """Worst credible severity of the harm."""


class Deviation(Strict):
    """One FFA row: a function under one guideword."""

    id: str = Field(pattern=ID_PATTERN)
    """Row id, e.g. ``FFA-MOVE-2``; requirements cite it."""
    guideword: Guideword
    """Which kind of deviation this row considers."""
    deviation: str
    """The failure mode: what going wrong this way means for this function."""
    effects: str
    """Worst credible effect on the system and its surroundings."""
    hazard: str | None = None
    """The hazard id this deviation can cause; null when it is not hazardous (minor/none)."""
    severity: Severity
    """Severity of the worst credible effect ("none": no safety effect)."""
    causes: list[str] = []
    """Credible causes, the recommender's own first."""
    mitigations: list[str] = []
    """Existing or planned barriers against the deviation or its effect."""
    requirements: list[str] = []
    """Ids of the safety requirements derived from this row."""
    paper: bool = False
    """True for the rows of the paper's Table 3."""
    note: str = ""
    """Free text: why this row is judged as it is."""

    @property
    def hazardous(self) -> bool:
        """A row is hazardous when it can lead to a hazard."""
        return self.hazard is not None


class Function(Strict):
    """A system function and its deviations, one per guideword."""

    id: str = Field(pattern=ID_PATTERN)
    """Function id, e.g. ``F-MOVE``."""
    name: str
    """The function as the paper names it, e.g. "Determine which way to move"."""
    allocated_to: Literal["recommender", "platform", "operator"]
    """Who implements it: the navigation recommender, the drone platform, or the operator."""
    description: str = ""
    """What the function does."""
    deviations: list[Deviation] = Field(min_length=1)
    """The FFA rows for this function."""


class Ffa(Strict):
    """The whole analysis."""

    system: str
    """The system analysed."""
    guidewords: list[Guideword] = list(GUIDEWORDS)
    """The guidewords applied to every function."""
    hazards: list[Hazard] = Field(min_length=1)
    """Hazards the deviations can lead to."""
    assumptions: list[dict[str, str]] = []
    """Operating assumptions (id, text): context for the safety argument."""
    functions: list[Function] = Field(min_length=1)
    """The functions analysed."""
    source: str | None = None
    """The file it was loaded from (set by :func:`load_ffa`)."""
    sha256: str | None = None
    """The file's sha256 (set by :func:`load_ffa`)."""

    def rows(self) -> list[tuple[Function, Deviation]]:
        """Every (function, deviation) pair, in file order."""
        return [(f, d) for f in self.functions for d in f.deviations]

    def hazard(self, hazard_id: str) -> Hazard | None:
        """The hazard with this id, or None."""
        return next((h for h in self.hazards if h.id == hazard_id), None)


def load_ffa(path: str | Path) -> Ffa:
    """Load and validate an FFA file; any problem raises InputError with file:line."""
    data = load_marked(path)
    ffa = validate(Ffa, data, path)
    _check_ids(ffa, data, path)
    _check_complete(ffa, data, path)
    return ffa.model_copy(update={"source": str(path), "sha256": sha256_file(path)})


def _check_ids(ffa: Ffa, data: Any, path: str | Path) -> None:
    seen: set[str] = set()
    for i, h in enumerate(ffa.hazards):
        _unique(h.id, seen, data, ("hazards", i, "id"), path)
    hazards = {h.id for h in ffa.hazards}
    for fi, func in enumerate(ffa.functions):
        _unique(func.id, seen, data, ("functions", fi, "id"), path)
        for di, dev in enumerate(func.deviations):
            at = ("functions", fi, "deviations", di)
            _unique(dev.id, seen, data, (*at, "id"), path)
            _check_row_hazard(dev, hazards, data, at, path)


def _check_row_hazard(dev: Deviation, hazards: set[str], data: Any, at: tuple,
                      path: str | Path) -> None:
    if dev.hazard is not None and dev.hazard not in hazards:
        known = ", ".join(sorted(hazards))
        raise fail(path, data, (*at, "hazard"), f"unknown hazard '{dev.hazard}'",
                   f"use one of {known} or add it under hazards")
    # A row judged major or worse must say which hazard it leads to, or nothing traces it.
    if dev.hazard is None and dev.severity not in NON_HAZARDOUS:
        raise fail(path, data, (*at, "hazard"),
                   f"row '{dev.id}' has severity '{dev.severity}' but names no hazard",
                   "name its hazard, or judge it minor/none")
    if dev.hazard is not None and dev.severity == "none":
        raise fail(path, data, (*at, "severity"),
                   f"row '{dev.id}' leads to hazard '{dev.hazard}' with severity none",
                   "give the hazard's worst credible severity, or remove the hazard")


def _unique(item_id: str, seen: set[str], data: Any, loc: tuple, path: str | Path) -> None:
    if item_id in seen:
        raise fail(path, data, loc, f"id '{item_id}' is used twice", "give each item its own id")
    seen.add(item_id)


def _check_complete(ffa: Ffa, data: Any, path: str | Path) -> None:
    """Every function is analysed under every guideword: FFA's claim to completeness."""
    for fi, func in enumerate(ffa.functions):
        present = {d.guideword for d in func.deviations}
        missing = [g for g in ffa.guidewords if g not in present]
        if missing:
            raise fail(path, data, ("functions", fi, "deviations"),
                       f"function '{func.name}' has no row for guideword '{missing[0]}'",
                       "add a row for it (severity: none if the deviation is not hazardous)")


def default_ffa_path() -> Path:
    """The shipped FFA (assure/data/ffa.yaml)."""
    return Path(__file__).resolve().parent.parent / "data" / "ffa.yaml"


def check_ffa_file(path: str | Path) -> Ffa:
    """Load ``path``; raise InputError on the first problem (for ``assure ffa check``)."""
    return load_ffa(path)  # load_marked says what is wrong with a path that is no file
