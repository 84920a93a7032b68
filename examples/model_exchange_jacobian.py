"""Does the FMU's exact Jacobian help an implicit integrator? A stiff case
through the FMI 2.0 Model Exchange interface, integrated by SUNDIALS CVode
(BDF, dense linear solver) with and without the Jacobian from
fmi2GetDirectionalDerivative.

fmpy's own CVode driver (fmpy.sundials.CVodeSolver, fmpy 0.3.32) never passes
a Jacobian to CVode: it always uses CVode's difference-quotient Jacobian. This
script builds the same solver, with the same callbacks, and optionally
registers a Jacobian function (CVodeSetJacFn) whose columns are directional
derivatives of der(platform.*) with respect to the six states.

The stiff case (the defaults): hinge stiffness and hinge damping both 1e6
times the defaults, so the legs are nearly rigid and their fast modes decay
within microseconds while the base moves at 1 Hz; relative tolerance 1e-10
(absolute: 1e-10 times the nominals), 10 s, output every 10 ms. Measured
(fmpy 0.3.32, SUNDIALS 7): 7482 steps with CVode's difference-quotient
Jacobian against 2098 with the FMU's, 11326 against 2130 right-hand-side
evaluations, 164 against 35 Jacobian evaluations, 573 against 6 error-test
failures, 45 against 0 Newton convergence failures. Where the steps are set
by accuracy rather than stiffness (the same legs under a 1-20 Hz sweep,
`--f-end 20 --stop 1`) both take about 2070 steps and the exact Jacobian
saves only the 6 right-hand sides of each difference-quotient Jacobian.

    $(scripts/venv.sh) examples/model_exchange_jacobian.py [--stop 10] [--rtol 1e-10] \
        [--stiffness 1e6] [--damping 1e6] [--f-end 1] [--interval 0.01]
"""

import argparse
import ctypes
import pathlib
import shutil
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model
from fmpy.simulation import Input
from fmpy.sundials import CVodeSolver
from fmpy.sundials.libraries import sundials_cvode, sundials_sunmatrixdense
from fmpy.sundials.nvector_serial import NV_DATA_S
from fmpy.sundials.sundials_nvector import N_Vector
from fmpy.sundials.sundials_matrix import SUNMatrix

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "dist" / "fmi2" / "CoupledIsolator.fmu"

sunrealtype = ctypes.c_double
CVLsJacFn = ctypes.CFUNCTYPE(
    ctypes.c_int, sunrealtype, N_Vector, N_Vector, SUNMatrix, ctypes.c_void_p, N_Vector, N_Vector, N_Vector
)
CVodeSetJacFn = sundials_cvode.CVodeSetJacFn
CVodeSetJacFn.argtypes = [ctypes.c_void_p, CVLsJacFn]
CVodeSetJacFn.restype = ctypes.c_int
SUNDenseMatrix_Data = sundials_sunmatrixdense.SUNDenseMatrix_Data
SUNDenseMatrix_Data.argtypes = [SUNMatrix]
SUNDenseMatrix_Data.restype = ctypes.POINTER(sunrealtype)


def counter(name):
    function = getattr(sundials_cvode, name)
    function.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_long)]
    function.restype = ctypes.c_int

    def read(mem):
        value = ctypes.c_long(0)
        assert function(mem, ctypes.byref(value)) == 0, name
        return value.value

    return read


COUNTERS = {
    "steps": counter("CVodeGetNumSteps"),
    "rhs evaluations (integrator)": counter("CVodeGetNumRhsEvals"),
    "rhs evaluations (difference-quotient Jacobian)": counter("CVodeGetNumLinRhsEvals"),
    "Jacobian evaluations": counter("CVodeGetNumJacEvals"),
    "Newton iterations": counter("CVodeGetNumNonlinSolvIters"),
    "Newton convergence failures": counter("CVodeGetNumNonlinSolvConvFails"),
    "error-test failures": counter("CVodeGetNumErrTestFails"),
}


