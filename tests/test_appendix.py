"""Appendices A and B: segment frames, Bryant angles and the paper's finite
differences, against closed forms."""

import math

import numpy as np
import pytest

from golf_drake import InputError
from golf_drake.appendix import (appendix_b_accelerations, appendix_b_rates, bryant_angles, bryant_matrix,
                                 butterworth_derivatives, gimbal_frames, relative_bryant, segment_frame,
                                 spline_derivatives, unwrap_angles)


def _random_angles(rng, n, beta_max=math.radians(85)):
    return np.column_stack([rng.uniform(-math.pi, math.pi, n), rng.uniform(-beta_max, beta_max, n),
                            rng.uniform(-math.pi, math.pi, n)])


def test_bryant_round_trip_on_10000_rotations_is_exact(rng):
    ang = _random_angles(rng, 10_000)
    R = bryant_matrix(*ang.T)
    # The matrix is the product of the elementary rotations (paper README's corrected form).
    from scipy.spatial.transform import Rotation
    R_ref = Rotation.from_euler("XYZ", ang).as_matrix()  # intrinsic X-Y-Z = body 1-2-3
    assert np.abs(R - R_ref).max() < 1e-12
    assert np.abs(bryant_angles(R) - ang).max() < 1e-12
    assert len(gimbal_frames(ang)) == np.count_nonzero(np.abs(ang[:, 1]) > math.radians(80))


def test_segment_frame_from_three_markers_recovers_a_known_rotation(rng):
    """Markers on a segment in its own frame (long axis Z, plane marker in
    the XZ half-plane x > 0), moved by a known rotation: the frame of eqs
    1A-4A is that rotation."""
    ang = _random_angles(rng, 200)
    R = bryant_matrix(*ang.T)
    o = rng.normal(0, 1, (200, 3))
    prox = o
    dist = o + R @ np.array([0.0, 0.0, 0.3])
    plane = o + R @ np.array([0.05, 0.0, 0.12])
    assert np.abs(segment_frame(prox, dist, plane) - R).max() < 1e-12


def test_relative_angles_invert_the_joint_transform(rng):
    ang_p, ang_j = _random_angles(rng, 500), _random_angles(rng, 500)
    Rp = bryant_matrix(*ang_p.T)
    Rd = Rp @ bryant_matrix(*ang_j.T)  # eq. 19A
    assert np.abs(relative_bryant(Rp, Rd) - ang_j).max() < 1e-11


def test_unwrap_keeps_a_spinning_angle_continuous():
    t = np.linspace(0, 1, 181)
    true = 4 * math.pi * t  # two turns
    wrapped = np.arctan2(np.sin(true), np.cos(true))[:, None]
    assert np.abs(unwrap_angles(wrapped)[:, 0] - true).max() < 1e-12


def _errors(scheme, n_per_period):
    """Max error of a scheme on sin(w t) against the analytic derivative, at
    the interior and at the ends, for a sampling of n_per_period."""
    w = 2 * math.pi * 3.0
    dt = 1.0 / (3.0 * n_per_period)
    t = np.arange(0, 0.5, dt)
    th = np.sin(w * t)
    if scheme == "rate":
        est, ref = appendix_b_rates(th, dt), w * np.cos(w * t)
    else:
        est, ref = appendix_b_accelerations(th, dt), -w * w * np.sin(w * t)
    e = np.abs(est - ref)
    return e[2:-2].max(), max(e[0], e[1]), max(e[-1], e[-2]), e[0], e[-1], e[1:-1].max()


def test_appendix_b_schemes_have_their_published_error_order():
    """Halving dt divides the error by 2^order: central rates 4th order (3B),
    end rates 2nd (1B, 2B); central accelerations 2nd (6B), end
    accelerations 1st (4B, 5B)."""
    # 180 Hz for a 3 Hz motion is 60 samples a period; refine once.
    r1, r2 = _errors("rate", 60), _errors("rate", 120)
    assert r1[0] / r2[0] == pytest.approx(16, rel=0.1)  # (3B)
    assert r1[1] / r2[1] == pytest.approx(4, rel=0.15)  # (1B)
    assert r1[2] / r2[2] == pytest.approx(4, rel=0.15)  # (2B)
    a1, a2 = _errors("acc", 60), _errors("acc", 120)
    assert a1[5] / a2[5] == pytest.approx(4, rel=0.1)  # (6B)
    assert a1[3] / a2[3] == pytest.approx(2, rel=0.2)  # (4B)
    assert a1[4] / a2[4] == pytest.approx(2, rel=0.2)  # (5B, corrected)


def test_at_180_hz_the_schemes_and_the_alternatives_track_a_golf_like_motion():
    """A 3 Hz swing-like motion (amplitude 1 rad) sampled at 180 Hz: the
    paper's central rates are within 0.05 %, spline derivatives as good,
    the Butterworth (15 Hz) path within a few per cent at the rate peak."""
    dt, w = 1 / 180, 2 * math.pi * 3.0
    t = np.arange(0, 1.0, dt)
    th = np.sin(w * t)
    rate, acc = w * np.cos(w * t), -w * w * np.sin(w * t)
    inner = slice(10, -10)
    e_b = np.abs(appendix_b_rates(th, dt) - rate)[inner].max() / w
    e_s = np.abs(spline_derivatives(th, dt)[0] - rate)[inner].max() / w
    f, wb, ab = butterworth_derivatives(th, dt)
    e_f = np.abs(wb - rate)[inner].max() / w
    assert e_b < 5e-4 and e_s < 5e-4 and e_f < 0.03
    assert np.abs(appendix_b_accelerations(th, dt) - acc)[inner].max() / (w * w) < 5e-3


def test_noise_is_what_the_filter_is_for(rng):
    """With 0.2 deg of white noise on the angle, the unfiltered schemes'
    accelerations are swamped; the 15 Hz Butterworth keeps them within 10 %
    of the peak."""
    dt, w = 1 / 180, 2 * math.pi * 3.0
    t = np.arange(0, 1.0, dt)
    th = np.sin(w * t) + rng.normal(0, math.radians(0.2), t.size)
    acc = -w * w * np.sin(w * t)
    inner = slice(15, -15)
    raw = np.abs(appendix_b_accelerations(th, dt) - acc)[inner].max() / (w * w)
    filt = np.abs(butterworth_derivatives(th, dt)[2] - acc)[inner].max() / (w * w)
    assert raw > 0.5 and filt < 0.1


@pytest.mark.parametrize("call, needle", [
    (lambda: appendix_b_rates(np.zeros(4), 0.01), "at least 5"),
    (lambda: appendix_b_rates(np.zeros(10), 0.0), "positive"),
    (lambda: appendix_b_accelerations(np.array([0, 1, np.nan, 3, 4, 5.0]), 0.01), "NaN"),
    (lambda: butterworth_derivatives(np.zeros(50), 1 / 180, cutoff_hz=120.0), "cut-off"),
    (lambda: segment_frame(np.zeros(3), np.zeros(3), np.ones(3)), "long axis"),
    (lambda: segment_frame(np.zeros(3), [0, 0, 1.0], [0, 0, 0.5]), "plane marker"),
])
def test_bad_input_raises_a_golf_drake_error(call, needle):
    with pytest.raises(InputError, match=needle):
        call()
