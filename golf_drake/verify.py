"""The paper's model verification (Nesbit 2005, section 3.2) as one call.

Each check compares a computed quantity with a closed form or with an
independent implementation and records value, reference, error, tolerance
and the verdict:

* static: arms straight out to the side, held still; the shoulder's alpha
  torque equals the hand calculation g * sum(m d) over upper arm, forearm and
  hand, and the elbow carries nothing (our Newton-Euler and Drake);
* harmonic: one joint in harmonic motion, everything else still, no
  gravity; the moving chain turns rigidly about the fixed joint axis, so
  T = J theta'' with J its moment of inertia about the axis, computed here
  from the segment table (elbow, knee, shoulder alpha; Newton-Euler and Drake);
* three-way: on a trial's splined coordinates, rates and accelerations, our
  Newton-Euler, Drake's inverse dynamics and Pinocchio's RNEA (each built
  from the GolferModel on its own path) agree to round-off.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np

from .anthropometry import Subject
from .errors import ModelError
from .golfer import GRAVITY, GolferModel
from .newton_euler import NewtonEuler, pinocchio_model, splined_state


def drake_plant(golfer: GolferModel):
    """A continuous MultibodyPlant of ``golfer`` (no actuators)."""
    from pydrake.multibody.plant import MultibodyPlant

    from .plant_loading import add_sdf
    plant = MultibodyPlant(0.0)
    add_sdf(plant, ET.tostring(golfer.to_sdf(None), encoding="unicode"), is_text=True)
    plant.Finalize()
    return plant


def drake_inverse_dynamics(plant, names, q, qd, qdd, k, gravity=True, forces=None) -> dict:
    """Drake's generalised forces M vdot + C v - tau_g (- external) at frame k, by DOF name."""
    from pydrake.multibody.tree import MultibodyForces
    ctx = plant.CreateDefaultContext()
    if not gravity:
        plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])
    Q, V, A = np.zeros(plant.num_positions()), np.zeros(plant.num_velocities()), np.zeros(plant.num_velocities())
    for d in names:
        j = plant.GetJointByName(d)
        Q[j.position_start()], V[j.velocity_start()], A[j.velocity_start()] = q[d][k], qd[d][k], qdd[d][k]
    plant.SetPositions(ctx, Q)
    plant.SetVelocities(ctx, V)
    f = MultibodyForces(plant)
    if forces:
        forces(plant, ctx, f)
    tau = plant.CalcInverseDynamics(ctx, A, f) - plant.CalcGravityGeneralizedForces(ctx)
    if not gravity:
        plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, -GRAVITY])
    return {d: float(tau[plant.GetJointByName(d).velocity_start()]) for d in names}


def _row(check, value, reference, tolerance, units):
    err = abs(value - reference)
    return {"check": check, "value": float(value), "reference": float(reference), "error": float(err),
            "tolerance": float(tolerance), "units": units, "passed": bool(err <= tolerance)}


def _moi_about_axis(golfer, bodies, point, axis) -> float:
    J = 0.0
    for name in bodies:
        b = golfer.bodies[name]
        d = b.p_WBcm - point
        J += axis @ (b.R_WB @ b.I_Bcm @ b.R_WB.T) @ axis + b.mass * float(np.cross(axis, d) @ np.cross(axis, d))
    return J


