//! Flexible slab track (MODEL.md §4, issue 5): two CHN60 rails as simply supported Timoshenko
//! beams by modal superposition (vertical bending with shear, lateral bending with shear, torsion),
//! discrete rail pads (fasteners) at even spacing, and slabs as Rayleigh–Ritz plates on a
//! viscoelastic CA-mortar foundation (flexible vertically, rigid laterally and in yaw).
//!
//! Frame (MODEL.md §1): X forward, Y lateral to the right, Z down; the left rail at −Y, the right
//! at +Y. The rail–pad coupling goes through discrete sine transforms ([`sine_transform`]), so no
//! mode-shape matrix is stored and the cost per substep is O(N log N) in the support count.
//!
//! The track is a second-order block for Zhai's explicit integrator ([`slab_track::SlabTrack`]
//! has the `accelerations(t, x, v, a)` shape of `integrator::zhai::SecondOrderSystem` and a
//! diagonal mass vector); a window of fixed length moves with the vehicle by whole slab pitches
//! ([`slab_track::SlabTrack::shift_window`]).

mod avx2;
pub mod params;
pub mod rail;
pub(crate) mod simd;
pub mod sine_transform;
pub mod slab;
pub mod slab_track;

#[cfg(test)]
mod tests;

pub use params::{FastenerParams, MortarParams, RailParams, SlabParams, TrackParams, WindowParams};
pub use slab_track::{ContactLoad, RailPointState, RailSide, SlabTrack, TrackEnergy};

use std::fmt;

/// Error of the track module: a bad parameter, a wrong vector length or a point off the window.
#[derive(Clone, Debug, PartialEq)]
pub enum TrackError {
    /// A parameter is out of its admissible range.
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What was expected.
        expected: &'static str,
    },
    /// A vector has the wrong number of entries.
    DimensionMismatch {
        /// Which vector.
        name: &'static str,
        /// Entries found.
        found: usize,
        /// Entries expected.
        expected: usize,
    },
    /// A contact point lies outside the current track window.
    OutsideWindow {
        /// Absolute track position of the point [m].
        position: f64,
        /// Window start [m].
        start: f64,
        /// Window end [m].
        end: f64,
    },
    /// An iterative solve did not converge.
    NotConverged {
        /// Which solve.
        name: &'static str,
        /// Iterations used.
        iterations: usize,
        /// Relative residual reached.
        residual: f64,
    },
}

impl fmt::Display for TrackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidParameter {
                name,
                value,
                expected,
            } => write!(f, "track parameter {name} = {value}: expected {expected}"),
            Self::DimensionMismatch {
                name,
                found,
                expected,
            } => write!(
                f,
                "track vector {name} has {found} entries: expected {expected}"
            ),
            Self::OutsideWindow {
                position,
                start,
                end,
            } => write!(
                f,
                "track position {position} m is outside the track window: expected a position in \
                 [{start}, {end}] m (shift the window with the vehicle)"
            ),
            Self::NotConverged {
                name,
                iterations,
                residual,
            } => write!(
                f,
                "{name} did not converge: relative residual {residual} after {iterations} \
                 iterations, expected below the tolerance"
            ),
        }
    }
}

impl std::error::Error for TrackError {}

/// `Err(InvalidParameter)` unless `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), TrackError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(TrackError::InvalidParameter {
            name,
            value,
            expected: "a finite value > 0",
        })
    }
}

/// `Err(InvalidParameter)` unless `value` is finite and not negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), TrackError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(TrackError::InvalidParameter {
            name,
            value,
            expected: "a finite value >= 0",
        })
    }
}
