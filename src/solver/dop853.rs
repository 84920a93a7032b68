//! Hairer's DOP853: an explicit Runge-Kutta method of order 8 with error
//! estimates of orders 5 and 3 and a continuous extension of order 7
//! (Hairer, Nørsett & Wanner, Solving ODE I, 2nd ed., II.5 and II.6;
//! coefficients of Hairer's `dop853.f`, as published, also in SciPy).
//!
//! Twelve stages per trial step, the derivative at an accepted step's end
//! (the next step's first stage) one evaluation more, and three more for the
//! continuous extension when a step's interior is read. At tight tolerances
//! it takes far fewer, longer steps than DOPRI5: with
//! [`super::EmbeddedRungeKutta::advance_interpolating`] it is the cheapest
//! way through a smooth excitation.

// The coefficients are written with the digits Hairer published.
#![allow(clippy::excessive_precision)]

use super::dopri::{hermite_terms, DenseStep, EmbeddedRungeKutta, Method, Tolerances};
use super::OdeSystem;

/// Hairer's DOP853 (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dop853;

/// Adaptive DOP853 integrator.
pub type DormandPrince853<const N: usize> = EmbeddedRungeKutta<Dop853, N>;

/// Nodes `c_s` of the stages (0-based: stage 0 is at the step's start).
const C: [f64; 16] = [
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
];

/// Rows of the Runge-Kutta matrix, nonzero entries `(j, a_sj)`; row 12 holds
/// the weights of the eighth-order solution, rows 13-15 the extra stages of
/// the continuous extension.
const A1: [(usize, f64); 1] = [(0, 5.26001519587677318785587544488e-2)];
const A2: [(usize, f64); 2] = [
    (0, 1.97250569845378994544595329183e-2),
    (1, 5.91751709536136983633785987549e-2),
];
const A3: [(usize, f64); 2] = [
    (0, 2.95875854768068491816892993775e-2),
    (2, 8.87627564304205475450678981324e-2),
];
const A4: [(usize, f64); 3] = [
    (0, 2.41365134159266685502369798665e-1),
    (2, -8.84549479328286085344864962717e-1),
    (3, 9.24834003261792003115737966543e-1),
];
const A5: [(usize, f64); 3] = [
    (0, 3.7037037037037037037037037037e-2),
    (3, 1.70828608729473871279604482173e-1),
    (4, 1.25467687566822425016691814123e-1),
];
const A6: [(usize, f64); 4] = [
    (0, 3.7109375e-2),
    (3, 1.70252211019544039314978060272e-1),
    (4, 6.02165389804559606850219397283e-2),
    (5, -1.7578125e-2),
];
const A7: [(usize, f64); 5] = [
    (0, 3.70920001185047927108779319836e-2),
    (3, 1.70383925712239993810214054705e-1),
    (4, 1.07262030446373284651809199168e-1),
    (5, -1.53194377486244017527936158236e-2),
    (6, 8.27378916381402288758473766002e-3),
];
const A8: [(usize, f64); 6] = [
    (0, 6.24110958716075717114429577812e-1),
    (3, -3.36089262944694129406857109825),
    (4, -8.68219346841726006818189891453e-1),
    (5, 2.75920996994467083049415600797e1),
    (6, 2.01540675504778934086186788979e1),
    (7, -4.34898841810699588477366255144e1),
];
const A9: [(usize, f64); 7] = [
    (0, 4.77662536438264365890433908527e-1),
    (3, -2.48811461997166764192642586468),
    (4, -5.90290826836842996371446475743e-1),
    (5, 2.12300514481811942347288949897e1),
    (6, 1.52792336328824235832596922938e1),
    (7, -3.32882109689848629194453265587e1),
    (8, -2.03312017085086261358222928593e-2),
];
const A10: [(usize, f64); 8] = [
    (0, -9.3714243008598732571704021658e-1),
    (3, 5.18637242884406370830023853209),
    (4, 1.09143734899672957818500254654),
    (5, -8.14978701074692612513997267357),
    (6, -1.85200656599969598641566180701e1),
    (7, 2.27394870993505042818970056734e1),
    (8, 2.49360555267965238987089396762),
    (9, -3.0467644718982195003823669022),
];
const A11: [(usize, f64); 9] = [
    (0, 2.27331014751653820792359768449),
    (3, -1.05344954667372501984066689879e1),
    (4, -2.00087205822486249909675718444),
    (5, -1.79589318631187989172765950534e1),
    (6, 2.79488845294199600508499808837e1),
    (7, -2.85899827713502369474065508674),
    (8, -8.87285693353062954433549289258),
    (9, 1.23605671757943030647266201528e1),
    (10, 6.43392746015763530355970484046e-1),
];
const A12: [(usize, f64); 8] = [
    (0, 5.42937341165687622380535766363e-2),
    (5, 4.45031289275240888144113950566),
    (6, 1.89151789931450038304281599044),
    (7, -5.8012039600105847814672114227),
    (8, 3.1116436695781989440891606237e-1),
    (9, -1.52160949662516078556178806805e-1),
    (10, 2.01365400804030348374776537501e-1),
    (11, 4.47106157277725905176885569043e-2),
];
const A13: [(usize, f64); 8] = [
    (0, 5.61675022830479523392909219681e-2),
    (6, 2.53500210216624811088794765333e-1),
    (7, -2.46239037470802489917441475441e-1),
    (8, -1.24191423263816360469010140626e-1),
    (9, 1.5329179827876569731206322685e-1),
    (10, 8.20105229563468988491666602057e-3),
    (11, 7.56789766054569976138603589584e-3),
    (12, -8.298e-3),
];
const A14: [(usize, f64); 8] = [
    (0, 3.18346481635021405060768473261e-2),
    (5, 2.83009096723667755288322961402e-2),
    (6, 5.35419883074385676223797384372e-2),
    (7, -5.49237485713909884646569340306e-2),
    (10, -1.08347328697249322858509316994e-4),
    (11, 3.82571090835658412954920192323e-4),
    (12, -3.40465008687404560802977114492e-4),
    (13, 1.41312443674632500278074618366e-1),
];
const A15: [(usize, f64); 8] = [
    (0, -4.28896301583791923408573538692e-1),
    (5, -4.69762141536116384314449447206),
    (6, 7.68342119606259904184240953878),
    (7, 4.06898981839711007970213554331),
    (8, 3.56727187455281109270669543021e-1),
    (12, -1.39902416515901462129418009734e-3),
    (13, 2.9475147891527723389556272149),
    (14, -9.15095847217987001081870187138),
];

