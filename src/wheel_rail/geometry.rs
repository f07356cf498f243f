//! Constant-conicity wheelset/track contact geometry (MODEL.md §5), a **placeholder** for the
//! profile-based contact tables (S1002/LMA on 60E1/CHN60, tabulated against lateral
//! displacement and roll) that will replace it.
//!
//! Frame: X forward, Y to the right, Z down (module doc of `wheel_rail`). The right wheel/rail
//! is at +Y. Each wheel is a cone of equivalent conicity λ about its nominal rolling radius r₀,
//! touching its rail at one point at lateral distance e₀ from the wheelset centre:
//!
//! - rolling radii r_R = r₀ + λ(y_w − y_rail,R), r_L = r₀ − λ(y_w − y_rail,L);
//! - contact angles δ_R = δ₀ + ε(y_w − y_rail,R), δ_L = δ₀ − ε(y_w − y_rail,L), both measured
//!   so that the normal force on each wheel leans towards the track centre (ε = 0 by default:
//!   Wickens' straight cone on a knife-edge rail, no gravitational stiffness);
//! - a flange spring: beyond a flange clearance d_f the wheelset meets a piecewise-linear
//!   lateral spring k_f per side (Zhai-style clearance spring), so a large excursion is bounded.
//!
//! What the profile tables will add: contact-point jumps, varying contact angle and curvatures
//! (hence a varying Hertz ellipse), two-point contact, and the wheelset roll from geometry.

use super::creep::CreepForces;
use super::creep::Creepages;
use super::{require_non_negative, require_positive, WheelRailError};
use serde::{Deserialize, Serialize};

/// Parameters of the constant-conicity geometry. All lengths in m, angles in rad.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ConstantConicityGeometry {
    /// r₀, nominal rolling radius [m].
    pub nominal_rolling_radius: f64,
    /// λ, equivalent conicity [-].
    pub equivalent_conicity: f64,
    /// δ₀, contact angle in the centred position [rad].
    pub contact_angle: f64,
    /// ε, contact-angle change per lateral displacement [rad/m].
    pub contact_angle_gradient: f64,
    /// e₀, half the lateral distance between the two nominal contact points [m].
    pub half_contact_distance: f64,
    /// d_f, lateral wheelset displacement relative to a rail at which the flange touches [m].
    pub flange_clearance: f64,
    /// k_f, lateral stiffness of the flange contact beyond the clearance [N/m].
    pub flange_stiffness: f64,
}

/// e₀ from the Chinese wheelset: taping lines at flange-back/2 + 70 mm (SOURCES.md §1, §5),
/// flange-back distance 1353 mm (the value used for LMA in SOURCES.md §5): (1353/2 + 70) mm
/// = 746.5 mm, i.e. the 1493 mm contact-point spacing of Chinese standard-gauge models.
pub const CHINESE_HALF_CONTACT_DISTANCE_MM: f64 = 1353.0 / 2.0 + 70.0;

/// Millimetre to metre, the one catalogue-unit conversion of this file.
pub const METRES_PER_MILLIMETRE: f64 = 1e-3;

