//! Oracle tests of the bearing module: Stribeck/Harris load distribution, the ISO/TS 16281
//! ball example, symmetry and conservation laws. Tests may unwrap (project rule).
#![allow(clippy::unwrap_used)]

use super::*;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

const DEGREE: f64 = PI / 180.0;

/// A steel bearing of the given kind for tests.
fn geometry(kind: BearingKind, element_count: usize, clearance: f64) -> BearingGeometry {
    let [tapered, _, cylindrical, _, four_point] = default_drive_unit_bearings();
    let mut geometry = match kind {
        BearingKind::TaperedRoller => tapered,
        BearingKind::CylindricalRoller => cylindrical,
        BearingKind::FourPointContactBall => four_point,
    };
    geometry.element_count = element_count;
    geometry.radial_clearance = clearance;
    // Keep the elements on the pitch circle for large Z in the many-element tests.
    let max_diameter = 0.9 * PI * geometry.pitch_diameter / element_count as f64;
    geometry.element_diameter = geometry.element_diameter.min(max_diameter);
    geometry
}

/// Radial force [N] along +Z carried at a radial shaft deflection `dz` [m], by a second
/// method: direct `sin_cos` per element and `powf`, overlap (dz·sin θ − g)·cos α, and
/// `contacts_per_element` equal contacts (2 for the FPCB at d_y = 0).
fn direct_radial_force(
    bearing: &RollingBearing,
    clearance: f64,
    cage_angle: f64,
    dz: f64,
    contacts_per_element: f64,
) -> f64 {
    let count = bearing.element_count();
    let cos_alpha = bearing.cos_contact_angle();
    (0..count)
        .map(|j| {
            let (sin, _) = (cage_angle + TAU * j as f64 / count as f64).sin_cos();
            let overlap = (dz * sin - clearance) * cos_alpha;
            if overlap > 0.0 {
                contacts_per_element
                    * bearing.contact_stiffness()
                    * overlap.powf(bearing.exponent())
                    * cos_alpha
                    * sin
            } else {
                0.0
            }
        })
        .sum()
}

/// Bisection for the deflection that carries `radial_force` (the function is monotonic).
fn solve_deflection(mut force_at: impl FnMut(f64) -> f64, radial_force: f64) -> f64 {
    let (mut low, mut high) = (0.0, 1e-3);
    for _ in 0..200 {
        let middle = 0.5 * (low + high);
        if force_at(middle) < radial_force {
            low = middle;
        } else {
            high = middle;
        }
    }
    0.5 * (low + high)
}

/// Sjövall's radial integral J_r(ε) = (1/2π)∫ [1 − (1 − cos ψ)/(2ε)]^n cos ψ dψ over the load
/// zone (Harris, Rolling Bearing Analysis, §7: F_r = Z·Q_max·J_r(ε)·cos α), by composite
/// Simpson on [−ψ_l, ψ_l], cos ψ_l = 1 − 2ε (ε ≤ 0.5). An independent quadrature.
fn radial_integral(epsilon: f64, n: f64) -> f64 {
    let limit = (1.0 - 2.0 * epsilon).acos();
    let intervals = 20_000;
    let step = 2.0 * limit / intervals as f64;
    let integrand = |psi: f64| {
        let load = 1.0 - (1.0 - psi.cos()) / (2.0 * epsilon);
        load.max(0.0).powf(n) * psi.cos()
    };
    let mut sum = integrand(-limit) + integrand(limit);
    for i in 1..intervals {
        let weight = if i % 2 == 1 { 4.0 } else { 2.0 };
        sum += weight * integrand(-limit + i as f64 * step);
    }
    sum * step / 3.0 / TAU
}

/// Oracle: the Simpson quadrature of J_r reproduces Harris's printed table (Harris,
/// Rolling Bearing Analysis, Table "J_r(ε) for point and line contact", n = 1.5 and 1.1),
/// four printed digits, so tolerance 1e-4 absolute. This validates the quadrature used as
/// the oracle below. Harris's line-contact column uses n = 1.1; the model uses p = 10/9.
#[test]
fn radial_integral_reproduces_harris_table() {
    let point = [
        (0.1, 0.1156),
        (0.2, 0.1590),
        (0.3, 0.1892),
        (0.4, 0.2117),
        (0.5, 0.2288),
    ];
    let line = [
        (0.1, 0.1268),
        (0.2, 0.1736),
        (0.3, 0.2055),
        (0.4, 0.2286),
        (0.5, 0.2453),
    ];
    for (epsilon, table) in point {
        let value = radial_integral(epsilon, 1.5);
        assert!(
            (value - table).abs() < 1e-4,
            "point ε={epsilon}: {value} vs {table}"
        );
    }
    for (epsilon, table) in line {
        let value = radial_integral(epsilon, 1.1);
        assert!(
            (value - table).abs() < 1e-4,
            "line ε={epsilon}: {value} vs {table}"
        );
    }
}

