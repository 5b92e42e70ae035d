"""Animations of simulation results: the components' drawings over time, as GIF, MP4 or
inline in a notebook.

Consumes results that carry the model's drawing (`backend.results.SimResult`: `time`,
trajectories by name, `units`, `model` and `drawing`, the `flat.ir.Drawing` built from the
`__pml_shape` annotations of the components' classes); produces the world geometry of
every primitive at chosen frame times (`scene`, the part the tests check against the
physics) and an `Animation` (a matplotlib animation that saves itself whole or not at all
and displays in Jupyter). Several results are drawn side by side on one time axis.

The expressions of a drawing are flat expressions of the model's variables and
parameters; they are evaluated here with numpy on the result's trajectories, resampled
linearly to the frame times. matplotlib is imported only when a figure is built.
"""

from __future__ import annotations

import math
import os
import shutil
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from .atomic import write_via
from .errors import AnimationError, SimulationWarning
from .flat import ir as F

__all__ = ["Animation", "DrawnPrimitive", "Scene", "animate", "frame_times", "scene"]

DEFAULT_FPS = 20.0
MAX_DURATION = 10.0  # a longer run plays faster than real time, in this many seconds
WRITERS = {".gif": "pillow", ".mp4": "ffmpeg", ".m4v": "ffmpeg", ".mov": "ffmpeg",
           ".webm": "ffmpeg", ".avi": "ffmpeg"}
_ELLIPSE_POINTS = 48


class ResultLike(Protocol):
    """What an animation needs of a result (`backend.results.SimResult` has it)."""

    model: str
    time: np.ndarray
    units: dict[str, str]
    drawing: F.Drawing

    def __getitem__(self, name: str) -> np.ndarray: ...

    def __contains__(self, name: str) -> bool: ...


# ---------------------------------------------------------------------------------------
# Frame times and expressions


def frame_times(results: Sequence[ResultLike], fps: float = DEFAULT_FPS,
                duration: float | None = None) -> np.ndarray:
    """The simulated times of the frames: evenly spaced from the earliest start to the
    latest stop of `results`, `fps` frames per second of playback lasting `duration`
    seconds (default: real time, at most 10 s)."""
    if not (isinstance(fps, (int, float)) and math.isfinite(fps) and fps > 0):
        raise AnimationError("R720", f"fps must be a positive number, not {fps!r}")
    t0 = min(float(r.time[0]) for r in results)
    t1 = max(float(r.time[-1]) for r in results)
    if duration is None:
        duration = min(t1 - t0, MAX_DURATION) or 1.0
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
        raise AnimationError("R720", f"duration must be a positive number of seconds, not "
                                     f"{duration!r}")
    n = max(2, int(round(duration * fps)) + 1)
    return np.linspace(t0, t1, n)


_FUNCTIONS: dict[str, Callable] = {
    "sin": np.sin, "cos": np.cos, "tan": np.tan, "asin": np.arcsin, "acos": np.arccos,
    "atan": np.arctan, "atan2": np.arctan2, "sinh": np.sinh, "cosh": np.cosh,
    "tanh": np.tanh, "exp": np.exp, "log": np.log, "log10": np.log10, "sqrt": np.sqrt,
    "abs": np.abs, "sign": np.sign, "floor": np.floor, "ceil": np.ceil,
    "integer": np.floor, "min": np.minimum, "max": np.maximum,
    "mod": lambda a, b: a - np.floor(a / b) * b, "rem": np.fmod,
    "div": lambda a, b: np.trunc(a / b), "noEvent": lambda a: a,
    "smooth": lambda _order, a: a, "homotopy": lambda actual, _simplified: actual,
}
_BINARY: dict[str, Callable] = {
    "+": np.add, "-": np.subtract, "*": np.multiply, "/": np.divide, "^": np.power,
    "<": np.less, "<=": np.less_equal, ">": np.greater, ">=": np.greater_equal,
    "==": np.equal, "<>": np.not_equal, "and": np.logical_and, "or": np.logical_or,
}


