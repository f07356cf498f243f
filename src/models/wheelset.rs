//! The wheel–rail forces of one wheelset, shared by every model that rolls a wheelset on rails
//! (GearBearing, VehicleTrack; later the slab-track coupling).
//!
//! One evaluation, [`wheelset_forces`], takes the wheelset's state relative to the track and the
//! rail heads' irregularity or deflection, and returns the generalized forces on the wheelset:
//! translations, roll, spin and yaw, plus a report per wheel. The contact is reached only
//! through the [`ContactModel`] trait (per wheel up to [`PATCHES_PER_WHEEL`] patches with their
//! normal forces and Kalker coefficients, and their creepages): the profile-based
//! [`ProfileContact`] (real profiles, tabulated rigid contact) and the constant-conicity
//! [`ConstantConicityContact`]; [`WheelRailContact`] picks one at run time.
//!
//! # Conventions
//! Railway axes (MODEL.md §1): X forward, Y right, Z down; left wheel (index 0) at −Y, right
//! (index 1) at +Y. The wheelset's spin coordinate θ_w is positive rolling forward (θ_w = −β_w),
//! and the spin entry of the returned wrench is the torque in the θ_w sense, as in
//! [`crate::drive_unit::DriveUnitForces::axle`]. The zero of the wheelset's Z is the wheel just
//! touching the undeflected rail in the centred position.
//!
//! # One evaluation (MODEL.md §5)
//! geometry (rolling radii, contact angles, flange) → normal compression → Zhai's Hertz normal
//! force (no tension) → Hertz ellipse and Kalker coefficients → creepages → Shen–Hedrick–Elkins
//! → loads resolved in the track frame and moved to the wheelset centre. Allocation-free.

use crate::mechanics::Wrench;
use crate::wheel_rail::creep::{
    linear_creep_forces, shen_hedrick_elkins, CreepCoefficients, CreepForces, Creepages,
    FixedRatioCreep, KalkerTable, MINIMUM_ROLLING_SPEED,
};
use crate::wheel_rail::geometry::{
    ConstantConicityGeometry, Side, WheelContact, WheelsetKinematics,
};
use crate::wheel_rail::normal::{
    compression_ratio, zhai_contact_constant, zhai_normal_force, HertzGeometry, HertzTable,
    TreadType,
};
use crate::wheel_rail::profile::contact::{
    ContactGeometrySolver, ContactPoint, TrackWheelsetDimensions,
};
use crate::wheel_rail::profile::table::ProfileContactTable;
use crate::wheel_rail::profile::{parse_profile, ProfileError, LMA_WHEEL_TEXT, RAIL_60E1_TEXT};
use crate::wheel_rail::{ContactMaterials, WheelRailError};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::{Arc, OnceLock};

/// Errors of building a wheel–rail contact model.
#[derive(Debug, Clone, PartialEq)]
pub enum WheelsetError {
    /// A wheel–rail parameter or embedded table was rejected.
    WheelRail(WheelRailError),
    /// A profile file or the rigid-contact table was rejected.
    Profile(ProfileError),
    /// A wheelset inertia entry is not a finite positive number.
    InvalidInertia {
        /// Parameter name, e.g. `wheelset.mass`.
        name: &'static str,
        /// The value given [kg or kg·m²].
        value: f64,
    },
}

impl fmt::Display for WheelsetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WheelsetError::WheelRail(e) => write!(f, "{e}"),
            WheelsetError::Profile(e) => write!(f, "{e}"),
            WheelsetError::InvalidInertia { name, value } => write!(
                f,
                "parameter '{name}' = {value} is invalid: expected a finite value > 0 (parameter file)"
            ),
        }
    }
}

impl std::error::Error for WheelsetError {}

impl From<ProfileError> for WheelsetError {
    fn from(e: ProfileError) -> Self {
        WheelsetError::Profile(e)
    }
}

impl From<WheelRailError> for WheelsetError {
    fn from(e: WheelRailError) -> Self {
        WheelsetError::WheelRail(e)
    }
}

/// Wheelset inertia data (the same JSON fields as GearBearing's `wheelset`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelsetInertia {
    /// Mass [kg].
    pub mass: f64,
    /// J_x, roll inertia [kg·m²].
    pub roll_inertia: f64,
    /// J_y, spin inertia [kg·m²].
    pub spin_inertia: f64,
    /// J_z, yaw inertia [kg·m²].
    pub yaw_inertia: f64,
}

impl WheelsetInertia {
    /// Checks that every entry is finite and positive.
    pub fn validated(self) -> Result<Self, WheelsetError> {
        for (name, value) in [
            ("wheelset.mass", self.mass),
            ("wheelset.roll_inertia", self.roll_inertia),
            ("wheelset.spin_inertia", self.spin_inertia),
            ("wheelset.yaw_inertia", self.yaw_inertia),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(WheelsetError::InvalidInertia { name, value });
            }
        }
        Ok(self)
    }
}

/// Most contact patches one wheel can have: the tread (or flange) point and a second point.
pub const PATCHES_PER_WHEEL: usize = 2;

/// One wheel–rail contact patch as the normal problem leaves it: geometry, compression, normal
/// force and Kalker's coefficients. An open patch has zero normal force and coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPatch {
    /// Rolling radius, contact angle, lateral position and (constant conicity only) the flange
    /// spring's lateral force.
    pub geometry: WheelContact,
    /// Vertical compression of the patch [m] (positive pressed into the rail; for the constant
    /// conicity contact the δ_N of Zhai's law).
    pub compression: f64,
    /// P, normal force [N] (≥ 0).
    pub normal_force: f64,
    /// Kalker's linear creep coefficients at P.
    pub creep: CreepCoefficients,
}

impl ContactPatch {
    /// An open patch of wheel `side` (no force).
    pub fn open(side: Side) -> ContactPatch {
        ContactPatch {
            geometry: WheelContact {
                side,
                rolling_radius: 0.0,
                contact_angle: 0.0,
                lateral_offset: 0.0,
                flange_force: 0.0,
            },
            compression: 0.0,
            normal_force: 0.0,
            creep: CreepCoefficients::default(),
        }
    }
}

/// What a contact model must provide: the interface profile-based geometry plugs into.
pub trait ContactModel {
    /// r₀, rolling radius in the centred position [m].
    fn nominal_rolling_radius(&self) -> f64;
    /// The patches of wheel `side` (main first) for the wheelset's state, with their normal
    /// forces and creep coefficients. Allocation-free.
    fn wheel_patches(&self, side: Side, state: &WheelsetState)
        -> [ContactPatch; PATCHES_PER_WHEEL];
    /// How many of the [`Self::wheel_patches`] can carry load, main first: all of them unless
    /// the model always leaves the others open ([`ContactPatch::open`]), which are then not read.
    #[inline]
    fn patches_in_use(&self) -> usize {
        PATCHES_PER_WHEEL
    }
    /// (sin δ, cos δ) of a patch's contact angle δ (a model whose δ is mostly one constant
    /// returns its precomputed pair: the same numbers).
    #[inline]
    fn contact_angle_sin_cos(&self, contact: &WheelContact) -> (f64, f64) {
        contact.contact_angle.sin_cos()
    }
    /// Creepages of one patch; `angle` is (sin δ, cos δ) of its contact angle.
    fn creepages(
        &self,
        contact: &WheelContact,
        angle: (f64, f64),
        kinematics: &WheelsetKinematics,
    ) -> Creepages;
}

/// The constant-conicity placeholder contact: straight cones on knife-edge rails
/// ([`ConstantConicityGeometry`]), Zhai's Hertz constant G for the tread, and one Hertz ellipse
/// shape (wheel rolling radius r₀ along X, rail head transverse radius across) for Kalker's
/// coefficients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "ConstantConicityState")]
pub struct ConstantConicityContact {
    geometry: ConstantConicityGeometry,
    /// G, Zhai's contact constant [m/N^(2/3)].
    contact_constant: f64,
    hertz: HertzGeometry,
    creep: FixedRatioCreep,
    /// (sin δ₀, cos δ₀) of the geometry's contact angle δ₀, which every patch has while the
    /// angle gradient is 0 (the default): derived, so not written to the FMU state but rebuilt
    /// when a state is read.
    #[serde(skip_serializing)]
    contact_angle_sin_cos: (f64, f64),
}

