//! Slab-track parameters (SI), with sources. Defaults: CHN60 rail, WJ-type fastener, CRTS I-type
//! slab on CA mortar (MODEL.md §4).

use super::{non_negative, positive, TrackError};
use serde::{Deserialize, Serialize};

/// Rail section and material (one rail; both rails are equal).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RailParams {
    /// E, Young's modulus [Pa]; 2.059e11 (MODEL.md §4, CHN60).
    pub young_modulus: f64,
    /// G, shear modulus [Pa]; 7.9e10 (MODEL.md §4).
    pub shear_modulus: f64,
    /// ρ, density [kg/m³]; 7860 (MODEL.md §4). ρ·A = 60.88 kg/m against the catalogue 60.64 kg/m.
    pub density: f64,
    /// A, cross-section area [m²]; 7.745e-3 (MODEL.md §4).
    pub area: f64,
    /// I_y, second moment about the lateral axis, vertical bending [m⁴]; 3.217e-5 (MODEL.md §4).
    pub vertical_bending_inertia: f64,
    /// I_z, second moment about the vertical axis, lateral bending [m⁴]; 5.24e-6 (MODEL.md §4).
    pub lateral_bending_inertia: f64,
    /// I_0, polar moment (rotary inertia of torsion per unit ρ·length) [m⁴]; 3.741e-5 = I_y + I_z
    /// (MODEL.md §4 calls it the torsional constant; Hindawi ACE 2021/8847633 Table 2 calls it the
    /// torsional inertia, which is what it is).
    pub polar_inertia: f64,
    /// GK, Saint-Venant torsional stiffness [N·m²/rad]; 1.9587e5 (Hindawi SV 2019/2015465 Table 2,
    /// 60 kg/m rail; K = 2.48e-6 m⁴, not I_0: using I_0 would make the rail 15× stiffer in torsion).
    pub torsional_stiffness: f64,
    /// κ_z, shear coefficient of vertical bending [-]; 0.5329 (MODEL.md §4).
    pub vertical_shear_coefficient: f64,
    /// κ_y, shear coefficient of lateral bending [-]; 0.5329, the vertical value (no public
    /// lateral value for CHN60 was found; lateral shear matters only far above 2 kHz).
    pub lateral_shear_coefficient: f64,
    /// e_f, distance from the rail's axis down to the pad plane (rail foot) [m]; 0.081, the
    /// centroid height of a 60 kg/m rail (60E1: 80.95 mm above the foot; no CHN60 value found).
    pub foot_depth: f64,
    /// b_f, rail foot width bearing on the pad [m]; 0.150 (CHN60 base width, data/chn60_rail.json).
    pub foot_width: f64,
}

impl Default for RailParams {
    fn default() -> Self {
        Self {
            young_modulus: 2.059e11,
            shear_modulus: 7.9e10,
            density: 7860.0,
            area: 7.745e-3,
            vertical_bending_inertia: 3.217e-5,
            lateral_bending_inertia: 5.24e-6,
            polar_inertia: 3.741e-5,
            torsional_stiffness: 1.9587e5,
            vertical_shear_coefficient: 0.5329,
            lateral_shear_coefficient: 0.5329,
            foot_depth: 0.081,
            foot_width: 0.150,
        }
    }
}

impl RailParams {
    /// Rail section from catalogue units: A [cm²], I_y, I_z, I_0 [cm⁴], foot depth and width [mm];
    /// materials and GK already in SI.
    #[allow(clippy::too_many_arguments)]
    pub fn from_catalogue(
        area_cm2: f64,
        vertical_inertia_cm4: f64,
        lateral_inertia_cm4: f64,
        polar_inertia_cm4: f64,
        foot_depth_mm: f64,
        foot_width_mm: f64,
        materials: &RailParams,
    ) -> Result<Self, TrackError> {
        let rail = Self {
            area: area_cm2 * 1e-4,
            vertical_bending_inertia: vertical_inertia_cm4 * 1e-8,
            lateral_bending_inertia: lateral_inertia_cm4 * 1e-8,
            polar_inertia: polar_inertia_cm4 * 1e-8,
            foot_depth: foot_depth_mm * 1e-3,
            foot_width: foot_width_mm * 1e-3,
            ..*materials
        };
        rail.validate()?;
        Ok(rail)
    }

