//! Replay of a proof of maximality: that no line has a larger `d` than a given value.
//!
//! The file is the tree of a branch-and-bound search over boxes of lines, one code per cell
//! (its format is specified in `line_bound::proof`; this module reads it with its own code and
//! shares none with the engine). A line with `|slope| <= 1` is `y = u (1 - x) + v x`; on
//! `[0, 1]` it rises with `u` and with `v`, so in a cell `[u0, u1] x [v0, v1]` the line
//! `(u0, v0)` is the lowest and `(u1, v1)` the highest at every point of the square (notes,
//! section 6). Steeper lines are the same for the points reflected in the diagonal.
//!
//! The replay rebuilds every cell by the halving rule, classifies the points exactly (strictly
//! below the lowest line, strictly above the highest, or undecided), and checks:
//! - the codes form a complete tree over each family's root `[-1, 2]^2` (every line that can
//!   matter lies in one: a line of slope at most 1 in absolute value through a point of the
//!   square has `u`, `v` in `[-1, 2]`), with nothing after it;
//! - every *dropped* cell is either *clipped* (every line of it is steeper than 1, which lies
//!   in the other family's root, or misses the closed square) or has
//!   `UB = max(A(u1, v1) - below/N, (below + und)/N - A(u0, v0)) <= value`, an exact upper
//!   bound of `d` over the cell's lines (`A` the area below, nondecreasing in `u` and `v`);
//! - in every *leaf*, every candidate line of the notes (section 2) through an undecided point
//!   that lies in the closed cell has `d <= value`: the lines through two undecided points,
//!   through one and a corner, through one and the end of one of its special-slope chords,
//!   and the horizontal through one (in the steep family's frame, the vertical);
//! - the six lines through two corners have `d <= value`.
//!
//! The maximum of `d` is attained at a candidate line (notes, section 2). A candidate through a
//! data point `p` lies in some cell of each tree path it belongs to; `p` is on it, so `p` is
//! never strictly below the cell's lowest or above its highest line: `p` stays undecided down
//! to the leaf that contains the line (a dropped cell containing it would bound it), and the
//! leaf evaluates it. Its counts there are `below` plus its exact counts over the undecided
//! points, since every other point is strictly on one side of every line of the cell. So every
//! line's `d` is at most the value: with a certificate showing a line of that value, the value
//! is the edge discrepancy.
//!
//! # Arithmetic
//! Every decision is exact. Floating point only filters, with these bounds (`e = 2^-53`):
//! - a point `(x, y)` against `(u, v)`: `y - (u + (v - u) x)` in f64 is within `20 e` of the
//!   exact value (operands at most 3, four roundings), so a result beyond `1e-12` has the
//!   exact sign; otherwise the sign is computed in rationals;
//! - an orientation `(b - a) x (c - a)` in f64 is within `8 e S` of the exact value, `S` the
//!   sum of the two products' magnitudes, when `S >= 2^-900` (underflow then adds far less);
//!   otherwise, or when the result is within that, rationals;
//! - the area below the line through `(0, u)` and `(1, v)` for f64 `u < v`,
//!   `(h(v) - h(u)) / (v - u)` with `v - u >= 2^-20`, is within `2e-15 / (v - u) + 1e-15` (the
//!   numerator within `8e`, the quotient at most 1); for closer `u`, `v` the area (the mean of
//!   `clamp(t, 0, 1)` over `[u, v]`) lies between `clamp(u)` and `clamp(v)`;
//! - a leaf line through `l` and `r` (in the closed cell, so `|s| <= 3`) has
//!   `s = (r_y - l_y) / (r_x - l_x)`, `u = l_y - s l_x` and `v = u + s` in f64 within `30e` of
//!   the exact ones, and the area moves by at most half of each change of `u` or `v`: its
//!   f64 enclosure at the rounded `u`, `v` widened by `1e-12` holds the exact area.
//!
//! A bound decided with these and a margin of `1e-12` is proven; anything closer is decided
//! in rationals.

use geom_predicates::Point;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use sha2::{Digest, Sha256};
use std::cmp::Ordering;
use std::fmt;
use std::sync::atomic::{AtomicU64, Ordering as AtomicOrdering};

/// The file's first eight bytes.
const MAGIC: &[u8; 8] = b"EDISCPRF";
/// Halvings per side after which a cell is not split.
const MAX_DEPTH: u8 = 44;
/// The filter margin of point-against-line tests and bounds (module doc).
const MARGIN: f64 = 1e-12;

/// Which family of lines a tree covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// `|slope| <= 1`: `y = u (1 - x) + v x`.
    Shallow,
    /// `|slope| >= 1`: `x = u (1 - y) + v y`.
    Steep,
}

impl fmt::Display for Family {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Family::Shallow => "|slope| <= 1",
            Family::Steep => "|slope| >= 1",
        })
    }
}

/// A cell of the proof, for messages: its position in its family's pre-order and its box.
#[derive(Clone, Debug, PartialEq)]
pub struct CellAt {
    /// The family.
    pub family: Family,
    /// The cell's index among the family's codes (from 0).
    pub index: u64,
    /// `[u0, u1]`.
    pub u: [f64; 2],
    /// `[v0, v1]`.
    pub v: [f64; 2],
}

impl fmt::Display for CellAt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "cell {} of the {} family (u in [{}, {}], v in [{}, {}])",
            self.index, self.family, self.u[0], self.u[1], self.v[0], self.v[1]
        )
    }
}

/// A part of a proof file, for [`FormatError::EndsInside`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FilePart {
    /// The magic, the version, `N` and the SHA-256.
    Header,
    /// The value's length or its text.
    Value,
    /// A tree's count of codes.
    TreeLength,
    /// A tree's codes.
    TreeCodes,
}

impl fmt::Display for FilePart {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            FilePart::Header => "the header",
            FilePart::Value => "the value",
            FilePart::TreeLength => "a tree's length",
            FilePart::TreeCodes => "a tree's codes",
        })
    }
}

