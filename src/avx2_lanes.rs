//! Lane access shared by the hand-written AVX2 kernels of the bearings (`bearing::avx2`) and the
//! track (`track::avx2`). Callable only from code compiled with AVX2, after the CPU reported it.

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;

/// All four lanes of `v`, lane 0 first.
#[inline]
#[target_feature(enable = "avx2")]
pub(crate) fn lanes_of(v: __m256d) -> [f64; 4] {
    let low = _mm256_castpd256_pd128(v);
    let high = _mm256_extractf128_pd::<1>(v);
    [
        _mm_cvtsd_f64(low),
        _mm_cvtsd_f64(_mm_unpackhi_pd(low, low)),
        _mm_cvtsd_f64(high),
        _mm_cvtsd_f64(_mm_unpackhi_pd(high, high)),
    ]
}
