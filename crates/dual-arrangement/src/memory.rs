//! The size of an arrangement before it is built, and the memory guard.
//!
//! # What it computes
//! From the distinct points alone (and the corners), the number of lines `L` and of pairs of
//! non-parallel lines `P` (all pairs minus those of equal `x`). Every such pair meets at exactly
//! one vertex, so there are at most `P` finite vertices (exactly `P` when no three lines are
//! concurrent), at most `2P + L` edges on lines (a line with `k` vertices has `k + 1` edges, and
//! a vertex on `j` lines counts `j <= 2 C(j, 2)` times) and, by Euler's formula, at most
//! `P + L + 1` faces. The frame at infinity adds `2L` vertices and `2L` edges.
//!
//! # Invariant
//! [`SizeEstimate::bytes`] bounds what [`Arrangement::build`](crate::Arrangement::build) and
//! the evaluation allocate, up to the small per-line records; a build reserves its arrays at
//! these sizes so that no vector grows by doubling.
//!
//! # Complexity
//! O(N) time (hashing) and O(N) memory.

use crate::dcel::{FaceRec, HalfEdge, LineRec, MAX_HALF_EDGES, MAX_LINES, VertexRec};
use crate::specials::SpecialRec;
use edge_core::EngineError;
use geom_predicates::Point;
use std::collections::{HashMap, HashSet};
use std::mem::size_of;

/// The memory limit used when none is given and `/proc/meminfo` cannot be read: 4 GiB.
pub const FALLBACK_MEMORY_LIMIT: u64 = 4 << 30;

/// The most bytes of half-edges the arrangement's `u32` handles can address (about 64 GiB):
/// a larger memory limit cannot build a larger arrangement, so [`SizeEstimate::check`]
/// reports this as the limit when an arrangement is too large for the handles.
pub const ADDRESSABLE_BYTES: u64 = MAX_HALF_EDGES * size_of::<HalfEdge>() as u64;

/// Upper bounds on the size of the arrangement of a point set, and the bytes it needs.
///
/// ```
/// use dual_arrangement::SizeEstimate;
/// use geom_predicates::Point;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let est = SizeEstimate::for_points(&[p(0.25, 0.5), p(0.75, 0.25), p(0.25, 0.5)]);
/// // Two distinct points and four corners: 6 lines, 15 pairs, 2 of them parallel.
/// assert_eq!((est.lines, est.vertices), (6, 13));
/// assert_eq!(est.edges, 2 * 13 + 6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SizeEstimate {
    /// Distinct lines, the four boundary lines included.
    pub lines: u64,
    /// Pairs of non-parallel lines: the number of finite vertices in general position, and an
    /// upper bound always.
    pub vertices: u64,
    /// Upper bound on the edges on lines (unbounded ones included).
    pub edges: u64,
    /// Upper bound on the faces (unbounded ones included, the outer frame face not).
    pub faces: u64,
    /// Upper bound on the half-edges stored, frame included.
    pub half_edges: u64,
    /// Upper bound on the bytes of the arrangement and of its evaluation.
    pub bytes: u64,
}

impl SizeEstimate {
    /// The estimate for a multiset of points. O(N).
    pub fn for_points(points: &[Point]) -> SizeEstimate {
        let mut distinct: HashSet<Point> = points.iter().copied().collect();
        distinct.extend(Point::CORNERS);
        let mut by_x: HashMap<u64, u64> = HashMap::new();
        for p in &distinct {
            *by_x.entry(p.x().to_bits()).or_insert(0) += 1;
        }
        let lines = distinct.len() as u64;
        let parallel: u64 = by_x.values().map(|&g| g * (g - 1) / 2).sum();
        let specials = 4 * (distinct.len() as u64);
        SizeEstimate::from_counts(lines, parallel, points.len() as u64, specials)
    }

