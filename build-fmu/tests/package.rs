//! Packaging into a temporary directory with a dummy library.

use std::fs::{self, File};
use std::io::Read;
use std::path::Path;

use build_fmu::{
    documentation_html, fmi3_terminals_and_icons, package, package_model, vehicle_model_info,
    vehicle_terminals_and_icons, FmiVersion, ENTRY_DOCUMENTATION, ENTRY_FMI2_ICON, ENTRY_FMI3_ICON,
    ENTRY_MODEL_DESCRIPTION, ENTRY_TERMINALS_AND_ICONS, ICON_PNG, VEHICLE_ICON_PNG,
};
use zip::{CompressionMethod, ZipArchive};

const DUMMY_LIBRARY: &[u8] = b"\x7fELF not really a shared library";

fn package_into(directory: &Path, version: FmiVersion) -> std::path::PathBuf {
    let library = directory.join("libdummy.so");
    fs::write(&library, DUMMY_LIBRARY).expect("write the dummy library");
    let fmu = directory.join(format!("{}.fmu", version.folder_name()));
    package(version, &library, &fmu).expect("package");
    fmu
}

fn entries(fmu: &Path) -> Vec<(String, Vec<u8>, CompressionMethod)> {
    let mut archive = ZipArchive::new(File::open(fmu).expect("open the FMU")).expect("a zip");
    (0..archive.len())
        .map(|position| {
            let mut entry = archive.by_index(position).expect("entry");
            let mut contents = Vec::new();
            entry.read_to_end(&mut contents).expect("read entry");
            (
                entry.name().expect("UTF-8 entry name").into_owned(),
                contents,
                entry.compression(),
            )
        })
        .collect()
}

#[test]
fn archives_hold_the_standard_paths() {
    let directory = tempfile::tempdir().expect("temp dir");
    // FMI 2.0.x section 2.3: model.png at the root; FMI 3.0.2 sections 2.4.9 and 2.5.1: the
    // icon and the terminals under terminalsAndIcons/.
    for (version, binary, extra) in [
        (
            FmiVersion::Fmi2,
            "binaries/linux64/CoupledIsolator.so",
            &[ENTRY_FMI2_ICON][..],
        ),
        (
            FmiVersion::Fmi3,
            "binaries/x86_64-linux/CoupledIsolator.so",
            &[ENTRY_TERMINALS_AND_ICONS, ENTRY_FMI3_ICON][..],
        ),
    ] {
        let fmu = package_into(directory.path(), version);
        let found = entries(&fmu);
        let names: Vec<&str> = found.iter().map(|(name, _, _)| name.as_str()).collect();
        let mut expected = vec![ENTRY_MODEL_DESCRIPTION, binary, ENTRY_DOCUMENTATION];
        expected.extend_from_slice(extra);
        assert_eq!(names, expected);
        assert!(names.iter().all(|name| !name.contains('\\')));
        for (name, contents, compression) in &found {
            assert_eq!(*compression, CompressionMethod::Deflated, "{name}");
            let expected = match name.as_str() {
                ENTRY_MODEL_DESCRIPTION => version.model_description().into_bytes(),
                ENTRY_DOCUMENTATION => documentation_html().into_bytes(),
                ENTRY_TERMINALS_AND_ICONS => fmi3_terminals_and_icons().into_bytes(),
                ENTRY_FMI2_ICON | ENTRY_FMI3_ICON => ICON_PNG.to_vec(),
                _ => DUMMY_LIBRARY.to_vec(),
            };
            assert!(*contents == expected, "{name} differs");
        }
    }
}

