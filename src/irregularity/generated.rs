//! Irregularity profile generated from a spectrum by the trigonometric series (MODEL.md §6)
//!
//! ```text
//! x(s) = Σ_k √(2·S(f_k)·Δf)·cos(2π·f_k·s + φ_k),   f_k = k·Δf in [1/λ_max, 1/λ_min],
//! ```
//!
//! evaluated exactly on a uniform grid by one inverse FFT per component, then linearly
//! interpolated.
//!
//! # Choices
//!
//! - Δf = 1/L with L = N·h the generated length (N a power of two, h the grid spacing), so each
//!   f_k falls on an FFT bin and the grid values are the series itself (to rounding), not an
//!   approximation of it. The series with uniform Δf is periodic with period L: a query beyond L
//!   (or before 0) is the same series, wrapped, so any run length works with bounded memory; the
//!   profile repeats after [`GeneratedProfile::period`] metres. Default L ≥ 10 km (2¹⁸ points at
//!   0.05 m = 13 107 m).
//! - Grid spacing default h = λ_min/20 = 0.05 m. Linear interpolation of a sine of wavelength λ
//!   errs by at most (π·h/λ)²/2 of its amplitude: 1.2 % at λ = 1 m, 0.03 % at 6 m.
//! - Phases φ_k uniform in [0, 2π) from [`Xoshiro256StarStar`]; each component has its own
//!   stream, seeded from the user seed through [`SplitMix64`], so the components are independent
//!   and the same seed gives the same profile on every platform.
//! - Memory: 4 channels × N × 8 bytes (8 MB at the default); N is capped at 2²² points.

use super::fft::{fft_in_place, FftDirection};
use super::random::{SplitMix64, Xoshiro256StarStar};
use super::spectrum::{IrregularityComponent, SpectrumKind};
use super::{IrregularityError, IrregularitySample, RailIrregularity};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Largest grid: 2²² points per channel (134 MB for the four channels).
pub const MAX_GRID_POINTS: usize = 1 << 22;

/// Parameters of a generated profile (FMU parameters `irregularity.spectrum`, `.seed`, …).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SpectrumProfileParams {
    /// Spectrum to sample.
    pub spectrum: SpectrumKind,
    /// Seed of the phase generator.
    pub seed: u64,
    /// λ_min, shortest wavelength in the series [m]; default 1 m (MODEL.md §6 example band).
    pub shortest_wavelength: f64,
    /// λ_max, longest wavelength in the series [m]; default 120 m (MODEL.md §6 example band).
    pub longest_wavelength: f64,
    /// Factor on every amplitude (1 = the published spectrum; the PSD scales with its square).
    pub amplitude_scale: f64,
    /// h, grid spacing [m]; default 0.05 m = λ_min/20 (interpolation error 1.2 % at λ_min).
    pub grid_spacing: f64,
    /// Shortest acceptable generated length (period) [m], rounded up to h·2ᵏ; default 10 km.
    pub minimum_length: f64,
}

impl Default for SpectrumProfileParams {
    fn default() -> Self {
        Self {
            spectrum: SpectrumKind::ChineseBallastless,
            seed: 1,
            shortest_wavelength: 1.0,
            longest_wavelength: 120.0,
            amplitude_scale: 1.0,
            grid_spacing: 0.05,
            minimum_length: 10_000.0,
        }
    }
}

