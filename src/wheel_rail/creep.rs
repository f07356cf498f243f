//! Tangential wheel–rail contact (MODEL.md §5): creepages, Kalker's linear creep coefficients
//! and the Shen–Hedrick–Elkins saturation.
//!
//! Contact frame: x along the rolling direction (forward), y lateral in the contact plane,
//! n = x × y the contact normal pointing from the wheel **into the rail** (downward, like
//! Zhai's Z). Creepages are wheel minus rail; the linear theory is applied with the signs of
//! the table's header: F_x = −f₁₁ξ, F_y = −f₂₂η − f₂₃φ, M_z = f₂₃η − f₃₃φ, forces and moment
//! **on the wheel**. F_x and F_y oppose the slip whatever the frame; the sign of the f₂₃
//! spin coupling depends on the orientation of n, and we did not confirm from a source that
//! Kalker's tabulated sign belongs to n into the rail (CONTACT's z points into the rail, as far
//! as we know). A test pins the current sign.
//!
//! Spin and C₃₃: Kalker's C₃₃ was not found in any citable public source (SOURCES.md §4; our own
//! searches of code, docs and pages for the table, "C33" and the spin-moment coefficient also
//! failed). The embedded table keeps empty C₃₃ columns; while they are empty, C₃₃ = 0, so spin
//! creepage still acts on the lateral force through f₂₃, the moment keeps the reciprocal term
//! f₂₃η, and only the pure spin moment −f₃₃φ is dropped. It is a small moment (order
//! G(ab)²·C₃₃·φ ≈ 10 N·m at 70 kN on a 1:40 cone, with C₃₃ ≈ 1) beside the yaw moment
//! of the longitudinal creep forces (order 1 kN·m at 3 mm lateral shift). Filling the C₃₃
//! columns of the CSV enables it with no code change.

use super::{parse_field, split_csv, ContactMaterials, WheelRailError};
use serde::{Deserialize, Serialize};

const KALKER_TABLE_NAME: &str = "kalker_coefficients.csv";
const KALKER_TABLE_TEXT: &str = include_str!("../../resources/data/kalker_coefficients.csv");

/// Poisson ratios of the table's three columns [-].
const POISSON_NODES: [f64; 3] = [0.0, 0.25, 0.5];

/// Kalker's dimensionless creepage coefficients C₁₁, C₂₂, C₂₃, C₃₃ at one a/b and ν.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct KalkerCoefficients {
    /// C₁₁, longitudinal [-].
    pub c11: f64,
    /// C₂₂, lateral [-].
    pub c22: f64,
    /// C₂₃ (= −C₃₂), lateral/spin coupling [-].
    pub c23: f64,
    /// C₃₃, spin [-]; 0 while the table has no C₃₃ (see module doc).
    pub c33: f64,
}

/// One row of Kalker's table: values at ν = 0, 0.25, 0.5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct KalkerRow {
    a_over_b: f64,
    c11: [f64; 3],
    c22: [f64; 3],
    c23: [f64; 3],
    c33: [f64; 3],
}

/// Kalker's table of linear creepage coefficients against the semi-axis ratio a/b (a along
/// the rolling direction), parsed once from the embedded `resources/data/kalker_coefficients.csv`
/// (Kalker 1990 Table E.3 via CONTACT's `linrol`; see the SOURCES note there).
///
/// Interpolation is piecewise linear in a/b and linear in ν between the ν = 0, 0.25, 0.5
/// columns: it returns the table values at the nodes and stays between neighbouring node
/// values (monotone between nodes). a/b outside [0.1, 10] and ν outside [0, 0.5] are clamped.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KalkerTable {
    rows: Vec<KalkerRow>,
    has_spin_moment: bool,
}

impl KalkerTable {
    /// Parses the embedded table.
    pub fn embedded() -> Result<Self, WheelRailError> {
        Self::parse(KALKER_TABLE_TEXT)
    }

