"""Evidence plots: the time histories an analysis case returned, drawn per case.

Reads the series stored in the evaluation (never runs physics). Each series named other than
``t`` is drawn against ``t`` in its own panel, with the requirement thresholds that belong to
it as dashed lines. A verification draws one plot per simulation, so this is built for speed
rather than generality: a fixed panel geometry (no layout engine), each history reduced to
its min/max envelope per pixel column (peaks survive), lines drawn by Agg in pixel
coordinates, text by FreeType through Pillow, and the PNG encoded directly (no software or
time stamp in it), so the same inputs give the same bytes.
"""

from __future__ import annotations

import functools
import hashlib
import math
import numbers
import struct
import zlib
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import NamedTuple

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import MaxNLocator
from matplotlib.transforms import IdentityTransform
from PIL import Image, ImageDraw, ImageFont

from mrdamper.atomic import write_bytes
from mrdamper.errors import ParameterError
from mrdamper.export.render import kept_folder

DPI = 90
WIDTH_PX = 720  # 8 in
PANEL_PX = 171  # 1.9 in per panel, gap included
GAP_PX, LEFT_PX, RIGHT_PX, TOP_PX, BOTTOM_PX = 11, 86, 18, 36, 45
MAX_POINTS = 2 * (WIDTH_PX - LEFT_PX - RIGHT_PX)  # a minimum and a maximum per pixel column
FONT_PX, TITLE_PX = 10, 12  # 8 pt and 10 pt at 90 dpi
LINE_BLUE, THRESHOLD_RED, GRID_GREY = "#1f77b4", "#d62728", "#e0e0e0"
_BLACK, _RED = (0, 0, 0), (214, 39, 40)
_TICKS = MaxNLocator(nbins=5, steps=[1, 2, 2.5, 5, 10])


class Threshold(NamedTuple):
    """A requirement's bound drawn on one series: its ``series`` name, ``value`` in that series'
    units and a ``label`` (e.g. "REQ-DMP-002: <= 2150 N")."""

    series: str
    value: float
    label: str


class _Text(NamedTuple):
    x: float  # px from the left
    y: float  # px from the top
    text: str
    anchor: str  # Pillow text anchor
    color: tuple[int, int, int] = _BLACK
    vertical: bool = False
    size: int = FONT_PX


