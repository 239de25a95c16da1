//! Double-double arithmetic (about 106 significant bits) for the rare slow path of the mean value
//! kernel: error-free transformations (TwoSum, Dekker's TwoProd) plus the few functions the face
//! integral needs (sqrt, division, atan2 on the upper half plane).

use std::ops::{Add, Div, Mul, Neg, Sub};

/// An unevaluated sum `hi + lo` with `|lo| <= ulp(hi) / 2`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Dd {
    pub hi: f64,
    pub lo: f64,
}

/// π as a double-double.
const PI: Dd = Dd {
    hi: std::f64::consts::PI,
    lo: 1.224_646_799_147_353_2e-16,
};

/// π / 2 as a double-double.
const PI_2: Dd = Dd {
    hi: std::f64::consts::FRAC_PI_2,
    lo: 6.123_233_995_736_766e-17,
};

/// atan(k / 64), k = 0..=64, as double-doubles (rounded from 300-bit values).
#[allow(clippy::excessive_precision, clippy::approx_constant)]
#[rustfmt::skip]
const ATAN_TABLE: [Dd; 65] = [
    Dd { hi: 0.0, lo: 0.0 },
    Dd { hi: 0.015623728620476831, lo: -4.913600136566304e-19 },
    Dd { hi: 0.031239833430268277, lo: -1.188442711587748e-18 },
    Dd { hi: 0.046840712915969654, lo: -1.655677442254952e-19 },
    Dd { hi: 0.06241880999595735, lo: -1.5490756308295046e-18 },
    Dd { hi: 0.0779666338315423, lo: 5.804551873143357e-18 },
    Dd { hi: 0.09347678115858947, lo: -6.2844725995420954e-18 },
    Dd { hi: 0.10894195698986579, lo: 6.8267122072409585e-18 },
    Dd { hi: 0.12435499454676144, lo: -3.1253241424539383e-18 },
    Dd { hi: 0.13970887428916365, lo: -2.9579864247315813e-18 },
    Dd { hi: 0.15499674192394097, lo: 9.585415594114324e-18 },
    Dd { hi: 0.1702119252854744, lo: -3.541164079802125e-18 },
    Dd { hi: 0.18534794999569476, lo: 4.180692268843079e-18 },
    Dd { hi: 0.2003985538258785, lo: 3.1399542871844493e-18 },
    Dd { hi: 0.21535769969773805, lo: 4.738160130078733e-19 },
    Dd { hi: 0.23021958727684372, lo: 1.2313404529142703e-17 },
    Dd { hi: 0.24497866312686414, lo: 1.0698755618734451e-17 },
    Dd { hi: 0.2596296294082575, lo: 1.9238754924615304e-17 },
    Dd { hi: 0.2741674511196588, lo: 8.261353575163773e-18 },
    Dd { hi: 0.2885873618940774, lo: -1.428369957377257e-17 },
    Dd { hi: 0.3028848683749714, lo: -1.1010827903001369e-17 },
    Dd { hi: 0.31705575320914703, lo: -1.893928924292642e-17 },
    Dd { hi: 0.3310960767041321, lo: -7.952610375793799e-18 },
    Dd { hi: 0.34500217720710513, lo: -2.2938804755578304e-17 },
    Dd { hi: 0.35877067027057225, lo: -2.4623815582638635e-17 },
    Dd { hi: 0.3723984466767542, lo: 1.9612311504845653e-17 },
    Dd { hi: 0.38588266939807375, lo: 2.378822732491941e-17 },
    Dd { hi: 0.39922076957525254, lo: 2.246598105617042e-17 },
    Dd { hi: 0.4124104415973873, lo: -1.587652227770689e-17 },
    Dd { hi: 0.42544963737004227, lo: 2.3315530741892885e-17 },
    Dd { hi: 0.43833655985795783, lo: -2.494277030626541e-17 },
    Dd { hi: 0.4510696559885235, lo: -2.2703795229420475e-17 },
    Dd { hi: 0.4636476090008061, lo: 2.2698777452961687e-17 },
    Dd { hi: 0.4760693303227612, lo: 1.4654487332256713e-17 },
    Dd { hi: 0.48833395105640554, lo: -1.1373236189329585e-17 },
    Dd { hi: 0.5004408131472942, lo: -4.7181675085518756e-17 },
    Dd { hi: 0.5123894603107377, lo: -2.5462781472855804e-17 },
    Dd { hi: 0.5241796287829132, lo: 5.520094119641666e-18 },
    Dd { hi: 0.5358112379604637, lo: -4.0637956834825575e-18 },
    Dd { hi: 0.5472843809874369, lo: 4.923709671396255e-17 },
    Dd { hi: 0.5585993153435624, lo: -5.4556305485916264e-18 },
    Dd { hi: 0.5697564534829784, lo: 1.2255062085054184e-17 },
    Dd { hi: 0.5807563535676704, lo: -1.441464378193067e-17 },
    Dd { hi: 0.5915997103351114, lo: 4.920495453686772e-17 },
    Dd { hi: 0.6022873461349642, lo: 2.950430737228402e-17 },
    Dd { hi: 0.6128202021652414, lo: -3.1552061848586226e-17 },
    Dd { hi: 0.6231993299340659, lo: 2.672403885140095e-17 },
    Dd { hi: 0.6334258829691446, lo: -2.7290767436015276e-17 },
    Dd { hi: 0.6435011087932844, lo: 1.5834785051444286e-17 },
    Dd { hi: 0.6534263411807619, lo: 3.5800634857340095e-17 },
    Dd { hi: 0.6632029927060933, lo: -3.076054864429649e-17 },
    Dd { hi: 0.6728325475937632, lo: -1.899315009714705e-17 },
    Dd { hi: 0.6823165548747481, lo: 6.943223671560008e-18 },
    Dd { hi: 0.6916566218531999, lo: -8.117151192285796e-18 },
    Dd { hi: 0.7008544078844502, lo: -1.987626234335816e-17 },
    Dd { hi: 0.7099116184635249, lo: -4.597166450584887e-17 },
    Dd { hi: 0.7188299996216245, lo: -2.1478388444456983e-17 },
    Dd { hi: 0.7276113326265107, lo: 2.569325697391839e-18 },
    Dd { hi: 0.7362574289814281, lo: 3.473937648299457e-17 },
    Dd { hi: 0.7447701257160751, lo: 3.708315849135547e-17 },
    Dd { hi: 0.7531512809621944, lo: -2.4256934659182068e-17 },
    Dd { hi: 0.7614027698055784, lo: 9.850030332752822e-18 },
    Dd { hi: 0.7695264804056583, lo: -3.704991905602721e-17 },
    Dd { hi: 0.7775243103733478, lo: -2.6676490951944502e-17 },
    Dd { hi: 0.7853981633974483, lo: 3.061616997868383e-17 },
];

