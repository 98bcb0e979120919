"""Reports of sweep results (`bha sweep`): the severity map over the grid with resonance
lines and the safe window (in an inclined hole the vibration severity, and a map of the bit
side force), the spread over a Monte Carlo sample, and the points' tables."""

from reports.sweep.document import render_sweep
from reports.sweep.source import Sweep, read_sweep

__all__ = ["Sweep", "read_sweep", "render_sweep"]
