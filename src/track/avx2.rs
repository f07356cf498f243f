//! Hand-written AVX2 versions of track loops that the compiler does not vectorise lane-wise by
//! itself. Each mirrors a portable function operation for operation (the same multiplications
//! and additions, no fused multiply–add, in the same order per lane), so the results are
//! bit-identical (tested: `avx2_and_portable_kernels_agree_bit_for_bit`). Callers run them only
//! inside `#[target_feature(enable = "avx2")]` code, after the CPU reported AVX2; no raw
//! pointer is used.

#![cfg(target_arch = "x86_64")]

use crate::avx2_lanes::lanes_of;
use std::arch::x86_64::*;

/// Four f64 from a block of 4 (one unaligned load; safe, no pointer; zeros past a shorter
/// slice, which callers never pass).
#[inline]
#[target_feature(enable = "avx2")]
fn load(x: &[f64]) -> __m256d {
    match x {
        [a, b, c, d, ..] => _mm256_set_pd(*d, *c, *b, *a),
        _ => _mm256_setzero_pd(),
    }
}

/// The block part of the portable `dot3`: per lane l, a0[l] += q[l]·y[l], a1[l] += q̇[l]·y[l],
/// a2[l] += q[l]·y′[l] over the first `blocks` blocks of 4, from zero; returns the three lane
/// arrays.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn dot3_blocks<'a>(
    q: &'a [f64],
    dq: &'a [f64],
    y: &'a [f64],
    dy: &'a [f64],
    blocks: usize,
) -> [[f64; 4]; 3] {
    let (mut a0, mut a1, mut a2) = (
        _mm256_setzero_pd(),
        _mm256_setzero_pd(),
        _mm256_setzero_pd(),
    );
    let len = 4 * blocks;
    let part = |s: &'a [f64]| s.get(..len).unwrap_or(&[]).chunks_exact(4);
    let rows = part(q).zip(part(dq)).zip(part(y)).zip(part(dy));
    for (((q4, d4), y4), s4) in rows {
        let (q4, d4) = (load(q4), load(d4));
        let (y4, s4) = (load(y4), load(s4));
        a0 = _mm256_add_pd(a0, _mm256_mul_pd(q4, y4));
        a1 = _mm256_add_pd(a1, _mm256_mul_pd(d4, y4));
        a2 = _mm256_add_pd(a2, _mm256_mul_pd(q4, s4));
    }
    [lanes_of(a0), lanes_of(a1), lanes_of(a2)]
}

/// The block part of the portable `dot` for two vectors against one: per lane m = 0..8 of
/// each block of 8, a[m] += q[m]·y[m] and b[m] += q̇[m]·y[m] over the first `blocks` blocks,
/// from zero (lanes 0–3 and 4–7 in two registers each); returns the two lane arrays.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn dot2_blocks<'a>(
    q: &'a [f64],
    dq: &'a [f64],
    y: &'a [f64],
    blocks: usize,
) -> [[f64; 8]; 2] {
    let zero = _mm256_setzero_pd();
    let (mut a_lo, mut a_hi, mut b_lo, mut b_hi) = (zero, zero, zero, zero);
    let len = 8 * blocks;
    let part = |s: &'a [f64]| s.get(..len).unwrap_or(&[]).chunks_exact(8);
    let rows = part(q).zip(part(dq)).zip(part(y));
    for ((q8, d8), y8) in rows {
        let (ql, qh) = q8.split_at(4);
        let (dl, dh) = d8.split_at(4);
        let (yl, yh) = y8.split_at(4);
        let (yl, yh) = (load(yl), load(yh));
        a_lo = _mm256_add_pd(a_lo, _mm256_mul_pd(load(ql), yl));
        b_lo = _mm256_add_pd(b_lo, _mm256_mul_pd(load(dl), yl));
        a_hi = _mm256_add_pd(a_hi, _mm256_mul_pd(load(qh), yh));
        b_hi = _mm256_add_pd(b_hi, _mm256_mul_pd(load(dh), yh));
    }
    let join = |lo: __m256d, hi: __m256d| {
        let (l, h) = (lanes_of(lo), lanes_of(hi));
        [l[0], l[1], l[2], l[3], h[0], h[1], h[2], h[3]]
    };
    [join(a_lo, a_hi), join(b_lo, b_hi)]
}

/// The portable `seat_sums`: for each lane group g of four seats (`lanes` = [group][mode][lane],
/// `comb` the slab's mode combination), per lane eight partial sums over the blocks of eight
/// modes, their sum from the `Sum` neutral element in order, then the remaining modes, into
/// `out[4g..4g + 4]`: the same operations in the same order as the portable loop
/// (bit-identical).
#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn seat_sums(lanes: &[f64], comb: &[f64], neutral: f64, out: &mut [f64]) {
    let nm = comb.len();
    let full = nm / 8;
    let (comb_blocks, comb_rest) = comb.split_at(8 * full);
    for (group, o) in lanes
        .chunks_exact(4 * nm.max(1))
        .zip(out.chunks_exact_mut(4))
    {
        let mut acc = [_mm256_setzero_pd(); 8];
        let (blocks, rest) = group.split_at(32 * full);
        for (b8, c8) in blocks.chunks_exact(32).zip(comb_blocks.chunks_exact(8)) {
            for ((a, b4), c) in acc.iter_mut().zip(b8.chunks_exact(4)).zip(c8) {
                *a = _mm256_add_pd(*a, _mm256_mul_pd(load(b4), _mm256_set1_pd(*c)));
            }
        }
        let mut sum = _mm256_set1_pd(neutral);
        for a in acc {
            sum = _mm256_add_pd(sum, a);
        }
        for (b4, c) in rest.chunks_exact(4).zip(comb_rest) {
            sum = _mm256_add_pd(sum, _mm256_mul_pd(load(b4), _mm256_set1_pd(*c)));
        }
        if let Ok(o) = <&mut [f64; 4]>::try_from(o) {
            *o = lanes_of(sum);
        }
    }
}