/// What makes bytes not a proof file of a version this reader knows ([`ProofError::Format`]).
/// Its `Display` is the reason the messages of `edisc verify` and of Python give after "not a
/// readable proof file: ".
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FormatError {
    /// The file ends inside this part.
    EndsInside(FilePart),
    /// The first eight bytes are not `EDISCPRF`.
    Magic,
    /// A version this reader does not know (it knows 1).
    Version(u32),
    /// The value's bytes are not UTF-8.
    ValueNotText,
    /// The value's text is not `p/q` with `q > 0`.
    ValueNotRatio(String),
    /// A tree's count of codes does not fit in memory's addresses.
    TreeTooLong,
    /// Bytes follow the second tree.
    TrailingBytes,
    /// A code is 3, which means nothing.
    InvalidCode {
        /// The family whose tree holds it.
        family: Family,
        /// Its index among the family's codes.
        cell: u64,
    },
    /// The unused bits of a tree's last byte are not zero.
    Padding,
}

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FormatError::EndsInside(part) => write!(f, "the file ends inside {part}"),
            FormatError::Magic => f.write_str("it does not start with EDISCPRF"),
            FormatError::Version(v) => write!(f, "version {v}; this reader knows 1"),
            FormatError::ValueNotText => f.write_str("the value is not text"),
            FormatError::ValueNotRatio(text) => write!(f, "`{text}` is not p/q"),
            FormatError::TreeTooLong => f.write_str("a tree's length is too large"),
            FormatError::TrailingBytes => f.write_str("bytes follow the second tree"),
            FormatError::InvalidCode { family, cell } => {
                write!(f, "code 3 (none) at cell {cell} of the {family} family")
            }
            FormatError::Padding => f.write_str("padding bits are not zero"),
        }
    }
}

/// Why a proof does not prove the value.
#[derive(Clone, Debug, PartialEq)]
pub enum ProofError {
    /// The bytes are not a proof file of a version this reader knows.
    Format(FormatError),
    /// The proof is for another number of points.
    PointCount {
        /// In the proof.
        proof: u64,
        /// In the point set.
        actual: usize,
    },
    /// The proof is for another point set (its SHA-256 differs).
    PointsHash,
    /// The proof's value is not the certificate's.
    Value {
        /// In the proof.
        proof: Box<BigRational>,
        /// In the certificate.
        claimed: Box<BigRational>,
    },
    /// A family's codes end before its tree covers the root.
    Incomplete(Family),
    /// Codes follow a family's complete tree.
    Trailing(Family),
    /// A cell that cannot be halved further is marked split.
    TooDeep(CellAt),
    /// A dropped cell that is not clipped has an upper bound above the value.
    DroppedAboveValue {
        /// The cell.
        cell: CellAt,
        /// Its exact upper bound.
        bound: Box<BigRational>,
    },
    /// Checking a leaf's lines would take the replay past its budget of leaf work
    /// ([`verify_proof_within`]); refused before that leaf is checked.
    OverBudget {
        /// The leaf.
        cell: CellAt,
        /// Its undecided distinct points.
        points: u64,
        /// The leaf work that this leaf would bring the replay to.
        work: u64,
        /// The budget.
        budget: u64,
    },
    /// A candidate line of a leaf has `d` above the value.
    LineAboveValue {
        /// The leaf (`None` for the lines through two corners).
        cell: Option<CellAt>,
        /// Two points of the line, in the input's coordinates.
        through: [(f64, f64); 2],
        /// Its `d`.
        d: Box<BigRational>,
    },
}

impl fmt::Display for ProofError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProofError::Format(why) => write!(f, "not a readable proof file: {why}"),
            ProofError::PointCount { proof, actual } => write!(
                f,
                "the proof is for {proof} points, the point file has {actual}"
            ),
            ProofError::PointsHash => f.write_str(
                "the proof is for another point set (the SHA-256 of the points differs)",
            ),
            ProofError::Value { proof, claimed } => write!(
                f,
                "the proof is of the value {proof}, the certificate claims {claimed}"
            ),
            ProofError::Incomplete(fam) => write!(
                f,
                "the {fam} family's cells do not cover its root: the codes end too early"
            ),
            ProofError::Trailing(fam) => {
                write!(f, "codes follow the {fam} family's complete tree")
            }
            ProofError::TooDeep(c) => write!(f, "{c} is marked split but cannot be halved"),
            ProofError::DroppedAboveValue { cell, bound } => write!(
                f,
                "{cell} is dropped, but its upper bound {bound} (~{:.6e}) exceeds the value",
                ratio_f64(bound)
            ),
            ProofError::OverBudget {
                cell,
                points,
                work,
                budget,
            } => write!(
                f,
                "replaying the proof would take more than the budget of {budget} units of leaf \
                 work: the leaf {cell} holds {points} points, bringing the work to {work}; \
                 raise the budget (`--max-replay`) for a proof whose cost you accept"
            ),
            ProofError::LineAboveValue { cell, through, d } => {
                let [(a, b), (c, e)] = through;
                write!(
                    f,
                    "the line through ({a}, {b}) and ({c}, {e}) has d = {d} (~{:.6e}), above the value",
                    ratio_f64(d)
                )?;
                match cell {
                    Some(c) => write!(f, "; it is a candidate of the leaf {c}"),
                    None => Ok(()),
                }
            }
        }
    }
}

impl std::error::Error for ProofError {}

/// What the replay did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ReplayStats {
    /// Cells rebuilt (both families).
    pub cells: u64,
    /// Dropped cells, clipped ones included.
    pub dropped: u64,
    /// Leaves.
    pub leaves: u64,
    /// Candidate lines of leaves found in their cell and checked.
    pub leaf_lines: u64,
    /// Point classifications.
    pub classifications: u64,
    /// Decisions the float filter left to rationals.
    pub exact_fallbacks: u64,
    /// Leaf work: for each leaf of `k` points, `k (k + 8) log2(k + 8)` ([`leaf_work`]: a radial
    /// sweep about each point over the others, the corners and its chord ends), summed; what
    /// [`verify_proof_within`] budgets.
    pub leaf_work: u64,
}