/// Oracle: Stribeck's many-element limit Q_max·Z·cos α/F_r = 1/J_r(0.5) = 4.37 (point
/// contact) and 4.08 (line contact) at zero clearance (Harris, Rolling Bearing Analysis §7;
/// Stribeck 1901). The deflection carrying F_r is found by bisection on a direct sum
/// (second method), then `evaluate` gives Q_max. Element on the load line (Stribeck's
/// configuration). Tolerance 1 % for Z ≥ 16: the finite-Z sum vs the integral differs by
/// < 0.1 % here (the load law is C², the trapezoid sum converges fast).
#[test]
fn stribeck_constant_at_zero_clearance() {
    let radial_force = 20_000.0;
    for (kind, stribeck) in [
        (BearingKind::CylindricalRoller, 4.08),
        (BearingKind::TaperedRoller, 4.08),
        (BearingKind::FourPointContactBall, 4.37),
    ] {
        for element_count in [16, 20, 40] {
            let bearing = RollingBearing::new(&geometry(kind, element_count, 0.0)).unwrap();
            let contacts = if kind == BearingKind::FourPointContactBall {
                2.0
            } else {
                1.0
            };
            let cage = FRAC_PI_2; // element 1 at +Z, on the load line
            let dz = solve_deflection(
                |dz| direct_radial_force(&bearing, 0.0, cage, dz, contacts),
                radial_force,
            );
            let load = bearing.evaluate(
                &RingDeflection {
                    dx: 0.0,
                    dy: 0.0,
                    dz,
                },
                cage,
            );
            assert!((load.radial_force() / radial_force - 1.0).abs() < 1e-9);
            assert!(
                load.force[2] < 0.0,
                "the inner ring is pushed back towards −Z"
            );
            // Q_max per element (the FPCB's two equal contacts together).
            let element_max = contacts * load.max_element_force;
            let ratio =
                element_max * element_count as f64 * bearing.cos_contact_angle() / radial_force;
            println!("Stribeck {kind:?} Z={element_count}: {ratio:.4} vs {stribeck}");
            assert!((ratio / stribeck - 1.0).abs() < 0.01, "{kind:?} {ratio}");
        }
    }
}

/// Oracle: Harris's J_r(ε) with clearance (Sjövall integral, quadrature above). For a given
/// F_r the deflection is solved by the direct sum, ε = (1 − g/δ_r)/2 follows, and
/// Q_max = F_r/(Z·J_r(ε)·cos α) must match `evaluate`'s max element force, the loaded
/// elements must be those inside the load zone |ψ| < ψ_l. Default bearing sizes
/// (Z = 18, 34, 16), element on the load line. Tolerance 2 %: the discrete sum over the
/// few loaded elements differs from the integral by up to 1.7 % at ε ≈ 0.2 (computed).
#[test]
fn load_zone_follows_harris_radial_integral_with_clearance() {
    let clearance = 20e-6;
    for (kind, element_count) in [
        (BearingKind::CylindricalRoller, 18),
        (BearingKind::TaperedRoller, 34),
        (BearingKind::FourPointContactBall, 16),
    ] {
        let bearing = RollingBearing::new(&geometry(kind, element_count, clearance)).unwrap();
        let (contacts, n) = if kind == BearingKind::FourPointContactBall {
            (2.0, 1.5)
        } else {
            (1.0, 10.0 / 9.0)
        };
        for radial_force in [3_000.0, 10_000.0, 30_000.0, 100_000.0] {
            let cage = FRAC_PI_2;
            let dz = solve_deflection(
                |dz| direct_radial_force(&bearing, clearance, cage, dz, contacts),
                radial_force,
            );
            let epsilon = 0.5 * (1.0 - clearance / dz);
            if epsilon < 0.2 {
                continue; // fewer than ~5 loaded elements: the integral is not a fair oracle
            }
            let load = bearing.evaluate(
                &RingDeflection {
                    dx: 0.0,
                    dy: 0.0,
                    dz,
                },
                cage,
            );
            let predicted = radial_force
                / (element_count as f64
                    * radial_integral(epsilon, n)
                    * bearing.cos_contact_angle());
            let measured = contacts * load.max_element_force;
            let in_zone = (0..element_count)
                .filter(|j| (TAU * *j as f64 / element_count as f64).cos() > 1.0 - 2.0 * epsilon)
                .count();
            println!(
                "{kind:?} F_r={radial_force} ε={epsilon:.3}: Q_max {measured:.1} vs J_r {predicted:.1}, loaded {} vs zone {in_zone}",
                load.loaded_elements
            );
            assert!(
                (measured / predicted - 1.0).abs() < 0.02,
                "{kind:?} ε={epsilon}"
            );
            assert_eq!(load.loaded_elements, in_zone);
        }
    }
}

