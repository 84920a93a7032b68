"""Study 3 (paper Section 4, Figs. 8-20): dynamic responses of the FMU under the paper's 0-30 Hz
sine sweeps over 60 s, for single-, two- and three-direction base excitation at the paper's
amplitudes: time histories, transmissibility curves, resonance frequency and starting isolation
frequency per direction and condition, velocity-displacement phase diagrams, and the same
transmissibility by sine dwell.

Each sweep is one simulate_fmu call with the built-in excitation (`excitation.amplitudeX/Y/Theta`,
`fStart = 0`, `fEnd = 30`, `duration = 60`, all axes on the same chirp as in the paper), 1 ms output
interval, default adaptive solver. The base motion is the documented chirp A sin(2π·f1·t²/(2T)).

Cases (paper Section 4; "X-Y-θ" is simultaneous excitation of all three):
  Y  (4.2, Figs. 9-12): Ay 0.125 / 0.225 / 0.5 mm under Y, Y-θ, X-Y, X-Y-θ with X 0.35 mm, θ 0.01 rad;
     Fig. 12: X amplitude 0.175 / 0.35 / 0.7 mm and θ amplitude 0.01 / 0.02 / 0.10 rad at Ay 0.225 mm.
  X  (4.3, Figs. 13-16): Ax 0.175 / 0.35 / 0.7 mm under X, X-Y, X-θ, X-Y-θ with Y 0.25 mm, θ 0.01 rad;
     Fig. 16: Y amplitude 0.125 / 0.25 / 0.5 mm and θ amplitude 0.01 / 0.02 / 0.10 rad at Ax 0.35 mm.
  θ  (4.4, Figs. 17-20): θ 0.01 / 0.02 / 0.10 rad under θ, X-θ, Y-θ, X-Y-θ with X 0.175 mm, Y 0.25 mm;
     Fig. 20: X amplitude 0.175 / 0.35 / 0.7 mm and Y amplitude 0.125 / 0.25 / 0.5 mm at θ 0.01 rad.
  (The paper does not give the fixed amplitudes of Figs. 13 and 20; the middle values are used.)

Transmissibility, two ways:
  FFT ratio (the paper's): |FFT(platform)| / |FFT(base)| of the displacement histories of the whole
    sweep, no window, moving average over 0.1 Hz. Resonance = largest ratio above 0.8 Hz (below it
    the slow drift of the platform's mean position under multi-axis excitation divided by the
    little base motion the sweep has there gives meaningless ratios). Starting isolation frequency
    = first frequency above the resonance where the ratio falls below 1.
  Sine dwell: harmonic base motion at each frequency (fStart = fEnd = f), 6 s to settle, then the
    steady-state amplitude at the excitation frequency (first harmonic) over whole periods.

A case whose motion leaves the mechanism's range makes the FMU return Discard: it is reported (time,
sweep frequency, the FMU's message), not hidden.

    python examples/dynamic_sweeps.py [--quick] [--fmi 2|3]

--quick: 15 s sweeps to 15 Hz of four cases and a few dwell frequencies (seconds).
Writes examples/out/dynamic_sweeps[-quick]/: sweep_metrics.csv, transmissibility_fft.csv, dwell.csv,
time_histories.csv, results.json and the PNGs.
"""

import sys

import numpy as np

import common

STUDY = "dynamic_sweeps"
MM = 1e-3
F_MIN_RESONANCE = 0.8
F_LO = 0.5  # the sweep passes 0-0.5 Hz in its first second: too little base motion there for a ratio
SMOOTH_HZ = 0.1
COND_ORDER = {"y": ["Y", "Y-θ", "X-Y", "X-Y-θ"], "x": ["X", "X-Y", "X-θ", "X-Y-θ"],
              "theta": ["θ", "X-θ", "Y-θ", "X-Y-θ"]}
FIXED = {"y": {"x": 0.35 * MM, "theta": 0.01}, "x": {"y": 0.25 * MM, "theta": 0.01},
         "theta": {"x": 0.175 * MM, "y": 0.25 * MM}}
LEVELS = {"y": [0.125 * MM, 0.225 * MM, 0.5 * MM], "x": [0.175 * MM, 0.35 * MM, 0.7 * MM],
          "theta": [0.01, 0.02, 0.10]}
MIDDLE = {"y": 0.225 * MM, "x": 0.35 * MM, "theta": 0.01}
THREE_DIRECTION = {"x": 0.35 * MM, "y": 0.225 * MM, "theta": 0.01}  # Fig. 8 (and the benchmark)
NONLINEAR = {"x": 0.175 * MM, "y": 0.25 * MM, "theta": 0.10}  # Section 4.4 at the largest pitch amplitude
UNIT = {"x": ("mm", 1e3), "y": ("mm", 1e3), "theta": ("rad", 1.0)}
VUNIT = {"x": ("mm/s", 1e3), "y": ("mm/s", 1e3), "theta": ("rad/s", 1.0)}


