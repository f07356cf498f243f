//! Hand-written AVX2 versions of track loops that the compiler does not vectorise lane-wise by
//! itself. Each mirrors a portable function operation for operation (the same multiplications
//! and additions, no fused multiply–add, in the same order per lane), so the results are
//! bit-identical (tested: `avx2_and_portable_kernels_agree_bit_for_bit`). Callers run them only
//! inside `#[target_feature(enable = "avx2")]` code, after the CPU reported AVX2; no raw
//! pointer is used.

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

/// Four f64 from an array (one unaligned load; safe, no pointer).
#[inline]
#[target_feature(enable = "avx2")]
fn load(x: &[f64; 4]) -> __m256d {
    _mm256_set_pd(x[3], x[2], x[1], x[0])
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
/// a2[l] += q[l]·y′[l] over the blocks, from zero; returns the three lane arrays.
#[inline]
#[target_feature(enable = "avx2")]
pub(super) fn dot3_blocks(
    q: &[[f64; 4]],
    dq: &[[f64; 4]],
    y: &[[f64; 4]],
    dy: &[[f64; 4]],
) -> [[f64; 4]; 3] {
    let (mut a0, mut a1, mut a2) = (
        _mm256_setzero_pd(),
        _mm256_setzero_pd(),
        _mm256_setzero_pd(),
    );
    for (((q4, d4), y4), s4) in q.iter().zip(dq).zip(y).zip(dy) {
        let (q4, d4, y4, s4) = (load(q4), load(d4), load(y4), load(s4));
        a0 = _mm256_add_pd(a0, _mm256_mul_pd(q4, y4));
        a1 = _mm256_add_pd(a1, _mm256_mul_pd(d4, y4));
        a2 = _mm256_add_pd(a2, _mm256_mul_pd(q4, s4));
    }
    [lanes_of(a0), lanes_of(a1), lanes_of(a2)]
}
