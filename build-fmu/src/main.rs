//! `build-fmu`: writes the generated `modelDescription/` files and packages
//! the FMI 2.0 and FMI 3.0 FMUs.
//!
//! ```text
//! build-fmu [--library PATH] [--vehicle-library PATH] [--out DIR] [--write-model-descriptions]
//! ```

use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use build_fmu::{
    committed_model_description_path, committed_terminals_and_icons_path,
    committed_vehicle_model_description_path, committed_vehicle_terminals_and_icons_path,
    fmi3_terminals_and_icons, package, package_model, vehicle_model_info,
    vehicle_terminals_and_icons, workspace_root, FmiVersion,
};
use coupled_isolator::logging::MODEL_IDENTIFIER;

const USAGE: &str = "\
usage: build-fmu [--library PATH] [--vehicle-library PATH] [--out DIR] [--write-model-descriptions]

Packages <out>/fmi2/CoupledIsolator.fmu and <out>/fmi3/CoupledIsolator.fmu
with freshly generated model descriptions. With --write-model-descriptions it
instead writes modelDescription/fmi2/modelDescription.xml,
modelDescription/fmi3/modelDescription.xml and
modelDescription/fmi3/terminalsAndIcons.xml in the workspace, and the
vehicle FMU's vehicle-fmu/modelDescription/fmi{2,3}/modelDescription.xml and
vehicle-fmu/modelDescription/fmi3/terminalsAndIcons.xml (the
committed copies a test compares against; packaging never touches them, so
that test still sees a stale file).

  --library PATH               the shared library to package
                               (default: <workspace>/target/release/libcoupled_isolator.so)
  --vehicle-library PATH       also package <out>/fmi{2,3}/VehicleRoadInput.fmu with this
                               library (vehicle-fmu's libvehicle_fmu.so)
  --out DIR                    where the FMUs go (default: <workspace>/dist)
  --write-model-descriptions   write the committed model descriptions; do not package
  -h, --help                   this text";

/// What the command line asks for.
struct Options {
    library: PathBuf,
    vehicle_library: Option<PathBuf>,
    out: PathBuf,
    model_descriptions_only: bool,
}

fn parse_arguments(arguments: impl IntoIterator<Item = String>) -> Result<Option<Options>, String> {
    let root = workspace_root();
    let mut options = Options {
        library: root
            .join("target")
            .join("release")
            .join("libcoupled_isolator.so"),
        vehicle_library: None,
        out: root.join("dist"),
        model_descriptions_only: false,
    };
    let mut arguments = arguments.into_iter();
    while let Some(argument) = arguments.next() {
        match argument.as_str() {
            "--library" => {
                options.library = arguments.next().ok_or("--library needs a path")?.into();
            }
            "--vehicle-library" => {
                let path = arguments.next().ok_or("--vehicle-library needs a path")?;
                options.vehicle_library = Some(path.into());
            }
            "--out" => options.out = arguments.next().ok_or("--out needs a directory")?.into(),
            "--write-model-descriptions" => options.model_descriptions_only = true,
            "-h" | "--help" => return Ok(None),
            other => return Err(format!("unknown argument `{other}`")),
        }
    }
    Ok(Some(options))
}

/// Attaches the path to an I/O error, so the message says which file failed.
fn with_path<'a>(path: &'a Path, what: &'a str) -> impl FnOnce(io::Error) -> String + 'a {
    move |error| format!("cannot {what} {}: {error}", path.display())
}

fn write_model_descriptions(root: &Path) -> Result<(), String> {
    for version in FmiVersion::ALL {
        let relative = committed_model_description_path(version);
        let path = root.join(&relative);
        if let Some(folder) = path.parent() {
            fs::create_dir_all(folder).map_err(with_path(folder, "create"))?;
        }
        fs::write(&path, version.model_description()).map_err(with_path(&path, "write"))?;
        println!("wrote {}", relative.display());
    }
    let relative = committed_terminals_and_icons_path();
    let path = root.join(&relative);
    fs::write(&path, fmi3_terminals_and_icons()).map_err(with_path(&path, "write"))?;
    println!("wrote {}", relative.display());
    let vehicle = vehicle_model_info();
    for version in FmiVersion::ALL {
        let relative = committed_vehicle_model_description_path(version);
        let path = root.join(&relative);
        if let Some(folder) = path.parent() {
            fs::create_dir_all(folder).map_err(with_path(folder, "create"))?;
        }
        fs::write(&path, vehicle.model_description(version)).map_err(with_path(&path, "write"))?;
        println!("wrote {}", relative.display());
    }
    let relative = committed_vehicle_terminals_and_icons_path();
    let path = root.join(&relative);
    fs::write(&path, vehicle_terminals_and_icons()).map_err(with_path(&path, "write"))?;
    println!("wrote {}", relative.display());
    Ok(())
}

fn package_fmus(options: &Options) -> Result<(), String> {
    if !options.library.is_file() {
        return Err(format!(
            "shared library {} not found: run `cargo build --release` first (or pass --library PATH)",
            options.library.display()
        ));
    }
    for version in FmiVersion::ALL {
        let folder = options.out.join(version.folder_name());
        fs::create_dir_all(&folder).map_err(with_path(&folder, "create"))?;
        let fmu = folder.join(format!("{MODEL_IDENTIFIER}.fmu"));
        package(version, &options.library, &fmu)
            .map_err(|error| format!("cannot package {}: {error}", fmu.display()))?;
        println!(
            "wrote {} (library {})",
            fmu.display(),
            options.library.display()
        );
    }
    if let Some(library) = &options.vehicle_library {
        if !library.is_file() {
            return Err(format!(
                "vehicle library {} not found: run scripts/build-fmus.sh (it builds vehicle-fmu)",
                library.display()
            ));
        }
        let vehicle = vehicle_model_info();
        for version in FmiVersion::ALL {
            let folder = options.out.join(version.folder_name());
            let fmu = folder.join(format!("{}.fmu", vehicle.model_identifier));
            package_model(&vehicle, version, library, &fmu)
                .map_err(|error| format!("cannot package {}: {error}", fmu.display()))?;
            println!("wrote {} (library {})", fmu.display(), library.display());
        }
    }
    Ok(())
}

fn run(options: &Options) -> Result<(), String> {
    if options.model_descriptions_only {
        return write_model_descriptions(&workspace_root());
    }
    package_fmus(options)
}

fn main() -> ExitCode {
    let options = match parse_arguments(std::env::args().skip(1)) {
        Ok(Some(options)) => options,
        Ok(None) => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        Err(message) => {
            eprintln!("build-fmu: {message}\n\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match run(&options) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("build-fmu: error: {message}");
            ExitCode::FAILURE
        }
    }
}
