//! Slab-track speed benchmark: `cargo bench --bench slab_track` (release, one core).
//!
//! One substep of the track as the vehicle drives it: the crate's Zhai integrator updates every
//! track DOF, and the track's `accelerations` is preceded by `evaluate_contacts` at 8 wheel–rail
//! contacts (4 wheelsets × 2 rails at the car centre −10, −7.5, +7.5, +10 m) moving at 300 km/h
//! and `set_contact_loads` with the 8 loads (vertical from a linear contact spring, lateral
//! 1 kN, roll 10 N·m). The window shifts when due (its cost is timed separately and reported
//! amortised over the substeps between two shifts at 300 km/h).
//!
//! Printed: µs per substep for the default configuration and for the previous default (N = 128
//! supports, 4.5 modes per support, the baseline), then a table against window length (64/128/256
//! supports) and mode density (modes per support floor, rail cut-off), each with the cost in
//! units of a fixed reference kernel measured in the same run (Zhai on 6272 DOFs with a
//! three-point stiffness stencil), a ratio that moves less with machine load than the µs.
//! Each figure is the best of `VTCD_BENCH_REPEAT` runs (default 5). `VTCD_BENCH_PART=default`
//! times only the default configuration (for `valgrind --tool=callgrind`), and
//! `VTCD_BENCH_CONFIG=N,modes_per_support,cutoff_Hz` replaces it by another one (the same floor
//! in the vertical, lateral and torsion fields). Only the public `SlabTrack` API is used.

// Benchmark code, like tests, may unwrap: a failure here is a broken benchmark, not a model error.
#![allow(clippy::unwrap_used)]

mod common;
use std::hint::black_box;
use std::time::Instant;
use vtcd::integrator::{SecondOrderSystem, ZhaiIntegrator, ZhaiParams};
use vtcd::track::{ContactLoad, RailPointState, RailSide, SlabTrack, TrackError, TrackParams};

/// Integrator step [s].
const DT: f64 = 1e-5;
/// Vehicle speed [m/s] (300 km/h).
const SPEED: f64 = 300.0 / 3.6;
/// Substeps per timed run.
const SUBSTEPS: usize = 2000;
/// Wheelset positions relative to the car centre [m].
const WHEELSETS: [f64; 4] = [-10.0, -7.5, 7.5, 10.0];

/// The track with 8 moving wheel loads, as a second-order system.
struct Driven {
    track: SlabTrack,
    centre0: f64,
    points: [(RailSide, f64); 8],
    states: [RailPointState; 8],
    loads: Vec<ContactLoad>,
}

impl Driven {
    fn new(params: &TrackParams) -> Self {
        let track = SlabTrack::new(params, 0.0).unwrap();
        // Start a quarter pitch behind the shift point.
        let centre0 = 0.5 * track.window_length() + 0.25 * track.slab_pitch();
        Self {
            track,
            centre0,
            points: [(RailSide::Left, 0.0); 8],
            states: [RailPointState::default(); 8],
            loads: Vec::with_capacity(8),
        }
    }

    fn centre(&self, t: f64) -> f64 {
        self.centre0 + SPEED * t
    }

    fn place(&mut self, t: f64) {
        let c = self.centre(t);
        for (i, o) in WHEELSETS.iter().enumerate() {
            self.points[2 * i] = (RailSide::Left, c + o);
            self.points[2 * i + 1] = (RailSide::Right, c + o);
        }
    }
}

impl SecondOrderSystem for Driven {
    type Error = TrackError;
    fn accelerations(
        &mut self,
        t: f64,
        x: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), TrackError> {
        self.place(t);
        self.track
            .evaluate_contacts(x, v, &self.points, &mut self.states)?;
        self.loads.clear();
        for (&(rail, position), r) in self.points.iter().zip(&self.states) {
            self.loads.push(ContactLoad {
                rail,
                position,
                vertical_force: 70e3 - 1e8 * r.vertical_displacement,
                lateral_force: 1e3,
                roll_moment: 10.0,
            });
        }
        self.track.set_contact_loads(&self.loads)?;
        self.track.accelerations(t, x, v, a)
    }
}

/// (µs per substep without shifts, ms per shift, substeps between shifts).
fn time_track(params: &TrackParams, repeat: usize) -> (f64, f64, f64, usize) {
    let mut system = Driven::new(params);
    let n = system.track.dof_count();
    let mut integrator = ZhaiIntegrator::new(n, ZhaiParams::new(0.5, 0.5).unwrap()).unwrap();
    integrator
        .initialize(&mut system, 0.0, &vec![0.0; n], &vec![0.0; n])
        .unwrap();
    let mut k = 0usize;
    let mut best = f64::INFINITY;
    let mut shift = f64::INFINITY;
    for run in 0..=repeat {
        let start = Instant::now();
        for _ in 0..SUBSTEPS {
            k += 1;
            integrator.step(&mut system, k as f64 * DT, DT).unwrap();
        }
        let elapsed = start.elapsed().as_secs_f64();
        if run > 0 {
            best = best.min(elapsed / SUBSTEPS as f64);
        }
        // Shift when due (timed), preserving the rail state at the contacts.
        let t = k as f64 * DT;
        if system.track.window_shift_due(system.centre(t)) {
            let mut state = integrator.state().clone();
            system.place(t);
            let start = Instant::now();
            system
                .track
                .shift_window(
                    &mut state.x,
                    &mut state.v,
                    &mut state.a,
                    &mut state.a_prev,
                    &system.points,
                )
                .unwrap();
            shift = shift.min(start.elapsed().as_secs_f64());
            integrator.set_state(&state).unwrap();
        }
    }
    if !shift.is_finite() {
        // No shift fell due: time one on a copy.
        let mut state = integrator.state().clone();
        let mut track = system.track.clone();
        system.place(k as f64 * DT);
        let start = Instant::now();
        track
            .shift_window(
                &mut state.x,
                &mut state.v,
                &mut state.a,
                &mut state.a_prev,
                &system.points,
            )
            .unwrap();
        shift = start.elapsed().as_secs_f64();
    }
    black_box(integrator.position());
    let between = (system.track.slab_pitch() / SPEED / DT).round();
    (best * 1e6, shift * 1e3, between, n)
}

