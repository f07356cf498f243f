//! Discrete sine transforms between evenly spaced rail supports and simply supported beam modes.
//!
//! Supports sit at x_j = (j + ½)·d, j = 0..N−1, on a window of length L = N·d, and the modes are
//! sin(k·π·x/L). So the values at the supports of a sine series are a DST-III and the modal loads
//! of the support forces are a DST-II (the transpose), both with the kernel
//! S(k, j) = sin(π·k·(2j + 1)/(2N)), k = 1..N.
//!
//! Both are computed in O(N log N) through Makhoul's N-point complex FFT form of the DCT-II/III
//! (J. Makhoul, "A fast cosine transform in one and two dimensions", IEEE Trans. ASSP 28, 1980),
//! using DST-II_k(x) = DCT-II_{N−k}((−1)^j·x_j). Two real transforms share one complex FFT
//! (real and imaginary parts), so the two rails cost one FFT per field. N must be a power of two
//! (radix-2 FFT). Nothing is allocated after [`SineTransform::new`].

use super::simd::Kernel;
use super::TrackError;
use std::f64::consts::PI;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Complex {
    re: f64,
    im: f64,
}

impl Complex {
    fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }
    fn conj(self) -> Self {
        Self::new(self.re, -self.im)
    }
}

/// Paired DST-II / DST-III of a fixed power-of-two length N (no allocation per call).
#[derive(Clone, Debug)]
pub struct SineTransform {
    n: usize,
    /// Twiddles of every radix-2 stage of half-length h ≥ 4, stage after stage: e^{−iπ·m/h},
    /// m = 0..h (contiguous per stage, so the butterfly loops need no strided gather).
    stage_twiddle: Vec<Complex>,
    /// For p = 0..N/2: the bit-reversed indices of p and N−1−p, where the DST-II packing puts
    /// y_{2p} and y_{2p+1}, so its FFT starts from the permuted input without a swap pass.
    pack_index: Vec<[usize; 2]>,
    /// The index pairs (i, j), i < j, that the bit-reversal permutation swaps (the DST-III's
    /// vectorised pre-twiddle loop writes in natural order).
    swaps: Vec<(usize, usize)>,
    /// e^{−iπ·m/(2N)}, m = 0..N (Makhoul's quarter-wave twiddles).
    quarter: Vec<Complex>,
    work: Vec<Complex>,
    /// Compiled version of the butterfly loop (AVX2 where the CPU has it; the same bits).
    kernel: Kernel,
}

impl SineTransform {
    /// Transforms of length `n` (a power of two, at least 2).
    pub fn new(n: usize) -> Result<Self, TrackError> {
        if n < 2 || !n.is_power_of_two() {
            return Err(TrackError::InvalidParameter {
                name: "support_count",
                value: n as f64,
                expected: "a power of two >= 2 (radix-2 sine transform)",
            });
        }
        let mut stage_twiddle = Vec::with_capacity(n);
        let mut half = 4;
        while half < n {
            stage_twiddle.extend((0..half).map(|m| {
                let phase = -PI * m as f64 / half as f64;
                Complex::new(phase.cos(), phase.sin())
            }));
            half *= 2;
        }
        let bits = n.trailing_zeros();
        let bit_reverse: Vec<usize> = (0..n)
            .map(|i| i.reverse_bits() >> (usize::BITS - bits))
            .collect();
        let pack_index = (0..n / 2)
            .map(|p| [bit_reverse[p], bit_reverse[n - 1 - p]])
            .collect();
        let swaps = bit_reverse
            .iter()
            .enumerate()
            .map(|(i, &j)| (i, j))
            .filter(|(i, j)| i < j)
            .collect();
        let quarter = (0..=n)
            .map(|m| {
                let phase = -PI * m as f64 / (2.0 * n as f64);
                Complex::new(phase.cos(), phase.sin())
            })
            .collect();
        Ok(Self {
            n,
            stage_twiddle,
            pack_index,
            swaps,
            quarter,
            work: vec![Complex::default(); n],
            kernel: Kernel::detect(),
        })
    }