/// Oracle: averaging over the cage position turns the discrete element sum into the
/// integral exactly (each element samples the load law uniformly), so the mean of F_r over
/// one pitch equals Z·Q_0·J_r(ε)·cos α with Q_0 = K·((δ_r − g)·cos α)^p, for any ε,
/// also ε = 0.1 where only 3 rollers carry load. 256 cage positions; the periodic
/// trapezoid rule on a C¹ load law converges faster than 1/N², so 0.2 % is generous.
#[test]
fn cage_averaged_force_equals_radial_integral() {
    let clearance = 20e-6;
    for kind in [
        BearingKind::CylindricalRoller,
        BearingKind::FourPointContactBall,
    ] {
        let element_count = 16;
        let bearing = RollingBearing::new(&geometry(kind, element_count, clearance)).unwrap();
        let (contacts, n) = if kind == BearingKind::FourPointContactBall {
            (2.0, 1.5)
        } else {
            (1.0, 10.0 / 9.0)
        };
        for epsilon in [0.1, 0.2, 0.3, 0.45] {
            let dz = clearance / (1.0 - 2.0 * epsilon);
            let positions = 256;
            let mean: f64 = (0..positions)
                .map(|i| {
                    let cage = TAU / element_count as f64 * i as f64 / positions as f64;
                    -bearing
                        .evaluate(
                            &RingDeflection {
                                dx: 0.0,
                                dy: 0.0,
                                dz,
                            },
                            cage,
                        )
                        .force[2]
                })
                .sum::<f64>()
                / positions as f64;
            let cos_alpha = bearing.cos_contact_angle();
            let peak = contacts
                * bearing.contact_stiffness()
                * ((dz - clearance) * cos_alpha).powf(bearing.exponent());
            let integral = element_count as f64 * peak * radial_integral(epsilon, n) * cos_alpha;
            println!("{kind:?} ε={epsilon}: cage mean {mean:.2} vs integral {integral:.2}");
            assert!((mean / integral - 1.0).abs() < 2e-3, "{kind:?} ε={epsilon}");
        }
    }
}

/// Oracle: ISO/TS 16281 reference value for a deep-groove ball bearing (Z = 7,
/// D_w = 11.5 mm, D_pw = 43.5 mm, r_i = 0.52·D_w, r_e = 0.53·D_w, E = 210 GPa, ν = 0.3,
/// F_r = 1000 N, zero clearance): radial deflection 15.11 µm. Stiffness from this module's
/// Brewe–Hamrock per-contact K and the series law; the deflection by bisection on a direct
/// sum, with a ball on the load line and with the load line between two balls (Z = 7 is
/// coarse, so the two bracket any cage position). Tolerance 5 % (brief); measured
/// 15.03 µm and 15.19 µm (−0.5 %, +0.5 %).
#[test]
fn ball_stiffness_matches_iso_16281_example() {
    let diameter = 11.5e-3;
    let pitch = 43.5e-3;
    let gamma = diameter / pitch;
    let modulus = super::stiffness::effective_modulus(210e9, 0.3, 210e9, 0.3);
    let groove = |f: f64| f * diameter / (2.0 * f - 1.0);
    let inner = ball_contact_stiffness(0.5 * diameter * (1.0 - gamma), groove(0.52), modulus);
    let outer = ball_contact_stiffness(0.5 * diameter * (1.0 + gamma), groove(0.53), modulus);
    let stiffness = series_contact_stiffness(inner, outer, BALL_EXPONENT);
    for offset in [0.0, PI / 7.0] {
        let force_at = |deflection: f64| -> f64 {
            (0..7)
                .map(|j| {
                    let (_, cos) = (offset + TAU * j as f64 / 7.0).sin_cos();
                    let overlap = deflection * cos;
                    if overlap > 0.0 {
                        stiffness * overlap.powf(1.5) * cos
                    } else {
                        0.0
                    }
                })
                .sum()
        };
        let deflection = solve_deflection(force_at, 1000.0);
        println!(
            "ISO/TS 16281 DGBB: {:.3} µm (offset {offset:.3}) vs 15.11",
            deflection * 1e6
        );
        assert!((deflection / 15.11e-6 - 1.0).abs() < 0.05);
    }
    // The FPCB constructor uses the same per-contact law and series combination.
    let four_point = default_drive_unit_bearings()[4].clone();
    let bearing = RollingBearing::new(&four_point).unwrap();
    let d = four_point.element_diameter;
    let g = d * (35.0 * DEGREE).cos() / four_point.pitch_diameter;
    let expected = series_contact_stiffness(
        ball_contact_stiffness(0.5 * d * (1.0 - g), 0.52 * d / 0.04, modulus),
        ball_contact_stiffness(0.5 * d * (1.0 + g), 0.53 * d / 0.06, modulus),
        1.5,
    );
    assert!((bearing.contact_stiffness() / expected - 1.0).abs() < 1e-12);
}