/// What [`ConstantConicityContact`] writes to and reads from the FMU state (the derived
/// contact-angle pair is rebuilt).
#[derive(Deserialize)]
struct ConstantConicityState {
    geometry: ConstantConicityGeometry,
    contact_constant: f64,
    hertz: HertzGeometry,
    creep: FixedRatioCreep,
}

impl From<ConstantConicityState> for ConstantConicityContact {
    fn from(s: ConstantConicityState) -> Self {
        ConstantConicityContact::assemble(s.geometry, s.contact_constant, s.hertz, s.creep)
    }
}

impl ConstantConicityContact {
    /// Builds the contact from the geometry, the tread type (selects Zhai's G) and the rail
    /// head's transverse radius at the contact [m].
    pub fn new(
        geometry: ConstantConicityGeometry,
        tread: TreadType,
        rail_head_transverse_radius: f64,
    ) -> Result<Self, WheelsetError> {
        let geometry = geometry.validated()?;
        let r0 = geometry.nominal_rolling_radius;
        let contact_constant = zhai_contact_constant(tread, r0)?;
        let materials = ContactMaterials::STEEL_ON_STEEL;
        let table = HertzTable::embedded()?;
        if !(rail_head_transverse_radius.is_finite() && rail_head_transverse_radius > 0.0) {
            return Err(WheelRailError::InvalidParameter {
                name: "rail_head_transverse_radius",
                value: rail_head_transverse_radius,
                expected: "a finite radius > 0 [m]",
            }
            .into());
        }
        let hertz = HertzGeometry::new(
            0.5 / r0,
            0.5 / rail_head_transverse_radius,
            &materials,
            &table,
        )?;
        let kalker = KalkerTable::embedded()?;
        let creep = FixedRatioCreep::new(&kalker, hertz.semi_axis_ratio(), &materials);
        Ok(ConstantConicityContact::assemble(
            geometry,
            contact_constant,
            hertz,
            creep,
        ))
    }

    /// The contact from its parts, with the derived contact-angle pair.
    fn assemble(
        geometry: ConstantConicityGeometry,
        contact_constant: f64,
        hertz: HertzGeometry,
        creep: FixedRatioCreep,
    ) -> Self {
        let contact_angle_sin_cos = geometry.contact_angle.sin_cos();
        ConstantConicityContact {
            geometry,
            contact_constant,
            hertz,
            creep,
            contact_angle_sin_cos,
        }
    }

    /// The geometry in use.
    pub fn geometry(&self) -> &ConstantConicityGeometry {
        &self.geometry
    }

    /// G, Zhai's contact constant [m/N^(2/3)].
    pub fn contact_constant(&self) -> f64 {
        self.contact_constant
    }
}

impl ContactModel for ConstantConicityContact {
    fn nominal_rolling_radius(&self) -> f64 {
        self.geometry.nominal_rolling_radius
    }

    /// One: the second patch of every wheel is always open (the flange is a spring on the main
    /// patch). Not reading it also keeps its copy out of the hot path (its zero stores and the
    /// wider loads of the copy missed the store-to-load forwarding).
    #[inline]
    fn patches_in_use(&self) -> usize {
        1
    }

    /// The precomputed (sin δ₀, cos δ₀) when the patch's angle is δ₀ to the bit (always, with
    /// no angle gradient), else `sin_cos` of it.
    #[inline]
    fn contact_angle_sin_cos(&self, contact: &WheelContact) -> (f64, f64) {
        if contact.contact_angle.to_bits() == self.geometry.contact_angle.to_bits() {
            self.contact_angle_sin_cos
        } else {
            contact.contact_angle.sin_cos()
        }
    }

    /// One patch per wheel: δ_N = Z_w + side·e₀·φ_w + (r − r₀) − z_rail (the wheel centre's
    /// descent at the contact, plus the radius growth of the cone, minus the rail's descent),
    /// Zhai's P = (δ_N/G)^(3/2), and the ellipse from P^(1/3) = √(δ_N/G) (no cube root).
    #[inline]
    fn wheel_patches(
        &self,
        side: Side,
        state: &WheelsetState,
    ) -> [ContactPatch; PATCHES_PER_WHEEL] {
        let g = &self.geometry;
        let k = &state.kinematics;
        let rail = side_index(side);
        let rail_lateral = k
            .rail_lateral_displacement
            .get(rail)
            .copied()
            .unwrap_or(0.0);
        let rail_vertical = state.rail_vertical.get(rail).copied().unwrap_or(0.0);
        let geometry = g.wheel_contact(side, k.lateral_displacement, rail_lateral);
        let compression = state.vertical_displacement
            + side.sign() * g.half_contact_distance * state.roll
            + (geometry.rolling_radius - g.nominal_rolling_radius)
            - rail_vertical;
        let normal_force = zhai_normal_force(compression, self.contact_constant);
        let creep = if normal_force > 0.0 {
            let cube_root = compression_ratio(compression, self.contact_constant).sqrt();
            let (a, b) = self.hertz.semi_axes_at_cube_root(cube_root);
            self.creep.creep_coefficients(a, b)
        } else {
            CreepCoefficients::default()
        };
        [
            ContactPatch {
                geometry,
                compression,
                normal_force,
                creep,
            },
            ContactPatch::open(side),
        ]
    }

    #[inline]
    fn creepages(
        &self,
        contact: &WheelContact,
        angle: (f64, f64),
        kinematics: &WheelsetKinematics,
    ) -> Creepages {
        self.geometry
            .creepages_at(contact, angle, kinematics, MINIMUM_ROLLING_SPEED)
    }
}

/// 0 for the left wheel or rail, 1 for the right.
#[inline]
fn side_index(side: Side) -> usize {
    match side {
        Side::Left => 0,
        Side::Right => 1,
    }
}

/// The state of one wheelset and its two rail heads, as the contact needs it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelsetState {
    /// Lateral, yaw, roll-rate and spin kinematics relative to the track frame.
    pub kinematics: WheelsetKinematics,
    /// Z_w, vertical displacement of the wheelset centre [m] (down).
    pub vertical_displacement: f64,
    /// φ_w, roll [rad].
    pub roll: f64,
    /// Vertical displacement of the left and right rail heads at the contact [m] (down).
    pub rail_vertical: [f64; 2],
}

/// Results of one wheel's contact, kept for outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelReport {
    /// P, normal force of the main patch [N] (≥ 0).
    pub normal_force: f64,
    /// Lateral position of the main patch from the wheelset centre, right > 0 [m] (where a
    /// flexible rail takes the load: its roll moment arm). Not beside `flange_force`: copied
    /// from the patch's adjacent pair, the two were read back as one 16-byte load that waited
    /// on the patch's two 8-byte stores (a failed store-to-load forwarding).
    pub contact_lateral_offset: f64,
    /// Normal force of the second (flange) patch [N] (0 while its gap is open).
    pub second_normal_force: f64,
    /// Vertical component of the rail's force on the wheel, upward positive [N] (P·cos δ
    /// minus the creep force's vertical share, both patches).
    pub vertical_force: f64,
    /// Longitudinal creep force on the wheel [N] (both patches).
    pub longitudinal_force: f64,
    /// Q, lateral force on the wheel along Y [N] (normal, creep and flange, both patches).
    pub lateral_force: f64,
    /// Compression of the main patch [m] (for energy diagnostics).
    pub compression: f64,
    /// Lateral force of the constant-conicity flange spring on the wheelset [N].
    pub flange_force: f64,
}

/// Generalized forces of the rails on one wheelset.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelsetContactForces {
    /// Forces [N] and moments [N·m] about the wheelset centre; `moment[1]` is the spin torque in
    /// the θ_w sense (rolling forward), not the pitch moment.
    pub axle: Wrench,
    /// Left (0) and right (1) wheels.
    pub wheels: [WheelReport; 2],
}