    /// Transform length N.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Always false (N ≥ 2).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// In-place radix-2 FFT of `work` (forward: e^{−2πi·km/N}; `inverse`: e^{+2πi·km/N},
    /// unscaled), after the bit-reversal `swaps` (none when `work` is already permuted).
    /// The first two stages (twiddles 1 and ∓i) are written out; the others run over contiguous
    /// per-stage twiddles, with split slices instead of indexed access.
    #[inline(always)]
    fn fft(
        work: &mut [Complex],
        stage_twiddle: &[Complex],
        swaps: &[(usize, usize)],
        inverse: bool,
        kernel: Kernel,
    ) {
        let n = work.len();
        for &(i, j) in swaps {
            work.swap(i, j);
        }
        // Stage half = 1: (a, b) → (a + b, a − b).
        for pair in work.chunks_exact_mut(2) {
            if let [a, b] = pair {
                let (x, y) = (*a, *b);
                *a = x.add(y);
                *b = x.sub(y);
            }
        }
        if n < 4 {
            return;
        }
        // Stage half = 2: twiddles 1 and ∓i (forward −i).
        let sign = if inverse { -1.0 } else { 1.0 };
        for quad in work.chunks_exact_mut(4) {
            if let [a0, a1, b0, b1] = quad {
                let (x0, x1, y0, y1) = (*a0, *a1, *b0, *b1);
                // t1 = ∓i·y1: forward (−i)(re + i·im) = (im, −re).
                let t1 = Complex::new(sign * y1.im, -sign * y1.re);
                *a0 = x0.add(y0);
                *b0 = x0.sub(y0);
                *a1 = x1.add(t1);
                *b1 = x1.sub(t1);
            }
        }
        match kernel {
            Kernel::Portable => later_stages(work, stage_twiddle, sign),
            // SAFETY: `Kernel::Avx2` is only chosen after the CPU reported AVX2.
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => unsafe { later_stages_avx2(work, stage_twiddle, sign) },
        }
    }

    fn check(&self, lens: [usize; 4]) -> Result<(), TrackError> {
        match lens.iter().find(|&&l| l != self.n) {
            Some(&found) => Err(TrackError::DimensionMismatch {
                name: "sine transform vector",
                found,
                expected: self.n,
            }),
            None => Ok(()),
        }
    }

    /// DST-II of two real vectors: `out[k−1] = Σ_j x[j]·sin(π·k·(2j+1)/(2N))`, k = 1..N.
    #[inline(always)]
    pub fn forward_pair(
        &mut self,
        xa: &[f64],
        xb: &[f64],
        out_a: &mut [f64],
        out_b: &mut [f64],
    ) -> Result<(), TrackError> {
        self.check([xa.len(), xb.len(), out_a.len(), out_b.len()])?;
        let n = self.n;
        // y_j = (−1)^j·x_j, Makhoul order: v_p = y_{2p}, v_{N−1−p} = y_{2p+1}, each stored at
        // its bit-reversed index.
        {
            let work = self.work.as_mut_slice();
            let pairs = xa.chunks_exact(2).zip(xb.chunks_exact(2));
            for (&[i_even, i_odd], (a, b)) in self.pack_index.iter().zip(pairs) {
                if let ([ae, ao], [be, bo]) = (a, b) {
                    if let Some(w) = work.get_mut(i_even) {
                        *w = Complex::new(*ae, *be);
                    }
                    if let Some(w) = work.get_mut(i_odd) {
                        *w = Complex::new(-ao, -bo);
                    }
                }
            }
        }
        Self::fft(&mut self.work, &self.stage_twiddle, &[], false, self.kernel);
        // Separate the two real spectra and apply the quarter-wave twiddle: X_m = Re(e^{−iπm/2N}·V_m),
        // stored at DST-II index k = N − m, i.e. out[N − 1 − m].
        let work = &self.work;
        let post = |z: Complex, zm: &Complex, q: &Complex, oa: &mut f64, ob: &mut f64| {
            let zc = zm.conj();
            // V_a = (z + zc)/2, V_b = (z − zc)/(2i); Re(q·V).
            let (sr, si) = (0.5 * (z.re + zc.re), 0.5 * (z.im + zc.im));
            let (dr, di) = (0.5 * (z.re - zc.re), 0.5 * (z.im - zc.im));
            *oa = q.re * sr - q.im * si;
            // V_b = (di, −dr)
            *ob = q.re * di + q.im * dr;
        };
        // conj(V_{(N−m) mod N}): V_0 for m = 0, then V_{N−1}, V_{N−2}, …
        let (out_a_front, out_a_last) = out_a.split_at_mut(n - 1);
        let (out_b_front, out_b_last) = out_b.split_at_mut(n - 1);
        if let (Some(z), Some(q), Some(oa), Some(ob)) = (
            work.first(),
            self.quarter.first(),
            out_a_last.first_mut(),
            out_b_last.first_mut(),
        ) {
            post(*z, z, q, oa, ob);
        }
        let tail = work.get(1..).unwrap_or(&[]);
        let rows = tail
            .iter()
            .zip(tail.iter().rev())
            .zip(self.quarter.get(1..).unwrap_or(&[]))
            .zip(
                out_a_front
                    .iter_mut()
                    .rev()
                    .zip(out_b_front.iter_mut().rev()),
            );
        for (((&z, zm), q), (oa, ob)) in rows {
            post(z, zm, q, oa, ob);
        }
        Ok(())
    }

