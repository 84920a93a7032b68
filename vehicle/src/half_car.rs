//! Pitch-plane half-car carrying the isolator.
//!
//! ```text
//!              x_m (mount_longitudinal, forward +)
//!          |<------->|              direction of travel: +X (to the right)
//!   rear   |  [iso]  |   CG                       front
//!  --------o==========================================o-------  body: z (up), pitch θ (CCW = nose up)
//!          |<------ b ------>|<---------- a --------->|
//!        [k_sr c_sr]                               [k_sf c_sf]
//!          o  m_ur  z_r                               o  m_uf  z_f
//!        [k_tr c_tr]                               [k_tf c_tf]
//!  ~~~~~~~~~~~ road h(s - L) ~~~~~~~~~~~~~~~~~~~~~~~~~~~ road h(s),  s = speed · t
//! ```
//!
//! Four degrees of freedom, linear springs and dampers, small pitch angles (the standard
//! ride model, e.g. Gillespie, *Fundamentals of Vehicle Dynamics*, 1992, ch. 5; Wong, *Theory of
//! Ground Vehicles*, ch. 7): body heave `z` at the centre of gravity (CG) and pitch `θ`, front and
//! rear unsprung (axle) heave `z_f`, `z_r`. All heaves are absolute, up positive, measured from
//! the configuration in which every spring has its free length on a road at height 0; gravity acts
//! on every mass, so the static sag is part of the solution ([`HalfCar::static_equilibrium`]).
//! The tyres are linear springs that also pull (no lift-off); [`HalfCar::tyre_forces`] tells when
//! a real wheel would leave the road.
//!
//! Axes follow the isolator's (`INTERFACE.md`, `README.md`): X to the right = direction of travel,
//! Y up, rotations counter-clockwise positive, so positive pitch lifts the nose. A body point at
//! `(x_p, h_p)` from the CG (forward, up) moves by `(−h_p θ, z + x_p θ)` to first order.
//!
//! The isolator stands on the body at the mount point `(x_m, h_m)`. What it needs as base motion
//! ([`HalfCar::mount_motion`]): `base.y = z + x_m θ`, `base.theta = θ`, and `base.x = −h_m θ`,
//! the fore-aft motion of the mount that pitch causes (the vehicle's own travel at constant speed
//! is a uniform translation, which does not act on the isolator, so there is no longitudinal
//! degree of freedom; `base.x` is 0 for a mount at CG height). Displacements are relative to a
//! reference state, normally the static equilibrium, so the isolator starts at its own
//! equilibrium with its base at zero. The load the isolator puts on the base ([`MountLoad`]: the
//! isolator's `base.fx`, `base.fy`, `base.torque`, inertial frame, at the mount point) acts on the
//! body with the same first-order kinematics: heave force `F_y`, pitch moment
//! `T + x_m F_y − h_m F_x`, so its power is exactly `F · v_mount`.

use std::convert::Infallible;

use coupled_isolator::solver::OdeSystem;

use crate::road::{RoadPoint, RoadProfile};

/// Number of states: four positions, then their four velocities.
pub const STATE_COUNT: usize = 8;

/// The state vector `[z, θ, z_f, z_r, ż, θ̇, ż_f, ż_r]` (m, rad, m, m, m/s, rad/s, m/s, m/s).
pub type State = [f64; STATE_COUNT];

/// Index of body heave `z` in [`State`] (its velocity is at `+ DOF_COUNT`).
pub const BODY_HEAVE: usize = 0;
/// Index of body pitch `θ`.
pub const BODY_PITCH: usize = 1;
/// Index of front axle heave `z_f`.
pub const FRONT_AXLE: usize = 2;
/// Index of rear axle heave `z_r`.
pub const REAR_AXLE: usize = 3;
/// Degrees of freedom; velocities follow the positions in [`State`].
pub const DOF_COUNT: usize = 4;

/// A 4×4 matrix over the degrees of freedom `[z, θ, z_f, z_r]`.
pub type DofMatrix = [[f64; DOF_COUNT]; DOF_COUNT];