/// The default budget of [`verify_proof_within`]: `10^11` units of leaf work, about a quarter
/// of an hour of replay at the measured 5 to 10 ns a unit (2-core Intel Xeon @ 2.60 GHz: the
/// proof of 1000 points within `1e-9` of one line, one leaf per root, has leaf work `2.0e7`
/// and replays in 0.16 s; 6400 points in two tight clusters, `1.07e9` in 7.7 s). That is a
/// proof of about 100,000 points on a few lines (one leaf per root, `3.4e11`, is refused); the
/// proof of every hard case needs less than a thousandth of it (a test holds them to that).
pub const DEFAULT_MAX_LEAF_WORK: u64 = 100_000_000_000;

/// The leaf work of a leaf of `k` points ([`ReplayStats::leaf_work`]), saturating.
pub fn leaf_work(k: u64) -> u64 {
    let items = k.saturating_add(8);
    let log = u64::from(u64::BITS - items.leading_zeros());
    k.saturating_mul(items).saturating_mul(log)
}

/// Replays the proof `bytes` for `points` and the certificate's `value`: `Ok` means no line
/// has `d` above `value` (module doc). Within the default budget, [`DEFAULT_MAX_LEAF_WORK`].
pub fn verify_proof(
    points: &[Point],
    value: &BigRational,
    bytes: &[u8],
) -> Result<ReplayStats, ProofError> {
    verify_proof_within(points, value, bytes, DEFAULT_MAX_LEAF_WORK)
}

/// [`verify_proof`] that refuses ([`ProofError::OverBudget`]) a proof whose leaves would take
/// more than `max_leaf_work` units ([`ReplayStats::leaf_work`]), before checking the leaf that
/// would pass it. The rest of the replay (rebuilding and classifying cells) costs at most the
/// number of cells, which the file's size bounds (two bits each), times the points; a leaf
/// costs up to a radial sweep of all the points, so the leaf work is what is bounded.
pub fn verify_proof_within(
    points: &[Point],
    value: &BigRational,
    bytes: &[u8],
    max_leaf_work: u64,
) -> Result<ReplayStats, ProofError> {
    let file = ProofFile::parse(bytes)?;
    if file.n != points.len() as u64 {
        return Err(ProofError::PointCount {
            proof: file.n,
            actual: points.len(),
        });
    }
    if file.sha256 != sha256_of(points) {
        return Err(ProofError::PointsHash);
    }
    if file.value != *value {
        return Err(ProofError::Value {
            proof: Box::new(file.value),
            claimed: Box::new(value.clone()),
        });
    }
    let mut stats = ReplayStats::default();
    corner_lines(points, value)?;
    // The two families on two threads (they share nothing but the inputs and the budget).
    let budget = Budget {
        used: AtomicU64::new(0),
        max: max_leaf_work,
    };
    let replay = |family: Family, codes: Codes<'_>| {
        let mut r = Replay::new(points, value, family, codes, &budget);
        r.root().map(|()| r.stats)
    };
    let (shallow, steep) = std::thread::scope(|s| {
        let steep = s.spawn(|| replay(Family::Steep, file.trees[1]));
        let shallow = replay(Family::Shallow, file.trees[0]);
        (shallow, steep.join().expect("the replay does not panic"))
    });
    for s in [shallow?, steep?] {
        stats.cells += s.cells;
        stats.dropped += s.dropped;
        stats.leaves += s.leaves;
        stats.leaf_lines += s.leaf_lines;
        stats.classifications += s.classifications;
        stats.exact_fallbacks += s.exact_fallbacks;
        stats.leaf_work += s.leaf_work;
    }
    Ok(stats)
}

/// The leaf work both families' replays share.
struct Budget {
    used: AtomicU64,
    max: u64,
}

/// The SHA-256 the proof names its point multiset by: the count, then every point's `x` and
/// `y` bits in increasing order of `(x bits, y bits)`, all `u64` little-endian.
pub fn sha256_of(points: &[Point]) -> [u8; 32] {
    let mut bits: Vec<(u64, u64)> = points
        .iter()
        .map(|p| (p.x().to_bits(), p.y().to_bits()))
        .collect();
    bits.sort_unstable();
    let mut h = Sha256::new();
    h.update((points.len() as u64).to_le_bytes());
    for (x, y) in bits {
        h.update(x.to_le_bytes());
        h.update(y.to_le_bytes());
    }
    h.finalize().into()
}

/// A family's codes: `count` two-bit codes packed four to a byte.
#[derive(Clone, Copy)]
struct Codes<'a> {
    bytes: &'a [u8],
    count: u64,
}

struct ProofFile<'a> {
    n: u64,
    sha256: [u8; 32],
    value: BigRational,
    trees: [Codes<'a>; 2],
}

impl<'a> ProofFile<'a> {
    fn parse(bytes: &'a [u8]) -> Result<ProofFile<'a>, ProofError> {
        let bad = ProofError::Format;
        let mut at = 0usize;
        let mut take = |len: usize, part: FilePart| -> Result<&'a [u8], ProofError> {
            let end = at
                .checked_add(len)
                .filter(|&e| e <= bytes.len())
                .ok_or(bad(FormatError::EndsInside(part)))?;
            let s = &bytes[at..end];
            at = end;
            Ok(s)
        };
        if take(8, FilePart::Header)? != MAGIC {
            return Err(bad(FormatError::Magic));
        }
        let version = u32::from_le_bytes(take(4, FilePart::Header)?.try_into().expect("4 bytes"));
        if version != 1 {
            return Err(bad(FormatError::Version(version)));
        }
        let n = u64::from_le_bytes(take(8, FilePart::Header)?.try_into().expect("8 bytes"));
        let sha256: [u8; 32] = take(32, FilePart::Header)?.try_into().expect("32 bytes");
        let len = u32::from_le_bytes(take(4, FilePart::Value)?.try_into().expect("4 bytes"));
        let text = std::str::from_utf8(take(len as usize, FilePart::Value)?)
            .map_err(|_| bad(FormatError::ValueNotText))?;
        let value =
            parse_ratio(text).ok_or_else(|| bad(FormatError::ValueNotRatio(text.to_string())))?;
        let mut trees = [Codes {
            bytes: &[],
            count: 0,
        }; 2];
        for tree in &mut trees {
            let count = u64::from_le_bytes(take(8, FilePart::TreeLength)?.try_into().expect("8"));
            let len =
                usize::try_from(count.div_ceil(4)).map_err(|_| bad(FormatError::TreeTooLong))?;
            tree.bytes = take(len, FilePart::TreeCodes)?;
            tree.count = count;
        }
        if at != bytes.len() {
            return Err(bad(FormatError::TrailingBytes));
        }
        Ok(ProofFile {
            n,
            sha256,
            value,
            trees,
        })
    }
}

