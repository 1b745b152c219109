"""Navigators from outside the code: ``module:Class``, or a name under the entry-point group
``assure.navigators`` (docs/navigators.md).

A plugin is a class built with no arguments whose instances keep the navigator protocol of
:mod:`assure.navigators.base`; subclassing :class:`~assure.navigators.base.Navigator` gives
``predict``, ``initial_state`` and ``reset_state`` for free. Whatever the loader returns is
contract-checked by :func:`assure.navigators.registry.checked` before it flies.

Example:
    >>> nav = load_plugin("assure.examples.wall_follower:WallFollower")
    >>> nav.name  # the class's own name; one that sets none is named by the spec
    'wall-follower'
    >>> load_plugin("no_such_module:Nav")
    Traceback (most recent call last):
    ...
    assure.errors.InputError: navigator 'no_such_module:Nav': cannot import module ...
"""

from __future__ import annotations

import hashlib
import importlib
import inspect
import os
import re
from functools import cache
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any

from assure.errors import InputError
from assure.fileio import sha256_file
from assure.navigators.base import Navigator
from assure.navigators.bound import ForeignFailure, call_bounded

GROUP = "assure.navigators"
"""Entry-point group a package registers its navigators under."""
SPEC = re.compile(r"^[A-Za-z_]\w*(\.[A-Za-z_]\w*)*:[A-Za-z_]\w*$")
"""``module.path:ClassName`` (no file paths: a plugin is imported, never executed from disk)."""
FIX = "subclass assure.navigators.base.Navigator and define distribution (docs/navigators.md)"


def is_plugin_spec(name: str) -> bool:
    """Whether ``name`` reads as ``module:Class``."""
    return bool(SPEC.match(name))


@cache
def registered() -> dict[str, str]:
    """Entry-point name -> ``module:Class`` for every installed plugin navigator.

    Read once per process: reading every installed package's metadata took about 0.1 s,
    and a campaign asked at every navigator name and every work unit (docs/benchmarks.md,
    "Campaign profile")."""
    return {ep.name: ep.value for ep in entry_points(group=GROUP)}


def resolve(name: str) -> str | None:
    """The ``module:Class`` that ``name`` means (a spec, or an entry-point name), else None."""
    if is_plugin_spec(name):
        return name
    return registered().get(name)


def load_plugin(name: str) -> Navigator:
    """An instance of the plugin class ``name`` names, not yet contract-checked."""
    spec = resolve(name)
    if spec is None:
        raise InputError(f"navigator {name!r}: not module:Class nor an entry point of "
                         f"{GROUP}; write package.module:ClassName")
    cls = _import_class(name, spec)
    try:
        navigator = call_bounded(f"navigator {name!r}: {spec}()", cls)
    except ForeignFailure:
        raise
    except Exception as exc:  # the plugin's own code: any failure is the plugin's
        raise InputError(f"navigator {name!r}: {spec}() raised {type(exc).__name__}: "
                         f"{exc}; the class must build with no arguments") from None
    _check_protocol(name, navigator)
    if getattr(type(navigator), "name", Navigator.name) == Navigator.name:
        navigator.name = name  # runs are labelled by what the user wrote
    return navigator


def _import_class(name: str, spec: str) -> type:
    module_name, _, class_name = spec.partition(":")
    try:
        module = call_bounded(f"navigator {name!r}: import {module_name}",
                              importlib.import_module, module_name)
    except ForeignFailure:
        raise
    except Exception as exc:  # ImportError, or the module's own code failing at import
        raise InputError(f"navigator {name!r}: cannot import module {module_name!r} "
                         f"({type(exc).__name__}: {exc}); install it or add its folder to "
                         "PYTHONPATH") from None
    cls = getattr(module, class_name, None)
    if not inspect.isclass(cls):
        raise InputError(f"navigator {name!r}: module {module_name!r} has no class "
                         f"{class_name!r}; name a class defined in it")
    if inspect.isabstract(cls):
        missing = ", ".join(sorted(cls.__abstractmethods__))
        raise InputError(f"navigator {name!r}: {spec} does not define {missing}; {FIX}")
    return cls


def _check_protocol(name: str, navigator: Any) -> None:
    """The protocol's methods are there (check_navigator then checks what they do)."""
    if not isinstance(navigator, Navigator):
        raise InputError(f"navigator {name!r}: {type(navigator).__name__} is not a "
                         f"Navigator; {FIX}")
    missing = [m for m in ("distribution", "predict", "initial_state", "reset_state",
                           "episode_stats") if not callable(getattr(navigator, m, None))]
    if missing:
        raise InputError(f"navigator {name!r}: {', '.join(missing)} not callable; {FIX}")


MAX_PLUGIN_FILES = 2000
"""Most source files of one plugin's module tree (docs/limits.md)."""


def plugin_files(name: str) -> list[Path]:
    """The plugin's module tree: every ``.py`` file of its top-level package, or, for a
    top-level module, every ``.py`` file beside it (the helpers it may import). A plugin
    inside assure is its one file (the rest is the code fingerprint's)."""
    spec = resolve(name) or name
    cls = _import_class(name, spec)
    source = getattr(inspect.getmodule(cls), "__file__", None)
    if not source:
        return []
    top = importlib.import_module(spec.partition(":")[0].split(".")[0])
    here = Path(__file__).resolve().parents[1]
    if Path(source).resolve().is_relative_to(here):
        return [Path(source)]
    if getattr(top, "__path__", None):
        base = Path(next(iter(top.__path__)))
        files = (p for p in base.rglob("*.py") if "__pycache__" not in p.parts)
    else:
        files = Path(top.__file__).parent.glob("*.py")
    found = sorted(p for p in files if p.is_file())
    if len(found) > MAX_PLUGIN_FILES:
        raise InputError(f"navigator {name!r}: its module tree holds {len(found)} files, "
                         f"more than {MAX_PLUGIN_FILES} (docs/limits.md); package it alone")
    return found


def plugin_sha256(name: str) -> str:
    """sha256 over the plugin's module tree (:func:`plugin_files`): its code is outside
    assure's fingerprint, and a changed helper module changes what it does."""
    files = plugin_files(name)
    if not files:
        return ""
    base = Path(os.path.commonpath([p.parent for p in files]))  # where it lies is not hashed
    digest = hashlib.sha256()
    for path in files:
        rel = path.relative_to(base).as_posix()
        digest.update(rel.encode() + b"\0" + bytes.fromhex(sha256_file(path)))
    return digest.hexdigest()