/// The half-car's parameters (SI units).
///
/// Defaults: a loaded light van (about 1.5 t sprung, 3.0 m wheelbase), chosen to give the ride
/// frequencies textbooks quote for road vehicles (Gillespie 1992, ch. 5: body bounce 1–1.5 Hz,
/// wheel hop 10–12 Hz or a little above): front/rear ride rates (suspension in series with
/// tyre) 36.7 and 45 kN/m carry 850 and 650 kg of body, the axle-lumped tyre rates are twice a
/// typical 225 kN/m van tyre, dampers give about 30% of critical on the body corners, the pitch
/// inertia has a dynamic index `I/(m a b)` of 1.0 (front and rear ride nearly uncoupled, as
/// usual for cars), the tyres have no damping (common in ride models; theirs is small). The
/// isolator sits on the load floor 1.0 m behind and 0.15 m below the CG. The measured
/// frequencies are in the crate's tests (`natural_frequencies`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCarParameters {
    /// Sprung (body) mass `m_s`, kg.
    pub body_mass: f64,
    /// Body pitch moment of inertia about the CG `I_y`, kg·m².
    pub pitch_inertia: f64,
    /// CG to front axle `a`, m.
    pub cg_to_front_axle: f64,
    /// CG to rear axle `b`, m.
    pub cg_to_rear_axle: f64,
    /// Front unsprung mass (axle and both wheels) `m_uf`, kg.
    pub front_unsprung_mass: f64,
    /// Rear unsprung mass `m_ur`, kg.
    pub rear_unsprung_mass: f64,
    /// Front suspension stiffness (both sides) `k_sf`, N/m.
    pub front_suspension_stiffness: f64,
    /// Rear suspension stiffness `k_sr`, N/m.
    pub rear_suspension_stiffness: f64,
    /// Front suspension damping `c_sf`, N·s/m.
    pub front_suspension_damping: f64,
    /// Rear suspension damping `c_sr`, N·s/m.
    pub rear_suspension_damping: f64,
    /// Front tyre vertical stiffness (both tyres) `k_tf`, N/m.
    pub front_tyre_stiffness: f64,
    /// Rear tyre vertical stiffness `k_tr`, N/m.
    pub rear_tyre_stiffness: f64,
    /// Front tyre damping `c_tf`, N·s/m.
    pub front_tyre_damping: f64,
    /// Rear tyre damping `c_tr`, N·s/m.
    pub rear_tyre_damping: f64,
    /// Mount point ahead of the CG `x_m`, m (negative: behind).
    pub mount_longitudinal: f64,
    /// Mount point above the CG `h_m`, m (negative: below).
    pub mount_height: f64,
    /// Gravitational acceleration, m/s².
    pub gravity: f64,
}

impl Default for HalfCarParameters {
    fn default() -> Self {
        HalfCarParameters {
            body_mass: 1500.0,
            pitch_inertia: 3300.0,
            cg_to_front_axle: 1.3,
            cg_to_rear_axle: 1.7,
            front_unsprung_mass: 80.0,
            rear_unsprung_mass: 90.0,
            front_suspension_stiffness: 40.0e3,
            rear_suspension_stiffness: 50.0e3,
            front_suspension_damping: 3500.0,
            rear_suspension_damping: 3500.0,
            front_tyre_stiffness: 450.0e3,
            rear_tyre_stiffness: 450.0e3,
            front_tyre_damping: 0.0,
            rear_tyre_damping: 0.0,
            mount_longitudinal: -1.0,
            mount_height: -0.15,
            gravity: 9.81,
        }
    }
}

impl HalfCarParameters {
    /// Wheelbase `L = a + b`, m.
    pub fn wheelbase(&self) -> f64 {
        self.cg_to_front_axle + self.cg_to_rear_axle
    }

    /// The same car with every damper removed (suspension and tyres).
    pub fn undamped(self) -> Self {
        HalfCarParameters {
            front_suspension_damping: 0.0,
            rear_suspension_damping: 0.0,
            front_tyre_damping: 0.0,
            rear_tyre_damping: 0.0,
            ..self
        }
    }
}

/// Why parameters are unusable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InvalidParameters(pub &'static str);

/// The load the isolator puts on the body at the mount point, inertial frame: the isolator's
/// outputs `base.fx`, `base.fy`, `base.torque`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MountLoad {
    /// Horizontal force, N (+X forward).
    pub fx: f64,
    /// Vertical force, N (+Y up; a payload resting on the isolator pulls down, `fy < 0`).
    pub fy: f64,
    /// Torque about the mount point, N·m (counter-clockwise +).
    pub torque: f64,
}

