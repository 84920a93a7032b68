"""The vehicle FMU (half-car on an ISO 8608 road, built on the isolator's generic FMI layer)
through fmpy, FMI 2.0 and 3.0: it validates, a run with zero load is bit for bit the
`vehicle` crate's own simulation, bad parameters are errors with a message, and its mount
outputs carry the names of the isolator's base inputs."""

import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import fmu_path as isolator_fmu_path

ROOT = pathlib.Path(__file__).resolve().parents[2]
VEHICLE = {
    "2.0": ROOT / "dist" / "fmi2" / "VehicleRoadInput.fmu",
    "3.0": ROOT / "dist" / "fmi3" / "VehicleRoadInput.fmu",
}
MOUNT = ["mount.x", "mount.y", "mount.theta", "mount.vx", "mount.vy", "mount.omega"]


def vehicle_path(version):
    path = VEHICLE[version]
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmus.sh first")
    return str(path)


@pytest.fixture(params=list(VEHICLE), ids=lambda v: f"fmi{v[0]}")
def version(request):
    return request.param


def reference(stop, step, **parameters):
    """The vehicle crate's own run (examples/vehicle_reference_run.rs) as an array."""
    command = [
        "cargo", "run", "--release", "--quiet", "-p", "vehicle",
        "--example", "vehicle_reference_run", "--", repr(stop), repr(step),
    ] + [f"{name}={value!r}" for name, value in parameters.items()]
    text = subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return np.array([[float(x) for x in line.split(",")] for line in text.splitlines()])


def test_validates_and_declares_co_simulation_only(version):
    assert validate_fmu(vehicle_path(version)) == []
    md = read_model_description(vehicle_path(version))
    assert md.coSimulation is not None and md.modelExchange is None
    assert md.coSimulation.modelIdentifier == "VehicleRoadInput"
    types = {v.type for v in md.modelVariables}
    assert "Enumeration" not in types, "libcosim ignores enumerations"
    road_class = next(v for v in md.modelVariables if v.name == "road.class")
    assert road_class.type in ("Integer", "Int32")
    assert (int(road_class.min), int(road_class.max)) == (1, 5)


def test_mount_outputs_are_named_like_the_isolators_base_inputs(version):
    vehicle = {v.name: v for v in read_model_description(vehicle_path(version)).modelVariables}
    isolator = {v.name: v for v in read_model_description(isolator_fmu_path(version)).modelVariables}
    for name in MOUNT:
        assert vehicle[name].causality == "output"
        base = isolator[name.replace("mount.", "base.")]
        assert base.causality == "input" and base.unit == vehicle[name].unit
    for name in ["fx", "fy", "torque"]:
        assert vehicle[f"mount.{name}"].causality == "input"
        assert isolator[f"base.{name}"].causality == "output"
        assert vehicle[f"mount.{name}"].unit == isolator[f"base.{name}"].unit


@pytest.mark.parametrize("parameters", [{}, {"road.class": 5, "road.seed": 7, "speed": 13.5}],
                         ids=["defaults", "class-E"])
def test_zero_load_run_is_the_vehicle_crates_own_bit_for_bit(version, parameters):
    stop, step = 2.0, 1e-3
    expected = reference(stop, step, **parameters)
    result = simulate_fmu(vehicle_path(version), stop_time=stop, output_interval=step,
                          start_values=parameters, output=MOUNT + ["mount.ay"])
    got = np.column_stack([result["time"]] + [result[name] for name in MOUNT + ["mount.ay"]])
    # fmpy also records the start (row 0); the reference prints the step ends.
    assert got.shape == (expected.shape[0] + 1, expected.shape[1])
    assert np.all(got[0, 1:7] == 0.0), "starts at its static equilibrium"
    np.testing.assert_array_equal(got[1:], expected)
    # The road has moved the car: 2 s at the default 20 m/s is past the 20 m fade-in.
    assert np.abs(expected[:, 2]).max() > 1e-4


@pytest.mark.parametrize("name, value, words", [
    ("body.mass", 0.0, "masses"),
    ("speed", -1.0, "speed"),
    ("road.class", 6, "road.class"),
    ("solver.maxStep", 0.0, "solver.maxStep"),
])
def test_a_bad_parameter_is_an_error_with_a_message(version, name, value, words):
    messages = []

    def logger(*args):
        message = args[-1]
        messages.append(message.decode() if isinstance(message, bytes) else str(message))

    with pytest.raises(Exception):
        simulate_fmu(vehicle_path(version), stop_time=0.01, start_values={name: value},
                     logger=logger, debug_logging=True)
    assert any(words in message for message in messages), messages


def test_coupled_master_loop_runs_both_ways_and_fmi_versions_agree(tmp_path):
    """examples/vehicle/coupled_ride.py: the fmpy master loop over coupled_ride.ssd couples
    vehicle and isolator two-way for 2.5 s (1.2 s past the fade-in at 15 m/s) without a
    Discard, the same figures through FMI 2.0 and 3.0."""
    import sys
    sys.path.insert(0, str(ROOT / "examples" / "vehicle"))
    from coupled_ride import fmpy_run, pack_ssp, rms

    runs = {fmi: fmpy_run(pack_ssp(tmp_path, fmi), stop=2.5, step=1e-3) for fmi in ("2", "3")}
    assert runs["2"]["time"].shape == (2500,)
    for name in runs["2"]:
        np.testing.assert_allclose(runs["3"][name], runs["2"][name], rtol=0, atol=1e-12)
    settled = runs["3"]["time"] > 2.0
    payload = rms(runs["3"]["isolator.platform.ay"][settled])
    body = rms(runs["3"]["vehicle.mount.ay"][settled])
    assert np.isfinite(payload) and 0.1 < body < 10.0, (payload, body)
