//! How a communication step is cut into integrator substeps.
//!
//! A step of length h with integrator step Δt runs n = ⌈h/Δt⌉ equal substeps of h/n ≤ Δt, so
//! the end of every substep is exactly t + k·h/n and the last one lands exactly on t + h: a
//! step that is not a multiple of Δt is neither rounded away nor overshot, and the substep
//! never exceeds Δt (the stability limit is kept). A ratio h/Δt within 1e-9 of an integer
//! counts as that integer, so that h = 100·Δt in floating point gives 100 substeps, not 101.

use crate::fmi::model::ModelError;

/// Number of substeps and their length for a communication step `step` and integrator step `dt`.
pub fn substeps(step: f64, dt: f64) -> (u64, f64) {
    let ratio = step / dt;
    let nearest = ratio.round();
    let n = if (ratio - nearest).abs() <= 1e-9 * nearest.max(1.0) {
        nearest
    } else {
        ratio.ceil()
    };
    let n = n.max(1.0);
    // n is at most step/dt + 1, finite for finite positive inputs.
    (n as u64, step / n)
}

/// Time at the end of substep `k` (1-based) of a step starting at `t0`: t0 + k·(h/n), with the
/// last one exactly `t0 + step`.
pub fn substep_time(t0: f64, step: f64, k: u64, n: u64) -> f64 {
    if k >= n {
        t0 + step
    } else {
        t0 + (k as f64) * (step / n as f64)
    }
}

/// Fails if a coordinate of `positions` is not finite: the error names the time `t` [s] and
/// the coordinate's index in the model's state (`first`, the index of `positions[0]`).
pub fn ensure_finite(positions: &[f64], first: usize, t: f64) -> Result<(), ModelError> {
    match positions.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(ModelError(format!(
            "the state became non-finite at t = {t} s (coordinate {}): the integration is unstable; reduce integrator.dt",
            first + i
        ))),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multiples_are_exact_and_remainders_are_split() {
        assert_eq!(substeps(1e-3, 1e-5), (100, 1e-5));
        assert_eq!(substeps(0.1 + 0.2, 0.1).0, 3);
        let (n, h) = substeps(1.5e-5, 1e-5);
        assert_eq!(n, 2);
        assert!((h - 0.75e-5).abs() < 1e-20);
        assert_eq!(substeps(1e-7, 1e-5), (1, 1e-7));
        assert_eq!(substep_time(0.3, 0.1, 4, 4), 0.3 + 0.1);
    }

    #[test]
    fn a_non_finite_coordinate_is_named_with_its_state_index() {
        assert!(ensure_finite(&[0.0, 1.0], 0, 0.5).is_ok());
        let e = ensure_finite(&[0.0, f64::NAN], 91, 0.25)
            .unwrap_err()
            .to_string();
        assert!(e.contains("t = 0.25 s (coordinate 92)"), "{e}");
    }
}