/// Road height and vertical velocity under one tyre.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RoadUnderWheel {
    /// m.
    pub height: f64,
    /// m/s.
    pub velocity: f64,
}

/// Where the road inputs of both wheels come from, as functions of time.
pub trait WheelInputs {
    /// `[front, rear]` road under the tyres at `time`.
    fn wheels(&self, time: f64) -> [RoadUnderWheel; 2];
}

/// A road profile driven over at constant speed: the front tyre is at distance `speed · t`, the
/// rear one a wheelbase behind, so it sees the front's road delayed by `wheelbase / speed`.
#[derive(Debug, Clone, Copy)]
pub struct DrivenRoad<'a> {
    /// The road.
    pub profile: &'a RoadProfile,
    /// Forward speed, m/s.
    pub speed: f64,
    /// Front to rear axle, m ([`HalfCarParameters::wheelbase`]).
    pub wheelbase: f64,
}

impl DrivenRoad<'_> {
    fn under(&self, point: RoadPoint) -> RoadUnderWheel {
        RoadUnderWheel {
            height: point.height,
            velocity: self.speed * point.slope,
        }
    }
}

impl WheelInputs for DrivenRoad<'_> {
    fn wheels(&self, time: f64) -> [RoadUnderWheel; 2] {
        let front = self.speed * time;
        [
            self.under(self.profile.evaluate(front)),
            self.under(self.profile.evaluate(front - self.wheelbase)),
        ]
    }
}

/// The isolator's base motion at the mount point, in its convention (`INTERFACE.md` inputs
/// `base.x base.y base.theta base.vx base.vy base.omega`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BaseMotion {
    /// Fore-aft displacement `−h_m θ`, m.
    pub x: f64,
    /// Vertical displacement `z + x_m θ`, m.
    pub y: f64,
    /// Pitch `θ`, rad.
    pub theta: f64,
    /// m/s.
    pub vx: f64,
    /// m/s.
    pub vy: f64,
    /// rad/s.
    pub omega: f64,
}

/// Mount-point acceleration (inertial), the vehicle-side figure the payload's is compared with.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MountAcceleration {
    /// `−h_m θ̈`, m/s².
    pub ax: f64,
    /// `z̈ + x_m θ̈`, m/s².
    pub ay: f64,
    /// `θ̈`, rad/s².
    pub alpha: f64,
}

/// Kinetic and potential energy, J. Potential: springs (tyres against the road under them) and
/// gravity (heights from the free-length configuration).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Energy {
    /// J.
    pub kinetic: f64,
    /// J.
    pub potential: f64,
}

/// Power flows, W.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Powers {
    /// Put in by the road through the tyres: `Σ F_tyre · road velocity`.
    pub road: f64,
    /// Put in by the isolator's load: `F_x v_x + F_y v_y + T ω` at the mount.
    pub mount: f64,
    /// Dissipated by the dampers (≥ 0).
    pub dissipated: f64,
}

/// Tyre forces on the axles, N (up positive; negative: the tyre pulls, a real one would lift).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TyreForces {
    /// Front, N.
    pub front: f64,
    /// Rear, N.
    pub rear: f64,
}

/// A validated half-car.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCar {
    parameters: HalfCarParameters,
}

/// Suspension and tyre forces of one state.
struct Forces {
    /// On the body at the front axle (up +); minus this on the front axle.
    front_suspension: f64,
    rear_suspension: f64,
    /// On the axles from the road (up +).
    front_tyre: f64,
    rear_tyre: f64,
}

