"""Building blocks of the campaign config (assure.campaign.config): strictness and checks."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, ConfigDict, Field
from pydantic import Strict as StrictType

from assure import limits


class Strict(BaseModel):
    """A config section: unknown keys refused, values frozen, no inf or nan, and no
    coercion: ``episodes: on`` (YAML's true), ``seed: '7'`` and ``max_steps: 60.0`` are
    refused, not read as 1, 7 and 60 (a whole number may stand for a float)."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, strict=True)


Episodes = Annotated[int, Field(ge=1, le=limits.MAX_EPISODES)]
Side = Annotated[int, Field(ge=2, le=limits.MAX_GRID_SIDE)]
Seconds = Annotated[float, Field(gt=0, le=limits.MAX_BUDGET_S)]


def unique(values: list[Any], what: str) -> list[Any]:
    """Refuse a repeated entry: listed twice, it would be counted twice (or overwritten)."""
    seen: set[Any] = set()
    for value in values:
        if value in seen:
            raise ValueError(f"{what} {value!r} is listed twice; list it once")
        seen.add(value)
    return values


def configuration(pair: tuple[int, int]) -> tuple[int, int]:
    """A (grid size, obstacles) pair that fits: start and goal need two free cells."""
    size, k = pair
    if not 2 <= size <= limits.MAX_GRID_SIDE:
        raise ValueError(f"grid size {size} must be 2..{limits.MAX_GRID_SIDE}")
    if not 0 <= k <= size * size - 2:
        raise ValueError(f"{k} obstacles do not fit a {size}x{size} grid with start and goal")
    return pair


WholeNumber = Annotated[int, StrictType()]
Pair = Annotated[tuple[WholeNumber, WholeNumber], StrictType(False)]
"""Two whole numbers, written as a YAML list (strict mode alone wants a Python tuple)."""
Configurations = Annotated[list[Pair], AfterValidator(
    lambda pairs: unique([configuration(p) for p in pairs], "configuration"))]
