//! Random road profiles after ISO 8608 (2016), "Mechanical vibration — Road surface profiles —
//! Reporting of measured data", §5 and Annex C.
//!
//! The standard classifies roads by the displacement power spectral density (PSD) of their
//! elevation, one-sided, in m³ (m² per cycle/m), fitted as
//!
//! ```text
//! Gd(n) = Gd(n0) · (n / n0)^(-w),    n0 = 0.1 cycles/m,  w = 2,
//! ```
//!
//! with `Gd(n0)` at the geometric mean of each class band: 16, 64, 256, 1024, 4096 × 10⁻⁶ m³ for
//! classes A to E ([`RoadClass::gd_n0`]); each class has 4 times the PSD (twice the RMS) of the
//! one before.
//!
//! [`RoadProfile`] is a sum of cosines over `harmonics` logarithmically spaced bins of the spatial
//! band `[n_low, n_high]` (ISO 8608's own range 0.011–2.83 cycles/m by default): in each bin one
//! cosine at a frequency drawn uniformly inside the bin, with a phase drawn uniformly, and with the
//! amplitude whose mean square is the exact integral of `Gd` over the bin. So the profile's
//! variance is `∫ Gd dn` over the band exactly, its band powers are exact bin by bin, and the
//! jittered frequencies keep it from repeating. The frequencies and phases come from a seeded
//! [`rand_pcg::Pcg64`], converted to floats by fixed arithmetic (no distribution code whose
//! algorithm could change), so a seed gives the same road bit for bit.
//!
//! The profile is a closed-form function of distance: [`RoadProfile::evaluate`] gives the height
//! and its slope at any distance, so a co-simulation master with any step size sees the same
//! road, and a tyre gets the road velocity `speed · slope`. A smooth fade-in over the first
//! [`RoadProfile::fade_in_length`] metres (zero before distance 0) lets a vehicle start at rest in
//! static equilibrium on a flat road.

use std::f64::consts::PI;

use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Reference spatial frequency of ISO 8608, cycles/m.
pub const REFERENCE_SPATIAL_FREQUENCY: f64 = 0.1;

/// Waviness `w` of the ISO 8608 fit `Gd(n0) (n / n0)^-w` for displacement.
pub const WAVINESS: f64 = 2.0;

/// Road class A (very good) to E (very poor), ISO 8608 Table C.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RoadClass {
    /// Very good.
    A,
    /// Good.
    B,
    /// Average.
    C,
    /// Poor.
    D,
    /// Very poor.
    E,
}

impl RoadClass {
    /// All classes, best first.
    pub const ALL: [RoadClass; 5] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
    ];

    /// `Gd(n0)` in m³: the geometric mean of the class band, 16·4^k × 10⁻⁶ for class index `k`.
    pub fn gd_n0(self) -> f64 {
        let exponent = match self {
            RoadClass::A => 0,
            RoadClass::B => 1,
            RoadClass::C => 2,
            RoadClass::D => 3,
            RoadClass::E => 4,
        };
        16e-6 * f64::from(4_u32.pow(exponent))
    }

    /// The class letter.
    pub fn letter(self) -> char {
        match self {
            RoadClass::A => 'A',
            RoadClass::B => 'B',
            RoadClass::C => 'C',
            RoadClass::D => 'D',
            RoadClass::E => 'E',
        }
    }

    /// The class of a letter (either case).
    pub fn from_letter(letter: char) -> Option<RoadClass> {
        RoadClass::ALL
            .into_iter()
            .find(|class| class.letter() == letter.to_ascii_uppercase())
    }

    /// The ISO 8608 displacement PSD `Gd(n)` of this class, m³, at spatial frequency `n` cycles/m.
    pub fn psd(self, n: f64) -> f64 {
        self.gd_n0() * (n / REFERENCE_SPATIAL_FREQUENCY).powf(-WAVINESS)
    }

    /// `∫ Gd(n) dn` from `n_a` to `n_b` (`w = 2`): `Gd(n0) n0² (1/n_a − 1/n_b)`, m².
    pub fn band_variance(self, n_a: f64, n_b: f64) -> f64 {
        self.gd_n0()
            * REFERENCE_SPATIAL_FREQUENCY
            * REFERENCE_SPATIAL_FREQUENCY
            * (1.0 / n_a - 1.0 / n_b)
    }
}

/// What a road profile is made from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadSettings {
    /// ISO 8608 class.
    pub class: RoadClass,
    /// Seed of the generator: the same seed gives the same road.
    pub seed: u64,
    /// Lowest spatial frequency, cycles/m (ISO 8608: 0.011, a 91 m wavelength).
    pub n_low: f64,
    /// Highest spatial frequency, cycles/m (ISO 8608: 2.83, a 0.35 m wavelength; shorter waves
    /// are filtered by the tyre's contact patch).
    pub n_high: f64,
    /// Number of cosines (log-spaced bins).
    pub harmonics: usize,
    /// Length over which the profile fades in from flat, m (0: no fade-in).
    pub fade_in_length: f64,
}

