//! Reconstruction of the base motion inside a communication step from the
//! inputs the master sets at communication points (`INTERFACE.md`).
//!
//! A master gives the base pose (and perhaps velocity) only at communication
//! points. Inside a step the base must still move smoothly, with a velocity
//! that matches its displacement, or the dampers see a wrong velocity. The
//! reconstruction is a polynomial in `tau = t - t_n` per axis:
//! `pose(t) = p0 + c1 tau + c2 tau²`, velocity its exact derivative.
//!
//! - Displacement-derived velocity (the default): extrapolation through the
//!   last `order + 1` communication points (order 2: quadratic, whose
//!   derivative at `t_n` is the backward-difference velocity of the same
//!   order). Its error inside a step is `O(h^(order+1))` in position and
//!   `O(h^order)` in velocity, so the platform error falls as `h^order`.
//! - FMI 2.0 input derivatives, where the master sends them for an axis,
//!   replace the extrapolation of that axis by the Taylor polynomial they give.
//! - Velocity inputs (the alternative): `pose = p0 + v0 tau`, velocity `v0`.

use serde::{Deserialize, Serialize};

/// Where the base velocity comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum VelocitySource {
    /// Derived from the displacement inputs across communication points.
    FromDisplacement,
    /// Taken from the velocity inputs as they are.
    FromInputs,
}

/// The base pose and velocity inputs as the master set them at one time.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct BaseSample {
    /// Communication time, s.
    pub time: f64,
    /// `base.x, base.y, base.theta`.
    pub pose: [f64; 3],
}

/// Taylor coefficients a master sent with `fmi2SetRealInputDerivatives` for
/// one step: `derivatives[order - 1][input]` for orders 1 and 2 of the six
/// base inputs, `None` where not sent.
pub type InputDerivatives = [[Option<f64>; 6]; 2];

/// The last three communication points of the base pose inputs.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct InputHistory {
    /// Newest first.
    samples: [BaseSample; 3],
    /// How many of `samples` are valid.
    count: usize,
}

impl InputHistory {
    /// Forgets everything (at initialization and reset).
    pub fn clear(&mut self) {
        self.count = 0;
    }

    /// Records the inputs at a communication point. A sample at the same time
    /// as the newest one replaces it (a master that sets inputs twice).
    pub fn record(&mut self, sample: BaseSample) {
        if self.count > 0 && sample.time <= self.samples[0].time {
            self.samples[0] = sample;
            return;
        }
        self.samples[2] = self.samples[1];
        self.samples[1] = self.samples[0];
        self.samples[0] = sample;
        self.count = (self.count + 1).min(3);
    }

    /// Whether all three samples are recorded and have exactly this pose.
    pub fn full_of(&self, pose: &[f64; 3]) -> bool {
        self.count == 3 && self.newest_hold(3, pose)
    }

    /// [`InputHistory::record`] of the newest pose again at a later `time`
    /// in a history [`InputHistory::full_of`] it: only the times move (the
    /// poses would move onto the same values). The quickest doStep records
    /// the held inputs so.
    #[inline]
    pub fn record_again(&mut self, time: f64) {
        debug_assert!(self.full_of(&self.samples[0].pose) && time > self.samples[0].time);
        self.samples[2].time = self.samples[1].time;
        self.samples[1].time = self.samples[0].time;
        self.samples[0].time = time;
    }

    /// Number of recorded points.
    pub fn len(&self) -> usize {
        self.count
    }

    /// Whether nothing is recorded.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Whether the newest `n` samples (all there are, if fewer) have exactly
    /// this pose, bit for bit.
    pub fn newest_hold(&self, n: usize, pose: &[f64; 3]) -> bool {
        self.samples[..n.min(self.count)].iter().all(|s| {
            s.pose
                .iter()
                .zip(pose)
                .all(|(a, b)| a.to_bits() == b.to_bits())
        })
    }
}

