//! Discard: a step the vehicle cannot complete (the work limit) is refused with Discard and
//! the FMU back at the step's start; the retry gives the bits of a clean run.

use crate::common::*;
use std::sync::mpsc;
use std::time::Duration;

/// `doStep(0, 1e300)` must come back (Discard, naming the work limit) within seconds, not
/// compute for ever: with the default limit (10^4 internal steps) it takes about a second.
/// Both versions at once, each in its own thread.
#[test]
fn a_huge_step_returns_in_bounded_time() {
    let (send, receive) = mpsc::channel();
    for version in VERSIONS {
        let send = send.clone();
        std::thread::spawn(move || {
            let mut fmu = Fmu::new(version);
            fmu.init();
            let status = fmu.step(0.0, 1e300).0;
            let text = fmu.log.all_text();
            let _ = send.send((version, status, text));
        });
    }
    for _ in VERSIONS {
        let (version, status, text) = receive
            .recv_timeout(Duration::from_secs(30))
            .unwrap_or_else(|_| panic!("doStep(0, 1e300) still computing after 30 s"));
        assert_eq!(status, DISCARD, "{version:?}: {text}");
        assert!(
            text.contains("solver.maxStepsPerCommunicationStep"),
            "{text}"
        );
    }
}

/// A step over the work limit is discarded with the FMU back at the step's start (FMI 3.0:
/// rolled back, still in Step Mode; FMI 2.0: stepFailed, fmi2Terminated = true, the master
/// restores a saved state); outputs read after the Discard are those before it, and retrying
/// with small steps gives exactly the bits of a run that never tried the big step.
#[test]
fn a_discarded_step_loses_nothing_and_the_retry_gives_the_clean_bits() {
    const STEPS: usize = 120;
    const FAIL_AT: usize = 50;
    for version in VERSIONS {
        let clean = clean_run(version, STEPS);
        let mut fmu = Fmu::new(version);
        // At most 20 internal steps (of at most 1 ms) per doStep.
        fmu.init_with(&[], &[(Var::SolverMaxStepsPerCommunicationStep, 20)]);
        let mut saved = std::ptr::null_mut();
        for (k, clean) in clean.iter().enumerate() {
            let t = k as f64 * 1e-3;
            assert_eq!(fmu.set_load(load(k)), OK);
            if k == FAIL_AT {
                let before = fmu.output_bits();
                saved = fmu.get_state();
                let start = fmu.log.len();
                let (status, last) = fmu.step(t, 0.5);
                let text = fmu.log.text_since(start);
                assert_eq!(status, DISCARD, "{version:?}: {text}");
                assert!(
                    text.contains("solver.maxStepsPerCommunicationStep")
                        && text.contains("discarded"),
                    "{text}"
                );
                assert_eq!(
                    fmu.output_bits(),
                    before,
                    "{version:?}: outputs after Discard"
                );
                match version {
                    Version::V3 => assert_eq!(last.to_bits(), t.to_bits()),
                    Version::V2 => {
                        assert_eq!(fmu.last_successful_time2().to_bits(), t.to_bits());
                        assert!(fmu.terminated2());
                        // stepFailed: no more doStep until a state is restored.
                        assert_eq!(fmu.set_state(saved), OK);
                        assert!(!fmu.terminated2());
                    }
                }
            }
            assert_eq!(
                fmu.step(t, 1e-3).0,
                OK,
                "{version:?} at {k}: {}",
                fmu.log.all_text()
            );
            assert_eq!(
                fmu.output_bits(),
                *clean,
                "{version:?}: step {k} after the retry"
            );
        }
        assert_eq!(fmu.free_state(&mut saved), OK);
        assert!(!fmu.caught_panic());
    }
}

/// The work limit is checked when set: 0 and negative limits are refused with the reason.
#[test]
fn the_work_limit_must_be_positive() {
    for version in VERSIONS {
        for bad in [0, -1, i32::MIN] {
            let mut fmu = Fmu::new(version);
            let start = fmu.log.len();
            assert_eq!(
                fmu.set_integer(&[(Var::SolverMaxStepsPerCommunicationStep, bad)]),
                ERROR
            );
            let text = fmu.log.text_since(start);
            assert!(
                text.contains("solver.maxStepsPerCommunicationStep") && text.contains("minimum"),
                "{text}"
            );
        }
    }
}