class _Values:
    """The value of flat expressions at the frame times of one result (numpy arrays, or
    Python scalars for literals); `bound` gives the iterator placeholders of repeated
    primitives their values."""

    def __init__(self, result: ResultLike, times: np.ndarray) -> None:
        self.result = result
        self.times = times
        self._memo: dict[str, np.ndarray] = {}
        self.bound: dict[str, float] = {}

    def var(self, name: str):
        if name in self.bound:
            return self.bound[name]
        v = self._memo.get(name)
        if v is None:
            if name not in self.result:
                raise AnimationError(
                    "R720", f"the drawing uses '{name}', which is not in the result of "
                            f"{self.result.model}",
                    hint="a drawing may use the variables and parameters of the result "
                         "(simulate without a --vars filter)")
            t, y = self.result.time, np.asarray(self.result[name], dtype=float)
            # at an event the time appears twice; np.interp takes the right limit there
            v = self._memo[name] = np.interp(self.times, t, y)
        return v

    def eval(self, e: F.Expr):
        match e:
            case F.Lit(value=v):
                return float(v) if isinstance(v, (bool, int)) else v
            case F.EnumLit(index=i):
                return float(i)
            case F.Var(name=name):
                return self.var(name)
            case F.Unary(op=op, operand=a):
                x = self.eval(a)
                return np.logical_not(x) if op == "not" else np.negative(x)
            case F.Binary(op=op, left=a, right=b):
                return _BINARY[op](self.eval(a), self.eval(b))
            case F.IfExp(condition=c, then=a, else_=b):
                return np.where(self.eval(c), self.eval(a), self.eval(b))
            case F.Call(func="der", args=(F.Var(name=name),)):
                return self.var(f"der({name})")
            case F.Call(func="time"):
                return self.times
            case F.Call(func=func, args=args) if func.rsplit(".", 1)[-1] in _FUNCTIONS:
                return _FUNCTIONS[func.rsplit(".", 1)[-1]](*(self.eval(a) for a in args))
            case F.Call(func=func):
                raise AnimationError("R720", f"a drawing calls '{func}', which pml cannot "
                                             f"evaluate in an animation",
                                     hint="drawings may use arithmetic, relations, "
                                          "if-expressions and the math functions "
                                          "(sin, cos, sqrt, ...)")
        raise AnimationError("R720", f"a drawing uses an expression pml cannot evaluate "
                                     f"({type(e).__name__})")

    def series(self, e: F.Expr) -> np.ndarray:
        """`e` as a float array over the frames."""
        v = self.eval(e)
        if isinstance(v, str):
            raise AnimationError("R720", f"a string ({v!r}) where a number is drawn")
        return np.broadcast_to(np.asarray(v, dtype=float), self.times.shape).copy()

    def constant(self, e: F.Expr):
        """`e` at the first frame (colours, widths: drawn constant)."""
        v = self.eval(e)
        if isinstance(v, str):
            return v
        return float(np.asarray(v, dtype=float).reshape(-1)[0])


# ---------------------------------------------------------------------------------------
# The scene: world geometry of every primitive at every frame


@dataclass(frozen=True, slots=True)
class DrawnPrimitive:
    """One primitive of one component in world coordinates: `xy[f]` the points at frame
    f (an outline for Rectangle and Ellipse, the anchor for Text, (x, level) for Water),
    `visible[f]` and `alpha[f]`; `style` the constant colours and sizes; `text[f]` the
    string of a Text."""

    component: str
    class_name: str
    kind: F.PrimitiveKind
    xy: np.ndarray  # (frames, points, 2)
    visible: np.ndarray  # (frames,) bool
    alpha: np.ndarray  # (frames,)
    style: dict
    text: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class Scene:
    """Everything drawn of one result at the frame `times`: the primitives, the point the
    view follows (None, or (frames, 2) with NaN where an axis is not followed) and the
    traces (label, unit, values over the result's own time grid)."""

    model: str
    times: np.ndarray
    primitives: tuple[DrawnPrimitive, ...]
    follow: np.ndarray | None
    traces: tuple[tuple[str, str, np.ndarray, np.ndarray], ...]

    def of(self, component: str) -> list[DrawnPrimitive]:
        """The primitives of one component (flat name)."""
        return [p for p in self.primitives if p.component == component]


