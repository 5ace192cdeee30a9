//! The centered, wrap-around and mixture L2 discrepancies (Hickernell), exactly, in
//! `O(N log N)`.
//!
//! # What it computes
//! With `z = x - 1/2` per coordinate, products over the two coordinates and sums over all
//! ordered pairs `(i, j)` (SciPy's `scipy.stats.qmc.discrepancy`, methods `CD`, `WD`, `MD`):
//!
//! ```text
//! CD^2 = (13/12)^2 - (2/N) sum_i prod (1 + |z|/2 - z^2/2)
//!        + (1/N^2) sum_ij prod (1 + |z_i|/2 + |z_j|/2 - |x_i - x_j|/2)
//! WD^2 = -(4/3)^2 + (1/N^2) sum_ij prod (3/2 - |x_i - x_j| (1 - |x_i - x_j|))
//! MD^2 = (19/12)^2 - (2/N) sum_i prod (5/3 - |z|/4 - z^2/4)
//!        + (1/N^2) sum_ij prod (15/8 - |z_i|/4 - |z_j|/4 - 3|x_i - x_j|/4 + |x_i - x_j|^2/2)
//! ```
//!
//! Every coordinate is dyadic, so each square is a rational: [`L2Discrepancy::squared`] is
//! it exactly, in lowest terms; [`L2Discrepancy::squared_f64`] is the nearest f64 and
//! [`L2Discrepancy::value`] its square root (within `1.5 * 2^-53` relative of the exact
//! root). SciPy returns the squares (as floats); see `docs/box-discrepancy.md`.
//!
//! # Algorithm
//! Per coordinate each pair factor is `g(u_i, u_j) = sum Gamma[f][f'] phi_f(u_i)
//! phi_f'(u_j) + kappa |u_i - u_j|` with the features `phi = (1, u, u^2, |u - 1/2|)`.
//! Writing `|u_i - u_j| = u_i + u_j - 2 min(u_i, u_j)` moves `kappa (u_i + u_j)` into `Gamma`
//! and leaves `lambda min(u_i, u_j)`, `lambda = -2 kappa`. The product of the two factors
//! then sums over the pairs to
//!
//! - `sum Gamma Gamma M[f][g] M[f'][g']`, with the moments `M[f][g] = sum_i phi_f(x_i)
//!   phi_g(y_i)`: `O(N)`;
//! - `lambda sum Gamma[f][f'] T_y[f][f']`, `T_y[f][f'] = sum_ij phi_f(x_i) phi_f'(x_j)
//!   min(y_i, y_j)`: one pass in `y` order with prefix sums (for `j` before `i`, the min is
//!   `y_j`), after an `O(N log N)` sort; the same with `x` and `y` exchanged;
//! - `lambda^2 sum_ij min(x_i, x_j) min(y_i, y_j)`: the dominance sum of the L2-star
//!   discrepancy, by the same merge sort (`crate::l2`).
//!
//! # Exactness
//! With `H` the largest number of fractional bits among the coordinates (at least 1, so that
//! `1/2` is on the grid), every feature times `2^(H deg)` is a non-negative integer
//! (`deg = 0, 1, 2, 1`), and every sum above is an integer sum, accumulated without rounding
//! in fixed-width integers wide enough for `N < 2^40` (the widest sum, `T`, stays below
//! `N^2 2^(5H + 2)`). The integers are combined once, in `BigRational`, by the formulas.

use crate::exact::{fraction_bits, odd_mantissa};
use crate::l2::{earlier_min_sums, nat_ops, native_ops};
use crate::wide::Nat;
use crate::{BoxError, Point};
use geom_predicates::exact::to_f64 as to_f64_nearest;
use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;

/// Which of the three discrepancies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum L2Kind {
    /// Centered L2 (SciPy's `CD`).
    Centered,
    /// Wrap-around L2 (SciPy's `WD`).
    WrapAround,
    /// Mixture L2 (SciPy's `MD`).
    Mixture,
}