fn parse_ratio(s: &str) -> Option<BigRational> {
    let (p, q) = s.split_once('/')?;
    let (p, q): (BigInt, BigInt) = (p.parse().ok()?, q.parse().ok()?);
    (q.is_positive()).then(|| BigRational::new(p, q))
}

fn rat(v: f64) -> BigRational {
    BigRational::from_float(v).expect("coordinates are finite")
}

fn ratio_f64(r: &BigRational) -> f64 {
    let (p, q) = (r.numer().to_f64(), r.denom().to_f64());
    match (p, q) {
        (Some(p), Some(q)) if q.is_finite() && p.is_finite() => p / q,
        _ => f64::NAN,
    }
}

/// `h(t) = 0, t^2/2, t - 1/2` on `t < 0`, `[0, 1]`, `t > 1` (notes, section 4).
fn h_exact(t: &BigRational) -> BigRational {
    if t.is_negative() {
        BigRational::zero()
    } else if *t <= BigRational::one() {
        t * t / BigRational::from_integer(2.into())
    } else {
        t - BigRational::new(1.into(), 2.into())
    }
}

/// The exact area of the square below the line through `(0, u)` and `(1, v)`.
fn area_below_exact(u: &BigRational, v: &BigRational) -> BigRational {
    if u == v {
        u.clone().clamp(BigRational::zero(), BigRational::one())
    } else {
        (h_exact(v) - h_exact(u)) / (v - u)
    }
}

/// A proven enclosure of the area below the line through `(0, u)`, `(1, v)` (module doc).
fn area_below_f64(u: f64, v: f64) -> (f64, f64) {
    let clamp = |t: f64| t.clamp(0.0, 1.0);
    let (a, b) = if u <= v { (u, v) } else { (v, u) };
    if b - a < 1.0 / (1u64 << 20) as f64 {
        return (clamp(a), clamp(b));
    }
    let h = |t: f64| {
        if t < 0.0 {
            0.0
        } else if t <= 1.0 {
            t * t * 0.5
        } else {
            t - 0.5
        }
    };
    let q = (h(b) - h(a)) / (b - a);
    let err = 2e-15 / (b - a) + 1e-15;
    ((q - err).max(clamp(a)), (q + err).min(clamp(b)))
}

/// The sign of `(b - a) x (c - a)`, exactly; `exact` counts the fallbacks past the filter.
pub(crate) fn orient(a: (f64, f64), b: (f64, f64), c: (f64, f64), exact: &mut u64) -> Ordering {
    let t1 = (b.0 - a.0) * (c.1 - a.1);
    let t2 = (b.1 - a.1) * (c.0 - a.0);
    let det = t1 - t2;
    let sum = t1.abs() + t2.abs();
    // 8 e S with e = 2^-53 = EPSILON / 2.
    if sum >= 2f64.powi(-900) && det.abs() > 4.0 * f64::EPSILON * sum {
        return det.partial_cmp(&0.0).expect("finite");
    }
    *exact += 1;
    orient_exact([a.0, a.1, b.0, b.1, c.0, c.1])
}

/// `f = sign * m * 2^e` with `m` odd (or 0).
fn split(f: f64) -> (bool, u64, i32) {
    let bits = f.to_bits();
    let neg = bits >> 63 == 1;
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1 << 52) - 1);
    let (m, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1 << 52), exp - 1075)
    };
    if m == 0 {
        return (false, 0, 0);
    }
    let tz = m.trailing_zeros();
    (neg, m >> tz, e + tz as i32)
}

/// The exact sign of `(b - a) x (c - a)` for `[ax, ay, bx, by, cx, cy]`: every coordinate an
/// integer times `2^s` for the least exponent `s`, the determinant in integers (in `i128` when
/// the scaled values have at most 62 bits, so that no product or difference overflows).
fn orient_exact(v: [f64; 6]) -> Ordering {
    let parts = v.map(split);
    let s = parts
        .iter()
        .filter(|p| p.1 != 0)
        .map(|p| p.2)
        .min()
        .unwrap_or(0);
    let bits = parts
        .iter()
        .filter(|p| p.1 != 0)
        .map(|p| 64 - p.1.leading_zeros() as i32 + (p.2 - s))
        .max()
        .unwrap_or(0);
    if bits <= 62 {
        let w = parts.map(|(neg, m, e)| {
            let x = if m == 0 { 0 } else { i128::from(m) << (e - s) };
            if neg { -x } else { x }
        });
        let det = (w[2] - w[0]) * (w[5] - w[1]) - (w[3] - w[1]) * (w[4] - w[0]);
        return det.cmp(&0);
    }
    let w = parts.map(|(neg, m, e)| {
        let x = if m == 0 {
            BigInt::zero()
        } else {
            BigInt::from(m) << (e - s) as usize
        };
        if neg { -x } else { x }
    });
    let det = (&w[2] - &w[0]) * (&w[5] - &w[1]) - (&w[3] - &w[1]) * (&w[4] - &w[0]);
    det.cmp(&BigInt::zero())
}

/// The sign of `y - (u + (v - u) x)`: where `(x, y)` is against the line `(u, v)`, which is
/// the orientation of `(0, u)`, `(1, v)`, `(x, y)`.
fn against(x: f64, y: f64, u: f64, v: f64, exact: &mut u64) -> Ordering {
    let e = y - (u + (v - u) * x);
    if e > MARGIN {
        return Ordering::Greater;
    }
    if e < -MARGIN {
        return Ordering::Less;
    }
    *exact += 1;
    orient_exact([0.0, u, 1.0, v, x, y])
}

/// `d` of a line from its area below and its counts strictly below and on it.
fn d_exact(area: &BigRational, open: u64, closed: u64, n: u64) -> BigRational {
    let n = BigInt::from(n);
    let a = area - BigRational::new(BigInt::from(open), n.clone());
    let b = BigRational::new(BigInt::from(closed), n) - area;
    a.max(b)
}

