//! The half-car driven over its road at constant speed, stepped like a co-simulation slave:
//! [`Vehicle::advance`] holds the isolator's load over each step. The vehicle FMU
//! (`vehicle::fmu`) steps exactly this code, so a run of the FMU and a run of [`Vehicle`] with
//! the same settings and loads agree bit for bit.

use coupled_isolator::solver::{DormandPrince45, Integrator, SolverError};
use serde::{Deserialize, Serialize};

use crate::half_car::{
    BaseMotion, DrivenRoad, HalfCar, HalfCarParameters, HalfCarSystem, MountAcceleration,
    MountLoad, RoadUnderWheel, State, TyreForces, WheelInputs, STATE_COUNT,
};
use crate::road::{RoadProfile, RoadSettings};

/// The isolator's default payload weight (1.086 kg at 9.81 m/s²), N: its `base.fy` at rest is
/// minus this.
pub const DEFAULT_PAYLOAD_WEIGHT: f64 = 1.086 * 9.81;

/// The default work limit: 10 s of simulated time per call at the default 1 ms largest step,
/// about a second of computing (100 µs per internal step measured on a shared machine).
pub const DEFAULT_MAX_STEPS_PER_ADVANCE: u64 = 10_000;

/// Everything a [`Vehicle`] is built from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleSettings {
    /// The car.
    pub car: HalfCarParameters,
    /// The road.
    pub road: RoadSettings,
    /// Forward speed, m/s (>= 0).
    pub speed: f64,
    /// The isolator's load at rest (its `base.fx/fy/torque` at its static equilibrium): the
    /// reference state, from which the mount motion is measured and in which the run starts, is
    /// the body's static equilibrium under it.
    pub resting_load: MountLoad,
    /// Relative tolerance of the adaptive integrator.
    pub relative_tolerance: f64,
    /// Absolute tolerance (m, rad, m/s, rad/s alike).
    pub absolute_tolerance: f64,
    /// Largest internal step, s.
    pub max_step: f64,
    /// The most internal steps one [`Vehicle::advance`] may take (>= 1): a longer call stops
    /// with an error at its last good time instead of computing for ever (a step of 1e300 s).
    pub max_steps_per_advance: u64,
}

impl Default for VehicleSettings {
    /// The default car on a class C road (seed 1) at 20 m/s, the isolator's default payload
    /// resting on the mount, tolerances 1e-8 / 1e-10, at most 1 ms per internal step and
    /// [`DEFAULT_MAX_STEPS_PER_ADVANCE`] internal steps per call.
    fn default() -> Self {
        VehicleSettings {
            car: HalfCarParameters::default(),
            road: RoadSettings::default(),
            speed: 20.0,
            resting_load: MountLoad {
                fx: 0.0,
                fy: -DEFAULT_PAYLOAD_WEIGHT,
                torque: 0.0,
            },
            relative_tolerance: 1e-8,
            absolute_tolerance: 1e-10,
            max_step: 1e-3,
            max_steps_per_advance: DEFAULT_MAX_STEPS_PER_ADVANCE,
        }
    }
}

/// How [`Vehicle::advance`]'s message for a call stopped by
/// [`VehicleSettings::max_steps_per_advance`] begins.
pub const WORK_LIMIT_REACHED: &str = "reached the work limit";

/// A car on its road, built from [`VehicleSettings`].
#[derive(Debug, Clone)]
pub struct Vehicle {
    settings: VehicleSettings,
    car: HalfCar,
    profile: RoadProfile,
    reference: State,
}

/// What evolves: the car's state and the integrator's (step-size controller) state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleState {
    /// `[z, θ, z_f, z_r, ż, θ̇, ż_f, ż_r]`, absolute ([`crate::half_car`]).
    pub car: State,
    /// The adaptive integrator.
    pub integrator: DormandPrince45<STATE_COUNT>,
}

impl Vehicle {
    /// Checks the settings; the message says which one is unusable.
    pub fn new(settings: VehicleSettings) -> Result<Vehicle, String> {
        let car =
            HalfCar::new(settings.car).map_err(|e| format!("half-car parameters: {}", e.0))?;
        let profile =
            RoadProfile::new(settings.road).map_err(|e| format!("road settings: {}", e.0))?;
        if !(settings.speed >= 0.0) || !settings.speed.is_finite() {
            return Err(format!(
                "speed = {} must be finite and >= 0",
                settings.speed
            ));
        }
        let load = settings.resting_load;
        if ![load.fx, load.fy, load.torque]
            .iter()
            .all(|v| v.is_finite())
        {
            return Err("the resting load must be finite".into());
        }
        for (name, value) in [
            ("relative tolerance", settings.relative_tolerance),
            ("absolute tolerance", settings.absolute_tolerance),
            ("largest step", settings.max_step),
        ] {
            if !(value > 0.0) || !value.is_finite() {
                return Err(format!("solver {name} = {value} must be finite and > 0"));
            }
        }
        if settings.max_steps_per_advance == 0 {
            return Err("solver work limit = 0 internal steps per call must be >= 1".into());
        }
        let reference = car.static_equilibrium(&load);
        Ok(Vehicle {
            settings,
            car,
            profile,
            reference,
        })
    }

    /// The settings.
    pub fn settings(&self) -> &VehicleSettings {
        &self.settings
    }

    /// The car.
    pub fn car(&self) -> &HalfCar {
        &self.car
    }

    /// The static equilibrium under the resting load: where runs start and what the mount
    /// motion is measured from.
    pub fn reference(&self) -> &State {
        &self.reference
    }

