//! Start patterns named on the command line, shared by the examples.
//!
//! `jittered:S` (the `sqrt(N) x sqrt(N)` jittered grid of seed `S`, or `jittered_n` when `N` is
//! not a square), `halton`, `grid` (cell centres, square `N`), `uniform:S`,
//! `lattice:ANGLE,SHEAR,ASPECT,JITTER,S` ([`record_search::starts::lattice`]; the angle in
//! degrees), or `file:PATH` (a point file, `x y` per line, `#` comments).
use sampling_patterns::Point;

/// The start pattern of `spec` with `n` points (panics with a message on a bad spec).
pub fn start_pattern(n: usize, spec: &str) -> Vec<Point> {
    let (kind, arg) = spec.split_once(':').unwrap_or((spec, ""));
    match kind {
        "jittered" => {
            let s: u64 = arg.parse().expect("jittered:SEED");
            let k = (n as f64).sqrt().round() as usize;
            if k * k == n {
                sampling_patterns::jittered(k, s).unwrap()
            } else {
                sampling_patterns::jittered_n(n, s).unwrap()
            }
        }
        "halton" => sampling_patterns::halton(n),
        "grid" => sampling_patterns::grid((n as f64).sqrt().round() as usize),
        "uniform" => sampling_patterns::uniform(n, arg.parse().expect("uniform:SEED")),
        "lattice" => {
            let v: Vec<&str> = arg.split(',').collect();
            assert_eq!(v.len(), 5, "lattice:ANGLE,SHEAR,ASPECT,JITTER,SEED");
            let f = |k: usize| v[k].parse::<f64>().expect("a number");
            record_search::starts::lattice(
                n,
                f(0).to_radians(),
                f(1),
                f(2),
                f(3),
                v[4].parse().expect("SEED"),
            )
            .expect("a lattice with n points")
        }
        "file" => {
            let text = std::fs::read_to_string(arg).expect("readable point file");
            text.lines()
                .map(|l| l.split('#').next().unwrap().trim())
                .filter(|l| !l.is_empty())
                .map(|l| {
                    let v: Vec<f64> = l
                        .split(|c: char| c == ',' || c.is_whitespace())
                        .filter(|t| !t.is_empty())
                        .map(|t| t.parse().expect("a number"))
                        .collect();
                    Point::new(v[0], v[1]).expect("a point in the unit square")
                })
                .collect()
        }
        _ => panic!("unknown start {spec}"),
    }
}

/// Writes a pattern as a point file: `x y` per line, shortest round-trip decimals (so it reads
/// back to the same `f64` coordinates, exactly).
#[allow(dead_code)] // each example uses what it needs
pub fn write_points(path: &str, points: &[Point]) {
    let mut s = String::new();
    for p in points {
        s.push_str(&format!("{:?} {:?}\n", p.x(), p.y()));
    }
    std::fs::write(path, s).expect("writable output");
}

/// Sets one of the schedule parameters that `AnnealParams` and `BoundAnnealParams` share from
/// a command-line `key=value` (`stages`, `slack`, `step0`, `step1`, `aimed`, `bits`, `reset`);
/// `false` when `key` is none of them. Panics with the key on a bad value.
#[allow(unused_macros)] // each example uses what it needs
macro_rules! set_schedule {
    ($params:expr, $key:expr, $value:expr) => {{
        let (key, value): (&str, &str) = ($key, $value);
        macro_rules! parse {
            () => {
                value
                    .parse()
                    .unwrap_or_else(|_| panic!("bad value {value} for {key}"))
            };
        }
        match key {
            "stages" => $params.stages = parse!(),
            "slack" => $params.slack_start = parse!(),
            "step0" => $params.step_start = parse!(),
            "step1" => $params.step_end = parse!(),
            "aimed" => $params.aimed_fraction = parse!(),
            "bits" => $params.grid_bits = parse!(),
            "reset" => $params.reset_to_best = value == "1",
            _ => {}
        }
        matches!(
            key,
            "stages" | "slack" | "step0" | "step1" | "aimed" | "bits" | "reset"
        )
    }};
}
