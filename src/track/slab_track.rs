//! The assembled slab track: two modal Timoshenko rails, discrete pads, Ritz-plate slabs on CA
//! mortar, as one second-order block for Zhai's explicit integrator.
//!
//! # Degrees of freedom (positions vector, in this order)
//!
//! For the left rail, then the right rail: q_w,k (vertical deflection, K_v, [m·√m]),
//! p_w,k (vertical bending rotation, K_v), q_v,k (lateral deflection, K_l), p_v,k (lateral
//! bending rotation, K_l), r_k (torsion, K_t); the physical fields are w(x) = Σ q_w,k·Y_k(x) with
//! Y_k = √(2/L)·sin(kπx/L), ψ(x) = Σ p_k·√(2/L)·cos(kπx/L). Then for each slab (rear first): its
//! plate-mode coordinates c_i [m] (mode shapes of unit mean square), its lateral displacement
//! Y_s [m] and yaw ψ_s [rad]. Masses are diagonal: ρA, ρI_y, ρA, ρI_z, ρI_0; ρh·l·b; m_s, J_s.
//!
//! # Signs
//!
//! w and the vertical forces point down (+Z), v and the lateral forces to the right (+Y), the rail
//! roll θ and moments about +X (X forward: +θ moves the right side of the section down). Slopes
//! are ∂w/∂x, ∂v/∂x. A [`ContactLoad`] is the force the wheel exerts **on the rail**, at the rail's
//! axis, with its moment about the rail axis. Displacements are measured from the equilibrium
//! under self-weight (the model is linear, so gravity of rail and slab drops out).
//!
//! # Rail pads
//!
//! At support j (x_j = (j + ½)·d) under rail r: vertical force on the rail
//! F_z = −k_v·(w_j − z_s) − c_v·(ẇ_j − ż_s); lateral force at the rail foot, a depth e_f below the
//! axis, F_y = −k_l·(u_j − y_s) − c_l·(u̇_j − ẏ_s) with u = v − e_f·θ; pad moment on the rail
//! M = −k_t·θ_j − c_t·θ̇_j − e_f·F_y, where k_t = k_v·b_f²/12 is the rotational stiffness of a
//! uniform pad of width b_f (likewise c_t); the slab's roll under the pad is neglected. Each pad
//! spreads its force uniformly over its length b_p along the rail (and feels the rail's mean
//! displacement there), which weights mode k by sinc(a_k·b_p/2). Because the
//! pad constants are the same at every support, k·w_j + c·ẇ_j is one DST-III of the modal
//! combination k·q + c·q̇, and the modal loads of the pad forces are one DST-II: 3 fields × 2
//! rails × 2 directions = 6 real transforms = 6 complex FFTs of length N (two rails per FFT).
//!
//! # Moving window
//!
//! The window [origin, origin + L] holds N supports and N/n_seat whole slabs. When the vehicle's
//! centre has moved half a slab pitch P past the window centre, [`SlabTrack::shift_window`] moves
//! the window forward by exactly P: slab s takes the state of slab s + 1 (a new slab enters at
//! rest ahead), and every rail field is re-projected, f_new(x) = f_old(x + P) on [0, L − P] and
//! 0 ahead, onto the same sine (or cosine) modes, with the closed-form overlap integrals (no
//! stored matrix). The re-projection is applied to X, V, A and A_{n−1} of the integrator, so the
//! shifted state is the same track seen from a window P further on; under the wheels (≥ 7.6 m
//! from either end for the default) nothing changes but the truncation of the modal series.
//! The cost of a shift is ~2·(2K_v² + 2K_l² + K_t²) multiply–adds, once per P/v. The L²
//! re-projection loses the part of the shifted field above the cut-off (~1e-6 of the deflection
//! with the default mode counts); the displacement and velocity at the contacts passed to the
//! shift are then restored exactly, so a wheel sees no step.
//!
//! # Coupling per substep (for the vehicle)
//!
//! Inside the vehicle's `accelerations(t, X, V, A)`, with the track's slice of X and V:
//! 1. [`SlabTrack::evaluate_contacts`] at the contact points (rail, absolute X) → w, ẇ, ∂w/∂x,
//!    v, v̇, ∂v/∂x, θ, θ̇ of the rail at each contact;
//! 2. the vehicle computes the wheel–rail forces (adding [`SlabTrack::residual_flexibility`] in
//!    series with each contact spring if it wants the truncated modes' static flexibility);
//! 3. [`SlabTrack::set_contact_loads`] with the forces on the rail (same order and positions);
//! 4. [`SlabTrack::accelerations`] on the track's slice of A.
//!
//! After each accepted substep (or each communication step) the vehicle calls
//! [`SlabTrack::window_shift_due`] with its centre position and, when due,
//! [`SlabTrack::shift_window`] on the track's slices of X, V, A, A_{n−1} with its contacts. The
//! stable step is [`SlabTrack::max_stable_step`] (1.34e-5 s for the defaults).
//!
//! # Cost per substep
//!
//! Measured with `benches/slab_track.rs` (one substep as the vehicle drives it: Zhai update of
//! every track DOF, `evaluate_contacts` + `set_contact_loads` for 8 wheel–rail contacts moving
//! at 300 km/h, `accelerations`), as callgrind instruction counts, which do not move with
//! machine load (`VTCD_BENCH_PART=default VTCD_BENCH_CONFIG=N,floor,cutoff valgrind
//! --tool=callgrind target/release/deps/slab_track-*`, ZhaiIntegrator::step inclusive / 4000;
//! the configuration's floor applies to all three field groups), on an AVX2 CPU, this round
//! against the previous one (same binary recipe, same session):
//!
//! | N (L)         | 2 kHz only (1.5/support) | 4.5/support        |
//! |---------------|--------------------------|--------------------|
//! | 64 (40.3 m)   | 78.0 k (was 107 k)       | 107.0 k (was 139 k) |
//! | 128 (80.5 m)  |                          | 199.7 k (was 263 k) |
//! | 256 (161 m)   |                          | 388.3 k (was 582 k) |
//!
//! The default (N = 64; floors 4.5 vertical, 3.5 lateral, 4.5 torsion): **103.1 k** (134.5 k
//! before this round, 288 k before the one before); the track alone runs 8.35 µs per substep
//! against 10.0 µs before (best of 20 runs of 2000 substeps, `VTCD_BENCH_PART=default
//! VTCD_BENCH_REPEAT=20`, both binaries alternated). Of the 103.1 k: `accelerations` 62 % (the
//! transforms with their packing ≈ 15 %, the slab seats ≈ 11 %, the rest the rail forces, pad
//! combinations, fold/unfold and the wheel loads), `evaluate_contacts` 23 %, the Zhai predictor
//! 14 %. A window shift (O(K²), about 2 ms) comes every 6038 substeps at 300 km/h.
//!
//! Where the time went, all bit-identical to the portable build and to the previous code:
//! AVX2 builds of the hot loops chosen at run time ([`super::simd`]; hand-written where the
//! compiler does not vectorise lane-wise: the contact sums, the slab seat sums, the FFT
//! butterflies); the slab seats four to a lane group (seat sums from a [group][mode][lane]
//! table, the pad forces of all N supports of a rail in one pass, the reactions 32 modes at a
//! time in registers); the wheel loads two pairs per pass with M⁻¹ applied at each entry's last
//! write (no separate M⁻¹ pass); the modes at a wheelset's position filled once, straight into
//! the load row both rails use, with the slope factor applied as they are stored; the torsion
//! sums of q and q̇ in one pass; the DST-II packing at bit-reversed indices (no swap pass) and
//! the butterfly stages in one AVX2 call per transform.

use super::params::TrackParams;
use super::rail::{TimoshenkoBending, Torsion};
use super::simd::Kernel;
use super::sine_transform::{fold_add, unfold_add, SineTransform};
use super::slab::{PlateSpec, SlabModes};
use super::TrackError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which rail.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum RailSide {
    /// Left rail, at −Y.
    Left,
    /// Right rail, at +Y.
    Right,
}

impl RailSide {
    fn index(self) -> usize {
        match self {
            Self::Left => 0,
            Self::Right => 1,
        }
    }
}

/// What the wheel exerts on one rail at one contact point in one substep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactLoad {
    /// Which rail.
    pub rail: RailSide,
    /// Absolute track position X of the contact [m].
    pub position: f64,
    /// Vertical force on the rail, + down [N].
    pub vertical_force: f64,
    /// Lateral force on the rail, + to the right (+Y) [N].
    pub lateral_force: f64,
    /// Moment on the rail about its axis, + about +X [N·m].
    pub roll_moment: f64,
}

/// The rail's motion at one point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RailPointState {
    /// w, vertical displacement, + down [m].
    pub vertical_displacement: f64,
    /// ẇ [m/s].
    pub vertical_velocity: f64,
    /// ∂w/∂x [-].
    pub vertical_slope: f64,
    /// v, lateral displacement, + right [m].
    pub lateral_displacement: f64,
    /// v̇ [m/s].
    pub lateral_velocity: f64,
    /// ∂v/∂x [-].
    pub lateral_slope: f64,
    /// θ, roll of the rail section about +X [rad].
    pub roll_angle: f64,
    /// θ̇ [rad/s].
    pub roll_rate: f64,
}

/// Mechanical energy of the track by part [J].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrackEnergy {
    /// Kinetic energy of rails and slabs [J].
    pub kinetic: f64,
    /// Bending, shear and torsion strain energy of the rails [J].
    pub rail_strain: f64,
    /// Elastic energy of the pads [J].
    pub fastener: f64,
    /// Plate strain energy of the slabs [J].
    pub slab_strain: f64,
    /// Elastic energy of the CA mortar [J].
    pub foundation: f64,
}

impl TrackEnergy {
    /// Sum of all parts [J].
    pub fn total(&self) -> f64 {
        self.kinetic + self.rail_strain + self.fastener + self.slab_strain + self.foundation
    }
}

/// Static flexibility of the rail modes above the truncation at a point load (the residual the
/// modal series leaves out), R = (1/L)·Σ_{k>K} 1/K_k with K_k the static modal stiffness
/// (κGA·EI·a⁴/(EI·a² + κGA) in bending, GK·a² in torsion) and sin² averaged to ½. In series with
/// the wheel–rail contact spring it restores the rail's local (shear) flexibility under a wheel:
/// the truncated Timoshenko point flexibility converges only as 1/K.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ResidualFlexibility {
    /// Vertical [m/N].
    pub vertical: f64,
    /// Lateral [m/N].
    pub lateral: f64,
    /// Roll [rad/(N·m)].
    pub torsion: f64,
}

fn residual_sum(length: f64, from: usize, stiffness: impl Fn(f64) -> f64, shear: f64) -> f64 {
    // Explicit sum over 64·from further modes, then the asymptotic tail Σ_{k>M} L²/(π²·S·k²)
    // ≈ L²/(π²·S·M) with S the asymptotic stiffness per a² (κGA, or GK).
    let end = 64 * from.max(1) + from;
    let mut sum = 0.0;
    for k in (from + 1)..=end {
        let a = k as f64 * PI / length;
        sum += 1.0 / stiffness(a);
    }
    sum += length * length / (PI * PI * shear * end as f64);
    sum / length
}

/// Number of modes of each rail field and of each slab.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModeCounts {
    /// K_v, vertical bending modes per rail.
    pub vertical: usize,
    /// K_l, lateral bending modes per rail.
    pub lateral: usize,
    /// K_t, torsion modes per rail.
    pub torsion: usize,
    /// Plate modes per slab.
    pub slab: usize,
}

/// Per-rail field buffers of length N: [rail][field] with fields vertical, lateral foot, torsion.
type FieldBuffers = [[Vec<f64>; 3]; 2];