def check_drawn(model: str, drawing: F.Drawing | None) -> None:
    """R720 unless the model `model` has a component that is drawn."""
    if drawing is None or not drawing.shapes:
        raise AnimationError(
            "R720", f"nothing to animate: no component of {model} is drawn",
            hint="components are drawn from a __pml_shape annotation on their class "
                 "(PlanarMechanics bodies, joints and rods have one; see 'Drawing "
                 "components' in the README)")


def scene(result: ResultLike, times: np.ndarray | None = None) -> Scene:
    """The world geometry of `result`'s drawing at `times` (default: `frame_times`)."""
    drawing: F.Drawing | None = getattr(result, "drawing", None)
    check_drawn(result.model, drawing)
    times = frame_times([result]) if times is None else np.asarray(times, dtype=float)
    vals = _Values(result, times)
    prims: list[DrawnPrimitive] = []
    for shape in drawing.shapes:
        x, y, phi = (vals.series(e) for e in (shape.x, shape.y, shape.phi))
        shown = vals.series(shape.visible) > 0.5
        for prim in shape.primitives:
            count = 1
            if prim.repeat is not None:
                count = int(round(vals.constant(prim.repeat[1])))
            for k in range(1, count + 1):
                if prim.repeat is not None:
                    vals.bound[prim.repeat[0]] = float(k)
                prims.append(_drawn(shape, prim, vals, x, y, phi, shown))
            vals.bound.clear()
    follow = None
    if drawing.follow_x is not None or drawing.follow_y is not None:
        nan = np.full(times.shape, np.nan)
        follow = np.column_stack([
            vals.series(drawing.follow_x) if drawing.follow_x is not None else nan,
            vals.series(drawing.follow_y) if drawing.follow_y is not None else nan])
    traces = tuple(_trace(result, label, e) for e, label in
                   zip(drawing.traces, drawing.trace_labels))
    return Scene(model=result.model, times=times, primitives=tuple(prims), follow=follow,
                 traces=traces)


def _trace(result: ResultLike, label: str, e: F.Expr):
    vals = _Values(result, np.asarray(result.time, dtype=float))
    unit = result.units.get(e.name, "") if isinstance(e, F.Var) else ""
    return label, unit, vals.times, vals.series(e)


def _drawn(shape: F.FlatShape, prim: F.ShapePrimitive, vals: _Values, x, y, phi,
           shown) -> DrawnPrimitive:
    n = len(vals.times)
    style = {a.name: _style(vals, a) for a in prim.attributes
             if a.name in ("color", "lineColor", "fillColor", "thickness", "fontSize",
                           "spacing", "textString")}
    visible = shown.copy()
    attr = prim.attribute("visible")
    if attr is not None:
        visible &= vals.series(attr.items[0]) > 0.5
    attr = prim.attribute("alpha")
    alpha = np.clip(vals.series(attr.items[0]), 0.0, 1.0) if attr is not None else np.ones(n)
    text: tuple[str, ...] = ()
    match prim.kind:
        case F.PrimitiveKind.LINE | F.PrimitiveKind.POLYGON:
            local = _points(vals, prim.attribute("points"), n)
        case F.PrimitiveKind.RECTANGLE:
            (x1, y1), (x2, y2) = _corners(vals, prim.attribute("extent"), n)
            local = np.stack([np.stack(p, axis=-1) for p in
                              ((x1, y1), (x2, y1), (x2, y2), (x1, y2))], axis=1)
        case F.PrimitiveKind.ELLIPSE:
            (x1, y1), (x2, y2) = _corners(vals, prim.attribute("extent"), n)
            a = np.linspace(0, 2 * np.pi, _ELLIPSE_POINTS, endpoint=False)
            cx, cy, rx, ry = (x1 + x2) / 2, (y1 + y2) / 2, abs(x2 - x1) / 2, abs(y2 - y1) / 2
            local = np.stack([cx[:, None] + rx[:, None] * np.cos(a),
                              cy[:, None] + ry[:, None] * np.sin(a)], axis=-1)
        case F.PrimitiveKind.TEXT:
            local = _points(vals, prim.attribute("origin"), n, single=True)
            text = _texts(vals, prim, n)
        case F.PrimitiveKind.WATER:
            attr = prim.attribute("level")
            level = vals.series(attr.items[0]) if attr is not None else np.zeros(n)
            # a free surface is horizontal in the world: not turned with the frame
            xy = np.stack([x, y + level], axis=-1)[:, None, :]
            return DrawnPrimitive(shape.component, shape.class_name, prim.kind, xy, visible,
                                  alpha, style)
    c, s = np.cos(phi)[:, None], np.sin(phi)[:, None]
    world = np.stack([x[:, None] + c * local[..., 0] - s * local[..., 1],
                      y[:, None] + s * local[..., 0] + c * local[..., 1]], axis=-1)
    return DrawnPrimitive(shape.component, shape.class_name, prim.kind, world, visible,
                          alpha, style, text)


