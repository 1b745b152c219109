"""Data shipped with assure (the paper's published tables, default FFA and requirements)."""

from __future__ import annotations

from functools import cache
from importlib import resources
from typing import Any

import yaml


@cache
def paper_tables() -> dict[str, Any]:
    """The paper's Tables 1 and 2 (see paper_tables.yaml)."""
    text = resources.files(__package__).joinpath("paper_tables.yaml").read_text("utf-8")
    return yaml.safe_load(text)