/// Wheel–rail forces on one wheelset (see the module doc for the order of the computation).
/// `friction` is μ; `with_creep = false` leaves out the tangential forces (static equilibrium,
/// where creepages are undefined). Allocation-free.
#[inline]
pub fn wheelset_forces<C: ContactModel + ?Sized>(
    contact_model: &C,
    state: &WheelsetState,
    friction: f64,
    with_creep: bool,
) -> WheelsetContactForces {
    let mut out = WheelsetContactForces::default();
    // Both wheels' patches, then both wheels' creep forces, then the loads: each wheel's chain
    // of divisions and square roots is independent of the other's, and side by side in the
    // program the two overlap (one wheel after the other, the second waited for the first).
    let patches = [
        contact_model.wheel_patches(Side::Left, state),
        contact_model.wheel_patches(Side::Right, state),
    ];
    let mut creeps = [[(CreepForces::default(), (0.0, 1.0)); PATCHES_PER_WHEEL]; 2];
    let in_use = contact_model.patches_in_use();
    for (side_patches, side_creeps) in patches.iter().zip(creeps.iter_mut()) {
        for (patch, (creep, angle)) in side_patches.iter().zip(side_creeps.iter_mut()).take(in_use)
        {
            let c = &patch.geometry;
            let normal = patch.normal_force;
            if normal <= 0.0 && c.flange_force == 0.0 {
                continue;
            }
            // sin δ, cos δ once per loaded patch, for the creepages and the load resolution.
            *angle = contact_model.contact_angle_sin_cos(c);
            if with_creep && normal > 0.0 {
                let creepages = contact_model.creepages(c, *angle, &state.kinematics);
                *creep = shen_hedrick_elkins(
                    &linear_creep_forces(&patch.creep, &creepages),
                    normal,
                    friction,
                );
            }
        }
    }
    for ((side_patches, side_creeps), wheel) in
        patches.iter().zip(&creeps).zip(out.wheels.iter_mut())
    {
        for (k, (patch, (creep, angle))) in side_patches
            .iter()
            .zip(side_creeps)
            .enumerate()
            .take(in_use)
        {
            let c = &patch.geometry;
            let normal = patch.normal_force;
            if k == 0 {
                wheel.normal_force = normal;
                wheel.compression = patch.compression;
                wheel.flange_force = c.flange_force;
                wheel.contact_lateral_offset = c.lateral_offset;
            } else {
                wheel.second_normal_force += normal;
            }
            if normal <= 0.0 && c.flange_force == 0.0 {
                continue;
            }
            let r = c.rolling_radius;
            let load = c.load_on_wheel_at(normal, creep, *angle);
            let force = [load.force[0], load.force[1] + c.flange_force, load.force[2]];
            // The contact point sits r below the centre at the wheel's lateral offset.
            let at = [0.0, c.lateral_offset, r];
            let before_spin = out.axle.moment[1];
            out.axle.add_at(at, force);
            // add_at put the pitch moment r·F_x into moment[1]; the torque in the θ_w sense
            // (θ_w = −β) is its negative.
            out.axle.moment[1] = before_spin - r * force[0];
            out.axle.moment[0] += load.moment[0];
            out.axle.moment[2] += load.moment[2];
            wheel.vertical_force -= force[2];
            wheel.longitudinal_force += force[0];
            wheel.lateral_force += force[1];
        }
    }
    out
}

/// Smallest ratio of the two gap curvatures the precomputed Hertz coefficients accept (1e-4:
/// within the 0.5° first row of the Hertz m/n table, b/a > 0.0017); a flatter (conformal or
/// concave-on-convex) point is treated as this ratio. Concerns the flange root only.
const MINIMUM_CURVATURE_RATIO: f64 = 1e-4;

/// One table row: per side (left, right) the main and the second point.
type PointRow = [[PointData; PATCHES_PER_WHEEL]; 2];

/// Precomputed data of one contact point of one table row.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct PointData {
    /// r [m].
    rolling_radius: f64,
    /// δ [rad], positive when the normal on the wheel points to the track centre.
    contact_angle: f64,
    /// Lateral position of the point from the wheelset centre, right > 0 [m].
    lateral_offset: f64,
    /// Descent of the wheel point at rigid contact, z₀ + l·φ₀ (+ the open gap) [m].
    contact_height: f64,
    /// cos δ [-].
    cos_angle: f64,
    /// Hertz c_a, c_b [m/N^(1/3)] and c_δ [m/N^(2/3)].
    hertz: [f64; 3],
    /// Kalker's C₁₁, C₂₂, C₂₃, C₃₃ at this point's a/b, times the shear modulus G [Pa].
    kalker: [f64; 4],
}

impl PointData {
    fn lerp(&self, other: &PointData, t: f64) -> PointData {
        let mix = |a: f64, b: f64| a + t * (b - a);
        let mix3 = |a: [f64; 3], b: [f64; 3]| [mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2])];
        let mix4 = |a: [f64; 4], b: [f64; 4]| {
            [
                mix(a[0], b[0]),
                mix(a[1], b[1]),
                mix(a[2], b[2]),
                mix(a[3], b[3]),
            ]
        };
        PointData {
            rolling_radius: mix(self.rolling_radius, other.rolling_radius),
            contact_angle: mix(self.contact_angle, other.contact_angle),
            lateral_offset: mix(self.lateral_offset, other.lateral_offset),
            contact_height: mix(self.contact_height, other.contact_height),
            cos_angle: mix(self.cos_angle, other.cos_angle),
            hertz: mix3(self.hertz, other.hertz),
            kalker: mix4(self.kalker, other.kalker),
        }
    }
}

/// Profile-based contact (issue 4): the rigid-contact table of real wheel and rail profiles
/// ([`ProfileContactTable`]) with, per row and contact point, the Hertz coefficients from the
/// point's gap curvatures and Kalker's coefficients at its a/b, computed once.
///
/// Per substep, wheel by wheel (left at y_w − y_rail,L, right at y_w − y_rail,R; linear between
/// rows, clamped to the table's range): the vertical compression of each point is the wheel
/// point's descent minus its descent at rigid contact and the rail's,
/// Δz = Z_w + l·φ_w − (z₀(y) + l·φ₀(y) [+ gap₂]) − z_rail; the normal approach is Δz·cos δ; P =
/// (Δz·cos δ/c_δ)^(3/2) (no tension); a = c_a·P^(1/3), b = c_b·P^(1/3) with P^(1/3) =
/// √(Δz·cos δ/c_δ); f_ij = G·C_ij·(ab)^k. The second point (flange) becomes a second patch when
/// its gap closes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProfileContact {
    /// y of the first row [m].
    first_lateral_displacement: f64,
    /// Row spacing [m].
    step: f64,
    /// Rows: per side (left, right) the main and the second point.
    rows: Vec<PointRow>,
    /// r₀ [m].
    nominal_rolling_radius: f64,
    /// Equivalent conicity of the table at 3 mm [-], for information.
    conicity_at_3mm: f64,
}

/// Lateral range of the built-in table, ±12 mm: past the LMA flange contact on 60E1 (9.0 mm
/// flangeway clearance) into flange climbing; beyond it the lookup is clamped.
pub const PROFILE_TABLE_RANGE: f64 = 12e-3;
/// Row spacing of the built-in table, 0.1 mm (the profile points are 0.5 mm apart).
pub const PROFILE_TABLE_STEP: f64 = 1e-4;

