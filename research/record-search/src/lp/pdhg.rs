//! A restarted primal-dual hybrid gradient method for the descent's largest programs: the
//! first-order method of PDLP (Applegate, Díaz, Hinder, Lu, Lubin, O'Donoghue and Schudy,
//! *Practical large-scale linear programming using primal-dual hybrid gradient*, NeurIPS 2021),
//! cut down to what these programs need: Ruiz equilibration, Pock-Chambolle diagonal steps,
//! restarts to the average and the primal weight. Each iteration costs two sparse products, so
//! a program of 7 000 terms over 8 000 moves takes about a second (5 000 iterations, measured
//! in `docs/pattern-search.md`) where the simplex pivots for half a minute.
//!
//! # The programs it solves
//! `minimise x[t]` over a bounded box subject to rows `K x <= b`, where every row either bounds
//! `t` from below (its coefficient on `t` is negative: a term of the maximum) or does not name
//! `t` (a side constraint: the guards). Two quantities are exact consequences of that shape
//! (computed in `f64`, as every solver here is):
//! - the *repaired objective* of any `x`: the least `t` its terms allow, and its side
//!   constraints' largest violation;
//! - the *dual bound* of any `y >= 0`: `min over the box of (c + K^T y) . x - b . y`, a lower
//!   bound on the optimum because the box is bounded.
//!
//! The solve stops when the best repaired objective is within `gain_fraction` of its gain over
//! the start (no move) of the best dual bound, or after `max_iterations`. Like the other
//! solvers, it only proposes: the descent's exact decision accepts or rejects the step.

use super::Lp;

/// When [`solve`] stops.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Settings {
    /// The iteration budget.
    pub max_iterations: usize,
    /// Stop when the certified gap is at most this fraction of the gain over no move.
    pub gain_fraction: f64,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            max_iterations: 5_000,
            gain_fraction: 0.02,
        }
    }
}

/// Rows, compressed (also used for the transpose).
struct Sparse {
    start: Vec<usize>,
    col: Vec<usize>,
    val: Vec<f64>,
}

impl Sparse {
    fn from_rows(rows: &[Vec<(usize, f64)>]) -> Sparse {
        let mut s = Sparse {
            start: vec![0],
            col: Vec::new(),
            val: Vec::new(),
        };
        for row in rows {
            for &(j, c) in row {
                s.col.push(j);
                s.val.push(c);
            }
            s.start.push(s.col.len());
        }
        s
    }

    fn transpose(&self, ncols: usize) -> Sparse {
        let mut cols: Vec<Vec<(usize, f64)>> = vec![Vec::new(); ncols];
        for i in 0..self.start.len() - 1 {
            for k in self.start[i]..self.start[i + 1] {
                cols[self.col[k]].push((i, self.val[k]));
            }
        }
        Sparse::from_rows(&cols)
    }

    fn rows(&self) -> usize {
        self.start.len() - 1
    }

    /// `out = self . x`.
    fn apply(&self, x: &[f64], out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate() {
            *o = (self.start[i]..self.start[i + 1])
                .map(|k| self.val[k] * x[self.col[k]])
                .sum();
        }
    }

    fn abs_sums(&self) -> Vec<f64> {
        (0..self.rows())
            .map(|i| {
                self.val[self.start[i]..self.start[i + 1]]
                    .iter()
                    .map(|v| v.abs())
                    .sum()
            })
            .collect()
    }

    fn abs_max(&self, i: usize) -> f64 {
        self.val[self.start[i]..self.start[i + 1]]
            .iter()
            .fold(0.0, |m, v| m.max(v.abs()))
    }
}

/// The repaired objective of `x` (its terms' least `t`) and the side constraints' largest
/// violation, on the unscaled program.
pub(crate) fn repaired(lp: &Lp, objective: usize, x: &[f64]) -> (f64, f64) {
    let mut t = lp.bounds[objective].0;
    let mut violation: f64 = 0.0;
    for (row, rhs) in &lp.rows {
        let mut ct = 0.0;
        let mut s = -rhs;
        for &(j, c) in row {
            if j == objective {
                ct = c;
            } else {
                s += c * x[j];
            }
        }
        if ct < 0.0 {
            t = t.max(s / -ct);
        } else {
            violation = violation.max(s + ct * x[objective]);
        }
    }
    (t, violation)
}

