//! Generates the FMI 2.0 and FMI 3.0 `modelDescription.xml` files and the
//! documentation page from the one variable table of `coupled_isolator`
//! (`coupled_isolator::variables`), and packages them with the shared
//! library into `.fmu` archives. The same for any Co-Simulation model on the
//! generic FMI layer, from its own table ([`generic`]): the vehicle FMU
//! ([`vehicle_model_info`]).
//!
//! Everything generated here is deterministic (no dates, fixed zip
//! timestamps), so the files committed under `modelDescription/` can be
//! compared byte for byte against freshly generated ones.

mod documentation;
mod fmi2;
mod fmi3;
mod format;
pub mod generic;
mod package;
mod terminals;
mod xml;

use std::path::{Path, PathBuf};

pub use documentation::documentation_html;
pub use fmi2::fmi2_model_description;
pub use fmi3::fmi3_model_description;
pub use generic::{package_model, ModelInfo};
pub use package::{package, ENTRY_DOCUMENTATION, ENTRY_MODEL_DESCRIPTION};
pub use terminals::{
    fmi3_terminals_and_icons, vehicle_terminals_and_icons, TableVariable, Terminal, TerminalMember,
    ENTRY_FMI2_ICON, ENTRY_FMI3_ICON, ENTRY_TERMINALS_AND_ICONS, ICON_PNG, PLANAR_FLANGE_WITH_LOAD,
    TERMINALS, VARIABLE_KIND, VEHICLE_ICON_PNG, VEHICLE_TERMINALS,
};

/// One line on what the model is, for the XML `description` attribute.
pub const MODEL_DESCRIPTION_TEXT: &str = "Compact multi-directionally coupled vibration isolator: \
    rigid platform on four two-rod legs with torsional flexure hinges, quasi-zero stiffness \
    vertically, coupled horizontal and pitch motion (3 DOF X, Y, theta); base motion in, \
    platform motion and base load out";

/// The FMI version of a generated file or archive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    /// FMI 2.0.
    Fmi2,
    /// FMI 3.0.
    Fmi3,
}

impl FmiVersion {
    /// Both versions, in the order they are generated.
    pub const ALL: [FmiVersion; 2] = [FmiVersion::Fmi2, FmiVersion::Fmi3];

    /// Folder name used under `modelDescription/` and `dist/`.
    pub fn folder_name(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "fmi2",
            FmiVersion::Fmi3 => "fmi3",
        }
    }

    /// The platform folder under `binaries/` that the standard names for
    /// 64-bit Linux (they differ between the versions).
    pub fn linux_binaries_folder(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "linux64",
            FmiVersion::Fmi3 => "x86_64-linux",
        }
    }

    /// The generated `modelDescription.xml` text.
    pub fn model_description(self) -> String {
        match self {
            FmiVersion::Fmi2 => fmi2_model_description(),
            FmiVersion::Fmi3 => fmi3_model_description(),
        }
    }

    /// Zip entry name of the shared library inside the FMU.
    pub fn shared_library_entry(self) -> String {
        format!(
            "binaries/{}/{}.so",
            self.linux_binaries_folder(),
            coupled_isolator::logging::MODEL_IDENTIFIER
        )
    }
}

/// The workspace root (the `coupled-isolator` crate), fixed at compile time.
pub fn workspace_root() -> PathBuf {
    let manifest_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest_dir
        .parent()
        .map_or_else(|| manifest_dir.to_path_buf(), Path::to_path_buf)
}

/// Where the generated `modelDescription.xml` of `version` is kept in the
/// repository, relative to the workspace root.
pub fn committed_model_description_path(version: FmiVersion) -> PathBuf {
    Path::new("modelDescription")
        .join(version.folder_name())
        .join("modelDescription.xml")
}

/// Where the generated FMI 3.0 `terminalsAndIcons.xml` is kept in the repository, relative to
/// the workspace root (in the archive it is [`ENTRY_TERMINALS_AND_ICONS`]).
pub fn committed_terminals_and_icons_path() -> PathBuf {
    Path::new("modelDescription")
        .join(FmiVersion::Fmi3.folder_name())
        .join("terminalsAndIcons.xml")
}

/// The vehicle FMU (`vehicle-fmu/`, model `vehicle::fmu::VehicleModel`).
pub fn vehicle_model_info() -> ModelInfo {
    ModelInfo::of::<vehicle::fmu::VehicleModel>(
        vehicle::fmu::MODEL_IDENTIFIER,
        vehicle::fmu::MODEL_DESCRIPTION_TEXT,
        vehicle_version(),
        &vehicle::fmu::UNITS,
        [0.0, 10.0, 1e-3],
        vehicle::fmu::DOCUMENTATION_HTML,
    )
    .with_terminals_and_icons(vehicle_terminals_and_icons, VEHICLE_ICON_PNG)
}

/// The vehicle FMU's version: its crate's (`vehicle-fmu/Cargo.toml`, read at compile time).
pub fn vehicle_version() -> &'static str {
    root_package_version(include_str!("../../vehicle-fmu/Cargo.toml"))
        .expect("vehicle-fmu/Cargo.toml has a [package] version")
}

/// Where the vehicle FMU's generated `modelDescription.xml` of `version` is kept, relative to
/// the workspace root.
pub fn committed_vehicle_model_description_path(version: FmiVersion) -> PathBuf {
    Path::new("vehicle-fmu")
        .join("modelDescription")
        .join(version.folder_name())
        .join("modelDescription.xml")
}

/// Where the vehicle FMU's generated FMI 3.0 `terminalsAndIcons.xml` is kept, relative to the
/// workspace root (in the archive it is [`ENTRY_TERMINALS_AND_ICONS`]).
pub fn committed_vehicle_terminals_and_icons_path() -> PathBuf {
    Path::new("vehicle-fmu")
        .join("modelDescription")
        .join(FmiVersion::Fmi3.folder_name())
        .join("terminalsAndIcons.xml")
}

/// The `coupled-isolator` crate's version. `build-fmu` only sees its own
/// `CARGO_PKG_VERSION`, so the root manifest is read at compile time
/// (`include_str!` also makes Cargo rebuild when it changes).
pub fn model_version() -> &'static str {
    root_package_version(include_str!("../../Cargo.toml"))
        .expect("the root Cargo.toml has a [package] version")
}

/// `generationTool` attribute: this generator and its version.
pub fn generation_tool() -> String {
    format!("build-fmu {}", env!("CARGO_PKG_VERSION"))
}

/// The `version = "..."` of the `[package]` table of a Cargo manifest.
fn root_package_version(manifest: &str) -> Option<&str> {
    let mut in_package = false;
    for line in manifest.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_package = line == "[package]";
            continue;
        }
        if !in_package {
            continue;
        }
        if let Some(value) = line
            .strip_prefix("version")
            .map(str::trim_start)
            .and_then(|rest| rest.strip_prefix('='))
        {
            return Some(value.trim().trim_matches('"'));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_package_version_only() {
        let manifest = "[workspace]\nversion = \"9\"\n[package]\nname = \"x\"\nversion = \"1.2.3\"\n[dependencies]\nversion = \"4\"\n";
        assert_eq!(root_package_version(manifest), Some("1.2.3"));
        assert!(!model_version().is_empty());
    }
}
