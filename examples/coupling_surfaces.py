"""Study 2 (paper Section 3.2, Fig. 6): the stiffness coupling surfaces F_Y(X,Y), F_Y(Y,θ),
F_X(X,Y), F_X(X,θ), T_θ(Y,θ), T_θ(X,θ) from the FMU's load outputs at imposed poses.

Conventions as in the paper: X = qx/h0 (normalised horizontal displacement), Y = Ycomp = -qy/h0
(normalised compression), θ = qt (rad). Each surface is the load that holds the platform at the
pose, i.e. the derivative of the elastic energy along the paper's coordinate (its Eq. 13):
F_X = dV/dqx, F_Y = -dV/dqy (the compression force of study 1), T_θ = dV/dqt. They come from
`base.fx/.fy/.torque` read in initialization mode at the imposed pose (see common.PoseProbe).
The coordinate not on a surface's axes is 0, except Y, which is held at the QZS point Ycomp = 0.5
on the (X, θ) surfaces. Stiffnesses quoted below are central differences (step 1 µm / 1 µrad) of
the FMU's forces; the FMU does not export stiffness.

The model closes each leg with s_i·qt (MODEL.md §4), so V(qx, qy, qt) = V(-qx, qy, -qt): the study
checks F_X(-X,Y) = -F_X(X,Y), F_Y(-X,Y) = F_Y(X,Y), F_Y(Y,-θ) = F_Y(Y,θ), T_θ(Y,-θ) = -T_θ(Y,θ),
F_X(-X,-θ) = -F_X(X,θ) and T_θ(-X,-θ) = -T_θ(X,θ) on the computed grids.

    python examples/coupling_surfaces.py [--quick] [--fmi 2|3]

Writes examples/out/coupling_surfaces[-quick]/: surfaces.csv, coupling_stiffness.csv, results.json,
fig_coupling_surfaces.png.
"""

import sys

import numpy as np

import common

STUDY = "coupling_surfaces"
X_RANGE = 0.1       # |X| <= 0.1, i.e. |qx| <= 2 mm
Y_RANGE = (0.05, 0.95)
THETA_RANGE = 0.1   # rad
Y_FIXED = 0.5       # Ycomp on the (X, θ) surfaces
D = 1e-6

# name, (row axis, column axis), output component (0 F_X, 1 F_Y, 2 T_θ), mirror parity
SURFACES = [
    ("F_Y(X,Y)", ("X", "Y"), 1, "even in X"),
    ("F_Y(Y,theta)", ("Y", "theta"), 1, "even in theta"),
    ("F_X(X,Y)", ("X", "Y"), 0, "odd in X"),
    ("F_X(X,theta)", ("X", "theta"), 0, "odd in (X, theta)"),
    ("T_theta(Y,theta)", ("Y", "theta"), 2, "odd in theta"),
    ("T_theta(X,theta)", ("X", "theta"), 2, "odd in (X, theta)"),
]


def load(probe, X, Y, th, h0):
    """(F_X, F_Y, T_θ) in the paper's sign convention at normalised pose (X, Y, θ)."""
    g = probe.grad((X * h0, -Y * h0, th))
    return np.array([g[0], -g[1], g[2]])


def stiffness(probe, X, Y, th, h0):
    """Kxx (N/m), Kyy (N/m), Ktt (N·m/rad), Kxt (N/rad) at the pose by central differences."""
    q = np.array([X * h0, -Y * h0, th])
    K = np.zeros((3, 3))
    for j in range(3):
        e = np.zeros(3)
        e[j] = D
        K[:, j] = (probe.grad(q + e) - probe.grad(q - e)) / (2 * D)
    return K[0, 0], K[1, 1], K[2, 2], 0.5 * (K[0, 2] + K[2, 0])


