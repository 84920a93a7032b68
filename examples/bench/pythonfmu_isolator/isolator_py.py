"""The NumPy/SciPy isolator (examples/bench/isolator_numpy.py) packaged as an
FMI 2.0 Co-Simulation FMU with pythonfmu: what a Python user would build
instead of a native FMU. Build it with build.py in this folder.

Same built-in sweep excitation, tolerance parameters and output names as the
native CoupledIsolator FMU, starting at static equilibrium at rest relative to
the base. No base inputs: the benchmark drives both FMUs with the built-in
sweep only.

How doStep integrates (parameter solver.restartEachStep):

- false (default, the fair contender): one scipy DOP853 (or RK45) integrator
  object lives across communication points, stepping freely and keeping its
  step size, and the state at t + h comes from its dense output; that is
  exactly what solve_ivp does inside the NumPy peer, so the accuracy is the
  same at the same tolerances, and the native FMU works the same way
  (adaptive solver that keeps its step size across communication points).
- true (the naive way): solve_ivp over [t, t + h] in every doStep, which
  re-selects the initial step each time.
"""

import math

import numpy as np
from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from scipy.integrate import DOP853, RK45, solve_ivp

import isolator_numpy as iso

OUTPUTS = [
    "platform.x", "platform.y", "platform.theta", "platform.vx", "platform.vy", "platform.omega",
    "platform.ax", "platform.ay", "platform.alpha",
    "deflection.x", "deflection.y", "deflection.theta", "deflection.compression",
    "base.fx", "base.fy", "base.torque", "energy.potential", "energy.kinetic",
]
STATE = OUTPUTS[:6]


class CoupledIsolatorPy(Fmi2Slave):
    description = "Coupled isolator (MODEL.md), NumPy + SciPy, packaged with pythonfmu (benchmark peer)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.values = {name: 0.0 for name in OUTPUTS}
        self.par = {
            "excitation.amplitudeX": 0.0, "excitation.amplitudeY": 0.0, "excitation.amplitudeTheta": 0.0,
            "excitation.fStart": 0.0, "excitation.fEnd": 0.0, "excitation.duration": 60.0,
            "solver.relativeTolerance": 1e-8, "solver.absoluteTolerance": 1e-10,
        }
        self.method = 1  # 1 DOP853, 2 RK45
        self.restart = False
        self.stop_time = None
        self.solver = None
        self.dense = None
        self.z = None

        def param(name):
            return Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable,
                        getter=lambda: self.par[name], setter=lambda v: self.par.__setitem__(name, v))

        for name in self.par:
            self.register_variable(param(name), nested=False)
        self.register_variable(Integer(
            "solver.method", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable,
            description="1 DOP853, 2 RK45", getter=lambda: self.method,
            setter=lambda v: setattr(self, "method", int(v))), nested=False)
        self.register_variable(Boolean(
            "solver.restartEachStep", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable,
            description="solve_ivp anew over every communication step", getter=lambda: self.restart,
            setter=lambda v: setattr(self, "restart", bool(v))), nested=False)
        for name in OUTPUTS:
            self.register_variable(Real(name, causality=Fmi2Causality.output,
                                        getter=lambda name=name: self.values[name]), nested=False)

    # ------------------------------------------------------------------
    def setup_experiment(self, start_time, stop_time, tolerance):
        self.start_time = start_time
        self.stop_time = stop_time
        if tolerance is not None:
            self.par["solver.relativeTolerance"] = tolerance

    def exit_initialization_mode(self):
        p = self.par
        self.sweep = iso.Sweep(p["excitation.amplitudeX"], p["excitation.amplitudeY"], p["excitation.amplitudeTheta"],
                               p["excitation.fStart"], p["excitation.fEnd"], p["excitation.duration"])
        self.model = iso.Isolator()
        t0 = getattr(self, "start_time", 0.0)
        u, v = self.sweep.base(t0)
        self.z = self.model.rest_state(self.model.equilibrium(u[2]), u, v)
        self.t = t0
        self.solver = None
        self.dense = None
        self._update_outputs()

    def _f(self, t, z):
        u, v = self.sweep.base(t)
        return self.model.rhs(z, u, v)

    def do_step(self, current_time, step_size):
        t_next = current_time + step_size
        rtol, atol = self.par["solver.relativeTolerance"], self.par["solver.absoluteTolerance"]
        if self.restart:
            method = "DOP853" if self.method == 1 else "RK45"
            sol = solve_ivp(self._f, (current_time, t_next), self.z, method=method, rtol=rtol, atol=atol)
            if not sol.success:
                self.log(f"solve_ivp failed: {sol.message}")
                return False
            self.z = sol.y[:, -1]
        else:
            if self.solver is None:
                bound = self.stop_time if self.stop_time is not None else math.inf
                cls = DOP853 if self.method == 1 else RK45
                self.solver = cls(self._f, current_time, self.z, max(bound, t_next), rtol=rtol, atol=atol)
            solver = self.solver
            while solver.t < t_next:
                message = solver.step()
                self.dense = None
                if solver.status == "failed":
                    self.log(f"integrator failed: {message}")
                    return False
            if solver.t == t_next:
                self.z = solver.y
            else:
                # One dense-output polynomial per solver step, reused for every
                # communication point inside it (DOP853's costs 3 extra evaluations).
                if self.dense is None:
                    self.dense = solver.dense_output()
                self.z = self.dense(t_next)
        self.t = t_next
        self._update_outputs()
        return True

    def _update_outputs(self):
        u, v = self.sweep.base(self.t)
        values = self.values
        for k, name in enumerate(STATE):
            values[name] = float(self.z[k])
        for name, value in self.model.outputs(self.z, u, v).items():
            if name in values:
                values[name] = float(value)
