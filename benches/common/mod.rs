//! Settings shared by the benchmarks.

/// True under `cargo bench`, which passes `--bench`; false under `cargo test --benches`, which
/// does not (the benches then run once, quickly, as a smoke test).
pub fn benchmarking() -> bool {
    std::env::args().any(|a| a == "--bench")
}

/// How many times a bench repeats each measurement (it reports the best): `VTCD_BENCH_REPEAT`
/// (default 5) when [`benchmarking`], otherwise once.
pub fn repeat_count() -> usize {
    if benchmarking() {
        std::env::var("VTCD_BENCH_REPEAT")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(5)
            .max(1)
    } else {
        1
    }
}