/// The base motion over one communication step, as polynomials in `t - t0`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct BaseTrajectory {
    /// Start of the step, s.
    pub start_time: f64,
    /// Pose at the start.
    pub pose: [f64; 3],
    /// First-order coefficients (the velocity at the start).
    pub linear: [f64; 3],
    /// Second-order coefficients (half the acceleration).
    pub quadratic: [f64; 3],
}

impl BaseTrajectory {
    /// A base at rest at `pose`.
    pub fn at_rest(start_time: f64, pose: [f64; 3]) -> Self {
        Self {
            start_time,
            pose,
            ..Self::default()
        }
    }

    /// Builds the trajectory for the step that starts at the newest sample of
    /// `history`, which must hold at least one sample.
    ///
    /// `velocity_inputs` are `base.vx, base.vy, base.omega` at that time;
    /// `order` is the extrapolation order (0 hold, 1 linear, 2 quadratic),
    /// lowered automatically while fewer points are known.
    pub fn reconstruct(
        history: &InputHistory,
        velocity_inputs: [f64; 3],
        source: VelocitySource,
        order: usize,
        derivatives: &InputDerivatives,
    ) -> Self {
        let newest = history.samples[0];
        let mut trajectory = Self::at_rest(newest.time, newest.pose);
        match source {
            VelocitySource::FromInputs => {
                for axis in 0..3 {
                    trajectory.linear[axis] = velocity_inputs[axis];
                    if let Some(rate) = derivatives[0][axis + 3] {
                        trajectory.quadratic[axis] = 0.5 * rate;
                    }
                }
            }
            VelocitySource::FromDisplacement => {
                let order = order.min(history.count.saturating_sub(1));
                let [s0, s1, s2] = history.samples;
                for axis in 0..3 {
                    if order >= 1 {
                        let slope = (s0.pose[axis] - s1.pose[axis]) / (s0.time - s1.time);
                        trajectory.linear[axis] = slope;
                        if order >= 2 {
                            let previous = (s1.pose[axis] - s2.pose[axis]) / (s1.time - s2.time);
                            let curvature = (slope - previous) / (s0.time - s2.time);
                            // Newton form expanded about t0: p0 + (d1 + d2 (t0 - t1)) tau + d2 tau².
                            trajectory.linear[axis] = slope + curvature * (s0.time - s1.time);
                            trajectory.quadratic[axis] = curvature;
                        }
                    }
                    // Derivatives sent by the master win over the extrapolation of that axis.
                    if let Some(rate) = derivatives[0][axis] {
                        trajectory.linear[axis] = rate;
                        trajectory.quadratic[axis] = derivatives[1][axis].map_or(0.0, |d| 0.5 * d);
                    } else if let Some(second) = derivatives[1][axis] {
                        trajectory.quadratic[axis] = 0.5 * second;
                    }
                }
            }
        }
        trajectory
    }

    /// Whether `self` and `other` are the same motion (as functions of time):
    /// the same quadratic, compared at `self`'s start. Exact, so it holds for
    /// a base at rest or moving only with the built-in sweep, and fails for
    /// inputs that change from one communication point to the next.
    pub fn same_motion_as(&self, other: &BaseTrajectory) -> bool {
        if self == other {
            return true;
        }
        // Both at rest (constant inputs, the built-in sweep alone): what the
        // comparison below finds, without evaluating the polynomials.
        let at_rest = |t: &BaseTrajectory| t.linear == [0.0; 3] && t.quadratic == [0.0; 3];
        if at_rest(self) && at_rest(other) {
            return self.pose == other.pose;
        }
        let (pose, velocity, acceleration) = other.at(self.start_time);
        let (own_pose, own_velocity, own_acceleration) = self.at(self.start_time);
        pose == own_pose
            && velocity == own_velocity
            && acceleration == own_acceleration
            && self.quadratic == other.quadratic
    }

