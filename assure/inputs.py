"""Bounded reads of user-named files: every input kind goes through here.

A file is refused in one line, saying what is actually wrong, when it is missing, a
folder, a FIFO or device (reading one would block or never end), larger than
MAX_INPUT_BYTES, not UTF-8, JSON nested deeper than MAX_JSON_DEPTH, or YAML with a
duplicate key or more than MAX_YAML_ALIASES aliases. Limits: docs/limits.md.
"""

from __future__ import annotations

import errno
import json
import os
import re
import stat
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from assure.errors import InputError
from assure.limits import MAX_INPUT_BYTES, MAX_INT_DIGITS, MAX_JSON_DEPTH, MAX_YAML_ALIASES

_KINDS = ((stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))


def _check_stat(path: Path, mode: int, size: int, what: str) -> None:
    if stat.S_ISDIR(mode):
        raise InputError(f"{path}: is a folder, not a {what}; give the file inside it")
    for test, kind in _KINDS:
        if test(mode):
            raise InputError(f"{path}: is {kind}, not a regular {what}; give a file")
    if size > MAX_INPUT_BYTES:
        raise InputError(f"{path}: {size:,} bytes, larger than the {MAX_INPUT_BYTES:,}-byte "
                         "input limit (docs/limits.md); split it")


def read_bytes(path: str | os.PathLike[str], what: str = "file") -> bytes:
    """A regular file's bytes, at most MAX_INPUT_BYTES; anything else raises InputError."""
    path = Path(path)
    try:
        # stat before open: opening a FIFO for reading blocks until a writer comes.
        info = os.stat(path)
        _check_stat(path, info.st_mode, info.st_size, what)
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as handle:
            info = os.fstat(handle.fileno())  # the file opened may not be the one stat-ed
            _check_stat(path, info.st_mode, info.st_size, what)
            data = handle.read(MAX_INPUT_BYTES + 1)
    except FileNotFoundError:
        raise InputError(f"{path}: no such {what}; check the path") from None
    except OSError as exc:
        fix = "choose a shorter path" if exc.errno == errno.ENAMETOOLONG else \
            "check the path and its permissions"
        raise InputError(f"{path}: cannot read ({exc.strerror or exc}); {fix}") from None
    _check_stat(path, stat.S_IFREG, len(data), what)
    return data


def read_text(path: str | os.PathLike[str], what: str = "file") -> str:
    """A regular file's UTF-8 text (see :func:`read_bytes`); other encodings refused."""
    return decode_utf8(read_bytes(path, what), str(path))


_STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.DOTALL)


_BRACKETS = bytes(b for b in range(256) if b not in b"[]{}")
_STEP = np.zeros(256, dtype=np.int64)
_STEP[[91, 123]], _STEP[[93, 125]] = 1, -1


def json_depth(text: str) -> int:
    """Deepest nesting of arrays and objects in JSON ``text`` (strings ignored)."""
    if "\\" in text:
        outside = _STRING.sub('""', text)
    else:  # no escaped quote: the strings are what lies between pairs of quotes (C speed)
        outside = "".join(text.split('"')[::2])
    brackets = outside.encode("utf-8").translate(None, _BRACKETS)
    return int(np.cumsum(_STEP[np.frombuffer(brackets, dtype=np.uint8)]).max(initial=0))


def check_json_depth(text: str, where: str) -> None:
    """Refuse JSON nested beyond MAX_JSON_DEPTH (the parser would recurse out of stack)."""
    depth = json_depth(text)
    if depth > MAX_JSON_DEPTH:
        raise InputError(f"{where}: JSON nested {depth} deep, beyond the limit of "
                         f"{MAX_JSON_DEPTH} (docs/limits.md)")


def parse_json(text: str | bytes, where: str) -> Any:
    """JSON ``text`` parsed, refusing nesting beyond MAX_JSON_DEPTH and numbers beyond
    Python's digit limit (``where`` names it). Bytes must be UTF-8."""
    if isinstance(text, bytes):
        text = decode_utf8(text, where)
    check_json_depth(text, where)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"{where}:{exc.lineno}: not valid JSON ({exc.msg})") from None
    except ValueError as exc:  # int('9' * 4301): Python's int-conversion limit
        raise InputError(f"{where}: {digits_message(exc)}") from None
    except RecursionError:
        raise InputError(f"{where}: JSON nested too deep to read (docs/limits.md)") from None


def digits_message(exc: ValueError) -> str:
    """The refusal of a number beyond Python's digit limit (the ValueError it raised)."""
    return (f"a number of more than {MAX_INT_DIGITS:,} digits, Python's limit; no field "
            "needs one (docs/limits.md)")


def decode_utf8(data: bytes, where: str) -> str:
    """``data`` as UTF-8 text; InputError naming the first bad byte otherwise."""
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"{where}: not UTF-8 text (byte 0x{data[exc.start]:02x} at offset "
                         f"{exc.start}); save it as UTF-8") from None


def read_json(path: str | os.PathLike[str], what: str = "JSON file") -> Any:
    """A bounded JSON file (see :func:`read_bytes`, :func:`parse_json`)."""
    return parse_json(read_text(path, what), str(path))


class UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys and alias floods."""

    def __init__(self, stream: Any) -> None:
        super().__init__(stream)
        self.n_aliases = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            self.n_aliases += 1
            if self.n_aliases > MAX_YAML_ALIASES:
                event = self.peek_event()
                raise yaml.composer.ComposerError(
                    None, None, f"more than {MAX_YAML_ALIASES} aliases (docs/limits.md)",
                    event.start_mark)
        return super().compose_node(parent, index)


def _unique_mapping(loader: UniqueKeyLoader, node: yaml.MappingNode, deep: bool = False) -> Any:
    loader.flatten_mapping(node)
    seen = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in seen:
            # PyYAML keeps the last duplicate silently; the first would be lost unseen.
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key '{key}' (remove one)", key_node.start_mark)
        seen.add(key)
    return loader.construct_mapping(node, deep=deep)


UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _unique_mapping)


def parse_yaml(text: str, where: str, loader: type[yaml.SafeLoader] = UniqueKeyLoader) -> Any:
    """YAML ``text`` parsed safely; any problem is one InputError with the line."""
    try:
        return yaml.load(text, Loader=loader)  # noqa: S506 - a SafeLoader subclass
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = f" at line {mark.line + 1}" if mark else ""
        problem = exc.problem or exc.context or "syntax error"
        raise InputError(f"{where}: not valid YAML{line}: {problem}; fix it there") from None
    except yaml.YAMLError as exc:
        raise InputError(f"{where}: not valid YAML: {str(exc).splitlines()[0]}") from None
    except RecursionError:
        raise InputError(f"{where}: YAML nested too deep to read (docs/limits.md)") from None
    except ValueError as exc:  # an int of more than 4300 digits
        raise InputError(f"{where}: {digits_message(exc)}") from None


def read_yaml(path: str | os.PathLike[str], what: str = "YAML file") -> Any:
    """A bounded YAML file, duplicate keys refused (see :func:`parse_yaml`)."""
    return parse_yaml(read_text(path, what), str(path))
