"""Building blocks of the campaign config (assure.campaign.config): strictness and checks."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, ConfigDict, Field

from assure import limits


class Strict(BaseModel):
    """A config section: unknown keys refused, values frozen, no inf or nan."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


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


Configurations = Annotated[list[tuple[int, int]], AfterValidator(
    lambda pairs: unique([configuration(p) for p in pairs], "configuration"))]
