"""Draws the FMU icons, seen from the side (X right, Y up):

- build-fmu/assets/model.png, the isolator (CoupledIsolator): its base, its four two-rod legs
  with the hinges, and the platform with its payload;
- build-fmu/assets/vehicle.png, the vehicle (VehicleRoadInput): a half-car body on two sprung
  wheels over a rough road, with the isolator (same colours) standing on the body at the mount.

The PNGs are committed and packaged by build-fmu as `model.png` (FMI 2.0, archive root) and
`terminalsAndIcons/icon.png` (FMI 3.0). Run after changing a drawing (both are rewritten, with
reproducible bytes):

    .venv/bin/python scripts/draw-icon.py
"""

import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyBboxPatch, Polygon, Rectangle  # noqa: E402

ASSETS = pathlib.Path(__file__).resolve().parents[1] / "build-fmu" / "assets"
SIZE_PX = 128

steel, hinge, payload = "#3d4a5c", "#d9822b", "#2b7bb9"
rubber, road = "#22262b", "#8a8f96"


def isolator(ax):
    # Base: a hatched ground plate.
    ax.add_patch(Rectangle((-90, -82), 180, 14, color=steel))
    for x in range(-90, 90, 14):
        ax.plot([x, x + 10], [-82, -95], color=steel, lw=1.2)
    # Platform.
    ax.add_patch(Rectangle((-80, 34), 160, 12, color=steel))
    # Payload on the platform.
    ax.add_patch(FancyBboxPatch((-32, 50), 64, 34, boxstyle="round,pad=2", color=payload))
    # Four two-rod legs: lower rod out to the knee hinge, upper rod back in (the V shape of the
    # paper's leg), hinges I (base), II (knee), III (platform) as dots.
    for foot, knee in [(-70, -92), (-30, -52), (30, 52), (70, 92)]:
        top = foot
        ax.plot([foot, knee, top], [-68, -12, 34], color=steel, lw=3, solid_capstyle="round")
        for x, y in [(foot, -68), (knee, -12), (top, 34)]:
            ax.add_patch(Circle((x, y), 5, color=hinge, zorder=3))


def vehicle(ax):
    # Rough road: a sum of two waves over a filled ground.
    xs = [-100 + 2 * i for i in range(101)]
    ys = [-84 + 4 * math.sin(0.09 * x) + 2 * math.sin(0.31 * x + 1) for x in xs]
    ax.add_patch(Polygon(list(zip(xs, ys)) + [(100, -100), (-100, -100)], color=road))
    # Two wheels (tyre, hub) on the road, each under a suspension spring.
    for x in (-55, 55):
        ax.add_patch(Circle((x, -64), 17, color=rubber))
        ax.add_patch(Circle((x, -64), 7, color=road, zorder=3))
        coils = [(x + (6 if i % 2 else -6) * (0 < i < 8), -64 + 34 * i / 8) for i in range(9)]
        ax.plot(*zip(*coils), color=steel, lw=2, zorder=2)
    # Body (sprung mass), travelling to the right: box with a cab at the front.
    ax.add_patch(FancyBboxPatch((-92, -30), 184, 34, boxstyle="round,pad=2", color=steel))
    ax.add_patch(Polygon([(50, 4), (88, 4), (88, 22), (64, 40), (50, 40)], color=steel))
    # The isolator at the mount, behind the centre of gravity: two V legs, platform, payload.
    for foot, knee in [(-62, -72), (-30, -20)]:
        ax.plot([foot, knee, foot], [6, 22, 38], color=hinge, lw=2.5, solid_capstyle="round")
    ax.add_patch(Rectangle((-68, 38), 44, 6, color=steel))
    ax.add_patch(FancyBboxPatch((-58, 48), 24, 18, boxstyle="round,pad=2", color=payload))


for name, draw in [("model.png", isolator), ("vehicle.png", vehicle)]:
    fig = plt.figure(figsize=(1, 1), dpi=SIZE_PX)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_xlim(-100, 100)
    ax.set_ylim(-100, 100)
    ax.set_aspect("equal")
    ax.axis("off")
    draw(ax)
    out = ASSETS / name
    fig.savefig(out, dpi=SIZE_PX, transparent=True, metadata={"Software": None})
    plt.close(fig)
    print(f"wrote {out.relative_to(ASSETS.parents[1])} ({SIZE_PX}x{SIZE_PX} px)")