    /// DST-III of two real coefficient vectors: `out[j] = Σ_{k=1..N} c[k−1]·sin(π·k·(2j+1)/(2N))`.
    #[inline(always)]
    pub fn inverse_pair(
        &mut self,
        ca: &[f64],
        cb: &[f64],
        out_a: &mut [f64],
        out_b: &mut [f64],
    ) -> Result<(), TrackError> {
        self.check([ca.len(), cb.len(), out_a.len(), out_b.len()])?;
        let n = self.n;
        // d_m = c_{N−m} (m = 0..N−1) are DCT-III coefficients; with X̃_0 = 2·d_0, X̃_m = d_m,
        // W_m = e^{+iπm/2N}·(X̃_m − i·X̃_{N−m}) (X̃_N = 0) and u = ½·IFFT_unscaled(W).
        // X̃_m = c[N−1−m] (reversed c), X̃_{N−m} = c[m−1] for m ≥ 1.
        // conj(q)·(x − i·y) = (q.re·x − q.im·y, −q.im·x − q.re·y) with q = e^{−iπm/2N}; then
        // W_a + i·W_b.
        let pre = |q: &Complex, xa: f64, xb: f64, ya: f64, yb: f64| {
            let (qr, qi) = (q.re, -q.im);
            let wa = Complex::new(qr * xa + qi * ya, qi * xa - qr * ya);
            let wb = Complex::new(qr * xb + qi * yb, qi * xb - qr * yb);
            Complex::new(wa.re - wb.im, wa.im + wb.re)
        };
        let (head, rest) = self.work.split_at_mut(1);
        if let (Some(s), Some(q), Some(&xa), Some(&xb)) =
            (head.first_mut(), self.quarter.first(), ca.last(), cb.last())
        {
            *s = pre(q, 2.0 * xa, 2.0 * xb, 0.0, 0.0);
        }
        // m ≥ 1: X̃_m = c[N−1−m], X̃_{N−m} = c[m−1].
        let (ca_front, cb_front) = (
            ca.get(..n - 1).unwrap_or(&[]),
            cb.get(..n - 1).unwrap_or(&[]),
        );
        let rows = rest
            .iter_mut()
            .zip(self.quarter.get(1..).unwrap_or(&[]))
            .zip(ca_front.iter().rev().zip(cb_front.iter().rev()))
            .zip(ca_front.iter().zip(cb_front));
        for (((s, q), (&xa, &xb)), (&ya, &yb)) in rows {
            *s = pre(q, xa, xb, ya, yb);
        }
        Self::fft(
            &mut self.work,
            &self.stage_twiddle,
            &self.swaps,
            true,
            self.kernel,
        );
        let (front, back) = self.work.split_at(n / 2);
        let outs = out_a.chunks_exact_mut(2).zip(out_b.chunks_exact_mut(2));
        for ((even, odd), (a, b)) in front.iter().zip(back.iter().rev()).zip(outs) {
            // out_j = (−1)^j·u_j
            if let ([ae, ao], [be, bo]) = (a, b) {
                *ae = 0.5 * even.re;
                *be = 0.5 * even.im;
                *ao = -0.5 * odd.re;
                *bo = -0.5 * odd.im;
            }
        }
        Ok(())
    }
}

