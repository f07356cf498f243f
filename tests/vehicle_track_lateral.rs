//! Lateral behaviour of VehicleTrack under traction (issue 4's open finding): the car must not
//! be driven sideways by its own drive units. Driven without the FMI layer.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use vtcd::fmi::model::{InstanceContext, Model};
use vtcd::fmi::store::{Value, VariableStore};
use vtcd::generated::vehicle_track::{vr, DESCRIPTION};
use vtcd::models::vehicle_track::params::{VehicleTrackParams, DEFAULT_PARAMETERS_JSON};
use vtcd::models::vehicle_track::{
    VehicleTrack, BOGIES, CARBODY, WHEELSETS, WHEELSET_VR_STRIDE, Y, YAW,
};

/// `irregularity.source` = none / spectrum (the XML's IrregularitySource enumeration).
const SMOOTH: i32 = 1;
const SPECTRUM: i32 = 2;

/// One VehicleTrack instance driven directly, with its variable store and time [s].
struct Run {
    model: VehicleTrack,
    vars: VariableStore,
    time: f64,
}

impl Run {
    fn new(speed: f64, source: i32, parameters_file: Option<&str>) -> Run {
        let mut vars = VariableStore::new(&DESCRIPTION);
        vars.set_real(vr::VEHICLE_SPEED_START, speed).unwrap();
        vars.set_integer(vr::IRREGULARITY_SOURCE, source).unwrap();
        if let Some(file) = parameters_file {
            vars.put(vr::PARAMETERS_FILE, Value::String(file.into()))
                .unwrap();
        }
        let mut model = VehicleTrack::instantiate(&InstanceContext::default()).unwrap();
        let mut log = Vec::new();
        model.initialize(&mut vars, 0.0, &mut log).unwrap();
        Run {
            model,
            vars,
            time: 0.0,
        }
    }

    fn get(&self, r: u32) -> f64 {
        self.vars.real(r).unwrap()
    }

    fn x(&self, i: usize) -> f64 {
        self.model.positions().unwrap()[i]
    }

    /// `n` steps of 1 ms with every motor at `torque` [N·m] ramped in over 20 ms, calling
    /// `sample` after each step.
    fn run(&mut self, n: usize, torque: f64, mut sample: impl FnMut(&Run)) {
        let h = 1e-3;
        for k in 0..n {
            let t = k as f64 * h;
            for r in [
                vr::MOTOR1_TORQUE,
                vr::MOTOR2_TORQUE,
                vr::MOTOR3_TORQUE,
                vr::MOTOR4_TORQUE,
            ] {
                self.vars.set_real(r, torque * (t / 0.02).min(1.0)).unwrap();
            }
            let mut log = Vec::new();
            self.model.do_step(&mut self.vars, t, h, &mut log).unwrap();
            self.time = (k + 1) as f64 * h;
            sample(self);
        }
    }
}

fn kmh(speed_kmh: f64) -> f64 {
    speed_kmh / 3.6
}

fn std_dev(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n).sqrt()
}

/// Largest |Y| and |ψ| of the four wheelsets over the samples after `from` [s]: (m, rad).
fn largest_wheelset_excursion(samples: &[(f64, [f64; 8])], from: f64) -> (f64, f64) {
    samples
        .iter()
        .filter(|(t, _)| *t >= from)
        .fold((0.0_f64, 0.0_f64), |(y, psi), (_, s)| {
            (
                (0..4).fold(y, |m, w| m.max(s[2 * w].abs())),
                (0..4).fold(psi, |m, w| m.max(s[2 * w + 1].abs())),
            )
        })
}

