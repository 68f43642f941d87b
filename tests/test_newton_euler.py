"""Our iterative Newton-Euler inverse dynamics against Drake's multibody
engine, Pinocchio (built independently from the same GolferModel), and the
closed forms of the paper's verification (section 3.2)."""

import math

import numpy as np
import pytest

from golf_drake import InputError, Subject
from golf_drake.golfer import GolferModel
from golf_drake.newton_euler import NewtonEuler, pinocchio_model
from golf_drake.verify import drake_inverse_dynamics as _drake_tau
from golf_drake.verify import drake_plant as _drake

N = 1000  # random states per check (the acceptance: 1,000 states of the full model)


def _random_state(golfer, rng):
    names = golfer.dof_names()
    q = {d: rng.uniform(-1.0, 1.0, N) * (0.1 if d.startswith("pelvis_t") else 1.0) for d in names}
    qd = {d: rng.uniform(-5.0, 5.0, N) for d in names}
    qdd = {d: rng.uniform(-50.0, 50.0, N) for d in names}
    return q, qd, qdd


@pytest.mark.parametrize("subject", [Subject(), Subject(sex="female", height=1.62, mass=58.0)],
                         ids=["table1-average", "female"])
def test_newton_euler_equals_drake_and_pinocchio_to_round_off(subject, rng):
    import pinocchio as pin
    golfer = GolferModel.build(subject)
    names = golfer.dof_names()
    q, qd, qdd = _random_state(golfer, rng)
    ne = NewtonEuler(golfer).solve(q, qd, qdd)
    plant = _drake(golfer)
    model, order = pinocchio_model(golfer)
    assert sorted(order) == sorted(names) and model.nq == len(names)
    data = model.createData()
    iq = {n: model.joints[model.getJointId(n)].idx_q for n in order}
    worst_d = worst_p = scale = 0.0
    for k in range(N):
        td = _drake_tau(plant, names, q, qd, qdd, k)
        Q = np.zeros(model.nq)
        V, A = np.zeros(model.nv), np.zeros(model.nv)
        for d in names:
            Q[iq[d]], V[iq[d]], A[iq[d]] = q[d][k], qd[d][k], qdd[d][k]
        tp = pin.rnea(model, data, Q, V, A)
        for d in names:
            scale = max(scale, abs(td[d]))
            worst_d = max(worst_d, abs(ne.tau[d][k] - td[d]))
            worst_p = max(worst_p, abs(ne.tau[d][k] - tp[iq[d]]))
    assert scale > 100.0  # a demanding state: hundreds of N m
    assert worst_d < 1e-9 * scale and worst_p < 1e-9 * scale


def test_external_wrenches_at_the_hands_and_feet_match_drake(rng):
    """Club loads at the hands and ground loads at the feet, as world forces
    at points plus free moments."""
    from pydrake.multibody.math import SpatialForce
    golfer = GolferModel.build(Subject())
    names = golfer.dof_names()
    q, qd, qdd = _random_state(golfer, rng)
    ext = {b: (rng.normal(0, 200, (N, 3)), rng.normal(0, 0.5, (N, 3)), rng.normal(0, 20, (N, 3)))
           for b in ("hand_l", "hand_r", "foot_l", "foot_r")}
    ne = NewtonEuler(golfer).solve(q, qd, qdd, external=ext)
    plant = _drake(golfer)
    for k in range(N):
        def forces(plant, ctx, f, k=k):
            for b, (F, P, M) in ext.items():
                body = plant.GetBodyByName(b)
                X_WB = plant.EvalBodyPoseInWorld(ctx, body)
                # Drake's AddInForce takes the point's offset from Bo expressed in frame E (world).
                body.AddInForce(ctx, P[k] - X_WB.translation(), SpatialForce(M[k], F[k]), plant.world_frame(), f)
        td = _drake_tau(plant, names, q, qd, qdd, k, forces=forces)
        for d in names:
            assert ne.tau[d][k] == pytest.approx(td[d], abs=1e-9 * 1e3)


def test_static_arms_out_to_the_side_gives_the_hand_calculation():
    """Paper section 3.2: arms straight out to the side, held still. The
    shoulder's alpha torque is g * sum(m d) over upper arm, forearm and hand;
    beta and gamma carry nothing, nor does the elbow."""
    golfer = GolferModel.build(Subject())
    names = golfer.dof_names()
    zero = {d: np.zeros(1) for d in names}
    q = dict(zero)
    q["shoulder_l_alpha"] = np.array([-math.pi / 2])
    q["shoulder_r_alpha"] = np.array([math.pi / 2])
    res = NewtonEuler(golfer).solve(q, zero, zero)
    for side in "lr":
        sj = golfer.bodies[f"upper_arm_{side}"].p_WB
        hand_calc = 9.81 * sum(golfer.bodies[f"{s}_{side}"].mass
                               * np.linalg.norm((golfer.bodies[f"{s}_{side}"].p_WBcm - sj)[[0, 2]])
                               for s in ("upper_arm", "forearm", "hand"))
        assert abs(res.tau[f"shoulder_{side}_alpha"][0]) == pytest.approx(hand_calc, rel=1e-12)
        assert abs(res.tau[f"shoulder_{side}_beta"][0]) < 1e-9 and abs(res.tau[f"shoulder_{side}_gamma"][0]) < 1e-9
        assert abs(res.tau[f"elbow_{side}_beta"][0]) < 1e-9