def gravity_hand_calculation(plant, q_vec) -> dict:
    """Joint loads that hold ``plant`` still against gravity at positions
    ``q_vec``, summed directly over the bodies distal to each joint (m g
    lever arms, no recursion): T_k = -u_k . sum (r_cm - o) x m g for a
    revolute DOF about world axis u_k through o, -e_k . sum m g for a
    prismatic DOF along e_k. By joint name."""
    from pydrake.multibody.tree import PrismaticJoint, RevoluteJoint
    ctx = plant.CreateDefaultContext()
    plant.SetPositions(ctx, q_vec)
    g = plant.gravity_field().gravity_vector()
    out = {}
    for ji in plant.GetJointIndices():
        j = plant.get_joint(ji)
        if not isinstance(j, (RevoluteJoint, PrismaticJoint)):
            continue
        distal = [plant.get_body(b) for b in plant.GetBodiesKinematicallyAffectedBy([ji])]
        X_WF = j.frame_on_parent().CalcPoseInWorld(ctx)
        if isinstance(j, RevoluteJoint):
            u = X_WF.rotation().multiply(j.revolute_axis())
            o = j.frame_on_child().CalcPoseInWorld(ctx).translation()
            m = sum(np.cross(b.EvalPoseInWorld(ctx).multiply(b.default_com()) - o, b.default_mass() * g)
                    for b in distal)
            out[j.name()] = -float(u @ m)
        else:
            e = X_WF.rotation().multiply(j.translation_axis())
            out[j.name()] = -float(e @ (sum(b.default_mass() for b in distal) * g))
    return out


STATIC_POSES = {  # name -> coordinates away from the anatomical pose (rad)
    "standing": {},
    "arms out to the side": {"shoulder_l_alpha": -math.pi / 2, "shoulder_r_alpha": math.pi / 2},
    "arms forward": {"shoulder_l_beta": -math.pi / 2, "shoulder_r_beta": -math.pi / 2},
}


def static_pose_checks(golfer: GolferModel, plant=None, trial=None) -> list:
    """Every DOF's static torque (Newton-Euler and Drake) against the direct
    gravity hand calculation, in the standing, arms-out and arms-forward
    poses and, given a trial, at its address."""
    plant = plant or drake_plant(golfer)
    names = golfer.dof_names()
    poses = {k: dict(v) for k, v in STATIC_POSES.items()}
    if trial is not None:
        k_adr = int(np.argmin(np.abs(trial.time - trial.events["address"])))
        poses[f"golf address ({trial.name})"] = {d: float(trial.q[d].to_numpy()[k_adr]) for d in names}
    rows = []
    for pose, values in poses.items():
        q = {d: np.array([values.get(d, 0.0)]) for d in names}
        zero = {d: np.zeros(1) for d in names}
        q_vec = np.zeros(plant.num_positions())
        for d in names:
            q_vec[plant.GetJointByName(d).position_start()] = q[d][0]
        hand = gravity_hand_calculation(plant, q_vec)
        ne = NewtonEuler(golfer).solve(q, zero, zero).tau
        dr = drake_inverse_dynamics(plant, names, q, zero, zero, 0)
        scale = max(abs(v) for v in hand.values())
        for label, tau in (("Newton-Euler", ne), ("Drake", dr)):
            errs = {d: abs(float(np.ravel(tau[d])[0]) - hand[d]) for d in names}
            worst = max(errs, key=errs.get)
            rows.append(_row(f"static {pose}: every DOF against the gravity hand calculation ({label}; worst "
                             f"{worst}, largest abs(T) {scale:.1f})", float(np.ravel(tau[worst])[0]), hand[worst],
                             1e-9 * scale, "N m"))
    return rows


def static_checks(golfer: GolferModel, plant=None) -> list:
    plant = plant or drake_plant(golfer)
    names = golfer.dof_names()
    zero = {d: np.zeros(1) for d in names}
    q = dict(zero)
    q["shoulder_l_alpha"], q["shoulder_r_alpha"] = np.array([-math.pi / 2]), np.array([math.pi / 2])
    ne = NewtonEuler(golfer).solve(q, zero, zero).tau
    dr = drake_inverse_dynamics(plant, names, q, zero, zero, 0)
    rows = []
    for side in "lr":
        sj = golfer.bodies[f"upper_arm_{side}"].p_WB
        hand_calc = GRAVITY * sum(golfer.bodies[f"{s}_{side}"].mass
                                  * float(np.linalg.norm((golfer.bodies[f"{s}_{side}"].p_WBcm - sj)[[0, 2]]))
                                  for s in ("upper_arm", "forearm", "hand"))
        for label, tau in (("Newton-Euler", ne), ("Drake", dr)):
            t = float(np.ravel(tau[f"shoulder_{side}_alpha"])[0])
            rows.append(_row(f"static arms out: abs(T shoulder_{side}_alpha) ({label}) = g sum(m d)", abs(t), hand_calc,
                             1e-9 * hand_calc, "N m"))
            rows.append(_row(f"static arms out: T elbow_{side}_beta ({label}) = 0",
                             float(np.ravel(tau[f"elbow_{side}_beta"])[0]), 0.0, 1e-9, "N m"))
    return rows


