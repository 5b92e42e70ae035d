"""The scene of an animation: the components' drawings evaluated over a result.

Consumes results that carry the model's drawing (`backend.results.SimResult`: `time`,
trajectories by name, `units`, `model` and `drawing`, the `flat.ir.Drawing` built from the
`__pml_shape` annotations of the components' classes); produces the frame times and the
world geometry of every primitive at every frame (`scene`), the part the tests check
against the physics, and the view around it (`extent`). The expressions of a drawing are
flat expressions of the model's variables and parameters, evaluated here with numpy on
the result's trajectories resampled linearly to the frame times.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ..errors import AnimationError
from ..flat import ir as F

DEFAULT_FPS = 20.0
MAX_DURATION = 10.0  # a longer run plays faster than real time, in this many seconds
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
    """R720 unless the model `model` has a component that is drawn (naming the drawings
    that were ignored, F413, if any)."""
    if drawing is None or not drawing.shapes:
        ignored = drawing.ignored if drawing is not None else ()
        hint = ("components are drawn from a __pml_shape annotation on their class "
                "(PlanarMechanics bodies, joints and rods have one; see 'Animations' in "
                "the README)")
        if ignored:
            hint = f"{len(ignored)} drawing{'s were' if len(ignored) > 1 else ' was'} " \
                   f"ignored: {ignored[0]}"
        raise AnimationError("R720", f"nothing to animate: no component of {model} is drawn",
                             hint=hint)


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


def extent(sc: Scene) -> tuple[float, float, float, float]:
    """The view (x0, x1, y0, y1) around every visible primitive over all frames,
    relative to the followed point on a followed axis."""
    lo, hi = np.array([np.inf, np.inf]), np.array([-np.inf, -np.inf])
    water = []
    for p in sc.primitives:
        if not p.visible.any():
            continue
        xy = p.xy[p.visible] - offset(sc)[p.visible][:, None, :]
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


def offset(sc: Scene) -> np.ndarray:
    """(frames, 2): the point the view follows, 0 on an axis that is not followed (the
    view is drawn in coordinates relative to it)."""
    if sc.follow is None:
        return np.zeros((len(sc.times), 2))
    return np.where(np.isnan(sc.follow), 0.0, sc.follow)
