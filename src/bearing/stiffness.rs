//! Hertzian contact stiffness of rollers and balls (seed Eqs 11–15, MODEL.md §2.2) and the
//! fast power laws used on the hot path.

/// Load–deflection exponent p of a line (roller) contact, Q = K·δ^p (Palmgren / ISO/TS 16281).
pub const ROLLER_EXPONENT: f64 = 10.0 / 9.0;

/// Load–deflection exponent p of a point (ball) contact, Q = K·δ^p (Hertz).
pub const BALL_EXPONENT: f64 = 1.5;

/// ISO/TS 16281 line-contact stiffness of one roller for the total raceway-to-raceway
/// deflection, per L_w^(8/9) with L_w in mm: K = 35948·L_w^(8/9) N/mm^(10/9) (seed Eq 13).
const ISO_ROLLER_STIFFNESS_N_PER_MM: f64 = 35948.0;

/// Effective modulus E′ [Pa] of the steel pair the ISO roller constant refers to. Bearing
/// steel, E = 210 GPa and ν = 0.3 (the values of the ISO/TS 16281 ball example used in the
/// tests); the roller stiffness is scaled linearly by E′/E′_steel for other materials, as
/// the line-contact law δ ∝ Q^0.9/(E′^0.9·L^0.8) implies.
const STEEL_EFFECTIVE_MODULUS: f64 = 2.0 / (2.0 * (1.0 - 0.3 * 0.3) / 210.0e9);

/// Converts a stiffness from N/mm^p to N/m^p: multiplies by 1000^p (one mm is 1e-3 m).
pub fn n_per_mm_pow_to_si(stiffness_n_per_mm_pow: f64, exponent: f64) -> f64 {
    stiffness_n_per_mm_pow * 1000.0_f64.powf(exponent)
}

/// Effective modulus E′ = 2/[(1−ν₁²)/E₁ + (1−ν₂²)/E₂] [Pa] (Hamrock's convention).
pub fn effective_modulus(
    youngs_modulus_1: f64,
    poisson_ratio_1: f64,
    youngs_modulus_2: f64,
    poisson_ratio_2: f64,
) -> f64 {
    2.0 / ((1.0 - poisson_ratio_1 * poisson_ratio_1) / youngs_modulus_1
        + (1.0 - poisson_ratio_2 * poisson_ratio_2) / youngs_modulus_2)
}

/// K_e [N/m^(10/9)] of one roller, raceway to raceway (ISO/TS 16281, seed Eq 13), from the
/// effective length L_w [m] and the effective modulus E′ [Pa]. Already the total of the
/// inner and outer contacts: it must not be combined again in series.
pub fn roller_contact_stiffness(effective_roller_length: f64, effective_modulus: f64) -> f64 {
    let length_mm = effective_roller_length * 1000.0;
    let per_mm = ISO_ROLLER_STIFFNESS_N_PER_MM * length_mm.powf(8.0 / 9.0);
    n_per_mm_pow_to_si(per_mm, ROLLER_EXPONENT) * (effective_modulus / STEEL_EFFECTIVE_MODULUS)
}

/// K [N/m^1.5] of one ball–raceway contact, Q = K·δ^1.5, by Brewe–Hamrock's approximations:
/// K = π·κ·E′·√(2ℰR/(9ℱ³)) with κ = 1.0339(R_y/R_x)^0.636, ℰ = 1.0003 + 0.5968·R_x/R_y,
/// ℱ = 1.5277 + 0.6023·ln(R_y/R_x), 1/R = 1/R_x + 1/R_y. R_x [m] is the reduced radius in the
/// rolling direction, R_y [m] across it (both positive for a ball in a conforming groove),
/// E′ [Pa] as in [`effective_modulus`].
pub fn ball_contact_stiffness(
    rolling_radius: f64,
    transverse_radius: f64,
    effective_modulus: f64,
) -> f64 {
    let ratio = transverse_radius / rolling_radius;
    let reduced_radius = 1.0 / (1.0 / rolling_radius + 1.0 / transverse_radius);
    let ellipticity = 1.0339 * ratio.powf(0.636);
    let second_kind = 1.0003 + 0.5968 / ratio;
    let first_kind = 1.5277 + 0.6023 * ratio.ln();
    std::f64::consts::PI
        * ellipticity
        * effective_modulus
        * (2.0 * second_kind * reduced_radius / (9.0 * first_kind.powi(3))).sqrt()
}

