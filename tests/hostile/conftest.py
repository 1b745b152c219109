"""The hostile suite's foreign navigators (foreign_navigators.py) importable as plugins."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
