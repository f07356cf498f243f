//! Hand-written AVX2 versions of track loops that the compiler does not vectorise lane-wise by
//! itself. Each mirrors a portable function operation for operation (the same multiplications
//! and additions, no fused multiply–add, in the same order per lane), so the results are
//! bit-identical (tested: `avx2_and_portable_kernels_agree_bit_for_bit`). Callers run them only
//! inside `#[target_feature(enable = "avx2")]` code, after the CPU reported AVX2; no raw
//! pointer is used.

#![cfg(target_arch = "x86_64")]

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

/// All four lanes of `v`.
#[inline]
#[target_feature(enable = "avx2")]
fn lanes_of(v: __m256d) -> [f64; 4] {
    let low = _mm256_castpd256_pd128(v);
    let high = _mm256_extractf128_pd::<1>(v);
    [
        _mm_cvtsd_f64(low),
        _mm_cvtsd_f64(_mm_unpackhi_pd(low, low)),
        _mm_cvtsd_f64(high),
        _mm_cvtsd_f64(_mm_unpackhi_pd(high, high)),
    ]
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
