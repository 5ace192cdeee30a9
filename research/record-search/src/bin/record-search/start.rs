//! Start patterns named on the command line, and the point files the programs write.
//!
//! A start is `jittered:S` (the `sqrt(N) x sqrt(N)` jittered grid of seed `S`, or `jittered_n`
//! when `N` is not a square), `halton`, `grid` (cell centres, square `N`), `uniform:S`,
//! `lattice:ANGLE,SHEAR,ASPECT,JITTER,S` ([`record_search::starts::lattice`]; the angle in
//! degrees), or `file:PATH` (a point file, `x y` or `x,y` per line, `#` comments). The spelling
//! is checked when the arguments are parsed; the points are built (and a file read) when the
//! program runs, by [`StartSpec::pattern`].
use sampling_patterns::Point;
use std::fmt;
use std::str::FromStr;

/// The error of a program: a message for the user.
pub type Error = Box<dyn std::error::Error>;

/// A parsed start pattern and the text it was parsed from (printed back in the result lines).
#[derive(Clone, Debug)]
pub struct StartSpec {
    text: String,
    kind: Kind,
}

#[derive(Clone, Debug)]
enum Kind {
    Jittered(u64),
    Halton,
    Grid,
    Uniform(u64),
    Lattice {
        angle_degrees: f64,
        shear: f64,
        aspect: f64,
        jitter: f64,
        seed: u64,
    },
    File(String),
}

const SPELLINGS: &str = "jittered:SEED, halton, grid, uniform:SEED, \
                         lattice:ANGLE,SHEAR,ASPECT,JITTER,SEED or file:PATH";

impl FromStr for StartSpec {
    type Err = String;

    fn from_str(text: &str) -> Result<StartSpec, String> {
        let (name, arg) = text.split_once(':').unwrap_or((text, ""));
        let seed = |what: &str| {
            arg.parse::<u64>()
                .map_err(|_| format!("{what}: the seed {arg:?} is not an integer"))
        };
        let kind = match name {
            "jittered" => Kind::Jittered(seed("jittered:SEED")?),
            "uniform" => Kind::Uniform(seed("uniform:SEED")?),
            "halton" => Kind::Halton,
            "grid" => Kind::Grid,
            "lattice" => {
                let v: Vec<&str> = arg.split(',').collect();
                let [angle, shear, aspect, jitter, seed] = v.as_slice() else {
                    return Err(format!(
                        "lattice:ANGLE,SHEAR,ASPECT,JITTER,SEED: {} values given",
                        v.len()
                    ));
                };
                let number = |s: &str| {
                    s.parse::<f64>()
                        .map_err(|_| format!("lattice: {s:?} is not a number"))
                };
                Kind::Lattice {
                    angle_degrees: number(angle)?,
                    shear: number(shear)?,
                    aspect: number(aspect)?,
                    jitter: number(jitter)?,
                    seed: seed
                        .parse()
                        .map_err(|_| format!("lattice: the seed {seed:?} is not an integer"))?,
                }
            }
            "file" if !arg.is_empty() => Kind::File(arg.to_string()),
            _ => return Err(format!("unknown start {text:?} (one of {SPELLINGS})")),
        };
        Ok(StartSpec {
            text: text.to_string(),
            kind,
        })
    }
}

impl fmt::Display for StartSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

impl StartSpec {
    /// The start with `n` points; an error if it has another number (a file, or `grid` at a
    /// non-square `n`).
    pub fn pattern(&self, n: usize) -> Result<Vec<Point>, Error> {
        let points = self.points(n)?;
        if points.len() != n {
            return Err(format!("the start {self} has {} points, not {n}", points.len()).into());
        }
        Ok(points)
    }

