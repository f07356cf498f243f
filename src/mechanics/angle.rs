//! Sine and cosine of a rotation angle for the per-substep hot path (cage angles of the
//! bearings, the mesh phase): [`sin_cos`], about three times cheaper than `f64::sin_cos` of glibc
//! and within about one ulp of it.
//!
//! Method (the classical one of Cody & Waite and of fdlibm, written for this project):
//! n = round(x·2/π), the remainder r = x − n·π/2 with π/2 split into four pieces P₁ … P₄ of
//! which the first three have 27 significant bits, so n·P₁, n·P₂, n·P₃ are exact for
//! |n| < 2²⁶ and x − n·P₁ is exact (Sterbenz); the two following subtractions keep their
//! rounding errors (TwoSum), so r = r_hi + r_lo carries about 140 bits of π/2. Then minimax
//! polynomials of sin and cos on [−π/4, π/4] with the tail r_lo (the coefficients of fdlibm's
//! `__kernel_sin` / `__kernel_cos`, error < 1 ulp) and the quadrant n mod 4. Angles beyond
//! [`FAST_RANGE`] (|x| > 1e8 rad, and NaN/∞) take `f64::sin_cos`.

/// |x| [rad] up to which the reduction above is used: n ≤ 1e8·2/π < 2²⁶.
pub const FAST_RANGE: f64 = 1.0e8;

/// 1.5·2⁵²: adding it to |y| < 2⁵¹ rounds y to an integer held in the low mantissa bits.
const ROUNDING_MAGIC: f64 = 6_755_399_441_055_744.0;
/// π/2 = P₁ + P₂ + P₃ + P₄ (+ 2e-43): P₁ … P₃ with 27 significant bits, P₄ rounded to f64
/// (computed for this project with 400-bit arithmetic, mpmath).
const PIO2_1: f64 = 1.570_796_325_802_803;
const PIO2_2: f64 = 9.920_935_739_593_517e-10;
const PIO2_3: f64 = 5.721_188_709_663_575e-18;
const PIO2_4: f64 = 1.644_625_693_632_425_8e-26;

/// sin on [−π/4, π/4]: x + x³·(S₁ + x²·(S₂ + …)) (fdlibm `__kernel_sin`, |error| < 2^−58;
/// evaluated here by Estrin's scheme).
const S1: f64 = -1.666_666_666_666_663_2e-1;
const S2: f64 = 8.333_333_333_322_49e-3;
const S3: f64 = -1.984_126_982_985_795e-4;
const S4: f64 = 2.755_731_370_707_007e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_55e-10;
/// cos on [−π/4, π/4]: 1 − x²/2 + x⁴·(C₁ + x²·(C₂ + …)) (fdlibm `__kernel_cos`; Estrin's
/// scheme here).
const C1: f64 = 4.166_666_666_666_66e-2;
const C2: f64 = -1.388_888_888_887_411e-3;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// a − b = difference + error exactly (Knuth's TwoSum on a + (−b)).
#[inline(always)]
fn two_difference(a: f64, b: f64) -> (f64, f64) {
    let difference = a - b;
    let b_virtual = a - difference;
    let a_virtual = difference + b_virtual;
    (difference, (a - a_virtual) + (b_virtual - b))
}

/// sin(hi + lo) for |hi + lo| ≤ π/4, |lo| ≤ ulp(hi).
#[inline(always)]
fn kernel_sin(hi: f64, lo: f64) -> f64 {
    let z = hi * hi;
    let v = z * hi;
    // Estrin's scheme (a shorter dependency chain than Horner's).
    let z2 = z * z;
    let r = (S2 + z * S3) + z2 * ((S4 + z * S5) + z2 * S6);
    hi - ((z * (0.5 * lo - v * r) - lo) - v * S1)
}

/// cos(hi + lo) for |hi + lo| ≤ π/4, |lo| ≤ ulp(hi).
#[inline(always)]
fn kernel_cos(hi: f64, lo: f64) -> f64 {
    let z = hi * hi;
    let z2 = z * z;
    let r = z * ((C1 + z * C2) + z2 * ((C3 + z * C4) + z2 * (C5 + z * C6)));
    let half = 0.5 * z;
    let w = 1.0 - half;
    w + (((1.0 - w) - half) + (z * r - hi * lo))
}

/// (sin x, cos x) for an angle x [rad]; see the module docs. Deterministic (no CPU-dependent
/// path), so FMU runs and restored states repeat bit for bit.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    // False for NaN too, which then takes the std path.
    let in_fast_range = x.abs() <= FAST_RANGE;
    if !in_fast_range {
        return std_sin_cos(x);
    }
    sin_cos_fast(x)
}

/// `f64::sin_cos` out of line: the rare path stays behind its branch (LLVM may otherwise
/// hoist the libm call, which it treats as free of side effects, and run it on every call).
#[cold]
#[inline(never)]
fn std_sin_cos(x: f64) -> (f64, f64) {
    x.sin_cos()
}