/// Oracle: symmetry. A centred bearing (zero deflection, uniform clearance or none) carries
/// nothing: every overlap is −g·cos α ≤ 0. Exact zero expected.
#[test]
fn centred_bearing_carries_no_load() {
    for geometry in default_drive_unit_bearings() {
        for clearance in [0.0, 20e-6] {
            let mut geometry = geometry.clone();
            geometry.radial_clearance = clearance;
            let bearing = RollingBearing::new(&geometry).unwrap();
            for cage in [0.0, 0.3, 2.0] {
                let load = bearing.evaluate(&RingDeflection::default(), cage);
                assert_eq!(load.force, [0.0; 3]);
                assert_eq!(load.loaded_elements, 0);
            }
        }
    }
}

/// Oracle: the Z-fold symmetry of the bearing. Advancing the cage by one pitch relabels the
/// elements (load unchanged); rotating the deflection and the cage together by one pitch
/// rotates the force by the same angle in the X–Z plane. Tolerance 1e-9 relative: only
/// summation order and the azimuth recurrence round-off differ.
#[test]
fn element_pitch_rotation_leaves_load_unchanged() {
    for geometry in default_drive_unit_bearings() {
        let bearing = RollingBearing::new(&geometry).unwrap();
        let pitch = TAU / geometry.element_count as f64;
        let deflection = RingDeflection {
            dx: 21e-6,
            dy: 9e-6,
            dz: 47e-6,
        };
        let cage = 0.37;
        let load = bearing.evaluate(&deflection, cage);
        assert!(load.radial_force() > 1000.0);
        let shifted = bearing.evaluate(&deflection, cage + pitch);
        let scale = load.radial_force() + load.axial_force.abs();
        for k in 0..3 {
            assert!((shifted.force[k] - load.force[k]).abs() < 1e-9 * scale);
        }
        let (sin, cos) = pitch.sin_cos();
        let rotated = RingDeflection {
            dx: deflection.dx * cos - deflection.dz * sin,
            dy: deflection.dy,
            dz: deflection.dx * sin + deflection.dz * cos,
        };
        let turned = bearing.evaluate(&rotated, cage + pitch);
        let expected_x = load.force[0] * cos - load.force[2] * sin;
        let expected_z = load.force[0] * sin + load.force[2] * cos;
        assert!((turned.force[0] - expected_x).abs() < 1e-9 * scale);
        assert!((turned.force[2] - expected_z).abs() < 1e-9 * scale);
        assert!((turned.axial_force - load.axial_force).abs() < 1e-9 * scale);
        assert!((turned.max_element_force / load.max_element_force - 1.0).abs() < 1e-9);
        assert_eq!(turned.loaded_elements, load.loaded_elements);
    }
}

