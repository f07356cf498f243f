//! Rolling bearings of the drive unit (MODEL.md §2.2, seed Eqs 4–18): tapered roller bearings
//! (TRB 1, 2) carrying the gearbox housing on the axle, cylindrical roller bearings (CRB 3, 4)
//! and a four-point-contact ball bearing (FPCB 5) carrying the pinion in the housing.
//!
//! Each rolling element is a nonlinear Hertzian spring Q_j = K_e·δ_j^p between the rings,
//! at the azimuth θ_j given by the cage angle. [`RollingBearing::evaluate`] turns the relative
//! displacement of the inner ring with respect to the outer ring into the force on the inner
//! ring; the outer ring (housing) receives the opposite force.
//!
//! # Sign convention
//!
//! [`RingDeflection`] is the **inner ring (shaft) minus the outer ring (housing)**, in railway
//! axes (X forward, Y lateral, Z down). MODEL.md's Δ is housing minus shaft, so
//! `RingDeflection = −Δ`. The overlap of element j is
//! δ_j = (d·e_j − g)·cos α + s·d_y·sin α with e_j = (cos θ_j, 0, sin θ_j) in the X–Z plane, so
//! the element that is squeezed is the one on the side towards which the shaft moved. The
//! seed's formula with Δ is the same bearing with every azimuth relabelled by +π
//! (Δ·e_j = d·e_{j+π}); resultants are identical. For the axial term the seed's "+" sign
//! (TRB 1, on Δ_y = housing − shaft) is `axial_sense = −1` here, its "−" sign (TRB 2) is
//! `axial_sense = +1`: `axial_sense = +1` means the bearing resists the shaft moving in +Y
//! relative to the housing. The force on the inner ring is −Σ Q_j·n_j with the contact
//! normal n_j = ∂δ_j/∂d, i.e. minus the gradient of the stored elastic energy.

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(target_arch = "x86_64")]
mod avx512;
mod geometry;
mod rolling_bearing;
mod stiffness;
#[cfg(test)]
mod tests;

pub use geometry::{default_drive_unit_bearings, BearingGeometry, BearingKind};
pub(crate) use rolling_bearing::LoopKernel;
pub use rolling_bearing::{
    BearingLoad, CageRotation, ElementContact, RingDeflection, RollingBearing,
};
pub use stiffness::{
    ball_contact_stiffness, ball_power_law, n_per_mm_pow_to_si, roller_contact_stiffness,
    roller_power_law, series_contact_stiffness, BALL_EXPONENT, ROLLER_EXPONENT,
};

use std::fmt;

/// Error of the bearing module: an invalid parameter or a too-short output buffer.
#[derive(Debug, Clone, PartialEq)]
pub enum BearingError {
    /// A geometry or material parameter is outside its physical range.
    InvalidParameter {
        /// Field name as spelled in [`BearingGeometry`].
        name: &'static str,
        /// The offending value (SI units).
        value: f64,
        /// What was expected, with its unit.
        expected: &'static str,
    },
    /// A caller-provided buffer for per-element results is too short.
    BufferTooShort {
        /// Number of contacts the bearing has.
        needed: usize,
        /// Length of the buffer that was passed.
        provided: usize,
    },
}

impl fmt::Display for BearingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BearingError::InvalidParameter {
                name,
                value,
                expected,
            } => write!(
                f,
                "bearing parameter `{name}` = {value:e} is invalid: expected {expected}"
            ),
            BearingError::BufferTooShort { needed, provided } => write!(
                f,
                "element buffer of length {provided} is too short: the bearing has {needed} contacts"
            ),
        }
    }
}

impl std::error::Error for BearingError {}
