use super::*;

/// In-place iterative radix-2 FFT of `(re, im)`; the length must be a power of two.
fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    assert!(n.is_power_of_two() && im.len() == n);
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut length = 2;
    while length <= n {
        let angle = -2.0 * PI / length as f64;
        for start in (0..n).step_by(length) {
            for k in 0..length / 2 {
                let (s, c) = (angle * k as f64).sin_cos();
                let (a, b) = (start + k, start + k + length / 2);
                let t_re = re[b] * c - im[b] * s;
                let t_im = re[b] * s + im[b] * c;
                re[b] = re[a] - t_re;
                im[b] = im[a] - t_im;
                re[a] += t_re;
                im[a] += t_im;
            }
        }
        length <<= 1;
    }
}

/// One-sided Welch PSD (Hann window, 50% overlap) of samples spaced `ds` apart, in units²
/// per cycle/m; returns `(spatial frequencies, PSD)` without the zero bin.
fn welch(samples: &[f64], ds: f64, segment: usize) -> (Vec<f64>, Vec<f64>) {
    let window: Vec<f64> = (0..segment)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos())
        .collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let mut sum = vec![0.0; segment / 2 + 1];
    let mut count = 0;
    let mut start = 0;
    while start + segment <= samples.len() {
        let chunk = &samples[start..start + segment];
        let mean = chunk.iter().sum::<f64>() / segment as f64;
        let mut re: Vec<f64> = chunk
            .iter()
            .zip(&window)
            .map(|(x, w)| (x - mean) * w)
            .collect();
        let mut im = vec![0.0; segment];
        fft(&mut re, &mut im);
        for (k, value) in sum.iter_mut().enumerate() {
            *value += re[k] * re[k] + im[k] * im[k];
        }
        count += 1;
        start += segment / 2;
    }
    let scale = 2.0 * ds / (window_power * count as f64);
    let frequencies = (1..=segment / 2)
        .map(|k| k as f64 / (segment as f64 * ds))
        .collect();
    let psd = sum[1..].iter().map(|value| value * scale).collect();
    (frequencies, psd)
}

fn sample(profile: &RoadProfile, start: f64, ds: f64, count: usize) -> Vec<f64> {
    (0..count)
        .map(|i| profile.evaluate(start + ds * i as f64).height)
        .collect()
}

fn profile(class: RoadClass, seed: u64) -> RoadProfile {
    RoadProfile::new(RoadSettings {
        class,
        seed,
        ..RoadSettings::default()
    })
    .expect("valid settings")
}

/// Worst ratio of the Welch PSD to `Gd`, both averaged over third-octave bands from 0.0625 to
/// 2 cycles/m, for a 4.1 km road sampled every 0.125 m (Nyquist 4 cycles/m, above the band's
/// 2.83) in 256 m segments.
fn worst_band_ratio(class: RoadClass, seed: u64) -> (f64, f64) {
    let ds = 0.125;
    let road = profile(class, seed);
    let samples = sample(&road, road.fade_in_length(), ds, 32_768);
    let (frequencies, psd) = welch(&samples, ds, 2048);
    let (mut lowest, mut highest) = (f64::INFINITY, 0.0_f64);
    for band in 0..16 {
        let centre = 0.0625 * 2_f64.powf(band as f64 / 3.0);
        let (low, high) = (
            centre * 2_f64.powf(-1.0 / 6.0),
            centre * 2_f64.powf(1.0 / 6.0),
        );
        let (mut measured, mut expected, mut bins) = (0.0, 0.0, 0);
        for (n, value) in frequencies.iter().zip(&psd) {
            if *n >= low && *n < high {
                measured += value;
                expected += class.psd(*n);
                bins += 1;
            }
        }
        assert!(bins >= 3, "band at {centre} has {bins} bins");
        let ratio = measured / expected;
        lowest = lowest.min(ratio);
        highest = highest.max(ratio);
    }
    (lowest, highest)
}

#[test]
fn the_class_table_is_iso_8608s_geometric_means() {
    let expected = [16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6];
    for (class, gd) in RoadClass::ALL.into_iter().zip(expected) {
        assert_eq!(class.gd_n0(), gd, "{class:?}");
        assert_eq!(class.psd(REFERENCE_SPATIAL_FREQUENCY), gd);
        // w = 2: ten times the frequency, a hundredth of the PSD.
        assert!((class.psd(1.0) / gd - 0.01).abs() < 1e-15);
        assert_eq!(RoadClass::from_letter(class.letter()), Some(class));
    }
    for pair in RoadClass::ALL.windows(2) {
        assert_eq!(pair[1].gd_n0() / pair[0].gd_n0(), 4.0);
    }
    assert_eq!(RoadClass::from_letter('c'), Some(RoadClass::C));
    assert_eq!(RoadClass::from_letter('F'), None);
}