    /// The start for `n` points: a file gives its own number of points.
    pub fn points(&self, n: usize) -> Result<Vec<Point>, Error> {
        let side = (n as f64).sqrt().round() as usize;
        Ok(match &self.kind {
            Kind::Jittered(seed) if side * side == n => sampling_patterns::jittered(side, *seed)?,
            Kind::Jittered(seed) => sampling_patterns::jittered_n(n, *seed)?,
            Kind::Halton => sampling_patterns::halton(n),
            Kind::Grid => sampling_patterns::grid(side),
            Kind::Uniform(seed) => sampling_patterns::uniform(n, *seed),
            Kind::Lattice {
                angle_degrees,
                shear,
                aspect,
                jitter,
                seed,
            } => record_search::starts::lattice(
                n,
                angle_degrees.to_radians(),
                *shear,
                *aspect,
                *jitter,
                *seed,
            )?,
            Kind::File(path) => read_points(path)?,
        })
    }
}

/// The positional arguments of the single-pattern searches, in the order the examples they
/// replace took them: `N START ITERATIONS SEED [OUT]` (`anneal`, `bound_anneal`, `metropolis`).
/// A subcommand words the help of `ITERATIONS` and `OUT` for itself (`mut_arg`; the explicit
/// indices keep the order when it does).
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Points of the pattern.
    #[arg(index = 1)]
    pub n: usize,
    /// The start pattern (jittered:S, halton, grid, uniform:S, lattice:..., file:PATH).
    #[arg(index = 2)]
    pub start: StartSpec,
    /// Moves proposed.
    #[arg(index = 3)]
    pub iterations: u64,
    /// Seed of the moves.
    #[arg(index = 4)]
    pub seed: u64,
    /// Where to write the best pattern.
    #[arg(index = 5, value_parser = out_path)]
    pub out: Option<String>,
}

impl RunArgs {
    /// The start pattern with `N` points.
    pub fn start_pattern(&self) -> Result<Vec<Point>, Error> {
        self.start.pattern(self.n)
    }
}

/// The points of a point file: `x y` (or `x,y`) per line, `#` starting a comment.
fn read_points(path: &str) -> Result<Vec<Point>, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let mut points = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let at = || format!("{path}, line {}", k + 1);
        let v = line
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|t| !t.is_empty())
            .map(|t| t.parse::<f64>())
            .collect::<Result<Vec<f64>, _>>()
            .map_err(|e| format!("{}: {e}", at()))?;
        let [x, y] = v.as_slice() else {
            return Err(format!("{}: {} coordinates, not 2", at(), v.len()).into());
        };
        points.push(Point::new(*x, *y).map_err(|e| format!("{}: {e}", at()))?);
    }
    Ok(points)
}

/// Writes a pattern as a point file: `x y` per line, shortest round-trip decimals (so it reads
/// back to the same `f64` coordinates, exactly).
pub fn write_points(path: &str, points: &[Point]) -> Result<(), Error> {
    let mut s = String::new();
    for p in points {
        s.push_str(&format!("{:?} {:?}\n", p.x(), p.y()));
    }
    std::fs::write(path, s).map_err(|e| format!("{path}: {e}").into())
}

/// A `0`/`1` switch on the command line (`--reset`, `--region`, `--one_sided`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Switch(pub bool);

impl FromStr for Switch {
    type Err = String;

    fn from_str(s: &str) -> Result<Switch, String> {
        match s {
            "0" => Ok(Switch(false)),
            "1" => Ok(Switch(true)),
            _ => Err(format!("{s:?} is neither 0 nor 1")),
        }
    }
}

impl fmt::Display for Switch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(if self.0 { "1" } else { "0" })
    }
}

/// The value parser of the output paths: a path, but not a former `key=value` pair (which the
/// programs now spell `--key value`), so that an old command line fails instead of writing its
/// first pair's file.
pub fn out_path(s: &str) -> Result<String, String> {
    match s.split_once('=') {
        Some((key, _))
            if !key.is_empty() && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') =>
        {
            Err(format!("{s:?} looks like a key=value pair: spell it --{s}"))
        }
        _ => Ok(s.to_string()),
    }
}
