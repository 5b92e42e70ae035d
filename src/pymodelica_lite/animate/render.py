"""Drawing scenes with matplotlib: one figure, a drawing and its traces per result side by
side, frames rendered by blitting.

Consumes `Scene`s (their frame times are shared); produces `Animation`, which yields the
frames as RGBA arrays and hands them to `output` (GIF, video, HTML). The axes do not move:
a followed drawing is drawn relative to the followed point (the water's marks and the
distance labels, fixed in the world, scroll past it), so the axes, ticks, titles and the
traces' faint whole histories are rendered once as a background, and each frame draws
only what moves (tick labels were two thirds of a frame's time when the axes moved).
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np

from ..atomic import write_via
from ..flat import ir as F
from . import output
from .scene import Scene, extent, offset

_FILL = "#9ecae1"
_LINE = "#333333"
_FILLED = (F.PrimitiveKind.POLYGON, F.PrimitiveKind.RECTANGLE, F.PrimitiveKind.ELLIPSE)
_LABELS = 8  # distance labels along a followed view
_COLUMN = 5.6  # inches: the width of one result's drawing


class Animation:
    """An animation of one or more results side by side (`animate` builds it): `save`
    writes it (.gif with Pillow, .mp4 with ffmpeg), whole or not at all; in Jupyter it
    displays itself (`to_jshtml`). `scenes` hold the geometry of every frame, `times` the
    simulated time of each frame."""

    def __init__(self, scenes: list[Scene], fps: float, titles: Sequence[str] | None,
                 size: tuple[float, float] | None, dpi: int,
                 views: Sequence[tuple[float, float, float, float]] | None = None) -> None:
        self.scenes = scenes
        self.times = scenes[0].times
        self.fps = float(fps)
        self.dpi = dpi
        # the views: given (from a denser sampling than the frames), or around the frames
        self._views = list(views) if views is not None else [extent(s) for s in scenes]
        self._saved: tuple[Path, int] | None = None  # the file written last, its mtime
        self._build(titles, size)

    @property
    def frames(self) -> int:
        return len(self.times)

    def _build(self, titles, size) -> None:
        # a Figure of its own, not pyplot's: no window opens, the user's backend is left
        # alone, and nothing is kept once the Animation is gone
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        n = len(self.scenes)
        has_trace = any(s.traces for s in self.scenes)
        extents = self._views
        # one scale for all: the same width and height of view in every column
        width = max(e[1] - e[0] for e in extents)
        height = max(e[3] - e[2] for e in extents)
        # the drawing's height follows its shape (a long track is a low strip), within
        # bounds; the trace under it gets a fixed height
        scene_h = min(max(0.8 * _COLUMN * height / width, 1.6), 4.0)
        w, h = size or (_COLUMN * n, scene_h + (1.4 if has_trace else 0.0) + 0.9)
        fig = Figure(figsize=(w, h), dpi=self.dpi)
        FigureCanvasAgg(fig)
        rows = {"height_ratios": [scene_h, 1.0]} if has_trace else {}
        axes = fig.subplots(2 if has_trace else 1, n, squeeze=False, gridspec_kw=rows)
        self._parts: list = []
        for col, sc in enumerate(self.scenes):
            x0, x1, y0, y1 = extents[col]
            cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
            view = (cx - width / 2, cx + width / 2, cy - height / 2, cy + height / 2)
            title = titles[col] if titles else sc.model.rsplit(".", 1)[-1]
            self._parts.append(_SceneArtists(axes[0, col], sc, view, title))
            if has_trace:
                self._parts.append(_TraceArtists(axes[1, col], sc, self.scenes))
        fig.subplots_adjust(left=0.06 if n > 1 else 0.1, right=0.98, top=1 - 0.4 / h,
                            bottom=0.45 / h, hspace=0.55 / (h - 0.85) * 2, wspace=0.18)
        self.figure = fig

    def _update(self, i: int) -> list:
        """Move every artist to frame i; the artists that change, in drawing order."""
        out = []
        for part in self._parts:
            out.extend(part.update(i))
        return sorted(out, key=lambda a: a.get_zorder())

    def draw_frame(self, i: int):
        """Draw frame i and return the figure (for a still image: `.savefig`)."""
        self._update(i)
        return self.figure

    def render(self) -> Iterator[np.ndarray]:
        """The frames as RGBA arrays (height, width, 4): the still parts drawn once, then
        per frame only what moves."""
        fig = self.figure
        canvas = fig.canvas
        moving = self._update(0)
        for a in moving:
            a.set_animated(True)  # left out of the background
        try:
            canvas.draw()
            background = canvas.copy_from_bbox(fig.bbox)
            for i in range(self.frames):
                canvas.restore_region(background)
                for a in self._update(i):
                    fig.draw_artist(a)
                yield np.array(canvas.buffer_rgba())
        finally:
            for a in moving:
                a.set_animated(False)

    def save(self, path: str | os.PathLike) -> Path:
        """Write the animation to `path` (.gif with Pillow; .mp4, .m4v, .mov with
        ffmpeg): to a temporary file beside it, renamed over it when complete."""
        kind = output.writer_of(Path(path))
        target = write_via(path, lambda tmp: output.write(kind, self.render(), tmp, self.fps))
        self._saved = (target, target.stat().st_mtime_ns)
        return target

    def to_jshtml(self) -> str:
        """The animation as HTML with a JavaScript player (its frames as PNG images)."""
        return output.jshtml(self.render(), self.fps, self.times)

    def _repr_html_(self) -> str:
        # written already (res.animate("boat.gif") as a notebook cell's last line): the
        # file is shown as it is, not drawn a second time
        saved = self._saved
        if saved is not None and saved[0].exists() and saved[0].stat().st_mtime_ns == saved[1]:
            return output.embed(saved[0])
        return self.to_jshtml()


class _SceneArtists:
    """The drawing of one scene on one axis, relative to the followed point; `update(i)`
    moves it to frame i and returns the artists that change."""

    def __init__(self, ax, sc: Scene, view, title: str) -> None:
        from matplotlib.collections import LineCollection
        from matplotlib.patches import Polygon

        self.ax, self.sc = ax, sc
        self.offset = offset(sc)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlim(view[0], view[1])
        ax.set_ylim(view[2], view[3])
        self.view = view
        ax.set_title(title, fontsize=10)
        ax.tick_params(labelsize=7)
        ax.locator_params(nbins=5)
        followed = sc.follow is not None and not np.isnan(sc.follow[:, 0]).all()
        ax.set_xlabel("x relative to the followed point [m]" if followed else "x [m]",
                      fontsize=7)
        self.time_text = ax.text(0.01, 0.97, "", transform=ax.transAxes, va="top",
                                 fontsize=8, family="monospace", zorder=4)
        self.distance = None
        if followed:  # world positions along the bottom, scrolling past
            self.distance = [ax.text(0, view[2], "", fontsize=6, ha="center", va="bottom",
                                     color="#555555", zorder=4) for _ in range(_LABELS)]
        self.items = []
        areas = [_area(p.xy[0]) if p.kind in _FILLED else 0.0 for p in sc.primitives]
        biggest = max(areas, default=0.0) or 1.0
        for p, area in zip(sc.primitives, areas):
            st = p.style
            lw = float(st["thickness"]) if isinstance(st.get("thickness"), float) else 1.0
            match p.kind:
                case F.PrimitiveKind.LINE:
                    (art,) = ax.plot([], [], color=st.get("color", _LINE), lw=lw,
                                     solid_capstyle="round", zorder=2)
                case F.PrimitiveKind.POLYGON | F.PrimitiveKind.RECTANGLE | \
                        F.PrimitiveKind.ELLIPSE:
                    art = Polygon(np.zeros((3, 2)), closed=True,
                                  facecolor=st.get("fillColor", "none"),
                                  edgecolor=st.get("lineColor", _LINE), lw=lw,
                                  zorder=1.5 - area / biggest)  # the bigger behind
                    ax.add_patch(art)
                case F.PrimitiveKind.TEXT:
                    art = ax.text(0, 0, "", fontsize=float(st.get("fontSize", 7)),
                                  color=st.get("color", _LINE), ha="center", va="center",
                                  zorder=3)
                case F.PrimitiveKind.WATER:
                    body = Polygon(np.zeros((3, 2)), closed=True,
                                   facecolor=st.get("fillColor", _FILL), edgecolor="none",
                                   zorder=0.5)
                    ax.add_patch(body)
                    marks = LineCollection([], colors=[st.get("lineColor", "#3182bd")],
                                           lw=0.8, zorder=0.6)
                    ax.add_collection(marks)
                    art = (body, marks)
            self.items.append((p, art))

    def update(self, i: int) -> list:
        sc = self.sc
        fx, fy = self.offset[i]
        self.time_text.set_text(f"t = {sc.times[i]:7.2f} s")
        out = [self.time_text]
        for p, art in self.items:
            xy = p.xy[i] - (fx, fy)
            match p.kind:
                case F.PrimitiveKind.LINE:
                    art.set_data(xy[:, 0], xy[:, 1])
                case F.PrimitiveKind.POLYGON | F.PrimitiveKind.RECTANGLE | \
                        F.PrimitiveKind.ELLIPSE:
                    art.set_xy(xy)
                case F.PrimitiveKind.TEXT:
                    art.set_position(xy[0])
                    art.set_text(p.text[i])
                case F.PrimitiveKind.WATER:
                    _water(art, p, i, self.view, fx, fy)
            for a in art if isinstance(art, tuple) else (art,):
                a.set_visible(bool(p.visible[i]))
                a.set_alpha(float(p.alpha[i]))
                out.append(a)
        if self.distance is not None:
            out.extend(self._distances(fx))
        return out

    def _distances(self, fx: float) -> list:
        """Labels of the world x positions (multiples of a round step) in the view."""
        x0, x1, y0, _y1 = self.view
        step = _round_step((x1 - x0) / 4)
        first = np.ceil((x0 + fx) / step) * step
        for k, label in enumerate(self.distance):
            x = first + k * step
            label.set_visible(bool(x - fx <= x1))
            label.set_position((x - fx, y0))
            label.set_text(f"{x:g} m")
        return self.distance


def _round_step(d: float) -> float:
    """1, 2 or 5 times a power of ten, at least d."""
    p = 10.0 ** np.floor(np.log10(d))
    return float(next(m * p for m in (1, 2, 5, 10) if m * p >= d))


def _area(xy: np.ndarray) -> float:
    """The area of a closed outline (the shoelace formula)."""
    x, y = xy[:, 0], xy[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, 1)) - np.dot(y, np.roll(x, 1))))


def _water(art, p, i: int, view, fx: float, fy: float) -> None:
    """The water below its level across the view, with short marks fixed in the world
    (so they scroll past a boat the view follows), spaced irregularly so that a fast
    scroll does not look like a slow one (no wagon-wheel effect)."""
    body, marks = art
    x0, x1, y0, _y1 = view
    level = float(p.xy[i, 0, 1]) - fy
    body.set_xy([(x0, y0), (x1, y0), (x1, level), (x0, level)])
    spacing = p.style.get("spacing")
    spacing = float(spacing) if isinstance(spacing, float) and spacing > 0 else (x1 - x0) / 12
    k = np.arange(int(np.floor((x0 + fx) / spacing)) - 1,
                  int(np.ceil((x1 + fx) / spacing)) + 2)
    # a fixed pseudo-random offset and depth per mark (a hash of its index)
    jitter = (np.sin(k * 12.9898) * 43758.5453) % 1.0
    xs = (k + 0.8 * jitter) * spacing - fx
    depth = level - (0.15 + 0.7 * ((np.sin(k * 78.233) * 12345.678) % 1.0)) * (level - y0)
    half = 0.18 * spacing
    segments = [((a - half, d), (a + half, d)) for a, d in zip(xs, depth)]
    marks.set_segments([*segments, ((x0, level), (x1, level))])


class _TraceArtists:
    """The traces of one scene under it: the whole history faint, the part up to the
    frame's time drawn, a marker at the frame and the value; one time axis for all
    scenes."""

    def __init__(self, ax, sc: Scene, scenes: list[Scene]) -> None:
        self.sc = sc
        ax.set_xlim(min(s.times[0] for s in scenes), max(s.times[-1] for s in scenes))
        ax.tick_params(labelsize=7)
        ax.locator_params(nbins=5)
        ax.set_xlabel("time [s]", fontsize=7)
        ax.grid(True, alpha=0.3)
        ys = [y for s in scenes for (_l, _u, _t, y) in s.traces]
        if ys:
            lo = min(float(np.nanmin(y)) for y in ys)
            hi = max(float(np.nanmax(y)) for y in ys)
            pad = 0.05 * (hi - lo) or 0.5
            ax.set_ylim(lo - pad, hi + pad)
        self.lines = []
        for row, (label, unit, t, y) in enumerate(sc.traces):
            (faint,) = ax.plot(t, y, lw=0.8, alpha=0.25)
            colour = faint.get_color()
            (line,) = ax.plot([], [], lw=1.4, color=colour)
            (dot,) = ax.plot([], [], "o", ms=3, color=colour)
            value = ax.text(0.02 + 0.5 * row, 1.03, "", fontsize=7, ha="left", va="bottom",
                            color=colour, transform=ax.transAxes, family="monospace")
            self.lines.append((t, y, line, dot, value, label, unit))

    def update(self, i: int) -> list:
        now = self.sc.times[i]
        out = []
        for t, y, line, dot, value, label, unit in self.lines:
            k = int(np.searchsorted(t, now, side="right"))
            line.set_data(t[:k], y[:k])
            yy = float(np.interp(now, t, y))
            dot.set_data([now], [yy])
            value.set_text(f"{label} = {yy:.4g} {unit}".rstrip())
            out += [line, dot, value]
        return out
