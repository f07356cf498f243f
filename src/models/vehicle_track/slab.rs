//! The car's coupling to the flexible slab track ([`crate::track::SlabTrack`], issue 5).
//!
//! # One composite Zhai system
//!
//! The car's 91 coordinates and the track's modal coordinates are one state vector
//! `[car (STATE) | track (dof_count)]` advanced by one [`crate::integrator::ZhaiIntegrator`].
//! Zhai's predictor for X and V uses only past accelerations, so every coordinate of car and
//! track is predicted first; then one acceleration call ([`super::system::System`]'s
//! `accelerations`) evaluates, with both predicted states:
//! 1. the rails at the eight contact points ([`SlabTrack::evaluate_contacts`]);
//! 2. the car's forces with the rail heads displaced by irregularity + rail motion
//!    ([`RailMotion`]);
//! 3. the wheel–rail forces as [`ContactLoad`]s on the rails ([`SlabTrack::set_contact_loads`]);
//! 4. the track's accelerations ([`SlabTrack::accelerations`]).
//!
//! This is exactly the lockstep of two Zhai blocks (the method is explicit and the same ψ, φ
//! and step apply to both), with one history and one FMU state. On rigid track the integrator
//! has STATE coordinates and this module is not used.
//!
//! # Contact kinematics and loads
//!
//! Wheel k = (wheelset w, side) contacts its rail at the track position s + d_w (the
//! irregularity's sampling point). Of the rail's motion at that point (w, v, θ and rates, slopes)
//! the wheel sees, added to the irregularity: the vertical displacement at the contact
//! w + r_y·θ (r_y the contact's lateral distance from the rail's centre line, +Y), the head's
//! lateral displacement v + h·θ (h the height of the rail head above the rail's axis) and its
//! lateral velocity as the moving contact sees it, v̇ + h·θ̇ + V·∂v/∂x. The load on the rail
//! is the opposite of the rail's force on the wheel: vertical P = `vertical_force` (+ down),
//! lateral −Q, and the moment about the rail's axis r_y·P + h·(−Q), consistent with those
//! kinematics (virtual work). The longitudinal creep force has no rail coordinate to act on.
//!
//! # Residual flexibility of the truncated modes: not added (decision)
//!
//! The modal rail leaves out the static flexibility of the modes above the truncation,
//! R = [`SlabTrack::residual_flexibility`]: 4.5e-11 m/N vertically for the defaults, about 5 %
//! of the Hertz contact's compliance at 70 kN (lateral 5.2e-11 m/N, torsion 7.2e-8 rad/(N·m)).
//! It is not put in series with the contact, for two measured reasons:
//! - it does not matter at the default truncation: raising the rail cut-off and the
//!   modes-per-support floor by 50 % changes the RMS wheel–rail and bearing-1 forces at
//!   300 km/h by +0.04 % and +0.28 % (test `raising_the_rail_cut_off_by_half_…`, 64 supports), so the
//!   default mode count (4.5 per support) already resolves the contact's local rail flexibility;
//! - the explicit way to add it (the rail displaced by R·F of the previous substep, keeping
//!   the Hertz law explicit) was tried: vertically it left a period-2 (Nyquist) oscillation of
//!   ±30 N in the wheel load at Δt = 1e-5 s on a car at rest, and with the lateral and torsion
//!   residuals ±270 N; the correct form is an implicit series solve inside the contact law
//!   (δ = G·P^(2/3) + R·P per patch), left for a change of `models::wheelset`.
//!
//! The contact arms r_y used in the vertical kinematics are those of the last accepted substep
//! (a slowly varying geometric quantity; the loads use the current ones) and are part of the
//! FMU state.
//!
//! # Moving window
//!
//! After every accepted substep the car's centre s + mean(d_w) is compared with the window
//! ([`SlabTrack::window_shift_due`]); when due, [`SlabTrack::shift_window`] moves it one slab
//! pitch ahead, re-projecting X, V, A and A_{n−1} of the track's coordinates in the integrator
//! and restoring the rail's displacement and velocity at the eight contacts exactly.
//!
//! # FMU state
//!
//! The track's coordinates live in the integrator's state. [`SlabCoupling`] serializes its
//! parameters, window origin, lagged loads and arms, and the last fastener force; reading a
//! state rebuilds the [`SlabTrack`] from them (its other fields are per-substep buffers).

