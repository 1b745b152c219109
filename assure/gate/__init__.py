"""The release gate: is this model release good enough to ship? (exit code, JUnit, release)."""

from assure.gate.decision import GateResult, run_gate

__all__ = ["GateResult", "run_gate"]
