"""The default swing in the swing diagram: wall time, real-time factor and
what the simulation makes of the trial, address to impact.

Prints the time step and DOF count, wall time and real-time factor, the
worst RMS tracking errors, the drift of the free pelvis translation from
the trial, peak joint torques and downswing joint work. This is the first
part of the issue "swing diagram"; see the README for what is not done yet.
Run with ``make bench``.
"""

from __future__ import annotations

import time

import numpy as np

from golf_drake.diagram import DiagramConfig, build_swing_diagram, initial_context
from golf_drake.trial import Trial


def main(time_step: float = 2.5e-4) -> None:
    from pydrake.systems.analysis import Simulator
    tr = Trial.load("default")
    t0 = time.perf_counter()
    sd = build_swing_diagram(tr, config=DiagramConfig(time_step=time_step))
    ctx = initial_context(sd)
    sim = Simulator(sd.diagram, ctx)
    t_build = time.perf_counter() - t0
    t1 = time.perf_counter()
    sim.AdvanceTo(tr.events["impact"])
    wall = time.perf_counter() - t1
    sim_impact = sim.get_context().get_time()
    plant, gi = sd.plant, sd.golfer
    log = sd.loggers["state"].FindLog(sim.get_context())
    ts, x = log.sample_times(), log.data()
    sel = plant.GetPositionsFromArray(gi, np.arange(plant.num_positions(), dtype=float)).astype(int)
    names = {v: k for k, v in sd.dof_index.items()}
    err = x[sel, :] - np.array([sd.q_spline.value(t).ravel() for t in ts]).T
    rms = {names[int(s)]: float(np.sqrt(np.mean(err[i] ** 2))) for i, s in enumerate(sel)}
    ang = {k: v for k, v in rms.items() if not k.startswith("pelvis_t")}
    drift = {k: float(np.abs(err[i]).max()) for i, s in enumerate(sel) for k in [names[int(s)]] if k.startswith("pelvis_t")}
    sim_t = ts[-1] - ts[0]
    print(f"time step {time_step * 1e3:g} ms, {plant.num_positions()} positions, {plant.num_velocities()} velocities;"
          f" build {t_build:.2f} s; address to impact {sim_t:.3f} s simulated in {wall:.2f} s wall"
          f" (real-time factor {sim_t / wall:.3f})")
    worst = sorted(ang.items(), key=lambda kv: -kv[1])[:6]
    print("worst RMS tracking, deg:", ", ".join(f"{k} {np.degrees(v):.3f}" for k, v in worst))
    print("free pelvis translation, max drift from the trial, mm:", ", ".join(f"{k} {1e3 * v:.1f}" for k, v in drift.items()))
    W = sd.loggers["work"].FindLog(sim.get_context())
    T = sd.loggers["torque"].FindLog(sim.get_context())
    k_top = int(np.argmin(np.abs(W.sample_times() - tr.events["top"])))
    dw = W.data()[:, -1] - W.data()[:, k_top]
    dof = sd.joint_power.dof_names
    order = np.argsort(-np.abs(dw))[:6]
    print("downswing joint work, J:", ", ".join(f"{dof[i]} {dw[i]:.1f}" for i in order), f"(sum {dw.sum():.1f})")
    pk = np.abs(T.data()).max(axis=1)
    order = np.argsort(-pk)[:6]
    print("peak |torque|, N m:", ", ".join(f"{dof[i]} {pk[i]:.0f}" for i in order))
    # Through the ball: eq. 16 impact.
    sim.AdvanceTo(sim_impact + 0.006)
    if "impact" in sd.loggers:
        from golf_drake.diagram import BALL_MASS  # noqa: F401
        L = sd.loggers["impact"].FindLog(sim.get_context())
        F, X = L.data()[0], L.data()[1]
        pc = plant.GetMyContextFromRoot(sim.get_context())
        v = plant.EvalBodySpatialVelocityInWorld(pc, plant.GetBodyByName("ball", sd.club)).translational()
        on = F > 0
        head = tr.extra["diagnostics"]["head_speed_impact"]
        # Club kinematics at first ball contact (flexible club), against Table 2 (Nesbit 2005).
        t_c = L.sample_times()[on][0]

        def at(name, t_):
            Lk = sd.loggers[name].FindLog(sim.get_context())
            return Lk.data()[:, max(np.searchsorted(Lk.sample_times(), t_) - 1, 0)]

        def peak(name, row=0):
            Lk = sd.loggers[name].FindLog(sim.get_context())
            m = (Lk.sample_times() >= tr.events["top"]) & (Lk.sample_times() < t_c)
            return np.abs(Lk.data()[row, m]).max()

        print(f"at first contact (t = {t_c:.4f} s): head speed {at('club.head_speed', t_c)[0]:.2f} m/s (Table 2: 46.25,"
              f" 43-50), grip speed {at('club.grip_speed', t_c)[0]:.2f} m/s (7.75, 7.1-8.0), alpha velocity "
              f"{np.degrees(at('club.angular_velocity', t_c)[0]):.0f} deg/s (1,737, 1,600-1,900), shaft deflection "
              f"{at('club.shaft_deflection', t_c)[0]:.3f} m (0.061)")
        Lf = sd.loggers["hands.lead_force"].FindLog(sim.get_context())
        Rf = sd.loggers["hands.trail_force"].FindLog(sim.get_context())
        mh = (Lf.sample_times() >= tr.events["top"]) & (Lf.sample_times() < t_c)
        fl = np.linalg.norm(Lf.data()[:, mh], axis=0)
        fr = np.linalg.norm(Rf.data()[:, mh], axis=0)
        ftot = np.linalg.norm(Lf.data()[:, mh] + Rf.data()[:, mh], axis=0)
        print(f"hands, downswing: mean |F| lead {fl.mean():.1f} N, trail {fr.mean():.1f} N (lead share "
              f"{fl.mean() / (fl.mean() + fr.mean()):.3f}); peak grip force {ftot.max():.0f} N (Table 2: 395, 300-490)")
        print(f"downswing maxima: head speed {peak('club.head_speed'):.2f} m/s (46.37), grip acceleration "
              f"{peak('club.grip_acceleration'):.0f} m/s^2 (170, 150-201), alpha acceleration "
              f"{np.degrees(peak('club.angular_acceleration')):.0f} deg/s^2 (10,312, 8,000-13,000), shaft deflection "
              f"{peak('club.shaft_deflection'):.3f} m (0.109, 0.085-0.14)")
        print(f"impact: peak force {F.max():.0f} N, compression {1e3 * X.max():.1f} mm, contact "
              f"{1e3 * on.sum() * time_step:.2f} ms from t = {L.sample_times()[on][0]:.4f} s; ball speed "
              f"{np.linalg.norm(v):.2f} m/s, launch {np.degrees(np.arcsin(v[2] / np.linalg.norm(v))):.1f} deg; "
              f"smash factor {np.linalg.norm(v) / at('club.head_speed', t_c)[0]:.3f} (trial's rigid-club head speed {head:.2f} m/s)")


