//! One source for scalar and four-lane arithmetic: the [`Real`] trait, implemented by `f64` and
//! by [`F64x4`] (four independent f64, one per lane).
//!
//! Code written once over `T: Real` (the drive unit's kinematics, its mesh and the placement of
//! its bearing loads) runs for one drive unit with `T = f64` and for the four drive units of
//! the car at once with `T = F64x4`. Every `F64x4` operation is the IEEE-754 operation of
//! `f64` applied lane by lane (no fusing, no reassociation; Rust does neither by itself), and a
//! select picks a lane's already computed value, so lane i of a four-lane evaluation is
//! bit-identical to the scalar evaluation of unit i (tested where the drive unit uses it).
//! Inside a function compiled for AVX2 the lane loops become single vector instructions.

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// Scalar or lane-wise real arithmetic (module docs). Binary operations with an `f64` on the
/// right apply that one number to every lane.
pub trait Real:
    Copy
    + Debug
    + Default
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign
    + SubAssign
{
    /// Per-lane truth values (`bool` for `f64`).
    type Mask: Copy + Debug + Default + PartialEq;
    /// Number of lanes.
    const LANES: usize;
    /// `x` in every lane.
    fn splat(x: f64) -> Self;
    /// Lane `i` (`i < LANES`; lane 0 of an `f64` is itself; F64x4 reads lane i mod 4).
    fn lane(self, i: usize) -> f64;
    /// Built from `f(i)` for each lane i.
    fn from_lanes(f: impl FnMut(usize) -> f64) -> Self;
    /// |x| per lane.
    fn abs(self) -> Self;
    /// `self > other` per lane (false for NaN).
    fn gt(self, other: Self) -> Self::Mask;
    /// `self < other` per lane (false for NaN).
    fn lt(self, other: Self) -> Self::Mask;
    /// Lane i of `mask`.
    fn mask_lane(mask: Self::Mask, i: usize) -> bool;
    /// `if mask { yes } else { no }` per lane.
    fn select(mask: Self::Mask, yes: Self, no: Self) -> Self;
    /// (sin, cos) of the angle [rad] with [`super::sin_cos`]'s numbers in every lane.
    fn sin_cos(self) -> (Self, Self);
    /// (sin, cos) of each of four angles [rad] with [`super::sin_cos`]'s numbers in every
    /// lane; compiled in the caller (no run-time feature test of its own).
    fn sin_cos_four(x: [Self; 4]) -> ([Self; 4], [Self; 4]);
}