def run(use_jacobian, stop_time, rtol, stiffness_factor, damping_factor, output_interval, f_end):
    md = read_model_description(str(FMU))
    unzipdir = extract(str(FMU))
    try:
        vr = {v.name: v.valueReference for v in md.modelVariables}
        fmu = FMU2Model(
            guid=md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.modelExchange.modelIdentifier,
            instanceName="stiff",
        )
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        names = ["k1", "k2", "k3", "c1", "c2", "c3"]
        starts = {v.name: float(v.start) for v in md.modelVariables if v.name in names}
        factors = [stiffness_factor] * 3 + [damping_factor] * 3
        fmu.setReal([vr[n] for n in names], [f * starts[n] for f, n in zip(factors, names)])
        sweep = {
            "excitation.amplitudeY": 0.2e-3,
            "excitation.fStart": 1.0,
            "excitation.fEnd": f_end,
            "excitation.duration": stop_time,
        }
        fmu.setReal([vr[n] for n in sweep], list(sweep.values()))
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        info = fmu.newDiscreteStates()
        assert not info[0]
        fmu.enterContinuousTimeMode()

        states = [vr[n] for n in ["platform.x", "platform.y", "platform.theta", "platform.vx", "platform.vy", "platform.omega"]]
        derivatives = [vr[f"der({md.modelVariables[s].name})"] for s in states]
        jacobian_calls = [0]

        def jacobian(t, y, fy, matrix, user_data, tmp1, tmp2, tmp3):
            # CVode hands the state it linearises at; the FMU must be there.
            fmu.setTime(t)
            fmu.setContinuousStates(NV_DATA_S(y), 6)
            data = SUNDenseMatrix_Data(matrix)
            for j in range(6):
                seed = [0.0] * 6
                seed[j] = 1.0
                column = fmu.getDirectionalDerivative(derivatives, states, seed)
                for i in range(6):
                    data[j * 6 + i] = column[i]  # column-major
            jacobian_calls[0] += 1
            return 0

        solver = CVodeSolver(
            nx=6,
            nz=0,
            get_x=fmu.getContinuousStates,
            set_x=fmu.setContinuousStates,
            get_dx=fmu.getDerivatives,
            get_z=fmu.getEventIndicators,
            get_nominals=fmu.getNominalsOfContinuousStates,
            set_time=fmu.setTime,
            input=Input(fmu, md, None),
            startTime=0.0,
            maxStep=stop_time / 50.0,
            relativeTolerance=rtol,
            maxNumSteps=10**7,
        )
        jacobian_fn = CVLsJacFn(jacobian)  # kept alive until the end of the run
        if use_jacobian:
            assert CVodeSetJacFn(solver.cvode_mem, jacobian_fn) == 0
        t = 0.0
        ys = []
        started = time.perf_counter()
        while t < stop_time - 1e-12:
            t_next = min(t + output_interval, stop_time)
            _, _, t = solver.step(t, t_next)
            fmu.setTime(t)
            ys.append(fmu.getReal([vr["platform.y"]])[0])
        elapsed = time.perf_counter() - started
        stats = {name: read(solver.cvode_mem) for name, read in COUNTERS.items()}
        stats["Jacobian callbacks into the FMU"] = jacobian_calls[0]
        stats["wall time, s"] = round(elapsed, 3)
        fmu.terminate()
        fmu.freeInstance()
        return np.array(ys), stats
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stop", type=float, default=10.0)
    parser.add_argument("--rtol", type=float, default=1e-10)
    parser.add_argument("--stiffness", type=float, default=1e6, help="factor on k1, k2, k3")
    parser.add_argument("--damping", type=float, default=1e6, help="factor on c1, c2, c3")
    parser.add_argument("--interval", type=float, default=1e-2, help="output interval, s")
    parser.add_argument("--f-end", type=float, default=1.0, help="sweep end frequency, Hz (from 1 Hz; 1 = a harmonic)")
    args = parser.parse_args()
    case = (args.stop, args.rtol, args.stiffness, args.damping, args.interval, args.f_end)
    y_dq, dq = run(False, *case)
    y_exact, exact = run(True, *case)
    width = max(len(k) for k in dq)
    print(
        f"k x {args.stiffness:g}, c x {args.damping:g}, 1-{args.f_end:g} Hz sweep for {args.stop} s, "
        f"rtol {args.rtol:g}, output every {args.interval:g} s"
    )
    print(f"{'':{width}}  {'CVode DQ Jacobian':>18}  {'FMU exact Jacobian':>18}")
    for key in dq:
        print(f"{key:{width}}  {dq[key]:>18}  {exact[key]:>18}")
    swing = np.ptp(y_dq)
    print(f"max |platform.y difference| = {np.max(np.abs(y_dq - y_exact)):.3e} m (swing {swing:.3e} m)")


if __name__ == "__main__":
    main()