/// Oracle: mirror symmetry of the opposed TRB mounting (seed Eq 5, ± for TRB 1 and 2).
/// (a) For the same deflection with a radial part, the two bearings' axial forces have
/// opposite signs (each cone reacts a radial load with an axial force −s·sin α·ΣQ).
/// (b) TRB 1 at d_y equals TRB 2 at −d_y mirrored: equal and opposite axial force, same
/// radial force. (c) Pure axial: axial_sense = +1 carries d_y > 0 on all rollers equally
/// (no radial resultant) and pushes the shaft back (F_y < 0); the opposed one is unloaded.
/// Tolerance 1e-9 relative (round-off only).
#[test]
fn opposed_tapered_roller_pair_gives_opposite_axial_forces() {
    let [first, second, ..] = default_drive_unit_bearings();
    let first = RollingBearing::new(&first).unwrap();
    let second = RollingBearing::new(&second).unwrap();
    let loaded = RingDeflection {
        dx: 10e-6,
        dy: 4e-6,
        dz: 60e-6,
    };
    let (a, b) = (first.evaluate(&loaded, 0.1), second.evaluate(&loaded, 0.1));
    assert!(
        a.axial_force > 1000.0 && b.axial_force < -1000.0,
        "{a:?} {b:?}"
    );
    let mirrored = RingDeflection {
        dy: -loaded.dy,
        ..loaded
    };
    let c = second.evaluate(&mirrored, 0.1);
    assert!((a.axial_force + c.axial_force).abs() < 1e-9 * a.axial_force.abs());
    assert!((a.radial_force() - c.radial_force()).abs() < 1e-9 * a.radial_force());
    let pushed = RingDeflection {
        dx: 0.0,
        dy: 100e-6,
        dz: 0.0,
    };
    assert_eq!(first.evaluate(&pushed, 0.1).loaded_elements, 0);
    let carried = second.evaluate(&pushed, 0.1);
    assert!(carried.axial_force < -1000.0);
    assert_eq!(carried.loaded_elements, 34);
    assert!(carried.radial_force() < 1e-9 * carried.axial_force.abs());
}

/// Oracle: the FPCB's two contact directions make it carry axial load both ways with the
/// same magnitude (mirror symmetry δ_j1 ↔ δ_j2 under d_y → −d_y).
#[test]
fn four_point_ball_carries_axial_load_both_ways() {
    let bearing = RollingBearing::new(&default_drive_unit_bearings()[4]).unwrap();
    let deflection = RingDeflection {
        dx: 5e-6,
        dy: 60e-6,
        dz: 30e-6,
    };
    let forward = bearing.evaluate(&deflection, 0.2);
    let backward = bearing.evaluate(
        &RingDeflection {
            dy: -deflection.dy,
            ..deflection
        },
        0.2,
    );
    assert!(forward.axial_force < -1000.0);
    assert!(backward.axial_force > 1000.0);
    assert!((forward.axial_force + backward.axial_force).abs() < 1e-9 * forward.axial_force.abs());
    assert!(
        (forward.radial_force() - backward.radial_force()).abs() < 1e-9 * forward.radial_force()
    );
}

/// Oracle: continuity. Sweeping the cage through one pitch makes elements enter and leave
/// the load zone; Q = K·δ^p with p > 1 enters with zero slope, so the largest change between
/// neighbouring samples must halve when the step halves (a jump would not shrink). Ratio
/// bound 0.6 allows the smooth part's O(h) with some curvature.
#[test]
fn force_is_continuous_when_elements_enter_contact() {
    for geometry in default_drive_unit_bearings() {
        let bearing = RollingBearing::new(&geometry).unwrap();
        let pitch = TAU / geometry.element_count as f64;
        let deflection = RingDeflection {
            dx: 10e-6,
            dy: 3e-6,
            dz: 40e-6,
        };
        let largest_step = |samples: usize| -> f64 {
            let mut previous = bearing.evaluate(&deflection, 0.0).force;
            let mut largest: f64 = 0.0;
            for i in 1..=samples {
                let force = bearing
                    .evaluate(&deflection, pitch * i as f64 / samples as f64)
                    .force;
                for k in 0..3 {
                    largest = largest.max((force[k] - previous[k]).abs());
                }
                previous = force;
            }
            largest
        };
        let coarse = largest_step(2_000);
        let fine = largest_step(4_000);
        println!("{:?}: max step {coarse:.4} N → {fine:.4} N", geometry.kind);
        assert!(
            fine < 0.6 * coarse,
            "{:?}: {coarse} → {fine}",
            geometry.kind
        );
    }
}

