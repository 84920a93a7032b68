"""Behaviour a master relies on: consistent outputs in initialization mode,
output derivatives, input derivatives (FMI 2.0), debug-logging categories."""

import numpy as np
import pytest

from conftest import Instance


def test_outputs_follow_parameter_and_input_changes_in_initialization_mode(version):
    instance = Instance(version)
    if version == "2.0":
        instance.fmu.setupExperiment(startTime=0.0)
        instance.fmu.enterInitializationMode()
    else:
        instance.fmu.enterInitializationMode(startTime=0.0)
    (y_default,) = instance.get("deflection.y")
    assert y_default == pytest.approx(-11.36096e-3, rel=1e-6)
    instance.set({"m": 1.0})
    (y_lighter,) = instance.get("deflection.y")
    # 9.81 N lies between the MODEL.md forces at Ycomp 0.2 (8.59 N) and 0.3 (9.87 N): the QZS plateau
    # turns 8% less weight into half the compression.
    assert -6.0e-3 < y_lighter < -4.0e-3, y_lighter
    (fy,) = instance.get("base.fy")
    assert fy == pytest.approx(-1.0 * 9.81, rel=1e-9)
    # Moving the base moves the equilibrium platform with it; the deflection stays.
    instance.set({"base.y": 2e-3})
    platform_y, deflection_y = instance.get("platform.y", "deflection.y")
    assert deflection_y == pytest.approx(y_lighter, rel=1e-12)
    assert platform_y == pytest.approx(2e-3 + y_lighter, rel=1e-9)
    instance.fmu.exitInitializationMode()
    instance.step(0.0, 1e-3)
    assert instance.get("deflection.y")[0] == pytest.approx(y_lighter, rel=1e-9)
    instance.free()


def output_derivatives(instance, names, orders):
    refs = [instance.vr[n] for n in names]
    if instance.version == "2.0":
        return instance.fmu.getRealOutputDerivatives(refs, orders)
    return instance.fmu.getOutputDerivatives(refs, orders)


def test_output_derivatives_are_velocity_and_acceleration(version):
    instance = Instance(version)
    instance.initialize({"excitation.amplitudeX": 0.35e-3, "excitation.amplitudeY": 0.225e-3,
                         "excitation.amplitudeTheta": 0.01, "excitation.fStart": 3.0, "excitation.fEnd": 3.0})
    h, time, samples = 1e-3, 0.0, []
    for _ in range(400):
        instance.step(time, h)
        time += h
        first = output_derivatives(instance, ["platform.x", "platform.y", "platform.theta"], [1, 1, 1])
        second = output_derivatives(instance, ["platform.x", "platform.y", "platform.theta", "platform.vy"], [2, 2, 2, 1])
        values = instance.get("platform.x", "platform.y", "platform.theta", "platform.vx", "platform.vy", "platform.omega",
                              "platform.ax", "platform.ay", "platform.alpha")
        assert first == values[3:6]
        assert second == [values[6], values[7], values[8], values[7]]
        samples.append(values)
    samples = np.array(samples)
    # Independent check: central differences of the pose and velocity histories.
    velocity_fd = (samples[2:, 0:3] - samples[:-2, 0:3]) / (2 * h)
    acceleration_fd = (samples[2:, 3:6] - samples[:-2, 3:6]) / (2 * h)
    for axis in range(3):
        scale = np.max(np.abs(samples[:, 3 + axis]))
        assert np.max(np.abs(velocity_fd[:, axis] - samples[1:-1, 3 + axis])) < 1e-3 * scale
        scale = np.max(np.abs(samples[:, 6 + axis]))
        assert np.max(np.abs(acceleration_fd[:, axis] - samples[1:-1, 6 + axis])) < 1e-2 * scale
    instance.free()


def test_fmi2_input_derivatives_replace_the_extrapolation():
    """A master that sends exact input derivatives (Taylor coefficients) gets the
    exact base motion inside each step, closer to the built-in excitation than
    displacement-derived velocity with the same communication step."""
    amplitude, frequency, h, steps = 0.225e-3, 5.0, 5e-3, 1600
    omega = 2 * np.pi * frequency
    builtin = Instance("2.0", "builtin")
    builtin.initialize({"excitation.amplitudeY": amplitude, "excitation.fStart": frequency, "excitation.fEnd": frequency})
    with_derivatives = Instance("2.0", "derivatives")
    without = Instance("2.0", "extrapolated")
    for inst in (with_derivatives, without):
        inst.initialize({})
    vr = with_derivatives.vr["base.y"]
    errors = {"with": 0.0, "without": 0.0}
    time = 0.0
    for k in range(steps):
        y = amplitude * np.sin(omega * time)
        for inst in (with_derivatives, without):
            inst.set({"base.y": y})
        with_derivatives.fmu.setRealInputDerivatives([vr, vr], [1, 2], [amplitude * omega * np.cos(omega * time),
                                                                       -amplitude * omega**2 * np.sin(omega * time)])
        for inst in (builtin, with_derivatives, without):
            inst.step(time, h)
        time += h
        if time >= 6.0:  # after the start-up transient (see test_simulation)
            (reference,) = builtin.get("platform.y")
            errors["with"] = max(errors["with"], abs(with_derivatives.get("platform.y")[0] - reference) / amplitude)
            errors["without"] = max(errors["without"], abs(without.get("platform.y")[0] - reference) / amplitude)
    assert errors["with"] < 0.25 * errors["without"], errors
    assert errors["with"] < 1e-3, errors
    for inst in (builtin, with_derivatives, without):
        inst.free()


def test_debug_logging_categories_switch_messages(version):
    instance = Instance(version, logging_on=False)
    instance.initialize({})
    assert instance.messages == []  # nothing with logging off
    instance.fmu.reset()
    logging = instance.fmu.setDebugLogging
    logging(True, ["logStatusError"])
    instance.initialize({})
    assert not any(m[1] == "logEvents" for m in instance.messages), instance.messages
    instance.fmu.reset()
    logging(True, ["logEvents"])
    instance.initialize({})
    assert any(m[1] == "logEvents" and "initialized at t = 0" in m[2] for m in instance.messages), instance.messages
    before = len(instance.messages)
    with pytest.raises(Exception):
        logging(True, ["logNoSuchCategory"])
    assert "unknown log category" in instance.messages[before][2]
    instance.free()


def test_start_at_equilibrium_on_a_tilted_and_displaced_base(version):
    """startAtEquilibrium solves the equilibrium for the initial base pose: with the
    base turned by 0.1 rad and moved, the platform starts with no acceleration."""
    instance = Instance(version)
    instance.initialize({"base.theta": 0.1, "base.x": 1e-3, "base.y": -2e-3})
    ax, ay, alpha, vx, vy = instance.get("platform.ax", "platform.ay", "platform.alpha", "platform.vx", "platform.vy")
    assert abs(ax) < 1e-9 * 9.81 and abs(ay) < 1e-9 * 9.81 and abs(alpha) < 1e-6, (ax, ay, alpha)
    assert vx == 0.0 and vy == 0.0
    # Gravity now has a component along the base's x axis, so the legs lean.
    (qx,) = instance.get("deflection.x")
    assert qx < -1e-6, qx
    instance.step(0.0, 1e-2)
    (ay_later,) = instance.get("platform.ay")
    assert abs(ay_later) < 1e-6, ay_later
    instance.free()