impl HalfCar {
    /// Checks `parameters`: masses, inertia, axle distances and spring rates positive, dampers
    /// non-negative, everything finite.
    pub fn new(parameters: HalfCarParameters) -> Result<HalfCar, InvalidParameters> {
        let p = &parameters;
        let positive = [
            p.body_mass,
            p.pitch_inertia,
            p.cg_to_front_axle,
            p.cg_to_rear_axle,
            p.front_unsprung_mass,
            p.rear_unsprung_mass,
            p.front_suspension_stiffness,
            p.rear_suspension_stiffness,
            p.front_tyre_stiffness,
            p.rear_tyre_stiffness,
        ];
        if positive
            .iter()
            .any(|value| !(*value > 0.0) || !value.is_finite())
        {
            return Err(InvalidParameters(
                "masses, pitch inertia, axle distances and spring rates must be finite and > 0",
            ));
        }
        let non_negative = [
            p.front_suspension_damping,
            p.rear_suspension_damping,
            p.front_tyre_damping,
            p.rear_tyre_damping,
            p.gravity,
        ];
        if non_negative
            .iter()
            .any(|value| !(*value >= 0.0) || !value.is_finite())
        {
            return Err(InvalidParameters(
                "damping and gravity must be finite and >= 0",
            ));
        }
        if !p.mount_longitudinal.is_finite() || !p.mount_height.is_finite() {
            return Err(InvalidParameters("the mount point must be finite"));
        }
        Ok(HalfCar { parameters })
    }

    /// The parameters.
    pub fn parameters(&self) -> &HalfCarParameters {
        &self.parameters
    }

    fn forces(&self, state: &State, road: &[RoadUnderWheel; 2]) -> Forces {
        let p = &self.parameters;
        let (a, b) = (p.cg_to_front_axle, p.cg_to_rear_axle);
        let [z, theta, z_f, z_r, v, omega, v_f, v_r] = *state;
        // Body points above the axles (small angles).
        let (body_front, body_rear) = (z + a * theta, z - b * theta);
        let (body_front_velocity, body_rear_velocity) = (v + a * omega, v - b * omega);
        Forces {
            front_suspension: p.front_suspension_stiffness * (z_f - body_front)
                + p.front_suspension_damping * (v_f - body_front_velocity),
            rear_suspension: p.rear_suspension_stiffness * (z_r - body_rear)
                + p.rear_suspension_damping * (v_r - body_rear_velocity),
            front_tyre: p.front_tyre_stiffness * (road[0].height - z_f)
                + p.front_tyre_damping * (road[0].velocity - v_f),
            rear_tyre: p.rear_tyre_stiffness * (road[1].height - z_r)
                + p.rear_tyre_damping * (road[1].velocity - v_r),
        }
    }

    /// Heave force and pitch moment of the isolator's load on the body.
    fn generalised_mount_load(&self, load: &MountLoad) -> (f64, f64) {
        let p = &self.parameters;
        (
            load.fy,
            load.torque + p.mount_longitudinal * load.fy - p.mount_height * load.fx,
        )
    }

    /// `d state / dt` with `road` under the tyres and the isolator's `load` on the body.
    pub fn derivatives(
        &self,
        state: &State,
        road: &[RoadUnderWheel; 2],
        load: &MountLoad,
    ) -> State {
        let p = &self.parameters;
        let forces = self.forces(state, road);
        let (mount_force, mount_moment) = self.generalised_mount_load(load);
        let body = forces.front_suspension + forces.rear_suspension + mount_force
            - p.body_mass * p.gravity;
        let pitch = p.cg_to_front_axle * forces.front_suspension
            - p.cg_to_rear_axle * forces.rear_suspension
            + mount_moment;
        let front = forces.front_tyre - forces.front_suspension - p.front_unsprung_mass * p.gravity;
        let rear = forces.rear_tyre - forces.rear_suspension - p.rear_unsprung_mass * p.gravity;
        [
            state[4],
            state[5],
            state[6],
            state[7],
            body / p.body_mass,
            pitch / p.pitch_inertia,
            front / p.front_unsprung_mass,
            rear / p.rear_unsprung_mass,
        ]
    }

    /// Diagonal mass matrix `diag(m_s, I_y, m_uf, m_ur)` of `M q̈ + C q̇ + K q = f`.
    pub fn mass_matrix(&self) -> DofMatrix {
        let p = &self.parameters;
        let mut m = [[0.0; DOF_COUNT]; DOF_COUNT];
        m[0][0] = p.body_mass;
        m[1][1] = p.pitch_inertia;
        m[2][2] = p.front_unsprung_mass;
        m[3][3] = p.rear_unsprung_mass;
        m
    }