/// The six lines through two corners, counted over all points. The verifier lists them itself
/// rather than taking the engines' `Point::CORNER_PAIRS`: it shares no enumeration of candidate
/// lines with what it checks.
fn corner_lines(points: &[Point], value: &BigRational) -> Result<(), ProofError> {
    let c = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
    let mut exact = 0;
    for (i, j) in [(0, 1), (1, 2), (2, 3), (3, 0), (0, 2), (1, 3)] {
        let (a, b) = (c[i], c[j]);
        let (mut left, mut on) = (0u64, 0u64);
        for p in points {
            match orient(a, b, (p.x(), p.y()), &mut exact) {
                Ordering::Greater => left += 1,
                Ordering::Equal => on += 1,
                Ordering::Less => {}
            }
        }
        let area = crate::area_left(
            Point::new(a.0, a.1).expect("a corner"),
            Point::new(b.0, b.1).expect("a corner"),
        )
        .expect("two distinct corners");
        let d = d_exact(&area, left, left + on, points.len() as u64);
        if d > *value {
            return Err(ProofError::LineAboveValue {
                cell: None,
                through: [a, b],
                d: Box::new(d),
            });
        }
    }
    Ok(())
}

/// The replay of one family's tree.
struct Replay<'a> {
    family: Family,
    n: u64,
    nf: f64,
    value: &'a BigRational,
    /// The value less a margin: f64 bounds at most this are proven at most the value.
    value_lo: f64,
    /// Distinct points in the family's frame, with multiplicities.
    xs: Vec<f64>,
    ys: Vec<f64>,
    ws: Vec<u64>,
    /// The undecided points `(x, y, multiplicity)` of the cells on the current path, in path
    /// order (copies, so that the classification loops read memory in order).
    arena: Vec<(f64, f64, u64)>,
    codes: Codes<'a>,
    next: u64,
    stats: ReplayStats,
    budget: &'a Budget,
}

/// A cell being replayed.
#[derive(Clone, Copy)]
struct Box2 {
    u: [f64; 2],
    v: [f64; 2],
    du: u8,
    dv: u8,
}

/// A cell as it is replayed: its box, its index in the code stream, its undecided points
/// `arena[off..off + len]` and the weight `below` strictly below its lowest line.
#[derive(Clone, Copy)]
struct Cell {
    b: Box2,
    index: u64,
    off: usize,
    len: usize,
    below: u64,
}

impl<'a> Replay<'a> {
    fn new(
        points: &[Point],
        value: &'a BigRational,
        family: Family,
        codes: Codes<'a>,
        budget: &'a Budget,
    ) -> Self {
        let mut frame: Vec<(u64, u64)> = points
            .iter()
            .map(|p| match family {
                Family::Shallow => (p.x().to_bits(), p.y().to_bits()),
                Family::Steep => (p.y().to_bits(), p.x().to_bits()),
            })
            .collect();
        frame.sort_unstable();
        let (mut xs, mut ys, mut ws) = (Vec::new(), Vec::new(), Vec::<u64>::new());
        for (k, &(x, y)) in frame.iter().enumerate() {
            if k > 0 && frame[k - 1] == (x, y) {
                *ws.last_mut().expect("a point before") += 1;
            } else {
                xs.push(f64::from_bits(x));
                ys.push(f64::from_bits(y));
                ws.push(1);
            }
        }
        let vf = ratio_f64(value);
        Replay {
            family,
            n: points.len() as u64,
            nf: points.len() as f64,
            value,
            value_lo: if vf.is_finite() {
                vf - MARGIN
            } else {
                f64::NEG_INFINITY
            },
            xs,
            ys,
            ws,
            arena: Vec::new(),
            codes,
            next: 0,
            stats: ReplayStats::default(),
            budget,
        }
    }

    fn at(&self, b: &Box2, index: u64) -> CellAt {
        CellAt {
            family: self.family,
            index,
            u: b.u,
            v: b.v,
        }
    }

    fn code(&mut self) -> Result<(u64, u8), ProofError> {
        if self.next >= self.codes.count {
            return Err(ProofError::Incomplete(self.family));
        }
        let k = self.next;
        self.next += 1;
        let code = (self.codes.bytes[(k / 4) as usize] >> (2 * (k % 4))) & 3;
        if code == 3 {
            return Err(ProofError::Format(FormatError::InvalidCode {
                family: self.family,
                cell: k,
            }));
        }
        Ok((k, code))
    }

    fn root(&mut self) -> Result<(), ProofError> {
        self.arena = (0..self.xs.len())
            .map(|i| (self.xs[i], self.ys[i], self.ws[i]))
            .collect();
        let root = Box2 {
            u: [-1.0, 2.0],
            v: [-1.0, 2.0],
            du: 0,
            dv: 0,
        };
        let k = self.xs.len();
        self.visit(root, 0, k, 0)?;
        if self.next != self.codes.count {
            return Err(ProofError::Trailing(self.family));
        }
        let rest = self.codes.count % 4;
        if rest != 0
            && self
                .codes
                .bytes
                .last()
                .is_some_and(|b| b >> (2 * rest) != 0)
        {
            return Err(ProofError::Format(FormatError::Padding));
        }
        Ok(())
    }

    /// Replays the cell whose undecided points are `arena[off..off + len]`, with weight `below`
    /// strictly below its lowest line.
    fn visit(&mut self, b: Box2, off: usize, len: usize, below: u64) -> Result<(), ProofError> {
        let (index, code) = self.code()?;
        self.stats.cells += 1;
        let cell = Cell {
            b,
            index,
            off,
            len,
            below,
        };
        match code {
            0 => self.split(cell),
            1 => self.dropped(cell),
            _ => self.leaf(cell),
        }
    }

