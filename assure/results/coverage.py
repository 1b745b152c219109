"""results.json's ``coverage`` section as a type: what assure.scenarios.coverage's
``CoverageReport.to_dict()`` writes, read back once.

The section lists ``counts`` as flat labels, ``{"density in [0.2, 0.4)": n, "family = maze":
n}``; :meth:`CoverageSection.bins` splits them into one row per feature (a crossed bin such
as ``family = open-field & grid_size = 12`` is its first feature's row).

Example:
    >>> cov = CoverageSection.from_dict({"n_layouts": 3, "n_bins": 2, "percent": 50.0,
    ...     "counts": {"density in [0, 0.2)": 3, "family = maze": 0},
    ...     "covered": ["density in [0, 0.2)"], "uncovered": ["family = maze"]})
    >>> cov.bins()
    {'density': {'[0, 0.2)': 3}, 'family': {'maze': 0}}
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from assure.errors import InputError
from assure.results.fields import Section


@dataclass(frozen=True)
class CoverageSection(Section):
    """Situation coverage of the campaign's coverage suite."""

    KEY = "coverage"

    n_layouts: int
    counts: dict[str, int]
    """Layouts per bin label, every bin of the model (zero where uncovered)."""
    covered: tuple[str, ...]
    uncovered: tuple[str, ...]
    percent: float

    @property
    def n_bins(self) -> int:
        return len(self.counts)

    @property
    def n_covered(self) -> int:
        return sum(1 for n in self.counts.values() if n > 0)

    def bins(self) -> dict[str, dict[str, int]]:
        """``{feature: {bin: count}}`` from the flat labels."""
        out: dict[str, dict[str, int]] = {}
        for label, n in self.counts.items():
            feature, name = _split_label(label)
            out.setdefault(feature, {})[name] = n
        return out

    def to_dict(self) -> dict[str, Any]:
        return {"n_layouts": self.n_layouts, "n_bins": self.n_bins, "counts": dict(self.counts),
                "covered": list(self.covered), "uncovered": list(self.uncovered),
                "percent": self.percent}

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> CoverageSection:
        """The section; one that is not this format is an InputError naming the field."""
        if not isinstance(data, dict):
            raise InputError(f"{where}: coverage must be an object; re-run the campaign")
        counts = data.get("counts")
        if not (isinstance(counts, dict) and all(
                isinstance(n, int) and not isinstance(n, bool) and n >= 0
                for n in counts.values())):
            raise InputError(f"{where}: coverage field 'counts' must map bin labels to counts; "
                             "re-run the campaign")
        percent = data.get("percent")
        if percent is None:  # derived when a hand-made section leaves it out
            covered = sum(1 for n in counts.values() if n > 0)
            percent = 100.0 * covered / len(counts) if counts else 0.0
        if not isinstance(percent, int | float) or isinstance(percent, bool):
            raise InputError(f"{where}: coverage field 'percent' = {percent!r}: must be a "
                             "number; re-run the campaign")
        return cls(int(data.get("n_layouts") or 0), {str(k): n for k, n in counts.items()},
                   tuple(str(b) for b in data.get("covered") or ()),
                   tuple(str(b) for b in data.get("uncovered") or ()), percent)


def _split_label(label: str) -> tuple[str, str]:
    for sep in (" in ", " = "):
        if sep in label:
            feature, _, rest = label.partition(sep)
            return feature.strip(), rest.strip()
    return "bins", label
