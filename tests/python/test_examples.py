"""The paper studies in examples/ run in --quick mode through their command line, and their headline
numbers hold: MODEL.md §7's forces, the QZS plateau, the mirror symmetry of the coupling surfaces,
the vertical resonance and isolation, the reported Discard at θ = 0.10 rad, and RK4's fourth order."""

import json
import math
import subprocess
import sys

import pytest

from conftest import ROOT, fmu_path

EXAMPLES = ROOT / "examples"


def run_study(name, fmi, tmp_path_factory):
    fmu_path("3.0" if fmi == "3" else "2.0")  # fails with a clear message if the FMUs are not built
    out = tmp_path_factory.mktemp(f"{name}-fmi{fmi}")
    done = subprocess.run([sys.executable, str(EXAMPLES / f"{name}.py"), "--quick", "--fmi", fmi, "--out", str(out)],
                          capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert f"[{name}" in done.stdout  # progress lines
    return out, json.loads((out / "results.json").read_text()), done.stdout


@pytest.fixture(scope="module", params=["3", "2"], ids=["fmi3", "fmi2"])
def static(request, tmp_path_factory):
    return run_study("static_stiffness", request.param, tmp_path_factory)


@pytest.fixture(scope="module")
def surfaces(tmp_path_factory):
    return run_study("coupling_surfaces", "3", tmp_path_factory)


@pytest.fixture(scope="module", params=["3", "2"], ids=["fmi3", "fmi2"])
def dynamic(request, tmp_path_factory):
    return run_study("dynamic_sweeps", request.param, tmp_path_factory)


@pytest.fixture(scope="module")
def solver(tmp_path_factory):
    return run_study("solver_accuracy", "3", tmp_path_factory)


# Study 1 ------------------------------------------------------------------------------------


def test_static_force_table_matches_model_md(static):
    _, r, _ = static
    assert len(r["force_table"]) == 9
    for row in r["force_table"]:
        assert row["Fy_fmu"] == pytest.approx(row["Fy_model_md"], rel=1e-6), row
    assert r["qzs_point"]["Fy"] == pytest.approx(10.57, rel=1e-6)
    assert r["mixed_pose"]["worst_rel_error"] < 1e-5
    assert r["equilibrium"]["Ycomp"] == pytest.approx(0.568048, abs=1e-6)


def test_static_qzs_plateau_and_equilibrium_stiffness(static):
    out, r, _ = static
    k = r["stiffness_N_per_m"]
    assert 0.45 <= k["Ycomp_of_min"] <= 0.55
    assert 0 < k["at_0.5"] < 0.05 * k["at_0.1"] and k["at_0.5"] < 0.05 * k["at_0.9"]
    lo, hi = r["plateau_force_within_2pct"]
    assert lo <= 0.42 and hi >= 0.58
    K = r["stiffness_matrix_at_equilibrium"]
    assert K[0][0] == pytest.approx(2514.757, rel=1e-5)
    assert K[1][1] == pytest.approx(90.74816, rel=1e-5)
    assert K[2][2] == pytest.approx(0.09805821, rel=1e-5)
    assert K[0][2] == pytest.approx(0.2980535, rel=1e-4)
    assert r["natural_frequencies_Hz"] == pytest.approx([1.45487, 3.52329, 7.65904], rel=1e-5)
    assert r["failures"] == []
    for name in ("fig_static_qzs.png", "fig_static_hinges.png", "force_displacement.csv", "hinge_effects.csv"):
        assert (out / name).stat().st_size > 0


def test_static_hinge_trends_match_the_paper(static):
    _, r, _ = static
    by = {}
    for s in r["hinge_effects"]:
        by.setdefault(s["hinge"], []).append(s)
    # k1 up: more negative stiffness in 0.4-0.8; k2 up: negative stiffness at the end; k3 up: stiffer throughout.
    k1 = sorted(by["k1"], key=lambda s: s["k_paper_units"])
    assert k1[-1]["min_Ky_0.4_0.8"] < k1[0]["min_Ky_0.4_0.8"] and k1[-1]["min_Ky_0.4_0.8"] < 0
    k2 = sorted(by["k2"], key=lambda s: s["k_paper_units"])
    assert k2[-1]["min_Ky_0.8_0.99"] < 0 < k2[0]["min_Ky_0.8_0.99"]
    k3 = sorted(by["k3"], key=lambda s: s["k_paper_units"])
    assert k3[-1]["mean_Ky"] > k3[0]["mean_Ky"] and k3[-1]["Fy_at_0.5"] > k3[0]["Fy_at_0.5"]


# Study 2 ------------------------------------------------------------------------------------


def test_coupling_surfaces_are_mirror_symmetric(surfaces):
    out, r, _ = surfaces
    assert set(r["surfaces"]) == {"F_Y(X,Y)", "F_Y(Y,theta)", "F_X(X,Y)", "F_X(X,theta)", "T_theta(Y,theta)",
                                  "T_theta(X,theta)"}
    for name, s in r["surfaces"].items():
        assert s["refused_poses"] == 0, name
        assert s["mirror_residual_rel"] < 1e-9, (name, s)
    # Odd surfaces span both signs symmetrically.
    for name in ("F_X(X,Y)", "F_X(X,theta)", "T_theta(Y,theta)", "T_theta(X,theta)"):
        assert r["surfaces"][name]["min"] == pytest.approx(-r["surfaces"][name]["max"], rel=1e-9)
    # F_Y through the centre of F_Y(X,Y) is the force-displacement curve of study 1.
    assert r["surfaces"]["F_Y(X,Y)"]["max"] > 15.0
    qzs = r["stiffness_at_poses"]["equilibrium compression"]
    assert qzs["Kxx"] == pytest.approx(2514.757, rel=1e-4) and qzs["Kyy"] == pytest.approx(90.74816, rel=1e-4)
    assert (out / "fig_coupling_surfaces.png").stat().st_size > 0


# Study 3 ------------------------------------------------------------------------------------


def test_dynamic_vertical_resonance_and_isolation(dynamic):
    out, r, _ = dynamic
    s = r["summary"]
    y = s["single"]["y"]
    assert 1.2 <= y["f_res"] <= 1.8 and y["T_peak"] > 1.0
    assert y["T_10Hz"] < 0.2
    assert 1.8 < y["f_iso"] < 2.6
    d = s["dwell"]["Y"]
    assert 1.2 <= d["f_res"] <= 1.8 and d["T_peak"] > 1.0 and d["T_10Hz"] < 0.2
    # The two transmissibility methods agree in this nearly linear case.
    assert d["T_peak"] == pytest.approx(y["T_peak"], rel=0.1)
    assert d["T_10Hz"] == pytest.approx(y["T_10Hz"], rel=0.05)
    # Y barely depends on X and θ excitation at the paper's amplitudes.
    assert s["three_direction"]["y"]["f_res"] == pytest.approx(y["f_res"], abs=0.15)
    # Pitch and horizontal resonances near the linearised 3.52 and 7.66 Hz modes.
    assert 3.0 < s["single"]["theta"]["f_res"] < 4.0
    assert 7.0 < s["single"]["x"]["f_res"] < 8.5
    assert 4.5 < s["single"]["theta"]["f_iso"] < 5.5
    # A Hann window inflates the sweep's low-frequency ratio (why the studies use none).
    assert s["hann_window_vertical"]["T_peak"] > 1.2 * y["T_peak"]
    for name in ("sweep_metrics.csv", "transmissibility_fft.csv", "dwell.csv", "fig_fft_vs_dwell.png",
                 "fig_phase_diagrams.png", "fig_sweep_transmissibility.png"):
        assert (out / name).stat().st_size > 0


def test_dynamic_reports_leaving_the_range_at_large_pitch(dynamic):
    _, r, stdout = dynamic
    fails = r["summary"]["failures"]
    assert len(fails) == 1, fails
    f = fails[0]
    assert f["amplitudes"] == {"theta": 0.1}
    assert 17.5 < f["t_fail"] < 19.0 and 8.7 < f["sweep_frequency_Hz"] < 9.5
    assert "range" in f["message"] or "reaches the base" in f["message"]
    assert "LEFT THE MECHANISM'S RANGE" in stdout


# Study 4 ------------------------------------------------------------------------------------


def test_solver_rk4_is_fourth_order_and_adaptive_is_tight(solver):
    out, r, _ = solver
    conv = r["rk4_convergence"]
    assert len(conv) >= 2
    for step in conv[1:]:  # 4 -> 2 ms, 2 -> 1 ms (8 ms is not yet asymptotic in every axis)
        for axis, ratio in step["max_error_ratio"].items():
            assert 12 < ratio < 20, (step, axis)
        for axis, ratio in step["RMSE_ratio"].items():
            assert 12 < ratio < 20, (step, axis)
    runs = {x["label"]: x for x in r["runs"]}
    dopri = next(v for k, v in runs.items() if k.startswith("DOPRI45 rtol 1e-8"))
    rk4_1ms = runs["RK4 h = 1 ms"]
    for axis in ("y", "x", "theta"):
        m = dopri["axes"][axis]
        assert m["delta_fp_Hz"] == 0.0 and m["e_A_pct"] < 1e-4 and m["NRMSE_pct"] < 1e-4
        assert rk4_1ms["axes"][axis]["NRMSE_pct"] < 1e-3
        assert math.isfinite(rk4_1ms["wall_s"]) and rk4_1ms["wall_s"] > 0
    assert (out / "metrics.csv").stat().st_size > 0 and (out / "fig_solver_accuracy.png").stat().st_size > 0


def test_paper_metrics_follow_eqs_14_to_18():
    sys.path.insert(0, str(EXAMPLES))
    try:
        import common
    finally:
        sys.path.remove(str(EXAMPLES))
    import numpy as np

    f = np.linspace(0.0, 10.0, 101)
    ref = 1.0 + np.exp(-((f - 2.0) ** 2) / 0.1)          # peak 2.0 at 2.0 Hz, min 1.0
    test = 1.0 + 1.1 * np.exp(-((f - 2.2) ** 2) / 0.1)   # peak 2.1 at 2.2 Hz
    m = common.paper_metrics(f, test, ref, f_min=0.0)
    assert m["delta_fp_Hz"] == pytest.approx(0.2)
    assert m["delta_fp_pct"] == pytest.approx(10.0)
    assert m["e_A_pct"] == pytest.approx(5.0)
    rmse = float(np.sqrt(np.mean((test - ref) ** 2)))
    assert m["RMSE"] == pytest.approx(rmse)
    assert m["NRMSE_pct"] == pytest.approx(rmse / (ref.max() - ref.min()) * 100)


# Leg mass (issue 8) -------------------------------------------------------------------------


@pytest.fixture(scope="module")
def leg_mass(tmp_path_factory):
    return run_study("leg_mass", "3", tmp_path_factory)


def test_leg_mass_study_separates_the_rods_weight_from_their_inertia(leg_mass):
    out, r, _ = leg_mass
    cases = r["cases"]
    massless = cases["massless"]
    for f, f0 in zip(massless["natural_frequencies_hz"], (1.45487, 3.52329, 7.65904)):  # MODEL.md §7
        assert f == pytest.approx(f0, rel=1e-5)
    # The paper's structure mass (5.99 % of the payload) on the eight rods, by length.
    m1, m2 = r["structure_rod_masses_kg"]
    assert 4 * (m1 + m2) == pytest.approx(0.0599 * 1.086, rel=1e-12)
    # Trimming the payload puts the platform back at the massless static deflection ...
    for name in ("1 g rods, payload trimmed", "structure on rods, payload trimmed"):
        assert cases[name]["static_qy_mm"] == pytest.approx(massless["static_qy_mm"], rel=1e-7)
        assert cases[name]["start_values"]["m"] < 1.086
    # ... and then 1 g rods move the natural frequencies by less than 0.5 % (MODEL.md §9), while
    # untrimmed their weight moves the vertical one by 7 % along the QZS curve.
    trimmed = cases["1 g rods, payload trimmed"]["natural_frequencies_hz"]
    untrimmed = cases["1 g rods"]["natural_frequencies_hz"]
    assert max(abs(f - f0) / f0 for f, f0 in zip(trimmed, massless["natural_frequencies_hz"])) < 5e-3
    assert untrimmed[0] / massless["natural_frequencies_hz"][0] - 1 > 0.05
    # The structure's mass on the rods stiffens the vertical mode by half (weight) ...
    assert cases["structure on rods"]["natural_frequencies_hz"][0] > 1.4 * massless["natural_frequencies_hz"][0]
    # ... and the coupled pitch-from-horizontal response at 3 Hz is visibly changed by the rods.
    at = lambda name: cases[name]["pitch_per_base_x_magnitude_rad_per_m"]
    assert abs(at("1 g rods") / at("massless") - 1) > 0.1
    assert (out / "leg_mass.png").stat().st_size > 10_000
    assert (out / "dwell.csv").read_text().count("\n") == 1 + 5 * 3