impl ProfileContact {
    /// Builds the precomputed contact from a rigid-contact table.
    pub fn from_table(table: &ProfileContactTable) -> Result<Self, WheelsetError> {
        let materials = ContactMaterials::STEEL_ON_STEEL;
        let hertz_table = HertzTable::embedded()?;
        let kalker = KalkerTable::embedded()?;
        let g = materials.shear_modulus();
        let point = |p: &ContactPoint, base: f64, roll: f64| -> Result<PointData, WheelsetError> {
            let (a_curv, b_curv) = p.gap_curvatures();
            let b_curv = b_curv.clamp(
                a_curv * MINIMUM_CURVATURE_RATIO,
                a_curv / MINIMUM_CURVATURE_RATIO,
            );
            let hertz = HertzGeometry::new(a_curv, b_curv, &materials, &hertz_table)?;
            let c = kalker.coefficients(hertz.semi_axis_ratio(), materials.poisson_ratio());
            Ok(PointData {
                rolling_radius: p.rolling_radius,
                contact_angle: p.contact_angle,
                lateral_offset: p.lateral_offset,
                contact_height: base + p.lateral_offset * roll + p.gap,
                cos_angle: p.contact_angle.cos(),
                hertz: [
                    hertz.semi_axis_longitudinal_coefficient,
                    hertz.semi_axis_lateral_coefficient,
                    hertz.approach_coefficient,
                ],
                kalker: [g * c.c11, g * c.c22, g * c.c23, g * c.c33],
            })
        };
        let mut rows = Vec::with_capacity(table.rows().len());
        for s in table.rows() {
            let (z, phi) = (s.axle_vertical_position, s.roll);
            rows.push([
                [point(&s.left, z, phi)?, point(&s.left_second, z, phi)?],
                [point(&s.right, z, phi)?, point(&s.right_second, z, phi)?],
            ]);
        }
        let (first, last) = table.range();
        let step = if rows.len() > 1 {
            (last - first) / (rows.len() - 1) as f64
        } else {
            1.0
        };
        let conicity_at_3mm = table.equivalent_conicity(3e-3).unwrap_or(f64::NAN);
        Ok(ProfileContact {
            first_lateral_displacement: first,
            step,
            rows,
            nominal_rolling_radius: table.dimensions.nominal_rolling_radius,
            conicity_at_3mm,
        })
    }

    /// The rigid-contact table of LMA on 60E1 at 1:40, gauge 1435 mm, flange-back 1353 mm,
    /// r₀ = 0.43 m ([`TrackWheelsetDimensions::default`]), ±12 mm every 0.1 mm.
    pub fn lma_on_60e1_table() -> Result<ProfileContactTable, WheelsetError> {
        let wheel = parse_profile("wheel_lma.txt", LMA_WHEEL_TEXT)?;
        let rail = parse_profile("rail_60e1.txt", RAIL_60E1_TEXT)?;
        let solver = ContactGeometrySolver::new(&wheel, &rail, TrackWheelsetDimensions::default())?;
        Ok(ProfileContactTable::build(
            &solver,
            PROFILE_TABLE_RANGE,
            PROFILE_TABLE_STEP,
        )?)
    }

    /// The built-in contact (LMA on 60E1, [`Self::lma_on_60e1_table`]), built once per process
    /// (0.4 s in release) and shared.
    pub fn lma_on_60e1() -> Result<Arc<ProfileContact>, WheelsetError> {
        static BUILT: OnceLock<Result<Arc<ProfileContact>, WheelsetError>> = OnceLock::new();
        BUILT
            .get_or_init(|| {
                let table = Self::lma_on_60e1_table()?;
                Ok(Arc::new(Self::from_table(&table)?))
            })
            .clone()
    }

    /// Equivalent conicity of the table at 3 mm amplitude (harmonic linearisation) [-].
    pub fn conicity_at_3mm(&self) -> f64 {
        self.conicity_at_3mm
    }

    /// Vertical approach coefficient c_δ/cos δ of the centred main contact [m/N^(2/3)]: the
    /// vertical compression is this times P^(2/3) (the static solver's starting guess).
    pub fn centred_vertical_constant(&self) -> f64 {
        let p = self.points(Side::Right, 0.0)[0];
        p.hertz[2] / p.cos_angle.max(1e-3)
    }

    /// Main and second point of wheel `side` at relative lateral displacement y [m]; linear
    /// between rows, clamped to the range. No allocation.
    fn points(&self, side: Side, lateral_displacement: f64) -> [PointData; PATCHES_PER_WHEEL] {
        let i = side_index(side);
        match self.bracket(lateral_displacement) {
            Some((a, b, t)) => [a[i][0].lerp(&b[i][0], t), a[i][1].lerp(&b[i][1], t)],
            None => [PointData::default(); PATCHES_PER_WHEEL],
        }
    }

    /// The two rows around relative lateral displacement y [m] and the fraction t ∈ [0, 1]
    /// between them (clamped to the range; NaN reads the first row; a one-row table gives that
    /// row twice). None for an empty table. The position is ≥ 0 after the clamp, so the cast
    /// truncates exactly as `floor` would.
    #[inline]
    fn bracket(&self, lateral_displacement: f64) -> Option<(&PointRow, &PointRow, f64)> {
        let last = self.rows.len().checked_sub(1)?;
        let position = ((lateral_displacement - self.first_lateral_displacement) / self.step)
            .clamp(0.0, last as f64);
        let position = if position.is_nan() { 0.0 } else { position };
        // A table has far fewer than 2³¹ rows: the 32-bit conversion (one instruction, unlike
        // the unsigned 64-bit one) is exact.
        let lower = (position as u32 as usize).min(last.saturating_sub(1));
        let t = position - lower as f64;
        let a = self.rows.get(lower)?;
        match self.rows.get(lower + 1) {
            Some(b) => Some((a, b, t)),
            None => Some((a, a, 0.0)),
        }
    }
}

impl ContactModel for ProfileContact {
    fn nominal_rolling_radius(&self) -> f64 {
        self.nominal_rolling_radius
    }

    #[inline]
    fn wheel_patches(
        &self,
        side: Side,
        state: &WheelsetState,
    ) -> [ContactPatch; PATCHES_PER_WHEEL] {
        let k = &state.kinematics;
        let rail = side_index(side);
        let rail_lateral = k
            .rail_lateral_displacement
            .get(rail)
            .copied()
            .unwrap_or(0.0);
        let rail_vertical = state.rail_vertical.get(rail).copied().unwrap_or(0.0);
        let Some((row_a, row_b, t)) = self.bracket(k.lateral_displacement - rail_lateral) else {
            return [ContactPatch::open(side); PATCHES_PER_WHEEL];
        };
        let mix = |a: f64, b: f64| a + t * (b - a);
        let (Some(row_a), Some(row_b)) = (row_a.get(rail), row_b.get(rail)) else {
            return [ContactPatch::open(side); PATCHES_PER_WHEEL];
        };
        let patch = |pa: &PointData, pb: &PointData| {
            // The gap first (the second point is open nearly always); the rest of the row only
            // for a loaded point. Same interpolation and formulas as `PointData::lerp`.
            let lateral_offset = mix(pa.lateral_offset, pb.lateral_offset);
            let compression = state.vertical_displacement + lateral_offset * state.roll
                - mix(pa.contact_height, pb.contact_height)
                - rail_vertical;
            let approach = compression * mix(pa.cos_angle, pb.cos_angle);
            let c_delta = mix(pa.hertz[2], pb.hertz[2]);
            let rolling_radius = mix(pa.rolling_radius, pb.rolling_radius);
            let contact_angle = mix(pa.contact_angle, pb.contact_angle);
            let (normal_force, creep) = if approach > 0.0 && c_delta > 0.0 {
                let cube_root = (approach / c_delta).sqrt();
                let load = cube_root * cube_root * cube_root;
                let (a, b) = (
                    mix(pa.hertz[0], pb.hertz[0]) * cube_root,
                    mix(pa.hertz[1], pb.hertz[1]) * cube_root,
                );
                let ab = a * b;
                let ab_root = ab.sqrt();
                (
                    load,
                    CreepCoefficients {
                        longitudinal: ab * mix(pa.kalker[0], pb.kalker[0]),
                        lateral: ab * mix(pa.kalker[1], pb.kalker[1]),
                        lateral_spin: ab * ab_root * mix(pa.kalker[2], pb.kalker[2]),
                        spin: ab * ab * mix(pa.kalker[3], pb.kalker[3]),
                    },
                )
            } else {
                (0.0, CreepCoefficients::default())
            };
            ContactPatch {
                geometry: WheelContact {
                    side,
                    rolling_radius,
                    contact_angle,
                    lateral_offset,
                    flange_force: 0.0,
                },
                compression,
                normal_force,
                creep,
            }
        };
        let [main_a, second_a] = row_a;
        let [main_b, second_b] = row_b;
        [patch(main_a, main_b), patch(second_a, second_b)]
    }

