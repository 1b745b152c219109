"""Validate marked YAML against pydantic models; the first error becomes one precise line.

The message names the file, the line, the field (as a dotted path) and the fix, e.g.
``ffa.yaml:42: field 'functions[3].deviations[0].guideword': input should be 'not provided',
... ; fix: use one of those values``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, ConfigDict, ValidationError

from assure.errors import InputError
from assure.safety.marked_yaml import line_of

M = TypeVar("M", bound=BaseModel)


class Strict(BaseModel):
    """Base of the safety data models: frozen, unknown keys refused (typos are errors)."""

    model_config = ConfigDict(frozen=True, extra="forbid", use_attribute_docstrings=True)


_FIXES = {
    "missing": "add this field",
    "extra_forbidden": "remove it or correct its spelling",
    "literal_error": "use one of the values listed",
    "enum": "use one of the values listed",
    "string_type": "give a string",
    "int_type": "give a whole number",
    "int_parsing": "give a whole number",
    "float_type": "give a number",
    "float_parsing": "give a number",
    "bool_type": "give true or false",
    "bool_parsing": "give true or false",
    "list_type": "give a list ([...] or '- item' lines)",
    "dict_type": "give a mapping (key: value lines)",
    "model_type": "give a mapping (key: value lines)",
    "too_short": "add at least one entry",
    "string_pattern_mismatch": "follow the pattern shown",
    "union_tag_invalid": "use one of the kinds listed",
    "union_tag_not_found": "add a kind field",
    "greater_than_equal": "give a larger value",
    "less_than_equal": "give a smaller value",
}


def dotted(loc: tuple[Any, ...]) -> str:
    """``("functions", 3, "name")`` -> ``functions[3].name``."""
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(top level)"


def validate(model: type[M], data: Any, path: str | Path) -> M:
    """Build ``model`` from marked ``data`` or raise InputError naming file:line and field."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        err = exc.errors(include_url=False)[0]
        loc = tuple(p for p in err["loc"] if not _is_union_tag(p))
        if err["type"] in ("union_tag_invalid", "union_tag_not_found"):
            # The error sits on the mapping; the field to fix is its discriminator.
            loc += (str(err.get("ctx", {}).get("discriminator", "kind")).strip("'\""),)
        fix = _FIXES.get(err["type"], "correct the value")
        raise fail(path, data, loc, err["msg"], fix) from None


def _is_union_tag(part: Any) -> bool:
    # Unions add a member's tag ('proportion', 'float', ...) to loc; it names no key.
    return isinstance(part, str) and part in UNION_TAGS


UNION_TAGS: set[str] = {"float", "int", "str", "bool", "list[str]", "none", "constrained-str"}
"""Union member tags that pydantic inserts into error locations (models add theirs)."""


def fail(path: str | Path, data: Any, loc: tuple[Any, ...], problem: str, fix: str) -> InputError:
    """An InputError for a problem at ``loc`` in ``data`` loaded from ``path``."""
    line = line_of(data, loc)
    where = f"{path}:{line}" if line else str(path)
    problem = problem[0].lower() + problem[1:] if problem else problem
    return InputError(f"{where}: field '{dotted(loc)}': {problem}; fix: {fix}")