impl Default for ConstantConicityGeometry {
    /// CRH380A-type wheelset with LMA wheels on standard-gauge track.
    ///
    /// - r₀ = 0.43 m: MODEL.md §3 (wheel radius).
    /// - λ = 0.03: the computed equivalent conicity of LMA on 60E1 at 1:40, gauge 1435 mm,
    ///   flange-back 1353 mm, amplitude 3 mm (SOURCES.md §5, indicative; no CHN60 head exists).
    /// - δ₀ = atan(1/40): the LMA tread is exactly 1:40 around the taping line (SOURCES.md §2).
    /// - ε = 0: straight-cone idealisation (see module doc).
    /// - e₀ = 0.7465 m: [`CHINESE_HALF_CONTACT_DISTANCE_MM`].
    /// - d_f = 8.1 mm: free lateral play (gauge − flange-back − 2·flange thickness)/2 =
    ///   (1435 − 1353 − 2·32.9)/2 mm, with the LMA flange thickness 32.9 mm (SOURCES.md §2).
    /// - k_f = 1.2e9 N/m: the tangent stiffness of Zhai's Hertz law at a 70 kN wheel load,
    ///   1.5·P^(1/3)/G = 1.19e9 N/m with G = 5.18e-8 m/N^(2/3) (conical tread, R = 0.43 m,
    ///   test `zhai_constant_against_hand_values_and_hertz`): the flange is a
    ///   local Hertz contact in series with the flexible rail of the track model, which supplies
    ///   the lateral compliance. With a rigid track, lower it (e.g. to the rail-pad lateral stiffness).
    fn default() -> Self {
        ConstantConicityGeometry {
            nominal_rolling_radius: 0.43,
            equivalent_conicity: 0.03,
            contact_angle: (1.0_f64 / 40.0).atan(),
            contact_angle_gradient: 0.0,
            half_contact_distance: CHINESE_HALF_CONTACT_DISTANCE_MM * METRES_PER_MILLIMETRE,
            flange_clearance: 8.1e-3,
            flange_stiffness: 1.2e9,
        }
    }
}

/// Side of the track.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    /// Left rail, at −Y.
    Left,
    /// Right rail, at +Y.
    Right,
}

impl Side {
    /// +1 for the right side, −1 for the left (the sign of its lateral position).
    #[inline]
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => -1.0,
            Side::Right => 1.0,
        }
    }
}

/// Contact geometry of one wheel on its rail.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelContact {
    /// Which wheel.
    pub side: Side,
    /// Rolling radius r [m].
    pub rolling_radius: f64,
    /// Contact angle δ [rad], positive when the normal force on the wheel points towards the
    /// track centre.
    pub contact_angle: f64,
    /// Lateral position of the contact point relative to the wheelset centre (±e₀) [m].
    pub lateral_offset: f64,
    /// Lateral flange force on the wheelset along Y [N] (the rail gets the opposite).
    pub flange_force: f64,
}

/// Kinematic state of a wheelset and of the two rail heads, relative to the track frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WheelsetKinematics {
    /// V, forward speed of the track frame [m/s].
    pub forward_speed: f64,
    /// Ẋ_w, longitudinal velocity of the wheelset relative to the track frame [m/s].
    pub longitudinal_velocity: f64,
    /// Y_w, lateral displacement of the wheelset centre [m].
    pub lateral_displacement: f64,
    /// Ẏ_w, lateral velocity [m/s].
    pub lateral_velocity: f64,
    /// ψ_w, yaw angle (about Z down; positive turns the nose to the right) [rad].
    pub yaw: f64,
    /// ψ̇_w, yaw rate [rad/s].
    pub yaw_rate: f64,
    /// φ̇_w, roll rate (about X) [rad/s].
    pub roll_rate: f64,
    /// β̇_w, spin rate about the axle (+Y) [rad/s]; forward rolling without slip is −V/r₀.
    pub spin_rate: f64,
    /// Lateral displacement of the left and right rail heads (rail deflection + alignment) [m].
    pub rail_lateral_displacement: [f64; 2],
    /// Lateral velocity of the left and right rail heads [m/s].
    pub rail_lateral_velocity: [f64; 2],
}

impl ConstantConicityGeometry {
    /// Checks every parameter (all ≥ 0; r₀ and e₀ > 0).
    pub fn validated(self) -> Result<Self, WheelRailError> {
        require_positive("nominal_rolling_radius", self.nominal_rolling_radius)?;
        require_non_negative("equivalent_conicity", self.equivalent_conicity)?;
        require_non_negative("contact_angle", self.contact_angle)?;
        require_non_negative("contact_angle_gradient", self.contact_angle_gradient)?;
        require_positive("half_contact_distance", self.half_contact_distance)?;
        require_non_negative("flange_clearance", self.flange_clearance)?;
        require_non_negative("flange_stiffness", self.flange_stiffness)?;
        Ok(self)
    }

