use super::*;
use crate::road::{RoadClass, RoadSettings};
use coupled_isolator::solver::{DormandPrince45, Integrator};
use nalgebra::{DMatrix, DVector, SMatrix, SymmetricEigen};
use std::f64::consts::PI;

/// The isolator's default payload weight (1.086 kg) as a load on the base.
fn payload_load() -> MountLoad {
    MountLoad {
        fx: 0.0,
        fy: -1.086 * 9.81,
        torque: 0.0,
    }
}

fn car() -> HalfCar {
    HalfCar::new(HalfCarParameters::default()).expect("valid defaults")
}

fn flat() -> [RoadUnderWheel; 2] {
    [RoadUnderWheel::default(); 2]
}

#[test]
fn static_equilibrium_is_the_hand_calculation() {
    let car = car();
    let p = *car.parameters();
    let (a, b, l) = (p.cg_to_front_axle, p.cg_to_rear_axle, p.wheelbase());
    // A heavy payload with a sideways pull and a torque, so every term of the load counts.
    let load = MountLoad {
        fx: 120.0,
        fy: -800.0,
        torque: 45.0,
    };
    let equilibrium = car.static_equilibrium(&load);
    // Moments about the rear axle: front suspension force times L balances the body weight at b,
    // the mount force at (b + x_m, h_m) and the torque.
    let front = (b * p.body_mass * p.gravity - (b + p.mount_longitudinal) * load.fy
        + p.mount_height * load.fx
        - load.torque)
        / l;
    let rear = p.body_mass * p.gravity - load.fy - front;
    // Tyres carry the suspension force plus the axle's weight; the suspension spring compresses by
    // its force over its rate above the axle.
    let z_f = -(front + p.front_unsprung_mass * p.gravity) / p.front_tyre_stiffness;
    let z_r = -(rear + p.rear_unsprung_mass * p.gravity) / p.rear_tyre_stiffness;
    let body_front = z_f - front / p.front_suspension_stiffness;
    let body_rear = z_r - rear / p.rear_suspension_stiffness;
    let expected = [
        (b * body_front + a * body_rear) / l,
        (body_front - body_rear) / l,
        z_f,
        z_r,
    ];
    println!(
        "static sag under 800 N: z {:.4} m, pitch {:.5} rad, axles {:.5} {:.5} m",
        expected[0], expected[1], z_f, z_r
    );
    for i in 0..DOF_COUNT {
        assert!(
            (equilibrium[i] - expected[i]).abs() < 1e-12,
            "dof {i}: {} vs {}",
            equilibrium[i],
            expected[i]
        );
        assert_eq!(equilibrium[DOF_COUNT + i], 0.0);
    }
    // At rest there: no acceleration.
    let derivative = car.derivatives(&equilibrium, &flat(), &load);
    assert!(
        derivative.iter().all(|value| value.abs() < 1e-9),
        "{derivative:?}"
    );
    // From the springs' free lengths the body sags by about g / (2 pi f)^2, 17 cm for the 1.2 Hz
    // bounce mode (the base motion is measured from this equilibrium, not from free length).
    let sag = -car.static_equilibrium(&payload_load())[BODY_HEAVE];
    assert!(sag > 0.15 && sag < 0.22, "sag {sag}");
}

/// `M^-1 K` from the model's right-hand side: the change of the accelerations per unit
/// displacement (exact for a linear model up to rounding).
fn stiffness_over_mass_from_rhs(car: &HalfCar) -> [[f64; DOF_COUNT]; DOF_COUNT] {
    let load = MountLoad::default();
    let rest = car.static_equilibrium(&load);
    let base = car.derivatives(&rest, &flat(), &load);
    let mut result = [[0.0; DOF_COUNT]; DOF_COUNT];
    for j in 0..DOF_COUNT {
        let mut moved = rest;
        moved[j] += 1e-3;
        let derivative = car.derivatives(&moved, &flat(), &load);
        for i in 0..DOF_COUNT {
            result[i][j] = -(derivative[DOF_COUNT + i] - base[DOF_COUNT + i]) / 1e-3;
        }
    }
    result
}

