"""Iterative Newton-Euler inverse dynamics of the golfer (Nesbit 2005, section 2.2, eqs 1-6).

The analytic counterpart of the Drake model: the same bodies, joint centres,
masses and inertias, read from the same :class:`~golf_drake.golfer.GolferModel`,
written as the recursion of serial robot arms that the paper uses, and
vectorised over frames (a whole trial is one call).

Joints are the model's: each spherical joint is the body 1-2-3 Bryant
sequence R_PB = Rx(alpha) Ry(beta) Rz(gamma) R_PB0 (R_PB0 the anatomical
relative orientation), elbows and knees turn about the parent's y axis, the
head is welded to the neck, and the pelvis translates (tx, ty, tz from its
standing position, world axes) and turns by Bryant angles relative to the
frame G = world Rx(180 deg).

Outward recursion, body i with parent p, joint centre r_i (in p), in world
components:

    w_i    = w_p + R_p E_i qd_i                                   (eq. 1)
    wd_i   = wd_p + w_p x (R_p E_i qd_i) + R_p (E_i qdd_i + Ed_i qd_i)   (eq. 2)
    a_i    = a_p + wd_p x (R_p r_i) + w_p x (w_p x R_p r_i)       joint-centre acceleration
    a_ci   = a_i + wd_i x c_i + w_i x (w_i x c_i)                  (eq. 3, corrected: c_i = R_i p_cm)

with E_i the Bryant rate matrix (columns: the alpha, beta and gamma axes in
the parent frame). Inward recursion, gravity as an acceleration of the base:

    f_i = m_i (a_ci - g) + sum_children f_c - f_ext,i                      (eq. 4)
    n_i = I_i wd_i + w_i x I_i w_i + c_i x m_i (a_ci - g)
          + sum_children (n_c + r_ic x f_c) - n_ext,i                      (eq. 5)

f_i, n_i: the force and the moment (about the joint centre) that the parent
exerts on body i through the joint. The joint torques on the Bryant axes
(the generalised forces of the three revolute DOFs, eq. 6) are the
projections T_k = n_i . axis_k.

Everything is SI. Units of the outputs: N (forces), N m (moments, torques).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import InputError
from .golfer import AXES, BRYANT, GRAVITY, R_WS, GolferModel


def splined_state(trial, names, time=None) -> tuple:
    """The trial's coordinates, rates and accelerations at ``time`` (default:
    its samples) from cubic splines through its samples (not-a-knot ends),
    as dicts by DOF name: the inputs of :meth:`NewtonEuler.solve`."""
    from scipy.interpolate import CubicSpline
    t = trial.time if time is None else np.asarray(time, float)
    sp = CubicSpline(trial.time, trial.q[list(names)].to_numpy(), axis=0)
    Q, Qd, Qdd = sp(t), sp(t, 1), sp(t, 2)
    return tuple({d: M[:, i] for i, d in enumerate(names)} for M in (Q, Qd, Qdd))


def _rot(axis: int, a: np.ndarray) -> np.ndarray:
    """Rotation matrices (n, 3, 3) about a coordinate axis by angles a (n,)."""
    c, s = np.cos(a), np.sin(a)
    R = np.zeros(a.shape + (3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    return R


def _bryant(ang, rate, acc):
    """Body 1-2-3 Bryant rotation R = Rx(a) Ry(b) Rz(g) (n, 3, 3), its three
    joint axes in the parent frame (the columns of the rate matrix E: x,
    Rx(a) y, Rx(a) Ry(b) z), the relative angular velocity E qd and E qdd + Ed qd."""
    (a, b, g), (ad, bd, gd), (add, bdd, gdd) = ang, rate, acc
    ca, sa, cb, sb, cg, sg = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(g), np.sin(g)
    n = a.shape[0]
    R = np.empty((n, 3, 3))
    R[:, 0, 0], R[:, 0, 1], R[:, 0, 2] = cb * cg, -cb * sg, sb
    R[:, 1, 0], R[:, 1, 1], R[:, 1, 2] = ca * sg + sa * sb * cg, ca * cg - sa * sb * sg, -sa * cb
    R[:, 2, 0], R[:, 2, 1], R[:, 2, 2] = sa * sg - ca * sb * cg, sa * cg + ca * sb * sg, ca * cb
    zero, one = np.zeros(n), np.ones(n)
    u1 = np.stack([one, zero, zero], axis=1)
    u2 = np.stack([zero, ca, sa], axis=1)
    u3 = np.stack([sb, -sa * cb, ca * cb], axis=1)
    w = u1 * ad[:, None] + u2 * bd[:, None] + u3 * gd[:, None]
    du2 = np.stack([zero, -sa * ad, ca * ad], axis=1)
    du3 = np.stack([cb * bd, -ca * cb * ad + sa * sb * bd, -sa * cb * ad - ca * sb * bd], axis=1)
    wd = u1 * add[:, None] + u2 * bdd[:, None] + u3 * gdd[:, None] + du2 * bd[:, None] + du3 * gd[:, None]
    return R, [u1, u2, u3], w, wd


def _mv(R, v):
    """Row-wise R_k v_k for (n, 3, 3) and (n, 3) arrays."""
    return np.einsum("nij,nj->ni", R, v)


def _cross(a, b):
    """Row-wise cross product of (n, 3) arrays (np.cross's axis handling costs more than the arithmetic here)."""
    a0, a1, a2 = a[:, 0], a[:, 1], a[:, 2]
    b0, b1, b2 = b[:, 0], b[:, 1], b[:, 2]
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[:, 0] = a1 * b2 - a2 * b1
    out[:, 1] = a2 * b0 - a0 * b2
    out[:, 2] = a0 * b1 - a1 * b0
    return out


@dataclass
class InverseDynamicsResult:
    """Per-frame joint loads.

    ``tau``: generalised force of every DOF, by DOF name (n,) (N m for angles,
    N for the pelvis translations). ``force`` and ``moment``: by joint name,
    the force (N) and the moment about the joint centre (N m) that the parent
    exerts on the child, in world components (n, 3); ``moment_proximal``: the
    same moment in the parent body's axes. ``kinematics``: by body name,
    (R_WB (n, 3, 3), p_WBo (n, 3), angular velocity (n, 3), angular
    acceleration (n, 3), acceleration of the body origin (n, 3)), world."""

    tau: dict
    force: dict
    moment: dict
    moment_proximal: dict
    kinematics: dict = None


class NewtonEuler:
    """Inverse dynamics of a :class:`GolferModel` by the iterative Newton-Euler recursion."""

    def __init__(self, golfer: GolferModel, gravity: float = GRAVITY):
        self.golfer = golfer
        self.g = np.array([0.0, 0.0, -float(gravity)])
        self.bodies = list(golfer.bodies.values())
        self.children = {b.name: [] for b in self.bodies}
        for b in self.bodies:
            if b.parent is not None:
                self.children[b.parent].append(b.name)
        self.dof_names = golfer.dof_names()
        self._axes = [np.array(AXES[a], float) for a in BRYANT]

    def solve(self, q: dict, qd: dict, qdd: dict, external: dict | None = None) -> InverseDynamicsResult:
        """Joint loads for coordinates, rates and accelerations given by DOF
        name (arrays of n frames, or scalars). ``external``: body name ->
        (force (n, 3) N, point of application (n, 3) m, moment (n, 3) N m),
        world components, for the club at the hands and the ground at the feet."""
        missing = [d for d in self.dof_names if d not in q or d not in qd or d not in qdd]
        if missing:
            raise InputError(f"Newton-Euler: missing coordinates, rates or accelerations for {', '.join(missing[:5])}")
        for label, src in (("coordinate", q), ("rate", qd), ("acceleration", qdd)):
            for d in self.dof_names:
                v = np.asarray(src[d], float)
                if v.ndim > 1:
                    raise InputError(f"Newton-Euler: {label} {d} must be a scalar or a 1-D array, got shape {v.shape}")
                if not np.all(np.isfinite(v)):
                    raise InputError(f"Newton-Euler: {label} {d} is not finite (NaN or inf)")
        sizes = {np.asarray(src[d]).size for src in (q, qd, qdd) for d in self.dof_names} - {1}
        if len(sizes) > 1:
            raise InputError(f"Newton-Euler: coordinates, rates and accelerations have different frame counts "
                             f"({', '.join(str(x) for x in sorted(sizes))})")
        n = sizes.pop() if sizes else 1
        ext = external or {}
        for name, wrench in ext.items():
            if name not in self.golfer.bodies:
                raise InputError(f"Newton-Euler: external wrench on unknown body {name!r} "
                                 f"(bodies: {', '.join(self.golfer.bodies)})")
            if len(wrench) != 3:
                raise InputError(f"Newton-Euler: external wrench on {name} must be (force, point, moment)")
            for part, x in zip(("force", "point", "moment"), wrench):
                x = np.asarray(x, float)
                if x.shape not in ((3,), (n, 3)):
                    raise InputError(f"Newton-Euler: external {part} on {name} must have shape (3,) or ({n}, 3), "
                                     f"got {x.shape}")
                if not np.all(np.isfinite(x)):
                    raise InputError(f"Newton-Euler: external {part} on {name} is not finite (NaN or inf)")

        def col(src, d):
            return np.broadcast_to(np.asarray(src[d], float), (n,)).copy()

        R, p, w, wd, a = {}, {}, {}, {}, {}
        axes_W = {}  # joint name -> list of the world joint axes (n, 3), in DOF order
        for b in self.bodies:
            if b.joint_type == "floating":
                j = b.joint
                t = np.stack([col(q, f"{j}_t{c}") for c in "xyz"], axis=1)
                tdd = np.stack([col(qdd, f"{j}_t{c}") for c in "xyz"], axis=1)
                R_par = np.broadcast_to(R_WS, (n, 3, 3))
                w_par, wd_par = np.zeros((n, 3)), np.zeros((n, 3))
                R0 = R_WS.T @ b.R_WB
                p[b.name] = b.p_WB + t
                a[b.name] = tdd
                axes_W[j] = [np.broadcast_to(np.eye(3)[k], (n, 3)) for k in range(3)]
                ang = [col(q, f"{j}_{x}") for x in BRYANT]
                rate = [col(qd, f"{j}_{x}") for x in BRYANT]
                acc = [col(qdd, f"{j}_{x}") for x in BRYANT]
            else:
                par = self.golfer.bodies[b.parent]
                R_par, w_par, wd_par = R[par.name], w[par.name], wd[par.name]
                r = par.R_WB.T @ (b.p_WB - par.p_WB)  # joint centre in the parent frame
                R0 = par.R_WB.T @ b.R_WB
                r_W = (R_par @ r)
                p[b.name] = p[par.name] + r_W
                a[b.name] = a[par.name] + _cross(wd_par, r_W) + _cross(w_par, _cross(w_par, r_W))
                j = b.joint
                if b.joint_type == "spherical":
                    ang = [col(q, f"{j}_{x}") for x in BRYANT]
                    rate = [col(qd, f"{j}_{x}") for x in BRYANT]
                    acc = [col(qdd, f"{j}_{x}") for x in BRYANT]
                elif b.joint_type == "revolute_y":
                    ang, rate, acc = [col(q, f"{j}_beta")], [col(qd, f"{j}_beta")], [col(qdd, f"{j}_beta")]
                elif b.joint_type == "weld":
                    ang, rate, acc = [], [], []
                else:
                    raise InputError(f"Newton-Euler: unsupported joint type {b.joint_type!r}")
            # Relative rotation and rates, built up axis by axis (in the parent frame).
            if b.joint_type == "revolute_y":
                seq = [1]
            elif b.joint_type == "weld":
                seq = []
            else:
                seq = [0, 1, 2]
            if seq == [0, 1, 2]:
                Rk, ax_list, w_rel, wd_rel = _bryant(ang, rate, acc)
            elif seq == [1]:
                Rk = _rot(1, ang[0])
                ax_list = [np.broadcast_to(self._axes[1], (n, 3))]
                w_rel = ax_list[0] * rate[0][:, None]
                wd_rel = ax_list[0] * acc[0][:, None]
            else:
                Rk = np.broadcast_to(np.eye(3), (n, 3, 3))
                ax_list, w_rel, wd_rel = [], np.zeros((n, 3)), np.zeros((n, 3))
            R[b.name] = R_par @ Rk @ R0
            w_rel_W = _mv(R_par, w_rel)
            w[b.name] = w_par + w_rel_W
            wd[b.name] = wd_par + _cross(w_par, w_rel_W) + _mv(R_par, wd_rel)
            if seq:
                key = b.joint
                axes = [_mv(R_par, u) for u in ax_list]
                axes_W[key] = axes_W.get(key, []) + axes if b.joint_type == "floating" else axes

        # Inward recursion.
        f, nmom = {}, {}
        for b in reversed(self.bodies):
            c = (R[b.name] @ b.p_BBcm)
            acm = a[b.name] + _cross(wd[b.name], c) + _cross(w[b.name], _cross(w[b.name], c))
            I_W = R[b.name] @ b.I_Bcm @ np.swapaxes(R[b.name], 1, 2)
            Fi = b.mass * (acm - self.g)
            Ni = _mv(I_W, wd[b.name]) + _cross(w[b.name], _mv(I_W, w[b.name])) + _cross(c, Fi)
            for ch in self.children[b.name]:
                r_c = p[ch] - p[b.name]
                Fi = Fi + f[ch]
                Ni = Ni + nmom[ch] + _cross(r_c, f[ch])
            if b.name in ext:
                fe, pe, me = (np.broadcast_to(np.asarray(x, float), (n, 3)) for x in ext[b.name])
                Fi = Fi - fe
                Ni = Ni - me - _cross(pe - p[b.name], fe)
            f[b.name], nmom[b.name] = Fi, Ni

        tau, force, moment, moment_prox = {}, {}, {}, {}
        for b in self.bodies:
            j = b.joint
            if j is None:
                continue
            force[j], moment[j] = f[b.name], nmom[b.name]
            if b.joint_type == "floating":
                for k, c in enumerate("xyz"):
                    tau[f"{j}_t{c}"] = np.einsum("ni,ni->n", f[b.name], axes_W[j][k])
                R_par = np.broadcast_to(R_WS, (n, 3, 3))
                rot_axes = axes_W[j][3:]
                names = [f"{j}_{x}" for x in BRYANT]
            else:
                R_par = R[b.parent]
                rot_axes = axes_W.get(j, [])
                names = [f"{j}_{x}" for x in BRYANT] if b.joint_type == "spherical" else (
                    [f"{j}_beta"] if b.joint_type == "revolute_y" else [])
            moment_prox[j] = np.einsum("nji,nj->ni", R_par, nmom[b.name])
            for name, u in zip(names, rot_axes):
                tau[name] = np.einsum("ni,ni->n", nmom[b.name], u)
        kinematics = {b.name: (R[b.name], p[b.name], w[b.name], wd[b.name], a[b.name]) for b in self.bodies}
        return InverseDynamicsResult(tau=tau, force=force, moment=moment, moment_proximal=moment_prox,
                                     kinematics=kinematics)


def pinocchio_model(golfer: GolferModel):
    """The same golfer as a Pinocchio model (an independent check of both
    our recursion and Drake's: its joint placements and inertias are built
    here from the GolferModel, not from the SDF). Joint order follows
    ``golfer.dof_names()``; returns (model, list of DOF names in Pinocchio's
    q order)."""
    import pinocchio as pin
    model = pin.Model()
    model.gravity = pin.Motion(np.array([0.0, 0.0, -GRAVITY, 0.0, 0.0, 0.0]))
    last = {}  # body name -> (joint id whose frame the body hangs from, X_J_B as SE3)
    order = []
    rev = {0: pin.JointModelRX, 1: pin.JointModelRY, 2: pin.JointModelRZ}
    for b in golfer.bodies.values():
        if b.joint_type == "floating":
            jid, X = 0, pin.SE3(np.eye(3), np.asarray(b.p_WB, float))
            for k, (cls, c) in enumerate(((pin.JointModelPX, "x"), (pin.JointModelPY, "y"), (pin.JointModelPZ, "z"))):
                jid = model.addJoint(jid, cls(), X, f"{b.joint}_t{c}")
                order.append(f"{b.joint}_t{c}")
                X = pin.SE3.Identity()
            X = pin.SE3(R_WS, np.zeros(3))
            R0 = R_WS.T @ b.R_WB
            seq = [0, 1, 2]
        else:
            par = golfer.bodies[b.parent]
            jid, X_JpBp = last[par.name]
            r = par.R_WB.T @ (b.p_WB - par.p_WB)
            X = X_JpBp * pin.SE3(np.eye(3), r)
            R0 = par.R_WB.T @ b.R_WB
            seq = {"spherical": [0, 1, 2], "revolute_y": [1], "weld": []}[b.joint_type]
        for axis in seq:
            name = f"{b.joint}_{BRYANT[axis]}"
            jid = model.addJoint(jid, rev[axis](), X, name)
            order.append(name)
            X = pin.SE3.Identity()
        X_JB = X * pin.SE3(R0, np.zeros(3))
        inertia = pin.Inertia(b.mass, np.asarray(b.p_BBcm, float), np.asarray(b.I_Bcm, float))
        model.appendBodyToJoint(jid, X_JB.act(inertia), pin.SE3.Identity())
        last[b.name] = (jid, X_JB)
    return model, order