    fn split(&mut self, cell: Cell) -> Result<(), ProofError> {
        let b = cell.b;
        let along_u = match (b.du < MAX_DEPTH, b.dv < MAX_DEPTH) {
            (false, false) => return Err(ProofError::TooDeep(self.at(&b, cell.index))),
            (true, false) => true,
            (false, true) => false,
            (true, true) => b.du <= b.dv,
        };
        let (mut lo, mut hi) = (b, b);
        // Exact: corners are multiples of 3 * 2^-44 in [-1, 2].
        if along_u {
            let mid = 0.5 * (b.u[0] + b.u[1]);
            (lo.u[1], hi.u[0], lo.du, hi.du) = (mid, mid, b.du + 1, b.du + 1);
        } else {
            let mid = 0.5 * (b.v[0] + b.v[1]);
            (lo.v[1], hi.v[0], lo.dv, hi.dv) = (mid, mid, b.dv + 1, b.dv + 1);
        }
        let top = self.arena.len();
        // The lower half keeps the points not strictly above its highest line.
        let (lo_len, _) = self.keep(cell.off, cell.len, (lo.u[1], lo.v[1]), Ordering::Greater);
        self.visit(lo, top, lo_len, cell.below)?;
        self.arena.truncate(top);
        // The upper half: the points strictly below its lowest line join `below`.
        let (hi_len, gone) = self.keep(cell.off, cell.len, (hi.u[0], hi.v[0]), Ordering::Less);
        self.visit(hi, top, hi_len, cell.below + gone)?;
        self.arena.truncate(top);
        Ok(())
    }

    /// Copies the points of `arena[off..off + len]` that are not strictly on side `drop` of
    /// the line `(u, v)` to the end of the arena; their count and the weight of the others.
    /// The float test decides points beyond the margin (module doc); if any is within it,
    /// the pass is redone with the exact test.
    fn keep(&mut self, off: usize, len: usize, (u, v): (f64, f64), drop: Ordering) -> (usize, u64) {
        self.stats.classifications += len as u64;
        let top = self.arena.len();
        self.arena.resize(top + len, (0.0, 0.0, 0));
        let sign = if drop == Ordering::Greater { 1.0 } else { -1.0 };
        let (mut w, mut gone, mut near) = (top, 0u64, false);
        for k in off..off + len {
            let p = self.arena[k];
            // Positive when strictly on the `drop` side by more than the margin.
            let e = sign * (p.1 - (u + (v - u) * p.0));
            self.arena[w] = p;
            let out = e > MARGIN;
            near |= e.abs() <= MARGIN;
            w += usize::from(!out);
            gone += if out { p.2 } else { 0 };
        }
        if near {
            (w, gone) = (top, 0);
            for k in off..off + len {
                let p = self.arena[k];
                self.arena[w] = p;
                if against(p.0, p.1, u, v, &mut self.stats.exact_fallbacks) == drop {
                    gone += p.2;
                } else {
                    w += 1;
                }
            }
        }
        self.arena.truncate(w);
        (w - top, gone)
    }

    fn undecided_weight(&self, off: usize, len: usize) -> u64 {
        self.arena[off..off + len].iter().map(|p| p.2).sum()
    }

    fn dropped(&mut self, cell: Cell) -> Result<(), ProofError> {
        self.stats.dropped += 1;
        let ([u0, u1], [v0, v1]) = (cell.b.u, cell.b.v);
        // Exact in f64 (sums and differences of the corners). Every line steeper than 1 lies
        // in the other family's root; a line below 0 or above 1 on all of [0, 1] misses the
        // closed square.
        if v0 - u1 > 1.0 || u0 - v1 > 1.0 || (u1 < 0.0 && v1 < 0.0) || (u0 > 1.0 && v0 > 1.0) {
            return Ok(());
        }
        let (below, und) = (cell.below, self.undecided_weight(cell.off, cell.len));
        let (_, a1) = area_below_f64(u1, v1);
        let (a0, _) = area_below_f64(u0, v0);
        let nf = self.nf;
        let ub = (a1 - below as f64 / nf).max((below + und) as f64 / nf - a0) + MARGIN;
        if ub <= self.value_lo {
            return Ok(());
        }
        self.stats.exact_fallbacks += 1;
        let n = BigInt::from(self.n);
        let a1 = area_below_exact(&rat(u1), &rat(v1));
        let a0 = area_below_exact(&rat(u0), &rat(v0));
        let ub = (a1 - BigRational::new(BigInt::from(below), n.clone()))
            .max(BigRational::new(BigInt::from(below + und), n) - a0);
        if ub > *self.value {
            return Err(ProofError::DroppedAboveValue {
                cell: self.at(&cell.b, cell.index),
                bound: Box::new(ub),
            });
        }
        Ok(())
    }

    fn leaf(&mut self, cell: Cell) -> Result<(), ProofError> {
        let (b, len) = (cell.b, cell.len);
        self.stats.leaves += 1;
        let work = leaf_work(len as u64);
        let total = self
            .budget
            .used
            .fetch_add(work, AtomicOrdering::Relaxed)
            .saturating_add(work);
        if total > self.budget.max {
            return Err(ProofError::OverBudget {
                cell: self.at(&b, cell.index),
                points: len as u64,
                work: total,
                budget: self.budget.max,
            });
        }
        self.stats.leaf_work += work;
        let ids: Vec<(f64, f64, u64)> = self.arena[cell.off..cell.off + len].to_vec();
        let corners = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        // The cell's corner-line areas bound every line's area in it.
        let areas = (
            area_below_f64(b.u[0], b.v[0]).0,
            area_below_f64(b.u[1], b.v[1]).1,
        );
        let leaf = Leaf {
            b,
            index: cell.index,
            ids: &ids,
            below: cell.below,
            areas,
        };
        let total: u64 = ids.iter().map(|p| p.2).sum();
        let mut items = Vec::with_capacity(ids.len() + 12);
        for (k, &(x, y, w)) in ids.iter().enumerate() {
            let p = (x, y);
            items.clear();
            let others = ids.iter().enumerate().filter(|&(j, _)| j != k);
            items.extend(others.map(|(j, &(qx, qy, qw))| crate::pencil::Item {
                point: (qx, qy),
                weight: qw,
                index: Some(j),
            }));
            let defining = corners.into_iter().chain(chord_ends(p)).filter(|&c| c != p);
            items.extend(defining.map(|c| crate::pencil::Item {
                point: c,
                weight: 0,
                index: None,
            }));
            let mut exact = 0;
            let turned = crate::pencil::turn(
                p,
                &mut items,
                |a, b, c| orient(a, b, c, &mut exact),
                |line| {
                    // Vertical lines (in the frame) belong to the other family's tree; a line
                    // through an earlier point of the leaf was checked from it, with the same
                    // counts.
                    if line.vertical || line.least_index.is_some_and(|m| m < k) {
                        return Ok(());
                    }
                    // Below the line is right of the direction from its left point to its right
                    // point: of the turn's direction when that points right, else its left.
                    let strictly_left = line.left;
                    let below = if line.rightward {
                        total - w - strictly_left - line.on
                    } else {
                        strictly_left
                    };
                    let open = leaf.below + below;
                    self.line(&leaf, p, line.through, open, open + line.on + w)
                },
            );
            self.stats.exact_fallbacks += exact;
            turned?;
            self.horizontal(&leaf, k, p.1)?;
        }
        Ok(())
    }

