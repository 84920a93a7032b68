"""Study 4 (paper Section 4.1, Table 1): the FMU's fixed-step RK4 (the paper's method) and its
adaptive Dormand-Prince 5(4) method against a tight adaptive reference, with the paper's metrics
(Eqs. 14-18) on the transmissibility curves of the three-direction sweep (X 0.35 mm, Y 0.225 mm,
θ 0.01 rad, 0-30 Hz over 60 s, the case of the paper's Fig. 8), plus the time-domain error and the
wall time of each run, so a user sees what accuracy costs.

The paper compares RK4 with ADAMS (two different models and solvers); here the model is the same
and only the integration changes, so the metrics measure integration error alone.

Metrics, exactly as the paper defines them (test = the solver setting, ref = the reference; f_p is
the frequency of the dominant resonance peak of each transmissibility curve T, N the number of
frequency samples):
    Eq. (14)  Δf_p = |f_p^test - f_p^ref|
    Eq. (15)  δf_p (%) = Δf_p / f_p^ref × 100%
    Eq. (16)  e_A (%) = |T^test(f_p) - T^ref(f_p)| / T^ref(f_p) × 100%
    Eq. (17)  RMSE = sqrt( (1/N) Σ_i [T^test(f_i) - T^ref(f_i)]² )
    Eq. (18)  NRMSE = RMSE / (max(T^ref) - min(T^ref)) × 100%
T is the FFT ratio of study 3 (no window, 0.1 Hz moving average, 0.5 Hz to 0.95 fEnd; peaks above
0.8 Hz); for runs with a coarser output the reference is subsampled to the same times, so both
curves share their samples and FFT bins. Δf_p is resolved only to the FFT
bin, 1/duration (0.017 Hz). In Eq. (16) each curve is
read at its own peak.

Settings: reference `solver.method = DormandPrince45`, `relativeTolerance = 1e-12`,
`absoluteTolerance = 1e-14` at 1 ms output. RK4 (`solver.method = RungeKutta4`) with `fixedStep`
8, 4, 2, 1, 0.5, 0.25, 0.125 ms (the communication step is max(step, 1 ms); each communication step
is split into equal RK4 steps no larger than fixedStep). DOPRI45 at its default tolerance (1e-8)
at 1 ms output, and at 10 ms output (so that its step is not capped by the communication step)
with relativeTolerance 1e-4, 1e-6, 1e-8. Wall time: the simulate_fmu call as run (fmpy's per-step
overhead included) and the same settings at 100 ms communication steps (mostly solver work).

    python examples/solver_accuracy.py [--quick] [--fmi 2|3]

--quick: a 15 s sweep to 15 Hz, RK4 at 8/4/2/1 ms and the default adaptive method.
Writes examples/out/solver_accuracy[-quick]/: metrics.csv, results.json, fig_solver_accuracy.png.
"""

import sys

import numpy as np

import common

STUDY = "solver_accuracy"
AMPS = {"x": 0.35e-3, "y": 0.225e-3, "theta": 0.01}
F_LO, F_MIN_PEAK, SMOOTH_HZ = 0.5, 0.8, 0.1
REFERENCE = {"solver.method": 1, "solver.relativeTolerance": 1e-12, "solver.absoluteTolerance": 1e-14}


def settings(quick):
    rk4_steps = [8e-3, 4e-3, 2e-3, 1e-3] if quick else [8e-3, 4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4]
    out = [(f"RK4 h = {h * 1e3:g} ms", "RK4", h, max(h, 1e-3), {"solver.method": 2, "solver.fixedStep": h})
           for h in rk4_steps]
    out.append(("DOPRI45 rtol 1e-8 (default), 1 ms output", "DOPRI45", 1e-8, 1e-3, {"solver.method": 1}))
    if not quick:
        for rtol in (1e-4, 1e-6, 1e-8):
            out.append((f"DOPRI45 rtol {rtol:g}, 10 ms output", "DOPRI45", rtol, 1e-2,
                        {"solver.method": 1, "solver.relativeTolerance": rtol, "solver.absoluteTolerance": rtol * 1e-2}))
    return out


def curves(result, f_end, duration):
    t = result["time"]
    base = common.base_motion(t, AMPS, 0.0, f_end, duration)
    width = max(1, round(SMOOTH_HZ * duration))
    outc = {}
    for axis in ("y", "x", "theta"):
        d = np.asarray(result[f"platform.{axis}"], dtype=float) - (result["platform.y"][0] if axis == "y" else 0.0)
        f, T = common.fft_transmissibility(t, base[axis], d, F_LO, 0.95 * f_end)
        outc[axis] = (f, common.smooth(T, width), d)
    return outc