/// One L2-family discrepancy of a point set, exact and rounded.
#[derive(Clone, Debug, PartialEq)]
pub struct L2Discrepancy {
    /// Which discrepancy.
    pub kind: L2Kind,
    /// The number of points `N`.
    pub n: usize,
    /// The square exactly, in lowest terms (SciPy returns this, rounded).
    pub squared: BigRational,
    /// The f64 nearest to the square (ties to even).
    pub squared_f64: f64,
    /// The discrepancy: `sqrt(squared_f64)`, within `1.5 * 2^-53` relative of the exact root.
    pub value: f64,
}

/// Feature degrees: `1, u, u^2, |u - 1/2|`.
const DEG: [u32; 4] = [0, 1, 2, 1];

/// The exact integer sums, scaled by powers of `2^H` (see the module doc).
struct Sums {
    h: u32,
    /// `M[f][g] = sum_i phi_f(X_i) phi_g(Y_i)`.
    m: [[BigUint; 4]; 4],
    /// `T_y[f][f'] = sum_ij phi_f(X_i) phi_f'(X_j) min(Y_i, Y_j)`.
    ty: [[BigUint; 4]; 4],
    /// `T_x[g][g'] = sum_ij phi_g(Y_i) phi_g'(Y_j) min(X_i, X_j)`.
    tx: [[BigUint; 4]; 4],
    /// `K = sum_ij min(X_i, X_j) min(Y_i, Y_j)`.
    k: BigUint,
}

/// The features of one scaled coordinate `v 2^H`.
fn features<const F: usize>(v: f64, h: u32) -> [Nat<F>; 4] {
    let scaled = |v: f64| -> Nat<F> {
        let (m, f) = odd_mantissa(v);
        if m == 0 {
            Nat::ZERO
        } else {
            Nat::from_shifted(m, h - f.max(0) as u32)
        }
    };
    let x = scaled(v);
    let mut x2 = Nat::<F>::ZERO;
    x2.mul_add(&x, &x);
    // |v - 1/2|: exact in f64 for v >= 1/2 (Sterbenz); 2^(H-1) - X below.
    let z = if v >= 0.5 {
        scaled(v - 0.5)
    } else {
        x.pow2_minus(h - 1)
    };
    [Nat::from_shifted(1, 0), x, x2, z]
}

fn to_big<const W: usize>(a: [[Nat<W>; 4]; 4]) -> [[BigUint; 4]; 4] {
    a.map(|row| row.map(|v| v.into_biguint()))
}

/// The entries `(f, f')` of `T` that the three discrepancies use (every non-zero entry of
/// their `Gamma`, after `kappa (u_i + u_j)` is moved in), up to symmetry: `T` is symmetric.
const T_USED: [(usize, usize); 5] = [(0, 0), (0, 1), (0, 2), (0, 3), (1, 1)];

/// `T[f][f'] = sum_ij phi_f(i) phi_f'(j) min(key_i, key_j)` for the entries in [`T_USED`]
/// (both orders; the others are left 0), over the points in `key` order.
///
/// With `R_f = sum_(j before i) phi_f(j) key_j` the ordered pairs `(i, j)`, `(j, i)` give
/// `phi_f(i) R_f'(i) + phi_f'(i) R_f(i)`, and the diagonal `phi_f phi_f' key`; for the used
/// entries (`phi_0 = 1`, and `phi_1 phi_1 = phi_2 phi_0`) the diagonal sums are the final
/// `R_f`, so each point costs four products and four multiply-adds.
fn min_sums<const F: usize, const W: usize>(
    phi: &[[Nat<F>; 4]],
    key: &[Nat<F>],
    order: &[usize],
) -> [[Nat<W>; 4]; 4] {
    // acc0[f] = sum_i R_f(i) (phi_0 = 1); acc_f0[f] = sum_i phi_f(i) R_0(i); acc11.
    let mut acc0 = [Nat::<W>::ZERO; 4];
    let mut acc_f0 = [Nat::<W>::ZERO; 4];
    let mut acc11 = Nat::<W>::ZERO;
    let mut r = [Nat::<W>::ZERO; 4];
    for &i in order {
        let (p, y) = (&phi[i], &key[i]);
        for f in 0..4 {
            acc0[f].add(&r[f]);
        }
        for f in 1..4 {
            acc_f0[f].mul_add(&p[f], &r[0]);
        }
        acc11.mul_add(&p[1], &r[1]);
        r[0].add(y);
        for f in 1..4 {
            r[f].mul_add(&p[f], y);
        }
    }
    let mut t = [[Nat::<W>::ZERO; 4]; 4];
    // (0, 0): 2 sum R_0 + sum key.
    t[0][0] = acc0[0];
    t[0][0].add(&acc0[0]);
    t[0][0].add(&r[0]);
    for f in 1..4 {
        // (0, f) = (f, 0): sum R_f + sum phi_f R_0 + sum phi_f key.
        let mut v = acc0[f];
        v.add(&acc_f0[f]);
        v.add(&r[f]);
        t[0][f] = v;
        t[f][0] = v;
    }
    // (1, 1): 2 sum phi_1 R_1 + sum phi_1^2 key (= R_2 at the end).
    t[1][1] = acc11;
    t[1][1].add(&acc11);
    t[1][1].add(&r[2]);
    t
}

