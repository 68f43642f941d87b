"""HandClubForces: the force each hand exerts on the club (paper section 2.3).

Lead hand: the six spring DOFs of its connection (three prismatic, three
revolute, in the hand's grip frame F); the plant's net actuation of those
DOFs is the spring force and torque on the club, along F's axes.
Trail hand: its LinearBushingRollPitchYaw has no damping, so its force on
the club is -k p_FC (the grip frame C's offset from the hand's frame F, in F)
and its torque -k_t times the small rotation vector of C in F.

Inputs: ``body_poses`` and ``body_spatial_velocities`` (abstract) and
``actuation`` (the plant's net actuation).
Outputs: ``lead_force``, ``lead_torque``, ``trail_force``, ``trail_torque``
(world frame, N and N m, 3 each); ``load_split`` = |F_lead| / (|F_lead| +
|F_trail|); ``club_force`` (the two hands' total force on the club, world,
N); ``club_torque`` (their total moment about the lead hand's grip point, in
the club frame: the paper's alpha, beta, gamma interaction torques, N m);
``club_power`` (the power the hands deliver to the club, eq. 18: sum of
F . v_point + T . w_club, W).
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem


class HandClubForces(LeafSystem):
    """Per-hand interaction forces between the golfer and the club."""

    def __init__(self, plant, lead_actuator_inputs, lead_frame, trail_frame_A, trail_frame_C,
                 trail_force_stiffness: float, trail_torque_stiffness: float, lead_frame_C=None):
        super().__init__()
        self._u = np.asarray(lead_actuator_inputs, int)  # indices into the actuation vector: tx, ty, tz, rx, ry, rz
        self._lead_body = int(lead_frame.body().index())
        self._X_BF_lead = lead_frame.GetFixedPoseInBodyFrame()
        self._A_body = int(trail_frame_A.body().index())
        self._X_BA = trail_frame_A.GetFixedPoseInBodyFrame()
        self._C_body = int(trail_frame_C.body().index())
        self._X_BC = trail_frame_C.GetFixedPoseInBodyFrame()
        self._k, self._kt = float(trail_force_stiffness), float(trail_torque_stiffness)
        # The lead connection's club-side frame (on the grip body): its origin is
        # where the lead force acts, its axes are the club frame's.
        self._Cl_body = int(lead_frame_C.body().index()) if lead_frame_C is not None else self._C_body
        self._X_BCl = lead_frame_C.GetFixedPoseInBodyFrame() if lead_frame_C is not None else self._X_BC
        self._poses = self.DeclareAbstractInputPort("body_poses", plant.get_body_poses_output_port().Allocate())
        self._vels = self.DeclareAbstractInputPort("body_spatial_velocities",
                                                   plant.get_body_spatial_velocities_output_port().Allocate())
        self._act = self.DeclareVectorInputPort("actuation", plant.num_actuated_dofs())
        for name, fn in (("lead_force", self._lead_force), ("lead_torque", self._lead_torque),
                         ("trail_force", self._trail_force), ("trail_torque", self._trail_torque)):
            self.DeclareVectorOutputPort(name, 3, fn)
        self.DeclareVectorOutputPort("load_split", 1, self._split)
        self.DeclareVectorOutputPort("club_force", 3, self._club_force)
        self.DeclareVectorOutputPort("club_torque", 3, self._club_torque)
        self.DeclareVectorOutputPort("club_power", 1, self._club_power)

    def _R_WF(self, context):
        X = self._poses.Eval(context)
        return X[self._lead_body].multiply(self._X_BF_lead).rotation()

    def _lead(self, context):
        u = self._act.Eval(context)[self._u]
        R = self._R_WF(context)
        return R.multiply(u[:3]), R.multiply(u[3:])

    def _trail(self, context):
        X = self._poses.Eval(context)
        X_WA = X[self._A_body].multiply(self._X_BA)
        X_WC = X[self._C_body].multiply(self._X_BC)
        X_AC = X_WA.inverse().multiply(X_WC)
        aa = X_AC.rotation().ToAngleAxis()
        f_A = -self._k * X_AC.translation()
        t_A = -self._kt * aa.axis() * aa.angle()
        R = X_WA.rotation()
        return R.multiply(f_A), R.multiply(t_A)

    def _lead_force(self, context, out: BasicVector):
        out.SetFromVector(self._lead(context)[0])

    def _lead_torque(self, context, out: BasicVector):
        out.SetFromVector(self._lead(context)[1])

    def _trail_force(self, context, out: BasicVector):
        out.SetFromVector(self._trail(context)[0])

    def _trail_torque(self, context, out: BasicVector):
        out.SetFromVector(self._trail(context)[1])

    def _split(self, context, out: BasicVector):
        a = np.linalg.norm(self._lead(context)[0])
        b = np.linalg.norm(self._trail(context)[0])
        out.SetFromVector([a / (a + b) if a + b > 0 else 0.5])

    def _points(self, context):
        X = self._poses.Eval(context)
        X_WCl = X[self._Cl_body].multiply(self._X_BCl)
        X_WCt = X[self._C_body].multiply(self._X_BC)
        return X_WCl, X_WCt

    def _club_force(self, context, out: BasicVector):
        out.SetFromVector(self._lead(context)[0] + self._trail(context)[0])

    def _club_torque(self, context, out: BasicVector):
        (_, Tl), (Ft, Tt) = self._lead(context), self._trail(context)
        X_WCl, X_WCt = self._points(context)
        M_W = Tl + Tt + np.cross(X_WCt.translation() - X_WCl.translation(), Ft)
        out.SetFromVector(X_WCl.rotation().inverse().multiply(M_W))

    def _club_power(self, context, out: BasicVector):
        (Fl, Tl), (Ft, Tt) = self._lead(context), self._trail(context)
        X_WCl, X_WCt = self._points(context)
        V = self._vels.Eval(context)
        X = self._poses.Eval(context)
        V_g = V[self._Cl_body]
        p_g = X[self._Cl_body].translation()
        w = V_g.rotational()
        v_l = V_g.translational() + np.cross(w, X_WCl.translation() - p_g)
        Vt = V[self._C_body]
        v_t = Vt.translational() + np.cross(Vt.rotational(), X_WCt.translation() - X[self._C_body].translation())
        out.SetFromVector([Fl @ v_l + Ft @ v_t + (Tl + Tt) @ w])


class HandWrenches(LeafSystem):
    """The club's wrench on each hand, as the plant applies it, for inverse
    dynamics of the golfer alone (external wrenches at the hands).

    Inputs: ``state`` (the plant's [q; v]) and ``reaction_forces`` (the
    plant's joint reaction forces, abstract).
    Outputs, each [force (3), point (3), moment (3)], world frame (N, m, N m):
    ``lead_on_hand``: minus the reaction that the hand exerts on the first
    link of the lead hand's six-joint connection, at that joint's frame (the
    discrete plant reports the reaction of the step that ended at the
    current state); ``trail_on_hand``: the trail bushing's force on its
    frame on the hand, at that frame's origin, from the current state (the
    force the explicit bushing applies over the next step)."""

    def __init__(self, plant, lead_first_joint, trail_bushing):
        super().__init__()
        self._plant = plant
        self._pc = plant.CreateDefaultContext()
        self._joint = lead_first_joint
        self._bushing = trail_bushing
        self._state = self.DeclareVectorInputPort("state", plant.num_multibody_states())
        self._rf = self.DeclareAbstractInputPort("reaction_forces", plant.get_reaction_forces_output_port().Allocate())
        self.DeclareVectorOutputPort("lead_on_hand", 9, self._lead)
        self.DeclareVectorOutputPort("trail_on_hand", 9, self._trail)

    def _set(self, context):
        self._plant.SetPositionsAndVelocities(self._pc, self._state.Eval(context))

    def _lead(self, context, out: BasicVector):
        self._set(context)
        F = self._rf.Eval(context)[int(self._joint.index())]
        X = self._joint.frame_on_child().CalcPoseInWorld(self._pc)
        R = X.rotation().matrix()
        out.SetFromVector(np.concatenate([-R @ F.translational(), X.translation(), -R @ F.rotational()]))

    def _trail(self, context, out: BasicVector):
        self._set(context)
        # Drake returns the bushing's spatial force on A expressed in frame A.
        F = self._bushing.CalcBushingSpatialForceOnFrameA(self._pc)
        X = self._bushing.frameA().CalcPoseInWorld(self._pc)
        R = X.rotation().matrix()
        out.SetFromVector(np.concatenate([R @ F.translational(), X.translation(), R @ F.rotational()]))
