//! The bearing force element: precomputed constants and the allocation-free evaluation.

#[cfg(target_arch = "x86_64")]
use super::avx2;
#[cfg(target_arch = "x86_64")]
use super::avx512;
use super::geometry::{BearingGeometry, BearingKind};
use super::stiffness::{
    ball_contact_stiffness, ball_power_law, effective_modulus, ninth_root_lane,
    roller_contact_stiffness, roller_power_law, series_contact_stiffness, BALL_EXPONENT,
    NINTH_ROOT_LANE_MAX, NINTH_ROOT_LANE_MIN, ROLLER_EXPONENT,
};
use super::BearingError;
use crate::mechanics::Real;
use std::f64::consts::TAU;

/// Displacement of the inner ring (shaft) relative to the outer ring (housing) [m], railway
/// axes (X forward, Y lateral, Z down). Equal to −Δ of MODEL.md §2.2.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RingDeflection {
    /// d_x = X_shaft − X_housing at the bearing [m].
    pub dx: f64,
    /// d_y = Y_shaft − Y_housing, axial [m].
    pub dy: f64,
    /// d_z = Z_shaft − Z_housing at the bearing [m].
    pub dz: f64,
}

/// Resultant of the element forces; all forces act on the inner ring (the outer ring gets
/// the opposite).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BearingLoad {
    /// [F_x, F_y, F_z] on the inner ring [N] (seed Eqs 16–18, sign per the module docs).
    pub force: [f64; 3],
    /// [M_x, M_y, M_z] on the inner ring about the bearing centre [N·m], from the axial
    /// components of the element forces acting at the pitch radius (M_y = 0).
    pub moment: [f64; 3],
    /// F_y on the inner ring [N] (signed).
    pub axial_force: f64,
    /// max_j Q_j over all contacts [N].
    pub max_element_force: f64,
    /// Number of rolling elements with at least one loaded contact.
    pub loaded_elements: usize,
}

impl BearingLoad {
    /// √(F_x² + F_z²), the radial force [N]: formed when asked for (for outputs), not in
    /// every evaluation, where nothing needs it.
    #[inline]
    pub fn radial_force(&self) -> f64 {
        radial_magnitude(self.force[0], self.force[2])
    }

    fn not_a_number() -> Self {
        BearingLoad {
            force: [f64::NAN; 3],
            moment: [f64::NAN; 3],
            axial_force: f64::NAN,
            max_element_force: f64::NAN,
            loaded_elements: 0,
        }
    }
}

/// State of one rolling-element contact (diagnostic output of
/// [`RollingBearing::element_loads`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ElementContact {
    /// θ_j, azimuth of the element [rad] (from +X towards +Z).
    pub azimuth: f64,
    /// δ_j, overlap [m] (negative = gap).
    pub overlap: f64,
    /// Q_j ≥ 0, contact force [N].
    pub force: f64,
    /// n_j = ∂δ_j/∂d, unit contact normal; the force on the inner ring is −Q_j·n_j.
    pub normal: [f64; 3],
}

/// Sine and cosine of a cage angle θ_c [rad], computed once and shared by every bearing whose
/// cage angle is the same number (e.g. two bearings of equal γ and θ_0 on the same rings).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CageRotation {
    /// θ_c [rad].
    pub angle: f64,
    /// sin θ_c [-].
    pub sin: f64,
    /// cos θ_c [-].
    pub cos: f64,
}

impl CageRotation {
    /// The rotation by θ_c [rad] (one [`crate::mechanics::sin_cos`], within about one ulp of
    /// `f64::sin_cos` and about three times cheaper).
    #[inline]
    pub fn new(angle: f64) -> Self {
        let (sin, cos) = crate::mechanics::sin_cos(angle);
        CageRotation { angle, sin, cos }
    }
}

/// Lanes per chunk of the element loop: four f64 fill one AVX2 register.
pub(super) const LANES: usize = 4;

/// The cage phases in structure-of-arrays form, padded to whole chunks of [`LANES`]: padding
/// lanes have weight 0 (and cos = sin = 0), real elements weight 1. Only the last chunk can
/// hold padding: the loops take the first `full_chunks` without a weight test and the weight
/// of the rest. Derived from `phases`, never serialized.
#[derive(Debug, Clone, PartialEq, Default)]
pub(super) struct PhaseLanes {
    /// (cos φ_j, sin φ_j) of four consecutive elements per chunk.
    pub(super) chunks: Vec<PhaseChunk>,
    pub(super) weight: Vec<[f64; LANES]>,
    /// Chunks with four real elements, ⌊Z/4⌋.
    pub(super) full_chunks: usize,
}

/// cos φ_j and sin φ_j of the four elements of one chunk.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct PhaseChunk {
    pub(super) cos: [f64; LANES],
    pub(super) sin: [f64; LANES],
}

impl PhaseLanes {
    /// The chunks without padding and the one with (empty when Z is a multiple of four),
    /// with the latter's weights.
    #[inline(always)]
    pub(super) fn split(&self) -> (&[PhaseChunk], Option<(&PhaseChunk, &[f64; LANES])>) {
        match self.chunks.split_at_checked(self.full_chunks) {
            Some((full, rest)) => (full, rest.first().zip(self.weight.get(self.full_chunks))),
            None => (&[], None),
        }
    }
}

impl PhaseLanes {
    fn new(phases: &[(f64, f64)]) -> Self {
        let chunks = phases.len().div_ceil(LANES);
        let mut lanes = PhaseLanes {
            chunks: vec![PhaseChunk::default(); chunks],
            weight: vec![[0.0; LANES]; chunks],
            full_chunks: phases.len() / LANES,
        };
        for (j, &(cos, sin)) in phases.iter().enumerate() {
            let (chunk, lane) = (j / LANES, j % LANES);
            if let (Some(phase), Some(w)) = (
                lanes.chunks.get_mut(chunk),
                lanes.weight.get_mut(chunk).and_then(|c| c.get_mut(lane)),
            ) {
                if let (Some(c), Some(s)) = (phase.cos.get_mut(lane), phase.sin.get_mut(lane)) {
                    (*c, *s, *w) = (cos, sin, 1.0);
                }
            }
        }
        lanes
    }
}

/// The serialized part of a [`RollingBearing`] (the field names and order of the former
/// derive, so FMU states keep their layout); the phase lanes are rebuilt on deserialization.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
struct RollingBearingFields {
    kind: BearingKind,
    element_count: usize,
    contact_stiffness: f64,
    exponent: f64,
    gamma: f64,
    phases: Vec<(f64, f64)>,
    cos_contact_angle: f64,
    sin_contact_angle: f64,
    axial_sense: f64,
    radial_clearance: f64,
    initial_cage_angle: f64,
    pitch_radius: f64,
    element_diameter: f64,
}