    /// Parses a table with columns `case,g,a_over_b,C11×3,C22×3,C23×3,C33×3`; the C₃₃ columns
    /// may be empty on every row (then C₃₃ = 0), but not on some rows only.
    pub fn parse(text: &str) -> Result<Self, WheelRailError> {
        let mut rows: Vec<KalkerRow> = Vec::new();
        let mut spin_rows = 0_usize;
        for (index, raw) in text.lines().enumerate() {
            let line = index + 1;
            let trimmed = raw.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') || trimmed.starts_with("case") {
                continue;
            }
            let mut fields = [""; 15];
            if split_csv(trimmed, &mut fields) < 12 {
                return Err(WheelRailError::Table {
                    table: KALKER_TABLE_NAME,
                    line,
                    message: "expected 15 fields case,g,a_over_b,C11x3,C22x3,C23x3,C33x3",
                });
            }
            let mut values = [0.0; 12];
            for (value, field) in values.iter_mut().zip(fields[3..].iter()) {
                *value = if field.is_empty() {
                    f64::NAN
                } else {
                    parse_field(KALKER_TABLE_NAME, line, field)?
                };
            }
            let a_over_b = parse_field(KALKER_TABLE_NAME, line, fields[2])?;
            let row = KalkerRow {
                a_over_b,
                c11: [values[0], values[1], values[2]],
                c22: [values[3], values[4], values[5]],
                c23: [values[6], values[7], values[8]],
                c33: [values[9], values[10], values[11]],
            };
            let required_ok = row
                .c11
                .iter()
                .chain(row.c22.iter())
                .chain(row.c23.iter())
                .all(|v| v.is_finite() && *v > 0.0);
            let increasing = match rows.last() {
                Some(last) => a_over_b > last.a_over_b,
                None => true,
            };
            if !(required_ok && a_over_b > 0.0 && increasing) {
                return Err(WheelRailError::Table {
                    table: KALKER_TABLE_NAME,
                    line,
                    message: "need C11, C22, C23 > 0 and increasing a_over_b > 0",
                });
            }
            let spin_count = row.c33.iter().filter(|v| v.is_finite()).count();
            if spin_count == 3 {
                spin_rows += 1;
            } else if spin_count != 0 {
                return Err(WheelRailError::Table {
                    table: KALKER_TABLE_NAME,
                    line,
                    message: "C33 must be given for all three Poisson ratios or none",
                });
            }
            rows.push(row);
        }
        if rows.len() < 2 {
            return Err(WheelRailError::Table {
                table: KALKER_TABLE_NAME,
                line: 0,
                message: "fewer than 2 data rows",
            });
        }
        let has_spin_moment = spin_rows == rows.len();
        if spin_rows != 0 && !has_spin_moment {
            return Err(WheelRailError::Table {
                table: KALKER_TABLE_NAME,
                line: 0,
                message: "C33 is given on some rows only",
            });
        }
        Ok(KalkerTable {
            rows,
            has_spin_moment,
        })
    }

    /// True if the table carries C₃₃ (the embedded one does not; see module doc).
    pub fn has_spin_moment(&self) -> bool {
        self.has_spin_moment
    }

    /// Tabulated a/b values (for tests and reports).
    pub fn a_over_b_nodes(&self) -> impl Iterator<Item = f64> + '_ {
        self.rows.iter().map(|row| row.a_over_b)
    }

    /// C_ij at semi-axis ratio a/b [-] and Poisson ratio ν [-] (both clamped to the table).
    pub fn coefficients(&self, a_over_b: f64, poisson_ratio: f64) -> KalkerCoefficients {
        let count = self.rows.len();
        let (Some(first), Some(last)) = (self.rows.first(), self.rows.last()) else {
            return KalkerCoefficients::default();
        };
        if count < 2 {
            return KalkerCoefficients::default();
        }
        let ratio = if a_over_b.is_finite() {
            a_over_b.clamp(first.a_over_b, last.a_over_b)
        } else {
            1.0
        };
        let upper = self
            .rows
            .partition_point(|row| row.a_over_b <= ratio)
            .clamp(1, count - 1);
        let (lo, hi) = (&self.rows[upper - 1], &self.rows[upper]);
        let s = (ratio - lo.a_over_b) / (hi.a_over_b - lo.a_over_b);
        let nu = if poisson_ratio.is_finite() {
            poisson_ratio.clamp(POISSON_NODES[0], POISSON_NODES[2])
        } else {
            0.25
        };
        let (column, t) = if nu <= POISSON_NODES[1] {
            (0, nu / POISSON_NODES[1])
        } else {
            (
                1,
                (nu - POISSON_NODES[1]) / (POISSON_NODES[2] - POISSON_NODES[1]),
            )
        };
        let blend = |lo_values: &[f64; 3], hi_values: &[f64; 3]| -> f64 {
            let at_lo = lo_values[column] + t * (lo_values[column + 1] - lo_values[column]);
            let at_hi = hi_values[column] + t * (hi_values[column + 1] - hi_values[column]);
            at_lo + s * (at_hi - at_lo)
        };
        KalkerCoefficients {
            c11: blend(&lo.c11, &hi.c11),
            c22: blend(&lo.c22, &hi.c22),
            c23: blend(&lo.c23, &hi.c23),
            c33: if self.has_spin_moment {
                blend(&lo.c33, &hi.c33)
            } else {
                0.0
            },
        }
    }

    /// Kalker's dimensional creep coefficients for a contact ellipse with semi-axes a (rolling
    /// direction) and b (lateral) [m]: f₁₁ = G·ab·C₁₁, f₂₂ = G·ab·C₂₂, f₂₃ = G(ab)^1.5·C₂₃,
    /// f₃₃ = G(ab)²·C₃₃, with the combined G and ν of `materials`. Zero for a vanished ellipse.
    #[inline]
    pub fn creep_coefficients(
        &self,
        semi_axis_longitudinal: f64,
        semi_axis_lateral: f64,
        materials: &ContactMaterials,
    ) -> CreepCoefficients {
        if !(semi_axis_longitudinal > 0.0 && semi_axis_lateral > 0.0) {
            return CreepCoefficients::default();
        }
        let c = self.coefficients(
            semi_axis_longitudinal / semi_axis_lateral,
            materials.poisson_ratio(),
        );
        let g = materials.shear_modulus();
        let ab = semi_axis_longitudinal * semi_axis_lateral;
        let ab_root = ab.sqrt();
        CreepCoefficients {
            longitudinal: g * ab * c.c11,
            lateral: g * ab * c.c22,
            lateral_spin: g * ab * ab_root * c.c23,
            spin: g * ab * ab * c.c33,
        }
    }
}