def main(argv=None):
    args = common.parse_args(__doc__, argv)
    say = common.Progress(STUDY)
    out = common.out_dir(args, STUDY)
    path = common.fmu_path(args.fmi)
    say(f"FMU {common.rel(path)}, output {common.rel(out)}")
    inst = common.Instance(args.fmi, path)
    h0 = inst.start("h0")
    probe = common.PoseProbe(inst)
    n = 21 if args.quick else 61
    axes = {"X": np.linspace(-X_RANGE, X_RANGE, n), "Y": np.linspace(*Y_RANGE, n),
            "theta": np.linspace(-THETA_RANGE, THETA_RANGE, n)}
    surfaces, rows, summary = {}, [], {}
    failures = []
    for name, (ra, ca), comp, parity in SURFACES:
        say(f"{name}: {n} x {n} poses ...")
        Z = np.zeros((n, n))
        for i, a in enumerate(axes[ra]):
            for j, b in enumerate(axes[ca]):
                pose = {"X": 0.0, "Y": Y_FIXED, "theta": 0.0, ra: a, ca: b}
                Z[i, j] = load(probe, pose["X"], pose["Y"], pose["theta"], h0)[comp]
                rows.append([name, pose["X"], pose["Y"], pose["theta"], Z[i, j]])
        surfaces[name] = Z
        # Mirror check: reverse the axes the symmetry flips (the grids are symmetric about 0).
        flip = [k for k, ax in enumerate((ra, ca)) if ax in ("X", "theta")]
        mirrored = np.flip(Z, axis=flip)
        sign = 1.0 if parity.startswith("even") else -1.0
        scale = np.nanmax(np.abs(Z))
        asym = float(np.nanmax(np.abs(mirrored - sign * Z)) / scale)
        summary[name] = {"min": float(np.nanmin(Z)), "max": float(np.nanmax(Z)), "refused_poses": int(np.isnan(Z).sum()),
                         "symmetry": parity, "mirror_residual_rel": asym}
        say(f"  range {np.nanmin(Z):.5g} .. {np.nanmax(Z):.5g}; {parity}: largest residual {asym:.1e} of max |value|")
        if not asym < 1e-9:
            failures.append(f"{name} breaks the mirror symmetry by {asym:.2e}")

    # Coupling, as the paper reads Fig. 6.
    Fy_xy = surfaces["F_Y(X,Y)"]
    centre = n // 2
    fy_x_effect = float(np.nanmax(np.abs(Fy_xy - Fy_xy[centre, :][None, :])) / np.nanmax(Fy_xy))
    say(f"F_Y(X,Y): X up to ±{X_RANGE} changes F_Y by at most {fy_x_effect * 100:.2f}% of max F_Y")
    Fy_yt = surfaces["F_Y(Y,theta)"]
    fy_t_effect = float(np.nanmax(np.abs(Fy_yt - Fy_yt[:, centre][:, None])) / np.nanmax(Fy_yt))
    say(f"F_Y(Y,θ): θ up to ±{THETA_RANGE} rad changes F_Y by at most {fy_t_effect * 100:.2f}% of max F_Y")

    say("stiffness at representative poses (central differences) ...")
    poses = [("QZS point", 0.0, 0.5, 0.0), ("equilibrium compression", 0.0, 0.568048, 0.0),
             ("X = +0.1", 0.1, 0.5, 0.0), ("X = -0.1", -0.1, 0.5, 0.0),
             ("theta = +0.1", 0.0, 0.5, 0.1), ("theta = -0.1", 0.0, 0.5, -0.1),
             ("Y = 0.2", 0.0, 0.2, 0.0), ("Y = 0.8", 0.0, 0.8, 0.0),
             ("X = +0.1, theta = +0.1", 0.1, 0.5, 0.1), ("X = +0.1, theta = -0.1", 0.1, 0.5, -0.1)]
    krows = []
    for label, X, Y, th in poses:
        kxx, kyy, ktt, kxt = stiffness(probe, X, Y, th, h0)
        krows.append([label, X, Y, th, kxx, kyy, ktt, kxt])
        say(f"  {label:24s} Kxx {kxx:9.2f} N/m  Kyy {kyy:8.2f} N/m  Ktt {ktt:.5f} N·m/rad  Kxt {kxt:+.4f} N/rad")
    common.write_csv(out / "coupling_stiffness.csv", ["pose", "X", "Ycomp", "theta_rad", "Kxx_N_per_m", "Kyy_N_per_m",
                                                      "Ktt_Nm_per_rad", "Kxt_N_per_rad"], krows)
    common.write_csv(out / "surfaces.csv", ["surface", "X", "Ycomp", "theta_rad", "value_N_or_Nm"], rows)
    k = {r[0]: dict(zip(["Kxx", "Kyy", "Ktt", "Kxt"], r[4:])) for r in krows}
    ratios = {
        "Kyy(theta=0.1)/Kyy(0) at Y=0.5": k["theta = +0.1"]["Kyy"] / k["QZS point"]["Kyy"],
        "Kxx(theta=0.1)/Kxx(0) at Y=0.5": k["theta = +0.1"]["Kxx"] / k["QZS point"]["Kxx"],
        "Ktt(X=0.1)/Ktt(0) at Y=0.5": k["X = +0.1"]["Ktt"] / k["QZS point"]["Ktt"],
        "Kyy(X=0.1)/Kyy(0) at Y=0.5": k["X = +0.1"]["Kyy"] / k["QZS point"]["Kyy"],
        "Kxx(Y=0.8)/Kxx(Y=0.2)": k["Y = 0.8"]["Kxx"] / k["Y = 0.2"]["Kxx"],
        "Ktt(Y=0.8)/Ktt(Y=0.2)": k["Y = 0.8"]["Ktt"] / k["Y = 0.2"]["Ktt"],
    }
    for key, value in ratios.items():
        say(f"  {key} = {value:.3f}")
    say(f"{probe.failures} poses refused by the FMU")
    probe.close()
    common.write_json(out / "results.json", {
        "study": STUDY, "quick": args.quick, **common.fmu_fingerprint(path), "grid_points_per_axis": n,
        "ranges": {"X": X_RANGE, "Ycomp": Y_RANGE, "theta_rad": THETA_RANGE, "Ycomp_on_X_theta_surfaces": Y_FIXED},
        "surfaces": summary, "F_Y_change_by_X_rel": fy_x_effect, "F_Y_change_by_theta_rel": fy_t_effect,
        "stiffness_at_poses": {r[0]: dict(zip(["X", "Ycomp", "theta", "Kxx", "Kyy", "Ktt", "Kxt"], r[1:])) for r in krows},
        "stiffness_ratios": ratios, "failures": failures,
    })

    plt = common.pyplot()
    fig = plt.figure(figsize=(10.5, 6.4), constrained_layout=True)
    labels = {"X": "X = qx/h0", "Y": "Y = Ycomp", "theta": "θ (rad)"}
    for k_, (name, (ra, ca), comp, _) in enumerate(SURFACES):
        ax = fig.add_subplot(2, 3, k_ + 1, projection="3d")
        A, B = np.meshgrid(axes[ra], axes[ca], indexing="ij")
        Z = surfaces[name] * (1e3 if comp == 2 else 1.0)
        ax.plot_surface(A, B, Z, cmap="viridis", linewidth=0, antialiased=True, rcount=40, ccount=40)
        ax.set_xlabel(labels[ra], labelpad=-2)
        ax.set_ylabel(labels[ca], labelpad=-2)
        ax.set_zlabel("N·mm" if comp == 2 else "N", labelpad=-2)
        ax.tick_params(pad=-1, labelsize=6)
        ax.set_title(f"({'abcdef'[k_]}) {name.replace('theta', 'θ')}")
        ax.view_init(elev=22, azim=-130)
    fig.suptitle(f"Stiffness coupling surfaces from the FMU's load outputs (cf. paper Fig. 6; "
                 f"Y held at {Y_FIXED} on the X-θ surfaces)", fontsize=9)
    common.save_figure(fig, out, "fig_coupling_surfaces.png", figure_copy=not args.quick)
    plt.close(fig)
    say(f"wrote {common.rel(out)}/ in {say.elapsed():.1f} s")
    if failures:
        say("FAILED: " + "; ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
