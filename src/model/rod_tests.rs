//! The rods' inertia (`MODEL.md` §9) in the equations of motion: checks
//! against the massless model in the limit, the momentum of all bodies
//! differentiated numerically, the static equilibrium and the linearisation.

use super::inertia::rod_positions;
use super::*;

/// The paper's structure is 5.99 % of the payload; these are of that order.
const ROD1: f64 = 1.0e-3;
const ROD2: f64 = 2.0e-3;

fn massless_isolator() -> Isolator {
    Isolator::new(Parameters::default()).expect("default parameters are valid")
}

fn with_rods(rod1_mass: f64, rod2_mass: f64) -> Isolator {
    Isolator::new(Parameters {
        rod1_mass,
        rod2_mass,
        ..Parameters::default()
    })
    .expect("valid parameters")
}

/// A platform state and a displaced, turned, turning and accelerating base.
fn moving_case(isolator: &Isolator) -> (PlatformState, BaseMotion) {
    let base = BaseMotion {
        pose: [0.2e-3, -0.1e-3, 0.15],
        velocity: [0.02, -0.015, 0.9],
        acceleration: [1.5, -2.0, 12.0],
    };
    let q = [0.4e-3, -10.5e-3, 0.02];
    let q_dot = [0.01, -0.03, 0.4];
    let pose = isolator.absolute_pose(&q, &base.pose);
    let velocity = isolator.absolute_velocity(&q, &q_dot, &base);
    (PlatformState { pose, velocity }, base)
}

fn response_values(r: &Response) -> Vec<f64> {
    let mut values = Vec::new();
    values.extend_from_slice(&r.platform_acceleration);
    values.extend_from_slice(&r.platform_wrench);
    values.extend_from_slice(&r.base_load);
    values.push(r.base_power);
    values.push(r.dissipation_power);
    values
}

#[test]
fn massless_rods_take_the_paper_path_and_light_rods_converge_to_it() {
    let massless = massless_isolator();
    let (platform, base) = moving_case(&massless);
    let reference = massless.respond(&platform, &base).unwrap();
    assert_eq!(reference.rod_kinetic_energy, 0.0);
    assert_eq!(reference.rod_gravitational_energy, 0.0);
    let expected = response_values(&reference);
    let scale: Vec<f64> = expected.iter().map(|v| v.abs().max(1e-3)).collect();
    // The massive path with rods of mass e: the difference from the massless
    // response must be linear in e (first order) and vanish with it.
    let difference = |e: f64| -> Vec<f64> {
        let r = with_rods(e * ROD1, e * ROD2)
            .respond(&platform, &base)
            .unwrap();
        response_values(&r)
            .iter()
            .zip(&expected)
            .zip(&scale)
            .map(|((a, b), s)| (a - b) / s)
            .collect()
    };
    let small = difference(1e-6);
    let double = difference(2e-6);
    let mut largest: f64 = 0.0;
    for (i, (a, b)) in small.iter().zip(&double).enumerate() {
        largest = largest.max(a.abs());
        assert!(
            a.abs() < 1e-5,
            "value {i}: relative difference {a:e} at 1 ug rods"
        );
        // Linear in the mass: doubling it doubles the difference.
        assert!(
            (b - 2.0 * a).abs() <= 1e-3 * b.abs() + 1e-13,
            "value {i}: {a:e} then {b:e}"
        );
    }
    assert!(
        largest > 1e-9,
        "the rods must change something ({largest:e})"
    );
}

/// Platform and base trajectories through the moving case with the response's
/// accelerations, and the rods' positions along them: the momentum of every
/// body differentiated numerically in time.
#[test]
fn base_load_is_the_momentum_rate_and_weight_of_platform_and_rods() {
    let model = with_rods(ROD1, ROD2);
    let (platform, base) = moving_case(&model);
    let response = model.respond(&platform, &base).unwrap();
    let parameters = &model.parameters;
    let gravity = parameters.gravity;
    let h = 1e-4;
    let quadratic = |p: &[f64; 3], v: &[f64; 3], a: &[f64; 3], t: f64| -> [f64; 3] {
        std::array::from_fn(|i| p[i] + v[i] * t + 0.5 * a[i] * t * t)
    };
    let samples: Vec<Vec<([f64; 2], f64)>> = (-2..=2)
        .map(|k| {
            let t = k as f64 * h;
            let platform_pose = quadratic(
                &platform.pose,
                &platform.velocity,
                &response.platform_acceleration,
                t,
            );
            let base_pose = quadratic(&base.pose, &base.velocity, &base.acceleration, t);
            let q = model.relative_pose(&platform_pose, &base_pose);
            rod_positions(&model.mechanism, q, base_pose).unwrap()
        })
        .collect();
    let second =
        |f: [f64; 5]| (-f[0] + 16.0 * f[1] - 30.0 * f[2] + 16.0 * f[3] - f[4]) / (12.0 * h * h);
    let (mut force, mut torque) = ([0.0; 2], 0.0);
    for rod in 0..8 {
        let (mass, length) = if rod % 2 == 0 {
            (ROD1, parameters.rod1_length)
        } else {
            (ROD2, parameters.rod2_length)
        };
        let x: [f64; 5] = std::array::from_fn(|k| samples[k][rod].0[0]);
        let y: [f64; 5] = std::array::from_fn(|k| samples[k][rod].0[1]);
        let angle: [f64; 5] = std::array::from_fn(|k| samples[k][rod].1);
        let load = [mass * second(x), mass * (second(y) + gravity)];
        let arm = [x[2] - base.pose[0], y[2] - base.pose[1]];
        force[0] += load[0];
        force[1] += load[1];
        torque +=
            arm[0] * load[1] - arm[1] * load[0] + mass * length * length / 12.0 * second(angle);
    }
    // The platform, with its own (exact) accelerations.
    let a = &response.platform_acceleration;
    let platform_load = [parameters.mass * a[0], parameters.mass * (a[1] + gravity)];
    let arm = [
        platform.pose[0] - base.pose[0],
        model.mechanism.height + platform.pose[1] - base.pose[1],
    ];
    force[0] += platform_load[0];
    force[1] += platform_load[1];
    torque += arm[0] * platform_load[1] - arm[1] * platform_load[0] + parameters.inertia * a[2];
    let scale = parameters.mass * gravity;
    for i in 0..2 {
        assert!(
            (response.base_load[i] + force[i]).abs() < 1e-7 * scale,
            "force {i}: base load {:e}, momentum rate and weight {:e}",
            response.base_load[i],
            force[i]
        );
    }
    assert!(
        (response.base_load[2] + torque).abs() < 1e-7 * scale * model.mechanism.height,
        "torque: {:e} vs {:e}",
        response.base_load[2],
        torque
    );
    // Not vacuous: the rods carry a visible part of the load.
    let massless = massless_isolator().respond(&platform, &base).unwrap();
    assert!((response.base_load[1] - massless.base_load[1]).abs() > 1e-3 * scale);
}

