//! AVX2 versions of the bearing element loops and of the lane-wise ninth root.
//!
//! Every function here mirrors a portable one operation for operation: the same IEEE-754
//! additions, multiplications, divisions, comparisons (ordered, `>`/`>=` as `_CMP_GT_OQ`/
//! `_CMP_GE_OQ`), selects (blend) and bit manipulations, in the same order, so each lane's
//! result is bit-identical to the scalar code (tested). `_mm256_max_pd(a, b)` is
//! `if a > b { a } else { b }`, the portable select. All functions require AVX2 and FMA
//! (`#[target_feature]`), which the caller has detected; the only raw pointer is that of the
//! four-element array read by [`load`].

#![cfg(target_arch = "x86_64")]

use super::rolling_bearing::{LaneInput, LaneTotals, PhaseLanes, LANES};
use super::stiffness::{
    MANTISSA_MASK, NINTH_ROOT_GUESS, NINTH_ROOT_LANE_MIN, ROUNDING_MAGIC, TWO_BITS, TWO_POW_52,
    TWO_POW_NINTHS,
};
use crate::avx2_lanes::lanes_of;
use std::arch::x86_64::*;

/// Four f64 from an array (one unaligned load; `_mm256_set_pd` of the four elements compiled
/// to a permute-and-blend sequence here).
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(super) fn load(x: &[f64; LANES]) -> __m256d {
    // SAFETY: `x` is a reference to four contiguous, initialized f64 (32 bytes), exactly what
    // the unaligned load reads.
    unsafe { _mm256_loadu_pd(x.as_ptr()) }
}

/// `if mask { yes } else { no }` per lane.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn select(mask: __m256d, yes: __m256d, no: __m256d) -> __m256d {
    _mm256_blendv_pd(no, yes, mask)
}

#[inline]
#[target_feature(enable = "avx2,fma")]
pub(super) fn splat(x: f64) -> __m256d {
    _mm256_set1_pd(x)
}

/// [`super::stiffness::ninth_root_lane`] on four lanes.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(super) fn ninth_root(x: __m256d) -> __m256d {
    let bits = _mm256_castpd_si256(x);
    let biased = _mm256_srli_epi64::<52>(bits);
    let shifted = _mm256_castsi256_pd(_mm256_or_si256(
        _mm256_castpd_si256(splat(TWO_POW_52)),
        biased,
    ));
    let exponent_less_4 = _mm256_sub_pd(shifted, splat(TWO_POW_52 + 1027.0));
    let magic = splat(ROUNDING_MAGIC);
    let rounded = _mm256_add_pd(_mm256_mul_pd(exponent_less_4, splat(1.0 / 9.0)), magic);
    let q = _mm256_sub_pd(rounded, magic);
    let r_less_4 = _mm256_sub_pd(exponent_less_4, _mm256_mul_pd(splat(9.0), q));
    let [two_1, two_2, two_3, two_6] = TWO_POW_NINTHS;
    let at_least_6 = _mm256_cmp_pd::<_CMP_GE_OQ>(r_less_4, splat(2.0));
    let at_least_3 = _mm256_cmp_pd::<_CMP_GE_OQ>(r_less_4, splat(-1.0));
    let a = select(
        at_least_6,
        splat(two_6),
        select(at_least_3, splat(two_3), splat(1.0)),
    );
    let three_a_less_4 = select(
        at_least_6,
        splat(2.0),
        select(at_least_3, splat(-1.0), splat(-4.0)),
    );
    let b = _mm256_sub_pd(r_less_4, three_a_less_4);
    let two_b = select(
        _mm256_cmp_pd::<_CMP_GE_OQ>(b, splat(2.0)),
        splat(two_2),
        select(
            _mm256_cmp_pd::<_CMP_GE_OQ>(b, splat(1.0)),
            splat(two_1),
            splat(1.0),
        ),
    );
    let q_bits = _mm256_sub_epi64(
        _mm256_castpd_si256(rounded),
        _mm256_set1_epi64x(ROUNDING_MAGIC.to_bits() as i64),
    );
    let scale = _mm256_castsi256_pd(_mm256_slli_epi64::<52>(_mm256_add_epi64(
        q_bits,
        _mm256_set1_epi64x(1023),
    )));
    let twice_mantissa = _mm256_castsi256_pd(_mm256_or_si256(
        _mm256_and_si256(bits, _mm256_set1_epi64x(MANTISSA_MASK as i64)),
        _mm256_set1_epi64x(TWO_BITS as i64),
    ));
    let t = _mm256_sub_pd(twice_mantissa, splat(3.0));
    let y0 = _mm256_mul_pd(_mm256_mul_pd(scale, _mm256_mul_pd(a, two_b)), guess(t));
    newton_step(x, y0)
}