/// `K = sum_ij min(X_i, X_j) min(Y_i, Y_j)` for `H <= 62`, in native integers: `u64`
/// coordinates, `u128` merge sums (below `N 2^62`), the products into a wide accumulator.
fn k_one_limb<const W: usize>(xs: &[Nat<2>], ys: &[Nat<2>], by_x_desc: Vec<usize>) -> Nat<W> {
    let ops = native_ops();
    let items = by_x_desc.into_iter().map(|i| (ys[i].0[0], i)).collect();
    let mut k = Nat::<W>::ZERO;
    for (w, v, i) in earlier_min_sums(items, &ops) {
        // 2 w + v < (2N + 1) 2^62 < 2^128.
        let t = 2 * w + u128::from(v);
        k.mul_add(&xs[i], &Nat::<2>([t as u64, (t >> 64) as u64]));
    }
    k
}

/// `K` for any `H`, on fixed-width integers.
fn k_generic<const F: usize, const W: usize>(
    xs: &[Nat<F>],
    ys: &[Nat<F>],
    by_x_desc: Vec<usize>,
) -> Nat<W> {
    let ops = nat_ops::<F, W>();
    let items = by_x_desc.into_iter().map(|i| (ys[i], i)).collect();
    let mut k = Nat::<W>::ZERO;
    for (w, v, i) in earlier_min_sums(items, &ops) {
        let mut t = w;
        t.add(&w);
        t.add(&v);
        k.mul_add(&xs[i], &t);
    }
    k
}

/// The sums with features of `F` limbs (`2^(2H)` fits) and accumulators of `W` limbs.
fn sums_at<const F: usize, const W: usize>(points: &[Point], h: u32) -> Sums {
    let fx: Vec<[Nat<F>; 4]> = points.iter().map(|p| features(p.x(), h)).collect();
    let fy: Vec<[Nat<F>; 4]> = points.iter().map(|p| features(p.y(), h)).collect();
    let mut m = [[Nat::<W>::ZERO; 4]; 4];
    for (a, b) in fx.iter().zip(&fy) {
        for f in 0..4 {
            for g in 0..4 {
                m[f][g].mul_add(&a[f], &b[g]);
            }
        }
    }
    let xs: Vec<Nat<F>> = fx.iter().map(|a| a[1]).collect();
    let ys: Vec<Nat<F>> = fy.iter().map(|a| a[1]).collect();
    let order = |v: &[Nat<F>]| -> Vec<usize> {
        let mut o: Vec<usize> = (0..v.len()).collect();
        o.sort_unstable_by(|&i, &j| v[i].cmp(&v[j]));
        o
    };
    let ty = min_sums::<F, W>(&fx, &ys, &order(&ys));
    let tx = min_sums::<F, W>(&fy, &xs, &order(&xs));
    drop((fx, fy));
    // K: points by decreasing X, so that min(X_i, X_j) = X_i for every earlier j.
    let mut by_x = order(&xs);
    by_x.reverse();
    let k: Nat<W> = if F == 2 && h <= 62 {
        let narrow = |v: &[Nat<F>]| -> Vec<Nat<2>> { v.iter().map(|a| Nat([a.0[0], 0])).collect() };
        k_one_limb(&narrow(&xs), &narrow(&ys), by_x)
    } else {
        k_generic(&xs, &ys, by_x)
    };
    Sums {
        h,
        m: to_big(m),
        ty: to_big(ty),
        tx: to_big(tx),
        k: k.into_biguint(),
    }
}