    /// Mass per unit length ρ·A [kg/m].
    pub fn mass_per_length(&self) -> f64 {
        self.density * self.area
    }

    /// Checks every field is finite and positive.
    pub fn validate(&self) -> Result<(), TrackError> {
        positive("rail.young_modulus", self.young_modulus)?;
        positive("rail.shear_modulus", self.shear_modulus)?;
        positive("rail.density", self.density)?;
        positive("rail.area", self.area)?;
        positive(
            "rail.vertical_bending_inertia",
            self.vertical_bending_inertia,
        )?;
        positive("rail.lateral_bending_inertia", self.lateral_bending_inertia)?;
        positive("rail.polar_inertia", self.polar_inertia)?;
        positive("rail.torsional_stiffness", self.torsional_stiffness)?;
        positive(
            "rail.vertical_shear_coefficient",
            self.vertical_shear_coefficient,
        )?;
        positive(
            "rail.lateral_shear_coefficient",
            self.lateral_shear_coefficient,
        )?;
        non_negative("rail.foot_depth", self.foot_depth)?;
        non_negative("rail.foot_width", self.foot_width)
    }
}

/// Rail pad / fastener, one per rail per support.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FastenerParams {
    /// Vertical stiffness [N/m]; 40 MN/m (MODEL.md §4; Hindawi ACE 2021/8847633 Table 2).
    pub vertical_stiffness: f64,
    /// Lateral stiffness [N/m]; 15 MN/m (same sources).
    pub lateral_stiffness: f64,
    /// Vertical damping [N·s/m]; 50 kN·s/m (same sources).
    pub vertical_damping: f64,
    /// Lateral damping [N·s/m]; 50 kN·s/m (same sources).
    pub lateral_damping: f64,
    /// Length of the rail pad along the rail [m]; 0.15, a typical high-speed fastener pad (the
    /// rail seat is about as long as the 150 mm rail foot is wide; no CHN pad drawing was found).
    /// The pad force is spread uniformly over this length, which weights mode k's coupling by
    /// sinc(a_k·length/2): a point pad would leave the Timoshenko shear kink under every support,
    /// whose modal series converges only as 1/K. 0 gives point supports.
    pub pad_length: f64,
    /// Support spacing d [m]; 0.629: a CRTS I P4962 slab carries 8 fastener pairs per 4.962 m slab
    /// plus a 70 mm joint, 5.032 m / 8 (MODEL.md §4 gives "~0.63 m").
    pub spacing: f64,
}

impl Default for FastenerParams {
    fn default() -> Self {
        Self {
            vertical_stiffness: 40e6,
            lateral_stiffness: 15e6,
            vertical_damping: 50e3,
            lateral_damping: 50e3,
            pad_length: 0.15,
            spacing: 0.629,
        }
    }
}

impl FastenerParams {
    /// Checks stiffness and spacing positive, damping not negative.
    pub fn validate(&self) -> Result<(), TrackError> {
        positive("fastener.vertical_stiffness", self.vertical_stiffness)?;
        positive("fastener.lateral_stiffness", self.lateral_stiffness)?;
        non_negative("fastener.vertical_damping", self.vertical_damping)?;
        non_negative("fastener.lateral_damping", self.lateral_damping)?;
        positive("fastener.spacing", self.spacing)?;
        non_negative("fastener.pad_length", self.pad_length)?;
        if self.pad_length >= self.spacing {
            return Err(TrackError::InvalidParameter {
                name: "fastener.pad_length",
                value: self.pad_length,
                expected: "less than fastener.spacing",
            });
        }
        Ok(())
    }
}

