"""Animations of simulation results: the components' drawings over time, as GIF, MP4 or
inline in a notebook.

Consumes results that carry the model's drawing (`backend.results.SimResult.drawing`, the
`flat.ir.Drawing` collected from the `__pml_shape` annotations of the components'
classes); produces an `Animation` of one or more results side by side on one time axis.
In layers: `scene` (frame times, the drawing's expressions evaluated over a result, the
world geometry of every primitive: what the tests check against the physics), `render`
(matplotlib artists, frames by blitting), `output` (GIF, video, HTML player). Uses only
`flat` of the pipeline, so that `SimResult.animate` can call it; matplotlib, Pillow and
ffmpeg are used only when a figure is drawn or written.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..errors import AnimationError, SimulationWarning
from ..flat import ir as F
from .output import WRITERS, writer_of
from .render import Animation
from .scene import (
    DEFAULT_FPS,
    MAX_DURATION,
    DrawnPrimitive,
    ResultLike,
    Scene,
    check_drawn,
    extent,
    frame_times,
    scene,
)

_VIEW_SAMPLES = 400

__all__ = ["Animation", "DEFAULT_FPS", "DrawnPrimitive", "MAX_DURATION", "Scene", "WRITERS",
           "animate", "check_drawn", "check_writable", "frame_times", "scene"]


def animate(results: ResultLike | Sequence[ResultLike], path: str | os.PathLike | None = None,
            *, fps: float = DEFAULT_FPS, duration: float | None = None,
            titles: Sequence[str] | None = None, size: tuple[float, float] | None = None,
            dpi: int = 80) -> Animation:
    """Animate one result, or several side by side on one time axis (Concept 1 and
    Concept 2). Frames are `fps` per second of playback over `duration` seconds (default:
    real time, at most 10 s), resampled from each result's time grid; `size` is the
    figure's (width, height) in inches. With `path` (.gif, .mp4) the animation is also
    written there. Returns an `Animation` (displays in a notebook; `.save(path)`,
    `.to_jshtml()`; in a notebook, fewer frames, fps=10, keep the page small)."""
    rs = [results] if not isinstance(results, (list, tuple)) else list(results)
    if not rs:
        raise AnimationError("R720", "nothing to animate: no result given")
    if titles is not None and len(titles) != len(rs):
        raise AnimationError("R720", f"{len(titles)} titles for {len(rs)} results")
    if path is not None:
        check_writable(path)
    for r in rs:
        for message in getattr(r, "drawing", F.Drawing()).ignored:
            warnings.warn(SimulationWarning("F413", message), stacklevel=2)
    times = frame_times(rs, fps, duration)
    # the view holds everything the run shows, also between the frames
    dense = np.linspace(times[0], times[-1], _VIEW_SAMPLES)
    views = [extent(scene(r, dense)) for r in rs]
    anim = Animation([scene(r, times) for r in rs], fps, titles, size, dpi, views)
    if path is not None:
        anim.save(path)
    return anim


def check_writable(path: str | os.PathLike) -> None:
    """R721 for a file type that cannot be written (unknown, or its writer missing):
    checked before anything is simulated or drawn."""
    writer_of(Path(path))
