"""Study 1 (paper Section 3.1, Figs. 4-5): the static force-displacement curve and stiffness in Y
from the built FMU, the QZS plateau and the (0.5, 10.57 N) point, and the effect of each hinge
stiffness k1, k2, k3.

Statics through fmpy only: one low-level instance; for each imposed relative pose (qx = qt = 0,
qy = -Ycomp·h0, velocities 0, `startAtEquilibrium = false`) the load outputs `base.fx/.fy/.torque`
are read in initialization mode, where the base is at rest at zero pose and no damper moves, so
the load on the base is minus the elastic force on the platform: Fy = -dV/dqy = -base.fy (the
paper's compression force, Eq. 13). The FMU does not export stiffness: the stiffness here is the
central difference Ky = -dFy/dqy = (Fy(qy - d) - Fy(qy + d)) / (2 d) with d = 1 µm, and the 3x3
stiffness matrix at the static equilibrium the same way from all three load outputs.

    python examples/static_stiffness.py [--quick] [--fmi 2|3]

Writes examples/out/static_stiffness[-quick]/: force_displacement.csv, hinge_effects.csv,
results.json, fig_static_qzs.png, fig_static_hinges.png.
"""

import sys

import numpy as np

import common

STUDY = "static_stiffness"
D = 1e-6  # central-difference step (m)
# Hinge stiffness values in the paper's units, scaled by MODEL.md's one factor. The paper's text
# names k2 = 4.0 and 4.5 and the QZS set 4.5 / 1.5 / 1.1; the other values are chosen around them.
HINGE_VALUES = {
    "k1": [3.5, 4.0, 4.5, 5.0, 5.5],
    "k2": [0.5, 1.5, 2.5, 3.5, 4.0, 4.5],
    "k3": [0.5, 0.8, 1.1, 1.4, 1.7],
}
HINGE_VALUES_QUICK = {"k1": [3.5, 4.5, 5.5], "k2": [1.5, 2.5, 4.5], "k3": [0.5, 1.1, 1.7]}


def force_curve(probe, ycomp, h0):
    """Fy (N) and Ky (N/m) along qx = qt = 0 at the given compressions."""
    fy = np.array([-probe.grad((0.0, -y * h0, 0.0))[1] for y in ycomp])
    up = np.array([-probe.grad((0.0, -y * h0 + D, 0.0))[1] for y in ycomp])
    down = np.array([-probe.grad((0.0, -y * h0 - D, 0.0))[1] for y in ycomp])
    return fy, (down - up) / (2 * D)


def stiffness_matrix(probe, q):
    """d²V/dq² at q by central differences of the FMU's generalised forces (symmetrised)."""
    K = np.zeros((3, 3))
    for j in range(3):
        e = np.zeros(3)
        e[j] = D
        K[:, j] = (probe.grad(np.add(q, e)) - probe.grad(np.subtract(q, e))) / (2 * D)
    return 0.5 * (K + K.T)


def interval_where(x, mask):
    """The contiguous run of x where mask holds that contains the minimum-stiffness point."""
    idx = np.nonzero(mask)[0]
    if len(idx) == 0:
        return float("nan"), float("nan")
    runs = np.split(idx, np.nonzero(np.diff(idx) > 1)[0] + 1)
    best = max(runs, key=len)
    return float(x[best[0]]), float(x[best[-1]])


