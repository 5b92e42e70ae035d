"""Drawings: the vendor annotations `__pml_shape` (of a component's class) and
`__pml_animation` (of the top class) -> `flat.ir.Drawing`.

Consumes class instances while they are flattened, with the `Lowering` that resolves
their names; produces `FlatShape` records whose expressions are flat expressions of the
model's variables and parameters (evaluated later, from a result, by
`pymodelica_lite.animate`). Nothing here is evaluated at translation time, so a drawing
never makes a parameter structural and never changes the model's equations.

A class draws itself with

    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      visible = animate, graphics = {Ellipse(extent = {{-a, 0}, {a, 2*c}}), ...}));

The most derived class's annotation is used; a component that is drawn hides the drawings
of the components inside it (a hull draws itself, not the body it is built from). An
annotation that cannot be lowered is ignored with the warning F413 (annotations must not
make a model invalid, spec 18).
"""

from __future__ import annotations

from ..diagnostics import Diagnostic, PmlError, Severity, Span
from ..flat import ir as F
from ..syntax import ast as A
from .printer_util import show_ast
from .scope import Env
from .values import ArrayVal

SHAPE = "__pml_shape"
ANIMATION = "__pml_animation"

# the arguments each primitive accepts (besides `visible` and `alpha`); the first group
# must be given
_COLOURS = ("lineColor", "fillColor", "thickness")
PRIMITIVE_ARGUMENTS: dict[F.PrimitiveKind, tuple[tuple[str, ...], tuple[str, ...]]] = {
    F.PrimitiveKind.LINE: (("points",), ("color", "thickness")),
    F.PrimitiveKind.POLYGON: (("points",), _COLOURS),
    F.PrimitiveKind.RECTANGLE: (("extent",), _COLOURS),
    F.PrimitiveKind.ELLIPSE: (("extent",), _COLOURS),
    F.PrimitiveKind.WATER: ((), ("level", "spacing", *_COLOURS)),
    F.PrimitiveKind.TEXT: (("origin", "textString"), ("value", "fontSize", "color")),
}
_KINDS = {k.value: k for k in F.PrimitiveKind}
_SHAPE_KEYS = ("x", "y", "phi", "visible", "graphics")


class _Unusable(Exception):
    """A part of a drawing annotation that cannot be drawn: the message and where."""

    def __init__(self, message: str, span: Span | None, hint: str | None = None) -> None:
        super().__init__(message)
        self.span = span
        self.hint = hint


def vendor_annotation(annotations, name: str) -> tuple[A.ElementModification, Env] | None:
    """The last `name(...)` argument among a class instance's (annotation, env) pairs
    (bases come first, so the most derived class's wins)."""
    found = None
    for ann, env in annotations:
        for arg in ann.modification.arguments:
            if isinstance(arg, A.ElementModification) and arg.name.parts == (name,) \
                    and arg.modification is not None \
                    and arg.modification.class_modification is not None:
                found = (arg, env)
    return found


class DrawingCollector:
    """Collects the shapes of the components met during one flattening (`enter` and
    `leave` around the walk of each component instance)."""

    def __init__(self, lw, warnings: list[Diagnostic]) -> None:
        self.lw = lw
        self.warnings = warnings
        self.shapes: list[F.FlatShape] = []
        self.ignored: list[str] = []
        self._inside = 0  # depth of drawn components around the walk

    def enter(self, inst) -> bool:
        """Collect the shape of the component instance `inst` unless it lies inside a
        drawn component; True when it is drawn (then call `leave(True)` after its walk)."""
        if self._inside:
            return False
        found = vendor_annotation(inst.annotations, SHAPE)
        if found is None:
            return False
        arg, env = found
        try:
            shape = _shape(self.lw, inst.path, inst.full_name, arg, env)
        except _Unusable as e:
            self._warn(inst, str(e), e.span, e.hint)
            return False
        except PmlError as e:
            d = e.diagnostics[0]
            self._warn(inst, d.message, d.span or arg.span, d.hint)
            return False
        self.shapes.append(shape)
        self._inside += 1
        return True

    def leave(self, entered: bool) -> None:
        if entered:
            self._inside -= 1

    def drawing(self, top) -> F.Drawing:
        """The drawing of the model: the shapes collected and the top class's
        `__pml_animation` settings."""
        follow_x = follow_y = None
        traces: list[F.Expr] = []
        labels: list[str] = []
        found = vendor_annotation(top.annotations, ANIMATION)
        if found is not None:
            arg, env = found
            try:
                for sub in _arguments(arg, ("followX", "followY", "trace")):
                    key, expr = ".".join(sub.name.parts), sub.modification.binding
                    if key == "trace":
                        items = expr.elements if isinstance(expr, A.ArrayConstructor) \
                            and not expr.iterators else (expr,)
                        for e in items:
                            traces.append(_scalar(self.lw, e, env, "a trace"))
                            labels.append(show_ast(e))
                    elif key == "followX":
                        follow_x = _scalar(self.lw, expr, env, "followX")
                    else:
                        follow_y = _scalar(self.lw, expr, env, "followY")
            except (_Unusable, PmlError) as e:
                msg, span = (str(e), e.span) if isinstance(e, _Unusable) else (
                    e.diagnostics[0].message, e.diagnostics[0].span)
                self._add(Diagnostic(
                    "F413", f"the {ANIMATION} annotation of '{top.full_name}' is ignored: {msg}",
                    span or arg.span, Severity.WARNING))
                follow_x = follow_y = None
                traces, labels = [], []
        return F.Drawing(shapes=tuple(self.shapes), follow_x=follow_x, follow_y=follow_y,
                         traces=tuple(traces), trace_labels=tuple(labels),
                         ignored=tuple(self.ignored))

    def _warn(self, inst, message: str, span, hint) -> None:
        self._add(Diagnostic(
            "F413", f"the drawing of '{inst.path}' ({inst.full_name}) is ignored: {message}",
            span, Severity.WARNING, hint or f"see 'Animations' in the README for "
                                            f"the form of {SHAPE}"))

    def _add(self, d: Diagnostic) -> None:
        self.warnings.append(d)
        where = f"{d.span.file}:{d.span.line}:{d.span.col}: " if d.span is not None else ""
        self.ignored.append(where + d.message)


