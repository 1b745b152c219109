"""Reading one object of results.json: each refusal is one line naming the file and field.

The typed sections (assure.results.sections) read their objects through :class:`Fields`, so
every section refuses a malformed value the same way: ``results.json: falsification run
field 'episodes' = -1: must be a count; re-run the campaign``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, ClassVar, Self, TypeVar

from assure.errors import InputError

T = TypeVar("T")

FIX = "re-run the campaign"
"""What mends a results.json that is not this format: the campaign writes it anew."""


def _shown(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


class Fields:
    """One object of results.json (``what`` names it in messages) read field by field."""

    def __init__(self, data: Any, where: str, what: str) -> None:
        if not isinstance(data, dict):
            raise InputError(f"{where}: {what} must be an object, not {_shown(data)}; {FIX}")
        self.data: dict[str, Any] = data
        self.where, self.what = where, what

    def refuse(self, key: str, must: str) -> InputError:
        return InputError(f"{self.where}: {self.what} field {key!r} = "
                          f"{_shown(self.data.get(key))}: must be {must}; {FIX}")

    def _value(self, key: str) -> Any:
        if key not in self.data:
            raise InputError(f"{self.where}: {self.what} lacks field {key!r}; {FIX}")
        return self.data[key]

    def text(self, key: str) -> str:
        value = self._value(key)
        if not isinstance(value, str):
            raise self.refuse(key, "text")
        return value

    def flag(self, key: str) -> bool:
        value = self._value(key)
        if not isinstance(value, bool):
            raise self.refuse(key, "true or false")
        return value

    def count(self, key: str) -> int:
        value = self._value(key)
        if not _is_count(value):
            raise self.refuse(key, "a count")
        return int(value)

    def number(self, key: str) -> float:
        value = self._value(key)
        if not _is_number(value):
            raise self.refuse(key, "a number")
        return value

    def optional_count(self, key: str) -> int | None:
        value = self.data.get(key)
        if value is not None and not _is_count(value):
            raise self.refuse(key, "a count or null")
        return value

    def optional_number(self, key: str) -> float | None:
        value = self.data.get(key)
        if value is not None and not _is_number(value):
            raise self.refuse(key, "a number or null")
        return value

    def optional_flag(self, key: str) -> bool | None:
        value = self.data.get(key)
        if value is not None and not isinstance(value, bool):
            raise self.refuse(key, "true, false or null")
        return value

    def obj(self, key: str) -> dict[str, Any]:
        value = self._value(key)
        if not isinstance(value, dict):
            raise self.refuse(key, "an object")
        return value

    def optional_obj(self, key: str) -> dict[str, Any] | None:
        value = self.data.get(key)
        if value is not None and not isinstance(value, dict):
            raise self.refuse(key, "an object or null")
        return value

    def objects(self, key: str) -> tuple[dict[str, Any], ...]:
        value = self._value(key)
        if not (isinstance(value, list) and all(isinstance(v, dict) for v in value)):
            raise self.refuse(key, "a list of objects")
        return tuple(value)

    def texts(self, key: str) -> tuple[str, ...]:
        value = self._value(key)
        if not (isinstance(value, list) and all(isinstance(v, str) for v in value)):
            raise self.refuse(key, "a list of text")
        return tuple(value)

    def keyed(self, parse: Callable[[Any, str, str], T]) -> dict[str, T]:
        """Every field read by ``parse(value, where, key)``: an object keyed by name."""
        return {str(k): parse(v, self.where, str(k)) for k, v in self.data.items()}

    def rest(self, known: tuple[str, ...]) -> dict[str, Any]:
        """The fields not in ``known``, as written."""
        return {k: v for k, v in self.data.items() if k not in known}


def _is_count(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


class Section:
    """A top-level section of results.json, under the key ``KEY``."""

    KEY: ClassVar[str]

    @classmethod
    def from_dict(cls, data: Any, where: str = "results.json") -> Self:
        raise NotImplementedError

    @classmethod
    def of(cls, results: Mapping[str, Any], where: str = "results.json") -> Self | None:
        """The section of a results dict, typed; None when the campaign wrote none."""
        value = results.get(cls.KEY)
        return None if value is None else cls.from_dict(value, where)