    /// Linearised creepages at a point of lateral offset l and contact angle δ (small ψ; rails
    /// fixed longitudinally): ξ = (V + Ẋ_w + β̇·r − l·ψ̇)/V, η = (Ẏ_w − r·φ̇ + r·β̇·ψ −
    /// Ẏ_rail)·cos δ/V (the lateral slip projected on the contact plane), φ = (ψ̇·cos δ +
    /// side·β̇·sin δ)/V, V floored at the minimum rolling speed.
    #[inline]
    fn creepages(
        &self,
        contact: &WheelContact,
        (sin_delta, cos_delta): (f64, f64),
        state: &WheelsetKinematics,
    ) -> Creepages {
        let sign = contact.side.sign();
        let speed = state
            .forward_speed
            .abs()
            .max(MINIMUM_ROLLING_SPEED)
            .max(1e-12);
        let r = contact.rolling_radius;
        let rail_velocity = state
            .rail_lateral_velocity
            .get(side_index(contact.side))
            .copied()
            .unwrap_or(0.0);
        let longitudinal = state.forward_speed + state.longitudinal_velocity + state.spin_rate * r
            - contact.lateral_offset * state.yaw_rate;
        let lateral = (state.lateral_velocity - r * state.roll_rate
            + r * state.spin_rate * state.yaw
            - rail_velocity)
            * cos_delta;
        let spin = state.yaw_rate * cos_delta + sign * state.spin_rate * sin_delta;
        Creepages {
            longitudinal: longitudinal / speed,
            lateral: lateral / speed,
            spin: spin / speed,
        }
    }
}

/// The contact model a vehicle uses (`wheel_rail.contact_model`): dispatch without generics.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum WheelRailContact {
    /// Real profiles (LMA on 60E1), the default.
    Profile(Arc<ProfileContact>),
    /// Straight cones of one equivalent conicity.
    ConstantConicity(ConstantConicityContact),
}

impl WheelRailContact {
    /// Vertical compression per P^(2/3) of the centred wheel [m/N^(2/3)] (static guesses).
    pub fn vertical_constant(&self) -> f64 {
        match self {
            WheelRailContact::Profile(p) => p.centred_vertical_constant(),
            WheelRailContact::ConstantConicity(c) => c.contact_constant(),
        }
    }
}

impl ContactModel for WheelRailContact {
    fn nominal_rolling_radius(&self) -> f64 {
        match self {
            WheelRailContact::Profile(p) => p.nominal_rolling_radius(),
            WheelRailContact::ConstantConicity(c) => c.nominal_rolling_radius(),
        }
    }

    #[inline]
    fn wheel_patches(
        &self,
        side: Side,
        state: &WheelsetState,
    ) -> [ContactPatch; PATCHES_PER_WHEEL] {
        match self {
            WheelRailContact::Profile(p) => p.wheel_patches(side, state),
            WheelRailContact::ConstantConicity(c) => c.wheel_patches(side, state),
        }
    }

    #[inline]
    fn patches_in_use(&self) -> usize {
        match self {
            WheelRailContact::Profile(p) => p.patches_in_use(),
            WheelRailContact::ConstantConicity(c) => c.patches_in_use(),
        }
    }

    #[inline]
    fn contact_angle_sin_cos(&self, contact: &WheelContact) -> (f64, f64) {
        match self {
            WheelRailContact::Profile(p) => p.contact_angle_sin_cos(contact),
            WheelRailContact::ConstantConicity(c) => c.contact_angle_sin_cos(contact),
        }
    }

    #[inline]
    fn creepages(
        &self,
        contact: &WheelContact,
        angle: (f64, f64),
        kinematics: &WheelsetKinematics,
    ) -> Creepages {
        match self {
            WheelRailContact::Profile(p) => p.creepages(contact, angle, kinematics),
            WheelRailContact::ConstantConicity(c) => c.creepages(contact, angle, kinematics),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The constant-conicity contact of `geometry` (worn tread, 0.3 m rail head radius).
    fn contact_on(geometry: ConstantConicityGeometry) -> ConstantConicityContact {
        ConstantConicityContact::new(geometry, TreadType::Worn, 0.3).unwrap()
    }

    fn contact() -> ConstantConicityContact {
        contact_on(ConstantConicityGeometry::default())
    }

    /// Oracle: `f64::sin_cos` of the patch's own contact angle. The constant-conicity contact's
    /// precomputed (sin δ₀, cos δ₀) gives its numbers bit for bit for every patch of a wheelset
    /// off centre on both sides (no angle gradient); with a gradient the angle varies and the
    /// pair is computed, and a NaN angle stays NaN. After a round trip through the FMU-state
    /// encoding the contact is equal, derived pair included (it is rebuilt, not stored).
    #[test]
    fn precomputed_contact_angle_pair_is_the_sine_and_cosine_of_the_angle() {
        let with_gradient = ConstantConicityGeometry {
            contact_angle_gradient: 2.0,
            ..ConstantConicityGeometry::default()
        };
        let graded = contact_on(with_gradient);
        for model in [contact(), graded] {
            for y in [-4e-3, -1e-4, 0.0, 2.5e-3, 9e-3] {
                let state = WheelsetState {
                    kinematics: WheelsetKinematics {
                        lateral_displacement: y,
                        ..WheelsetKinematics::default()
                    },
                    ..WheelsetState::default()
                };
                for side in [Side::Left, Side::Right] {
                    for patch in model.wheel_patches(side, &state) {
                        let c = &patch.geometry;
                        let (s, k) = model.contact_angle_sin_cos(c);
                        let (s_ref, k_ref) = c.contact_angle.sin_cos();
                        assert_eq!(
                            (s.to_bits(), k.to_bits()),
                            (s_ref.to_bits(), k_ref.to_bits())
                        );
                    }
                }
            }
            let nan = WheelContact {
                contact_angle: f64::NAN,
                ..model.wheel_patches(Side::Left, &WheelsetState::default())[0].geometry
            };
            let (s, k) = model.contact_angle_sin_cos(&nan);
            assert!(s.is_nan() && k.is_nan());
            let bytes = crate::fmi::state_bytes::to_payload(&model).unwrap();
            let back: ConstantConicityContact =
                crate::fmi::state_bytes::from_payload(&bytes).unwrap();
            assert_eq!(back, model);
        }
    }

    /// The wrapped model with every patch read (the trait's default `patches_in_use`).
    struct EveryPatch<'a>(&'a ConstantConicityContact);

    impl ContactModel for EveryPatch<'_> {
        fn nominal_rolling_radius(&self) -> f64 {
            self.0.nominal_rolling_radius()
        }
        fn wheel_patches(
            &self,
            side: Side,
            state: &WheelsetState,
        ) -> [ContactPatch; PATCHES_PER_WHEEL] {
            self.0.wheel_patches(side, state)
        }
        fn contact_angle_sin_cos(&self, contact: &WheelContact) -> (f64, f64) {
            self.0.contact_angle_sin_cos(contact)
        }
        fn creepages(
            &self,
            contact: &WheelContact,
            angle: (f64, f64),
            kinematics: &WheelsetKinematics,
        ) -> Creepages {
            self.0.creepages(contact, angle, kinematics)
        }
    }