    /// The start: at rest in the reference state (the road is flat over its fade-in).
    pub fn start(&self) -> VehicleState {
        let s = &self.settings;
        VehicleState {
            car: self.reference,
            integrator: DormandPrince45::new(
                s.relative_tolerance,
                [s.absolute_tolerance; STATE_COUNT],
                s.max_step,
            )
            .with_max_steps_per_call(s.max_steps_per_advance),
        }
    }

    fn road(&self) -> DrivenRoad<'_> {
        DrivenRoad {
            profile: &self.profile,
            speed: self.settings.speed,
            wheelbase: self.car.parameters().wheelbase(),
        }
    }

    /// The road under the `[front, rear]` wheels at `time`.
    pub fn wheels(&self, time: f64) -> [RoadUnderWheel; 2] {
        self.road().wheels(time)
    }

    /// Advances `state` from `time` to `end` with the isolator's `load` held constant. On an
    /// error `state` may hold a partial step; the caller restores it.
    pub fn advance(
        &self,
        state: &mut VehicleState,
        load: MountLoad,
        time: f64,
        end: f64,
    ) -> Result<(), String> {
        let road = self.road();
        let system = HalfCarSystem {
            car: &self.car,
            road: &road,
            load,
        };
        state
            .integrator
            .advance(&system, time, &mut state.car, end)
            .map_err(|error| match error {
                SolverError::StepSizeTooSmall { time, step } => format!(
                    "the integrator needed a step of {step:e} s at t = {time} to meet its tolerance"
                ),
                SolverError::TooManySteps { time, steps } => {
                    format!("{WORK_LIMIT_REACHED} of {steps} internal steps per call at t = {time}")
                }
                SolverError::NonFinite { time } => {
                    format!("the state became non-finite at t = {time}")
                }
                SolverError::InvalidArguments(why) => format!("invalid step: {why}"),
                SolverError::Rhs { error, .. } => match error {},
            })
    }

    /// The isolator's base motion: the mount point's, relative to [`Vehicle::reference`].
    pub fn mount_motion(&self, state: &VehicleState) -> BaseMotion {
        self.car.mount_motion(&state.car, &self.reference)
    }

    /// The mount point's acceleration at `time` under `load`.
    pub fn mount_acceleration(
        &self,
        state: &VehicleState,
        time: f64,
        load: &MountLoad,
    ) -> MountAcceleration {
        let derivative = self.car.derivatives(&state.car, &self.wheels(time), load);
        self.car.mount_acceleration(&derivative)
    }

    /// The tyre forces at `time` (negative: a real wheel would have left the road).
    pub fn tyre_forces(&self, state: &VehicleState, time: f64) -> TyreForces {
        self.car.tyre_forces(&state.car, &self.wheels(time))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(settings: VehicleSettings, load: MountLoad, steps: usize, dt: f64) -> VehicleState {
        let vehicle = Vehicle::new(settings).unwrap();
        let mut state = vehicle.start();
        for k in 0..steps {
            let t = k as f64 * dt;
            vehicle.advance(&mut state, load, t, t + dt).unwrap();
        }
        state
    }

    #[test]
    fn at_rest_under_the_resting_load_when_standing() {
        // At speed 0 both wheels stay on the flat start of the road, and the resting load is
        // what the reference state balances: the car stays where it is, to rounding.
        let settings = VehicleSettings {
            speed: 0.0,
            ..VehicleSettings::default()
        };
        let vehicle = Vehicle::new(settings).unwrap();
        let state = run(settings, settings.resting_load, 100, 1e-2);
        let motion = vehicle.mount_motion(&state);
        for value in [
            motion.x,
            motion.y,
            motion.theta,
            motion.vx,
            motion.vy,
            motion.omega,
        ] {
            assert!(value.abs() < 1e-12, "{motion:?}");
        }
        // Without the resting load the body rises by about its weight over the ride rate.
        let unloaded = run(settings, MountLoad::default(), 300, 1e-2);
        let rise = vehicle.mount_motion(&unloaded).y;
        assert!(rise > 0.0 && rise < 1e-3, "{rise}");
    }

    #[test]
    fn the_road_moves_the_mount_and_a_load_changes_the_motion() {
        let settings = VehicleSettings::default();
        let vehicle = Vehicle::new(settings).unwrap();
        let unloaded = run(settings, MountLoad::default(), 2000, 1e-3);
        let loaded = run(
            settings,
            MountLoad {
                fx: 0.0,
                fy: -1000.0,
                torque: 0.0,
            },
            2000,
            1e-3,
        );
        // 2 s at 20 m/s: 40 m, past the 20 m fade-in of a class C road.
        let (a, b) = (
            vehicle.mount_motion(&unloaded),
            vehicle.mount_motion(&loaded),
        );
        assert!(a.y.abs() > 1e-4, "{a:?}");
        assert!((a.y - b.y).abs() > 1e-3, "{a:?} {b:?}");
    }

    #[test]
    fn same_settings_same_bits_and_bad_settings_are_named() {
        let settings = VehicleSettings::default();
        let a = run(settings, MountLoad::default(), 300, 1e-3);
        let b = run(settings, MountLoad::default(), 300, 1e-3);
        assert_eq!(a, b);
        let bad = VehicleSettings {
            speed: -1.0,
            ..settings
        };
        assert!(Vehicle::new(bad).unwrap_err().contains("speed"));
        let mut bad = settings;
        bad.car.body_mass = 0.0;
        assert!(Vehicle::new(bad).unwrap_err().contains("masses"));
    }
}