fn sums(points: &[Point]) -> Sums {
    let g = points
        .iter()
        .map(|p| fraction_bits(p.x()).max(fraction_bits(p.y())))
        .max()
        .unwrap_or(0);
    let h = g.max(1);
    // Limbs for N < 2^40 and the widest sum below N^2 2^(5H + 2): 5H + 84 bits, plus one
    // spare limb for the intermediate products.
    // Features up to 2^(2H): 2H + 1 bits.
    match h {
        0..=62 => sums_at::<2, 8>(points, h),
        63..=126 => sums_at::<4, 13>(points, h),
        127..=254 => sums_at::<8, 23>(points, h),
        255..=510 => sums_at::<16, 43>(points, h),
        _ => sums_at::<34, 88>(points, h),
    }
}

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

/// The coefficients of one discrepancy (see the module doc).
struct Def {
    c0: BigRational,
    c1: BigRational,
    gamma: [BigRational; 4],
    big_gamma: [[BigRational; 4]; 4],
    kappa: BigRational,
}

fn def(kind: L2Kind) -> Def {
    let z = || q(0, 1);
    let mut gg: [[BigRational; 4]; 4] = std::array::from_fn(|_| std::array::from_fn(|_| z()));
    match kind {
        // s = 1 + |z|/2 - z^2/2 = 7/8 + u/2 - u^2/2 + |z|/2 (z^2 = u^2 - u + 1/4);
        // g = 1 + |z_i|/2 + |z_j|/2 - |d|/2.
        L2Kind::Centered => {
            gg[0][0] = q(1, 1);
            gg[3][0] = q(1, 2);
            gg[0][3] = q(1, 2);
            Def {
                c0: q(169, 144),
                c1: q(-2, 1),
                gamma: [q(7, 8), q(1, 2), q(-1, 2), q(1, 2)],
                big_gamma: gg,
                kappa: q(-1, 2),
            }
        }
        // g = 3/2 - |d| + d^2 = 3/2 + u_i^2 - 2 u_i u_j + u_j^2 - |d|.
        L2Kind::WrapAround => {
            gg[0][0] = q(3, 2);
            gg[2][0] = q(1, 1);
            gg[0][2] = q(1, 1);
            gg[1][1] = q(-2, 1);
            Def {
                c0: q(-16, 9),
                c1: z(),
                gamma: [z(), z(), z(), z()],
                big_gamma: gg,
                kappa: q(-1, 1),
            }
        }
        // s = 5/3 - |z|/4 - z^2/4 = 77/48 + u/4 - u^2/4 - |z|/4;
        // g = 15/8 - |z_i|/4 - |z_j|/4 + u_i^2/2 - u_i u_j + u_j^2/2 - 3|d|/4.
        L2Kind::Mixture => {
            gg[0][0] = q(15, 8);
            gg[3][0] = q(-1, 4);
            gg[0][3] = q(-1, 4);
            gg[2][0] = q(1, 2);
            gg[0][2] = q(1, 2);
            gg[1][1] = q(-1, 1);
            Def {
                c0: q(361, 144),
                c1: q(-2, 1),
                gamma: [q(77, 48), q(1, 4), q(-1, 4), q(-1, 4)],
                big_gamma: gg,
                kappa: q(-3, 4),
            }
        }
    }
}

/// `v / 2^(h e)` as a rational.
fn scaled(v: &BigUint, h: u32, e: u32) -> BigRational {
    BigRational::new(
        BigInt::from(v.clone()),
        BigInt::from(1) << (h as usize * e as usize),
    )
}

