//! AVX-512 version of the single-row element loop, on 256-bit registers (AVX-512VL). Four lanes
//! as the other versions: on the project machine's CPU (AMD Zen 4, which executes a 512-bit
//! operation as two 256-bit halves) the same loop on 512-bit registers with one half masked
//! measured no faster than the AVX2 loop, so a 512-bit operation costs what two 256-bit ones
//! do there, and the gain is in needing fewer operations, not wider ones.
//!
//! Bit-identical to the portable loop [`super::rolling_bearing::single_row_lanes`] (tested): each
//! lane performs its IEEE-754 operations in the same order and the lanes are reduced in the
//! same order. What differs is how the exact steps of the lane-wise ninth root
//! ([`super::stiffness::ninth_root_lane`]) are obtained, by instructions that give the same
//! numbers:
//! - the exponent e = ⌊log₂ x⌋ by `getexp` and the mantissa m in [1, 2) by `getmant`, both exact
//!   for the normal x ≥ 1e-300 the loop passes; t = 2m − 3 by one fused multiply-subtract,
//!   exact because 2m − 3 is representable (the portable code builds 2m from the bits);
//! - q = round((e − 4)/9) by `roundscale` (round to nearest) of one fused multiply-add
//!   e·(1/9) − 4/9 instead of adding 1.5·2^52 to (e − 4)·(1/9): the same integer, since (e − 4)/9
//!   lies within 4/9 of it (at least 1/18 from a rounding boundary) and either way it is computed
//!   within 3e-14; r = e − 9q by one exact fused multiply-add on 2^52 + e (small integers);
//! - 2^(r/9) by one permute from the table [`two_pow_ninths`], whose entries are the portable
//!   code's products A(a)·B(b) (r = 3a + b) computed in f64: the numbers its selects form;
//! - the scaling by 2^q with `scalef` after the product A·B·P instead of before it: multiplying
//!   by a power of two is exact in the normal range (2^q·x^(1/9) lies in 1e-34 … 1e34), so
//!   (2^q·(A·B))·P and 2^q·((A·B)·P) round to the same number;
//! - unloaded lanes zeroed by a mask register instead of an and with an all-ones mask (+0 both).
//!
//! The overlaps, the polynomial, the Newton step and the running sums are the AVX2 loop's own
//! functions (`super::avx2`): the portable code's separate multiplications and additions, no
//! FMA. Every function requires
//! AVX-512F/VL/DQ besides AVX2, FMA and POPCNT (`#[target_feature]`), which the caller detected.

#![cfg(target_arch = "x86_64")]

use super::avx2::{guess, load, newton_step, overlaps, splat, SingleRowSums};
use super::rolling_bearing::{LaneInput, LaneTotals, PhaseLanes, LANES};
use super::stiffness::{NINTH_ROOT_LANE_MIN, TWO_POW_52, TWO_POW_NINTHS};
use std::arch::x86_64::*;

/// 2^(r/9) for r = 0 … 8 as the portable root forms it, A(a)·B(b) with r = 3a + b,
/// A = (1, 2^(3/9), 2^(6/9)), B = (1, 2^(1/9), 2^(2/9)); entries 9 … 15 are never indexed.
fn two_pow_ninths() -> [f64; 16] {
    let [two_1, two_2, two_3, two_6] = TWO_POW_NINTHS;
    let a = [1.0, two_3, two_6];
    let b = [1.0, two_1, two_2];
    let mut table = [1.0; 16];
    for (r, entry) in table.iter_mut().enumerate().take(9) {
        *entry = a[r / 3] * b[r % 3];
    }
    table
}

/// [`two_pow_ninths`] in two 512-bit registers, for `_mm512_permutex2var_pd`.
#[inline]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma,popcnt")]
fn two_pow_ninths_registers() -> (__m512d, __m512d) {
    let table = two_pow_ninths();
    let (low, high) = table.split_at(8);
    let load8 = |x: &[f64]| {
        let mut lanes = [0.0; 8];
        lanes.copy_from_slice(x);
        // SAFETY: `lanes` holds eight initialized f64 (64 bytes), what the unaligned load reads.
        unsafe { _mm512_loadu_pd(lanes.as_ptr()) }
    };
    (load8(low), load8(high))
}

/// [`super::stiffness::ninth_root_lane`] on four lanes (see the module doc for the steps that
/// differ); `table` from [`two_pow_ninths_registers`].
#[inline]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma,popcnt")]
fn ninth_root(x: __m256d, table: &(__m512d, __m512d)) -> __m256d {
    let exponent = _mm256_getexp_pd(x);
    let q = _mm256_roundscale_pd::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(
        _mm256_fmadd_pd(exponent, splat(1.0 / 9.0), splat(-4.0 / 9.0)),
    );
    // r = e − 9q as an integer in the low mantissa bits of 2^52 + r (both steps exact); the
    // permute reads the low four bits of each index (the upper four lanes' are never used).
    let index = _mm256_castpd_si256(_mm256_fnmadd_pd(
        splat(9.0),
        q,
        _mm256_add_pd(exponent, splat(TWO_POW_52)),
    ));
    let two_r_ninths = _mm512_castpd512_pd256(_mm512_permutex2var_pd(
        table.0,
        _mm512_castsi256_si512(index),
        table.1,
    ));
    let mantissa = _mm256_getmant_pd::<_MM_MANT_NORM_1_2, _MM_MANT_SIGN_SRC>(x);
    let t = _mm256_fmsub_pd(mantissa, splat(2.0), splat(3.0));
    let y0 = _mm256_scalef_pd(_mm256_mul_pd(two_r_ninths, guess(t)), q);
    newton_step(x, y0)
}