/// K_e = [K_i^(−1/p) + K_o^(−1/p)]^(−p) [N/m^p]: two contacts carrying the same load in series
/// (seed Eq 14).
pub fn series_contact_stiffness(inner: f64, outer: f64, exponent: f64) -> f64 {
    (inner.powf(-1.0 / exponent) + outer.powf(-1.0 / exponent)).powf(-exponent)
}

/// δ^(10/9) [m^(10/9)] for δ ≥ 0, as δ·[`ninth_root`](δ); δ = 0 gives 0.
#[inline(always)]
pub fn roller_power_law(overlap: f64) -> f64 {
    overlap * ninth_root(overlap)
}

/// Fast-path range of [`ninth_root`] [-]: normal numbers far from under- and overflow, and
/// far outside any physical overlap (1e-12 … 1e-2 m); elsewhere exp(ln x/9) is used.
const NINTH_ROOT_FAST_RANGE: std::ops::RangeInclusive<f64> = 1e-300..=1e300;
/// Mantissa intervals of the table: 2^6, so |t| ≤ 1/129 in [`ninth_root`].
const NINTH_ROOT_INTERVALS: usize = 64;
/// Bits of the mantissa below the table index.
const NINTH_ROOT_INDEX_SHIFT: u32 = 52 - 6;
pub(crate) const MANTISSA_MASK: u64 = (1 << 52) - 1;
pub(crate) const ONE_BITS: u64 = 0x3FF0_0000_0000_0000;
/// Bits of 2.0.
pub(crate) const TWO_BITS: u64 = 0x4000_0000_0000_0000;
/// Binomial coefficients of (1 + t)^(1/9): C(1/9, n), n = 1 … 6.
const NINTH_ROOT_SERIES: [f64; 6] = [
    1.0 / 9.0,
    -4.0 / 81.0,
    68.0 / 2187.0,
    -442.0 / 19683.0,
    3094.0 / 177147.0,
    -68068.0 / 4782969.0,
];

/// Tables of [`ninth_root`]: 1/m_k and (2^r·m_k)^(1/9) at the interval centres
/// m_k = 1 + (k + ½)/64, k < 64, for r = 0 … 8.
struct NinthRootTable {
    inverse_centre: [f64; NINTH_ROOT_INTERVALS],
    root: [f64; 9 * NINTH_ROOT_INTERVALS],
}

fn ninth_root_table() -> &'static NinthRootTable {
    static TABLE: std::sync::OnceLock<NinthRootTable> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut table = NinthRootTable {
            inverse_centre: [0.0; NINTH_ROOT_INTERVALS],
            root: [0.0; 9 * NINTH_ROOT_INTERVALS],
        };
        for (k, inverse) in table.inverse_centre.iter_mut().enumerate() {
            *inverse = 1.0 / (1.0 + (k as f64 + 0.5) / NINTH_ROOT_INTERVALS as f64);
        }
        for (index, root) in table
            .root
            .iter_mut()
            .enumerate()
            .take(9 * NINTH_ROOT_INTERVALS)
        {
            let (r, k) = (index / NINTH_ROOT_INTERVALS, index % NINTH_ROOT_INTERVALS);
            // 2^r·m_k is exact; ∛∛ then one Newton step on y⁹ = v leaves ≈ ½ ulp.
            let v = f64::from(1u32 << r) * (1.0 + (k as f64 + 0.5) / NINTH_ROOT_INTERVALS as f64);
            let y = v.cbrt().cbrt();
            let y8 = (y * y) * (y * y) * ((y * y) * (y * y));
            *root = y + (v / y8 - y) / 9.0;
        }
        table
    })
}