#[test]
fn equilibrium_with_rods_is_at_rest_and_lower_than_without() {
    let model = with_rods(ROD1, ROD2);
    let massless = massless_isolator().static_equilibrium(0.0).unwrap();
    for base_pitch in [0.0, 0.05] {
        let equilibrium = model.static_equilibrium(base_pitch).unwrap();
        assert!(
            equilibrium.stable && equilibrium.iterations < 20,
            "{equilibrium:?}"
        );
        let base = BaseMotion {
            pose: [0.0, 0.0, base_pitch],
            ..BaseMotion::default()
        };
        let platform = PlatformState {
            pose: model.absolute_pose(&equilibrium.relative_pose, &base.pose),
            velocity: [0.0; 3],
        };
        let response = model.respond(&platform, &base).unwrap();
        for (axis, value) in response.platform_acceleration.iter().enumerate() {
            assert!(
                value.abs() < 1e-9 * 9.81,
                "pitch {base_pitch}: axis {axis} accelerates {value:e}"
            );
        }
        if base_pitch == 0.0 {
            // The rods' weight compresses the legs further along the QZS curve.
            assert!(equilibrium.relative_pose[1] < massless.relative_pose[1] - 1e-5);
            assert!(equilibrium.relative_pose[0].abs() < 1e-15);
        }
    }
}

/// Frequencies of the linearised response: `q̈ = A q` about equilibrium
/// (base at rest, level, so `q̈` is the platform's acceleration), `A` by
/// central differences of [`Isolator::respond`]; `-A` has eigenvalues `ω²`.
#[test]
fn natural_frequencies_with_rods_match_the_linearised_response() {
    for (rod1, rod2) in [(ROD1, ROD2), (5e-3, 5e-3)] {
        let model = with_rods(rod1, rod2);
        let q = model.static_equilibrium(0.0).unwrap().relative_pose;
        let base = BaseMotion::default();
        let acceleration = |q: Pose| {
            let platform = PlatformState {
                pose: model.absolute_pose(&q, &base.pose),
                velocity: [0.0; 3],
            };
            model
                .respond(&platform, &base)
                .unwrap()
                .platform_acceleration
        };
        let step = [1e-7, 1e-7, 1e-5];
        let mut matrix = nalgebra::Matrix3::zeros();
        for b in 0..3 {
            let (mut plus, mut minus) = (q, q);
            plus[b] += step[b];
            minus[b] -= step[b];
            let (ap, am) = (acceleration(plus), acceleration(minus));
            for a in 0..3 {
                matrix[(a, b)] = -(ap[a] - am[a]) / (2.0 * step[b]);
            }
        }
        let mut linearised: Vec<f64> = matrix
            .complex_eigenvalues()
            .iter()
            .map(|l| l.re.max(0.0).sqrt() / std::f64::consts::TAU)
            .collect();
        linearised.sort_by(f64::total_cmp);
        let frequencies = model.natural_frequencies(q).unwrap();
        for (f, g) in frequencies.iter().zip(&linearised) {
            assert!(
                (f - g).abs() < 1e-6 * f,
                "{frequencies:?} vs {linearised:?}"
            );
        }
        let massless = massless_isolator();
        let massless_frequencies = massless
            .natural_frequencies(massless.static_equilibrium(0.0).unwrap().relative_pose)
            .unwrap();
        assert!(frequencies != massless_frequencies);
    }
}

#[test]
fn negative_rod_masses_are_refused_by_name() {
    for (rod1_mass, rod2_mass, name) in [(-1e-3, 0.0, "rodMass1"), (0.0, f64::NAN, "rodMass2")] {
        let error = Isolator::new(Parameters {
            rod1_mass,
            rod2_mass,
            ..Parameters::default()
        })
        .unwrap_err();
        assert_eq!(error.parameter, name);
    }
}