/// One chunk of [`single_row`] (`weight` only for the last).
#[inline]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma,popcnt")]
fn single_row_chunk(
    sums: &mut SingleRowSums,
    cos: &[f64; LANES],
    sin: &[f64; LANES],
    weight: Option<&[f64; LANES]>,
    input: &LaneInput,
    table: &(__m512d, __m512d),
) {
    let zero = _mm256_setzero_pd();
    let (cos, sin) = (load(cos), load(sin));
    let overlap = overlaps(input, cos, sin);
    let mut contact = _mm256_cmp_pd_mask::<_CMP_GT_OQ>(overlap, zero);
    if let Some(weight) = weight {
        contact &= _mm256_cmp_pd_mask::<_CMP_GT_OQ>(load(weight), zero);
    }
    // A chunk with no contact would add +0 to every sum, which changes no bit.
    if contact == 0 {
        return;
    }
    // `if overlap > floor { overlap } else { floor }`, as the portable loop.
    let x = _mm256_max_pd(overlap, splat(NINTH_ROOT_LANE_MIN));
    let force = _mm256_maskz_mul_pd(
        contact,
        splat(input.stiffness),
        _mm256_mul_pd(overlap, ninth_root(x, table)),
    );
    sums.add(force, cos, sin);
    sums.loaded += contact.count_ones();
}

/// [`super::rolling_bearing::single_row_lanes`] on AVX-512.
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma,popcnt")]
pub(super) fn single_row(lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
    let table = two_pow_ninths_registers();
    let mut sums = SingleRowSums::new();
    let (full, tail) = lanes.split();
    for chunk in full {
        single_row_chunk(&mut sums, &chunk.cos, &chunk.sin, None, input, &table);
    }
    if let Some((chunk, weight)) = tail {
        single_row_chunk(
            &mut sums,
            &chunk.cos,
            &chunk.sin,
            Some(weight),
            input,
            &table,
        );
    }
    sums.totals()
}

#[cfg(test)]
mod tests {
    use super::super::stiffness::{ninth_root_lane, NINTH_ROOT_LANE_MAX, NINTH_ROOT_LANE_MIN};
    use super::*;
    use crate::avx2_lanes::lanes_of;

    fn has_avx512() -> bool {
        use std::arch::is_x86_feature_detected as has;
        has!("avx512f")
            && has!("avx512vl")
            && has!("avx512dq")
            && has!("avx2")
            && has!("fma")
            && has!("popcnt")
    }

    /// Both SIMD roots on four inputs.
    #[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma,popcnt")]
    fn roots(x: &[f64; LANES]) -> ([f64; LANES], [f64; LANES]) {
        let table = two_pow_ninths_registers();
        let v = load(x);
        (
            lanes_of(ninth_root(v, &table)),
            lanes_of(super::super::avx2::ninth_root(v)),
        )
    }

    /// Oracle: the portable [`ninth_root_lane`], a second implementation of the same arithmetic
    /// (scalar Rust, bit manipulation and selects where the AVX-512 root uses getexp, getmant,
    /// roundscale, a permute and scalef). The AVX-512 and the AVX2 roots must both equal it bit
    /// for bit, tolerance zero: 400 000 inputs log-uniform over its whole range [1e-300, 1e300],
    /// 100 000 over physical overlaps [1e-12, 1e-2] m, and every exponent e = −997 … 996 (every
    /// residue of e mod 9 many times) at mantissas 1, 1.5 and 2⁻, and the range's two ends.
    /// Skipped (with a message) on CPUs without AVX-512F/VL/DQ.
    #[test]
    fn simd_ninth_roots_equal_the_portable_one_bit_for_bit() {
        if !has_avx512() {
            println!("no AVX-512F/VL/DQ on this CPU: only the AVX2 and portable roots run");
            return;
        }
        let mut uniform = crate::test_rng::uniform(0x5DEE_CE66_D1CE_4E5B);
        let mut inputs = Vec::new();
        for (count, low, high) in [(400_000, -300.0, 300.0), (100_000, -12.0, -2.0)] {
            for _ in 0..count {
                inputs.push(10f64.powf(low + (high - low) * uniform()));
            }
        }
        for e in -997..=996 {
            for m in [1.0, 1.5, 2.0 - 1e-15] {
                inputs.push(m * 2f64.powi(e));
            }
        }
        inputs.extend([NINTH_ROOT_LANE_MIN, NINTH_ROOT_LANE_MAX]);
        let mut compared = 0;
        for chunk in inputs.chunks(LANES) {
            let mut x = [1.0; LANES];
            x[..chunk.len()].copy_from_slice(chunk);
            // SAFETY: the CPU reported every feature `roots` enables (checked above).
            let (avx512, avx2) = unsafe { roots(&x) };
            for i in 0..LANES {
                let want = ninth_root_lane(x[i]).to_bits();
                assert_eq!(avx512[i].to_bits(), want, "AVX-512, x = {:e}", x[i]);
                assert_eq!(avx2[i].to_bits(), want, "AVX2, x = {:e}", x[i]);
                compared += 1;
            }
        }
        println!("{compared} ninth roots bit-identical on AVX-512, AVX2 and portable");
    }

    /// Oracle: `powf`. Entry r of the permute table is 2^(r/9): the rounded product of two
    /// rounded factors (≤ 1.5 ulp) against glibc's pow (≤ ½ ulp here), so within 2 ulp of 1.x,
    /// 4.5e-16 relative.
    #[test]
    fn the_power_table_holds_two_to_the_r_ninths() {
        let table = two_pow_ninths();
        for (r, entry) in table.iter().enumerate().take(9) {
            let want = 2f64.powf(r as f64 / 9.0);
            assert!(
                (entry / want - 1.0).abs() < 4.5e-16,
                "r = {r}: {entry} vs {want}"
            );
        }
    }
}