/// Oracle: Newton's third law / bookkeeping. The resultant from `evaluate` (recurrence,
/// fast power law) equals −Σ Q_j·n_j over the per-contact states of `element_loads` (direct
/// `sin_cos`, `powf`), and so does the moment Σ r_m·e_j × (−Q_j n_j,y ŷ). Tolerance 1e-10
/// relative: two code paths differing only in round-off.
#[test]
fn element_forces_sum_to_resultant() {
    let mut contacts = [ElementContact::default(); 64];
    for geometry in default_drive_unit_bearings() {
        let bearing = RollingBearing::new(&geometry).unwrap();
        let deflection = RingDeflection {
            dx: -17e-6,
            dy: 12e-6,
            dz: 52e-6,
        };
        let cage = 1234.5;
        let load = bearing.evaluate(&deflection, cage);
        let count = bearing
            .element_loads(&deflection, cage, &mut contacts)
            .unwrap();
        let mut force = [0.0; 3];
        let mut moment = [0.0; 3];
        let mut largest: f64 = 0.0;
        let radius = 0.5 * geometry.pitch_diameter;
        for contact in &contacts[..count] {
            for (component, normal) in force.iter_mut().zip(contact.normal) {
                *component -= contact.force * normal;
            }
            let axial = -contact.force * contact.normal[1];
            let (sin, cos) = contact.azimuth.sin_cos();
            moment[0] -= radius * sin * axial;
            moment[2] += radius * cos * axial;
            largest = largest.max(contact.force);
        }
        let scale = load.radial_force() + load.axial_force.abs();
        for k in 0..3 {
            assert!(
                (force[k] - load.force[k]).abs() < 1e-10 * scale,
                "{:?}",
                geometry.kind
            );
            assert!((moment[k] - load.moment[k]).abs() < 1e-10 * scale * radius);
        }
        assert!((largest / load.max_element_force - 1.0).abs() < 1e-10);
    }
    let bearing = RollingBearing::new(&default_drive_unit_bearings()[4]).unwrap();
    let short = bearing.element_loads(&RingDeflection::default(), 0.0, &mut contacts[..5]);
    assert_eq!(
        short,
        Err(BearingError::BufferTooShort {
            needed: 32,
            provided: 5
        })
    );
}

/// Oracle: the contact forces derive from the elastic energy U = Σ K·δ^(p+1)/(p+1), so the
/// force on the inner ring is −∇U (a conservation law; it also fixes every sign). U from
/// `element_loads`' overlaps, gradient by central differences with h = 1e-11 m; truncation
/// O(h²·U‴) and round-off ~ε·U/h are both below 1e-6 of the force.
#[test]
fn force_is_minus_gradient_of_elastic_energy() {
    let mut contacts = [ElementContact::default(); 64];
    for geometry in default_drive_unit_bearings() {
        let bearing = RollingBearing::new(&geometry).unwrap();
        let p = bearing.exponent();
        let mut energy = |d: RingDeflection| -> f64 {
            let count = bearing.element_loads(&d, 0.4, &mut contacts).unwrap();
            contacts[..count]
                .iter()
                .map(|c| bearing.contact_stiffness() * c.overlap.max(0.0).powf(p + 1.0) / (p + 1.0))
                .sum()
        };
        let base = RingDeflection {
            dx: 14e-6,
            dy: -8e-6,
            dz: 45e-6,
        };
        let load = bearing.evaluate(&base, 0.4);
        let h = 1e-11;
        let shifted = |k: usize, sign: f64| {
            let mut d = base;
            match k {
                0 => d.dx += sign * h,
                1 => d.dy += sign * h,
                _ => d.dz += sign * h,
            }
            d
        };
        for k in 0..3 {
            let gradient = (energy(shifted(k, 1.0)) - energy(shifted(k, -1.0))) / (2.0 * h);
            let scale = load.radial_force() + load.axial_force.abs();
            assert!(
                (load.force[k] + gradient).abs() < 1e-6 * scale,
                "{:?} axis {k}: {} vs {}",
                geometry.kind,
                load.force[k],
                -gradient
            );
        }
    }
}

/// Oracle: rolling kinematics without slip. With a fixed outer ring the cage turns at
/// (1 − γ)/2 of the shaft; PORF + PIRF = Z·f_r (the rings' relative speed times Z) is a
/// classical identity; and the cage angle from integrated ring angles advances at the cage
/// frequency. Tolerance 1e-12 relative (exact arithmetic identities).
#[test]
fn pass_frequencies_follow_rolling_kinematics() {
    for geometry in default_drive_unit_bearings() {
        let bearing = RollingBearing::new(&geometry).unwrap();
        let shaft = 31.0; // Hz, ≈ 300 km/h on r_0 = 0.43 m: 83.3/(2π·0.43)
        let gamma =
            geometry.element_diameter * geometry.contact_angle.cos() / geometry.pitch_diameter;
        assert!((bearing.gamma() / gamma - 1.0).abs() < 1e-14);
        let z = geometry.element_count as f64;
        let porf = bearing.outer_race_pass_frequency(shaft);
        assert!((porf / (0.5 * z * (1.0 - gamma) * shaft) - 1.0).abs() < 1e-12);
        let sum = porf + bearing.inner_race_pass_frequency(shaft);
        assert!((sum / (z * shaft) - 1.0).abs() < 1e-12);
        let time = 0.75;
        let advance = bearing.cage_angle(TAU * shaft * time, 0.0) - bearing.cage_angle(0.0, 0.0);
        assert!((advance / (TAU * bearing.cage_frequency(shaft) * time) - 1.0).abs() < 1e-12);
        // Rotating the housing and shaft together turns the cage rigidly with them.
        let together = bearing.cage_angle(0.3, 0.3) - bearing.cage_angle(0.0, 0.0);
        assert!((together - 0.3).abs() < 1e-14);
        assert!(bearing.element_spin_frequency(shaft) > 0.0);
    }
}