/// Kalker's C_ij looked up once for a contact whose semi-axis ratio a/b is fixed (constant
/// curvatures: a and b both scale with P^(1/3)), with the combined shear modulus G [Pa]; the
/// hot-path form of [`KalkerTable::creep_coefficients`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FixedRatioCreep {
    coefficients: KalkerCoefficients,
    shear_modulus: f64,
}

impl FixedRatioCreep {
    /// Looks up C_ij at a/b = `a_over_b` [-] and the materials' ν; stores G [Pa].
    pub fn new(table: &KalkerTable, a_over_b: f64, materials: &ContactMaterials) -> Self {
        FixedRatioCreep {
            coefficients: table.coefficients(a_over_b, materials.poisson_ratio()),
            shear_modulus: materials.shear_modulus(),
        }
    }

    /// f_ij [N, N·m, N·m²] for semi-axes a (longitudinal), b (lateral) [m] of the fixed ratio:
    /// the same formulas as [`KalkerTable::creep_coefficients`], without the table search.
    #[inline]
    pub fn creep_coefficients(
        &self,
        semi_axis_longitudinal: f64,
        semi_axis_lateral: f64,
    ) -> CreepCoefficients {
        if !(semi_axis_longitudinal > 0.0 && semi_axis_lateral > 0.0) {
            return CreepCoefficients::default();
        }
        let c = &self.coefficients;
        let g = self.shear_modulus;
        let ab = semi_axis_longitudinal * semi_axis_lateral;
        let ab_root = ab.sqrt();
        CreepCoefficients {
            longitudinal: g * ab * c.c11,
            lateral: g * ab * c.c22,
            lateral_spin: g * ab * ab_root * c.c23,
            spin: g * ab * ab * c.c33,
        }
    }
}

