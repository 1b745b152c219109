"""Every scenario family by name: the one place a new family is registered."""

from __future__ import annotations

from assure.errors import InputError
from assure.scenarios.corridor import Corridor
from assure.scenarios.cul_de_sac import CulDeSac
from assure.scenarios.dense_clutter import DenseClutter
from assure.scenarios.family import Family
from assure.scenarios.maze import Maze
from assure.scenarios.open_field import OpenField
from assure.scenarios.pocket import Pocket
from assure.scenarios.spiral import Spiral
from assure.scenarios.unsolvable import Unsolvable
from assure.scenarios.wall_gap import WallGap

FAMILIES: dict[str, Family] = {
    fam.name: fam
    for fam in (
        CulDeSac(), Corridor(), WallGap(), DenseClutter(), Maze(), Spiral(), Pocket(),
        OpenField(), Unsolvable(),
    )
}
"""Registered families, keyed by the name used in suite YAML and layout tags."""


def get_family(name: object, where: str = "family") -> Family:
    """The family called ``name``; InputError naming ``where`` and the known names if none."""
    if isinstance(name, str) and name in FAMILIES:
        return FAMILIES[name]
    raise InputError(f"{where}: unknown family {name!r}; known: {', '.join(FAMILIES)}")