use crate::fmi::model::ModelError;
use crate::models::wheelset::WheelReport;
use crate::track::slab_track::ResidualFlexibility;
use crate::track::{ContactLoad, RailPointState, RailSide, SlabTrack, TrackError, TrackParams};
use serde::{Deserialize, Serialize};

/// Wheel–rail contacts: 4 wheelsets × 2 wheels, index 2·w + side (left 0, right 1).
pub const CONTACTS: usize = 8;

/// CHN60 rail height [m]: 176 mm (data/chn60_rail.json); the head's running surface is this
/// minus the rail's `foot_depth` (centroid height, 81 mm) above the rail's axis.
pub const RAIL_HEIGHT: f64 = 0.176;

/// What one wheel sees of its rail beyond the irregularity.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RailMotion {
    /// Rail displacement at the contact, + down [m].
    pub vertical: f64,
    /// Lateral displacement of the rail head, + right [m].
    pub lateral: f64,
    /// Lateral velocity of the rail head under the moving contact [m/s].
    pub lateral_velocity: f64,
}

/// Maps a track-library error to a model error naming the FMU variable (`track.` + the
/// library's parameter name, which is how the XML names the tunable ones).
pub(crate) fn track_error(e: TrackError) -> ModelError {
    match e {
        TrackError::InvalidParameter {
            name,
            value,
            expected,
        } => ModelError::parameter(&format!("track.{name}"), value, expected),
        other => ModelError(format!("slab track: {other}")),
    }
}

fn rail_of(side: usize) -> RailSide {
    if side == 0 {
        RailSide::Left
    } else {
        RailSide::Right
    }
}

fn side_sign(side: usize) -> f64 {
    if side == 0 {
        -1.0
    } else {
        1.0
    }
}

/// The serialized form of [`SlabCoupling`].
#[derive(Clone, Serialize, Deserialize)]
pub struct SlabSnapshot {
    params: TrackParams,
    origin: f64,
    committed: [ContactLoad; CONTACTS],
    committed_arm: [f64; CONTACTS],
    fastener_force_max: f64,
}

/// The slab track and the per-substep coupling data (see the module documentation).
#[derive(Clone)]
pub struct SlabCoupling {
    track: SlabTrack,
    residual: ResidualFlexibility,
    head_height: f64,
    rail_offset: f64,
    points: [(RailSide, f64); CONTACTS],
    rail: [RailPointState; CONTACTS],
    /// Loads of the current evaluation (the trial).
    loads: [ContactLoad; CONTACTS],
    arm: [f64; CONTACTS],
    /// Loads and arms of the last accepted substep (the arms enter the next kinematics).
    committed: [ContactLoad; CONTACTS],
    committed_arm: [f64; CONTACTS],
    /// Largest |vertical pad force| of the last accepted substep [N].
    fastener_force_max: f64,
}

fn zero_loads() -> [ContactLoad; CONTACTS] {
    std::array::from_fn(|i| ContactLoad {
        rail: rail_of(i % 2),
        position: 0.0,
        vertical_force: 0.0,
        lateral_force: 0.0,
        roll_moment: 0.0,
    })
}

impl SlabCoupling {
    /// A track of `params` whose window is centred on the car's centre `centre` [m].
    pub fn new(params: &TrackParams, centre: f64) -> Result<Self, ModelError> {
        // Validate before the window length is used.
        params.validate().map_err(track_error)?;
        let length = params.window.support_count as f64 * params.fastener.spacing;
        let track = SlabTrack::new(params, centre - 0.5 * length).map_err(track_error)?;
        Ok(Self::with_track(track))
    }

