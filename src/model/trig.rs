//! Sine and cosine where the model needs them in every right-hand side: the
//! small angles it turns by (the base's pitch and the platform's pitch
//! relative to it) and the phase of the built-in sweep. glibc's `sincos`
//! takes about 110 instructions for the small angles and about 230 for the
//! sweep's phase, which grows to thousands of radians (its general argument
//! reduction and table lookup); the Taylor polynomials below take about 25,
//! and the sweep's reduction, done exactly in turns, a few more.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, TAU};

/// `(-1)^k / (2k+1)!`, k = 1..=8: the sine's Taylor coefficients after `x`.
const SIN: [f64; 8] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
];
/// `(-1)^k / (2k)!`, k = 1..=9: the cosine's Taylor coefficients after 1.
const COS: [f64; 9] = [
    -1.0 / 2.0,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
    -1.0 / 6_402_373_705_728_000.0,
];

/// The Taylor polynomials to `x¹⁷` and `x¹⁸`, for `|x| <= π/4`: the first
/// omitted terms, `x¹⁹/19!` and `x²⁰/20!`, are below 1e-19 there, so the
/// rounding of the last addition (half an ulp) is the error.
#[inline(always)]
fn taylor(x: f64) -> (f64, f64) {
    let z = x * x;
    let sin_tail = SIN[0]
        + z * (SIN[1]
            + z * (SIN[2]
                + z * (SIN[3] + z * (SIN[4] + z * (SIN[5] + z * (SIN[6] + z * SIN[7]))))));
    let cos_tail = COS[0]
        + z * (COS[1]
            + z * (COS[2]
                + z * (COS[3]
                    + z * (COS[4] + z * (COS[5] + z * (COS[6] + z * (COS[7] + z * COS[8])))))));
    (x + x * z * sin_tail, 1.0 + z * cos_tail)
}

/// `(sin x, cos x)`: the Taylor polynomials for `|x| <= π/4` (the pitches
/// stay far inside), std's `sin_cos` otherwise, NaN and infinities included.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= FRAC_PI_4 {
        taylor(x)
    } else {
        x.sin_cos()
    }
}

/// `(sin 2πu, cos 2πu)` of a phase `u` in turns. `4u` less its nearest
/// integer `k` is exact in floating point, so only the remaining eighth of a
/// turn at most is multiplied by `π/2` (one rounding) before the Taylor
/// polynomials, and `k mod 4` turns the result by quarter turns: the error
/// does not grow with the phase (computing `2πu` first, as std would need,
/// carries `u`'s size into the angle's rounding). Beyond 2^49 turns (no
/// fraction left), NaN and infinities: std's `sin_cos(2πu)`.
#[inline]
pub fn sin_cos_turns(turns: f64) -> (f64, f64) {
    // Adding 1.5 * 2^52 rounds `4u` to the nearest integer (ties to even) in
    // the last bits of the sum's mantissa, for |4u| < 2^51: baseline x86-64
    // has no rounding instruction, and the low bits give `k mod 4` (in two's
    // complement for negative `k`, as 2^51 is a multiple of 4).
    const ROUNDER: f64 = 6_755_399_441_055_744.0;
    let quarters = 4.0 * turns;
    if !(quarters.abs() < (1u64 << 51) as f64) {
        return (TAU * turns).sin_cos();
    }
    let shifted = quarters + ROUNDER;
    let nearest = shifted - ROUNDER;
    let (sin, cos) = taylor((quarters - nearest) * FRAC_PI_2);
    match shifted.to_bits() & 3 {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Units in the last place of `reference` between the two.
    fn ulps(value: f64, reference: f64) -> f64 {
        let ulp = f64::from_bits(reference.abs().to_bits() + 1) - reference.abs();
        (value - reference).abs() / ulp
    }

    /// Each is within an ulp of the exact value, so they differ by at most two.
    #[test]
    fn agrees_with_std_to_the_last_bits_up_to_an_eighth_of_a_turn() {
        let mut worst = (0.0f64, 0.0f64);
        let count = 200_000;
        for k in 0..=count {
            let x = FRAC_PI_4 * (2.0 * k as f64 / count as f64 - 1.0);
            for x in [x, x * 1e-3, x * 1e-9] {
                let (sin, cos) = sin_cos(x);
                let (std_sin, std_cos) = x.sin_cos();
                if x == 0.0 {
                    assert_eq!((sin, cos), (0.0, 1.0));
                    continue;
                }
                worst.0 = worst.0.max(ulps(sin, std_sin));
                worst.1 = worst.1.max(ulps(cos, std_cos));
            }
        }
        assert!(
            worst.0 <= 2.0 && worst.1 <= 2.0,
            "worst sin {} ulp, cos {} ulp",
            worst.0,
            worst.1
        );
    }

    #[test]
    fn outside_an_eighth_of_a_turn_it_is_std() {
        for x in [
            FRAC_PI_4 * (1.0 + f64::EPSILON),
            -0.8,
            1.0,
            -3.0,
            1e6,
            f64::INFINITY,
        ] {
            let (sin, cos) = sin_cos(x);
            let (std_sin, std_cos) = x.sin_cos();
            assert_eq!(sin.to_bits(), std_sin.to_bits(), "{x}");
            assert_eq!(cos.to_bits(), std_cos.to_bits(), "{x}");
        }
        let (sin, cos) = sin_cos(f64::NAN);
        assert!(sin.is_nan() && cos.is_nan());
    }

    #[test]
    fn turns_are_reduced_exactly_and_turned_by_quarters() {
        // Inside an eighth of a turn: the polynomials at 2πu = 4u · π/2, as std would see
        // it. (At exactly an eighth, 4u - k = ±1/2 rounds either way: both right.)
        for k in -1023..=1023 {
            let u = k as f64 / 8192.0;
            let (sin, cos) = sin_cos_turns(u);
            let (std_sin, std_cos) = (4.0 * u * FRAC_PI_2).sin_cos();
            if u != 0.0 {
                assert!(
                    ulps(sin, std_sin) <= 2.0 && ulps(cos, std_cos) <= 2.0,
                    "{u}"
                );
            }
            // Whole turns and quarter turns later, at the sweep's phases and far
            // beyond: the same bits, turned (u + n/4 is exact for these u and n).
            for n in [
                1i64,
                2,
                3,
                4,
                4 * 900 + 1,
                4 * 123_456 + 2,
                -7,
                (4i64 << 30) + 3,
            ] {
                let (s, c) = sin_cos_turns(u + n as f64 / 4.0);
                let expected = match n.rem_euclid(4) {
                    0 => (sin, cos),
                    1 => (cos, -sin),
                    2 => (-sin, -cos),
                    _ => (-cos, sin),
                };
                assert_eq!(
                    (s.to_bits(), c.to_bits()),
                    (expected.0.to_bits(), expected.1.to_bits()),
                    "{u} + {n}/4"
                );
            }
        }
        // Exact values at the quarter turns.
        assert_eq!(sin_cos_turns(0.25), (1.0, -0.0));
        assert_eq!(sin_cos_turns(-0.5), (-0.0, -1.0));
        let (sin, cos) = sin_cos_turns(f64::NAN);
        assert!(sin.is_nan() && cos.is_nan());
        let (sin, cos) = sin_cos_turns(1e300);
        assert_eq!((sin.to_bits(), cos.to_bits()), {
            let (s, c) = (TAU * 1e300).sin_cos();
            (s.to_bits(), c.to_bits())
        });
    }
}