impl From<RollingBearingFields> for RollingBearing {
    fn from(f: RollingBearingFields) -> Self {
        RollingBearing {
            lanes: PhaseLanes::new(&f.phases),
            kind: f.kind,
            element_count: f.element_count,
            contact_stiffness: f.contact_stiffness,
            exponent: f.exponent,
            gamma: f.gamma,
            phases: f.phases,
            cos_contact_angle: f.cos_contact_angle,
            sin_contact_angle: f.sin_contact_angle,
            axial_sense: f.axial_sense,
            radial_clearance: f.radial_clearance,
            initial_cage_angle: f.initial_cage_angle,
            pitch_radius: f.pitch_radius,
            element_diameter: f.element_diameter,
        }
    }
}

impl From<RollingBearing> for RollingBearingFields {
    fn from(b: RollingBearing) -> Self {
        RollingBearingFields {
            kind: b.kind,
            element_count: b.element_count,
            contact_stiffness: b.contact_stiffness,
            exponent: b.exponent,
            gamma: b.gamma,
            phases: b.phases,
            cos_contact_angle: b.cos_contact_angle,
            sin_contact_angle: b.sin_contact_angle,
            axial_sense: b.axial_sense,
            radial_clearance: b.radial_clearance,
            initial_cage_angle: b.initial_cage_angle,
            pitch_radius: b.pitch_radius,
            element_diameter: b.element_diameter,
        }
    }
}

/// A rolling bearing ready for evaluation: constants precomputed from a [`BearingGeometry`].
/// Serializable so that it travels inside an FMU state.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(from = "RollingBearingFields", into = "RollingBearingFields")]
pub struct RollingBearing {
    kind: BearingKind,
    element_count: usize,
    /// K_e [N/m^p], raceway-to-raceway stiffness of one contact path.
    contact_stiffness: f64,
    /// p [-].
    exponent: f64,
    /// γ = D·cos α/d_m [-].
    gamma: f64,
    /// (cos φ_j, sin φ_j) of each element's place φ_j = 2πj/Z in the cage, j = 0 … Z − 1.
    phases: Vec<(f64, f64)>,
    cos_contact_angle: f64,
    sin_contact_angle: f64,
    axial_sense: f64,
    radial_clearance: f64,
    initial_cage_angle: f64,
    pitch_radius: f64,
    element_diameter: f64,
    /// `phases` as padded lanes for the vectorized element loop.
    lanes: PhaseLanes,
}

impl RollingBearing {
    /// Validates the geometry and precomputes K_e, p, γ and the azimuth step.
    pub fn new(geometry: &BearingGeometry) -> Result<Self, BearingError> {
        geometry.validate()?;
        let modulus = effective_modulus(
            geometry.element_youngs_modulus,
            geometry.element_poisson_ratio,
            geometry.ring_youngs_modulus,
            geometry.ring_poisson_ratio,
        );
        let (sin_contact_angle, cos_contact_angle) = match geometry.kind {
            BearingKind::CylindricalRoller => (0.0, 1.0),
            _ => geometry.contact_angle.sin_cos(),
        };
        let diameter = geometry.element_diameter;
        let gamma = diameter * cos_contact_angle / geometry.pitch_diameter;
        let (contact_stiffness, exponent) = match geometry.kind {
            BearingKind::CylindricalRoller | BearingKind::TaperedRoller => (
                roller_contact_stiffness(geometry.effective_roller_length, modulus),
                ROLLER_EXPONENT,
            ),
            BearingKind::FourPointContactBall => {
                // Reduced radii (Harris): rolling direction D(1 ∓ γ)/2, across the groove
                // f·D/(2f − 1); inner contact with −, outer with +.
                let inner = ball_contact_stiffness(
                    0.5 * diameter * (1.0 - gamma),
                    groove_radius(geometry.inner_groove_curvature_ratio, diameter),
                    modulus,
                );
                let outer = ball_contact_stiffness(
                    0.5 * diameter * (1.0 + gamma),
                    groove_radius(geometry.outer_groove_curvature_ratio, diameter),
                    modulus,
                );
                (
                    series_contact_stiffness(inner, outer, BALL_EXPONENT),
                    BALL_EXPONENT,
                )
            }
        };
        if !(contact_stiffness.is_finite() && contact_stiffness > 0.0) {
            return Err(BearingError::InvalidParameter {
                name: "contact_stiffness",
                value: contact_stiffness,
                expected: "a finite positive K_e computed from the geometry",
            });
        }
        let phases: Vec<(f64, f64)> = (0..geometry.element_count)
            .map(|j| {
                let (sin, cos) = (TAU * j as f64 / geometry.element_count as f64).sin_cos();
                (cos, sin)
            })
            .collect();
        Ok(RollingBearing {
            lanes: PhaseLanes::new(&phases),
            kind: geometry.kind,
            element_count: geometry.element_count,
            contact_stiffness,
            exponent,
            gamma,
            phases,
            cos_contact_angle,
            sin_contact_angle,
            axial_sense: f64::from(geometry.axial_sense),
            radial_clearance: geometry.radial_clearance,
            initial_cage_angle: geometry.initial_cage_angle,
            pitch_radius: 0.5 * geometry.pitch_diameter,
            element_diameter: diameter,
        })
    }

    /// Bearing type.
    pub fn kind(&self) -> BearingKind {
        self.kind
    }

    /// Z, number of rolling elements.
    pub fn element_count(&self) -> usize {
        self.element_count
    }

    /// Number of contacts: Z for rollers, 2Z for the FPCB (two directions per ball).
    pub fn contact_count(&self) -> usize {
        match self.kind {
            BearingKind::FourPointContactBall => 2 * self.element_count,
            _ => self.element_count,
        }
    }

    /// K_e [N/m^p], raceway-to-raceway stiffness of one contact path.
    pub fn contact_stiffness(&self) -> f64 {
        self.contact_stiffness
    }

    /// p, load–deflection exponent (10/9 rollers, 3/2 balls).
    pub fn exponent(&self) -> f64 {
        self.exponent
    }

    /// γ = D·cos α/d_m [-].
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// cos α of the nominal contact angle [-] (1 for a CRB).
    pub fn cos_contact_angle(&self) -> f64 {
        self.cos_contact_angle
    }

    /// Cage angle θ_c of element 1 [rad] from the integrated ring angles θ_i, θ_o [rad]
    /// (pure rolling, seed Eq 4): [θ_i(1 − γ) + θ_o(1 + γ)]/2 + θ_0.
    /// Lane-wise for `T = F64x4`.
    #[inline]
    pub fn cage_angle<T: Real>(&self, inner_ring_angle: T, outer_ring_angle: T) -> T {
        (inner_ring_angle * (1.0 - self.gamma) + outer_ring_angle * (1.0 + self.gamma)) * 0.5
            + self.initial_cage_angle
    }

    /// Cage (fundamental train) frequency [Hz] for shaft frequency f_r [Hz], fixed outer
    /// ring: (1 − γ)f_r/2.
    pub fn cage_frequency(&self, shaft_frequency_hz: f64) -> f64 {
        0.5 * (1.0 - self.gamma) * shaft_frequency_hz
    }