HARMONIC = {  # joint DOF -> (bodies that move with it, the joint's axis as a column of which body's R_WB)
    "elbow_l_beta": (("forearm_l", "hand_l"), "upper_arm_l", 1),
    "knee_r_beta": (("shank_r", "foot_r"), "thigh_r", 1),
    "shoulder_l_alpha": (("upper_arm_l", "forearm_l", "hand_l"), "thorax", 0),
    # The thorax (with the neck, head and arms) about the lumbar gamma axis: the pelvis's z.
    "lumbar_gamma": (("lumbar", "thorax", "neck", "head", "upper_arm_l", "forearm_l", "hand_l", "upper_arm_r",
                      "forearm_r", "hand_r"), "pelvis", 2),
}


def harmonic_checks(golfer: GolferModel, plant=None, amplitude=0.8, frequency_hz=1.5) -> list:
    plant = plant or drake_plant(golfer)
    names = golfer.dof_names()
    t = np.linspace(0.0, 1.0 / frequency_hz, 7)[1:]
    w = 2 * math.pi * frequency_hz
    rows = []
    for dof, (moving, axis_body, col) in HARMONIC.items():
        zero = {d: np.zeros_like(t) for d in names}
        q, qd, qdd = dict(zero), dict(zero), dict(zero)
        q[dof], qd[dof], qdd[dof] = (amplitude * np.sin(w * t), amplitude * w * np.cos(w * t),
                                     -amplitude * w * w * np.sin(w * t))
        axis = golfer.bodies[axis_body].R_WB[:, col]
        J = _moi_about_axis(golfer, moving, golfer.bodies[moving[0]].p_WB, axis)
        expected = J * qdd[dof]
        ne = NewtonEuler(golfer, gravity=0.0).solve(q, qd, qdd).tau[dof]
        dr = np.array([drake_inverse_dynamics(plant, names, q, qd, qdd, k, gravity=False)[dof] for k in range(len(t))])
        scale = float(np.max(np.abs(expected)))
        for label, tau in (("Newton-Euler", ne), ("Drake", dr)):
            k = int(np.argmax(np.abs(tau - expected)))
            rows.append(_row(f"harmonic {dof}: T = J theta'' ({label}; J = {J:.5f} kg m^2)", float(tau[k]),
                             float(expected[k]), 1e-9 * scale, "N m"))
    return rows


def three_way_checks(golfer: GolferModel, trial, plant=None) -> list:
    """Newton-Euler, Drake and Pinocchio on every sample of ``trial``'s cubic splines."""
    import pinocchio as pin
    plant = plant or drake_plant(golfer)
    names = golfer.dof_names()
    t = trial.time
    q, qd, qdd = splined_state(trial, names)
    Q, Qd, Qdd = (np.column_stack([x[d] for d in names]) for x in (q, qd, qdd))
    ne = NewtonEuler(golfer).solve(q, qd, qdd).tau
    model, _ = pinocchio_model(golfer)
    data = model.createData()
    iq = [model.joints[model.getJointId(d)].idx_q for d in names]
    worst_d = worst_p = scale = 0.0
    for k in range(len(t)):
        dr = drake_inverse_dynamics(plant, names, q, qd, qdd, k)
        x, v, a = (np.zeros(model.nq) for _ in range(3))
        x[iq], v[iq], a[iq] = Q[k], Qd[k], Qdd[k]
        tp = pin.rnea(model, data, x, v, a)
        for i, d in enumerate(names):
            scale = max(scale, abs(dr[d]))
            worst_d = max(worst_d, abs(ne[d][k] - dr[d]))
            worst_p = max(worst_p, abs(ne[d][k] - tp[iq[i]]))
    tol = 1e-9 * scale
    return [_row(f"trial {trial.name!r}, {len(t)} samples: max abs(Newton-Euler - Drake) (largest abs(T) {scale:.0f})",
                 worst_d, 0.0, tol, "N m"),
            _row(f"trial {trial.name!r}, {len(t)} samples: max abs(Newton-Euler - Pinocchio)", worst_p, 0.0, tol, "N m")]


