//! vtcd: FMI 2.0 Co-Simulation FMUs of a high-speed motor car's gear transmission (helical gear
//! pair and five rolling bearings per gearbox) coupled into Zhai's vehicle–track dynamics.
//!
//! The crate is organised by concept: the FMI layer ([`fmi`]) knows nothing of trains; the
//! physical subsystems ([`gear`], [`bearing`], [`wheel_rail`], [`mechanics`], [`drive_unit`])
//! know nothing of C, nor does the flexible slab track ([`track`], coupled to the car in
//! VehicleTrack); the integrator ([`integrator`]) is generic; [`models`] assembles them
//! into the FMUs. The variables of each FMU are declared once, in `modelDescription/*.xml`,
//! from which `build.rs` generates [`generated`].

#[cfg(target_arch = "x86_64")]
mod avx2_lanes;
pub mod bearing;
pub mod drive_unit;
pub mod fmi;
pub mod gear;
pub mod generated;
pub mod integrator;
pub mod irregularity;
pub mod mechanics;
pub mod models;
#[cfg(test)]
mod test_rng;
pub mod track;
pub mod traction;
pub mod wheel_rail;