fn field_buffers(n: usize) -> FieldBuffers {
    [
        [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
        [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
    ]
}

/// The slab track block (see the module documentation).
#[derive(Clone, Debug)]
pub struct SlabTrack {
    params: TrackParams,
    n: usize,
    length: f64,
    spacing: f64,
    pitch: f64,
    slab_count: usize,
    seats: usize,
    counts: ModeCounts,
    vertical: TimoshenkoBending,
    lateral: TimoshenkoBending,
    torsion: Torsion,
    pad_torsion_stiffness: f64,
    pad_torsion_damping: f64,
    wavenumber: Vec<f64>,
    /// sinc(a_k·b_p/2), the pad-length weight of mode k at a pad (uniform pad pressure).
    pad_weight: Vec<f64>,
    /// Per bending plane (vertical, lateral) and mode: κGA·a², κGA·a, EI·a² + κGA, so that
    /// f_q = −(κGA·a²)·q + (κGA·a)·p and f_p = (κGA·a)·q − (EI·a² + κGA)·p.
    bending_coefficients: [[Vec<f64>; 3]; 2],
    /// GK·a² per torsion mode.
    torsion_coefficient: Vec<f64>,
    /// One field's per-mode pad combination before folding (length K_max).
    mode_scratch: Vec<f64>,
    mass: Vec<f64>,
    inverse_mass: Vec<f64>,
    rail_dofs: usize,
    slab_dofs: usize,
    slab_start: usize,
    slab_modes: SlabModes,
    slab_modal_stiffness: Vec<f64>,
    slab_modal_damping: f64,
    slab_lateral_stiffness: f64,
    slab_lateral_damping: f64,
    slab_yaw_stiffness: f64,
    slab_yaw_damping: f64,
    /// Seat positions relative to the slab centre [m].
    seat_offset: Vec<f64>,
    transform: SineTransform,
    combination: FieldBuffers,
    at_support: FieldBuffers,
    support_force: FieldBuffers,
    modal_load: FieldBuffers,
    loads: Vec<ContactLoad>,
    load_count: usize,
    origin: f64,
    fastener_force_max: f64,
    shift_in: Vec<Vec<f64>>,
    shift_out: Vec<Vec<f64>>,
    shift_sine: Vec<f64>,
    shift_cosine: Vec<f64>,
    /// 1/(π·m), m = 0..=2·K_max (m = 0 unused), for the overlap integrals of a shift.
    shift_reciprocal: Vec<f64>,
    /// Rail values (x and v of w, v, θ) at the preserved contacts before a shift.
    shift_before: Vec<[f64; 6]>,
    /// Y_k at each preserved contact after a shift, row-major [contact][mode].
    shift_modes: Vec<f64>,
    shift_gram: Vec<f64>,
    shift_rhs: Vec<f64>,
    /// k_v·c_i + c_v·ċ_i of one slab's modes.
    slab_mode_combination: Vec<f64>,
    /// The slab's seat mode values regrouped four seats to a lane group for [`seat_sums`]:
    /// [group][mode][lane], seat r = 4·group + lane (rail-major, zero past the last seat).
    seat_lanes: Vec<f64>,
    /// The seat mode values row-major [seat][mode] with each row zero-padded to a multiple of
    /// 32 modes, for [`seat_reactions`].
    seat_rows_padded: Vec<f64>,
    /// One slab's plate-mode forces, padded like a row of `seat_rows_padded`.
    slab_force: Vec<f64>,
    /// One slab's seat sums Σ_i φ_i·(k_v·c_i + c_v·ċ_i) (a multiple of 4 long, rail-major).
    seat_sum: Vec<f64>,
    /// The seat sum under each support of each rail [rail][support].
    seat_z: [Vec<f64>; 2],
    /// k_l·(Y_s + e_j·ψ_s) + c_l·(Ẏ_s + e_j·ψ̇_s) under each support (the same for both rails).
    seat_lateral: Vec<f64>,
    /// Seat offset e_j from its slab's centre of each support [m].
    support_offset: Vec<f64>,
    /// fy·e_j at each support of each rail.
    seat_fy_offset: [Vec<f64>; 2],
    /// Y_k at each stored contact load, row-major [load][mode].
    load_modes: Vec<f64>,
    /// Local position (and rail-independent) for which row i of `load_modes` was last filled by
    /// [`SlabTrack::evaluate_contacts`] (NaN: none), so `set_contact_loads` can reuse it.
    load_modes_at: Vec<f64>,
    /// Which row of `load_modes` holds the mode values of load i (i itself, or an earlier row
    /// at the same position).
    load_modes_row: Vec<usize>,
    point_sine: Vec<f64>,
    /// Y_k′ at the point of `point_sine` (or, after `evaluate_contacts`, at its last contact).
    point_slope: Vec<f64>,
    /// Local position [m] whose mode values `point_sine`, `point_slope` hold (NaN: none).
    point_at: f64,
    /// Compiled version of the hot loops (AVX2 where the CPU has it; bit-identical results).
    kernel: Kernel,
}

impl SlabTrack {
    /// A track of validated `params` whose window starts at absolute position `origin` [m].
    pub fn new(params: &TrackParams, origin: f64) -> Result<Self, TrackError> {
        params.validate()?;
        if !origin.is_finite() {
            return Err(TrackError::InvalidParameter {
                name: "origin",
                value: origin,
                expected: "a finite track position [m]",
            });
        }
        let (r, f, s, m, w) = (
            &params.rail,
            &params.fastener,
            &params.slab,
            &params.mortar,
            &params.window,
        );
        let n = w.support_count;
        let spacing = f.spacing;
        let length = n as f64 * spacing;
        let seats = s.fasteners_per_slab;
        let pitch = seats as f64 * spacing;
        let slab_count = n / seats;
        let vertical = TimoshenkoBending {
            mass_per_length: r.density * r.area,
            rotary_inertia: r.density * r.vertical_bending_inertia,
            bending_stiffness: r.young_modulus * r.vertical_bending_inertia,
            shear_stiffness: r.vertical_shear_coefficient * r.shear_modulus * r.area,
        };
        let lateral = TimoshenkoBending {
            mass_per_length: r.density * r.area,
            rotary_inertia: r.density * r.lateral_bending_inertia,
            bending_stiffness: r.young_modulus * r.lateral_bending_inertia,
            shear_stiffness: r.lateral_shear_coefficient * r.shear_modulus * r.area,
        };
        let torsion = Torsion {
            rotary_inertia: r.density * r.polar_inertia,
            stiffness: r.torsional_stiffness,
        };
        let cutoff = w.rail_cutoff_frequency;
        let floor = |per_support: f64| (per_support * n as f64).ceil() as usize;
        let kv = vertical
            .mode_count(length, cutoff)?
            .max(floor(w.modes_per_support));
        let kl = lateral
            .mode_count(length, cutoff)?
            .max(floor(w.lateral_modes_per_support));
        let kt = torsion
            .mode_count(length, cutoff)?
            .max(floor(w.torsion_modes_per_support));
        let kmax = kv.max(kl).max(kt);
        let wavenumber: Vec<f64> = (1..=kmax).map(|k| k as f64 * PI / length).collect();
        let half_pad = 0.5 * f.pad_length;
        let pad_weight = wavenumber.iter().map(|a| sinc(a * half_pad)).collect();
        let coefficients = |plane: &TimoshenkoBending, count: usize| {
            let (ks, ei) = (plane.shear_stiffness, plane.bending_stiffness);
            let a = wavenumber.iter().take(count);
            [
                a.clone().map(|a| ks * a * a).collect(),
                a.clone().map(|a| ks * a).collect(),
                a.map(|a| ei * a * a + ks).collect(),
            ]
        };
        let bending_coefficients = [coefficients(&vertical, kv), coefficients(&lateral, kl)];
        let torsion_coefficient = wavenumber
            .iter()
            .take(kt)
            .map(|a| torsion.stiffness * a * a)
            .collect();
        // Slab plate modes.
        let area = s.length * s.width;
        let mass_per_area = s.density * s.thickness;
        let seat_total = 2.0 * seats as f64;
        let foundation_modulus = seat_total * m.vertical_stiffness / area;
        let overhang = 0.5 * (pitch - s.length);
        let seat_x: Vec<f64> = (0..seats)
            .map(|j| (j as f64 + 0.5) * spacing - overhang)
            .collect();
        let seat_offset: Vec<f64> = seat_x.iter().map(|x| x - 0.5 * s.length).collect();
        let slab_modes = SlabModes::new(
            &PlateSpec {
                length: s.length,
                width: s.width,
                bending_stiffness: s.bending_stiffness(),
                poisson_ratio: s.poisson_ratio,
                mass_per_area,
                foundation_modulus,
                cutoff_hz: s.cutoff_frequency,
            },
            &seat_x,
            &[-s.rail_offset, s.rail_offset],
        )?;
        let slab_mass = s.mass();
        let slab_modal_stiffness = slab_modes
            .plate_omega_squared
            .iter()
            .map(|w2| w2 * slab_mass + seat_total * m.vertical_stiffness)
            .collect();
        let slab_yaw_inertia = slab_mass * (s.length * s.length + s.width * s.width) / 12.0;
        let rail_dofs = 2 * kv + 2 * kl + kt;
        let slab_dofs = slab_modes.count + 2;
        let slab_start = 2 * rail_dofs;
        let total = slab_start + slab_count * slab_dofs;
        let mut mass = Vec::with_capacity(total);
        for _rail in 0..2 {
            mass.extend(std::iter::repeat_n(vertical.mass_per_length, kv));
            mass.extend(std::iter::repeat_n(vertical.rotary_inertia, kv));
            mass.extend(std::iter::repeat_n(lateral.mass_per_length, kl));
            mass.extend(std::iter::repeat_n(lateral.rotary_inertia, kl));
            mass.extend(std::iter::repeat_n(torsion.rotary_inertia, kt));
        }
        for _slab in 0..slab_count {
            mass.extend(std::iter::repeat_n(slab_mass, slab_modes.count));
            mass.push(slab_mass);
            mass.push(slab_yaw_inertia);
        }
        let width2 = r.foot_width * r.foot_width / 12.0;
        let support_offset: Vec<f64> = (0..n)
            .map(|j| seat_offset.get(j % seats).copied().unwrap_or(0.0))
            .collect();
        let (seat_lanes, seat_rows_padded, seat_groups, padded_modes) =
            seat_tables(&slab_modes.seat_values, slab_modes.count, 2 * seats);
        let counts = ModeCounts {
            vertical: kv,
            lateral: kl,
            torsion: kt,
            slab: slab_modes.count,
        };
        Ok(Self {
            params: *params,
            n,
            length,
            spacing,
            pitch,
            slab_count,
            seats,
            counts,
            vertical,
            lateral,
            torsion,
            pad_torsion_stiffness: f.vertical_stiffness * width2,
            pad_torsion_damping: f.vertical_damping * width2,
            wavenumber,
            pad_weight,
            bending_coefficients,
            torsion_coefficient,
            mode_scratch: vec![0.0; kmax],
            inverse_mass: mass.iter().map(|m| 1.0 / m).collect(),
            mass,
            rail_dofs,
            slab_dofs,
            slab_start,
            slab_modal_stiffness,
            slab_modal_damping: seat_total * m.vertical_damping,
            slab_lateral_stiffness: seat_total * m.lateral_stiffness,
            slab_lateral_damping: seat_total * m.lateral_damping,
            slab_yaw_stiffness: seat_total * m.lateral_stiffness * s.length * s.length / 12.0,
            slab_yaw_damping: seat_total * m.lateral_damping * s.length * s.length / 12.0,
            seat_offset,
            slab_modes,
            transform: SineTransform::new(n)?,
            combination: field_buffers(n),
            at_support: field_buffers(n),
            support_force: field_buffers(n),
            modal_load: field_buffers(n),
            loads: Vec::with_capacity(w.max_contacts),
            load_count: 0,
            origin,
            fastener_force_max: 0.0,
            shift_in: vec![vec![0.0; kmax]; 8],
            shift_out: vec![vec![0.0; kmax]; 8],
            shift_sine: vec![0.0; kmax],
            shift_cosine: vec![0.0; kmax],
            shift_reciprocal: (0..=2 * kmax)
                .map(|m| if m == 0 { 0.0 } else { 1.0 / (PI * m as f64) })
                .collect(),
            shift_before: vec![[0.0; 6]; w.max_contacts],
            shift_modes: vec![0.0; w.max_contacts * kmax],
            shift_gram: vec![0.0; w.max_contacts * w.max_contacts],
            shift_rhs: vec![0.0; w.max_contacts],
            load_modes: vec![0.0; w.max_contacts * kmax],
            load_modes_at: vec![f64::NAN; w.max_contacts],
            slab_mode_combination: vec![0.0; counts.slab],
            seat_lanes,
            seat_rows_padded,
            slab_force: vec![0.0; padded_modes],
            seat_sum: vec![0.0; 4 * seat_groups],
            seat_z: [vec![0.0; n], vec![0.0; n]],
            seat_lateral: vec![0.0; n],
            support_offset,
            seat_fy_offset: [vec![0.0; n], vec![0.0; n]],
            load_modes_row: (0..w.max_contacts).collect(),
            point_sine: vec![0.0; kmax],
            point_slope: vec![0.0; kmax],
            point_at: f64::NAN,
            kernel: Kernel::detect(),
        })
    }

    /// The parameters in use.
    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    /// Number of degrees of freedom.
    pub fn dof_count(&self) -> usize {
        self.mass.len()
    }

    /// Diagonal masses of every degree of freedom [kg, kg·m or kg·m²/m·√m, see module docs].
    pub fn masses(&self) -> &[f64] {
        &self.mass
    }

    /// Mode counts per rail field and per slab.
    pub fn mode_counts(&self) -> ModeCounts {
        self.counts
    }

    /// L, window length [m].
    pub fn window_length(&self) -> f64 {
        self.length
    }

    /// Window start, absolute track position [m] (part of the FMU state).
    pub fn origin(&self) -> f64 {
        self.origin
    }

    /// Sets the window start [m] (restoring a saved state).
    pub fn set_origin(&mut self, origin: f64) -> Result<(), TrackError> {
        if !origin.is_finite() {
            return Err(TrackError::InvalidParameter {
                name: "origin",
                value: origin,
                expected: "a finite track position [m]",
            });
        }
        self.origin = origin;
        self.load_modes_at.iter_mut().for_each(|c| *c = f64::NAN);
        Ok(())
    }

    /// P, slab pitch = distance of one window shift [m].
    pub fn slab_pitch(&self) -> f64 {
        self.pitch
    }

    /// Number of slabs in the window.
    pub fn slab_count(&self) -> usize {
        self.slab_count
    }

    /// N, supports per rail in the window.
    pub fn support_count(&self) -> usize {
        self.n
    }

    /// Absolute position of support `j` [m] (x_j = origin + (j + ½)·d).
    pub fn support_position(&self, j: usize) -> f64 {
        self.origin + (j as f64 + 0.5) * self.spacing
    }

    /// Largest |vertical pad force| over all supports at the last [`Self::accelerations`] [N].
    pub fn fastener_force_max(&self) -> f64 {
        self.fastener_force_max
    }

    /// Vertical pad force on the rail at support `j` of `rail` from the last evaluation [N, + down].
    pub fn fastener_force(&self, rail: RailSide, j: usize) -> f64 {
        self.support_force[rail.index()][0]
            .get(j)
            .copied()
            .unwrap_or(0.0)
    }

    /// Lateral pad force on the rail at support `j` of `rail` from the last evaluation [N, + right].
    pub fn fastener_lateral_force(&self, rail: RailSide, j: usize) -> f64 {
        self.support_force[rail.index()][1]
            .get(j)
            .copied()
            .unwrap_or(0.0)
    }

    /// Offset of the first DOF of `rail`'s vertical deflection modes (K_v entries follow).
    pub fn vertical_offset(&self, rail: RailSide) -> usize {
        rail.index() * self.rail_dofs
    }

    /// Offset of the first DOF of slab `s` (plate modes, then Y_s, ψ_s).
    pub fn slab_offset(&self, s: usize) -> usize {
        self.slab_start + s * self.slab_dofs
    }

    /// Largest stable step of Zhai's method (ψ = φ = ½) for the rail modes, 2/ω_max [s], ω_max the
    /// shear branch of the highest bending mode (undamped; the pads and mortar add little).
    pub fn max_stable_step(&self) -> f64 {
        let top = |plane: TimoshenkoBending, count: usize| {
            let a = count as f64 * PI / self.length;
            plane.frequencies(a).1
        };
        let a_t = self.counts.torsion as f64 * PI / self.length;
        let omega = top(self.vertical, self.counts.vertical)
            .max(top(self.lateral, self.counts.lateral))
            .max(self.torsion.frequency(a_t));
        2.0 / omega
    }

    /// Residual static flexibility of the truncated rail modes at a point (see [`ResidualFlexibility`]);
    /// the vehicle adds it in series with each wheel–rail contact spring.
    pub fn residual_flexibility(&self) -> ResidualFlexibility {
        let bending = |b: TimoshenkoBending| {
            move |a: f64| {
                let (ei, ks) = (b.bending_stiffness, b.shear_stiffness);
                ks * ei * a.powi(4) / (ei * a * a + ks)
            }
        };
        let gk = self.torsion.stiffness;
        ResidualFlexibility {
            vertical: residual_sum(
                self.length,
                self.counts.vertical,
                bending(self.vertical),
                self.vertical.shear_stiffness,
            ),
            lateral: residual_sum(
                self.length,
                self.counts.lateral,
                bending(self.lateral),
                self.lateral.shear_stiffness,
            ),
            torsion: residual_sum(self.length, self.counts.torsion, |a| gk * a * a, gk),
        }
    }

    /// The rail's vertical bending plane (for closed-form checks).
    pub fn vertical_bending(&self) -> TimoshenkoBending {
        self.vertical
    }

    /// The rail's lateral bending plane.
    pub fn lateral_bending(&self) -> TimoshenkoBending {
        self.lateral
    }

    /// The rail's torsion.
    pub fn rail_torsion(&self) -> Torsion {
        self.torsion
    }

    /// True when the vehicle centre `centre` [m, absolute] is at least half a slab pitch ahead of
    /// the window centre, i.e. [`Self::shift_window`] is due.
    pub fn window_shift_due(&self, centre: f64) -> bool {
        centre - (self.origin + 0.5 * self.length) >= 0.5 * self.pitch
    }

    fn check_len(&self, name: &'static str, found: usize) -> Result<(), TrackError> {
        if found == self.mass.len() {
            Ok(())
        } else {
            Err(TrackError::DimensionMismatch {
                name,
                found,
                expected: self.mass.len(),
            })
        }
    }

    fn local(&self, position: f64) -> Result<f64, TrackError> {
        let x = position - self.origin;
        if x.is_finite() && (0.0..=self.length).contains(&x) {
            Ok(x)
        } else {
            Err(TrackError::OutsideWindow {
                position,
                start: self.origin,
                end: self.origin + self.length,
            })
        }
    }

    /// Stores the wheel–rail loads of this substep (at most `window.max_contacts`), used by the
    /// next [`Self::accelerations`]. Allocation-free.
    pub fn set_contact_loads(&mut self, loads: &[ContactLoad]) -> Result<(), TrackError> {
        // The limit is the parameter, not `self.loads.capacity()`: a clone of the track (as
        // fmi2SetFMUstate makes) keeps only the capacity of its current length.
        let max_contacts = self.params.window.max_contacts;
        if loads.len() > max_contacts {
            return Err(TrackError::DimensionMismatch {
                name: "contact loads",
                found: loads.len(),
                expected: max_contacts,
            });
        }
        for l in loads {
            self.local(l.position)?;
            if !(l.vertical_force.is_finite()
                && l.lateral_force.is_finite()
                && l.roll_moment.is_finite())
            {
                return Err(TrackError::InvalidParameter {
                    name: "contact load",
                    value: l.vertical_force + l.lateral_force + l.roll_moment,
                    expected: "finite forces [N] and moment [N·m]",
                });
            }
        }
        self.loads.clear();
        self.loads.extend_from_slice(loads);
        self.load_count = loads.len();
        let kmax = self.wavenumber.len();
        let norm = (2.0 / self.length).sqrt();
        for (i, l) in loads.iter().enumerate() {
            let local = l.position - self.origin;
            // Row `load_modes_row[i]` ≤ i holds the modes at `load_modes_at` of that row.
            let row = self.load_modes_row.get(i).copied().unwrap_or(i);
            let cached = self.load_modes_at.get(row).copied().unwrap_or(f64::NAN);
            if cached.to_bits() == local.to_bits() {
                continue;
            }
            if let Some(row) = self.load_modes.get_mut(i * kmax..(i + 1) * kmax) {
                fill_modes(PI * local / self.length, norm, row, None);
            }
            if let Some(c) = self.load_modes_at.get_mut(i) {
                *c = local;
            }
            if let Some(r) = self.load_modes_row.get_mut(i) {
                *r = i;
            }
        }
        Ok(())
    }

    /// The rail's motion at each contact `points[i] = (rail, absolute position [m])` into
    /// `out[i]`, as [`Self::rail_at`], keeping each point's mode values so that a following
    /// [`Self::set_contact_loads`] with loads in the same order and at the same positions does
    /// not compute them again (the per-substep coupling path). Allocation-free.
    pub fn evaluate_contacts(
        &mut self,
        x: &[f64],
        v: &[f64],
        points: &[(RailSide, f64)],
        out: &mut [RailPointState],
    ) -> Result<(), TrackError> {
        if points.len() > self.load_modes_at.len() || out.len() < points.len() {
            return Err(TrackError::DimensionMismatch {
                name: "contact points",
                found: points.len(),
                expected: self.load_modes_at.len().min(out.len()),
            });
        }
        match self.kernel {
            Kernel::Portable => self.evaluate_contacts_body(x, v, points, out),
            // SAFETY: as in `forces`.
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => unsafe { self.evaluate_contacts_avx2(x, v, points, out) },
        }
    }

    /// [`Self::evaluate_contacts_body`] compiled with AVX2 (see the `simd` module).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn evaluate_contacts_avx2(
        &mut self,
        x: &[f64],
        v: &[f64],
        points: &[(RailSide, f64)],
        out: &mut [RailPointState],
    ) -> Result<(), TrackError> {
        self.evaluate_contacts_body(x, v, points, out)
    }

    #[inline(always)]
    fn evaluate_contacts_body(
        &mut self,
        x: &[f64],
        v: &[f64],
        points: &[(RailSide, f64)],
        out: &mut [RailPointState],
    ) -> Result<(), TrackError> {
        self.check_len("x", x.len())?;
        self.check_len("v", v.len())?;
        let kmax = self.wavenumber.len();
        let norm = (2.0 / self.length).sqrt();
        // The two rails' contacts of one wheelset share a position: the modes are filled once,
        // into the first one's row of `load_modes`, which the second one's row index names.
        let mut previous: Option<(u64, usize)> = None;
        for (i, (&(rail, position), o)) in points.iter().zip(out.iter_mut()).enumerate() {
            let local = self.local(position)?;
            let row = match previous {
                Some((bits, row)) if bits == local.to_bits() => row,
                _ => {
                    if let Some(row) = self.load_modes.get_mut(i * kmax..(i + 1) * kmax) {
                        fill_modes(
                            PI * local / self.length,
                            norm,
                            row,
                            Some((&mut self.point_slope, &self.wavenumber)),
                        );
                    }
                    if let Some(c) = self.load_modes_at.get_mut(i) {
                        *c = local;
                    }
                    i
                }
            };
            previous = Some((local.to_bits(), row));
            if let Some(r) = self.load_modes_row.get_mut(i) {
                *r = row;
            }
            let y = self
                .load_modes
                .get(row * kmax..(row + 1) * kmax)
                .unwrap_or(&[]);
            *o = self.rail_state(x, v, rail, y, &self.point_slope);
        }
        // `point_slope` now belongs to the last contact, not to `point_sine`.
        self.point_at = f64::NAN;
        Ok(())
    }

    /// The rail's displacement, slope, roll and their rates at absolute position `position` [m] on
    /// `rail`, for track positions `x` and velocities `v`. O(K), allocation-free.
    pub fn rail_at(
        &mut self,
        x: &[f64],
        v: &[f64],
        rail: RailSide,
        position: f64,
    ) -> Result<RailPointState, TrackError> {
        match self.kernel {
            Kernel::Portable => self.rail_at_body(x, v, rail, position),
            // SAFETY: as in `forces`.
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => unsafe { self.rail_at_avx2(x, v, rail, position) },
        }
    }

    /// [`Self::rail_at_body`] compiled with AVX2 (see the `simd` module).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn rail_at_avx2(
        &mut self,
        x: &[f64],
        v: &[f64],
        rail: RailSide,
        position: f64,
    ) -> Result<RailPointState, TrackError> {
        self.rail_at_body(x, v, rail, position)
    }

    #[inline(always)]
    fn rail_at_body(
        &mut self,
        x: &[f64],
        v: &[f64],
        rail: RailSide,
        position: f64,
    ) -> Result<RailPointState, TrackError> {
        self.check_len("x", x.len())?;
        self.check_len("v", v.len())?;
        let local = self.local(position)?;
        // Repeated calls at one position (the two rails of a wheelset) fill the modes once.
        if self.point_at.to_bits() != local.to_bits() {
            let norm = (2.0 / self.length).sqrt();
            fill_modes(
                PI * local / self.length,
                norm,
                &mut self.point_sine,
                Some((&mut self.point_slope, &self.wavenumber)),
            );
            self.point_at = local;
        }
        Ok(self.rail_state(x, v, rail, &self.point_sine, &self.point_slope))
    }

    /// The rail state on `rail` from the mode values `y` = Y_k and `dy` = Y_k′ at the point.
    #[inline(always)]
    fn rail_state(
        &self,
        x: &[f64],
        v: &[f64],
        rail: RailSide,
        y: &[f64],
        dy: &[f64],
    ) -> RailPointState {
        let base = rail.index() * self.rail_dofs;
        let (kv, kl, kt) = (
            self.counts.vertical,
            self.counts.lateral,
            self.counts.torsion,
        );
        let (vq, lq, tq) = (base, base + 2 * kv, base + 2 * kv + 2 * kl);
        let field = |start: usize, count: usize| (sub(x, start, count), sub(v, start, count));
        let (w, dw, sw) = {
            let (q, dq) = field(vq, kv);
            dot3(self.kernel, q, dq, y, dy)
        };
        let (l, dl, sl) = {
            let (q, dq) = field(lq, kl);
            dot3(self.kernel, q, dq, y, dy)
        };
        let (t, dt) = {
            let (q, dq) = field(tq, kt);
            dot2(self.kernel, q, dq, y)
        };
        RailPointState {
            vertical_displacement: w,
            vertical_velocity: dw,
            vertical_slope: sw,
            lateral_displacement: l,
            lateral_velocity: dl,
            lateral_slope: sl,
            roll_angle: t,
            roll_rate: dt,
        }
    }

    /// Vertical displacement of the slab surface at absolute `position` [m], lateral `y` [m] for
    /// slab positions in `x` (or, passing accelerations, its vertical acceleration) [m or m/s²];
    /// 0 in a slab joint.
    pub fn slab_vertical_at(&self, x: &[f64], position: f64, y: f64) -> Result<f64, TrackError> {
        self.check_len("x", x.len())?;
        let local = self.local(position)?;
        let s = ((local / self.pitch) as usize).min(self.slab_count.saturating_sub(1));
        let overhang = 0.5 * (self.pitch - self.params.slab.length);
        let along = local - s as f64 * self.pitch - overhang;
        let l = self.params.slab.length;
        if !(0.0..=l).contains(&along) {
            return Ok(0.0);
        }
        let base = self.slab_offset(s);
        let eta = 0.5 + y / self.params.slab.width;
        let coordinates = x.get(base..base + self.counts.slab).unwrap_or(&[]);
        Ok(self.slab_modes.field_at(coordinates, along / l, eta))
    }

    /// Zhai-block accelerations A = M⁻¹·F(X, V) at time `_t` [s] with the stored contact loads
    /// (same shape as `SecondOrderSystem::accelerations`). Allocation-free.
    pub fn accelerations(
        &mut self,
        _t: f64,
        x: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), TrackError> {
        match self.kernel {
            Kernel::Portable => self.accelerations_body(x, v, a),
            // SAFETY: as in `forces`.
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => unsafe { self.accelerations_avx2(x, v, a) },
        }
    }

    /// [`Self::accelerations_body`] compiled with AVX2 (see the `simd` module).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn accelerations_avx2(
        &mut self,
        x: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), TrackError> {
        self.accelerations_body(x, v, a)
    }

    #[inline(always)]
    fn accelerations_body(
        &mut self,
        x: &[f64],
        v: &[f64],
        a: &mut [f64],
    ) -> Result<(), TrackError> {
        // M⁻¹ is applied inside, at each entry's last write.
        self.forces_body(x, v, a, true, true)
    }

    /// Generalised forces F(X, V) (not yet divided by the masses) into `f`. Every entry of `f` is
    /// written (no clearing pass): rail internal forces and slab mortar forces first, then the pad
    /// and wheel loads are added.
    fn forces(
        &mut self,
        x: &[f64],
        v: &[f64],
        f: &mut [f64],
        with_loads: bool,
    ) -> Result<(), TrackError> {
        match self.kernel {
            Kernel::Portable => self.forces_body(x, v, f, with_loads, false),
            // SAFETY: `Kernel::Avx2` is only set after the CPU reported AVX2; the body is safe
            // code.
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => unsafe { self.forces_avx2(x, v, f, with_loads) },
        }
    }

    /// [`Self::forces_body`] compiled with AVX2 (see the `simd` module).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn forces_avx2(
        &mut self,
        x: &[f64],
        v: &[f64],
        f: &mut [f64],
        with_loads: bool,
    ) -> Result<(), TrackError> {
        self.forces_body(x, v, f, with_loads, false)
    }

    /// Which compiled version of the hot loops runs (tests compare them).
    #[cfg(test)]
    pub(crate) fn set_kernel(&mut self, kernel: Kernel) {
        self.kernel = kernel;
        self.transform.set_kernel(kernel);
    }

    /// With `scale`, every entry is multiplied by its inverse mass at its last write (the
    /// accelerations; the masses are uniform per field, and x·(1/m) is the product the separate
    /// M⁻¹ pass formed); without, by 1 (bit-for-bit the forces).
    #[inline(always)]
    fn forces_body(
        &mut self,
        x: &[f64],
        v: &[f64],
        f: &mut [f64],
        with_loads: bool,
        scale: bool,
    ) -> Result<(), TrackError> {
        self.check_len("x", x.len())?;
        self.check_len("v", v.len())?;
        self.check_len("a", f.len())?;
        let (kv, kl, kt) = (
            self.counts.vertical,
            self.counts.lateral,
            self.counts.torsion,
        );
        let fp = self.params.fastener;
        let foot = self.params.rail.foot_depth;
        let (ktor, ctor) = (self.pad_torsion_stiffness, self.pad_torsion_damping);
        let norm = (2.0 / self.length).sqrt();
        let rd = self.rail_dofs;
        let nm = self.counts.slab;
        // The inverse mass of the first DOF of each field (the same in the whole field).
        let inverse = |i: usize| {
            if scale {
                self.inverse_mass.get(i).copied().unwrap_or(1.0)
            } else {
                1.0
            }
        };
        let im_rail = [
            inverse(0),
            inverse(kv),
            inverse(2 * kv),
            inverse(2 * kv + kl),
            inverse(2 * kv + 2 * kl),
        ];
        let im_slab = [
            inverse(self.slab_start),
            inverse(self.slab_start + nm),
            inverse(self.slab_start + nm + 1),
        ];
        let (f_rails, f_slabs) = f.split_at_mut(self.slab_start.min(f.len()));
        // 1. Rail internal forces and the pad combinations k·q + c·q̇ folded onto the N supports.
        for (rail, f_rail) in f_rails.chunks_exact_mut(rd).enumerate() {
            let base = rail * rd;
            let xs = rail_fields(sub(x, base, rd), kv, kl, kt);
            let vs = rail_fields(sub(v, base, rd), kv, kl, kt);
            let [fqw, fpw, fqv, fpv, fr] = rail_fields_mut(f_rail, kv, kl, kt);
            let [xqw, xpw, xqv, xpv, xr] = xs;
            let [vqw, _, vqv, _, vr] = vs;
            for (plane, (fq, fpp, q, p)) in [(fqw, fpw, xqw, xpw), (fqv, fpv, xqv, xpv)]
                .into_iter()
                .enumerate()
            {
                let [c1, c2, c3] = &self.bending_coefficients[plane];
                let im_p = im_rail[2 * plane + 1];
                let rows = fq.iter_mut().zip(fpp.iter_mut()).zip(q.iter().zip(p));
                for (((fq, fpp), (q, p)), ((c1, c2), c3)) in rows.zip(c1.iter().zip(c2).zip(c3)) {
                    *fq = c2 * p - c1 * q;
                    *fpp = (c2 * q - c3 * p) * im_p;
                }
            }
            for ((fe, r), c) in fr.iter_mut().zip(xr).zip(&self.torsion_coefficient) {
                *fe = -c * r;
            }
            let [cz, cy, ct] = &mut self.combination[rail];
            let w = &self.pad_weight;
            let scratch = &mut self.mode_scratch;
            // Vertical: sinc_k·(k_v·q + c_v·q̇).
            let (kz, dz) = (fp.vertical_stiffness, fp.vertical_damping);
            for (((s, q), dq), w) in scratch.iter_mut().zip(xqw).zip(vqw).zip(w) {
                *s = w * (kz * q + dz * dq);
            }
            cz.iter_mut().for_each(|e| *e = 0.0);
            fold_add(cz, scratch.get(..kv).unwrap_or(&[]));
            // Foot: u = v − e_f·θ.
            let (ky, dy) = (fp.lateral_stiffness, fp.lateral_damping);
            let kly = kl.max(kt);
            if let Some(sy) = scratch.get_mut(..kly) {
                if let Some(beyond) = sy.get_mut(kl..) {
                    beyond.iter_mut().for_each(|e| *e = 0.0);
                }
                for (((s, q), dq), w) in sy.iter_mut().zip(xqv).zip(vqv).zip(w) {
                    *s = w * (ky * q + dy * dq);
                }
                for (((s, q), dq), w) in sy.iter_mut().zip(xr).zip(vr).zip(w) {
                    *s -= foot * w * (ky * q + dy * dq);
                }
                cy.iter_mut().for_each(|e| *e = 0.0);
                fold_add(cy, sy);
            }
            for (((s, q), dq), w) in scratch.iter_mut().zip(xr).zip(vr).zip(w) {
                *s = w * (ktor * q + ctor * dq);
            }
            ct.iter_mut().for_each(|e| *e = 0.0);
            fold_add(ct, scratch.get(..kt).unwrap_or(&[]));
        }
        // 2. Rail side of the pads at the supports: three paired DST-IIIs.
        {
            let [cl, cr] = &self.combination;
            let [al, ar] = &mut self.at_support;
            for field in 0..3 {
                self.transform.inverse_pair(
                    &cl[field],
                    &cr[field],
                    &mut al[field],
                    &mut ar[field],
                )?;
            }
        }
        // 3. Slab side: pad forces, slab loads, mortar. Three passes: (a) per slab the mortar
        // forces, the pad combination of the plate modes and its value at every seat (four
        // seats per lane group, `seat_sums`), and the lateral pad combination at its seats;
        // (b) per rail the pad forces at all N supports (four per lane group); (c) per slab the
        // reactions on its modes (32 modes at a time, `seat_reactions`), Y_s and ψ_s. Per
        // quantity the operations and their order are those of the former seat-by-seat loop.
        let seats = self.seats;
        let slab_x = x.get(self.slab_start..).unwrap_or(&[]);
        let slab_v = v.get(self.slab_start..).unwrap_or(&[]);
        let rigid = |xs: &[f64], vs: &[f64]| {
            let at = |s: &[f64], i: usize| s.get(nm + i).copied().unwrap_or(0.0);
            (at(xs, 0), at(xs, 1), at(vs, 0), at(vs, 1))
        };
        let (kl_pad, cl_pad) = (fp.lateral_stiffness, fp.lateral_damping);
        {
            let blocks = f_slabs
                .chunks_exact_mut(self.slab_dofs)
                .zip(slab_x.chunks_exact(self.slab_dofs))
                .zip(slab_v.chunks_exact(self.slab_dofs));
            let [z_left, z_right] = &mut self.seat_z;
            let per_slab = z_left
                .chunks_exact_mut(seats)
                .zip(z_right.chunks_exact_mut(seats))
                .zip(self.seat_lateral.chunks_exact_mut(seats));
            for (((fs, xs), vs), ((zl, zr), lateral)) in blocks.zip(per_slab) {
                let (lat, yaw, dlat, dyaw) = rigid(xs, vs);
                // Mortar on the plate modes, then the pad combination k_v·c_i + c_v·ċ_i.
                let rows = fs
                    .iter_mut()
                    .zip(&mut self.slab_mode_combination)
                    .zip(xs.iter().zip(vs))
                    .zip(&self.slab_modal_stiffness);
                for (((fe, comb), (q, dq)), kq) in rows {
                    *fe = -(kq * q + self.slab_modal_damping * dq);
                    *comb = fp.vertical_stiffness * q + fp.vertical_damping * dq;
                }
                // No plate modes (all above the slab cut-off): the seats do not move (z = 0).
                seat_sums(
                    self.kernel,
                    &self.seat_lanes,
                    &self.slab_mode_combination,
                    &mut self.seat_sum,
                );
                let (sl, sr) = self.seat_sum.split_at(seats.min(self.seat_sum.len()));
                zl.copy_from_slice(sl.get(..seats).unwrap_or(&[]));
                zr.copy_from_slice(sr.get(..seats).unwrap_or(&[]));
                for (e, offset) in lateral.iter_mut().zip(&self.seat_offset) {
                    *e = kl_pad * (lat + offset * yaw) + cl_pad * (dlat + offset * dyaw);
                }
            }
        }
        let mut lane_max = [0.0f64; 4];
        for rail in 0..2 {
            let ins = [
                &self.at_support[rail][0][..],
                &self.at_support[rail][1][..],
                &self.at_support[rail][2][..],
                &self.seat_z[rail][..],
                &self.seat_lateral[..],
                &self.support_offset[..],
            ];
            let [s0, s1, s2] = &mut self.support_force[rail];
            let outs = [
                &mut s0[..],
                &mut s1[..],
                &mut s2[..],
                &mut self.seat_fy_offset[rail][..],
            ];
            seat_pad_forces(norm, foot, ins, outs, &mut lane_max);
        }
        let mut force_max: f64 = 0.0;
        for m in lane_max {
            force_max = force_max.max(m);
        }
        {
            let blocks = f_slabs
                .chunks_exact_mut(self.slab_dofs)
                .zip(slab_x.chunks_exact(self.slab_dofs))
                .zip(slab_v.chunks_exact(self.slab_dofs));
            let [fz_left, fy_left, _] = &self.support_force[0];
            let [fz_right, fy_right, _] = &self.support_force[1];
            let [fyo_left, fyo_right] = &self.seat_fy_offset;
            let per_slab = fz_left
                .chunks_exact(seats)
                .zip(fz_right.chunks_exact(seats))
                .zip(
                    fy_left
                        .chunks_exact(seats)
                        .zip(fy_right.chunks_exact(seats)),
                )
                .zip(
                    fyo_left
                        .chunks_exact(seats)
                        .zip(fyo_right.chunks_exact(seats)),
                );
            for (((fs, xs), vs), (((fzl, fzr), (fyl, fyr)), (fol, for_))) in blocks.zip(per_slab) {
                let (lat, yaw, dlat, dyaw) = rigid(xs, vs);
                let (f_modes, f_rigid) = fs.split_at_mut(nm.min(fs.len()));
                // Reactions on the slab: −fz at the seats, −fy on Y_s and ψ_s, seat after seat.
                let mut slab_lateral = 0.0;
                let mut slab_yaw = 0.0;
                for (fy, fo) in [(fyl, fol), (fyr, for_)] {
                    for (fy, fy_offset) in fy.iter().zip(fo) {
                        slab_lateral -= fy;
                        slab_yaw -= fy_offset;
                    }
                }
                let force = &mut self.slab_force;
                for (e, f) in force.iter_mut().zip(f_modes.iter()) {
                    *e = *f;
                }
                seat_reactions(&self.seat_rows_padded, fzl, fzr, force);
                for (fe, e) in f_modes.iter_mut().zip(force.iter()) {
                    *fe = *e * im_slab[0];
                }
                if let [fy, fpsi, ..] = f_rigid {
                    *fy = (slab_lateral
                        - self.slab_lateral_stiffness * lat
                        - self.slab_lateral_damping * dlat)
                        * im_slab[1];
                    *fpsi =
                        (slab_yaw - self.slab_yaw_stiffness * yaw - self.slab_yaw_damping * dyaw)
                            * im_slab[2];
                }
            }
        }
        self.fastener_force_max = force_max;
        // 4. Modal loads of the pad forces: three paired DST-IIs, unfolded onto the modes.
        {
            let [sl, sr] = &self.support_force;
            let [ml, mr] = &mut self.modal_load;
            for field in 0..3 {
                self.transform.forward_pair(
                    &sl[field],
                    &sr[field],
                    &mut ml[field],
                    &mut mr[field],
                )?;
            }
        }
        for (rail, f_rail) in f_rails.chunks_exact_mut(rd).enumerate() {
            let [fqw, _, fqv, _, fr] = rail_fields_mut(f_rail, kv, kl, kt);
            let load = &self.modal_load[rail];
            unfold_add(fqw, &load[0], &self.pad_weight, norm);
            unfold_add(fqv, &load[1], &self.pad_weight, norm);
            unfold_add(fr, &load[2], &self.pad_weight, norm);
        }
        // 5. Wheel–rail loads, with the mode values stored by `set_contact_loads`: two loads of
        // one rail per pair, two pairs per pass over the modes, the inverse mass in the last.
        let kmax = self.wavenumber.len();
        for (rail, f_rail) in f_rails.chunks_exact_mut(rd).enumerate() {
            let [fqw, _, fqv, _, fr] = rail_fields_mut(f_rail, kv, kl, kt);
            let side = if rail == 0 {
                RailSide::Left
            } else {
                RailSide::Right
            };
            let count = if with_loads { self.load_count } else { 0 };
            let (modes, rows) = (&self.load_modes, &self.load_modes_row);
            let mut on_rail = self
                .loads
                .iter()
                .take(count)
                .enumerate()
                .map(|(i, l)| {
                    let r = rows.get(i).copied().unwrap_or(i);
                    (l, modes.get(r * kmax..(r + 1) * kmax).unwrap_or(&[]))
                })
                .filter(|(l, _)| l.rail == side)
                .peekable();
            let pair = |on_rail: &mut std::iter::Peekable<_>| {
                let (l1, y1): (&ContactLoad, &[f64]) = on_rail.next()?;
                Some(match on_rail.next() {
                    Some((l2, y2)) => (l1, y1, *l2, y2),
                    None => (
                        l1,
                        y1,
                        ContactLoad {
                            vertical_force: 0.0,
                            lateral_force: 0.0,
                            roll_moment: 0.0,
                            ..*l1
                        },
                        y1,
                    ),
                })
            };
            let mut scaled = false;
            while let Some((l1, y1, l2, y2)) = pair(&mut on_rail) {
                let second = pair(&mut on_rail);
                let last = on_rail.peek().is_none();
                let s = |im: f64| if last { im } else { 1.0 };
                let fields: [(&mut [f64], LoadComponent, f64); 3] = [
                    (&mut *fqw, |l| l.vertical_force, s(im_rail[0])),
                    (&mut *fqv, |l| l.lateral_force, s(im_rail[2])),
                    (&mut *fr, |l| l.roll_moment, s(im_rail[4])),
                ];
                for (field, force, im) in fields {
                    let first = (y1, y2, force(l1), force(&l2));
                    let next = second.map(|(m1, z1, m2, z2)| (z1, z2, force(m1), force(&m2)));
                    add_pairs(field, first, next, im);
                }
                if last {
                    scaled = true;
                    break;
                }
            }
            if scale && !scaled {
                for (field, im) in [(fqw, im_rail[0]), (fqv, im_rail[2]), (fr, im_rail[4])] {
                    field.iter_mut().for_each(|e| *e *= im);
                }
            }
        }
        Ok(())
    }

    /// Static deflection under the stored contact loads by preconditioned conjugate gradients on
    /// K·X = F (K applied through the force routine with V = 0). Writes X into `x`; returns the
    /// iterations used. Allocates (set-up use, not the hot path).
    pub fn static_deflection(
        &mut self,
        x: &mut [f64],
        tolerance: f64,
        max_iterations: usize,
    ) -> Result<usize, TrackError> {
        self.check_len("x", x.len())?;
        let n = self.mass.len();
        let zero = vec![0.0; n];
        let mut rhs = vec![0.0; n];
        self.forces(&zero, &zero, &mut rhs, true)?;
        let preconditioner = self.stiffness_diagonal();
        let mut kx = vec![0.0; n];
        x.iter_mut().for_each(|e| *e = 0.0);
        let mut r = rhs.clone();
        let norm_rhs = dot(&rhs, &rhs).sqrt();
        if norm_rhs == 0.0 {
            return Ok(0);
        }
        let mut z: Vec<f64> = r.iter().zip(&preconditioner).map(|(a, b)| a / b).collect();
        let mut p = z.clone();
        let mut rz = dot(&r, &z);
        for iteration in 1..=max_iterations {
            // K·p = −F(p, 0) without loads.
            self.forces(&p, &zero, &mut kx, false)?;
            kx.iter_mut().for_each(|e| *e = -*e);
            let alpha = rz / dot(&p, &kx);
            for ((xi, pi), (ri, ki)) in x.iter_mut().zip(&p).zip(r.iter_mut().zip(&kx)) {
                *xi += alpha * pi;
                *ri -= alpha * ki;
            }
            let residual = dot(&r, &r).sqrt() / norm_rhs;
            if residual < tolerance {
                return Ok(iteration);
            }
            for ((zi, ri), d) in z.iter_mut().zip(&r).zip(&preconditioner) {
                *zi = ri / d;
            }
            let rz_new = dot(&r, &z);
            let beta = rz_new / rz;
            rz = rz_new;
            for (pi, zi) in p.iter_mut().zip(&z) {
                *pi = zi + beta * *pi;
            }
        }
        let residual = dot(&r, &r).sqrt() / norm_rhs;
        Err(TrackError::NotConverged {
            name: "static deflection (conjugate gradients)",
            iterations: max_iterations,
            residual,
        })
    }

    /// Approximate diagonal of K (modal stiffness plus the pads smeared as k/d), a preconditioner.
    fn stiffness_diagonal(&self) -> Vec<f64> {
        let (kv, kl, kt) = (
            self.counts.vertical,
            self.counts.lateral,
            self.counts.torsion,
        );
        let fp = self.params.fastener;
        let d = self.spacing;
        let foot = self.params.rail.foot_depth;
        let mut diag = Vec::with_capacity(self.mass.len());
        for _rail in 0..2 {
            for plane in [
                (&self.vertical, kv, fp.vertical_stiffness),
                (&self.lateral, kl, fp.lateral_stiffness),
            ] {
                let (b, count, pad) = plane;
                for a in self.wavenumber.iter().take(count) {
                    diag.push(b.shear_stiffness * a * a + pad / d);
                }
                for a in self.wavenumber.iter().take(count) {
                    diag.push(b.bending_stiffness * a * a + b.shear_stiffness);
                }
            }
            for a in self.wavenumber.iter().take(kt) {
                diag.push(
                    self.torsion.stiffness * a * a
                        + (self.pad_torsion_stiffness + fp.lateral_stiffness * foot * foot) / d,
                );
            }
        }
        let seat_pads = 2.0 * self.seats as f64;
        for _slab in 0..self.slab_count {
            for kq in &self.slab_modal_stiffness {
                diag.push(kq + seat_pads * fp.vertical_stiffness);
            }
            diag.push(self.slab_lateral_stiffness + seat_pads * fp.lateral_stiffness);
            let l = self.params.slab.length;
            diag.push(self.slab_yaw_stiffness + seat_pads * fp.lateral_stiffness * l * l / 12.0);
        }
        diag
    }

    /// Mechanical energy of the track state (`x`, `v`) by part [J] (the wheel loads' potential is
    /// the caller's). O(N·K), for tests and diagnostics.
    pub fn energy(&self, x: &[f64], v: &[f64]) -> Result<TrackEnergy, TrackError> {
        self.check_len("x", x.len())?;
        self.check_len("v", v.len())?;
        let mut e = TrackEnergy {
            kinetic: 0.5
                * self
                    .mass
                    .iter()
                    .zip(v)
                    .map(|(m, dq)| m * dq * dq)
                    .sum::<f64>(),
            ..TrackEnergy::default()
        };
        let (kv, kl, kt) = (
            self.counts.vertical,
            self.counts.lateral,
            self.counts.torsion,
        );
        let fp = self.params.fastener;
        let foot = self.params.rail.foot_depth;
        for rail in 0..2 {
            let base = rail * self.rail_dofs;
            for (plane, q0, count) in [
                (&self.vertical, base, kv),
                (&self.lateral, base + 2 * kv, kl),
            ] {
                for (k, a) in self.wavenumber.iter().enumerate().take(count) {
                    let q = x.get(q0 + k).copied().unwrap_or(0.0);
                    let p = x.get(q0 + count + k).copied().unwrap_or(0.0);
                    let shear = a * q - p;
                    e.rail_strain += 0.5
                        * (plane.shear_stiffness * shear * shear
                            + plane.bending_stiffness * a * a * p * p);
                }
            }
            let tq = base + 2 * kv + 2 * kl;
            for (k, a) in self.wavenumber.iter().enumerate().take(kt) {
                let r = x.get(tq + k).copied().unwrap_or(0.0);
                e.rail_strain += 0.5 * self.torsion.stiffness * a * a * r * r;
            }
        }
        // Pads: rail values at the supports (pad-averaged, as the force routine sees them) by
        // direct sums over the modes.
        let nm = self.counts.slab;
        let norm = (2.0 / self.length).sqrt();
        let half_pad = 0.5 * fp.pad_length;
        for rail in 0..2 {
            let base = rail * self.rail_dofs;
            let fields = [
                (base, kv),
                (base + 2 * kv, kl),
                (base + 2 * kv + 2 * kl, kt),
            ];
            for j in 0..self.n {
                let xj = (j as f64 + 0.5) * self.spacing;
                let mut values = [0.0; 3];
                for (value, &(start, count)) in values.iter_mut().zip(&fields) {
                    for (k, a) in self.wavenumber.iter().enumerate().take(count) {
                        let q = x.get(start + k).copied().unwrap_or(0.0);
                        *value += q * norm * (a * xj).sin() * sinc(a * half_pad);
                    }
                }
                let [w, lat, roll] = values;
                let s = j / self.seats;
                let j_local = j % self.seats;
                let slab = self.slab_offset(s);
                let seat = rail * self.seats + j_local;
                let z: f64 = match (
                    self.slab_modes.seat_values.get(seat * nm..(seat + 1) * nm),
                    x.get(slab..slab + nm),
                ) {
                    (Some(row), Some(xs)) => row.iter().zip(xs).map(|(p, q)| p * q).sum(),
                    _ => 0.0,
                };
                let offset = self.seat_offset.get(j_local).copied().unwrap_or(0.0);
                let ys = x.get(slab + nm).copied().unwrap_or(0.0)
                    + offset * x.get(slab + nm + 1).copied().unwrap_or(0.0);
                let dz = w - z;
                let dy = lat - foot * roll - ys;
                e.fastener += 0.5
                    * (fp.vertical_stiffness * dz * dz
                        + fp.lateral_stiffness * dy * dy
                        + self.pad_torsion_stiffness * roll * roll);
            }
        }
        let seat_total = 2.0 * self.seats as f64;
        let slab_mass = self.params.slab.mass();
        for s in 0..self.slab_count {
            let base = self.slab_offset(s);
            for (i, w2) in self.slab_modes.plate_omega_squared.iter().enumerate() {
                let q = x.get(base + i).copied().unwrap_or(0.0);
                e.slab_strain += 0.5 * w2 * slab_mass * q * q;
                e.foundation += 0.5 * seat_total * self.params.mortar.vertical_stiffness * q * q;
            }
            let lat = x.get(base + nm).copied().unwrap_or(0.0);
            let yaw = x.get(base + nm + 1).copied().unwrap_or(0.0);
            e.foundation += 0.5
                * (self.slab_lateral_stiffness * lat * lat + self.slab_yaw_stiffness * yaw * yaw);
        }
        Ok(e)
    }

    /// Moves the window forward by one slab pitch: re-projects every rail field of the four
    /// integrator vectors X, V, A, A_{n−1} (in place) and moves slab s + 1 into slab s (a slab at
    /// rest enters ahead). The L² re-projection loses the part of the shifted field above the
    /// modal cut-off (~1e-4 of the deflection under a wheel, see the tests); for each point in
    /// `preserve` (the wheel–rail contacts) the rail displacement and velocity (w, v, θ) are then
    /// restored exactly by the smallest modal correction (a band-limited spike at the points), so
    /// the wheels see no step. Allocation-free; ~2·(2K_v² + 2K_l² + K_t²) multiply–adds.
    pub fn shift_window(
        &mut self,
        x: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        a_prev: &mut [f64],
        preserve: &[(RailSide, f64)],
    ) -> Result<(), TrackError> {
        for (name, len) in [
            ("x", x.len()),
            ("v", v.len()),
            ("a", a.len()),
            ("a_prev", a_prev.len()),
        ] {
            self.check_len(name, len)?;
        }
        if preserve.len() > self.shift_before.len() {
            return Err(TrackError::DimensionMismatch {
                name: "preserved contacts",
                found: preserve.len(),
                expected: self.shift_before.len(),
            });
        }
        for (i, &(rail, position)) in preserve.iter().enumerate() {
            // Must lie in both the old and the new window.
            if position - self.origin < self.pitch {
                return Err(TrackError::OutsideWindow {
                    position,
                    start: self.origin + self.pitch,
                    end: self.origin + self.length,
                });
            }
            let r = self.rail_at(x, v, rail, position)?;
            if let Some(b) = self.shift_before.get_mut(i) {
                *b = [
                    r.vertical_displacement,
                    r.vertical_velocity,
                    r.lateral_displacement,
                    r.lateral_velocity,
                    r.roll_angle,
                    r.roll_rate,
                ];
            }
        }
        let (kv, kl, kt) = (
            self.counts.vertical,
            self.counts.lateral,
            self.counts.torsion,
        );
        let shift = self.pitch;
        for (k, a_k) in self.wavenumber.iter().enumerate() {
            let (sine, cosine) = (a_k * shift).sin_cos();
            if let Some(e) = self.shift_sine.get_mut(k) {
                *e = sine;
            }
            if let Some(e) = self.shift_cosine.get_mut(k) {
                *e = cosine;
            }
        }
        // (offset within a rail, count, cosine basis?)
        let fields = [
            (0, kv, false),
            (kv, kv, true),
            (2 * kv, kl, false),
            (2 * kv + kl, kl, true),
            (2 * kv + 2 * kl, kt, false),
        ];
        for &(offset, count, cosine) in &fields {
            // Gather the 8 vectors (4 integrator vectors × 2 rails).
            for rail in 0..2 {
                let start = rail * self.rail_dofs + offset;
                for (slot, vector) in [&*x, &*v, &*a, &*a_prev].iter().enumerate() {
                    if let (Some(dst), Some(src)) = (
                        self.shift_in.get_mut(rail * 4 + slot),
                        vector.get(start..start + count),
                    ) {
                        if let Some(d) = dst.get_mut(..count) {
                            d.copy_from_slice(src);
                        }
                    }
                }
            }
            project(
                &self.shift_reciprocal,
                &self.shift_sine,
                &self.shift_cosine,
                count,
                1.0 - shift / self.length,
                cosine,
                &self.shift_in,
                &mut self.shift_out,
            );
            for rail in 0..2 {
                let start = rail * self.rail_dofs + offset;
                for (slot, vector) in [&mut *x, &mut *v, &mut *a, &mut *a_prev]
                    .into_iter()
                    .enumerate()
                {
                    if let (Some(src), Some(dst)) = (
                        self.shift_out.get(rail * 4 + slot),
                        vector.get_mut(start..start + count),
                    ) {
                        if let Some(s) = src.get(..count) {
                            dst.copy_from_slice(s);
                        }
                    }
                }
            }
        }
        // Slabs: s ← s + 1, a slab at rest enters at the front.
        let block = self.slab_dofs;
        let start = self.slab_start;
        let end = start + self.slab_count * block;
        for vector in [&mut *x, &mut *v, &mut *a, &mut *a_prev] {
            if let Some(slabs) = vector.get_mut(start..end) {
                slabs.copy_within(block.., 0);
                let len = slabs.len();
                if let Some(front) = slabs.get_mut(len - block..) {
                    front.iter_mut().for_each(|e| *e = 0.0);
                }
            }
        }
        self.origin += shift;
        self.load_modes_at.iter_mut().for_each(|c| *c = f64::NAN);
        self.restore_contacts(x, v, preserve)
    }

    /// After a shift: adds to each sine field of x and v the minimal-norm modal correction
    /// Σ_i λ_i·Y_k(p_i) that restores the values stored in `shift_before` at the points `preserve`.
    fn restore_contacts(
        &mut self,
        x: &mut [f64],
        v: &mut [f64],
        preserve: &[(RailSide, f64)],
    ) -> Result<(), TrackError> {
        let kmax = self.wavenumber.len();
        let norm = (2.0 / self.length).sqrt();
        for (i, &(_, position)) in preserve.iter().enumerate() {
            let local = self.local(position)?;
            if let Some(row) = self.shift_modes.get_mut(i * kmax..(i + 1) * kmax) {
                for (k, y) in row.iter_mut().enumerate() {
                    *y = norm * ((k + 1) as f64 * PI * local / self.length).sin();
                }
            }
        }
        let (kv, kl, kt) = (
            self.counts.vertical,
            self.counts.lateral,
            self.counts.torsion,
        );
        let m = preserve.len();
        for rail in [RailSide::Left, RailSide::Right] {
            let base = rail.index() * self.rail_dofs;
            for (field, (offset, count)) in [(0, kv), (2 * kv, kl), (2 * kv + 2 * kl, kt)]
                .into_iter()
                .enumerate()
            {
                for (which, vector) in [&mut *x, &mut *v].into_iter().enumerate() {
                    let Some(q) = vector.get_mut(base + offset..base + offset + count) else {
                        continue;
                    };
                    // Gram matrix and residuals over the contacts on this rail (others: identity rows).
                    for i in 0..m {
                        let on_rail = preserve.get(i).map(|c| c.0) == Some(rail);
                        let yi = self.shift_modes.get(i * kmax..i * kmax + count);
                        let now: f64 = match yi {
                            Some(yi) => yi.iter().zip(q.iter()).map(|(y, c)| y * c).sum(),
                            None => 0.0,
                        };
                        let before = self
                            .shift_before
                            .get(i)
                            .and_then(|b| b.get(2 * field + which))
                            .copied()
                            .unwrap_or(0.0);
                        if let Some(r) = self.shift_rhs.get_mut(i) {
                            *r = if on_rail { before - now } else { 0.0 };
                        }
                        for j in 0..m {
                            let on_rail_j = preserve.get(j).map(|c| c.0) == Some(rail);
                            let g = if on_rail && on_rail_j {
                                match (yi, self.shift_modes.get(j * kmax..j * kmax + count)) {
                                    (Some(a), Some(b)) => a.iter().zip(b).map(|(p, r)| p * r).sum(),
                                    _ => 0.0,
                                }
                            } else if i == j {
                                1.0
                            } else {
                                0.0
                            };
                            if let Some(e) = self.shift_gram.get_mut(i * m + j) {
                                *e = g;
                            }
                        }
                    }
                    solve_in_place(&mut self.shift_gram, &mut self.shift_rhs, m);
                    for i in 0..m {
                        let lambda = self.shift_rhs.get(i).copied().unwrap_or(0.0);
                        if let Some(yi) = self.shift_modes.get(i * kmax..i * kmax + count) {
                            for (c, y) in q.iter_mut().zip(yi) {
                                *c += lambda * y;
                            }
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

/// Gaussian elimination with partial pivoting of the m×m row-major `g` (destroyed); the solution
/// replaces `rhs`. A singular pivot (two contacts at one point) leaves that unknown at 0.
fn solve_in_place(g: &mut [f64], rhs: &mut [f64], m: usize) {
    let at = |g: &[f64], i: usize, j: usize| g.get(i * m + j).copied().unwrap_or(0.0);
    let scale = (0..m).map(|i| at(g, i, i).abs()).fold(0.0, f64::max);
    for col in 0..m {
        let pivot = (col..m).fold(col, |best, r| {
            if at(g, r, col).abs() > at(g, best, col).abs() {
                r
            } else {
                best
            }
        });
        if pivot != col {
            for j in 0..m {
                g.swap(col * m + j, pivot * m + j);
            }
            rhs.swap(col, pivot);
        }
        let p = at(g, col, col);
        if p.abs() <= 1e-12 * scale {
            if let Some(r) = rhs.get_mut(col) {
                *r = 0.0;
            }
            continue;
        }
        for r in (col + 1)..m {
            let factor = at(g, r, col) / p;
            if factor == 0.0 {
                continue;
            }
            for j in col..m {
                let v = at(g, col, j);
                if let Some(e) = g.get_mut(r * m + j) {
                    *e -= factor * v;
                }
            }
            let v = rhs.get(col).copied().unwrap_or(0.0);
            if let Some(e) = rhs.get_mut(r) {
                *e -= factor * v;
            }
        }
    }
    for col in (0..m).rev() {
        let p = at(g, col, col);
        let mut sum = rhs.get(col).copied().unwrap_or(0.0);
        for j in (col + 1)..m {
            sum -= at(g, col, j) * rhs.get(j).copied().unwrap_or(0.0);
        }
        if let Some(r) = rhs.get_mut(col) {
            *r = if p.abs() <= 1e-12 * scale {
                0.0
            } else {
                sum / p
            };
        }
    }
}

/// The five fields of one rail's slice (q_w, p_w, q_v, p_v, r with K_v, K_v, K_l, K_l, K_t
/// entries); empty slices where `s` is too short.
#[inline(always)]
fn rail_fields(s: &[f64], kv: usize, kl: usize, kt: usize) -> [&[f64]; 5] {
    let mut out: [&[f64]; 5] = [&[]; 5];
    let mut rest = s;
    for (o, count) in out.iter_mut().zip([kv, kv, kl, kl, kt]) {
        let (head, tail) = rest.split_at_checked(count).unwrap_or((rest, &[]));
        *o = head;
        rest = tail;
    }
    out
}

/// [`rail_fields`] for a mutable slice.
#[inline(always)]
fn rail_fields_mut(s: &mut [f64], kv: usize, kl: usize, kt: usize) -> [&mut [f64]; 5] {
    let mut out: [&mut [f64]; 5] = Default::default();
    let mut rest = s;
    for (o, count) in out.iter_mut().zip([kv, kv, kl, kl, kt]) {
        let taken = std::mem::take(&mut rest);
        let split = count.min(taken.len());
        let (head, tail) = taken.split_at_mut(split);
        *o = head;
        rest = tail;
    }
    out
}

/// The pad forces at the N supports of one rail, four supports per lane group: `ins` = [rail
/// values of w, u, θ at the supports (DST-III outputs, unscaled), slab seat sum under each
/// support, lateral pad combination of the slab under each support, seat offset of each
/// support], `outs` = [fz, fy, mt, fy·offset]; `lane_max` takes max |fz| per lane (a maximum,
/// so the grouping does not change it). Per support the operations of the former seat loop.
#[inline(always)]
fn seat_pad_forces(
    norm: f64,
    foot: f64,
    ins: [&[f64]; 6],
    outs: [&mut [f64]; 4],
    lane_max: &mut [f64; 4],
) {
    let [az, ay, at, z, lateral, offset] = ins;
    let [oz, oy, ot, ofo] = outs;
    let one = |az: f64, ay: f64, at: f64, z: f64, y_comb: f64, offset: f64| {
        let fz = z - norm * az;
        let fy = y_comb - norm * ay;
        let mt = -(norm * at) - foot * fy;
        (fz, fy, mt, fy * offset)
    };
    let four = |v: &[f64]| -> [f64; 4] { <[f64; 4]>::try_from(v).unwrap_or([0.0; 4]) };
    let ins4 = az
        .chunks_exact(4)
        .zip(ay.chunks_exact(4))
        .zip(at.chunks_exact(4))
        .zip(z.chunks_exact(4))
        .zip(lateral.chunks_exact(4))
        .zip(offset.chunks_exact(4));
    let outs4 = oz
        .chunks_exact_mut(4)
        .zip(oy.chunks_exact_mut(4))
        .zip(ot.chunks_exact_mut(4))
        .zip(ofo.chunks_exact_mut(4));
    for ((((((vz, vy), vt), vs), vl), vo), (((dz, dy), dt), dfo)) in ins4.zip(outs4) {
        let (vz, vy, vt, vs, vl, vo) = (four(vz), four(vy), four(vt), four(vs), four(vl), four(vo));
        let (mut fz, mut fy, mut mt, mut fo) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
        for l in 0..4 {
            (fz[l], fy[l], mt[l], fo[l]) = one(vz[l], vy[l], vt[l], vs[l], vl[l], vo[l]);
            lane_max[l] = lane_max[l].max(fz[l].abs());
        }
        dz.copy_from_slice(&fz);
        dy.copy_from_slice(&fy);
        dt.copy_from_slice(&mt);
        dfo.copy_from_slice(&fo);
    }
    // N is a power of two: a remainder only for N = 2.
    let n = oz.len();
    for i in 4 * (n / 4)..n {
        let get = |v: &[f64]| v.get(i).copied().unwrap_or(0.0);
        let (fz, fy, mt, fo) = one(get(az), get(ay), get(at), get(z), get(lateral), get(offset));
        for (dst, value) in [
            (&mut *oz, fz),
            (&mut *oy, fy),
            (&mut *ot, mt),
            (&mut *ofo, fo),
        ] {
            if let Some(d) = dst.get_mut(i) {
                *d = value;
            }
        }
        lane_max[0] = lane_max[0].max(fz.abs());
    }
}

/// The seat tables of [`SlabTrack`] from the row-major [seat][mode] values of `seat_count`
/// seats and `nm` modes: (`seat_lanes`, `seat_rows_padded`, lane groups, padded mode count).
fn seat_tables(values: &[f64], nm: usize, seat_count: usize) -> (Vec<f64>, Vec<f64>, usize, usize) {
    let groups = seat_count.div_ceil(4);
    let padded = nm.div_ceil(32) * 32;
    let mut lanes = vec![0.0; groups * nm * 4];
    let mut rows = vec![0.0; seat_count * padded];
    for r in 0..seat_count {
        for i in 0..nm {
            let value = values.get(r * nm + i).copied().unwrap_or(0.0);
            if let Some(e) = lanes.get_mut(((r / 4) * nm + i) * 4 + r % 4) {
                *e = value;
            }
            if let Some(e) = rows.get_mut(r * padded + i) {
                *e = value;
            }
        }
    }
    (lanes, rows, groups, padded)
}

/// `out[r] = dot(φ_r, comb)` for every seat r of one slab, four seats per lane group: per lane
/// the same products and sums in the same order as [`dot`] (eight partial sums over the blocks
/// of eight modes, their sum from the `Sum` neutral element, then the remaining modes), so each
/// result is bit-identical to `dot(row_r, comb)` while the lanes are contiguous in memory
/// (`lanes` as `seat_lanes`: [group][mode][lane]).
#[inline(always)]
fn seat_sums(kernel: Kernel, lanes: &[f64], comb: &[f64], out: &mut [f64]) {
    let nm = comb.len();
    let neutral: f64 = std::iter::empty::<&f64>().sum();
    let full = nm / 8;
    #[cfg(target_arch = "x86_64")]
    if kernel == Kernel::Avx2 && nm > 0 {
        // SAFETY: `Kernel::Avx2` is only chosen after the CPU reported AVX2.
        unsafe { super::avx2::seat_sums(lanes, comb, neutral, out) };
        return;
    }
    for (g, o) in out.chunks_exact_mut(4).enumerate() {
        let group = lanes.get(g * 4 * nm..(g + 1) * 4 * nm).unwrap_or(&[]);
        let (blocks, rest) = group.split_at(4 * 8 * full.min(group.len() / 32));
        let mut acc = [[0.0f64; 4]; 8];
        for (b8, c8) in blocks.chunks_exact(32).zip(comb.chunks_exact(8)) {
            for ((a, b4), c) in acc.iter_mut().zip(b8.chunks_exact(4)).zip(c8) {
                for (a, b) in a.iter_mut().zip(b4) {
                    *a += b * c;
                }
            }
        }
        let mut sum = [neutral; 4];
        for a in &acc {
            for (s, e) in sum.iter_mut().zip(a) {
                *s += e;
            }
        }
        for (b4, c) in rest
            .chunks_exact(4)
            .zip(comb.get(8 * full..).unwrap_or(&[]))
        {
            for (s, b) in sum.iter_mut().zip(b4) {
                *s += b * c;
            }
        }
        if let Ok(o) = <&mut [f64; 4]>::try_from(o) {
            *o = sum;
        }
    }
}

/// `force[i] −= φ_r[i]·fz[r]` for the seats r in order (as the seat loop subtracted them one
/// seat at a time), 32 modes at a time held in registers; `rows` as `seat_rows_padded`,
/// `force` padded to the same multiple of 32.
#[inline(always)]
fn seat_reactions(rows: &[f64], fz_left: &[f64], fz_right: &[f64], force: &mut [f64]) {
    let padded = force.len();
    for (g, f32s) in force.chunks_exact_mut(32).enumerate() {
        let mut acc = [[0.0f64; 4]; 8];
        for (a, f4) in acc.iter_mut().zip(f32s.chunks_exact(4)) {
            for (a, f) in a.iter_mut().zip(f4) {
                *a = *f;
            }
        }
        let split = (fz_left.len() * padded).min(rows.len());
        let (rows_left, rows_right) = rows.split_at(split);
        for (rows, fz) in [(rows_left, fz_left), (rows_right, fz_right)] {
            for (row, fz) in rows.chunks_exact(padded.max(1)).zip(fz) {
                let Some(row) = row
                    .get(32 * g..32 * g + 32)
                    .and_then(|r| <&[f64; 32]>::try_from(r).ok())
                else {
                    continue;
                };
                for (v, a) in acc.iter_mut().enumerate() {
                    for (l, a) in a.iter_mut().enumerate() {
                        *a -= row[4 * v + l] * fz;
                    }
                }
            }
        }
        for (a, f4) in acc.iter().zip(f32s.chunks_exact_mut(4)) {
            for (a, f) in a.iter().zip(f4) {
                *f = *a;
            }
        }
    }
}

/// Which component of a [`ContactLoad`] loads a field.
type LoadComponent = fn(&ContactLoad) -> f64;

/// Two wheel loads (mode values y1, y2 and forces a, b) on one field.
type LoadPair<'a> = (&'a [f64], &'a [f64], f64, f64);

/// One pass of wheel loads over a field: `f[k] = ((f[k] + (a·y1[k] + b·y2[k])) + (c·y3[k] +
/// d·y4[k]))·s` (the second pair optional): the operations of two successive `add_two` passes
/// and of the M⁻¹ pass after them (s = 1 leaves the sum unchanged bit for bit).
#[inline(always)]
fn add_pairs(f: &mut [f64], p: LoadPair, q: Option<LoadPair>, s: f64) {
    let (y1, y2, a, b) = p;
    match q {
        Some((y3, y4, c, d)) => {
            let rows = f.iter_mut().zip(y1.iter().zip(y2)).zip(y3.iter().zip(y4));
            for ((fe, (p1, p2)), (p3, p4)) in rows {
                *fe = ((*fe + (a * p1 + b * p2)) + (c * p3 + d * p4)) * s;
            }
        }
        None => {
            for ((fe, p1), p2) in f.iter_mut().zip(y1).zip(y2) {
                *fe = (*fe + (a * p1 + b * p2)) * s;
            }
        }
    }
}

/// out_v[k] = Σ_k' T_kk'·in_v[k'] for the 8 gathered vectors, with T the overlap matrix of the
/// sine (or cosine) modes of a window shifted by s: T = (I1 ∓ I2)/L, where (with σ_k = sin(a_k s),
/// ζ = (−1)^{k+k'}) I1/L = (ζσ_k − σ_k')/(π(k' − k)), I2/L = (−ζσ_k − σ_k')/(π(k' + k)), and
/// I1/L = (1 − s/L)·cos(a_k s) on the diagonal. The reciprocals 1/(π·m) come from one table, so
/// the inner loop has no division.
#[allow(clippy::too_many_arguments)]
fn project(
    reciprocal: &[f64],
    sine_shift: &[f64],
    cosine_shift: &[f64],
    count: usize,
    remaining: f64,
    cosine: bool,
    inputs: &[Vec<f64>],
    outputs: &mut [Vec<f64>],
) {
    for out in outputs.iter_mut() {
        out.iter_mut().for_each(|e| *e = 0.0);
    }
    let mut row = [0.0; 8];
    for k in 0..count {
        let sk = sine_shift.get(k).copied().unwrap_or(0.0);
        let ck = cosine_shift.get(k).copied().unwrap_or(0.0);
        row.iter_mut().for_each(|e| *e = 0.0);
        let tail = sine_shift.iter().take(count).enumerate();
        for (kp, &skp) in tail {
            let zeta = if (k + kp) % 2 == 0 { 1.0 } else { -1.0 };
            let i1 = if k == kp {
                remaining * ck
            } else {
                // 1/(π(k' − k)) with sign.
                let d = reciprocal.get(k.abs_diff(kp)).copied().unwrap_or(0.0);
                let d = if kp > k { d } else { -d };
                (zeta * sk - skp) * d
            };
            let i2 = (-zeta * sk - skp) * reciprocal.get(k + kp + 2).copied().unwrap_or(0.0);
            let t = if cosine { i1 + i2 } else { i1 - i2 };
            for (acc, input) in row.iter_mut().zip(inputs) {
                *acc += t * input.get(kp).copied().unwrap_or(0.0);
            }
        }
        for (out, acc) in outputs.iter_mut().zip(row) {
            if let Some(e) = out.get_mut(k) {
                *e = acc;
            }
        }
    }
}

/// `s[start..start + count]`, or empty when out of range.
#[inline(always)]
fn sub(s: &[f64], start: usize, count: usize) -> &[f64] {
    s.get(start..start + count).unwrap_or(&[])
}

/// sin(z)/z, 1 at z = 0.
fn sinc(z: f64) -> f64 {
    if z.abs() < 1e-8 {
        1.0
    } else {
        z.sin() / z
    }
}

/// Σ a_i·b_i over the common length, with 8 independent partial sums (a single running sum would
/// be bound by the add latency, ~4× slower).
#[inline(always)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (a.get(..n).unwrap_or(&[]), b.get(..n).unwrap_or(&[]));
    let mut acc = [0.0; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for ((s, p), q) in acc.iter_mut().zip(x).zip(y) {
            *s += p * q;
        }
    }
    let mut sum = acc.iter().sum::<f64>();
    for (p, q) in ra.iter().zip(rb) {
        sum += p * q;
    }
    sum
}

/// (`dot(q, y)`, `dot(dq, y)`) in one pass over y: the same partial sums (hand-written with
/// AVX2, `track::avx2::dot2_blocks`), their sum from the `Sum` neutral element, then the rest.
#[inline(always)]
fn dot2(kernel: Kernel, q: &[f64], dq: &[f64], y: &[f64]) -> (f64, f64) {
    match kernel {
        Kernel::Portable => (dot(q, y), dot(dq, y)),
        #[cfg(target_arch = "x86_64")]
        Kernel::Avx2 => {
            let n = q.len().min(dq.len()).min(y.len());
            let blocks = n / 8;
            // SAFETY: `Kernel::Avx2` is only chosen after the CPU reported AVX2.
            let [a, b] = unsafe { super::avx2::dot2_blocks(q, dq, y, blocks) };
            let (mut sa, mut sb) = (a.iter().sum::<f64>(), b.iter().sum::<f64>());
            let (rq, rd, ry) = (
                q.get(8 * blocks..n).unwrap_or(&[]),
                dq.get(8 * blocks..n).unwrap_or(&[]),
                y.get(8 * blocks..n).unwrap_or(&[]),
            );
            for ((p, d), w) in rq.iter().zip(rd).zip(ry) {
                sa += p * w;
                sb += d * w;
            }
            (sa, sb)
        }
    }
}

/// `sine[k] = norm·sin((k+1)·α)` (and `cosine[k] = norm·cos((k+1)·α)·factor[k]`) for every k, by complex
/// rotation of 8 lanes at once (8 independent rotations per block of 8 modes, so the chain of
/// dependent products is K/8 long), the block angle re-seeded exactly every 128 modes so the
/// rounding drift stays ~1e-14.
#[inline(always)]
fn fill_modes(alpha: f64, norm: f64, sine: &mut [f64], cosine: Option<(&mut [f64], &[f64])>) {
    // Lanes m = 0..8 hold mode m + 1: powers of e^{iα} (7 rotations, error ~1e-16 each).
    let (s1, c1) = alpha.sin_cos();
    let mut base_s = [0.0; 8];
    let mut base_c = [0.0; 8];
    let (mut sm, mut cm) = (s1, c1);
    for (s, c) in base_s.iter_mut().zip(base_c.iter_mut()) {
        *s = norm * sm;
        *c = norm * cm;
        (sm, cm) = (sm * c1 + cm * s1, cm * c1 - sm * s1);
    }
    let (s8, c8) = (8.0 * alpha).sin_cos();
    let (mut cur_s, mut cur_c) = (base_s, base_c);
    let reseed = |b: usize, cur_s: &mut [f64; 8], cur_c: &mut [f64; 8]| {
        let (sb, cb) = ((8 * b) as f64 * alpha).sin_cos();
        for m in 0..8 {
            cur_s[m] = sb * base_c[m] + cb * base_s[m];
            cur_c[m] = cb * base_c[m] - sb * base_s[m];
        }
    };
    let rotate = |cur_s: &mut [f64; 8], cur_c: &mut [f64; 8]| {
        for (s, c) in cur_s.iter_mut().zip(cur_c.iter_mut()) {
            let (so, co) = (*s, *c);
            *s = so * c8 + co * s8;
            *c = co * c8 - so * s8;
        }
    };
    // Full blocks of 8 (no per-block length test, the lanes stay in registers), then the rest.
    let full = sine.len() / 8;
    let (sine_full, sine_rest) = sine.split_at_mut(8 * full);
    match cosine {
        Some((cosine, factor)) => {
            let split = (8 * full).min(cosine.len()).min(factor.len());
            let (cos_full, cos_rest) = cosine.split_at_mut(split);
            let (factor_full, factor_rest) = factor.split_at(split);
            let blocks = sine_full.chunks_exact_mut(8).zip(
                cos_full
                    .chunks_exact_mut(8)
                    .zip(factor_full.chunks_exact(8)),
            );
            for (b, (sc, (cc, fc))) in blocks.enumerate() {
                if b > 0 && b % 16 == 0 {
                    reseed(b, &mut cur_s, &mut cur_c);
                }
                if let (Ok(sc), Ok(cc), Ok(fc)) = (
                    <&mut [f64; 8]>::try_from(sc),
                    <&mut [f64; 8]>::try_from(cc),
                    <&[f64; 8]>::try_from(fc),
                ) {
                    let (f, mut c) = (*fc, [0.0; 8]);
                    for m in 0..8 {
                        c[m] = cur_c[m] * f[m];
                    }
                    *sc = cur_s;
                    *cc = c;
                }
                rotate(&mut cur_s, &mut cur_c);
            }
            if !sine_rest.is_empty() {
                if full > 0 && full.is_multiple_of(16) {
                    reseed(full, &mut cur_s, &mut cur_c);
                }
                copy_lanes(sine_rest, &cur_s);
                for ((e, c), f) in cos_rest.iter_mut().zip(&cur_c).zip(factor_rest) {
                    *e = c * f;
                }
            }
        }
        None => {
            for (b, sc) in sine_full.chunks_exact_mut(8).enumerate() {
                if b > 0 && b % 16 == 0 {
                    reseed(b, &mut cur_s, &mut cur_c);
                }
                copy_lanes(sc, &cur_s);
                rotate(&mut cur_s, &mut cur_c);
            }
            if !sine_rest.is_empty() {
                if full > 0 && full.is_multiple_of(16) {
                    reseed(full, &mut cur_s, &mut cur_c);
                }
                copy_lanes(sine_rest, &cur_s);
            }
        }
    }
}

/// `dst = lanes` for a full block of 8, element by element for the last, shorter one.
#[inline(always)]
fn copy_lanes(dst: &mut [f64], lanes: &[f64; 8]) {
    match <&mut [f64; 8]>::try_from(&mut *dst) {
        Ok(full) => *full = *lanes,
        Err(_) => dst.iter_mut().zip(lanes).for_each(|(e, v)| *e = *v),
    }
}

/// (Σ q·y, Σ q̇·y, Σ q·y′) over the common length, 4 independent partial sums each: one pass
/// over a field gives its displacement, rate and slope at a point.
#[inline(always)]
fn dot3(kernel: Kernel, q: &[f64], dq: &[f64], y: &[f64], dy: &[f64]) -> (f64, f64, f64) {
    let n = q.len().min(dq.len()).min(y.len()).min(dy.len());
    let (q, dq, y, dy) = (
        q.get(..n).unwrap_or(&[]),
        dq.get(..n).unwrap_or(&[]),
        y.get(..n).unwrap_or(&[]),
        dy.get(..n).unwrap_or(&[]),
    );
    let blocks = n / 4;
    let lanes = match kernel {
        Kernel::Portable => {
            // The loop of the previous (SSE2-only) version, unchanged.
            let (mut a0, mut a1, mut a2) = ([0.0; 4], [0.0; 4], [0.0; 4]);
            let rows = q
                .chunks_exact(4)
                .zip(dq.chunks_exact(4))
                .zip(y.chunks_exact(4))
                .zip(dy.chunks_exact(4));
            for (((q4, d4), y4), s4) in rows {
                if let (Ok(q4), Ok(d4), Ok(y4), Ok(s4)) = (
                    <&[f64; 4]>::try_from(q4),
                    <&[f64; 4]>::try_from(d4),
                    <&[f64; 4]>::try_from(y4),
                    <&[f64; 4]>::try_from(s4),
                ) {
                    for l in 0..4 {
                        a0[l] += q4[l] * y4[l];
                        a1[l] += d4[l] * y4[l];
                        a2[l] += q4[l] * s4[l];
                    }
                }
            }
            [a0, a1, a2]
        }
        // SAFETY: `Kernel::Avx2` is only chosen after the CPU reported AVX2.
        #[cfg(target_arch = "x86_64")]
        Kernel::Avx2 => unsafe { super::avx2::dot3_blocks(q, dq, y, dy, blocks) },
    };
    let mut sums = lanes.map(|a| (a[0] + a[2]) + (a[1] + a[3]));
    let from = 4 * blocks;
    let (rq, rd, ry, rs) = (
        q.get(from..).unwrap_or(&[]),
        dq.get(from..).unwrap_or(&[]),
        y.get(from..).unwrap_or(&[]),
        dy.get(from..).unwrap_or(&[]),
    );
    for (((qk, dk), yk), sk) in rq.iter().zip(rd).zip(ry).zip(rs) {
        sums[0] += qk * yk;
        sums[1] += dk * yk;
        sums[2] += qk * sk;
    }
    (sums[0], sums[1], sums[2])
}