/// Undamped natural frequencies in Hz from `M` and `K`, ascending, and the mass-normalised mode
/// shapes (columns).
fn natural_frequencies(car: &HalfCar) -> (Vec<f64>, SMatrix<f64, 4, 4>) {
    let m = SMatrix::<f64, 4, 4>::from_fn(|i, j| car.mass_matrix()[i][j]);
    let k = SMatrix::<f64, 4, 4>::from_fn(|i, j| car.stiffness_matrix()[i][j]);
    let inverse_root = SMatrix::<f64, 4, 4>::from_diagonal(&m.diagonal().map(|v| 1.0 / v.sqrt()));
    let eigen = SymmetricEigen::new(inverse_root * k * inverse_root);
    let mut pairs: Vec<(f64, nalgebra::SVector<f64, 4>)> = eigen
        .eigenvalues
        .iter()
        .zip(eigen.eigenvectors.column_iter())
        .map(|(value, vector)| (value.sqrt() / (2.0 * PI), inverse_root * vector))
        .collect();
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
    let shapes = SMatrix::<f64, 4, 4>::from_columns(&pairs.iter().map(|p| p.1).collect::<Vec<_>>());
    (pairs.iter().map(|p| p.0).collect(), shapes)
}

#[test]
fn natural_frequencies_are_a_road_vehicles() {
    let car = car();
    // The right-hand side and the matrices describe the same system.
    let from_rhs = stiffness_over_mass_from_rhs(&car);
    let (m, k) = (car.mass_matrix(), car.stiffness_matrix());
    for i in 0..DOF_COUNT {
        for j in 0..DOF_COUNT {
            let expected = k[i][j] / m[i][i];
            assert!(
                (from_rhs[i][j] - expected).abs() < 1e-6 * expected.abs().max(1.0),
                "({i},{j}): {} vs {expected}",
                from_rhs[i][j]
            );
            assert_eq!(k[i][j], k[j][i]);
        }
    }
    let (frequencies, shapes) = natural_frequencies(&car);
    println!("undamped natural frequencies (Hz): {frequencies:.3?}");
    // Two body modes (bounce, pitch) at 1-1.5 Hz, two wheel-hop modes at 10-15 Hz.
    assert!(
        frequencies[0] > 1.0 && frequencies[1] < 1.5,
        "{frequencies:?}"
    );
    assert!(
        frequencies[2] > 10.0 && frequencies[3] < 15.0,
        "{frequencies:?}"
    );
    // The body modes move the body most (heave and pitch × a typical 1.5 m lever).
    for mode in 0..2 {
        let body = shapes[(0, mode)].abs() + 1.5 * shapes[(1, mode)].abs();
        let wheels = shapes[(2, mode)].abs() + shapes[(3, mode)].abs();
        assert!(
            body > 3.0 * wheels,
            "mode {mode}: {:?}",
            shapes.column(mode)
        );
    }
}

#[test]
fn free_vibration_in_a_mode_has_the_eigenfrequency() {
    // Without damping, a state started in one mode shape oscillates at that mode's frequency:
    // the integrated model's period against the eigenvalue, for the lowest and highest mode.
    let car = HalfCar::new(HalfCarParameters::default().undamped()).expect("valid");
    let (frequencies, shapes) = natural_frequencies(&car);
    let rest = car.static_equilibrium(&MountLoad::default());
    let flat_road = FlatRoad;
    let system = HalfCarSystem {
        car: &car,
        road: &flat_road,
        load: MountLoad::default(),
    };
    for mode in [0, 3] {
        let shape = shapes.column(mode);
        let scale = 1e-3 / shape.amax();
        let mut state = rest;
        for i in 0..DOF_COUNT {
            state[i] += scale * shape[i];
        }
        let period = 1.0 / frequencies[mode];
        let dt = period / 200.0;
        let mut integrator = DormandPrince45::new(1e-10, [1e-12; STATE_COUNT], dt);
        // Count upward zero crossings of the largest component over 10 periods.
        let component = shape.iamax();
        let mut crossings = Vec::new();
        let mut previous = state[component] - rest[component];
        let mut t = 0.0;
        for _ in 0..2000 {
            integrator
                .advance(&system, t, &mut state, t + dt)
                .expect("advance");
            t += dt;
            let now = state[component] - rest[component];
            if previous < 0.0 && now >= 0.0 {
                crossings.push(t - dt * now / (now - previous));
            }
            previous = now;
        }
        let measured =
            (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        println!(
            "mode {mode}: eigenvalue {:.4} Hz, simulated {:.4} Hz",
            frequencies[mode],
            1.0 / measured
        );
        assert!(
            (measured / period - 1.0).abs() < 1e-4,
            "mode {mode}: {measured} vs {period}"
        );
    }
}

/// A flat road at height 0.
struct FlatRoad;

impl WheelInputs for FlatRoad {
    fn wheels(&self, _time: f64) -> [RoadUnderWheel; 2] {
        flat()
    }
}

/// The half-car with three extra states integrating the road's work, the mount load's work and
/// the dissipated energy.
struct WithWork<'a, R: WheelInputs>(HalfCarSystem<'a, R>);

