"""Inverse dynamics of a 500-frame trial: our vectorised Newton-Euler,
Drake's CalcInverseDynamics in a Python loop, and Pinocchio's rnea in a
Python loop, timed in one run (microseconds per frame), with the largest
disagreement between them. Run with ``make bench``."""

from __future__ import annotations

import time

import numpy as np
from golf_drake.golfer import GolferModel
from golf_drake.newton_euler import NewtonEuler, pinocchio_model, splined_state
from golf_drake.trial import Trial
from golf_drake.verify import drake_plant


def main(n_frames: int = 500, repeats: int = 3) -> None:
    import pinocchio as pin
    from pydrake.multibody.tree import MultibodyForces
    tr = Trial.load("default")
    golfer = GolferModel.build(tr.to_subject())
    names = golfer.dof_names()
    t = np.linspace(tr.time[0], tr.time[-1], n_frames)
    q, qd, qdd = splined_state(tr, names, t)
    Q, Qd, Qdd = (np.column_stack([x[d] for d in names]) for x in (q, qd, qdd))

    ne = NewtonEuler(golfer)
    best = {}
    for _ in range(repeats):
        t0 = time.perf_counter()
        res = ne.solve(q, qd, qdd)
        best["ours"] = min(best.get("ours", np.inf), time.perf_counter() - t0)
    ours = np.column_stack([res.tau[d] for d in names])

    plant = drake_plant(golfer)
    ctx = plant.CreateDefaultContext()
    iq = [plant.GetJointByName(d).position_start() for d in names]
    iv = [plant.GetJointByName(d).velocity_start() for d in names]
    f = MultibodyForces(plant)
    drake = np.zeros_like(ours)
    for _ in range(repeats):
        t0 = time.perf_counter()
        for k in range(n_frames):
            x, v, a = np.zeros(plant.num_positions()), np.zeros(plant.num_velocities()), np.zeros(plant.num_velocities())
            x[iq], v[iv], a[iv] = Q[k], Qd[k], Qdd[k]
            plant.SetPositions(ctx, x)
            plant.SetVelocities(ctx, v)
            tau = plant.CalcInverseDynamics(ctx, a, f) - plant.CalcGravityGeneralizedForces(ctx)
            drake[k] = tau[iv]
        best["drake"] = min(best.get("drake", np.inf), time.perf_counter() - t0)

    model, _ = pinocchio_model(golfer)
    data = model.createData()
    ip = [model.joints[model.getJointId(d)].idx_q for d in names]
    pino = np.zeros_like(ours)
    for _ in range(repeats):
        t0 = time.perf_counter()
        for k in range(n_frames):
            x, v, a = np.zeros(model.nq), np.zeros(model.nv), np.zeros(model.nv)
            x[ip], v[ip], a[ip] = Q[k], Qd[k], Qdd[k]
            pino[k] = pin.rnea(model, data, x, v, a)[ip]
        best["pinocchio"] = min(best.get("pinocchio", np.inf), time.perf_counter() - t0)

    us = {k: 1e6 * v / n_frames for k, v in best.items()}
    print(f"inverse dynamics, {n_frames} frames, {len(names)} DOFs (best of {repeats}):")
    print(f"  ours (vectorised numpy Newton-Euler): {us['ours']:8.2f} us/frame")
    print(f"  Drake CalcInverseDynamics, Python loop: {us['drake']:8.2f} us/frame")
    print(f"  Pinocchio rnea, Python loop:           {us['pinocchio']:8.2f} us/frame")
    print(f"  ours / Pinocchio: {us['ours'] / us['pinocchio']:.2f}; largest |T| {np.abs(drake).max():.0f} N m; "
          f"max |ours - Drake| {np.abs(ours - drake).max():.2e}, max |ours - Pinocchio| {np.abs(ours - pino).max():.2e} N m")


def scaling(sizes=(50, 500, 5000)) -> None:
    """Our call's cost against the number of frames: a fixed Python cost
    per call plus a per-frame cost (the part that vectorising buys)."""
    tr = Trial.load("default")
    golfer = GolferModel.build(tr.to_subject())
    names = golfer.dof_names()
    ne = NewtonEuler(golfer)
    rows = []
    for n in sizes:
        q, qd, qdd = splined_state(tr, names, np.linspace(tr.time[0], tr.time[-1], n))
        best = np.inf
        for _ in range(5):
            t0 = time.perf_counter()
            ne.solve(q, qd, qdd)
            best = min(best, time.perf_counter() - t0)
        rows.append((n, best))
    print("ours against frame count: " + ", ".join(f"{n} frames {1e3 * b:.2f} ms ({1e6 * b / n:.1f} us/frame)"
                                                   for n, b in rows))
    (n0, b0), (n1, b1) = rows[0], rows[-1]
    per = (b1 - b0) / (n1 - n0)
    print(f"  fixed cost per call about {1e3 * (b0 - per * n0):.1f} ms, marginal cost {1e6 * per:.1f} us/frame")


if __name__ == "__main__":
    main()
    scaling()
