//! Threshold accepting over point sets invariant under a rotation of the square about its
//! centre: the half-turn (`c2`, orbits of 2) or the quarter-turn (`c4`, orbits of 4). The
//! square's symmetries map half-planes to half-planes, so the edge discrepancy is invariant under
//! them, and a symmetric set has `N / |G|` free points instead of `N`.
//!
//! ```text
//! cargo run --release -p record-search --example symmetric -- N GROUP ITERATIONS SEED [OUT] [key=value ...]
//! ```
//!
//! The start takes `N / |G|` uniform points (from the seed's stream) as orbit representatives.
//! Each iteration moves one representative (a uniform index) by a triangular step of up to `step`
//! in each coordinate, or with probability `jump` to a uniform point; the whole orbit moves
//! with it. The move is accepted iff the new exact `D` (by `primal_sweep::sweep`, from scratch)
//! is below `D + slack`, an exact comparison of rationals. Schedule as
//! [`record_search::anneal`]: `stages` stages, slack falling linearly from `slack / N` to 0,
//! step geometrically from `step0 / sqrt(N)` to `step1 / sqrt(N)`, each stage from the best set.
//! Coordinates are multiples of `2^-20`, so every orbit point is exact (`1 - y` is exact).
//! Keys: `stages`, `slack`, `step0`, `step1`, `jump`.
use geom_predicates::Point;
use geom_predicates::exact::{rational, to_f64};
use num_rational::BigRational;
use pattern_search::rng::SearchRng;
use std::time::Instant;

fn orbit(p: (f64, f64), group: usize) -> Vec<Point> {
    let (x, y) = p;
    let pts = match group {
        2 => vec![(x, y), (1.0 - x, 1.0 - y)],
        4 => vec![(x, y), (1.0 - y, x), (1.0 - x, 1.0 - y), (y, 1.0 - x)],
        _ => unreachable!(),
    };
    pts.into_iter()
        .map(|(a, b)| Point::new(a, b).expect("in the square"))
        .collect()
}

fn expand(reps: &[(f64, f64)], group: usize) -> Vec<Point> {
    reps.iter().flat_map(|&r| orbit(r, group)).collect()
}

fn d_of(reps: &[(f64, f64)], group: usize) -> BigRational {
    primal_sweep::sweep(&expand(reps, group))
        .expect("not empty")
        .certificate
        .value
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 4 {
        eprintln!("usage: symmetric N c2|c4 ITERATIONS SEED [OUT] [key=value ...]");
        std::process::exit(2);
    }
    let n: usize = args[0].parse().expect("N");
    let group = match args[1].as_str() {
        "c2" => 2,
        "c4" => 4,
        g => panic!("unknown group {g}"),
    };
    assert_eq!(n % group, 0, "N must be a multiple of the orbit size");
    let iterations: u64 = args[2].parse().expect("ITERATIONS");
    let seed: u64 = args[3].parse().expect("SEED");
    let (mut stages, mut slack0, mut step0, mut step1, mut jump): (u64, f64, f64, f64, f64) =
        (40, 0.3, 0.3, 0.002, 0.02);
    let mut out = None;
    for a in &args[4..] {
        match a.split_once('=') {
            Some(("stages", v)) => stages = v.parse().unwrap(),
            Some(("slack", v)) => slack0 = v.parse().unwrap(),
            Some(("step0", v)) => step0 = v.parse().unwrap(),
            Some(("step1", v)) => step1 = v.parse().unwrap(),
            Some(("jump", v)) => jump = v.parse().unwrap(),
            Some((k, _)) => panic!("unknown parameter {k}"),
            None => out = Some(a.clone()),
        }
    }
    let t = Instant::now();
    let scale = (1u64 << 20) as f64;
    let snap = |v: f64| ((v * scale).round() / scale).clamp(0.0, 1.0);
    let mut rng = SearchRng::from_seed(seed);
    let k = n / group;
    let mut reps: Vec<(f64, f64)> = (0..k)
        .map(|_| (snap(rng.unit()), snap(rng.unit())))
        .collect();
    let mut d = d_of(&reps, group);
    let start = d.clone();
    let (mut best, mut best_d) = (reps.clone(), d.clone());
    let (mut accepted, mut stage, mut step, mut slack) = (0u64, u64::MAX, 0.0, rational(0.0));
    let nf = n as f64;
    for it in 1..=iterations {
        let s = ((it - 1) as u128 * stages as u128 / iterations as u128) as u64;
        if s != stage {
            stage = s;
            let frac = if stages == 1 {
                1.0
            } else {
                s as f64 / (stages - 1) as f64
            };
            if s > 0 && d > best_d {
                reps.clone_from(&best);
                d = best_d.clone();
            }
            slack = rational(slack0 * (1.0 - frac) / nf);
            step = step0 * (step1 / step0).powf(frac) / nf.sqrt();
        }
        let i = rng.below(k as u64) as usize;
        let (x, y) = reps[i];
        let q = if rng.unit() < jump {
            (snap(rng.unit()), snap(rng.unit()))
        } else {
            let dx = step * (rng.unit() - rng.unit());
            let dy = step * (rng.unit() - rng.unit());
            (snap(x + dx), snap(y + dy))
        };
        if q == reps[i] {
            continue;
        }
        let old = reps[i];
        reps[i] = q;
        let nd = d_of(&reps, group);
        if nd < &d + &slack {
            accepted += 1;
            d = nd;
            if d < best_d {
                best_d = d.clone();
                best.clone_from(&reps);
            }
        } else {
            reps[i] = old;
        }
    }
    let pts = expand(&best, group);
    assert_eq!(primal_sweep::sweep(&pts).unwrap().certificate.value, best_d);
    println!(
        "symmetric n={n} group=c{group} D_start={:.6} D={:.6} ({best_d}) D*N^(3/4)={:.4} \
         iterations={iterations} accepted={accepted} evaluations={} seconds={:.2} seed={seed}",
        to_f64(&start),
        to_f64(&best_d),
        to_f64(&best_d) * nf.powf(0.75),
        accepted + iterations,
        t.elapsed().as_secs_f64()
    );
    if let Some(path) = out {
        let mut s = String::new();
        for p in &pts {
            s.push_str(&format!("{:?} {:?}\n", p.x(), p.y()));
        }
        std::fs::write(&path, s).expect("writable output");
    }
}
