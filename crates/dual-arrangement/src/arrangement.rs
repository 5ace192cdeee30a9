//! The arrangement: a builder that inserts points, and the frozen value that is walked.
//!
//! # What it computes
//! The arrangement of the dual lines `b = y - x m` of the distinct points of the data together
//! with the four corners of the unit square (whose duals are the boundary lines `b = 0`,
//! `b = -m`, `b = 1 - m`, `b = 1`). Coincident points give one line with a multiplicity.
//! Each face carries its level: the number of data points strictly above the primal line of
//! any of its points.
//!
//! # Built, then frozen
//! Insertion happens only on an [`ArrangementBuilder`]; walking and querying only on the
//! [`Arrangement`] that [`ArrangementBuilder::freeze`] yields, which never changes. So no
//! handle can go stale: every handle an `Arrangement` gives out stays valid for as long as
//! that value lives. This was chosen over face ids kept stable across insertions because the
//! levels are not local: a new line raises the level of every face below it, not only of the
//! faces it splits, so keeping levels current costs O(size) per insertion anyway, and labelling
//! faces during the walk would put extra stores on the construction's critical path. Faces are
//! labelled and levelled once, in one O(size) pass, when the builder is frozen.
//!
//! # Parts
//! An arrangement is three parts: the topology ([`Dcel`], no coordinates), the geometry
//! ([`PrimalPoints`], the only part that knows points, answering the exact comparisons of
//! [`ArrangementTraits`](crate::traits::ArrangementTraits)) and the places of the special slopes
//! ([`Specials`]). Lines are inserted by the zone walk ([`crate::zone`]).
//!
//! # Complexity
//! O(n) per line inserted among `n` (its zone, by the zone theorem, and the sorted insertion of
//! its two ends), O(size) per freeze; O(N^2) time and memory for an [`Arrangement::build`] of N
//! points.

use crate::Options;
use crate::dcel::{Dcel, LineId};
use crate::geometry::PrimalPoints;
use crate::memory::SizeEstimate;
use crate::progress::{build_work, insertion_work};
use crate::specials::Specials;
use crate::zone::insert_line;
use edge_core::EngineError;
use geom_predicates::Point;
use std::sync::atomic::{AtomicBool, Ordering};

/// The arrangement of the dual lines of a multiset of points of the unit square, with the
/// levels of its faces: frozen, walked through handles (see the [crate documentation](crate)).
///
/// ```
/// use dual_arrangement::Arrangement;
/// use geom_predicates::Point;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let arr = Arrangement::build(&[p(0.25, 0.5), p(0.75, 0.375)], &Default::default()).unwrap();
/// arr.validate().unwrap();
/// // Six lines (four boundary lines, two data lines); the two pairs of parallel lines are
/// // b = 0 / b = 1 (x = 0) and b = -m / b = 1 - m (x = 1); the two data lines have other x.
/// // So 15 - 2 = 13 pairs meet, at 13 distinct vertices: no three of the six points and
/// // corners are collinear.
/// assert_eq!(arr.counts().vertices, 13);
/// ```
#[derive(Clone, Debug)]
pub struct Arrangement {
    pub(crate) dcel: Dcel,
    pub(crate) geom: PrimalPoints,
    pub(crate) specials: Specials,
}