/// Kalker's linear creep coefficients of one contact.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CreepCoefficients {
    /// f₁₁, longitudinal [N].
    pub longitudinal: f64,
    /// f₂₂, lateral [N].
    pub lateral: f64,
    /// f₂₃, lateral/spin coupling [N·m].
    pub lateral_spin: f64,
    /// f₃₃, spin [N·m²].
    pub spin: f64,
}

/// Creepages of one contact (relative slip velocities over the rolling speed).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Creepages {
    /// ξ, longitudinal creepage [-].
    pub longitudinal: f64,
    /// η, lateral creepage [-].
    pub lateral: f64,
    /// φ, spin creepage [1/m].
    pub spin: f64,
}

/// Velocity of a body's material point at the contact, in the contact frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ContactPointVelocity {
    /// Velocity along x (rolling direction) [m/s].
    pub longitudinal: f64,
    /// Velocity along y (lateral, in the contact plane) [m/s].
    pub lateral: f64,
    /// Angular velocity about the contact normal n [rad/s].
    pub normal_angular: f64,
}

/// Default lower bound on the rolling speed used as creepage denominator [m/s].
///
/// Creepage is undefined at standstill; below this speed the denominator is held at 0.1 m/s so
/// creepages stay finite. Chosen two orders below the lowest speed of interest in the seed's
/// runs (50 km/h = 13.9 m/s), so it never acts in normal running.
pub const MINIMUM_ROLLING_SPEED: f64 = 0.1;

impl Creepages {
    /// Creepages from the wheel's and the rail's contact-point velocities:
    /// ξ = (v_w,x − v_r,x)/V, η = (v_w,y − v_r,y)/V, φ = (ω_w,n − ω_r,n)/V, with
    /// V = max(|rolling_speed|, minimum_rolling_speed) [m/s].
    #[inline]
    pub fn from_velocities(
        wheel: &ContactPointVelocity,
        rail: &ContactPointVelocity,
        rolling_speed: f64,
        minimum_rolling_speed: f64,
    ) -> Creepages {
        let speed = rolling_speed
            .abs()
            .max(minimum_rolling_speed.abs())
            .max(1e-12);
        Creepages {
            longitudinal: (wheel.longitudinal - rail.longitudinal) / speed,
            lateral: (wheel.lateral - rail.lateral) / speed,
            spin: (wheel.normal_angular - rail.normal_angular) / speed,
        }
    }
}

/// Creep forces and spin moment on the wheel, in the contact frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CreepForces {
    /// F_x, longitudinal creep force [N].
    pub longitudinal: f64,
    /// F_y, lateral creep force [N].
    pub lateral: f64,
    /// M_z, spin moment about the contact normal [N·m].
    pub spin_moment: f64,
}

/// Kalker's linear creep forces: F_x = −f₁₁ξ, F_y = −f₂₂η − f₂₃φ, M_z = f₂₃η − f₃₃φ.
#[inline]
pub fn linear_creep_forces(coefficients: &CreepCoefficients, creepages: &Creepages) -> CreepForces {
    CreepForces {
        longitudinal: -coefficients.longitudinal * creepages.longitudinal,
        lateral: -coefficients.lateral * creepages.lateral
            - coefficients.lateral_spin * creepages.spin,
        spin_moment: coefficients.lateral_spin * creepages.lateral
            - coefficients.spin * creepages.spin,
    }
}

/// Shen–Hedrick–Elkins saturation ratio F′/F as a function of β = F/(μN):
/// 1 − β/3 + β²/27 for β ≤ 3, else 1/β. Continuous at β = 3 (both 1/3, to an ulp), equal to 1
/// at β = 0. The thirds and 27ths are products with the rounded 1/3 and 1/27 (within an ulp of
/// the quotients): a division on the substep's longest dependency chain costs 13 cycles, a
/// product 3.
#[inline]
pub fn shen_hedrick_elkins_ratio(beta: f64) -> f64 {
    if beta <= 3.0 {
        1.0 - beta * (1.0 / 3.0) + beta * beta * (1.0 / 27.0)
    } else {
        1.0 / beta
    }
}

