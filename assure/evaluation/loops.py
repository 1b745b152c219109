"""Episodes that can only time out, found as they happen: a memoryless drone back in a cell.

A navigator whose moves are a function of its view alone (``Navigator.memoryless``), flown
deterministically without faults, picks the same move every time it stands in the same
cell of the same layout. Once it comes back to a cell it has stood in, it flies the same
loop again and again, and the episode ends at the step limit as a timeout. The
falsifier's judge flies such drones by the thousand on layouts where they fail; ending
each at its first repeat leaves every verdict as it was and spares the loop's remaining
steps.
"""

from __future__ import annotations

import numpy as np

from assure.world.gridbatch import GridBatch


class LoopWatch:
    """The cells each episode's drone has stood in; ends an episode that comes back."""

    def __init__(self, world: GridBatch) -> None:
        w, h = world.size
        self._seen = np.zeros((len(world), w, h), dtype=bool)
        self._seen[np.arange(len(world)), world.pos[:, 0], world.pos[:, 1]] = True

    def after_step(self, world: GridBatch) -> None:
        """End, as timeouts, the running episodes whose drone stands where it stood before."""
        live = np.flatnonzero(~world.done)
        x, y = world.pos[live, 0], world.pos[live, 1]
        back = self._seen[live, x, y]
        if back.any():
            world.end_as_timeouts(live[back])
        self._seen[live, x, y] = True
