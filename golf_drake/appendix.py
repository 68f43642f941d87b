"""Nesbit (2005) Appendices A and B, with the errata of the extracted text
corrected (shared/paper/README.md), vectorised over frames.

Appendix A: a segment's frame from three markers (proximal i, distal i+1,
and a third plane marker i+2); its global body 1-2-3 Bryant angles; a
joint's relative angles from R_rel = R_P^T R_D (eq. 20A).

Appendix B: joint rates and accelerations by the paper's finite
differences (forward and backward at the ends, central inside), beside two
alternatives: a zero-lag Butterworth low-pass followed by central
differences, and the derivatives of an interpolating cubic spline.

Everything is SI: angles in rad, times in s.
"""

from __future__ import annotations

import numpy as np

from .errors import InputError

# |beta| above this is reported as near gimbal lock (the body 1-2-3 sequence
# is singular at beta = +-90 deg, where alpha and gamma lose their meaning).
GIMBAL_WARNING_BETA = np.deg2rad(80.0)


def _unit(v: np.ndarray, what: str) -> np.ndarray:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(n < 1e-12) or not np.all(np.isfinite(n)):
        raise InputError(f"Appendix A: {what} has zero length or is not finite (coincident or missing markers)")
    return v / n


def segment_frame(p_proximal, p_distal, p_plane) -> np.ndarray:
    """Rotation matrices R_GS (n, 3, 3) of a segment frame from its markers
    (each (n, 3) or (3,), m), eqs 1A-4A: Z from the proximal to the distal
    marker (the long axis), Y = Z x Q with Q from the proximal to the plane
    marker, X = Y x Z. The columns are the X, Y and Z axes."""
    p0, p1, p2 = (np.atleast_2d(np.asarray(p, float)) for p in (p_proximal, p_distal, p_plane))
    z = _unit(p1 - p0, "the long axis (distal - proximal marker)")
    y = _unit(np.cross(z, p2 - p0), "Z x Q (the plane marker is on the long axis)")
    x = np.cross(y, z)
    return np.stack([x, y, z], axis=-1)


def bryant_matrix(alpha, beta, gamma) -> np.ndarray:
    """R = Rx(alpha) Ry(beta) Rz(gamma), (n, 3, 3) (the corrected form of eqs 5A-13A)."""
    a, b, g = (np.atleast_1d(np.asarray(x, float)) for x in (alpha, beta, gamma))
    ca, sa, cb, sb, cg, sg = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(g), np.sin(g)
    R = np.empty(a.shape + (3, 3))
    R[..., 0, 0], R[..., 0, 1], R[..., 0, 2] = cb * cg, -cb * sg, sb
    R[..., 1, 0], R[..., 1, 1], R[..., 1, 2] = sa * sb * cg + ca * sg, -sa * sb * sg + ca * cg, -sa * cb
    R[..., 2, 0], R[..., 2, 1], R[..., 2, 2] = -ca * sb * cg + sa * sg, ca * sb * sg + sa * cg, ca * cb
    return R


def bryant_angles(R) -> np.ndarray:
    """Body 1-2-3 angles (n, 3) [alpha, beta, gamma] of rotations R (n, 3, 3):
    alpha = atan2(-R23, R33), beta = asin(R13), gamma = atan2(-R12, R11)
    (the corrected eqs 16A-18A)."""
    R = np.asarray(R, float)
    if R.ndim == 2:
        R = R[None]
    beta = np.arcsin(np.clip(R[:, 0, 2], -1.0, 1.0))
    alpha = np.arctan2(-R[:, 1, 2], R[:, 2, 2])
    gamma = np.arctan2(-R[:, 0, 1], R[:, 0, 0])
    return np.stack([alpha, beta, gamma], axis=1)


def relative_bryant(R_proximal, R_distal) -> np.ndarray:
    """Joint angles (n, 3) of the distal segment relative to the proximal
    one: the Bryant angles of R_P^T R_D (eq. 20A)."""
    Rp, Rd = np.asarray(R_proximal, float), np.asarray(R_distal, float)
    return bryant_angles(np.einsum("nji,njk->nik", np.atleast_3d(Rp) if Rp.ndim == 3 else Rp[None],
                                   Rd if Rd.ndim == 3 else Rd[None]))


def unwrap_angles(angles: np.ndarray) -> np.ndarray:
    """Angles (n, k) made continuous across +-180 deg along the frames."""
    return np.unwrap(np.asarray(angles, float), axis=0)


