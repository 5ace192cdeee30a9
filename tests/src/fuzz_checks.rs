//! The decoders and oracles behind the cargo-fuzz targets in `fuzz/`.
//!
//! The fuzz targets are thin wrappers around these functions, and `tests/tests/fuzz_corpus.rs`
//! replays the committed corpus (`fuzz/corpus/<target>/*`) through the same functions on stable
//! Rust, so CI covers every seed and every past crash without nightly.
//!
//! - [`decode_points`] turns arbitrary bytes into a small point set biased to degeneracy:
//!   coordinates on a coarse dyadic grid, duplicates, points on the edges and at the corners,
//!   runs of collinear points, one-ulp nudges, raw binary64 coordinates (subnormals included)
//!   and non-dyadic decimals.
//! - [`check_engines`]: every exact engine returns the same rational, every certificate
//!   verifies with `edge_verify::verify`, and the bound engine's intervals and answers to a
//!   lower bound are true ([`crate::claims`]).
//! - [`check_arrangement`]: the dual arrangement built one insertion at a time, in several
//!   orders, passes `validate()` after every insertion and ends with the same edge discrepancy
//!   as `naive`.
//! - [`check_parsers`]: the point-file parsers (text and `.npy`) and the certificate reader
//!   never panic, and what they accept round-trips.
//!
//! A failing check returns a [`CheckFailure`] whose message holds the input as pasteable Rust
//! (see [`PointSet`]), ready for a named regression test.
//!
//! ```
//! use edisc_tests::fuzz_checks::{check_engines, decode_points};
//! let points = decode_points(&[3, 0, 1, 2, 0, 5, 5, 3, 1, 4]);
//! assert!(!points.is_empty());
//! check_engines(&points).unwrap();
//! ```

use crate::pt;
use edge_core::{Certificate, EdgeDiscrepancy, EngineError, FilterStats};
use edisc::certjson::{EdgeJson, parse_certificate};
use edisc::pointfile::{format_points, parse_points};
use geom_predicates::{Point, WELL_SCALED_MIN};
use std::fmt;

/// At most this many points are decoded: the O(N^3) `naive` oracle stays fast.
pub const MAX_POINTS: usize = 24;

/// At most this many points are kept when some coordinate is below `WELL_SCALED_MIN` (a
/// subnormal or a value like `1e-300`): such sets take the engines' big-integer path, which
/// is about a thousand times slower (an exact area of such a line takes milliseconds), and would
/// starve the fuzzer.
pub const MAX_POINTS_NOT_WELL_SCALED: usize = 6;

/// A point set whose `Debug` form is pasteable Rust: `vec![pt(0.5, 0.25), pt(1.0, 0.0)]`
/// (with [`crate::pt`] in scope). Coordinates print in the shortest form that parses back to
/// the same binary64 value.
///
/// ```
/// use edisc_tests::{fuzz_checks::PointSet, pt};
/// let s = PointSet(vec![pt(0.5, 0.25), pt(5e-324, 1.0)]);
/// assert_eq!(format!("{s:?}"), "vec![pt(0.5, 0.25), pt(5e-324, 1.0)]");
/// ```
#[derive(Clone, PartialEq, Eq)]
pub struct PointSet(pub Vec<Point>);

impl fmt::Debug for PointSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("vec![")?;
        for (i, p) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "pt({:?}, {:?})", p.x(), p.y())?;
        }
        f.write_str("]")
    }
}

/// A check that did not hold, with everything needed to reproduce it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CheckFailure(pub String);

impl fmt::Display for CheckFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CheckFailure {}

/// Reads bytes front to back; `None` once they run out.
struct Bytes<'a> {
    data: &'a [u8],
}

impl Bytes<'_> {
    fn byte(&mut self) -> Option<u8> {
        let (&b, rest) = self.data.split_first()?;
        self.data = rest;
        Some(b)
    }

    fn u64(&mut self) -> Option<u64> {
        let mut v = 0u64;
        for _ in 0..8 {
            v = (v << 8) | u64::from(self.byte()?);
        }
        Some(v)
    }
}

