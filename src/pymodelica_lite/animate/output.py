"""The files and the notebook display of an animation: frames (RGBA arrays) in, a GIF
(Pillow), a video (ffmpeg) or HTML with a JavaScript player out.

Consumes an iterator of frames of one size; produces the file at a temporary path (the
caller renames it, `atomic.write_via`) or the HTML text. ffmpeg is run as a program
(raw RGBA frames on its standard input), found on PATH or at `$PML_FFMPEG`.
"""

from __future__ import annotations

import base64
import io
import os
import shutil
import subprocess
from collections.abc import Iterable, Iterator
from pathlib import Path

import numpy as np

from ..errors import AnimationError

# the file types and what writes them; ffmpeg's codec arguments per container
WRITERS = {".gif": "pillow", ".mp4": "ffmpeg", ".m4v": "ffmpeg", ".mov": "ffmpeg"}
_H264 = ("-vcodec", "libx264", "-pix_fmt", "yuv420p",
         "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2")  # yuv420p needs even sizes


def writer_of(path: Path) -> str:
    """'pillow' or 'ffmpeg' for `path`'s file type; R721 for a type pml cannot write, or
    for a video when ffmpeg is not installed (before anything is drawn)."""
    kind = WRITERS.get(path.suffix.lower())
    if kind is None:
        raise AnimationError("R721", f"cannot write an animation to '{path}': unknown file "
                                     f"type '{path.suffix}'",
                             hint="write " + ", ".join(sorted(WRITERS)) +
                                  " (.gif with Pillow, the others with ffmpeg)")
    if kind == "ffmpeg" and ffmpeg() is None:
        raise AnimationError("R721", f"cannot write '{path}': {path.suffix} needs ffmpeg, "
                                     f"which is not installed (not found on PATH, nor "
                                     f"$PML_FFMPEG)",
                             hint="install ffmpeg (apt install ffmpeg, brew install "
                                  "ffmpeg, conda install ffmpeg), or write a .gif")
    return kind


def ffmpeg() -> str | None:
    """The ffmpeg program: `$PML_FFMPEG`, else `ffmpeg` on PATH (None if neither)."""
    named = os.environ.get("PML_FFMPEG")
    return shutil.which(named) if named else shutil.which("ffmpeg")


def write(kind: str, frames: Iterable[np.ndarray], path: str, fps: float) -> None:
    """Write `frames` to `path` with the writer `kind` (from `writer_of`)."""
    if kind == "pillow":
        _gif(frames, path, fps)
    else:
        _video(frames, path, fps)


def _gif(frames: Iterable[np.ndarray], path: str, fps: float) -> None:
    from PIL import Image  # Pillow comes with matplotlib

    images = [Image.fromarray(np.ascontiguousarray(f[..., :3])) for f in frames]
    # GIF counts in hundredths of a second
    images[0].save(path, format="GIF", save_all=True, append_images=images[1:],
                   duration=max(20, int(round(1000.0 / fps))), loop=0, optimize=False)


def _video(frames: Iterator[np.ndarray], path: str, fps: float) -> None:
    frames = iter(frames)
    first = next(frames)
    h, w = first.shape[:2]
    cmd = [ffmpeg(), "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba",
           "-s", f"{w}x{h}", "-r", f"{fps:g}", "-i", "-", *_H264, path]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        try:
            proc.stdin.write(np.ascontiguousarray(first).tobytes())
            for f in frames:
                proc.stdin.write(np.ascontiguousarray(f).tobytes())
        except BrokenPipeError:
            pass  # ffmpeg stopped: its message follows
        proc.stdin.close()
        err = proc.stderr.read().decode("utf-8", "replace").strip()
        if proc.wait() != 0:
            raise AnimationError("R721", f"ffmpeg could not write '{Path(path).name}': "
                                         f"{err.splitlines()[-1] if err else 'no message'}")
    finally:
        if proc.poll() is None:  # interrupted: no ffmpeg left behind
            proc.kill()
            proc.wait()


def jshtml(frames: Iterable[np.ndarray], fps: float, times: np.ndarray) -> str:
    """The frames as PNG images in one HTML block with a player: play/pause, a slider
    over the frames and the simulated time of the frame shown."""
    from PIL import Image

    data = []
    for f in frames:
        buf = io.BytesIO()
        Image.fromarray(np.ascontiguousarray(f[..., :3])).save(buf, format="PNG")
        data.append(base64.b64encode(buf.getvalue()).decode("ascii"))
    uid = f"pml{id(data):x}"
    frames_js = ",".join(f'"{d}"' for d in data)
    times_js = ",".join(f"{t:.4g}" for t in times)
    return f"""<div id="{uid}" class="pml-animation">
<img id="{uid}-img" src="data:image/png;base64,{data[0]}"><br>
<button id="{uid}-play">&#9654;</button>
<input id="{uid}-slider" type="range" min="0" max="{len(data) - 1}" value="0"
 style="width:60%">
<span id="{uid}-time" style="font-family:monospace"></span>
<script>
(function() {{
  var frames = [{frames_js}], times = [{times_js}], k = 0, timer = null;
  var img = document.getElementById("{uid}-img"),
      slider = document.getElementById("{uid}-slider"),
      label = document.getElementById("{uid}-time"),
      play = document.getElementById("{uid}-play");
  function show(i) {{
    k = i; img.src = "data:image/png;base64," + frames[i]; slider.value = i;
    label.textContent = "t = " + times[i] + " s";
  }}
  slider.oninput = function() {{ show(parseInt(slider.value)); }};
  play.onclick = function() {{
    if (timer) {{ clearInterval(timer); timer = null; play.innerHTML = "&#9654;"; return; }}
    play.innerHTML = "&#10074;&#10074;";
    timer = setInterval(function() {{ show((k + 1) % frames.length); }}, {1000.0 / fps:.1f});
  }};
  show(0);
}})();
</script>
</div>"""


def embed(path: Path) -> str:
    """HTML that shows a written animation file itself: a GIF as an image, a video with
    the browser's controls."""
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    if path.suffix.lower() == ".gif":
        return f'<img src="data:image/gif;base64,{data}">'
    return (f'<video controls loop autoplay muted>'
            f'<source src="data:video/mp4;base64,{data}" type="video/mp4"></video>')