    /// Checks the line through `p` and `q` (frame coordinates, not vertical), with `open` of
    /// the points strictly below it and `closed` on or below, if it lies in the leaf's closed
    /// cell.
    fn line(
        &mut self,
        leaf: &Leaf<'_>,
        p: (f64, f64),
        q: (f64, f64),
        open: u64,
        closed: u64,
    ) -> Result<(), ProofError> {
        let (l, r) = if p.0 < q.0 { (p, q) } else { (q, p) };
        let ex = &mut self.stats.exact_fallbacks;
        let ([u0, u1], [v0, v1]) = (leaf.b.u, leaf.b.v);
        // At x = 0 the line is at or above u0 iff (0, u0) is on or right of l -> r, and so on.
        let inside = orient(l, r, (0.0, u0), ex) != Ordering::Greater
            && orient(l, r, (0.0, u1), ex) != Ordering::Less
            && orient(l, r, (1.0, v0), ex) != Ordering::Greater
            && orient(l, r, (1.0, v1), ex) != Ordering::Less;
        if !inside {
            return Ok(());
        }
        // The line's own area enclosure: u, v in f64 are within 30e of the exact ones (module
        // doc), and A moves by at most half of each change; 1e-12 covers it.
        let s = (r.1 - l.1) / (r.0 - l.0);
        let u = l.1 - s * l.0;
        let (a, b) = area_below_f64(u, u + s);
        let own = (a - MARGIN, b + MARGIN);
        self.check(leaf, own, open, closed, [l, r], || {
            let (lx, ly, rx, ry) = (rat(l.0), rat(l.1), rat(r.0), rat(r.1));
            let s = (&ry - &ly) / (&rx - &lx);
            let u = &ly - &s * &lx;
            let v = &u + &s;
            area_below_exact(&u, &v)
        })
    }

    /// Checks the horizontal line `y = c` through the leaf's point `i` (frame) if it lies in
    /// the leaf's closed cell (one through an earlier point was checked as a pair).
    fn horizontal(&mut self, leaf: &Leaf<'_>, i: usize, c: f64) -> Result<(), ProofError> {
        let ([u0, u1], [v0, v1]) = (leaf.b.u, leaf.b.v);
        if !(u0 <= c && c <= u1 && v0 <= c && c <= v1) {
            return Ok(());
        }
        let (mut open, mut on) = (leaf.below, 0u64);
        for (m, &(_, y, w)) in leaf.ids.iter().enumerate() {
            match y.partial_cmp(&c).expect("finite") {
                Ordering::Less => open += w,
                Ordering::Equal if m < i => return Ok(()),
                Ordering::Equal => on += w,
                Ordering::Greater => {}
            }
        }
        self.check(leaf, (c, c), open, open + on, [(0.0, c), (1.0, c)], || {
            rat(c)
        })
    }

    /// `d <= value` for a line of the leaf with these counts; the exact area only when the
    /// enclosures of its area (its own, `own`, and the cell's) do not decide.
    fn check(
        &mut self,
        leaf: &Leaf<'_>,
        own: (f64, f64),
        open: u64,
        closed: u64,
        through: [(f64, f64); 2],
        area: impl FnOnce() -> BigRational,
    ) -> Result<(), ProofError> {
        self.stats.leaf_lines += 1;
        let nf = self.nf;
        let (a_lo, a_hi) = (leaf.areas.0.max(own.0), leaf.areas.1.min(own.1));
        let bound = (a_hi - open as f64 / nf).max(closed as f64 / nf - a_lo) + MARGIN;
        if bound <= self.value_lo {
            return Ok(());
        }
        self.stats.exact_fallbacks += 1;
        let d = d_exact(&area(), open, closed, self.n);
        if d > *self.value {
            let unframe = |(x, y): (f64, f64)| match self.family {
                Family::Shallow => (x, y),
                Family::Steep => (y, x),
            };
            return Err(ProofError::LineAboveValue {
                cell: Some(self.at(&leaf.b, leaf.index)),
                through: through.map(unframe),
                d: Box::new(d),
            });
        }
        Ok(())
    }
}

/// What a leaf's line checks need.
struct Leaf<'a> {
    b: Box2,
    index: u64,
    ids: &'a [(f64, f64, u64)],
    below: u64,
    /// A proven lower bound of the area at the lowest line, an upper bound at the highest.
    areas: (f64, f64),
}