def _points(vals: _Values, attr: F.ShapeAttribute, n: int, single: bool = False) -> np.ndarray:
    """(frames, points, 2) from an attribute of shape (points, 2), or (2,) if single."""
    shape = attr.shape
    if single and shape == (2,):
        shape = (1, 2)
    if len(shape) != 2 or shape[1] != 2 or shape[0] < 1:
        raise AnimationError("R720", f"'{attr.name}' must be a list of points {{{{x, y}}, "
                                     f"...}}, found an array of size {shape}")
    cols = [vals.series(e) for e in attr.items]
    return np.stack(cols, axis=-1).reshape(n, shape[0], 2)


def _corners(vals: _Values, attr: F.ShapeAttribute, n: int):
    if attr.shape != (2, 2):
        raise AnimationError("R720", f"'{attr.name}' must be two corners {{{{x1, y1}}, "
                                     f"{{x2, y2}}}}, found an array of size {attr.shape}")
    x1, y1, x2, y2 = (vals.series(e) for e in attr.items)
    return (x1, y1), (x2, y2)


def _texts(vals: _Values, prim: F.ShapePrimitive, n: int) -> tuple[str, ...]:
    fmt = vals.constant(prim.attribute("textString").items[0])
    if not isinstance(fmt, str):
        raise AnimationError("R720", "textString must be a string")
    attr = prim.attribute("value")
    if attr is None:
        return (fmt,) * n
    v = vals.series(attr.items[0])
    try:
        return tuple(fmt % x for x in v)
    except (TypeError, ValueError):
        raise AnimationError("R720", f"textString {fmt!r} is no format for one number "
                                     f"(write it like \"%.0f rpm\")") from None


def _style(vals: _Values, attr: F.ShapeAttribute):
    """A colour (a name, '#rrggbb', or {r, g, b} from 0 to 255) or a number."""
    if attr.shape == (3,):
        rgb = [vals.constant(e) for e in attr.items]
        if any(isinstance(c, str) for c in rgb):
            raise AnimationError("R720", f"'{attr.name}' = {{r, g, b}} takes numbers")
        return tuple(min(max(c / 255.0, 0.0), 1.0) for c in rgb)
    if attr.shape:
        raise AnimationError("R720", f"'{attr.name}' must be a colour or a number")
    return vals.constant(attr.items[0])


# ---------------------------------------------------------------------------------------
# The view


def _extent(sc: Scene) -> tuple[float, float, float, float]:
    """The view (x0, x1, y0, y1) around every visible primitive over all frames,
    relative to the followed point on a followed axis."""
    lo, hi = np.array([np.inf, np.inf]), np.array([-np.inf, -np.inf])
    water = []
    for p in sc.primitives:
        if not p.visible.any():
            continue
        xy = p.xy[p.visible]
        if sc.follow is not None:
            f = np.where(np.isnan(sc.follow), 0.0, sc.follow)[p.visible]
            xy = xy - f[:, None, :]
        if p.kind is F.PrimitiveKind.WATER:
            water.append(xy[..., 1])
            continue
        lo = np.minimum(lo, xy.reshape(-1, 2).min(axis=0))
        hi = np.maximum(hi, xy.reshape(-1, 2).max(axis=0))
    if not np.isfinite(lo).all():
        lo, hi = np.array([-1.0, -1.0]), np.array([1.0, 1.0])
    for w in water:  # the surface and some water under it
        lo[1] = min(lo[1], float(w.min()))
        hi[1] = max(hi[1], float(w.max()))
    size = hi - lo
    span = max(float(size.max()), 1e-3)
    pad = np.maximum(0.08 * span, 0.5 * (0.25 * span - size).clip(min=0))
    lo, hi = lo - pad, hi + pad
    if water:
        lo[1] -= 0.1 * span
    return float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1])


