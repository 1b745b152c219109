"""``assure export``, ``assure equivalence``, ``assure import-policy``: navigators in and out.

Export writes a policy folder as ONNX (with its sidecar manifest); equivalence flies a
policy and its artifact side by side and says whether they behave the same; import-policy
turns a stable-baselines3 / sb3-contrib zip into a policy folder, never unpickling it.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from assure import limits, strict_json
from assure.errors import CheckFailed, InputError
from assure.fileio import atomic_write_json
from assure.outputs import CreatedGuard, check_dir_target, check_file_target


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("export", help="export a policy folder as ONNX (+ sidecar manifest)")
    p.add_argument("policy", help="policy folder (holding manifest.json)")
    p.add_argument("--onnx", required=True, help="the ONNX file to write (OUT.onnx); also "
                   "writes OUT.onnx.json, its sidecar manifest, beside it")
    p.set_defaults(run=run_export)

    p = sub.add_parser("equivalence",
                       help="does an ONNX artifact fly as its policy? (exit 1 if not)")
    p.add_argument("policy", help="the verified policy folder")
    p.add_argument("model", help="the deployed artifact (.onnx)")
    p.add_argument("--config", action="append", default=None, metavar="SIZE:OBSTACLES",
                   help="random-layout configuration (repeatable; default 32:64 and 64:128; "
                        "'paper' for the paper's eight)")
    p.add_argument("--episodes", type=int, default=200, help="episodes per configuration")
    p.add_argument("--seed", type=int, default=0, help="seed of layouts and sampled moves")
    p.add_argument("--tolerance", type=float, default=None,
                   help="largest move-probability difference accepted (default 1e-5)")
    p.add_argument("--out", default=None, help="write the evidence (JSON) here")
    p.add_argument("--json", action="store_true", help="print the evidence as JSON")
    p.set_defaults(run=run_equivalence)

    p = sub.add_parser("import-policy",
                       help="import an SB3 / sb3-contrib PPO zip as a policy folder")
    p.add_argument("model", help="the zip SB3's model.save wrote")
    p.add_argument("--out", required=True, help="the policy folder to write (must not exist)")
    p.set_defaults(run=run_import)


def run_export(args: argparse.Namespace) -> int:
    out = Path(args.onnx)
    if out.suffix != ".onnx":
        raise InputError(f"--onnx {out}: name the file OUT.onnx (the suffix says what it is)")
    from assure.navigators.onnx_format import sidecar_path

    check_file_target(out, "--onnx", inputs=[args.policy])
    check_file_target(sidecar_path(out), "--onnx sidecar", inputs=[args.policy])
    _need_onnx("--onnx")
    from assure.training.export_onnx import export_onnx

    with CreatedGuard(out, sidecar_path(out)):
        done = export_onnx(args.policy, out)
    print(f"exported {args.policy} to {done.onnx} (sha256 {done.sha256[:16]}..., sidecar "
          f"{done.sidecar.name}; probe max probability difference {done.max_prob_diff:.2g})")
    return 0


def _need_onnx(what: str) -> None:
    try:
        import onnx  # noqa: F401
        import onnxruntime  # noqa: F401
    except ImportError:
        from assure.navigators.onnx_format import INSTALL

        raise InputError(f"{what}: onnx and onnxruntime are not installed; {INSTALL}") from None


def _configurations(values: list[str] | None) -> tuple[tuple[int, int], ...]:
    from assure.evaluation.equivalence import EquivalenceOptions
    from assure.world.sampling import PAPER_CONFIGURATIONS

    if not values:
        return EquivalenceOptions().configurations
    found: list[tuple[int, int]] = []
    for text in values:
        if text == "paper":
            found.extend(PAPER_CONFIGURATIONS)
            continue
        size, sep, k = text.partition(":")
        if not (sep and size.isdigit() and k.isdigit()):
            raise InputError(f"--config {text!r}: write SIZE:OBSTACLES, e.g. 32:64, or paper")
        limits.check_side(int(size))
        found.append((int(size), int(k)))
    return tuple(dict.fromkeys(found))


def run_equivalence(args: argparse.Namespace) -> int:
    from assure.evaluation.equivalence import (
        DEFAULT_TOLERANCE,
        EquivalenceOptions,
        equivalence_evidence,
    )

    limits.check_int(args.episodes, "--episodes", 1, limits.MAX_EPISODES)
    limits.check_seed(args.seed)
    tolerance = DEFAULT_TOLERANCE if args.tolerance is None else args.tolerance
    if not 0 <= tolerance < 1:
        raise InputError(f"--tolerance {tolerance}: give a number in [0, 1), e.g. 1e-5")
    check_file_target(args.out, "--out", inputs=[args.policy, args.model,
                                                 _sidecar(args.model)])
    options = EquivalenceOptions(_configurations(args.config), args.episodes, args.seed,
                                 tolerance=tolerance)
    found = equivalence_evidence(args.policy, args.model, options)
    if args.out:
        atomic_write_json(args.out, found)
    print(strict_json.dumps(found, sort_keys=True) if args.json else _text(found))
    return 0 if found["equivalent"] else CheckFailed.exit_code


def _sidecar(model: str) -> Path:
    from assure.navigators.onnx_format import sidecar_path

    return sidecar_path(Path(model))


def _text(found: dict) -> str:
    verdict = "EQUIVALENT" if found["equivalent"] else "NOT EQUIVALENT"
    lines = [f"{found['artifact']} vs {found['reference']}: {verdict}",
             f"  episodes matching {found['episodes_matching']}/{found['episodes']}  "
             f"max probability difference {found['max_prob_diff']:.3g} (tolerance "
             f"{found['tolerance']:g}; own memory {found['max_prob_diff_own_memory']:.3g})",
             f"  artifact names this policy: {found['source_matches']}; earliest parting "
             f"after {found['mismatch_min_steps']} steps"]
    for row in found["configurations"]:
        lines.append(f"  {row['size']}x{row['size']}/{row['obstacles']}: "
                     f"{row['episodes_matching']}/{row['episodes']} match; policy "
                     f"{row['reference_outcomes']}  artifact {row['artifact_outcomes']}")
    return "\n".join(lines)


def run_import(args: argparse.Namespace) -> int:
    from assure.training.sb3_import import import_sb3

    out = Path(args.out)
    if out.exists():
        raise InputError(f"--out {out}: exists; choose a new folder (imports never overwrite)")
    check_dir_target(out, "--out", inputs=[args.model])
    with CreatedGuard(out):
        manifest = import_sb3(args.model, out)
    print(f"imported {args.model} ({manifest['algorithm']}) to {out}")
    return 0
