"""Draws the FMU icon, build-fmu/assets/model.png: the isolator's base, its four two-rod legs
with the hinges, and the platform with its payload, seen from the side (X right, Y up).

The PNG is committed and packaged by build-fmu as `model.png` (FMI 2.0, archive root) and
`terminalsAndIcons/icon.png` (FMI 3.0). Run after changing the drawing:

    .venv/bin/python scripts/draw-icon.py
"""

import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyBboxPatch, Rectangle  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parents[1] / "build-fmu" / "assets" / "model.png"
SIZE_PX = 128

fig = plt.figure(figsize=(1, 1), dpi=SIZE_PX)
ax = fig.add_axes([0, 0, 1, 1])
ax.set_xlim(-100, 100)
ax.set_ylim(-100, 100)
ax.set_aspect("equal")
ax.axis("off")

steel, hinge, payload = "#3d4a5c", "#d9822b", "#2b7bb9"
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

fig.savefig(OUT, dpi=SIZE_PX, transparent=True, metadata={"Software": None})
print(f"wrote {OUT.relative_to(OUT.parents[2])} ({SIZE_PX}x{SIZE_PX} px)")