def main(argv=None):
    args = common.parse_args(__doc__, argv)
    say = common.Progress(STUDY)
    out = common.out_dir(args, STUDY)
    path = common.fmu_path(args.fmi)
    fmu = common.extract_fmu(path)
    duration, f_end = (15.0, 15.0) if args.quick else (60.0, 30.0)
    outputs = ["platform.x", "platform.y", "platform.theta"]
    say(f"FMU {common.rel(path)}: three-direction sweep ({'; '.join(f'{k} {v:g}' for k, v in AMPS.items())}) "
        f"0-{f_end:g} Hz over {duration:g} s")
    ref, ref_wall = common.simulate(fmu, AMPS, 0.0, f_end, duration, extra=REFERENCE, outputs=outputs)
    ref_c = curves(ref, f_end, duration)
    ref_sub = {1: ref_c}
    _, ref_wall100 = common.simulate(fmu, AMPS, 0.0, f_end, duration, interval=0.1, extra=REFERENCE,
                                     outputs=["platform.y"])
    say(f"reference DOPRI45 rtol 1e-12 atol 1e-14: {ref_wall:.2f} s at 1 ms output, {ref_wall100:.2f} s at 100 ms")
    rows, records = [], []
    for label, method, param, interval, extra in settings(args.quick):
        try:
            r, wall = common.simulate(fmu, AMPS, 0.0, f_end, duration, interval=interval, extra=extra, outputs=outputs)
            _, wall100 = common.simulate(fmu, AMPS, 0.0, f_end, duration, interval=0.1, extra=extra,
                                         outputs=["platform.y"])
        except common.SweepFailed as e:
            say(f"{label}: FAILED ({e})")
            records.append({"label": label, "failed": str(e)})
            continue
        c = curves(r, f_end, duration)
        # Compare at the run's own output times (multiples of 1 ms, all on the reference's grid): the
        # reference is subsampled the same way, so both FFTs have the same samples and bins and the
        # difference is the integration error alone.
        stride = int(round(interval / 1e-3))
        if stride not in ref_sub:
            sub = {name: np.asarray(ref[name])[::stride] for name in ["time"] + outputs}
            ref_sub[stride] = curves(sub, f_end, duration)
        ref_c = ref_sub[stride]
        rec = {"label": label, "method": method, "parameter": param, "output_interval": interval,
               "wall_s": wall, "wall_100ms_s": wall100, "axes": {}}
        parts = []
        for axis in ("y", "x", "theta"):
            f, T, d = c[axis]
            fr, Tr, dr = ref_c[axis]
            m = common.paper_metrics(f, T, Tr, F_MIN_PEAK)
            err = float(np.max(np.abs(d - dr)))
            m["max_abs_error"] = err
            m["max_abs_error_rel"] = err / float(np.max(np.abs(dr)))
            rec["axes"][axis] = m
            rows.append([label, method, param, interval, axis, m["f_peak_test"], m["delta_fp_Hz"], m["delta_fp_pct"],
                         m["e_A_pct"], m["RMSE"], m["NRMSE_pct"], err, m["max_abs_error_rel"], wall, wall100])
            parts.append(f"{common.AXIS_LABEL[axis]}: e_A {m['e_A_pct']:.1e}%, RMSE {m['RMSE']:.1e}, "
                         f"NRMSE {m['NRMSE_pct']:.1e}%, Δf_p {m['delta_fp_Hz']:.3f} Hz, max err {m['max_abs_error_rel']:.1e}")
        records.append(rec)
        say(f"{label:42s} {wall:5.2f} s ({wall100:.2f} s at 100 ms): " + "; ".join(parts))

    # Convergence of RK4: error ratio per halving of the step.
    rk4 = [r for r in records if r.get("method") == "RK4"]
    convergence = []
    for a, b in zip(rk4, rk4[1:]):
        ratios = {axis: a["axes"][axis]["max_abs_error"] / b["axes"][axis]["max_abs_error"] for axis in ("y", "x", "theta")}
        rmse = {axis: a["axes"][axis]["RMSE"] / b["axes"][axis]["RMSE"] for axis in ("y", "x", "theta")}
        convergence.append({"from": a["label"], "to": b["label"], "max_error_ratio": ratios, "RMSE_ratio": rmse})
        say(f"  {a['label']} -> {b['label']}: time-domain error falls x" +
            ", x".join(f"{v:.1f} ({common.AXIS_LABEL[k]})" for k, v in ratios.items()) +
            "; RMSE x" + ", x".join(f"{v:.1f}" for v in rmse.values()))

    common.write_csv(out / "metrics.csv", ["setting", "method", "step_or_rtol", "output_interval_s", "axis",
                                           "f_peak_Hz", "delta_fp_Hz", "delta_fp_pct", "e_A_pct", "RMSE", "NRMSE_pct",
                                           "max_abs_error (m or rad)", "max_abs_error_rel", "wall_s", "wall_100ms_s"], rows)
    ref_peaks = {axis: common.resonance_and_isolation(ref_c[axis][0], ref_c[axis][1], F_MIN_PEAK) for axis in ref_c}
    common.write_json(out / "results.json", {
        "study": STUDY, "quick": args.quick, **common.fmu_fingerprint(path),
        "sweep": {"amplitudes": AMPS, "f_end": f_end, "duration": duration},
        "reference": {"settings": REFERENCE, "wall_s": ref_wall, "wall_100ms_s": ref_wall100,
                      "peaks": {a: {"f_res": p[0], "T_peak": p[1], "f_iso": p[2]} for a, p in ref_peaks.items()}},
        "runs": records, "rk4_convergence": convergence,
        "paper_table_1_rk4_vs_adams": {"Y": {"delta_fp_Hz": 0.10, "delta_fp_pct": 4.08, "e_A_pct": 4.35, "RMSE": 0.008,
                                             "NRMSE_pct": 1.21},
                                       "X": {"delta_fp_Hz": 0.16, "delta_fp_pct": 4.36, "e_A_pct": 4.79, "RMSE": 0.012,
                                             "NRMSE_pct": 1.82},
                                       "θ": {"delta_fp_Hz": 0.13, "delta_fp_pct": 4.25, "e_A_pct": 3.30, "RMSE": 0.006,
                                             "NRMSE_pct": 1.14}},
    })

    plt = common.pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.5, 3.4), constrained_layout=True)
    ok = [r for r in records if "axes" in r]
    for axis, marker in (("y", "o"), ("x", "s"), ("theta", "^")):
        rk = [r for r in ok if r["method"] == "RK4"]
        a1.loglog([r["parameter"] * 1e3 for r in rk], [r["axes"][axis]["max_abs_error_rel"] for r in rk], marker + "-",
                  label=f"RK4, {common.AXIS_LABEL[axis]}")
        a2.loglog([r["wall_s"] for r in ok], [r["axes"][axis]["NRMSE_pct"] for r in ok], marker, ls="none",
                  label=common.AXIS_LABEL[axis])
    hs = np.array([r["parameter"] * 1e3 for r in ok if r["method"] == "RK4"])
    if len(hs):
        e0 = max(r["axes"]["x"]["max_abs_error_rel"] for r in ok if r["method"] == "RK4")
        a1.loglog(hs, e0 * (hs / hs.max()) ** 4, "k--", lw=0.7, label="slope 4")
    for r in ok:
        if r["method"] == "DOPRI45" and "default" in r["label"]:
            a1.axhline(r["axes"]["y"]["max_abs_error_rel"], color="0.6", lw=0.6, ls=":")
        a2.annotate(r["label"].replace(" (default), 1 ms output", "").replace(", 10 ms output", " @10ms")
                    .replace(", 1 ms output", ""), (r["wall_s"], r["axes"]["y"]["NRMSE_pct"]), fontsize=5.5,
                    xytext=(3, 2), textcoords="offset points")
    from matplotlib.ticker import NullFormatter

    for ax in (a1, a2):
        ax.xaxis.set_minor_formatter(NullFormatter())
    a1.set_xlabel("RK4 step (ms)")
    a1.set_ylabel("max |error| / max |response| (time domain)")
    a1.set_title("RK4 against the tight adaptive reference (dotted: DOPRI45 default, Y)")
    a1.legend()
    a2.set_xlabel("wall time of the simulate_fmu call (s)")
    a2.set_ylabel("NRMSE of transmissibility (%)  [Eq. 18]")
    a2.set_title("What accuracy costs (paper's RK4 vs ADAMS: 1.1-1.8%)")
    a2.legend()
    common.save_figure(fig, out, "fig_solver_accuracy.png", figure_copy=not args.quick)
    plt.close(fig)
    say(f"wrote {common.rel(out)}/ in {say.elapsed():.1f} s")
    if any("failed" in r for r in records):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
