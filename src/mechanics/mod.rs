//! Rigid-body kinematics for small rotations and the linear 3-D spring–damper: the pieces every
//! suspension and housing connection is built of.
//!
//! A body's generalized coordinates are q = [X, Y, Z, φ, β, ψ] (translations of its reference
//! point [m], roll about X, pitch about Y, yaw about Z [rad]) in the railway axes of MODEL.md §1
//! (X forward, Y right, Z down). For small rotations a body-fixed point at offset r moves by
//! u = t + θ × r with θ = (φ, β, ψ), and a force F applied at r adds F to the translations and
//! r × F to the rotations (the transpose of the same map, so elastic elements stay conservative).

mod angle;
mod real;
pub use angle::{sin_cos, sin_cos_lanes, ANGLE_LANES};
pub use real::{array3, array4, F64x4, Real};

/// `s` cut or NaN-padded to `N` entries: a state read off a slice of the wrong length reads NaN
/// where it has no entry, which the step's finiteness check reports (the cold path of the
/// fixed-size state reads).
#[cold]
pub(crate) fn nan_padded<const N: usize>(s: &[f64]) -> [f64; N] {
    let mut padded = [f64::NAN; N];
    for (p, value) in padded.iter_mut().zip(s) {
        *p = *value;
    }
    padded
}

/// Index of X in a 6-vector of body coordinates.
pub const X: usize = 0;
/// Index of Y.
pub const Y: usize = 1;
/// Index of Z.
pub const Z: usize = 2;
/// Index of the roll angle φ (about X).
pub const ROLL: usize = 3;
/// Index of the pitch angle β (about Y).
pub const PITCH: usize = 4;
/// Index of the yaw angle ψ (about Z).
pub const YAW: usize = 5;

/// Cross product a × b.
#[inline]
pub fn cross<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Component `axis` (X, Y or Z) of a × b: the same expression as that component of [`cross`],
/// so a one-axis element gives bit for bit what the three-axis form gives.
#[inline(always)]
pub(crate) fn cross_component<T: Real>(a: [T; 3], b: [T; 3], axis: usize) -> T {
    match axis {
        X => a[1] * b[2] - a[2] * b[1],
        Y => a[2] * b[0] - a[0] * b[2],
        _ => a[0] * b[1] - a[1] * b[0],
    }
}

/// Position and velocity of a rigid body for small rotations (`T = F64x4`: of four bodies, one
/// per lane; see [`Real`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyMotion<T: Real = f64> {
    /// [X, Y, Z] of the reference point [m].
    pub translation: [T; 3],
    /// [φ, β, ψ] [rad] (for a wheelset β is left 0 here: its spin moves no axle point).
    pub rotation: [T; 3],
    /// Velocity of the reference point [m/s].
    pub velocity: [T; 3],
    /// Rotation rates [rad/s] (spin excluded for a wheelset, as above).
    pub rotation_rate: [T; 3],
}

impl<T: Real> BodyMotion<T> {
    /// Displacement and velocity of the body-fixed point at offset `r` [m] from the reference point.
    #[inline]
    pub fn point(&self, r: [T; 3]) -> ([T; 3], [T; 3]) {
        let dr = cross(self.rotation, r);
        let dv = cross(self.rotation_rate, r);
        (
            [
                self.translation[0] + dr[0],
                self.translation[1] + dr[1],
                self.translation[2] + dr[2],
            ],
            [
                self.velocity[0] + dv[0],
                self.velocity[1] + dv[1],
                self.velocity[2] + dv[2],
            ],
        )
    }
}

impl<T: Real> BodyMotion<T> {
    /// Component `axis` (X, Y or Z) of [`Self::point`]: (displacement, velocity) of the
    /// body-fixed point at offset `r` [m] along that axis, bit for bit.
    #[inline(always)]
    pub(crate) fn point_along(&self, r: [T; 3], axis: usize) -> (T, T) {
        (
            self.translation[axis] + cross_component(self.rotation, r, axis),
            self.velocity[axis] + cross_component(self.rotation_rate, r, axis),
        )
    }

    /// [`Self::point`] for an offset (x, 0, 0) on the body's X axis [m], without the products
    /// by the zero entries: the same numbers as `point([x, 0.0, 0.0])` (a·0 is ±0 and adding ±0
    /// changes no nonzero value), except possibly the sign of a zero result.
    #[inline]
    pub fn point_on_x(&self, x: f64) -> ([T; 3], [T; 3]) {
        let (t, w, v, dw) = (
            self.translation,
            self.rotation,
            self.velocity,
            self.rotation_rate,
        );
        (
            [t[0], t[1] + w[2] * x, t[2] - w[1] * x],
            [v[0], v[1] + dw[2] * x, v[2] - dw[1] * x],
        )
    }

    /// [`Self::point`] for an offset (0, y, 0) on the body's Y axis [m], as [`Self::point_on_x`].
    #[inline]
    pub fn point_on_y(&self, y: f64) -> ([T; 3], [T; 3]) {
        let (t, w, v, dw) = (
            self.translation,
            self.rotation,
            self.velocity,
            self.rotation_rate,
        );
        (
            [t[0] - w[2] * y, t[1], t[2] + w[0] * y],
            [v[0] - dw[2] * y, v[1], v[2] + dw[0] * y],
        )
    }
}

