//! The fans of the points on a midline (`record_search::fan`), and the shift along the midline
//! that lowers the largest one: the move that takes a polished pattern off its midline floor.
//!
//! ```text
//! record-search midline_fan N START [OUT] [--steps K] [--bits B]
//! ```
//!
//! `START` as in the other programs (`file:PATH`, `jittered:S`, ...). Prints the pattern's
//! exact `D` (the branch-and-bound engine) and, for every point exactly on `y = 1/2` or
//! `x = 1/2`, its fan: the counts, the spread and the bound, exact, and whether the bound is
//! `D` (the point holds the maximum). With `OUT`, the point whose fan bound is largest is moved
//! along its midline by `k 2^-B` for every `|k| <= K` (default `K = 48`, `B` = 4 more bits than
//! `N` has, so steps of `1/(16 N)` at a power of two), each shift's fan is evaluated exactly,
//! and the set with the shift of least bound (the smallest `|k|` among ties; `k = 0` when no
//! shift lowers it) is written to `OUT` with its exact `D`. The shift only proposes: the new
//! set's other lines through the moved point change too, so its `D` is usually higher until a
//! polish (`record-search minimax`) has repaired them.
use crate::start::{Error, StartSpec, out_path, write_points};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use record_search::fan::{midline_fans, shift_scan};

/// `record-search midline_fan`: the fans of the points on a midline, and the shift that lowers
/// the largest.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Points of the pattern.
    n: usize,
    /// The pattern (jittered:S, halton, grid, uniform:S, lattice:..., file:PATH).
    start: StartSpec,
    /// Where to write the pattern with the shifted point (no shift without it).
    #[arg(value_parser = out_path)]
    out: Option<String>,
    /// Shifts of k 2^-bits for every |k| <= steps are evaluated.
    #[arg(long, default_value_t = 48)]
    steps: i64,
    /// The shift's unit is 2^-bits (default: 4 more bits than N has).
    #[arg(long)]
    bits: Option<i32>,
}

fn exact_d(points: &[Point]) -> Result<BigRational, Error> {
    let options = line_bound::Options {
        threads: 1,
        ..line_bound::Options::default()
    };
    Ok(line_bound::bound_with(points, &options)?
        .result
        .certificate
        .value)
}

/// Prints the fans and, with `OUT`, writes the shifted pattern.
pub fn run(args: Args) -> Result<(), Error> {
    let n = args.n;
    let points = args.start.pattern(n)?;
    let steps = args.steps;
    let bits = args
        .bits
        .unwrap_or(n.next_power_of_two().trailing_zeros() as i32 + 4);
    let nf = n as f64;
    let d = exact_d(&points)?;
    println!(
        "midline_fan n={n} start={} D={:.8} D*N={:.4}",
        args.start,
        to_f64(&d),
        to_f64(&d) * nf
    );
    let fans = midline_fans(&points);
    for (i, f) in &fans {
        println!(
            "point {i} ({:?}, {:?}) midline={:?} open_min={} closed_max={} spread={} bound={:.8} bound*N={:.4}{}",
            points[*i].x(),
            points[*i].y(),
            f.midline,
            f.open_min,
            f.closed_max,
            f.spread(),
            to_f64(&f.bound),
            to_f64(&f.bound) * nf,
            if f.bound == d { " (= D)" } else { "" }
        );
    }
    let Some(out) = args.out else {
        return Ok(());
    };
    let Some((index, fan)) = fans.first() else {
        println!("no point on a midline: nothing to shift");
        write_points(&out, &points)?;
        return Ok(());
    };
    let scan = shift_scan(&points, *index, (-f64::from(bits)).exp2(), steps);
    let best = scan
        .iter()
        .filter(|s| s.fan.bound < fan.bound)
        .min_by(|a, b| {
            a.fan
                .bound
                .cmp(&b.fan.bound)
                .then(a.steps.abs().cmp(&b.steps.abs()))
        });
    for s in scan.iter().filter(|s| s.fan.spread() < fan.spread()) {
        println!(
            "shift k={:+} to ({:?}, {:?}): spread={} bound*N={:.4}",
            s.steps,
            s.point.x(),
            s.point.y(),
            s.fan.spread(),
            to_f64(&s.fan.bound) * nf
        );
    }
    let mut moved = points.clone();
    match best {
        Some(s) => {
            moved[*index] = s.point;
            let d_new = exact_d(&moved)?;
            println!(
                "moved point {index} by k={:+} (2^-{bits} each) to ({:?}, {:?}): its fan's bound*N {:.4} -> {:.4}; D={:.8} D*N={:.4}",
                s.steps,
                s.point.x(),
                s.point.y(),
                to_f64(&fan.bound) * nf,
                to_f64(&s.fan.bound) * nf,
                to_f64(&d_new),
                to_f64(&d_new) * nf
            );
        }
        None => println!(
            "no shift within {steps} steps of 2^-{bits} lowers the fan: {out} is the start"
        ),
    }
    write_points(&out, &moved)
}
