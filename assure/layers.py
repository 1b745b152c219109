"""The layer order of assure's packages: the one place it is written.

A module may import from its own layer's package or from any layer below it, never from a
layer above; packages in one layer are independent of each other. ``tests/test_layers.py``
walks the import graph (every ``import`` in every module, including those inside functions
and under ``TYPE_CHECKING``) and fails on an upward import, an import between two packages
of one layer, an import cycle, or a package missing from this list. docs/architecture.md
describes the same order.
"""

from __future__ import annotations

LAYERS: tuple[tuple[str, ...], ...] = (
    ("errors", "layers"),
    ("limits",),
    ("inputs", "strict_json"),
    ("fileio", "outputs", "fingerprint", "environment", "backends", "data"),
    ("world",),
    ("navigators",),
    ("shield", "examples"),
    ("evaluation",),
    ("scenarios", "rare"),
    ("distinct", "training"),
    ("results",),
    ("safety",),
    ("gate",),
    ("report",),
    ("campaign",),
    ("commands",),
    ("cli",),
    ("__main__",),
)
"""Lowest first: each name is a package or module directly under ``assure/``."""


def layer_of(name: str) -> int:
    """The layer index of ``assure.<name>...`` (ValueError for a name not placed)."""
    top = name.split(".")[1] if name.startswith("assure.") else name
    for i, layer in enumerate(LAYERS):
        if top in layer:
            return i
    raise ValueError(f"assure.{top} is in no layer of assure/layers.py; place it there")
