//! The built FMUs loaded through the fmi-rs importer (a native importer, no
//! Python): its model-description validation, a run in each FMI version, and
//! bit-identical results between the two.
//!
//! Needs the release library: `cargo build --release -p coupled-isolator`
//! (scripts/test.sh does that first).

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use build_fmu::FmiVersion;
use coupled_isolator::variables::{by_name, Var};
use fmi_rs::fmi2::types::{fmi2Status, fmi2StatusKind};
use fmi_rs::fmi2::{CS, FMU2};
use fmi_rs::fmi3::native::NativeLibrary;
use fmi_rs::fmi3::types::fmi3Status;
use fmi_rs::fmi3::{Implementation, FMU3};

fn library() -> PathBuf {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/release/libcoupled_isolator.so");
    assert!(
        path.exists(),
        "{} is missing: run `cargo build --release -p coupled-isolator` first",
        path.display()
    );
    path
}

/// Packages the FMU of `version` into a temporary directory and extracts it.
fn extracted(version: FmiVersion) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temporary directory");
    let fmu = dir.path().join("CoupledIsolator.fmu");
    build_fmu::package(version, &library(), &fmu).expect("packaging");
    fmi_rs::zip::extract_zip_archive(&fmu, dir.path().join("unzipped")).expect("extraction");
    dir
}

/// One log message: status, category, text.
type Message = (i32, String, String);
/// What a run produced: the outputs after each step and the log.
type Run = (Vec<[f64; 9]>, Vec<Message>);

#[derive(Default)]
struct Captured(Mutex<Vec<Message>>);

impl fmi_rs::fmi2::log::Logger for Captured {
    fn log_call(&self, _status: fmi2Status, _message: &str) {}
    fn log_message(&self, status: fmi2Status, category: &str, message: &str) {
        self.0
            .lock()
            .unwrap()
            .push((status as i32, category.into(), message.into()));
    }
}

impl fmi_rs::fmi3::log::Logger for Captured {
    fn log_call(&self, _status: fmi3Status, _message: &str) {}
    fn log_message(&self, status: fmi3Status, category: &str, message: &str) {
        self.0
            .lock()
            .unwrap()
            .push((status as i32, category.into(), message.into()));
    }
}

const OUTPUTS: [Var; 9] = [
    Var::PlatformX,
    Var::PlatformY,
    Var::PlatformTheta,
    Var::PlatformAy,
    Var::DeflectionY,
    Var::BaseFx,
    Var::BaseFy,
    Var::BaseTorque,
    Var::EnergyDissipated,
];

const SWEEP: [(&str, f64); 6] = [
    ("excitation.amplitudeX", 0.35e-3),
    ("excitation.amplitudeY", 0.225e-3),
    ("excitation.amplitudeTheta", 0.01),
    ("excitation.fStart", 0.0),
    ("excitation.fEnd", 30.0),
    ("excitation.duration", 2.0),
];

fn vr(name: &str) -> u32 {
    by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .id
        .vr()
}

const STEPS: usize = 2000;
const STEP: f64 = 1e-3;

fn base_x(k: usize) -> f64 {
    1e-4 * (k as f64 * 0.01).sin()
}

fn run_fmi2() -> Run {
    let dir = extracted(FmiVersion::Fmi2);
    let unzipped = dir.path().join("unzipped");
    let md = fmi_rs::model_description::fmi2::ModelDescription::from_path(
        &unzipped.join("modelDescription.xml"),
    )
    .expect("fmi-rs reads the 2.0 model description");
    let problems = md.validate();
    assert!(problems.is_empty(), "fmi-rs validation: {problems:?}");
    let logger = Arc::new(Captured::default());
    let fmu = FMU2::<CS>::new(
        &unzipped,
        "CoupledIsolator",
        "fmi2",
        &md.guid,
        false,
        true,
        false,
        logger.clone(),
        false,
    )
    .expect("instantiate");
    assert_eq!(fmu.setupExperiment(None, 0.0, None), fmi2Status::Ok);
    for (name, value) in SWEEP {
        assert_eq!(fmu.setReal(&[vr(name)], &[value]), fmi2Status::Ok, "{name}");
    }
    assert_eq!(fmu.enterInitializationMode(), fmi2Status::Ok);
    assert_eq!(fmu.exitInitializationMode(), fmi2Status::Ok);
    let refs: Vec<u32> = OUTPUTS.iter().map(|v| v.vr()).collect();
    let mut rows = Vec::new();
    for k in 0..STEPS {
        assert_eq!(
            fmu.setReal(&[Var::BaseX.vr()], &[base_x(k)]),
            fmi2Status::Ok
        );
        assert_eq!(
            fmu.doStep(k as f64 * STEP, STEP, 1),
            fmi2Status::Ok,
            "step {k}"
        );
        let mut row = [0.0; 9];
        assert_eq!(fmu.getReal(&refs, &mut row), fmi2Status::Ok);
        rows.push(row);
    }
    let mut last = 0.0;
    assert_eq!(
        fmu.getRealStatus(&fmi2StatusKind::LastSuccessfulTime, &mut last),
        fmi2Status::Ok
    );
    assert!((last - STEPS as f64 * STEP).abs() < 1e-12);
    assert_eq!(fmu.terminate(), fmi2Status::Ok);
    let messages = logger.0.lock().unwrap().clone();
    (rows, messages)
}