    /// Outer-race pass frequency PORF [Hz], fixed outer ring: Z(1 − γ)f_r/2.
    pub fn outer_race_pass_frequency(&self, shaft_frequency_hz: f64) -> f64 {
        self.element_count as f64 * self.cage_frequency(shaft_frequency_hz)
    }

    /// Inner-race pass frequency [Hz], fixed outer ring: Z(1 + γ)f_r/2.
    pub fn inner_race_pass_frequency(&self, shaft_frequency_hz: f64) -> f64 {
        0.5 * self.element_count as f64 * (1.0 + self.gamma) * shaft_frequency_hz
    }

    /// Rolling-element spin frequency about its own axis [Hz], fixed outer ring:
    /// (d_m/(2D))(1 − γ²)f_r.
    pub fn element_spin_frequency(&self, shaft_frequency_hz: f64) -> f64 {
        self.pitch_radius / self.element_diameter
            * (1.0 - self.gamma * self.gamma)
            * shaft_frequency_hz
    }

    /// Force and moment on the inner ring for the ring deflection d [m] and the cage angle
    /// θ_c [rad] of element 1 (from [`Self::cage_angle`]): [`Self::evaluate_rotated`] with
    /// one `sin_cos` of θ_c.
    pub fn evaluate(&self, deflection: &RingDeflection, cage_angle: f64) -> BearingLoad {
        self.evaluate_rotated(deflection, &CageRotation::new(cage_angle))
    }

    /// Force and moment on the inner ring for the ring deflection d [m] and the cage rotation
    /// θ_c (sine and cosine precomputed, so bearings sharing a cage angle share one `sin_cos`).
    /// Hot path: no allocation; the deflection is turned into the cage frame once, d·e_j =
    /// u·cos φ_j + w·sin φ_j with the tabulated phases φ_j, the overlaps and power laws of all
    /// elements are computed lane-wise with unloaded ones masked (a branch-free loop that
    /// vectorizes; AVX2 when the CPU has it, the same code compiled for the baseline CPU
    /// otherwise, bit-identical), the sums are taken in the cage frame and turned back once.
    /// A non-finite input gives a NaN load so the caller's finiteness check catches it.
    /// Always inlined, so that a caller compiled for AVX2 (the drive unit's evaluation) takes
    /// the whole evaluation with its element loop into its own code.
    #[inline(always)]
    pub fn evaluate_rotated(
        &self,
        deflection: &RingDeflection,
        rotation: &CageRotation,
    ) -> BearingLoad {
        self.evaluate_with_kernel(deflection, rotation, Kernel::detect())
    }

    /// [`Self::evaluate_rotated`] on the element-loop version `kernel` chosen by the caller
    /// (one feature test for all the bearings of a drive unit instead of one per bearing).
    #[inline(always)]
    pub(crate) fn evaluate_on(
        &self,
        deflection: &RingDeflection,
        rotation: &CageRotation,
        kernel: LoopKernel,
    ) -> BearingLoad {
        self.evaluate_with_kernel(deflection, rotation, kernel.0)
    }

    /// `evaluate_rotated` on a chosen compiled version of the element loop.
    #[inline(always)]
    fn evaluate_with_kernel(
        &self,
        deflection: &RingDeflection,
        rotation: &CageRotation,
        kernel: Kernel,
    ) -> BearingLoad {
        // x·0 is ±0 for a finite x and NaN for ±∞ or NaN: one test for all six inputs.
        let probe = ((deflection.dx * 0.0) + (deflection.dy * 0.0))
            + ((deflection.dz * 0.0) + (rotation.angle * 0.0))
            + ((rotation.sin * 0.0) + (rotation.cos * 0.0));
        if probe != 0.0 {
            return BearingLoad::not_a_number();
        }
        let sums = match self.kind {
            BearingKind::CylindricalRoller | BearingKind::TaperedRoller => {
                self.sum_single_row(deflection, rotation, kernel)
            }
            BearingKind::FourPointContactBall => self.sum_four_point(deflection, rotation, kernel),
        };
        // Force on the inner ring is −Σ Q·n; n = (cos α·e_j, s·sin α) per contact.
        let force_x = -self.cos_contact_angle * sums.radial_cos;
        let force_z = -self.cos_contact_angle * sums.radial_sin;
        let force_y = -self.sin_contact_angle * sums.axial;
        // Axial component f_y,j = −sin α·a_j at r_m·e_j: M = r_m·Σ f_y,j (−sin θ_j, 0, cos θ_j).
        let moment_x = self.pitch_radius * self.sin_contact_angle * sums.axial_sin;
        let moment_z = -self.pitch_radius * self.sin_contact_angle * sums.axial_cos;
        BearingLoad {
            force: [force_x, force_y, force_z],
            moment: [moment_x, 0.0, moment_z],
            axial_force: force_y,
            max_element_force: sums.max_force,
            loaded_elements: sums.loaded,
        }
    }

    /// CRB and TRB: one contact per roller, δ_j = (d·e_j − g)cos α + s·d_y·sin α.
    #[inline(always)]
    fn sum_single_row(
        &self,
        deflection: &RingDeflection,
        rotation: &CageRotation,
        kernel: Kernel,
    ) -> ElementSums {
        let mut sums = ElementSums::default();
        let axial_overlap = self.axial_sense * deflection.dy * self.sin_contact_angle;
        // One contact per roller: its overlap carries the axial part with its sign, so a cone
        // lifted off its cup (a < 0) widens the unloaded range.
        if self.certainly_unloaded(deflection, axial_overlap) {
            return sums;
        }
        let frame = CageFrame::new(deflection, rotation);
        let input = LaneInput::new(
            &frame,
            self.radial_clearance,
            self.cos_contact_angle,
            axial_overlap,
            0.0,
            self.contact_stiffness,
        );
        // The lane-wise ninth root covers overlaps up to 1e300 m.
        let (total, total_cos, total_sin) = if input.largest_overlap() > NINTH_ROOT_LANE_MAX {
            self.single_row_scalar(&input, &mut sums)
        } else {
            let lanes = kernel.single_row(&self.lanes, &input);
            sums.max_force = lanes.max_force;
            sums.loaded = lanes.loaded;
            (lanes.total, lanes.total_cos, lanes.total_sin)
        };
        (sums.radial_cos, sums.radial_sin) = frame.to_bearing(total_cos, total_sin);
        // s = ±1: the axial sums are the radial ones times s, exactly.
        sums.axial = self.axial_sense * total;
        sums.axial_cos = self.axial_sense * sums.radial_cos;
        sums.axial_sin = self.axial_sense * sums.radial_sin;
        sums
    }

