"""``assure distinct``: are the test layouts distinct from the training layouts?

Exit code 0 when distinct within the thresholds, 1 when not, 2 on bad input.
"""

from __future__ import annotations

import argparse

from assure import limits, strict_json
from assure.distinct import DistinctnessReport, DistinctOptions, DistinctThresholds, check_distinct
from assure.errors import InputError
from assure.fileio import atomic_write_json
from assure.inputs import read_yaml
from assure.outputs import check_file_target
from assure.world.suite import load_suite


def register(sub: argparse._SubParsersAction) -> None:
    parser = sub.add_parser(
        "distinct", help="check test layouts against a training set for duplicates"
    )
    parser.add_argument("--train", required=True, metavar="SPEC_OR_SUITE",
                        help="training_set.json, a policy folder holding one, or a suite file")
    parser.add_argument("--test", required=True, metavar="SUITE", help="test suite file")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    parser.add_argument("--out", metavar="FILE", help="also write the JSON report here")
    parser.add_argument("--thresholds", metavar="FILE",
                        help="YAML/JSON mapping of DistinctThresholds fields")
    parser.add_argument("--limit", type=int, help="compare only the first N training layouts")
    parser.add_argument("--examples", type=int, default=5, help="example pairs per kind")
    parser.add_argument("--workers", type=int, default=1,
                        help="processes regenerating a spec's lessons (default 1)")
    parser.add_argument("--scenario-features", action="store_true",
                        help="add the scenario-coverage features to the table (slower)")
    parser.add_argument("--no-near", action="store_true",
                        help="skip the near-duplicate check")
    parser.set_defaults(run=_run)


def _run(args: argparse.Namespace) -> int:
    if args.examples < 0:
        raise InputError(f"--examples {args.examples}: must be 0 or more")
    limits.check_workers(args.workers)
    limits.check_int(args.examples, "--examples", 0, 1000)
    check_file_target(args.out, "--out", inputs=[args.train, args.test, args.thresholds])
    thresholds = _thresholds(args.thresholds)
    test = load_suite(args.test)
    if not test:
        raise InputError(f"{args.test}: the test suite holds no layouts")
    options = DistinctOptions(n_examples=args.examples, near=not args.no_near,
                              workers=args.workers, scenario_features=args.scenario_features)
    report = check_distinct(args.train, test, thresholds, limit=args.limit, options=options)
    if args.out:
        atomic_write_json(args.out, report.to_dict())
    print(strict_json.dumps(report.to_dict(), indent=2) if args.json else _text(report))
    return 0 if report.passed else 1


def _thresholds(path: str | None) -> DistinctThresholds:
    if path is None:
        return DistinctThresholds()
    try:
        data = read_yaml(path, "thresholds file")
    except InputError as exc:
        raise InputError(f"--thresholds {exc}") from None
    return DistinctThresholds.from_dict(data, path)


def _text(report: DistinctnessReport) -> str:
    lines = [
        f"training: {report.train_source} ({report.n_train:,} of {report.n_train_total:,} "
        f"layouts compared); test: {report.n_test:,} layouts, "
        f"{report.n_test_comparable:,} of a training grid size",
        f"{'kind':<14}{'test layouts':>14}{'share':>9}{'pairs':>14}{'limit':>8}  ok",
    ]
    for name, k in report.kinds.items():
        limit = "-" if k.limit is None else f"{k.limit:.3f}"
        share = f"{k.fraction:.2%}" if k.checked else "off"
        lines.append(f"{name:<14}{k.test_layouts:>14,}{share:>9}{k.pairs:>14,}{limit:>8}  "
                     f"{'yes' if k.ok else 'NO'}")
    lines.append(f"{'feature':<14}{'train mean':>12}{'test mean':>12}{'KS D':>8}{'p':>10}")
    for row in report.features:
        lines.append(f"{row.feature:<14}{_num(row.train_mean):>12}{_num(row.test_mean):>12}"
                     f"{_num(row.ks_statistic):>8}{_num(row.p_value):>10}")
    for ex in report.examples:
        train = f"train {ex.train_label}" + (
            f" (lesson {ex.train_lesson})" if ex.train_lesson is not None else "")
        image = train if ex.symmetry == "identity" else f"{ex.symmetry} of {train}"
        extra = [f"J={ex.jaccard:.2f}"] if ex.kind == "near" else []
        extra += [ex.note] if ex.note else []
        tail = f" [{'; '.join(extra)}]" if extra else ""
        lines.append(f"  {ex.kind}: test {ex.test_label} = {image}{tail}")
    lines.append(f"verdict: {report.verdict}")
    return "\n".join(lines)


def _num(value: float | None) -> str:
    return "-" if value is None else f"{value:.3g}"