/// The program in scaled form, `K' = D_r K D_c`, with its steps.
struct Scaled {
    k: Sparse,
    kt: Sparse,
    b: Vec<f64>,
    c: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// Column scaling: an unscaled `x` is `dc * x'`.
    dc: Vec<f64>,
    tau: Vec<f64>,
    sigma: Vec<f64>,
}

impl Scaled {
    fn new(lp: &Lp, objective: usize) -> Scaled {
        let (m, nv) = (lp.rows.len(), lp.bounds.len());
        let mut rows: Vec<Vec<(usize, f64)>> = lp.rows.iter().map(|(r, _)| r.clone()).collect();
        let (mut dr, mut dc) = (vec![1.0; m], vec![1.0; nv]);
        // Ruiz: scale rows, then columns, towards unit infinity norms.
        for _ in 0..10 {
            for (i, row) in rows.iter_mut().enumerate() {
                let mx = row.iter().fold(0.0f64, |a, &(_, c)| a.max(c.abs()));
                if mx > 0.0 {
                    let f = 1.0 / mx.sqrt();
                    dr[i] *= f;
                    row.iter_mut().for_each(|e| e.1 *= f);
                }
            }
            let kt = Sparse::from_rows(&rows).transpose(nv);
            let f: Vec<f64> = (0..nv)
                .map(|j| {
                    let mx = kt.abs_max(j);
                    if mx > 0.0 { 1.0 / mx.sqrt() } else { 1.0 }
                })
                .collect();
            for row in &mut rows {
                row.iter_mut().for_each(|e| e.1 *= f[e.0]);
            }
            dc.iter_mut().zip(&f).for_each(|(d, f)| *d *= f);
        }
        let k = Sparse::from_rows(&rows);
        let kt = k.transpose(nv);
        let inverse = |s: f64| if s > 0.0 { 0.95 / s } else { 1.0 };
        let mut c = vec![0.0; nv];
        c[objective] = dc[objective];
        Scaled {
            b: lp.rows.iter().zip(&dr).map(|((_, b), d)| b * d).collect(),
            c,
            lo: lp.bounds.iter().zip(&dc).map(|(b, d)| b.0 / d).collect(),
            hi: lp.bounds.iter().zip(&dc).map(|(b, d)| b.1 / d).collect(),
            tau: kt.abs_sums().into_iter().map(inverse).collect(),
            sigma: k.abs_sums().into_iter().map(inverse).collect(),
            k,
            kt,
            dc,
        }
    }

    /// The dual bound of `y` given `kty = K'^T y` (the same value unscaled).
    fn dual_bound(&self, y: &[f64], kty: &[f64]) -> f64 {
        let box_part: f64 = (0..self.c.len())
            .map(|j| {
                let r = self.c[j] + kty[j];
                (self.lo[j] * r).min(self.hi[j] * r)
            })
            .sum();
        box_part - self.b.iter().zip(y).map(|(b, y)| b * y).sum::<f64>()
    }

