//! What the documentation page states about a step in the displacement
//! input is what `coupled_isolator::input` does.

use coupled_isolator::input::{
    BaseSample, BaseTrajectory, InputDerivatives, InputHistory, VelocitySource,
};

const NO_DERIVATIVES: InputDerivatives = [[None; 6]; 2];
const QUADRATIC: usize = 2;

fn trajectory(history: &InputHistory) -> BaseTrajectory {
    BaseTrajectory::reconstruct(
        history,
        [0.0; 3],
        VelocitySource::FromDisplacement,
        QUADRATIC,
        &NO_DERIVATIVES,
    )
}

fn record(history: &mut InputHistory, time: f64, y: f64) {
    history.record(BaseSample {
        time,
        pose: [0.0, y, 0.0],
    });
}

fn assert_close(actual: f64, expected: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= 1e-9 * expected.abs().max(1.0),
        "{what}: {actual} != {expected}"
    );
}

#[test]
fn first_step_holds_the_base() {
    let mut history = InputHistory::default();
    record(&mut history, 0.0, 1e-3);
    let (pose, velocity, _) = trajectory(&history).at(1e-3);
    assert_eq!((pose[1], velocity[1]), (1e-3, 0.0));
}

#[test]
fn a_step_input_gives_the_documented_spike() {
    let (h, jump) = (1e-3, 2e-4);
    let rate = jump / h;
    let mut history = InputHistory::default();
    record(&mut history, -2.0 * h, 0.0);
    record(&mut history, -h, 0.0);
    record(&mut history, 0.0, jump);

    // First step: velocity 1.5 -> 2.5 jump/h, pose overshoots to 3 jump.
    let first = trajectory(&history);
    assert_close(first.at(0.0).0[1], jump, "pose at the jump");
    assert_close(
        first.at(0.0).1[1],
        1.5 * rate,
        "velocity at the start of step 1",
    );
    assert_close(
        first.at(h).1[1],
        2.5 * rate,
        "velocity at the end of step 1",
    );
    assert_close(first.at(h).0[1], 3.0 * jump, "pose at the end of step 1");

    // Second step: reset to the input, velocity -0.5 -> -1.5 jump/h, back to 0.
    record(&mut history, h, jump);
    let second = trajectory(&history);
    assert_close(second.at(h).0[1], jump, "pose at the start of step 2");
    assert_close(
        second.at(h).1[1],
        -0.5 * rate,
        "velocity at the start of step 2",
    );
    assert_close(
        second.at(2.0 * h).1[1],
        -1.5 * rate,
        "velocity at the end of step 2",
    );
    assert_close(second.at(2.0 * h).0[1], 0.0, "pose at the end of step 2");

    // Third step: at rest at the new value.
    record(&mut history, 2.0 * h, jump);
    let third = trajectory(&history);
    assert_close(third.at(2.5 * h).0[1], jump, "pose in step 3");
    assert_close(third.at(2.5 * h).1[1], 0.0, "velocity in step 3");

    let page = build_fmu::documentation_html();
    assert!(page.contains("1.5&#8201;&#916;/h to 2.5&#8201;&#916;/h"));
    assert!(page.contains("-0.5&#8201;&#916;/h to -1.5&#8201;&#916;/h"));
}
