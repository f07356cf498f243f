//! Suspension force elements of the car that are not a plain [`crate::mechanics::SpringDamper`]:
//! the yaw damper (a Maxwell element with an internal force state) and the anti-roll bar.

use serde::{Deserialize, Serialize};

/// A damper c in series with a spring k_s along one axis (Maxwell element). Its internal force
/// F [N] is a first-order state: with Δu the elongation of the element (point a minus point b
/// along the axis), F = k_s·(Δu − u_d) and F = c·u̇_d, so Ḟ = k_s·(Δu̇ − F/c).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MaxwellDamper {
    /// c, damping [N·s/m].
    pub damping: f64,
    /// k_s, series stiffness [N/m].
    pub series_stiffness: f64,
}

impl MaxwellDamper {
    /// τ = c/k_s, relaxation time [s].
    pub fn relaxation_time(&self) -> f64 {
        self.damping / self.series_stiffness
    }

    /// The force after a time `dt` [s] from `force` [N], for the elongation rate Δu̇ [m/s] held
    /// over the interval: the exact solution F(dt) = cΔu̇ + (F − cΔu̇)·e^(−dt/τ). The force acts
    /// on body b along +axis (body a gets −F). Unconditionally stable for any dt.
    #[inline]
    pub fn advance(&self, force: f64, elongation_rate: f64, dt: f64) -> f64 {
        self.advance_with_decay(force, elongation_rate, self.decay(dt))
    }

    /// e^(−dt/τ), the relaxation factor over `dt` [s] (the same for every damper of these
    /// parameters: computed once per substep).
    #[inline]
    pub fn decay(&self, dt: f64) -> f64 {
        (-dt * self.series_stiffness / self.damping).exp()
    }

    /// [`Self::advance`] with the relaxation factor `decay` = [`Self::decay`] of the interval.
    #[inline]
    pub fn advance_with_decay(&self, force: f64, elongation_rate: f64, decay: f64) -> f64 {
        let steady = self.damping * elongation_rate;
        steady + (force - steady) * decay
    }
}

/// Roll moment of an anti-roll bar on body b [N·m] for the roll angles of body a (carbody) and
/// body b (frame) [rad] and its stiffness k_φ [N·m/rad]: k_φ·(φ_a − φ_b); body a gets the opposite.
#[inline]
pub fn anti_roll_moment(roll_stiffness: f64, roll_a: f64, roll_b: f64) -> f64 {
    roll_stiffness * (roll_a - roll_b)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;

    /// Oracle: the Maxwell element's complex stiffness. Under harmonic elongation
    /// Δu = U·sin ωt the steady force is F = Re[K*·U·e^{iωt}] with
    /// K* = iωc·k_s/(k_s + iωc), so |F| = ωcU/√(1 + (ωτ)²) and the phase lead over Δu is
    /// atan(1/(ωτ)). The exact per-step update with the rate sampled at the step's end has a
    /// first-order error in dt; with dt = 1e-5 s (ω·dt = 3e-4) amplitude and phase agree within
    /// 0.1 %. Values: the yaw damper (50 kN·s/m, 8.82 MN/m, τ = 5.67 ms) at 5 Hz, ωτ = 0.178.
    #[test]
    fn harmonic_response_matches_the_complex_stiffness() {
        let d = MaxwellDamper {
            damping: 50e3,
            series_stiffness: 8.82e6,
        };
        let (u, omega, dt) = (1e-3, 2.0 * std::f64::consts::PI * 5.0, 1e-5);
        let mut f = 0.0;
        let n = (1.0 / dt) as usize; // 5 periods, 28 relaxation times: transients gone
        let mut peak: f64 = 0.0;
        let mut t_peak = 0.0;
        let last_period = n - (0.2 / dt) as usize;
        for k in 1..=n {
            let t = k as f64 * dt;
            f = d.advance(f, u * omega * (omega * t).cos(), dt);
            if k > last_period && f > peak {
                peak = f;
                t_peak = t;
            }
        }
        let wt = omega * d.relaxation_time();
        let amplitude = omega * d.damping * u / (1.0 + wt * wt).sqrt();
        assert!(
            (peak - amplitude).abs() < 1e-3 * amplitude,
            "{peak} vs {amplitude}"
        );
        // Δu peaks at ωt = π/2 (mod 2π); F leads by atan(1/(ωτ)).
        let lead = (1.0 / wt).atan();
        let phase_peak = (omega * t_peak).rem_euclid(2.0 * std::f64::consts::PI);
        let expected = std::f64::consts::FRAC_PI_2 - lead;
        assert!(
            (phase_peak - expected).abs() < 2e-3,
            "{phase_peak} vs {expected}"
        );
    }

    /// Oracle: the limits of a Maxwell element. A constant rate gives the damper force cΔu̇ after
    /// many τ (exactly, up to e^(−t/τ)); a frozen element relaxes as e^(−t/τ) in one step of any size.
    #[test]
    fn limits_are_damper_and_relaxation() {
        let d = MaxwellDamper {
            damping: 50e3,
            series_stiffness: 8.82e6,
        };
        let f = d.advance(0.0, 0.01, 1.0);
        assert!((f - 500.0).abs() < 1e-9);
        let tau = d.relaxation_time();
        let f = d.advance(1000.0, 0.0, tau);
        assert!((f - 1000.0 / std::f64::consts::E).abs() < 1e-9);
        assert_eq!(anti_roll_moment(2.0, 0.1, 0.04), 2.0 * (0.1 - 0.04));
    }
}