impl Real for f64 {
    type Mask = bool;
    const LANES: usize = 1;
    #[inline(always)]
    fn splat(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn lane(self, _i: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn from_lanes(mut f: impl FnMut(usize) -> f64) -> f64 {
        f(0)
    }
    #[inline(always)]
    fn abs(self) -> f64 {
        f64::abs(self)
    }
    #[inline(always)]
    fn gt(self, other: f64) -> bool {
        self > other
    }
    #[inline(always)]
    fn lt(self, other: f64) -> bool {
        self < other
    }
    #[inline(always)]
    fn mask_lane(mask: bool, _i: usize) -> bool {
        mask
    }
    #[inline(always)]
    fn select(mask: bool, yes: f64, no: f64) -> f64 {
        if mask {
            yes
        } else {
            no
        }
    }
    #[inline(always)]
    fn sin_cos(self) -> (f64, f64) {
        super::sin_cos(self)
    }
    /// The four angles in the four lanes of one [`super::sin_cos_lanes`].
    #[inline(always)]
    fn sin_cos_four(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
        super::sin_cos_lanes(x)
    }
}

/// `[f(0), f(1), f(2)]`, written out: `std::array::from_fn` and `map` are not always inlined into
/// a caller compiled for AVX2, and the hot paths here need them inlined to vectorize.
#[inline(always)]
pub fn array3<U>(mut f: impl FnMut(usize) -> U) -> [U; 3] {
    [f(0), f(1), f(2)]
}

/// `[f(0), f(1), f(2), f(3)]`, written out (see [`array3`]).
#[inline(always)]
pub fn array4<U>(mut f: impl FnMut(usize) -> U) -> [U; 4] {
    [f(0), f(1), f(2), f(3)]
}

/// Four f64, one per lane (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct F64x4(pub [f64; 4]);

impl F64x4 {
    #[inline(always)]
    fn map2(self, other: F64x4, f: impl Fn(f64, f64) -> f64) -> F64x4 {
        F64x4([
            f(self.0[0], other.0[0]),
            f(self.0[1], other.0[1]),
            f(self.0[2], other.0[2]),
            f(self.0[3], other.0[3]),
        ])
    }
}

macro_rules! lane_operator {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for F64x4 {
            type Output = F64x4;
            #[inline(always)]
            fn $method(self, other: F64x4) -> F64x4 {
                self.map2(other, |a, b| a $op b)
            }
        }
        impl $trait<f64> for F64x4 {
            type Output = F64x4;
            #[inline(always)]
            fn $method(self, other: f64) -> F64x4 {
                self.map2(F64x4::splat(other), |a, b| a $op b)
            }
        }
    };
}

lane_operator!(Add, add, +);
lane_operator!(Sub, sub, -);
lane_operator!(Mul, mul, *);
lane_operator!(Div, div, /);

impl Neg for F64x4 {
    type Output = F64x4;
    #[inline(always)]
    fn neg(self) -> F64x4 {
        let a = self.0;
        F64x4([-a[0], -a[1], -a[2], -a[3]])
    }
}

impl AddAssign for F64x4 {
    #[inline(always)]
    fn add_assign(&mut self, other: F64x4) {
        *self = *self + other;
    }
}

impl SubAssign for F64x4 {
    #[inline(always)]
    fn sub_assign(&mut self, other: F64x4) {
        *self = *self - other;
    }
}

impl Real for F64x4 {
    type Mask = [bool; 4];
    const LANES: usize = 4;
    #[inline(always)]
    fn splat(x: f64) -> F64x4 {
        F64x4([x; 4])
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        // `i & 3` is i for a lane index and keeps the read in bounds without a branch.
        self.0[i & 3]
    }
    #[inline(always)]
    fn from_lanes(f: impl FnMut(usize) -> f64) -> F64x4 {
        F64x4(array4(f))
    }
    #[inline(always)]
    fn abs(self) -> F64x4 {
        let a = self.0;
        F64x4([a[0].abs(), a[1].abs(), a[2].abs(), a[3].abs()])
    }
    #[inline(always)]
    fn gt(self, other: F64x4) -> [bool; 4] {
        array4(|i| self.0[i] > other.0[i])
    }
    #[inline(always)]
    fn lt(self, other: F64x4) -> [bool; 4] {
        array4(|i| self.0[i] < other.0[i])
    }
    #[inline(always)]
    fn mask_lane(mask: [bool; 4], i: usize) -> bool {
        mask[i & 3]
    }
    #[inline(always)]
    fn select(mask: [bool; 4], yes: F64x4, no: F64x4) -> F64x4 {
        F64x4(array4(|i| if mask[i] { yes.0[i] } else { no.0[i] }))
    }
    #[inline(always)]
    fn sin_cos(self) -> (F64x4, F64x4) {
        let (sin, cos) = super::sin_cos_lanes(self.0);
        (F64x4(sin), F64x4(cos))
    }
    /// One [`super::sin_cos_lanes`] per angle, its four lanes the four units.
    #[inline(always)]
    fn sin_cos_four(x: [F64x4; 4]) -> ([F64x4; 4], [F64x4; 4]) {
        let mut sin = [F64x4::default(); 4];
        let mut cos = [F64x4::default(); 4];
        for ((xk, s), c) in x.iter().zip(&mut sin).zip(&mut cos) {
            let (sk, ck) = super::sin_cos_lanes(xk.0);
            (*s, *c) = (F64x4(sk), F64x4(ck));
        }
        (sin, cos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Oracle: the f64 operations themselves. Every lane of every F64x4 operation is
    /// bit-identical to the same f64 operation on that lane's numbers (tolerance zero),
    /// including NaN, ±∞, ±0 and subnormal operands; masks and selects follow `>`/`<`.
    #[test]
    fn lanes_are_the_scalar_operations() {
        let values = [
            0.0,
            -0.0,
            1.5,
            -2.25e-300,
            3.0e300,
            f64::NAN,
            f64::INFINITY,
            -7.0,
            1e-310,
        ];
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        for (k, _) in values.iter().enumerate() {
            let a = F64x4::from_lanes(|i| values[(k + i) % values.len()]);
            let b = F64x4::from_lanes(|i| values[(k + 2 * i + 1) % values.len()]);
            let s = values[(k + 3) % values.len()];
            let mask = a.gt(b);
            let lt = a.lt(b);
            let picked = F64x4::select(mask, a, b);
            for i in 0..4 {
                let (x, y) = (a.lane(i), b.lane(i));
                assert!(same((a + b).lane(i), x + y));
                assert!(same((a - b).lane(i), x - y));
                assert!(same((a * b).lane(i), x * y));
                assert!(same((a / b).lane(i), x / y));
                assert!(same((a + s).lane(i), x + s));
                assert!(same((a - s).lane(i), x - s));
                assert!(same((a * s).lane(i), x * s));
                assert!(same((a / s).lane(i), x / s));
                assert!(same((-a).lane(i), -x));
                assert!(same(a.abs().lane(i), x.abs()));
                assert_eq!(F64x4::mask_lane(mask, i), x > y);
                assert_eq!(F64x4::mask_lane(lt, i), x < y);
                assert!(same(picked.lane(i), if x > y { x } else { y }));
                let (mut p, mut m) = (a, a);
                p += b;
                m -= b;
                assert!(same(p.lane(i), x + y) && same(m.lane(i), x - y));
            }
        }
    }

    /// Oracle: the scalar [`crate::mechanics::sin_cos`]. Both implementations of
    /// `sin_cos_four` and the lane-wise `sin_cos` give its numbers bit for bit in every lane.
    #[test]
    fn sin_cos_four_is_the_scalar_sin_cos() {
        let angles = [0.3, -2.0e3, 17.25, 1e9];
        let lanes = angles.map(|a| F64x4::from_lanes(|i| a * (1.0 + i as f64) - i as f64));
        let (sin, cos) = F64x4::sin_cos_four(lanes);
        let (sin1, cos1) = f64::sin_cos_four(angles);
        for k in 0..4 {
            let (s, c) = crate::mechanics::sin_cos(angles[k]);
            assert_eq!(
                (sin1[k].to_bits(), cos1[k].to_bits()),
                (s.to_bits(), c.to_bits())
            );
            let (one_sin, one_cos) = Real::sin_cos(lanes[k]);
            for i in 0..4 {
                let (s, c) = crate::mechanics::sin_cos(lanes[k].lane(i));
                assert_eq!(sin[k].lane(i).to_bits(), s.to_bits());
                assert_eq!(cos[k].lane(i).to_bits(), c.to_bits());
                assert_eq!(one_sin.lane(i).to_bits(), s.to_bits());
                assert_eq!(one_cos.lane(i).to_bits(), c.to_bits());
            }
        }
    }
}