/// Error estimate of order 5: weights `(j, e_j)` of the stages.
const E5: [(usize, f64); 8] = [
    (0, 0.1312004499419488073250102996e-1),
    (5, -0.1225156446376204440720569753e+1),
    (6, -0.4957589496572501915214079952),
    (7, 0.1664377182454986536961530415e+1),
    (8, -0.3503288487499736816886487290),
    (9, 0.3341791187130174790297318841),
    (10, 0.8192320648511571246570742613e-1),
    (11, -0.2235530786388629525884427845e-1),
];

/// Hairer's `bhh`: the third-order weights differ from the solution's
/// (`A12`) at these stages by these amounts (`err3 = sum (b_j - bhh_j) k_j`).
const BHH: [(usize, f64); 3] = [
    (0, 0.244094488188976377952755905512),
    (8, 0.733846688281611857341361741547),
    (11, 0.220588235294117647058823529412e-1),
];

/// Coefficients of `F_3 .. F_6` of the continuous extension: `F_(3+r) = h sum_j d_rj k_j`.
const D0: [(usize, f64); 12] = [
    (0, -0.84289382761090128651353491142e+1),
    (5, 0.56671495351937776962531783590),
    (6, -0.30689499459498916912797304727e+1),
    (7, 0.23846676565120698287728149680e+1),
    (8, 0.21170345824450282767155149946e+1),
    (9, -0.87139158377797299206789907490),
    (10, 0.22404374302607882758541771650e+1),
    (11, 0.63157877876946881815570249290),
    (12, -0.88990336451333310820698117400e-1),
    (13, 0.18148505520854727256656404962e+2),
    (14, -0.91946323924783554000451984436e+1),
    (15, -0.44360363875948939664310572000e+1),
];
const D1: [(usize, f64); 12] = [
    (0, 0.10427508642579134603413151009e+2),
    (5, 0.24228349177525818288430175319e+3),
    (6, 0.16520045171727028198505394887e+3),
    (7, -0.37454675472269020279518312152e+3),
    (8, -0.22113666853125306036270938578e+2),
    (9, 0.77334326684722638389603898808e+1),
    (10, -0.30674084731089398182061213626e+2),
    (11, -0.93321305264302278729567221706e+1),
    (12, 0.15697238121770843886131091075e+2),
    (13, -0.31139403219565177677282850411e+2),
    (14, -0.93529243588444783865713862664e+1),
    (15, 0.35816841486394083752465898540e+2),
];
const D2: [(usize, f64); 12] = [
    (0, 0.19985053242002433820987653617e+2),
    (5, -0.38703730874935176555105901742e+3),
    (6, -0.18917813819516756882830838328e+3),
    (7, 0.52780815920542364900561016686e+3),
    (8, -0.11573902539959630126141871134e+2),
    (9, 0.68812326946963000169666922661e+1),
    (10, -0.10006050966910838403183860980e+1),
    (11, 0.77771377980534432092869265740),
    (12, -0.27782057523535084065932004339e+1),
    (13, -0.60196695231264120758267380846e+2),
    (14, 0.84320405506677161018159903784e+2),
    (15, 0.11992291136182789328035130030e+2),
];
const D3: [(usize, f64); 12] = [
    (0, -0.25693933462703749003312586129e+2),
    (5, -0.15418974869023643374053993627e+3),
    (6, -0.23152937917604549567536039109e+3),
    (7, 0.35763911791061412378285349910e+3),
    (8, 0.93405324183624310003907691704e+2),
    (9, -0.37458323136451633156875139351e+2),
    (10, 0.10409964950896230045147246184e+3),
    (11, 0.29840293426660503123344363579e+2),
    (12, -0.43533456590011143754432175058e+2),
    (13, 0.96324553959188282948394950600e+2),
    (14, -0.39177261675615439165231486172e+2),
    (15, -0.14972683625798562581422125276e+3),
];