    /// The KKT error of `(x, y)`: the primal residual and the gap, in the scaled program.
    fn kkt(&self, x: &[f64], kx: &[f64], y: &[f64], kty: &[f64]) -> f64 {
        let primal: f64 = kx
            .iter()
            .zip(&self.b)
            .map(|(a, b)| (a - b).max(0.0).powi(2))
            .sum();
        let objective: f64 = self.c.iter().zip(x).map(|(c, x)| c * x).sum();
        let gap = objective - self.dual_bound(y, kty);
        (primal + gap * gap).sqrt()
    }
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The best point found (unscaled, its objective set to the repaired value), or `None` when no
/// point improves on no move without violating a side constraint.
pub(crate) fn solve(lp: &Lp, objective: usize, settings: &Settings) -> Option<Vec<f64>> {
    let s = Scaled::new(lp, objective);
    let (m, nv) = (s.k.rows(), s.c.len());
    let unscale = |x: &[f64]| -> Vec<f64> { x.iter().zip(&s.dc).map(|(x, d)| x * d).collect() };
    // Start from no move, with the objective at its repaired value.
    let mut x: Vec<f64> = (0..nv).map(|j| 0.0f64.clamp(s.lo[j], s.hi[j])).collect();
    let (start_value, _) = repaired(lp, objective, &unscale(&x));
    x[objective] = (start_value / s.dc[objective]).clamp(s.lo[objective], s.hi[objective]);
    let mut y = vec![0.0; m];
    let (mut kx, mut kty) = (vec![0.0; m], vec![0.0; nv]);
    s.k.apply(&x, &mut kx);
    let (mut next, mut knext) = (vec![0.0; nv], vec![0.0; m]);
    let (mut sum_x, mut sum_y) = (vec![0.0; nv], vec![0.0; m]);
    let (mut last_x, mut last_y) = (x.clone(), y.clone());
    let mut last_kkt = s.kkt(&x, &kx, &y, &kty);
    let mut previous_kkt = f64::INFINITY;
    let mut weight = 1.0;
    let mut since_restart = 0usize;
    let (mut best, mut best_value, mut best_dual) = (None, start_value, f64::NEG_INFINITY);
    let (mut avg_kx, mut avg_kty) = (vec![0.0; m], vec![0.0; nv]);
    for iteration in 1..=settings.max_iterations {
        for j in 0..nv {
            let step = s.tau[j] / weight;
            next[j] = (x[j] - step * (s.c[j] + kty[j])).clamp(s.lo[j], s.hi[j]);
        }
        s.k.apply(&next, &mut knext);
        for i in 0..m {
            let step = s.sigma[i] * weight;
            y[i] = (y[i] + step * (2.0 * knext[i] - kx[i] - s.b[i])).max(0.0);
        }
        std::mem::swap(&mut x, &mut next);
        std::mem::swap(&mut kx, &mut knext);
        s.kt.apply(&y, &mut kty);
        sum_x.iter_mut().zip(&x).for_each(|(a, v)| *a += v);
        sum_y.iter_mut().zip(&y).for_each(|(a, v)| *a += v);
        since_restart += 1;
        if iteration % 64 != 0 {
            continue;
        }
        let avg_x: Vec<f64> = sum_x.iter().map(|v| v / since_restart as f64).collect();
        let avg_y: Vec<f64> = sum_y.iter().map(|v| v / since_restart as f64).collect();
        s.k.apply(&avg_x, &mut avg_kx);
        s.kt.apply(&avg_y, &mut avg_kty);
        // The certificate: the best repaired point and the best dual bound so far.
        for (px, py, pkty) in [(&x, &y, &kty), (&avg_x, &avg_y, &avg_kty)] {
            best_dual = best_dual.max(s.dual_bound(py, pkty));
            let point = unscale(px);
            let (value, violation) = repaired(lp, objective, &point);
            if violation <= 1e-9 && value < best_value {
                best_value = value;
                best = Some(point);
            }
        }
        let gain = start_value - best_value;
        if best.is_some() && best_value - best_dual <= settings.gain_fraction * gain {
            break;
        }
        // Restart to the better of the current point and the average (PDLP's criteria).
        let current_kkt = s.kkt(&x, &kx, &y, &kty);
        let average_kkt = s.kkt(&avg_x, &avg_kx, &avg_y, &avg_kty);
        let candidate_kkt = current_kkt.min(average_kkt);
        let restart = candidate_kkt <= 0.2 * last_kkt
            || (candidate_kkt <= 0.8 * last_kkt && candidate_kkt > previous_kkt)
            || since_restart as f64 >= 0.36 * iteration as f64;
        previous_kkt = candidate_kkt;
        if !restart {
            continue;
        }
        if average_kkt < current_kkt {
            x = avg_x;
            y = avg_y;
            kx.copy_from_slice(&avg_kx);
            kty.copy_from_slice(&avg_kty);
        }
        let (dx, dy) = (distance(&x, &last_x), distance(&y, &last_y));
        if dx > 1e-10 && dy > 1e-10 {
            // PDLP's update, halfway (geometrically) towards the ratio of the moves.
            weight = (weight * dy / dx).sqrt();
        }
        last_x.copy_from_slice(&x);
        last_y.copy_from_slice(&y);
        last_kkt = candidate_kkt;
        previous_kkt = f64::INFINITY;
        sum_x.iter_mut().for_each(|v| *v = 0.0);
        sum_y.iter_mut().for_each(|v| *v = 0.0);
        since_restart = 0;
    }
    best.map(|mut point| {
        point[objective] = best_value;
        point
    })
}
