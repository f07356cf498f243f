//! Oracles of VehicleTrack on the flexible slab track (issue 5), driven without the FMI layer.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use vtcd::fmi::model::{InstanceContext, Model};
use vtcd::fmi::store::VariableStore;
use vtcd::generated::vehicle_track::{vr, DESCRIPTION};
use vtcd::models::vehicle_track::VehicleTrack;

const SLAB: i32 = 2;
const NONE: i32 = 1;

struct Run {
    model: VehicleTrack,
    vars: VariableStore,
    time: f64,
}

impl Run {
    fn try_new(reals: &[(u32, f64)], integers: &[(u32, i32)]) -> Result<Run, String> {
        let mut vars = VariableStore::new(&DESCRIPTION);
        vars.set_integer(vr::TRACK_MODEL, SLAB).unwrap();
        for &(r, x) in reals {
            vars.set_real(r, x).unwrap();
        }
        for &(r, x) in integers {
            vars.set_integer(r, x).unwrap();
        }
        let mut model = VehicleTrack::instantiate(&InstanceContext::default()).unwrap();
        let mut log = Vec::new();
        model
            .initialize(&mut vars, 0.0, &mut log)
            .map_err(|e| e.to_string())?;
        for l in &log {
            println!("{}", l.message);
        }
        Ok(Run {
            model,
            vars,
            time: 0.0,
        })
    }
    fn step(&mut self, h: f64) {
        let mut log = Vec::new();
        self.model
            .do_step(&mut self.vars, self.time, h, &mut log)
            .unwrap();
        self.time += h;
    }
    fn get(&self, r: u32) -> f64 {
        self.vars.real(r).unwrap()
    }
}

#[test]
fn smoke() {
    let t0 = std::time::Instant::now();
    let mut run = Run::try_new(
        &[(vr::VEHICLE_SPEED_START, 300.0 / 3.6)],
        &[(vr::IRREGULARITY_SOURCE, NONE)],
    )
    .unwrap();
    println!("init {:?}", t0.elapsed());
    let t0 = std::time::Instant::now();
    for k in 0..200 {
        run.step(1e-3);
        if k % 10 == 0 {
            println!(
                "t {:.3} P1L {:.1} w1L {:.4e} ffmax {:.1} slab {:.3e} d {:.2}",
                run.time,
                run.get(vr::WHEELSET1_LEFT_NORMAL_FORCE),
                run.get(vr::TRACK1_LEFT_RAIL_DISPLACEMENT),
                run.get(vr::TRACK_FASTENER_FORCE_MAX),
                run.get(vr::SLAB_ACC_Z),
                run.get(vr::VEHICLE_DISTANCE)
            );
        }
    }
    println!("0.2 s in {:?}", t0.elapsed());
}