impl SpectrumProfileParams {
    /// Checks every field; the message names the field, its value and the admissible range.
    pub fn validated(self) -> Result<Self, IrregularityError> {
        let invalid = |name, value, expected| {
            Err(IrregularityError::InvalidParameter {
                name,
                value,
                expected,
            })
        };
        let positive = |x: f64| x.is_finite() && x > 0.0;
        if !positive(self.shortest_wavelength) {
            return invalid(
                "shortest_wavelength",
                self.shortest_wavelength,
                "a finite length > 0 m",
            );
        }
        if !(self.longest_wavelength.is_finite()
            && self.longest_wavelength > self.shortest_wavelength)
        {
            return invalid(
                "longest_wavelength",
                self.longest_wavelength,
                "a finite length > shortest_wavelength",
            );
        }
        if !(self.amplitude_scale.is_finite() && self.amplitude_scale >= 0.0) {
            return invalid(
                "amplitude_scale",
                self.amplitude_scale,
                "a finite factor >= 0",
            );
        }
        if !(positive(self.grid_spacing) && self.grid_spacing <= self.shortest_wavelength / 4.0) {
            return invalid(
                "grid_spacing",
                self.grid_spacing,
                "> 0 m and <= shortest_wavelength/4 (4 points per shortest wavelength)",
            );
        }
        if !(self.minimum_length.is_finite() && self.minimum_length >= self.longest_wavelength) {
            return invalid(
                "minimum_length",
                self.minimum_length,
                "a finite length >= longest_wavelength",
            );
        }
        let points = self.minimum_length / self.grid_spacing;
        if points > MAX_GRID_POINTS as f64 {
            return invalid(
                "minimum_length",
                self.minimum_length,
                "<= grid_spacing × 4194304 (2^22 grid points)",
            );
        }
        Ok(self)
    }

    /// N, number of grid points (power of two) used for these parameters.
    fn grid_points(&self) -> usize {
        let needed = (self.minimum_length / self.grid_spacing).ceil().max(2.0) as usize;
        needed.next_power_of_two().min(MAX_GRID_POINTS)
    }
}

/// A profile sampled on a uniform grid: four rail channels, periodic with period N·h.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedProfile {
    params: SpectrumProfileParams,
    /// Rail channels on the grid, in [`RailIrregularity`] order [m].
    channels: [Vec<f64>; 4],
    /// Components on the grid (vertical, alignment, cross-level, gauge) [m].
    components: [Vec<f64>; 4],
    /// N − 1 (N a power of two), for wrapping indices.
    index_mask: usize,
}

impl GeneratedProfile {
    /// Generates the profile (allocates and runs four FFTs; call at initialisation only).
    pub fn new(params: SpectrumProfileParams) -> Result<Self, IrregularityError> {
        let params = params.validated()?;
        let n = params.grid_points();
        let mut components: [Vec<f64>; 4] = Default::default();
        let mut seeder = SplitMix64::new(params.seed);
        for component in IrregularityComponent::ALL {
            let stream_seed = seeder.next_u64();
            components[component.index()] = series_on_grid(&params, component, n, stream_seed)?;
        }
        let [vertical, alignment, cross_level, gauge] = &components;
        let mut channels: [Vec<f64>; 4] = Default::default();
        for channel in channels.iter_mut() {
            channel.reserve_exact(n);
        }
        for j in 0..n {
            let rail = RailIrregularity::from_components(
                vertical[j],
                alignment[j],
                cross_level[j],
                gauge[j],
            );
            for (channel, value) in channels.iter_mut().zip(rail.to_array()) {
                channel.push(value);
            }
        }
        Ok(Self {
            params,
            channels,
            components,
            index_mask: n - 1,
        })
    }

    /// The (validated) parameters.
    pub fn params(&self) -> &SpectrumProfileParams {
        &self.params
    }

    /// L = N·h, the period after which the profile repeats [m].
    pub fn period(&self) -> f64 {
        (self.index_mask + 1) as f64 * self.params.grid_spacing
    }

    /// Grid values of one component [m] (j-th value at s = j·h).
    pub fn component_grid(&self, component: IrregularityComponent) -> &[f64] {
        &self.components[component.index()]
    }

    /// Grid values of the rail channel `channel` (0 = left vertical, 1 = right vertical, 2 =
    /// left lateral, 3 = right lateral) [m]; empty for `channel` > 3.
    pub fn channel_grid(&self, channel: usize) -> &[f64] {
        self.channels.get(channel).map_or(&[], |c| c.as_slice())
    }