/// The Chebyshev guess P of m^(1/9) at t = 2m − 3 ([`NINTH_ROOT_GUESS`], Estrin's scheme as
/// [`super::stiffness::ninth_root_lane`]).
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(super) fn guess(t: __m256d) -> __m256d {
    let [c0, c1, c2, c3, c4, c5, c6, c7, c8, c9] = NINTH_ROOT_GUESS;
    let t2 = _mm256_mul_pd(t, t);
    let t4 = _mm256_mul_pd(t2, t2);
    let t8 = _mm256_mul_pd(t4, t4);
    let pair =
        |c_even: f64, c_odd: f64| _mm256_add_pd(splat(c_even), _mm256_mul_pd(splat(c_odd), t));
    let low = _mm256_add_pd(pair(c0, c1), _mm256_mul_pd(t2, pair(c2, c3)));
    let high = _mm256_add_pd(pair(c4, c5), _mm256_mul_pd(t2, pair(c6, c7)));
    _mm256_add_pd(
        _mm256_add_pd(low, _mm256_mul_pd(t4, high)),
        _mm256_mul_pd(t8, pair(c8, c9)),
    )
}

/// One Newton step on y⁹ = x from y₀: (8y₀ + x/y₀⁸)/9.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(super) fn newton_step(x: __m256d, y0: __m256d) -> __m256d {
    let y2 = _mm256_mul_pd(y0, y0);
    let y4 = _mm256_mul_pd(y2, y2);
    _mm256_mul_pd(
        _mm256_add_pd(
            _mm256_mul_pd(splat(8.0), y0),
            _mm256_div_pd(x, _mm256_mul_pd(y4, y4)),
        ),
        splat(1.0 / 9.0),
    )
}

/// The overlaps of a chunk, δ = (U·cos φ + W·sin φ) + c.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(super) fn overlaps(input: &LaneInput, cos: __m256d, sin: __m256d) -> __m256d {
    _mm256_add_pd(
        _mm256_add_pd(
            _mm256_mul_pd(splat(input.along), cos),
            _mm256_mul_pd(splat(input.across), sin),
        ),
        splat(input.offset),
    )
}

/// Lane sums in the portable order, (x0 + x1) + (x2 + x3).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn sum(v: __m256d) -> f64 {
    let [x0, x1, x2, x3] = lanes_of(v);
    (x0 + x1) + (x2 + x3)
}

/// Largest lane, in the portable order.
#[inline]
#[target_feature(enable = "avx2,fma")]
fn largest(v: __m256d) -> f64 {
    let [x0, x1, x2, x3] = lanes_of(v);
    x0.max(x1).max(x2.max(x3))
}

/// Running sums of the single-row loop (AVX2 and AVX-512).
pub(super) struct SingleRowSums {
    total: __m256d,
    total_cos: __m256d,
    total_sin: __m256d,
    max_force: __m256d,
    /// Loaded elements (the portable loop's per-lane f64 counts summed: the same integer).
    pub(super) loaded: u32,
}

impl SingleRowSums {
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn new() -> SingleRowSums {
        let zero = _mm256_setzero_pd();
        SingleRowSums {
            total: zero,
            total_cos: zero,
            total_sin: zero,
            max_force: zero,
            loaded: 0,
        }
    }

