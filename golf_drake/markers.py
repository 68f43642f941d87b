"""Marker sets, synthetic marker paths, C3D files, and joint angles from
markers by the paper's Appendix A.

A marker set (YAML, ``golf_drake/markersets/*.yaml``) names, for every
model segment, three markers (Appendix A's i, i+1, i+2: proximal, distal
and a plane marker), and places each marker on a model body (``body`` and
``position`` in that body's frame, m, for the Table 1 average golfer; other
statures scale it). The placement serves twice: synthetic marker paths come
from it, and it fixes each segment's marker frame relative to its model
body frame, so that the angles the markers give are the model's own
coordinates.

Joint angles (Appendix A): each segment's frame R_GM from its three markers
(eqs 1A-4A), the body frame R_GB = R_GM R_BM^T, and each joint's Bryant
angles from R_P^T R_D (eq. 20A) with the model's anatomical relative
rotation taken out; the pelvis angles are relative to G = world Rx(180 deg)
and its translation is the pelvis origin's displacement from standing.

Units: SI inside; C3D points are written in mm (the file says so) and read
in whatever unit the file declares.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .appendix import bryant_angles, segment_frame, unwrap_angles
from .errors import InputError
from .golfer import R_WS, GolferModel

MARKERSET_DIR = Path(__file__).parent / "markersets"
REFERENCE_HEIGHT = 1.823  # m, the Table 1 average stature the placements are written for
PLANE_OFFSET = 0.08  # m, the plane marker's offset from the long axis (a skin-marker wand)


@dataclass
class MarkerSet:
    """Markers (label -> (body, position in the body frame, m)) and, per
    model segment, its (proximal, distal, plane) marker labels."""

    name: str
    markers: dict
    segments: dict

    @classmethod
    def load(cls, name_or_path) -> "MarkerSet":
        import yaml
        p = Path(name_or_path)
        if not p.suffix:
            p = MARKERSET_DIR / f"{name_or_path}.yaml"
        if not p.exists():
            known = ", ".join(sorted(q.stem for q in MARKERSET_DIR.glob("*.yaml")))
            raise InputError(f"marker set {str(name_or_path)!r} not found (shipped: {known})")
        try:
            d = yaml.safe_load(p.read_text())
        except yaml.YAMLError as e:
            raise InputError(f"{p}: malformed YAML ({str(e).splitlines()[0]})") from None
        return cls.from_dict(d, str(p))

    @classmethod
    def from_dict(cls, d, where="marker set") -> "MarkerSet":
        if not isinstance(d, dict) or "markers" not in d or "segments" not in d:
            raise InputError(f"{where}: a marker set needs 'markers' and 'segments' mappings")
        from .anthropometry import Subject
        golfer = GolferModel.build(Subject())
        markers = {}
        raw = d["markers"]
        if not isinstance(raw, list):
            raise InputError(f"{where}: 'markers' must be a list of {{label, body, position}}")
        for m in raw:
            label = m.get("label") if isinstance(m, dict) else None
            if not isinstance(label, str) or not label:
                raise InputError(f"{where}: every marker needs a label, got {m!r}")
            if label in markers:
                raise InputError(f"{where}: duplicate marker label {label!r}")
            if m.get("body") not in golfer.bodies:
                raise InputError(f"{where}: marker {label}: unknown body {m.get('body')!r}")
            pos = np.asarray(m.get("position"), float)
            if pos.shape != (3,) or not np.all(np.isfinite(pos)):
                raise InputError(f"{where}: marker {label}: position must be three numbers (m)")
            markers[label] = (m["body"], pos)
        segs = {}
        for seg, trio in d["segments"].items():
            if seg not in golfer.bodies:
                raise InputError(f"{where}: unknown segment {seg!r} (model segments: {', '.join(golfer.bodies)})")
            if not (isinstance(trio, list) and len(trio) == 3):
                raise InputError(f"{where}: segment {seg} needs [proximal, distal, plane] marker labels")
            for lab in trio:
                if lab not in markers:
                    raise InputError(f"{where}: segment {seg} names marker {lab!r}, which the set does not define")
            segs[seg] = tuple(trio)
        return cls(name=str(d.get("name", Path(where).stem)), markers=markers, segments=segs)

    def to_dict(self) -> dict:
        return {"name": self.name,
                "markers": [{"label": k, "body": b, "position": [float(x) for x in p]}
                            for k, (b, p) in self.markers.items()],
                "segments": {k: list(v) for k, v in self.segments.items()}}

    def positions_for(self, golfer: GolferModel) -> dict:
        """Marker positions in their body frames for ``golfer`` (scaled by stature)."""
        s = golfer.subject.height / REFERENCE_HEIGHT
        return {k: (b, p * s) for k, (b, p) in self.markers.items()}


def model_triads(golfer: GolferModel | None = None, name: str = "model-triads") -> MarkerSet:
    """A marker set with a triad per segment, placed on the model: the
    proximal joint centre, the distal joint centre (or a point twice the
    mass centre's distance for a hand, foot or head) and a plane marker
    PLANE_OFFSET off the long axis at 40 % of its length. Virtual
    joint-centre markers stand for the paper's skin markers with measured
    marker/joint offsets (section 2.4)."""
    if golfer is None:
        from .anthropometry import Subject
        golfer = GolferModel.build(Subject())
    markers, segments = {}, {}
    children = {}
    for b in golfer.bodies.values():
        if b.parent is not None:
            children.setdefault(b.parent, []).append(b.name)
    for b in golfer.bodies.values():
        if b.joint_type == "weld":
            continue
        if b.name == "pelvis":
            lumbar = golfer.bodies["lumbar"]
            dist = b.R_WB.T @ (lumbar.p_WB - b.p_WB)
        elif b.name in children and b.name not in ("neck",):
            ch = golfer.bodies[children[b.name][0]]
            dist = b.R_WB.T @ (ch.p_WB - b.p_WB)
        else:  # hand, foot, neck (+ head): along the mass centre
            tip = b.p_BBcm if b.name != "neck" else b.R_WB.T @ (golfer.bodies["head"].p_WBcm - b.p_WB)
            dist = 2.0 * np.asarray(tip, float)
        u = dist / np.linalg.norm(dist)
        side = np.cross(u, [0.0, 0.0, 1.0]) if abs(u[2]) < 0.9 else np.cross(u, [1.0, 0.0, 0.0])
        side /= np.linalg.norm(side)
        plane = 0.4 * dist + PLANE_OFFSET * side
        labels = (f"{b.name}_P", f"{b.name}_D", f"{b.name}_Q")
        for lab, p in zip(labels, (np.zeros(3), dist, plane)):
            markers[lab] = (b.name, np.asarray(p, float) * REFERENCE_HEIGHT / golfer.subject.height)
        segments[b.name] = labels
    return MarkerSet(name=name, markers=markers, segments=segments)


def synthetic_markers(trial, markerset: MarkerSet, noise_m: float = 0.0, seed: int = 0,
                      rate: float | None = None) -> tuple:
    """Marker paths (dict label -> (n, 3), m, world) of ``trial`` placed on
    its subject's model, at the trial's samples or resampled at ``rate``
    (cubic splines of the coordinates), with seeded Gaussian noise.
    Returns (time, paths)."""
    from pydrake.multibody.plant import MultibodyPlant
    import xml.etree.ElementTree as ET
    from scipy.interpolate import CubicSpline
    from .plant_loading import add_sdf
    golfer = GolferModel.build(trial.to_subject())
    names = golfer.dof_names()
    plant = MultibodyPlant(0.0)
    add_sdf(plant, ET.tostring(golfer.to_sdf(None), encoding="unicode"), is_text=True)
    plant.Finalize()
    ctx = plant.CreateDefaultContext()
    t = trial.time if rate is None else np.arange(trial.time[0], trial.time[-1] + 1e-12, 1.0 / rate)
    Q = CubicSpline(trial.time, trial.q[names].to_numpy(), axis=0)(t) if rate is not None else trial.q[names].to_numpy()
    iq = [plant.GetJointByName(d).position_start() for d in names]
    pos = markerset.positions_for(golfer)
    out = {k: np.zeros((len(t), 3)) for k in pos}
    for k in range(len(t)):
        x = np.zeros(plant.num_positions())
        x[iq] = Q[k]
        plant.SetPositions(ctx, x)
        X = {b: plant.EvalBodyPoseInWorld(ctx, plant.GetBodyByName(b)) for b in {v[0] for v in pos.values()}}
        for lab, (b, p) in pos.items():
            out[lab][k] = X[b].multiply(p)
    if noise_m > 0:
        rng = np.random.default_rng(seed)
        for lab in out:
            out[lab] = out[lab] + rng.normal(0.0, noise_m, out[lab].shape)
    return t, out


def joint_angles_appendix_a(time, paths: dict, markerset: MarkerSet, golfer: GolferModel) -> dict:
    """Model coordinates (DOF name -> (n,)) from marker paths by Appendix A."""
    pos = markerset.positions_for(golfer)
    missing = [lab for trio in markerset.segments.values() for lab in trio if lab not in paths]
    if missing:
        raise InputError(f"markers missing from the capture: {', '.join(sorted(set(missing))[:6])}")
    R_GB = {}
    for seg, (lp, ld, lq) in markerset.segments.items():
        R_GM = segment_frame(paths[lp], paths[ld], paths[lq])
        # The same frame built from the placement, in the body frame: R_BM.
        R_BM = segment_frame(pos[lp][1], pos[ld][1], pos[lq][1])[0]
        R_GB[seg] = R_GM @ R_BM.T
    if "head" not in R_GB and "neck" in R_GB:
        R_GB["head"] = R_GB["neck"] @ (golfer.bodies["neck"].R_WB.T @ golfer.bodies["head"].R_WB)
    q = {}
    for b in golfer.bodies.values():
        if b.joint_type == "weld":
            continue
        if b.name not in R_GB:
            raise InputError(f"the marker set has no triad for segment {b.name}")
        if b.joint_type == "floating":
            R_rel = R_WS.T @ R_GB[b.name] @ (R_WS.T @ b.R_WB).T
            lp = markerset.segments[b.name][0]
            origin_B = pos[lp][1]  # the proximal marker's place in the pelvis frame
            p_origin = paths[lp] - np.einsum("nij,j->ni", R_GB[b.name], origin_B)
            for c, k in zip("xyz", range(3)):
                q[f"{b.joint}_t{c}"] = p_origin[:, k] - b.p_WB[k]
        else:
            par = golfer.bodies[b.parent]
            R0 = par.R_WB.T @ b.R_WB
            R_rel = np.einsum("nji,njk->nik", R_GB[par.name], R_GB[b.name]) @ R0.T
        ang = unwrap_angles(bryant_angles(R_rel))
        if b.joint_type in ("spherical", "floating"):
            for a, k in zip(("alpha", "beta", "gamma"), range(3)):
                q[f"{b.joint}_{a}"] = ang[:, k]
        elif b.joint_type == "revolute_y":
            # A hinge about y: its angle is atan2(R13, R11), over the full circle (a knee or an
            # elbow flexes past 90 deg, where the Bryant beta = asin(R13) folds back).
            q[f"{b.joint}_beta"] = np.unwrap(np.arctan2(R_rel[:, 0, 2], R_rel[:, 0, 0]))
    return q


def write_c3d(path, time, paths: dict, rate: float) -> None:
    """Marker paths (m) as a C3D file (points in mm), written to a temporary
    name and renamed."""
    import os
    import ezc3d
    labels = list(paths)
    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = [float(rate)]
    c["parameters"]["POINT"]["LABELS"]["value"] = labels
    c["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    pts = np.ones((4, len(labels), len(time)))
    for i, lab in enumerate(labels):
        pts[:3, i, :] = (np.asarray(paths[lab], float) * 1000.0).T  # NaN: not tracked in that frame
    c["data"]["points"] = pts
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.stem + ".tmp.c3d")  # ezc3d wants the .c3d extension
    c.write(str(tmp))
    os.replace(tmp, path)


def read_c3d(path) -> tuple:
    """(time, paths in m, rate) from a C3D file; clear errors for files that
    are not C3D, have no markers or a unit that is not a length."""
    import ezc3d
    p = Path(path)
    if not p.exists() or p.stat().st_size == 0:
        raise InputError(f"{p}: missing or empty C3D file")
    try:
        c = ezc3d.c3d(str(p))
    except Exception as e:  # ezc3d raises plain RuntimeErrors for corrupt files
        raise InputError(f"{p}: not a readable C3D file ({str(e).splitlines()[0] if str(e) else type(e).__name__})") from None
    labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
    if not labels:
        raise InputError(f"{p}: the C3D file has no markers")
    if len(set(labels)) != len(labels):
        dup = sorted({x for x in labels if labels.count(x) > 1})
        raise InputError(f"{p}: duplicate marker labels {', '.join(dup)}")
    rate = float(c["parameters"]["POINT"]["RATE"]["value"][0])
    if not (math.isfinite(rate) and rate > 0):
        raise InputError(f"{p}: point rate {rate!r} Hz is not positive")
    unit = str(c["parameters"]["POINT"]["UNITS"]["value"][0]).strip().lower() if \
        "UNITS" in c["parameters"]["POINT"] else "mm"
    scale = {"mm": 1e-3, "m": 1.0, "cm": 1e-2}.get(unit)
    if scale is None:
        raise InputError(f"{p}: point unit {unit!r} is not a length (mm, cm or m)")
    pts = c["data"]["points"]
    n = pts.shape[2]
    out = {}
    for i, lab in enumerate(labels):
        xyz = pts[:3, i, :].T * scale
        out[lab] = xyz
    if all(np.all(~np.isfinite(v)) for v in out.values()):
        raise InputError(f"{p}: every marker is NaN (no tracked data)")
    return np.arange(n) / rate, out, rate


def joint_angles_ik(time, paths: dict, markerset: MarkerSet, golfer: GolferModel, q_init: dict | None = None,
                    weights: dict | None = None, tol: float = 1e-9, max_iterations: int = 50) -> tuple:
    """Model coordinates fitted to all markers frame by frame: weighted
    least squares of the marker distances (as OpenSim's IK), solved by
    Levenberg-Marquardt on Drake's kinematics and marker Jacobians, each
    frame warm-started from the previous one (the first from ``q_init``,
    default Appendix A's answer). Markers missing (NaN) in a frame are left
    out of it. Returns (q by DOF name, per-marker residuals (n, n_markers),
    m, labels)."""
    import xml.etree.ElementTree as ET
    from pydrake.multibody.plant import MultibodyPlant
    from pydrake.multibody.tree import JacobianWrtVariable
    from .plant_loading import add_sdf
    names = golfer.dof_names()
    plant = MultibodyPlant(0.0)
    add_sdf(plant, ET.tostring(golfer.to_sdf(None), encoding="unicode"), is_text=True)
    plant.Finalize()
    pos = markerset.positions_for(golfer)
    labels = [lab for lab in pos if lab in paths]
    if not labels:
        raise InputError("IK: none of the marker set's markers is in the capture")
    iq = np.array([plant.GetJointByName(d).position_start() for d in names])
    if q_init is None:
        q_init = joint_angles_appendix_a(time, paths, markerset, golfer)
    n, nq = len(time), plant.num_positions()
    frames = [plant.GetBodyByName(pos[lab][0]).body_frame() for lab in labels]
    p_B = [pos[lab][1] for lab in labels]
    wts = np.array([(weights or {}).get(lab, 1.0) for lab in labels])
    W = plant.world_frame()
    ctx = plant.CreateDefaultContext()

    def residual_and_jacobian(x, targets, ok):
        plant.SetPositions(ctx, x)
        r, J = [], []
        for j in np.nonzero(ok)[0]:
            p = frames[j].CalcPoseInWorld(ctx).multiply(p_B[j])
            sw = math.sqrt(wts[j])
            r.append(sw * (p - targets[j]))
            J.append(sw * plant.CalcJacobianTranslationalVelocity(ctx, JacobianWrtVariable.kQDot, frames[j], p_B[j], W, W))
        return np.concatenate(r), np.vstack(J)

    Q = np.zeros((n, len(names)))
    resid = np.full((n, len(labels)), np.nan)
    x = np.zeros(nq)
    x[iq] = [q_init[d][0] for d in names]
    for k in range(n):
        targets = np.array([paths[lab][k] for lab in labels])
        ok = np.all(np.isfinite(targets), axis=1)
        if ok.sum() < 3:
            raise InputError(f"IK: fewer than three markers at t = {time[k]:.4f} s")
        lam = 1e-6
        r, J = residual_and_jacobian(x, targets, ok)
        cost = r @ r
        for _ in range(max_iterations):
            H = J.T @ J
            step = np.linalg.solve(H + lam * (np.diag(np.diag(H)) + 1e-12 * np.eye(nq)), -J.T @ r)
            x_new = x + step
            r_new, J_new = residual_and_jacobian(x_new, targets, ok)
            c_new = r_new @ r_new
            if c_new < cost:
                x, r, J, lam = x_new, r_new, J_new, max(lam / 10, 1e-12)
                done = cost - c_new < tol * max(cost, 1e-12) or np.abs(step).max() < 1e-10
                cost = c_new
                if done:
                    break
            else:
                lam *= 10
                if lam > 1e8:
                    break
        Q[k] = x[iq]
        plant.SetPositions(ctx, x)
        for j in np.nonzero(ok)[0]:
            resid[k, j] = np.linalg.norm(frames[j].CalcPoseInWorld(ctx).multiply(p_B[j]) - targets[j])
    q = {d: Q[:, i] for i, d in enumerate(names)}
    return q, resid, labels


def read_trc(path) -> tuple:
    """(time, paths in m, rate) from an OpenSim TRC file (tab-separated:
    a header with DataRate and Units, a row of marker names, a row of
    X1/Y1/Z1 labels, then Frame#, Time and three columns per marker)."""
    p = Path(path)
    if not p.exists() or p.stat().st_size == 0:
        raise InputError(f"{p}: missing or empty TRC file")
    lines = p.read_text().splitlines()
    if len(lines) < 6:
        raise InputError(f"{p}: too short for a TRC file (header, names, axes, data)")
    keys, vals = lines[1].split("\t"), lines[2].split("\t")
    head = dict(zip([k.strip() for k in keys], [v.strip() for v in vals]))
    try:
        rate = float(head.get("DataRate", head.get("CameraRate")))
    except (TypeError, ValueError):
        raise InputError(f"{p}: no DataRate in the TRC header") from None
    if not (math.isfinite(rate) and rate > 0):
        raise InputError(f"{p}: data rate {rate!r} Hz is not positive")
    unit = head.get("Units", "mm").lower()
    scale = {"mm": 1e-3, "m": 1.0, "cm": 1e-2}.get(unit)
    if scale is None:
        raise InputError(f"{p}: unit {unit!r} is not a length (mm, cm or m)")
    names = [x.strip() for x in lines[3].split("\t")[2:] if x.strip()]
    if len(set(names)) != len(names):
        raise InputError(f"{p}: duplicate marker labels {', '.join(sorted({x for x in names if names.count(x) > 1}))}")
    rows = []
    for i, line in enumerate(lines[5:], start=6):
        if not line.strip():
            continue
        cells = line.split("\t")
        try:
            rows.append([float(c) if c.strip() else np.nan for c in cells[1:2 + 3 * len(names)]])
        except ValueError:
            raise InputError(f"{p}: line {i} holds something that is not a number") from None
    data = np.array(rows)
    if data.ndim != 2 or data.shape[1] != 1 + 3 * len(names):
        raise InputError(f"{p}: data rows do not have three columns per marker ({len(names)} markers)")
    time = data[:, 0]
    paths = {lab: data[:, 1 + 3 * j: 4 + 3 * j] * scale for j, lab in enumerate(names)}
    return time - time[0], paths, rate


def write_trc(path, time, paths: dict, rate: float) -> None:
    """Marker paths (m) as an OpenSim TRC file in mm (temporary name, then rename)."""
    from .atomic import write_text_atomic
    labels = list(paths)
    n = len(time)
    out = ["PathFileType\t4\t(X/Y/Z)\t" + Path(path).name,
           "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames",
           f"{rate:g}\t{rate:g}\t{n}\t{len(labels)}\tmm\t{rate:g}\t1\t{n}",
           "Frame#\tTime\t" + "\t\t\t".join(labels),
           "\t\t" + "\t".join(f"X{j + 1}\tY{j + 1}\tZ{j + 1}" for j in range(len(labels))), ""]
    for k in range(n):
        vals = []
        for lab in labels:
            vals += ["" if not np.isfinite(x) else repr(float(x) * 1000.0) for x in paths[lab][k]]
        out.append(f"{k + 1}\t{float(time[k])!r}\t" + "\t".join(vals))
    write_text_atomic(Path(path), "\n".join(out) + "\n")


AXES_BY_NAME = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def lab_rotation(up: str = "z", target: str = "y") -> np.ndarray:
    """R_ML: lab coordinates to model coordinates. The model's frame has Z
    up, +Y towards the target and X = Y x Z (from the golfer towards the
    ball); ``up`` and ``target`` name the lab axes (x, y, z, -x, ...) that
    point up and towards the target."""
    def axis(s):
        s = s.strip().lower()
        sign = -1.0 if s.startswith("-") else 1.0
        key = s.lstrip("+-")
        if key not in AXES_BY_NAME:
            raise InputError(f"lab axis {s!r} is not one of x, y, z (with an optional sign)")
        return sign * np.array(AXES_BY_NAME[key])
    z, y = axis(up), axis(target)
    if abs(z @ y) > 0.5:
        raise InputError(f"the up axis ({up}) and the target axis ({target}) must differ")
    x = np.cross(y, z)
    return np.vstack([x, y, z])


def to_model_frame(paths: dict, up: str = "z", target: str = "y") -> dict:
    """Marker paths from the lab frame into the model's (see lab_rotation)."""
    R = lab_rotation(up, target)
    return {k: np.asarray(v, float) @ R.T for k, v in paths.items()}


def mirror_left_handed(paths: dict) -> dict:
    """A left-handed golfer's capture (already in the model frame) as the
    mirror-image right-handed swing the model drives: positions reflected
    through the plane that holds the up axis and the golfer-to-ball
    direction (y -> -y, so the target, which a left-hander faces the other
    way along the line, lies at +Y again), and every side-specific label
    swapped (``_l`` <-> ``_r``) so the lead side is the left one."""
    def swap(label):
        for a, b in (("_l_", "_r_"), ("_r_", "_l_")):
            if a in label:
                return label.replace(a, b)
        for a, b in (("_l", "_r"), ("_r", "_l")):
            if label.endswith(a):
                return label[: -len(a)] + b
        return label
    out = {}
    for lab, p in paths.items():
        q = np.asarray(p, float).copy()
        q[:, 1] = -q[:, 1]
        out[swap(lab)] = q
    return out