    /// The estimate from the number of distinct lines, of parallel pairs among them, of points
    /// and of special slopes.
    fn from_counts(lines: u64, parallel: u64, points: u64, specials: u64) -> SizeEstimate {
        let pairs = lines * lines.saturating_sub(1) / 2 - parallel;
        let edges = 2 * pairs + lines;
        let faces = pairs + lines + 1;
        let half_edges = 2 * (edges + 2 * lines);
        let vertex_records = pairs + 2 * lines;
        let per_line = size_of::<LineRec>() + size_of::<Point>() + size_of::<u32>() // left order
            + size_of::<(u32, u32)>() // the range of its special slopes
            + 48; // the point index (hash map entry, control byte, load factor)
        let bytes = half_edges * size_of::<HalfEdge>() as u64
            + vertex_records * size_of::<VertexRec>() as u64
            + (faces + 1) * size_of::<FaceRec>() as u64
            + lines * per_line as u64
            + specials * (size_of::<SpecialRec>() + size_of::<[Point; 2]>()) as u64
            // evaluation: the expanded points and their x coordinates
            + points * (size_of::<Point>() + size_of::<f64>()) as u64
            + 4096;
        SizeEstimate {
            lines,
            vertices: pairs,
            edges,
            faces,
            half_edges,
            bytes,
        }
    }

    /// Vertex records to reserve (finite vertices and ends at infinity).
    pub(crate) fn vertex_records(&self) -> u64 {
        self.vertices + 2 * self.lines
    }

    /// `Ok` when the arrangement fits in `limit` bytes and in `u32` handles, else the error
    /// [`EngineError::MemoryLimit`]. A structure too large for `u32` handles is reported with
    /// the limit lowered to what the handles can address.
    pub fn check(&self, limit: u64) -> Result<(), EngineError> {
        if self.half_edges > MAX_HALF_EDGES || self.lines > MAX_LINES {
            return Err(EngineError::MemoryLimit {
                needed: self.bytes,
                limit: limit.min(ADDRESSABLE_BYTES),
            });
        }
        if self.bytes > limit {
            return Err(EngineError::MemoryLimit {
                needed: self.bytes,
                limit,
            });
        }
        Ok(())
    }
}

/// Half of the memory this process may use: the machine's (`MemTotal` in `/proc/meminfo`) or,
/// when smaller, the cgroup v2 limit (`memory.max` of the process's cgroup); or
/// [`FALLBACK_MEMORY_LIMIT`] where neither can be read.
///
/// ```
/// assert!(dual_arrangement::default_memory_limit() > 0);
/// ```
pub fn default_memory_limit() -> u64 {
    let total = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| parse_mem_total(&s));
    let cgroup = cgroup_memory_max();
    match (total, cgroup) {
        (Some(t), Some(c)) => t.min(c) / 2,
        (Some(t), None) => t / 2,
        (None, Some(c)) => c / 2,
        (None, None) => FALLBACK_MEMORY_LIMIT,
    }
}

/// The cgroup memory limit of this process in bytes, if one is set: cgroup v2's `memory.max`
/// of the cgroup named on the `0::/path` line of `/proc/self/cgroup`, else cgroup v1's
/// `memory.limit_in_bytes` of the `N:memory:/path` line (v1 writes a huge number for "none",
/// which the minimum with `MemTotal` absorbs).
fn cgroup_memory_max() -> Option<u64> {
    let own = std::fs::read_to_string("/proc/self/cgroup").ok()?;
    let read = |file: String| parse_memory_max(&std::fs::read_to_string(file).ok()?);
    let (v2, v1) = cgroup_limit_files(&own);
    v2.and_then(read).or_else(|| v1.and_then(read))
}

/// The cgroup v2 and v1 limit files named by the text of `/proc/self/cgroup`.
fn cgroup_limit_files(own: &str) -> (Option<String>, Option<String>) {
    let v2 = own
        .lines()
        .find_map(|l| l.strip_prefix("0::"))
        .map(|path| format!("/sys/fs/cgroup{}/memory.max", path.trim_end_matches('/')));
    let v1 = own
        .lines()
        .find_map(|l| {
            let mut parts = l.splitn(3, ':');
            let (_, controllers, path) = (parts.next()?, parts.next()?, parts.next()?);
            controllers
                .split(',')
                .any(|c| c == "memory")
                .then_some(path)
        })
        .map(|path| {
            format!(
                "/sys/fs/cgroup/memory{}/memory.limit_in_bytes",
                path.trim_end_matches('/')
            )
        });
    (v2, v1)
}