/// Track slab (concrete plate).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SlabParams {
    /// E, Young's modulus [Pa]; 3.6e10 (MODEL.md §4).
    pub young_modulus: f64,
    /// ν, Poisson's ratio [-]; 0.2, the usual value for concrete (no slab-specific value given).
    pub poisson_ratio: f64,
    /// ρ, density [kg/m³]; 2800 (MODEL.md §4).
    pub density: f64,
    /// l, length along the track [m]; 4.962 (MODEL.md §4, CRTS I P4962).
    pub length: f64,
    /// b, width [m]; 2.5 (MODEL.md §4).
    pub width: f64,
    /// h, thickness [m]; 0.17 (MODEL.md §4).
    pub thickness: f64,
    /// Fasteners per rail on one slab [-]; 8 (P4962 slab); the slab pitch is this × spacing.
    pub fasteners_per_slab: usize,
    /// Lateral position of the rail centre lines ±y_r [m]; 0.754 = (1435 + 73)/2 mm, gauge plus
    /// one head width (head width from data/chn60_rail.json).
    pub rail_offset: f64,
    /// Cut-off frequency of the slab plate modes kept [Hz]; 600 (30 modes): 5× the rail–pad–slab
    /// resonance (115 Hz); the RMS wheel–rail force at 300 km/h moves by 0.35 % from 600 to
    /// 900 Hz and 0.3 % from 600 to 1000 Hz (test `raising_the_cut_offs_…`).
    pub cutoff_frequency: f64,
}

impl Default for SlabParams {
    fn default() -> Self {
        Self {
            young_modulus: 3.6e10,
            poisson_ratio: 0.2,
            density: 2800.0,
            length: 4.962,
            width: 2.5,
            thickness: 0.17,
            fasteners_per_slab: 8,
            rail_offset: 0.754,
            cutoff_frequency: 600.0,
        }
    }
}

impl SlabParams {
    /// Mass of one slab [kg].
    pub fn mass(&self) -> f64 {
        self.density * self.length * self.width * self.thickness
    }

    /// D = E·h³/(12(1 − ν²)), plate bending stiffness [N·m].
    pub fn bending_stiffness(&self) -> f64 {
        let h = self.thickness;
        self.young_modulus * h * h * h / (12.0 * (1.0 - self.poisson_ratio * self.poisson_ratio))
    }

    /// Checks dimensions and materials.
    pub fn validate(&self) -> Result<(), TrackError> {
        positive("slab.young_modulus", self.young_modulus)?;
        if !(self.poisson_ratio.is_finite() && (0.0..0.5).contains(&self.poisson_ratio)) {
            return Err(TrackError::InvalidParameter {
                name: "slab.poisson_ratio",
                value: self.poisson_ratio,
                expected: "a value in [0, 0.5)",
            });
        }
        positive("slab.density", self.density)?;
        positive("slab.length", self.length)?;
        positive("slab.width", self.width)?;
        positive("slab.thickness", self.thickness)?;
        positive("slab.cutoff_frequency", self.cutoff_frequency)?;
        if self.fasteners_per_slab == 0 {
            return Err(TrackError::InvalidParameter {
                name: "slab.fasteners_per_slab",
                value: 0.0,
                expected: "at least 1",
            });
        }
        if !(self.rail_offset.is_finite()
            && self.rail_offset > 0.0
            && self.rail_offset < 0.5 * self.width)
        {
            return Err(TrackError::InvalidParameter {
                name: "slab.rail_offset",
                value: self.rail_offset,
                expected: "a value in (0, width/2) m",
            });
        }
        Ok(())
    }
}

/// CA-mortar layer under the slab.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MortarParams {
    /// Equivalent vertical stiffness per rail seat [N/m]; 240 MN/m (MODEL.md §4; Hindawi ACE
    /// 2021/8847633 Table 2). Read as one spring under each rail seat (2 × 8 per slab), smeared
    /// uniformly over the slab area (3.1e8 N/m³), which keeps the plate modes uncoupled.
    pub vertical_stiffness: f64,
    /// Equivalent lateral stiffness per rail seat [N/m]; 65 MN/m (same sources, same reading).
    pub lateral_stiffness: f64,
    /// Equivalent vertical damping per rail seat [N·s/m]; 54 kN·s/m (same sources).
    pub vertical_damping: f64,
    /// Equivalent lateral damping per rail seat [N·s/m]; 31 kN·s/m (same sources).
    pub lateral_damping: f64,
}

