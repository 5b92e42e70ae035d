"""`pml animate` and `SimResult.animate`: the drawings of the components (`__pml_shape`)
evaluated over a result, checked against the physics, and the files written.

Truth: the pendulum's body is drawn where the rod of length L at the joint angle puts it
(kinematics from the joint coordinate, not from the body's frame the drawing uses); the
boat's hull outline reaches exactly the simulated draft below the waterline, and crosses
it where the ellipse of the hull data does; the propeller's blades turn by 2 pi times the
integral of its speed n between two frames; the rpm label is 60 n. Files: the GIF read
back with Pillow has the frame count and pixel size asked for, and a failed write leaves
nothing behind.
"""

from __future__ import annotations

import base64
import math
import pickle
import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image

import pymodelica_lite as pml
from pymodelica_lite import animate as A
from pymodelica_lite import cli
from pymodelica_lite.animate import output
from pymodelica_lite.errors import AnimationError
from pymodelica_lite.flat.ir import PrimitiveKind

BOAT = "NavalArchitecture.Simulations.SolarBoat"
PROP = "boat.propulsion.propeller"


@pytest.fixture(scope="module")
def pendulum():
    # tight: the drawn body is compared with the rod's end to 1e-6 m, and the position
    # constraint holds to the integrator's tolerance
    return pml.compile("PlanarMechanics.Examples.Pendulum").simulate(stop_time=2.0,
                                                                    tolerance=1e-9)


@pytest.fixture(scope="module")
def boat_model():
    return pml.compile(BOAT)


@pytest.fixture(scope="module")
def boat(boat_model):
    return boat_model.simulate(stop_time=8.0, intervals=160)


def _centre(p: A.DrawnPrimitive) -> np.ndarray:
    return p.xy.mean(axis=1)  # the ellipse's points are evenly spaced in angle


def test_pendulum_body_is_drawn_at_the_rod_end(pendulum):
    # frames at output points: between them every variable is interpolated linearly,
    # so a point on the circle is not exactly on it there
    times = pendulum.time[::10]
    sc = A.scene(pendulum, times)
    body = [p for p in sc.of("body") if p.kind is PrimitiveKind.ELLIPSE]
    assert len(body) == 1
    phi = np.interp(times, pendulum.time, pendulum["revolute.phi"])
    L = pendulum["L"][0]
    expected = np.column_stack([L * np.cos(phi), L * np.sin(phi)])
    np.testing.assert_allclose(_centre(body[0]), expected, atol=1e-6)
    # and exactly where the body's frame is
    frame = np.column_stack([pendulum["body.frame_a.x"][::10], pendulum["body.frame_a.y"][::10]])
    np.testing.assert_allclose(_centre(body[0]), frame, atol=1e-12)
    # the body's size is the world's default body diameter (nominal length 1 / 9)
    width = body[0].xy[0, :, 0].max() - body[0].xy[0, :, 0].min()
    assert width == pytest.approx(1 / 9, rel=1e-12)
    # the rod goes from the hinge to the body
    (rod,) = sc.of("rod")
    np.testing.assert_allclose(rod.xy[:, 0], 0.0, atol=1e-9)
    np.testing.assert_allclose(rod.xy[:, 1], expected, atol=1e-6)
    assert sc.follow is None and sc.traces == ()


def test_frame_times_resample_the_run():
    class R:  # the least a result offers
        def __init__(self, t1):
            self.time = np.array([0.0, t1])

    np.testing.assert_allclose(A.frame_times([R(2.0)], fps=10), np.linspace(0, 2, 21))
    # a long run plays in at most MAX_DURATION seconds; two results share one time axis
    t = A.frame_times([R(30.0), R(20.0)], fps=5)
    assert len(t) == 5 * A.MAX_DURATION + 1 and t[-1] == 30.0
    assert len(A.frame_times([R(30.0)], fps=5, duration=2)) == 11
    with pytest.raises(AnimationError, match="fps"):
        A.frame_times([R(1.0)], fps=0)


