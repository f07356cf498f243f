//! Normal wheel–rail contact (MODEL.md §5): Zhai's nonlinear Hertz law and the general
//! elliptical Hertz solution from the relative curvatures.
//!
//! Zhai's law P = (δ_N/G)^(3/2) is the elliptical Hertz law with the geometry lumped into one
//! constant G [m/N^(2/3)]. [`HertzGeometry`] computes that same constant (its
//! `approach_coefficient`) from curvatures and materials, so profile-based contact can replace
//! the empirical G later without changing the force law.

use super::{parse_field, require_non_negative, require_positive, split_csv};
use super::{ContactMaterials, WheelRailError};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Wheel tread type selecting Zhai's empirical contact constant G.
///
/// Source for which constant belongs to which tread: the vehicle–track coupled dynamics
/// (VTCD) MATLAB script found in the public code index (file id 14706505793,
/// `VTCD_DataGeneration`), which selects `G=4.57*R^(-0.149)*1e-8` for `锥形` (conical) and
/// `G=3.86*R^(-0.115)*1e-8` for `磨耗型` (worn-type) treads. This matches Zhai's
/// *Vehicle–Track Coupled Dynamics* (conical: 4.57, worn: 3.86), which we could not read directly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TreadType {
    /// Conical tread: G = 4.57·R^(−0.149)·1e-8 m/N^(2/3).
    Conical,
    /// Worn-type (e.g. LM/LMA) tread: G = 3.86·R^(−0.115)·1e-8 m/N^(2/3).
    Worn,
}

/// Zhai's wheel–rail contact constant G [m/N^(2/3)] for wheel radius R [m].
///
/// The fit is in SI as published (R in m, G in m/N^(2/3)); no unit conversion is involved.
pub fn zhai_contact_constant(tread: TreadType, wheel_radius: f64) -> Result<f64, WheelRailError> {
    let radius = require_positive("wheel_radius", wheel_radius)?;
    Ok(match tread {
        TreadType::Conical => 4.57e-8 * radius.powf(-0.149),
        TreadType::Worn => 3.86e-8 * radius.powf(-0.115),
    })
}

/// Zhai's normal contact force P = (δ_N/G)^(3/2) [N] for compression δ_N [m] (positive =
/// wheel pressed into rail) and contact constant G [m/N^(2/3)]; 0 when δ_N ≤ 0 (never tensile).
///
/// Hot path: no allocation, one branch. A non-positive or non-finite G gives 0. δ_N/G is
/// δ_N·(1/G) ([`compression_ratio`]).
#[inline]
pub fn zhai_normal_force(normal_compression: f64, contact_constant: f64) -> f64 {
    if normal_compression > 0.0 && contact_constant > 0.0 {
        let ratio = compression_ratio(normal_compression, contact_constant);
        ratio * ratio.sqrt()
    } else {
        0.0
    }
}

/// δ_N/G [N^(2/3)] as δ_N·(1/G), within an ulp of the quotient: 1/G does not wait for the
/// compression, so the wheel–rail chain (compression → P → creep saturation) gets a product
/// instead of a division. [`zhai_normal_force`] and the Hertz ellipse's P^(1/3) = √(δ_N/G) of
/// the constant-conicity contact use it alike, so P and P^(1/3) stay consistent.
#[inline]
pub fn compression_ratio(normal_compression: f64, contact_constant: f64) -> f64 {
    normal_compression * (1.0 / contact_constant)
}

/// Tangent contact stiffness dP/dδ_N = (3/2)·P^(1/3)/G [N/m] of Zhai's law at load P [N].
#[inline]
pub fn zhai_contact_stiffness(normal_force: f64, contact_constant: f64) -> f64 {
    if normal_force > 0.0 && contact_constant > 0.0 {
        1.5 * normal_force.cbrt() / contact_constant
    } else {
        0.0
    }
}

const HERTZ_TABLE_NAME: &str = "hertz_mn_table.csv";
const HERTZ_TABLE_TEXT: &str = include_str!("../../resources/data/hertz_mn_table.csv");

