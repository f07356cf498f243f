//! Tests of the irregularity module; each names its oracle and the reason for its tolerance.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use super::fft::{fft_in_place, FftDirection};
use super::generated::{series_amplitude, series_index_range, series_phases};
use super::random::{SplitMix64, Xoshiro256StarStar};
use super::spectrum::{
    chinese_ballastless_pieces, german_psd_angular, GERMAN_HIGH, GERMAN_LOW,
    SQUARE_METRE_PER_SQUARE_MILLIMETRE,
};
use super::*;
use std::f64::consts::PI;

const SPECTRA: [SpectrumKind; 3] = [
    SpectrumKind::GermanLow,
    SpectrumKind::GermanHigh,
    SpectrumKind::ChineseBallastless,
];

fn params(spectrum: SpectrumKind, seed: u64) -> SpectrumProfileParams {
    SpectrumProfileParams {
        spectrum,
        seed,
        ..SpectrumProfileParams::default()
    }
}

fn rms(values: &[f64]) -> f64 {
    (values.iter().map(|x| x * x).sum::<f64>() / values.len() as f64).sqrt()
}

/// ∫ S df over [f_lo, f_hi] by composite Simpson on a logarithmic grid (4000 intervals in
/// ln f, where S is smooth; break points of the piecewise spectra cost < 1e-6 relative).
fn band_integral(f_lo: f64, f_hi: f64, density: impl Fn(f64) -> f64) -> f64 {
    let n = 4000;
    let (a, b) = (f_lo.ln(), f_hi.ln());
    let h = (b - a) / n as f64;
    let g = |u: f64| {
        let f = u.exp();
        density(f) * f
    };
    let mut sum = g(a) + g(b);
    for i in 1..n {
        sum += g(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}

/// Oracle: the reference SplitMix64 outputs for seed 0 (Vigna's splitmix64.c, the test vector
/// quoted with it: 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, 0x06c45d188009454f). Exact.
#[test]
fn splitmix64_reference_outputs() {
    let mut generator = SplitMix64::new(0);
    let outputs = [
        generator.next_u64(),
        generator.next_u64(),
        generator.next_u64(),
    ];
    println!("splitmix64(0): {outputs:#018x?}");
    assert_eq!(
        outputs,
        [
            0xe220_a839_7b1d_cdaf,
            0x6e78_9e6a_a1b9_65f4,
            0x06c4_5d18_8009_454f
        ]
    );
}

/// Oracle: a uniform variable on [0, 1) has mean 1/2 and variance 1/12. With n = 200 000 draws
/// the standard error of the mean is √(1/12/n) = 6.5e-4 and of the variance ≈ 1.9e-4; the
/// bounds are 5 standard errors. Also: the same seed repeats the stream bit for bit.
#[test]
fn xoshiro_uniform_moments_and_repeatability() {
    let n = 200_000;
    let mut generator = Xoshiro256StarStar::from_seed(42);
    let draws: Vec<f64> = (0..n).map(|_| generator.next_unit()).collect();
    let mean = draws.iter().sum::<f64>() / n as f64;
    let variance = draws.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
    println!("uniform mean {mean:.5} (0.5), variance {variance:.5} (0.08333)");
    assert!((mean - 0.5).abs() < 5.0 * 6.5e-4, "{mean}");
    assert!((variance - 1.0 / 12.0).abs() < 5.0 * 1.9e-4, "{variance}");
    assert!(draws.iter().all(|&x| (0.0..1.0).contains(&x)));
    let mut again = Xoshiro256StarStar::from_seed(42);
    assert!(draws.iter().take(100).all(|&x| x == again.next_unit()));
}

/// Oracle: the direct O(N²) DFT sum. Tolerance 1e-11 of the signal scale: rounding of a
/// 256-point transform is ~N·log N·ε ≈ 5e-13.
#[test]
fn fft_matches_direct_dft() {
    let n = 256;
    let mut generator = Xoshiro256StarStar::from_seed(7);
    let x_re: Vec<f64> = (0..n).map(|_| generator.next_unit() - 0.5).collect();
    let x_im: Vec<f64> = (0..n).map(|_| generator.next_unit() - 0.5).collect();
    for (direction, sign) in [(FftDirection::Forward, -1.0), (FftDirection::Inverse, 1.0)] {
        let (mut re, mut im) = (x_re.clone(), x_im.clone());
        assert!(fft_in_place(&mut re, &mut im, direction));
        for k in [0, 1, 17, 128, 255] {
            let (mut sr, mut si) = (0.0, 0.0);
            for j in 0..n {
                let angle = sign * 2.0 * PI * (j * k) as f64 / n as f64;
                sr += x_re[j] * angle.cos() - x_im[j] * angle.sin();
                si += x_re[j] * angle.sin() + x_im[j] * angle.cos();
            }
            assert!((re[k] - sr).abs() < 1e-11 && (im[k] - si).abs() < 1e-11);
        }
    }
    let (mut re, mut im) = (vec![0.0; 12], vec![0.0; 12]);
    assert!(!fft_in_place(&mut re, &mut im, FftDirection::Forward));
}

/// Oracle: white noise of variance σ² sampled every h has the flat one-sided PSD 2σ²h
/// (Parseval). Uniform noise on ±√3 has σ² = 1. 2¹⁷ samples, M = 256: 1023 segments, so the
/// mean over the inner bins has a relative standard error ≈ 1/√(1023·126/2) ≈ 0.4 %;
/// tolerance 2 %. Each bin alone (standard error ≈ 3.2 % for 50 % overlapped Hann segments):
/// 20 %, about 6 standard errors. Bin 1 has a closed-form bias from removing each segment's
/// mean before the Hann window: E|X₁|² = σ²(Σw² − M/16) = (5/6)·σ²Σw², so it must read
/// (5/6)·0.2 = 0.1667, tolerance 10 % (its own scatter).
#[test]
fn welch_white_noise_level() {
    let h = 0.1;
    let mut generator = Xoshiro256StarStar::from_seed(3);
    let samples: Vec<f64> = (0..1 << 17)
        .map(|_| (2.0 * generator.next_unit() - 1.0) * 3f64.sqrt())
        .collect();
    let estimate = welch_psd(&samples, h, 256).unwrap();
    let inner = &estimate.density[2..128];
    let mean = inner.iter().sum::<f64>() / inner.len() as f64;
    let worst = inner
        .iter()
        .map(|s| (s - 0.2).abs() / 0.2)
        .fold(0.0, f64::max);
    let first = estimate.density[1];
    println!(
        "white noise: {} segments, mean PSD {mean:.5} vs 2σ²h = 0.2, worst bin {:.1} %, \
         bin 1 {first:.4} vs 5/6·0.2 = 0.1667",
        estimate.segments,
        worst * 100.0
    );
    assert!((mean - 0.2).abs() / 0.2 < 0.02, "{mean}");
    assert!(worst < 0.20, "{worst}");
    assert!((first / (0.2 * 5.0 / 6.0) - 1.0).abs() < 0.10, "{first}");
}

/// Oracle: a sine of amplitude A has mean square A²/2, which the PSD integrated over its peak
/// must return (Hann window, power-normalised). The peak at bin 40 is summed over ±4 bins;
/// Hann leakage beyond ±4 bins is < 1e-4 of the power, tolerance 0.5 %.
#[test]
fn welch_sine_power() {
    let (h, m, amplitude) = (0.05, 1024, 2.0);
    let frequency = 40.0 / (m as f64 * h);
    let samples: Vec<f64> = (0..1 << 15)
        .map(|j| amplitude * (2.0 * PI * frequency * j as f64 * h + 0.3).sin())
        .collect();
    let estimate = welch_psd(&samples, h, m).unwrap();
    let df = estimate.frequency[1];
    let power: f64 = estimate.density[36..=44].iter().sum::<f64>() * df;
    println!("sine power {power:.5} vs A²/2 = 2");
    assert!((power - 2.0).abs() / 2.0 < 0.005, "{power}");
    assert!(welch_psd(&samples, h, 1000).is_err());
}

/// Oracle: equal power in equal bands, ∫S(f)df = ∫S(Ω)dΩ over Ω = 2πf, for the German spectra
/// (angular as published vs the converted S(f)); the cross-level one carries the extra (2b)²
/// of the angle → height conversion. Tolerance 1e-6: Simpson error on smooth integrands.
#[test]
fn german_unit_conversion_preserves_band_power() {
    for (kind, coefficients) in [
        (SpectrumKind::GermanLow, &GERMAN_LOW),
        (SpectrumKind::GermanHigh, &GERMAN_HIGH),
    ] {
        for component in IrregularityComponent::ALL {
            let per_frequency = band_integral(1.0 / 120.0, 1.0, |f| kind.psd(component, f));
            let per_wavenumber = band_integral(2.0 * PI / 120.0, 2.0 * PI, |w| {
                german_psd_angular(coefficients, component, w)
            });
            let factor = if component == IrregularityComponent::CrossLevel {
                1.5 * 1.5
            } else {
                1.0
            };
            let ratio = per_frequency / (per_wavenumber * factor);
            assert!((ratio - 1.0).abs() < 1e-6, "{kind} {component:?} {ratio}");
        }
    }
}

/// Oracle: TB/T 3352-2014 evaluated by hand at f = 0.1 1/m, vertical piece 3:
/// 1.9784e-2 / 0.1^1.3643 = 0.457735 mm²/(1/m) → 4.57735e-7 m²/(1/m) (mm² → m², ×1e-6;
/// hand value by a calculator, 6 digits, so tolerance 1e-5 relative).
/// Second oracle: the published pieces meet at their breaks (the standard fits one curve); with
/// A to 5 digits and breaks to 3–4 digits the mismatch is < 0.02 dB, tolerance 0.1 dB.
#[test]
fn chinese_spectrum_units_and_continuity() {
    let s = SpectrumKind::ChineseBallastless.psd(IrregularityComponent::Vertical, 0.1);
    println!("TB/T vertical S(0.1) = {s:.5e} m²/(1/m)");
    assert!((s - 4.57735e-7).abs() / 4.57735e-7 < 1e-5, "{s}");
    assert_eq!(SQUARE_METRE_PER_SQUARE_MILLIMETRE, 1e-3 * 1e-3);
    for component in IrregularityComponent::ALL {
        let pieces = chinese_ballastless_pieces(component);
        for pair in pieces.windows(2) {
            let f = pair[0].upper_frequency;
            let left = pair[0].coefficient / f.powf(pair[0].exponent);
            let right = pair[1].coefficient / f.powf(pair[1].exponent);
            let jump = 10.0 * (right / left).log10();
            println!("TB/T {component:?} break {f}: {jump:+.4} dB");
            assert!(jump.abs() < 0.1, "{component:?} {f} {jump}");
        }
    }
}

/// Oracle (second method): the grid values from the inverse FFT equal the trigonometric
/// series Σ A_k·cos(2π f_k s + φ_k) summed directly at chosen points, including off the first
/// period (the series is periodic with L). Tolerance 1e-9 of the RMS: FFT rounding.
#[test]
fn grid_equals_direct_series() {
    let p = SpectrumProfileParams {
        minimum_length: 2000.0,
        ..params(SpectrumKind::GermanHigh, 11)
    };
    let profile = GeneratedProfile::new(p).unwrap();
    let n = profile
        .component_grid(IrregularityComponent::Vertical)
        .len();
    let (k_min, k_max) = series_index_range(profile.params(), n);
    let df = 1.0 / profile.period();
    // The vertical stream is the first SplitMix64 output of the user seed.
    let phases = series_phases(SplitMix64::new(11).next_u64(), k_max - k_min + 1);
    let grid = profile.component_grid(IrregularityComponent::Vertical);
    let scale = rms(grid);
    for j in [0usize, 1, 777, 12_345, n - 1] {
        let s = j as f64 * p.grid_spacing;
        let direct: f64 = (k_min..=k_max)
            .zip(&phases)
            .map(|(k, phase)| {
                let f = k as f64 * df;
                series_amplitude(&p, IrregularityComponent::Vertical, f, df)
                    * (2.0 * PI * f * s + phase).cos()
            })
            .sum();
        assert!((grid[j] - direct).abs() < 1e-9 * scale, "{j}");
    }
    println!(
        "series: k = {k_min}..{k_max}, period {:.1} m",
        profile.period()
    );
}

/// Oracle: the same seed gives bit-identical profiles; another seed gives a different,
/// essentially uncorrelated one (|ρ| < 0.3: independent band-limited processes over ~100
/// longest wavelengths have σ_ρ ≈ 0.1), with the same RMS (the amplitudes do not depend on the
/// seed; the RMS over a full period is exact, so 1e-9).
#[test]
fn seeds_repeat_and_differ() {
    let a = GeneratedProfile::new(params(SpectrumKind::ChineseBallastless, 5)).unwrap();
    let b = GeneratedProfile::new(params(SpectrumKind::ChineseBallastless, 5)).unwrap();
    let c = GeneratedProfile::new(params(SpectrumKind::ChineseBallastless, 6)).unwrap();
    assert_eq!(a, b);
    for channel in 0..4 {
        let (x, y) = (a.channel_grid(channel), c.channel_grid(channel));
        let correlation =
            x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>() / (rms(x) * rms(y) * x.len() as f64);
        println!("channel {channel}: ρ(seed 5, seed 6) = {correlation:+.4}");
        assert!(correlation.abs() < 0.3, "{correlation}");
        assert!(x.iter().zip(y).any(|(p, q)| (p - q).abs() > 0.1 * rms(x)));
    }
    for component in IrregularityComponent::ALL {
        let (x, y) = (a.component_grid(component), c.component_grid(component));
        assert!((rms(x) - rms(y)).abs() / rms(x) < 1e-9, "{component:?}");
    }
    // The four components are independent streams too.
    let v = a.component_grid(IrregularityComponent::Vertical);
    let cl = a.component_grid(IrregularityComponent::CrossLevel);
    let rho =
        v.iter().zip(cl).map(|(p, q)| p * q).sum::<f64>() / (rms(v) * rms(cl) * v.len() as f64);
    assert!(rho.abs() < 0.3, "{rho}");
}

/// Oracles: (1) Parseval: over one full period the grid's mean square equals Σ S(f_k)·Δf
/// exactly (distinct FFT bins), tolerance 1e-9; (2) the band integral √∫S df over 1–120 m,
/// which the Riemann sum approximates to about Δf/f_min = 0.9 % in variance (half-bin end
/// effects at the low-frequency edge where S is largest), tolerance 1 % in RMS. Rail channels:
/// the sample identity ms(v ± c/2) = ms(v) ± mean(v·c) + ms(c)/4 (1e-9), and the spectral value
/// σ_v² + σ_c²/4 within 15 % in RMS: v and c are independent, but over one 13 km sample their
/// correlation ρ is only ~0 ± 0.1 (≈ 100 independent longest wavelengths), and the RMS error is
/// at most |ρ|/2; 15 % is the 3σ bound.
#[test]
fn rms_against_spectrum_integral() {
    for kind in SPECTRA {
        let profile = GeneratedProfile::new(params(kind, 21)).unwrap();
        let n = profile
            .component_grid(IrregularityComponent::Vertical)
            .len();
        let (k_min, k_max) = series_index_range(profile.params(), n);
        let df = 1.0 / profile.period();
        let mut integral = [0.0; 4];
        for component in IrregularityComponent::ALL {
            let grid_rms = rms(profile.component_grid(component));
            let riemann: f64 = (k_min..=k_max)
                .map(|k| kind.psd(component, k as f64 * df) * df)
                .sum();
            let band = band_integral(1.0 / 120.0, 1.0, |f| kind.psd(component, f));
            integral[component.index()] = band;
            println!(
                "{kind} {component:?}: RMS {:.4} mm, √ΣSΔf {:.4} mm, √∫S df {:.4} mm",
                grid_rms * 1e3,
                riemann.sqrt() * 1e3,
                band.sqrt() * 1e3
            );
            assert!((grid_rms / riemann.sqrt() - 1.0).abs() < 1e-9);
            assert!((grid_rms / band.sqrt() - 1.0).abs() < 0.01);
        }
        let vertical = (integral[0] + integral[2] / 4.0).sqrt();
        let lateral = (integral[1] + integral[3] / 4.0).sqrt();
        let grid = |c: IrregularityComponent| profile.component_grid(c);
        let mean_product = |x: &[f64], y: &[f64]| {
            x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>() / x.len() as f64
        };
        use IrregularityComponent::*;
        let pairs = [
            (Vertical, CrossLevel, 1.0),
            (Vertical, CrossLevel, -1.0),
            (Alignment, Gauge, -1.0),
            (Alignment, Gauge, 1.0),
        ];
        for (channel, (expected, (main, half, sign))) in [vertical, vertical, lateral, lateral]
            .into_iter()
            .zip(pairs)
            .enumerate()
        {
            let channel_rms = rms(profile.channel_grid(channel));
            let (x, y) = (grid(main), grid(half));
            let identity =
                (mean_product(x, x) + sign * mean_product(x, y) + mean_product(y, y) / 4.0).sqrt();
            let rho = mean_product(x, y) / (rms(x) * rms(y));
            println!(
                "{kind} rail channel {channel}: RMS {:.4} mm vs spectral {:.4} mm (sample ρ = {rho:+.3})",
                channel_rms * 1e3,
                expected * 1e3
            );
            assert!((channel_rms / identity - 1.0).abs() < 1e-9);
            assert!((channel_rms / expected - 1.0).abs() < 0.15);
        }
    }
}

/// Oracle: the target spectrum. Welch estimate (Hann, 50 % overlap, M = 2¹⁵ points = 1638 m,
/// 15 segments over one 13.1 km period) of each component and rail channel, averaged per
/// octave from 1/120 1/m up to 1 1/m, within ±1 dB of the target averaged the same way (the
/// issue's criterion). Bins within 2 Welch bins of the band edges are left out: the Hann main
/// lobe (±2 bins) there straddles the edge, where the sample has no power by construction.
/// Rail-channel targets: S_v + S_c/4 and S_a + S_g/4.
#[test]
fn welch_psd_within_one_db_per_octave() {
    let (f_min, f_max): (f64, f64) = (1.0 / 120.0, 1.0);
    let mut worst: f64 = 0.0;
    for kind in SPECTRA {
        let profile = GeneratedProfile::new(params(kind, 2024)).unwrap();
        let h = profile.params().grid_spacing;
        let target_of = |index: usize, f: f64| -> f64 {
            let s = |c| kind.psd(c, f);
            use IrregularityComponent::*;
            match index {
                0 => s(Vertical),
                1 => s(Alignment),
                2 => s(CrossLevel),
                3 => s(Gauge),
                4 | 5 => s(Vertical) + s(CrossLevel) / 4.0,
                _ => s(Alignment) + s(Gauge) / 4.0,
            }
        };
        for index in 0..8 {
            let samples = if index < 4 {
                profile.component_grid(IrregularityComponent::ALL[index])
            } else {
                profile.channel_grid(index - 4)
            };
            let estimate = welch_psd(samples, h, 1 << 15).unwrap();
            let df = estimate.frequency[1];
            let mut octave_lo = f_min;
            let mut line = format!("{kind} signal {index}:");
            while octave_lo < f_max * 0.999 {
                let octave_hi = (2.0 * octave_lo).min(f_max);
                let (mut sum_estimate, mut sum_target, mut count) = (0.0, 0.0, 0);
                for (f, s) in estimate.frequency.iter().zip(&estimate.density) {
                    let inside = *f >= f_min + 2.0 * df && *f <= f_max - 2.0 * df;
                    if inside && *f >= octave_lo && *f < octave_hi {
                        sum_estimate += s;
                        sum_target += target_of(index, *f);
                        count += 1;
                    }
                }
                assert!(count >= 5, "{count} bins in octave at {octave_lo}");
                let db = 10.0 * (sum_estimate / sum_target).log10();
                line += &format!(" {db:+.2}");
                worst = worst.max(db.abs());
                assert!(
                    db.abs() <= 1.0,
                    "{kind} {index} octave {octave_lo}: {db} dB"
                );
                octave_lo = octave_hi;
            }
            println!("{line} dB");
        }
    }
    println!("worst octave deviation {worst:.3} dB");
}

/// Oracle: linear interpolation reproduces the grid at nodes and the chord midway; the slope
/// is the chord slope; the profile is periodic with L (the series is), also for s < 0.
/// Tolerances: rounding (1e-12 of the RMS), and for the wrap 1e-9·L/h ulp-level position error.
#[test]
fn generated_sample_interpolates_and_wraps() {
    let profile = GeneratedProfile::new(params(SpectrumKind::GermanLow, 9)).unwrap();
    let h = profile.params().grid_spacing;
    let grid = profile.channel_grid(0);
    let scale = rms(grid);
    let node = profile.sample(100.0 * h).unwrap();
    assert!((node.value.left_vertical - grid[100]).abs() < 1e-12 * scale);
    let middle = profile.sample(100.5 * h).unwrap();
    assert!((middle.value.left_vertical - 0.5 * (grid[100] + grid[101])).abs() < 1e-12 * scale);
    assert!((middle.slope.left_vertical - (grid[101] - grid[100]) / h).abs() < 1e-9 * scale / h);
    let period = profile.period();
    for s in [3.21, 5000.0, 12_000.7] {
        let here = profile.sample(s).unwrap().value.to_array();
        let later = profile.sample(s + 3.0 * period).unwrap().value.to_array();
        let before = profile.sample(s - period).unwrap().value.to_array();
        for i in 0..4 {
            assert!((here[i] - later[i]).abs() < 1e-6 * scale, "{s}");
            assert!((here[i] - before[i]).abs() < 1e-6 * scale, "{s}");
        }
    }
    let error = profile.sample(f64::NAN).unwrap_err().to_string();
    assert!(error.contains("NaN"), "{error}");
}

/// Oracle: the wrapped position by the remainder, s/h mod N (the form `sample` used before its
/// fast path; `rem_euclid` is exact for these arguments), interpolated by hand. For s ≥ 0 the
/// fast path (truncation and index mask) must give the same values bit for bit: the two
/// positions differ by a multiple of N, so their fractions are the same exactly. Distances:
/// a pseudo-random spread over ten periods, near multiples of the period and of h, and 0.
#[test]
fn fast_wrap_is_bit_identical_to_the_remainder() {
    let profile = GeneratedProfile::new(params(SpectrumKind::GermanLow, 9)).unwrap();
    let h = profile.params().grid_spacing;
    let n = profile.channel_grid(0).len();
    let period = profile.period();
    let by_remainder = |s: f64| -> [f64; 4] {
        let position = (s / h).rem_euclid(n as f64);
        let cell = position.floor();
        let fraction = position - cell;
        let i0 = (cell as usize) & (n - 1);
        let i1 = (i0 + 1) & (n - 1);
        std::array::from_fn(|c| {
            let g = profile.channel_grid(c);
            g[i0] + fraction * (g[i1] - g[i0])
        })
    };
    let mut distances = vec![0.0, h, period - 1e-9, period, period + 1e-9, 7.0 * period];
    let mut uniform = crate::test_rng::uniform(0x9E37_79B9_7F4A_7C15);
    for _ in 0..2000 {
        distances.push(uniform() * 10.0 * period);
    }
    for k in 0..100 {
        distances.push(k as f64 * 1234.5 * h);
    }
    for s in distances {
        let got = profile.sample(s).unwrap().value.to_array();
        let want = by_remainder(s);
        for c in 0..4 {
            assert_eq!(got[c].to_bits(), want[c].to_bits(), "s = {s}, channel {c}");
        }
    }
}

/// Oracle: the combination rule of the module doc, inverted: c = left − right vertical,
/// g = right − left lateral, v and a the means. Exact up to rounding.
#[test]
fn rail_channels_from_components_sign_convention() {
    let rails = RailIrregularity::from_components(1.0e-3, 2.0e-3, 4.0e-4, -6.0e-4);
    assert!((rails.left_vertical - rails.right_vertical - 4.0e-4).abs() < 1e-18);
    assert!((rails.right_lateral - rails.left_lateral + 6.0e-4).abs() < 1e-18);
    assert!((0.5 * (rails.left_vertical + rails.right_vertical) - 1.0e-3).abs() < 1e-18);
    assert!((0.5 * (rails.left_lateral + rails.right_lateral) - 2.0e-3).abs() < 1e-18);
    let profile = GeneratedProfile::new(params(SpectrumKind::GermanHigh, 4)).unwrap();
    let j = 4321;
    let c = profile.component_grid(IrregularityComponent::CrossLevel)[j];
    assert!((profile.channel_grid(0)[j] - profile.channel_grid(1)[j] - c).abs() < 1e-15);
}

const GOOD_FILE: &str = "# measured irregularity, test\n\
distance [m], left_vertical [m], right_vertical [m], left_lateral [m], right_lateral [m]\n\
0.0, 0.001, 0.002, 0.0, -0.001\n\
\n\
1.0, 0.003, 0.002, 0.001, 0.001   # trailing comment\n\
3.0, -0.001, 0.0, 0.002, 0.0\n";

/// Oracle: linear interpolation by hand between the rows (0 → 1 m and 1 → 3 m).
#[test]
fn file_parses_and_interpolates() {
    let table = IrregularityTable::from_csv_str(GOOD_FILE, "good.csv").unwrap();
    assert_eq!(table.range(), (0.0, 3.0));
    let middle = table.sample(0.5).unwrap();
    assert!((middle.value.left_vertical - 0.002).abs() < 1e-15);
    assert!((middle.value.left_lateral - 0.0005).abs() < 1e-15);
    assert!(middle.value.right_lateral.abs() < 1e-15);
    assert!((middle.slope.left_vertical - 0.002).abs() < 1e-15);
    let later = table.sample(2.0).unwrap();
    assert!((later.value.left_vertical - 0.001).abs() < 1e-15);
    assert!((later.slope.left_vertical + 0.002).abs() < 1e-15);
    assert_eq!(table.sample(3.0).unwrap().value.left_lateral, 0.002);
    let error = table.sample(3.5).unwrap_err().to_string();
    assert!(
        error.contains("3.5") && error.contains("0 m to 3 m"),
        "{error}"
    );
    assert!(table.check_covers(0.0, 3.0).is_ok());
    let error = table.check_covers(-2.5, 3.0).unwrap_err().to_string();
    println!("{error}");
    assert!(error.contains("-2.5"), "{error}");
    // Through the file system and the dispatcher.
    let path = std::env::temp_dir().join(format!("vtcd_irregularity_{}.csv", std::process::id()));
    std::fs::write(&path, GOOD_FILE).unwrap();
    let from_file = IrregularityTable::from_csv_file(&path).unwrap();
    std::fs::remove_file(&path).unwrap();
    let profile = IrregularityProfile::Table(from_file);
    assert_eq!(profile.sample(0.5).unwrap(), middle);
    assert_eq!(
        IrregularityProfile::Smooth.sample(12.0).unwrap(),
        IrregularitySample::default()
    );
    let missing = IrregularityTable::from_csv_file(std::path::Path::new("/nonexistent/x.csv"));
    assert!(missing
        .unwrap_err()
        .to_string()
        .contains("/nonexistent/x.csv"));
}

/// Oracle: the line and column of each planted defect, counted by hand (1-based).
#[test]
fn file_errors_name_line_and_column() {
    let header = "distance,left_vertical,right_vertical,left_lateral,right_lateral\n";
    let cases: [(String, usize, usize, &str); 6] = [
        (format!("{header}0,0,0,0,0\n1,0,abc,0,0\n"), 3, 5, "right_vertical = \"abc\""),
        (format!("{header}0,0,0,0,0\n1,0,0,0\n"), 3, 7, "4 fields"),
        (format!("# c\n{header}0,0,0,0,0\n0,0,0,0,0\n"), 4, 1, "strictly increasing"),
        (format!("{header}0,0,0,0,0\n"), 2, 1, "1 data rows"),
        ("distance,left_vertical,right_lateral,left_lateral,right_lateral\n0,0,0,0,0\n1,0,0,0,0\n".to_string(), 1, 24, "expected \"right_vertical\""),
        (format!("{header}0,0,0,0,0\n2, 0, 0, 0,  inf\n"), 3, 14, "right_lateral = \"inf\""),
    ];
    for (text, line, column, fragment) in cases {
        let error = IrregularityTable::from_csv_str(&text, "bad.csv").unwrap_err();
        let message = error.to_string();
        println!("{message}");
        match error {
            IrregularityError::Parse {
                line: l, column: c, ..
            } => assert_eq!((l, c), (line, column), "{message}"),
            other => panic!("{other:?}"),
        }
        assert!(
            message.contains("bad.csv") && message.contains(fragment),
            "{message}"
        );
    }
    let empty = IrregularityTable::from_csv_str("# nothing\n", "empty.csv").unwrap_err();
    assert!(empty.to_string().contains("no header"), "{empty}");
}

/// Oracle: the admissible ranges stated on each field; messages name the field and value.
#[test]
fn parameters_are_validated_and_names_parse() {
    let bad = [
        (
            SpectrumProfileParams {
                shortest_wavelength: 0.0,
                ..Default::default()
            },
            "shortest_wavelength = 0",
        ),
        (
            SpectrumProfileParams {
                longest_wavelength: 0.5,
                ..Default::default()
            },
            "longest_wavelength = 0.5",
        ),
        (
            SpectrumProfileParams {
                grid_spacing: 0.3,
                ..Default::default()
            },
            "grid_spacing = 0.3",
        ),
        (
            SpectrumProfileParams {
                amplitude_scale: -1.0,
                ..Default::default()
            },
            "amplitude_scale = -1",
        ),
        (
            SpectrumProfileParams {
                minimum_length: 1.0e6,
                ..Default::default()
            },
            "2^22",
        ),
    ];
    for (p, fragment) in bad {
        let message = GeneratedProfile::new(p).unwrap_err().to_string();
        assert!(message.contains(fragment), "{message}");
    }
    assert_eq!(
        "german_low".parse::<SpectrumKind>().unwrap(),
        SpectrumKind::GermanLow
    );
    assert_eq!(
        " chinese_ballastless".parse::<SpectrumKind>().unwrap(),
        SpectrumKind::ChineseBallastless
    );
    let message = "german".parse::<SpectrumKind>().unwrap_err().to_string();
    assert!(
        message.contains("irregularity.spectrum = \"german\""),
        "{message}"
    );
    assert_eq!(
        "inputs".parse::<IrregularitySourceKind>().unwrap(),
        IrregularitySourceKind::Inputs
    );
    assert!("csv".parse::<IrregularitySourceKind>().is_err());
}

/// Oracle: amplitude_scale multiplies every amplitude, so the RMS scales by it (PSD by its
/// square); same seed, exact up to rounding (1e-12).
#[test]
fn amplitude_scale_scales_rms() {
    let one = GeneratedProfile::new(params(SpectrumKind::GermanLow, 3)).unwrap();
    let half = GeneratedProfile::new(SpectrumProfileParams {
        amplitude_scale: 0.5,
        ..params(SpectrumKind::GermanLow, 3)
    })
    .unwrap();
    for channel in 0..4 {
        let ratio = rms(half.channel_grid(channel)) / rms(one.channel_grid(channel));
        assert!((ratio - 0.5).abs() < 1e-12, "{ratio}");
    }
}

/// Oracle: the bound on linear interpolation. Between grid points, each series term
/// A_k·cos(2π f_k s + φ_k) is interpolated with error ≤ A_k·(2π f_k h)²/8 = A_k·(π f_k h)²/2,
/// so |sample(s) − series(s)| ≤ Σ_k A_k·(π f_k h)²/2 (triangle inequality); the direct series
/// is evaluated at 50 mid-cell points of a 3.3 km German high-interference profile.
#[test]
fn interpolation_error_within_bound() {
    let p = SpectrumProfileParams {
        minimum_length: 2000.0,
        ..params(SpectrumKind::GermanHigh, 13)
    };
    let profile = GeneratedProfile::new(p).unwrap();
    let n = profile
        .component_grid(IrregularityComponent::Vertical)
        .len();
    let (k_min, k_max) = series_index_range(profile.params(), n);
    let df = 1.0 / profile.period();
    let phases = series_phases(SplitMix64::new(13).next_u64(), k_max - k_min + 1);
    let h = p.grid_spacing;
    let amplitude =
        |k: usize| series_amplitude(&p, IrregularityComponent::Vertical, k as f64 * df, df);
    let bound: f64 = (k_min..=k_max)
        .map(|k| amplitude(k) * (PI * k as f64 * df * h).powi(2) / 2.0)
        .sum();
    let scale = rms(profile.component_grid(IrregularityComponent::Vertical));
    let mut worst: f64 = 0.0;
    for i in 0..50 {
        let j = 1 + i * 997;
        let s = (j as f64 + 0.5) * h;
        let direct: f64 = (k_min..=k_max)
            .zip(&phases)
            .map(|(k, phase)| amplitude(k) * (2.0 * PI * k as f64 * df * s + phase).cos())
            .sum();
        let sample = profile.sample(s).unwrap().value;
        // Vertical component = mean of the two rail channels (module doc).
        let vertical = 0.5 * (sample.left_vertical + sample.right_vertical);
        worst = worst.max((vertical - direct).abs());
    }
    println!(
        "interpolation: worst error {:.3e} m = {:.3} % of RMS, bound {:.3e} m",
        worst,
        100.0 * worst / scale,
        bound
    );
    assert!(worst <= bound, "{worst} > {bound}");
}

/// Oracle (round trip): `resources/data/irregularity_example.csv` was written from the generator
/// (chinese_ballastless, seed 1, default band and grid) at 7 significant digits, so at its rows
/// the table equals the regenerated profile within 5e-7 relative + 1e-12 m (printing). Midway
/// between rows (d = 0.1 m apart) the file's chord differs from the series by at most
/// Σ_k Σ_c w_c·A_ck·(π f_k d)²/2 (chord error of each term, w = 1 for v and a, 1/2 for c and g,
/// so a bound for every rail channel), plus the generator's own 0.05 m interpolation (zero
/// there: the midpoints are grid nodes).
#[test]
fn example_file_round_trips() {
    let text = include_str!("../../resources/data/irregularity_example.csv");
    let table = IrregularityTable::from_csv_str(text, "irregularity_example.csv").unwrap();
    assert_eq!(table.range(), (0.0, 300.0));
    let profile = GeneratedProfile::new(params(SpectrumKind::ChineseBallastless, 1)).unwrap();
    let scale = rms(profile.channel_grid(0));
    let mut worst_between: f64 = 0.0;
    for i in 0..3000 {
        let s = i as f64 * 0.1;
        let file = table.sample(s).unwrap().value.to_array();
        let generated = profile.sample(s).unwrap().value.to_array();
        for (a, b) in file.iter().zip(generated) {
            assert!((a - b).abs() <= 5e-7 * b.abs() + 1e-12, "{s}: {a} vs {b}");
        }
        let mid = s + 0.05;
        let file = table.sample(mid).unwrap().value.to_array();
        let generated = profile.sample(mid).unwrap().value.to_array();
        for (a, b) in file.iter().zip(generated) {
            worst_between = worst_between.max((a - b).abs());
        }
    }
    println!(
        "example file: between rows worst {:.3e} m = {:.3} % of RMS",
        worst_between,
        100.0 * worst_between / scale
    );
    let p = *profile.params();
    let n = profile
        .component_grid(IrregularityComponent::Vertical)
        .len();
    let (k_min, k_max) = series_index_range(&p, n);
    let df = 1.0 / profile.period();
    let bound: f64 = (k_min..=k_max)
        .map(|k| {
            let f = k as f64 * df;
            let weighted: f64 = IrregularityComponent::ALL
                .iter()
                .zip([1.0, 1.0, 0.5, 0.5])
                .map(|(&c, w)| w * series_amplitude(&p, c, f, df))
                .sum();
            weighted * (PI * f * 0.1).powi(2) / 2.0
        })
        .sum();
    println!("example file: chord bound {bound:.3e} m");
    assert!(worst_between <= bound + 1e-12, "{worst_between} > {bound}");
}