    /// Symmetric matrix of a front element (`front`) between `z + aθ` and `z_f` and a rear one
    /// (`rear`) between `z − bθ` and `z_r`, plus `front_ground`/`rear_ground` from the axles to
    /// the road: the pattern of both [`HalfCar::stiffness_matrix`] and [`HalfCar::damping_matrix`].
    fn element_matrix(
        &self,
        front: f64,
        rear: f64,
        front_ground: f64,
        rear_ground: f64,
    ) -> DofMatrix {
        let (a, b) = (
            self.parameters.cg_to_front_axle,
            self.parameters.cg_to_rear_axle,
        );
        [
            [front + rear, a * front - b * rear, -front, -rear],
            [
                a * front - b * rear,
                a * a * front + b * b * rear,
                -a * front,
                b * rear,
            ],
            [-front, -a * front, front + front_ground, 0.0],
            [-rear, b * rear, 0.0, rear + rear_ground],
        ]
    }

    /// Stiffness matrix `K` (the model is linear, so this is also its exact linearisation).
    pub fn stiffness_matrix(&self) -> DofMatrix {
        let p = &self.parameters;
        self.element_matrix(
            p.front_suspension_stiffness,
            p.rear_suspension_stiffness,
            p.front_tyre_stiffness,
            p.rear_tyre_stiffness,
        )
    }

    /// Damping matrix `C`.
    pub fn damping_matrix(&self) -> DofMatrix {
        let p = &self.parameters;
        self.element_matrix(
            p.front_suspension_damping,
            p.rear_suspension_damping,
            p.front_tyre_damping,
            p.rear_tyre_damping,
        )
    }

    /// The state at rest on a flat road at height 0 under gravity and a constant `load` (the
    /// payload's weight, say): solves `K q = f` with `f` = weights plus the load's generalised
    /// forces.
    pub fn static_equilibrium(&self, load: &MountLoad) -> State {
        let p = &self.parameters;
        let (mount_force, mount_moment) = self.generalised_mount_load(load);
        let forces = [
            mount_force - p.body_mass * p.gravity,
            mount_moment,
            -p.front_unsprung_mass * p.gravity,
            -p.rear_unsprung_mass * p.gravity,
        ];
        let positions = solve_symmetric_positive_definite(self.stiffness_matrix(), forces);
        let mut state = [0.0; STATE_COUNT];
        state[..DOF_COUNT].copy_from_slice(&positions);
        state
    }

    /// The isolator's base motion: the mount point's, relative to `reference` (normally
    /// [`HalfCar::static_equilibrium`] under the payload's weight).
    pub fn mount_motion(&self, state: &State, reference: &State) -> BaseMotion {
        let p = &self.parameters;
        let heave = state[BODY_HEAVE] - reference[BODY_HEAVE];
        let pitch = state[BODY_PITCH] - reference[BODY_PITCH];
        let (heave_rate, pitch_rate) =
            (state[DOF_COUNT + BODY_HEAVE], state[DOF_COUNT + BODY_PITCH]);
        BaseMotion {
            x: -p.mount_height * pitch,
            y: heave + p.mount_longitudinal * pitch,
            theta: pitch,
            vx: -p.mount_height * pitch_rate,
            vy: heave_rate + p.mount_longitudinal * pitch_rate,
            omega: pitch_rate,
        }
    }

    /// The mount point's acceleration from a state derivative ([`HalfCar::derivatives`]).
    pub fn mount_acceleration(&self, derivative: &State) -> MountAcceleration {
        let p = &self.parameters;
        let (heave, pitch) = (
            derivative[DOF_COUNT + BODY_HEAVE],
            derivative[DOF_COUNT + BODY_PITCH],
        );
        MountAcceleration {
            ax: -p.mount_height * pitch,
            ay: heave + p.mount_longitudinal * pitch,
            alpha: pitch,
        }
    }

    /// Tyre forces on the axles.
    pub fn tyre_forces(&self, state: &State, road: &[RoadUnderWheel; 2]) -> TyreForces {
        let forces = self.forces(state, road);
        TyreForces {
            front: forces.front_tyre,
            rear: forces.rear_tyre,
        }
    }

