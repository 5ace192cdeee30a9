//! The linear programs of the minimax descent, and the three solvers it chooses between.

mod pdhg;

/// Which solver takes a program: the interior point up to `interior_point_vars` variables, the
/// first-order method (with its iteration budget) above `first_order_vars`, the simplex between.
pub(crate) struct Choice {
    pub(crate) interior_point_vars: usize,
    pub(crate) first_order_vars: usize,
    pub(crate) first_order_iterations: usize,
}

/// A linear program `minimise x[objective] subject to rows . x <= rhs, lo <= x <= hi`.
///
/// Three solvers, by size ([`Lp::minimise`]):
/// - the interior-point method of [`clarabel`] for small programs (on the highly degenerate
///   programs of a flattened maximum at `N = 1024` it is about three times faster than a
///   simplex per round, and its central solutions spread the moves);
/// - the restarted primal-dual hybrid gradient of [`pdhg`] for large ones: at `N = 4096`
///   (7 000 lines, 8 000 moves) about 2 s a round, where the interior point's factorisation
///   fills in (70 s) and the simplex pivots for 10 to 40 s; it stops at a certified gap of 2%
///   of its gain or at its iteration budget, whichever comes first (the descent's steps are as
///   good as the simplex's);
/// - the sparse simplex of [`microlp`], exact up to rounding, between the two thresholds
///   (none by default; the tests hold the three to one another).
#[derive(Default)]
pub(crate) struct Lp {
    pub(crate) bounds: Vec<(f64, f64)>,
    pub(crate) rows: Vec<(Vec<(usize, f64)>, f64)>,
}

impl Lp {
    pub(crate) fn add_var(&mut self, bounds: (f64, f64)) -> usize {
        self.bounds.push(bounds);
        self.bounds.len() - 1
    }

    /// Adds `row . x <= rhs`; a variable named twice (a line through two equal points) gets the
    /// sum of its coefficients.
    pub(crate) fn add_le(&mut self, mut row: Vec<(usize, f64)>, rhs: f64) {
        row.sort_by_key(|&(j, _)| j);
        let mut merged: Vec<(usize, f64)> = Vec::with_capacity(row.len());
        for (j, c) in row {
            match merged.last_mut() {
                Some((k, sum)) if *k == j => *sum += c,
                _ => merged.push((j, c)),
            }
        }
        self.rows.push((merged, rhs));
    }

    /// The solution, or `None` when the solver does not report one, from the solver `choice`
    /// names for this program's size.
    pub(crate) fn minimise(&self, objective: usize, choice: &Choice) -> Option<Vec<f64>> {
        let n = self.bounds.len();
        if n <= choice.interior_point_vars {
            self.interior_point(objective)
        } else if n > choice.first_order_vars {
            let settings = pdhg::Settings {
                max_iterations: choice.first_order_iterations,
                ..pdhg::Settings::default()
            };
            pdhg::solve(self, objective, &settings)
        } else {
            self.simplex(objective)
        }
    }

    fn simplex(&self, objective: usize) -> Option<Vec<f64>> {
        use microlp::{ComparisonOp, OptimizationDirection, Problem};
        let mut lp = Problem::new(OptimizationDirection::Minimize);
        let vars: Vec<_> = self
            .bounds
            .iter()
            .enumerate()
            .map(|(j, &b)| lp.add_var(if j == objective { 1.0 } else { 0.0 }, b))
            .collect();
        for (row, rhs) in &self.rows {
            let expr: Vec<_> = row.iter().map(|&(j, c)| (vars[j], c)).collect();
            lp.add_constraint(expr.as_slice(), ComparisonOp::Le, *rhs);
        }
        let solution = lp.solve().ok()?.into_solution().ok()?;
        Some(vars.iter().map(|&v| solution.var_value(v)).collect())
    }