/// `sum_j a_j k_j` over the nonzero entries of one row.
#[inline(always)]
fn weighted<const N: usize>(k: &[[f64; N]; 16], row: &[(usize, f64)]) -> [f64; N] {
    let mut sum = [0.0; N];
    for &(j, a) in row {
        for i in 0..N {
            sum[i] += a * k[j][i];
        }
    }
    sum
}

/// The state of stage `s`: `y + h sum_j a_sj k_j`.
#[inline(always)]
fn stage_state<const N: usize>(
    y: &[f64; N],
    h: f64,
    k: &[[f64; N]; 16],
    row: &[(usize, f64)],
) -> [f64; N] {
    let sum = weighted(k, row);
    let mut state = [0.0; N];
    for i in 0..N {
        state[i] = y[i] + h * sum[i];
    }
    state
}

/// Evaluates stage `s` at `time`, from the state `y + h sum_j a_sj k_j`
/// of its row, into `k[s]`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn evaluate_stage<const N: usize, S: OdeSystem<N>>(
    system: &S,
    time: f64,
    y: &[f64; N],
    h: f64,
    k: &mut [[f64; N]; 16],
    s: usize,
    row: &[(usize, f64)],
    evaluations: &mut u64,
) -> Result<(), S::Error> {
    let state = stage_state(y, h, k, row);
    *evaluations += 1;
    let mut derivative = [0.0; N];
    system.derivatives(time, &state, &mut derivative)?;
    k[s] = derivative;
    Ok(())
}

/// The sixteen stages of a step: 0-11 of the trial, 12 the derivative at
/// its end, 13-15 those of the continuous extension.
pub struct Dop853Stages<const N: usize> {
    k: [[f64; N]; 16],
}

impl<const N: usize> Method<N> for Dop853 {
    const ORDER: f64 = 8.0;
    // A PI term with beta 0.04 where Hairer's default for DOP853 has none:
    // on the paper's sweep it rejects 614 of 9 137 trial steps instead of
    // 1 403 of 9 621, for fewer evaluations. Hairer's step limits: the step
    // may shrink to a third and grow sixfold.
    const BETA: f64 = 0.04;
    const ALPHA: f64 = 1.0 / 8.0 - 0.2 * <Self as Method<N>>::BETA;
    const MIN_FACTOR: f64 = 0.333;
    const MAX_FACTOR: f64 = 6.0;
    type Stages = Dop853Stages<N>;
    type Dense = DenseStep<N, 7>;

