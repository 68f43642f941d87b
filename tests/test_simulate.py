"""golf-drake simulate: its files, their names and units, on a short window;
bad input exits with code 2."""

import json

import pandas as pd
import pytest

from golf_drake.cli import main


def test_simulate_writes_named_columns_and_units(tmp_path, capsys):
    assert main(["simulate", "default", "--out", str(tmp_path), "--until", "0.3"]) == 0
    df = pd.read_parquet(tmp_path / "timeseries.parquet")
    units = json.loads((tmp_path / "units.json").read_text())
    assert set(df.columns) == set(units)
    for col in ("tau.lumbar_gamma", "power.lumbar_gamma", "work.lumbar_gamma", "club.head_speed", "grf.lead.z",
                "hands.club_force.x", "club.shaft_deflection.magnitude", "q.pelvis_tx"):
        assert col in df.columns
    assert units["tau.lumbar_gamma"] == "N m" and units["club.head_speed"] == "m/s" and units["grf.lead.z"] == "N"
    s = json.loads((tmp_path / "summary.json").read_text())
    assert s["simulated_time"] == pytest.approx(0.3, abs=1e-9)
    assert "table2" not in s  # no impact in this window: nothing is made up
    # Weight on the feet during the address hold, from the written time series.
    hold = (df["time"] > 0.1) & (df["time"] <= 0.2)
    fz = (df["grf.lead.z"] + df["grf.trail.z"])[hold].mean()
    assert fz == pytest.approx(84.2 * 9.81, rel=0.02)
    assert (tmp_path / "summary.md").read_text().startswith("# Swing summary")
    page = (tmp_path / "swing.html").read_text()
    assert page.lstrip().lower().startswith("<!doctype html") or "<html" in page[:2000].lower()
    assert "set_animation" in page  # the recorded swing, playable without a server
    # The head-path trace and the animated ground-reaction arrows are in the
    # page's embedded (base64 msgpack) Meshcat commands.
    import base64
    import re
    blobs = [base64.b64decode(c + "=" * (-len(c) % 4)) for c in re.findall(r"[A-Za-z0-9+/=]{500,}", page)]
    assert any(b"head_path" in b for b in blobs)
    assert any(b"grf_lead" in b and b"scale" in b and b"visible" in b for b in blobs)
    assert any(b"grf_trail" in b for b in blobs)
    assert not list(tmp_path.glob("*.tmp"))


@pytest.mark.parametrize("args, needle", [
    (["simulate", "no_such_trial"], "no_such_trial"),
    (["simulate", "default", "--until", "99"], "end time"),
    (["simulate", "default", "--time-step", "0.01"], "time_step"),
])
def test_simulate_bad_input_exits_2(tmp_path, capsys, args, needle):
    assert main(args + ["--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err
    assert not (tmp_path / "o").exists()


def _bad_trial(tmp_path, edit_csv=None, edit_yaml=None):
    """A copy of trials/default with its CSV (a DataFrame) or YAML (text) edited."""
    import shutil
    from golf_drake.trial import TRIALS_DIR
    d = tmp_path / "bad"
    shutil.copytree(TRIALS_DIR / "default", d)
    if edit_csv:
        df = pd.read_csv(d / "joint_angles.csv")
        edit_csv(df).to_csv(d / "joint_angles.csv", index=False)
    if edit_yaml:
        (d / "trial.yaml").write_text(edit_yaml((d / "trial.yaml").read_text()))
    return str(d)


def _sink(df):
    df["pelvis_tz"] -= 0.10
    return df


def _swap_rows(df):
    df.loc[[10, 11], "time"] = df.loc[[11, 10], "time"].to_numpy()
    return df


def _nan(df):
    df.loc[50, "elbow_l_beta"] = float("nan")
    return df


@pytest.mark.parametrize("edit_csv, edit_yaml, needle", [
    (lambda df: df.drop(columns=["knee_r_beta"]), lambda y: y.replace("- knee_r_beta\n", ""), "knee_r_beta"),
    (_swap_rows, None, "not strictly increasing"),
    (_nan, None, "elbow_l_beta"),
    (lambda df: df.iloc[::5].reset_index(drop=True), lambda y: y.replace("rate: 180.0", "rate: 36.0").replace("n_samples: 289", "n_samples: 58"), "under 50 Hz"),
    (_sink, None, "under the ground"),
], ids=["missing joint", "non-monotonic time", "NaN", "36 Hz", "feet 10 cm under the ground"])
def test_simulate_bad_trial_exits_2(tmp_path, capsys, edit_csv, edit_yaml, needle):
    trial = _bad_trial(tmp_path, edit_csv, edit_yaml)
    assert main(["simulate", trial, "--out", str(tmp_path / "o"), "--no-html"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err, err
    assert not (tmp_path / "o").exists()
