//! GearBearing speed benchmark: `cargo bench --bench gear_bearing` (release, one core).
//!
//! Runs the GearBearing model for 1 s simulated at the built-in integrator.dt = 1e-5 s with
//! doSteps of 1e-3 s and motor.torque = 2000 N·m (the case of `fmu-tools run ... --repeat 3`),
//! and in the same process a fixed reference workload: Zhai's integrator on 25 DOFs coupled by
//! a dense 25×25 stiffness matrix (625 multiply-adds per substep). It prints the real-time
//! factor and the model's substep cost in units of the reference substep, a ratio that moves
//! much less with machine load and clock speed than the real-time factor itself.
//! Each figure is the best of `VTCD_BENCH_REPEAT` runs (default 5).
//!
//! Then each bearing of the default drive unit alone: `RollingBearing::evaluate` at a fixed ring
//! deflection (radial clearance + 10 µm, mostly towards +Z, axial 5 µm) while the cage turns
//! by 1e-3 rad per call, in ns per call with the number of loaded elements. Only the public
//! `evaluate` is used, so the same file measures any version of the bearing module.
//! `VTCD_BENCH_PART=model` or `=bearings` runs only that part (for `perf stat` or callgrind);
//! `=parts` times one bearing evaluation's pieces apart (the cage rotation's sin_cos, and the
//! evaluation with the rotation precomputed).

// Benchmark code, like tests, may unwrap: a failure here is a broken benchmark, not a model error.
#![allow(clippy::unwrap_used)]

mod common;
use std::hint::black_box;
use std::time::Instant;
use vtcd::bearing::{default_drive_unit_bearings, CageRotation, RingDeflection, RollingBearing};
use vtcd::fmi::model::{InstanceContext, Model};
use vtcd::fmi::store::VariableStore;
use vtcd::generated::gear_bearing::{vr, DESCRIPTION};
use vtcd::integrator::{SecondOrderSystem, ZhaiIntegrator, ZhaiParams};
use vtcd::models::gear_bearing::{GearBearing, DOF};

/// Simulated time per run [s].
const SIMULATED: f64 = 1.0;
/// Communication step [s].
const STEP: f64 = 1e-3;
/// Integrator step of the reference workload [s] (the model's default integrator.dt).
const SUBSTEP: f64 = 1e-5;

/// Reference workload: M·a = −K·x − C·v with a dense, diagonally dominant K.
struct DenseOscillators {
    stiffness: [[f64; DOF]; DOF],
}

impl SecondOrderSystem for DenseOscillators {
    type Error = ();
    fn accelerations(&mut self, _t: f64, x: &[f64], v: &[f64], a: &mut [f64]) -> Result<(), ()> {
        for ((row, ai), vi) in self.stiffness.iter().zip(a.iter_mut()).zip(v) {
            let spring: f64 = row.iter().zip(x).map(|(k, x)| k * x).sum();
            *ai = -spring - 0.1 * vi;
        }
        Ok(())
    }
}

fn reference_seconds() -> f64 {
    let mut stiffness = [[0.0; DOF]; DOF];
    for (i, row) in stiffness.iter_mut().enumerate() {
        for (j, k) in row.iter_mut().enumerate() {
            *k = if i == j {
                1.0e4
            } else {
                10.0 / (1.0 + (i + j) as f64)
            };
        }
    }
    let mut system = DenseOscillators { stiffness };
    let mut integrator = ZhaiIntegrator::new(DOF, ZhaiParams::new(0.5, 0.5).unwrap()).unwrap();
    let x0: Vec<f64> = (0..DOF).map(|i| 1e-3 * (i as f64 + 1.0)).collect();
    integrator
        .initialize(&mut system, 0.0, &x0, &[0.0; DOF])
        .unwrap();
    let substeps = (SIMULATED / SUBSTEP).round() as u64;
    let start = Instant::now();
    for k in 1..=substeps {
        integrator
            .step(&mut system, k as f64 * SUBSTEP, SUBSTEP)
            .unwrap();
    }
    black_box(integrator.position());
    start.elapsed().as_secs_f64()
}

fn model_seconds() -> f64 {
    let mut vars = VariableStore::new(&DESCRIPTION);
    let mut model = GearBearing::instantiate(&InstanceContext::default()).unwrap();
    let mut log = Vec::new();
    model.initialize(&mut vars, 0.0, &mut log).unwrap();
    vars.set_real(vr::MOTOR_TORQUE, 2000.0).unwrap();
    let steps = (SIMULATED / STEP).round() as u64;
    let start = Instant::now();
    for k in 0..steps {
        model
            .do_step(&mut vars, k as f64 * STEP, STEP, &mut log)
            .unwrap();
    }
    let elapsed = start.elapsed().as_secs_f64();
    black_box(vars.real(vr::MESH_FORCE).unwrap());
    elapsed
}