    /// Pose, velocity and acceleration at time `t`.
    #[inline]
    pub fn at(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let tau = t - self.start_time;
        let mut pose = [0.0; 3];
        let mut velocity = [0.0; 3];
        let mut acceleration = [0.0; 3];
        for axis in 0..3 {
            pose[axis] = self.pose[axis] + tau * (self.linear[axis] + tau * self.quadratic[axis]);
            velocity[axis] = self.linear[axis] + 2.0 * tau * self.quadratic[axis];
            acceleration[axis] = 2.0 * self.quadratic[axis];
        }
        (pose, velocity, acceleration)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn history(times: &[f64], f: impl Fn(f64) -> f64) -> InputHistory {
        let mut h = InputHistory::default();
        for &t in times {
            h.record(BaseSample {
                time: t,
                pose: [f(t), 2.0 * f(t), -f(t)],
            });
        }
        h
    }

    const NO_DERIVATIVES: InputDerivatives = [[None; 6]; 2];

    #[test]
    fn quadratic_extrapolation_is_exact_for_quadratics_on_uneven_steps() {
        let f = |t: f64| 1.0 - 3.0 * t + 5.0 * t * t;
        let h = history(&[0.1, 0.25, 0.32], f);
        let traj = BaseTrajectory::reconstruct(
            &h,
            [0.0; 3],
            VelocitySource::FromDisplacement,
            2,
            &NO_DERIVATIVES,
        );
        for t in [0.32, 0.35, 0.4] {
            let (pose, velocity, _) = traj.at(t);
            assert!((pose[0] - f(t)).abs() < 1e-12);
            assert!((pose[1] - 2.0 * f(t)).abs() < 1e-12);
            assert!((velocity[0] - (-3.0 + 10.0 * t)).abs() < 1e-11);
        }
    }

    #[test]
    fn order_is_lowered_until_enough_points_exist() {
        let f = |t: f64| 2.0 * t;
        let one = history(&[0.0], f);
        let traj = BaseTrajectory::reconstruct(
            &one,
            [0.0; 3],
            VelocitySource::FromDisplacement,
            2,
            &NO_DERIVATIVES,
        );
        assert_eq!(traj.linear, [0.0; 3]);
        let two = history(&[0.0, 0.1], f);
        let traj = BaseTrajectory::reconstruct(
            &two,
            [0.0; 3],
            VelocitySource::FromDisplacement,
            2,
            &NO_DERIVATIVES,
        );
        assert!((traj.linear[0] - 2.0).abs() < 1e-12 && traj.quadratic[0] == 0.0);
    }

    #[test]
    fn extrapolation_error_falls_with_the_order() {
        // sin(t) sampled every h; velocity error at mid-step scales like h^order.
        for order in [1usize, 2] {
            let mut errors = Vec::new();
            for h in [1e-2, 5e-3] {
                let times = [1.0 - 2.0 * h, 1.0 - h, 1.0];
                let traj = BaseTrajectory::reconstruct(
                    &history(&times, f64::sin),
                    [0.0; 3],
                    VelocitySource::FromDisplacement,
                    order,
                    &NO_DERIVATIVES,
                );
                let (_, velocity, _) = traj.at(1.0 + 0.5 * h);
                errors.push((velocity[0] - (1.0 + 0.5 * h).cos()).abs());
            }
            let measured = (errors[0] / errors[1]).log2();
            assert!(
                (measured - order as f64).abs() < 0.1,
                "order {order}: measured {measured}"
            );
        }
    }

    #[test]
    fn master_derivatives_and_velocity_inputs_are_used_as_given() {
        let h = history(&[0.0, 0.1, 0.2], |t| t);
        let mut derivatives = NO_DERIVATIVES;
        derivatives[0][1] = Some(7.0);
        derivatives[1][1] = Some(4.0);
        let traj = BaseTrajectory::reconstruct(
            &h,
            [0.0; 3],
            VelocitySource::FromDisplacement,
            2,
            &derivatives,
        );
        assert_eq!(traj.linear[1], 7.0);
        assert_eq!(traj.quadratic[1], 2.0);
        let traj = BaseTrajectory::reconstruct(
            &h,
            [0.5, 0.6, 0.7],
            VelocitySource::FromInputs,
            2,
            &NO_DERIVATIVES,
        );
        assert_eq!(traj.linear, [0.5, 0.6, 0.7]);
        assert_eq!(traj.quadratic, [0.0; 3]);
    }
}