/// Oracle: the error message names the field, its value and the expected range (project rule).
#[test]
fn validation_rejects_bad_parameters_with_context() {
    for geometry in default_drive_unit_bearings() {
        geometry.validate().unwrap();
    }
    let mut bad = default_drive_unit_bearings()[2].clone();
    bad.radial_clearance = -5e-6;
    let error = RollingBearing::new(&bad).unwrap_err();
    let message = error.to_string();
    assert!(message.contains("radial_clearance"), "{message}");
    assert!(message.contains("-5e-6"), "{message}");
    assert!(message.contains("[0, 1e-3] m"), "{message}");
    let mut crb_angle = default_drive_unit_bearings()[2].clone();
    crb_angle.contact_angle = 0.1;
    assert!(crb_angle
        .validate()
        .unwrap_err()
        .to_string()
        .contains("contact_angle"));
    let mut groove = default_drive_unit_bearings()[4].clone();
    groove.inner_groove_curvature_ratio = 0.5;
    assert!(groove
        .validate()
        .unwrap_err()
        .to_string()
        .contains("inner_groove"));
    let mut sense = default_drive_unit_bearings()[0].clone();
    sense.axial_sense = 0;
    assert!(sense
        .validate()
        .unwrap_err()
        .to_string()
        .contains("axial_sense"));
    let mut crowded = default_drive_unit_bearings()[2].clone();
    crowded.element_count = 40;
    assert!(crowded.validate().is_err());
    let mut nan = default_drive_unit_bearings()[0].clone();
    nan.pitch_diameter = f64::NAN;
    assert!(nan.validate().is_err());
}

/// Oracle: serde round trip is the identity, and unknown fields are refused.
#[test]
fn geometry_round_trips_through_json() {
    for geometry in default_drive_unit_bearings() {
        let text = serde_json::to_string(&geometry).unwrap();
        let back: BearingGeometry = serde_json::from_str(&text).unwrap();
        assert_eq!(back, geometry);
    }
    let text = serde_json::to_string(&default_drive_unit_bearings()[0]).unwrap();
    let extra = text.replacen('{', "{\"clearance_mm\":0.02,", 1);
    assert!(serde_json::from_str::<BearingGeometry>(&extra).is_err());
}

/// Oracle: a non-finite input must not be hidden as "no contact": the load is NaN.
#[test]
fn non_finite_input_gives_nan_load() {
    let bearing = RollingBearing::new(&default_drive_unit_bearings()[0]).unwrap();
    let load = bearing.evaluate(
        &RingDeflection {
            dx: f64::NAN,
            dy: 0.0,
            dz: 0.0,
        },
        0.0,
    );
    assert!(load.force.iter().all(|f| f.is_nan()));
    assert!(bearing
        .evaluate(&RingDeflection::default(), f64::INFINITY)
        .radial_force()
        .is_nan());
}

/// Oracle: the default set matches the sizes the spec asks for (MODEL.md §3): TRB pitch
/// circle on a 180–200 mm bore, pinion bearings on ~100 mm, clearances 10–30 µm, TRBs opposed.
#[test]
fn default_drive_unit_matches_spec_ranges() {
    let set = default_drive_unit_bearings();
    let kinds = set.each_ref().map(|g| g.kind);
    assert_eq!(
        kinds,
        [
            BearingKind::TaperedRoller,
            BearingKind::TaperedRoller,
            BearingKind::CylindricalRoller,
            BearingKind::CylindricalRoller,
            BearingKind::FourPointContactBall
        ]
    );
    assert_eq!(set[0].axial_sense, -set[1].axial_sense);
    for g in &set {
        assert!((10e-6..=30e-6).contains(&g.radial_clearance));
        let bore = g.pitch_diameter - 1.5 * g.element_diameter; // rough bore estimate
        let band = if g.kind == BearingKind::TaperedRoller {
            170e-3..=210e-3
        } else {
            90e-3..=125e-3
        };
        assert!(band.contains(&bore), "{:?} bore ≈ {bore}", g.kind);
    }
}