    /// True when no contact can have a positive overlap: every δ = (d·e_j − g)·cos α + a_c is at
    /// most (|d| − g)·cos α + a (a = `axial_bound` [m]: the signed axial part s·d_y·sin α of a
    /// single row's one contact, or |d_y|·sin α for the FPCB's two), and that is ≤ −slack, i.e.
    /// |d| ≤ R = g − (a + slack)/cos α, tested as |d|² ≤ R² (no square root) when R > 0. The
    /// slack 1e-12·(|d_x| + |d_z| + g + |d_y|) is far above the round-off of δ and of |d|², so
    /// a bearing reported unloaded is one the element loop would have found entirely unloaded
    /// (the same zero sums, bit for bit).
    #[inline]
    fn certainly_unloaded(&self, deflection: &RingDeflection, axial_bound: f64) -> bool {
        let slack = 1e-12
            * (deflection.dx.abs()
                + deflection.dz.abs()
                + self.radial_clearance
                + deflection.dy.abs());
        let reach = self.radial_clearance - (axial_bound + slack) / self.cos_contact_angle;
        reach > 0.0
            && deflection.dx * deflection.dx + deflection.dz * deflection.dz <= reach * reach
    }

    /// The element loop of [`Self::sum_single_row`] one element at a time with the scalar
    /// [`roller_power_law`] (its exp/ln fallback covers every positive overlap), for
    /// deflections beyond the lane-wise root's range (> 1e300 m, never physical): Σ Q_j,
    /// Σ Q_j·cos φ_j, Σ Q_j·sin φ_j in the cage frame; fills `max_force` and `loaded`.
    #[cold]
    #[inline(never)]
    fn single_row_scalar(&self, input: &LaneInput, sums: &mut ElementSums) -> (f64, f64, f64) {
        let (mut total, mut total_cos, mut total_sin) = (0.0, 0.0, 0.0);
        for &(cos, sin) in &self.phases {
            let overlap = (input.along * cos + input.across * sin) + input.offset;
            if overlap > 0.0 {
                let force = input.stiffness * roller_power_law(overlap);
                total += force;
                total_cos += force * cos;
                total_sin += force * sin;
                sums.max_force = sums.max_force.max(force);
                sums.loaded += 1;
            }
        }
        (total, total_cos, total_sin)
    }

    /// FPCB: two contact directions per ball, δ_jk = (d·e_j − g)cos α ± d_y·sin α.
    #[inline(always)]
    fn sum_four_point(
        &self,
        deflection: &RingDeflection,
        rotation: &CageRotation,
        kernel: Kernel,
    ) -> ElementSums {
        let mut sums = ElementSums::default();
        let axial_overlap = deflection.dy * self.sin_contact_angle;
        if self.certainly_unloaded(deflection, axial_overlap.abs()) {
            return sums;
        }
        let frame = CageFrame::new(deflection, rotation);
        let input = LaneInput::new(
            &frame,
            self.radial_clearance,
            self.cos_contact_angle,
            0.0,
            axial_overlap,
            self.contact_stiffness,
        );
        let lanes = kernel.four_point(&self.lanes, &input);
        sums.axial = lanes.axial;
        sums.max_force = lanes.max_force;
        sums.loaded = lanes.loaded;
        (sums.radial_cos, sums.radial_sin) = frame.to_bearing(lanes.total_cos, lanes.total_sin);
        (sums.axial_cos, sums.axial_sin) = frame.to_bearing(lanes.axial_cos, lanes.axial_sin);
        sums
    }

    /// Elastic energy stored in the contacts, Σ K·δ^(p+1)/(p+1) = Σ Q·δ/(p+1) [J], for ring
    /// deflection d and cage angle θ_c. A diagnostic (allocates a buffer; not for the hot path):
    /// with it the bearing's force is the negative gradient of a potential, which the energy test
    /// of the drive unit relies on.
    pub fn potential_energy(
        &self,
        deflection: &RingDeflection,
        cage_angle: f64,
    ) -> Result<f64, BearingError> {
        let mut contacts = vec![ElementContact::default(); self.contact_count()];
        self.element_loads(deflection, cage_angle, &mut contacts)?;
        Ok(contacts
            .iter()
            .filter(|c| c.overlap > 0.0)
            .map(|c| c.force * c.overlap / (self.exponent + 1.0))
            .sum())
    }

    /// Per-contact state for diagnostics and tests (not the hot path): direct `sin_cos` of
    /// every azimuth and `powf`, written into `out[..contact_count()]`. For the FPCB, contact
    /// 2j is direction + and 2j+1 direction − of ball j. Returns the number of contacts.
    pub fn element_loads(
        &self,
        deflection: &RingDeflection,
        cage_angle: f64,
        out: &mut [ElementContact],
    ) -> Result<usize, BearingError> {
        let needed = self.contact_count();
        let provided = out.len();
        let slots = out
            .get_mut(..needed)
            .ok_or(BearingError::BufferTooShort { needed, provided })?;
        let per_element = needed / self.element_count;
        let directions: &[f64] = match self.kind {
            BearingKind::FourPointContactBall => &[1.0, -1.0],
            _ => std::slice::from_ref(&self.axial_sense),
        };
        for (index, slot) in slots.iter_mut().enumerate() {
            let element = index / per_element;
            let sense = directions.get(index % per_element).copied().unwrap_or(1.0);
            let azimuth = cage_angle + TAU * element as f64 / self.element_count as f64;
            let (sin, cos) = azimuth.sin_cos();
            let radial = deflection.dx * cos + deflection.dz * sin - self.radial_clearance;
            let overlap =
                radial * self.cos_contact_angle + sense * deflection.dy * self.sin_contact_angle;
            let force = if overlap > 0.0 {
                self.contact_stiffness * overlap.powf(self.exponent)
            } else {
                0.0
            };
            *slot = ElementContact {
                azimuth,
                overlap,
                force,
                normal: [
                    self.cos_contact_angle * cos,
                    sense * self.sin_contact_angle,
                    self.cos_contact_angle * sin,
                ],
            };
        }
        Ok(needed)
    }
}

/// √(x² + z²) without `hypot`'s overflow guard (4× cheaper): within 1 ulp of `hypot` for
/// |x|, |z| < 1e150, which bounds every finite force [N] and deflection [m] of a bearing.
#[inline(always)]
fn radial_magnitude(x: f64, z: f64) -> f64 {
    (x * x + z * z).sqrt()
}

/// Groove radius seen by the ball across the rolling direction: f·D/(2f − 1) [m].
fn groove_radius(curvature_ratio: f64, element_diameter: f64) -> f64 {
    curvature_ratio * element_diameter / (2.0 * curvature_ratio - 1.0)
}

/// Running sums over the loaded contacts of one evaluation.
#[derive(Default)]
struct ElementSums {
    radial_cos: f64,
    radial_sin: f64,
    axial: f64,
    axial_cos: f64,
    axial_sin: f64,
    max_force: f64,
    loaded: usize,
}

/// The cage frame of one evaluation: θ_j = θ_c + φ_j, so d·e_j = u·cos φ_j + w·sin φ_j with
/// (u, w) = (d_x cos θ_c + d_z sin θ_c, d_z cos θ_c − d_x sin θ_c) [m].
struct CageFrame {
    cos: f64,
    sin: f64,
    u: f64,
    w: f64,
}

