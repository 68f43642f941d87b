"""The energy audit and the vertical momentum balance of the swing diagram,
over the default trial's downswing (physics, not bookkeeping: KE, the
potentials, the damper dissipation and each force's work are computed
independently; the balance closes only if the simulation and the analysis
systems agree)."""

import numpy as np
import pytest

from golf_drake.diagram import DiagramConfig, build_swing_diagram, initial_context
from golf_drake.systems.energy_audit import energy_balance
from golf_drake.trial import Trial


def _run(t0, t1, h):
    from pydrake.systems.analysis import Simulator
    tr = Trial.load("default")
    sd = build_swing_diagram(tr, config=DiagramConfig(time_step=h))
    sim = Simulator(sd.diagram, initial_context(sd, t0))
    sim.AdvanceTo(t1)
    return sd, sim


def _sample(sd, sim, name, t):
    L = sd.loggers[name].FindLog(sim.get_context())
    return L.data()[:, int(np.argmin(np.abs(L.sample_times() - t)))]


@pytest.fixture(scope="module")
def downswing():
    tr = Trial.load("default")
    # From the top to 5 ms before the trial's impact event (the head reaches
    # the ball about 5 ms early): the whole downswing, no ball contact.
    t0, t1 = tr.events["top"], tr.events["impact"] - 0.008
    sd, sim = _run(t0, t1, 2.5e-4)
    return sd, sim, t0 + 0.01, t1 - 0.001


def test_downswing_energy_balance_closes_within_one_percent(downswing):
    sd, sim, ta, tb = downswing
    b = energy_balance(_sample(sd, sim, "audit.work", ta), _sample(sd, sim, "audit.work", tb),
                       _sample(sd, sim, "audit.energy", ta), _sample(sd, sim, "audit.energy", tb))
    w = b["work_J"]
    # The downswing is driven: the joints put in hundreds of joules, the
    # club gains most of it as kinetic energy; gravity helps (the body and
    # club fall), the shaft's damping takes a little.
    assert w["joints"] > 200.0 and b["delta_kinetic_J"] > 200.0
    assert w["gravity"] > 0.0 and w["dissipated"] > 0.0 and w["impact"] == 0.0
    assert abs(b["residual_rel_delta_kinetic"]) < 0.01


def test_vertical_grf_equals_m_g_plus_a_com(downswing):
    """The pelvis translation is unactuated, so the ground alone holds the
    golfer and club up: sum GRF_z = m (g + a_com,z) at every step (2 %)."""
    sd, sim, ta, tb = downswing
    L = sd.loggers["audit.vertical_balance"].FindLog(sim.get_context())
    t, (grf, model) = L.sample_times(), L.data()
    m = (t > ta) & (t < tb)
    assert m.sum() > 500
    assert np.all(grf[m] > 0.2 * 9.81 * 80)  # the feet carry the golfer throughout
    assert np.max(np.abs(grf[m] / model[m] - 1.0)) < 0.02
    # Both feet stay loaded while planted.
    lead = sd.loggers["grf.lead"].FindLog(sim.get_context())
    trail = sd.loggers["grf.trail"].FindLog(sim.get_context())
    ml = (lead.sample_times() > ta) & (lead.sample_times() < tb)
    assert lead.data()[2, ml].min() > 50.0 and trail.data()[2, ml].min() > 50.0


@pytest.mark.slow
def test_energy_residual_shrinks_with_the_step():
    """The residual is the time discretisation's error: halving the step
    shrinks it (second order: measured 0.144 J -> 0.046 J)."""
    tr = Trial.load("default")
    t0, t1 = tr.events["top"] + 0.1, tr.events["impact"] - 0.008
    res = {}
    for h in (5e-4, 2.5e-4):
        sd, sim = _run(t0, t1, h)
        ta, tb = t0 + 0.02, t1 - 0.001
        b = energy_balance(_sample(sd, sim, "audit.work", ta), _sample(sd, sim, "audit.work", tb),
                           _sample(sd, sim, "audit.energy", ta), _sample(sd, sim, "audit.energy", tb))
        res[h] = b["residual_J"]
    assert abs(res[2.5e-4]) < 0.5 * abs(res[5e-4])
