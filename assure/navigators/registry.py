"""Navigator names the CLI and campaign accept: baselines by name, plugins as
``module:Class`` or an entry-point name, learned ones by path (a policy folder or an
``.onnx`` file exported from one).

Every navigator that comes from outside the code passes through :func:`checked`, so a
navigator that breaks the contract of :mod:`assure.navigators.contract` is refused at load,
with one line, before it flies.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from assure.errors import InputError
from assure.fileio import sha256_file
from assure.navigators import plugins
from assure.navigators.base import Navigator
from assure.navigators.contract import check_navigator
from assure.navigators.controls import CONTROLS
from assure.navigators.guard import GuardedNavigator
from assure.navigators.heuristic import HeuristicNavigator, RandomWalkNavigator
from assure.navigators.manifest import MANIFEST, is_policy_folder, manifest_sha256
from assure.navigators.planner import PlannerNavigator

BASELINES: dict[str, Callable[[], Navigator]] = {
    "heuristic": HeuristicNavigator,
    "random": RandomWalkNavigator,
    "planner": PlannerNavigator,
    **CONTROLS,
}
"""The hand-written navigators (checked by the test suite, not at every load)."""

PolicyLoader = Callable[[Path], Navigator]
_policy_loaders: list[PolicyLoader] = []
_policy_verifiers: list[Callable[[Path], object]] = []
"""Loaders of policy folders, registered by the package that writes them (assure.training
registers its own on import): navigators/ sits below training/ and never imports it."""
ONNX_SUFFIX = ".onnx"


def make_navigator(name: str) -> Navigator:
    """A baseline by name, a plugin, an ONNX file, or a policy folder with a manifest.json.

    Example:
        >>> make_navigator("planner").name
        'planner'
        >>> make_navigator("no-such-navigator")
        Traceback (most recent call last):
        ...
        assure.errors.InputError: navigator 'no-such-navigator': not a baseline ...
    """
    if name in BASELINES:
        return BASELINES[name]()
    if plugins.resolve(name) is not None:
        return checked(plugins.load_plugin(name))
    path = Path(name)
    if path.suffix == ONNX_SUFFIX:
        from assure.navigators.onnx_navigator import load_onnx_navigator

        return checked(load_onnx_navigator(path))
    if is_policy_folder(path):
        return checked(load_policy_folder(path))
    raise InputError(
        f"navigator {name!r}: not a baseline ({', '.join(BASELINES)}), a plugin "
        f"(module:Class), an .onnx file nor a policy folder holding {MANIFEST}"
    )


def navigator_source(name: str, root: Path) -> tuple[str, str] | None:
    """(what to load ``name`` from, sha256 of what fixes its moves), or None if absent.

    ``name`` is as a campaign gives it: paths relative to ``root``. The hash goes into
    work-unit keys, so a changed policy, ONNX file or plugin module is run afresh.
    """
    if name in BASELINES:
        return name, ""
    if plugins.resolve(name) is not None:
        return name, plugins.plugin_sha256(name)
    path = root / name
    if path.suffix == ONNX_SUFFIX and path.is_file():
        return str(path), sha256_file(path)
    if is_policy_folder(path):
        return str(path), manifest_sha256(path)
    return None


def register_policy_loader(loader: PolicyLoader,
                           verify: Callable[[Path], object] | None = None) -> None:
    """Make ``loader(path)`` the way policy folders (a ``manifest.json``) are loaded, and
    ``verify(path)`` the way their files are checked without loading them (IntegrityError
    if tampered: :func:`content_sha256` runs it)."""
    if loader not in _policy_loaders:
        _policy_loaders.append(loader)
    if verify is not None and verify not in _policy_verifiers:
        _policy_verifiers.append(verify)


def content_sha256(name: str) -> str | None:
    """sha256 of what fixes a learned navigator's moves, its files checked as a load checks
    them (IntegrityError if tampered); None for baselines, plugins, and policy folders
    when no verifier is registered."""
    path = Path(name)
    if path.suffix == ONNX_SUFFIX and path.is_file():
        return sha256_file(path)
    if name in BASELINES or plugins.resolve(name) is not None:
        return None
    if not is_policy_folder(path) or not _policy_verifiers:
        return None
    _policy_verifiers[-1](path)
    return manifest_sha256(path)


def load_policy_folder(path: Path) -> Navigator:
    """The policy in ``path`` (hashes checked by the loader), not yet contract-checked."""
    if not _policy_loaders:
        raise InputError(f"{path}: a policy folder, but no policy loader is registered; "
                         "import assure.training (it registers the loader)")
    return _policy_loaders[-1](path)


def checked(navigator: Navigator) -> Navigator:
    """``navigator`` behind the per-call guard, once it keeps the navigator contract
    (NavigatorContractError if not).

    What every loader of outside navigators returns through: the guard
    (:mod:`assure.navigators.guard`) gives it its own copy of each view, checks every
    output and bounds every call, during the probe and every evaluation after it. The
    probe flies eight 8x8 drones for about 15 steps: a few ms for a PPO policy folder,
    about 25 ms for a PPO-LSTM one, beside 3-9 ms to load and hash it (2 shared cores).
    """
    guarded = navigator if isinstance(navigator, GuardedNavigator) else \
        GuardedNavigator(navigator)
    check_navigator(guarded)
    return guarded