def _arguments(arg: A.ElementModification, allowed: tuple[str, ...]):
    """The `name = expr` arguments of a vendor annotation, each name one of `allowed`."""
    out = []
    for sub in arg.modification.class_modification.arguments:
        key = ".".join(sub.name.parts) if isinstance(sub, A.ElementModification) else ""
        if key not in allowed or sub.modification is None or sub.modification.binding is None:
            raise _Unusable(f"'{key or show_ast(sub)}' is not an argument of "
                            f"{arg.name.parts[0]} (it takes "
                            f"{', '.join(a + ' = ...' for a in allowed)})",
                            getattr(sub, "span", arg.span))
        out.append(sub)
    return out


def _shape(lw, path: str, class_name: str, arg: A.ElementModification, env: Env) -> F.FlatShape:
    values: dict[str, F.Expr] = {}
    primitives: list[F.ShapePrimitive] = []
    for sub in _arguments(arg, _SHAPE_KEYS):
        key, expr = ".".join(sub.name.parts), sub.modification.binding
        if key == "graphics":
            if not isinstance(expr, A.ArrayConstructor) or expr.iterators:
                raise _Unusable("graphics must be an array of primitives, "
                                "{Line(...), Ellipse(...), ...}", expr.span)
            for item in expr.elements:
                primitives.extend(_primitives(lw, item, env))
        else:
            values[key] = _scalar(lw, expr, env, key)
    if not primitives:
        raise _Unusable(f"{SHAPE} has no graphics", arg.span)
    zero = F.Lit(0.0)
    return F.FlatShape(component=path, class_name=class_name, x=values.get("x", zero),
                       y=values.get("y", zero), phi=values.get("phi", zero),
                       visible=values.get("visible", F.Lit(True)),
                       primitives=tuple(primitives), span=arg.span)


def _primitives(lw, item: A.Expr, env: Env) -> list[F.ShapePrimitive]:
    """One element of graphics: a primitive call, or `{P(...) for k in 1:n}` (the count
    n kept as an expression, k a placeholder variable)."""
    if isinstance(item, A.ArrayConstructor) and len(item.iterators) == 1 \
            and len(item.elements) == 1:
        it = item.iterators[0]
        rng = it.range
        if not (isinstance(rng, A.Range) and rng.step is None
                and isinstance(rng.start, A.IntegerLit) and rng.start.value == 1):
            raise _Unusable(f"the range of '{it.name}' in graphics must be 1:n", it.span)
        count = _scalar(lw, rng.stop, env, f"the count of '{it.name}'")
        placeholder = f"#{it.name}"
        inner = env.with_iterator(it.name, F.Var(placeholder))
        (prim,) = _primitives(lw, item.elements[0], inner)
        return [F.ShapePrimitive(kind=prim.kind, attributes=prim.attributes, span=prim.span,
                                 repeat=(placeholder, count))]
    if not (isinstance(item, A.Call) and not item.iterators and len(item.func.parts) == 1
            and item.func.parts[0].name in _KINDS):
        raise _Unusable(f"'{show_ast(item)}' is not a primitive (one of "
                        f"{', '.join(_KINDS)})", getattr(item, "span", None))
    kind = _KINDS[item.func.parts[0].name]
    if item.args:
        raise _Unusable(f"the arguments of {kind.value} are named ({kind.value}(points = "
                        f"...))", item.span)
    required, optional = PRIMITIVE_ARGUMENTS[kind]
    allowed = (*required, *optional, "visible", "alpha")
    attributes = []
    for na in item.named:
        if na.name not in allowed:
            raise _Unusable(f"{kind.value} has no argument '{na.name}' (it takes "
                            f"{', '.join(allowed)})", na.span)
        v = lw.lower(na.value, env)
        if isinstance(v, ArrayVal):
            attributes.append(F.ShapeAttribute(na.name, v.shape, tuple(v.items)))
        elif isinstance(v, _EXPR_TYPES):
            attributes.append(F.ShapeAttribute(na.name, (), (v,)))
        else:
            raise _Unusable(f"'{show_ast(na.value)}' is not a number, string or array",
                            na.value.span)
    missing = [r for r in required if r not in {a.name for a in attributes}]
    if missing:
        raise _Unusable(f"{kind.value} needs {', '.join(missing)}", item.span)
    return [F.ShapePrimitive(kind=kind, attributes=tuple(attributes), span=item.span)]


def _scalar(lw, expr: A.Expr, env: Env, what: str) -> F.Expr:
    v = lw.lower(expr, env)
    if isinstance(v, ArrayVal) or not isinstance(v, _EXPR_TYPES):
        raise _Unusable(f"{what} must be a scalar expression, found '{show_ast(expr)}'",
                        expr.span)
    return v


_EXPR_TYPES = (F.Lit, F.EnumLit, F.Var, F.Unary, F.Binary, F.IfExp, F.Call)
