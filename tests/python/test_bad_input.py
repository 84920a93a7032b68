"""Bad input through fmpy: each gets an error status and a log message that
says what was wrong, and the process (and a fresh instance) goes on."""

import math

import pytest
from fmpy.fmi1 import FMICallException

from conftest import Instance

ERRORS = FMICallException


def expect_error(instance, action, *fragments):
    before = len(instance.messages)
    with pytest.raises(ERRORS) as raised:
        action()
    assert raised.value.status == 3, raised.value.status  # Error
    new = [m for m in instance.messages[before:] if m[0] >= 3]
    assert new, f"no error message logged; all messages: {instance.messages}"
    text = " ".join(m[2] for m in new)
    for fragment in fragments:
        assert fragment in text, f"{fragment!r} not in {text!r}"
    return text


def still_works(version):
    fresh = Instance(version, "fresh")
    fresh.initialize({})
    fresh.step(0.0, 1e-3)
    (y,) = fresh.get("deflection.y")
    fresh.free()
    assert y == pytest.approx(-11.36096e-3, rel=1e-6)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_input_is_an_error(version, value):
    instance = Instance(version)
    instance.initialize({})
    instance.step(0.0, 1e-3)
    expect_error(instance, lambda: instance.set({"base.y": value}), "base.y", "not a finite number")
    # The value was not taken: the instance still holds the old input.
    instance.free()
    still_works(version)


def test_non_finite_parameter_is_an_error(version):
    instance = Instance(version)
    expect_error(instance, lambda: instance.set({"k2": math.nan}), "k2")
    instance.free()


def test_negative_mass_is_an_error_naming_the_limit(version):
    instance = Instance(version)
    expect_error(instance, lambda: instance.set({"m": -1.0}), "m = -1", "minimum 0")
    instance.free()
    still_works(version)


def test_zero_mass_is_refused_at_the_end_of_initialization(version):
    instance = Instance(version)
    instance.set({"m": 0.0})
    expect_error(instance, lambda: instance.initialize(), "m = 0", "greater than zero")
    instance.free()


def test_geometry_that_cannot_stand_is_an_error(version):
    instance = Instance(version)
    instance.set({"alpha0": 0.1, "beta0": 0.1})
    expect_error(instance, lambda: instance.initialize(), "beta0", "undeformed height")
    instance.free()


def test_overload_names_the_capacity(version):
    instance = Instance(version)
    instance.set({"m": 10.0})
    expect_error(instance, lambda: instance.initialize(), "m = 10", "exceeds the largest vertical load")
    instance.free()


def test_step_before_initialization_is_an_error(version):
    instance = Instance(version)
    expect_error(instance, lambda: instance.step(0.0, 1e-3), "DoStep", "not allowed in mode Instantiated")
    instance.free()
    still_works(version)


def test_exit_initialization_before_enter_is_an_error(version):
    instance = Instance(version)
    expect_error(instance, lambda: instance.fmu.exitInitializationMode(), "ExitInitializationMode", "not allowed")
    instance.free()


def test_unknown_value_reference_is_an_error(version):
    instance = Instance(version)
    instance.initialize({})
    getter = instance.fmu.getReal if version == "2.0" else instance.fmu.getFloat64
    expect_error(instance, lambda: getter([9999]), "unknown value reference 9999")
    instance.free()
    still_works(version)


def test_wrong_type_access_is_an_error(version):
    instance = Instance(version)
    instance.initialize({})
    getter = instance.fmu.getReal if version == "2.0" else instance.fmu.getFloat64
    expect_error(instance, lambda: getter([instance.vr["startAtEquilibrium"]]), "startAtEquilibrium", "Boolean")
    instance.free()


def test_fixed_parameter_cannot_change_after_initialization(version):
    instance = Instance(version)
    instance.initialize({})
    expect_error(instance, lambda: instance.set({"m": 1.2}), "m", "fixed parameters")
    instance.free()


def test_step_that_leaves_the_range_is_discarded_with_the_last_good_time(version):
    """A violent base motion bottoms the platform out: Discard, the last good time, a message."""
    instance = Instance(version)
    instance.initialize({"excitation.amplitudeY": 8e-3, "excitation.fStart": 6.0, "excitation.fEnd": 6.0})
    time, h = 0.0, 1e-2
    with pytest.raises(ERRORS) as raised:
        for _ in range(1000):
            instance.step(time, h)
            time += h
    assert raised.value.status == 2, raised.value.status  # Discard
    discards = [m for m in instance.messages if m[0] == 2]
    assert discards and "discarded at t =" in discards[-1][2], instance.messages[-3:]
    if version == "2.0":
        from fmpy.fmi2 import fmi2LastSuccessfulTime, fmi2Terminated

        last = instance.fmu.getRealStatus(fmi2LastSuccessfulTime)
        assert instance.fmu.getBooleanStatus(fmi2Terminated) == 1
        assert time <= last < time + h
    instance.free()
    still_works(version)


def test_a_step_too_long_to_compute_is_discarded_not_hung(version):
    """doStep(0, 1e300): the work limit stops it after solver.maxStepsPerCommunicationStep
    internal steps (with maxStep 10 ms: 10 s of simulated time) instead of computing forever.
    Discard: FMI 3.0 rolls back and a smaller step then goes on; FMI 2.0 keeps the good part
    and asks to terminate (only a restored state could go on), so fmpy's loop stops there."""
    instance = Instance(version)
    instance.initialize({"solver.maxStepsPerCommunicationStep": 1000})
    with pytest.raises(ERRORS) as raised:
        instance.step(0.0, 1e300)
    assert raised.value.status == 2, raised.value.status  # Discard
    discards = [m for m in instance.messages if m[0] == 2]
    assert discards and "more than 1000 internal steps" in discards[-1][2], instance.messages[-3:]
    if version == "2.0":
        from fmpy.fmi2 import fmi2LastSuccessfulTime, fmi2Terminated

        last = instance.fmu.getRealStatus(fmi2LastSuccessfulTime)
        assert 1.0 < last <= 10.0 + 1e-9, last  # 1000 steps of at most 10 ms
        assert instance.fmu.getBooleanStatus(fmi2Terminated) == 1
    else:
        # Rolled back: the same instance steps on from t = 0.
        instance.step(0.0, 1e-3)
        assert math.isfinite(instance.get("platform.y")[0])
    instance.free()
