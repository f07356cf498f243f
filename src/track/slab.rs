//! Vertical plate modes of one free slab by the Rayleigh–Ritz method (Warburton 1954; Leissa,
//! "Vibration of Plates", NASA SP-160, 1969, §4.4): trial functions X_m(ξ)·Y_n(η), products of
//! free–free beam functions (rigid translation, rigid rotation, then the bending modes with
//! cos λ·cosh λ = 1) along the slab (ξ = x/l) and across it (η = y/b).
//!
//! The trial functions are orthonormal in each direction, so the mass matrix is ρh·l·b·I and a
//! uniform CA-mortar foundation adds k·l·b·I: both stay diagonal in any orthonormal basis. The
//! Kirchhoff plate stiffness (with Poisson and twisting terms) is assembled by Gauss quadrature
//! and diagonalised once (Jacobi), and the eigenvectors below the cut-off become the slab's modal
//! coordinates: diagonal mass, diagonal stiffness, as the explicit integrator wants.

use super::TrackError;

/// Gauss–Legendre 5-point nodes and weights on [−1, 1].
const GAUSS_NODES: [f64; 5] = [
    -0.906_179_845_938_664,
    -0.538_469_310_105_683,
    0.0,
    0.538_469_310_105_683,
    0.906_179_845_938_664,
];
const GAUSS_WEIGHTS: [f64; 5] = [
    0.236_926_885_056_189,
    0.478_628_670_499_366,
    0.568_888_888_888_889,
    0.478_628_670_499_366,
    0.236_926_885_056_189,
];

