"""The paper's analytic pipeline: momentum identities and its agreement
with the full swing diagram where the modelling is the same."""

import numpy as np
import pytest

from golf_drake.analytic import analytic_pipeline
from golf_drake.club import ClubModel, ClubSpec
from golf_drake.golfer import GRAVITY, GolferModel
from golf_drake.trial import Trial


@pytest.fixture(scope="module")
def run():
    tr = Trial.load("default")
    t = np.linspace(tr.events["top"], tr.events["impact"], 60)
    return tr, t, analytic_pipeline(tr, time=t)


def test_required_ground_reaction_is_the_whole_body_momentum_rate(run):
    """With no ground model the pelvis carries the ground reaction, which
    must equal d/dt of golfer-plus-club linear momentum minus their weight.
    The golfer's part comes from Drake (J_com v' + bias), independently of
    our recursion; the club's from its mass and the pipeline's own force."""
    from scipy.interpolate import CubicSpline
    from golf_drake.verify import drake_plant
    tr, t, res = run
    golfer = GolferModel.build(tr.to_subject())
    names = golfer.dof_names()
    plant = drake_plant(golfer)
    ctx = plant.CreateDefaultContext()
    sp = CubicSpline(tr.time, tr.q[names].to_numpy(), axis=0)
    iq = [plant.GetJointByName(d).position_start() for d in names]
    iv = [plant.GetJointByName(d).velocity_start() for d in names]
    m_g = golfer.total_mass
    m_c = ClubModel.build(ClubSpec.load(tr.club)).totals()["mass"]
    g = np.array([0.0, 0.0, -GRAVITY])
    for k, tk in enumerate(t):
        x, v, a = np.zeros(plant.num_positions()), np.zeros(plant.num_velocities()), np.zeros(plant.num_velocities())
        x[iq], v[iv], a[iv] = sp(tk), sp(tk, 1), sp(tk, 2)
        plant.SetPositions(ctx, x)
        plant.SetVelocities(ctx, v)
        from pydrake.multibody.tree import JacobianWrtVariable
        J = plant.CalcJacobianCenterOfMassTranslationalVelocity(ctx, JacobianWrtVariable.kV, plant.world_frame(),
                                                                plant.world_frame())
        a_com = J @ a + plant.CalcBiasCenterOfMassTranslationalAcceleration(ctx, JacobianWrtVariable.kV,
                                                                           plant.world_frame(), plant.world_frame())
        # Club: the hands' force on it is m_c (a_club,cm - g); the ground supplies golfer's and club's needs.
        expected = m_g * (a_com - g) + res.club_force[k]
        assert res.required_grf[k] == pytest.approx(expected, abs=1e-7 * np.abs(expected).max())
    assert m_c > 0.3  # the club really is in the balance: 312 g of driver


def test_measured_ground_wrenches_leave_no_residual_when_they_are_the_requirement(run):
    """Feeding the pipeline's own required ground force back as a 'force
    plate' on one foot leaves no residual force at the pelvis (the force
    balance does not depend on where the force acts)."""
    tr, t, res = run
    F = res.required_grf
    P = np.zeros_like(F)
    res2 = analytic_pipeline(tr, time=t, ground={"foot_l": (F, P, np.zeros_like(F))})
    assert np.abs(res2.required_grf).max() < 1e-9 * np.abs(F).max()


def test_lead_share_moves_load_between_the_arms_not_the_total(run):
    tr, t, res = run
    lead_only = analytic_pipeline(tr, time=t, lead_share=1.0)
    assert lead_only.required_grf == pytest.approx(res.required_grf, abs=1e-9 * np.abs(res.required_grf).max())
    # With the lead hand carrying everything the trail elbow carries no club load: its torque is
    # its own arm's dynamics alone, different from the equal split's.
    assert np.abs(lead_only.tau["elbow_r_beta"] - res.tau["elbow_r_beta"]).max() > 1.0


def test_bad_lead_share_is_a_golf_drake_error():
    from golf_drake import GolfDrakeError
    with pytest.raises(GolfDrakeError, match="lead_share"):
        analytic_pipeline(Trial.load("default"), lead_share=1.5)
