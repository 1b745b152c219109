"""A YAML loader that remembers where each value came from, for line-precise error messages.

Mappings load as :class:`MarkedDict` and sequences as :class:`MarkedList`: plain ``dict`` and
``list`` subclasses (pydantic accepts them as they are) that also carry the 1-based line of
each key and item, so a schema error deep inside a file can name the line to fix.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from assure.errors import InputError


class MarkedDict(dict):
    """A mapping with ``line`` (where it starts) and ``lines`` (key -> line of that key)."""

    line: int = 0
    lines: dict[Any, int]


class MarkedList(list):
    """A sequence with ``line`` (where it starts) and ``lines`` (index -> line of that item)."""

    line: int = 0
    lines: list[int]


class _MarkedLoader(yaml.SafeLoader):
    """SafeLoader (no arbitrary objects) whose containers record their source lines."""


def _construct_mapping(loader: _MarkedLoader, node: yaml.MappingNode) -> MarkedDict:
    loader.flatten_mapping(node)
    out = MarkedDict()
    out.line, out.lines = node.start_mark.line + 1, {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in out:
            raise _duplicate(key, key_node)
        out[key] = loader.construct_object(value_node, deep=True)
        out.lines[key] = key_node.start_mark.line + 1
    return out


def _duplicate(key: Any, node: yaml.Node) -> yaml.MarkedYAMLError:
    # PyYAML silently keeps the last duplicate key; a reviewer would never see the first.
    return yaml.constructor.ConstructorError(
        None, None, f"duplicate key '{key}' (remove one)", node.start_mark
    )


def _construct_sequence(loader: _MarkedLoader, node: yaml.SequenceNode) -> MarkedList:
    out = MarkedList(loader.construct_object(child, deep=True) for child in node.value)
    out.line = node.start_mark.line + 1
    out.lines = [child.start_mark.line + 1 for child in node.value]
    return out


_MarkedLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_MarkedLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


def load_marked(path: str | Path) -> Any:
    """Parse a YAML file into marked containers; syntax errors raise InputError with the line."""
    where = Path(path)
    from assure.inputs import read_text

    text = read_text(where, "YAML file")
    try:
        return yaml.load(text, Loader=_MarkedLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else 0
        problem = exc.problem or exc.context or "invalid YAML"
        raise InputError(f"{where}:{line}: YAML syntax: {problem}; fix the YAML there") from None
    except yaml.YAMLError as exc:
        raise InputError(f"{where}: YAML syntax: {exc}; fix the YAML") from None
    except RecursionError:
        raise InputError(f"{where}: YAML nested too deep to read (docs/limits.md)") from None
    except ValueError as exc:  # an int of more than 4300 digits
        from assure.inputs import digits_message

        raise InputError(f"{where}: {digits_message(exc)}") from None


def line_of(data: Any, loc: Sequence[Any]) -> int:
    """The line of the deepest value along ``loc`` that the file marks (0 when unknown)."""
    line = getattr(data, "line", 0)
    node = data
    for key in loc:
        if isinstance(node, MarkedDict) and key in node:
            line, node = node.lines.get(key, line), node[key]
        elif isinstance(node, MarkedList) and isinstance(key, int) and 0 <= key < len(node):
            line, node = node.lines[key], node[key]
        else:
            break
    return line