# ---------------------------------------------------------------------------------------
# The animation


class Animation:
    """An animation of one or more results side by side (`animate` builds it): `save`
    writes it (GIF with Pillow, MP4 with ffmpeg), whole or not at all; in Jupyter it
    displays itself (`to_jshtml`). `scenes` hold the geometry of every frame."""

    def __init__(self, scenes: list[Scene], fps: float, titles: Sequence[str] | None,
                 size: tuple[float, float] | None, dpi: int) -> None:
        self.scenes = scenes
        self.times = scenes[0].times
        self.fps = float(fps)
        self.dpi = dpi
        self._build(titles, size)

    @property
    def frames(self) -> int:
        return len(self.times)

    def _build(self, titles, size) -> None:
        # a Figure of its own, not pyplot's: no window opens, the user's backend is left
        # alone, and nothing is kept once the Animation is gone
        from matplotlib.figure import Figure

        n = len(self.scenes)
        has_trace = any(s.traces for s in self.scenes)
        w, h = size or (5.6 * n, 4.6 if has_trace else 3.6)
        fig = Figure(figsize=(w, h), dpi=self.dpi)
        rows = ({"height_ratios": [3, 1]} if has_trace else {})
        axes = fig.subplots(2 if has_trace else 1, n, squeeze=False, gridspec_kw=rows)
        extents = [_extent(s) for s in self.scenes]
        # one scale for all: the same width and height of view in every column
        width = max(e[1] - e[0] for e in extents)
        height = max(e[3] - e[2] for e in extents)
        self._updates: list[Callable[[int], list]] = []
        for col, sc in enumerate(self.scenes):
            x0, x1, y0, y1 = extents[col]
            cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
            view = (cx - width / 2, cx + width / 2, cy - height / 2, cy + height / 2)
            title = titles[col] if titles else sc.model.rsplit(".", 1)[-1]
            self._updates.append(_SceneArtists(axes[0, col], sc, view, title).update)
            if has_trace:
                self._updates.append(_TraceArtists(axes[1, col], sc, self.scenes).update)
        fig.subplots_adjust(left=0.06 if n > 1 else 0.1, right=0.98, top=0.92, bottom=0.1,
                            hspace=0.35, wspace=0.18)
        self.figure = fig
        self._anim = None

    def _animation(self):
        """The matplotlib animation, made when first written (matplotlib warns about an
        animation that is never rendered, as for a still frame)."""
        if self._anim is None:
            from matplotlib import animation

            self._anim = animation.FuncAnimation(self.figure, self._frame, frames=self.frames,
                                                 interval=1000.0 / self.fps, blit=False)
        return self._anim

    def _frame(self, i: int) -> list:
        out = []
        for update in self._updates:
            out.extend(update(i))
        return out

    def draw_frame(self, i: int):
        """Draw frame i and return the figure (for a still image: `.savefig`)."""
        self._frame(i)
        return self.figure

    def save(self, path: str | os.PathLike) -> Path:
        """Write the animation to `path` (.gif with Pillow, .mp4/.webm/... with ffmpeg):
        to a temporary file beside it, renamed over it when complete."""
        writer = _writer(Path(path), self.fps)
        return write_via(path, lambda tmp: self._animation().save(tmp, writer=writer,
                                                                 dpi=self.dpi))

    def to_jshtml(self) -> str:
        """The animation as HTML with JavaScript controls (matplotlib's `to_jshtml`)."""
        return self._animation().to_jshtml(fps=self.fps)

    def _repr_html_(self) -> str:
        return self.to_jshtml()


