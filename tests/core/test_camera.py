"""Cameras: GSD against the paper's Table 1, the sampling disk of eq. 6–7, presets and errors."""

import dataclasses
import math

import numpy as np
import pytest
from ovp_planner.core.camera import CAMERAS, Camera, camera_preset
from ovp_planner.core.errors import InputError


def test_p1_at_80_m_gives_1_cm():
    # Table 1, test site 1: DJI Zenmuse P1 (35 mm, 8192 x 5460) at 80 m -> 1.0 cm.
    p1 = camera_preset("P1")
    assert p1.gsd_at(80.0) == pytest.approx(0.0100, abs=0.0002)


def test_fc6310r_distance_for_paper_gsd():
    # Table 1, test site 2: Phantom 4 RTK at 2.6 cm GSD.  The distance for it is
    # gsd * f / pixel = 0.026 * 8.8 / (13.2 / 5472).  (Table 1's 70 m "flight height" would give
    # 1.9 cm with this camera, so the two columns do not describe the same distance.)
    cam = camera_preset("FC6310R")
    d = cam.distance_for_gsd(0.026)
    assert d == pytest.approx(0.026 * 8.8 / (13.2 / 5472), rel=1e-12)
    assert 94.0 < d < 96.0
    assert cam.gsd_at(d) == pytest.approx(0.026, rel=1e-12)


def test_gsd_is_vectorised_and_linear():
    cam = camera_preset("M3E")
    d = np.array([10.0, 20.0, 40.0])
    g = cam.gsd_at(d)
    assert g.shape == (3,)
    np.testing.assert_allclose(g / d, cam.pixel_mm / cam.focal_mm)


def test_pixel_pitch_is_the_coarser_axis():
    p1 = camera_preset("P1")
    assert p1.pixel_mm == pytest.approx(max(35.9 / 8192, 24.0 / 5460))


def test_fields_of_view():
    p1 = camera_preset("P1")
    assert p1.hfov == pytest.approx(2 * math.atan(35.9 / 70.0))
    assert p1.vfov == pytest.approx(2 * math.atan(24.0 / 70.0))
    assert p1.fov == p1.vfov
    assert math.degrees(p1.hfov) == pytest.approx(54.3, abs=0.1)


def test_footprint():
    w, h = camera_preset("P1").footprint_at(80.0)
    assert w == pytest.approx(80 * 35.9 / 35)
    assert h == pytest.approx(80 * 24.0 / 35)


def test_disk_size_eq_6_7():
    p1 = camera_preset("P1")
    # d_prj = 2 d tan(fov / 2) = d * sensor_h / f on the narrow side; D = d_prj (1 - overlap).
    assert p1.disk_size(80.0, 0.85) == pytest.approx(80 * 24.0 / 35 * 0.15)
    assert p1.disk_size(80.0, 0.5) == pytest.approx(2 * 80 * math.tan(p1.fov / 2) * 0.5)
    np.testing.assert_allclose(p1.disk_size(np.array([40.0, 80.0]), 0.85), [4.1142857, 8.2285714])


@pytest.mark.parametrize("overlap", [0, 1, 1.2, -0.1, float("nan")])
def test_disk_size_rejects_overlap(overlap):
    with pytest.raises(InputError, match=r"overlap must be in \(0, 1\), got"):
        camera_preset("P1").disk_size(80.0, overlap)


def test_distance_for_gsd_rejects_non_positive():
    with pytest.raises(InputError, match="gsd must be > 0"):
        camera_preset("P1").distance_for_gsd(0)


def test_presets_case_insensitive():
    assert camera_preset("p1") is CAMERAS["P1"]
    assert camera_preset(" ixm-rs150f ") is CAMERAS["IXM-RS150F"]
    assert {"P1", "FC6310R", "PSDK102S", "IXM-RS150F", "M3E", "M4E", "M4T", "M3D", "M3TD", "M4D", "M4TD"} <= set(CAMERAS)
    assert CAMERAS["PSDK102S"].image_w_px == 6000
    assert CAMERAS["M3E"].pitch_max_deg == 35.0


def test_unknown_preset_lists_names():
    with pytest.raises(InputError, match="unknown camera 'X9'.*P1, FC6310R, PSDK102S, IXM-RS150F, M3E"):
        camera_preset("X9")


def test_custom_and_frozen():
    cam = Camera.custom(24.0, sensor_mm=(36.0, 24.0), image_px=(6000, 4000), name="a7")
    assert (cam.name, cam.image_h_px, cam.pitch_min_deg, cam.pitch_max_deg) == ("a7", 4000, -90.0, 30.0)
    assert isinstance(cam.image_w_px, int)
    with pytest.raises(dataclasses.FrozenInstanceError):
        cam.focal_mm = 10.0


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"focal_mm": 0}, "camera 'x': focal length must be > 0 mm, got 0"),
        ({"focal_mm": float("nan")}, "camera 'x': focal length must be > 0 mm"),
        ({"sensor_mm": (0, 24)}, "camera 'x': sensor size must be > 0 mm, got 0 x 24"),
        ({"image_px": (6000, 0)}, "camera 'x': image size must be whole pixels > 0"),
        ({"image_px": (6000.5, 4000)}, "camera 'x': image size must be whole pixels > 0"),
        ({"pitch": (10, 0)}, "camera 'x': pitch range must have -180 <= min < max"),
        ({"focal_mm": "wide"}, "camera 'x': every size and angle must be a number"),
        ({"sensor_mm": 36}, "camera 'x': sensor_mm, image_px and pitch must each be a pair"),
    ],
)
def test_camera_validation(kwargs, message):
    args = {"focal_mm": 35.0, "sensor_mm": (36.0, 24.0), "image_px": (6000, 4000), "name": "x"} | kwargs
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        Camera.custom(**args)