/// x^(1/9) [-] for x ≥ 0 within ≈ 2 ulp, without `exp`/`ln` (the scalar loops; the vectorized
/// bearing loops use `ninth_root_lane`).
///
/// Measured on the project machine (release, glibc 2.36, no target-cpu): 7.9 ns per call in
/// a throughput loop against 13.1 ns for exp(ln x/9), 19.7 ns against 24.3 ns latency-bound.
///
/// With x = 2^(9q + r)·m, m in [1, 2), r in 0 … 8: x^(1/9) = 2^q·(2^r·m_k)^(1/9)·(1 + t)^(1/9),
/// where m_k is the centre of m's 1/64-wide interval and t = m/m_k − 1, |t| ≤ 1/129. The first
/// factor is exact scaling, the second a table entry, the third the binomial series to t⁶
/// (truncation ≤ |C(1/9, 7)|·t⁷ ≈ 2e-17). Outside [1e-300, 1e300] (and for 0, ∞, NaN) it
/// returns exp(ln x/9), the former implementation, which gives 0 for x = 0.
#[inline(always)]
pub fn ninth_root(x: f64) -> f64 {
    if !NINTH_ROOT_FAST_RANGE.contains(&x) {
        return (x.ln() * (1.0 / 9.0)).exp();
    }
    let table = ninth_root_table();
    let bits = x.to_bits();
    // x is normal and positive here: the biased exponent is in 1 … 2046.
    let exponent = (bits >> 52) as i64 - 1023;
    let (q, r) = (exponent.div_euclid(9), exponent.rem_euclid(9) as usize);
    let k = ((bits & MANTISSA_MASK) >> NINTH_ROOT_INDEX_SHIFT) as usize;
    let mantissa = f64::from_bits((bits & MANTISSA_MASK) | ONE_BITS);
    let (Some(inverse), Some(root)) = (
        table.inverse_centre.get(k),
        table.root.get(r * NINTH_ROOT_INTERVALS + k),
    ) else {
        return (x.ln() * (1.0 / 9.0)).exp();
    };
    let t = mantissa * inverse - 1.0;
    let [c1, c2, c3, c4, c5, c6] = NINTH_ROOT_SERIES;
    // Estrin's scheme: shorter dependency chain than Horner.
    let t2 = t * t;
    let series = t * c1 + t2 * ((c2 + t * c3) + t2 * ((c4 + t * c5) + t2 * c6));
    // 2^q with q in −34 … 34: an exact power of two.
    let scale = f64::from_bits(((q + 1023) as u64) << 52);
    (root + root * series) * scale
}

/// Smallest input of the lane-wise [`ninth_root_lane`] [-] (as [`ninth_root`]'s fast path).
pub(crate) const NINTH_ROOT_LANE_MIN: f64 = 1e-300;
/// Largest input of the lane-wise [`ninth_root_lane`] [-].
pub(crate) const NINTH_ROOT_LANE_MAX: f64 = 1e300;
/// 1.5·2^52: adding it to |y| < 2^51 rounds y to an integer held in the low mantissa bits.
pub(crate) const ROUNDING_MAGIC: f64 = 6_755_399_441_055_744.0;
/// 2^52 with the biased exponent field of 1.0·2^52 (0x433…), for exact u64 → f64 of small ints.
pub(crate) const TWO_POW_52: f64 = 4_503_599_627_370_496.0;

/// Chebyshev interpolant of degree 9 of m^(1/9) on m in [1, 2], in monomial form in
/// t = 2m − 3 in [−1, 1] (computed for this project: interpolation at the 10 Chebyshev nodes in
/// double precision, converted to monomials exactly); relative error ≤ 5.1e-10 over [1, 2].
pub(crate) const NINTH_ROOT_GUESS: [f64; 10] = [
    1.046_081_918_291_328_6,
    0.038_743_774_870_438_99,
    -0.005_739_800_921_435_6,
    0.001_204_647_977_936_757,
    -0.000_290_148_269_628_964_8,
    7.522_940_989_082_017e-5,
    -2.003_989_985_510_657e-5,
    5.611_912_022_729_371e-6,
    -2.059_366_886_442_148_7e-6,
    6.051_591_256_550_637e-7,
];
/// 2^(1/9), 2^(2/9), 2^(3/9), 2^(6/9): the factors of 2^(r/9) for r = 3a + b.
pub(crate) const TWO_POW_NINTHS: [f64; 4] = [
    1.080_059_738_892_306,
    1.166_529_039_576_116_5,
    1.259_921_049_894_873_2,
    1.587_401_051_968_199_4,
];