    /// Adds a chunk's forces (+0 in unloaded lanes) at its phases.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn add(&mut self, force: __m256d, cos: __m256d, sin: __m256d) {
        self.total = _mm256_add_pd(self.total, force);
        self.total_cos = _mm256_add_pd(self.total_cos, _mm256_mul_pd(force, cos));
        self.total_sin = _mm256_add_pd(self.total_sin, _mm256_mul_pd(force, sin));
        self.max_force = _mm256_max_pd(force, self.max_force);
    }

    /// The lanes reduced in the portable order.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn totals(&self) -> LaneTotals {
        LaneTotals {
            total: sum(self.total),
            total_cos: sum(self.total_cos),
            total_sin: sum(self.total_sin),
            max_force: largest(self.max_force),
            loaded: self.loaded as usize,
            ..LaneTotals::default()
        }
    }
}

/// [`super::rolling_bearing::single_row_lanes`]'s chunk on AVX2 (`weight` only for the last).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn single_row_chunk(
    sums: &mut SingleRowSums,
    cos: &[f64; LANES],
    sin: &[f64; LANES],
    weight: Option<&[f64; LANES]>,
    input: &LaneInput,
) {
    let zero = _mm256_setzero_pd();
    let (cos, sin) = (load(cos), load(sin));
    let overlap = overlaps(input, cos, sin);
    let mut contact = _mm256_cmp_pd::<_CMP_GT_OQ>(overlap, zero);
    if let Some(weight) = weight {
        contact = _mm256_and_pd(contact, _mm256_cmp_pd::<_CMP_GT_OQ>(load(weight), zero));
    }
    if _mm256_movemask_pd(contact) == 0 {
        return;
    }
    // `if overlap > floor { overlap } else { floor }`, as the portable loop.
    let x = _mm256_max_pd(overlap, splat(NINTH_ROOT_LANE_MIN));
    let force = _mm256_and_pd(
        contact,
        _mm256_mul_pd(
            splat(input.stiffness),
            _mm256_mul_pd(overlap, ninth_root(x)),
        ),
    );
    sums.add(force, cos, sin);
    // Set bits of the 4-bit mask by table (`count_ones` is a bit-twiddling sequence without
    // the popcnt feature, which this function does not enable).
    const SET_BITS: [u32; 16] = [0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4];
    sums.loaded += SET_BITS[(_mm256_movemask_pd(contact) & 15) as usize];
}

/// [`super::rolling_bearing::single_row_lanes`] on AVX2.
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(super) fn single_row(lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
    let mut sums = SingleRowSums::new();
    let (full, tail) = lanes.split();
    for chunk in full {
        single_row_chunk(&mut sums, &chunk.cos, &chunk.sin, None, input);
    }
    if let Some((chunk, weight)) = tail {
        single_row_chunk(&mut sums, &chunk.cos, &chunk.sin, Some(weight), input);
    }
    sums.totals()
}

/// Running sums of the FPCB loop.
struct FourPointSums {
    total_cos: __m256d,
    total_sin: __m256d,
    axial: __m256d,
    axial_cos: __m256d,
    axial_sin: __m256d,
    max_force: __m256d,
    /// Loaded balls per lane (small integers in f64, as the portable loop counts them).
    loaded: __m256d,
}