impl CageFrame {
    #[inline(always)]
    fn new(deflection: &RingDeflection, rotation: &CageRotation) -> Self {
        let (sin, cos) = (rotation.sin, rotation.cos);
        CageFrame {
            cos,
            sin,
            u: deflection.dx * cos + deflection.dz * sin,
            w: deflection.dz * cos - deflection.dx * sin,
        }
    }

    /// (Σ q·cos θ_j, Σ q·sin θ_j) from the cage-frame sums (Σ q·cos φ_j, Σ q·sin φ_j).
    #[inline(always)]
    fn to_bearing(&self, along: f64, across: f64) -> (f64, f64) {
        (
            self.cos * along - self.sin * across,
            self.sin * along + self.cos * across,
        )
    }
}

/// The per-evaluation constants of the element loop (cage frame, SI): the overlap of element j
/// is δ_j = (U·cos φ_j + W·sin φ_j) + c (single row), and δ_j± = ((U·cos φ_j + W·sin φ_j) + c)
/// ± a for the two directions of the FPCB.
pub(super) struct LaneInput {
    /// U = u·cos α with u = d·(cos θ_c, sin θ_c) [m].
    pub(super) along: f64,
    /// W = w·cos α with w = d·(−sin θ_c, cos θ_c) [m].
    pub(super) across: f64,
    /// c = s·d_y·sin α − g·cos α (single row) or −g·cos α (FPCB) [m].
    pub(super) offset: f64,
    /// a = d_y·sin α (FPCB; 0 for a single row) [m].
    pub(super) axial_overlap: f64,
    /// K_e [N/m^p].
    pub(super) stiffness: f64,
}

impl LaneInput {
    /// The constants for cage-frame deflection (u, w) [m], clearance g [m], cos α, the axial
    /// part of the overlap `axial_in_offset` folded into c (single row) or kept apart as
    /// `axial_overlap` (FPCB) [m], and K_e.
    #[inline(always)]
    fn new(
        frame: &CageFrame,
        clearance: f64,
        cos_contact_angle: f64,
        axial_in_offset: f64,
        axial_overlap: f64,
        stiffness: f64,
    ) -> Self {
        LaneInput {
            along: frame.u * cos_contact_angle,
            across: frame.w * cos_contact_angle,
            offset: axial_in_offset - clearance * cos_contact_angle,
            axial_overlap,
            stiffness,
        }
    }

    /// An upper bound of every |δ| of the bearing [m] (|U| + |W| + |c| + |a|).
    #[inline(always)]
    fn largest_overlap(&self) -> f64 {
        (self.along.abs() + self.across.abs()) + (self.offset.abs() + self.axial_overlap.abs())
    }
}

/// Sums of one lane-wise element loop, cage frame [N]; the FPCB fills the axial ones.
#[derive(Default)]
pub(super) struct LaneTotals {
    pub(super) total: f64,
    pub(super) total_cos: f64,
    pub(super) total_sin: f64,
    pub(super) axial: f64,
    pub(super) axial_cos: f64,
    pub(super) axial_sin: f64,
    pub(super) max_force: f64,
    pub(super) loaded: usize,
}

/// Sum of the four lanes in a fixed order (the same on every path).
#[inline(always)]
fn lane_sum(x: &[f64; LANES]) -> f64 {
    (x[0] + x[1]) + (x[2] + x[3])
}

/// Largest of the four lanes.
#[inline(always)]
fn lane_max(x: &[f64; LANES]) -> f64 {
    x[0].max(x[1]).max(x[2].max(x[3]))
}

/// Which version of the element loops runs. They give bit-identical results: the AVX2 one
/// (the `avx2` module) performs, lane by lane, the same IEEE operations in the same order as the
/// portable one (no FMA contraction: Rust never fuses a·b + c by itself and no version uses
/// `mul_add` on rounded quantities), and all reduce the lanes in the same order. The AVX-512 one
/// does the same but obtains the exact steps of the ninth root (exponent, mantissa, quotient
/// by 9, powers of two) with other instructions that give the same numbers (`avx512` module).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kernel {
    /// Compiled for the baseline target.
    Portable,
    /// Compiled with AVX2 and FMA enabled (x86-64 CPUs that report both).
    #[cfg(target_arch = "x86_64")]
    Avx2,
    /// The single-row loop with AVX-512 instructions on 256-bit registers (the `avx512`
    /// module; x86-64 CPUs that report AVX-512F/VL/DQ besides AVX2, FMA and POPCNT), the FPCB
    /// loop as [`Kernel::Avx2`].
    #[cfg(target_arch = "x86_64")]
    Avx512,
}

/// The element-loop version a caller evaluating several bearings chose once
/// ([`RollingBearing::evaluate_on`]). Only [`LoopKernel::detect`] makes the AVX2 and AVX-512
/// ones, so holding one proves that the CPU reported AVX2 and FMA (and AVX-512F/VL/DQ).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct LoopKernel(Kernel);

impl LoopKernel {
    /// The fastest version this CPU runs (a cached feature test).
    #[inline]
    pub(crate) fn detect() -> LoopKernel {
        LoopKernel(Kernel::detect())
    }

    /// The version compiled for the baseline target (runs on every CPU); for tests comparing
    /// the two builds.
    #[cfg(test)]
    pub(crate) fn portable() -> LoopKernel {
        LoopKernel(Kernel::Portable)
    }

    /// True for the AVX2-and-FMA and the AVX-512 versions: the CPU reported AVX2 and FMA.
    #[inline]
    pub(crate) fn is_avx2(self) -> bool {
        self.0 != Kernel::Portable
    }
}

impl Kernel {
    /// The fastest version this CPU runs (a cached feature test).
    #[inline]
    fn detect() -> Kernel {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx2") && has!("fma") {
                if has!("avx512f") && has!("avx512vl") && has!("avx512dq") && has!("popcnt") {
                    return Kernel::Avx512;
                }
                return Kernel::Avx2;
            }
        }
        Kernel::Portable
    }

    /// Every version this CPU runs, the portable one first (for tests comparing them).
    #[cfg(test)]
    fn available() -> Vec<Kernel> {
        let mut kernels = vec![Kernel::Portable];
        #[cfg(target_arch = "x86_64")]
        {
            let best = Kernel::detect();
            if best != Kernel::Portable {
                kernels.push(Kernel::Avx2);
            }
            if best == Kernel::Avx512 {
                kernels.push(Kernel::Avx512);
            }
        }
        kernels
    }

    #[inline]
    fn single_row(self, lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
        match self {
            Kernel::Portable => single_row_lanes(lanes, input),
            // SAFETY: `Kernel::Avx2` is only chosen by `detect` after the CPU reported AVX2
            // and FMA; the function body is safe code.
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => unsafe { single_row_lanes_avx2(lanes, input) },
            // SAFETY: `Kernel::Avx512` is only chosen by `detect` after the CPU reported
            // AVX-512F/VL/DQ, AVX2, FMA and POPCNT; the function body is safe code.
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx512 => unsafe { single_row_lanes_avx512(lanes, input) },
        }
    }

    #[inline]
    fn four_point(self, lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
        match self {
            Kernel::Portable => four_point_lanes(lanes, input),
            // SAFETY: as in `single_row` (a CPU given `Kernel::Avx512` reported AVX2 and FMA).
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 | Kernel::Avx512 => unsafe { four_point_lanes_avx2(lanes, input) },
        }
    }
}