/// Generalized forces on one rigid body: [F_x, F_y, F_z] [N] and [M_x, M_y, M_z] [N·m]
/// (`T = F64x4`: on four bodies, one per lane).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench<T: Real = f64> {
    pub force: [T; 3],
    pub moment: [T; 3],
}

impl<T: Real> Wrench<T> {
    /// Adds force `f` [N] applied at body offset `r` [m].
    #[inline]
    pub fn add_at(&mut self, r: [T; 3], f: [T; 3]) {
        let m = cross(r, f);
        for i in 0..3 {
            self.force[i] += f[i];
            self.moment[i] += m[i];
        }
    }

    /// [`Self::add_at`] for an offset (x, 0, 0) [m]: r × F = (0, −x·F_z, x·F_y), the same numbers
    /// (but the sign of a zero) without the products by zero.
    #[inline]
    pub fn add_at_x(&mut self, x: f64, f: [T; 3]) {
        for (total, fi) in self.force.iter_mut().zip(f) {
            *total += fi;
        }
        self.moment[1] -= f[2] * x;
        self.moment[2] += f[1] * x;
    }

    /// [`Self::add_at`] for an offset (0, y, 0) [m]: r × F = (y·F_z, 0, −y·F_x); the Y moment is
    /// left as it is (a spin slot stays untouched).
    #[inline]
    pub fn add_at_y(&mut self, y: f64, f: [T; 3]) {
        for (total, fi) in self.force.iter_mut().zip(f) {
            *total += fi;
        }
        self.moment[0] += f[2] * y;
        self.moment[2] -= f[0] * y;
    }

    /// [`Self::add_at`] for a force `f` [N] along `axis` (X, Y or Z) only, at offset `r` [m]:
    /// the terms of r × F with a zero force component are left out (they add ±0 for a finite
    /// state), so the other entries are the same numbers but for the sign of a zero.
    #[inline(always)]
    pub(crate) fn add_along(&mut self, r: [T; 3], axis: usize, f: T) {
        self.force[axis] += f;
        match axis {
            X => {
                self.moment[1] += r[2] * f;
                self.moment[2] -= r[1] * f;
            }
            Y => {
                self.moment[0] -= r[2] * f;
                self.moment[2] += r[0] * f;
            }
            _ => {
                self.moment[0] += r[1] * f;
                self.moment[1] -= r[0] * f;
            }
        }
    }

    /// Adds a pure moment [N·m].
    #[inline]
    pub fn add_moment(&mut self, m: [T; 3]) {
        for (a, b) in self.moment.iter_mut().zip(m) {
            *a += b;
        }
    }

    /// The wrench as [F_x, F_y, F_z, M_x, M_y, M_z].
    pub fn as_array(&self) -> [T; 6] {
        [
            self.force[0],
            self.force[1],
            self.force[2],
            self.moment[0],
            self.moment[1],
            self.moment[2],
        ]
    }
}

/// A linear spring–damper with independent stiffness and damping along X, Y, Z.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SpringDamper {
    /// [k_x, k_y, k_z] [N/m].
    pub stiffness: [f64; 3],
    /// [c_x, c_y, c_z] [N·s/m].
    pub damping: [f64; 3],
}

impl SpringDamper {
    /// Force on body b from the element joining point a (displacement `ua`, velocity `va`) to
    /// point b (`ub`, `vb`): F_b = K·(u_a − u_b) + C·(v_a − v_b); body a gets −F_b.
    #[inline]
    pub fn force_on_b<T: Real>(&self, ua: [T; 3], va: [T; 3], ub: [T; 3], vb: [T; 3]) -> [T; 3] {
        array3(|i| (ua[i] - ub[i]) * self.stiffness[i] + (va[i] - vb[i]) * self.damping[i])
    }

    /// Component `axis` (X, Y or Z) of [`Self::force_on_b`], from that component of the two
    /// points' displacements and velocities: the whole force of an element that acts along
    /// `axis` only (its other components are 0·Δu + 0·Δv, zero for a finite state).
    #[inline(always)]
    pub(crate) fn force_along<T: Real>(&self, axis: usize, ua: T, va: T, ub: T, vb: T) -> T {
        (ua - ub) * self.stiffness[axis] + (va - vb) * self.damping[axis]
    }

    /// Elastic energy stored for a relative displacement `du` [J].
    pub fn energy(&self, du: [f64; 3]) -> f64 {
        0.5 * (0..3)
            .map(|i| self.stiffness[i] * du[i] * du[i])
            .sum::<f64>()
    }