    /// Kinetic and potential energy with `road` heights under the tyres.
    pub fn energy(&self, state: &State, road: &[RoadUnderWheel; 2]) -> Energy {
        let p = &self.parameters;
        let (a, b) = (p.cg_to_front_axle, p.cg_to_rear_axle);
        let [z, theta, z_f, z_r, v, omega, v_f, v_r] = *state;
        let kinetic = 0.5
            * (p.body_mass * v * v
                + p.pitch_inertia * omega * omega
                + p.front_unsprung_mass * v_f * v_f
                + p.rear_unsprung_mass * v_r * v_r);
        let spring = |k: f64, stretch: f64| 0.5 * k * stretch * stretch;
        let potential = spring(p.front_suspension_stiffness, z_f - z - a * theta)
            + spring(p.rear_suspension_stiffness, z_r - z + b * theta)
            + spring(p.front_tyre_stiffness, road[0].height - z_f)
            + spring(p.rear_tyre_stiffness, road[1].height - z_r)
            + p.gravity
                * (p.body_mass * z + p.front_unsprung_mass * z_f + p.rear_unsprung_mass * z_r);
        Energy { kinetic, potential }
    }

    /// Power flows at `state`. The energy balance is exact: `d(E_kin + E_pot)/dt = road + mount −
    /// dissipated`, where [`Powers::road`] is the whole tyre force times the road's vertical
    /// velocity (the tyre springs' potential changes with the road under them).
    pub fn powers(&self, state: &State, road: &[RoadUnderWheel; 2], load: &MountLoad) -> Powers {
        let p = &self.parameters;
        let forces = self.forces(state, road);
        let reference = [0.0; STATE_COUNT];
        let mount = self.mount_motion(state, &reference);
        let (a, b) = (p.cg_to_front_axle, p.cg_to_rear_axle);
        let [_, _, _, _, v, omega, v_f, v_r] = *state;
        let front_rate = v_f - v - a * omega;
        let rear_rate = v_r - v + b * omega;
        let front_tyre_rate = road[0].velocity - v_f;
        let rear_tyre_rate = road[1].velocity - v_r;
        Powers {
            road: forces.front_tyre * road[0].velocity + forces.rear_tyre * road[1].velocity,
            mount: load.fx * mount.vx + load.fy * mount.vy + load.torque * mount.omega,
            dissipated: p.front_suspension_damping * front_rate * front_rate
                + p.rear_suspension_damping * rear_rate * rear_rate
                + p.front_tyre_damping * front_tyre_rate * front_tyre_rate
                + p.rear_tyre_damping * rear_tyre_rate * rear_tyre_rate,
        }
    }
}

/// Solves `K x = f` for a symmetric positive definite 4×4 `K` (Cholesky).
fn solve_symmetric_positive_definite(k: DofMatrix, f: [f64; DOF_COUNT]) -> [f64; DOF_COUNT] {
    let mut l = [[0.0; DOF_COUNT]; DOF_COUNT];
    for i in 0..DOF_COUNT {
        for j in 0..=i {
            let sum: f64 = (0..j).map(|m| l[i][m] * l[j][m]).sum();
            l[i][j] = if i == j {
                (k[i][i] - sum).sqrt()
            } else {
                (k[i][j] - sum) / l[j][j]
            };
        }
    }
    let mut y = [0.0; DOF_COUNT];
    for i in 0..DOF_COUNT {
        let sum: f64 = (0..i).map(|m| l[i][m] * y[m]).sum();
        y[i] = (f[i] - sum) / l[i][i];
    }
    let mut x = [0.0; DOF_COUNT];
    for i in (0..DOF_COUNT).rev() {
        let sum: f64 = (i + 1..DOF_COUNT).map(|m| l[m][i] * x[m]).sum();
        x[i] = (y[i] - sum) / l[i][i];
    }
    x
}

/// The half-car as an [`OdeSystem`] for the product's integrators, with its road and a load held
/// constant over the call (a co-simulation master holds the isolator's load over a step).
#[derive(Debug, Clone, Copy)]
pub struct HalfCarSystem<'a, R: WheelInputs> {
    /// The car.
    pub car: &'a HalfCar,
    /// The road under its wheels.
    pub road: &'a R,
    /// The isolator's load on the body.
    pub load: MountLoad,
}

impl<R: WheelInputs> OdeSystem<STATE_COUNT> for HalfCarSystem<'_, R> {
    type Error = Infallible;

    fn derivatives(&self, t: f64, y: &State, dydt: &mut State) -> Result<(), Infallible> {
        *dydt = self.car.derivatives(y, &self.road.wheels(t), &self.load);
        Ok(())
    }
}

#[cfg(test)]
mod tests;
