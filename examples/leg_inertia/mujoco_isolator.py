"""The isolator's linkage built as a multibody model in MuJoCo: an independent engine to check
the FMU against (issue 8, MODEL.md §9).

Built from the geometry alone, in the x-y plane (z out of the plane, gravity along -y):
- each leg's rod 1 is a body on a hinge joint at the base (hinge I, spring k1, damper c1);
- the platform is a body on slide x, slide y and hinge z joints in the inertial frame; each
  leg's rod 2 is its child on a hinge joint at the platform (hinge III, spring k3, damper c3);
- the base is fixed, or (`MovingBaseLinkage`) a heavy body on its own three joints driven
  along a prescribed trajectory;
- each loop is closed at hinge II by a `connect` equality constraint (the two rod ends share a
  point and turn freely about it), and hinge II's spring and damper act through a fixed tendon
  whose length is the relative rotation of rod 2 against rod 1: the platform's pitch plus the
  hinge III angle minus the hinge I angle (minus the base's pitch for a moving base);
- rods are uniform slender bars, inertia m l^2/12 about their centres.

All joint angles are zero in the undeformed configuration, so the springs' rest positions are 0.
Parameters default to the FMU's start values (read from its modelDescription by the caller or
given explicitly); nothing here reads the Rust code.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np


@dataclass
class Geometry:
    l1: float = 0.012
    l2: float = 0.014
    l3: float = 0.005
    d0: float = 0.012
    alpha0: float = 0.48 * math.pi
    beta0: float = 0.71 * math.pi
    k1: float = 0.08827381610989848
    k2: float = 0.02942460536996616
    k3: float = 0.02157804393797519
    c1: float = 1.2e-4
    c2: float = 1.2e-4
    c3: float = 1.2e-4
    m: float = 1.086
    inertia: float = 2.0e-4
    g: float = 9.81
    rod_mass1: float = 0.0
    rod_mass2: float = 0.0

    @property
    def reach(self):
        return self.l1 * math.cos(self.alpha0) - self.l2 * math.cos(self.alpha0 + self.beta0)

    @property
    def height(self):
        return self.l1 * math.sin(self.alpha0) - self.l2 * math.sin(self.alpha0 + self.beta0)

    def legs(self):
        """(r_i, s_i, a_i) of MODEL.md §3."""
        out = []
        for r, s in ((-(self.d0 + self.l3), 1.0), (-(self.d0 - self.l3), -1.0),
                     (self.d0 - self.l3, 1.0), (self.d0 + self.l3, -1.0)):
            out.append((r, s, r - s * self.reach))
        return out


def _bar_inertial(mass, length, floor):
    """<inertial> of a slender bar along its local x axis from its origin (MuJoCo needs a
    positive mass; `floor` stands in for a massless rod)."""
    mass = max(mass, floor)
    transverse = mass * length * length / 12.0
    # Only the inertia about z acts in the plane; the others just have to be valid.
    return (f'<inertial pos="{length / 2!r} 0 0" mass="{mass!r}" '
            f'diaginertia="{transverse!r} {transverse!r} {transverse!r}"/>')


BASE_MASS = 1.0e6
"""Mass (kg) and inertia (kg m^2) of the driven base: the linkage's loads (a few N) change its
acceleration by about 1e-6 m/s^2."""


def build_xml(geometry: Geometry, timestep=1e-4, constraint_timeconst=None, massless_floor=1e-7,
              moving_base=False):
    """MJCF text of the linkage. `constraint_timeconst` is the loop closures' solref time
    constant (default 2 timesteps, MuJoCo's stiffest stable setting)."""
    G = geometry
    tc = constraint_timeconst or 2.0 * timestep
    height = G.height
    rods1, rods2, equalities, tendons = [], [], [], []
    for index, (r, s, a) in enumerate(G.legs(), start=1):
        # Rod 1 at rest: the vector (s l1 cos alpha0, l1 sin alpha0) from hinge I.
        phi1 = math.atan2(G.l1 * math.sin(G.alpha0), s * G.l1 * math.cos(G.alpha0))
        knee = (a + s * G.l1 * math.cos(G.alpha0), G.l1 * math.sin(G.alpha0))
        # Rod 2 from hinge III (r, H) towards the knee.
        hinge3 = (r, height)
        phi2 = math.atan2(knee[1] - hinge3[1], knee[0] - hinge3[0])
        rods1.append(f'''
    <body name="rod1_{index}" pos="{a!r} 0 0" euler="0 0 {phi1!r}">
      <joint name="hingeI_{index}" type="hinge" axis="0 0 1" stiffness="{G.k1!r}" damping="{G.c1!r}"/>
      {_bar_inertial(G.rod_mass1, G.l1, massless_floor)}
    </body>''')
        rods2.append(f'''
      <body name="rod2_{index}" pos="{r!r} 0 0" euler="0 0 {phi2!r}">
        <joint name="hingeIII_{index}" type="hinge" axis="0 0 1" stiffness="{G.k3!r}" damping="{G.c3!r}"/>
        {_bar_inertial(G.rod_mass2, G.l2, massless_floor)}
      </body>''')
        equalities.append(
            f'<connect body1="rod1_{index}" body2="rod2_{index}" anchor="{G.l1!r} 0 0" '
            f'solref="{tc!r} 1" solimp="0.9999 0.9999 0.001 0.5 2"/>')
        # Relative rotation of rod 2 against rod 1 = platform pitch + hinge III - hinge I
        # (- base pitch: hinge I is relative to the base).
        base_term = '<joint joint="base_theta" coef="-1"/>' if moving_base else ""
        tendons.append(f'''
    <fixed name="hingeII_{index}" stiffness="{G.k2!r}" damping="{G.c2!r}" springlength="0">
      <joint joint="platform_theta" coef="1"/>
      <joint joint="hingeIII_{index}" coef="1"/>
      <joint joint="hingeI_{index}" coef="-1"/>
      {base_term}
    </fixed>''')
    platform = f'''
    <body name="platform" pos="0 {height!r} 0">
      <joint name="platform_x" type="slide" axis="1 0 0"/>
      <joint name="platform_y" type="slide" axis="0 1 0"/>
      <joint name="platform_theta" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="{G.m!r}" diaginertia="{G.inertia!r} {G.inertia!r} {G.inertia!r}"/>
      {"".join(rods2)}
    </body>'''
    if moving_base:
        # A base on its own three joints, heavy enough that the linkage cannot move it
        # measurably; its prescribed acceleration is applied as a force (MovingBaseLinkage).
        legs = f'''
    <body name="base" gravcomp="1">
      <joint name="base_x" type="slide" axis="1 0 0"/>
      <joint name="base_y" type="slide" axis="0 1 0"/>
      <joint name="base_theta" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="{BASE_MASS!r}" diaginertia="{BASE_MASS!r} {BASE_MASS!r} {BASE_MASS!r}"/>
      {"".join(rods1)}
    </body>'''
    else:
        legs = "".join(rods1)
    return f'''<mujoco model="compact_isolator">
  <compiler angle="radian"/>
  <option timestep="{timestep!r}" gravity="0 {-G.g!r} 0" integrator="RK4" tolerance="1e-14"
          iterations="200">
    <flag contact="disable"/>
  </option>
  <worldbody>{legs}{platform}
  </worldbody>
  <equality>
    {" ".join(equalities)}
  </equality>
  <tendon>{"".join(tendons)}
  </tendon>
</mujoco>'''


class Linkage:
    """A MuJoCo model and data of the linkage with helpers for the platform's coordinates."""

    def __init__(self, geometry=Geometry(), **build):
        self.geometry = geometry
        self.model = mujoco.MjModel.from_xml_string(build_xml(geometry, **build))
        self.data = mujoco.MjData(self.model)
        self.platform = [self.model.joint(n).qposadr[0]
                         for n in ("platform_x", "platform_y", "platform_theta")]
        self.platform_dof = [self.model.joint(n).dofadr[0]
                             for n in ("platform_x", "platform_y", "platform_theta")]

    def pose(self):
        return self.data.qpos[self.platform].copy()

    def settle(self, seconds=3.0, platform_damping=(20.0, 20.0, 0.01)):
        """Static equilibrium by damped motion from the undeformed configuration: the hinge
        dampers plus extra viscous damping on the platform's three coordinates until it comes
        to rest; returns the platform pose and the largest loop-closure violation."""
        model, data = self.model, self.data
        saved = model.dof_damping.copy()
        for dof, c in zip(self.platform_dof, platform_damping):
            model.dof_damping[dof] += c
        mujoco.mj_resetData(model, data)
        steps = int(seconds / model.opt.timestep)
        for _ in range(steps):
            self._hold_base()
            mujoco.mj_step(model, data)
        self._hold_base()
        model.dof_damping[:] = saved
        data.qvel[:] = 0.0
        mujoco.mj_forward(model, data)
        return self.pose(), self.closure_error()

    def _hold_base(self):
        """Keeps a movable base at rest at zero (nothing to do for a fixed base)."""

    def closure_error(self):
        """Largest distance between the two ends of a closed loop, m."""
        worst = 0.0
        for index in range(1, 5):
            rod1 = self.data.body(f"rod1_{index}")
            rod2 = self.data.body(f"rod2_{index}")
            knee1 = rod1.xpos + rod1.xmat.reshape(3, 3) @ np.array([self.geometry.l1, 0, 0])
            knee2 = rod2.xpos + rod2.xmat.reshape(3, 3) @ np.array([self.geometry.l2, 0, 0])
            worst = max(worst, float(np.linalg.norm(knee1 - knee2)))
        return worst

    def natural_frequencies(self, eps=1e-8):
        """Undamped natural frequencies (Hz) about the current configuration, at rest: the
        continuous-time linearisation of MuJoCo's forward dynamics (central differences of
        qacc in qpos and qvel, dampers off), whose eigenvalues are the three oscillating modes
        of the platform plus the fast, critically damped modes of the soft loop closures."""
        model, data = self.model, self.data
        saved = (model.dof_damping.copy(), model.tendon_damping.copy(), data.qpos.copy())
        model.dof_damping[:] = 0.0
        model.tendon_damping[:] = 0.0
        nv = model.nv
        data.qvel[:] = 0.0

        def qacc():
            mujoco.mj_forward(model, data)
            return data.qacc.copy()

        A = np.zeros((2 * nv, 2 * nv))
        A[:nv, nv:] = np.eye(nv)
        for j in range(nv):
            for block, vector in ((0, data.qpos), (nv, data.qvel)):
                vector[j] += eps
                plus = qacc()
                vector[j] -= 2 * eps
                minus = qacc()
                vector[j] += eps
                A[nv:, block + j] = (plus - minus) / (2 * eps)
        model.dof_damping[:], model.tendon_damping[:] = saved[0], saved[1]
        data.qpos[:] = saved[2]
        mujoco.mj_forward(model, data)
        eigenvalues = np.linalg.eigvals(A)
        # The physical modes: nearly undamped oscillations (|Re| << |Im|).
        physical = sorted(abs(lam.imag) / (2 * math.pi) for lam in eigenvalues
                          if lam.imag > 0 and abs(lam.real) < 1e-2 * abs(lam.imag))
        return physical[:3]


class MovingBaseLinkage(Linkage):
    """The linkage with hinge I on a base body that moves along a prescribed trajectory. The
    base has its own slide x, slide y and hinge z joints and a huge mass; before each step its
    pose and velocity are set to the prescribed ones and its prescribed acceleration at the
    middle of the step is applied as a generalised force (mass times acceleration), so the rods
    and the loop closures see the base's true motion, velocity and acceleration included."""

    def __init__(self, geometry=Geometry(), **build):
        super().__init__(geometry, moving_base=True, **build)
        names = ("base_x", "base_y", "base_theta")
        self.base = [self.model.joint(n).qposadr[0] for n in names]
        self.base_dof = [self.model.joint(n).dofadr[0] for n in names]

    def _hold_base(self):
        self.data.qpos[self.base] = 0.0
        self.data.qvel[self.base_dof] = 0.0
        self.data.qfrc_applied[self.base_dof] = 0.0

    def start_moving(self, pose, velocity):
        """Puts the base at `pose` with `velocity` and the platform at rest relative to it, in
        the configuration the linkage has now (after `settle`, base at zero)."""
        data = self.data
        x, y, theta = self.pose()
        height = self.geometry.height
        # Relative pose now (base at zero), then the absolute state for the moved base.
        qx, qy_h, qt = x, y + height, theta
        c, s = math.cos(pose[2]), math.sin(pose[2])
        wx, wy = c * qx - s * qy_h, s * qx + c * qy_h
        data.qpos[self.base] = pose
        data.qpos[self.platform] = [pose[0] + wx, pose[1] + wy - height, pose[2] + qt]
        data.qvel[:] = 0.0
        data.qvel[self.base_dof] = velocity
        omega = velocity[2]
        data.qvel[self.platform_dof] = [velocity[0] - omega * wy, velocity[1] + omega * wx, omega]
        mujoco.mj_forward(self.model, data)

    def run(self, base_motion, t_end, sample_interval):
        """Moves the base along `base_motion(t) -> (pose, velocity, acceleration)` from time 0
        and returns the sample times and the platform pose (X, Y, T) at each."""
        model, data = self.model, self.data
        h = model.opt.timestep
        per_sample = int(round(sample_interval / h))
        samples = int(round(t_end / sample_interval))
        times = np.arange(samples + 1) * sample_interval
        poses = np.zeros((samples + 1, 3))
        poses[0] = self.pose()
        step = 0
        for k in range(1, samples + 1):
            for _ in range(per_sample):
                pose, velocity, _ = base_motion(step * h)
                data.qpos[self.base] = pose
                data.qvel[self.base_dof] = velocity
                acceleration = base_motion((step + 0.5) * h)[2]
                data.qfrc_applied[self.base_dof] = BASE_MASS * np.asarray(acceleration)
                mujoco.mj_step(model, data)
                step += 1
            poses[k] = self.pose()
        return times, poses
