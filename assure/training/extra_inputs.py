"""Inputs a policy may read beyond the paper's observation, by name (``network.inputs``).

Kept apart from their code (assure.training.track) so that a manifest is checked without
numpy's or torch's work: the names and widths are all a check needs.
"""

from __future__ import annotations

from assure.errors import InputError

PAPER_WIDTH = 6
"""The paper's observation: blocked N, E, S, W, then dx, dy."""
TRACK = "track"
INPUTS = {TRACK: 5}
"""Extra inputs a policy may declare, with their widths."""


def input_width(inputs: list[str] | tuple[str, ...]) -> int:
    """The observation's width for a policy with these extra inputs."""
    unknown = [name for name in inputs if name not in INPUTS]
    if unknown or len(set(inputs)) != len(inputs):
        raise InputError(f"network.inputs {list(inputs)!r}: give each of "
                         f"{', '.join(INPUTS)} at most once")
    return PAPER_WIDTH + sum(INPUTS[name] for name in inputs)