impl<R: WheelInputs> OdeSystem<11> for WithWork<'_, R> {
    type Error = Infallible;

    fn derivatives(&self, t: f64, y: &[f64; 11], dydt: &mut [f64; 11]) -> Result<(), Infallible> {
        let state: State = y[..STATE_COUNT].try_into().expect("8 states");
        let road = self.0.road.wheels(t);
        let derivative = self.0.car.derivatives(&state, &road, &self.0.load);
        let powers = self.0.car.powers(&state, &road, &self.0.load);
        dydt[..STATE_COUNT].copy_from_slice(&derivative);
        dydt[8] = powers.road;
        dydt[9] = powers.mount;
        dydt[10] = powers.dissipated;
        Ok(())
    }
}

/// Energy change minus work in, plus dissipated, over 2 s on a class D road at 20 m/s with a
/// constant load, relative to the largest energy swing.
fn energy_balance_error(parameters: HalfCarParameters) -> (f64, f64, f64) {
    let car = HalfCar::new(parameters).expect("valid");
    let profile = RoadProfile::new(RoadSettings {
        class: RoadClass::D,
        seed: 11,
        harmonics: 100,
        fade_in_length: 5.0,
        ..RoadSettings::default()
    })
    .expect("valid");
    let road = DrivenRoad {
        profile: &profile,
        speed: 20.0,
        wheelbase: parameters.wheelbase(),
    };
    let load = MountLoad {
        fx: 15.0,
        fy: -40.0,
        torque: 3.0,
    };
    let system = WithWork(HalfCarSystem {
        car: &car,
        road: &road,
        load,
    });
    let mut y = [0.0; 11];
    y[..STATE_COUNT].copy_from_slice(&car.static_equilibrium(&MountLoad::default()));
    let total = |y: &[f64; 11], t: f64| {
        let state: State = y[..STATE_COUNT].try_into().expect("8 states");
        let energy = car.energy(&state, &road.wheels(t));
        energy.kinetic + energy.potential
    };
    let initial = total(&y, 0.0);
    let mut integrator = DormandPrince45::new(1e-11, [1e-13; 11], 2e-3);
    let (mut worst, mut swing) = (0.0_f64, 0.0_f64);
    for step in 0..200 {
        let t = step as f64 * 0.01;
        integrator
            .advance(&system, t, &mut y, t + 0.01)
            .expect("advance");
        let change = total(&y, t + 0.01) - initial;
        worst = worst.max((change - y[8] - y[9] + y[10]).abs());
        swing = swing.max(change.abs()).max(y[8].abs());
    }
    (worst / swing, swing, y[10])
}

#[test]
fn energy_balance_holds_with_damping_off_and_on() {
    let (undamped_error, undamped_swing, undamped_dissipated) =
        energy_balance_error(HalfCarParameters::default().undamped());
    let (damped_error, damped_swing, damped_dissipated) =
        energy_balance_error(HalfCarParameters::default());
    println!(
        "energy balance: undamped {undamped_error:.1e} of a {undamped_swing:.1} J swing, \
         damped {damped_error:.1e} of {damped_swing:.1} J ({damped_dissipated:.1} J dissipated)"
    );
    assert_eq!(undamped_dissipated, 0.0);
    assert!(damped_dissipated > 1.0, "{damped_dissipated}");
    assert!(undamped_error < 1e-7, "{undamped_error}");
    assert!(damped_error < 1e-7, "{damped_error}");
}

/// A step of `height` under the front tyre at time 0 and, once `rear_on` is set, under the rear
/// one too.
struct Step {
    height: f64,
    rear_on: bool,
}