/// The radix-2 stages of half-length h ≥ 4, each over its blocks of 2h, with the butterflies
/// of one block by `butterfly` (the portable or the AVX2 loop).
#[inline(always)]
fn later_stages_with(
    work: &mut [Complex],
    stage_twiddle: &[Complex],
    sign: f64,
    butterfly: impl Fn(&mut [Complex], &mut [Complex], &[Complex], f64),
) {
    let n = work.len();
    let mut half = 4;
    let mut offset = 0;
    while half < n {
        let twiddle = stage_twiddle.get(offset..offset + half).unwrap_or(&[]);
        for block in work.chunks_exact_mut(2 * half) {
            let (lo, hi) = block.split_at_mut(half);
            butterfly(lo, hi, twiddle, sign);
        }
        offset += half;
        half *= 2;
    }
}

/// [`later_stages_with`] the portable butterflies.
fn later_stages(work: &mut [Complex], stage_twiddle: &[Complex], sign: f64) {
    later_stages_with(work, stage_twiddle, sign, butterflies);
}

/// [`later_stages_with`] the AVX2 butterflies (one call per transform, so the butterfly loop is
/// inlined in every block).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn later_stages_avx2(work: &mut [Complex], stage_twiddle: &[Complex], sign: f64) {
    later_stages_with(work, stage_twiddle, sign, |lo, hi, twiddle, sign| {
        butterflies_avx2(lo, hi, twiddle, sign)
    });
}

/// One radix-2 stage on a block: a ← a + w·b, b ← a − w·b with w = (w.re, sign·w.im).
#[inline(always)]
fn butterflies(lo: &mut [Complex], hi: &mut [Complex], twiddle: &[Complex], sign: f64) {
    for ((a, b), w) in lo.iter_mut().zip(hi.iter_mut()).zip(twiddle) {
        let w = Complex::new(w.re, sign * w.im);
        let t = w.mul(*b);
        let x = *a;
        *a = x.add(t);
        *b = x.sub(t);
    }
}

/// [`butterflies`] with AVX2, two butterflies per vector: the same products, differences and
/// sums per component in the same order (w·b as (w.re·b.re − w.im·b.im, w.re·b.im + w.im·b.re)
/// by one addsub, sign·w.im as w.im·sign, w.re·1), so bit-identical. No raw pointer.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2")]
fn butterflies_avx2(lo: &mut [Complex], hi: &mut [Complex], twiddle: &[Complex], sign: f64) {
    use std::arch::x86_64::*;
    let load = |c: &[Complex; 2]| _mm256_set_pd(c[1].im, c[1].re, c[0].im, c[0].re);
    let store = |c: &mut [Complex; 2], v: __m256d| {
        let low = _mm256_castpd256_pd128(v);
        let high = _mm256_extractf128_pd::<1>(v);
        c[0] = Complex::new(_mm_cvtsd_f64(low), _mm_cvtsd_f64(_mm_unpackhi_pd(low, low)));
        c[1] = Complex::new(
            _mm_cvtsd_f64(high),
            _mm_cvtsd_f64(_mm_unpackhi_pd(high, high)),
        );
    };
    let signs = _mm256_set_pd(sign, 1.0, sign, 1.0);
    let pairs = lo.len().min(hi.len()).min(twiddle.len()) / 2;
    let (lo2, lo_rest) = lo.split_at_mut(2 * pairs);
    let (hi2, hi_rest) = hi.split_at_mut(2 * pairs);
    let (tw2, tw_rest) = twiddle.split_at(2 * pairs);
    let rows = lo2
        .chunks_exact_mut(2)
        .zip(hi2.chunks_exact_mut(2))
        .zip(tw2.chunks_exact(2))
        .filter_map(|((a, b), w)| {
            Some((
                <&mut [Complex; 2]>::try_from(a).ok()?,
                <&mut [Complex; 2]>::try_from(b).ok()?,
                <&[Complex; 2]>::try_from(w).ok()?,
            ))
        });
    for (a, b, w) in rows {
        let (av, bv) = (load(a), load(b));
        let wv = _mm256_mul_pd(load(w), signs);
        let w_re = _mm256_movedup_pd(wv);
        let w_im = _mm256_permute_pd::<0b1111>(wv);
        let b_swapped = _mm256_permute_pd::<0b0101>(bv);
        let t = _mm256_addsub_pd(_mm256_mul_pd(w_re, bv), _mm256_mul_pd(w_im, b_swapped));
        store(a, _mm256_add_pd(av, t));
        store(b, _mm256_sub_pd(av, t));
    }
    butterflies(lo_rest, hi_rest, tw_rest, sign);
}