    /// Oracle: `wheelset_forces` reading every patch, through a wrapper that keeps the trait's
    /// default `patches_in_use` (all of them). The constant-conicity contact's second patches
    /// are always open (each equals `ContactPatch::open`), so reading only its main ones
    /// (`patches_in_use` = 1) must give the same forces and wheel reports bit for bit (compared
    /// as their `Debug` text, which tells ±0 apart): 4000 random states at 300 km/h with lateral
    /// positions into flange contact, roll, vertical and rail offsets and slip velocities, with
    /// and without creep forces.
    #[test]
    fn constant_conicity_reads_only_its_main_patches() {
        let model = contact();
        let mut uniform = crate::test_rng::uniform(0x0DDB_A11C_0FFE_E123);
        let (mut loaded, mut flanging) = (0, 0);
        for n in 0..4000 {
            let speed = 83.333;
            let state = WheelsetState {
                kinematics: WheelsetKinematics {
                    forward_speed: speed,
                    longitudinal_velocity: 0.05 * (2.0 * uniform() - 1.0),
                    lateral_displacement: 0.012 * (2.0 * uniform() - 1.0),
                    lateral_velocity: 0.1 * (2.0 * uniform() - 1.0),
                    yaw: 2e-3 * (2.0 * uniform() - 1.0),
                    yaw_rate: 0.05 * (2.0 * uniform() - 1.0),
                    roll_rate: 0.05 * (2.0 * uniform() - 1.0),
                    spin_rate: -speed / 0.43 * (1.0 + 2e-3 * (2.0 * uniform() - 1.0)),
                    rail_lateral_displacement: [1e-3 * uniform(), -1e-3 * uniform()],
                    rail_lateral_velocity: [0.01 * uniform(), -0.01 * uniform()],
                },
                vertical_displacement: 2e-4 * uniform() - 2e-5,
                roll: 2e-3 * (2.0 * uniform() - 1.0),
                rail_vertical: [2e-5 * uniform(), -2e-5 * uniform()],
            };
            for side in [Side::Left, Side::Right] {
                let patches = model.wheel_patches(side, &state);
                for patch in &patches[model.patches_in_use()..] {
                    assert_eq!(
                        format!("{patch:?}"),
                        format!("{:?}", ContactPatch::open(side))
                    );
                }
            }
            let with_creep = n % 4 != 0;
            let main_only = wheelset_forces(&model, &state, 0.3, with_creep);
            let every = wheelset_forces(&EveryPatch(&model), &state, 0.3, with_creep);
            assert_eq!(format!("{main_only:?}"), format!("{every:?}"), "{state:?}");
            loaded += main_only
                .wheels
                .iter()
                .filter(|w| w.normal_force > 0.0)
                .count();
            flanging += main_only
                .wheels
                .iter()
                .filter(|w| w.flange_force != 0.0)
                .count();
        }
        // Controls: most wheels carry load and a fair share are in flange contact.
        assert!(
            loaded > 4000 && flanging > 400,
            "{loaded} loaded, {flanging} flanging"
        );
        println!("{loaded} loaded wheels, {flanging} in flange contact, bit-identical");
    }

    /// Oracle: the eager interpolation, [`ProfileContact::points`] (`PointData::lerp` of the
    /// whole row), with the patch formulas of the type's doc applied to it. `wheel_patches`
    /// interpolates lazily (the gap first, the rest of the row only for a loaded point) and
    /// must give the same patches bit for bit: both wheels, both points, lateral positions
    /// across the whole table and beyond it, with roll, vertical and rail offsets that load the
    /// main points and, where the table has one that closes, the second ones.
    #[test]
    fn lazy_patch_interpolation_matches_the_interpolated_row() {
        let lma = ProfileContact::lma_on_60e1().unwrap();
        let (_, s1002) = s1002_on_60e1_near_the_jump();
        let mut uniform = crate::test_rng::uniform(0x1A2B_3C4D_5E6F_7081);
        let mut loaded = [0usize; PATCHES_PER_WHEEL];
        // LMA on 60E1 over its whole table and beyond (no second point closes there), and the
        // S1002 table around its contact jump, where the second point closes.
        for (contact, reach) in [(&*lma, 0.03), (&s1002, 0.8e-3)] {
            for _ in 0..4000 {
                let state = WheelsetState {
                    kinematics: WheelsetKinematics {
                        lateral_displacement: reach * (2.0 * uniform() - 1.0),
                        rail_lateral_displacement: [1e-3 * uniform(), -1e-3 * uniform()],
                        ..WheelsetKinematics::default()
                    },
                    vertical_displacement: 2e-4 * uniform() - 5e-5,
                    roll: 4e-3 * (2.0 * uniform() - 1.0),
                    rail_vertical: [2e-5 * uniform(), -2e-5 * uniform()],
                };
                for side in [Side::Left, Side::Right] {
                    let rail = side_index(side);
                    let y = state.kinematics.lateral_displacement
                        - state.kinematics.rail_lateral_displacement[rail];
                    let patches = contact.wheel_patches(side, &state);
                    for (k, (patch, p)) in patches.iter().zip(contact.points(side, y)).enumerate() {
                        let compression = state.vertical_displacement
                            + p.lateral_offset * state.roll
                            - p.contact_height
                            - state.rail_vertical[rail];
                        let approach = compression * p.cos_angle;
                        let (normal_force, creep) = if approach > 0.0 && p.hertz[2] > 0.0 {
                            let cube_root = (approach / p.hertz[2]).sqrt();
                            let ab = (p.hertz[0] * cube_root) * (p.hertz[1] * cube_root);
                            let ab_root = ab.sqrt();
                            (
                                cube_root * cube_root * cube_root,
                                CreepCoefficients {
                                    longitudinal: ab * p.kalker[0],
                                    lateral: ab * p.kalker[1],
                                    lateral_spin: ab * ab_root * p.kalker[2],
                                    spin: ab * ab * p.kalker[3],
                                },
                            )
                        } else {
                            (0.0, CreepCoefficients::default())
                        };
                        let want = ContactPatch {
                            geometry: WheelContact {
                                side,
                                rolling_radius: p.rolling_radius,
                                contact_angle: p.contact_angle,
                                lateral_offset: p.lateral_offset,
                                flange_force: 0.0,
                            },
                            compression,
                            normal_force,
                            creep,
                        };
                        assert_eq!(format!("{patch:?}"), format!("{want:?}"), "y = {y}");
                        loaded[k] += usize::from(normal_force > 0.0);
                    }
                }
            }
        }
        // Control: main points are loaded often, second (flange) points at least sometimes.
        println!("loaded main, second: {loaded:?}");
        assert!(loaded[0] > 2000 && loaded[1] > 0, "{loaded:?}");
    }

    /// Oracle: Zhai's law inverted by hand. A centred wheelset pressed down by
    /// δ = G·P^(2/3) with P = 70 kN carries P on each wheel; the vertical reaction is P·cos δ₀
    /// (the normal leans by the contact angle δ₀ = atan(1/40)), the lateral components cancel,
    /// and with no creep there is no spin torque. Tolerance 1e-9 relative: same formula, rounding.
    #[test]
    fn centred_wheelset_carries_the_hertz_load_on_each_wheel() {
        let c = contact();
        let p: f64 = 70e3;
        let delta = c.contact_constant() * p.powf(2.0 / 3.0);
        let state = WheelsetState {
            vertical_displacement: delta,
            ..Default::default()
        };
        let f = wheelset_forces(&c, &state, 0.3, false);
        let cos_d = (1.0_f64 / 40.0).atan().cos();
        for w in f.wheels {
            assert!((w.normal_force - p).abs() < 1e-9 * p, "{w:?}");
            assert!((w.vertical_force - p * cos_d).abs() < 1e-9 * p);
        }
        assert!((f.axle.force[2] + 2.0 * p * cos_d).abs() < 1e-8 * p);
        assert!(f.axle.force[1].abs() < 1e-8 * p);
        assert!(f.axle.moment[0].abs() < 1e-6 * p);
        assert_eq!(f.axle.moment[1], 0.0);
    }

    /// Oracle: no tension (MODEL.md §5). A wheelset lifted off the rails gets exactly zero force.
    #[test]
    fn lifted_wheelset_gets_no_force() {
        let c = contact();
        let state = WheelsetState {
            vertical_displacement: -1e-4,
            ..Default::default()
        };
        let f = wheelset_forces(&c, &state, 0.3, true);
        assert_eq!(f.axle.as_array(), [0.0; 6]);
    }