/// An arrangement under construction: points go in, and [`ArrangementBuilder::freeze`] gives
/// the [`Arrangement`] to walk. To build from many points at once, [`Arrangement::build`] is the
/// same with the memory guard and exact reservations.
///
/// Insertion happens only here and walking only on the frozen value, which never changes, so no
/// handle goes stale. (Face ids kept stable across insertions would not make levels local: a new
/// line raises the level of every face below it, so keeping them current costs O(size) per
/// insertion anyway; faces are labelled and levelled once, at [`ArrangementBuilder::freeze`].)
/// Vertex, half-edge, edge and line handles keep their meaning in every arrangement frozen later
/// from the same builder; face handles do not. To look between insertions, freeze a clone.
///
/// ```
/// use dual_arrangement::ArrangementBuilder;
/// use geom_predicates::Point;
/// let mut b = ArrangementBuilder::new();
/// let l = b.insert(Point::new(0.25, 0.5).unwrap());
/// // A snapshot to look at: the line of (1/4, 1/2) meets the four boundary lines at four new
/// // vertices.
/// let arr = b.clone().freeze();
/// arr.validate().unwrap();
/// assert_eq!(arr.counts().vertices, 8);
/// // The centre is on both diagonals, so its line passes through the two vertices where
/// // boundary lines meet (the primal diagonals); its only new vertex is the line y = 1/2
/// // through both points.
/// b.insert(Point::new(0.5, 0.5).unwrap());
/// let arr = b.freeze();
/// assert_eq!(arr.counts().vertices, 9);
/// assert_eq!(arr.line_multiplicity(l), 1);
/// ```
#[derive(Clone, Debug)]
pub struct ArrangementBuilder {
    dcel: Dcel,
    geom: PrimalPoints,
    specials: Specials,
}

impl Default for ArrangementBuilder {
    fn default() -> Self {
        ArrangementBuilder::new()
    }
}

impl ArrangementBuilder {
    /// The four boundary lines alone (no data points).
    pub fn new() -> ArrangementBuilder {
        ArrangementBuilder::with_capacity(0, 0, 0)
    }

    /// The boundary lines, with room reserved for the given numbers of lines, half-edges and
    /// vertices (so that a build whose size is known allocates exactly once).
    fn with_capacity(lines: usize, half_edges: usize, vertices: usize) -> ArrangementBuilder {
        let mut b = ArrangementBuilder {
            dcel: Dcel::with_capacity(lines, half_edges, vertices),
            geom: PrimalPoints::with_capacity(lines),
            specials: Specials::default(),
        };
        for c in Point::CORNERS {
            b.register(c, 0);
        }
        b.dcel.init_first_line(LineId::BOUNDARY[0]);
        for l in &LineId::BOUNDARY[1..] {
            b.insert_line(*l);
        }
        b
    }

    /// Registers a line (without inserting it into the topology) and returns its id; a data
    /// point's line (`mult > 0`) gets its special slopes.
    fn register(&mut self, p: Point, mult: u32) -> LineId {
        let l = self.dcel.add_line(mult);
        let chords = self.geom.add_line(l, p, mult > 0);
        self.specials.add_line(l, chords);
        l
    }

    /// Adds one data point: a new line record, or one more on an existing line. Returns the line
    /// and whether it is new (and so still has to be inserted into the topology).
    fn add_point(&mut self, p: Point) -> (LineId, bool) {
        match self.geom.line_of(p) {
            Some(l) => {
                // At a corner, the line is a boundary line, which has no special chords (the
                // corner's own chord is a single point, the others run along edges).
                self.dcel.add_multiplicity(l);
                (l, false)
            }
            None => (self.register(p, 1), true),
        }
    }

    fn insert_line(&mut self, l: LineId) {
        insert_line(&mut self.dcel, &mut self.specials, &self.geom, l);
    }

    /// Inserts one data point: a new dual line through its zone, or one more copy of an existing
    /// line. Returns its line. O(size of the zone).
    pub fn insert(&mut self, p: Point) -> LineId {
        let (l, new) = self.add_point(p);
        if new {
            self.insert_line(l);
        }
        l
    }

    /// The arrangement built so far, with faces labelled and levelled. O(size).
    pub fn freeze(mut self) -> Arrangement {
        self.dcel.label_faces();
        Arrangement {
            dcel: self.dcel,
            geom: self.geom,
            specials: self.specials,
        }
    }
}