def condition_of(amps):
    letters = [common.AXIS_LABEL[a] for a in ("x", "y", "theta") if amps.get(a, 0) > 0]
    return "-".join(letters)


def amps_for(condition, axis, level, fixed):
    present = {"x": "X" in condition.split("-"), "y": "Y" in condition.split("-"),
               "theta": "θ" in condition.split("-")}
    amps = {a: fixed[a] for a in fixed if present[a]}
    amps[axis] = level
    return amps


def key(amps):
    return tuple(round(amps.get(a, 0.0), 9) for a in ("x", "y", "theta"))


def describe(amps):
    parts = []
    for a in ("x", "y", "theta"):
        v = amps.get(a, 0.0)
        if v > 0:
            parts.append(f"{common.AXIS_LABEL[a]} {v * 1e3:g} mm" if a != "theta" else f"θ {v:g} rad")
    return ", ".join(parts)


def build_groups(quick):
    """Figure groups: (id, axis, title, [(label, amps)]). Runs are shared between groups."""
    if quick:
        return [
            ("types", "y", "Y: Y and X-Y-θ", [("Y", {"y": MIDDLE["y"]}), ("X-Y-θ", dict(THREE_DIRECTION))]),
            ("types", "x", "X: X and X-Y-θ", [("X", {"x": MIDDLE["x"]}), ("X-Y-θ", dict(THREE_DIRECTION))]),
            ("types", "theta", "θ: θ and X-Y-θ", [("θ", {"theta": MIDDLE["theta"]}), ("X-Y-θ", dict(THREE_DIRECTION))]),
        ]
    groups = []
    for axis in ("y", "x", "theta"):
        for level in LEVELS[axis]:
            curves = [(c, amps_for(c, axis, level, FIXED[axis])) for c in COND_ORDER[axis]]
            lv = f"{level * 1e3:g} mm" if axis != "theta" else f"{level:g} rad"
            groups.append((f"types-{lv}", axis, f"{common.AXIS_LABEL[axis]} at {lv}", curves))
    # Amplitude effects (Figs. 12, 16, 20): vary one other axis at the middle level of the studied one.
    effects = {
        "y": [("X-Y-θ", "x"), ("X-Y", "x"), ("X-Y-θ", "theta"), ("Y-θ", "theta")],
        "x": [("X-Y", "y"), ("X-θ", "theta"), ("X-Y-θ", "y"), ("X-Y-θ", "theta")],
        "theta": [("X-θ", "x"), ("Y-θ", "y"), ("X-Y-θ", "x"), ("X-Y-θ", "y")],
    }
    other_levels = {"x": LEVELS["x"], "theta": LEVELS["theta"], "y": [0.125 * MM, 0.25 * MM, 0.5 * MM]}
    figure = {"y": "Fig. 12", "x": "Fig. 16", "theta": "Fig. 20"}
    for axis, items in effects.items():
        for k, (cond, varied) in enumerate(items):
            curves = []
            for lv in other_levels[varied]:
                fixed = dict(FIXED[axis])
                fixed[varied] = lv
                amps = amps_for(cond, axis, MIDDLE[axis], fixed)
                lab = f"{common.AXIS_LABEL[varied]} {lv * 1e3:g} mm" if varied != "theta" else f"θ {lv:g} rad"
                curves.append((lab, amps))
            groups.append((f"effect{k}", axis, f"{figure[axis]}{'abcd'[k]}: {common.AXIS_LABEL[varied]} amplitude, "
                           f"{cond}", curves))
    return groups


def analyse(result, amps, f_end, duration):
    """FFT transmissibility and the scalar measures of every excited axis of one sweep."""
    t = result["time"]
    base = common.base_motion(t, amps, 0.0, f_end, duration)
    width = max(1, round(SMOOTH_HZ * duration))
    y_eq = result["platform.y"][0]
    tail = t >= t[-1] - 0.1 * duration
    out = {}
    for axis in ("x", "y", "theta"):
        disp = np.asarray(result[f"platform.{axis}"], dtype=float) - (y_eq if axis == "y" else 0.0)
        vel = np.asarray(result[{"x": "platform.vx", "y": "platform.vy", "theta": "platform.omega"}[axis]], dtype=float)
        entry = {"mean_shift_end": float(disp[tail].mean()), "max_abs_disp": float(np.abs(disp).max()),
                 "max_abs_vel": float(np.abs(vel).max())}
        if amps.get(axis, 0) > 0:
            f, T = common.fft_transmissibility(t, base[axis], disp, F_LO, 0.95 * f_end)
            Ts = common.smooth(T, width)
            f_res, T_peak, f_iso = common.resonance_and_isolation(f, Ts, F_MIN_RESONANCE)
            entry.update({"f": f, "T": Ts, "f_res": float(f_res), "T_peak": float(T_peak), "f_iso": f_iso})
            for q in (5, 10, 20, 25):
                entry[f"T_{q}Hz"] = float(np.interp(q, f, Ts)) if q <= f[-1] else float("nan")
        out[axis] = entry
    return out