/// Oracle: [`RollingBearing::element_loads`], the reference formula as a second method
/// (direct `sin_cos` of every azimuth θ_c + 2πj/Z, overlap (d·e_j − g)·cos α ± d_y·sin α and
/// `powf` per contact), **element by element**: for every element j of every default bearing,
/// at four cage angles (up to 2000 rad) and five overlaps, the ring deflection points at θ_j
/// with a depth that loads element j alone (its neighbours at ±2π/Z stay clear when
/// δ < g·cos α·(1/cos(2π/Z) − 1)), so the fast path's resultant is that one element's force
/// −Q_j·n_j and its largest element force is Q_j. For the FPCB also with an axial shift that
/// loads only the + direction (δ₊ = a, radial part 0). Tolerance 1e-12 relative to the
/// element's force (ΣQ of its contacts) on each force component, and to Q on the largest
/// contact force: the two methods round differently (the cage rotation and the phases,
/// U·cos φ + W·sin φ + c against d·e_j − g, the lane ninth root against `powf` with the
/// rounded exponent 10/9). Two round-offs are amplified and bounded by the set-up: the overlap
/// is a difference of numbers ~g, so its relative round-off is ~ε·g/δ (the overlaps start at
/// 1e-3·g: ≲ 3e-13 with the exponent), and the reference's azimuth θ_c + 2πj/Z is rounded to
/// ½ ulp(θ_c), which turns the force by that angle (≤ 2.3e-13 rad at 2000 rad; at 1e4 rad it
/// would be 9e-13 alone). Measured worst printed.
#[test]
fn each_element_alone_matches_the_reference_formula() {
    let mut contacts = vec![ElementContact::default(); 400];
    let mut worst: f64 = 0.0;
    let mut compared = 0;
    for geometry in default_drive_unit_bearings() {
        let bearing = RollingBearing::new(&geometry).unwrap();
        let z = geometry.element_count;
        let g = geometry.radial_clearance;
        assert!(g > 0.0, "the isolation needs a clearance");
        let cos_alpha = bearing.cos_contact_angle();
        let sin_alpha = (1.0 - cos_alpha * cos_alpha).sqrt();
        let step = TAU / z as f64;
        let limit = g * cos_alpha * (1.0 / step.cos() - 1.0);
        let axial_cases: &[bool] = match geometry.kind {
            BearingKind::FourPointContactBall => &[false, true],
            _ => &[false],
        };
        for &cage in &[0.0, 0.37, 123.456, 2000.1] {
            for j in 0..z {
                let theta = cage + step * j as f64;
                let (sin, cos) = theta.sin_cos();
                for k in 0..5 {
                    let low = 1e-3 * g;
                    let delta = low * (0.9 * limit / low).powf(k as f64 / 4.0);
                    for &axial in axial_cases {
                        // Radial depth δ/cos α beyond g, or (axial) radial part 0 and
                        // a = d_y·sin α = δ: then δ₊ = δ and δ₋ = −δ.
                        let (radius, dy) = if axial {
                            (g, delta / sin_alpha)
                        } else {
                            (g + delta / cos_alpha, 0.0)
                        };
                        let d = RingDeflection {
                            dx: radius * cos,
                            dy,
                            dz: radius * sin,
                        };
                        let load = bearing.evaluate(&d, cage);
                        let n = bearing.element_loads(&d, cage, &mut contacts).unwrap();
                        let per_element = n / z;
                        let mut force = [0.0; 3];
                        let (mut largest, mut element_total): (f64, f64) = (0.0, 0.0);
                        for (index, c) in contacts[..n].iter().enumerate() {
                            if c.force > 0.0 {
                                assert_eq!(index / per_element, j, "{:?}", geometry.kind);
                            }
                            for (f, n) in force.iter_mut().zip(c.normal) {
                                *f -= c.force * n;
                            }
                            largest = largest.max(c.force);
                            element_total += c.force;
                        }
                        assert!(largest > 0.0);
                        assert_eq!(load.loaded_elements, 1, "{:?} j = {j}", geometry.kind);
                        let mut errors = vec![(load.max_element_force - largest).abs() / largest];
                        for (got, want) in load.force.iter().zip(force) {
                            errors.push((got - want).abs() / element_total);
                        }
                        for error in errors {
                            worst = worst.max(error);
                            assert!(
                                error < 1e-12,
                                "{:?} j = {j} δ = {delta:e} axial {axial}: {error:e}",
                                geometry.kind
                            );
                        }
                        compared += 1;
                    }
                }
            }
        }
    }
    println!("{compared} single-element loads, worst relative error vs the reference {worst:e}");
}
