//! Test systems with known exact solutions, shared by the integrators' tests.

use super::OdeSystem;
use std::cell::Cell;
use std::f64::consts::PI;

/// `y0' = y1, y1' = -y0` from `(0, 1)`: exact `(sin t, cos t)`.
pub struct Oscillator;

impl OdeSystem<2> for Oscillator {
    type Error = ();
    fn derivatives(&self, _t: f64, y: &[f64; 2], dydt: &mut [f64; 2]) -> Result<(), ()> {
        dydt[0] = y[1];
        dydt[1] = -y[0];
        Ok(())
    }
}

pub fn oscillator_exact(t: f64) -> [f64; 2] {
    [t.sin(), t.cos()]
}

/// Riccati equation `y' = -y^2` from `y(0) = 1`: exact `1 / (1 + t)`.
pub struct Riccati;

impl OdeSystem<1> for Riccati {
    type Error = ();
    fn derivatives(&self, _t: f64, y: &[f64; 1], dydt: &mut [f64; 1]) -> Result<(), ()> {
        dydt[0] = -y[0] * y[0];
        Ok(())
    }
}

pub fn riccati_exact(t: f64) -> [f64; 1] {
    [1.0 / (1.0 + t)]
}

/// Logistic equation `y' = y (1 - y)`: exact `y0 e^t / (1 - y0 + y0 e^t)`
/// (here from `y0 = 0.1`).
pub struct Logistic;

impl OdeSystem<1> for Logistic {
    type Error = ();
    fn derivatives(&self, _t: f64, y: &[f64; 1], dydt: &mut [f64; 1]) -> Result<(), ()> {
        dydt[0] = y[0] * (1.0 - y[0]);
        Ok(())
    }
}

pub fn logistic_exact(t: f64) -> [f64; 1] {
    let growth = 0.1 * t.exp();
    [growth / (0.9 + growth)]
}

/// Kepler two-body problem `q'' = -q / |q|^3` with eccentricity `e`, started
/// at pericentre; after one period `2 pi` the state is the initial one again.
pub struct Kepler;

impl OdeSystem<4> for Kepler {
    type Error = ();
    fn derivatives(&self, _t: f64, y: &[f64; 4], dydt: &mut [f64; 4]) -> Result<(), ()> {
        let r2 = y[0] * y[0] + y[1] * y[1];
        let r3 = r2 * r2.sqrt();
        dydt[0] = y[2];
        dydt[1] = y[3];
        dydt[2] = -y[0] / r3;
        dydt[3] = -y[1] / r3;
        Ok(())
    }
}

pub const KEPLER_PERIOD: f64 = 2.0 * PI;

pub fn kepler_initial(e: f64) -> [f64; 4] {
    [1.0 - e, 0.0, 0.0, ((1.0 + e) / (1.0 - e)).sqrt()]
}

/// Largest absolute component difference.
pub fn max_error<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Wraps a system and records the largest time it was evaluated at.
pub struct Recording<S> {
    pub inner: S,
    pub latest_time: Cell<f64>,
}

impl<S> Recording<S> {
    pub fn new(inner: S) -> Self {
        Self {
            inner,
            latest_time: Cell::new(f64::NEG_INFINITY),
        }
    }
}

impl<const N: usize, S: OdeSystem<N>> OdeSystem<N> for Recording<S> {
    type Error = S::Error;
    fn derivatives(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) -> Result<(), S::Error> {
        self.latest_time.set(self.latest_time.get().max(t));
        self.inner.derivatives(t, y, dydt)
    }
}

/// The oscillator, refusing states with `y0 > threshold` (a range limit).
pub struct LimitedOscillator {
    pub threshold: f64,
}

impl OdeSystem<2> for LimitedOscillator {
    type Error = &'static str;
    fn derivatives(&self, _t: f64, y: &[f64; 2], dydt: &mut [f64; 2]) -> Result<(), Self::Error> {
        if y[0] > self.threshold {
            return Err("out of range");
        }
        dydt[0] = y[1];
        dydt[1] = -y[0];
        Ok(())
    }
}

/// Deterministic irregular communication steps in `[low, high)`.
pub struct IrregularSteps {
    state: u64,
    low: f64,
    high: f64,
}

impl IrregularSteps {
    pub fn new(seed: u64, low: f64, high: f64) -> Self {
        Self {
            state: seed,
            low,
            high,
        }
    }

    pub fn next_step(&mut self) -> f64 {
        // 64-bit LCG (Knuth's MMIX constants); top 53 bits as a fraction.
        self.state = self
            .state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let fraction = (self.state >> 11) as f64 / (1u64 << 53) as f64;
        self.low + (self.high - self.low) * fraction
    }
}