/// Angles per call of [`sin_cos_lanes`]: four f64 fill one AVX2 register.
pub const ANGLE_LANES: usize = 4;

/// [`sin_cos`] of four angles at once [rad]: ([sin xᵢ], [cos xᵢ]), lane i bit-identical to
/// `sin_cos(x[i])` (the same IEEE-754 operations in the same order, lane by lane; Rust neither
/// fuses a·b + c nor reassociates). The reduction and kernels run on all four lanes branch-free;
/// a lane outside the fast range (|x| > [`FAST_RANGE`], NaN, ∞) is then redone with
/// `f64::sin_cos`, as the scalar function does. Always inlined and without a run-time feature
/// test of its own: a caller compiled for AVX2 (the drive unit's evaluation, which chose that
/// build once) gets the lane code in AVX2, any other caller in the baseline build, with the
/// same numbers (tested on both). The drive unit's four cage angles take one call instead of
/// four.
#[inline(always)]
pub fn sin_cos_lanes(x: [f64; ANGLE_LANES]) -> ([f64; ANGLE_LANES], [f64; ANGLE_LANES]) {
    let (sin, cos) = sin_cos_lanes_fast(&x);
    redo_outside_fast_range(&x, sin, cos)
}

/// Replaces the lanes outside the fast range (|x| > [`FAST_RANGE`], NaN, ∞) by `f64::sin_cos`.
#[inline(always)]
fn redo_outside_fast_range(
    x: &[f64; ANGLE_LANES],
    mut sin: [f64; ANGLE_LANES],
    mut cos: [f64; ANGLE_LANES],
) -> ([f64; ANGLE_LANES], [f64; ANGLE_LANES]) {
    for ((xi, s), c) in x.iter().zip(&mut sin).zip(&mut cos) {
        // NaN is outside too.
        if xi.abs() > FAST_RANGE || xi.is_nan() {
            (*s, *c) = std_sin_cos(*xi);
        }
    }
    (sin, cos)
}

/// The fast-range path of [`sin_cos`] on every lane (lanes outside the range give garbage, which
/// the caller replaces); written lane-wise so that it vectorizes.
#[inline(always)]
fn sin_cos_lanes_fast(x: &[f64; ANGLE_LANES]) -> ([f64; ANGLE_LANES], [f64; ANGLE_LANES]) {
    let mut sin = [0.0; ANGLE_LANES];
    let mut cos = [0.0; ANGLE_LANES];
    for i in 0..ANGLE_LANES {
        (sin[i], cos[i]) = sin_cos_fast(x[i]);
    }
    (sin, cos)
}