/// [`single_row_lanes`] with AVX2 intrinsics (see the `avx2` module).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn single_row_lanes_avx2(lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
    avx2::single_row(lanes, input)
}

/// [`single_row_lanes`] with AVX-512 intrinsics on 256-bit registers (see the `avx512` module).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512dq,avx2,fma,popcnt")]
#[inline]
unsafe fn single_row_lanes_avx512(lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
    avx512::single_row(lanes, input)
}

/// [`four_point_lanes`] with AVX2 intrinsics (see the `avx2` module).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn four_point_lanes_avx2(lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
    avx2::four_point(lanes, input)
}

/// Running sums of the single-row loop, one slot per lane.
#[derive(Default)]
struct SingleRowLanes {
    total: [f64; LANES],
    total_cos: [f64; LANES],
    total_sin: [f64; LANES],
    max_force: [f64; LANES],
    loaded: [f64; LANES],
}

/// One chunk of the single-row loop; `weight` is the padding mask of the last chunk (None:
/// four real elements).
#[inline(always)]
fn single_row_chunk(
    sums: &mut SingleRowLanes,
    cos: &[f64; LANES],
    sin: &[f64; LANES],
    weight: Option<&[f64; LANES]>,
    input: &LaneInput,
) {
    let mut overlap = [0.0; LANES];
    let mut contact = [false; LANES];
    let mut any = false;
    for i in 0..LANES {
        overlap[i] = (input.along * cos[i] + input.across * sin[i]) + input.offset;
        contact[i] = (overlap[i] > 0.0) & weight.is_none_or(|w| w[i] > 0.0);
        any |= contact[i];
    }
    if !any {
        return;
    }
    for i in 0..LANES {
        // Every lane takes a root (unloaded ones of the floor, then masked): no branch.
        let x = if overlap[i] > NINTH_ROOT_LANE_MIN {
            overlap[i]
        } else {
            NINTH_ROOT_LANE_MIN
        };
        let force = if contact[i] {
            input.stiffness * (overlap[i] * ninth_root_lane(x))
        } else {
            0.0
        };
        sums.total[i] += force;
        sums.total_cos[i] += force * cos[i];
        sums.total_sin[i] += force * sin[i];
        sums.max_force[i] = if force > sums.max_force[i] {
            force
        } else {
            sums.max_force[i]
        };
        sums.loaded[i] += if contact[i] { 1.0 } else { 0.0 };
    }
}

/// Single-row element loop, lane-wise with unloaded and padding lanes masked: Q_j =
/// K_e·δ_j·δ_j^(1/9) with [`ninth_root_lane`], for overlaps ≤ [`NINTH_ROOT_LANE_MAX`] (the
/// caller checks). An overlap in (0, 1e-300) m takes the root of 1e-300 instead of its own:
/// both forces are below K_e·1e-300·1e-300^(1/9) ≈ 5e-324 N for K_e ≤ 1e11 N/m^(10/9), i.e.
/// zero or the smallest subnormal. A chunk whose four overlaps are all ≤ 0 is skipped: it would
/// add +0 to every sum (all sums start at +0 and forces are ≥ 0), so skipping changes no bit.
/// The loaded rollers form one arc (δ_j is a cosine of φ_j − ψ), so about ⌈loaded/4⌉ + 1
/// chunks do work. Only the last chunk can hold padding, so only it tests the weights.
/// Not inlined: it runs only on CPUs without AVX2 (and in tests), and inlined it would bloat
/// the hot `evaluate` of the AVX2 path with its registers and stack.
#[inline(never)]
pub(super) fn single_row_lanes(lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
    let mut sums = SingleRowLanes::default();
    let (full, tail) = lanes.split();
    for chunk in full {
        single_row_chunk(&mut sums, &chunk.cos, &chunk.sin, None, input);
    }
    if let Some((chunk, weight)) = tail {
        single_row_chunk(&mut sums, &chunk.cos, &chunk.sin, Some(weight), input);
    }
    LaneTotals {
        total: lane_sum(&sums.total),
        total_cos: lane_sum(&sums.total_cos),
        total_sin: lane_sum(&sums.total_sin),
        max_force: lane_max(&sums.max_force),
        loaded: lane_sum(&sums.loaded) as usize,
        ..LaneTotals::default()
    }
}

/// Running sums of the FPCB loop, one slot per lane.
#[derive(Default)]
struct FourPointLanes {
    total_cos: [f64; LANES],
    total_sin: [f64; LANES],
    axial: [f64; LANES],
    axial_cos: [f64; LANES],
    axial_sin: [f64; LANES],
    max_force: [f64; LANES],
    loaded: [f64; LANES],
}

/// One chunk of the FPCB loop; `weight` as in [`single_row_chunk`].
#[inline(always)]
fn four_point_chunk(
    sums: &mut FourPointLanes,
    cos: &[f64; LANES],
    sin: &[f64; LANES],
    weight: Option<&[f64; LANES]>,
    input: &LaneInput,
) {
    let mut radial = [0.0; LANES];
    let mut real = [true; LANES];
    let mut any = false;
    let axial_size = input.axial_overlap.abs();
    for i in 0..LANES {
        radial[i] = (input.along * cos[i] + input.across * sin[i]) + input.offset;
        real[i] = weight.is_none_or(|w| w[i] > 0.0);
        any |= (radial[i] + axial_size > 0.0) & real[i];
    }
    if !any {
        return;
    }
    for i in 0..LANES {
        let overlap_positive = radial[i] + input.axial_overlap;
        let overlap_negative = radial[i] - input.axial_overlap;
        let contact_positive = (overlap_positive > 0.0) & real[i];
        let contact_negative = (overlap_negative > 0.0) & real[i];
        let x_positive = if contact_positive {
            overlap_positive
        } else {
            0.0
        };
        let x_negative = if contact_negative {
            overlap_negative
        } else {
            0.0
        };
        let force_positive = input.stiffness * ball_power_law(x_positive);
        let force_negative = input.stiffness * ball_power_law(x_negative);
        let sum = force_positive + force_negative;
        let difference = force_positive - force_negative;
        sums.total_cos[i] += sum * cos[i];
        sums.total_sin[i] += sum * sin[i];
        sums.axial[i] += difference;
        sums.axial_cos[i] += difference * cos[i];
        sums.axial_sin[i] += difference * sin[i];
        let larger = if force_positive > force_negative {
            force_positive
        } else {
            force_negative
        };
        sums.max_force[i] = if larger > sums.max_force[i] {
            larger
        } else {
            sums.max_force[i]
        };
        sums.loaded[i] += if contact_positive | contact_negative {
            1.0
        } else {
            0.0
        };
    }
}