impl Default for MortarParams {
    fn default() -> Self {
        Self {
            vertical_stiffness: 240e6,
            lateral_stiffness: 65e6,
            vertical_damping: 54e3,
            lateral_damping: 31e3,
        }
    }
}

impl MortarParams {
    /// Checks stiffness positive and damping not negative.
    pub fn validate(&self) -> Result<(), TrackError> {
        positive("mortar.vertical_stiffness", self.vertical_stiffness)?;
        positive("mortar.lateral_stiffness", self.lateral_stiffness)?;
        non_negative("mortar.vertical_damping", self.vertical_damping)?;
        non_negative("mortar.lateral_damping", self.lateral_damping)
    }
}

/// Track window and modal truncation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindowParams {
    /// N, supports per rail in the window (a power of two, a multiple of fasteners_per_slab) [-];
    /// 64 → L = 40.3 m. The car's outer wheelsets sit ±10 m from its centre and the window
    /// centre follows the car within half a slab pitch (2.5 m), so every wheel stays ≥ 7.6 m
    /// (≥ 9 decay lengths 1/β = 0.80 m of the rail on its pads, static end effect e^{−9.5} ≈
    /// 1e-4) from either simply supported end. Measured against a 161-m window (N = 256), a
    /// wheel at the outer-wheelset position (+10 m and −10 m, the worst) at 300 km/h changes by
    /// at most: RMS wheel–rail force 0.02 % smooth / 0.09 % irregular, peak force 0.75 % /
    /// 0.61 %, RMS rail displacement under the wheel 0.00 %, peak fastener force 0.01 % /
    /// 0.07 % (test `a_forty_metre_window_is_long_enough_for_the_outer_wheelsets`; irregular =
    /// the broadband 0.1 mm RMS test profile, 14 Hz–2.8 kHz). 128 (80.5 m, the previous default)
    /// costs twice as much per substep for changes below 0.1 %.
    pub support_count: usize,
    /// Cut-off frequency of the rail modes [Hz]; 2000 (issue 5: ≥ 2 kHz, above the pinned–pinned
    /// frequency ≈ 1.1 kHz).
    pub rail_cutoff_frequency: f64,
    /// Least number of modes per support in the vertical rail fields (q_w, p_w; the lateral and
    /// torsion fields have their own floors below) [-]; 4.5, i.e. the shortest modal
    /// half-wavelength L/K is 0.22·d. The deflection between two supports (the stiffness
    /// variation a wheel feels at the support-passing frequency) and the rail's local shape under
    /// each pad converge only there: 2 kHz alone gives K ≈ 1.5·N and a mid-span-minus-support
    /// static deflection 10× too small. Measured (study `convergence_of_what_users_look_at`, one
    /// wheel at 300 km/h, against 6 modes per support; smooth track / broadband irregular track):
    ///
    /// | modes/support | RMS force        | peak force        | RMS rail displ. | peak fastener |
    /// |---------------|------------------|-------------------|-----------------|---------------|
    /// | 0 (2 kHz: 1.5)| −73 % / +0.6 %   | −67 % / +4.3 %    | −1.5 % / −1.5 % | −1.9 % / −1.4 % |
    /// | 2.5           | −5.3 % / +0.08 % | −12 % / −0.46 %   | −0.5 % / −0.5 % | −0.8 % / −0.7 % |
    /// | 3.0           | −3.5 % / +0.06 % | −11 % / −0.36 %   | −0.35 % / −0.35 %| −0.6 % / −0.5 % |
    /// | 3.5           | −3.2 % / +0.04 % | −10 % / −0.34 %   | −0.25 % / −0.25 %| −0.4 % / −0.35 %|
    /// | 4.5           | −0.5 % / +0.01 % | −2.4 % / −0.02 %  | −0.10 % / −0.10 %| −0.12 % / −0.10 %|
    ///
    /// (smooth-track RMS 645 N and peak 1149 N at 6/support are the support-passing force alone;
    /// irregular-track RMS 12.9 kN). Only 4.5 keeps the smooth-track RMS within 2 %, so the floor
    /// stays; fewer modes would need a quasi-static correction of the truncated modes at the pads
    /// and under the wheels (not implemented). Each field gets the larger of this count and the
    /// cut-off frequency's; the cost per substep grows about linearly with it.
    pub modes_per_support: f64,
    /// Least number of modes per support in the lateral bending fields (q_v, p_v) [-]; 3.5.
    /// (`modes_per_support` above is the floor of the two vertical fields.) Chosen from the study
    /// `convergence_of_lateral_quantities`: a wheel pressed outward by 10 kN on a linear lateral
    /// contact (5e7 N/m with the creep damping f22/v) at 300 km/h in the default 40-m window,
    /// against 6 modes per support in the lateral and torsion fields; smooth track / broadband
    /// vertical profile / vertical plus alignment (both 0.1 mm RMS), torsion floor at 4.5:
    ///
    /// | lateral floor | RMS F_y                 | peak F_y               | RMS v under wheel      | RMS roll               | peak lat. fastener     |
    /// |---------------|-------------------------|------------------------|------------------------|------------------------|------------------------|
    /// | 4.5 (K 288)   | −0.05 / +0.21 / −0.01 % | −2.2 / +0.07 / +0.13 % | +0.18 / −0.08 / −0.03 %| −0.21 / −0.44 / −0.32 %| −0.01 / −0.28 / −0.11 %|
    /// | 3.5 (K 224)   | −0.24 / +0.11 / +0.01 % | −0.94 / −0.34 / +0.01 %| −0.35 / −0.46 / −0.04 %| −0.56 / −0.68 / −0.29 %| −0.11 / −0.33 / −0.06 %|
    /// | 3.0 (K 192)   | −0.36 / +0.03 / +0.01 % | −1.4 / −0.29 / +0.06 % | −0.39 / −0.49 / −0.07 %| −0.56 / −0.70 / −0.29 %| −0.17 / −0.31 / −0.01 %|
    /// | 2.5 (K 160)   | −0.49 / −0.09 / −0.01 % | −2.1 / −0.11 / −0.18 % | −0.34 / −0.49 / −0.12 %| −0.41 / −0.63 / −0.29 %| −0.28 / −0.27 / +0.01 %|
    /// | 0 (2 kHz: 136)| +0.23 / +0.34 / −0.05 % | −3.4 / −0.36 / +0.08 % | +0.69 / +0.19 / −0.27 %| +0.55 / −0.09 / −0.34 %| −0.32 / −0.45 / −0.20 %|
    ///
    /// (at 6/support: RMS F_y 146 / 336 / 1573 N, peak 293 / 1136 / 4345 N about the 10 kN mean;
    /// the vertical force does not depend on these floors, the pads do not couple the planes).
    /// 3.5 is the lowest floor with every quantity within 1 %; the smooth-track peak, a single
    /// extreme of the support-passing fluctuation, is the one that limits it. Each lateral field
    /// gets the larger of this count and the cut-off frequency's. Missing in a serialized
    /// parameter set (older FMU states): the default.
    #[serde(default = "default_lateral_modes_per_support")]
    pub lateral_modes_per_support: f64,
    /// Least number of modes per support in the torsion field (r) [-]; 4.5, as the vertical:
    /// the same study with the lateral floor at 4.5 and the torsion floor at 3.5 (K 224) moves
    /// the peak lateral force by −7.3 % on smooth track and +2.7 % on the vertical profile, and
    /// the cut-off's own 197 modes (3.08/support) by −7.8 % / +1.6 % and the RMS roll by −1.1 %;
    /// the pad's roll stiffness under every support makes the torsion field's support-passing
    /// shape as demanding as the vertical one. Missing in a serialized parameter set: the default.
    #[serde(default = "default_torsion_modes_per_support")]
    pub torsion_modes_per_support: f64,
    /// Maximum number of wheel–rail contacts per substep [-]; 16 (4 wheelsets × 2 rails, ×2 spare
    /// for two-point contact).
    pub max_contacts: usize,
}

