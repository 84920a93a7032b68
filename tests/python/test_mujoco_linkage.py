"""The linkage rebuilt in MuJoCo, an independent multibody engine (examples/leg_inertia/
mujoco_isolator.py: rods as bodies on hinge joints with the torsional springs and dampers, loops
closed by equality constraints), against the FMU's massless-leg model.

MuJoCo needs rods with mass; as they get lighter its equilibrium and natural frequencies must
approach the massless model's: the FMU's static equilibrium and MODEL.md §7's frequencies. What
limits the agreement at the lightest rods is MuJoCo's constraint compliance, which grows as the
rods get lighter (the loop-closure error is reported)."""

import sys

import pytest

from conftest import ROOT, Instance, description

pytest.importorskip("mujoco")
sys.path.insert(0, str(ROOT / "examples" / "leg_inertia"))
import mujoco_isolator  # noqa: E402

MASSLESS_FREQUENCIES = [1.45487, 3.52329, 7.65904]  # MODEL.md §7, Hz


def geometry_from_fmu(rod_mass):
    """The FMU's default parameters, from its model description."""
    start = {v.name: float(v.start) for v in description("3.0").modelVariables
             if v.start is not None and v.type == "Float64"}
    return mujoco_isolator.Geometry(
        l1=start["l1"], l2=start["l2"], l3=start["l3"], d0=start["d0"],
        alpha0=start["alpha0"], beta0=start["beta0"],
        k1=start["k1"], k2=start["k2"], k3=start["k3"],
        c1=start["c1"], c2=start["c2"], c3=start["c3"],
        m=start["m"], inertia=start["I"], g=start["g"],
        rod_mass1=rod_mass, rod_mass2=rod_mass)


def fmu_equilibrium():
    instance = Instance("3.0")
    instance.initialize({})
    q = instance.get("deflection.x", "deflection.y", "deflection.theta")
    instance.free()
    return q


@pytest.fixture(scope="module")
def mujoco_results():
    results = {}
    for rod_mass in (1e-4, 1e-5):
        linkage = mujoco_isolator.Linkage(geometry_from_fmu(rod_mass), timestep=1e-4)
        pose, closure = linkage.settle()
        results[rod_mass] = (pose, closure, linkage.natural_frequencies())
    return results


def test_mujoco_with_light_rods_reproduces_the_massless_equilibrium(mujoco_results):
    q = fmu_equilibrium()
    errors = {}
    for rod_mass, (pose, closure, _) in mujoco_results.items():
        assert closure < 1e-6, (rod_mass, closure)
        assert abs(pose[0]) < 1e-9 and abs(pose[2]) < 1e-9, pose  # symmetric: no sway, no tilt
        errors[rod_mass] = abs(pose[1] - q[1]) / abs(q[1])
        print(f"rod mass {rod_mass:g} kg: MuJoCo qy {pose[1] * 1e3:.6f} mm, FMU {q[1] * 1e3:.6f} mm, "
              f"relative difference {errors[rod_mass]:.2e}, loop closure {closure:.1e} m")
    # Lighter rods, closer to the massless model; at 10 mg per rod within 5e-4.
    assert errors[1e-5] < errors[1e-4]
    assert errors[1e-5] < 5e-4, errors


def test_mujoco_with_light_rods_reproduces_the_massless_natural_frequencies(mujoco_results):
    for rod_mass, (_, _, frequencies) in mujoco_results.items():
        assert len(frequencies) == 3, frequencies
        differences = [abs(f - f0) / f0 for f, f0 in zip(frequencies, MASSLESS_FREQUENCIES)]
        print(f"rod mass {rod_mass:g} kg: MuJoCo {['%.5f' % f for f in frequencies]} Hz, "
              f"relative differences {['%.1e' % d for d in differences]}")
        if rod_mass == 1e-5:
            assert max(differences) < 2e-3, differences


def test_mujoco_time_response_to_a_turning_base_converges_to_the_fmu():
    """Base pitch 0.25 rad and sub-millimetre translations at 1.5 Hz for 2 s, from equilibrium:
    the platform pose of MuJoCo (10 mg rods, driven base) against the FMU's. The difference is
    MuJoCo's: halving its step (and with it its loop closures' time constant) halves it."""
    import math

    import numpy as np
    from fmpy import simulate_fmu

    from conftest import fmu_path

    frequency, amplitude, duration = 1.5, np.array([0.3e-3, 0.2e-3, 0.25]), 2.0
    omega = 2 * math.pi * frequency

    def base(t):
        s, c = math.sin(omega * t), math.cos(omega * t)
        return amplitude * s, amplitude * omega * c, -amplitude * omega * omega * s

    result = simulate_fmu(
        fmu_path("3.0"), stop_time=duration, output_interval=1e-3,
        start_values={"excitation.amplitudeX": amplitude[0], "excitation.amplitudeY": amplitude[1],
                      "excitation.amplitudeTheta": amplitude[2], "excitation.fStart": frequency,
                      "excitation.fEnd": frequency},
        output=["platform.x", "platform.y", "platform.theta"])
    fmu = np.column_stack([result["platform.x"], result["platform.y"], result["platform.theta"]])
    response = np.ptp(fmu, axis=0) / 2
    differences = {}
    for step in (1e-4, 5e-5):
        linkage = mujoco_isolator.MovingBaseLinkage(geometry_from_fmu(1e-5), timestep=step)
        linkage.settle()
        linkage.start_moving(*base(0.0)[:2])
        _, poses = linkage.run(base, duration, 1e-3)
        differences[step] = np.abs(poses[: len(fmu)] - fmu).max(axis=0) / response
        print(f"MuJoCo step {step:g} s: max |MuJoCo - FMU| / response amplitude "
              f"(X, Y, theta) = {['%.1e' % d for d in differences[step]]}")
    assert np.all(differences[1e-4] < [1e-3, 5e-3, 1e-3]), differences
    assert np.all(differences[5e-5] < differences[1e-4] / 1.6), differences