/// FPCB element loop over all lanes: Q± = K_e·δ±·√δ± for the two directions, unloaded and
/// padding lanes masked. A chunk is skipped when r_j + |a| ≤ 0 in every lane (r_j the radial
/// part, a the axial one): then both δ± = r_j ± a ≤ 0 exactly (the larger of the two is
/// r_j + |a| in floating point too, as ±a differ only in sign), so the chunk adds +0.
/// Not inlined, as [`single_row_lanes`].
#[inline(never)]
pub(super) fn four_point_lanes(lanes: &PhaseLanes, input: &LaneInput) -> LaneTotals {
    let mut sums = FourPointLanes::default();
    let (full, tail) = lanes.split();
    for chunk in full {
        four_point_chunk(&mut sums, &chunk.cos, &chunk.sin, None, input);
    }
    if let Some((chunk, weight)) = tail {
        four_point_chunk(&mut sums, &chunk.cos, &chunk.sin, Some(weight), input);
    }
    LaneTotals {
        total_cos: lane_sum(&sums.total_cos),
        total_sin: lane_sum(&sums.total_sin),
        axial: lane_sum(&sums.axial),
        axial_cos: lane_sum(&sums.axial_cos),
        axial_sin: lane_sum(&sums.axial_sin),
        max_force: lane_max(&sums.max_force),
        loaded: lane_sum(&sums.loaded) as usize,
        ..LaneTotals::default()
    }
}

#[cfg(test)]
mod unit_tests {
    use super::*;

    /// Oracle: `f64::hypot` (correctly scaled, < 1 ulp). Over 200 000 pairs with magnitudes
    /// log-uniform in [1e-12, 1e7] (deflections in m to forces in N), both signs, and ratios
    /// up to 1e19 between the two, √(x² + z²) is within 2 ulp (4.5e-16 relative): two
    /// roundings of the sum and one of the root, each ≤ ½ ulp, against hypot's < 1 ulp.
    #[test]
    fn radial_magnitude_matches_hypot() {
        let mut uniform = crate::test_rng::uniform(0x2545_F491_4F6C_DD1D);
        let mut worst: f64 = 0.0;
        for _ in 0..200_000 {
            let x = 10f64.powf(-12.0 + 19.0 * uniform()) * if uniform() < 0.5 { -1.0 } else { 1.0 };
            let z = 10f64.powf(-12.0 + 19.0 * uniform()) * if uniform() < 0.5 { -1.0 } else { 1.0 };
            let error = (radial_magnitude(x, z) / x.hypot(z) - 1.0).abs();
            worst = worst.max(error);
            assert!(error <= 4.5e-16, "{x:e} {z:e}: {error:e}");
        }
        assert_eq!(radial_magnitude(0.0, 0.0), 0.0);
        println!("radial_magnitude worst relative error vs hypot {worst:e}");
    }

    /// Oracle: [`RollingBearing::element_loads`], which takes `sin_cos` of every azimuth
    /// θ_c + 2πj/Z directly and `powf` per contact, summed in the test: a second method for
    /// the cage-frame sums of `evaluate`. Every bearing of the default set, 3000 deflections
    /// (radial up to 3× the clearance in every direction, axial ±20 µm) and cage angles in
    /// [0, 2π). Tolerance 1e-12 of the largest resultant component: per contact the two
    /// methods differ by round-off (azimuths ~1e-16, powf's rounded exponent ≤ 3e-15), but the
    /// element forces can exceed the resultant by orders of magnitude when their radial parts
    /// cancel (mostly axial load), which amplifies it; measured worst 4.4e-13 (3.4e-13 before
    /// the overlap became U·cos φ + W·sin φ + c), printed.
    #[test]
    fn cage_frame_sums_match_direct_element_loads() {
        let mut uniform = crate::test_rng::uniform(0x9E37_79B9_7F4A_7C15);
        let mut worst: f64 = 0.0;
        let mut contacts = vec![ElementContact::default(); 400];
        for geometry in crate::bearing::default_drive_unit_bearings() {
            let bearing = RollingBearing::new(&geometry).unwrap();
            for _ in 0..3000 {
                let magnitude = 3.0 * geometry.radial_clearance.max(1e-5) * uniform();
                let (sin, cos) = (TAU * uniform()).sin_cos();
                let deflection = RingDeflection {
                    dx: magnitude * cos,
                    dy: 2e-5 * (2.0 * uniform() - 1.0),
                    dz: magnitude * sin,
                };
                let cage = TAU * uniform();
                let load = bearing.evaluate(&deflection, cage);
                let n = bearing
                    .element_loads(&deflection, cage, &mut contacts)
                    .unwrap();
                let mut force = [0.0; 3];
                let mut loaded = 0;
                for c in &contacts[..n] {
                    for (f, n) in force.iter_mut().zip(c.normal) {
                        *f -= c.force * n;
                    }
                    loaded += usize::from(c.force > 0.0);
                }
                let scale = force.iter().fold(1.0_f64, |m, f| m.max(f.abs()));
                for (got, want) in load.force.iter().zip(force) {
                    let error = (got - want).abs() / scale;
                    worst = worst.max(error);
                    assert!(error < 1e-12, "{:?}: {got} vs {want}", geometry.kind);
                }
                if geometry.kind != BearingKind::FourPointContactBall {
                    assert_eq!(load.loaded_elements, loaded);
                }
            }
        }
        println!("cage-frame sums worst relative error {worst:e}");
    }

    /// Oracle: the portable element loops, a second implementation (scalar Rust) of what the
    /// AVX2 and AVX-512 intrinsics compute. They must agree bit for bit (the same IEEE
    /// operations in the same order, see [`Kernel`]), so the tolerance is zero: every bearing
    /// of the default set, 20 000 deflections (radial up to 3× the clearance, axial ±20 µm, and
    /// 1 in 10 with overlaps of 1e-310 … 1e-290 m that take the floor of the lane-wise root) and
    /// cage angles up to 1e4 rad, on every loop version this CPU runs. Skipped (with a message)
    /// on CPUs without AVX2 and FMA; the AVX-512 loop is compared where the CPU has it.
    #[test]
    fn simd_and_portable_loops_are_bit_identical() {
        let kernels = Kernel::available();
        if kernels.len() == 1 {
            println!("no AVX2/FMA on this CPU: only the portable loops exist");
            return;
        }
        let mut uniform = crate::test_rng::uniform(0x1234_5678_9ABC_DEF1);
        let mut compared = 0;
        for geometry in crate::bearing::default_drive_unit_bearings() {
            let bearing = RollingBearing::new(&geometry).unwrap();
            for n in 0..20_000 {
                let (sin, cos) = (TAU * uniform()).sin_cos();
                let magnitude = if n % 10 == 0 {
                    // Just touching: overlap of order 1e-300 m for the element facing d.
                    geometry.radial_clearance + 1e-300 * (1.0 + 1e10 * uniform())
                } else {
                    3.0 * geometry.radial_clearance.max(1e-5) * uniform()
                };
                let deflection = RingDeflection {
                    dx: magnitude * cos,
                    dy: if n % 10 == 0 {
                        0.0
                    } else {
                        2e-5 * (2.0 * uniform() - 1.0)
                    },
                    dz: magnitude * sin,
                };
                let rotation = CageRotation::new(1e4 * uniform());
                let portable =
                    bearing.evaluate_with_kernel(&deflection, &rotation, Kernel::Portable);
                let bits = |l: &BearingLoad| {
                    let mut v: Vec<u64> = l
                        .force
                        .iter()
                        .chain(&l.moment)
                        .map(|x| x.to_bits())
                        .collect();
                    v.extend([l.radial_force().to_bits(), l.max_element_force.to_bits()]);
                    v.push(l.loaded_elements as u64);
                    v
                };
                for &kernel in &kernels[1..] {
                    let simd = bearing.evaluate_with_kernel(&deflection, &rotation, kernel);
                    assert_eq!(
                        bits(&portable),
                        bits(&simd),
                        "{kernel:?} {:?} {deflection:?}",
                        geometry.kind
                    );
                    compared += 1;
                }
            }
        }
        println!(
            "{compared} evaluations bit-identical between {:?} and the portable loops",
            &kernels[1..]
        );
    }