    fn with_track(track: SlabTrack) -> Self {
        let p = track.params();
        let head_height = RAIL_HEIGHT - p.rail.foot_depth;
        let rail_offset = p.slab.rail_offset;
        let residual = track.residual_flexibility();
        SlabCoupling {
            track,
            residual,
            head_height,
            rail_offset,
            points: std::array::from_fn(|i| (rail_of(i % 2), 0.0)),
            rail: [RailPointState::default(); CONTACTS],
            loads: zero_loads(),
            arm: [0.0; CONTACTS],
            committed: zero_loads(),
            committed_arm: [0.0; CONTACTS],
            fastener_force_max: 0.0,
        }
    }

    /// The track block.
    pub fn track(&self) -> &SlabTrack {
        &self.track
    }

    /// Number of track coordinates.
    pub fn dof_count(&self) -> usize {
        self.track.dof_count()
    }

    /// The residual flexibility of the truncated rail modes at a point (reported, not applied:
    /// see the module documentation).
    pub fn residual_flexibility(&self) -> ResidualFlexibility {
        self.residual
    }

    /// Largest |vertical pad force| at the last accepted substep [N].
    pub fn fastener_force_max(&self) -> f64 {
        self.fastener_force_max
    }

    /// The rail's motion at contact `i` (2·w + side) from the last evaluation.
    pub fn rail_state(&self, i: usize) -> RailPointState {
        self.rail.get(i).copied().unwrap_or_default()
    }

    /// The contact points at travelled distance `distance` [m] (wheelset w at s + d_w).
    fn place(&mut self, distance: f64, offsets: &[f64; 4]) {
        for (i, p) in self.points.iter_mut().enumerate() {
            *p = (rail_of(i % 2), distance + offsets[i / 2]);
        }
    }

    /// Evaluates the rails at the contacts for track positions `x`, velocities `v` and fills
    /// `motion` (per wheelset, left then right) with what each wheel sees (the roll's share at
    /// the contact with the committed arms r_y). `speed` V [m/s]. No allocation.
    pub fn rail_motion(
        &mut self,
        x: &[f64],
        v: &[f64],
        distance: f64,
        offsets: &[f64; 4],
        speed: f64,
        motion: &mut [[RailMotion; 2]; 4],
    ) -> Result<(), ModelError> {
        self.place(distance, offsets);
        self.track
            .evaluate_contacts(x, v, &self.points, &mut self.rail)
            .map_err(track_error)?;
        let h = self.head_height;
        for (i, (rail, arm)) in self.rail.iter().zip(&self.committed_arm).enumerate() {
            let roll = rail.roll_angle;
            if let Some(m) = motion.get_mut(i / 2).and_then(|w| w.get_mut(i % 2)) {
                *m = RailMotion {
                    vertical: rail.vertical_displacement + arm * roll,
                    lateral: rail.lateral_displacement + h * roll,
                    lateral_velocity: rail.lateral_velocity
                        + h * rail.roll_rate
                        + speed * rail.lateral_slope,
                };
            }
        }
        Ok(())
    }

    /// Turns the wheels' reports into loads on the rails (the trial of this evaluation) and
    /// hands them to the track. `wheelset_lateral` Y_w [m]; `rail_lateral` the total lateral
    /// displacement of each rail head under each wheelset (irregularity + motion) [m].
    pub fn set_loads(
        &mut self,
        wheels: &[[WheelReport; 2]; 4],
        wheelset_lateral: &[f64; 4],
        rail_lateral: &[[f64; 2]; 4],
    ) -> Result<(), ModelError> {
        let h = self.head_height;
        for (i, (load, arm)) in self.loads.iter_mut().zip(self.arm.iter_mut()).enumerate() {
            let (w, side) = (i / 2, i % 2);
            let report = wheels[w][side];
            let rail_centre = side_sign(side) * self.rail_offset + rail_lateral[w][side];
            *arm = wheelset_lateral[w] + report.contact_lateral_offset - rail_centre;
            let (vertical, lateral) = (report.vertical_force, -report.lateral_force);
            *load = ContactLoad {
                rail: self.points[i].0,
                position: self.points[i].1,
                vertical_force: vertical,
                lateral_force: lateral,
                roll_moment: *arm * vertical + h * lateral,
            };
        }
        self.track
            .set_contact_loads(&self.loads)
            .map_err(track_error)
    }