#[test]
fn vehicle_archives_hold_the_icon_and_terminals_at_the_same_paths() {
    let directory = tempfile::tempdir().expect("temp dir");
    let library = directory.path().join("libdummy.so");
    fs::write(&library, DUMMY_LIBRARY).expect("write the dummy library");
    let info = vehicle_model_info();
    for (version, extra) in [
        (FmiVersion::Fmi2, &[ENTRY_FMI2_ICON][..]),
        (
            FmiVersion::Fmi3,
            &[ENTRY_TERMINALS_AND_ICONS, ENTRY_FMI3_ICON][..],
        ),
    ] {
        let fmu = directory
            .path()
            .join(format!("{}.fmu", version.folder_name()));
        package_model(&info, version, &library, &fmu).expect("package");
        let found = entries(&fmu);
        let names: Vec<&str> = found.iter().map(|(name, _, _)| name.as_str()).collect();
        let library_entry = info.shared_library_entry(version);
        let mut expected = vec![
            ENTRY_MODEL_DESCRIPTION,
            library_entry.as_str(),
            ENTRY_DOCUMENTATION,
        ];
        expected.extend_from_slice(extra);
        assert_eq!(names, expected);
        for (name, contents, _) in &found {
            match name.as_str() {
                ENTRY_TERMINALS_AND_ICONS => {
                    assert!(*contents == vehicle_terminals_and_icons().into_bytes());
                }
                ENTRY_FMI2_ICON | ENTRY_FMI3_ICON => assert!(contents == VEHICLE_ICON_PNG),
                _ => {}
            }
        }
    }
}

#[test]
fn fmi_rs_reads_the_extracted_archives() {
    let directory = tempfile::tempdir().expect("temp dir");
    for version in FmiVersion::ALL {
        let fmu = package_into(directory.path(), version);
        let unzipped = directory
            .path()
            .join(format!("{}-unzipped", version.folder_name()));
        fmi_rs::zip::extract_zip_archive(&fmu, &unzipped).expect("fmi-rs extracts the FMU");
        assert!(unzipped.join(version.shared_library_entry()).is_file());
        let md_path = unzipped.join(ENTRY_MODEL_DESCRIPTION);
        match version {
            FmiVersion::Fmi2 => {
                let md = fmi_rs::model_description::fmi2::ModelDescription::from_path(&md_path)
                    .expect("FMI 2.0 description");
                assert!(md.validate().is_empty());
            }
            FmiVersion::Fmi3 => {
                let md = fmi_rs::model_description::fmi3::ModelDescription::from_path(&md_path)
                    .expect("FMI 3.0 description");
                assert!(md.validate().is_empty());
            }
        }
    }
}

#[test]
fn packaging_is_reproducible() {
    let first = tempfile::tempdir().expect("temp dir");
    let second = tempfile::tempdir().expect("temp dir");
    for version in FmiVersion::ALL {
        let a = fs::read(package_into(first.path(), version)).expect("read");
        let b = fs::read(package_into(second.path(), version)).expect("read");
        assert!(a == b, "{version:?} archives differ between runs");
    }
}

#[test]
fn a_missing_library_is_a_clear_error() {
    let directory = tempfile::tempdir().expect("temp dir");
    let missing = directory.path().join("nope.so");
    let error = package(FmiVersion::Fmi2, &missing, &directory.path().join("x.fmu"))
        .expect_err("no library");
    assert_eq!(error.kind(), std::io::ErrorKind::NotFound);
    assert!(error.to_string().contains("nope.so"), "{error}");
}

#[test]
fn a_library_with_the_test_hook_is_refused() {
    let directory = tempfile::tempdir().expect("temp dir");
    let hooked = directory.path().join("hooked.so");
    std::fs::write(
        &hooked,
        b"\x7fELF...coupled_isolator_test_panic_next_call\0...",
    )
    .unwrap();
    let out = directory.path().join("x.fmu");
    let error = package(FmiVersion::Fmi3, &hooked, &out).expect_err("hooked library");
    assert_eq!(error.kind(), std::io::ErrorKind::InvalidInput);
    assert!(error.to_string().contains("panic-hook"), "{error}");
    assert!(!out.exists(), "no archive is written");
}
