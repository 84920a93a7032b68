"""What leg mass does (issue 8, MODEL.md §9): the paper treats its legs as massless (its structure
weighs 5.99 % of the payload). The FMU can give each rod a mass (`rodMass1`, `rodMass2`: uniform
slender bars, exact Lagrangian equations on the moving, turning base). This study compares, by
sine dwell through fmpy, the massless model with:

  1 g rods            1 g per rod (MODEL.md §9's multibody case; 8 g in all, 0.7 % of the payload)
  ... trimmed         the same with the payload reduced until the platform sits at the massless
                      model's static deflection again (see below)
  structure on rods   the paper's whole structure mass, 5.99 % of the payload = 65.1 g, on the
                      eight rods in proportion to their length (7.5 g per rod 1, 8.8 g per rod 2):
                      an upper bound, since part of it is the platform's, which moves with the payload
  ... trimmed         the same rods with the payload reduced until the platform sits at the
                      massless model's static deflection again, the way a user would re-tune the
                      payload to stay at the quasi-zero-stiffness point; this separates what the
                      rods' inertia does from what their weight does (it moves the equilibrium
                      along the QZS curve)

For each: the static deflection, the natural frequencies (the FMU's own Model Exchange
linearisation, dampers off), the direct transmissibilities X->X, Y->Y, theta->theta and the
cross-coupled responses pitch-from-horizontal (platform theta per base X, rad/m) and
horizontal-from-pitch (platform X per base theta, m/rad) as complex first-harmonic ratios: their
magnitude and their in-phase part, whose sign says whether the platform pitches with or against
the base's horizontal motion.

    python examples/leg_mass.py [--quick] [--fmi 2|3]

--quick: 3 frequencies and a shorter settling time (seconds).
Writes examples/out/leg_mass[-quick]/: dwell.csv, results.json, leg_mass.png.
"""

import math
import sys

import numpy as np

import common

STUDY = "leg_mass"
MM = 1e-3
STRUCTURE_FRACTION = 0.0599  # the paper, Section 2: structure mass / payload mass
AMPLITUDES = {"x": 0.4 * MM, "y": 0.225 * MM, "theta": 0.01}  # X as in MODEL.md §9, Y and theta the paper's
COUPLING_CHECK_HZ = 3.0  # MODEL.md §9: pitch from 0.4 mm of horizontal base motion at 3 Hz


def structure_rods(payload, l1, l2):
    """The paper's structure mass spread over the four legs' rods in proportion to their length."""
    per_leg = STRUCTURE_FRACTION * payload / 4.0
    return per_leg * l1 / (l1 + l2), per_leg * l2 / (l1 + l2)


def static_deflection(fmi, values):
    """Relative pose (qx, qy, qtheta) at the FMU's static equilibrium for these start values."""
    inst = common.Instance(fmi)
    try:
        inst.enter_init(values)
        return inst.get(["deflection.x", "deflection.y", "deflection.theta"])
    finally:
        inst.free()


def trimmed_payload(fmi, rods, target_qy):
    """The payload mass at which the platform with these rods sits at `target_qy` (bisection on
    the static deflection, which grows monotonically with the load)."""
    low, high = 0.5, 1.2
    for _ in range(40):
        mid = 0.5 * (low + high)
        qy = static_deflection(fmi, {**rods, "m": mid})[1]
        low, high = (mid, high) if qy > target_qy else (low, mid)
    return 0.5 * (low + high)


def complex_dwell(fmu, frequency, axis, amplitude, settle, periods, extra):
    """Steady-state complex first harmonics of the platform's X and theta (and Y) per unit base
    amplitude under a harmonic base motion along `axis`."""
    n_periods = max(periods, math.ceil(1.5 * frequency))
    window = n_periods / frequency
    interval = min(1e-3, 1.0 / (frequency * 40))
    stop = settle + window
    result, _ = common.simulate(fmu, {axis: amplitude}, frequency, frequency, 1.0, stop_time=stop,
                                interval=interval, extra=extra,
                                outputs=["platform.x", "platform.y", "platform.theta"])
    t = result["time"]
    late = t >= stop - window - 0.5 * interval
    return {a: common.complex_fundamental(t[late], np.asarray(result[f"platform.{a}"][late], float),
                                          frequency) / amplitude
            for a in common.AXES}