    /// Geometry of one wheel for wheelset lateral displacement y_w [m] and the lateral
    /// displacement of that wheel's rail y_rail [m]. No allocation.
    #[inline]
    pub fn wheel_contact(
        &self,
        side: Side,
        lateral_displacement: f64,
        rail_lateral: f64,
    ) -> WheelContact {
        let sign = side.sign();
        let relative = lateral_displacement - rail_lateral;
        // Towards the flange of this wheel is +relative for the right wheel, −relative for the left.
        let towards_flange = sign * relative;
        let overlap = towards_flange - self.flange_clearance;
        let flange_force = if overlap > 0.0 {
            -sign * self.flange_stiffness * overlap
        } else {
            0.0
        };
        WheelContact {
            side,
            rolling_radius: self.nominal_rolling_radius + self.equivalent_conicity * towards_flange,
            contact_angle: self.contact_angle + self.contact_angle_gradient * towards_flange,
            lateral_offset: sign * self.half_contact_distance,
            flange_force,
        }
    }

    /// Both wheels, left first, for the given kinematic state.
    #[inline]
    pub fn wheelset_contacts(&self, state: &WheelsetKinematics) -> [WheelContact; 2] {
        [
            self.wheel_contact(
                Side::Left,
                state.lateral_displacement,
                state.rail_lateral_displacement[0],
            ),
            self.wheel_contact(
                Side::Right,
                state.lateral_displacement,
                state.rail_lateral_displacement[1],
            ),
        ]
    }

    /// Linearised creepages of one wheel (small ψ, δ; rails fixed longitudinally).
    ///
    /// The wheel's material point at the contact sits at ρ = (−side·e₀ψ, side·e₀, r) from the
    /// wheelset centre; with ω = (φ̇ − ψβ̇, β̇, ψ̇) its velocity gives
    /// v_x = V + Ẋ_w + β̇·r − side·e₀ψ̇ and v_y = Ẏ_w − r·φ̇ + r·β̇·ψ − Ẏ_rail (second-order
    /// terms dropped), and the spin about the contact normal (into the rail) is
    /// ω_n = ψ̇·cos δ + side·β̇·sin δ. Each is divided by max(|V|, minimum_rolling_speed).
    /// Pure rolling on the centre line leaves only the cone spin φ = −side·sin δ/r₀.
    #[inline]
    pub fn creepages(
        &self,
        contact: &WheelContact,
        state: &WheelsetKinematics,
        minimum_rolling_speed: f64,
    ) -> Creepages {
        let angle = contact.contact_angle.sin_cos();
        self.creepages_at(contact, angle, state, minimum_rolling_speed)
    }

    /// [`Self::creepages`] with (sin δ, cos δ) of the contact angle already at hand.
    #[inline]
    pub fn creepages_at(
        &self,
        contact: &WheelContact,
        (sin_delta, cos_delta): (f64, f64),
        state: &WheelsetKinematics,
        minimum_rolling_speed: f64,
    ) -> Creepages {
        let sign = contact.side.sign();
        let rail_index = match contact.side {
            Side::Left => 0,
            Side::Right => 1,
        };
        let speed = state
            .forward_speed
            .abs()
            .max(minimum_rolling_speed.abs())
            .max(1e-12);
        let r = contact.rolling_radius;
        let longitudinal = state.forward_speed + state.longitudinal_velocity + state.spin_rate * r
            - sign * self.half_contact_distance * state.yaw_rate;
        let rail_velocity = state
            .rail_lateral_velocity
            .get(rail_index)
            .copied()
            .unwrap_or(0.0);
        let lateral = state.lateral_velocity - r * state.roll_rate
            + r * state.spin_rate * state.yaw
            - rail_velocity;
        let spin = state.yaw_rate * cos_delta + sign * state.spin_rate * sin_delta;
        Creepages {
            longitudinal: longitudinal / speed,
            lateral: lateral / speed,
            spin: spin / speed,
        }
    }
}

