//! The equations of motion of the motor car on rigid track: one [`System::forces`] call per
//! integrator substep, in the order of the seed's flow chart (Fig. 5).

use super::params::VehicleTrackParams;
use super::slab::{RailMotion, SlabCoupling};
use super::suspension::{anti_roll_moment, MaxwellDamper};
use super::*;
use crate::drive_unit::{self, DriveUnit, DriveUnitForces, DriveUnitInput, DriveUnitReport};
use crate::fmi::model::ModelError;
use crate::integrator::SecondOrderSystem;
use crate::mechanics::{array4, nan_padded, BodyMotion, SpringDamper, Wrench};
use crate::models::excitation::IrregularitySource;
use crate::models::wheelset::{
    wheelset_forces, WheelRailContact, WheelReport, WheelsetContactForces, WheelsetState,
};
use crate::traction::{TractionCharacteristic, TractionMode};
use crate::wheel_rail::geometry::WheelsetKinematics;
use crate::wheel_rail::resistance::DavisResistance;
use serde::{Deserialize, Serialize};

/// Standard gravity [m/s²] (the value GearBearing uses).
pub const GRAVITY: f64 = 9.81;

/// Speed mode (the `SpeedMode` enumeration of the XML).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum SpeedMode {
    /// v held at its start value.
    Prescribed,
    /// v from the longitudinal force balance on the total car mass.
    Free,
}

/// How the yaw dampers' internal forces are treated in one force evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum MaxwellUpdate {
    /// Use the committed forces (statics, outputs, the integrator's start).
    Hold,
    /// Advance the committed forces exactly over a substep of this length [s] with the
    /// elongation rate of the evaluated state (the trial is committed after the step).
    Advance(f64),
}

/// Nominal positions (rail-top frame, Z down) of the bodies' centres of mass [m].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Layout {
    /// Carbody centre of mass [m].
    pub carbody: [f64; 3],
    /// Bogie frame 1 (front) and 2 centres of mass [m].
    pub bogies: [[f64; 3]; 2],
    /// Wheelset 1–4 centres (front to rear) [m].
    pub wheelsets: [[f64; 3]; 4],
}