def gimbal_frames(angles: np.ndarray, limit: float = GIMBAL_WARNING_BETA) -> np.ndarray:
    """Indices of the frames whose beta lies within the gimbal-lock margin."""
    return np.nonzero(np.abs(np.asarray(angles)[:, 1]) > limit)[0]


def _check_series(theta, dt):
    theta = np.asarray(theta, float)
    if not (np.isfinite(dt) and dt > 0):
        raise InputError(f"Appendix B: the sample interval must be a positive number of seconds, got {dt!r}")
    if theta.shape[0] < 5:
        raise InputError(f"Appendix B: needs at least 5 samples, got {theta.shape[0]}")
    if not np.all(np.isfinite(theta)):
        raise InputError("Appendix B: the angles contain NaN or inf")
    return theta


def appendix_b_rates(theta, dt: float) -> np.ndarray:
    """Rates by eqs 1B-3B: second-order forward differences at the first two
    samples, second-order backward at the last two, fourth-order central
    between. ``theta``: (n,) or (n, k) samples at interval ``dt``."""
    th = _check_series(theta, dt)
    w = np.empty_like(th)
    w[2:-2] = (-th[4:] + 8 * th[3:-1] - 8 * th[1:-3] + th[:-4]) / (12 * dt)  # (3B)
    for i in (0, 1):  # (1B)
        w[i] = (-th[i + 2] + 4 * th[i + 1] - 3 * th[i]) / (2 * dt)
    for i in (-2, -1):  # (2B)
        w[i] = (3 * th[i] - 4 * th[i - 1] + th[i - 2]) / (2 * dt)
    return w


def appendix_b_accelerations(theta, dt: float) -> np.ndarray:
    """Accelerations by eqs 4B-6B, directly from the angles: first-order
    forward at the first sample, first-order backward at the last (5B as
    corrected: (theta_i - 2 theta_{i-1} + theta_{i-2}) / dt^2), second-order
    central between."""
    th = _check_series(theta, dt)
    a = np.empty_like(th)
    a[1:-1] = (th[2:] - 2 * th[1:-1] + th[:-2]) / dt ** 2  # (6B)
    a[0] = (th[2] - 2 * th[1] + th[0]) / dt ** 2  # (4B)
    a[-1] = (th[-1] - 2 * th[-2] + th[-3]) / dt ** 2  # (5B), corrected
    return a


# Default cut-off of the zero-lag Butterworth filter for 180 Hz golf capture.
# A driver downswing lasts about 0.25-0.3 s and the club's angular speed
# rises and falls within it; the body segments' angle content lies below
# about 10-15 Hz, while marker noise is white up to the 90 Hz Nyquist limit.
# 15 Hz keeps the swing and removes most of the noise band (an assumption
# in line with the 8-20 Hz cut-offs of golf motion-capture studies; pick it
# per capture with a residual analysis when it matters).
BUTTERWORTH_CUTOFF_HZ = 15.0


def butterworth_derivatives(theta, dt: float, cutoff_hz: float = BUTTERWORTH_CUTOFF_HZ, order: int = 4):
    """Zero-lag (forward-backward) Butterworth low-pass of ``theta``, then
    its rates and accelerations by second-order central differences
    (numpy.gradient). Returns (filtered, rates, accelerations)."""
    from scipy.signal import butter, filtfilt
    th = _check_series(theta, dt)
    nyq = 0.5 / dt
    if not (0 < cutoff_hz < nyq):
        raise InputError(f"Appendix B: Butterworth cut-off {cutoff_hz!r} Hz must lie within (0, {nyq:g}) Hz")
    b, a = butter(order, cutoff_hz / nyq)
    f = filtfilt(b, a, th, axis=0, padtype="odd", padlen=min(3 * max(len(a), len(b)), th.shape[0] - 1))
    w = np.gradient(f, dt, axis=0, edge_order=2)
    return f, w, np.gradient(w, dt, axis=0, edge_order=2)


def spline_derivatives(theta, dt: float):
    """Rates and accelerations of the interpolating cubic spline through the
    samples (not-a-knot ends), at the samples. Returns (rates, accelerations)."""
    from scipy.interpolate import CubicSpline
    th = _check_series(theta, dt)
    t = np.arange(th.shape[0]) * dt
    sp = CubicSpline(t, th, axis=0)
    return sp(t, 1), sp(t, 2)