fn run_fmi3() -> Run {
    let dir = extracted(FmiVersion::Fmi3);
    let unzipped = dir.path().join("unzipped");
    let md = fmi_rs::model_description::fmi3::ModelDescription::from_path(
        &unzipped.join("modelDescription.xml"),
    )
    .expect("fmi-rs reads the 3.0 model description");
    let problems = md.validate();
    assert!(problems.is_empty(), "fmi-rs validation: {problems:?}");
    let library = NativeLibrary::load(
        unzipped
            .join("binaries")
            .join(fmi_rs::fmi3::native::PLATFORM_TUPLE)
            .join(format!(
                "CoupledIsolator{}",
                fmi_rs::SHARED_LIBRARY_EXTENSION
            )),
    )
    .expect("load the 3.0 binary");
    let logger = Arc::new(Captured::default());
    let fmu = FMU3::instantiateCoSimulation(
        Box::new(library) as Box<dyn Implementation>,
        None,
        "fmi3",
        &md.instantiationToken,
        false,
        true,
        false,
        false,
        logger.clone(),
        false,
        None,
    )
    .expect("instantiate");
    for (name, value) in SWEEP {
        assert_eq!(
            fmu.setFloat64(&[vr(name)], &[value]),
            fmi3Status::Ok,
            "{name}"
        );
    }
    assert_eq!(fmu.enterInitializationMode(None, 0.0, None), fmi3Status::Ok);
    assert_eq!(fmu.exitInitializationMode(), fmi3Status::Ok);
    let refs: Vec<u32> = OUTPUTS.iter().map(|v| v.vr()).collect();
    let mut rows = Vec::new();
    for k in 0..STEPS {
        assert_eq!(
            fmu.setFloat64(&[Var::BaseX.vr()], &[base_x(k)]),
            fmi3Status::Ok
        );
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        let status = fmu.doStep(
            k as f64 * STEP,
            STEP,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        );
        assert_eq!(status, fmi3Status::Ok, "step {k}");
        assert!(!event && !terminate && !early);
        assert_eq!(last, k as f64 * STEP + STEP);
        let mut row = [0.0; 9];
        assert_eq!(fmu.getFloat64(&refs, &mut row), fmi3Status::Ok);
        rows.push(row);
    }
    assert_eq!(fmu.terminate(), fmi3Status::Ok);
    let messages = logger.0.lock().unwrap().clone();
    (rows, messages)
}

#[test]
fn both_versions_run_through_fmi_rs_and_give_bit_identical_outputs() {
    let (rows2, messages2) = run_fmi2();
    let (rows3, messages3) = run_fmi3();
    assert_eq!(rows2.len(), STEPS);
    // Same inputs, same physics, same solver: every bit equal.
    for (k, (a, b)) in rows2.iter().zip(&rows3).enumerate() {
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "step {k}, output {:?}: {x} vs {y}",
                OUTPUTS[i]
            );
        }
    }
    // The run moved the platform in all three axes and dissipated energy.
    let first = rows2[0];
    let moved = |i: usize| {
        rows2
            .iter()
            .map(|r| (r[i] - first[i]).abs())
            .fold(0.0, f64::max)
    };
    assert!(
        moved(0) > 1e-5 && moved(1) > 1e-5 && moved(2) > 1e-3,
        "{} {} {}",
        moved(0),
        moved(1),
        moved(2)
    );
    assert!(rows2[STEPS - 1][8] > 0.0);
    // With logging on, both versions reported initialization through the importer's logger.
    for messages in [&messages2, &messages3] {
        assert!(
            messages
                .iter()
                .any(|(_, category, text)| category == "logEvents"
                    && text.contains("initialized at t = 0")),
            "{messages:?}"
        );
    }
}

#[test]
fn fmi_rs_sees_errors_with_their_messages() {
    let dir = extracted(FmiVersion::Fmi2);
    let unzipped = dir.path().join("unzipped");
    let md = fmi_rs::model_description::fmi2::ModelDescription::from_path(
        &unzipped.join("modelDescription.xml"),
    )
    .unwrap();
    let logger = Arc::new(Captured::default());
    let fmu = FMU2::<CS>::new(
        &unzipped,
        "CoupledIsolator",
        "bad",
        &md.guid,
        false,
        false,
        false,
        logger.clone(),
        false,
    )
    .unwrap();
    assert_eq!(
        fmu.setReal(&[Var::Mass.vr()], &[f64::NAN]),
        fmi2Status::Error
    );
    let messages = logger.0.lock().unwrap().clone();
    assert!(
        messages.iter().any(|(status, _, text)| *status == 3
            && text.contains("fmi2SetReal")
            && text.contains("m = NaN")),
        "{messages:?}"
    );
    // A wrong GUID is refused at instantiation.
    assert!(FMU2::<CS>::new(
        &unzipped,
        "CoupledIsolator",
        "bad",
        "{00000000-0000-0000-0000-000000000000}",
        false,
        false,
        false,
        logger.clone(),
        false
    )
    .is_err());
}