    /// Oracle: Kalker's linear theory with the Shen–Hedrick–Elkins factor in closed form, and
    /// the moment arm of a contact force. On a cone with zero contact angle (no spin creepage
    /// in pure rolling) a wheelset spinning slightly too fast (creepage ξ = −1e-5) is driven
    /// forward on each wheel by F = f₁₁|ξ|·(1 − β/3 + β²/27), β = f₁₁|ξ|/(μP) ≈ 0.005, and the
    /// spin torque is −r₀ times the total longitudinal force. Tolerance 1e-9 relative: the same
    /// closed forms evaluated in another order.
    #[test]
    fn small_longitudinal_creep_is_linear_and_loads_the_spin() {
        let geometry = ConstantConicityGeometry {
            contact_angle: 0.0,
            ..ConstantConicityGeometry::default()
        };
        let c = contact_on(geometry);
        let p: f64 = 70e3;
        let v = 50.0;
        let r0 = 0.43;
        let xi = 1e-5;
        let state = WheelsetState {
            vertical_displacement: c.contact_constant() * p.powf(2.0 / 3.0),
            kinematics: WheelsetKinematics {
                forward_speed: v,
                spin_rate: -(v / r0) * (1.0 + xi),
                ..Default::default()
            },
            ..Default::default()
        };
        let f = wheelset_forces(&c, &state, 0.3, true);
        let f11 = c.wheel_patches(Side::Left, &state)[0].creep;
        // The spin rate makes the wheel's contact point move backwards: ξ = (V − ω r)/V = −xi.
        let linear = f11.longitudinal * xi;
        let beta = linear / (0.3 * p);
        let expected = linear * (1.0 - beta / 3.0 + beta * beta / 27.0);
        for w in f.wheels {
            let err = (w.longitudinal_force - expected) / expected;
            assert!(err.abs() < 1e-9, "{} vs {expected}", w.longitudinal_force);
        }
        let fx = f.axle.force[0];
        assert!((f.axle.moment[1] + r0 * fx).abs() < 1e-9 * fx.abs());
    }
    /// A free wheelset rolling at `speed` [m/s], loaded by `axle_load` [N] at its centre,
    /// started at lateral displacement `y0` [m] spinning at pure rolling V/r₀; integrated over
    /// `distance` [m] (RK4, 1e-4 s) in Y, Z, roll, yaw and spin (the spin must be free: with
    /// it held, unequal f₁₁ of the two wheels would weight their radii and change the
    /// kinematics). Z and roll are critically damped so the Hertz vibration dies out.
    /// Returns the samples (t [s], y [m]).
    pub(super) fn free_wheelset_run<C: ContactModel>(
        contact: &C,
        speed: f64,
        axle_load: f64,
        y0: f64,
        distance: f64,
    ) -> Vec<(f64, f64)> {
        let r0 = contact.nominal_rolling_radius();
        let (m, j_roll, j_yaw, j_spin) = (2000.0, 1200.0, 1200.0, 120.0);
        let (c_z, c_roll) = (4e6, 2.2e6);
        // q = [y, z, φ, ψ, θ_w], w = rates.
        let rates = |q: [f64; 5], w: [f64; 5]| -> [f64; 5] {
            let state = WheelsetState {
                kinematics: WheelsetKinematics {
                    forward_speed: speed,
                    lateral_displacement: q[0],
                    lateral_velocity: w[0],
                    roll_rate: w[2],
                    yaw: q[3],
                    yaw_rate: w[3],
                    spin_rate: -w[4],
                    ..Default::default()
                },
                vertical_displacement: q[1],
                roll: q[2],
                rail_vertical: [0.0; 2],
            };
            let f = wheelset_forces(contact, &state, 0.3, true);
            [
                f.axle.force[1] / m,
                (f.axle.force[2] + axle_load - c_z * w[1]) / m,
                (f.axle.moment[0] - c_roll * w[2]) / j_roll,
                f.axle.moment[2] / j_yaw,
                f.axle.moment[1] / j_spin,
            ]
        };
        let dt = 1e-4;
        let steps = (distance / speed / dt).round() as usize;
        let mut q = [y0, 0.0, 0.0, 0.0, 0.0];
        let mut w = [0.0, 0.0, 0.0, 0.0, speed / r0];
        // Start near the vertical equilibrium (fixed-point iteration on the axle load).
        for _ in 0..60 {
            let state = WheelsetState {
                vertical_displacement: q[1],
                kinematics: WheelsetKinematics {
                    lateral_displacement: y0,
                    ..Default::default()
                },
                ..Default::default()
            };
            let f = wheelset_forces(contact, &state, 0.3, false);
            q[1] += (f.axle.force[2] + axle_load) / 4e9;
        }
        let add = |a: [f64; 5], b: [f64; 5], h: f64| [0, 1, 2, 3, 4].map(|i| a[i] + h * b[i]);
        let mut out = Vec::with_capacity(steps);
        for k in 0..steps {
            let k1 = (w, rates(q, w));
            let (q2, w2) = (add(q, k1.0, 0.5 * dt), add(w, k1.1, 0.5 * dt));
            let k2 = (w2, rates(q2, w2));
            let (q3, w3) = (add(q, k2.0, 0.5 * dt), add(w, k2.1, 0.5 * dt));
            let k3 = (w3, rates(q3, w3));
            let (q4, w4) = (add(q, k3.0, dt), add(w, k3.1, dt));
            let k4 = (w4, rates(q4, w4));
            for i in 0..5 {
                q[i] += dt / 6.0 * (k1.0[i] + 2.0 * k2.0[i] + 2.0 * k3.0[i] + k4.0[i]);
                w[i] += dt / 6.0 * (k1.1[i] + 2.0 * k2.1[i] + 2.0 * k3.1[i] + k4.1[i]);
            }
            out.push(((k + 1) as f64 * dt, q[0]));
        }
        out
    }

    /// (wavelength [m], mean amplitude [m]) of y(t) at `speed`: mean spacing of upward zero
    /// crossings (linear interpolation) times the speed; amplitude the mean |peak|.
    pub(super) fn wavelength_and_amplitude(samples: &[(f64, f64)], speed: f64) -> (f64, f64) {
        let mut crossings = Vec::new();
        let mut peaks = Vec::new();
        let mut peak: f64 = 0.0;
        for pair in samples.windows(2) {
            let ((t0, y0), (t1, y1)) = (pair[0], pair[1]);
            peak = peak.max(y1.abs());
            if y0 < 0.0 && y1 >= 0.0 {
                crossings.push(t0 + (t1 - t0) * (-y0) / (y1 - y0));
            }
            if (y0 >= 0.0) != (y1 >= 0.0) {
                peaks.push(peak);
                peak = 0.0;
            }
        }
        assert!(crossings.len() >= 3, "{} crossings", crossings.len());
        let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        // The first half-wave starts at y0, not at a peak: skip it.
        let amplitude = peaks.iter().skip(1).sum::<f64>() / (peaks.len() - 1).max(1) as f64;
        (period * speed, amplitude)
    }

    fn profile() -> Arc<ProfileContact> {
        ProfileContact::lma_on_60e1().unwrap()
    }

    /// Oracle: Hertz's law from the raw table (HertzGeometry::new from the centred row's gap
    /// curvatures, not the precomputed coefficients) and the vertical force balance. A centred
    /// wheelset pressed down by Δz carries P = (Δz·cos δ₀/c_δ)^(3/2) on each wheel (left = right
    /// by the mirror symmetry of the table); its vertical reaction is 2P·cos δ₀, the lateral
    /// components cancel. A roll φ lowers the right wheel (module convention): the right wheel's
    /// load rises, the left's falls. Tolerance 1e-9: the same closed form, rounding only.
    #[test]
    fn profile_centred_wheelset_carries_the_hertz_load() {
        let c = profile();
        let table = ProfileContact::lma_on_60e1_table().unwrap();
        let centred = table.at(0.0).unwrap();
        let (a, b) = centred.right.gap_curvatures();
        let hertz = HertzGeometry::new(
            a,
            b,
            &ContactMaterials::STEEL_ON_STEEL,
            &HertzTable::embedded().unwrap(),
        )
        .unwrap();
        let cos_d = centred.right.contact_angle.cos();
        let p: f64 = 70e3;
        let dz = hertz.approach_coefficient * p.powf(2.0 / 3.0) / cos_d;
        let state = WheelsetState {
            vertical_displacement: dz,
            ..Default::default()
        };
        let f = wheelset_forces(c.as_ref(), &state, 0.3, false);
        println!(
            "centred LMA/60E1: delta0 {:.6} rad, c_delta {:.4e} m/N^(2/3), dz {:.4e} m, P {:.2} {:.2} N",
            centred.right.contact_angle, hertz.approach_coefficient, dz,
            f.wheels[0].normal_force, f.wheels[1].normal_force
        );
        for w in f.wheels {
            assert!((w.normal_force - p).abs() < 1e-9 * p, "{w:?}");
            assert_eq!(w.second_normal_force, 0.0);
        }
        assert!((f.axle.force[2] + 2.0 * p * cos_d).abs() < 1e-8 * p);
        assert!(f.axle.force[1].abs() < 1e-8 * p);
        let rolled = WheelsetState {
            roll: 1e-5,
            ..state
        };
        let f = wheelset_forces(c.as_ref(), &rolled, 0.3, false);
        assert!(f.wheels[1].normal_force > p && f.wheels[0].normal_force < p);
    }