    /// Checks that every entry is finite and non-negative; `name` names the element.
    pub fn validate(&self, name: &str) -> Result<(), String> {
        for (what, values) in [("stiffness", self.stiffness), ("damping", self.damping)] {
            for (axis, v) in ["x", "y", "z"].iter().zip(values) {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(format!(
                        "parameter '{name}.{what}_{axis}' = {v} is invalid: expected a finite value >= 0"
                    ));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Oracle: virtual work. The generalized force of a point force is the transpose of the
    /// point's kinematic map, so F·δu = Fq·δq for any virtual displacement (checked by finite
    /// differences of the point map).
    #[test]
    fn point_force_does_the_work_of_its_generalized_force() {
        let r = [0.3, -1.2, 0.45];
        let f = [120.0, -75.0, 310.0];
        let mut w = Wrench::default();
        w.add_at(r, f);
        let g = w.as_array();
        for (k, gk) in g.iter().enumerate() {
            let mut b = BodyMotion::default();
            let h = 1e-7;
            if k < 3 {
                b.translation[k] = h;
            } else {
                b.rotation[k - 3] = h;
            }
            let (u, _) = b.point(r);
            let work_point: f64 = (0..3).map(|i| f[i] * u[i]).sum();
            assert!(
                (work_point - gk * h).abs() < 1e-9 * (1.0 + gk.abs()) * h,
                "dof {k}"
            );
        }
    }

    /// Oracle: the general [`BodyMotion::point`] and [`Wrench::add_at`] (tested by virtual work
    /// above). The axis versions give the same numbers, bit for bit, for offsets on X and Y.
    #[test]
    fn axis_offsets_match_the_general_maps() {
        let body = BodyMotion {
            translation: [0.12, -0.034, 0.56],
            rotation: [1.3e-3, -2.7e-3, 4.1e-4],
            velocity: [83.3, -0.02, 0.013],
            rotation_rate: [0.31, -97.0, -0.044],
        };
        let f = [1.2e3, -3.4e4, 5.6e4];
        for d in [0.33, -0.57, 1e-3, 2.5] {
            assert_eq!(body.point_on_x(d), body.point([d, 0.0, 0.0]));
            assert_eq!(body.point_on_y(d), body.point([0.0, d, 0.0]));
            let start = Wrench {
                force: [1.0, 2.0, 3.0],
                moment: [4.0, 5.0, 6.0],
            };
            let (mut general, mut axis) = (start, start);
            general.add_at([d, 0.0, 0.0], f);
            axis.add_at_x(d, f);
            assert_eq!(axis, general);
            let (mut general, mut axis) = (start, start);
            general.add_at([0.0, d, 0.0], f);
            axis.add_at_y(d, f);
            assert_eq!(axis, general);
        }
    }

    /// Oracle: the general [`BodyMotion::point`], [`Wrench::add_at`] and
    /// [`SpringDamper::force_on_b`]. Their one-axis forms give the general maps' component
    /// along X, Y and Z bit for bit (and leave the other wrench entries as a force along that
    /// axis alone leaves them), for an offset with three nonzero entries.
    #[test]
    fn one_axis_forms_match_the_general_maps() {
        let a = BodyMotion {
            translation: [0.12, -0.034, 0.56],
            rotation: [1.3e-3, -2.7e-3, 4.1e-4],
            velocity: [83.3, -0.02, 0.013],
            rotation_rate: [0.31, -97.0, -0.044],
        };
        let b = BodyMotion {
            translation: [-0.3, 0.02, 0.11],
            rotation: [-4e-4, 6e-4, 2.2e-3],
            velocity: [83.1, 0.05, -0.007],
            rotation_rate: [-0.2, -96.5, 0.03],
        };
        let (ra, rb) = ([0.7, -1.1, 0.45], [-0.25, 0.9, -0.6]);
        let element = SpringDamper {
            stiffness: [1.1e6, 2.3e5, 4.4e6],
            damping: [2.0e4, 3.5e3, 7.0e4],
        };
        let (pa, pb) = (a.point(ra), b.point(rb));
        let full = element.force_on_b(pa.0, pa.1, pb.0, pb.1);
        for axis in [X, Y, Z] {
            let (ua, va) = a.point_along(ra, axis);
            let (ub, vb) = b.point_along(rb, axis);
            assert_eq!((ua, va), (pa.0[axis], pa.1[axis]));
            assert_eq!((ub, vb), (pb.0[axis], pb.1[axis]));
            assert_eq!(element.force_along(axis, ua, va, ub, vb), full[axis]);
            let start = Wrench {
                force: [1.0, 2.0, 3.0],
                moment: [4.0, 5.0, 6.0],
            };
            let mut f = [0.0; 3];
            f[axis] = -2.5e4;
            let (mut general, mut along) = (start, start);
            general.add_at(ra, f);
            along.add_along(ra, axis, f[axis]);
            assert_eq!(along, general, "axis {axis}");
        }
    }

    #[test]
    fn spring_damper_pulls_points_together() {
        let s = SpringDamper {
            stiffness: [1.0, 2.0, 3.0],
            damping: [0.5, 0.0, 1.0],
        };
        let f = s.force_on_b([1.0, 1.0, 1.0], [0.0; 3], [0.0; 3], [0.0, 0.0, 2.0]);
        assert_eq!(f, [1.0, 2.0, 1.0]);
        assert!((s.energy([1.0, 1.0, 1.0]) - 3.0).abs() < 1e-15);
    }
}