/// A coordinate from 64 raw bits: the binary64 value itself when it lies in `[0, 1]` and is
/// allowed (`tiny_ok`, or it is `0` or at least `WELL_SCALED_MIN`), else the bits mapped onto the
/// `2^-53` grid.
fn raw_coordinate(bits: u64, tiny_ok: bool) -> f64 {
    let v = f64::from_bits(bits);
    if (0.0..=1.0).contains(&v) && (tiny_ok || v == 0.0 || v >= WELL_SCALED_MIN) {
        v
    } else {
        (bits >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// Moves `v` by `steps` ulps up (or down), staying in `[0, 1]`.
fn nudge(mut v: f64, steps: u8, up: bool) -> f64 {
    for _ in 0..steps {
        v = if up { v.next_up() } else { v.next_down() };
    }
    v.clamp(0.0, 1.0)
}

/// Decodes arbitrary bytes into at most [`MAX_POINTS`] points, biased to degeneracy.
///
/// The first byte picks the grid `G = 2^(1 + b % 4)` (2, 4, 8 or 16 cells a side). Then each
/// operation is one byte `op` and its arguments; `op % 8` selects:
///
/// | `op % 8` | arguments | adds |
/// |---|---|---|
/// | 0, 1 | `a, b` | the grid point `(a mod (G+1), b mod (G+1)) / G` |
/// | 2 | `i` | a duplicate of point `i mod len` |
/// | 3 | `e, t` | a point on edge `e mod 4` at grid position `t`, corners included |
/// | 4 | `d, k` | a run of up to `2 + k mod 4` points continuing the last point by a grid step `d` |
/// | 5 | `i, s` | a copy of point `i` moved by `1 + s mod 4` ulps, in x or y, up or down (bits of `s`) |
/// | 6 | `f`, 16 bytes | a point with raw binary64 coordinates; values below `2^-300` (subnormals included) only when `f % 16 == 0`, otherwise (and for values outside `[0, 1]`) the bits go onto the `2^-53` grid |
/// | 7 | `a, b, q` | the decimal point `(a mod (q'+1), b mod (q'+1)) / q'`, `q'` in 3, 5, 7, 10 |
///
/// Missing arguments end the decoding. No bytes, or only the first, give no points. A set with a
/// coordinate below `WELL_SCALED_MIN` keeps only its first [`MAX_POINTS_NOT_WELL_SCALED`]
/// points.
pub fn decode_points(data: &[u8]) -> Vec<Point> {
    let mut bytes = Bytes { data };
    let mut points: Vec<Point> = Vec::new();
    let Some(g) = bytes.byte() else {
        return points;
    };
    let grid = 1u32 << (1 + g % 4);
    let on_grid = |a: u8| (u32::from(a) % (grid + 1)) as f64 / grid as f64;
    while points.len() < MAX_POINTS {
        let Some(op) = bytes.byte() else { break };
        let added: Option<()> = (|| {
            match op % 8 {
                0 | 1 => {
                    let (a, b) = (bytes.byte()?, bytes.byte()?);
                    points.push(pt(on_grid(a), on_grid(b)));
                }
                2 => {
                    let i = bytes.byte()?;
                    if let Some(&p) = points.get(usize::from(i) % points.len().max(1)) {
                        points.push(p);
                    }
                }
                3 => {
                    let (e, t) = (bytes.byte()?, bytes.byte()?);
                    let t = on_grid(t);
                    points.push(match e % 4 {
                        0 => pt(t, 0.0),
                        1 => pt(1.0, t),
                        2 => pt(t, 1.0),
                        _ => pt(0.0, t),
                    });
                }
                4 => {
                    let (d, k) = (bytes.byte()?, bytes.byte()?);
                    let start = points.last().copied().unwrap_or(pt(0.0, 0.0));
                    let step = |s: u8| (i32::from(s % 5) - 2) as f64 / grid as f64;
                    let (dx, dy) = (step(d), step(d / 5));
                    for i in 1..=(2 + k % 4) {
                        let (x, y) = (start.x() + f64::from(i) * dx, start.y() + f64::from(i) * dy);
                        if points.len() >= MAX_POINTS || !(0.0..=1.0).contains(&x) {
                            break;
                        }
                        if !(0.0..=1.0).contains(&y) {
                            break;
                        }
                        points.push(pt(x, y));
                    }
                }
                5 => {
                    let (i, s) = (bytes.byte()?, bytes.byte()?);
                    if let Some(&p) = points.get(usize::from(i) % points.len().max(1)) {
                        let (steps, up) = (1 + s % 4, s & 4 != 0);
                        points.push(if s & 8 != 0 {
                            pt(nudge(p.x(), steps, up), p.y())
                        } else {
                            pt(p.x(), nudge(p.y(), steps, up))
                        });
                    }
                }
                6 => {
                    let tiny_ok = bytes.byte()? % 16 == 0;
                    let (a, b) = (bytes.u64()?, bytes.u64()?);
                    points.push(pt(raw_coordinate(a, tiny_ok), raw_coordinate(b, tiny_ok)));
                }
                _ => {
                    let (a, b, q) = (bytes.byte()?, bytes.byte()?, bytes.byte()?);
                    let q = [3u32, 5, 7, 10][usize::from(q % 4)];
                    let c = |v: u8| (u32::from(v) % (q + 1)) as f64 / q as f64;
                    points.push(pt(c(a), c(b)));
                }
            }
            Some(())
        })();
        if added.is_none() {
            break;
        }
    }
    if !points.iter().all(|p| p.is_well_scaled()) {
        points.truncate(MAX_POINTS_NOT_WELL_SCALED);
    }
    points
}

/// Bytes that [`decode_points`] turns back into exactly `points` (the first [`MAX_POINTS`] of
/// them, or of [`MAX_POINTS_NOT_WELL_SCALED`] when a coordinate is below `WELL_SCALED_MIN`):
/// each point is written with raw binary64 coordinates (operation 6). Used to put hand-made and
/// named hard cases into the seed corpus.
///
/// ```
/// use edisc_tests::{fuzz_checks::{decode_points, encode_points}, pt};
/// let points = vec![pt(0.1, 5e-324), pt(1.0, 0.5)];
/// assert_eq!(decode_points(&encode_points(&points)), points);
/// ```
pub fn encode_points(points: &[Point]) -> Vec<u8> {
    let mut out = vec![0u8];
    for p in points.iter().take(MAX_POINTS) {
        out.extend([6, 0]);
        out.extend(p.x().to_bits().to_be_bytes());
        out.extend(p.y().to_bits().to_be_bytes());
    }
    out
}

/// One exact engine: its name and the function.
pub type Engine = (
    &'static str,
    fn(&[Point]) -> Result<EdgeDiscrepancy, EngineError>,
);

/// The exact engines [`check_engines`] holds to each other; `naive` first, as the oracle.
pub fn exact_engines() -> Vec<Engine> {
    vec![
        ("naive", primal_sweep::naive),
        ("sweep", primal_sweep::sweep),
        ("dual", dual_arrangement::edge_discrepancy),
        ("bound", line_bound::bound),
    ]
}

/// Every exact engine returns the same rational and the same (canonical) certificate on
/// `points`, every certificate verifies with
/// `edge_verify::verify`, and the bound engine's proof of maximality replays
/// ([`check_proof`]), its stopped and lower-bound runs claim only what is true
/// ([`crate::claims::check_claims`]), and the engine's region and collection searches hold
/// ([`check_region_move`], [`check_collection`]); with no points every engine returns
/// `EmptyInput`.
pub fn check_engines(points: &[Point]) -> Result<(), CheckFailure> {
    let input = PointSet(points.to_vec());
    let mut reference: Option<(&str, EdgeDiscrepancy)> = None;
    for (name, engine) in exact_engines() {
        let result = engine(points);
        if points.is_empty() {
            if result != Err(EngineError::EmptyInput) {
                return Err(CheckFailure(format!(
                    "{name} on no points returned {result:?}, not EmptyInput"
                )));
            }
            continue;
        }
        let r = result
            .map_err(|e| CheckFailure(format!("{name} failed with {e:?}\npoints: {input:?}")))?;
        if let Err(m) = edge_verify::verify(points, &r.certificate) {
            return Err(CheckFailure(format!(
                "the {name} certificate {:?} does not verify: {m:?}\npoints: {input:?}",
                r.certificate
            )));
        }
        match &reference {
            None => reference = Some((name, r)),
            Some((rname, rr)) if rr.certificate.value != r.certificate.value => {
                return Err(CheckFailure(format!(
                    "{name} returned {} but {rname} returned {}\n{name}: {:?}\n{rname}: {:?}\npoints: {input:?}",
                    r.certificate.value, rr.certificate.value, r.certificate, rr.certificate
                )));
            }
            // The canonical line (edge_core::canonical): one certificate for every engine.
            Some((rname, rr)) if rr.certificate != r.certificate => {
                return Err(CheckFailure(format!(
                    "{name} and {rname} return the value {} with other certificates\n{name}: {:?}\n{rname}: {:?}\npoints: {input:?}",
                    r.certificate.value, r.certificate, rr.certificate
                )));
            }
            Some(_) => {}
        }
    }
    if let Some((_, r)) = &reference {
        crate::claims::check_claims(points, &r.certificate.value)?;
        check_proof(points)?;
        check_kernels(points)?;
    }
    if points.len() >= 3 {
        check_region_move(points)?;
    }
    if !points.is_empty() {
        check_collection(points)?;
    }
    Ok(())
}

/// Every classification kernel this CPU runs (`line_bound::classify::Kernel`) gives the bound
/// engine the same outcome on `points`: value, certificate, interval and every work counter
/// (one thread, so that the counters are defined to match; the kernels make the same
/// decisions), all but the kernel's own name. The scalar kernel is the reference.
pub fn check_kernels(points: &[Point]) -> Result<(), CheckFailure> {
    use line_bound::classify::Kernel;
    let run = |kernel: Kernel| {
        let opts = line_bound::Options {
            kernel,
            threads: 1,
            ..line_bound::Options::default()
        };
        line_bound::bound_with(points, &opts).map(|o| {
            let stats = line_bound::BoundStats {
                kernel: None,
                ..o.stats
            };
            (o.result.certificate, o.upper, o.below_lower_bound, stats)
        })
    };
    let reference = run(Kernel::Scalar);
    for kernel in Kernel::runnable() {
        let other = run(kernel);
        if other != reference {
            return Err(CheckFailure(format!(
                "the {kernel} kernel gives {other:?}, the scalar kernel {reference:?}\npoints: {:?}",
                PointSet(points.to_vec())
            )));
        }
    }
    Ok(())
}

/// The bound engine's collection (`line_bound::Options::collect_above`) at 80% of `D`: its run
/// still finds `D`, every collected line is a real line at most `D`, and the collection's exact
/// maximum is `D` unless `D` is attained only by a corner line (which is never collected).
pub fn check_collection(points: &[Point]) -> Result<(), CheckFailure> {
    use geom_predicates::filtered_max::Contender;
    let input = PointSet(points.to_vec());
    let fail = |m: String| CheckFailure(format!("{m}\npoints: {input:?}"));
    let d = primal_sweep::sweep(points)
        .map_err(|e| fail(format!("sweep: {e:?}")))?
        .certificate;
    let level = geom_predicates::exact::to_f64(&d.value) * 0.8;
    let opts = line_bound::Options {
        collect_above: Some(level),
        ..line_bound::Options::default()
    };
    let o = line_bound::bound_with(points, &opts)
        .map_err(|e| fail(format!("the collecting run failed with {e:?}")))?;
    if o.result.certificate.value != d.value {
        return Err(fail(format!(
            "the collecting run gives {} but the sweep {}",
            o.result.certificate.value, d.value
        )));
    }
    let n = points.len();
    let values: Vec<_> = o
        .collected
        .iter()
        .map(|(c, _)| c.evaluate(&n).value().clone())
        .collect();
    if let Some(v) = values.iter().find(|v| **v > d.value) {
        return Err(fail(format!(
            "a collected line has d = {v} above D = {}",
            d.value
        )));
    }
    let corner_only = o.result.certificate.kind == edge_core::CandidateKind::CornerPair;
    if !corner_only && !values.contains(&d.value) {
        return Err(fail(format!(
            "no collected line attains D = {} (collected {})",
            d.value,
            values.len()
        )));
    }
    Ok(())
}

/// The bound engine's region of a move (`line_bound::Options::separating`) on the move of the
/// first point of `points[..n-1]` to the last point: it never exceeds `D(P')`, finds it when
/// the move raised the maximum, and `D(P') = max(D(P), region)` when both positions are
/// strictly on one side of `P`'s certificate line (what `record_search::bound_anneal` uses).
pub fn check_region_move(points: &[Point]) -> Result<(), CheckFailure> {
    let input = PointSet(points.to_vec());
    let (before, to) = (&points[..points.len() - 1], points[points.len() - 1]);
    let from = before[0];
    let mut after = before.to_vec();
    after[0] = to;
    let fail = |m: String| CheckFailure(format!("{m}\npoints: {input:?}"));
    let old = primal_sweep::sweep(before).map_err(|e| fail(format!("sweep: {e:?}")))?;
    let new = primal_sweep::sweep(&after).map_err(|e| fail(format!("sweep: {e:?}")))?;
    let opts = line_bound::Options {
        separating: Some([from, to]),
        ..line_bound::Options::default()
    };
    let region = line_bound::bound_with(&after, &opts)
        .map_err(|e| fail(format!("the region run failed with {e:?}")))?
        .result
        .certificate
        .value;
    let (d0, d1) = (old.certificate.value, new.certificate.value);
    if region > d1 {
        return Err(fail(format!(
            "the region gives {region}, above D(P') = {d1}"
        )));
    }
    if d1 > d0 && region != d1 {
        return Err(fail(format!(
            "the move raised D from {d0} to {d1} but the region gives {region}"
        )));
    }
    let [a, b] = old.certificate.through;
    let (sa, sb) = (
        geom_predicates::orient(a, b, from).signum(),
        geom_predicates::orient(a, b, to).signum(),
    );
    if sa != 0 && sa == sb && region.clone().max(d0.clone()) != d1 {
        return Err(fail(format!(
            "the worst line kept its side, but max(D(P) = {d0}, region {region}) is not D(P') = {d1}"
        )));
    }
    Ok(())
}

/// The bound engine's proof of maximality replays in the independent verifier.
pub fn check_proof(points: &[Point]) -> Result<(), CheckFailure> {
    let input = PointSet(points.to_vec());
    let opts = line_bound::Options {
        proof: true,
        ..line_bound::Options::default()
    };
    let o = line_bound::bound_with(points, &opts).map_err(|e| {
        CheckFailure(format!(
            "bound with a proof failed with {e:?}\npoints: {input:?}"
        ))
    })?;
    let proof = o.proof.ok_or_else(|| {
        CheckFailure(format!(
            "a finished search wrote no proof\npoints: {input:?}"
        ))
    })?;
    edge_verify::proof::verify_proof(points, &proof.value, &proof.to_bytes())
        .map(|_| ())
        .map_err(|e| CheckFailure(format!("the proof does not replay: {e}\npoints: {input:?}")))
}

/// The insertion orders [`check_arrangement`] tries: as given, reversed, and a shuffle seeded
/// by the input (so a fuzz input fixes all three).
pub fn insertion_orders(points: &[Point]) -> Vec<Vec<Point>> {
    let given = points.to_vec();
    let mut reversed = given.clone();
    reversed.reverse();
    let mut shuffled = given.clone();
    let mut seed = points.iter().fold(points.len() as u64, |h, p| {
        crate::hard_cases::splitmix(h ^ p.x().to_bits() ^ p.y().to_bits().rotate_left(32))
    });
    for i in (1..shuffled.len()).rev() {
        seed = crate::hard_cases::splitmix(seed);
        shuffled.swap(i, (seed % (i as u64 + 1)) as usize);
    }
    vec![given, reversed, shuffled]
}

/// Builds the dual arrangement by inserting the points one at a time (in each of
/// [`insertion_orders`]), checks `validate()` after every insertion, and checks that the final
/// arrangement's edge discrepancy equals `naive`'s and that its certificate verifies.
pub fn check_arrangement(points: &[Point]) -> Result<(), CheckFailure> {
    let input = PointSet(points.to_vec());
    let expected = if points.is_empty() {
        None
    } else {
        Some(
            primal_sweep::naive(points)
                .expect("not empty")
                .certificate
                .value,
        )
    };
    for (o, order) in insertion_orders(points).into_iter().enumerate() {
        let mut builder = dual_arrangement::ArrangementBuilder::new();
        let mut arr = builder.clone().freeze();
        if let Err(e) = arr.validate() {
            return Err(CheckFailure(format!(
                "the empty arrangement is invalid: {e}"
            )));
        }
        for (k, &p) in order.iter().enumerate() {
            builder.insert(p);
            arr = builder.clone().freeze();
            if let Err(e) = arr.validate() {
                return Err(CheckFailure(format!(
                    "invalid after inserting {} point(s) of order {o} (last {:?}): {e}
order: {:?}
points: {input:?}",
                    k + 1,
                    PointSet(vec![p]),
                    PointSet(order[..=k].to_vec())
                )));
            }
        }
        let Some(want) = &expected else { continue };
        let r = arr.edge_discrepancy().map_err(|e| {
            CheckFailure(format!(
                "edge_discrepancy failed: {e:?}
points: {input:?}"
            ))
        })?;
        if &r.certificate.value != want {
            return Err(CheckFailure(format!(
                "the arrangement built in order {o} gives {} but naive gives {want}
order: {:?}
points: {input:?}",
                r.certificate.value,
                PointSet(order)
            )));
        }
        if let Err(m) = edge_verify::verify(points, &r.certificate) {
            return Err(CheckFailure(format!(
                "the arrangement's certificate {:?} does not verify: {m:?}
points: {input:?}",
                r.certificate
            )));
        }
    }
    Ok(())
}

/// The JSON text `edisc edge --json` would write for a certificate.
pub fn certificate_json(cert: &Certificate) -> String {
    let result = EdgeDiscrepancy {
        certificate: cert.clone(),
        stats: FilterStats::default(),
    };
    serde_json::to_string(&EdgeJson::new("fuzz", &result, None))
        .expect("serialising plain data cannot fail")
}

/// The `.npy` reader on `data`: read with its length known and as a stream, it accepts the same
/// files with the same points (a length known only refuses sooner), and what it accepts is
/// written back by `to_npy_bytes` and read as the same points.
fn check_npy(data: &[u8]) -> Result<(), CheckFailure> {
    let known = edisc::npy::parse_npy(data);
    let streamed = edisc::npy::read_npy(data, None);
    match (&known, &streamed) {
        (Ok(a), Ok(b)) if a == b => {}
        (Err(_), Err(_)) => {}
        _ => {
            return Err(CheckFailure(format!(
                ".npy {data:?}: with its length {known:?}, as a stream {streamed:?}"
            )));
        }
    }
    if let Ok(points) = known {
        let back = edisc::npy::parse_npy(&edisc::npy::to_npy_bytes(&points));
        if !matches!(&back, Ok(b) if *b == points) {
            return Err(CheckFailure(format!(
                ".npy {data:?} read as {:?}, written and read back as {back:?}",
                PointSet(points)
            )));
        }
    }
    Ok(())
}

/// The point-file parsers and the certificate reader on arbitrary bytes (as UTF-8, lossily,
/// for the text readers; as they are for `.npy`): none panics; accepted point files round-trip
/// through `format_points` (`to_npy_bytes`), and accepted certificates through their JSON form.
pub fn check_parsers(data: &[u8]) -> Result<(), CheckFailure> {
    let text = String::from_utf8_lossy(data);
    if let Ok(points) = parse_points(&text) {
        if points.is_empty() {
            return Err(CheckFailure(format!(
                "parse_points accepted {text:?} with no points"
            )));
        }
        let written = format_points(&points);
        match parse_points(&written) {
            Ok(back) if back == points => {}
            other => {
                return Err(CheckFailure(format!(
                    "point file {text:?} parsed to {:?}, was written as {written:?} and read back as {other:?}",
                    PointSet(points)
                )));
            }
        }
    }
    check_npy(data)?;
    if let Ok(cert) = parse_certificate(&text) {
        let written = certificate_json(&cert);
        match parse_certificate(&written) {
            Ok(back) if back == cert => {}
            other => {
                return Err(CheckFailure(format!(
                    "certificate {text:?} parsed to {cert:?}, was written as {written} and read back as {other:?}"
                )));
            }
        }
    }
    Ok(())
}