/// The ends of `p`'s special-slope chords (notes, section 2) other than on `p`'s own
/// coordinates' sides: for corner `(0, 1)` the chord from `(0, 2y - 1)` to `(2x, 1)`, when
/// `x <= 1/2` and `y >= 1/2`, and the mirror images. One end per chord suffices (the line is
/// through `p` and it). All ends are exact in f64 (`2t - 1` for `2t` in `[1, 2]` is exact).
fn chord_ends(p: (f64, f64)) -> Vec<(f64, f64)> {
    let (x, y) = p;
    let mut ends = Vec::with_capacity(4);
    if x <= 0.5 && y >= 0.5 {
        ends.push((2.0 * x, 1.0));
        ends.push((0.0, 2.0 * y - 1.0));
    }
    if x <= 0.5 && y <= 0.5 {
        ends.push((2.0 * x, 0.0));
        ends.push((0.0, 2.0 * y));
    }
    if x >= 0.5 && y >= 0.5 {
        ends.push((2.0 * x - 1.0, 1.0));
        ends.push((1.0, 2.0 * y - 1.0));
    }
    if x >= 0.5 && y <= 0.5 {
        ends.push((2.0 * x - 1.0, 0.0));
        ends.push((1.0, 2.0 * y));
    }
    ends
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_float_area_encloses_the_exact_one() {
        let vals = [
            -1.0,
            -0.5,
            -1e-9,
            0.0,
            1e-7,
            0.25,
            0.5,
            0.75,
            1.0,
            1.0 + 1e-7,
            1.5,
            2.0,
        ];
        for &u in &vals {
            for &v in &vals {
                let (lo, hi) = area_below_f64(u, v);
                let a = area_below_exact(&rat(u), &rat(v));
                assert!(rat(lo) <= a && a <= rat(hi), "{u} {v}");
            }
        }
    }

    #[test]
    fn orientation_is_exact_near_zero() {
        let mut ex = 0;
        let a = (0.1, 0.1);
        let b = (0.3, 0.3);
        assert_eq!(orient(a, b, (0.7, 0.7), &mut ex), Ordering::Equal);
        assert_eq!(
            orient(a, b, (0.7, 0.7f64.next_up()), &mut ex),
            Ordering::Greater
        );
        assert_eq!(
            orient(a, b, (0.7, 0.7f64.next_down()), &mut ex),
            Ordering::Less
        );
        assert!(ex >= 1);
        let tiny = f64::from_bits(1);
        assert_eq!(
            orient((0.0, 0.0), (tiny, tiny), (2.0 * tiny, 2.0 * tiny), &mut ex),
            Ordering::Equal
        );
        let t = (tiny, 0.75);
        assert_eq!(
            orient((0.0, 0.0), (1.0, 1.0), t, &mut ex),
            Ordering::Greater
        );
        assert_eq!(
            orient((0.0, 0.0), (1.0, 1.0), (0.75, tiny), &mut ex),
            Ordering::Less
        );
        assert_eq!(
            orient((0.0, -1.0), (1.0, 2.0), (0.5, 0.5), &mut ex),
            Ordering::Equal
        );
    }

    #[test]
    fn the_integer_orientation_agrees_with_rationals() {
        let vals = [
            0.0,
            1.0,
            0.1,
            0.3,
            0.7,
            -1.0,
            2.0,
            1e-300,
            f64::from_bits(3),
            0.5f64.next_up(),
        ];
        let r = |v: f64| BigRational::from_float(v).unwrap();
        for &a in &vals {
            for &b in &vals {
                for &c in &vals {
                    for &d in &vals {
                        let v = [a, b, c, d, b, a];
                        let det = (r(v[2]) - r(v[0])) * (r(v[5]) - r(v[1]))
                            - (r(v[3]) - r(v[1])) * (r(v[4]) - r(v[0]));
                        assert_eq!(orient_exact(v), det.cmp(&BigRational::zero()), "{v:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn chords_have_their_point_as_midpoint() {
        for p in [
            (0.25, 0.75),
            (0.1, 0.2),
            (0.9, 0.6),
            (0.5, 0.5),
            (0.75, 0.125),
        ] {
            let ends = chord_ends(p);
            assert!(!ends.is_empty());
            for pair in ends.chunks(2) {
                let [a, b] = [pair[0], pair[1]];
                assert_eq!(((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0), p);
            }
        }
    }

    #[test]
    fn a_malformed_file_is_named() {
        let pts = [Point::new(0.5, 0.5).unwrap()];
        let v = BigRational::new(1.into(), 2.into());
        let e = verify_proof(&pts, &v, b"EDISCPRX").unwrap_err();
        assert!(e.to_string().contains("EDISCPRF"), "{e}");
        let e = verify_proof(&pts, &v, b"EDISCPRF\x01\x00").unwrap_err();
        assert!(e.to_string().contains("ends inside"), "{e}");
    }

    /// The typed reasons print the words the messages have always had.
    #[test]
    fn format_errors_keep_their_words() {
        let pts = [Point::new(0.5, 0.5).unwrap()];
        let v = BigRational::new(1.into(), 2.into());
        let file = |version: u32, value: &[u8], trees: &[u8]| {
            let mut b = MAGIC.to_vec();
            b.extend(version.to_le_bytes());
            b.extend(1u64.to_le_bytes());
            b.extend([0u8; 32]);
            b.extend((value.len() as u32).to_le_bytes());
            b.extend(value);
            b.extend(trees);
            b
        };
        let one_leaf = [1u64.to_le_bytes().as_slice(), &[2]].concat();
        let both = [one_leaf.clone(), one_leaf.clone()].concat();
        let cases: [(Vec<u8>, &str); 8] = [
            (b"EDISCPRX".to_vec(), "it does not start with EDISCPRF"),
            (MAGIC.to_vec(), "the file ends inside the header"),
            (file(2, b"1/2", &both), "version 2; this reader knows 1"),
            (file(1, b"\xff", &both), "the value is not text"),
            (file(1, b"1:2", &both), "`1:2` is not p/q"),
            (
                file(1, b"1/2", &both[..4]),
                "the file ends inside a tree's length",
            ),
            (
                file(1, b"1/2", &both[..8]),
                "the file ends inside a tree's codes",
            ),
            (
                file(1, b"1/2", &[both.as_slice(), &[0]].concat()),
                "bytes follow the second tree",
            ),
        ];
        for (bytes, why) in cases {
            let e = verify_proof(&pts, &v, &bytes).unwrap_err();
            assert!(matches!(e, ProofError::Format(_)), "{e:?}");
            assert_eq!(e.to_string(), format!("not a readable proof file: {why}"));
        }
        let mut truncated = file(1, b"1/2", &[]);
        truncated.truncate(truncated.len() - 1);
        assert_eq!(
            verify_proof(&pts, &v, &truncated).unwrap_err(),
            ProofError::Format(FormatError::EndsInside(FilePart::Value))
        );
        let code = FormatError::InvalidCode {
            family: Family::Steep,
            cell: 5,
        };
        assert_eq!(
            code.to_string(),
            "code 3 (none) at cell 5 of the |slope| >= 1 family"
        );
        assert_eq!(
            FormatError::Padding.to_string(),
            "padding bits are not zero"
        );
        assert_eq!(
            FormatError::TreeTooLong.to_string(),
            "a tree's length is too large"
        );
    }
}