/// Hertz ellipse coefficients m, n against the auxiliary angle θ (cos θ = |B − A|/(A + B)),
/// parsed once from the embedded `resources/data/hertz_mn_table.csv` (exact elliptic-integral
/// values, see the SOURCES note there).
///
/// Interpolation: cubic Hermite in θ on ln m and ln n (slopes from the three-point formula on
/// the non-uniform grid). ln m is far closer to linear in θ than m itself near small θ, where
/// m grows like θ^(−2/3); the node values are reproduced exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct HertzTable {
    /// θ at the nodes [rad], increasing.
    theta: Vec<f64>,
    /// ln m at the nodes.
    log_m: Vec<f64>,
    /// ln n at the nodes.
    log_n: Vec<f64>,
    /// d(ln m)/dθ at the nodes [1/rad].
    slope_m: Vec<f64>,
    /// d(ln n)/dθ at the nodes [1/rad].
    slope_n: Vec<f64>,
}

impl HertzTable {
    /// Parses the embedded table.
    pub fn embedded() -> Result<Self, WheelRailError> {
        Self::parse(HERTZ_TABLE_TEXT)
    }

    /// Parses a table with header `theta_deg,m,n,...`; θ in degrees (converted to rad here).
    pub fn parse(text: &str) -> Result<Self, WheelRailError> {
        let mut theta = Vec::new();
        let mut log_m = Vec::new();
        let mut log_n = Vec::new();
        for (index, raw) in text.lines().enumerate() {
            let line = index + 1;
            let trimmed = raw.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') || trimmed.starts_with("theta") {
                continue;
            }
            let mut fields = [""; 5];
            if split_csv(trimmed, &mut fields) < 3 {
                return Err(WheelRailError::Table {
                    table: HERTZ_TABLE_NAME,
                    line,
                    message: "expected at least 3 fields theta_deg,m,n",
                });
            }
            let theta_deg = parse_field(HERTZ_TABLE_NAME, line, fields[0])?;
            let m = parse_field(HERTZ_TABLE_NAME, line, fields[1])?;
            let n = parse_field(HERTZ_TABLE_NAME, line, fields[2])?;
            let increasing = match theta.last() {
                Some(&last) => theta_deg.to_radians() > last,
                None => true,
            };
            if !(m > 0.0 && n > 0.0 && increasing) {
                return Err(WheelRailError::Table {
                    table: HERTZ_TABLE_NAME,
                    line,
                    message: "need m > 0, n > 0 and increasing theta",
                });
            }
            theta.push(theta_deg.to_radians());
            log_m.push(m.ln());
            log_n.push(n.ln());
        }
        if theta.len() < 3 {
            return Err(WheelRailError::Table {
                table: HERTZ_TABLE_NAME,
                line: 0,
                message: "fewer than 3 data rows",
            });
        }
        let slope_m = hermite_slopes(&theta, &log_m);
        let slope_n = hermite_slopes(&theta, &log_n);
        Ok(HertzTable {
            theta,
            log_m,
            log_n,
            slope_m,
            slope_n,
        })
    }

    /// Smallest tabulated θ [rad]; narrower ellipses are refused.
    pub fn minimum_angle(&self) -> f64 {
        self.theta.first().copied().unwrap_or(0.0)
    }

    /// Node values (θ [rad], m, n) of row `index`, if it exists.
    pub fn node(&self, index: usize) -> Option<(f64, f64, f64)> {
        Some((
            *self.theta.get(index)?,
            self.log_m.get(index)?.exp(),
            self.log_n.get(index)?.exp(),
        ))
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.theta.len()
    }

    /// True if the table has no rows (never for a parsed table).
    pub fn is_empty(&self) -> bool {
        self.theta.is_empty()
    }

    /// Hertz coefficients (m, n) [-] at θ [rad], θ clamped to the tabulated range.
    pub fn coefficients(&self, theta: f64) -> (f64, f64) {
        let count = self.theta.len();
        if count < 2 {
            return (1.0, 1.0);
        }
        let first = self.theta[0];
        let last = self.theta[count - 1];
        let t = theta.clamp(first, last);
        // Index of the interval [θ_i, θ_{i+1}] containing t (binary search, no allocation).
        let upper = self
            .theta
            .partition_point(|&node| node <= t)
            .clamp(1, count - 1);
        let lower = upper - 1;
        let h = self.theta[upper] - self.theta[lower];
        let s = (t - self.theta[lower]) / h;
        let m = hermite(
            s,
            h,
            self.log_m[lower],
            self.log_m[upper],
            self.slope_m[lower],
            self.slope_m[upper],
        );
        let n = hermite(
            s,
            h,
            self.log_n[lower],
            self.log_n[upper],
            self.slope_n[lower],
            self.slope_n[upper],
        );
        (m.exp(), n.exp())
    }
}

