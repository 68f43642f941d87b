"""The paper's analytic pipeline (Nesbit 2005, section 2.1): the club is
analysed separately and its handle loads are superimposed at the ends of the
arms, which avoids the closed loop of two hands on one club.

1. The golfer's kinematics come from the trial (cubic splines of its
   coordinates, as the paper drives its model).
2. The club moves rigidly with the lead hand (the trial's grip frame X_CH):
   the wrench the hands must apply to it is its mass times its mass-centre
   acceleration minus gravity, and I w' + w x I w about its mass centre
   (mass, mass centre and inertia of the discretised club, undeformed).
3. That wrench is split between the hands by a fixed share (equal by
   default, as the paper), each share applied at that hand's grip point
   about the midpoint between the grips, and the golfer's Newton-Euler runs
   with the reactions on the hands.
4. Ground: given measured (force-plate) wrenches on the feet they are
   applied there, and the pelvis translations' generalised forces are the
   residual the data leave unexplained; with none, the pelvis carries the
   whole ground reaction, and those generalised forces are the ground
   reaction force the motion requires (world axes, N).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .club import ClubModel, ClubSpec
from .errors import require
from .golfer import GRAVITY, GolferModel
from .newton_euler import NewtonEuler, _cross, _mv, splined_state


@dataclass
class AnalyticResult:
    """Per frame (n = len(time)): ``tau`` by DOF name (the pelvis
    translations hold the required ground reaction force), ``club_force`` and
    ``club_moment`` (the hands' total wrench on the club, world, N and N m
    about the midpoint between the grips), ``required_grf`` (n, 3), N: the
    force the ground must supply beyond any ``ground`` given."""

    time: np.ndarray
    tau: dict
    club_force: np.ndarray
    club_moment: np.ndarray
    required_grf: np.ndarray


def analytic_pipeline(trial, club: ClubSpec | str | None = None, lead_share: float = 0.5,
                      time: np.ndarray | None = None, n_segments: int = 15, ground: dict | None = None) -> AnalyticResult:
    """Run the pipeline on ``trial`` at ``time`` (default: its samples).
    ``ground``: optional measured wrenches, foot body name -> (force (n, 3),
    point (n, 3), moment (n, 3)), world frame, N, m, N m."""
    from pydrake.math import RigidTransform
    require(0.0 <= lead_share <= 1.0, f"lead_share must be within 0-1, got {lead_share!r}")
    spec = club if isinstance(club, ClubSpec) else ClubSpec.load(club or trial.club)
    golfer = GolferModel.build(trial.to_subject())
    names = golfer.dof_names()
    trial.validate(dof_names=names)
    t = trial.time if time is None else np.asarray(time, float)
    q, qd, qdd = splined_state(trial, names, t)
    ne = NewtonEuler(golfer)
    kin = ne.solve(q, qd, qdd).kinematics
    n = len(t)
    # The club, rigid, on the lead hand: X_HC = X_CH^-1 (X_CH: the hand's frame in the club frame).
    X_HC = {s: RigidTransform(np.array(trial.extra[f"X_CH_{s}"])).inverse() for s in "lr"}
    tot = ClubModel.build(spec, n_segments).totals()
    m, com_C = tot["mass"], tot["com"]
    I_C = tot["inertia_butt"] - m * (com_C @ com_C * np.eye(3) - np.outer(com_C, com_C))  # about the club CoM
    R_H, p_H, w, wd, a_H = kin["hand_l"]
    R_HC = X_HC["l"].rotation().matrix()
    p_HC = X_HC["l"].translation()
    R_C = R_H @ R_HC
    r = _mv(R_H, np.broadcast_to(p_HC, (n, 3))) + _mv(R_C, np.broadcast_to(com_C, (n, 3)))  # hand origin -> club CoM
    a_cm = a_H + _cross(wd, r) + _cross(w, _cross(w, r))
    g = np.array([0.0, 0.0, -GRAVITY])
    F = m * (a_cm - g)
    I_W = R_C @ I_C @ np.swapaxes(R_C, 1, 2)
    M_cm = _mv(I_W, wd) + _cross(w, _mv(I_W, w))
    # Grip points: each hand's grip point (its frame origin offset GRIP_IN_HAND) in the world.
    grip_in_hand = np.asarray(trial.extra["grip_in_hand"], float)
    P = {}
    for s in "lr":
        R_h, p_h = kin[f"hand_{s}"][0], kin[f"hand_{s}"][1]
        P[s] = p_h + _mv(R_h, np.broadcast_to(grip_in_hand, (n, 3)))
    mid = 0.5 * (P["l"] + P["r"])
    p_cm = p_H + r
    M_mid = M_cm + _cross(p_cm - mid, F)  # the hands' total moment on the club about the grip midpoint
    ext = {}
    for s, share in (("l", lead_share), ("r", 1.0 - lead_share)):
        # The club pushes back on each hand with its share, at the midpoint.
        ext[f"hand_{s}"] = (-share * F, mid, -share * M_mid)
    for body, wrench in (ground or {}).items():
        ext[body] = wrench
    res = ne.solve(q, qd, qdd, external=ext)
    grf = np.stack([res.tau[f"pelvis_t{c}"] for c in "xyz"], axis=1)
    return AnalyticResult(time=t, tau=res.tau, club_force=F, club_moment=M_mid, required_grf=grf)