def dwell_curve(fmu, amps, freqs, say, label):
    """Dwell ratios on the grid `freqs`, then 6 more frequencies within ±6% of each excited axis's
    largest first-harmonic ratio above F_MIN_RESONANCE (to resolve the peak)."""
    rows = []

    def run(fq):
        try:
            r = common.dwell(fmu, fq, amps)
        except common.SweepFailed as e:
            say(f"  dwell {label} at {fq:.3f} Hz left the mechanism's range ({e}); skipped")
            rows.append((label, "-", fq, float("nan"), float("nan")))
            return
        for axis, (h1, p2p) in r.items():
            rows.append((label, axis, fq, h1, p2p))

    for k, fq in enumerate(freqs):
        run(fq)
        if k % 15 == 14:
            say(f"  dwell {label}: {k + 1}/{len(freqs)} frequencies")
    refine = set()
    for axis in [a for a in common.AXES if amps.get(a, 0) > 0]:
        pts = [(r[2], r[3]) for r in rows if r[1] == axis and r[2] >= F_MIN_RESONANCE]
        if pts:
            f_peak = max(pts, key=lambda p: p[1])[0]
            refine.update(np.round(f_peak * np.array([0.94, 0.96, 0.98, 1.02, 1.04, 1.06]), 4))
    for fq in sorted(refine - set(np.round(freqs, 4))):
        run(fq)
    say(f"  dwell {label}: {len(freqs)} + {len(refine)} frequencies done")
    return [r for r in rows if r[1] != "-"]


def dwell_summary(rows, label, axis):
    pts = sorted((r[2], r[3]) for r in rows if r[0] == label and r[1] == axis)
    if not pts:
        return {}
    f = np.array([p[0] for p in pts])
    T = np.array([p[1] for p in pts])
    f_res, T_peak, f_iso = common.resonance_and_isolation(f, T, F_MIN_RESONANCE)
    return {"f_res": float(f_res), "T_peak": float(T_peak), "f_iso": f_iso,
            **{f"T_{q}Hz": float(np.interp(q, f, T)) for q in (5, 10, 20, 25) if q <= f[-1]}}