/// x^(1/9) [-] for x in [[`NINTH_ROOT_LANE_MIN`], [`NINTH_ROOT_LANE_MAX`]] with no table,
/// branch or integer division, so that a loop over lanes vectorizes (the bearings' hot path).
/// The caller guarantees the range (outside it the result is wrong but nothing can fault).
///
/// With x = 2^e·m, m in [1, 2), e = 9q + r: the guess y₀ = 2^q·2^(r/9)·P(m), P the degree-9
/// Chebyshev interpolant [`NINTH_ROOT_GUESS`] (relative error ε₀ ≤ 5.1e-10, plus a few ulp of
/// rounding), then one Newton step on y⁹ = x, y₁ = (8y₀ + x/y₀⁸)/9, whose error is
/// 4ε₀² ≈ 1e-18, far below one ulp: what remains is the round-off of the step (≈ 1–2 ulp;
/// tested against ∛∛x). The split q = round((e − 4)/9) equals ⌊e/9⌋ since (e − 4)/9 =
/// ⌊e/9⌋ + (r − 4)/9 with |r − 4|/9 ≤ 4/9 < ½; 2^(r/9) = A(a)·B(b) with r = 3a + b, four
/// selects. All done in floating point (exact for these small integers).
#[inline(always)]
pub(crate) fn ninth_root_lane(x: f64) -> f64 {
    let bits = x.to_bits();
    let biased = bits >> 52;
    // e − 4 = biased − 1027, exact: biased < 2^11 sits in the low mantissa bits of 2^52.
    let exponent_less_4 = f64::from_bits(TWO_POW_52.to_bits() | biased) - (TWO_POW_52 + 1027.0);
    let rounded = exponent_less_4 * (1.0 / 9.0) + ROUNDING_MAGIC;
    let q = rounded - ROUNDING_MAGIC;
    // r − 4 in −4 … 4 (all small integers, exact): r ≥ 6 ⇔ r − 4 ≥ 2, r ≥ 3 ⇔ r − 4 ≥ −1.
    let r_less_4 = exponent_less_4 - 9.0 * q;
    let [two_1, two_2, two_3, two_6] = TWO_POW_NINTHS;
    let (a, three_a_less_4) = if r_less_4 >= 2.0 {
        (two_6, 2.0)
    } else if r_less_4 >= -1.0 {
        (two_3, -1.0)
    } else {
        (1.0, -4.0)
    };
    // b = r − 3a.
    let b = r_less_4 - three_a_less_4;
    let two_b = if b >= 2.0 {
        two_2
    } else if b >= 1.0 {
        two_1
    } else {
        1.0
    };
    // 2^q, q in −35 … 34: the integer q is in the low bits of `rounded`.
    let q_bits = (rounded.to_bits() as i64).wrapping_sub(ROUNDING_MAGIC.to_bits() as i64);
    let scale = f64::from_bits((q_bits.wrapping_add(1023) as u64) << 52);
    // t = 2m − 3 with 2m in [2, 4) built directly (exact).
    let t = f64::from_bits((bits & MANTISSA_MASK) | TWO_BITS) - 3.0;
    let [c0, c1, c2, c3, c4, c5, c6, c7, c8, c9] = NINTH_ROOT_GUESS;
    // Estrin's scheme.
    let t2 = t * t;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    let low = (c0 + c1 * t) + t2 * (c2 + c3 * t);
    let high = (c4 + c5 * t) + t2 * (c6 + c7 * t);
    let guess = low + t4 * high + t8 * (c8 + c9 * t);
    let y0 = scale * (a * two_b) * guess;
    let y2 = y0 * y0;
    let y4 = y2 * y2;
    (8.0 * y0 + x / (y4 * y4)) * (1.0 / 9.0)
}

/// δ^(3/2) [m^(3/2)] for δ ≥ 0, as δ·√δ.
#[inline(always)]
pub fn ball_power_law(overlap: f64) -> f64 {
    overlap * overlap.sqrt()
}

#[cfg(test)]
mod unit_tests {
    use super::*;

