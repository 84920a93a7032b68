//! Sine and cosine of the small angles the model turns by: the base's pitch
//! and the platform's pitch relative to it, in every right-hand side. glibc's
//! `sincos` takes about 110 instructions for them (its general argument
//! reduction and table lookup); their Taylor polynomials take about 20.

/// Largest `|x|` the polynomials serve, rad (14°, far beyond the working
/// pitch of the mechanism, a few hundredths of a radian).
const SMALL_ANGLE: f64 = 0.25;

/// `(-1)^k / (2k+1)!`, k = 1..=6: the sine's Taylor coefficients after `x`.
const SIN: [f64; 6] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
];
/// `(-1)^k / (2k)!`, k = 1..=7: the cosine's Taylor coefficients after 1.
const COS: [f64; 7] = [
    -1.0 / 2.0,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
];

/// `(sin x, cos x)`. For `|x| <= 1/4` the Taylor polynomials to `x¹³` and
/// `x¹⁴`: the first omitted terms, `x¹⁵/15!` and `x¹⁶/16!`, are below 1e-21
/// there, so the rounding of the last addition (half an ulp) is the error;
/// std's `sin_cos` (glibc's, correctly rounded in practice) otherwise,
/// NaN and infinities included.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= SMALL_ANGLE {
        let z = x * x;
        let sin_tail =
            SIN[0] + z * (SIN[1] + z * (SIN[2] + z * (SIN[3] + z * (SIN[4] + z * SIN[5]))));
        let cos_tail = COS[0]
            + z * (COS[1] + z * (COS[2] + z * (COS[3] + z * (COS[4] + z * (COS[5] + z * COS[6])))));
        (x + x * z * sin_tail, 1.0 + z * cos_tail)
    } else {
        x.sin_cos()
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
    fn agrees_with_std_to_the_last_bits_over_the_small_angles() {
        let mut worst = (0.0f64, 0.0f64);
        let count = 200_000;
        for k in 0..=count {
            let x = SMALL_ANGLE * (2.0 * k as f64 / count as f64 - 1.0);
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
    fn outside_the_small_angles_it_is_std() {
        for x in [0.2500000000000001, -0.26, 1.0, -3.0, 1e6, f64::INFINITY] {
            let (sin, cos) = sin_cos(x);
            let (std_sin, std_cos) = x.sin_cos();
            assert_eq!(sin.to_bits(), std_sin.to_bits(), "{x}");
            assert_eq!(cos.to_bits(), std_cos.to_bits(), "{x}");
        }
        let (sin, cos) = sin_cos(f64::NAN);
        assert!(sin.is_nan() && cos.is_nan());
        // No step at the switch beyond the two functions' rounding.
        let (sin, cos) = sin_cos(SMALL_ANGLE);
        let (std_sin, std_cos) = SMALL_ANGLE.sin_cos();
        assert!(ulps(sin, std_sin) <= 2.0 && ulps(cos, std_cos) <= 2.0);
    }
}