    /// Oracle: the scalar loop with `roller_power_law` (exp/ln fallback), which a deflection
    /// beyond the lane root's range (1e301 m) must switch to: the same loaded count and a
    /// non-finite force from both (the caller's finiteness check then stops the step), no
    /// panic. Also: an unloaded bearing (d = 0) gives exactly zero load.
    #[test]
    fn out_of_range_deflection_takes_the_scalar_loop() {
        let geometry = crate::bearing::default_drive_unit_bearings()[2].clone();
        let bearing = RollingBearing::new(&geometry).unwrap();
        let rotation = CageRotation::new(0.3);
        let huge = RingDeflection {
            dx: 0.0,
            dy: 0.0,
            dz: 1e301,
        };
        let load = bearing.evaluate_rotated(&huge, &rotation);
        let frame = CageFrame::new(&huge, &rotation);
        let input = LaneInput::new(
            &frame,
            bearing.radial_clearance,
            bearing.cos_contact_angle,
            0.0,
            0.0,
            bearing.contact_stiffness,
        );
        let mut sums = ElementSums::default();
        let (_, along, across) = bearing.single_row_scalar(&input, &mut sums);
        let (_, fz) = frame.to_bearing(along, across);
        // K_e·δ^(10/9) overflows for δ = 1e301 m: both are non-finite (NaN signs may differ).
        assert!(
            !load.force[2].is_finite() && !fz.is_finite(),
            "{} {fz}",
            load.force[2]
        );
        assert_eq!(load.loaded_elements, sums.loaded);
        let zero = bearing.evaluate_rotated(&RingDeflection::default(), &rotation);
        assert_eq!(zero.force, [0.0; 3]);
        assert_eq!(zero.loaded_elements, 0);
    }

    /// Oracle: the direct per-element formula ([`RollingBearing::element_loads`]: `sin_cos` of
    /// every azimuth). Whenever the shortcut reports a bearing unloaded, no element of the
    /// direct formula has a positive overlap, and the evaluation is exactly zero. Deflections are
    /// drawn around the shortcut's boundary for all five default bearings (both axial senses of
    /// the tapered pair, the FPCB's two contacts), with axial parts of both signs up to ten
    /// clearances (a cone lifted off its cup included), and the lifted-off case must be caught.
    #[test]
    fn the_unloaded_shortcut_never_hides_a_loaded_element() {
        let mut uniform = crate::test_rng::uniform(0x51A5_7E00_D0C0_FFEE);
        for geometry in crate::bearing::default_drive_unit_bearings() {
            let bearing = RollingBearing::new(&geometry).unwrap();
            let g = bearing.radial_clearance;
            let mut contacts = vec![ElementContact::default(); bearing.contact_count()];
            let (mut shortcut, mut lifted_off) = (0, 0);
            for _ in 0..20_000 {
                let (radius, angle) = (2.0 * g * uniform(), TAU * uniform());
                let dy = 10.0 * g * (2.0 * uniform() - 1.0);
                let deflection = RingDeflection {
                    dx: radius * angle.cos(),
                    dy,
                    dz: radius * angle.sin(),
                };
                let axial = if bearing.kind == BearingKind::FourPointContactBall {
                    (dy * bearing.sin_contact_angle).abs()
                } else {
                    bearing.axial_sense * dy * bearing.sin_contact_angle
                };
                if !bearing.certainly_unloaded(&deflection, axial) {
                    continue;
                }
                shortcut += 1;
                lifted_off += usize::from(axial < 0.0 && radius > g);
                let cage = TAU * uniform();
                bearing
                    .element_loads(&deflection, cage, &mut contacts)
                    .unwrap();
                for c in &contacts {
                    assert!(
                        c.overlap <= 0.0,
                        "{:?}: {deflection:?} {}",
                        bearing.kind,
                        c.overlap
                    );
                }
                let load = bearing.evaluate(&deflection, cage);
                assert_eq!((load.force, load.loaded_elements), ([0.0; 3], 0));
            }
            assert!(shortcut > 300, "{:?}: {shortcut}", bearing.kind);
            if bearing.kind == BearingKind::TaperedRoller && bearing.sin_contact_angle > 0.0 {
                assert!(lifted_off > 100, "{:?}: {lifted_off}", bearing.kind);
            }
        }
    }

    /// Oracle: the derived form (`serde(from/into)` through `RollingBearingFields`) must keep
    /// the former derive's layout, the 13 fields in their order, and a round trip must rebuild
    /// the phase lanes exactly (equality includes them), padding lanes with weight 0.
    #[test]
    fn serialized_layout_is_unchanged_and_lanes_are_rebuilt() {
        for geometry in crate::bearing::default_drive_unit_bearings() {
            let bearing = RollingBearing::new(&geometry).unwrap();
            let json = serde_json::to_value(&bearing).unwrap();
            let keys: Vec<&str> = json
                .as_object()
                .unwrap()
                .keys()
                .map(|k| k.as_str())
                .collect();
            let mut expected = vec![
                "kind",
                "element_count",
                "contact_stiffness",
                "exponent",
                "gamma",
                "phases",
                "cos_contact_angle",
                "sin_contact_angle",
                "axial_sense",
                "radial_clearance",
                "initial_cage_angle",
                "pitch_radius",
                "element_diameter",
            ];
            let mut sorted = keys.clone();
            sorted.sort_unstable();
            expected.sort_unstable();
            assert_eq!(sorted, expected);
            let back: RollingBearing = serde_json::from_value(json).unwrap();
            assert_eq!(back, bearing);
            let weights: f64 = bearing.lanes.weight.iter().flatten().sum();
            assert_eq!(weights, geometry.element_count as f64);
            assert_eq!(
                bearing.lanes.chunks.len(),
                geometry.element_count.div_ceil(LANES)
            );
        }
    }
}