/// The text of a cgroup `memory.max`: a byte count, or `max` for no limit.
fn parse_memory_max(text: &str) -> Option<u64> {
    match text.trim() {
        "max" => None,
        v => v.parse().ok(),
    }
}

/// `MemTotal` in bytes from the text of `/proc/meminfo`.
fn parse_mem_total(meminfo: &str) -> Option<u64> {
    let line = meminfo.lines().find(|l| l.starts_with("MemTotal:"))?;
    let mut parts = line["MemTotal:".len()..].split_whitespace();
    let value: u64 = parts.next()?.parse().ok()?;
    match parts.next() {
        Some("kB") => value.checked_mul(1024),
        None => Some(value),
        Some(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    #[test]
    fn counts_for_the_boundary_alone_match_the_hash_pattern() {
        // Four corners: 6 pairs, 2 parallel (x = 0 and x = 1): 4 vertices, 12 edges, 9 faces.
        let e = SizeEstimate::for_points(&[]);
        assert_eq!((e.lines, e.vertices, e.edges, e.faces), (4, 4, 12, 9));
        // A corner as data adds no line.
        assert_eq!(SizeEstimate::for_points(&[p(1.0, 1.0)]).lines, 4);
    }

    #[test]
    fn cgroup_memory_max_is_bytes_or_max() {
        assert_eq!(parse_memory_max("1073741824\n"), Some(1 << 30));
        assert_eq!(parse_memory_max("max\n"), None);
        assert_eq!(parse_memory_max("junk"), None);
    }

    #[test]
    fn cgroup_files_of_v2_and_v1() {
        let (v2, v1) = cgroup_limit_files("0::/user.slice/app\n");
        assert_eq!(
            v2.as_deref(),
            Some("/sys/fs/cgroup/user.slice/app/memory.max")
        );
        assert_eq!(v1, None);
        let (v2, v1) = cgroup_limit_files("9:name=systemd:/\n4:memory:/box/7\n0::/\n");
        assert_eq!(v2.as_deref(), Some("/sys/fs/cgroup/memory.max"));
        assert_eq!(
            v1.as_deref(),
            Some("/sys/fs/cgroup/memory/box/7/memory.limit_in_bytes")
        );
        let (_, v1) = cgroup_limit_files("3:cpu,memory:/x\n");
        assert_eq!(
            v1.as_deref(),
            Some("/sys/fs/cgroup/memory/x/memory.limit_in_bytes")
        );
    }

    #[test]
    fn meminfo_is_parsed_in_kilobytes() {
        let text = "MemTotal:       24683612 kB\nMemFree:         1000 kB\n";
        assert_eq!(parse_mem_total(text), Some(24683612 * 1024));
        assert_eq!(parse_mem_total("MemFree: 3 kB\n"), None);
        assert_eq!(parse_mem_total("MemTotal: 3 MB\n"), None);
    }

    #[test]
    fn the_guard_refuses_above_the_limit_and_says_how_much() {
        let pts: Vec<Point> = (0..100)
            .map(|i| p(i as f64 / 100.0, (i * 37 % 100) as f64 / 100.0))
            .collect();
        let e = SizeEstimate::for_points(&pts);
        assert_eq!(e.check(e.bytes), Ok(()));
        assert_eq!(
            e.check(e.bytes - 1),
            Err(EngineError::MemoryLimit {
                needed: e.bytes,
                limit: e.bytes - 1
            })
        );
    }

    #[test]
    fn too_many_handles_is_a_memory_refusal() {
        // 2^17 lines in general position need about 2^35 half-edges: more than u32 handles.
        let e = SizeEstimate::from_counts(1 << 17, 0, 1 << 17, 0);
        assert!(e.half_edges > MAX_HALF_EDGES);
        assert!(matches!(
            e.check(u64::MAX),
            Err(EngineError::MemoryLimit { .. })
        ));
    }
}