fn assemble(kind: L2Kind, n: usize, s: &Sums) -> L2Discrepancy {
    let d = def(kind);
    let h = s.h;
    let mr: [[BigRational; 4]; 4] =
        std::array::from_fn(|f| std::array::from_fn(|g| scaled(&s.m[f][g], h, DEG[f] + DEG[g])));
    let mut single = q(0, 1);
    for (gf, row) in d.gamma.iter().zip(&mr) {
        for (gg, m) in d.gamma.iter().zip(row) {
            single += gf * gg * m;
        }
    }
    let mut gp = d.big_gamma.clone();
    gp[1][0] += &d.kappa;
    gp[0][1] += &d.kappa;
    let lambda = q(-2, 1) * &d.kappa;
    let nz: Vec<(usize, usize)> = (0..16)
        .map(|k| (k / 4, k % 4))
        .filter(|&(f, g)| gp[f][g] != q(0, 1))
        .collect();
    let mut pair = q(0, 1);
    for &(f, f2) in &nz {
        for &(g, g2) in &nz {
            pair += &gp[f][f2] * &gp[g][g2] * &mr[f][g] * &mr[f2][g2];
        }
    }
    debug_assert!(
        nz.iter()
            .all(|&(f, g)| T_USED.contains(&(f.min(g), f.max(g))))
    );
    let mut t = q(0, 1);
    for &(f, f2) in &nz {
        let e = DEG[f] + DEG[f2] + 1;
        t += &gp[f][f2] * (scaled(&s.ty[f][f2], h, e) + scaled(&s.tx[f][f2], h, e));
    }
    pair += &lambda * t;
    pair += &lambda * &lambda * scaled(&s.k, h, 2);
    let nn = BigRational::from_integer(BigInt::from(n));
    let squared = d.c0 + d.c1 * single / &nn + pair / (&nn * &nn);
    let squared_f64 = to_f64_nearest(&squared);
    L2Discrepancy {
        kind,
        n,
        value: squared_f64.sqrt(),
        squared_f64,
        squared,
    }
}

/// The three discrepancies at once, sharing their sums: `[centered, wrap-around, mixture]`.
///
/// Errors with [`BoxError::Empty`] for no points.
///
/// ```
/// use box_discrepancy::{l2_family, Point};
/// let [cd, wd, md] = l2_family(&[Point::new(0.5, 0.5).unwrap()]).unwrap();
/// // One point at the centre: CD^2 = (13/12)^2 - 2 + 1 = 25/144.
/// assert_eq!(cd.squared.to_string(), "25/144");
/// // WD^2 = -(4/3)^2 + (3/2)^2 = 17/36; MD^2 = (19/12)^2 - 2 (5/3)^2 + (15/8)^2 = 269/576.
/// assert_eq!(wd.squared.to_string(), "17/36");
/// assert_eq!(md.squared.to_string(), "269/576");
/// ```
pub fn l2_family(points: &[Point]) -> Result<[L2Discrepancy; 3], BoxError> {
    if points.is_empty() {
        return Err(BoxError::Empty);
    }
    let s = sums(points);
    Ok([L2Kind::Centered, L2Kind::WrapAround, L2Kind::Mixture]
        .map(|k| assemble(k, points.len(), &s)))
}

/// One discrepancy of the family (see [`l2_family()`]), in `O(N log N)`, exactly.
///
/// ```
/// use box_discrepancy::{l2_discrepancy, L2Kind, Point};
/// let p = [Point::new(0.0, 0.0).unwrap()];
/// // A corner point: CD^2 = (13/12)^2 - 2 (1 + 1/4 - 1/8)^2 + (1 + 1/4 + 1/4)^2 = 257/288.
/// let cd = l2_discrepancy(&p, L2Kind::Centered).unwrap();
/// assert_eq!(cd.squared.to_string(), "257/288");
/// ```
pub fn l2_discrepancy(points: &[Point], kind: L2Kind) -> Result<L2Discrepancy, BoxError> {
    if points.is_empty() {
        return Err(BoxError::Empty);
    }
    Ok(assemble(kind, points.len(), &sums(points)))
}