def _writer(target: Path, fps: float):
    from matplotlib import animation

    kind = WRITERS.get(target.suffix.lower())
    if kind is None:
        raise AnimationError("R721", f"cannot write an animation to '{target}': unknown file "
                                     f"type '{target.suffix}'",
                             hint="write .gif (Pillow) or .mp4 (ffmpeg)")
    if kind == "pillow":
        return animation.PillowWriter(fps=fps)
    if not animation.writers.is_available("ffmpeg") or shutil.which(
            str(_ffmpeg_path())) is None:
        raise AnimationError("R721", f"cannot write '{target}': {target.suffix} needs "
                                     f"ffmpeg, which is not installed (not found on PATH)",
                             hint="install ffmpeg (apt install ffmpeg, brew install "
                                  "ffmpeg, conda install ffmpeg), or write a .gif")
    return animation.FFMpegWriter(fps=fps)


def _ffmpeg_path() -> str:
    import matplotlib

    return matplotlib.rcParams["animation.ffmpeg_path"]


_FILL = "#9ecae1"
_LINE = "#333333"


class _SceneArtists:
    """The drawing of one scene on one axis; `update(i)` moves it to frame i."""

    def __init__(self, ax, sc: Scene, view, title: str) -> None:
        from matplotlib.collections import LineCollection
        from matplotlib.patches import Polygon

        self.ax, self.sc, self.view = ax, sc, view
        ax.set_aspect("equal", adjustable="box")
        ax.set_title(title, fontsize=10)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("x [m]", fontsize=7)
        ax.locator_params(nbins=5)  # tick labels are most of the time a frame takes
        self.time_text = ax.text(0.01, 0.97, "", transform=ax.transAxes, va="top",
                                 fontsize=8, family="monospace")
        self.items = []
        areas = [_area(p.xy[0]) if p.kind in _FILLED else 0.0 for p in sc.primitives]
        biggest = max(areas, default=0.0) or 1.0
        for p, area in zip(sc.primitives, areas):
            st = p.style
            lw = float(st.get("thickness", 1.0)) if not isinstance(
                st.get("thickness"), str) else 1.0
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
                    marks = LineCollection([], colors=st.get("lineColor", "#3182bd"),
                                           lw=0.8, zorder=0.6)
                    ax.add_collection(marks)
                    art = (body, marks)
            self.items.append((p, art))

    def update(self, i: int) -> list:
        sc = self.sc
        x0, x1, y0, y1 = self.view
        if sc.follow is not None:
            fx, fy = sc.follow[i]
            if not np.isnan(fx):
                x0, x1 = x0 + fx, x1 + fx
            if not np.isnan(fy):
                y0, y1 = y0 + fy, y1 + fy
        self.ax.set_xlim(x0, x1)
        self.ax.set_ylim(y0, y1)
        self.time_text.set_text(f"t = {sc.times[i]:7.2f} s")
        out = [self.time_text]
        for p, art in self.items:
            shown = bool(p.visible[i])
            alpha = float(p.alpha[i])
            match p.kind:
                case F.PrimitiveKind.LINE:
                    art.set_data(p.xy[i, :, 0], p.xy[i, :, 1])
                case F.PrimitiveKind.POLYGON | F.PrimitiveKind.RECTANGLE | \
                        F.PrimitiveKind.ELLIPSE:
                    art.set_xy(p.xy[i])
                case F.PrimitiveKind.TEXT:
                    art.set_position(p.xy[i, 0])
                    art.set_text(p.text[i])
                case F.PrimitiveKind.WATER:
                    _water(art, p, i, (x0, x1, y0, y1))
            for a in art if isinstance(art, tuple) else (art,):
                a.set_visible(shown)
                a.set_alpha(alpha)
                out.append(a)
        return out


_FILLED = (F.PrimitiveKind.POLYGON, F.PrimitiveKind.RECTANGLE, F.PrimitiveKind.ELLIPSE)