/// Fixed reference kernel: Zhai on 6272 DOFs, a = −k·x − c·v − k₂·(x_{i−1} + x_{i+1}).
struct Stencil;

impl SecondOrderSystem for Stencil {
    type Error = ();
    fn accelerations(&mut self, _t: f64, x: &[f64], v: &[f64], a: &mut [f64]) -> Result<(), ()> {
        a.iter_mut().for_each(|e| *e = 0.0);
        let inner = a.iter_mut().skip(1).zip(x.windows(3)).zip(v.iter().skip(1));
        for ((ai, w), vi) in inner {
            *ai = -1e6 * w[1] - 10.0 * vi - 1e4 * (w[0] + w[2]);
        }
        Ok(())
    }
}

fn reference_us(repeat: usize) -> f64 {
    let n = 6272;
    let mut system = Stencil;
    let mut integrator = ZhaiIntegrator::new(n, ZhaiParams::new(0.5, 0.5).unwrap()).unwrap();
    let x0: Vec<f64> = (0..n).map(|i| 1e-6 * ((i % 7) as f64)).collect();
    integrator
        .initialize(&mut system, 0.0, &x0, &vec![0.0; n])
        .unwrap();
    let mut best = f64::INFINITY;
    let mut k = 0usize;
    for _ in 0..repeat {
        let start = Instant::now();
        for _ in 0..SUBSTEPS {
            k += 1;
            integrator.step(&mut system, k as f64 * DT, DT).unwrap();
        }
        best = best.min(start.elapsed().as_secs_f64() / SUBSTEPS as f64);
    }
    black_box(integrator.position());
    best * 1e6
}

fn params(n: usize, per_support: f64, cutoff: f64) -> TrackParams {
    let mut p = TrackParams::default();
    p.window.support_count = n;
    p.window.modes_per_support = per_support;
    p.window.rail_cutoff_frequency = cutoff;
    // The same floor in every field (the lateral and torsion floors, where the track has them).
    set_lateral_floors(&mut p, per_support);
    p
}

fn set_lateral_floors(p: &mut TrackParams, per_support: f64) {
    p.window.lateral_modes_per_support = per_support;
    p.window.torsion_modes_per_support = per_support;
}

fn row(label: &str, p: &TrackParams, repeat: usize, reference: f64) -> f64 {
    let (us, shift_ms, between, dofs) = time_track(p, repeat);
    let track = SlabTrack::new(p, 0.0).unwrap();
    let c = track.mode_counts();
    let amortised = shift_ms * 1e3 / between;
    println!(
        "{label:<10} N {:3} (L {:5.1} m) {:4.2}/support {:4.0} Hz | K v/l/t {:4}/{:4}/{:4} slab {}×{:2} | {dofs:5} DOFs | {us:6.2} µs/substep ({:5.2} ref) | shift {shift_ms:6.2} ms = {amortised:4.2} µs/substep amortised",
        p.window.support_count,
        track.window_length(),
        p.window.modes_per_support,
        p.window.rail_cutoff_frequency,
        c.vertical,
        c.lateral,
        c.torsion,
        c.slab,
        track.slab_count(),
        us / reference,
    );
    us + amortised
}

fn main() {
    let repeat = common::repeat_count();
    let mut defaults = TrackParams::default();
    // VTCD_BENCH_CONFIG = "N,modes_per_support,cutoff_Hz" replaces the default configuration.
    if let Ok(config) = std::env::var("VTCD_BENCH_CONFIG") {
        let v: Vec<f64> = config.split(',').filter_map(|x| x.parse().ok()).collect();
        if let [n, per_support, cutoff] = v[..] {
            defaults = params(n as usize, per_support, cutoff);
        }
    }
    if std::env::var("VTCD_BENCH_PART").as_deref() == Ok("default") {
        let (us, _, _, _) = time_track(&defaults, repeat);
        println!("default: {us:.2} µs per substep");
        return;
    }
    let reference = reference_us(repeat);
    println!("reference kernel (Zhai, 6272 DOFs, 3-point stencil): {reference:.2} µs per substep");
    let baseline = params(128, 4.5, 2000.0);
    let old = row("baseline", &baseline, repeat, reference);
    let new = row("default", &defaults, repeat, reference);
    println!(
        "default / baseline = {:.3} (with amortised shifts); 1 s at Δt = 1e-5 s costs {:.2} s for the track alone",
        new / old,
        new * 1e-6 / DT
    );
    if !common::benchmarking() {
        return;
    }
    for n in [64, 128, 256] {
        for (per_support, cutoff) in [(0.0, 2000.0), (2.5, 2000.0), (4.5, 2000.0), (0.0, 3000.0)] {
            row("table", &params(n, per_support, cutoff), repeat, reference);
        }
    }
}