def test_gif_has_the_frames_and_size_asked_for(pendulum, tmp_path):
    path = tmp_path / "pendulum.gif"
    anim = pendulum.animate(path, fps=4, duration=2)
    assert anim.frames == 9
    w, h = anim.figure.get_size_inches() * 80
    assert w == 5.6 * 80  # one column of 5.6 inches at 80 dpi, as high as the view needs
    with Image.open(path) as im:
        assert im.n_frames == 9
        assert im.size == (round(w), round(h))
        im.seek(0)
        first = np.asarray(im.convert("RGB")).copy()
        im.seek(8)
        last = np.asarray(im.convert("RGB"))
    assert (first != last).any()  # the pendulum moved
    assert [p.name for p in tmp_path.iterdir()] == ["pendulum.gif"]  # no temporary left
    # shown in a notebook, the animation written is the file itself (not drawn again)
    html = anim._repr_html_()
    assert html.startswith('<img src="data:image/gif;base64,')
    assert base64.b64decode(html.split(",", 1)[1][:-2]) == path.read_bytes()
    path.write_bytes(b"changed since")
    assert "<script" in anim._repr_html_()


def test_a_failed_write_leaves_the_old_file_and_no_temporary(pendulum, tmp_path, monkeypatch):
    path = tmp_path / "p.gif"
    path.write_bytes(b"old")
    anim = A.animate(pendulum, fps=4, duration=2)
    calls = []

    def broken(i):
        calls.append(i)
        if len(calls) > 3:
            raise KeyboardInterrupt
        return []

    monkeypatch.setattr(anim, "_update", broken)
    with pytest.raises(KeyboardInterrupt):
        anim.save(path)
    assert path.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["p.gif"]


def test_notebook_display_and_writers(pendulum, tmp_path, monkeypatch):
    anim = A.animate(pendulum, fps=2, duration=1)
    html = anim._repr_html_()
    assert "<script" in html and "animation" in html.lower()
    with pytest.raises(AnimationError, match="unknown file type '.xyz'") as e:
        anim.save(tmp_path / "a.xyz")
    assert e.value.diagnostics[0].code == "R721"
    # without ffmpeg, .mp4 is refused naming what is missing
    monkeypatch.setattr(output.shutil, "which", lambda _name: None)
    with pytest.raises(AnimationError, match="needs ffmpeg, which is not installed"):
        anim.save(tmp_path / "a.mp4")
    assert list(tmp_path.iterdir()) == []


FAKE_FFMPEG = """#!/usr/bin/env python3
import sys
data = sys.stdin.buffer.read()
args = sys.argv[1:]
with open(args[-1], "w") as f:
    f.write(" ".join(args[:-1]) + "\\n" + str(len(data)))
"""


def test_a_video_is_piped_to_ffmpeg_frame_by_frame(pendulum, tmp_path, monkeypatch):
    # a stand-in for ffmpeg that records its arguments and the bytes it was sent
    fake = tmp_path / "bin" / "ffmpeg"
    fake.parent.mkdir()
    fake.write_text(FAKE_FFMPEG)
    fake.chmod(0o755)
    monkeypatch.setenv("PML_FFMPEG", str(fake))
    out = tmp_path / "p.mp4"
    anim = A.animate(pendulum, out, fps=4, duration=1)
    args, sent = out.read_text().split("\n")
    w, h = (round(x) for x in anim.figure.get_size_inches() * 80)
    assert f"-f rawvideo -pix_fmt rgba -s {w}x{h} -r 4 -i -" in args
    assert "-vcodec libx264 -pix_fmt yuv420p" in args
    assert int(sent) == anim.frames * w * h * 4 == 5 * w * h * 4
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bin", "p.mp4"]