def convergence(steps=(5e-4, 2.5e-4, 1.25e-4)) -> None:
    """Halve the step twice: head speed at first ball contact, peak grip force
    and peak shaft deflection in the downswing (to first contact)."""
    from pydrake.systems.analysis import Simulator
    tr = Trial.load("default")
    rows = []
    for h in steps:
        sd = build_swing_diagram(tr, config=DiagramConfig(time_step=h))
        sim = Simulator(sd.diagram, initial_context(sd))
        t0 = time.perf_counter()
        sim.AdvanceTo(tr.events["impact"] + 0.006)
        wall = time.perf_counter() - t0
        L = sd.loggers["impact"].FindLog(sim.get_context())
        on = L.data()[0] > 0
        t_c = L.sample_times()[on][0] if on.any() else tr.events["impact"]

        def series(name):
            Lk = sd.loggers[name].FindLog(sim.get_context())
            return Lk.sample_times(), Lk.data()

        tH, H = series("club.head_speed")
        k = max(int(np.searchsorted(tH, t_c)) - 1, 0)
        tF, Fl = series("hands.club_force")
        tD, D = series("club.shaft_deflection")
        m = (tF >= tr.events["top"]) & (tF < t_c)
        # Energy audit over the downswing (top + 10 ms to 1 ms before contact).
        from golf_drake.systems.energy_audit import energy_balance
        tW, W = series("audit.work")
        tE, E = series("audit.energy")
        ka, kb = (int(np.argmin(np.abs(tW - x))) for x in (tr.events["top"] + 0.01, t_c - 0.001))
        resid = energy_balance(W[:, ka], W[:, kb], E[:, ka], E[:, kb])["residual_J"]
        pc = sd.plant.GetMyContextFromRoot(sim.get_context())
        v_ball = np.linalg.norm(sd.plant.EvalBodySpatialVelocityInWorld(
            pc, sd.plant.GetBodyByName("ball", sd.club)).translational())
        rows.append((h, t_c, H[0, k], np.linalg.norm(Fl[:, m], axis=0).max(), D[0, m].max(), wall, resid, v_ball))
    print("\nstep convergence (address to first ball contact)")
    print(f"{'step (ms)':>9s} {'contact (s)':>11s} {'head speed (m/s)':>16s} {'peak grip force (N)':>19s} "
          f"{'peak deflection (m)':>19s} {'wall (s)':>8s} {'energy resid (J)':>16s} {'ball (m/s)':>10s}")
    for i, (h, tc, v, f, d, w, r, vb) in enumerate(rows):
        ch = "" if i == 0 else (f"   changes vs previous: {100 * (v / rows[i - 1][2] - 1):+.2f} %, "
                                f"{100 * (f / rows[i - 1][3] - 1):+.2f} %, {100 * (d / rows[i - 1][4] - 1):+.2f} %")
        print(f"{1e3 * h:9.3f} {tc:11.4f} {v:16.3f} {f:19.1f} {d:19.4f} {w:8.1f} {r:16.3f} {vb:10.2f}{ch}")


if __name__ == "__main__":
    main()
    convergence()