impl Default for WindowParams {
    fn default() -> Self {
        Self {
            support_count: 64,
            rail_cutoff_frequency: 2000.0,
            modes_per_support: 4.5,
            lateral_modes_per_support: LATERAL_MODES_PER_SUPPORT,
            torsion_modes_per_support: TORSION_MODES_PER_SUPPORT,
            max_contacts: 16,
        }
    }
}

/// Default [`WindowParams::lateral_modes_per_support`] [-] (the study is in its docs).
pub const LATERAL_MODES_PER_SUPPORT: f64 = 3.5;

/// Default [`WindowParams::torsion_modes_per_support`] [-] (see its docs).
pub const TORSION_MODES_PER_SUPPORT: f64 = 4.5;

fn default_lateral_modes_per_support() -> f64 {
    LATERAL_MODES_PER_SUPPORT
}

fn default_torsion_modes_per_support() -> f64 {
    TORSION_MODES_PER_SUPPORT
}

/// The whole track's parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrackParams {
    /// Rail (both rails).
    pub rail: RailParams,
    /// Fastener (rail pad) at every support.
    pub fastener: FastenerParams,
    /// Slab.
    pub slab: SlabParams,
    /// CA mortar.
    pub mortar: MortarParams,
    /// Window and truncation.
    pub window: WindowParams,
}