def test_a_model_without_drawn_components_is_refused(tmp_path, capsys):
    res = pml.compile("Modelica.Mechanics.Rotational.Examples.First").simulate(stop_time=0.1)
    with pytest.raises(AnimationError, match="nothing to animate") as e:
        res.animate()
    assert e.value.diagnostics[0].code == "R720"
    out = tmp_path / "first.gif"
    assert cli.main(["animate", "First", "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert "error[R720]: nothing to animate: no component of " \
           "Modelica.Mechanics.Rotational.Examples.First is drawn" in err
    assert "simulated" not in err and not out.exists()


def test_a_drawing_that_cannot_be_used_is_a_warning_not_an_error(tmp_path):
    src = """
model Drawn
  inner PlanarMechanics.PlanarWorld planarWorld;
  model Bad
    extends PlanarMechanics.Parts.Body;
    annotation(__pml_shape(graphics = {Circle(radius = 1)}));
  end Bad;
  Bad bad(m = 1, I = 0.1, r(each fixed = true), v(each fixed = true), phi(fixed = true), w(fixed = true));
end Drawn;
"""
    model = pml.compile("Drawn", source=src)
    drawing = model.flat.drawing
    # the bad class's drawing is ignored (with its reason), so the body it extends is
    # not drawn either: the most derived class's annotation is the one used
    assert [s.component for s in drawing.shapes] == []
    assert len(drawing.ignored) == 1 and "'Circle(radius = 1)' is not a primitive" \
        in drawing.ignored[0]
    res = model.simulate(stop_time=0.1)
    with pytest.warns(pml.errors.SimulationWarning, match="is not a primitive"), \
            pytest.raises(AnimationError, match="nothing to animate") as e:
        res.animate()
    assert e.value.diagnostics[0].hint.startswith("1 drawing was ignored: ")


def test_drawings_do_not_change_the_model(boat_model):
    flat = boat_model.flat
    # the blade count is a loop count of the propeller's drawing, evaluated from the
    # result: it does not become structural
    assert not any("data.Z" in p for p in flat.structural_parameters)
    shapes = {s.component: s for s in flat.drawing.shapes}
    # a drawn component hides the bodies it is built of; the joints that hold the boat
    # are not drawn (animate = false)
    assert f"{PROP}.body" not in shapes and PROP in shapes
    assert not any(c.endswith(".body") for c in shapes)
    assert shapes["surge"].visible == pml.flat.ir.Var("surge.animate")
    assert flat.drawing.follow_x == pml.flat.ir.Var("boat.frame_a.x")
    # the compiled model (and its drawing) pickle, as the model cache and sweeps need
    assert pickle.loads(pickle.dumps(boat_model)).flat.drawing == flat.drawing


def test_hull_is_drawn_at_the_simulated_draft(boat):
    times = np.linspace(0.0, 8.0, 9)
    sc = A.scene(boat, times)
    (hull,) = sc.of("boat.buoyancy.hull")
    assert hull.kind is PrimitiveKind.ELLIPSE
    draft = np.interp(times, boat.time, boat["draft_m"])
    assert draft.min() > 0.1  # afloat, not at the start draft only
    # the keel (the lowest point of the outline) lies the draft below the waterline y = 0
    np.testing.assert_allclose(hull.xy[..., 1].min(axis=1), -draft, atol=1e-9)
    # the outline crosses the waterline where the ellipse of the hull data does:
    # x = +-a sqrt(1 - ((c - d)/c)^2) from its centre
    a = boat["boat.buoyancy.hull.data.a"][0]
    c = boat["boat.buoyancy.hull.data.c"][0]
    for f in (4, 8):
        pts = hull.xy[f]
        nxt = np.roll(pts, -1, axis=0)
        cross = (pts[:, 1] < 0) != (nxt[:, 1] < 0)
        s = pts[cross, 1] / (pts[cross, 1] - nxt[cross, 1])
        xs = pts[cross, 0] + s * (nxt[cross, 0] - pts[cross, 0])
        half = 0.5 * (xs.max() - xs.min())
        exact = a * math.sqrt(1 - ((c - draft[f]) / c) ** 2)
        # a chord of the 48-point outline lies inside the ellipse by at most
        # a (1 - cos(pi/48)) along x
        assert abs(half - exact) < a * (1 - math.cos(math.pi / 48)) + 1e-9
    # the water is drawn at y = 0 and the view follows the boat's surge position
    (water,) = sc.of("environment")
    np.testing.assert_allclose(water.xy[..., 1], 0.0)
    np.testing.assert_allclose(sc.follow[:, 0], np.interp(times, boat.time, boat["surge.s"]),
                               atol=1e-9)
    assert sc.traces[0][0] == "velocity_m_s" and sc.traces[0][1] == "m/s"


def test_panels_sit_on_the_deck(boat):
    sc = A.scene(boat, np.array([0.0, 8.0]))
    panels = [p for p in sc.primitives if ".panel[" in p.component]
    assert len(panels) == 6
    keel = np.interp([0.0, 8.0], boat.time, boat["boat.frame_a.y"])
    for k, p in enumerate(panels, 1):
        centre = p.xy.mean(axis=1)  # a rectangle's four corners
        x0 = np.interp([0.0, 8.0], boat.time, boat["boat.frame_a.x"])
        np.testing.assert_allclose(centre[:, 0] - x0, boat[f"boat.energy.x_panels[{k}]"][0],
                                   atol=1e-9)
        np.testing.assert_allclose(centre[:, 1] - keel, boat["boat.energy.y_deck"][0],
                                   atol=1e-9)


def test_propeller_turns_by_its_speed(boat):
    t1, t2 = 6.0, 6.3
    sc = A.scene(boat, np.array([t1, t2]))
    prims = sc.of(PROP)
    Z = int(boat[f"{PROP}.data.Z"][0])
    lines = [p for p in prims if p.kind is PrimitiveKind.LINE]
    assert len(lines) == 2 * Z  # the side view's blades and the view from astern
    spoke = lines[Z]  # astern: the first blade at angle theta from the vertical
    d = spoke.xy[:, 1] - spoke.xy[:, 0]
    theta = np.arctan2(d[:, 0], d[:, 1])
    # the angle turned is 2 pi times the integral of n (trapezoids on the result's grid)
    t, n = boat.time, boat[f"{PROP}.n"]
    inside = (t > t1) & (t < t2)
    tt = np.concatenate([[t1], t[inside], [t2]])
    nn = np.interp(tt, t, n)
    turned = 2 * np.pi * float(np.sum(0.5 * (nn[1:] + nn[:-1]) * np.diff(tt)))
    assert turned > 2 * np.pi  # several turns between the two frames
    assert abs(np.exp(1j * (theta[1] - theta[0])) - np.exp(1j * turned)) < 2e-3
    # the side view: blade k's tip at D/2 cos(theta + 2 pi (k-1)/Z) above the hub
    D = boat[f"{PROP}.data.D"][0]
    for k in range(Z):
        tip = lines[k].xy[:, 1, 1] - lines[k].xy[:, 0, 1]
        np.testing.assert_allclose(tip, D / 2 * np.cos(theta + 2 * np.pi * k / Z), atol=1e-9)
    (label,) = [p for p in prims if p.kind is PrimitiveKind.TEXT]
    rpm = 60 * np.interp([t1, t2], t, n)
    assert label.text == tuple(f"{x:.0f} rpm" for x in rpm)


def test_two_results_side_by_side_on_one_time_axis(boat, pendulum, tmp_path):
    short = pendulum
    anim = A.animate([boat, short], fps=2, duration=4, titles=["boat", "pendulum"])
    assert anim.times[0] == 0.0 and anim.times[-1] == 8.0 and anim.frames == 9
    scene_axes = [ax for ax in anim.figure.axes if ax.get_title()]
    assert [ax.get_title() for ax in scene_axes] == ["boat", "pendulum"]
    anim.draw_frame(8)  # the pendulum's result ended at 2 s: it holds its last state
    with pytest.raises(AnimationError, match="2 titles for 1 results"):
        A.animate([boat], titles=["a", "b"])


@pytest.mark.slow
def test_pml_animate_solar_boat_end_to_end(tmp_path, capsys):
    out = tmp_path / "boats.gif"
    args = ["animate", BOAT, "NavalArchitecture.Simulations.Concept2", "-o", str(out),
            "--stop-time", "4", "--fps", "2", "--duration", "3"]
    assert cli.main(args) == 0
    assert f"animation written to {out} (7 frames, 2 fps)" in capsys.readouterr().out
    with Image.open(out) as im:
        assert im.n_frames == 7
        assert im.size[0] == round(2 * 5.6 * 80) and 300 < im.size[1] < 500
    png = tmp_path / "still.png"
    assert cli.main(["animate", BOAT, "-o", str(png), "--stop-time", "4", "--at", "2"]) == 0
    assert "the frame at t = 2 s" in capsys.readouterr().out
    with Image.open(png) as im:
        assert im.size[0] > 300
    assert cli.main(["animate", BOAT, "-o", str(tmp_path / "b.mp4x")]) == 2
    assert "the supported formats are" in capsys.readouterr().err
    # a result written before, animated without simulating again: the same frame
    csv = tmp_path / "boat.csv"
    assert cli.main(["simulate", BOAT, "--stop-time", "4", "-o", str(csv), "-q"]) == 0
    again = tmp_path / "again.png"
    assert cli.main(["animate", BOAT, "--result", str(csv), "-o", str(again), "--at", "2"]) == 0
    with Image.open(png) as a, Image.open(again) as b:
        diff = np.abs(np.asarray(a.convert("RGB"), float) - np.asarray(b.convert("RGB"), float))
    assert diff.mean() < 1.0  # the CSV's 17 digits: the same picture
    assert cli.main(["animate", BOAT, "--result", str(csv), "--result", str(csv), "-o",
                     str(again)]) == 2
    assert "one result file per MODEL (1 model, 2 files)" in capsys.readouterr().err


def test_the_view_holds_the_motion_between_frames(pendulum):
    # 3 frames (0, 1, 2 s) miss the lowest point of the swing; the view still shows it
    anim = A.animate(pendulum, fps=1, duration=2)
    assert anim.frames == 3
    lowest = pendulum["body.frame_a.y"].min()
    assert lowest < -0.99 and all(abs(pendulum["body.frame_a.y"][np.isin(
        pendulum.time, anim.times)]) < 0.9 * abs(lowest))
    (ax,) = [a for a in anim.figure.axes if a.get_title()]
    assert ax.get_ylim()[0] < lowest - 1 / 18 and ax.get_ylim()[1] > 0
    lo, hi = ax.get_xlim()
    assert lo < -1 and hi > 1  # the swing goes from x = 1 to x = -1


@pytest.mark.skipif(output.ffmpeg() is None or shutil.which("ffprobe") is None,
                    reason="ffmpeg (with ffprobe) is not installed: the video writer is "
                           "checked with a stand-in above")
def test_a_real_mp4_has_the_frames_asked_for(pendulum, tmp_path):
    out = tmp_path / "p.mp4"
    # an odd height (281 pixels): H.264's 4:2:0 frames need even sizes, so ffmpeg pads
    anim = A.animate(pendulum, out, fps=5, duration=2, size=(5.6, 281 / 80))
    probe = subprocess.run(
        ["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
         "-show_entries", "stream=codec_name,width,height,nb_read_frames,r_frame_rate",
         "-of", "default=nw=1", str(out)], capture_output=True, text=True, check=True)
    info = dict(line.split("=", 1) for line in probe.stdout.split())
    assert info == {"codec_name": "h264", "width": "448", "height": "282",
                    "r_frame_rate": "5/1", "nb_read_frames": str(anim.frames)}
    assert anim.frames == 11