def run_verification(trial=None, subject: Subject | None = None, club=None, swing: bool = True) -> list:
    """Every check, for ``subject`` (default: ``trial``'s subject); the
    three-way comparison and the address pose use ``trial`` when one is
    given, and with ``swing`` the swing diagram checks run on its downswing
    (with ``club``, default the trial's, and the trial's own subject)."""
    if trial is not None and subject is None:
        subject = trial.to_subject()
    golfer = GolferModel.build(subject or Subject())
    plant = drake_plant(golfer)
    rows = static_checks(golfer, plant) + static_pose_checks(golfer, plant, trial) + harmonic_checks(golfer, plant)
    if trial is not None:
        trial.validate(dof_names=golfer.dof_names())
        rows += three_way_checks(golfer, trial, plant)
        if swing:
            rows += swing_checks(trial, club)
    return rows


def verification_markdown(rows: list) -> str:
    n_ok = sum(r["passed"] for r in rows)
    out = [f"# Model verification (Nesbit 2005, section 3.2): {n_ok} of {len(rows)} checks pass", "",
           "| check | value | reference | error | tolerance | units | |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['check']} | {r['value']:.10g} | {r['reference']:.10g} | {r['error']:.3g} | "
                   f"{r['tolerance']:.3g} | {r['units']} | {'pass' if r['passed'] else 'FAIL'} |")
    return "\n".join(out) + "\n"