def main(argv=None):
    args = common.parse_args(__doc__, argv)
    say = common.Progress(STUDY)
    out = common.out_dir(args, STUDY)
    path = common.fmu_path(args.fmi)
    fmu = common.extract_fmu(path)
    duration, f_end = (15.0, 15.0) if args.quick else (60.0, 30.0)
    groups = build_groups(args.quick)
    runs = {}
    for _, _, _, curves in groups:
        for _, amps in curves:
            runs.setdefault(key(amps), amps)
    say(f"FMU {common.rel(path)}: {len(runs)} sweeps 0-{f_end:g} Hz over {duration:g} s "
        f"at 1 ms output, output {common.rel(out)}")

    keep_history = {key(a) for a in ([{"y": MIDDLE["y"]}, {"x": MIDDLE["x"]}, {"theta": MIDDLE["theta"]},
                                      dict(THREE_DIRECTION)] if args.quick else
                                     [amps_for(c, ax, MIDDLE[ax], FIXED[ax]) for ax in COND_ORDER
                                      for c in COND_ORDER[ax]])}
    analysed, failed, histories, metric_rows = {}, {}, {}, []
    for n, (k, amps) in enumerate(runs.items(), 1):
        try:
            result, wall = common.simulate(fmu, amps, 0.0, f_end, duration)
        except common.SweepFailed as e:
            t_fail = e.last_time
            f_fail = f_end * t_fail / duration if np.isfinite(t_fail) else float("nan")
            reason = next((m for m in e.messages if "discard" in m.lower() or "range" in m.lower()), str(e))
            failed[k] = {"amplitudes": amps, "t_fail": t_fail, "sweep_frequency_Hz": f_fail, "message": reason}
            say(f"[{n}/{len(runs)}] {describe(amps)}: LEFT THE MECHANISM'S RANGE at t = {t_fail:.3f} s "
                f"(sweep at {f_fail:.2f} Hz): {reason[:220]}")
            continue
        a = analyse(result, amps, f_end, duration)
        analysed[k] = a
        if k in keep_history:
            histories[k] = {name: np.asarray(result[name], dtype=float) for name in ["time"] + common.SWEEP_OUTPUTS}
        parts = []
        for axis in ("y", "x", "theta"):
            if "f_res" in a[axis]:
                e = a[axis]
                parts.append(f"{common.AXIS_LABEL[axis]}: res {e['f_res']:.2f} Hz (T {e['T_peak']:.2f}), "
                             f"iso {e['f_iso']:.2f} Hz")
                metric_rows.append([condition_of(amps), amps.get("x", 0) * 1e3, amps.get("y", 0) * 1e3,
                                    amps.get("theta", 0), axis, e["f_res"], e["T_peak"], e["f_iso"],
                                    e["T_5Hz"], e["T_10Hz"], e["T_20Hz"], e["T_25Hz"], e["mean_shift_end"],
                                    e["max_abs_vel"], wall])
        say(f"[{n}/{len(runs)}] {describe(amps)} ({wall:.2f} s): " + "; ".join(parts))

    if args.quick:
        # The full study's θ 0.10 rad single-direction sweep leaves the mechanism's range at ~18.3 s;
        # quick mode runs the paper's sweep timing up to 19 s to show (and test) that finding.
        amps = {"theta": 0.10}
        try:
            common.simulate(fmu, amps, 0.0, 30.0, 60.0, stop_time=19.0, outputs=["platform.theta"])
            say("θ 0.1 rad, paper's sweep to 19 s: stayed in range")
        except common.SweepFailed as e:
            reason = next((m for m in e.messages if "discard" in m.lower() or "range" in m.lower()), str(e))
            failed[key(amps)] = {"amplitudes": amps, "t_fail": e.last_time, "sweep_frequency_Hz": 30.0 * e.last_time / 60.0,
                                 "message": reason, "note": "paper's sweep (0-30 Hz over 60 s) stopped at 19 s"}
            say(f"θ 0.1 rad, paper's sweep to 19 s: LEFT THE MECHANISM'S RANGE at t = {e.last_time:.3f} s "
                f"(sweep at {30.0 * e.last_time / 60.0:.2f} Hz): {reason[:200]}")

    common.write_csv(out / "sweep_metrics.csv",
                     ["condition", "Ax_mm", "Ay_mm", "Atheta_rad", "axis", "f_resonance_Hz", "T_peak",
                      "f_isolation_start_Hz", "T_5Hz", "T_10Hz", "T_20Hz", "T_25Hz",
                      "mean_shift_last_10pct (m or rad)", "max_abs_velocity (m/s or rad/s)", "wall_s"], metric_rows)
    # FFT curves, one column per (run, axis)
    cols, data = [], []
    f_grid = None
    for k, a in analysed.items():
        for axis in ("x", "y", "theta"):
            if "f" in a[axis]:
                f_grid = a[axis]["f"]
                cols.append(f"{common.AXIS_LABEL[axis]} | {describe(runs[k])}")
                data.append(a[axis]["T"])
    if f_grid is not None:
        common.write_csv(out / "transmissibility_fft.csv", ["frequency_Hz"] + [c.replace(",", ";") for c in cols],
                         np.column_stack([f_grid] + data))

    # Sine dwell: single-direction at the middle amplitudes, and the three-direction case.
    if args.quick:
        dwell_freqs = np.array([1.0, 1.4, 2.0, 2.2, 5.0, 10.0])
        dwell_cases = [("Y", {"y": MIDDLE["y"]})]
    else:
        dwell_freqs = np.unique(np.round(np.concatenate([np.geomspace(0.5, 30, 36), np.linspace(1.1, 1.9, 9),
                                                         np.linspace(2.8, 4.2, 8), np.linspace(6.6, 8.8, 6)]), 4))
        dwell_cases = [("Y", {"y": MIDDLE["y"]}), ("X", {"x": MIDDLE["x"]}), ("θ", {"theta": MIDDLE["theta"]}),
                       ("X-Y-θ", dict(THREE_DIRECTION)), ("X-Y-θ, θ 0.1 rad", dict(NONLINEAR))]
    say(f"sine dwell: {len(dwell_cases)} cases x {len(dwell_freqs)} frequencies (6 s settling each) ...")
    dwell_rows = []
    for label, amps in dwell_cases:
        dwell_rows += dwell_curve(fmu, amps, dwell_freqs, say, label)
    common.write_csv(out / "dwell.csv", ["case", "axis", "frequency_Hz", "T_first_harmonic", "T_half_peak_to_peak"],
                     dwell_rows)

    # Hann-windowed FFT of the vertical single-direction sweep, to show what a window does here.
    hann = {}
    k_y = key({"y": MIDDLE["y"]})
    if k_y in histories:
        h = histories[k_y]
        b = common.base_motion(h["time"], {"y": MIDDLE["y"]}, 0.0, f_end, duration)
        f, T = common.fft_transmissibility(h["time"], b["y"], h["platform.y"] - h["platform.y"][0], F_LO,
                                           0.95 * f_end, window="hann")
        Ts = common.smooth(T, max(1, round(SMOOTH_HZ * duration)))
        fr, Tp, fi = common.resonance_and_isolation(f, Ts, F_MIN_RESONANCE)
        hann = {"f_res": fr, "T_peak": Tp, "f_iso": fi, "f": f, "T": Ts}

    # Summary -------------------------------------------------------------------------------
    def get(amps, axis):
        return analysed.get(key(amps), {}).get(axis, {})

    summary = {"single": {}, "three_direction": {}, "dwell": {}, "fft_vs_dwell": {}}
    for axis, label in (("y", "Y"), ("x", "X"), ("theta", "θ")):
        single = get({axis: MIDDLE[axis]}, axis)
        three = get(THREE_DIRECTION, axis)
        summary["single"][axis] = {k: single.get(k) for k in ("f_res", "T_peak", "f_iso", "T_10Hz", "T_25Hz")}
        summary["three_direction"][axis] = {k: three.get(k) for k in ("f_res", "T_peak", "f_iso", "T_10Hz", "T_25Hz",
                                                                       "mean_shift_end")}
        summary["dwell"][label] = dwell_summary(dwell_rows, label, axis)
        summary["dwell"][f"X-Y-θ:{label}"] = dwell_summary(dwell_rows, "X-Y-θ", axis)
        summary["dwell"][f"X-Y-θ, θ 0.1 rad:{label}"] = dwell_summary(dwell_rows, "X-Y-θ, θ 0.1 rad", axis)
        nl = get(NONLINEAR, axis)
        summary["nonlinear_case_fft"] = summary.get("nonlinear_case_fft", {})
        summary["nonlinear_case_fft"][axis] = {k: nl.get(k) for k in ("f_res", "T_peak", "f_iso", "T_10Hz", "T_25Hz")}
    if hann:
        summary["hann_window_vertical"] = {k: hann[k] for k in ("f_res", "T_peak", "f_iso")}

    # Ranges over all successful cases per studied axis (the paper's robustness statements).
    ranges = {}
    for gid, axis, title, curves in groups:
        for lab, amps in curves:
            e = get(amps, axis)
            if "f_res" in e:
                r = ranges.setdefault(axis, {"f_res": {}, "f_iso": {}, "T_peak": {}})
                for q in r:
                    r[q][key(amps)] = e[q]
    summary["ranges_over_all_cases"] = {
        axis: {"cases": len(r["f_res"]),
               **{q: [float(np.nanmin(list(v.values()))), float(np.nanmax(list(v.values())))] for q, v in r.items()}}
        for axis, r in ranges.items()}

    # Paper-specific comparisons (full run).
    paper = {}
    if not args.quick:
        def series(axis, cond, varied, levels, fixed_over=None):
            outl = []
            for lv in levels:
                fixed = dict(FIXED[axis])
                if fixed_over:
                    fixed.update(fixed_over)
                base_level = MIDDLE[axis]
                if varied == axis:
                    amps = amps_for(cond, axis, lv, fixed)
                else:
                    fixed[varied] = lv
                    amps = amps_for(cond, axis, base_level, fixed)
                e = get(amps, axis)
                outl.append({"amplitudes": describe(amps), "f_res": e.get("f_res"), "T_peak": e.get("T_peak"),
                             "f_iso": e.get("f_iso"), "failed": key(amps) in failed})
            return outl

        paper["X_isolation_vs_Ax_under_X-θ"] = series("x", "X-θ", "x", LEVELS["x"])
        paper["X_isolation_vs_Ax_under_X-Y-θ"] = series("x", "X-Y-θ", "x", LEVELS["x"])
        paper["X_isolation_vs_Ax_under_X"] = series("x", "X", "x", LEVELS["x"])
        paper["X_isolation_vs_Ax_under_X-Y"] = series("x", "X-Y", "x", LEVELS["x"])
        paper["X_isolation_vs_theta_under_X-θ"] = series("x", "X-θ", "theta", LEVELS["theta"])
        paper["theta_isolation_vs_Ax_under_X-θ"] = series("theta", "X-θ", "x", LEVELS["x"])
        paper["theta_isolation_vs_Ax_under_X-Y-θ"] = series("theta", "X-Y-θ", "x", LEVELS["x"])
        paper["theta_isolation_vs_Ay_under_Y-θ"] = series("theta", "Y-θ", "y", [0.125 * MM, 0.25 * MM, 0.5 * MM])
        paper["theta_isolation_vs_Ay_under_X-Y-θ"] = series("theta", "X-Y-θ", "y", [0.125 * MM, 0.25 * MM, 0.5 * MM])
        paper["theta_isolation_vs_theta_amplitude_under_θ"] = series("theta", "θ", "theta", LEVELS["theta"])
        th3 = get(amps_for("X-Y-θ", "theta", 0.01, FIXED["theta"]), "theta")
        paper["theta_equilibrium_shift_X-Y-θ_rad"] = th3.get("mean_shift_end")
        y3 = get(amps_for("X-Y-θ", "y", MIDDLE["y"], FIXED["y"]), "y")
        y2 = get(amps_for("X-Y", "y", MIDDLE["y"], FIXED["y"]), "y")
        paper["Y_equilibrium_shift_X-Y-θ_mm"] = y3.get("mean_shift_end", float("nan")) * 1e3
        paper["Y_equilibrium_shift_X-Y_mm"] = y2.get("mean_shift_end", float("nan")) * 1e3
        xt = get(amps_for("X-θ", "x", MIDDLE["x"], FIXED["x"]), "x")
        xy = get(amps_for("X-Y", "x", MIDDLE["x"], FIXED["x"]), "x")
        paper["X_peak_velocity_X-θ_mm_s"] = xt.get("max_abs_vel", float("nan")) * 1e3
        paper["X_peak_velocity_X-Y_mm_s"] = xy.get("max_abs_vel", float("nan")) * 1e3
    summary["paper_comparisons"] = paper
    summary["failures"] = list(failed.values())

    for axis, label in (("y", "Y"), ("x", "X"), ("theta", "θ")):
        s, d = summary["single"][axis], summary["dwell"][label]
        if s.get("f_res") is not None:
            say(f"{label} single ({describe({axis: MIDDLE[axis]})}): FFT res {s['f_res']:.2f} Hz T {s['T_peak']:.2f} "
                f"iso {s['f_iso']:.2f} Hz | dwell res {d.get('f_res', float('nan')):.2f} Hz "
                f"T {d.get('T_peak', float('nan')):.2f} iso {d.get('f_iso', float('nan')):.2f} Hz")
    for axis, r in summary["ranges_over_all_cases"].items():
        say(f"{common.AXIS_LABEL[axis]} over all {r['cases']} cases: resonance {r['f_res'][0]:.2f}-{r['f_res'][1]:.2f} Hz, "
            f"isolation start {r['f_iso'][0]:.2f}-{r['f_iso'][1]:.2f} Hz")
    if hann:
        say(f"Hann-windowed FFT of the vertical sweep: peak {hann['T_peak']:.2f} at {hann['f_res']:.2f} Hz "
            f"(no window: {summary['single']['y']['T_peak']:.2f}); the window inflates the low-frequency ratio")
    for name, value in paper.items():
        if isinstance(value, list):
            say(f"  {name}: " + "; ".join(
                f"{v['amplitudes']}: " + ("LEFT RANGE" if v["failed"] else f"res {v['f_res']:.2f}, iso {v['f_iso']:.2f} Hz")
                for v in value))
        else:
            say(f"  {name}: {value:.4g}")
    say(f"{len(failed)} of {len(runs)} sweeps left the mechanism's range")

    common.write_json(out / "results.json", {
        "study": STUDY, "quick": args.quick, **common.fmu_fingerprint(path),
        "sweep": {"f_start": 0.0, "f_end": f_end, "duration": duration, "output_interval": 1e-3},
        "resonance_search_above_Hz": F_MIN_RESONANCE, "smoothing_Hz": SMOOTH_HZ,
        "summary": summary,
        "cases": [{"amplitudes": describe(runs[k]), "condition": condition_of(runs[k]),
                   **{axis: {q: v for q, v in e.items() if q not in ("f", "T")} for axis, e in a.items()}}
                  for k, a in analysed.items()],
    })

    # Time histories (decimated to 5 ms) of the plotted cases
    if histories:
        cols, data = ["time_s"], [None]
        for k, h in histories.items():
            for name in ("platform.x", "platform.y", "platform.theta", "platform.vx", "platform.vy", "platform.omega"):
                cols.append(f"{name} | {describe(runs[k])}".replace(",", ";"))
                data.append(h[name][::5])
        data[0] = next(iter(histories.values()))["time"][::5]
        common.write_csv(out / "time_histories.csv", cols, np.column_stack(data))

    plots(out, args, groups, runs, analysed, failed, histories, dwell_rows, hann, summary, f_end, duration)
    say(f"wrote {common.rel(out)}/ in {say.elapsed():.1f} s")
    problems = []
    for axis in ("x", "y", "theta"):
        if summary["single"][axis].get("f_res") is None:
            problems.append(f"no single-direction result for {axis}")
    if problems:
        say("FAILED: " + "; ".join(problems))
        return 1
    return 0


