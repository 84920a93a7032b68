//! Runs the vehicle alone as fmpy's co-simulation loop steps it (communication points
//! `t_n = n h`, each step `t_{n+1} - t_n` long, added to the FMU's own time) with zero load, and
//! prints `time,mount.x,mount.y,mount.theta,mount.vx,mount.vy,mount.omega,mount.ay` per step,
//! every number in Rust's shortest round-trip form. `tests/python/test_vehicle_fmu.py` compares
//! the FMU's outputs under fmpy with these bit for bit.
//!
//! ```text
//! cargo run --release -p vehicle --example vehicle_reference_run -- STOP STEP [NAME=VALUE ...]
//! ```
//! `NAME` is a parameter of the FMU's table (`speed`, `road.class`, `road.seed`, ...).

use vehicle::fmu::{settings_from, VARIABLES};
use vehicle::simulation::Vehicle;
use vehicle::MountLoad;

fn main() -> Result<(), String> {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: vehicle_reference_run STOP STEP [NAME=VALUE ...]";
    let number = |text: &str| {
        text.parse::<f64>()
            .map_err(|e| format!("{text}: {e}; {usage}"))
    };
    let (Some(stop), Some(step)) = (arguments.first(), arguments.get(1)) else {
        return Err(usage.into());
    };
    let (stop, step) = (number(stop)?, number(step)?);
    let mut values: Vec<f64> = VARIABLES.iter().map(|v| v.start.unwrap_or(0.0)).collect();
    for assignment in &arguments[2..] {
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| format!("{assignment} is not NAME=VALUE"))?;
        let index = VARIABLES
            .iter()
            .position(|v| v.name == name)
            .ok_or_else(|| format!("no variable {name}"))?;
        values[index] = number(value)?;
    }
    let vehicle = Vehicle::new(settings_from(&values)?)?;
    let mut state = vehicle.start();
    let load = MountLoad::default();
    // fmpy: next point = start + (n + 1) * step; the FMU adds the step to its own time.
    let mut fmu_time = 0.0_f64;
    let mut n = 0_u64;
    loop {
        let time = n as f64 * step;
        if time > stop || (time - stop).abs() <= 1e-9 * stop.abs().max(1.0) {
            break;
        }
        let next = (n + 1) as f64 * step;
        let end = time + (next - time);
        vehicle.advance(&mut state, load, fmu_time, end)?;
        fmu_time = end;
        n += 1;
        let motion = vehicle.mount_motion(&state);
        let acceleration = vehicle.mount_acceleration(&state, fmu_time, &load);
        println!(
            "{next:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?}",
            motion.x, motion.y, motion.theta, motion.vx, motion.vy, motion.omega, acceleration.ay
        );
    }
    Ok(())
}