/// λ_r, the r-th root (r ≥ 1) of cos λ·cosh λ = 1 (free–free beam), by bisection.
pub fn free_free_root(r: usize) -> f64 {
    let centre = (r as f64 + 0.5) * std::f64::consts::PI;
    let g = |l: f64| l.cos() - 1.0 / l.cosh();
    let (mut lo, mut hi) = (centre - 0.3, centre + 0.3);
    let mut g_lo = g(lo);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        let g_mid = g(mid);
        if (g_mid > 0.0) == (g_lo > 0.0) {
            lo = mid;
            g_lo = g_mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Free–free beam trial function of index `m` on ξ ∈ [0, 1]: value, first and second ξ-derivative.
/// m = 0: 1; m = 1: √3·(2ξ − 1); m ≥ 2: the bending mode of λ_{m−1}, written with decaying
/// exponentials only (no cosh − sinh cancellation), each normalised to ∫₀¹ X² dξ = 1.
#[derive(Clone, Copy, Debug)]
pub struct BeamFunction {
    lambda: f64,
    sigma: f64,
    g: f64,
    index: usize,
}

impl BeamFunction {
    /// The `index`-th trial function.
    pub fn new(index: usize) -> Self {
        if index < 2 {
            return Self {
                lambda: 0.0,
                sigma: 0.0,
                g: 0.0,
                index,
            };
        }
        let l = free_free_root(index - 1);
        let e = (-l).exp();
        let denominator = 1.0 - e * e - 2.0 * e * l.sin();
        let sigma = (1.0 + e * e - 2.0 * e * l.cos()) / denominator;
        let g = 2.0 * (l.cos() - l.sin() - e) / denominator;
        Self {
            lambda: l,
            sigma,
            g,
            index,
        }
    }

    /// λ of the bending mode (0 for the rigid ones).
    pub fn lambda(&self) -> f64 {
        self.lambda
    }

    /// (X, dX/dξ, d²X/dξ²) at ξ.
    pub fn eval(&self, xi: f64) -> (f64, f64, f64) {
        match self.index {
            0 => (1.0, 0.0, 0.0),
            1 => (3f64.sqrt() * (2.0 * xi - 1.0), 2.0 * 3f64.sqrt(), 0.0),
            _ => {
                let l = self.lambda;
                let (s, c) = (l * xi).sin_cos();
                let rise = 0.5 * self.g * (-l * (1.0 - xi)).exp();
                let fall = 0.5 * (1.0 + self.sigma) * (-l * xi).exp();
                (
                    c - self.sigma * s + rise + fall,
                    l * (-s - self.sigma * c + rise - fall),
                    l * l * (-c + self.sigma * s + rise + fall),
                )
            }
        }
    }
}

/// The 1-D integral matrices of a family of trial functions over [0, 1] (row-major n×n).
struct BeamIntegrals {
    n: usize,
    e0: Vec<f64>,
    e1: Vec<f64>,
    e2: Vec<f64>,
    /// ∫ X_m·X_p'' dξ
    e02: Vec<f64>,
}

fn beam_integrals(functions: &[BeamFunction]) -> BeamIntegrals {
    let n = functions.len();
    let max_lambda = functions.iter().map(|f| f.lambda()).fold(10.0, f64::max);
    let panels = (8.0 * max_lambda).ceil() as usize;
    let mut r = BeamIntegrals {
        n,
        e0: vec![0.0; n * n],
        e1: vec![0.0; n * n],
        e2: vec![0.0; n * n],
        e02: vec![0.0; n * n],
    };
    let mut values = vec![(0.0, 0.0, 0.0); n];
    let h = 1.0 / panels as f64;
    for panel in 0..panels {
        for (node, weight) in GAUSS_NODES.iter().zip(GAUSS_WEIGHTS) {
            let xi = (panel as f64 + 0.5 + 0.5 * node) * h;
            let w = 0.5 * h * weight;
            for (v, f) in values.iter_mut().zip(functions) {
                *v = f.eval(xi);
            }
            for (m, vm) in values.iter().enumerate() {
                for (p, vp) in values.iter().enumerate() {
                    let i = m * n + p;
                    if let (Some(a), Some(b), Some(c), Some(d)) = (
                        r.e0.get_mut(i),
                        r.e1.get_mut(i),
                        r.e2.get_mut(i),
                        r.e02.get_mut(i),
                    ) {
                        *a += w * vm.0 * vp.0;
                        *b += w * vm.1 * vp.1;
                        *c += w * vm.2 * vp.2;
                        *d += w * vm.0 * vp.2;
                    }
                }
            }
        }
    }
    r
}

/// Plate modes of one slab: eigenvalues and the modal values at the rail seats.
#[derive(Clone, Debug)]
pub struct SlabModes {
    /// ω_i² of each kept free-plate mode (without foundation) [rad²/s²].
    pub plate_omega_squared: Vec<f64>,
    /// Mode shape value at each seat, row-major [seat][mode], seats ordered rail-major
    /// (left rail seats 0..n_seat, then right rail) [-] (modes normalised to ∫φ² dA = l·b).
    pub seat_values: Vec<f64>,
    /// Number of kept modes.
    pub count: usize,
    /// Ritz coefficients of each kept mode, row-major [mode][basis] (for evaluation anywhere).
    coefficients: Vec<f64>,
    along: Vec<BeamFunction>,
    across: Vec<BeamFunction>,
}

/// Inputs of [`SlabModes::new`], all SI.
#[derive(Clone, Copy, Debug)]
pub struct PlateSpec {
    /// l [m].
    pub length: f64,
    /// b [m].
    pub width: f64,
    /// D, bending stiffness [N·m].
    pub bending_stiffness: f64,
    /// ν [-].
    pub poisson_ratio: f64,
    /// ρh, mass per area [kg/m²].
    pub mass_per_area: f64,
    /// Foundation modulus per area [N/m³] (only for the cut-off test).
    pub foundation_modulus: f64,
    /// Cut-off [Hz] on the frequency on the foundation.
    pub cutoff_hz: f64,
}

/// Most trial functions in each direction of a slab [-] (the family stops there even if the
/// cut-off would take more).
pub const MAX_TRIAL_FUNCTIONS: usize = 40;

impl SlabModes {
    /// Ritz plate modes with frequency on the foundation ≤ cut-off, with their values at the
    /// seats `seat_x` [m from the slab's rear end] on the rails at `rail_y` [m from the centre line].
    pub fn new(spec: &PlateSpec, seat_x: &[f64], rail_y: &[f64]) -> Result<Self, TrackError> {
        let omega_cut = 2.0 * std::f64::consts::PI * spec.cutoff_hz;
        let foundation = spec.foundation_modulus / spec.mass_per_area;
        let wave_speed = (spec.bending_stiffness / spec.mass_per_area).sqrt();
        // Trial functions of each direction whose beam frequency on the foundation is ≤ 2 × cut-off
        // (Ritz convergence margin), at least the two rigid ones.
        let family = |span: f64| -> Vec<BeamFunction> {
            let mut f = vec![BeamFunction::new(0), BeamFunction::new(1)];
            for index in 2..MAX_TRIAL_FUNCTIONS {
                let b = BeamFunction::new(index);
                let omega2 = (b.lambda() / span).powi(4) * wave_speed * wave_speed + foundation;
                if omega2.sqrt() > 2.0 * omega_cut {
                    break;
                }
                f.push(b);
            }
            f
        };
        let along = family(spec.length);
        let across = family(spec.width);
        let ix = beam_integrals(&along);
        let iy = beam_integrals(&across);
        let (nx, ny) = (ix.n, iy.n);
        let n = nx * ny;
        let (l, b, d, nu) = (
            spec.length,
            spec.width,
            spec.bending_stiffness,
            spec.poisson_ratio,
        );
        // K/(ρh·l·b) (so the eigenvalues are ω²); basis index (m, n) → m·ny + n.
        let scale = d / spec.mass_per_area;
        let mut k = vec![0.0; n * n];
        let at = |v: &Vec<f64>, size: usize, i: usize, j: usize| -> f64 {
            v.get(i * size + j).copied().unwrap_or(0.0)
        };
        for m in 0..nx {
            for nn in 0..ny {
                for p in 0..nx {
                    for q in 0..ny {
                        let xx = at(&ix.e2, nx, m, p) * at(&iy.e0, ny, nn, q) / l.powi(4)
                            + at(&ix.e0, nx, m, p) * at(&iy.e2, ny, nn, q) / b.powi(4)
                            + nu * (at(&ix.e02, nx, p, m) * at(&iy.e02, ny, nn, q)
                                + at(&ix.e02, nx, m, p) * at(&iy.e02, ny, q, nn))
                                / (l * l * b * b)
                            + 2.0 * (1.0 - nu) * at(&ix.e1, nx, m, p) * at(&iy.e1, ny, nn, q)
                                / (l * l * b * b);
                        if let Some(e) = k.get_mut((m * ny + nn) * n + p * ny + q) {
                            *e = scale * xx;
                        }
                    }
                }
            }
        }
        let (values, vectors) = jacobi_eigen(&mut k, n);
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&i, &j| {
            let vi = values.get(i).copied().unwrap_or(0.0);
            let vj = values.get(j).copied().unwrap_or(0.0);
            vi.total_cmp(&vj)
        });
        let kept: Vec<usize> = order
            .into_iter()
            .filter(|&i| {
                values.get(i).copied().unwrap_or(f64::INFINITY).max(0.0) + foundation
                    <= omega_cut * omega_cut
            })
            .collect();
        let count = kept.len();
        let plate_omega_squared = kept
            .iter()
            .map(|&i| values.get(i).copied().unwrap_or(0.0).max(0.0))
            .collect();
        // Column i of `vectors` is eigenvector i.
        let mut coefficients = vec![0.0; count * n];
        for (mode, &i) in kept.iter().enumerate() {
            for basis in 0..n {
                if let Some(c) = coefficients.get_mut(mode * n + basis) {
                    *c = vectors.get(basis * n + i).copied().unwrap_or(0.0);
                }
            }
        }
        let mut modes = Self {
            plate_omega_squared,
            seat_values: Vec::new(),
            count,
            coefficients,
            along,
            across,
        };
        let mut seat_values = Vec::with_capacity(rail_y.len() * seat_x.len() * count);
        for &y in rail_y {
            for &x in seat_x {
                for mode in 0..count {
                    seat_values.push(modes.shape(mode, x / l, 0.5 + y / b));
                }
            }
        }
        modes.seat_values = seat_values;
        Ok(modes)
    }

    /// Value of kept mode `mode` at (ξ, η) = (x/l, ½ + y/b) [-].
    pub fn shape(&self, mode: usize, xi: f64, eta: f64) -> f64 {
        let ny = self.across.len();
        let n = self.along.len() * ny;
        let mut sum = 0.0;
        for (m, fx) in self.along.iter().enumerate() {
            let vx = fx.eval(xi).0;
            for (nn, fy) in self.across.iter().enumerate() {
                let c = self
                    .coefficients
                    .get(mode * n + m * ny + nn)
                    .copied()
                    .unwrap_or(0.0);
                sum += c * vx * fy.eval(eta).0;
            }
        }
        sum
    }

    /// Σ_i `coordinates[i]`·shape(i, ξ, η): the field of the kept modes at one point, with each
    /// trial function evaluated once (not once per mode as [`Self::shape`] would) and the sums
    /// in the same order, so the result is bit-identical to summing [`Self::shape`].
    /// Allocation-free (the families hold at most [`MAX_TRIAL_FUNCTIONS`] functions).
    pub fn field_at(&self, coordinates: &[f64], xi: f64, eta: f64) -> f64 {
        let mut vx = [0.0; MAX_TRIAL_FUNCTIONS];
        let mut vy = [0.0; MAX_TRIAL_FUNCTIONS];
        for (v, f) in vx.iter_mut().zip(&self.along) {
            *v = f.eval(xi).0;
        }
        for (v, f) in vy.iter_mut().zip(&self.across) {
            *v = f.eval(eta).0;
        }
        let (nx, ny) = (self.along.len(), self.across.len());
        let n = nx * ny;
        let mut field = 0.0;
        for (mode, q) in coordinates.iter().enumerate() {
            let Some(c) = self.coefficients.get(mode * n..(mode + 1) * n) else {
                break;
            };
            let mut sum = 0.0;
            for (row, x) in c.chunks_exact(ny.max(1)).zip(&vx[..nx]) {
                for (cm, y) in row.iter().zip(&vy[..ny]) {
                    sum += cm * x * y;
                }
            }
            field += q * sum;
        }
        field
    }

    /// Number of trial functions along and across the slab.
    pub fn basis_size(&self) -> (usize, usize) {
        (self.along.len(), self.across.len())
    }
}

/// Cyclic Jacobi eigen-decomposition of the symmetric n×n row-major `a` (destroyed): eigenvalues
/// and the eigenvectors as the columns of a row-major matrix.
pub fn jacobi_eigen(a: &mut [f64], n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut v = vec![0.0; n * n];
    for i in 0..n {
        if let Some(e) = v.get_mut(i * n + i) {
            *e = 1.0;
        }
    }
    let get = |m: &[f64], i: usize, j: usize| m.get(i * n + j).copied().unwrap_or(0.0);
    for _sweep in 0..60 {
        let mut off = 0.0;
        let mut diag = 0.0;
        for i in 0..n {
            for j in 0..n {
                let x = get(a, i, j);
                if i == j {
                    diag += x * x;
                } else {
                    off += x * x;
                }
            }
        }
        if off <= 1e-30 * diag.max(f64::MIN_POSITIVE) {
            break;
        }
        for p in 0..n {
            for q in (p + 1)..n {
                let apq = get(a, p, q);
                if apq.abs() < 1e-300 {
                    continue;
                }
                let (app, aqq) = (get(a, p, p), get(a, q, q));
                let theta = (aqq - app) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (akp, akq) = (get(a, k, p), get(a, k, q));
                    if let Some(e) = a.get_mut(k * n + p) {
                        *e = c * akp - s * akq;
                    }
                    if let Some(e) = a.get_mut(k * n + q) {
                        *e = s * akp + c * akq;
                    }
                }
                for k in 0..n {
                    let (apk, aqk) = (get(a, p, k), get(a, q, k));
                    if let Some(e) = a.get_mut(p * n + k) {
                        *e = c * apk - s * aqk;
                    }
                    if let Some(e) = a.get_mut(q * n + k) {
                        *e = s * apk + c * aqk;
                    }
                }
                for k in 0..n {
                    let (vkp, vkq) = (get(&v, k, p), get(&v, k, q));
                    if let Some(e) = v.get_mut(k * n + p) {
                        *e = c * vkp - s * vkq;
                    }
                    if let Some(e) = v.get_mut(k * n + q) {
                        *e = s * vkp + c * vkq;
                    }
                }
            }
        }
    }
    let values = (0..n).map(|i| get(a, i, i)).collect();
    (values, v)
}