impl Arrangement {
    /// The arrangement of the dual lines of `points` (duplicates become one line with a
    /// multiplicity; a point at a corner adds to that boundary line) and of the four boundary
    /// lines, inserted in the order of first appearance, with face levels.
    ///
    /// # Errors
    /// [`EngineError::MemoryLimit`] when [`SizeEstimate::for_points`] exceeds the limit of
    /// `options`; nothing is allocated then. An empty `points` is allowed (the boundary lines).
    ///
    /// ```
    /// use dual_arrangement::{Arrangement, Options};
    /// use edge_core::EngineError;
    /// use geom_predicates::Point;
    /// let pts: Vec<Point> = (0..50).map(|i| Point::new(i as f64 / 50.0, 0.5).unwrap()).collect();
    /// let small = Options::with_memory_limit(1000);
    /// assert!(matches!(Arrangement::build(&pts, &small), Err(EngineError::MemoryLimit { .. })));
    /// ```
    pub fn build(points: &[Point], options: &Options) -> Result<Arrangement, EngineError> {
        Arrangement::build_with_progress(points, options, |_, _| {})
    }

    /// [`build`](Self::build), calling `progress(done, total)` after each line inserted, in the
    /// work units of [`Phase::Build`](crate::Phase::Build) (inserting among `k` lines counts
    /// `k`; `total` is [`build_work`](crate::build_work) of the new lines, about `N^2 / 2`):
    /// `done` strictly increases and equals `total` exactly once, in the last call (`(0, 0)`
    /// once when no line is inserted). Not called when the memory check refuses.
    ///
    /// # Errors
    /// As [`build`](Self::build).
    ///
    /// ```
    /// use dual_arrangement::{Arrangement, Options};
    /// use geom_predicates::Point;
    /// let pts: Vec<Point> = (1..=3).map(|i| Point::new(i as f64 / 4.0, 0.3).unwrap()).collect();
    /// let mut reports = Vec::new();
    /// let record = |done, total| reports.push((done, total));
    /// Arrangement::build_with_progress(&pts, &Options::default(), record)?;
    /// // Three new lines among 4, 5 and 6 lines.
    /// assert_eq!(reports, [(4, 15), (9, 15), (15, 15)]);
    /// # Ok::<(), edge_core::EngineError>(())
    /// ```
    pub fn build_with_progress(
        points: &[Point],
        options: &Options,
        progress: impl FnMut(u64, u64),
    ) -> Result<Arrangement, EngineError> {
        let never = AtomicBool::new(false);
        Arrangement::build_until(points, options, &never, progress)
            .map(|a| a.expect("never stopped"))
    }

    /// [`build_with_progress`](Self::build_with_progress) that stops when `stop` is raised
    /// (read after each line inserted): `Ok(None)` then.
    ///
    /// # Errors
    /// As [`build`](Self::build).
    pub fn build_until(
        points: &[Point],
        options: &Options,
        stop: &AtomicBool,
        mut progress: impl FnMut(u64, u64),
    ) -> Result<Option<Arrangement>, EngineError> {
        let est = SizeEstimate::for_points(points);
        est.check(options.effective_memory_limit())?;
        let mut b = ArrangementBuilder::with_capacity(
            est.lines as usize,
            est.half_edges as usize,
            est.vertex_records() as usize,
        );
        let mut new_lines = Vec::new();
        for &p in points {
            let (l, new) = b.add_point(p);
            if new {
                new_lines.push(l);
            }
        }
        let total = build_work(new_lines.len());
        let mut done = 0;
        for (i, l) in new_lines.into_iter().enumerate() {
            if stop.load(Ordering::Relaxed) {
                return Ok(None);
            }
            b.insert_line(l);
            done += insertion_work(i);
            progress(done, total);
        }
        if total == 0 {
            progress(0, 0);
        }
        // Room for every face and the outer one.
        b.dcel.reserve_faces(est.faces as usize + 1);
        Ok(Some(b.freeze()))
    }

    /// The arrangement of the four boundary lines alone (no data points).
    ///
    /// ```
    /// use dual_arrangement::Arrangement;
    /// let arr = Arrangement::boundary();
    /// // Two pairs of parallel lines: a # pattern with 4 vertices, 12 edges and 9 faces.
    /// let c = arr.counts();
    /// assert_eq!((c.vertices, c.edges, c.faces), (4, 12, 9));
    /// ```
    pub fn boundary() -> Arrangement {
        ArrangementBuilder::new().freeze()
    }
}