    fn stages() -> Dop853Stages<N> {
        Dop853Stages { k: [[0.0; N]; 16] }
    }

    #[inline]
    fn trial<S: OdeSystem<N>>(
        system: &S,
        t: f64,
        t_new: f64,
        h: f64,
        y: &[f64; N],
        k1: &[f64; N],
        tolerances: Tolerances<'_, N>,
        stages: &mut Dop853Stages<N>,
        y_new: &mut [f64; N],
        evaluations: &mut u64,
    ) -> Result<f64, S::Error> {
        let k = &mut stages.k;
        k[0] = *k1;
        let rows: [&[(usize, f64)]; 11] = [&A1, &A2, &A3, &A4, &A5, &A6, &A7, &A8, &A9, &A10, &A11];
        for (index, row) in rows.into_iter().enumerate() {
            let s = index + 1;
            // The last stage is at the step's end: exactly t_new.
            let time = if s == 11 { t_new } else { t + C[s] * h };
            evaluate_stage(system, time, y, h, k, s, row, evaluations)?;
        }
        *y_new = stage_state(y, h, k, &A12);
        let solution = weighted(k, &A12);
        let err5 = weighted(k, &E5);
        let bhh = weighted(k, &BHH);
        // Hairer's norm: the fifth-order estimate, tempered by the third-order
        // one where that is small, `|h| e5 / sqrt(N (e5 + 0.01 e3))`.
        let (mut e5, mut e3) = (0.0, 0.0);
        for i in 0..N {
            let scale = tolerances.scale(i, y, y_new);
            let fifth = err5[i] / scale;
            let third = (solution[i] - bhh[i]) / scale;
            e5 += fifth * fifth;
            e3 += third * third;
        }
        let denominator = e5 + 0.01 * e3;
        if !(denominator > 0.0) {
            return Ok(if denominator == 0.0 { 0.0 } else { f64::NAN });
        }
        Ok(h.abs() * e5 / (N as f64 * denominator).sqrt())
    }

    #[inline]
    fn end_derivative<S: OdeSystem<N>>(
        system: &S,
        t_new: f64,
        y_new: &[f64; N],
        stages: &mut Dop853Stages<N>,
        derivative: &mut [f64; N],
        evaluations: &mut u64,
    ) -> Result<(), S::Error> {
        *evaluations += 1;
        system.step_end_derivatives(t_new, y_new, derivative)?;
        stages.k[12] = *derivative;
        Ok(())
    }

