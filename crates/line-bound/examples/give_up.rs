//! The give-up rule measured: on each input, the bound engine's CPU time against the sweep's
//! (one thread each, best of three), whether it gave up, and the total CPU time of `K` shards
//! run one after another against one sweep, with their merge checked against the single run.
//!
//! `cargo run --release -p line-bound --example give_up -- [--shards K] INPUT ...`
//!
//! `INPUT` is a point file (`x y` per line) or a built-in set: `line:N` (N points within 1e-9
//! of one line), `midlines:N` (N/2 on each midline), `rays:N` (N/4 on each of four rays from the
//! centre), `jittered:N`, `halton:N`.

use geom_predicates::Point;
use line_bound::{Options, bound_shard, bound_with};

fn cpu_seconds() -> f64 {
    cpu_time::ProcessTime::now().as_duration().as_secs_f64()
}

/// The least CPU time of three runs of `f`, and its last result.
fn best_of_three<T>(mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..3 {
        let t = cpu_seconds();
        out = Some(f());
        best = best.min(cpu_seconds() - t);
    }
    (best, out.expect("three runs"))
}

/// A deterministic value in [0, 1) from `i` (SplitMix64).
fn unit(i: u64) -> f64 {
    let mut z = i.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

fn input(spec: &str) -> Vec<Point> {
    let p = |x: f64, y: f64| Point::new(x.clamp(0.0, 1.0), y.clamp(0.0, 1.0)).unwrap();
    let built_in = spec
        .split_once(':')
        .and_then(|(name, n)| Some((name, n.parse::<u64>().ok()?)));
    match built_in {
        Some(("line", n)) => (0..n)
            .map(|i| {
                let x = unit(2 * i);
                p(x, 0.3 + 0.4 * x + (unit(2 * i + 1) - 0.5) * 2e-9)
            })
            .collect(),
        Some(("midlines", n)) => (0..n)
            .map(|i| {
                if i % 2 == 0 {
                    p(0.5, unit(i))
                } else {
                    p(unit(i), 0.5)
                }
            })
            .collect(),
        Some(("rays", n)) => (0..n)
            .map(|i| {
                let angle = [0.3, 1.4, 2.5, 4.0][(i % 4) as usize];
                let r = 0.45 * unit(i);
                p(0.5 + r * f64::cos(angle), 0.5 + r * f64::sin(angle))
            })
            .collect(),
        Some(("jittered", n)) => sampling_patterns::jittered_n(n as usize, 1).expect("jittered"),
        Some(("halton", n)) => sampling_patterns::halton(n as usize),
        _ => std::fs::read_to_string(spec)
            .unwrap_or_else(|e| panic!("{spec}: {e}"))
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
            .map(|l| {
                let v: Vec<f64> = l
                    .split(|c: char| c.is_whitespace() || c == ',')
                    .filter(|s| !s.is_empty())
                    .map(|s| s.parse().expect("a number"))
                    .collect();
                p(v[0], v[1])
            })
            .collect(),
    }
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut shards = None;
    if let Some(i) = args.iter().position(|a| a == "--shards") {
        shards = Some(args[i + 1].parse::<usize>().expect("--shards K"));
        args.drain(i..i + 2);
    }
    let one = Options {
        threads: 1,
        ..Options::default()
    };
    println!(
        "| input | N | bound CPU s | sweep CPU s | bound / sweep | gave up | shards | shards CPU s | shards / sweep | merge = single |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for spec in &args {
        let pts = input(spec);
        let (t_bound, b) = best_of_three(|| bound_with(&pts, &one).unwrap());
        let (t_sweep, _) = best_of_three(|| primal_sweep::sweep(&pts).unwrap());
        let mut row = format!(
            "| {spec} | {} | {t_bound:.3} | {t_sweep:.3} | {:.2} | {} |",
            pts.len(),
            t_bound / t_sweep,
            b.stats.sweep_fallback
        );
        if let Some(k) = shards {
            let t = cpu_seconds();
            let parts: Vec<_> = (0..k)
                .map(|i| bound_shard(&pts, i, k, &one).unwrap())
                .collect();
            let t_shards = cpu_seconds() - t;
            let best = edge_core::canonical::best_of(parts.iter().map(|s| &s.result.certificate))
                .expect("k >= 1");
            let exact = parts
                .iter()
                .all(|s| s.upper.is_none() || s.below_lower_bound);
            row += &format!(
                " {k} | {t_shards:.3} | {:.2} | {} |",
                t_shards / t_sweep,
                exact && *best == b.result.certificate
            );
        } else {
            row += " - | - | - | - |";
        }
        println!("{row}");
    }
}