def test_harmonic_elbow_motion_gives_J_times_acceleration():
    """Paper section 3.2: one segment in harmonic motion, all else still and
    no gravity. The forearm and hand turn about the fixed elbow axis, so
    T = J theta'' exactly, J their moment of inertia about that axis."""
    golfer = GolferModel.build(Subject())
    names = golfer.dof_names()
    t = np.linspace(0.0, 1.0, 11)
    A, w = 0.8, 2 * math.pi * 1.5
    zero = {d: np.zeros_like(t) for d in names}
    q, qd, qdd = dict(zero), dict(zero), dict(zero)
    q["elbow_l_beta"], qd["elbow_l_beta"], qdd["elbow_l_beta"] = (A * np.sin(w * t), A * w * np.cos(w * t),
                                                                 -A * w * w * np.sin(w * t))
    res = NewtonEuler(golfer, gravity=0.0).solve(q, qd, qdd)
    e = golfer.bodies["upper_arm_l"].R_WB[:, 1]  # the elbow axis: the upper arm's y axis
    elbow = golfer.bodies["forearm_l"].p_WB
    J = 0.0
    for name in ("forearm_l", "hand_l"):
        b = golfer.bodies[name]
        d = b.p_WBcm - elbow
        J += e @ (b.R_WB @ b.I_Bcm @ b.R_WB.T) @ e + b.mass * float(np.cross(e, d) @ np.cross(e, d))
    assert res.tau["elbow_l_beta"] == pytest.approx(J * qdd["elbow_l_beta"], abs=1e-12)


def _zero_state(golfer, n=4):
    return {d: np.zeros(n) for d in golfer.dof_names()}


@pytest.mark.parametrize("edit, needle", [
    (lambda q, qd, qdd, ext: q.pop("knee_r_beta"), "knee_r_beta"),
    (lambda q, qd, qdd, ext: q.__setitem__("elbow_l_beta", np.zeros(5)), "different frame counts"),
    (lambda q, qd, qdd, ext: qd.__setitem__("wrist_l_alpha", np.array([0.0, np.nan, 0.0, 0.0])), "not finite"),
    (lambda q, qd, qdd, ext: qdd.__setitem__("hip_l_beta", np.zeros((4, 2))), "1-D"),
    (lambda q, qd, qdd, ext: ext.__setitem__("club", (np.zeros(3), np.zeros(3), np.zeros(3))), "unknown body 'club'"),
    (lambda q, qd, qdd, ext: ext.__setitem__("hand_l", (np.zeros((3, 3)), np.zeros(3), np.zeros(3))), "shape"),
    (lambda q, qd, qdd, ext: ext.__setitem__("foot_r", (np.zeros(3), np.full(3, np.nan), np.zeros(3))), "not finite"),
], ids=["missing DOF", "frame counts", "NaN rate", "2-D acceleration", "unknown body", "wrench shape", "NaN point"])
def test_bad_input_raises_a_golf_drake_error_naming_it(edit, needle):
    golfer = GolferModel.build(Subject())
    q, qd, qdd, ext = _zero_state(golfer), _zero_state(golfer), _zero_state(golfer), {}
    edit(q, qd, qdd, ext)
    with pytest.raises(InputError, match=needle):
        NewtonEuler(golfer).solve(q, qd, qdd, external=ext)


def test_verify_command_passes_every_check_and_writes_its_report(tmp_path, capsys):
    import json

    from golf_drake.cli import main
    assert main(["verify", "default", "--out", str(tmp_path)]) == 0
    rows = json.loads((tmp_path / "verify.json").read_text())
    kinds = {r["check"].split(":")[0].split(" ")[0] for r in rows}
    assert {"static", "harmonic", "trial", "swing"} <= kinds and len(rows) >= 30
    assert all(r["passed"] and r["error"] <= r["tolerance"] for r in rows)
    assert (tmp_path / "verify.md").read_text().startswith("# Model verification")


@pytest.mark.slow
def test_verify_passes_with_a_seven_iron(tmp_path, capsys):
    import json
    from golf_drake.cli import main
    assert main(["verify", "default", "--club", "seven_iron", "--out", str(tmp_path)]) == 0
    rows = json.loads((tmp_path / "verify.json").read_text())
    assert any("seven_iron" in r["check"] for r in rows) and all(r["passed"] for r in rows)


def test_verify_passes_for_a_small_female_subject(tmp_path, capsys):
    from golf_drake.cli import main
    assert main(["verify", "default", "--sex", "female", "--height", "1.60", "--mass", "55", "--json", "--no-swing",
                 "--out", str(tmp_path)]) == 0
    import json
    rows = json.loads((tmp_path / "verify.json").read_text())
    assert all(r["passed"] for r in rows)
    # The subject really changed: the arms-out hand calculation scales with her arms.
    arm = [r for r in rows if r["check"].startswith("static arms out: abs(T shoulder_l_alpha) (Newton")][0]
    assert 5.0 < arm["reference"] < 12.0


def test_verify_bad_trial_exits_2(tmp_path, capsys):
    from golf_drake.cli import main
    assert main(["verify", "no_such_trial", "--out", str(tmp_path / "o")]) == 2
    assert "no_such_trial" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