/// Node slopes for cubic Hermite interpolation on a non-uniform grid: the three-point
/// (parabola through neighbours) derivative inside, one-sided parabola at the ends.
fn hermite_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let count = x.len().min(y.len());
    let mut slopes = vec![0.0; count];
    if count < 3 {
        return slopes;
    }
    let three_point = |i0: usize, i1: usize, i2: usize, at: f64| -> f64 {
        let (x0, x1, x2) = (x[i0], x[i1], x[i2]);
        let (y0, y1, y2) = (y[i0], y[i1], y[i2]);
        // Derivative of the Lagrange parabola through the three points, evaluated at `at`.
        y0 * (2.0 * at - x1 - x2) / ((x0 - x1) * (x0 - x2))
            + y1 * (2.0 * at - x0 - x2) / ((x1 - x0) * (x1 - x2))
            + y2 * (2.0 * at - x0 - x1) / ((x2 - x0) * (x2 - x1))
    };
    for (i, slope) in slopes.iter_mut().enumerate() {
        *slope = if i == 0 {
            three_point(0, 1, 2, x[0])
        } else if i == count - 1 {
            three_point(count - 3, count - 2, count - 1, x[count - 1])
        } else {
            three_point(i - 1, i, i + 1, x[i])
        };
    }
    slopes
}

/// Cubic Hermite basis evaluated at local coordinate s ∈ [0, 1] on an interval of width h.
#[inline]
fn hermite(s: f64, h: f64, y0: f64, y1: f64, d0: f64, d1: f64) -> f64 {
    let s2 = s * s;
    let s3 = s2 * s;
    (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * h * d0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * h * d1
}

/// Complete elliptic integral of the first kind K(e) written through the axis ratio
/// k′ = b/a = √(1 − e²): K = π / (2·AGM(1, k′)) (Gauss's arithmetic–geometric mean).
fn elliptic_k_from_axis_ratio(axis_ratio: f64) -> f64 {
    let mut arithmetic = 1.0_f64;
    let mut geometric = axis_ratio.clamp(1e-300, 1.0);
    // Quadratic convergence: 8 iterations reach machine precision for k′ ≥ 1e-3.
    for _ in 0..12 {
        let next = 0.5 * (arithmetic + geometric);
        geometric = (arithmetic * geometric).sqrt();
        arithmetic = next;
        if (arithmetic - geometric).abs() <= 1e-15 * arithmetic {
            break;
        }
    }
    PI / (2.0 * arithmetic)
}

/// Elliptical Hertz contact for fixed curvatures and materials, scaled by the load.
///
/// Curvatures are the coefficients of the undeformed gap h = A·x² + B·y²
/// (Johnson 1985 §4.2), i.e. **half** the sums of the principal curvatures of the two bodies:
/// A = ½(1/R_wheel,x + 1/R_rail,x), B = ½(1/R_wheel,y + 1/R_rail,y) [1/m]; x is the rolling
/// direction, y lateral in the contact plane. For a wheel of rolling radius R on a rail of
/// head radius R_h (straight along x) and a straight-coned tread: A = 1/(2R), B = 1/(2R_h).
///
/// For load P [N]: semi-axes a = c_a·P^(1/3) (along x) and b = c_b·P^(1/3) (along y), approach
/// δ = c_δ·P^(2/3); c_δ plays the role of Zhai's G.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HertzGeometry {
    /// c_a = a/P^(1/3), semi-axis along the rolling direction per cube-root load [m/N^(1/3)].
    pub semi_axis_longitudinal_coefficient: f64,
    /// c_b = b/P^(1/3), lateral semi-axis per cube-root load [m/N^(1/3)].
    pub semi_axis_lateral_coefficient: f64,
    /// c_δ = δ/P^(2/3), normal approach per load^(2/3) [m/N^(2/3)] (Zhai's G).
    pub approach_coefficient: f64,
}