    /// Rail irregularity and its slope d/ds at distance `distance` s [m] (any s: wrapped by the
    /// period). Linear interpolation; no allocation.
    #[inline]
    pub fn sample(&self, distance: f64) -> Result<IrregularitySample, IrregularityError> {
        if !distance.is_finite() {
            return Err(IrregularityError::NonFiniteDistance { distance });
        }
        let h = self.params.grid_spacing;
        let position = distance / h;
        // 0 ≤ position < 2⁵²: the integer part by truncation and the index by the mask (N is
        // a power of two) give bit for bit what the wrapped position does (its fraction is the
        // same exactly), without the remainder's `fmod` call and `floor`. Otherwise the wrap.
        let position = if (0.0..4.503_599_627_370_496e15).contains(&position) {
            position
        } else {
            position.rem_euclid((self.index_mask + 1) as f64)
        };
        let whole = position as i64;
        let fraction = position - whole as f64;
        let i0 = (whole as usize) & self.index_mask;
        let i1 = (i0 + 1) & self.index_mask;
        let mut value = [0.0; 4];
        let mut slope = [0.0; 4];
        for ((channel, v), d) in self.channels.iter().zip(&mut value).zip(&mut slope) {
            let (x0, x1) = match (channel.get(i0), channel.get(i1)) {
                (Some(&x0), Some(&x1)) => (x0, x1),
                _ => (0.0, 0.0),
            };
            *v = x0 + fraction * (x1 - x0);
            *d = (x1 - x0) / h;
        }
        Ok(IrregularitySample {
            value: RailIrregularity::from_array(value),
            slope: RailIrregularity::from_array(slope),
        })
    }
}

/// Indices k of the series' frequencies k·Δf inside [1/λ_max, 1/λ_min] for N points of spacing h.
pub fn series_index_range(params: &SpectrumProfileParams, n: usize) -> (usize, usize) {
    let length = n as f64 * params.grid_spacing;
    let k_min = (length / params.longest_wavelength).ceil().max(1.0) as usize;
    let k_max = ((length / params.shortest_wavelength).floor() as usize).min(n / 2 - 1);
    (k_min, k_max)
}

/// Amplitude √(2·S(f_k)·Δf)·scale [m] of the series term at f_k [1/m], Δf [1/m].
pub fn series_amplitude(
    params: &SpectrumProfileParams,
    component: IrregularityComponent,
    frequency: f64,
    frequency_step: f64,
) -> f64 {
    params.amplitude_scale
        * (2.0 * params.spectrum.psd(component, frequency) * frequency_step).sqrt()
}

/// Phases φ_k [rad] for k in `series_index_range`, in order, from the stream `stream_seed`.
pub fn series_phases(stream_seed: u64, count: usize) -> Vec<f64> {
    let mut generator = Xoshiro256StarStar::from_seed(stream_seed);
    (0..count)
        .map(|_| 2.0 * PI * generator.next_unit())
        .collect()
}

/// x(j·h), j < n, of one component by an inverse FFT of c_k = A_k·e^{iφ_k}.
fn series_on_grid(
    params: &SpectrumProfileParams,
    component: IrregularityComponent,
    n: usize,
    stream_seed: u64,
) -> Result<Vec<f64>, IrregularityError> {
    let (k_min, k_max) = series_index_range(params, n);
    let frequency_step = 1.0 / (n as f64 * params.grid_spacing);
    let mut re = vec![0.0; n];
    let mut im = vec![0.0; n];
    if k_max >= k_min {
        let phases = series_phases(stream_seed, k_max - k_min + 1);
        for (k, phase) in (k_min..=k_max).zip(phases) {
            let amplitude =
                series_amplitude(params, component, k as f64 * frequency_step, frequency_step);
            if let (Some(r), Some(i)) = (re.get_mut(k), im.get_mut(k)) {
                *r = amplitude * phase.cos();
                *i = amplitude * phase.sin();
            }
        }
    }
    if !fft_in_place(&mut re, &mut im, FftDirection::Inverse) {
        return Err(IrregularityError::InvalidParameter {
            name: "grid points",
            value: n as f64,
            expected: "a power of two",
        });
    }
    Ok(re)
}
