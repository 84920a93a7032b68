"""Two-way coupling of the vehicle FMU and the isolator FMU with a plain fmpy master loop, in
libcosim's exchange order, and the ride figure: the payload's RMS vertical acceleration against
the body's at the mount.

Connections (what the SSP file will declare):

    vehicle.mount.{x,y,theta,vx,vy,omega}  ->  isolator.base.{x,y,theta,vx,vy,omega}
    isolator.base.{fx,fy,torque}           ->  vehicle.mount.{fx,fy,torque}

Exchange order (as libcosim 0.0.6 does it, notes/vehicle-coupling.md): after initialization
every connected input gets the other FMU's initial output; then each step of size h uses the
outputs at the start of that step (Jacobi, zero-order hold): step both FMUs from t to t + h,
read all outputs, set all connected inputs. The isolator derives its base velocity from the
base displacements it receives (its default `baseVelocitySource = Automatic`), so the velocity
connections only matter with `FromInputs`.

    .venv/bin/python examples/vehicle/coupled_ride.py [--fmi 2|3] [--stop 10] [--step 1e-3]
        [--class 3] [--seed 1] [--speed 20] [--quick]

Prints the RMS of the payload's (isolator `platform.ay`) and of the body's (vehicle `mount.ay`)
vertical acceleration after the road's fade-in, and their ratio.
"""

import argparse
import pathlib
import shutil

import numpy as np
from fmpy import extract, instantiate_fmu, read_model_description

ROOT = pathlib.Path(__file__).resolve().parents[2]
MOTION = ["x", "y", "theta", "vx", "vy", "omega"]
LOAD = ["fx", "fy", "torque"]


class Slave:
    """One FMU instance with the same get/set/step calls for FMI 2.0 and 3.0."""

    def __init__(self, path, name, start_values=None):
        self.md = read_model_description(path)
        self.unzip = extract(path)
        self.fmi2 = self.md.fmiVersion == "2.0"
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.name = name
        self.fmu = instantiate_fmu(self.unzip, self.md, fmi_type="CoSimulation")
        if self.fmi2:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0)
        for name_, value in (start_values or {}).items():
            self.set_any(name_, value)
        self.fmu.exitInitializationMode()

    def set_any(self, name, value):
        vr, kind = [self.vr[name]], self.types[name]
        if kind in ("Integer", "Int32"):
            (self.fmu.setInteger if self.fmi2 else self.fmu.setInt32)(vr, [int(value)])
        elif kind == "Boolean":
            self.fmu.setBoolean(vr, [bool(value)])
        else:
            self.set(vr, [float(value)])

    def get(self, names):
        vrs = [self.vr[n] for n in names]
        return (self.fmu.getReal if self.fmi2 else self.fmu.getFloat64)(vrs)

    def set(self, vrs, values):
        (self.fmu.setReal if self.fmi2 else self.fmu.setFloat64)(vrs, values)

    def set_named(self, names, values):
        self.set([self.vr[n] for n in names], list(values))

    def step(self, time, step):
        self.fmu.doStep(currentCommunicationPoint=time, communicationStepSize=step)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzip, ignore_errors=True)


def coupled_run(fmi="3", stop=10.0, step=1e-3, road_class=3, seed=1, speed=20.0):
    """Runs the coupled pair; returns time, payload (platform.ay) and body (mount.ay)
    accelerations, and the mount's vertical displacement."""
    folder = ROOT / "dist" / f"fmi{fmi}"
    vehicle = Slave(str(folder / "VehicleRoadInput.fmu"), "vehicle",
                    {"road.class": road_class, "road.seed": seed, "speed": speed})
    isolator = Slave(str(folder / "CoupledIsolator.fmu"), "isolator")
    mount_out = [f"mount.{m}" for m in MOTION]
    base_in = [f"base.{m}" for m in MOTION]
    load_out = [f"base.{m}" for m in LOAD]
    load_in = [f"mount.{m}" for m in LOAD]

    def exchange():
        motion = vehicle.get(mount_out)
        load = isolator.get(load_out)
        isolator.set_named(base_in, motion)
        vehicle.set_named(load_in, load)

    exchange()
    n = int(round(stop / step))
    rows = []
    try:
        for k in range(n):
            time = k * step
            vehicle.step(time, step)
            isolator.step(time, step)
            exchange()
            payload, = isolator.get(["platform.ay"])
            body, mount_y = vehicle.get(["mount.ay", "mount.y"])
            rows.append(((k + 1) * step, payload, body, mount_y))
    finally:
        vehicle.close()
        isolator.close()
    return np.array(rows)


def rms(values):
    return float(np.sqrt(np.mean(np.square(values))))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmi", choices=["2", "3"], default="3")
    parser.add_argument("--stop", type=float, default=10.0)
    parser.add_argument("--step", type=float, default=1e-3)
    parser.add_argument("--class", dest="road_class", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--speed", type=float, default=20.0)
    parser.add_argument("--quick", action="store_true", help="3 s (1 s past the fade-in at 20 m/s)")
    args = parser.parse_args()
    stop = 3.0 if args.quick else args.stop
    result = coupled_run(args.fmi, stop, args.step, args.road_class, args.seed, args.speed)
    # The road fades in over its first 20 m: measure after it (and a settling second).
    settled = result[:, 0] > 20.0 / args.speed + 1.0
    payload, body = rms(result[settled, 1]), rms(result[settled, 2])
    print(f"FMI {args.fmi}.0, class {'ABCDE'[args.road_class - 1]} road (seed {args.seed}) "
          f"at {args.speed} m/s, {stop} s at h = {args.step} s, "
          f"RMS over t > {20.0 / args.speed + 1.0:.2f} s:")
    print(f"  body at the mount (mount.ay):  {body:.5f} m/s^2")
    print(f"  payload (platform.ay):         {payload:.5f} m/s^2")
    print(f"  payload / body:                {payload / body:.4f}")
    print(f"  mount.y range: {result[:, 3].min() * 1e3:.3f} .. {result[:, 3].max() * 1e3:.3f} mm")


if __name__ == "__main__":
    main()