/// Force and moment of one contact on the wheel, in the track frame (X, Y, Z down).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ContactLoad {
    /// Force on the wheel [N], components along X, Y, Z.
    pub force: [f64; 3],
    /// Moment on the wheel about the contact point [N·m] (the spin moment along the normal).
    pub moment: [f64; 3],
}

impl WheelContact {
    /// Resolves normal force N [N] (≥ 0, pushing the wheel out of the rail) and creep forces
    /// (contact frame) into the track frame. The flange force is not included.
    #[inline]
    pub fn load_on_wheel(&self, normal_force: f64, creep: &CreepForces) -> ContactLoad {
        self.load_on_wheel_at(normal_force, creep, self.contact_angle.sin_cos())
    }

    /// [`Self::load_on_wheel`] with (sin δ, cos δ) of the contact angle already at hand (the
    /// same values as `contact_angle.sin_cos()`, computed once per patch by the caller).
    #[inline]
    pub fn load_on_wheel_at(
        &self,
        normal_force: f64,
        creep: &CreepForces,
        (sin_delta, cos_delta): (f64, f64),
    ) -> ContactLoad {
        let sign = self.side.sign();
        // The unit contact normal n (from wheel into rail) and the contact frame's lateral axis
        // y, in the track frame.
        let n = [0.0, sign * sin_delta, cos_delta];
        let y = [0.0, cos_delta, -sign * sin_delta];
        let p = normal_force.max(0.0);
        ContactLoad {
            force: [
                creep.longitudinal,
                -p * n[1] + creep.lateral * y[1],
                -p * n[2] + creep.lateral * y[2],
            ],
            moment: [0.0, creep.spin_moment * n[1], creep.spin_moment * n[2]],
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests {
    use super::super::creep::MINIMUM_ROLLING_SPEED;
    use super::*;

    /// Oracle: unit conversion by hand, (1353/2 + 70) mm = 746.5 mm = 0.7465 m, the value
    /// the brief quotes (1493 mm contact-point spacing).
    #[test]
    fn half_contact_distance_conversion() {
        let geometry = ConstantConicityGeometry::default();
        assert!((geometry.half_contact_distance - 0.7465).abs() < 1e-12);
        assert!((2.0 * CHINESE_HALF_CONTACT_DISTANCE_MM - 1493.0).abs() < 1e-12);
        assert!(geometry.validated().is_ok());
    }

    /// Oracle: hand values of the cone and of the clearance spring. y = 3 mm, λ = 0.03:
    /// r_R = 0.43009, r_L = 0.42991 m. Flange: 10 mm on the right with d_f = 8.1 mm → overlap
    /// 1.9 mm → −2.28e6 N on the wheelset; the left wheel is free. Symmetric on the left.
    #[test]
    fn rolling_radii_and_flange_spring_by_hand() {
        let geometry = ConstantConicityGeometry::default();
        let left = geometry.wheel_contact(Side::Left, 0.003, 0.0);
        let right = geometry.wheel_contact(Side::Right, 0.003, 0.0);
        assert!((right.rolling_radius - 0.43009).abs() < 1e-12);
        assert!((left.rolling_radius - 0.42991).abs() < 1e-12);
        assert_eq!(left.flange_force, 0.0);
        assert_eq!(right.flange_force, 0.0);
        let right = geometry.wheel_contact(Side::Right, 0.010, 0.0);
        assert!((right.flange_force + 1.2e9 * 1.9e-3).abs() < 1e-3);
        let left = geometry.wheel_contact(Side::Left, -0.010, 0.0);
        assert!((left.flange_force - 1.2e9 * 1.9e-3).abs() < 1e-3);
        // Rail displacement enters as relative motion: rail moved with the wheelset → no contact.
        assert_eq!(
            geometry
                .wheel_contact(Side::Right, 0.010, 0.010)
                .flange_force,
            0.0
        );
    }

    fn rolling_state(speed: f64, r0: f64) -> WheelsetKinematics {
        WheelsetKinematics {
            forward_speed: speed,
            spin_rate: -speed / r0,
            ..WheelsetKinematics::default()
        }
    }

    /// Oracle: pure rolling on the centre line has no longitudinal or lateral creepage, and the
    /// classical cone spin φ = ∓sin δ₀/r₀ (right −, left +; Wickens' conical wheel).
    #[test]
    fn centred_pure_rolling_has_only_cone_spin() {
        let geometry = ConstantConicityGeometry::default();
        let state = rolling_state(83.333, geometry.nominal_rolling_radius);
        let [left, right] = geometry.wheelset_contacts(&state);
        let cl = geometry.creepages(&left, &state, MINIMUM_ROLLING_SPEED);
        let cr = geometry.creepages(&right, &state, MINIMUM_ROLLING_SPEED);
        let spin = geometry.contact_angle.sin() / geometry.nominal_rolling_radius;
        assert!(cl.longitudinal.abs() < 1e-14 && cr.longitudinal.abs() < 1e-14);
        assert!(cl.lateral.abs() < 1e-14 && cr.lateral.abs() < 1e-14);
        assert!((cl.spin - spin).abs() < 1e-12 && (cr.spin + spin).abs() < 1e-12);
    }

    /// Oracle: Klingel's kinematic wavelength L = 2π√(r₀e₀/λ) (Klingel 1883; e.g. Wickens,
    /// *Fundamentals of Rail Vehicle Dynamics*). The pure-rolling motion is found from the
    /// creepage function as a black box: at each step ψ̇ is the value that zeroes ξ_R (with
    /// β̇ = −V/r₀, which zeroes the mean ξ) and Ẏ = Vψ zeroes η; integrated with RK4 over
    /// distance, the measured zero-crossing wavelength must match Klingel within 0.1 % (the
    /// amplitude 1 mm keeps it linear; RK4 with 2000 steps per wavelength is far more accurate).
    #[test]
    fn kinematic_wavelength_matches_klingel() {
        let geometry = ConstantConicityGeometry::default();
        let speed = 50.0;
        let klingel = 2.0
            * std::f64::consts::PI
            * (geometry.nominal_rolling_radius * geometry.half_contact_distance
                / geometry.equivalent_conicity)
                .sqrt();
        let rates = |y: f64, yaw: f64| -> (f64, f64) {
            let mut state = rolling_state(speed, geometry.nominal_rolling_radius);
            state.lateral_displacement = y;
            state.yaw = yaw;
            let right = geometry.wheel_contact(Side::Right, y, 0.0);
            let xi0 = geometry
                .creepages(&right, &state, MINIMUM_ROLLING_SPEED)
                .longitudinal;
            state.yaw_rate = 1.0;
            let xi1 = geometry
                .creepages(&right, &state, MINIMUM_ROLLING_SPEED)
                .longitudinal;
            let yaw_rate = -xi0 / (xi1 - xi0);
            // η is linear in Ẏ with slope 1/V: the Ẏ that zeroes it.
            state.yaw_rate = yaw_rate;
            let eta0 = geometry
                .creepages(&right, &state, MINIMUM_ROLLING_SPEED)
                .lateral;
            let lateral_velocity = -eta0 * speed;
            (lateral_velocity / speed, yaw_rate / speed) // d/ds
        };
        let ds = klingel / 2000.0;
        let (mut y, mut yaw) = (1e-3, 0.0);
        let mut s = 0.0;
        let mut crossings = Vec::new();
        for _ in 0..5000 {
            let (k1y, k1p) = rates(y, yaw);
            let (k2y, k2p) = rates(y + 0.5 * ds * k1y, yaw + 0.5 * ds * k1p);
            let (k3y, k3p) = rates(y + 0.5 * ds * k2y, yaw + 0.5 * ds * k2p);
            let (k4y, k4p) = rates(y + ds * k3y, yaw + ds * k3p);
            let y_new = y + ds / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
            yaw += ds / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
            if y * y_new < 0.0 {
                crossings.push(s + ds * y / (y - y_new));
            }
            y = y_new;
            s += ds;
        }
        let measured = crossings[2] - crossings[0];
        println!("Klingel wavelength {klingel:.4} m, measured {measured:.4} m");
        assert!((measured / klingel - 1.0).abs() < 1e-3);
    }

    /// Oracle: the restoring yaw sense (definition of coning): a wheelset shifted right has
    /// ξ_R < 0 and ξ_L > 0, so F_x,R = −f₁₁ξ_R > 0 and F_x,L < 0; their yaw moment about Z
    /// (down), −e₀F_x,R + e₀F_x,L, is negative and steers the nose left, back to the centre.
    #[test]
    fn coning_steers_back_to_centre() {
        let geometry = ConstantConicityGeometry::default();
        let mut state = rolling_state(80.0, geometry.nominal_rolling_radius);
        state.lateral_displacement = 0.003;
        let [left, right] = geometry.wheelset_contacts(&state);
        let xl = geometry
            .creepages(&left, &state, MINIMUM_ROLLING_SPEED)
            .longitudinal;
        let xr = geometry
            .creepages(&right, &state, MINIMUM_ROLLING_SPEED)
            .longitudinal;
        // Hand: ξ_R = −λy/r₀ = −0.03·0.003/0.43 = −2.0930e-4.
        assert!((xr + 0.03 * 0.003 / 0.43).abs() < 1e-12);
        assert!((xl - 0.03 * 0.003 / 0.43).abs() < 1e-12);
        let f11 = 1.0e7;
        let yaw_moment = -geometry.half_contact_distance * (-f11 * xr)
            + geometry.half_contact_distance * (-f11 * xl);
        assert!(yaw_moment < 0.0);
    }

    /// Oracle: vector resolution by hand. N = 70 kN on the right wheel at δ = atan(1/40):
    /// lateral −N·sin δ = −1749.45 N (towards the centre), vertical −N·cos δ = −69 978.14 N (up);
    /// on the left wheel the lateral part is +1749.45 N. A lateral creep force F_y = 1 kN on the
    /// right wheel tilts with the contact plane: (cos δ, −sin δ)·1 kN.
    #[test]
    fn load_resolution_by_hand() {
        let geometry = ConstantConicityGeometry::default();
        let right = geometry.wheel_contact(Side::Right, 0.0, 0.0);
        let left = geometry.wheel_contact(Side::Left, 0.0, 0.0);
        let none = CreepForces::default();
        let r = right.load_on_wheel(70_000.0, &none);
        let l = left.load_on_wheel(70_000.0, &none);
        let delta = (1.0_f64 / 40.0).atan();
        assert!((r.force[1] + 70_000.0 * delta.sin()).abs() < 1e-9);
        assert!((r.force[1] + 1749.45).abs() < 0.01);
        assert!((r.force[2] + 69_978.14).abs() < 0.01);
        assert!((l.force[1] - 70_000.0 * delta.sin()).abs() < 1e-9);
        let creep = CreepForces {
            longitudinal: 0.0,
            lateral: 1000.0,
            spin_moment: 0.0,
        };
        let c = right.load_on_wheel(0.0, &creep);
        assert!((c.force[1] - 1000.0 * delta.cos()).abs() < 1e-9);
        assert!((c.force[2] + 1000.0 * delta.sin()).abs() < 1e-9);
    }

    #[test]
    fn invalid_parameters_are_reported() {
        let bad = ConstantConicityGeometry {
            half_contact_distance: 0.0,
            ..ConstantConicityGeometry::default()
        };
        let text = format!("{}", bad.validated().err().unwrap());
        assert!(text.contains("half_contact_distance"));
    }
}