/// 1 / (2n + 1), n = 0..9, as double-doubles (rounded from 300-bit values).
#[allow(clippy::excessive_precision)]
#[rustfmt::skip]
const INV_ODD: [Dd; 10] = [
    Dd { hi: 1.0, lo: 0.0 },
    Dd { hi: 0.3333333333333333, lo: 1.850371707708594e-17 },
    Dd { hi: 0.2, lo: -1.1102230246251566e-17 },
    Dd { hi: 0.14285714285714285, lo: 7.93016446160826e-18 },
    Dd { hi: 0.1111111111111111, lo: 6.1679056923619804e-18 },
    Dd { hi: 0.09090909090909091, lo: -2.523234146875356e-18 },
    Dd { hi: 0.07692307692307693, lo: -4.270088556250602e-18 },
    Dd { hi: 0.06666666666666667, lo: 9.251858538542971e-19 },
    Dd { hi: 0.058823529411764705, lo: 8.163404592832033e-19 },
    Dd { hi: 0.05263157894736842, lo: 2.921639538487254e-18 },
];

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// Veltkamp split: `a = hi + lo` with both halves on 26 bits (exact for |a| < 2^996).
#[inline]
fn split(a: f64) -> (f64, f64) {
    let t = 134_217_729.0 * a; // 2^27 + 1
    let hi = t - (t - a);
    (hi, a - hi)
}

/// Dekker's TwoProduct: `a * b = p + e` exactly. (Not `f64::mul_add`: without a `target-cpu`
/// flag that is a software FMA call, several times slower than these 17 flops.)
#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

impl Dd {
    pub const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };

    #[inline]
    pub fn from_f64(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    /// `a - b` exactly (one TwoSum).
    #[inline]
    pub fn diff(a: f64, b: f64) -> Dd {
        let (hi, lo) = two_sum(a, -b);
        Dd { hi, lo }
    }

    #[inline]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    #[inline]
    pub fn scale(self, s: f64) -> Dd {
        let (p, e) = two_prod(self.hi, s);
        let (hi, lo) = quick_two_sum(p, e + self.lo * s);
        Dd { hi, lo }
    }

    /// Square root (0 for non-positive input).
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::ZERO;
        }
        let s = self.hi.sqrt();
        let (p, e) = two_prod(s, s);
        let r = ((self.hi - p) - e + self.lo) / (2.0 * s);
        let (hi, lo) = quick_two_sum(s, r);
        Dd { hi, lo }
    }

    #[inline]
    fn abs(self) -> Dd {
        if self.hi < 0.0 {
            -self
        } else {
            self
        }
    }

    /// atan(t) for 0 <= t <= 1 (or a hair above): atan(t) = atan(c) + atan((t − c) / (1 + t c))
    /// with c = k / 64 the nearest table point, so |u| <= 1/128 and nine terms of the Taylor series
    /// reach 1e-34.
    fn atan_unit(self) -> Dd {
        let k = ((self.hi * 64.0).round() as usize).min(64);
        let c = k as f64 / 64.0;
        let one = Dd::from_f64(1.0);
        let u = (self - Dd::from_f64(c)) / (one + self.scale(c));
        let u2 = u * u;
        let mut s = Dd::ZERO;
        for (n, &coef) in INV_ODD.iter().enumerate().take(9).rev() {
            let coef = if n % 2 == 1 { -coef } else { coef };
            s = coef + u2 * s;
        }
        ATAN_TABLE[k] + u * s
    }

    /// atan2(y, x) in [0, pi] for `y >= 0`: octant reduction to atan of a ratio in [0, 1]
    /// (no cancellation: π/2 − atan(t) and π − atan(t) with atan(t) <= π/4).
    pub fn atan2_upper(y: Dd, x: Dd) -> Dd {
        if y.hi <= 0.0 {
            return if x.hi >= 0.0 { Dd::ZERO } else { PI };
        }
        let ax = x.abs();
        let a = if y.hi <= ax.hi {
            (y / ax).atan_unit()
        } else {
            PI_2 - (ax / y).atan_unit()
        };
        if x.hi < 0.0 {
            PI - a
        } else {
            a
        }
    }
}