#[test]
fn psd_matches_gd_in_every_third_octave_band_for_every_class() {
    // Tolerance: the band-averaged Welch estimate within 25% of Gd. Each band holds 4-90 FFT bins
    // and 31 overlapping segments, so the statistical spread is ~±10%; a wrong amplitude
    // factor (sqrt 2), a wrong waviness or class would be far outside.
    for (seed, class) in RoadClass::ALL.into_iter().enumerate() {
        let (lowest, highest) = worst_band_ratio(class, 100 + seed as u64);
        println!(
            "class {class:?}: Welch / Gd per third-octave band in [{lowest:.3}, {highest:.3}]"
        );
        assert!(
            lowest > 0.75 && highest < 1.25,
            "class {class:?}: band ratios in [{lowest}, {highest}]"
        );
    }
}

#[test]
fn variance_over_a_long_road_is_the_integral_of_gd() {
    let road = profile(RoadClass::C, 7);
    let samples = sample(&road, road.fade_in_length(), 0.1, 40_000);
    let mean = samples.iter().sum::<f64>() / samples.len() as f64;
    let variance =
        samples.iter().map(|h| (h - mean) * (h - mean)).sum::<f64>() / samples.len() as f64;
    let ratio = variance / road.variance();
    println!(
        "class C: RMS {:.2} mm over 4 km, expected {:.2} mm (ratio of variances {ratio:.3})",
        variance.sqrt() * 1e3,
        road.variance().sqrt() * 1e3
    );
    assert!((ratio - 1.0).abs() < 0.15, "variance ratio {ratio}");
}

#[test]
fn same_seed_same_road_bit_for_bit_and_another_seed_another_road() {
    let a = profile(RoadClass::D, 42);
    let b = profile(RoadClass::D, 42);
    let c = profile(RoadClass::D, 43);
    let mut differences = 0;
    for i in 0..2000 {
        let s = 0.37 * i as f64;
        let (pa, pb, pc) = (a.evaluate(s), b.evaluate(s), c.evaluate(s));
        assert_eq!(pa.height.to_bits(), pb.height.to_bits(), "at {s} m");
        assert_eq!(pa.slope.to_bits(), pb.slope.to_bits(), "at {s} m");
        if s > a.fade_in_length() && (pa.height - pc.height).abs() > 1e-4 {
            differences += 1;
        }
    }
    // Beyond the fade-in two independent roads differ by more than 0.1 mm almost everywhere.
    assert!(differences > 1800, "{differences} of ~1950 points differ");
}

#[test]
fn each_class_doubles_the_road_of_the_one_before() {
    // Same seed: same frequencies and phases, amplitudes x2 per class (Gd x4), exactly.
    for pair in RoadClass::ALL.windows(2) {
        let (lower, upper) = (profile(pair[0], 5), profile(pair[1], 5));
        assert_eq!(upper.variance() / lower.variance(), 4.0);
        for i in 0..500 {
            let s = 1.3 * i as f64;
            let (l, u) = (lower.evaluate(s), upper.evaluate(s));
            assert!((u.height - 2.0 * l.height).abs() <= 1e-15 * u.height.abs().max(1e-3));
            assert!((u.slope - 2.0 * l.slope).abs() <= 1e-14 * u.slope.abs().max(1e-3));
        }
    }
}

#[test]
fn slope_is_the_derivative_of_height_also_in_the_fade_in() {
    let road = profile(RoadClass::E, 3);
    let h = 1e-5;
    for i in 0..300 {
        let s = 0.1 + 0.2 * i as f64; // 0.1 .. 60 m, across the 20 m fade-in
        let numerical = (road.evaluate(s + h).height - road.evaluate(s - h).height) / (2.0 * h);
        let exact = road.evaluate(s).slope;
        assert!(
            (numerical - exact).abs() < 1e-6 * (1.0 + exact.abs()),
            "at {s} m: {exact} vs {numerical}"
        );
    }
    assert_eq!(road.evaluate(0.0).height, 0.0);
    assert_eq!(road.evaluate(-5.0).slope, 0.0);
    // Continuous at the fade-in's end.
    let end = road.fade_in_length();
    let (before, after) = (road.evaluate(end - 1e-9), road.evaluate(end + 1e-9));
    assert!((before.height - after.height).abs() < 1e-9);
}

#[test]
fn bad_settings_are_refused() {
    let base = RoadSettings::default();
    for settings in [
        RoadSettings { n_low: 0.0, ..base },
        RoadSettings {
            n_high: 0.01,
            ..base
        },
        RoadSettings {
            harmonics: 0,
            ..base
        },
        RoadSettings {
            fade_in_length: f64::NAN,
            ..base
        },
    ] {
        assert!(RoadProfile::new(settings).is_err(), "{settings:?}");
    }
}

#[test]
fn fft_of_a_cosine_has_its_power_in_one_bin() {
    let n = 64;
    let mut re: Vec<f64> = (0..n)
        .map(|i| (2.0 * PI * 5.0 * i as f64 / n as f64).cos())
        .collect();
    let mut im = vec![0.0; n];
    fft(&mut re, &mut im);
    assert!((re[5] - 32.0).abs() < 1e-9 && (re[59] - 32.0).abs() < 1e-9);
    assert!(re
        .iter()
        .enumerate()
        .all(|(k, v)| k == 5 || k == 59 || v.abs() < 1e-9));
}