/// Applies the Shen–Hedrick–Elkins saturation to linear creep forces: β = √(F_x² + F_y²)/(μN),
/// F′ = μN(β − β²/3 + β³/27) for β ≤ 3 else μN, and F_x, F_y, M_z scaled by F′/F.
///
/// N [N] is the normal force, μ the friction coefficient. N ≤ 0 or μ ≤ 0 gives no force; F = 0
/// gives ratio 1 (no NaN). No allocation; two branches.
#[inline]
pub fn shen_hedrick_elkins(
    linear: &CreepForces,
    normal_force: f64,
    friction_coefficient: f64,
) -> CreepForces {
    let limit = friction_coefficient * normal_force;
    if limit.is_nan() || limit <= 0.0 {
        return CreepForces::default();
    }
    // √(F_x² + F_y²) (about 4× cheaper than `hypot`, within an ulp or so of it); `hypot`
    // only where the squares overflow (|F| > 1e154 N, a state far past any physical one) or
    // an input is NaN or infinite, so those cases keep hypot's result.
    let (x, y) = (linear.longitudinal, linear.lateral);
    let squares = x * x + y * y;
    let resultant = if squares < f64::INFINITY {
        squares.sqrt()
    } else {
        x.hypot(y)
    };
    // β = F/(μN) as F·(1/(μN)): the reciprocal is ready long before F (which waits on the
    // creep coefficients' square roots), so the chain gets a product instead of a division.
    let inverse_limit = 1.0 / limit;
    let ratio = shen_hedrick_elkins_ratio(resultant * inverse_limit);
    CreepForces {
        longitudinal: ratio * linear.longitudinal,
        lateral: ratio * linear.lateral,
        spin_moment: ratio * linear.spin_moment,
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;

    const STEEL: ContactMaterials = ContactMaterials::STEEL_ON_STEEL;

    /// Oracle: the per-call table lookup [`KalkerTable::creep_coefficients`] (a second method:
    /// it recomputes a/b, searches and interpolates the table on every call). For the
    /// GearBearing wheel–rail ellipse (a, b ∝ P^(1/3)) at loads 1 N … 1 MN the fixed-ratio form
    /// must agree to 1e-14 relative: the only difference is that the per-call a/b is
    /// (a₀P^⅓)/(b₀P^⅓), an ulp or two away from a₀/b₀, moving the linear blend by ~1e-16.
    #[test]
    fn fixed_ratio_creep_matches_the_per_call_lookup() {
        let table = KalkerTable::embedded().unwrap();
        let (a0, b0) = (3.1e-4, 4.4e-4);
        let fixed = FixedRatioCreep::new(&table, a0 / b0, &STEEL);
        let mut load: f64 = 1.0;
        let mut worst: f64 = 0.0;
        while load <= 1e6 {
            let root = load.cbrt();
            let (a, b) = (a0 * root, b0 * root);
            let want = table.creep_coefficients(a, b, &STEEL);
            let got = fixed.creep_coefficients(a, b);
            for (w, g) in [
                (want.longitudinal, got.longitudinal),
                (want.lateral, got.lateral),
                (want.lateral_spin, got.lateral_spin),
            ] {
                let error = (g / w - 1.0).abs();
                worst = worst.max(error);
                assert!(error < 1e-14, "load {load}: {g} vs {w}");
            }
            assert_eq!(got.spin, want.spin);
            load *= 1.7;
        }
        assert_eq!(
            fixed.creep_coefficients(0.0, b0),
            CreepCoefficients::default()
        );
        println!("fixed-ratio creep worst relative difference {worst:e}");
    }

    /// Oracle: the published table itself (kalker_coefficients.csv, Kalker 1990 Table E.3). At
    /// every node and at ν = 0, 0.25, 0.5 the interpolation must return the node exactly
    /// (tolerance 1e-12: it is a linear blend with weight 0 or 1, so only round-off).
    /// Spot values typed from the CSV: a/b = 1, ν = 0.25 → 4.12 / 3.67 / 1.47; a/b = 0.8,
    /// ν = 0.25 → C23 = 1.25 (the value SOURCES.md §4 confirms against the 1.15 typo).
    #[test]
    fn kalker_table_reproduces_nodes() {
        let table = KalkerTable::embedded().unwrap();
        assert!(!table.has_spin_moment());
        let c = table.coefficients(1.0, 0.25);
        assert!((c.c11 - 4.12).abs() < 1e-12 && (c.c22 - 3.67).abs() < 1e-12);
        assert!((c.c23 - 1.47).abs() < 1e-12 && c.c33 == 0.0);
        assert!((table.coefficients(0.8, 0.25).c23 - 1.25).abs() < 1e-12);
        let c = table.coefficients(10.0, 0.5);
        assert!((c.c11 - 12.9).abs() < 1e-12 && (c.c22 - 16.0).abs() < 1e-12);
        for row in &table.rows {
            for (k, nu) in POISSON_NODES.iter().enumerate() {
                let c = table.coefficients(row.a_over_b, *nu);
                assert!((c.c11 - row.c11[k]).abs() < 1e-12);
                assert!((c.c22 - row.c22[k]).abs() < 1e-12);
                assert!((c.c23 - row.c23[k]).abs() < 1e-12);
            }
        }
    }

    /// Oracle: monotonicity of a piecewise-linear interpolant — between two nodes every
    /// interpolated value lies between the node values (inclusive), for all three coefficients
    /// and at ν = 0.3 (steel), sampled at 50 points per interval.
    #[test]
    fn kalker_interpolation_is_monotonic_between_nodes() {
        let table = KalkerTable::embedded().unwrap();
        let nodes: Vec<f64> = table.a_over_b_nodes().collect();
        for pair in nodes.windows(2) {
            let lo = table.coefficients(pair[0], 0.3);
            let hi = table.coefficients(pair[1], 0.3);
            for i in 0..=50 {
                let x = pair[0] + (pair[1] - pair[0]) * (i as f64) / 50.0;
                let c = table.coefficients(x, 0.3);
                for (v, a, b) in [
                    (c.c11, lo.c11, hi.c11),
                    (c.c22, lo.c22, hi.c22),
                    (c.c23, lo.c23, hi.c23),
                ] {
                    assert!(v >= a.min(b) - 1e-12 && v <= a.max(b) + 1e-12);
                }
            }
        }
        // Linear in ν: the ν = 0.3 value is 0.8·C(0.25) + 0.2·C(0.5) (1.0 row: 4.416).
        let c = table.coefficients(1.0, 0.3);
        assert!((c.c11 - (0.8 * 4.12 + 0.2 * 5.2)).abs() < 1e-12);
    }

    /// Oracle: Kalker's definitions f₁₁ = G·ab·C₁₁ etc. evaluated by hand for a circle
    /// a = b = 6 mm, ν = 0.3 (C11 = 4.336, C22 = 3.732, C23 = 1.502 by linear ν blend of the
    /// a/b = 1 row) and steel G = 7.9192e10 Pa: f₁₁ = 7.9192e10·3.6e-5·4.336 = 1.2362e7 N.
    #[test]
    fn creep_coefficients_by_hand() {
        let table = KalkerTable::embedded().unwrap();
        let f = table.creep_coefficients(0.006, 0.006, &STEEL);
        let g = STEEL.shear_modulus();
        let c11 = 0.8 * 4.12 + 0.2 * 5.2;
        let c22 = 0.8 * 3.67 + 0.2 * 3.98;
        let c23 = 0.8 * 1.47 + 0.2 * 1.63;
        assert!((f.longitudinal / (g * 3.6e-5 * c11) - 1.0).abs() < 1e-12);
        assert!((f.lateral / (g * 3.6e-5 * c22) - 1.0).abs() < 1e-12);
        assert!((f.lateral_spin / (g * 3.6e-5 * 0.006 * c23) - 1.0).abs() < 1e-12);
        assert!((f.longitudinal / 1.2362e7 - 1.0).abs() < 2e-4);
        assert_eq!(f.spin, 0.0);
        assert_eq!(
            table.creep_coefficients(0.0, 0.006, &STEEL),
            CreepCoefficients::default()
        );
    }

    fn typical_coefficients() -> CreepCoefficients {
        KalkerTable::embedded()
            .unwrap()
            .creep_coefficients(0.0071, 0.0052, &STEEL)
    }

    /// Oracle: Taylor expansion of SHE at small β: F′ = μN·β(1 − β/3 + …), so at β = 0.01 the
    /// force is f₁₁ξ·(1 − 0.00333): within 1 % of the linear slope (brief), and in fact equal to
    /// the closed form 1 − β/3 + β²/27 to 1e-12.
    #[test]
    fn small_creepage_is_linear_with_slope_f11() {
        let f = typical_coefficients();
        let normal = 70_000.0;
        let mu = 0.3;
        let xi = 0.01 * mu * normal / f.longitudinal; // gives β = 0.01
        let linear = linear_creep_forces(
            &f,
            &Creepages {
                longitudinal: xi,
                lateral: 0.0,
                spin: 0.0,
            },
        );
        let saturated = shen_hedrick_elkins(&linear, normal, mu);
        let slope = -saturated.longitudinal / xi;
        println!(
            "SHE at beta=0.01: slope {slope:.6e} vs f11 {:.6e}",
            f.longitudinal
        );
        assert!((slope / f.longitudinal - 1.0).abs() < 0.01);
        let expected = 1.0 - 0.01 / 3.0 + 1e-4 / 27.0;
        assert!((slope / f.longitudinal - expected).abs() < 1e-12);
    }

    /// Oracle: Coulomb limit. At large creepage (β = 1000) SHE gives |F| = μN exactly (β > 3
    /// branch), checked within 0.1 % as the brief asks; combined ξ, η saturate to a resultant
    /// μN while keeping the direction of the linear force (ratio F_y/F_x unchanged).
    #[test]
    fn large_creepage_saturates_at_mu_n() {
        let f = typical_coefficients();
        let normal = 70_000.0;
        let mu = 0.3;
        let xi = 1000.0 * mu * normal / f.longitudinal;
        let pure = shen_hedrick_elkins(
            &linear_creep_forces(
                &f,
                &Creepages {
                    longitudinal: xi,
                    lateral: 0.0,
                    spin: 0.0,
                },
            ),
            normal,
            mu,
        );
        assert!((pure.longitudinal.abs() / (mu * normal) - 1.0).abs() < 1e-3);
        let creep = Creepages {
            longitudinal: 0.05,
            lateral: -0.08,
            spin: 0.0,
        };
        let linear = linear_creep_forces(&f, &creep);
        let combined = shen_hedrick_elkins(&linear, normal, mu);
        let resultant = combined.longitudinal.hypot(combined.lateral);
        println!(
            "combined resultant {resultant:.3} N vs muN {:.3} N",
            mu * normal
        );
        assert!((resultant / (mu * normal) - 1.0).abs() < 1e-3);
        assert!(
            (combined.lateral / combined.longitudinal - linear.lateral / linear.longitudinal).abs()
                < 1e-12
        );
    }

    /// Oracle: the SHE curve F′/(μN) = β − β²/3 + β³/27 equals 1 at β = 3 and its derivative
    /// (1 − β/3)² vanishes there (algebra). Checked numerically: left and right values within
    /// 1e-9 of 1 at β = 3 ± 1e-9, and the one-sided difference slope below 1e-6 at β = 3⁻.
    #[test]
    fn she_curve_is_continuous_with_zero_slope_at_three() {
        let curve = |beta: f64| beta * shen_hedrick_elkins_ratio(beta);
        assert!((curve(3.0) - 1.0).abs() < 1e-15);
        assert!((curve(3.0 - 1e-9) - 1.0).abs() < 1e-9);
        assert!((curve(3.0 + 1e-9) - 1.0).abs() < 1e-9);
        let h = 1e-4;
        let slope_left = (curve(3.0) - curve(3.0 - h)) / h;
        assert!(slope_left.abs() < 1e-6, "{slope_left}");
        // Monotone non-decreasing overall.
        let mut previous = 0.0;
        for i in 0..=600 {
            let value = curve(i as f64 * 0.01);
            assert!(value >= previous - 1e-15);
            previous = value;
        }
    }

    /// Oracle: the ratio with quotients, 1 − β/3 + β²/27. The products with the rounded 1/3 and
    /// 1/27 differ from it by at most 7e-16 (absolute; the ratio lies in [1/3, 1]): ≤ 1.7e-16
    /// in the β/3 term (3·|1/3 − fl(1/3)| and a rounding), ≤ 0.7e-16 in the β²/27 term, and
    /// the two later roundings of each form, ≤ 4.4e-16. 100 001 values of β on [0, 3] (a grid
    /// with an irrational step, both ends included; this file is also compiled into fmu-tools,
    /// which has no test generator).
    #[test]
    fn she_ratio_with_reciprocals_matches_the_quotients() {
        let mut worst: f64 = 0.0;
        for n in 0..=100_000 {
            let beta = (3.0 * (n as f64 * std::f64::consts::SQRT_2).fract()).max(0.0);
            let beta = if n == 100_000 { 3.0 } else { beta };
            let quotients = 1.0 - beta / 3.0 + beta * beta / 27.0;
            let difference = (shen_hedrick_elkins_ratio(beta) - quotients).abs();
            worst = worst.max(difference);
            assert!(difference <= 7e-16, "β = {beta}: {difference:e}");
        }
        println!("SHE ratio against the quotients: worst difference {worst:e}");
    }

    /// Oracle: limits by definition — N = 0 or zero creepage give zero force and no NaN.
    #[test]
    fn zero_normal_force_and_zero_creepage_are_finite() {
        let f = typical_coefficients();
        let linear = linear_creep_forces(
            &f,
            &Creepages {
                longitudinal: 0.01,
                lateral: 0.0,
                spin: 0.1,
            },
        );
        assert_eq!(
            shen_hedrick_elkins(&linear, 0.0, 0.3),
            CreepForces::default()
        );
        assert_eq!(
            shen_hedrick_elkins(&linear, -5.0, 0.3),
            CreepForces::default()
        );
        let none = shen_hedrick_elkins(&CreepForces::default(), 70_000.0, 0.3);
        assert_eq!(none, CreepForces::default());
    }

    /// Oracle: definitions of the creepages and of Kalker's sign convention: a wheel point
    /// slipping backwards relative to the rail (traction) gets a forward force, spin feeds the
    /// lateral force through f₂₃ with the sign of the CSV header's formula.
    #[test]
    fn creepage_helper_and_signs() {
        let wheel = ContactPointVelocity {
            longitudinal: -0.3,
            lateral: 0.02,
            normal_angular: 0.5,
        };
        let rail = ContactPointVelocity::default();
        let c = Creepages::from_velocities(&wheel, &rail, 50.0, MINIMUM_ROLLING_SPEED);
        assert!((c.longitudinal + 0.006).abs() < 1e-15);
        assert!((c.lateral - 0.0004).abs() < 1e-15);
        assert!((c.spin - 0.01).abs() < 1e-15);
        let standstill = Creepages::from_velocities(&wheel, &rail, 0.0, MINIMUM_ROLLING_SPEED);
        assert!((standstill.longitudinal + 3.0).abs() < 1e-12);
        let f = typical_coefficients();
        let forces = linear_creep_forces(&f, &c);
        assert!(forces.longitudinal > 0.0);
        let spin_only = linear_creep_forces(
            &f,
            &Creepages {
                longitudinal: 0.0,
                lateral: 0.0,
                spin: 0.01,
            },
        );
        assert!((spin_only.lateral + f.lateral_spin * 0.01).abs() < 1e-9);
    }
}