impl TrackParams {
    /// Checks every part and their compatibility (slab fits its pitch, window holds whole slabs).
    pub fn validate(&self) -> Result<(), TrackError> {
        self.rail.validate()?;
        self.fastener.validate()?;
        self.slab.validate()?;
        self.mortar.validate()?;
        positive(
            "window.rail_cutoff_frequency",
            self.window.rail_cutoff_frequency,
        )?;
        for (name, value) in [
            ("window.modes_per_support", self.window.modes_per_support),
            (
                "window.lateral_modes_per_support",
                self.window.lateral_modes_per_support,
            ),
            (
                "window.torsion_modes_per_support",
                self.window.torsion_modes_per_support,
            ),
        ] {
            if !(value.is_finite() && (0.0..=16.0).contains(&value)) {
                return Err(TrackError::InvalidParameter {
                    name,
                    value,
                    expected: "a value in [0, 16]",
                });
            }
        }
        let n = self.window.support_count;
        let per_slab = self.slab.fasteners_per_slab;
        if n < 2 || !n.is_power_of_two() || !n.is_multiple_of(per_slab) || n / per_slab < 2 {
            return Err(TrackError::InvalidParameter {
                name: "window.support_count",
                value: n as f64,
                expected: "a power of two holding at least two whole slabs (a multiple of slab.fasteners_per_slab)",
            });
        }
        if self.window.max_contacts == 0 || self.window.max_contacts > 64 {
            return Err(TrackError::InvalidParameter {
                name: "window.max_contacts",
                value: self.window.max_contacts as f64,
                expected: "between 1 and 64",
            });
        }
        let pitch = per_slab as f64 * self.fastener.spacing;
        if self.slab.length > pitch {
            return Err(TrackError::InvalidParameter {
                name: "slab.length",
                value: self.slab.length,
                expected: "at most fasteners_per_slab × fastener.spacing (the slab pitch)",
            });
        }
        // Every seat must lie on its slab: the outer seats sit d/2 inside the pitch.
        let overhang = 0.5 * (pitch - self.slab.length);
        if overhang >= 0.5 * self.fastener.spacing {
            return Err(TrackError::InvalidParameter {
                name: "slab.length",
                value: self.slab.length,
                expected: "long enough that the outer fasteners lie on the slab",
            });
        }
        Ok(())
    }
}
