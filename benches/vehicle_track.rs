//! Real-time factor of VehicleTrack (issue 5): the car on the slab track at Δt = 1e-5 s, the
//! split of the time between car and track, and the rigid-track car as the baseline measured
//! in the same run. Run with `cargo bench --bench vehicle_track` (0.2 s simulated per case).
//! `VTCD_BENCH_SIMULATED` [s] changes the simulated time and `VTCD_BENCH_SUPPORTS` (e.g. `64`)
//! runs only that window, for profiling under `valgrind --tool=callgrind`.
//!
//! The split: the rigid-track run is the car's own cost (its 91 coordinates, contact, drive
//! units); the slab run's surplus over it is the track's (its Zhai update, the eight contact
//! evaluations, the loads and its accelerations).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::time::Instant;
use vtcd::fmi::model::{InstanceContext, Model};
use vtcd::fmi::store::VariableStore;
use vtcd::generated::vehicle_track::{vr, DESCRIPTION};
use vtcd::models::vehicle_track::VehicleTrack;

/// Wall-clock seconds per simulated second at 300 km/h on the generated irregularity, 1 ms
/// communication steps, Δt = 1e-5 s, 2 kN·m per motor; the first 10 ms are not timed.
fn seconds_per_second(track_model: i32, support_count: i32, simulated: f64) -> (f64, usize) {
    let mut vars = VariableStore::new(&DESCRIPTION);
    vars.set_integer(vr::TRACK_MODEL, track_model).unwrap();
    vars.set_integer(vr::TRACK_WINDOW_SUPPORT_COUNT, support_count)
        .unwrap();
    vars.set_integer(vr::IRREGULARITY_SOURCE, 2).unwrap();
    vars.set_real(vr::VEHICLE_SPEED_START, 300.0 / 3.6).unwrap();
    for m in [
        vr::MOTOR1_TORQUE,
        vr::MOTOR2_TORQUE,
        vr::MOTOR3_TORQUE,
        vr::MOTOR4_TORQUE,
    ] {
        vars.set_real(m, 2000.0).unwrap();
    }
    let mut model = VehicleTrack::instantiate(&InstanceContext::default()).unwrap();
    let mut log = Vec::new();
    model.initialize(&mut vars, 0.0, &mut log).unwrap();
    let dofs = vars.integer(vr::MODEL_TRACK_DOF_COUNT).unwrap() as usize;
    let h = 1e-3;
    let mut t = 0.0;
    for _ in 0..10 {
        model.do_step(&mut vars, t, h, &mut log).unwrap();
        t += h;
    }
    let n = (simulated / h).round() as usize;
    let start = Instant::now();
    for _ in 0..n {
        model.do_step(&mut vars, t, h, &mut log).unwrap();
        t += h;
    }
    (start.elapsed().as_secs_f64() / simulated, dofs)
}

fn main() {
    let simulated = std::env::var("VTCD_BENCH_SIMULATED")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or(0.2);
    let windows: Vec<i32> = match std::env::var("VTCD_BENCH_SUPPORTS") {
        Ok(s) => s.split(',').filter_map(|n| n.trim().parse().ok()).collect(),
        Err(_) => vec![64, 128, 256],
    };
    let default_supports = VariableStore::new(&DESCRIPTION)
        .integer(vr::TRACK_WINDOW_SUPPORT_COUNT)
        .unwrap();
    let (rigid, _) = seconds_per_second(1, default_supports, simulated);
    println!(
        "rigid track: {rigid:.3} s per simulated s, real-time factor {:.3}",
        1.0 / rigid
    );
    for n in windows {
        let (slab, dofs) = seconds_per_second(2, n, simulated);
        let track = slab - rigid;
        println!(
            "slab track, {n} supports ({dofs} track DOFs{}): {slab:.3} s per simulated s, real-time factor {:.3} (target 0.5); {:.2}x the rigid-track car; time split car {:.0} % / track {:.0} %",
            if n == default_supports { ", the default" } else { "" },
            1.0 / slab,
            slab / rigid,
            100.0 * rigid / slab,
            100.0 * track / slab
        );
    }
}