/// Sets the compiled version of the butterfly loop (tests compare them).
#[cfg(test)]
impl SineTransform {
    pub(crate) fn set_kernel(&mut self, kernel: Kernel) {
        self.kernel = kernel;
    }
}

/// Where mode k lands in a length-N DST: sin(πk(2j+1)/2N) = sign·sin(π·index·(2j+1)/2N),
/// index in 1..=N, or `None` when the mode vanishes at every support (k ≡ 0 or 2N mod 4N).
pub fn fold_mode(k: usize, n: usize) -> Option<(usize, f64)> {
    let period = 4 * n;
    let r = k % period;
    let (r, sign) = if r > 2 * n {
        (r - 2 * n, -1.0)
    } else {
        (r, 1.0)
    };
    if r == 0 || r == 2 * n {
        None
    } else if r <= n {
        Some((r, sign))
    } else {
        Some((2 * n - r, sign))
    }
}

/// `target[i] += Σ_k sign_k·src[k−1]` over the modes k = 1..=src.len() that [`fold_mode`] sends to
/// DST index i + 1 (target.len() = N): the fold pattern written as contiguous runs (modes 1..N
/// forward, N+1..2N−1 backward, then the same with sign −1 from 2N+1, period 4N), so the loops
/// vectorise and need no index table.
#[inline(always)]
pub fn fold_add(target: &mut [f64], src: &[f64]) {
    let n = target.len();
    if n == 0 {
        return;
    }
    for (c, chunk) in src.chunks(n).enumerate() {
        let sign = if (c / 2) % 2 == 0 { 1.0 } else { -1.0 };
        if c % 2 == 0 {
            for (t, s) in target.iter_mut().zip(chunk) {
                *t += sign * s;
            }
        } else if let Some(head) = target.get_mut(..n - 1) {
            // Mode c·N + t + 1 (t = 0..N−2) lands on index N−2−t; t = N−1 (k = 2N, 4N) vanishes.
            for (t, s) in head.iter_mut().rev().zip(chunk) {
                *t += sign * s;
            }
        }
    }
}

/// The transpose of [`fold_add`] with a weight per mode: `dst[k−1] += scale·weight[k−1]·sign_k·
/// src[index_k]` for k = 1..=dst.len() (modes that vanish at the supports get nothing).
#[inline(always)]
pub fn unfold_add(dst: &mut [f64], src: &[f64], weight: &[f64], scale: f64) {
    let n = src.len();
    if n == 0 {
        return;
    }
    for (c, (chunk, w)) in dst.chunks_mut(n).zip(weight.chunks(n)).enumerate() {
        let sign = if (c / 2) % 2 == 0 { scale } else { -scale };
        if c % 2 == 0 {
            for ((d, w), s) in chunk.iter_mut().zip(w).zip(src) {
                *d += sign * w * s;
            }
        } else if let Some(head) = src.get(..n - 1) {
            for ((d, w), s) in chunk.iter_mut().zip(w).zip(head.iter().rev()) {
                *d += sign * w * s;
            }
        }
    }
}