/// Calls per timed run of one bearing.
const BEARING_CALLS: usize = 200_000;

fn bearing_seconds_per_call(bearing: &RollingBearing, deflection: &RingDeflection) -> f64 {
    let start = Instant::now();
    let mut sum = 0.0;
    for k in 0..BEARING_CALLS {
        let load = bearing.evaluate(black_box(deflection), k as f64 * 1e-3);
        sum += load.force[2];
    }
    black_box(sum);
    start.elapsed().as_secs_f64() / BEARING_CALLS as f64
}

fn bearings(repeat: usize) {
    let mut total = 0.0;
    for (k, geometry) in default_drive_unit_bearings().iter().enumerate() {
        let bearing = RollingBearing::new(geometry).unwrap();
        let radial = geometry.radial_clearance + 10e-6;
        let deflection = RingDeflection {
            dx: 0.3 * radial,
            dy: 5e-6,
            dz: 0.95 * radial,
        };
        let best = best_of(repeat, || bearing_seconds_per_call(&bearing, &deflection));
        total += best;
        let loaded = bearing.evaluate(&deflection, 0.1).loaded_elements;
        println!(
            "bearing {} ({:?}, {} elements, {loaded} loaded): {:.1} ns per evaluate",
            k + 1,
            geometry.kind,
            geometry.element_count,
            best * 1e9
        );
    }
    println!("bearings 1-5 evaluated one by one: {:.1} ns", total * 1e9);
}

/// Rotations per table of the `parts` measurement (cycled through, so the sines are computed
/// outside the timed loop).
const ROTATIONS: usize = 1024;

/// The pieces of one bearing evaluation timed apart: `CageRotation::new` (one sin_cos) at cage
/// angles 0 … 200 rad, and `evaluate_rotated` with precomputed rotations, in ns per call.
fn parts(repeat: usize) {
    let sines = best_of(repeat, || {
        let start = Instant::now();
        let mut sum = 0.0;
        for k in 0..BEARING_CALLS {
            let rotation = CageRotation::new(black_box(k as f64 * 1e-3));
            sum += rotation.sin + rotation.cos;
        }
        black_box(sum);
        start.elapsed().as_secs_f64() / BEARING_CALLS as f64
    });
    println!("CageRotation::new: {:.1} ns", sines * 1e9);
    let rotations: Vec<CageRotation> = (0..ROTATIONS)
        .map(|k| CageRotation::new(k as f64 * 1e-3))
        .collect();
    for (k, geometry) in default_drive_unit_bearings().iter().enumerate() {
        let bearing = RollingBearing::new(geometry).unwrap();
        let radial = geometry.radial_clearance + 10e-6;
        let deflection = RingDeflection {
            dx: 0.3 * radial,
            dy: 5e-6,
            dz: 0.95 * radial,
        };
        let best = best_of(repeat, || {
            let start = Instant::now();
            let mut sum = 0.0;
            for k in 0..BEARING_CALLS {
                let rotation = &rotations[k % ROTATIONS];
                sum += bearing
                    .evaluate_rotated(black_box(&deflection), rotation)
                    .force[2];
            }
            black_box(sum);
            start.elapsed().as_secs_f64() / BEARING_CALLS as f64
        });
        println!(
            "bearing {} evaluate_rotated (rotation precomputed): {:.1} ns",
            k + 1,
            best * 1e9
        );
    }
}

fn best_of(repeat: usize, f: impl Fn() -> f64) -> f64 {
    (0..repeat).map(|_| f()).fold(f64::INFINITY, f64::min)
}

fn main() {
    let repeat = common::repeat_count();
    // VTCD_BENCH_PART = model | bearings runs only that part (e.g. under `perf stat`).
    match std::env::var("VTCD_BENCH_PART").as_deref() {
        Ok("model") => {
            let model = best_of(repeat, model_seconds);
            println!(
                "GearBearing: {:.1} ns per substep",
                model / (SIMULATED / SUBSTEP) * 1e9
            );
            return;
        }
        Ok("bearings") => return bearings(repeat),
        Ok("parts") => return parts(repeat),
        _ => {}
    }
    let substeps = SIMULATED / SUBSTEP;
    let reference = best_of(repeat, reference_seconds);
    let model = best_of(repeat, model_seconds);
    println!(
        "reference (Zhai, {DOF} DOF, dense K): {:.1} ns per substep",
        reference / substeps * 1e9
    );
    println!(
        "GearBearing: {:.1} ns per substep, real-time factor {:.2} (dt = {SUBSTEP} s, step {STEP} s, best of {repeat})",
        model / substeps * 1e9,
        SIMULATED / model
    );
    println!(
        "GearBearing substep = {:.2} reference substeps",
        model / reference
    );
    bearings(repeat);
}