impl Default for RoadSettings {
    /// Class C, seed 1, ISO 8608's band 0.011–2.83 cycles/m in 200 bins (2.8% wide each;
    /// evaluating both wheels costs 400 `sin_cos` per right-hand side), a 20 m
    /// fade-in.
    fn default() -> Self {
        RoadSettings {
            class: RoadClass::C,
            seed: 1,
            n_low: 0.011,
            n_high: 2.83,
            harmonics: 200,
            fade_in_length: 20.0,
        }
    }
}

/// Why road settings are unusable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InvalidRoad(pub &'static str);

/// One cosine of the profile: `amplitude · cos(wavenumber · s + phase)`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Harmonic {
    /// `2π n`, rad/m.
    wavenumber: f64,
    /// m.
    amplitude: f64,
    /// rad.
    phase: f64,
}

/// Road height and slope at one distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadPoint {
    /// Elevation, m (up positive).
    pub height: f64,
    /// `d height / d distance`, dimensionless; times the speed it is the road's vertical velocity
    /// under a wheel.
    pub slope: f64,
}

/// A reproducible ISO 8608 random road: height as a smooth function of distance.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadProfile {
    settings: RoadSettings,
    harmonics: Vec<Harmonic>,
}

/// A uniform float in `[0, 1)` from the top 53 bits of a generator output.
fn unit_interval(bits: u64) -> f64 {
    (bits >> 11) as f64 * (1.0 / (1_u64 << 53) as f64)
}

impl RoadProfile {
    /// Draws the profile of `settings`.
    pub fn new(settings: RoadSettings) -> Result<RoadProfile, InvalidRoad> {
        if !(settings.n_low > 0.0) || !(settings.n_high > settings.n_low) {
            return Err(InvalidRoad("need 0 < n_low < n_high"));
        }
        if !settings.n_high.is_finite() {
            return Err(InvalidRoad("n_high must be finite"));
        }
        if settings.harmonics == 0 {
            return Err(InvalidRoad("need at least one harmonic"));
        }
        if !(settings.fade_in_length >= 0.0) || !settings.fade_in_length.is_finite() {
            return Err(InvalidRoad("fade_in_length must be finite and >= 0"));
        }
        let mut rng = Pcg64::seed_from_u64(settings.seed);
        let ratio = (settings.n_high / settings.n_low).ln() / settings.harmonics as f64;
        let harmonics = (0..settings.harmonics)
            .map(|bin| {
                let n_a = settings.n_low * (ratio * bin as f64).exp();
                let n_b = settings.n_low * (ratio * (bin + 1) as f64).exp();
                let n = n_a + (n_b - n_a) * unit_interval(rng.next_u64());
                let phase = 2.0 * PI * unit_interval(rng.next_u64());
                Harmonic {
                    wavenumber: 2.0 * PI * n,
                    // Mean square of a cosine is amplitude² / 2.
                    amplitude: (2.0 * settings.class.band_variance(n_a, n_b)).sqrt(),
                    phase,
                }
            })
            .collect();
        Ok(RoadProfile {
            settings,
            harmonics,
        })
    }

    /// What the profile was drawn from.
    pub fn settings(&self) -> &RoadSettings {
        &self.settings
    }

    /// Length of the fade-in from flat, m.
    pub fn fade_in_length(&self) -> f64 {
        self.settings.fade_in_length
    }

    /// Variance of the fully faded-in profile, m²: `∫ Gd dn` over the band.
    pub fn variance(&self) -> f64 {
        self.settings
            .class
            .band_variance(self.settings.n_low, self.settings.n_high)
    }

    /// The stationary profile (no fade-in) and its slope at `distance`.
    fn stationary(&self, distance: f64) -> RoadPoint {
        let mut height = 0.0;
        let mut slope = 0.0;
        for harmonic in &self.harmonics {
            let (sin, cos) = (harmonic.wavenumber * distance + harmonic.phase).sin_cos();
            height += harmonic.amplitude * cos;
            slope -= harmonic.amplitude * harmonic.wavenumber * sin;
        }
        RoadPoint { height, slope }
    }

    /// Height and slope at `distance` m: zero for `distance <= 0`, the stationary profile times the
    /// quintic smooth step `6u⁵ − 15u⁴ + 10u³` (`u = distance / fade_in_length`, continuous to the
    /// second derivative) over the fade-in, the stationary profile after it.
    pub fn evaluate(&self, distance: f64) -> RoadPoint {
        if !(distance > 0.0) {
            return RoadPoint {
                height: 0.0,
                slope: 0.0,
            };
        }
        let stationary = self.stationary(distance);
        let length = self.settings.fade_in_length;
        if distance >= length {
            return stationary;
        }
        let u = distance / length;
        let window = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
        let window_slope = 30.0 * u * u * (1.0 - u) * (1.0 - u) / length;
        RoadPoint {
            height: window * stationary.height,
            slope: window * stationary.slope + window_slope * stationary.height,
        }
    }
}

#[cfg(test)]
mod tests;