/// Contact-ellipse result at one load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HertzContact {
    /// Semi-axis a along the rolling direction [m].
    pub semi_axis_longitudinal: f64,
    /// Semi-axis b, lateral [m].
    pub semi_axis_lateral: f64,
    /// Normal approach δ of distant points of the two bodies [m].
    pub approach: f64,
    /// Tangent normal stiffness dP/dδ = (3/2)P/δ [N/m].
    pub stiffness: f64,
}

impl HertzGeometry {
    /// Solves the Hertz problem for gap curvatures A (longitudinal) and B (lateral) [1/m].
    ///
    /// Errors when a curvature sum is not positive or the ellipse is narrower than the table
    /// (θ below its first row, b/a < 0.0017): that is a line contact, outside this model.
    pub fn new(
        curvature_longitudinal: f64,
        curvature_lateral: f64,
        materials: &ContactMaterials,
        table: &HertzTable,
    ) -> Result<Self, WheelRailError> {
        let a_curv = require_non_negative("curvature_longitudinal", curvature_longitudinal)?;
        let b_curv = require_non_negative("curvature_lateral", curvature_lateral)?;
        let sum = require_positive(
            "curvature_longitudinal + curvature_lateral",
            a_curv + b_curv,
        )?;
        let cos_theta = ((b_curv - a_curv).abs() / sum).min(1.0);
        let theta = cos_theta.acos();
        if theta < table.minimum_angle() {
            return Err(WheelRailError::InvalidParameter {
                name: "curvature ratio (Hertz theta)",
                value: theta.to_degrees(),
                expected: "theta >= the first row of hertz_mn_table.csv (0.5 deg)",
            });
        }
        let (m, n) = table.coefficients(theta);
        let k_sum = materials.wheel.hertz_constant() + materials.rail.hertz_constant();
        let base = (3.0 * PI * k_sum / (4.0 * sum)).cbrt();
        let major = m * base;
        let minor = n * base;
        // Ellipsoidal pressure p₀ = 3P/(2πab) gives the approach δ = p₀·b·K(e)/E* (Johnson 1985
        // §3.6 and §4.2) = 3P·K(e)/(2π·a·E*), a the major semi-axis.
        let approach = 3.0 * elliptic_k_from_axis_ratio(n / m)
            / (2.0 * PI * major * materials.contact_modulus());
        // The major axis lies along the direction of the smaller curvature.
        let (longitudinal, lateral) = if a_curv <= b_curv {
            (major, minor)
        } else {
            (minor, major)
        };
        Ok(HertzGeometry {
            semi_axis_longitudinal_coefficient: longitudinal,
            semi_axis_lateral_coefficient: lateral,
            approach_coefficient: approach,
        })
    }

    /// Ellipse, approach and stiffness at load P [N] (P ≤ 0 gives a zero contact).
    #[inline]
    pub fn contact(&self, normal_force: f64) -> HertzContact {
        let load = normal_force.max(0.0);
        let cube_root = load.cbrt();
        let approach = self.approach_coefficient * cube_root * cube_root;
        HertzContact {
            semi_axis_longitudinal: self.semi_axis_longitudinal_coefficient * cube_root,
            semi_axis_lateral: self.semi_axis_lateral_coefficient * cube_root,
            approach,
            stiffness: zhai_contact_stiffness(load, self.approach_coefficient),
        }
    }

