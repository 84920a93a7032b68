"""The linkage rebuilt in MuJoCo, an independent multibody engine (examples/leg_inertia/
mujoco_isolator.py: rods as bodies on hinge joints with the torsional springs and dampers, loops
closed by equality constraints), against the FMU: its massless-leg model and its model with rod
masses (MODEL.md §9, parameters rodMass1 and rodMass2).

MuJoCo needs rods with mass; as they get lighter its equilibrium and natural frequencies must
approach the massless model's: the FMU's static equilibrium and MODEL.md §7's frequencies. With
rods of 0.1 g to 5 g the FMU with the same rod masses must agree with MuJoCo in equilibrium,
frequencies and the response to a turning base. What limits the agreement is MuJoCo's
constraint compliance, which grows as the rods get lighter (the loop-closure error is reported)
and shrinks with its time step."""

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


def fmu_equilibrium(rod_mass=0.0):
    instance = Instance("3.0")
    instance.initialize({"rodMass1": rod_mass, "rodMass2": rod_mass})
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


ROD_MASSES = (1e-4, 1e-3, 5e-3)  # kg per rod: 0.1 g to 5 g (the paper's structure: about 4 g per rod)


def fmu_natural_frequencies(rod_mass):
    """The FMU's own linearisation (examples/common.py: the Model Exchange Jacobian at the
    static equilibrium, dampers off)."""
    sys.path.insert(0, str(ROOT / "examples"))
    import common

    from conftest import fmu_path

    return common.linearised_frequencies(fmu_path("2.0"), {"rodMass1": rod_mass, "rodMass2": rod_mass})


@pytest.fixture(scope="module")
def mujoco_with_rods():
    results = {}
    for rod_mass in ROD_MASSES:
        linkage = mujoco_isolator.Linkage(geometry_from_fmu(rod_mass), timestep=1e-4)
        pose, closure = linkage.settle()
        results[rod_mass] = (pose, closure, linkage.natural_frequencies())
    return results


def test_fmu_with_rod_masses_has_mujocos_equilibrium(mujoco_with_rods):
    errors = []
    for rod_mass, (pose, closure, _) in mujoco_with_rods.items():
        q = fmu_equilibrium(rod_mass)
        error = abs(pose[1] - q[1]) / abs(q[1])
        errors.append(error)
        print(f"rods {rod_mass * 1e3:g} g: MuJoCo qy {pose[1] * 1e3:.6f} mm, FMU {q[1] * 1e3:.6f} mm, "
              f"relative difference {error:.1e}, loop closure {closure:.1e} m")
        assert abs(q[0]) < 1e-12 and abs(q[2]) < 1e-12, q
        # Against the massless FMU the rods' weight moves it by 0.2 % (0.1 g) to 7 % (5 g).
        assert abs(q[1] - fmu_equilibrium(0.0)[1]) > 100 * abs(pose[1] - q[1])
    assert max(errors) < 3e-5, errors
    # MuJoCo's loop closures stiffen with heavier rods: the agreement improves with the mass.
    assert errors == sorted(errors, reverse=True), errors


def test_fmu_with_rod_masses_has_mujocos_natural_frequencies(mujoco_with_rods):
    for rod_mass, (_, _, mujoco_frequencies) in mujoco_with_rods.items():
        frequencies = fmu_natural_frequencies(rod_mass)
        assert len(frequencies) == 3, frequencies
        differences = [abs(f - g) / g for f, g in zip(mujoco_frequencies, frequencies)]
        shift = [abs(f - g) / g for f, g in zip(frequencies, MASSLESS_FREQUENCIES)]
        print(f"rods {rod_mass * 1e3:g} g: FMU {['%.5f' % f for f in frequencies]} Hz, MuJoCo "
              f"{['%.5f' % f for f in mujoco_frequencies]} Hz, relative differences "
              f"{['%.1e' % d for d in differences]}; shift from massless {['%.1e' % d for d in shift]}")
        assert max(differences) < 3e-4, differences
        assert max(shift) > 10 * max(differences), (shift, differences)


def run_turning_base(rod_mass, mujoco_steps, duration=1.0):
    """Base pitch 0.25 rad with 0.3 / 0.2 mm translations at 1.5 Hz from equilibrium: the FMU
    with rods (built-in harmonic excitation, exact base acceleration) against MuJoCo with the
    same rods at each MuJoCo step. Returns the FMU's response amplitude, how far the massless
    FMU is from the FMU with rods, and MuJoCo's difference per step, all per response amplitude."""
    import math

    import numpy as np
    from fmpy import simulate_fmu

    from conftest import fmu_path

    frequency, amplitude = 1.5, np.array([0.3e-3, 0.2e-3, 0.25])
    omega = 2 * math.pi * frequency

    def base(t):
        s, c = math.sin(omega * t), math.cos(omega * t)
        return amplitude * s, amplitude * omega * c, -amplitude * omega * omega * s

    def fmu_run(mass):
        result = simulate_fmu(
            fmu_path("3.0"), stop_time=duration, output_interval=1e-3,
            start_values={"excitation.amplitudeX": amplitude[0], "excitation.amplitudeY": amplitude[1],
                          "excitation.amplitudeTheta": amplitude[2], "excitation.fStart": frequency,
                          "excitation.fEnd": frequency, "rodMass1": mass, "rodMass2": mass},
            output=["platform.x", "platform.y", "platform.theta"])
        return np.column_stack([result["platform.x"], result["platform.y"], result["platform.theta"]])

    fmu = fmu_run(rod_mass)
    response = np.ptp(fmu, axis=0) / 2
    rods_effect = np.abs(fmu_run(0.0) - fmu).max(axis=0) / response
    differences = {}
    for step in mujoco_steps:
        linkage = mujoco_isolator.MovingBaseLinkage(geometry_from_fmu(rod_mass), timestep=step)
        linkage.settle()
        linkage.start_moving(*base(0.0)[:2])
        _, poses = linkage.run(base, duration, 1e-3)
        differences[step] = np.abs(poses[: len(fmu)] - fmu).max(axis=0) / response
        print(f"rods {rod_mass * 1e3:g} g, MuJoCo step {step:g} s: max |MuJoCo - FMU| / response "
              f"(X, Y, theta) = {['%.1e' % d for d in differences[step]]}; the rods' own effect "
              f"{['%.1e' % d for d in rods_effect]}")
    return rods_effect, differences


@pytest.mark.parametrize("rod_mass", ROD_MASSES)
def test_fmu_with_rod_masses_follows_mujoco_under_a_turning_base(rod_mass):
    import numpy as np

    steps = (1e-4, 5e-5) if rod_mass == 1e-3 else (1e-4,)
    rods_effect, differences = run_turning_base(rod_mass, steps)
    # Within 1e-3 of the response (Y; 3e-4 in X and theta) at a 1e-4 s MuJoCo step, where
    # the rods themselves change it by 0.2 % (0.1 g) to 100 % (5 g, Y).
    assert np.all(differences[1e-4] < [3e-4, 1e-3, 3e-4]), differences
    assert np.all(rods_effect > 10 * differences[1e-4]), (rods_effect, differences)
    if 5e-5 in differences:
        # What is left is MuJoCo's: halving its step (its constraints' time constant with it)
        # cuts the difference at least in half (second order: about 4x).
        assert np.all(differences[5e-5] < differences[1e-4] / 2), differences
