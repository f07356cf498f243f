//! Which compiled version of the track's hot loops runs: the baseline x86-64 (SSE2) build or the
//! same Rust code compiled a second time with AVX2 enabled, chosen at run time (the FMU runs on
//! any x86-64).
//!
//! Most AVX2 versions are not hand-written: each hot entry point (`accelerations`,
//! `evaluate_contacts`, `rail_at`, the internal `forces`) has one body, marked
//! `#[inline(always)]`, instantiated once in a plain function and once in a
//! `#[target_feature(enable = "avx2")]` one, where the compiler vectorises the same loops four
//! lanes wide instead of two. Rust never contracts a·b + c into a fused multiply–add or
//! reassociates floating-point operations, so both versions perform the same IEEE-754
//! operations in the same order. The loops that the compiler vectorised badly (it paired
//! unrelated sums instead of lanes, or split one accumulator across registers) have
//! hand-written twins with the same per-lane operation order: the contact sums
//! (`track::avx2::dot3_blocks`, `dot2_blocks`), the slab seat sums (`track::avx2::seat_sums`)
//! and the FFT butterflies (`sine_transform::butterflies_avx2`, run for all stages of a
//! transform inside one AVX2 function so that it is inlined). No FMA is used anywhere, so
//! every result is bit-identical to the portable build (tested:
//! `avx2_and_portable_kernels_agree_bit_for_bit`; the Zhai predictor in `integrator::zhai`
//! follows the same scheme).

/// A compiled version of the hot loops.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kernel {
    /// Compiled for the baseline target.
    Portable,
    /// Compiled with AVX2 enabled (x86-64 CPUs that report it).
    #[cfg(target_arch = "x86_64")]
    Avx2,
}

impl Kernel {
    /// The fastest version this CPU runs (a cached feature test).
    pub(crate) fn detect() -> Kernel {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") {
                return Kernel::Avx2;
            }
        }
        Kernel::Portable
    }
}