    /// Oracle: arithmetic of the unit change, 1 mm = 1e-3 m, so N/mm^p = 1000^p N/m^p.
    /// 35948 N/mm^(10/9) × 1000^(10/9) = 35948 × 2154.43 = 7.7448e7 (MODEL.md §2.2 quotes
    /// 7.745e7). Tolerance 1e-4 relative: the quoted value has four significant digits.
    #[test]
    fn converts_catalogue_stiffness_to_si() {
        let roller = n_per_mm_pow_to_si(35948.0, 10.0 / 9.0);
        assert!((roller / 7.745e7 - 1.0).abs() < 1e-4, "{roller}");
        let ball = n_per_mm_pow_to_si(1.0, 1.5);
        assert!(
            (ball - 1000.0_f64 * 1000.0_f64.sqrt()).abs() < 1e-9,
            "{ball}"
        );
        // p = 1 is a plain N/mm → N/m change.
        assert!((n_per_mm_pow_to_si(2.5, 1.0) - 2500.0).abs() < 1e-12);
    }

    /// Oracle: `powf` from std and δ·∛∛δ, second methods. Ball: 1.5 is exact in f64, so only a few ulp
    /// of rounding remain, tolerance 1e-15. Roller: the reference exponent 10.0/9.0 is itself
    /// rounded by up to 1.1e-16, which changes δ^p by |ln δ|·1.1e-16 ≤ 2.3e-15 for δ ≥ 1e-9 m,
    /// so the tolerance is 3e-15 (measured worst 1.3e-15).
    #[test]
    fn fast_power_laws_match_powf() {
        let mut overlap = 1e-9;
        while overlap < 1e-3 {
            let roller = roller_power_law(overlap);
            let ball = ball_power_law(overlap);
            assert!(
                (roller / overlap.powf(10.0 / 9.0) - 1.0).abs() < 3e-15,
                "{overlap}"
            );
            assert!((ball / overlap.powf(1.5) - 1.0).abs() < 1e-15, "{overlap}");
            // The cube-root form δ·∛∛δ has no rounded exponent: 1e-15 (a few ulp).
            let cube_roots = overlap * overlap.cbrt().cbrt();
            assert!((roller / cube_roots - 1.0).abs() < 1e-15, "{overlap}");
            overlap *= 1.37;
        }
        assert_eq!(roller_power_law(0.0), 0.0);
        assert_eq!(ball_power_law(0.0), 0.0);
    }

    /// Oracle: ∛∛x (two `cbrt`, each within 1 ulp, so the composition is within ≈ 1.4 ulp of
    /// x^(1/9)), a second method with no rounded exponent. 400 000 log-uniform x with random
    /// mantissas over the fast path's whole range [1e-300, 1e300] and 100 000 over physical
    /// overlaps [1e-12, 1e-2] m. Tolerance 1e-15 (≈ 4.5 ulp): the table entry (≈ ½ ulp), the
    /// series (≈ 1 ulp) and the product (½ ulp) give ≈ 2 ulp, plus ≈ 1.4 ulp of the oracle;
    /// the brief allowed 1e-14, this is ten times tighter. Measured worst printed. Also the fallback
    /// (0, subnormal, huge, ∞, NaN) against exp(ln x/9), the former implementation, exactly.
    #[test]
    fn ninth_root_matches_two_cube_roots() {
        let mut uniform = crate::test_rng::uniform(0x9E37_79B9_7F4A_7C15);
        let mut worst: f64 = 0.0;
        for (count, low, high) in [(400_000, -300.0, 300.0), (100_000, -12.0, -2.0)] {
            for _ in 0..count {
                let x = 10f64.powf(low + (high - low) * uniform());
                let error = (ninth_root(x) / x.cbrt().cbrt() - 1.0).abs();
                worst = worst.max(error);
                assert!(
                    error < 1e-15,
                    "x = {x:e}: {} vs {}",
                    ninth_root(x),
                    x.cbrt().cbrt()
                );
            }
        }
        println!("ninth_root worst relative error vs cbrt∘cbrt: {worst:e}");
        for x in [0.0, 1e-310, 5e-324, 1e305, f64::MAX, f64::INFINITY] {
            assert_eq!(ninth_root(x), (x.ln() * (1.0 / 9.0)).exp(), "{x:e}");
        }
        assert_eq!(ninth_root(0.0), 0.0);
        assert!(ninth_root(f64::NAN).is_nan());
        assert!((ninth_root(1e-310) / 1e-310f64.cbrt().cbrt() - 1.0).abs() < 1e-13);
    }

