"""The coupled isolator written the way a researcher would: NumPy for the model,
scipy.integrate.solve_ivp for the time integration.

An independent second implementation of MODEL.md §2-§6, written from the
specification (not from the Rust code), used to check the FMU and as a
benchmark peer:

- leg kinematics in closed form (§4) with the per-leg closure
  gamma = 2 pi + s_i qt - alpha - beta,
- the elastic energy V and its exact gradient dV/dq, by the chain rule through
  the inverse of the 2x2 Jacobian of the two-rod chain (§5),
- hinge damping C(q) = sum_i sum_j c_j J_ij^T J_ij plus the optional
  generalised dampers cx, cy, ctheta,
- relative pose and velocity for a turning base, the wrench on platform and
  base, absolute equations of motion with gravity (§6),
- the built-in sweep excitation of INTERFACE.md,
- static equilibrium by Newton from qy = -h0/2, and
- simulate(): solve_ivp (DOP853 or RK45) with outputs at every dt_out.

    python examples/bench/isolator_numpy.py          # §7 figures and a 3 s sweep
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.integrate import solve_ivp

TWO_PI = 2.0 * math.pi

#: The paper's hinge stiffnesses, before the one scale factor of MODEL.md §7.
PAPER_K = (4.5, 1.5, 1.1)
#: The paper's QZS load at Ycomp = 0.5 that fixes that factor.
QZS_LOAD = 10.57


class OutOfRange(ValueError):
    """A pose where a leg cannot close or the platform reaches the base."""


@dataclass(frozen=True)
class Params:
    """MODEL.md §3 and §7 defaults, SI units. k1..k3 default to the paper's
    values scaled so that Fy(Ycomp = 0.5) = 10.57 N (see default_params())."""

    l1: float = 12e-3
    l2: float = 14e-3
    l3: float = 5e-3
    d0: float = 12e-3
    h0: float = 20e-3
    alpha0: float = 0.48 * math.pi
    beta0: float = 0.71 * math.pi
    k1: float = PAPER_K[0]
    k2: float = PAPER_K[1]
    k3: float = PAPER_K[2]
    c1: float = 1.2e-4
    c2: float = 1.2e-4
    c3: float = 1.2e-4
    cx: float = 0.0
    cy: float = 0.0
    ctheta: float = 0.0
    m: float = 1.086
    I: float = 2.0e-4
    g: float = 9.81


@dataclass(frozen=True)
class Sweep:
    """Built-in base excitation (INTERFACE.md): every axis moves by
    A sin(2 pi (fS t + (fE - fS) t^2 / (2 T))) for t <= T, then at fE with
    continuous phase. Velocity is the exact time derivative."""

    amplitude_x: float = 0.0
    amplitude_y: float = 0.0
    amplitude_theta: float = 0.0
    f_start: float = 0.0
    f_end: float = 0.0
    duration: float = 60.0

    def phase(self, t):
        """Phase in cycles and frequency (Hz) at time t."""
        fs, fe, T = self.f_start, self.f_end, self.duration
        if t <= T:
            return fs * t + (fe - fs) * t * t / (2.0 * T), fs + (fe - fs) * t / T
        return fs * T + (fe - fs) * T / 2.0 + fe * (t - T), fe

    def base(self, t):
        """Base pose (xs, ys, ts) and velocity (vxs, vys, ws) at time t."""
        cycles, frequency = self.phase(t)
        angle = TWO_PI * cycles
        sin, cos = math.sin(angle), math.cos(angle)
        rate = TWO_PI * frequency * cos
        ax, ay, at = self.amplitude_x, self.amplitude_y, self.amplitude_theta
        return (ax * sin, ay * sin, at * sin), (ax * rate, ay * rate, at * rate)


#: The paper's three-direction case of issue 5 (60 s, 0-30 Hz).
PAPER_SWEEP = Sweep(amplitude_x=0.35e-3, amplitude_y=0.225e-3, amplitude_theta=0.01,
                    f_start=0.0, f_end=30.0, duration=60.0)


class Isolator:
    """The model for one parameter set. Vectorised over the four legs."""

    def __init__(self, params: Params | None = None):
        p = params or default_params()
        self.p = p
        self.gamma0 = TWO_PI - p.alpha0 - p.beta0
        # §3: undeformed geometry.
        self.cxg = p.l1 * math.cos(p.alpha0) - p.l2 * math.cos(p.alpha0 + p.beta0)
        self.H = p.l1 * math.sin(p.alpha0) - p.l2 * math.sin(p.alpha0 + p.beta0)
        self.r = np.array([-(p.d0 + p.l3), -(p.d0 - p.l3), p.d0 - p.l3, p.d0 + p.l3])
        self.s = np.array([1.0, -1.0, 1.0, -1.0])
        self.a = self.r - self.s * self.cxg
        self.rs = self.r * self.s
        self._kk = np.array([p.k1, p.k2, p.k3])
        self._cc = np.array([p.c1, p.c2, p.c3])
        self._cq = np.array([p.cx, p.cy, p.ctheta])
        self._l11, self._l22, self._l12 = p.l1 * p.l1, p.l2 * p.l2, p.l1 * p.l2

    # ---------------------------------------------------------------- §4
    def legs(self, q):
        """Hinge angles (3, 4): rows alpha, beta, gamma; columns legs 1..4, and
        their gradients J (3, 4, 3): angle j of leg i w.r.t. (qx, qy, qt)."""
        p = self.p
        qx, qy, qt = q
        if qy <= -self.H:
            raise OutOfRange(f"platform reaches the base at q = {tuple(q)} (qy <= -H = {-self.H:.6g})")
        cq, sq = math.cos(qt), math.sin(qt)
        s, r = self.s, self.r
        px = s * (qx + r * cq - self.a)
        py = self.H + qy + r * sq
        d2 = px * px + py * py
        d = np.sqrt(d2)
        bad = (d >= p.l1 + p.l2) | (d <= abs(p.l1 - p.l2))
        if bad.any():
            leg = int(np.argmax(bad)) + 1
            raise OutOfRange(f"leg {leg} cannot close at q = {tuple(q)} (D = {d[leg - 1]:.6g})")
        beta = np.arccos((self._l11 + self._l22 - d2) / (2.0 * self._l12))
        alpha = np.arctan2(py, px) + np.arccos((self._l11 + d2 - self._l22) / (2.0 * p.l1 * d))
        gamma = TWO_PI + s * qt - alpha - beta
        # Chain Jacobian dP/d(alpha, beta) and its inverse (det = -l1 l2 sin beta).
        sa, ca = np.sin(alpha), np.cos(alpha)
        sab, cab = np.sin(alpha + beta), np.cos(alpha + beta)
        j11 = -p.l1 * sa + p.l2 * sab
        j12 = p.l2 * sab
        j21 = p.l1 * ca - p.l2 * cab
        j22 = -p.l2 * cab
        det = j11 * j22 - j12 * j21
        # dP/dq: Px = s (qx + r cos qt - a), Py = H + qy + r sin qt.
        dpx_dt = -self.rs * sq
        dpy_dt = r * cq
        J = np.empty((3, 4, 3))
        # d(alpha, beta)/dP = inv(Jc) = [[j22, -j12], [-j21, j11]] / det.
        ia_x, ia_y = j22 / det, -j12 / det
        ib_x, ib_y = -j21 / det, j11 / det
        J[0, :, 0] = ia_x * s
        J[0, :, 1] = ia_y
        J[0, :, 2] = ia_x * dpx_dt + ia_y * dpy_dt
        J[1, :, 0] = ib_x * s
        J[1, :, 1] = ib_y
        J[1, :, 2] = ib_x * dpx_dt + ib_y * dpy_dt
        J[2, :, :] = -J[0] - J[1]
        J[2, :, 2] += s
        return np.array([alpha, beta, gamma]), J

    # ---------------------------------------------------------------- §5
    def deviations(self, angles):
        p = self.p
        return angles - np.array([[p.alpha0], [p.beta0], [self.gamma0]])

    def potential(self, q):
        angles, _ = self.legs(q)
        dev = self.deviations(angles)
        return 0.5 * float(self._kk @ (dev * dev).sum(axis=1))

    def gradient(self, q):
        """Exact dV/dq = sum_i sum_j k_j (angle_ij - angle0_j) J_ij."""
        angles, J = self.legs(q)
        dev = self.deviations(angles)
        return np.einsum("j,ji,jik->k", self._kk, dev, J)

    def damping_matrix(self, q):
        """C(q) = sum_i sum_j c_j J_ij^T J_ij + diag(cx, cy, ctheta)."""
        _, J = self.legs(q)
        return np.einsum("j,jik,jil->kl", self._cc, J, J) + np.diag(self._cq)

    def generalised_force(self, q, qdot):
        """Q = -dV/dq - C(q) qdot in the base frame, with dV/dq."""
        angles, J = self.legs(q)
        dev = self.deviations(angles)
        grad = np.einsum("j,ji,jik->k", self._kk, dev, J)
        rates = J @ qdot  # (3, 4): d angle_ij / dt
        damping = np.einsum("j,ji,jik->k", self._cc, rates, J) + self._cq * qdot
        return -grad - damping, grad

    def relative(self, z, u, v):
        """Relative pose q and velocity qdot (base frame) from the absolute
        state z = (X, Y, T, VX, VY, W), base pose u and base velocity v."""
        X, Y, T, VX, VY, W = z
        xs, ys, ts = u
        vxs, vys, ws = v
        c, s = math.cos(ts), math.sin(ts)
        dx, dy = X - xs, self.H + Y - ys
        qx = c * dx + s * dy
        qyH = -s * dx + c * dy
        dvx, dvy = VX - vxs, VY - vys
        q = np.array([qx, qyH - self.H, T - ts])
        qdot = np.array([c * dvx + s * dvy + ws * qyH, -s * dvx + c * dvy - ws * qx, W - ws])
        return q, qdot, c, s

    # ---------------------------------------------------------------- §6
    def rhs(self, z, u, v):
        """dz/dt for the absolute state z with base pose u and velocity v."""
        q, qdot, c, s = self.relative(z, u, v)
        Q, _ = self.generalised_force(q, qdot)
        p = self.p
        fx = c * Q[0] - s * Q[1]
        fy = s * Q[0] + c * Q[1]
        return np.array([z[3], z[4], z[5], fx / p.m, fy / p.m - p.g, Q[2] / p.I])

    def outputs(self, z, u, v):
        """Platform acceleration, deflection, the load on the base, energies."""
        q, qdot, c, s = self.relative(z, u, v)
        angles, J = self.legs(q)
        dev = self.deviations(angles)
        grad = np.einsum("j,ji,jik->k", self._kk, dev, J)
        rates = J @ qdot
        Q = -grad - np.einsum("j,ji,jik->k", self._cc, rates, J) - self._cq * qdot
        p = self.p
        fx = c * Q[0] - s * Q[1]
        fy = s * Q[0] + c * Q[1]
        rx, ry = z[0] - u[0], self.H + z[1] - u[1]
        torque = -(Q[2] + rx * fy - ry * fx)
        return {
            "platform.ax": fx / p.m, "platform.ay": fy / p.m - p.g, "platform.alpha": Q[2] / p.I,
            "deflection.x": q[0], "deflection.y": q[1], "deflection.theta": q[2],
            "deflection.compression": -q[1] / p.h0,
            "base.fx": -fx, "base.fy": -fy, "base.torque": torque,
            "energy.potential": 0.5 * float(self._kk @ (dev * dev).sum(axis=1)) + p.m * p.g * z[1],
            "energy.kinetic": 0.5 * p.m * (z[3] ** 2 + z[4] ** 2) + 0.5 * p.I * z[5] ** 2,
        }

    def equilibrium(self, ts=0.0, tol=1e-12, max_iter=50):
        """Relative pose q with dV/dq = R(-ts) (0, -m g), by Newton from
        qy = -h0/2. The Newton matrix is the central-difference Jacobian of the
        exact gradient (it only steers the iteration; the solution is exact)."""
        p = self.p
        target = np.array([math.sin(ts) * -p.m * p.g, math.cos(ts) * -p.m * p.g, 0.0])  # R(-ts) (0, -m g)
        q = np.array([0.0, -p.h0 / 2.0, 0.0])
        for _ in range(max_iter):
            residual = self.gradient(q) - target
            K = self.stiffness_matrix(q)
            dq = np.linalg.solve(K, -residual)
            q = q + dq
            if np.max(np.abs(dq) / np.array([1e-3, 1e-3, 1e-2])) < tol:
                return q
        raise RuntimeError(f"equilibrium: Newton did not converge (last q = {q})")

    def stiffness_matrix(self, q, h=None):
        """d2V/dq2 by central differences of the exact gradient."""
        h = h or np.array([1e-7, 1e-7, 1e-6])
        K = np.empty((3, 3))
        for k in range(3):
            e = np.zeros(3)
            e[k] = h[k]
            K[:, k] = (self.gradient(q + e) - self.gradient(q - e)) / (2.0 * h[k])
        return 0.5 * (K + K.T)

    def rest_state(self, q, u, v):
        """Absolute state with relative pose q at rest relative to the base."""
        xs, ys, ts = u
        vxs, vys, ws = v
        c, s = math.cos(ts), math.sin(ts)
        qyH = q[1] + self.H
        X = xs + c * q[0] - s * qyH
        Y = ys - self.H + s * q[0] + c * qyH
        rvx, rvy = -ws * qyH, ws * q[0]  # base-frame velocity for qdot = 0
        return np.array([X, Y, q[2] + ts, vxs + c * rvx - s * rvy, vys + s * rvx + c * rvy, ws])


def default_params(**overrides) -> Params:
    """§7 defaults; k1..k3 = the paper's (4.5, 1.5, 1.1) times the factor that
    makes Fy(Ycomp = 0.5) = 10.57 N (V is linear in k, so one evaluation fixes it)."""
    base = replace(Params(), k1=PAPER_K[0], k2=PAPER_K[1], k3=PAPER_K[2])
    unscaled = Isolator(base)
    fy = -unscaled.gradient(np.array([0.0, -0.5 * base.h0, 0.0]))[1]
    scale = QZS_LOAD / fy
    p = replace(base, k1=PAPER_K[0] * scale, k2=PAPER_K[1] * scale, k3=PAPER_K[2] * scale)
    return replace(p, **overrides)


@dataclass
class Simulation:
    model: Isolator
    sweep: Sweep
    z0: np.ndarray
    rhs_calls: int = field(default=0)

    def f(self, t, z):
        self.rhs_calls += 1
        u, v = self.sweep.base(t)
        return self.model.rhs(z, u, v)


def simulate(t_end=60.0, dt_out=1e-3, rtol=1e-10, atol=1e-12, method="DOP853",
             sweep: Sweep = PAPER_SWEEP, params: Params | None = None, t_start=0.0):
    """Runs from static equilibrium at rest relative to the base at t_start to
    t_end with solve_ivp, outputs at every dt_out. Returns a dict with "time",
    "platform.x/.y/.theta/.vx/.vy/.omega", "rhs_calls", "seconds"."""
    model = Isolator(params)
    u0, v0 = sweep.base(t_start)
    z0 = model.rest_state(model.equilibrium(u0[2]), u0, v0)
    sim = Simulation(model, sweep, z0)
    n = int(round((t_end - t_start) / dt_out))
    t_eval = t_start + dt_out * np.arange(n + 1)
    t_eval[-1] = t_end
    started = time.perf_counter()
    sol = solve_ivp(sim.f, (t_start, t_end), z0, method=method, t_eval=t_eval, rtol=rtol, atol=atol)
    seconds = time.perf_counter() - started
    if not sol.success:
        raise RuntimeError(f"solve_ivp: {sol.message}")
    names = ["platform.x", "platform.y", "platform.theta", "platform.vx", "platform.vy", "platform.omega"]
    result = {"time": sol.t}
    result.update({name: sol.y[k] for k, name in enumerate(names)})
    result["rhs_calls"] = sim.rhs_calls
    result["seconds"] = seconds
    return result


def main():
    model = Isolator()
    p = model.p
    print(f"k1, k2, k3 = {p.k1:.9g}, {p.k2:.9g}, {p.k3:.9g} N m/rad")
    print("Fy(Ycomp):", " ".join(f"{-model.gradient(np.array([0, -y * p.h0, 0]))[1]:.6f}"
                                 for y in np.arange(1, 10) / 10))
    q = model.equilibrium()
    print(f"equilibrium q = {q}  (Ycomp {-q[1] / p.h0:.6f})")
    K = model.stiffness_matrix(q)
    print("K =", K[0, 0], K[1, 1], K[2, 2], K[0, 2])
    qm = np.array([0.5e-3, -10e-3, 0.03])
    print("mixed pose gradient", model.gradient(qm), "V", model.potential(qm), "leg 1", model.legs(qm)[0][:, 0])
    u, v = PAPER_SWEEP.base(0.3)
    z = model.rest_state(q, u, v)
    n = 20000
    started = time.perf_counter()
    for _ in range(n):
        model.rhs(z, u, v)
    print(f"one right-hand side: {(time.perf_counter() - started) / n * 1e6:.1f} us")
    sweep = replace(PAPER_SWEEP, duration=3.0)
    r = simulate(3.0, sweep=sweep)
    print(f"3 s sweep: {r['seconds']:.2f} s, {r['rhs_calls']} rhs calls, final Y {r['platform.y'][-1]:.9e}")


if __name__ == "__main__":
    main()