def main(argv=None):
    args = common.parse_args(__doc__, argv)
    progress = common.Progress(STUDY)
    folder = common.out_dir(args, STUDY)
    path = common.fmu_path(args.fmi)
    fmu = common.extract_fmu(path)
    md, variables = common.model_variables(path)
    start = {name: float(v.start) for name, v in variables.items() if v.start is not None and v.type in ("Real", "Float64")}
    payload, l1, l2 = start["m"], start["l1"], start["l2"]

    m1, m2 = structure_rods(payload, l1, l2)
    structure = {"rodMass1": m1, "rodMass2": m2}
    massless_q = static_deflection(args.fmi, {})
    progress(f"structure mass {STRUCTURE_FRACTION * payload * 1e3:.1f} g on the rods: "
             f"{m1 * 1e3:.2f} g per rod 1, {m2 * 1e3:.2f} g per rod 2")
    one_gram = {"rodMass1": 1e-3, "rodMass2": 1e-3}
    trimmed = trimmed_payload(args.fmi, structure, massless_q[1])
    trimmed_one_gram = trimmed_payload(args.fmi, one_gram, massless_q[1])
    progress(f"payload trimmed to {trimmed_one_gram:.4f} kg (1 g rods) and {trimmed:.4f} kg (structure) "
             f"from {payload:.4f} kg to keep qy = {massless_q[1] * 1e3:.4f} mm")
    cases = {
        "massless": {},
        "1 g rods": one_gram,
        "1 g rods, payload trimmed": {**one_gram, "m": trimmed_one_gram},
        "structure on rods": structure,
        "structure on rods, payload trimmed": {**structure, "m": trimmed},
    }

    if args.quick:
        frequencies = np.array([1.5, 3.0, 8.0])
        settle, periods = 3.0, 4
    else:
        frequencies = np.unique(np.round(np.geomspace(0.6, 25.0, 30), 3))
        frequencies = np.union1d(frequencies, [COUPLING_CHECK_HZ])
        settle, periods = 6.0, 6
    fmi2_path = common.fmu_path("2")

    summary = {"fmu": common.fmu_fingerprint(path), "structure_rod_masses_kg": [m1, m2],
               "trimmed_payload_kg": {"1 g rods": trimmed_one_gram, "structure on rods": trimmed},
               "amplitudes": AMPLITUDES, "cases": {}}
    rows = []
    curves = {}
    for name, values in cases.items():
        q = static_deflection(args.fmi, values)
        natural = common.linearised_frequencies(fmi2_path, values)
        progress(f"{name}: qy {q[1] * 1e3:.4f} mm, natural frequencies "
                 + ", ".join(f"{f:.4f}" for f in natural) + " Hz")
        response = {axis: [] for axis in common.AXES}
        for f in frequencies:
            for axis in common.AXES:
                response[axis].append(complex_dwell(fmu, f, axis, AMPLITUDES[axis], settle, periods, values))
        curves[name] = response
        for k, f in enumerate(frequencies):
            rows.append([name, f,
                         abs(response["x"][k]["x"]), abs(response["y"][k]["y"]), abs(response["theta"][k]["theta"]),
                         abs(response["x"][k]["theta"]), response["x"][k]["theta"].real,
                         abs(response["theta"][k]["x"]), response["theta"][k]["x"].real])
        at = int(np.argmin(np.abs(frequencies - COUPLING_CHECK_HZ)))
        summary["cases"][name] = {
            "start_values": values,
            "static_qy_mm": q[1] * 1e3,
            "natural_frequencies_hz": natural,
            "peak_hz": {axis: float(frequencies[int(np.argmax([abs(r[axis]) for r in response[axis]]))])
                        for axis in common.AXES},
            "peak_transmissibility": {axis: float(max(abs(r[axis]) for r in response[axis])) for axis in common.AXES},
            "pitch_per_base_x_at_hz": float(frequencies[at]),
            "pitch_per_base_x_in_phase_rad_per_m": response["x"][at]["theta"].real,
            "pitch_per_base_x_magnitude_rad_per_m": abs(response["x"][at]["theta"]),
            "x_per_base_theta_in_phase_m_per_rad": response["theta"][at]["x"].real,
        }
        c = summary["cases"][name]
        progress(f"{name}: at {frequencies[at]:g} Hz pitch per base X = {c['pitch_per_base_x_in_phase_rad_per_m']:+.4f} rad/m "
                 f"in phase (|.| {c['pitch_per_base_x_magnitude_rad_per_m']:.4f}); peaks "
                 + ", ".join(f"{a} {c['peak_transmissibility'][a]:.2f} at {c['peak_hz'][a]:g} Hz" for a in common.AXES))

    common.write_csv(folder / "dwell.csv",
                     ["case", "frequency_hz", "T_xx", "T_yy", "T_tt", "abs_theta_per_base_x_rad_per_m",
                      "re_theta_per_base_x_rad_per_m", "abs_x_per_base_theta_m_per_rad", "re_x_per_base_theta_m_per_rad"],
                     rows)
    common.write_json(folder / "results.json", summary)

    plt = common.pyplot()
    fig, axes = plt.subplots(2, 3, figsize=(11, 6.2))
    styles = {"massless": ("k", "-"), "1 g rods": ("C0", "--"), "1 g rods, payload trimmed": ("C0", ":"),
              "structure on rods": ("C3", "-"), "structure on rods, payload trimmed": ("C3", ":")}
    for name, response in curves.items():
        color, line = styles[name]
        kw = dict(color=color, linestyle=line, label=name, marker=".", markersize=3)
        for col, axis in enumerate(common.AXES):
            axes[0, col].loglog(frequencies, [abs(r[axis]) for r in response[axis]], **kw)
        axes[1, 0].loglog(frequencies, [abs(r["theta"]) for r in response["x"]], **kw)
        axes[1, 1].semilogx(frequencies, [r["theta"].real for r in response["x"]], **kw)
        axes[1, 2].loglog(frequencies, [abs(r["x"]) for r in response["theta"]], **kw)
    for col, axis in enumerate(common.AXES):
        label = common.AXIS_LABEL[axis]
        axes[0, col].set_title(f"{label} → {label} transmissibility")
        axes[0, col].axhline(1.0, color="0.6", linewidth=0.6)
    axes[1, 0].set_title("pitch from horizontal base motion |θ / X_base| (rad/m)")
    axes[1, 1].set_title("... its in-phase part Re(θ / X_base) (rad/m)")
    axes[1, 1].axhline(0.0, color="0.6", linewidth=0.6)
    axes[1, 2].set_title("horizontal from base pitch |X / θ_base| (m/rad)")
    for ax in axes.flat:
        ax.set_xlabel("frequency (Hz)")
        ax.grid(True, which="both", linewidth=0.3)
    axes[0, 0].legend()
    fig.suptitle("Leg mass against the massless legs (sine dwell through the FMU)")
    fig.tight_layout()
    common.save_figure(fig, folder, "leg_mass.png", figure_copy=not args.quick)
    progress(f"wrote {common.rel(folder)} ({progress.elapsed():.0f} s)")
    return summary


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