    /// Oracle: Klingel's kinematic wavelength L = 2π√(r₀e₀/λ_e) with λ_e the table's equivalent
    /// conicity at the oscillation's amplitude by EN 15302's wavelength definition
    /// (`equivalent_conicity_wavelength`, the nonlinear kinematic motion of the same Δr(y)), and
    /// e₀ the centred contact's lateral offset. A free wheelset at 5 m/s under 140 kN is almost
    /// kinematic (creep forces ~1e7 N per unit creepage against inertia forces ∝ V²), so the
    /// simulated wavelength must match within 5 % (issue 4); the harmonic λ_e is printed too.
    #[test]
    fn profile_kinematic_wavelength_matches_klingel_with_the_tables_conicity() {
        let c = profile();
        let table = ProfileContact::lma_on_60e1_table().unwrap();
        let e0 = table.at(0.0).unwrap().right.lateral_offset;
        let speed = 5.0;
        let samples = free_wheelset_run(c.as_ref(), speed, 140e3, 3e-3, 70.0);
        let (wavelength, amplitude) = wavelength_and_amplitude(&samples, speed);
        let lambda = table.equivalent_conicity_wavelength(amplitude).unwrap();
        let harmonic = table.equivalent_conicity(amplitude).unwrap();
        let klingel = 2.0 * PI * (0.43 * e0 / lambda).sqrt();
        println!(
            "LMA/60E1 free wheelset: wavelength {wavelength:.3} m at amplitude {:.3} mm; Klingel {klingel:.3} m with lambda_e {lambda:.4} (harmonic {harmonic:.4}), e0 {e0:.4} m",
            amplitude * 1e3
        );
        assert!((wavelength / klingel - 1.0).abs() < 0.05);
    }

    /// Oracle: a second method. At small amplitude the profile contact and the constant
    /// conicity contact with λ = λ_e(A) of the table (harmonic linearisation, SOURCES.md §5) must
    /// give the same kinematic wavelength within 5 % (both ≈ Klingel).
    #[test]
    fn profile_and_constant_conicity_agree_at_small_amplitude() {
        let c = profile();
        let table = ProfileContact::lma_on_60e1_table().unwrap();
        let speed = 5.0;
        let samples = free_wheelset_run(c.as_ref(), speed, 140e3, 2e-3, 70.0);
        let (profile_wavelength, amplitude) = wavelength_and_amplitude(&samples, speed);
        let lambda = table.equivalent_conicity(amplitude).unwrap();
        let geometry = ConstantConicityGeometry {
            equivalent_conicity: lambda,
            ..ConstantConicityGeometry::default()
        };
        let cone = contact_on(geometry);
        let samples = free_wheelset_run(&cone, speed, 140e3, 2e-3, 70.0);
        let (cone_wavelength, _) = wavelength_and_amplitude(&samples, speed);
        println!(
            "amplitude {:.3} mm, lambda_e {lambda:.4}: profile {profile_wavelength:.3} m, constant conicity {cone_wavelength:.3} m",
            amplitude * 1e3
        );
        assert!((profile_wavelength / cone_wavelength - 1.0).abs() < 0.05);
    }

    /// The rigid-contact table of S1002 on 60E1 (r₀ 0.46 m, flange-back 1360 mm) for |y| ≤
    /// 0.6 mm every 0.02 mm, where a second tread point almost touches, and its contact.
    fn s1002_on_60e1_near_the_jump() -> (ProfileContactTable, ProfileContact) {
        use crate::wheel_rail::profile::S1002_WHEEL_TEXT;
        let wheel = parse_profile("s1002", S1002_WHEEL_TEXT).unwrap();
        let rail = parse_profile("60e1", RAIL_60E1_TEXT).unwrap();
        let dims = TrackWheelsetDimensions {
            nominal_rolling_radius: 0.46,
            flange_back_distance: 1.360,
            ..TrackWheelsetDimensions::default()
        };
        let solver = ContactGeometrySolver::new(&wheel, &rail, dims).unwrap();
        let table = ProfileContactTable::build(&solver, 0.6e-3, 0.02e-3).unwrap();
        let contact = ProfileContact::from_table(&table).unwrap();
        (table, contact)
    }

    /// Oracle: Hertz's law of the second point from the raw table (its own curvatures and
    /// contact angle) with the gap g₂ subtracted. S1002 on 60E1 (r₀ 0.46 m, flange-back 1360 mm)
    /// has a contact jump near y = 0.3 mm where a second tread point is almost touching; pressed
    /// down by Δz > g₂ both patches carry load: P₁ = (Δz·cos δ₁/c_δ₁)^(3/2) and P₂ =
    /// ((Δz − g₂)·cos δ₂/c_δ₂)^(3/2). Evaluated at a table row (interpolation weight 0 or 1):
    /// tolerance 1e-6 relative for round-off in the row position.
    #[test]
    fn second_point_closes_into_a_second_patch() {
        let (table, contact) = s1002_on_60e1_near_the_jump();
        let row = table
            .rows()
            .iter()
            .filter(|r| r.lateral_displacement > 0.0)
            .min_by(|a, b| a.right_second.gap.total_cmp(&b.right_second.gap))
            .copied()
            .unwrap();
        let g2 = row.right_second.gap;
        assert!(g2 < 2e-5, "second gap {g2}");
        let hertz = |p: &ContactPoint| {
            let (a, b) = p.gap_curvatures();
            HertzGeometry::new(
                a,
                b,
                &ContactMaterials::STEEL_ON_STEEL,
                &HertzTable::embedded().unwrap(),
            )
            .unwrap()
        };
        let y = row.lateral_displacement;
        let dz = g2 + 5e-5;
        // The wheel points' descent at rigid contact: z₀ + l·φ₀ (+ gap for the second).
        let base = row.axle_vertical_position;
        let main_dz = dz + base - (base + row.right.lateral_offset * row.roll);
        let second_dz = dz + base - (base + row.right_second.lateral_offset * row.roll) - g2;
        let state = WheelsetState {
            vertical_displacement: dz + base,
            kinematics: WheelsetKinematics {
                lateral_displacement: y,
                ..Default::default()
            },
            ..Default::default()
        };
        let patches = contact.wheel_patches(Side::Right, &state);
        let law = |p: &ContactPoint, d: f64| {
            (d * p.contact_angle.cos() / hertz(p).approach_coefficient).powf(1.5)
        };
        let (p1, p2) = (law(&row.right, main_dz), law(&row.right_second, second_dz));
        println!(
            "S1002 y = {:.3} mm, g2 = {g2:.3e} m: P1 {:.1} (hand {p1:.1}) N, P2 {:.1} (hand {p2:.1}) N",
            y * 1e3,
            patches[0].normal_force,
            patches[1].normal_force
        );
        assert!(p2 > 0.0);
        assert!((patches[0].normal_force / p1 - 1.0).abs() < 1e-6);
        assert!((patches[1].normal_force / p2 - 1.0).abs() < 1e-6);
        // Lifted by more than the compression, nothing touches.
        let lifted = WheelsetState {
            vertical_displacement: base - 1e-4,
            ..state
        };
        let patches = contact.wheel_patches(Side::Right, &lifted);
        assert_eq!(patches[0].normal_force + patches[1].normal_force, 0.0);
    }
}