    fn interior_point(&self, objective: usize) -> Option<Vec<f64>> {
        use clarabel::algebra::CscMatrix;
        use clarabel::solver::{
            DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
        };
        let nv = self.bounds.len();
        let (mut ri, mut ci, mut vals, mut rhs) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for (row, b) in &self.rows {
            for &(j, c) in row {
                ri.push(rhs.len());
                ci.push(j);
                vals.push(c);
            }
            rhs.push(*b);
        }
        for (j, &(lo, hi)) in self.bounds.iter().enumerate() {
            for (c, b) in [(1.0, hi), (-1.0, -lo)] {
                ri.push(rhs.len());
                ci.push(j);
                vals.push(c);
                rhs.push(b);
            }
        }
        let m = rhs.len();
        let a = CscMatrix::new_from_triplets(m, nv, ri, ci, vals);
        let p = CscMatrix::zeros((nv, nv));
        let mut q = vec![0.0; nv];
        q[objective] = 1.0;
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(100)
            .tol_gap_abs(1e-6)
            .tol_gap_rel(1e-6)
            .build()
            .ok()?;
        let mut solver =
            DefaultSolver::new(&p, &q, &a, &rhs, &[NonnegativeConeT(m)], settings).ok()?;
        solver.solve();
        matches!(
            solver.solution.status,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        )
        .then(|| solver.solution.x.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::{Lp, pdhg};
    use pattern_search::rng::SearchRng;

    /// A minimax program of the shape the descent builds: `terms` rows `t >= a + g . w` over
    /// `vars` box-bounded moves, and `guards` side constraints `h . w <= e` with `e > 0` (no
    /// move is feasible).
    fn program(rng: &mut SearchRng, vars: usize, terms: usize, guards: usize) -> (Lp, usize) {
        let mut lp = Lp::default();
        let t = lp.add_var((0.0, 2.0));
        let w: Vec<usize> = (0..vars).map(|_| lp.add_var((-1.0, 1.0))).collect();
        let pick = |rng: &mut SearchRng, scale: f64| -> Vec<(usize, f64)> {
            (0..4)
                .map(|_| {
                    (
                        w[rng.below(w.len() as u64) as usize],
                        scale * (rng.unit() - 0.5),
                    )
                })
                .collect()
        };
        for _ in 0..terms {
            let mut row = vec![(t, -1.0)];
            row.extend(pick(rng, 0.2));
            lp.add_le(row, -(0.9 + 0.1 * rng.unit()));
        }
        for _ in 0..guards {
            let row = pick(rng, 2.0);
            lp.add_le(row, 0.05 + rng.unit());
        }
        (lp, t)
    }

    fn assert_feasible(lp: &Lp, x: &[f64], tolerance: f64) {
        for (row, rhs) in &lp.rows {
            let lhs: f64 = row.iter().map(|&(j, c)| c * x[j]).sum();
            assert!(lhs <= rhs + tolerance, "{lhs} > {rhs}");
        }
    }

    /// The three solvers agree on the optimum of minimax programs of the descent's shape, with
    /// and without side constraints: the interior point and the simplex to `1e-5`, the
    /// first-order method within its stopping rule (2% of its gain over no move).
    #[test]
    fn the_three_solvers_agree() {
        let mut rng = SearchRng::from_seed(5);
        for (vars, terms, guards) in [(60, 200, 0), (60, 200, 40), (300, 600, 100), (20, 400, 0)] {
            let (lp, t) = program(&mut rng, vars, terms, guards);
            let ipm = lp.interior_point(t).expect("solved");
            let simplex = lp.simplex(t).expect("solved");
            let settings = pdhg::Settings {
                max_iterations: 400_000,
                ..pdhg::Settings::default()
            };
            let first = pdhg::solve(&lp, t, &settings).expect("a descent");
            assert!(
                (ipm[t] - simplex[t]).abs() < 1e-5,
                "{} {}",
                ipm[t],
                simplex[t]
            );
            for x in [&ipm, &simplex] {
                assert_feasible(&lp, x, 1e-6);
            }
            // The first-order point is feasible (its t is the repaired value), not better than
            // the optimum, and within its certified gap of it.
            assert_feasible(&lp, &first, 1e-9);
            let start = pdhg::repaired(&lp, t, &vec![0.0; lp.bounds.len()]).0;
            assert!(
                first[t] >= simplex[t] - 1e-9,
                "{} < {}",
                first[t],
                simplex[t]
            );
            assert!(
                first[t] - simplex[t] <= 0.02 * (start - first[t]) + 1e-9,
                "first order {} against {} from {start}",
                first[t],
                simplex[t]
            );
            assert!(
                simplex[t] < start - 1e-3,
                "the moves lower the maximum: {}",
                simplex[t]
            );
        }
    }

    /// The repaired objective is the least `t` the terms allow; a row without `t` counts as a
    /// side constraint; and when no move lowers the maximum the first-order method proposes
    /// nothing.
    #[test]
    fn the_first_order_method_repairs_and_declines() {
        let mut lp = Lp::default();
        let t = lp.add_var((0.0, 2.0));
        let w = lp.add_var((-1.0, 1.0));
        lp.add_le(vec![(t, -1.0), (w, 0.5)], -0.5); // t >= 0.5 + 0.5 w
        lp.add_le(vec![(t, -2.0), (w, -1.0)], -1.0); // t >= 0.5 - 0.5 w
        lp.add_le(vec![(w, 1.0)], 0.25); // w <= 0.25
        assert_eq!(pdhg::repaired(&lp, t, &[0.0, 0.5]), (0.75, 0.25));
        assert_eq!(pdhg::repaired(&lp, t, &[0.0, -1.0]), (1.0, 0.0));
        // The optimum is w = 0, t = 0.5: no move, so nothing to propose.
        assert_eq!(pdhg::solve(&lp, t, &pdhg::Settings::default()), None);
        // A constant term above the others: nothing lowers the maximum either.
        let mut flat = Lp::default();
        let t = flat.add_var((0.0, 2.0));
        let w = flat.add_var((-1.0, 1.0));
        flat.add_le(vec![(t, -1.0)], -0.9);
        flat.add_le(vec![(t, -1.0), (w, 0.1)], -0.5);
        assert_eq!(pdhg::solve(&flat, t, &pdhg::Settings::default()), None);
    }
}