def _area(xy: np.ndarray) -> float:
    """The area of a closed outline (the shoelace formula)."""
    x, y = xy[:, 0], xy[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, 1)) - np.dot(y, np.roll(x, 1))))


def _water(art, p: DrawnPrimitive, i: int, view) -> None:
    """The water below its level across the view, with short marks fixed in the world
    (so they scroll past a boat the view follows), spaced irregularly so that a fast
    scroll does not look like a slow one (no wagon-wheel effect)."""
    body, marks = art
    x0, x1, y0, y1 = view
    level = float(p.xy[i, 0, 1])
    body.set_xy([(x0, y0), (x1, y0), (x1, level), (x0, level)])
    spacing = p.style.get("spacing")
    spacing = float(spacing) if isinstance(spacing, float) and spacing > 0 else (x1 - x0) / 12
    k0, k1 = int(np.floor(x0 / spacing)) - 1, int(np.ceil(x1 / spacing)) + 1
    k = np.arange(k0, k1 + 1)
    # a fixed pseudo-random offset and depth per mark (a hash of its index)
    jitter = (np.sin(k * 12.9898) * 43758.5453) % 1.0
    xs = (k + 0.8 * jitter) * spacing
    depth = level - (0.15 + 0.7 * ((np.sin(k * 78.233) * 12345.678) % 1.0)) * (level - y0)
    half = 0.18 * spacing
    segments = [((a - half, d), (a + half, d)) for a, d in zip(xs, depth)]
    segments += [((x0, level), (x1, level))]
    marks.set_segments(segments)


class _TraceArtists:
    """The traces of one scene under it: the whole history faint, the part up to the
    frame's time drawn, a marker at the frame; one time axis for all scenes."""

    def __init__(self, ax, sc: Scene, scenes: list[Scene]) -> None:
        self.sc = sc
        t0 = min(s.times[0] for s in scenes)
        t1 = max(s.times[-1] for s in scenes)
        ax.set_xlim(t0, t1)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("time [s]", fontsize=7)
        ax.locator_params(nbins=5)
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
            (line,) = ax.plot([], [], lw=1.4, color=faint.get_color(),
                              label=f"{label} [{unit}]" if unit else label)
            (dot,) = ax.plot([], [], "o", ms=3, color=faint.get_color())
            value = ax.text(0.01, 0.95 - 0.12 * row, "", fontsize=7, ha="left", va="top",
                            color=faint.get_color(), transform=ax.transAxes,
                            family="monospace")
            self.lines.append((t, y, line, dot, value, f"{label} = %.4g {unit}".rstrip()))

    def update(self, i: int) -> list:
        now = self.sc.times[i]
        out = []
        for t, y, line, dot, value, fmt in self.lines:
            k = int(np.searchsorted(t, now, side="right"))
            line.set_data(t[:k], y[:k])
            yy = float(np.interp(now, t, y))
            dot.set_data([now], [yy])
            value.set_text(fmt.replace("%.4g", f"{yy:.4g}"))
            out += [line, dot, value]
        return out


# ---------------------------------------------------------------------------------------
# The entry point


def animate(results: ResultLike | Sequence[ResultLike], path: str | os.PathLike | None = None,
            *, fps: float = DEFAULT_FPS, duration: float | None = None,
            titles: Sequence[str] | None = None, size: tuple[float, float] | None = None,
            dpi: int = 80) -> Animation:
    """Animate one result, or several side by side on one time axis (Concept 1 and
    Concept 2). Frames are `fps` per second of playback over `duration` seconds (default:
    real time, at most 10 s), resampled from each result's time grid. With `path`
    (.gif, .mp4) the animation is also written there. Returns an `Animation` (displays
    in a notebook; `.save(path)`, `.to_jshtml()`)."""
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
    scenes = [scene(r, times) for r in rs]
    anim = Animation(scenes, fps, titles, size, dpi)
    if path is not None:
        anim.save(path)
    return anim


def check_writable(path: str | os.PathLike) -> None:
    """R721 for a file type that cannot be written (unknown, or its writer missing):
    checked before anything is simulated or drawn."""
    _writer(Path(path), DEFAULT_FPS)