impl Layout {
    /// From the parameter file: bogie 1 leads at +l_b, wheelsets 1, 2 under bogie 1 at
    /// +l_b ± l_w, wheelsets 3, 4 under bogie 2 at −l_b ± l_w.
    pub fn new(p: &VehicleTrackParams) -> Layout {
        let lb = p.layout.bogie_semi_spacing;
        let lw = p.layout.wheelset_semi_spacing;
        let zf = -p.bogie_frame.cg_height;
        let zw = -p.contact_geometry.nominal_rolling_radius;
        Layout {
            carbody: [0.0, 0.0, -p.carbody.cg_height],
            bogies: [[lb, 0.0, zf], [-lb, 0.0, zf]],
            wheelsets: [
                [lb + lw, 0.0, zw],
                [lb - lw, 0.0, zw],
                [-lb + lw, 0.0, zw],
                [-lb - lw, 0.0, zw],
            ],
        }
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn neg(a: [f64; 3]) -> [f64; 3] {
    [-a[0], -a[1], -a[2]]
}

/// The first [`STATE`] entries of `s` as an array, if `s` has exactly that many.
#[inline]
fn car_coordinates(s: &[f64]) -> Option<&[f64; STATE]> {
    s.try_into().ok()
}

/// Motion of a body from the state vectors: translations at `base`, rotations at the given
/// indices (None: held at 0). Out-of-range indices read NaN, which the step's finiteness check
/// reports; they cannot occur with the constant layout.
pub(crate) fn body_motion(
    x: &[f64],
    v: &[f64],
    base: usize,
    rot: [Option<usize>; 3],
) -> BodyMotion {
    let at = |s: &[f64], i: usize| s.get(i).copied().unwrap_or(f64::NAN);
    let r = |s: &[f64]| rot.map(|i| i.map_or(0.0, |i| at(s, i)));
    BodyMotion {
        translation: [at(x, base), at(x, base + 1), at(x, base + 2)],
        rotation: r(x),
        velocity: [at(v, base), at(v, base + 1), at(v, base + 2)],
        rotation_rate: r(v),
    }
}

/// A six-DOF body [X, Y, Z, φ, β, ψ] at `base`.
pub(crate) fn rigid_motion(x: &[f64], v: &[f64], base: usize) -> BodyMotion {
    body_motion(x, v, base, [Some(base + 3), Some(base + 4), Some(base + 5)])
}

/// A wheelset [X, Y, Z, φ, θ_w, ψ] at `base`: the spin moves no axle point.
pub(crate) fn axle_motion(x: &[f64], v: &[f64], base: usize) -> BodyMotion {
    body_motion(x, v, base, [Some(base + 3), None, Some(base + 5)])
}

/// Results of the last force evaluation (recomputed on every call; not part of the state).
#[derive(Clone, Copy, Debug, Default)]
pub struct Scratch {
    /// Generalized forces of each drive unit [N, N·m].
    pub unit_forces: [DriveUnitForces; 4],
    /// Mesh, bearing and coupling results of each drive unit.
    pub unit_reports: [DriveUnitReport; 4],
    /// Wheel–rail results per wheelset, left then right.
    pub wheels: [[WheelReport; 2]; 4],
    /// dv/dt of the reference frame [m/s²].
    pub reference_acceleration: f64,
    /// Trial yaw-damper forces of this evaluation [N].
    pub yaw_damper_trial: [f64; 4],
}

/// The excitation settings of a [`System`] (issue 6).
pub(crate) struct Excitation {
    pub(crate) irregularity_source: IrregularitySource,
    pub(crate) traction: TractionCharacteristic,
    pub(crate) traction_mode: TractionMode,
    /// [kg], see [`System::extra_mass`].
    pub(crate) extra_mass: f64,
}

/// The equations of motion: everything the integrator's acceleration call needs.
#[derive(Clone, Serialize, Deserialize)]
pub struct System {
    pub(crate) p: VehicleTrackParams,
    pub(crate) layout: Layout,
    pub(crate) units: [DriveUnit; 4],
    /// The four units are of one build ([`DriveUnit::same_build`]; set when the system is
    /// built, which is the only place their build is chosen), so they are evaluated together,
    /// four lanes wide ([`DriveUnit::evaluate_four`]); otherwise one by one. Absent in a state
    /// written before it existed: false (one by one; the same numbers).
    #[serde(default)]
    pub(crate) uniform_units: bool,
    pub(crate) contact: WheelRailContact,
    pub(crate) davis: DavisResistance,
    pub(crate) yaw_damper: MaxwellDamper,
    pub(crate) lateral_damper: SpringDamper,
    pub(crate) traction_rod: SpringDamper,
    /// Mass or inertia of every coordinate [kg, kg·m²] (length [`STATE`]; a Vec for serde).
    pub(crate) masses: Vec<f64>,
    /// Gravity on every coordinate [N] (length [`STATE`]).
    pub(crate) gravity: Vec<f64>,
    pub(crate) total_mass: f64,
    /// The rest of the train's share in the longitudinal balance [kg] (`vehicle.extra_mass`).
    pub(crate) extra_mass: f64,
    pub(crate) speed_mode: SpeedMode,
    pub(crate) friction: f64,
    /// Inputs, held over a communication step: motor torques [N·m].
    pub(crate) motor_torque: [f64; 4],
    /// Per wheelset: left vertical, right vertical, left lateral, right lateral [m].
    pub(crate) irregularity: [[f64; 4]; 4],
    /// Their derivatives along the track [m/m] (rail velocity = v times this).
    pub(crate) irregularity_slope: [[f64; 4]; 4],
    /// Where the irregularity comes from.
    pub(crate) irregularity_source: IrregularitySource,
    /// Track position of wheelset k minus s [m]: the rear wheelset (4) is at s, the others
    /// ahead of it by their distance from it.
    pub(crate) track_offsets: [f64; 4],
    /// The built-in traction characteristic and its mode.
    pub(crate) traction: TractionCharacteristic,
    pub(crate) traction_mode: TractionMode,
    /// Committed yaw-damper forces [N], front-left, front-right, rear-left, rear-right; on the
    /// frame along +X (the carbody gets the opposite). Part of the FMU state.
    pub(crate) yaw_damper_force: [f64; 4],
    pub(crate) maxwell: MaxwellUpdate,
    /// When true: no creep forces and no d'Alembert terms (the static residual).
    pub(crate) static_mode: bool,
    /// Static vertical wheel loads P_static [N] (for the unloading ratio), from initialization.
    pub(crate) static_wheel_loads: [[f64; 2]; 4],
    /// The flexible slab track (`track.model = slab`), None on rigid track.
    pub(crate) track: Option<SlabCoupling>,
    /// What each wheel sees of its rail beyond the irregularity (slab track only; set from the
    /// track state before each force evaluation, or by the statics) [m, m/s].
    pub(crate) rail_motion: [[RailMotion; 2]; 4],
    #[serde(skip)]
    pub(crate) scratch: Scratch,
}

impl System {
    /// Builds the equations of motion; `units` are the four drive units, already built.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        p: VehicleTrackParams,
        units: [DriveUnit; 4],
        contact: WheelRailContact,
        davis: DavisResistance,
        speed_mode: SpeedMode,
        friction: f64,
        excitation: Excitation,
    ) -> System {
        let layout = Layout::new(&p);
        let rear = layout.wheelsets[3][0];
        let track_offsets = layout.wheelsets.map(|w| w[0] - rear);
        let mut masses = [1.0; STATE];
        let mut gravity = [0.0; STATE];
        let c = &p.carbody;
        let f = &p.bogie_frame;
        let mut set_rigid = |base: usize, m: f64, j: [f64; 3]| {
            masses[base..base + 3].fill(m);
            masses[base + 3..base + 6].copy_from_slice(&j);
        };
        set_rigid(CARBODY, c.mass, c.inertia);
        for &b in &BOGIES {
            set_rigid(b, f.mass, f.inertia);
        }
        let du = &p.drive_unit;
        let mw = p.wheelset.mass + du.gear_mass;
        let spin = p.wheelset.spin_inertia + du.gear_inertia;
        for &w in &WHEELSETS {
            set_rigid(
                w,
                mw,
                [p.wheelset.roll_inertia, spin, p.wheelset.yaw_inertia],
            );
        }
        for (unit, &base) in units.iter().zip(&UNITS) {
            masses[base..base + drive_unit::DOF].copy_from_slice(unit.masses());
            gravity[base..base + drive_unit::DOF].copy_from_slice(&unit.gravity());
        }
        masses[DISTANCE] = 1.0;
        gravity[CARBODY + 2] = c.mass * GRAVITY;
        for &b in &BOGIES {
            gravity[b + 2] = f.mass * GRAVITY;
        }
        for &w in &WHEELSETS {
            gravity[w + 2] = mw * GRAVITY;
        }
        let unit_mass = du.motor_mass + du.housing_mass + du.pinion_mass;
        let total_mass = c.mass + 2.0 * f.mass + 4.0 * (mw + unit_mass);
        let yaw_damper = MaxwellDamper {
            damping: p.yaw_damper.damping,
            series_stiffness: p.yaw_damper.series_stiffness,
        };
        let lateral_damper = SpringDamper {
            stiffness: [0.0; 3],
            damping: [0.0, p.lateral_damper.damping, 0.0],
        };
        let traction_rod = SpringDamper {
            stiffness: [p.traction_rod.stiffness, 0.0, 0.0],
            damping: [p.traction_rod.damping, 0.0, 0.0],
        };
        let uniform_units = units.iter().all(|u| u.same_build(&units[0]));
        System {
            p,
            layout,
            units,
            uniform_units,
            contact,
            davis,
            yaw_damper,
            lateral_damper,
            traction_rod,
            masses: masses.to_vec(),
            gravity: gravity.to_vec(),
            total_mass,
            extra_mass: excitation.extra_mass,
            speed_mode,
            friction,
            motor_torque: [0.0; 4],
            irregularity: [[0.0; 4]; 4],
            irregularity_slope: [[0.0; 4]; 4],
            irregularity_source: excitation.irregularity_source,
            track_offsets,
            traction: excitation.traction,
            traction_mode: excitation.traction_mode,
            yaw_damper_force: [0.0; 4],
            maxwell: MaxwellUpdate::Hold,
            static_mode: false,
            static_wheel_loads: [[0.0; 2]; 4],
            track: None,
            rail_motion: [[RailMotion::default(); 2]; 4],
            scratch: Scratch::default(),
        }
    }

    /// Generalized forces for state (x, v) into `f` (one entry per coordinate), before the
    /// division by mass. Allocation-free; the seed's flow chart, stage by stage.
    pub(crate) fn forces(&mut self, x: &[f64], v: &[f64], f: &mut [f64; STATE]) {
        // The car's coordinates as fixed-size arrays: every index below is a constant inside
        // them, so the reads need no run-time bounds checks. A state of another length (which
        // the constant layout cannot produce) is read NaN-padded, as before.
        let (x_padded, v_padded);
        let x = match car_coordinates(x) {
            Some(x) => x,
            None => {
                x_padded = nan_padded(x);
                &x_padded
            }
        };
        let v = match car_coordinates(v) {
            Some(v) => v,
            None => {
                v_padded = nan_padded(v);
                &v_padded
            }
        };
        self.forces_of(x, v, f);
    }

    /// [`Self::forces`] on the car's coordinates.
    fn forces_of(&mut self, x: &[f64; STATE], v: &[f64; STATE], f: &mut [f64; STATE]) {
        match self.gravity.get(..STATE) {
            Some(g) => f.copy_from_slice(g),
            None => {
                for (fi, gi) in f.iter_mut().zip(&self.gravity) {
                    *fi = *gi;
                }
            }
        }
        let (x, v): (&[f64], &[f64]) = (x, v);
        let p = &self.p;
        let lay = &self.layout;
        let s = &mut self.scratch;

        // 1. Kinematics.
        let carbody = rigid_motion(x, v, CARBODY);
        let bogies = [rigid_motion(x, v, BOGIES[0]), rigid_motion(x, v, BOGIES[1])];
        let axles = array4(|w| axle_motion(x, v, WHEELSETS[w]));
        let speed = v.get(DISTANCE).copied().unwrap_or(f64::NAN);
        let at = |s: &[f64], i: usize| s.get(i).copied().unwrap_or(f64::NAN);

        // 2. Traction and resistance: the motor torques are the inputs; the Davis resistance
        // of the whole car at the current speed (the net force is formed in step 8, once the
        // creep forces are known).
        let resistance = match (self.speed_mode, self.static_mode) {
            (SpeedMode::Free, false) => self.davis.force(self.total_mass + self.extra_mass, speed),
            _ => 0.0,
        };

        // 3. Suspension forces.
        // The yaw dampers' relaxation factor over the substep, once for all four.
        let yaw_decay = match self.maxwell {
            MaxwellUpdate::Hold => None,
            MaxwellUpdate::Advance(dt) => Some(self.yaw_damper.decay(dt)),
        };
        let mut carbody_wrench = Wrench::default();
        let mut bogie_wrench = [Wrench::default(); 2];
        let mut axle_wrench = [Wrench::default(); 4];
        let mut spin_torque = [0.0; 4];
        for (b, (frame, cg_b)) in bogies.iter().zip(lay.bogies).enumerate() {
            let wb = &mut bogie_wrench[b];
            // Secondary: air springs, one per side.
            for side in [-1.0, 1.0] {
                let point = [
                    cg_b[0],
                    side * p.secondary.lateral_semi_span,
                    -p.secondary.height,
                ];
                let (rc, rb) = (sub(point, lay.carbody), sub(point, cg_b));
                let (uc, vc) = carbody.point(rc);
                let (ub, vb) = frame.point(rb);
                let fb = p.secondary.air_spring.force_on_b(uc, vc, ub, vb);
                wb.add_at(rb, fb);
                carbody_wrench.add_at(rc, neg(fb));
            }
            // Lateral damper (along Y) and traction rod (along X) on the bogie centre line:
            // one-axis elements, so only that axis of the relative motion is formed (see
            // `SpringDamper::force_along`).
            for (element, height, axis) in [
                (&self.lateral_damper, p.lateral_damper.height, Y),
                (&self.traction_rod, p.traction_rod.height, X),
            ] {
                let point = [cg_b[0], 0.0, -height];
                let (rc, rb) = (sub(point, lay.carbody), sub(point, cg_b));
                let (uc, vc) = carbody.point_along(rc, axis);
                let (ub, vb) = frame.point_along(rb, axis);
                let force = element.force_along(axis, uc, vc, ub, vb);
                wb.add_along(rb, axis, force);
                carbody_wrench.add_along(rc, axis, -force);
            }
            // Yaw dampers (Maxwell elements along X), one per side.
            for (k, side) in [-1.0, 1.0].into_iter().enumerate() {
                let i = 2 * b + k;
                let point = [
                    cg_b[0],
                    side * p.yaw_damper.lateral_semi_span,
                    -p.yaw_damper.height,
                ];
                let (rc, rb) = (sub(point, lay.carbody), sub(point, cg_b));
                let committed = self.yaw_damper_force.get(i).copied().unwrap_or(0.0);
                let force = match yaw_decay {
                    None => committed,
                    Some(decay) => {
                        let rate = carbody.point_along(rc, X).1 - frame.point_along(rb, X).1;
                        self.yaw_damper.advance_with_decay(committed, rate, decay)
                    }
                };
                if let Some(t) = s.yaw_damper_trial.get_mut(i) {
                    *t = force;
                }
                wb.add_along(rb, X, force);
                carbody_wrench.add_along(rc, X, -force);
            }
            // Anti-roll bar: a pure roll moment.
            let m = anti_roll_moment(
                p.anti_roll_bar.roll_stiffness,
                carbody.rotation[0],
                frame.rotation[0],
            );
            wb.add_moment([m, 0.0, 0.0]);
            carbody_wrench.add_moment([-m, 0.0, 0.0]);
        }
        // Primary: one spring–damper set per axlebox, axle to frame (no spin torque: the
        // axlebox is a bearing).
        for (w, (axle, cg_w)) in axles.iter().zip(lay.wheelsets).enumerate() {
            let b = BOGIE_OF_WHEELSET[w];
            let (frame, cg_b) = (&bogies[b], lay.bogies[b]);
            for side in [-1.0, 1.0] {
                let point = [cg_w[0], side * p.primary.lateral_semi_span, cg_w[2]];
                let (rw, rb) = (sub(point, cg_w), sub(point, cg_b));
                let (ub, vb) = frame.point(rb);
                let (uw, vw) = axle.point(rw);
                let fw = p.primary.per_axlebox.force_on_b(ub, vb, uw, vw);
                axle_wrench[w].add_at(rw, fw);
                bogie_wrench[b].add_at(rb, neg(fw));
            }
        }

        // 4. Wheel–rail geometry: kinematics of each wheelset relative to its rails.
        let mut states = [WheelsetState::default(); 4];
        let flexible = self.track.is_some();
        for (w, &base) in WHEELSETS.iter().enumerate() {
            let mut irr = self.irregularity[w];
            let mut rail_velocity = [
                speed * self.irregularity_slope[w][2],
                speed * self.irregularity_slope[w][3],
            ];
            if flexible {
                // Slab track: the rail heads move as well (see `slab`).
                let m = self.rail_motion[w];
                irr[0] += m[0].vertical;
                irr[1] += m[1].vertical;
                irr[2] += m[0].lateral;
                irr[3] += m[1].lateral;
                rail_velocity[0] += m[0].lateral_velocity;
                rail_velocity[1] += m[1].lateral_velocity;
            }
            states[w] = WheelsetState {
                kinematics: WheelsetKinematics {
                    forward_speed: speed,
                    longitudinal_velocity: at(v, base),
                    lateral_displacement: at(x, base + 1),
                    lateral_velocity: at(v, base + 1),
                    yaw: at(x, base + 5),
                    yaw_rate: at(v, base + 5),
                    roll_rate: at(v, base + 3),
                    spin_rate: -at(v, base + 4),
                    rail_lateral_displacement: [irr[2], irr[3]],
                    rail_lateral_velocity: rail_velocity,
                },
                vertical_displacement: at(x, base + 2),
                roll: at(x, base + 3),
                rail_vertical: [irr[0], irr[1]],
            };
        }

        // 5–6. Mesh and bearing forces: the four drive units (with their couplings, motor
        // mounts and C-brackets).
        let inputs: [DriveUnitInput; 4] = array4(|w| {
            let base = UNITS[w];
            let wb = WHEELSETS[w] + 4;
            DriveUnitInput {
                q: x.get(base..base + drive_unit::DOF).unwrap_or(&[]),
                qd: v.get(base..base + drive_unit::DOF).unwrap_or(&[]),
                axle: &axles[w],
                axle_rotation: at(x, wb),
                axle_rotation_rate: at(v, wb),
                frame: &bogies[BOGIE_OF_WHEELSET[w]],
                motor_torque: self.motor_torque[w],
            }
        });
        if self.uniform_units {
            DriveUnit::evaluate_four(
                &self.units,
                &inputs,
                &mut s.unit_forces,
                &mut s.unit_reports,
            );
        } else {
            for (w, (unit, i)) in self.units.iter().zip(&inputs).enumerate() {
                unit.evaluate_input(i, &mut s.unit_forces[w], &mut s.unit_reports[w]);
            }
        }
        for w in 0..4 {
            let base = UNITS[w];
            let b = BOGIE_OF_WHEELSET[w];
            let uf = &s.unit_forces[w];
            if let Some(own) = f.get_mut(base..base + drive_unit::DOF) {
                own.copy_from_slice(&uf.own);
            }
            let aw = &mut axle_wrench[w];
            for i in 0..3 {
                aw.force[i] += uf.axle.force[i];
            }
            aw.moment[0] += uf.axle.moment[0];
            aw.moment[2] += uf.axle.moment[2];
            spin_torque[w] += uf.axle.moment[1];
            let fw = &mut bogie_wrench[b];
            for i in 0..3 {
                fw.force[i] += uf.frame.force[i];
                fw.moment[i] += uf.frame.moment[i];
            }
        }

        // 7. Wheel–rail forces.
        let mut traction = 0.0;
        for (w, state) in states.iter().enumerate() {
            let c: WheelsetContactForces =
                wheelset_forces(&self.contact, state, self.friction, !self.static_mode);
            let aw = &mut axle_wrench[w];
            for i in 0..3 {
                aw.force[i] += c.axle.force[i];
            }
            aw.moment[0] += c.axle.moment[0];
            aw.moment[2] += c.axle.moment[2];
            spin_torque[w] += c.axle.moment[1];
            traction += c.axle.force[0];
            s.wheels[w] = c.wheels;
        }

        // 8. Accelerations: assemble the generalized forces. The net longitudinal force
        // (traction minus resistance) on the total mass is the acceleration a of the car's
        // centre of mass; every X coordinate gets −m_i·a, so the car's centre of mass keeps the
        // reference frame's speed. Free mode: the frame accelerates by a (dv/dt = a).
        // Prescribed mode: the frame does not (v held; resistance is 0), and −m_i·a is the
        // uniform body force that holds the speed (as a grade or the rest of the train would).
        let a_net = if self.static_mode {
            0.0
        } else {
            (traction + resistance) / (self.total_mass + self.extra_mass)
        };
        let a_ref = match self.speed_mode {
            SpeedMode::Free => a_net,
            SpeedMode::Prescribed => 0.0,
        };
        s.reference_acceleration = a_ref;
        let add6 = |f: &mut [f64; STATE], base: usize, g: [f64; 6]| {
            if let Some(slot) = f.get_mut(base..base + 6) {
                for (a, b) in slot.iter_mut().zip(g) {
                    *a += b;
                }
            }
        };
        add6(f, CARBODY, carbody_wrench.as_array());
        for (b, &base) in BOGIES.iter().enumerate() {
            add6(f, base, bogie_wrench[b].as_array());
        }
        for (w, &base) in WHEELSETS.iter().enumerate() {
            let aw = &axle_wrench[w];
            add6(
                f,
                base,
                [
                    aw.force[0],
                    aw.force[1],
                    aw.force[2],
                    aw.moment[0],
                    spin_torque[w],
                    aw.moment[2],
                ],
            );
        }
        let mass = |i: usize| self.masses.get(i).copied().unwrap_or(f64::NAN);
        f[DISTANCE] = a_ref * mass(DISTANCE);
        // The longitudinal body force on every X coordinate (see above).
        if a_net != 0.0 {
            for &i in &LONGITUDINAL {
                f[i] -= mass(i) * a_net;
            }
            // The rest of the train (extra mass) pulls on the carbody through the coupler.
            f[CARBODY + X] -= self.extra_mass * a_net;
        }
        // The running resistance acts on the car (at the carbody's centre of mass): without it
        // the car's coordinates would carry a net force −R and drift ahead of the frame.
        f[CARBODY + X] += resistance;
    }

    /// Samples the irregularity at each wheelset's track position s + offset_k [m] (sources
    /// other than the FMU inputs; those are read once per communication step). No allocation.
    pub(crate) fn update_track(&mut self, distance: f64) -> Result<(), ModelError> {
        for ((irr, slope), offset) in self
            .irregularity
            .iter_mut()
            .zip(self.irregularity_slope.iter_mut())
            .zip(self.track_offsets)
        {
            if let Some(sample) = self.irregularity_source.sample(distance + offset)? {
                *irr = sample.value.to_array();
                *slope = sample.slope.to_array();
            }
        }
        Ok(())
    }

    /// The motor torques for this communication step from `traction.mode` [N·m]: `inputs`
    /// are the four motorK.torque inputs, `notch` the traction.notch input, `speed` v [m/s].
    pub(crate) fn set_traction_torques(
        &mut self,
        inputs: [f64; 4],
        notch: f64,
        speed: f64,
    ) -> Result<(), ModelError> {
        for (k, (t, input)) in self.motor_torque.iter_mut().zip(inputs).enumerate() {
            *t = self
                .traction
                .torque(self.traction_mode, input, notch, speed)
                .map_err(|e| ModelError(format!("input 'motor{}.torque': {e}", k + 1)))?;
        }
        Ok(())
    }

    /// Commits the trial yaw-damper forces of the last evaluation (after a successful substep),
    /// and on slab track the lagged wheel–rail loads.
    pub(crate) fn commit_substep(&mut self) {
        self.yaw_damper_force = self.scratch.yaw_damper_trial;
        if let Some(track) = self.track.as_mut() {
            track.commit();
        }
    }

    /// Lateral displacement of each rail head under each wheelset (irregularity plus, on slab
    /// track, the rail's motion) [m], left then right.
    pub(crate) fn rail_lateral(&self) -> [[f64; 2]; 4] {
        std::array::from_fn(|w| {
            let irr = self.irregularity[w];
            let m = self.rail_motion[w];
            [irr[2] + m[0].lateral, irr[3] + m[1].lateral]
        })
    }

    /// Slab track: the car's forces at the car state (`xc`, `vc`) with the rails of the track
    /// state (`xt`, `vt`) under the wheels, then the wheel–rail loads handed to the track. On
    /// rigid track just the car's forces. Allocation-free.
    pub(crate) fn coupled_forces(
        &mut self,
        xc: &[f64],
        vc: &[f64],
        xt: &[f64],
        vt: &[f64],
        f: &mut [f64; STATE],
    ) -> Result<(), ModelError> {
        let distance = xc.get(DISTANCE).copied().unwrap_or(f64::NAN);
        let speed = vc.get(DISTANCE).copied().unwrap_or(f64::NAN);
        if let Some(track) = self.track.as_mut() {
            track.rail_motion(
                xt,
                vt,
                distance,
                &self.track_offsets,
                speed,
                &mut self.rail_motion,
            )?;
        }
        self.forces(xc, vc, f);
        if self.track.is_some() {
            let lateral = WHEELSETS.map(|w| xc.get(w + Y).copied().unwrap_or(f64::NAN));
            let rails = self.rail_lateral();
            let wheels = self.scratch.wheels;
            if let Some(track) = self.track.as_mut() {
                track.set_loads(&wheels, &lateral, &rails)?;
            }
        }
        Ok(())
    }

    /// The C-bracket sag of drive unit `w`: the frame's displacement minus the axle's at the
    /// bracket (the bracket's zero-force installation offset on the loaded car) [m].
    pub(crate) fn bracket_sag(&self, w: usize, x: &[f64]) -> [f64; 3] {
        let zeros = [0.0; STATE];
        let (Some(unit), Some(&b), Some(&ws)) = (
            self.units.get(w),
            BOGIE_OF_WHEELSET.get(w),
            WHEELSETS.get(w),
        ) else {
            return [0.0; 3];
        };
        let frame = rigid_motion(x, &zeros, BOGIES[b]);
        let axle = axle_motion(x, &zeros, ws);
        let (uf, _) = frame.point(unit.bracket_in_frame());
        let (ua, _) = axle.point([
            unit.params().c_bracket_offset_x,
            unit.params().gear_lateral_offset,
            0.0,
        ]);
        sub(uf, ua)
    }
}

/// The car's and the track's parts of a composite state vector.
pub(crate) fn split_state(s: &[f64]) -> (&[f64], &[f64]) {
    s.split_at(STATE.min(s.len()))
}

impl SecondOrderSystem for System {
    type Error = ModelError;

    fn accelerations(
        &mut self,
        t: f64,
        x: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), ModelError> {
        self.update_track(x.get(DISTANCE).copied().unwrap_or(f64::NAN))?;
        let mut f = [0.0; STATE];
        if self.track.is_none() {
            self.forces(x, v, &mut f);
            for ((ai, fi), m) in a.iter_mut().zip(f.iter()).zip(self.masses.iter()) {
                *ai = fi / m;
            }
            return Ok(());
        }
        // Slab track: one composite state [car | track] (see `slab`).
        let ((xc, xt), (vc, vt)) = (split_state(x), split_state(v));
        self.coupled_forces(xc, vc, xt, vt, &mut f)?;
        let (ac, at) = a.split_at_mut(STATE.min(a.len()));
        for ((ai, fi), m) in ac.iter_mut().zip(f.iter()).zip(self.masses.iter()) {
            *ai = fi / m;
        }
        if let Some(track) = self.track.as_mut() {
            track.accelerations(t, xt, vt, at)?;
        }
        Ok(())
    }
}
