"""EnergyAudit: where the energy of the swing goes, and the vertical momentum balance.

Energy. Over every step of the discrete plant the audit adds up the work of
each kind of generalised force, each as tau . h (v_{k-1} + v_k) / 2: the
force the plant applied over the step times the step's mean velocity (the
trapezoid rule; for the step's kinetic-energy change this is the consistent
quadrature, so the balance below is second order in the step):

* ``joints``: the golfer's driving actuators (the joint work of eq. 19,
  pelvis rotation included);
* ``gravity``: -Delta V_gravity, V = m g z_com of golfer, club and ball;
* ``contact``: the ground on the feet and the ball (the plant's generalised
  contact forces);
* ``impact``: the eq. 16 head-ball force (applied spatial forces);
* ``elastic``: minus the change of the energy stored in the club's beam
  springs, the lead hand's PD joints (1/2 kp q^2) and the trail-hand bushing
  (1/2 k p^2 + 1/2 k rpy^2, a conservative element without damping);
* ``dissipated``: the work the beam and lead-hand dampers took out,
  sum kd v_k . h (v_{k-1} + v_k) / 2 (positive).

The balance ``joints + gravity + contact + impact - dissipated =
Delta KE + Delta V_elastic`` holds to the time discretisation's error,
which vanishes as the step is refined. (The joint work here is the
trapezoid of T dtheta/dt; JointPower's eq. 19 work, T times the discrete
angle change, differs from it by O(h).) Each term is computed
independently of the others: KE and the potentials from the state, the
dissipation from the damper laws, the works from the forces the plant
applied. Nothing is balanced by construction.

Momentum. The golfer and club (not the ball) are pushed only by gravity,
the ground and the ball, because the pelvis translation is unactuated; so
the summed vertical ground reaction force must equal
m (g + a_com,z) - F_impact,z, with a_com,z the finite difference of the
model's centre-of-mass velocity over the same step.

Inputs: ``state``, ``actuation`` (net actuation), ``contact_golfer`` and
``contact_club`` (generalised contact forces of the two model instances),
``grf_total`` (N, world) and optionally ``impact_forces`` (abstract list of
ExternallyAppliedSpatialForce) with ``impact`` (BallImpact's [F, X, dX/dt];
the list is read only while F > 0).

Outputs: ``work`` = [joints, gravity, contact, impact, elastic, dissipated]
(J, cumulative from the initial state); ``energy`` = [KE, V_gravity,
V_elastic] (J, current); ``vertical_balance`` = [sum GRF_z,
m (g + a_com,z) - F_impact,z] (N).
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import Value
from pydrake.math import RollPitchYaw
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import MultibodyForces
from pydrake.systems.framework import BasicVector, LeafSystem

WORK_TERMS = ("joints", "gravity", "contact", "impact", "elastic", "dissipated")


class EnergyAudit(LeafSystem):
    """Energy and vertical-momentum bookkeeping of the swing diagram."""

    def __init__(self, plant, golfer, club, time_step: float, bushings=(), ball_body=None, with_impact=False):
        super().__init__()
        self._plant = plant
        self._pc = plant.CreateDefaultContext()
        self._h = float(time_step)
        self._gi, self._ci = golfer, club
        nq, nv = plant.num_positions(), plant.num_velocities()
        self._nq, self._nv = nq, nv
        # Actuators: the golfer's drivers do "joint" work; the club's and the
        # lead hand's (both in the club instance) are springs and dampers.
        self._u_golfer, self._v_golfer = [], []
        self._u_int, self._v_int, self._q_int, self._kp, self._kd = [], [], [], [], []
        for a in plant.GetJointActuatorIndices():
            act = plant.get_joint_actuator(a)
            j = act.joint()
            if act.model_instance() == golfer:
                self._u_golfer.append(act.input_start())
                self._v_golfer.append(j.velocity_start())
            else:
                g = act.get_controller_gains()
                self._u_int.append(act.input_start())
                self._v_int.append(j.velocity_start())
                self._q_int.append(j.position_start())
                self._kp.append(g.p)
                self._kd.append(g.d)
        self._u_golfer, self._v_golfer = np.array(self._u_golfer), np.array(self._v_golfer)
        self._u_int, self._v_int, self._q_int = np.array(self._u_int), np.array(self._v_int), np.array(self._q_int)
        self._kp, self._kd = np.array(self._kp), np.array(self._kd)
        self._bushings = list(bushings)
        self._ball = ball_body
        self._m_ball = ball_body.default_mass() if ball_body is not None else 0.0
        self._m_all = plant.CalcTotalMass(self._pc, [golfer, club])
        self._m_sys = self._m_all - self._m_ball
        self._g = float(np.linalg.norm(plant.gravity_field().gravity_vector()))
        self._state = self.DeclareVectorInputPort("state", nq + nv)
        self._act = self.DeclareVectorInputPort("actuation", plant.num_actuated_dofs())
        self._cg = self.DeclareVectorInputPort("contact_golfer", plant.num_velocities(golfer))
        self._cc = self.DeclareVectorInputPort("contact_club", plant.num_velocities(club))
        self._grf = self.DeclareVectorInputPort("grf_total", 3)
        self._imp = None
        if with_impact:
            self._imp = self.DeclareAbstractInputPort("impact_forces", Value([ExternallyAppliedSpatialForce()]))
            self._imp_mag = self.DeclareVectorInputPort("impact", 3)
        self._vi_g = plant.GetVelocitiesFromArray(golfer, np.arange(nv, dtype=float)).astype(int)
        self._vi_c = plant.GetVelocitiesFromArray(club, np.arange(nv, dtype=float)).astype(int)
        # Discrete state: [work terms (6); V_gravity0; V_elastic0; KE0; previous
        # impact generalised force (nv); previous vertical com velocity and
        # impact force on the system; the last step's vertical balance (2)].
        self._nw = len(WORK_TERMS)
        self.DeclareDiscreteState(self._nw + 3 + nv + 4 + nv)  # ... and the previous velocities
        self.DeclarePeriodicDiscreteUpdateEvent(self._h, 0.0, self._update)
        self.DeclareVectorOutputPort("work", self._nw, self._calc_work,
                                     prerequisites_of_calc={self.xd_ticket()})
        self.DeclareVectorOutputPort("energy", 3, self._calc_energy,
                                     prerequisites_of_calc={self._state.ticket()})
        self.DeclareVectorOutputPort("vertical_balance", 2, self._calc_balance,
                                     prerequisites_of_calc={self.xd_ticket()})

    # -- helpers on the private plant context ---------------------------------
    def _set(self, x):
        self._plant.SetPositionsAndVelocities(self._pc, x)

    def _elastic(self, x) -> float:
        """Energy stored in the club's beams, the lead hand's PD joints and the bushings (J)."""
        q = x[: self._nq]
        V = 0.5 * float(np.sum(self._kp * q[self._q_int] ** 2))
        for b in self._bushings:
            X_AC = b.frameC().CalcPose(self._pc, b.frameA())
            rpy = RollPitchYaw(X_AC.rotation()).vector()
            p = X_AC.translation()
            V += 0.5 * float(np.sum(b.torque_stiffness_constants() * rpy ** 2)
                             + np.sum(b.force_stiffness_constants() * p ** 2))
        return V

    def _gravity_pe(self) -> float:
        """m g z_com of golfer, club and ball (J; Drake's CalcPotentialEnergy
        throws for the bushing, which does not implement it)."""
        z = self._plant.CalcCenterOfMassPositionInWorld(self._pc, [self._gi, self._ci])[2]
        return self._m_all * self._g * float(z)

    def _impact_tau(self, context) -> np.ndarray:
        if self._imp is None or self._imp_mag.Eval(context)[0] <= 0.0:
            return np.zeros(self._nv)
        plant, pc = self._plant, self._pc
        applied = [f for f in self._imp.Eval(context) if np.any(f.F_Bq_W.get_coeffs())]
        if not applied:
            return np.zeros(self._nv)
        forces = MultibodyForces(plant)
        for f in applied:
            body = plant.get_body(f.body_index)
            body.AddInForce(pc, f.p_BoBq_B, SpatialForce(f.F_Bq_W.get_coeffs()), plant.world_frame(), forces)
        return plant.CalcGeneralizedForces(pc, forces)

    def _impact_fz_on_system(self, context) -> float:
        if self._imp is None or self._imp_mag.Eval(context)[0] <= 0.0:
            return 0.0
        fz = 0.0
        for f in self._imp.Eval(context):
            if self._ball is None or f.body_index != self._ball.index():
                fz += f.F_Bq_W.translational()[2]
        return fz

    def _vcom_z(self) -> float:
        plant, pc = self._plant, self._pc
        v = plant.CalcCenterOfMassTranslationalVelocityInWorld(pc, [self._gi, self._ci]) * self._m_all
        if self._ball is not None:
            v = v - self._m_ball * plant.EvalBodySpatialVelocityInWorld(pc, self._ball).translational()
        return float(v[2] / self._m_sys)

    # -- events ----------------------------------------------------------------
    def initialize_state(self, context) -> None:
        """Zero the works and record the initial energies (call after the plant's state is set)."""
        x = self._state.Eval(context)
        self._set(x)
        xd = np.zeros(self._nw + 3 + self._nv + 4 + self._nv)
        xd[self._nw] = self._gravity_pe()
        xd[self._nw + 1] = self._elastic(x)
        xd[self._nw + 2] = self._plant.CalcKineticEnergy(self._pc)
        xd[self._nw + 3: self._nw + 3 + self._nv] = self._impact_tau(context)
        b = self._nw + 3 + self._nv
        xd[b] = self._vcom_z()
        xd[b + 1] = self._impact_fz_on_system(context)
        xd[b + 2] = self._grf.Eval(context)[2]
        xd[b + 3] = self._m_sys * self._g - xd[b + 1]
        xd[b + 4:] = x[self._nq:]
        context.SetDiscreteState(xd)

    def _update(self, context, discrete_state):
        x = self._state.Eval(context)
        u = self._act.Eval(context)  # applied over the step that ended at this state
        xd = context.get_discrete_state_vector().value().copy()
        self._set(x)
        v = x[self._nq:]
        b = self._nw + 3 + self._nv
        v_prev = xd[b + 4:]
        dq = self._h * 0.5 * (v + v_prev)  # the step's mean velocity
        w = xd[: self._nw]
        w[0] += float(u[self._u_golfer] @ dq[self._v_golfer])
        tau_c = np.zeros(self._nv)
        tau_c[self._vi_g] = self._cg.Eval(context)
        tau_c[self._vi_c] += self._cc.Eval(context)
        w[2] += float(tau_c @ dq)
        tau_imp_prev = xd[self._nw + 3: self._nw + 3 + self._nv]
        w[3] += float(tau_imp_prev @ dq)
        w[5] += float(np.sum(self._kd * v[self._v_int] * dq[self._v_int]))
        # Gravity and elastic terms are state functions: store -Delta V.
        Vg = self._gravity_pe()
        w[1] = -(Vg - xd[self._nw])
        w[4] = -(self._elastic(x) - xd[self._nw + 1])
        xd[: self._nw] = w
        xd[self._nw + 3: self._nw + 3 + self._nv] = self._impact_tau(context)
        # Vertical balance over the step that ended here: the ground's push
        # against m (g + dvz/h) - F_impact,z (the impact force of the step's start).
        vz = self._vcom_z()
        xd[b + 2] = self._grf.Eval(context)[2]
        xd[b + 3] = self._m_sys * (self._g + (vz - xd[b]) / self._h) - xd[b + 1]
        xd[b] = vz
        xd[b + 1] = self._impact_fz_on_system(context)
        xd[b + 4:] = v
        discrete_state.get_mutable_vector().SetFromVector(xd)

    # -- outputs ---------------------------------------------------------------
    def _calc_work(self, context, output: BasicVector):
        output.SetFromVector(context.get_discrete_state_vector().value()[: self._nw])

    def _calc_energy(self, context, output: BasicVector):
        x = self._state.Eval(context)
        self._set(x)
        output.SetFromVector([self._plant.CalcKineticEnergy(self._pc), self._gravity_pe(),
                              self._elastic(x)])

    def initial_energy(self, context) -> np.ndarray:
        """[KE, V_gravity, V_elastic] at the state passed to initialize_state (J)."""
        xd = context.get_discrete_state_vector().value()
        return np.array([xd[self._nw + 2], xd[self._nw], xd[self._nw + 1]])

    def _calc_balance(self, context, output: BasicVector):
        b = self._nw + 3 + self._nv
        output.SetFromVector(context.get_discrete_state_vector().value()[b + 2: b + 4])


def energy_balance(work_a, work_b, energy_a, energy_b) -> dict:
    """The audit between two samples of the ``work`` and ``energy`` outputs.

    Returns every term (J), the residual
    ``joints + gravity + contact + impact - dissipated - (Delta KE + Delta V_elastic)``
    and the residual relative to Delta KE."""
    dW = np.asarray(work_b, float) - np.asarray(work_a, float)
    dE = np.asarray(energy_b, float) - np.asarray(energy_a, float)
    terms = dict(zip(WORK_TERMS, (float(x) for x in dW)))
    d_ke, d_vel = float(dE[0]), float(dE[2])
    inflow = terms["joints"] + terms["gravity"] + terms["contact"] + terms["impact"] - terms["dissipated"]
    resid = inflow - (d_ke + d_vel)
    return {"work_J": terms, "delta_kinetic_J": d_ke, "delta_elastic_J": d_vel,
            "delta_gravity_potential_J": float(dE[1]), "residual_J": resid,
            "residual_rel_delta_kinetic": resid / d_ke if d_ke else float("nan")}
