"""Layout suites on disk: a JSON object ``{"layouts": [...]}``, a single layout, or JSON Lines."""

from __future__ import annotations

import json
import os
from collections.abc import Iterable
from pathlib import Path

from assure.errors import InputError, LayoutError
from assure.fileio import atomic_write_text, read_input_text
from assure.inputs import check_json_depth, digits_message
from assure.world.layout import Layout


def load_suite(path: str | os.PathLike[str]) -> list[Layout]:
    """Read and validate every layout of a suite file; errors name the file and layout."""
    path = Path(path)
    text = read_input_text(path)
    if path.suffix == ".jsonl":
        return _parse_lines(path, text)
    try:
        check_json_depth(text, str(path))
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise LayoutError(f"{path}: not valid JSON at line {exc.lineno}: {exc.msg}") from None
    except ValueError as exc:  # Python's int-conversion digit limit
        raise LayoutError(f"{path}: {digits_message(exc)}") from None
    except InputError as exc:
        raise LayoutError(str(exc)) from None
    if isinstance(data, dict) and "layouts" in data:
        items = data["layouts"]
        if not isinstance(items, list):
            raise LayoutError(f"{path}: field 'layouts' must be a list of layouts")
        return [Layout.from_dict(d, _where(path, i, d)) for i, d in enumerate(items)]
    return [Layout.from_dict(data, str(path))]


def _parse_lines(path: Path, text: str) -> list[Layout]:
    layouts = []
    for lineno, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            check_json_depth(line, f"{path}: line {lineno}")
            data = json.loads(line)
        except json.JSONDecodeError as exc:
            raise LayoutError(f"{path}: line {lineno} is not valid JSON: {exc.msg}") from None
        except ValueError as exc:
            raise LayoutError(f"{path}: line {lineno}: {digits_message(exc)}") from None
        except InputError as exc:
            raise LayoutError(str(exc)) from None
        layouts.append(Layout.from_dict(data, f"{path}: line {lineno}"))
    return layouts


def _where(path: Path, index: int, data: object) -> str:
    ident = data.get("id") if isinstance(data, dict) else None
    return f"{path}: layout {index}" + (f" (id {ident!r})" if isinstance(ident, str) else "")


def save_suite(path: str | os.PathLike[str], layouts: Iterable[Layout]) -> Path:
    """Write layouts atomically; ``.jsonl`` gives one layout a line, anything else JSON."""
    path = Path(path)
    items = list(layouts)
    if path.suffix == ".jsonl":
        text = "".join(layout.to_json() + "\n" for layout in items)
    else:
        text = json.dumps({"layouts": [lay.to_dict() for lay in items]}) + "\n"
    return atomic_write_text(path, text)