/// (sin x, cos x) for |x| ≤ [`FAST_RANGE`] (module docs), branch-free.
#[inline(always)]
fn sin_cos_fast(x: f64) -> (f64, f64) {
    let rounded = x * std::f64::consts::FRAC_2_PI + ROUNDING_MAGIC;
    let n = rounded - ROUNDING_MAGIC;
    // Exact: n·P₁ has ≤ 53 bits and x is within a factor 2 of it (or n = 0).
    let a = x - n * PIO2_1;
    let (r1, e1) = two_difference(a, n * PIO2_2);
    let (r2, e2) = two_difference(r1, n * PIO2_3);
    let tail = (e1 + e2) - n * PIO2_4;
    let hi = r2 + tail;
    let lo = (r2 - hi) + tail;
    let (s, c) = (kernel_sin(hi, lo), kernel_cos(hi, lo));
    // Quadrant n mod 4 from the low bits of `rounded` (two's complement, so it holds for n < 0).
    let quadrant = rounded.to_bits() & 3;
    let (sin, cos) = if quadrant & 1 == 0 { (s, c) } else { (c, s) };
    let sin_sign = (quadrant & 2) << 62;
    let cos_sign = ((quadrant + 1) & 2) << 62;
    (
        f64::from_bits(sin.to_bits() ^ sin_sign),
        f64::from_bits(cos.to_bits() ^ cos_sign),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Oracle: glibc's `f64::sin_cos` (< 1 ulp), a second implementation. 10⁶ angles
    /// log-uniform in [1e-8, 1e8] rad of both signs, 10⁵ uniform in [−2π, 2π] and the first
    /// 10⁵ multiples of π/4 (the quadrant boundaries, where the reduced argument is smallest).
    /// Tolerance: |Δ| ≤ 2.3e-16·max(|value|, 2⁻²⁰) per component, i.e. about one ulp of the
    /// value (the kernels' < 1 ulp and glibc's < 1 ulp may round to neighbours), except near a
    /// zero of the function, where what matters to a rotation is the absolute error:
    /// ≤ 2.3e-16·2⁻²⁰ ≈ 2e-22. Measured worst printed. Outside the fast range, NaN and ∞: the
    /// std result exactly.
    #[test]
    fn matches_std_sin_cos() {
        let mut uniform = crate::test_rng::uniform(0x5DEE_CE66_D1CE_4E5B);
        let mut worst: f64 = 0.0;
        let mut check = |x: f64| {
            let (s, c) = sin_cos(x);
            let (s_ref, c_ref) = x.sin_cos();
            for (got, want) in [(s, s_ref), (c, c_ref)] {
                let scale = want.abs().max(2f64.powi(-20));
                let error = (got - want).abs() / scale;
                worst = worst.max(error);
                assert!(error <= 2.3e-16, "x = {x:e}: {got:e} vs {want:e}");
            }
        };
        for _ in 0..1_000_000 {
            let x = 10f64.powf(-8.0 + 16.0 * uniform());
            check(if uniform() < 0.5 { -x } else { x });
        }
        for _ in 0..100_000 {
            check(std::f64::consts::TAU * (2.0 * uniform() - 1.0));
        }
        for k in 0..100_000 {
            check(k as f64 * std::f64::consts::FRAC_PI_4);
        }
        check(0.0);
        check(FAST_RANGE);
        check(-FAST_RANGE);
        println!("sin_cos worst error vs std (units of the value, floor 2^-20): {worst:e}");
        for x in [1.000_000_1e8, -3e9, 1e300, f64::MAX] {
            assert_eq!(sin_cos(x), x.sin_cos(), "{x:e}");
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan(), "{x}");
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    /// [`sin_cos_lanes`] compiled with AVX2 (no FMA is enabled or written), as in the drive
    /// unit's AVX2 evaluation.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn sin_cos_lanes_avx2(x: [f64; ANGLE_LANES]) -> ([f64; ANGLE_LANES], [f64; ANGLE_LANES]) {
        sin_cos_lanes(x)
    }

    /// Oracle: the scalar [`sin_cos`] (tested against glibc above). Every lane of
    /// [`sin_cos_lanes`], in the baseline build and (on a CPU with AVX2) compiled for AVX2, is
    /// bit-identical to it: cage-angle-like and log-uniform angles of both signs, quadrant
    /// boundaries, and lanes outside the fast range (1e9, ∞, NaN) mixed with fast ones.
    #[test]
    fn four_lanes_are_bit_identical_to_the_scalar_function() {
        let mut uniform = crate::test_rng::uniform(0x9E37_79B9_7F4A_7C15);
        let specials = [
            1.0e9,
            f64::INFINITY,
            f64::NAN,
            -FAST_RANGE,
            FAST_RANGE,
            0.0,
            -0.0,
        ];
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        for k in 0..200_000 {
            let mut x = [0.0; ANGLE_LANES];
            for (i, xi) in x.iter_mut().enumerate() {
                let magnitude = match (k + i) % 3 {
                    0 => 10f64.powf(-8.0 + 16.0 * uniform()),
                    1 => 1e4 * uniform(),
                    _ => (k / 3) as f64 * std::f64::consts::FRAC_PI_4,
                };
                *xi = if uniform() < 0.5 {
                    -magnitude
                } else {
                    magnitude
                };
            }
            if k % 97 == 0 {
                x[k % ANGLE_LANES] = specials[(k / 97) % specials.len()];
            }
            let (sin, cos) = sin_cos_lanes(x);
            #[cfg(target_arch = "x86_64")]
            let (avx2_sin, avx2_cos) = if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU reported AVX2; the body is safe code.
                unsafe { sin_cos_lanes_avx2(x) }
            } else {
                (sin, cos)
            };
            #[cfg(not(target_arch = "x86_64"))]
            let (avx2_sin, avx2_cos) = (sin, cos);
            let (fast_sin, fast_cos) = sin_cos_lanes_fast(&x);
            for i in 0..ANGLE_LANES {
                let (s, c) = sin_cos(x[i]);
                assert!(same(sin[i], s) && same(cos[i], c), "x = {:e}", x[i]);
                assert!(
                    same(avx2_sin[i], s) && same(avx2_cos[i], c),
                    "x = {:e}",
                    x[i]
                );
                if x[i].abs() <= FAST_RANGE {
                    assert!(
                        same(fast_sin[i], s) && same(fast_cos[i], c),
                        "x = {:e}",
                        x[i]
                    );
                }
            }
        }
    }

    /// Oracle: sin² + cos² = 1 (Pythagoras), which a rotation needs to stay a rotation: within
    /// 4.5e-16 (two ulp: each square rounds, and each function is within about one ulp) over
    /// cage-angle-like arguments 0 … 1e6 rad.
    #[test]
    fn stays_on_the_unit_circle() {
        for k in 0..200_000 {
            let x = k as f64 * 5.000_000_3;
            let (s, c) = sin_cos(x);
            assert!((s * s + c * c - 1.0).abs() <= 4.5e-16, "{x}");
        }
    }
}
