//! A fixed pseudo-random sequence for the unit tests: xorshift64* (S. Vigna, "An experimental
//! exploration of Marsaglia's xorshift generators, scrambled", ACM TOMS 42(4), 2016), free of
//! dependencies and the same on every machine, so a test's samples never change between runs.

/// Uniform numbers in [0, 1) (53 random bits each) from a nonzero `seed`.
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}