impl WheelInputs for Step {
    fn wheels(&self, _time: f64) -> [RoadUnderWheel; 2] {
        let under = |on: bool| RoadUnderWheel {
            height: if on { self.height } else { 0.0 },
            velocity: 0.0,
        };
        [under(true), under(self.rear_on)]
    }
}

/// The linear model's state matrix `A` and input matrix `B` (inputs: front and rear road
/// heights), written from `M`, `C`, `K` and the tyre rates, with gravity and load as a constant
/// `g`: `ẋ = A x + B u + g`.
fn state_space(car: &HalfCar) -> (DMatrix<f64>, DMatrix<f64>, DVector<f64>) {
    let p = car.parameters();
    let (m, c, k) = (
        car.mass_matrix(),
        car.damping_matrix(),
        car.stiffness_matrix(),
    );
    let mut a = DMatrix::zeros(8, 8);
    let mut b = DMatrix::zeros(8, 2);
    let mut g = DVector::zeros(8);
    for i in 0..4 {
        a[(i, 4 + i)] = 1.0;
        for j in 0..4 {
            a[(4 + i, j)] = -k[i][j] / m[i][i];
            a[(4 + i, 4 + j)] = -c[i][j] / m[i][i];
        }
    }
    // Gravity accelerates the three heaves, not the pitch.
    for i in [BODY_HEAVE, FRONT_AXLE, REAR_AXLE] {
        g[DOF_COUNT + i] = -p.gravity;
    }
    b[(6, 0)] = p.front_tyre_stiffness / p.front_unsprung_mass;
    b[(7, 1)] = p.rear_tyre_stiffness / p.rear_unsprung_mass;
    (a, b, g)
}

#[test]
fn a_step_under_the_wheels_matches_the_matrix_exponential() {
    // 5 cm step met at 12 m/s: the rear wheel reaches it 3 m / 12 m/s = 0.25 s after the front.
    let car = car();
    let p = *car.parameters();
    let delay = p.wheelbase() / 12.0;
    let height = 0.05;
    let (a, b, g) = state_space(&car);
    let rest = car.static_equilibrium(&MountLoad::default());
    // x(t) = x_ss + exp(A t) (x0 - x_ss) for a constant input, x_ss = -A^-1 (B u + g).
    let a_inverse = a.clone().try_inverse().expect("A is regular");
    let steady = |u: [f64; 2]| -&a_inverse * (&b * DVector::from_row_slice(&u) + &g);
    let reference = |t: f64| -> DVector<f64> {
        let x0 = DVector::from_row_slice(&rest);
        let front_only = steady([height, 0.0]);
        let at = |t: f64, x0: &DVector<f64>, steady: &DVector<f64>| {
            steady + (&a * t).exp() * (x0 - steady)
        };
        if t <= delay {
            at(t, &x0, &front_only)
        } else {
            let both = steady([height, height]);
            at(t - delay, &at(delay, &x0, &front_only), &both)
        }
    };
    let mut state = rest;
    let mut integrator = DormandPrince45::new(1e-10, [1e-12; STATE_COUNT], 1e-3);
    let mut worst = 0.0_f64;
    let mut peak_heave = 0.0_f64;
    let front = Step {
        height,
        rear_on: false,
    };
    let both = Step {
        height,
        rear_on: true,
    };
    let output_step = 0.01;
    for step in 0..200 {
        let (t0, t1) = (step as f64 * output_step, (step + 1) as f64 * output_step);
        // The rear step is a discontinuity: the integration restarts exactly there.
        if t0 < delay && t1 > delay {
            let system = HalfCarSystem {
                car: &car,
                road: &front,
                load: MountLoad::default(),
            };
            integrator
                .advance(&system, t0, &mut state, delay)
                .expect("advance");
            let system = HalfCarSystem {
                car: &car,
                road: &both,
                load: MountLoad::default(),
            };
            integrator.reset_step_size();
            integrator
                .advance(&system, delay, &mut state, t1)
                .expect("advance");
        } else {
            let road = if t1 <= delay { &front } else { &both };
            let system = HalfCarSystem {
                car: &car,
                road,
                load: MountLoad::default(),
            };
            integrator
                .advance(&system, t0, &mut state, t1)
                .expect("advance");
        }
        let expected = reference(t1);
        for i in 0..DOF_COUNT {
            worst = worst.max((state[i] - expected[i]).abs());
        }
        peak_heave = peak_heave.max(state[BODY_HEAVE] - rest[BODY_HEAVE]);
    }
    println!(
        "step 5 cm: body heave peak {:.2} cm, largest position error {worst:.1e} m",
        peak_heave * 100.0
    );
    // Overshoot of a 30%-damped body mode: the peak lies above the 5 cm it settles to.
    assert!(peak_heave > 0.05 && peak_heave < 0.075, "{peak_heave}");
    assert!(worst < 1e-8, "largest error {worst} m");
}