    /// Oracle: the ISO constant itself at L_w = 1 mm for steel is the converted 35948,
    /// and the steel scale factor is exactly one for E = 210 GPa, ν = 0.3.
    #[test]
    fn roller_stiffness_is_iso_constant_for_steel() {
        let steel = effective_modulus(210.0e9, 0.3, 210.0e9, 0.3);
        let stiffness = roller_contact_stiffness(1e-3, steel);
        assert!((stiffness / n_per_mm_pow_to_si(35948.0, 10.0 / 9.0) - 1.0).abs() < 1e-14);
    }

    /// Oracle: Harris's per-contact line stiffness 8.06e4·L^(8/9) N/mm^(10/9) (Harris,
    /// Rolling Bearing Analysis, quoted in MODEL.md §2.2) combined in series by seed Eq 14
    /// must give 8.06e4·2^(−10/9) = 3.732e4, and that must be close to ISO/TS 16281's
    /// total 35948: two independent published constants for the same physics. Tolerance
    /// 5 %: the two sources fit Palmgren's law to different data; the measured gap is 3.8 %.
    #[test]
    fn harris_per_contact_in_series_agrees_with_iso_total() {
        let series = series_contact_stiffness(8.06e4, 8.06e4, ROLLER_EXPONENT);
        assert!((series / (8.06e4 * 2.0_f64.powf(-10.0 / 9.0)) - 1.0).abs() < 1e-12);
        assert!((series / 3.73e4 - 1.0).abs() < 1e-3, "{series}");
        let gap = (series / 35948.0 - 1.0).abs();
        assert!(gap < 0.05, "Harris series {series} vs ISO 35948: {gap}");
    }

    /// Oracle: for equal contacts in series the overlap doubles at equal load, so
    /// K_e = K·2^(−p); for p = 1 it reduces to the spring formula k₁k₂/(k₁+k₂).
    #[test]
    fn series_stiffness_limits() {
        let k = 3.0e10;
        let equal = series_contact_stiffness(k, k, BALL_EXPONENT);
        assert!((equal / (k * 2.0_f64.powf(-1.5)) - 1.0).abs() < 1e-14);
        let linear = series_contact_stiffness(2.0, 6.0, 1.0);
        assert!((linear - 1.5).abs() < 1e-14);
    }
}

#[cfg(test)]
mod lane_root_tests {
    use super::*;

    /// Oracle: ∛∛x (two `cbrt`, each within 1 ulp, so the composition is within ≈ 1.4 ulp of
    /// x^(1/9)), a second method. 400 000 log-uniform x over the whole range [1e-300, 1e300],
    /// 100 000 over physical overlaps [1e-12, 1e-2] m, and every exponent e = −997 … 996 at
    /// mantissas 1, 1.5 and 2⁻: the Chebyshev guess is off by ≤ 5.1e-10, so after the Newton
    /// step only round-off remains: the final sum 8y₀ + x/y₀⁸ (≈ 4 roundings in x/y₀⁸, weighted
    /// 1/9), the sum and the product by 1/9 (½ ulp each) give ≲ 1.5 ulp; with the oracle's
    /// 1.4 ulp the tolerance is 6.7e-16 (3 ulp of 2.2e-16). Measured worst 4.4e-16, printed.
    #[test]
    fn lane_ninth_root_matches_two_cube_roots() {
        let mut uniform = crate::test_rng::uniform(0x2545_F491_4F6C_DD1D);
        let mut worst: f64 = 0.0;
        let mut check = |x: f64| {
            let error = (ninth_root_lane(x) / x.cbrt().cbrt() - 1.0).abs();
            worst = worst.max(error);
            assert!(
                error < 6.7e-16,
                "x = {x:e}: {} vs {}",
                ninth_root_lane(x),
                x.cbrt().cbrt()
            );
        };
        for (count, low, high) in [(400_000, -300.0, 300.0), (100_000, -12.0, -2.0)] {
            for _ in 0..count {
                check(10f64.powf(low + (high - low) * uniform()));
            }
        }
        for e in -997..=996 {
            for m in [1.0, 1.5, 2.0 - 1e-15] {
                check(m * 2f64.powi(e));
            }
        }
        check(NINTH_ROOT_LANE_MIN);
        check(NINTH_ROOT_LANE_MAX);
        println!("lane ninth_root worst relative error vs cbrt∘cbrt: {worst:e}");
    }
}