    /// Semi-axes (a longitudinal, b lateral) [m] at load P [N] (P ≤ 0 gives zeros): the
    /// ellipse of [`Self::contact`] with one `cbrt` and no approach or stiffness (hot path).
    #[inline]
    pub fn semi_axes(&self, normal_force: f64) -> (f64, f64) {
        self.semi_axes_at_cube_root(normal_force.max(0.0).cbrt())
    }

    /// Semi-axes (a, b) [m] from P^(1/3) [N^(1/3)] given directly: under Zhai's law
    /// P = (δ_N/G)^(3/2), so P^(1/3) = √(δ_N/G) and the hot path needs no cube root.
    #[inline]
    pub fn semi_axes_at_cube_root(&self, load_cube_root: f64) -> (f64, f64) {
        (
            self.semi_axis_longitudinal_coefficient * load_cube_root,
            self.semi_axis_lateral_coefficient * load_cube_root,
        )
    }

    /// Ratio a/b [-] of the semi-axes, the same at every load.
    pub fn semi_axis_ratio(&self) -> f64 {
        self.semi_axis_longitudinal_coefficient / self.semi_axis_lateral_coefficient
    }

    /// Inverse law P(δ) = (δ/c_δ)^(3/2) [N] for approach δ [m]; 0 for δ ≤ 0.
    #[inline]
    pub fn normal_force(&self, approach: f64) -> f64 {
        zhai_normal_force(approach, self.approach_coefficient)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;

    const STEEL: ContactMaterials = ContactMaterials::STEEL_ON_STEEL;

    /// Carlson's symmetric integral R_F(x, y, z) by the duplication theorem (Carlson 1995,
    /// Numer. Algorithms 10), a method independent of the AGM used by the library.
    fn carlson_rf(mut x: f64, mut y: f64, mut z: f64) -> f64 {
        for _ in 0..60 {
            let l = (x * y).sqrt() + (y * z).sqrt() + (z * x).sqrt();
            x = 0.25 * (x + l);
            y = 0.25 * (y + l);
            z = 0.25 * (z + l);
        }
        1.0 / ((x + y + z) / 3.0).sqrt()
    }

    /// Carlson's R_D(x, y, z) by duplication.
    fn carlson_rd(mut x: f64, mut y: f64, mut z: f64) -> f64 {
        let mut sum = 0.0;
        let mut factor = 1.0;
        for _ in 0..60 {
            let l = (x * y).sqrt() + (y * z).sqrt() + (z * x).sqrt();
            sum += factor / (z.sqrt() * (z + l));
            factor *= 0.25;
            x = 0.25 * (x + l);
            y = 0.25 * (y + l);
            z = 0.25 * (z + l);
        }
        3.0 * sum + factor * ((x + y + z) / 3.0).powf(-1.5)
    }

    /// K(e), E(e) with parameter e² (Carlson: K = R_F(0, 1−e², 1), E = K − e²R_D/3).
    fn k_and_e(e2: f64) -> (f64, f64) {
        let k = carlson_rf(0.0, 1.0 - e2, 1.0);
        (k, k - e2 * carlson_rd(0.0, 1.0 - e2, 1.0) / 3.0)
    }

    /// Exact Hertz ellipse (major a, minor b, approach δ): Hertz's transcendental equation
    /// B/A = (E/(1−e²) − K)/(K − E) solved for e by bisection (Johnson 1985 §4.2), then
    /// m = (2E/(πk²))^(1/3), k = b/a = √(1−e²) (SOURCES.md §6) and δ = 3P·K/(2π·a·E*).
    fn exact_hertz(a_curv: f64, b_curv: f64, load: f64) -> (f64, f64, f64) {
        let ratio = b_curv.max(a_curv) / b_curv.min(a_curv);
        let (mut lo, mut hi) = (1e-12_f64, 1.0 - 1e-15);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            let (k, e) = k_and_e(mid);
            let value = (e / (1.0 - mid) - k) / (k - e);
            if value > ratio {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let e2 = 0.5 * (lo + hi);
        let (k, e) = k_and_e(e2);
        let axis = (1.0 - e2).sqrt();
        let m = (2.0 * e / (PI * axis * axis)).cbrt();
        let k_sum = 2.0 * Material::STEEL.hertz_constant();
        let base = (3.0 * PI * load * k_sum / (4.0 * (a_curv + b_curv))).cbrt();
        let major = m * base;
        let approach = 3.0 * load * k / (2.0 * PI * major * STEEL.contact_modulus());
        (major, major * axis, approach)
    }

    use super::super::Material;

    /// Oracle: sphere of radius R on a flat (Johnson 1985 Eq. 4.22–4.23): a = (3PR/(4E*))^(1/3),
    /// δ = a²/R. Equal crossed cylinders of radius R give the same gap A = B = 1/(2R). θ = 90°
    /// is a table node (m = n = 1) and K(0) = π/2, so only round-off remains: tolerance 1e-9.
    #[test]
    fn circular_contact_matches_closed_form() {
        let table = HertzTable::embedded().unwrap();
        let radius = 0.02;
        let load = 1000.0;
        let e_star = STEEL.contact_modulus();
        let a_exact = (3.0 * load * radius / (4.0 * e_star)).cbrt();
        let geometry = HertzGeometry::new(0.5 / radius, 0.5 / radius, &STEEL, &table).unwrap();
        let contact = geometry.contact(load);
        assert!((contact.semi_axis_longitudinal / a_exact - 1.0).abs() < 1e-9);
        assert!((contact.semi_axis_lateral / a_exact - 1.0).abs() < 1e-9);
        assert!((contact.approach / (a_exact * a_exact / radius) - 1.0).abs() < 1e-9);
        // Stiffness oracle: dP/dδ = 2E*a for a circular Hertz contact (Johnson Eq. 4.23 derivative).
        assert!((contact.stiffness / (2.0 * e_star * a_exact) - 1.0).abs() < 1e-9);
    }

    /// Oracle: the closed form a = (3PR/(4E*))^(1/3) of the circular case above (1e-9, same
    /// reason), and [`HertzGeometry::contact`] for the wheel/rail ellipse (R 0.43 m on a 0.3 m
    /// head): `semi_axes` must give its semi-axes bit for bit (same operations, so the
    /// hot-path form changes no result), with a/b equal to `semi_axis_ratio` to 1e-15.
    #[test]
    fn semi_axes_match_the_full_contact() {
        let table = HertzTable::embedded().unwrap();
        let radius = 0.02;
        let round = HertzGeometry::new(0.5 / radius, 0.5 / radius, &STEEL, &table).unwrap();
        let a_exact = (3.0 * 1000.0 * radius / (4.0 * STEEL.contact_modulus())).cbrt();
        let (a, b) = round.semi_axes(1000.0);
        assert!((a / a_exact - 1.0).abs() < 1e-9 && (b / a_exact - 1.0).abs() < 1e-9);
        let wheel = HertzGeometry::new(0.5 / 0.43, 0.5 / 0.3, &STEEL, &table).unwrap();
        for load in [0.0, -5.0, 1.0, 7.3e3, 8.0e4, 1.0e6] {
            let full = wheel.contact(load);
            let (a, b) = wheel.semi_axes(load);
            assert_eq!(a.to_bits(), full.semi_axis_longitudinal.to_bits(), "{load}");
            assert_eq!(b.to_bits(), full.semi_axis_lateral.to_bits(), "{load}");
            if load > 0.0 {
                assert!((a / b / wheel.semi_axis_ratio() - 1.0).abs() < 1e-15);
            }
        }
    }

    /// Oracle: ∛P of Zhai's force P = (δ/G)^(3/2) itself (`cbrt`, < 1 ulp). The identity
    /// P^(1/3) = √(δ/G) the hot path uses must hold to 4.5e-16 (2 ulp: the roundings of the
    /// force, of `cbrt` and of `sqrt`) over compressions 1e-9 … 1e-3 m with Zhai's G.
    #[test]
    fn square_root_of_compression_is_the_cube_root_of_the_load() {
        let g = zhai_contact_constant(TreadType::Worn, 0.43).unwrap();
        let mut compression: f64 = 1e-9;
        let mut worst: f64 = 0.0;
        while compression < 1e-3 {
            let load = zhai_normal_force(compression, g);
            let error = ((compression / g).sqrt() / load.cbrt() - 1.0).abs();
            worst = worst.max(error);
            assert!(error <= 4.5e-16, "{compression:e}: {error:e}");
            compression *= 1.013;
        }
        println!("√(δ/G) vs ∛P worst relative difference {worst:e}");
    }

    /// Oracle: exact elliptic-integral Hertz solution evaluated in the test by Carlson
    /// integrals and bisection (independent of the library's table + AGM). Cases between
    /// table nodes, including the wheel/rail case (R 0.43 m on a 0.3 m head, θ ≈ 79.8°) and a
    /// narrow ones (B/A = 50, 1000, 5000). Tolerance 0.5 % as the brief asks; measured errors
    /// (printed) are ≤ 1e-4 for B/A ≤ 50 and ≤ 1.1e-3 at B/A = 5000 (θ ≈ 1.6°).
    #[test]
    fn elliptical_contact_matches_exact_elliptic_integrals() {
        let table = HertzTable::embedded().unwrap();
        let load = 70_000.0;
        let cases = [
            (1.0 / (2.0 * 0.43), 1.0 / (2.0 * 0.3)),
            (1.0, 3.7),
            (1.0, 11.0),
            (1.0, 50.0),
            (1.0, 1000.0),
            (0.001, 5.0),
            (6.0, 1.0),
        ];
        for (a_curv, b_curv) in cases {
            let geometry = HertzGeometry::new(a_curv, b_curv, &STEEL, &table).unwrap();
            let c = geometry.contact(load);
            let (major, minor, approach) = exact_hertz(a_curv, b_curv, load);
            let (long, lat) = if a_curv <= b_curv {
                (major, minor)
            } else {
                (minor, major)
            };
            let err_a = c.semi_axis_longitudinal / long - 1.0;
            let err_b = c.semi_axis_lateral / lat - 1.0;
            let err_d = c.approach / approach - 1.0;
            println!(
                "Hertz A={a_curv:.3} B={b_curv:.3}: a {:.4e} vs exact {long:.4e} ({err_a:+.2e}), b {:.4e} vs {lat:.4e} ({err_b:+.2e}), delta {:.4e} vs {approach:.4e} ({err_d:+.2e})",
                c.semi_axis_longitudinal, c.semi_axis_lateral, c.approach
            );
            assert!(err_a.abs() < 5e-3 && err_b.abs() < 5e-3 && err_d.abs() < 5e-3);
        }
    }

    /// Oracle: the table's own nodes (exact values, SOURCES.md §6) are reproduced by the
    /// interpolation to round-off (ln/exp): tolerance 1e-12 relative.
    #[test]
    fn hertz_table_reproduces_nodes() {
        let table = HertzTable::embedded().unwrap();
        assert_eq!(table.len(), 34);
        for i in 0..table.len() {
            let (theta, m, n) = table.node(i).unwrap();
            let (mi, ni) = table.coefficients(theta);
            assert!((mi / m - 1.0).abs() < 1e-12 && (ni / n - 1.0).abs() < 1e-12);
        }
    }

    /// Oracle: Zhai's G formulas evaluated by hand at R = 0.43 m:
    /// conical 4.57e-8·0.43^−0.149 = 5.1824e-8, worn 3.86e-8·0.43^−0.115 = 4.2534e-8 m/N^(2/3)
    /// (hand values from ln 0.43 = −0.84397; tolerance 1e-4 relative = the hand rounding).
    /// Also compares with the curvature-based Hertz constant of the same wheel on a 0.3 m head
    /// (order of magnitude, as the brief asks) and reports both stiffnesses at 70 kN.
    #[test]
    fn zhai_constant_against_hand_values_and_hertz() {
        let conical = zhai_contact_constant(TreadType::Conical, 0.43).unwrap();
        let worn = zhai_contact_constant(TreadType::Worn, 0.43).unwrap();
        assert!((conical / 5.1824e-8 - 1.0).abs() < 1e-4, "{conical}");
        assert!((worn / 4.2534e-8 - 1.0).abs() < 1e-4, "{worn}");
        let table = HertzTable::embedded().unwrap();
        let geometry =
            HertzGeometry::new(1.0 / (2.0 * 0.43), 1.0 / (2.0 * 0.3), &STEEL, &table).unwrap();
        let g_hertz = geometry.approach_coefficient;
        let load = 70_000.0;
        let k_conical = zhai_contact_stiffness(load, conical);
        let k_worn = zhai_contact_stiffness(load, worn);
        let k_hertz = geometry.contact(load).stiffness;
        println!(
            "G conical {conical:.4e}, worn {worn:.4e}, Hertz(R0.43/R0.3) {g_hertz:.4e} m/N^(2/3); \
             stiffness at 70 kN: conical {k_conical:.4e}, worn {k_worn:.4e}, Hertz {k_hertz:.4e} N/m; \
             Hertz semi-axes a {:.3e} b {:.3e} m",
            geometry.contact(load).semi_axis_longitudinal,
            geometry.contact(load).semi_axis_lateral
        );
        let ratio = g_hertz / conical;
        assert!(ratio > 0.3 && ratio < 3.0, "ratio {ratio}");
    }

    /// Oracle: the quotient δ_N/G. The product with the rounded 1/G is within an ulp of it
    /// (two roundings, relative error ≤ 2·2^-53 = 2.2e-16) over compressions 1e-9 … 1e-3 m and
    /// contact constants 1e-8 … 1e-7 m/N^(2/3) (Zhai's G spans 3e-8 … 5e-8), 100 000 pairs on
    /// grids with irrational steps (this file is also compiled into fmu-tools, which has no
    /// test generator).
    #[test]
    fn compression_ratio_is_the_quotient_to_an_ulp() {
        let mut worst: f64 = 0.0;
        for n in 0..100_000 {
            let (u, w) = (
                (n as f64 * std::f64::consts::SQRT_2).fract(),
                (n as f64 * std::f64::consts::E).fract(),
            );
            let compression = 10f64.powf(-9.0 + 6.0 * u);
            let g = 10f64.powf(-8.0 + w);
            let quotient = compression / g;
            let error = (compression_ratio(compression, g) / quotient - 1.0).abs();
            worst = worst.max(error);
            assert!(error <= 2.3e-16, "{compression:e}/{g:e}: {error:e}");
        }
        println!("δ·(1/G) against δ/G: worst relative difference {worst:e}");
    }

    /// Oracle: P(δ) is the inverse of δ(P) (definition), and no tension for δ ≤ 0.
    #[test]
    fn inverse_law_and_no_tension() {
        let table = HertzTable::embedded().unwrap();
        let geometry = HertzGeometry::new(1.163, 1.667, &STEEL, &table).unwrap();
        let contact = geometry.contact(85_000.0);
        assert!((geometry.normal_force(contact.approach) / 85_000.0 - 1.0).abs() < 1e-12);
        assert_eq!(geometry.normal_force(-1e-5), 0.0);
        assert_eq!(zhai_normal_force(-1e-4, 5e-8), 0.0);
        assert_eq!(zhai_normal_force(0.0, 5e-8), 0.0);
        // Zhai law by hand: δ = G·P^(2/3) with P = 1e5 N: P^(2/3) = 2154.43, G = 5e-8 → 1.0772e-4 m.
        let force = zhai_normal_force(5e-8 * 1e5_f64.powf(2.0 / 3.0), 5e-8);
        assert!((force / 1e5 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn bad_inputs_are_errors() {
        let table = HertzTable::embedded().unwrap();
        assert!(zhai_contact_constant(TreadType::Worn, 0.0).is_err());
        assert!(HertzGeometry::new(0.0, 0.0, &STEEL, &table).is_err());
        assert!(HertzGeometry::new(-1.0, 1.0, &STEEL, &table).is_err());
        // Line-like contact: B/A = 1e6 gives θ < 0.5°.
        assert!(HertzGeometry::new(1e-6, 1.0, &STEEL, &table).is_err());
    }
}
