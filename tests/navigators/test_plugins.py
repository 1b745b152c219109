"""Plugin navigators: ``module:Class`` and entry points, the documented example, refusals."""

from __future__ import annotations

import json
import re
import sys
import textwrap
from pathlib import Path

import pytest

from assure.errors import InputError
from assure.navigators.contract import NavigatorContractError
from assure.navigators.registry import make_navigator, navigator_source

EXAMPLE = "assure.examples.wall_follower:WallFollower"


def test_example_plugin_evaluates_through_the_cli(run_cli) -> None:
    result = run_cli("evaluate", "--navigator", EXAMPLE, "--size", "12", "--obstacles", "10",
                     "--episodes", "40", "--json")
    assert result.code == 0, result.err
    summary = json.loads(result.out)
    assert summary["episodes"] == 40
    # Greedy with wall following on a sparse grid: most episodes reach the goal.
    assert summary["successes"] >= 30


def test_entry_point_name_loads_the_same_class() -> None:
    nav = make_navigator("wall-follower")
    assert type(nav.inner).__name__ == "WallFollower"
    assert navigator_source("wall-follower", Path("."))[1]  # the module file's sha256


def test_documented_example_is_the_shipped_one() -> None:
    """docs/navigators.md shows the example whole: the file the tests fly."""
    doc = (Path(__file__).parents[2] / "docs" / "navigators.md").read_text()
    code = Path(__file__).parents[2] / "assure" / "examples" / "wall_follower.py"
    block = re.search(r"```python\n(.*?)```", doc, re.S)
    assert block is not None
    body = code.read_text().split('"""', 2)[2].strip()
    assert body in block.group(1)


@pytest.fixture
def plugin_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    for name in [m for m in sys.modules if m.startswith("userplug")]:
        del sys.modules[name]


def _write(folder: Path, name: str, body: str) -> None:
    (folder / f"{name}.py").write_text(textwrap.dedent(body))


@pytest.mark.parametrize(("spec", "body", "message"), [
    ("userplug_missing:Nav", None, "cannot import module 'userplug_missing'"),
    ("userplug_a:Nope", "X = 1\n", "has no class 'Nope'"),
    ("userplug_b:Nav", "class Nav:\n    pass\n", "is not a Navigator"),
    ("userplug_c:Nav", """
        from assure.navigators.base import Navigator
        class Nav(Navigator):
            pass
        """, "does not define distribution"),
    ("userplug_d:Nav", """
        from assure.navigators.base import Navigator
        class Nav(Navigator):
            def __init__(self, size):
                pass
            def distribution(self, view, state):
                return None
        """, "must build with no arguments"),
    ("userplug_e:Nav", "raise RuntimeError('broken at import')\n", "broken at import"),
])
def test_bad_plugin_is_one_line_naming_it(plugin_dir: Path, run_cli, spec: str,
                                          body: str | None, message: str) -> None:
    if body is not None:
        _write(plugin_dir, spec.partition(":")[0], body)
    result = run_cli("evaluate", "--navigator", spec, "--size", "8", "--obstacles", "2",
                     "--episodes", "4")
    assert result.code == 2
    assert result.err.count("\n") == 1 and result.err.startswith("assure: error: ")
    assert spec in result.err and message in result.err


def test_plugin_breaking_the_contract_is_refused(plugin_dir: Path) -> None:
    _write(plugin_dir, "userplug_leaky", """
        import numpy as np
        from assure.navigators.base import Navigator
        class Leaky(Navigator):
            def distribution(self, view, state):
                return np.full((len(view.obs), 4), 0.2), state
        """)
    with pytest.raises(NavigatorContractError, match="sums to 0.8"):
        make_navigator("userplug_leaky:Leaky")


def test_a_path_is_not_a_plugin_spec() -> None:
    with pytest.raises(InputError, match="not a baseline"):
        make_navigator("some/dir:Thing")
