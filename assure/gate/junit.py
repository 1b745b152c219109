"""JUnit XML: one test suite per candidate, one test case per requirement.

A requirement that fails is a ``<failure>``; one without evidence an ``<error>`` (the test
could not be run): CI tools keep the two apart.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from assure.fileio import atomic_write_bytes
from assure.safety.evidence import CampaignEvidence, EvidenceSet


def junit_xml(evidence: CampaignEvidence | EvidenceSet,
              extra: Sequence[ET.Element] = ()) -> bytes:
    """The safety case as JUnit: a suite per candidate (and any ``extra`` suites)."""
    cases = evidence.cases if isinstance(evidence, CampaignEvidence) else (evidence,)
    root = ET.Element("testsuites")
    for case in cases:
        name = case.candidate["name"] if case.candidate else "all runs"
        root.append(_suite(case, f"assure.safety-case[{name}]"))
    root.extend(extra)
    _xml_safe(root)
    ET.indent(root)
    return ET.tostring(root, encoding="utf-8", xml_declaration=True)


_NOT_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")
"""Characters XML 1.0 cannot hold at all, even escaped (ElementTree writes them raw, and
the file is then malformed): a control character in a candidate's folder name."""


def _xml_safe(root: ET.Element) -> None:
    """Every text and attribute with such characters written as their escapes (\\x1b)."""
    def clean(text: str | None) -> str | None:
        return text if text is None else _NOT_XML.sub(lambda m: repr(m.group())[1:-1], text)

    for node in root.iter():
        node.text, node.tail = clean(node.text), clean(node.tail)
        for key, value in node.attrib.items():
            node.set(key, clean(value) or "")


def _suite(evidence: EvidenceSet, suite_name: str) -> ET.Element:
    reqs = evidence.requirements
    failures = sum(r.verdict == "fails" for r in reqs)
    errors = sum(r.verdict == "no-evidence" for r in reqs)
    suite = ET.Element("testsuite", name=suite_name, tests=str(len(reqs)),
                       failures=str(failures), errors=str(errors), skipped="0",
                       timestamp=evidence.created)
    for req in reqs:
        case = ET.SubElement(suite, "testcase", classname="requirements", name=req.id)
        bad = [i.sentence for i in req.items if i.verdict == req.verdict]
        text = "\n".join(bad) or req.statement
        required = "required" if req.required else "informational"
        if req.verdict == "fails":
            ET.SubElement(case, "failure", message=f"{req.id} fails ({required})").text = text
        elif req.verdict == "no-evidence":
            message = f"{req.id} has no evidence ({required})"
            ET.SubElement(case, "error", message=message).text = text
        else:
            ET.SubElement(case, "system-out").text = "\n".join(i.sentence for i in req.items)
    return suite


def gate_suite(result: Any) -> ET.Element:
    """The gate's own checks as a suite: integrity, staleness, each baseline comparison."""
    suite = ET.Element("testsuite", name=f"assure.gate[{result.candidate}]")
    checks = [("evidence integrity", result.forged), ("inputs unchanged", result.stale),
              ("release policy", getattr(result, "shortfalls", [])),
              ("controls refused", getattr(result, "non_discriminating", []))]
    for name, problems in checks:
        case = ET.SubElement(suite, "testcase", classname="gate", name=name)
        if problems:
            ET.SubElement(case, "failure", message=problems[0]).text = "\n".join(problems)
    if result.baseline is not None:
        for comp in result.baseline.comparisons:
            case = ET.SubElement(suite, "testcase", classname="gate.baseline",
                                 name="/".join(map(str, comp.key)))
            tag = "system-out" if comp.passes else "failure"
            node = ET.SubElement(case, tag)
            node.text = comp.sentence()
            if not comp.passes:
                node.set("message", comp.sentence())
        for line in result.baseline.failures[sum(not c.passes
                                                 for c in result.baseline.comparisons):]:
            case = ET.SubElement(suite, "testcase", classname="gate.regression", name=line[:80])
            ET.SubElement(case, "failure", message=line).text = line
    fails = sum(1 for c in suite if c.find("failure") is not None)
    suite.set("tests", str(len(suite)))
    suite.set("failures", str(fails))
    suite.set("errors", "0")
    return suite


def write_junit(path: str | Path, evidence: CampaignEvidence | EvidenceSet,
                extra: Sequence[ET.Element] = ()) -> Path:
    return atomic_write_bytes(path, junit_xml(evidence, extra))