def plots(out, args, groups, runs, analysed, failed, histories, dwell_rows, hann, summary, f_end, duration):
    plt = common.pyplot()
    commit = not args.quick

    def curve(amps, axis):
        return analysed.get(key(amps), {}).get(axis, {})

    # Transmissibility by excitation type, one row per direction (Figs. 10, 14a, 18)
    type_groups = [g for g in groups if g[0].startswith("types")]
    ncol = 1 if args.quick else 3
    fig, axes = plt.subplots(3, ncol, figsize=(3.4 * ncol + 0.6, 7.4), constrained_layout=True, squeeze=False)
    per_axis = {"y": 0, "x": 1, "theta": 2}
    col_count = {"y": 0, "x": 0, "theta": 0}
    for gid, axis, title, curves in type_groups:
        ax = axes[per_axis[axis], col_count[axis]]
        col_count[axis] += 1
        for lab, amps in curves:
            e = curve(amps, axis)
            if "f" in e:
                ax.semilogy(e["f"], e["T"], label=f"{lab}: res {e['f_res']:.2f}, iso {e['f_iso']:.1f} Hz")
            elif key(amps) in failed:
                ax.plot([], [], " ", label=f"{lab}: left range at {failed[key(amps)]['sweep_frequency_Hz']:.1f} Hz")
        ax.axhline(1, color="k", lw=0.6)
        ax.set_title(f"{title} (FFT ratio)")
        ax.set_xlim(0, 0.95 * f_end)
        ax.set_ylim(5e-3, 30)
        ax.legend(loc="lower left")
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel(f"{common.AXIS_LABEL[axis]} transmissibility")
    common.save_figure(fig, out, "fig_sweep_transmissibility.png", figure_copy=commit)
    plt.close(fig)

    # Amplitude effects (Figs. 12, 16, 20)
    eff = [g for g in groups if g[0].startswith("effect")]
    if eff:
        fig, axes = plt.subplots(3, 4, figsize=(13, 7.6), constrained_layout=True)
        count = {"y": 0, "x": 0, "theta": 0}
        for gid, axis, title, curves in eff:
            ax = axes[per_axis[axis], count[axis]]
            count[axis] += 1
            for lab, amps in curves:
                e = curve(amps, axis)
                if "f" in e:
                    ax.semilogy(e["f"], e["T"], label=f"{lab}: iso {e['f_iso']:.1f} Hz")
                elif key(amps) in failed:
                    ax.plot([], [], " ", label=f"{lab}: left range at {failed[key(amps)]['sweep_frequency_Hz']:.1f} Hz")
            ax.axhline(1, color="k", lw=0.6)
            ax.set_title(title)
            ax.set_ylim(5e-3, 30)
            ax.set_xlim(0, 0.95 * f_end)
            ax.legend(loc="lower left")
            ax.set_xlabel("frequency (Hz)")
            ax.set_ylabel(f"{common.AXIS_LABEL[axis]} transmissibility")
        common.save_figure(fig, out, "fig_sweep_amplitude_effects.png")
        plt.close(fig)

    # Time histories and phase diagrams, paired as in the paper
    pairs = {"y": [("X-Y-θ", "X-Y"), ("Y-θ", "Y")], "x": [("X-Y-θ", "X"), ("X-θ", "X-Y")],
             "theta": [("X-Y-θ", "X-θ"), ("Y-θ", "θ")]}
    if args.quick:
        pairs = {"y": [("X-Y-θ", "Y")], "x": [("X-Y-θ", "X")], "theta": [("X-Y-θ", "θ")]}
    figs = {"time": plt.subplots(3, len(pairs["y"]), figsize=(10 if not args.quick else 5.5, 7.4),
                                 constrained_layout=True, squeeze=False),
            "phase": plt.subplots(3, len(pairs["y"]), figsize=(7 if not args.quick else 4.5, 8),
                                  constrained_layout=True, squeeze=False)}
    vel = {"x": "platform.vx", "y": "platform.vy", "theta": "platform.omega"}
    for axis, plist in pairs.items():
        for j, pair in enumerate(plist):
            for lab in pair:
                amps = amps_for(lab, axis, MIDDLE[axis], FIXED[axis]) if not args.quick else (
                    dict(THREE_DIRECTION) if lab == "X-Y-θ" else {axis: MIDDLE[axis]})
                h = histories.get(key(amps))
                u, s = UNIT[axis]
                vu, vs = VUNIT[axis]
                if h is None:
                    note = "left range" if key(amps) in failed else "not run"
                    figs["time"][1][per_axis[axis], j].plot([], [], " ", label=f"{lab}: {note}")
                    continue
                d = h[f"platform.{axis}"] - (h["platform.y"][0] if axis == "y" else 0.0)
                figs["time"][1][per_axis[axis], j].plot(h["time"], d * s, lw=0.3, label=f"{lab} ({describe(amps)})")
                figs["phase"][1][per_axis[axis], j].plot(d[::3] * s, h[vel[axis]][::3] * vs, lw=0.2, label=lab)
            ta = figs["time"][1][per_axis[axis], j]
            ta.set_xlabel("time (s)  [sweep frequency = f_end · t / T]")
            ta.set_ylabel(f"platform {common.AXIS_LABEL[axis]} ({u}) about equilibrium")
            ta.legend(loc="upper right")
            pa = figs["phase"][1][per_axis[axis], j]
            pa.set_xlabel(f"{common.AXIS_LABEL[axis]} displacement ({u})")
            pa.set_ylabel(f"{common.AXIS_LABEL[axis]} velocity ({vu})")
            pa.legend(loc="upper right")
            pa.set_title(f"phase diagram {common.AXIS_LABEL[axis]}: {' vs '.join(pair)}")
            ta.set_title(f"{common.AXIS_LABEL[axis]} response: {' vs '.join(pair)}")
    common.save_figure(figs["time"][0], out, "fig_sweep_time_histories.png")
    common.save_figure(figs["phase"][0], out, "fig_phase_diagrams.png", figure_copy=commit)
    plt.close(figs["time"][0])
    plt.close(figs["phase"][0])

    # FFT ratio against sine dwell
    cases = [("Y", "y", {"y": MIDDLE["y"]}), ("X", "x", {"x": MIDDLE["x"]}), ("θ", "theta", {"theta": MIDDLE["theta"]})]
    rows_ = [("single", None), ("X-Y-θ", dict(THREE_DIRECTION))]
    if not args.quick:
        rows_.append(("X-Y-θ, θ 0.1 rad", dict(NONLINEAR)))
    fig, axes = plt.subplots(len(rows_), 3, figsize=(11, 3.0 * len(rows_) + 0.3), constrained_layout=True,
                             squeeze=False)
    for j, (label, axis, amps) in enumerate(cases):
        for i, (case_label, case_amps) in enumerate(rows_):
            if case_amps is None:
                case_label, case_amps = label, amps
            ax = axes[i, j]
            e = curve(case_amps, axis)
            if "f" in e:
                ax.semilogy(e["f"], e["T"], color="C0", label=f"FFT ratio of the sweep (res {e['f_res']:.2f} Hz)")
            if i == 0 and axis == "y" and hann:
                ax.semilogy(hann["f"], hann["T"], color="C2", lw=0.7,
                            label=f"FFT, Hann window (peak {hann['T_peak']:.2f})")
            pts = sorted((r[2], r[3], r[4]) for r in dwell_rows if r[0] == case_label and r[1] == axis)
            if pts:
                p = np.array(pts)
                d = summary["dwell"].get(case_label if i == 0 else f"{case_label}:{label}", {})
                ax.semilogy(p[:, 0], p[:, 1], "o", ms=2.5, color="C3",
                            label=f"dwell, 1st harmonic (res {d.get('f_res', float('nan')):.2f} Hz)")
                ax.semilogy(p[:, 0], p[:, 2], "x", ms=2.5, color="C1", label="dwell, half peak-to-peak")
            ax.axhline(1, color="k", lw=0.6)
            ax.set_xlim(0, 0.95 * f_end)
            ax.set_ylim(5e-3, 100 if i == 2 else 30)
            ax.set_title(f"{label} transmissibility, {case_label}" if i == 0 else
                         f"{label}, {describe(case_amps)}")
            ax.set_xlabel("frequency (Hz)")
            ax.legend(loc="lower left")
    common.save_figure(fig, out, "fig_fft_vs_dwell.png", figure_copy=commit)
    plt.close(fig)

    # Starting isolation frequency against amplitude (cf. Fig. 14b)
    if not args.quick:
        fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.0), constrained_layout=True)
        for j, axis in enumerate(("y", "x", "theta")):
            ax = axes[j]
            for c in COND_ORDER[axis]:
                xs, ys = [], []
                for lv in LEVELS[axis]:
                    e = curve(amps_for(c, axis, lv, FIXED[axis]), axis)
                    xs.append(lv * (1e3 if axis != "theta" else 1))
                    ys.append(e.get("f_iso", np.nan))
                ax.plot(xs, ys, "o-", label=c)
            ax.set_xlabel(f"{common.AXIS_LABEL[axis]} amplitude ({UNIT[axis][0]})")
            ax.set_ylabel("starting isolation frequency (Hz)")
            ax.set_title(f"{common.AXIS_LABEL[axis]} direction (missing point: left range)")
            ax.legend()
        common.save_figure(fig, out, "fig_isolation_start.png", figure_copy=commit)
        plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
