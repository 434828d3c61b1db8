"""Evidence plots: a valid PNG written atomically, the same bytes for the same inputs, threshold
lines in their panel (and a threshold on no plotted series rejected), peaks kept by the envelope."""

from __future__ import annotations

import io
import os
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from mrdamper.errors import ParameterError
from mrdamper.export import evidence

T = np.arange(10_001) * 1e-3


def _series(scale: float = 1.0) -> dict[str, np.ndarray]:
    return {"t": T, "sprung_displacement_m": scale * 0.05 * np.sin(7.0 * T) * np.exp(-T / 3.0),
            "damper_force_N": scale * 1500.0 * np.sin(20.0 * T)}


def _image(path: Path) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(path.read_bytes())).convert("RGB"))


def _red_rows(rgb: np.ndarray) -> np.ndarray:
    red = (rgb[:, :, 0] > 180) & (rgb[:, :, 1] < 90) & (rgb[:, :, 2] < 90)
    return np.flatnonzero(red.sum(axis=1) > 0.3 * rgb.shape[1])  # rows crossed by a (dashed) red line


def test_the_plot_is_a_png_of_one_panel_per_series(tmp_path: Path) -> None:
    target = evidence.plot_series("AN-X (thesis)", _series(), tmp_path / "evidence" / "AN-X.png")
    rgb = _image(target)
    expected = evidence.TOP_PX + 2 * evidence.PANEL_PX - evidence.GAP_PX + evidence.BOTTOM_PX
    assert rgb.shape == (expected, evidence.WIDTH_PX, 3)
    assert len(np.unique(rgb.reshape(-1, 3), axis=0)) > 10  # something was drawn
    assert sorted(p.name for p in target.parent.iterdir()) == ["AN-X.png"]  # no temporary file left


def test_the_same_inputs_give_the_same_bytes_whatever_was_drawn_before(tmp_path: Path) -> None:
    thresholds = [("damper_force_N", 2150.0, "REQ-DMP-002: <= 2150 N")]
    first = evidence.plot_series("AN-X", _series(), tmp_path / "a.png", thresholds).read_bytes()
    evidence.plot_series("AN-Y", _series(2.0), tmp_path / "b.png", [("sprung_displacement_m", 0.0, "zero")])
    again = evidence.plot_series("AN-X", _series(), tmp_path / "c.png", thresholds).read_bytes()
    assert first == again
    assert b"Software" not in first and b"tIME" not in first


def test_a_kept_plot_is_read_back_for_the_same_inputs_and_drawn_anew_for_others(tmp_path: Path, monkeypatch) -> None:
    from mrdamper.export import render

    thresholds = [("damper_force_N", 2150.0, "REQ-DMP-002: <= 2150 N")]
    drawn = evidence.plot_series("AN-X", _series(), tmp_path / "plain.png", thresholds).read_bytes()
    with render.kept_in(tmp_path / "kept"):
        first = evidence.plot_series("AN-X", _series(), tmp_path / "a.png", thresholds).read_bytes()
        assert len(list((tmp_path / "kept").iterdir())) == 1
        calls = []
        real = evidence.render_png
        monkeypatch.setattr(evidence, "render_png", lambda *a, **k: calls.append(a) or real(*a, **k))
        again = evidence.plot_series("AN-X", _series(), tmp_path / "b.png", thresholds).read_bytes()
        assert calls == [] and again == first == drawn  # read back, byte for byte what drawing gives
        other = evidence.plot_series("AN-X", _series(2.0), tmp_path / "c.png", thresholds).read_bytes()
        relabelled = evidence.plot_series("AN-X", _series(), tmp_path / "d.png", [("damper_force_N", 2150.0, "x")])
        assert len(calls) == 2 and other != first and relabelled.read_bytes() != first
    assert len(list((tmp_path / "kept").iterdir())) == 3


def test_a_failed_rename_leaves_the_previous_plot_and_no_temporary_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    target = tmp_path / "AN-X.png"
    target.write_bytes(b"previous")

    def refuse(src: str, dst: str) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(OSError, match="disk full"):
        evidence.plot_series("AN-X", _series(), target)
    assert target.read_bytes() == b"previous"
    assert [p.name for p in tmp_path.iterdir()] == ["AN-X.png"]


def test_a_threshold_is_a_dashed_red_line_at_its_value_in_its_series_panel(tmp_path: Path) -> None:
    plain = _image(evidence.plot_series("AN-X", _series(), tmp_path / "plain.png"))
    assert _red_rows(plain).size == 0
    marked = _image(evidence.plot_series("AN-X", _series(), tmp_path / "marked.png",
                                         [evidence.Threshold("damper_force_N", 0.0, "zero force")]))
    rows = _red_rows(marked)
    bottom = evidence.TOP_PX + 2 * evidence.PANEL_PX - evidence.GAP_PX  # px from the top
    top = bottom - (evidence.PANEL_PX - evidence.GAP_PX)
    assert rows.size and np.all((rows > top) & (rows < bottom))  # in the second panel
    assert abs(rows.mean() - 0.5 * (top + bottom)) < 3  # 0 N is mid-way between the +/-1500 N peaks
    row = marked[rows[0], evidence.LEFT_PX + 5 : evidence.WIDTH_PX - evidence.RIGHT_PX - 5]
    red = (row[:, 0] > 180) & (row[:, 1] < 90)
    assert 0.3 < red.mean() < 0.9  # dashed: gaps along the line


def test_a_threshold_beyond_the_data_widens_the_panel_to_show_it(tmp_path: Path) -> None:
    marked = _image(evidence.plot_series("AN-X", _series(), tmp_path / "m.png",
                                         [("damper_force_N", 2150.0, "REQ-DMP-002: <= 2150 N")]))
    assert _red_rows(marked).size


@pytest.mark.parametrize(
    "threshold",
    [("damper_force", 2150.0, "REQ-DMP-002"), ("t", 1.0, "time"), ("damper_force_N", float("nan"), "nan")],
)
def test_a_threshold_on_no_plotted_series_or_not_a_number_is_rejected_before_anything_is_written(
    tmp_path: Path, threshold: tuple
) -> None:
    with pytest.raises(ParameterError) as caught:
        evidence.plot_series("AN-X", _series(), tmp_path / "x.png", [threshold])
    assert caught.value.element == threshold[0]
    assert "sprung_displacement_m" in caught.value.message or "finite" in caught.value.message
    assert not (tmp_path / "x.png").exists()


def test_the_envelope_keeps_every_peak_in_time_order_within_its_point_budget() -> None:
    rng = np.random.default_rng(1)
    y = rng.standard_normal(100_003)
    y[77_777] = 25.0  # a spike a stride decimation would drop
    t = np.arange(y.size) * 1e-4
    reduced_t, reduced_y = evidence.envelope(t, y, 1000)
    assert reduced_y.size <= 1000 and np.all(np.diff(reduced_t) >= 0.0)
    assert reduced_y.max() == y.max() and reduced_y.min() == y.min()
    short = np.arange(10.0)
    assert evidence.envelope(short, short, 1000)[1] is short
