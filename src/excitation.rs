//! The built-in base excitation: a linear sine sweep per axis (`INTERFACE.md`).

use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// A linear chirp from `start_frequency` to `end_frequency` over `duration`,
/// continuing at `end_frequency` with continuous phase afterwards. Equal start
/// and end frequencies give a harmonic.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    /// Amplitudes of `(x, y, theta)`: m, m, rad. All zero switches it off.
    pub amplitude: [f64; 3],
    /// Frequency at `t = 0`, Hz.
    pub start_frequency: f64,
    /// Frequency at `t = duration` and after, Hz.
    pub end_frequency: f64,
    /// Sweep duration `T`, s (positive).
    pub duration: f64,
}

/// Displacement, velocity and acceleration of the three base axes at one time.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AxisMotion {
    /// m, m, rad.
    pub displacement: [f64; 3],
    /// m/s, m/s, rad/s.
    pub velocity: [f64; 3],
    /// m/s², m/s², rad/s².
    pub acceleration: [f64; 3],
}

impl Sweep {
    /// Whether any amplitude is non-zero.
    #[inline]
    pub fn is_active(&self) -> bool {
        self.amplitude.iter().any(|a| *a != 0.0)
    }

    /// Phase `phi(t) / 2π` in turns, and the phase's rate and second
    /// derivative (rad/s, rad/s²). In turns, so that the sine can reduce it
    /// exactly ([`crate::model::trig::sin_cos_turns`]).
    #[inline]
    fn phase(&self, t: f64) -> (f64, f64, f64) {
        let f0 = self.start_frequency;
        let f1 = self.end_frequency;
        let duration = self.duration;
        if t <= duration {
            let chirp = (f1 - f0) / duration;
            (
                f0 * t + 0.5 * chirp * t * t,
                TAU * (f0 + chirp * t),
                TAU * chirp,
            )
        } else {
            let turns_at_end = 0.5 * (f0 + f1) * duration;
            (turns_at_end + f1 * (t - duration), TAU * f1, 0.0)
        }
    }

    /// Motion at time `t` since the start of the simulation (zero before it).
    #[inline]
    pub fn at(&self, t: f64) -> AxisMotion {
        if !self.is_active() || t < 0.0 {
            return AxisMotion::default();
        }
        let (turns, rate, rate_of_rate) = self.phase(t);
        let (sin, cos) = crate::model::trig::sin_cos_turns(turns);
        let mut motion = AxisMotion::default();
        for axis in 0..3 {
            let a = self.amplitude[axis];
            motion.displacement[axis] = a * sin;
            motion.velocity[axis] = a * cos * rate;
            motion.acceleration[axis] = a * (cos * rate_of_rate - sin * rate * rate);
        }
        motion
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sweep() -> Sweep {
        Sweep {
            amplitude: [0.35e-3, 0.225e-3, 0.01],
            start_frequency: 0.0,
            end_frequency: 30.0,
            duration: 60.0,
        }
    }

    #[test]
    fn velocity_and_acceleration_are_the_time_derivatives() {
        let s = sweep();
        let dt = 1e-6;
        for t in [0.3, 10.0, 59.9, 60.0 + 1e-3, 75.0] {
            let (m, p, c) = (s.at(t - dt), s.at(t + dt), s.at(t));
            for axis in 0..3 {
                let v = (p.displacement[axis] - m.displacement[axis]) / (2.0 * dt);
                let a = (p.velocity[axis] - m.velocity[axis]) / (2.0 * dt);
                let scale = s.amplitude[axis];
                assert!(
                    (v - c.velocity[axis]).abs() < 1e-6 * scale * 200.0,
                    "v at {t}"
                );
                assert!(
                    (a - c.acceleration[axis]).abs() < 1e-4 * scale * 4e4,
                    "a at {t}"
                );
            }
        }
    }

    #[test]
    fn phase_is_continuous_at_the_end_of_the_sweep() {
        let s = sweep();
        // Across the end of the sweep the motion changes no faster than its velocity allows.
        let gap = 2e-9;
        let before = s.at(60.0 - gap / 2.0);
        let after = s.at(60.0 + gap / 2.0);
        for axis in 0..3 {
            let speed = s.amplitude[axis] * TAU * 30.0;
            let acceleration = speed * TAU * 30.0;
            assert!(
                (before.displacement[axis] - after.displacement[axis]).abs() <= 1.01 * speed * gap
            );
            assert!(
                (before.velocity[axis] - after.velocity[axis]).abs() <= 1.01 * acceleration * gap
            );
        }
        assert_eq!(s.phase(60.0).1, TAU * 30.0);
        // After the sweep the motion is a harmonic at the end frequency.
        let period = 1.0 / 30.0;
        let a = s.at(70.0);
        let b = s.at(70.0 + period);
        assert!((a.displacement[1] - b.displacement[1]).abs() < 1e-9 * s.amplitude[1]);
    }

    #[test]
    fn equal_frequencies_give_a_harmonic_and_zero_amplitude_is_off() {
        let s = Sweep {
            amplitude: [0.0, 1e-3, 0.0],
            start_frequency: 10.0,
            end_frequency: 10.0,
            duration: 5.0,
        };
        let t = 0.0123;
        let expected = 1e-3 * (TAU * 10.0 * t).sin();
        assert!((s.at(t).displacement[1] - expected).abs() < 1e-15);
        assert!(
            (s.at(t + 3.7).displacement[1] - 1e-3 * (TAU * 10.0 * (t + 3.7)).sin()).abs() < 1e-12
        );
        let off = Sweep {
            amplitude: [0.0; 3],
            ..s
        };
        assert_eq!(off.at(1.0), AxisMotion::default());
    }
}