    #[inline]
    fn dense<S: OdeSystem<N>>(
        system: &S,
        t: f64,
        h: f64,
        y: &[f64; N],
        y_new: &[f64; N],
        k1: &[f64; N],
        k_new: &[f64; N],
        stages: &mut Dop853Stages<N>,
        evaluations: &mut u64,
    ) -> Result<DenseStep<N, 7>, S::Error> {
        let k = &mut stages.k;
        let rows: [&[(usize, f64)]; 3] = [&A13, &A14, &A15];
        for (index, row) in rows.into_iter().enumerate() {
            let s = index + 13;
            evaluate_stage(system, t + C[s] * h, y, h, k, s, row, evaluations)?;
        }
        let [difference, bspline, cubic] = hermite_terms(h, y, y_new, k1, k_new);
        let mut coefficients = [
            difference, bspline, cubic, [0.0; N], [0.0; N], [0.0; N], [0.0; N],
        ];
        for (r, row) in [&D0[..], &D1, &D2, &D3].into_iter().enumerate() {
            let sum = weighted(k, row);
            for i in 0..N {
                coefficients[3 + r][i] = h * sum[i];
            }
        }
        Ok(DenseStep::new(t, h, y, coefficients, y_new, k_new))
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_problems::*;
    use super::super::{DormandPrince45, Integrator, SolverError};
    use super::*;

    /// `steps` equal DOP853 steps: the end state, the extension's largest
    /// error inside the steps and the first step's error norm.
    fn fixed_steps<const N: usize, S: OdeSystem<N>>(
        system: &S,
        y0: [f64; N],
        t_end: f64,
        steps: u32,
        exact: impl Fn(f64) -> [f64; N],
    ) -> ([f64; N], f64, f64) {
        let run = super::super::test_problems::fixed_steps::<Dop853, N, S>(
            system, y0, t_end, steps, exact,
        );
        // 11 stages after the first (the step before's end), the step end,
        // 3 extension stages.
        assert_eq!(run.evaluations, 15 * u64::from(steps));
        (run.end, run.dense_error, run.first_norm)
    }

    /// Orders measured from `steps` and `2 steps`: of the solution at the
    /// end, of the continuous extension, of the error estimate.
    fn measured_orders<const N: usize, S: OdeSystem<N>>(
        system: &S,
        y0: [f64; N],
        t_end: f64,
        steps: u32,
        exact: impl Fn(f64) -> [f64; N],
    ) -> [f64; 3] {
        let (end, dense, norm) = fixed_steps(system, y0, t_end, steps, &exact);
        let (end_fine, dense_fine, norm_fine) = fixed_steps(system, y0, t_end, 2 * steps, &exact);
        let end_error = max_error(&end, &exact(t_end));
        let end_error_fine = max_error(&end_fine, &exact(t_end));
        println!(
            "end {end_error:e} -> {end_error_fine:e}, dense {dense:e} -> {dense_fine:e}, first norm {norm:e} -> {norm_fine:e}"
        );
        [
            (end_error / end_error_fine).log2(),
            (dense / dense_fine).log2(),
            (norm / norm_fine).log2(),
        ]
    }

    /// The solution is of order 8, and so are (as local errors of the
    /// order-7 extension, and as Hairer's combined estimate, which behaves
    /// like `h^8`) the continuous extension and the error norm: a wrong
    /// coefficient in any of them breaks its order.
    #[test]
    fn orders_of_solution_extension_and_error_estimate() {
        let [solution, dense, estimate] =
            measured_orders(&Oscillator, [0.0, 1.0], 10.0, 20, oscillator_exact);
        println!("oscillator: orders {solution:.2}, {dense:.2}, {estimate:.2}");
        assert!((solution - 8.0).abs() < 0.5, "solution order {solution}");
        assert!((dense - 8.0).abs() < 0.5, "extension order {dense}");
        assert!((estimate - 8.0).abs() < 0.5, "estimate order {estimate}");

        // A mildly eccentric orbit: in the asymptotic range at 50 steps,
        // above round-off at 100.
        let initial = kepler_initial(0.2);
        let (end, _, norm) = fixed_steps(&Kepler, initial, KEPLER_PERIOD, 50, |_| initial);
        let (end_fine, _, norm_fine) =
            fixed_steps(&Kepler, initial, KEPLER_PERIOD, 100, |_| initial);
        let order = (max_error(&end, &initial) / max_error(&end_fine, &initial)).log2();
        let estimate = (norm / norm_fine).log2();
        println!("kepler e=0.2: orders {order:.2}, estimate {estimate:.2}");
        assert!((order - 8.0).abs() < 0.5, "kepler order {order}");
        assert!(
            (estimate - 8.0).abs() < 0.5,
            "kepler estimate order {estimate}"
        );
    }

    /// Error against tolerance, and the work against DOPRI5's at the same
    /// tolerance: the point of the higher order.
    #[test]
    fn adaptive_error_follows_tolerance_at_fewer_evaluations_than_dopri5() {
        let initial = kepler_initial(0.5);
        let mut previous_error = f64::INFINITY;
        for tol in [1e-6, 1e-8, 1e-10, 1e-12] {
            let mut solver = DormandPrince853::new(tol, [tol; 4], f64::INFINITY);
            let mut y = initial;
            solver.advance(&Kepler, 0.0, &mut y, KEPLER_PERIOD).unwrap();
            let error = max_error(&y, &initial);
            let mut dopri5 = DormandPrince45::new(tol, [tol; 4], f64::INFINITY);
            let mut y5 = initial;
            dopri5
                .advance(&Kepler, 0.0, &mut y5, KEPLER_PERIOD)
                .unwrap();
            let (work, work5) = (
                solver.statistics().rhs_evaluations,
                dopri5.statistics().rhs_evaluations,
            );
            println!(
                "tol {tol:e}: error {error:e} ({:.1} tol), {work} evaluations, DOPRI5 {work5} (error {:e})",
                error / tol,
                max_error(&y5, &initial)
            );
            // One orbit amplifies local errors ~100-fold (see the DOPRI5 test).
            assert!(error <= 500.0 * tol, "error {error} at tol {tol}");
            assert!(error < previous_error / 10.0, "error did not fall: {error}");
            previous_error = error;
            // DOP853 is both cheaper and far more accurate at the same
            // tolerance (its estimate is pessimistic, DOPRI5's optimistic).
            assert!(work < work5, "{work} against DOPRI5's {work5}");
            assert!(error < max_error(&y5, &initial));
            if tol <= 1e-10 {
                assert!((work as f64) < 0.6 * work5 as f64, "{work} against {work5}");
            }
        }
    }

    /// Interpolating across 1 ms points agrees with landing on each within
    /// the tolerance, at a fraction of the evaluations; a copy serialized
    /// mid-way continues with the same bits.
    #[test]
    fn interpolating_agrees_with_landing_and_restores_bit_for_bit() {
        let tol = 1e-9;
        let initial = kepler_initial(0.5);
        let run = |interpolate: bool, serialize_at: Option<usize>| {
            let mut solver = DormandPrince853::new(tol, [tol; 4], 0.5);
            let (mut y, mut t, mut states) = (initial, 0.0, Vec::new());
            for k in 0..2000 {
                if k > 0 {
                    solver.system_unchanged();
                }
                if serialize_at == Some(k) {
                    let bytes = postcard::to_stdvec(&solver).unwrap();
                    let restored: DormandPrince853<4> = postcard::from_bytes(&bytes).unwrap();
                    assert_eq!(restored, solver);
                    solver = restored;
                }
                let t_end = (k + 1) as f64 * 1e-3;
                if interpolate {
                    solver
                        .advance_interpolating(&Kepler, t, &mut y, t_end)
                        .unwrap();
                } else {
                    solver.advance(&Kepler, t, &mut y, t_end).unwrap();
                }
                t = t_end;
                states.push(y);
            }
            (states, solver.statistics())
        };
        let (landing, landing_statistics) = run(false, None);
        let (interpolated, statistics) = run(true, None);
        let worst = landing
            .iter()
            .zip(&interpolated)
            .map(|(a, b)| max_error(a, b))
            .fold(0.0, f64::max);
        println!("worst difference {worst:e}; landing {landing_statistics:?}, interpolating {statistics:?}");
        assert!(worst < 100.0 * tol, "{worst}");
        assert!(statistics.rhs_evaluations * 10 < landing_statistics.rhs_evaluations);
        let (restored, restored_statistics) = run(true, Some(1234));
        let bits = |states: &[[f64; 4]]| -> Vec<[u64; 4]> {
            states.iter().map(|y| y.map(f64::to_bits)).collect()
        };
        assert_eq!(bits(&restored), bits(&interpolated));
        assert_eq!(restored_statistics, statistics);
    }

    /// A right-hand side that refuses the end of a step (DOP853 evaluates
    /// it only after the error test) or a stage of the extension: the step
    /// is retried shorter, and the error reports the last accepted time.
    #[test]
    fn refused_end_or_extension_stage_reports_last_accepted_time() {
        let threshold = 0.9;
        let crossing = f64::asin(threshold);
        let system = LimitedOscillator { threshold };
        for interpolate in [false, true] {
            let mut solver = DormandPrince853::new(1e-10, [1e-10; 2], f64::INFINITY);
            let mut y = [0.0, 1.0];
            let result = if interpolate {
                solver.advance_interpolating(&system, 0.0, &mut y, 2.0)
            } else {
                solver.advance(&system, 0.0, &mut y, 2.0)
            };
            let Err(SolverError::Rhs { time, error }) = result else {
                panic!("expected a right-hand-side error, got {result:?}");
            };
            println!("interpolating {interpolate}: stopped at {time}, y {y:?}");
            assert_eq!(error, "out of range");
            assert!((time - crossing).abs() < 1e-6, "time {time}");
            assert!(y[0] <= threshold && threshold - y[0] < 1e-8, "y {y:?}");
            assert!(max_error(&y, &oscillator_exact(time)) < 1e-8, "y {y:?}");
        }
    }
}