/// [`super::rolling_bearing::four_point_lanes`]'s chunk on AVX2 (`weight` only for the last).
#[inline]
#[target_feature(enable = "avx2,fma")]
fn four_point_chunk(
    sums: &mut FourPointSums,
    cos: &[f64; LANES],
    sin: &[f64; LANES],
    weight: Option<&[f64; LANES]>,
    input: &LaneInput,
) {
    let zero = _mm256_setzero_pd();
    let (cos, sin) = (load(cos), load(sin));
    let radial = _mm256_add_pd(
        _mm256_add_pd(
            _mm256_mul_pd(splat(input.along), cos),
            _mm256_mul_pd(splat(input.across), sin),
        ),
        splat(input.offset),
    );
    let deepest = _mm256_add_pd(radial, splat(input.axial_overlap.abs()));
    let mut any = _mm256_cmp_pd::<_CMP_GT_OQ>(deepest, zero);
    // All ones where the lane is a real element.
    let real = match weight {
        Some(weight) => _mm256_cmp_pd::<_CMP_GT_OQ>(load(weight), zero),
        None => _mm256_castsi256_pd(_mm256_set1_epi64x(-1)),
    };
    if weight.is_some() {
        any = _mm256_and_pd(any, real);
    }
    if _mm256_movemask_pd(any) == 0 {
        return;
    }
    let axial = splat(input.axial_overlap);
    let overlap_positive = _mm256_add_pd(radial, axial);
    let overlap_negative = _mm256_sub_pd(radial, axial);
    let mut contact_positive = _mm256_cmp_pd::<_CMP_GT_OQ>(overlap_positive, zero);
    let mut contact_negative = _mm256_cmp_pd::<_CMP_GT_OQ>(overlap_negative, zero);
    if weight.is_some() {
        contact_positive = _mm256_and_pd(contact_positive, real);
        contact_negative = _mm256_and_pd(contact_negative, real);
    }
    let x_positive = _mm256_and_pd(contact_positive, overlap_positive);
    let x_negative = _mm256_and_pd(contact_negative, overlap_negative);
    let stiffness = splat(input.stiffness);
    // K·(x·√x) of x = +0 is +0: a direction without contact in the chunk (usually one of the
    // two: the axial load presses the balls to one side) skips its square roots.
    let power_law = |x: __m256d, contact: __m256d| {
        if _mm256_movemask_pd(contact) == 0 {
            zero
        } else {
            _mm256_mul_pd(stiffness, _mm256_mul_pd(x, _mm256_sqrt_pd(x)))
        }
    };
    let force_positive = power_law(x_positive, contact_positive);
    let force_negative = power_law(x_negative, contact_negative);
    let both = _mm256_add_pd(force_positive, force_negative);
    let difference = _mm256_sub_pd(force_positive, force_negative);
    sums.total_cos = _mm256_add_pd(sums.total_cos, _mm256_mul_pd(both, cos));
    sums.total_sin = _mm256_add_pd(sums.total_sin, _mm256_mul_pd(both, sin));
    sums.axial = _mm256_add_pd(sums.axial, difference);
    sums.axial_cos = _mm256_add_pd(sums.axial_cos, _mm256_mul_pd(difference, cos));
    sums.axial_sin = _mm256_add_pd(sums.axial_sin, _mm256_mul_pd(difference, sin));
    let larger = _mm256_max_pd(force_positive, force_negative);
    sums.max_force = _mm256_max_pd(larger, sums.max_force);
    let either = _mm256_or_pd(contact_positive, contact_negative);
    sums.loaded = _mm256_add_pd(sums.loaded, _mm256_and_pd(either, splat(1.0)));
}

/// [`super::rolling_bearing::four_point_lanes`] on AVX2.
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(super) fn four_point(lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
    let zero = _mm256_setzero_pd();
    let mut sums = FourPointSums {
        total_cos: zero,
        total_sin: zero,
        axial: zero,
        axial_cos: zero,
        axial_sin: zero,
        max_force: zero,
        loaded: zero,
    };
    let (full, tail) = lanes.split();
    for chunk in full {
        four_point_chunk(&mut sums, &chunk.cos, &chunk.sin, None, input);
    }
    if let Some((chunk, weight)) = tail {
        four_point_chunk(&mut sums, &chunk.cos, &chunk.sin, Some(weight), input);
    }
    LaneTotals {
        total_cos: sum(sums.total_cos),
        total_sin: sum(sums.total_sin),
        axial: sum(sums.axial),
        axial_cos: sum(sums.axial_cos),
        axial_sin: sum(sums.axial_sin),
        max_force: largest(sums.max_force),
        loaded: sum(sums.loaded) as usize,
        ..LaneTotals::default()
    }
}
