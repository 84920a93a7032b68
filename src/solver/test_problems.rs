//! Test systems with known exact solutions, shared by the integrators' tests.

use super::{DenseOutput, Method, OdeSystem, Tolerances};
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

/// What [`fixed_steps`] measured.
pub struct FixedSteps<const N: usize> {
    /// The state at the end.
    pub end: [f64; N],
    /// Largest error of the continuous extensions at interior points against `exact`.
    pub dense_error: f64,
    /// Error norm of the first step (unit absolute tolerance, no relative one).
    pub first_norm: f64,
    /// Right-hand-side evaluations, extensions included.
    pub evaluations: u64,
}

/// `steps` equal steps of method `M` from `y0` at 0 to `t_end`, bypassing
/// the controller, with every step's continuous extension checked at its
/// end (exactly the end state) and measured inside against `exact`.
pub fn fixed_steps<M: Method<N>, const N: usize, S: OdeSystem<N>>(
    system: &S,
    y0: [f64; N],
    t_end: f64,
    steps: u32,
    exact: impl Fn(f64) -> [f64; N],
) -> FixedSteps<N> {
    let h = t_end / f64::from(steps);
    let atol = [1.0; N];
    let tolerances = Tolerances {
        rtol: 0.0,
        atol: &atol,
    };
    let mut stages = M::stages();
    let mut evaluations = 0;
    let (mut y, mut k1) = (y0, [0.0; N]);
    system.derivatives(0.0, &y, &mut k1).ok().unwrap();
    let (mut dense_error, mut first_norm) = (0.0_f64, 0.0);
    for index in 0..steps {
        let t = f64::from(index) * h;
        let t_new = if index + 1 == steps { t_end } else { t + h };
        let (mut y_new, mut k_new) = ([0.0; N], [0.0; N]);
        let norm = M::trial(
            system,
            t,
            t_new,
            h,
            &y,
            &k1,
            tolerances,
            &mut stages,
            &mut y_new,
            &mut evaluations,
        )
        .ok()
        .unwrap();
        if index == 0 {
            first_norm = norm;
        }
        M::end_derivative(
            system,
            t_new,
            &y_new,
            &mut stages,
            &mut k_new,
            &mut evaluations,
        )
        .ok()
        .unwrap();
        let dense = M::dense(
            system,
            t,
            h,
            &y,
            &y_new,
            &k1,
            &k_new,
            &mut stages,
            &mut evaluations,
        )
        .ok()
        .unwrap();
        assert_eq!(dense.at(dense.end()), y_new);
        for theta in [0.15, 0.5, 0.85] {
            let inside = t + theta * h;
            dense_error = dense_error.max(max_error(&dense.at(inside), &exact(inside)));
        }
        y = y_new;
        k1 = k_new;
    }
    FixedSteps {
        end: y,
        dense_error,
        first_norm,
        evaluations,
    }
}
