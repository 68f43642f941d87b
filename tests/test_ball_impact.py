"""BallImpact (eq. 16) against the closed forms of a power-law spring."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from golf_drake.systems.ball_impact import IMPACT_E, IMPACT_K, BallImpact

M_BALL, R_BALL = 0.0459, 0.02135  # kg, m (Rules of Golf limits: 45.93 g, 42.67 mm)


def drop(v0, zeta, h=1e-6, T=4e-3):
    """A ball at v0 (m/s) onto a face welded to the world; returns the
    rebound speed, the peak force and the contact time."""
    from pydrake.math import RigidTransform
    from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
    from pydrake.multibody.tree import SpatialInertia, UnitInertia
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import VectorLogSink
    b = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=h, discrete_contact_approximation="sap"), b)
    head = plant.AddRigidBody("head", SpatialInertia(0.2, np.zeros(3), UnitInertia.SolidSphere(0.05)))
    plant.WeldFrames(plant.world_frame(), head.body_frame(), RigidTransform())
    ball = plant.AddRigidBody("ball", SpatialInertia(M_BALL, np.zeros(3), UnitInertia.SolidSphere(R_BALL)))
    plant.mutable_gravity_field().set_gravity_vector([0, 0, 0])
    plant.Finalize()
    dut = b.AddSystem(BallImpact(plant, head, ball, face_center=[0, 0, 0], face_normal=[1, 0, 0],
                                 ball_radius=R_BALL, ball_mass=M_BALL, damping_ratio=zeta))
    b.Connect(plant.get_state_output_port(), dut.GetInputPort("state"))
    b.Connect(dut.get_output_port(0), plant.get_applied_spatial_force_input_port())
    log = b.AddSystem(VectorLogSink(3, publish_period=h))
    b.Connect(dut.get_output_port(1), log.get_input_port())
    d = b.Build()
    ctx = d.CreateDefaultContext()
    pc = plant.GetMyMutableContextFromRoot(ctx)
    plant.SetFreeBodyPose(pc, ball, RigidTransform([R_BALL + 1e-4, 0, 0]))
    from pydrake.multibody.math import SpatialVelocity
    plant.SetFreeBodySpatialVelocity(pc, ball, SpatialVelocity(np.zeros(3), [-v0, 0, 0]))
    sim = Simulator(d, ctx)
    sim.AdvanceTo(T)
    v_out = plant.EvalBodySpatialVelocityInWorld(pc, ball).translational()[0]
    data = log.FindLog(sim.get_context()).data()
    F = data[0]
    return v_out, F.max(), np.count_nonzero(F > 0) * h


def closed_form(v0):
    K, e, m = IMPACT_K, IMPACT_E, M_BALL
    Xm = ((e + 1) * m * v0 ** 2 / (2 * K)) ** (1 / (e + 1))
    # t_c = 2 int_0^Xm dX / sqrt(v0^2 - 2 K X^(e+1) / ((e+1) m)); substitute X = Xm s.
    f = lambda s: Xm / (v0 * math.sqrt(1 - s ** (e + 1)))  # noqa: E731
    tc = 2 * quad(f, 0, 1, limit=200)[0]
    return Xm, K * Xm ** e, tc


def test_static_law():
    from pydrake.multibody.plant import MultibodyPlant
    from pydrake.multibody.tree import SpatialInertia, UnitInertia
    plant = MultibodyPlant(1e-6)
    a = plant.AddRigidBody("a", SpatialInertia(1.0, np.zeros(3), UnitInertia.SolidSphere(0.1)))
    c = plant.AddRigidBody("c", SpatialInertia(1.0, np.zeros(3), UnitInertia.SolidSphere(0.1)))
    plant.Finalize()
    dut = BallImpact(plant, a, c, [0, 0, 0], [1, 0, 0], R_BALL, M_BALL)
    for X in (1e-4, 1e-3, 5e-3, 2e-2):
        assert dut.force(X, 0.0) == pytest.approx(IMPACT_K * X ** IMPACT_E, rel=1e-14)
    assert dut.force(-1e-3, -5.0) == 0.0 and dut.force(1e-3, -1e3) == 0.0  # no pull


@pytest.mark.parametrize("v0", (20.0, 45.0))
def test_elastic_impact_conserves_energy_and_matches_closed_form(v0):
    v_out, F_peak, t_c = drop(v0, zeta=0.0)
    Xm, F_exact, tc_exact = closed_form(v0)
    assert v_out == pytest.approx(v0, rel=2e-3)  # rebound speed = impact speed
    assert F_peak == pytest.approx(F_exact, rel=5e-3)
    assert t_c == pytest.approx(tc_exact, rel=1e-2)


def test_damping_removes_energy_without_raising_the_force():
    """The paper chose 5 % because it removes impact energy 'without noticeably
    increasing the impact force'. Measured: restitution 0.846 and a peak
    force 9 % below the elastic one at 45 m/s."""
    v_out, F_peak, _ = drop(45.0, zeta=0.05)
    _, F_el, _ = closed_form(45.0)
    cor = v_out / 45.0
    assert 0.8 < cor < 0.99
    assert F_peak / F_el == pytest.approx(1.0, abs=0.1)