def swing_checks(trial, club=None) -> list:
    """The swing diagram on ``trial``'s downswing (top to just before the
    head reaches the ball): kinematic verification (tracking, paper section
    3.1), the energy balance, the vertical ground reaction against
    m (g + a_com,z), both feet loaded, eq. 19's work against the integral
    of T dtheta/dt, and our Newton-Euler on the simulated golfer (with the
    ground's and the club's wrenches as the plant applied them) against the
    diagram's driving torques. Uses the trial's own subject."""
    from pydrake.systems.analysis import Simulator
    from .diagram import build_swing_diagram, initial_context
    from .systems.energy_audit import energy_balance
    from .diagram import DiagramConfig
    sd = build_swing_diagram(trial, club=club, config=DiagramConfig(log_period=DiagramConfig().time_step))
    t0, t1 = trial.events["top"], trial.events["impact"] - 0.008
    sim = Simulator(sd.diagram, initial_context(sd, t0))
    sim.AdvanceTo(t1)
    c = sim.get_context()

    def log(name):
        L = sd.loggers[name].FindLog(c)
        return L.sample_times(), L.data()

    def at(name, t):
        ts, d = log(name)
        return d[:, int(np.argmin(np.abs(ts - t)))]

    ta, tb = t0 + 0.01, t1 - 0.001
    club_name = club if isinstance(club, str) else (club.name if club is not None else trial.club)
    rows = []
    b = energy_balance(at("audit.work", ta), at("audit.work", tb), at("audit.energy", ta), at("audit.energy", tb))
    rows.append(_row(f"swing ({club_name}): downswing energy balance residual / Delta KE (Delta KE "
                     f"{b['delta_kinetic_J']:.1f} J)", abs(b["residual_rel_delta_kinetic"]), 0.0, 0.01, "1"))
    tv, (grf, model) = log("audit.vertical_balance")
    m = (tv > ta) & (tv < tb)
    rows.append(_row(f"swing ({club_name}): worst step of sum GRF_z / m (g + a_com,z) - 1",
                     float(np.max(np.abs(grf[m] / model[m] - 1.0))), 0.0, 0.02, "1"))
    for side in ("lead", "trail"):
        ts, F = log(f"grf.{side}")
        mm = (ts > ta) & (ts < tb)
        rows.append(_row(f"swing ({club_name}): {side} foot loaded (smallest vertical force > 0)",
                         float(F[2, mm].min()), 0.0, float("inf"), "N")
                    | {"passed": bool(F[2, mm].min() > 0.0)})
    ts, x = log("state")
    plant, gi = sd.plant, sd.golfer
    sel = plant.GetPositionsFromArray(gi, np.arange(plant.num_positions(), dtype=float)).astype(int)
    names = {v: k for k, v in sd.dof_index.items()}
    mm = (ts > ta) & (ts < tb)
    err = x[sel][:, mm] - np.array([sd.q_spline.value(t).ravel() for t in ts[mm]]).T
    rms = {names[int(s)]: float(np.degrees(np.sqrt(np.mean(err[i] ** 2)))) for i, s in enumerate(sel)
           if not names[int(s)].startswith("pelvis_t")}
    worst = max(rms, key=rms.get)
    rows.append(_row(f"swing ({club_name}): kinematic verification, worst RMS tracking error ({worst})",
                     rms[worst], 0.0, 0.1, "deg"))
    # Rates and accelerations (paper section 3.1): the simulated against the splines', RMS over peak.
    nq = plant.num_positions()
    h = sd.config.time_step
    iv = np.array([nq + plant.GetJointByName(names[int(s_)], gi).velocity_start() for s_ in sel])
    v_des = np.array([sd.q_spline.derivative(1).value(t).ravel() for t in ts[mm]]).T
    idx = np.nonzero(mm)[0]
    a_sim = (x[iv][:, idx] - x[iv][:, idx - 1]) / h  # the step that ended at each sample (its mid-time)
    a_des_mid = np.array([sd.q_spline.derivative(2).value(t - 0.5 * h).ravel() for t in ts[mm]]).T
    for label, sim_, des, unit in (("rates", x[iv][:, mm], v_des, "deg/s"), ("accelerations", a_sim, a_des_mid, "deg/s^2")):
        ang = [i for i, s_ in enumerate(sel) if names[int(s_)].rsplit("_", 1)[0] in MAJOR_JOINTS]
        rel = {names[int(sel[i])]: float(np.sqrt(np.mean((sim_[i] - des[i]) ** 2)) / max(np.max(np.abs(des[i])), 1e-9))
               for i in ang}
        w_ = max(rel, key=rel.get)
        rows.append(_row(f"swing ({club_name}): kinematic verification, worst RMS error of the major joints' {label} "
                         f"over their peak ({w_})", rel[w_], 0.0, 0.01 if label == "rates" else 0.05, "1"))

    # Eq. 19 (sum of T d theta per step) against the trapezoid of T dtheta/dt at 1 kHz.
    tw, W = log("work")
    tp, P = log("power")
    k0, k1 = int(np.argmin(np.abs(tw - ta))), int(np.argmin(np.abs(tw - tb)))
    w19 = W[:, k1] - W[:, k0]
    j0, j1 = int(np.argmin(np.abs(tp - ta))), int(np.argmin(np.abs(tp - tb)))
    wint = np.trapezoid(P[:, j0:j1 + 1], tp[j0:j1 + 1], axis=1)
    scale = float(np.max(np.abs(w19)))
    i = int(np.argmax(np.abs(w19 - wint)))
    rows.append(_row(f"swing ({club_name}): eq. 19 work against the integral of T dtheta/dt, worst DOF "
                     f"({sd.joint_power.dof_names[i]}; largest downswing work {scale:.1f} J)",
                     float(w19[i]), float(wint[i]), 0.01 * scale, "J"))
    # Our Newton-Euler on the simulated golfer, with the ground's and the club's wrenches, against the
    # diagram's driving torques (the paper's analysis run on the simulation).
    res, _ = compare_inverse_dynamics(sd, sim, trial, t0 + 0.02, t1)
    major = {d: v for d, v in res.items() if d.rsplit("_", 1)[0] in MAJOR_JOINTS}
    worst = max(major, key=lambda d: major[d][0] / major[d][1])
    rows.append(_row(f"swing ({club_name}): Newton-Euler on the simulated golfer against the diagram's torques, "
                     f"worst RMS / peak of the major joints ({worst}, peak {major[worst][1]:.1f} N m)",
                     major[worst][0] / major[worst][1], 0.0, 0.02, "1"))
    weight = GolferModel.build(trial.to_subject()).total_mass * GRAVITY
    free = max((res[f"pelvis_t{c_}"][0] for c_ in "xyz"))
    rows.append(_row(f"swing ({club_name}): Newton-Euler's residual force on the unactuated pelvis translation "
                     f"(RMS, worst axis) / body weight", free / weight, 0.0, 0.01, "1"))
    return rows