@functools.cache
def _font(size_px: int) -> ImageFont.FreeTypeFont:
    return ImageFont.truetype(str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf"), size_px)


def envelope(t: np.ndarray, y: np.ndarray, max_points: int = MAX_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """(t, y) reduced to at most ``max_points`` points: the minimum and the maximum of each of
    max_points / 2 equal buckets, in time order (a line through them covers what the full
    series covers at plot resolution). Short series are returned as they are."""
    if y.size <= max_points:
        return t, y
    size = math.ceil(y.size / max(1, max_points // 2))
    buckets = math.ceil(y.size / size)
    blocks = np.pad(y, (0, size * buckets - y.size), mode="edge").reshape(buckets, size)
    lo, hi = np.argmin(blocks, axis=1), np.argmax(blocks, axis=1)
    pairs = np.stack((np.minimum(lo, hi), np.maximum(lo, hi)), axis=1)
    index = np.minimum((np.arange(buckets)[:, None] * size + pairs).ravel(), y.size - 1)
    return t[index], y[index]


def _checked(names: list[str], thresholds: Iterable[Threshold | tuple[str, float, str]]) -> list[Threshold]:
    lines = [Threshold(*item) for item in thresholds]
    for line in lines:
        if line.series not in names:
            raise ParameterError(f"threshold {line.label!r} is on no plotted series; plotted: {', '.join(names)}",
                                 element=line.series)
        if isinstance(line.value, bool) or not isinstance(line.value, numbers.Real) or not math.isfinite(line.value):
            raise ParameterError(f"threshold {line.label!r} must be a finite number, got {line.value!r}",
                                 element=line.series)
    return lines


def _limits(values: np.ndarray) -> tuple[float, float]:
    """Data range with a 5 % margin (a flat or empty series gets a small range around it)."""
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        return -1.0, 1.0
    lo, hi = float(finite.min()), float(finite.max())
    pad = 0.05 * (hi - lo) if hi > lo else 0.05 * max(abs(lo), 1.0)
    return lo - pad, hi + pad


def _ticks(lo: float, hi: float) -> list[tuple[float, str]]:
    """Tick values inside [lo, hi] with their labels."""
    values = _TICKS.tick_values(lo, hi)
    step = float(values[1] - values[0]) if values.size > 1 else 1.0
    inside = [float(v) for v in values if lo - 1e-9 * step <= v <= hi + 1e-9 * step]
    return [(v, f"{round(v / step) * step + 0.0:.10g}") for v in inside]


class _Canvas:
    """Pixel geometry of a plot of ``n_panels`` panels; Agg artists in pixels from the bottom."""

    def __init__(self, n_panels: int) -> None:
        self.height = TOP_PX + n_panels * PANEL_PX - GAP_PX + BOTTOM_PX
        self.figure = Figure(figsize=(WIDTH_PX / DPI, self.height / DPI), dpi=DPI)
        self.left, self.right = float(LEFT_PX), float(WIDTH_PX - RIGHT_PX)
        self.texts: list[_Text] = []

    def panel(self, index: int) -> tuple[float, float]:
        """(bottom, top) of panel ``index`` in px from the figure's bottom."""
        top = self.height - TOP_PX - index * PANEL_PX
        return float(top - (PANEL_PX - GAP_PX)), float(top)

    def add(self, artist: Line2D | LineCollection) -> None:
        """Draw ``artist``, whose coordinates are pixels from the bottom left."""
        artist.set_transform(IdentityTransform())
        self.figure.add_artist(artist)

    def text(self, x: float, y_from_bottom: float, text: str, anchor: str, *, color: tuple[int, int, int] = _BLACK,
             vertical: bool = False, size: int = FONT_PX) -> None:
        """Queue ``text`` at (x, y) px for Pillow (which counts y from the top)."""
        self.texts.append(_Text(x, self.height - y_from_bottom, text, anchor, color, vertical, size))

    def image(self) -> Image.Image:
        """The rendered plot (RGB), lines by Agg and text by Pillow."""
        canvas = FigureCanvasAgg(self.figure)
        canvas.draw()
        size = canvas.get_width_height()
        image = Image.frombuffer("RGBA", size, canvas.buffer_rgba(), "raw", "RGBA", 0, 1).convert("RGB")
        draw = ImageDraw.Draw(image)
        for item in self.texts:
            font = _font(item.size)
            if item.vertical:
                _, _, width, height = font.getbbox(item.text)
                mask = Image.new("L", (width, height + 2), 0)
                ImageDraw.Draw(mask).text((0, 0), item.text, font=font, fill=255)
                mask = mask.transpose(Image.Transpose.ROTATE_90)
                image.paste(item.color, (round(item.x - mask.width / 2), round(item.y - mask.height / 2)), mask)
            else:
                draw.text((item.x, item.y), item.text, font=font, fill=item.color, anchor=item.anchor)
        return image


def _scale(values: float | np.ndarray, *, source: tuple[float, float], target: tuple[float, float]) -> np.ndarray:
    """``values`` mapped linearly from the interval ``source`` onto ``target`` (px)."""
    return target[0] + (np.asarray(values) - source[0]) / (source[1] - source[0]) * (target[1] - target[0])


def _draw_panel(canvas: _Canvas, index: int, t_span: tuple[float, float], x_ticks: list[tuple[float, str]],
                name: str, t: np.ndarray, y: np.ndarray, lines: list[Threshold]) -> None:
    bottom, top = canvas.panel(index)
    lo, hi = _limits(np.concatenate((y, [line.value for line in lines])))
    to_x = functools.partial(_scale, source=t_span, target=(canvas.left, canvas.right))
    to_y = functools.partial(_scale, source=(lo, hi), target=(bottom, top))
    y_ticks = _ticks(lo, hi)
    grid = [[(canvas.left, to_y(v)), (canvas.right, to_y(v))] for v, _ in y_ticks]
    grid += [[(to_x(v), bottom), (to_x(v), top)] for v, _ in x_ticks]
    canvas.add(LineCollection(grid, colors=GRID_GREY, linewidths=0.8))
    canvas.add(Line2D(to_x(t), to_y(y), linewidth=0.9, color=LINE_BLUE))
    for line in lines:
        level = float(to_y(line.value))
        canvas.add(Line2D([canvas.left, canvas.right], [level, level], linewidth=0.9, color=THRESHOLD_RED,
                          linestyle="--"))
        above = level < 0.5 * (bottom + top)  # the label goes on the side with more room
        canvas.text(canvas.right - 4, level + 2 if above else level - 2, line.label, "rd" if above else "ra",
                    color=_RED)
    box = [canvas.left, canvas.right, canvas.right, canvas.left, canvas.left]
    canvas.add(Line2D(box, [bottom, bottom, top, top, bottom], linewidth=0.8, color="black"))
    ticks = [[(canvas.left - 4, to_y(v)), (canvas.left, to_y(v))] for v, _ in y_ticks]
    canvas.add(LineCollection(ticks, colors="black", linewidths=0.8))
    for v, label in y_ticks:
        canvas.text(canvas.left - 6, float(to_y(v)), label, "rm")
    canvas.text(12, 0.5 * (bottom + top), name.replace("_", " "), "mm", vertical=True)


def _draw_time_axis(canvas: _Canvas, last: int, t_span: tuple[float, float], x_ticks: list[tuple[float, str]]) -> None:
    bottom, _ = canvas.panel(last)
    xs = [float(_scale(v, source=t_span, target=(canvas.left, canvas.right))) for v, _ in x_ticks]
    canvas.add(LineCollection([[(x, bottom - 4), (x, bottom)] for x in xs], colors="black", linewidths=0.8))
    for x, (_, label) in zip(xs, x_ticks, strict=True):
        canvas.text(x, bottom - 6, label, "mt")
    canvas.text(0.5 * (canvas.left + canvas.right), 8, "t [s]", "md")


def _png(image: Image.Image) -> bytes:
    """PNG bytes of an RGB image (8 bit, no filter, zlib level 3, the plot's dpi, no metadata)."""
    width, height = image.size
    pixels = np.frombuffer(image.tobytes(), dtype=np.uint8).reshape(height, width * 3)
    rows = np.concatenate((np.zeros((height, 1), np.uint8), pixels), axis=1)

    def chunk(tag: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))

    per_metre = round(DPI / 0.0254)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"pHYs", struct.pack(">IIB", per_metre, per_metre, 1))
            + chunk(b"IDAT", zlib.compress(rows.tobytes(), 3)) + chunk(b"IEND", b""))


def render_png(title: str, series: Mapping[str, np.ndarray],
               thresholds: Iterable[Threshold | tuple[str, float, str]] = ()) -> bytes:
    """The PNG bytes :func:`plot_series` writes (see there)."""
    t = np.asarray(series["t"], dtype=float)
    names = [n for n in series if n != "t"]
    lines = _checked(names, thresholds)
    canvas = _Canvas(max(1, len(names)))
    t_span = (float(t[0]), float(t[-1])) if t.size > 1 and t[-1] > t[0] else (0.0, 1.0)
    x_ticks = _ticks(*t_span)
    for index, name in enumerate(names):
        reduced_t, reduced_y = envelope(t, np.asarray(series[name], dtype=float))
        _draw_panel(canvas, index, t_span, x_ticks, name, reduced_t, reduced_y,
                    [line for line in lines if line.series == name])
    _draw_time_axis(canvas, max(1, len(names)) - 1, t_span, x_ticks)
    canvas.text(0.5 * WIDTH_PX, canvas.height - 8, title, "mt", size=TITLE_PX)
    return _png(canvas.image())


@functools.cache
def _renderer_stamp() -> str:
    """What the drawing depends on besides its inputs: this module and the library versions."""
    import PIL  # noqa: PLC0415

    return f"{hashlib.sha256(Path(__file__).read_bytes()).hexdigest()}\0{matplotlib.__version__}\0{PIL.__version__}"


def _kept_plot(title: str, series: Mapping[str, np.ndarray], lines: list[Threshold | tuple[str, float, str]]
               ) -> Path | None:
    """Where a plot of these inputs is kept inside :func:`mrdamper.export.render.kept_in`, else None."""
    folder = kept_folder()
    if folder is None:
        return None
    digest = hashlib.sha256(f"{_renderer_stamp()}\0{title}\0{[tuple(line) for line in lines]!r}".encode())
    for name, values in series.items():
        data = np.ascontiguousarray(values, dtype=float)
        digest.update(f"\0{name}\0{data.shape}\0".encode())
        digest.update(data.tobytes())
    return folder / f"{digest.hexdigest()}.png"


def plot_series(title: str, series: Mapping[str, np.ndarray], target: Path,
                thresholds: Iterable[Threshold | tuple[str, float, str]] = ()) -> Path:
    """Write a PNG (atomically: temp file + rename) with one panel per series against
    ``series['t']`` (s). Each threshold (series name, value in that series' units, label) is a
    dashed horizontal line in its series' panel; ParameterError if it names no plotted series.
    Same inputs, same bytes; inside :func:`mrdamper.export.render.kept_in` a plot drawn before
    from the same inputs (and the same code) is read back instead of drawn."""
    lines = list(thresholds)
    kept = _kept_plot(title, series, lines)
    if kept is not None and kept.is_file():
        return write_bytes(target, kept.read_bytes())
    data = render_png(title, series, lines)
    if kept is not None:
        write_bytes(kept, data)
    return write_bytes(target, data)