    /// The track's accelerations with the loads of [`Self::set_loads`].
    pub fn accelerations(
        &mut self,
        t: f64,
        x: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), ModelError> {
        self.track.accelerations(t, x, v, a).map_err(track_error)
    }

    /// After an accepted substep: the trial loads become the lagged ones.
    pub fn commit(&mut self) {
        self.committed = self.loads;
        self.committed_arm = self.arm;
        self.fastener_force_max = self.track.fastener_force_max();
    }

    /// Static deflection of the track under the trial loads (set by [`Self::set_loads`]) into
    /// `x`, and commits them. Allocates (initialization only).
    pub fn static_deflection(&mut self, x: &mut [f64]) -> Result<(), ModelError> {
        self.track
            .static_deflection(x, 1e-11, 20_000)
            .map_err(track_error)?;
        self.committed = self.loads;
        self.committed_arm = self.arm;
        Ok(())
    }

    /// Moves the window one slab pitch ahead when the car's centre `centre` [m] is due, on the
    /// track's parts of the integrator's X, V, A, A_{n−1}, keeping the rail under the eight
    /// contacts at `distance` [m]. Returns whether it moved.
    #[allow(clippy::too_many_arguments)]
    pub fn shift_if_due(
        &mut self,
        centre: f64,
        distance: f64,
        offsets: &[f64; 4],
        x: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        a_prev: &mut [f64],
    ) -> Result<bool, ModelError> {
        if !self.track.window_shift_due(centre) {
            return Ok(false);
        }
        self.place(distance, offsets);
        self.track
            .shift_window(x, v, a, a_prev, &self.points)
            .map_err(track_error)?;
        Ok(true)
    }

    /// Vertical acceleration of the slab under wheelset `w` [m/s²]: the mean over the two rail
    /// lines at its track position, from the track's accelerations `a` (0 over a slab joint).
    pub fn slab_acceleration(&self, a: &[f64], position: f64) -> Result<f64, ModelError> {
        let y = self.rail_offset;
        let left = self
            .track
            .slab_vertical_at(a, position, -y)
            .map_err(track_error)?;
        let right = self
            .track
            .slab_vertical_at(a, position, y)
            .map_err(track_error)?;
        Ok(0.5 * (left + right))
    }
}

/// The wheelset index of the leading wheelset (for `slab.acc_z`).
pub const LEADING: usize = 0;

impl TryFrom<SlabSnapshot> for SlabCoupling {
    type Error = String;
    fn try_from(s: SlabSnapshot) -> Result<Self, String> {
        let mut track = SlabTrack::new(&s.params, s.origin).map_err(|e| e.to_string())?;
        // The restored track holds the saved loads too (the next substep replaces them), so that
        // it is the saved track in every field, and its load vector has room for them in every
        // clone fmi2SetFMUstate makes.
        if s.committed
            .iter()
            .all(|l| (s.origin..=s.origin + track.window_length()).contains(&l.position))
        {
            track
                .set_contact_loads(&s.committed)
                .map_err(|e| e.to_string())?;
        }
        let mut c = SlabCoupling::with_track(track);
        c.committed = s.committed;
        c.committed_arm = s.committed_arm;
        c.loads = s.committed;
        c.arm = s.committed_arm;
        c.fastener_force_max = s.fastener_force_max;
        Ok(c)
    }
}

impl Serialize for SlabCoupling {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        SlabSnapshot {
            params: *self.track.params(),
            origin: self.track.origin(),
            committed: self.committed,
            committed_arm: self.committed_arm,
            fastener_force_max: self.fastener_force_max,
        }
        .serialize(serializer)
    }
}

impl<'de> Deserialize<'de> for SlabCoupling {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let snapshot = SlabSnapshot::deserialize(deserializer)?;
        SlabCoupling::try_from(snapshot).map_err(serde::de::Error::custom)
    }
}