#[test]
fn mount_motion_follows_the_body_in_the_isolators_axes() {
    let car = car();
    let p = *car.parameters();
    let reference = car.static_equilibrium(&payload_load());
    let mut state = reference;
    // Nose up by 0.01 rad and 2 cm up, with rates.
    state[BODY_PITCH] += 0.01;
    state[BODY_HEAVE] += 0.02;
    state[DOF_COUNT + BODY_PITCH] = 0.3;
    state[DOF_COUNT + BODY_HEAVE] = -0.1;
    let motion = car.mount_motion(&state, &reference);
    // The mount 1 m behind the CG goes down when the nose goes up, and forward when it is below
    // the CG (-0.15 m) and the body pitches counter-clockwise.
    assert!((motion.y - (0.02 - 1.0 * 0.01)).abs() < 1e-15);
    assert!((motion.x - 0.15 * 0.01).abs() < 1e-15);
    assert_eq!(motion.theta, state[BODY_PITCH] - reference[BODY_PITCH]);
    assert!((motion.vy - (-0.1 - 1.0 * 0.3)).abs() < 1e-15);
    assert!((motion.vx - 0.15 * 0.3).abs() < 1e-15);
    assert_eq!(motion.omega, 0.3);
    assert_eq!(
        car.mount_motion(&reference, &reference),
        BaseMotion::default()
    );
    // Acceleration: same lever arms on the derivative.
    let derivative = car.derivatives(&state, &flat(), &payload_load());
    let acceleration = car.mount_acceleration(&derivative);
    assert_eq!(acceleration.alpha, derivative[DOF_COUNT + BODY_PITCH]);
    assert!(
        (acceleration.ay
            - (derivative[DOF_COUNT + BODY_HEAVE] + p.mount_longitudinal * acceleration.alpha))
            .abs()
            < 1e-12
    );
    // A vertical pull at the mount behind the CG pitches the nose up (counter-clockwise).
    let pulled = car.derivatives(
        &reference,
        &flat(),
        &MountLoad {
            fy: payload_load().fy - 100.0,
            ..payload_load()
        },
    );
    assert!(pulled[DOF_COUNT + BODY_PITCH] > 0.0 && pulled[DOF_COUNT + BODY_HEAVE] < 0.0);
}

#[test]
fn the_rear_wheel_sees_the_front_road_a_wheelbase_later() {
    let profile = RoadProfile::new(RoadSettings::default()).expect("valid");
    let road = DrivenRoad {
        profile: &profile,
        speed: 25.0,
        wheelbase: 3.0,
    };
    for i in 0..100 {
        let t = 0.2 + 0.0137 * i as f64;
        let [front_then, _] = road.wheels(t);
        let [_, rear_later] = road.wheels(t + 3.0 / 25.0);
        assert!((front_then.height - rear_later.height).abs() < 1e-12);
        assert!((front_then.velocity - rear_later.velocity).abs() < 1e-10);
        let point = profile.evaluate(25.0 * t);
        assert_eq!(front_then.velocity, 25.0 * point.slope);
    }
    // Before it reaches the road's start the rear wheel is on flat ground.
    assert_eq!(road.wheels(0.05)[1], RoadUnderWheel::default());
}

#[test]
fn bad_parameters_are_refused() {
    let base = HalfCarParameters::default();
    for parameters in [
        HalfCarParameters {
            body_mass: 0.0,
            ..base
        },
        HalfCarParameters {
            pitch_inertia: f64::NAN,
            ..base
        },
        HalfCarParameters {
            front_tyre_stiffness: -1.0,
            ..base
        },
        HalfCarParameters {
            rear_suspension_damping: -1.0,
            ..base
        },
        HalfCarParameters {
            mount_height: f64::INFINITY,
            ..base
        },
    ] {
        assert!(HalfCar::new(parameters).is_err(), "{parameters:?}");
    }
}