MAJOR_JOINTS = ("lumbar", "thoracic", "shoulder_l", "wrist_l", "wrist_r")


def compare_inverse_dynamics(sd, sim, trial, t_from: float, t_to: float):
    """Our Newton-Euler on the simulated golfer against the swing diagram's
    driving torques, step by step, on a run whose loggers log every plant
    step (``DiagramConfig(log_period=time_step)``).

    For the step from t_{k-1} to t_k the inverse dynamics takes the state at
    t_{k-1}, the discrete plant's acceleration (v_k - v_{k-1}) / h, and as
    external wrenches the ground's on each foot and the club's on each hand
    as the plant applied them over that step (the lead hand's connection
    reaction reported at t_k; the explicit trail bushing's force from the
    state at t_{k-1}). Returns ({DOF: [RMS difference, peak |simulated
    torque|]}, (first, last) step time); the unactuated pelvis translations
    compare against zero."""
    c = sim.get_context()
    h = sd.config.time_step

    def log(name):
        L = sd.loggers[name].FindLog(c)
        return L.sample_times(), L.data()

    ts, X = log("state")
    plant, gi = sd.plant, sd.golfer
    nq = plant.num_positions()
    golfer = GolferModel.build(trial.to_subject())
    names = golfer.dof_names()
    k = np.nonzero((ts > t_from) & (ts <= t_to))[0]
    k = k[k >= 1]
    if len(k) == 0 or not np.allclose(ts[k] - ts[k - 1], h, rtol=1e-6):
        raise ModelError("compare_inverse_dynamics needs loggers that log every plant step "
                         "(DiagramConfig(log_period=time_step))")
    q, qd, qdd = {}, {}, {}
    for d in names:
        j = plant.GetJointByName(d, gi)
        q[d] = X[j.position_start(), k - 1]
        qd[d] = X[nq + j.velocity_start(), k - 1]
        qdd[d] = (X[nq + j.velocity_start(), k] - X[nq + j.velocity_start(), k - 1]) / h
    ext = {}
    lead_side = "l" if trial.handedness == "right" else "r"
    feet = {"lead": f"foot_{lead_side}", "trail": f"foot_{'r' if lead_side == 'l' else 'l'}"}
    for side, body in feet.items():
        _, F = log(f"grf.{side}")
        _, M = log(f"grf.{side}_moment")
        ext[body] = (F[:, k].T, np.zeros((len(k), 3)), M[:, k].T)
    _, WL = log("hands.lead_on_hand")
    _, WT = log("hands.trail_on_hand")
    ext["hand_l"] = (WL[0:3, k].T, WL[3:6, k].T, WL[6:9, k].T)
    ext["hand_r"] = (WT[0:3, k - 1].T, WT[3:6, k - 1].T, WT[6:9, k - 1].T)
    tau = NewtonEuler(golfer).solve(q, qd, qdd, external=ext).tau
    _, U = log("actuation")
    act = {plant.get_joint_actuator(a).joint().name(): plant.get_joint_actuator(a).input_start()
           for a in plant.GetJointActuatorIndices(gi)}
    out = {}
    for d in names:
        u = U[act[d], k] if d in act else np.zeros(len(k))
        out[d] = [float(np.sqrt(np.mean((tau[d] - u) ** 2))), float(np.max(np.abs(u)))]
    return out, (float(ts[k[0]]), float(ts[k[-1]]))