def main(argv=None):
    args = common.parse_args(__doc__, argv)
    say = common.Progress(STUDY)
    out = common.out_dir(args, STUDY)
    path = common.fmu_path(args.fmi)
    say(f"FMU {common.rel(path)}, output {common.rel(out)}")
    inst = common.Instance(args.fmi, path)
    h0 = inst.start("h0")
    m, g, inertia = inst.start("m"), inst.start("g"), inst.start("I")
    k_default = {k: inst.start(k) for k in ("k1", "k2", "k3")}
    scale = k_default["k1"] / common.PAPER_K[0]
    failures = []

    # Static equilibrium from the FMU itself (default start: at equilibrium, at rest).
    inst.enter_init({})
    q_eq = inst.get(["deflection.x", "deflection.y", "deflection.theta"])
    fy_eq = inst.get(["base.fy"])[0]
    inst.fmu.exitInitializationMode()
    say(f"static equilibrium: q = ({q_eq[0]:.3e} m, {q_eq[1] * 1e3:.5f} mm, {q_eq[2]:.3e} rad), "
        f"Ycomp = {-q_eq[1] / h0:.6f}, base.fy = {fy_eq:.6f} N (-m g = {-m * g:.6f})")

    probe = common.PoseProbe(inst)
    # MODEL.md §7 force table, exactly at its points.
    table = []
    for yc, expected in common.MODEL_FY_TABLE.items():
        fy = -probe.grad((0.0, -yc * h0, 0.0))[1]
        table.append({"Ycomp": yc, "Fy_fmu": fy, "Fy_model_md": expected, "rel_error": fy / expected - 1})
    worst = max(abs(r["rel_error"]) for r in table)
    say("MODEL.md §7 force table: " + ", ".join(f"{r['Ycomp']:.1f}: {r['Fy_fmu']:.6f}" for r in table))
    say(f"  largest relative difference to MODEL.md {worst:.1e} (the table has 7 digits)")
    if worst > 1e-6:
        failures.append(f"force table differs from MODEL.md by {worst:.2e}")

    q_mixed, grad_mixed = common.MODEL_MIXED_POSE
    g_mixed = probe.grad(q_mixed)
    mixed_error = float(np.max(np.abs(g_mixed / np.array(grad_mixed) - 1)))
    say(f"mixed pose {q_mixed}: dV/dq = {g_mixed} (MODEL.md {grad_mixed}), worst rel. diff {mixed_error:.1e}")
    if mixed_error > 1e-5:
        failures.append(f"mixed pose dV/dq differs from MODEL.md by {mixed_error:.2e}")

    # Force-displacement and stiffness curve (Fig. 5).
    step = 0.01 if args.quick else 0.001
    ycomp = np.round(np.arange(step, 0.99 + step / 2, step), 6)
    say(f"force and stiffness at {len(ycomp)} compressions 0..0.99 ({3 * len(ycomp)} poses) ...")
    fy, ky = force_curve(probe, ycomp, h0)
    i_min = int(np.argmin(ky))
    k_at = {y: float(ky[np.argmin(np.abs(ycomp - y))]) for y in (0.1, 0.5, 0.9)}
    fy05 = float(fy[np.argmin(np.abs(ycomp - 0.5))])
    plateau_k = interval_where(ycomp, ky < 0.1 * k_at[0.1])
    plateau_f = interval_where(ycomp, np.abs(fy / fy05 - 1) <= 0.02)
    say(f"  QZS point: Fy(0.5) = {fy05:.6f} N (paper 10.57 N); stiffness Ky(0.1) = {k_at[0.1]:.1f}, "
        f"Ky(0.5) = {k_at[0.5]:.2f}, Ky(0.9) = {k_at[0.9]:.1f} N/m")
    say(f"  minimum stiffness {ky[i_min]:.2f} N/m at Ycomp = {ycomp[i_min]:.3f} (paper: zero at 0.5)")
    say(f"  plateau: Ky < 10% of Ky(0.1) for Ycomp {plateau_k[0]:.3f}-{plateau_k[1]:.3f}; "
        f"Fy within ±2% of Fy(0.5) for {plateau_f[0]:.3f}-{plateau_f[1]:.3f} (paper: 0.4-0.6)")
    common.write_csv(out / "force_displacement.csv", ["Ycomp", "Fy_N", "Ky_N_per_m"], zip(ycomp, fy, ky))

    # Stiffness matrix and natural frequencies at the equilibrium.
    K = stiffness_matrix(probe, q_eq)
    M = np.diag([m, m, inertia])
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    f_nat = np.sqrt(w2) / (2 * np.pi)
    say(f"stiffness matrix at equilibrium (central differences): Kxx {K[0, 0]:.3f}, Kyy {K[1, 1]:.4f}, "
        f"Ktt {K[2, 2]:.6f}, Kxt {K[0, 2]:.5f}, Kxy {K[0, 1]:.1e}, Kyt {K[1, 2]:.1e}")
    say(f"  undamped natural frequencies (M = diag(m, m, I)): "
        + ", ".join(f"{f:.4f}" for f in f_nat) + " Hz (MODEL.md 1.45487, 3.52329, 7.65904)")

    # Hinge stiffness effects (Fig. 4).
    values = HINGE_VALUES_QUICK if args.quick else HINGE_VALUES
    hinge_rows, hinge_summary = [], []
    curves = {}
    mid = (ycomp >= 0.4) & (ycomp <= 0.8)
    end = ycomp >= 0.8
    for name, paper_values in values.items():
        for v in paper_values:
            probe.set_parameters({**k_default, name: v * scale})
            f_k, k_k = force_curve(probe, ycomp, h0)
            curves[(name, v)] = (f_k, k_k)
            hinge_rows += [[name, v, v * scale, y, a, b] for y, a, b in zip(ycomp, f_k, k_k)]
            hinge_summary.append({
                "hinge": name, "k_paper_units": v, "k_SI": v * scale,
                "Fy_at_0.5": float(f_k[np.argmin(np.abs(ycomp - 0.5))]),
                "min_Ky_0.4_0.8": float(k_k[mid].min()), "Ycomp_of_min_Ky_0.4_0.8": float(ycomp[mid][np.argmin(k_k[mid])]),
                "min_Ky_0.8_0.99": float(k_k[end].min()), "mean_Ky": float(k_k.mean()),
            })
            s = hinge_summary[-1]
            say(f"  {name} = {v:.1f} (x{scale:.6f} = {v * scale:.5f} N·m/rad): Fy(0.5) {s['Fy_at_0.5']:.3f} N, "
                f"min Ky in 0.4-0.8 {s['min_Ky_0.4_0.8']:.1f} N/m, in 0.8-0.99 {s['min_Ky_0.8_0.99']:.1f}, "
                f"mean {s['mean_Ky']:.1f}")
        probe.set_parameters(k_default)
    common.write_csv(out / "hinge_effects.csv", ["hinge", "k_paper_units", "k_SI", "Ycomp", "Fy_N", "Ky_N_per_m"],
                     hinge_rows)
    say(f"{probe.failures} poses refused by the FMU (expected 0 in 0..0.99)")
    probe.close()

    results = {
        "study": STUDY, "quick": args.quick, **common.fmu_fingerprint(path),
        "central_difference_step_m": D,
        "equilibrium": {"q": q_eq, "Ycomp": -q_eq[1] / h0, "base_fy": fy_eq},
        "force_table": table, "force_table_worst_rel_error": worst,
        "mixed_pose": {"q": q_mixed, "grad_fmu": g_mixed, "grad_model_md": grad_mixed, "worst_rel_error": mixed_error},
        "qzs_point": {"Ycomp": 0.5, "Fy": fy05, "paper": 10.57},
        "stiffness_N_per_m": {"at_0.1": k_at[0.1], "at_0.5": k_at[0.5], "at_0.9": k_at[0.9],
                              "min": float(ky[i_min]), "Ycomp_of_min": float(ycomp[i_min])},
        "plateau_stiffness_below_10pct_of_Ky0.1": plateau_k, "plateau_force_within_2pct": plateau_f,
        "stiffness_matrix_at_equilibrium": K, "natural_frequencies_Hz": f_nat,
        "hinge_scale_factor": scale, "hinge_effects": hinge_summary, "failures": failures,
    }
    common.write_json(out / "results.json", results)

    plt = common.pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7.6, 3.0), constrained_layout=True)
    a1.plot(ycomp, fy, color="C0")
    a1.axvspan(*plateau_f, color="C2", alpha=0.15, label=f"Fy within ±2% ({plateau_f[0]:.2f}-{plateau_f[1]:.2f})")
    a1.plot([0.5], [fy05], "o", color="C3", label=f"(0.5, {fy05:.2f} N)")
    a1.plot(list(common.MODEL_FY_TABLE), list(common.MODEL_FY_TABLE.values()), "k+", label="MODEL.md §7 table")
    a1.set_xlabel("normalised compression Ycomp")
    a1.set_ylabel("vertical force Fy (N)")
    a1.set_title("Force-displacement in Y (cf. paper Fig. 5a)")
    a1.legend(loc="upper left")
    a2.plot(ycomp, ky / 1e3, color="C1")
    a2.axhline(0, color="k", lw=0.6)
    a2.axvline(-q_eq[1] / h0, color="0.5", ls="--", lw=0.8, label=f"equilibrium under m g ({-q_eq[1] / h0:.3f})")
    a2.plot([ycomp[i_min]], [ky[i_min] / 1e3], "o", color="C3", label=f"min {ky[i_min]:.0f} N/m at {ycomp[i_min]:.3f}")
    a2.set_xlabel("normalised compression Ycomp")
    a2.set_ylabel("stiffness Ky = -dFy/dqy (N/mm)")
    a2.set_title("Stiffness (central differences of the FMU force)")
    a2.legend(loc="upper center")
    common.save_figure(fig, out, "fig_static_qzs.png", figure_copy=not args.quick)
    plt.close(fig)

    fig, axes = plt.subplots(1, 3, figsize=(9.5, 3.0), constrained_layout=True, sharey=True)
    for ax, name in zip(axes, values):
        for v in values[name]:
            f_k, _ = curves[(name, v)]
            ax.plot(ycomp, f_k, lw=1.4 if np.isclose(v, common.PAPER_K[int(name[1]) - 1]) else 0.9, label=f"{name} = {v:g}")
        ax.set_xlabel("Ycomp")
        ax.set_title(f"effect of {name} (paper units, cf. Fig. 4)")
        ax.legend(loc="upper left")
    axes[0].set_ylabel("Fy (N)")
    common.save_figure(fig, out, "fig_static_hinges.png", figure_copy=not args.quick)
    plt.close(fig)
    say(f"wrote {common.rel(out)}/ (csv, json, 2 png) in {say.elapsed():.1f} s")
    if failures:
        say("FAILED: " + "; ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