impl Add for Dd {
    type Output = Dd;
    #[inline]
    fn add(self, b: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        Dd { hi, lo }
    }
}

impl Neg for Dd {
    type Output = Dd;
    #[inline]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for Dd {
    type Output = Dd;
    #[inline]
    fn sub(self, b: Dd) -> Dd {
        self + (-b)
    }
}

impl Mul for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, b: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, b.hi);
        let e = e + (self.hi * b.lo + self.lo * b.hi);
        let (hi, lo) = quick_two_sum(p, e);
        Dd { hi, lo }
    }
}

impl Div for Dd {
    type Output = Dd;
    fn div(self, b: Dd) -> Dd {
        let q1 = self.hi / b.hi;
        let r = self - b.scale(q1);
        let q2 = r.hi / b.hi;
        let r = r - b.scale(q2);
        let q3 = r.hi / b.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Dd { hi, lo } + Dd::from_f64(q3)
    }
}

/// A 3-vector of double-doubles.
pub(crate) type Dd3 = [Dd; 3];

#[inline]
pub(crate) fn diff3(a: [f64; 3], b: [f64; 3]) -> Dd3 {
    [
        Dd::diff(a[0], b[0]),
        Dd::diff(a[1], b[1]),
        Dd::diff(a[2], b[2]),
    ]
}

#[inline]
pub(crate) fn dot3(a: &Dd3, b: &Dd3) -> Dd {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub(crate) fn cross3(a: &Dd3, b: &Dd3) -> Dd3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basic_ops_are_double_double_accurate() {
        let third = Dd::from_f64(1.0) / Dd::from_f64(3.0);
        let back = third.scale(3.0) - Dd::from_f64(1.0);
        assert!(back.to_f64().abs() < 1e-31, "{back:?}");
        let two = Dd::from_f64(2.0).sqrt();
        let sq = two * two - Dd::from_f64(2.0);
        assert!(sq.to_f64().abs() < 1e-31, "{sq:?}");
        // (1 + 2^-60) - 1 keeps the tiny part.
        let d = Dd::diff(1.0, 1e-20);
        assert_eq!(d.hi, 1.0);
        assert_eq!(d.lo, -1e-20);
    }

    #[test]
    fn atan2_upper_matches_known_angles() {
        let one = Dd::from_f64(1.0);
        let q = Dd::atan2_upper(one, one); // pi/4
        let pi4 = PI.scale(0.25);
        assert!((q - pi4).to_f64().abs() < 1e-31, "{q:?}");
        let t = Dd::atan2_upper(Dd::from_f64(3.0).sqrt(), -one); // 2pi/3
        let e = t - PI.scale(2.0) / Dd::from_f64(3.0);
        assert!(e.to_f64().abs() < 1e-31, "{e:?}");
        let z = Dd::atan2_upper(Dd::ZERO, -one);
        assert_eq!(z, PI);
        // Addition formula atan a + atan b = atan2(a + b, 1 − ab): table points, series, octants.
        for k in 0..300 {
            let a = Dd::from_f64(0.002 + 0.6 * (k as f64 * 0.618_034).fract());
            let b = Dd::from_f64(0.001 + 0.9 * (k as f64 * 0.414_214).fract());
            let one = Dd::from_f64(1.0);
            let lhs = Dd::atan2_upper(a, one) + Dd::atan2_upper(b, one);
            let rhs = Dd::atan2_upper(a + b, one - a * b);
            assert!((lhs - rhs).to_f64().abs() < 1e-30, "{a:?} {b:?}");
            // And in the second quadrant: π − atan(a) = atan2(a, −1).
            let q = Dd::atan2_upper(a, -one) + Dd::atan2_upper(a, one) - PI;
            assert!(q.to_f64().abs() < 1e-30);
        }
        // Agreement with f64 atan2 over a sweep.
        for k in 0..200 {
            let a = k as f64 * std::f64::consts::PI / 199.0;
            let (s, c) = a.sin_cos();
            let th = Dd::atan2_upper(Dd::from_f64(s.abs()), Dd::from_f64(c)).to_f64();
            assert!((th - s.abs().atan2(c)).abs() < 4e-16, "{a} {th}");
        }
    }
}
