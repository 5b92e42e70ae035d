"""The `__pml_shape` / `__pml_animation` annotations lowered to `flat.ir.Drawing`
(`frontend/drawing.py`), and their evaluation over a result (`animate.scene`).

Truth: the flat names the expressions resolve to, the warning text for each mistake a
user makes (the annotation is ignored, the model stays valid), and the drawn coordinates
computed by hand from the model's closed-form trajectories (x = time, y = 2 time)."""

from __future__ import annotations

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite import animate as A
from pymodelica_lite.flat import ir as F


def _model(graphics: str, extra: str = "", scene: str = "") -> str:
    return f"""
model M
  model Dot
    parameter Integer n = 3;
    parameter Real s = 0.5;
    Real x = time;
    Real y = 2*time;
    Real phi = 0;
    annotation(__pml_shape(x = x, y = y, phi = phi{extra}, graphics = {{{graphics}}}));
  end Dot;
  model Pair
    Dot a;
    Dot b;
    annotation(__pml_shape(graphics = {{Line(points = {{{{a.x, a.y}}, {{b.x, b.y}}}})}}));
  end Pair;
  Dot d;
  Pair pair;
  {scene}
end M;
"""


def _flat(graphics: str, **kw) -> F.FlatModel:
    return pml.flatten("M", source=_model(graphics, **kw))


def test_expressions_resolve_to_flat_names():
    flat = _flat('Rectangle(extent = {{-s, -s}, {s, s}}, fillColor = {0, 0, 255}), '
                 'Text(origin = {0, 1}, textString = "%.1f", value = x)')
    shapes = {s.component: s for s in flat.drawing.shapes}
    # pair draws itself: its dots are not drawn on their own
    assert sorted(shapes) == ["d", "pair"]
    d = shapes["d"]
    assert (d.x, d.y, d.phi, d.visible) == (F.Var("d.x"), F.Var("d.y"), F.Var("d.phi"),
                                            F.Lit(True))
    rect, text = d.primitives
    assert rect.kind is F.PrimitiveKind.RECTANGLE
    ext = rect.attribute("extent")
    assert ext.shape == (2, 2) and ext.items[3] == F.Var("d.s")
    assert rect.attribute("fillColor").shape == (3,)
    assert text.attribute("textString").items == (F.Lit("%.1f"),)
    assert shapes["pair"].class_name == "M.Pair"
    assert flat.drawing.ignored == ()


@pytest.mark.parametrize("graphics, message", [
    ("Circle(r = 1)", "'Circle(r = 1)' is not a primitive (one of Line, Polygon"),
    ("Line({{0, 0}, {1, 1}})", "the arguments of Line are named"),
    ("Line(points = {{0, 0}, {1, 1}}, colour = \"red\")",
     "Line has no argument 'colour' (it takes points, color, thickness, visible, alpha)"),
    ("Rectangle(fillColor = {1, 2, 3})", "Rectangle needs extent"),
    ("{Line(points = {{0, 0}, {k, 1}}) for k in 2:n}", "the range of 'k' in graphics must be 1:n"),
    ("Line(points = {{0, 0}, {nowhere, 1}})", "nowhere"),
])
def test_a_mistake_is_a_warning_naming_it(graphics, message):
    flat = _flat(graphics)
    assert [s.component for s in flat.drawing.shapes] == ["pair"]
    (text,) = flat.drawing.ignored
    assert "the drawing of 'd' (M.Dot) is ignored: " in text and message in text
    assert text.split(": ", 1)[0].count(":") == 2  # where: file:line:col

def test_an_unknown_shape_argument_is_named():
    flat = _flat("Line(points = {{0, 0}, {1, 1}})", extra=", angle = 1")
    (text,) = flat.drawing.ignored
    assert "'angle' is not an argument of __pml_shape (it takes x = ..., y = ..., " \
           "phi = ..., visible = ..., graphics = ...)" in text


def test_scene_geometry_and_repeats_from_a_parameter():
    src = _model('{Line(points = {{0, 0}, {k*s, 0}}) for k in 1:n}, '
                 'Ellipse(extent = {{-s, -s}, {s, s}}, alpha = if x > 0.5 then 1 else 0.2), '
                 'Text(origin = {0, 0}, textString = "x = %.2f", value = x)',
                 scene="annotation(__pml_animation(followX = d.x, trace = {d.y, 3*d.x + 1}));")
    model = pml.compile("M", source=src)
    # the repeat count is no structural parameter: a new value needs no new flattening
    assert "d.n" not in model.flat.structural_parameters
    res = model.simulate(stop_time=1.0, intervals=10, parameters={"d.n": 4, "d.s": 0.25})
    times = np.array([0.0, 0.4, 1.0])
    sc = A.scene(res, times)
    prims = sc.of("d")
    lines = [p for p in prims if p.kind is F.PrimitiveKind.LINE]
    assert len(lines) == 4
    for k, line in enumerate(lines, 1):
        np.testing.assert_allclose(line.xy[:, 0], np.column_stack([times, 2 * times]),
                                   atol=1e-9)
        np.testing.assert_allclose(line.xy[:, 1], np.column_stack([times + 0.25 * k,
                                                                   2 * times]), atol=1e-9)
    (ellipse,) = [p for p in prims if p.kind is F.PrimitiveKind.ELLIPSE]
    np.testing.assert_allclose(ellipse.alpha, [0.2, 0.2, 1.0])
    assert ellipse.xy.shape == (3, 48, 2)
    np.testing.assert_allclose(ellipse.xy[2].max(axis=0), [1.25, 2.25], atol=1e-12)
    (text,) = [p for p in prims if p.kind is F.PrimitiveKind.TEXT]
    assert text.text == ("x = 0.00", "x = 0.40", "x = 1.00")
    np.testing.assert_allclose(sc.follow[:, 0], times, atol=1e-9)
    assert np.isnan(sc.follow[:, 1]).all()
    assert [(label, unit) for label, unit, _t, _y in sc.traces] == [("d.y", ""),
                                                                    ("3 * d.x + 1", "")]
    _label, _unit, t, y = sc.traces[1]
    np.testing.assert_allclose(y, 3 * t + 1, atol=1e-9)  # on the result's own time grid


def test_the_drawing_is_printed_by_pml_dump(tmp_path, capsys):
    from pymodelica_lite import cli

    f = tmp_path / "M.mo"
    f.write_text(_model("Line(points = {{0, 0}, {s, 0}}, colour = 1)"))
    assert cli.main(["dump", "--stage=drawing", str(f)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == ("pair (M.Pair): x = 0.0, y = 0.0, phi = 0.0, visible = true")
    assert out[1] == "  Line(points = {{pair.a.x, pair.a.y}, {pair.b.x, pair.b.y}})"
    assert out[2].startswith("ignored: ") and f"{f}:9:" in out[2] and "'colour'" in out[2]