/// Oracle: mirror symmetry. With the gear plane, both axle bearings and the C-bracket moved
/// onto the car's centre plane (d_gw = 0, bearings at ∓0.12 m: a parameter file), the car is
/// its own mirror image about X–Z but for the gear's helix, whose axial force is internal to
/// the wheelset, housing and pinion (`drive_unit` test `internal_forces_leave_no_net_force_…`).
/// On smooth straight track at 300 km/h under 2 kN·m per motor the wheelsets must therefore
/// stay centred: |Y_w| < 0.1 mm (1.2 % of the 8.1 mm flangeway play) and |ψ_w| < 0.05 mrad
/// after the 0.3 s start (measured 0.04 mm and 0.003 mrad: the helix and the opposed tapered
/// bearings are not mirror images, so the symmetry is not exact). Before the mesh's axial force was applied at the pitch point the gear
/// pair put a yaw moment a·F_y ≈ 2.8 kN·m on every wheelset and this case ran ≈ 3 mm off
/// centre, to the flange (issue 4's lateral drift under traction).
#[test]
fn symmetric_drive_keeps_the_car_centred_under_traction() {
    let mut p = VehicleTrackParams::from_json(DEFAULT_PARAMETERS_JSON, "built-in").unwrap();
    p.drive_unit.gear_lateral_offset = 0.0;
    p.drive_unit.axle_bearing_lateral_offsets = [-0.12, 0.12];
    let path =
        std::env::temp_dir().join(format!("vtcd_symmetric_drive_{}.json", std::process::id()));
    std::fs::write(&path, serde_json::to_string(&p).unwrap()).unwrap();
    let mut run = Run::new(kmh(300.0), SMOOTH, Some(path.to_str().unwrap()));
    let mut samples = Vec::new();
    run.run(1000, 2000.0, |r| {
        let mut s = [0.0; 8];
        for (w, &base) in WHEELSETS.iter().enumerate() {
            s[2 * w] = r.x(base + Y);
            s[2 * w + 1] = r.x(base + YAW);
        }
        samples.push((r.time, s));
    });
    std::fs::remove_file(&path).ok();
    let (y, psi) = largest_wheelset_excursion(&samples, 0.3);
    println!(
        "symmetric drive, 2 kN·m, 300 km/h, smooth track: largest |Y_w| {:.4} mm, |psi_w| {:.4} mrad; bogies Y {:+.4} / {:+.4} mm, carbody Y {:+.4} mm at 1 s",
        y * 1e3,
        psi * 1e3,
        run.x(BOGIES[0] + Y) * 1e3,
        run.x(BOGIES[1] + Y) * 1e3,
        run.x(CARBODY + Y) * 1e3
    );
    assert!(y < 1e-4, "the symmetric car drifts sideways: {y} m");
    assert!(psi < 5e-5, "the symmetric car's wheelsets yaw: {psi} rad");
}

/// Oracle: a physical estimate of what traction can do to the lateral dynamics. 2 kN·m per
/// motor is 6.5 kN of tractive force per wheel, about 0.3·μP (μ = 0.3, P ≈ 68 kN): the
/// Shen–Hedrick–Elkins factor 1 − β/3 + β²/27 at β ≈ 0.35 lowers every creep force by ≈ 11 %,
/// so on the TB/T 3352 irregular track (seed 1) at 300 km/h the RMS lateral wheel–rail force
/// of every wheel (about its mean, over 0.25–1 s) must stay within ±25 % of the run without
/// torque, and the largest wheel unloading ratio below 0.65 (GB 5599's limit; 1 is a lifted
/// wheel). Before the gear pair's yaw moment was fixed this run had RMS lateral forces of
/// 14–102 kN on bogie 1 against 2.3–2.5 kN without torque, and a lifted wheel (ratio 1.000).
#[test]
fn traction_leaves_the_lateral_response_to_irregularity_unchanged() {
    let record = |torque: f64| -> ([f64; 8], f64) {
        let mut run = Run::new(kmh(300.0), SPECTRUM, None);
        let mut q = vec![Vec::new(); 8];
        let mut unloading: f64 = 0.0;
        run.run(1000, torque, |r| {
            if r.time > 0.25 {
                for w in 0..4 {
                    let o = WHEELSET_VR_STRIDE * w as u32;
                    q[2 * w].push(r.get(vr::WHEELSET1_LEFT_LATERAL_FORCE + o));
                    q[2 * w + 1].push(r.get(vr::WHEELSET1_RIGHT_LATERAL_FORCE + o));
                    unloading = unloading.max(r.get(vr::WHEELSET1_WHEEL_UNLOADING_RATIO + o));
                }
            }
        });
        let mut rms = [0.0; 8];
        for (r, s) in rms.iter_mut().zip(&q) {
            *r = std_dev(s);
        }
        (rms, unloading)
    };
    let (free, free_unloading) = record(0.0);
    let (driven, driven_unloading) = record(2000.0);
    let show = |x: &[f64; 8]| x.map(|v| format!("{:.2}", v / 1e3)).join(" ");
    println!(
        "RMS lateral force [kN], L/R of wheelsets 1-4: no torque {}; 2 kN·m {}",
        show(&free),
        show(&driven)
    );
    println!("largest wheel unloading ratio: no torque {free_unloading:.3}; 2 kN·m {driven_unloading:.3}");
    for (k, (a, b)) in free.iter().zip(&driven).enumerate() {
        assert!(
            (b / a - 1.0).abs() < 0.25,
            "wheel {k}: RMS lateral force {b} N under traction vs {a} N without"
        );
    }
    assert!(free_unloading < 0.65 && driven_unloading < 0.65);
}
