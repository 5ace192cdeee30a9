//! Where the special slopes of the data lines lie: on which edge, or at a vertex.
//!
//! # What it holds
//! A special slope of a data point (notes, section 2) is a point of that point's dual line: the
//! primal line through the point along a chord of the square. Its chord is geometry and lives in
//! [`PrimalPoints`](crate::geometry::PrimalPoints) under the same [`SpecialId`]; this module keeps
//! the topology: the line it is on and its [`Place`], maintained by the zone walk (assigned when
//! the line's edges are made, moved when a later line splits the edge that holds it).
//!
//! # Invariant
//! The specials of one line are contiguous and sorted by increasing `m`; once built, each is
//! either inside an edge of its line or at a vertex (the special line then passes through
//! another point or a corner and is evaluated as that vertex).
//!
//! # Complexity
//! O(1) per special and step; at most four specials per distinct point.

use crate::dcel::{EdgeId, LineId};

/// A special slope (crate-internal handle; index into the specials and into the chords).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) struct SpecialId(u32);

impl SpecialId {
    /// The index of this special.
    #[inline]
    pub(crate) fn index(self) -> usize {
        self.0 as usize
    }
}

/// Where a special slope's dual point is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Place {
    /// Its line is not inserted yet.
    Unassigned,
    /// Inside this edge of its line.
    OnEdge(EdgeId),
    /// At a vertex of its line.
    AtVertex,
}

/// One special slope: its line and where it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct SpecialRec {
    pub(crate) line: LineId,
    pub(crate) place: Place,
}

/// All special slopes, by line.
#[derive(Clone, Debug, Default)]
pub(crate) struct Specials {
    recs: Vec<SpecialRec>,
    /// For each line, the range of its specials.
    of_line: Vec<(u32, u32)>,
}

/// The specials of a line not given a place yet, taken from both ends: the zone walk from the
/// left end takes them from the bottom (smallest `m`), the one from the right from the top.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Unplaced {
    lo: u32,
    hi: u32,
}

impl Unplaced {
    /// The lowest (`from_left`) or highest unplaced special.
    #[inline]
    pub(crate) fn peek(&self, from_left: bool) -> Option<SpecialId> {
        (self.lo < self.hi).then(|| SpecialId(if from_left { self.lo } else { self.hi - 1 }))
    }

    /// Removes the one [`Unplaced::peek`] gave.
    #[inline]
    pub(crate) fn pop(&mut self, from_left: bool) {
        if from_left {
            self.lo += 1;
        } else {
            self.hi -= 1;
        }
    }

    /// All that are left.
    pub(crate) fn rest(self) -> impl Iterator<Item = SpecialId> {
        (self.lo..self.hi).map(SpecialId)
    }
}

impl Specials {
    /// Registers line `l` (the next line) with `count` specials, unassigned; their ids follow
    /// the ids already given, in the order of the line's sorted chords.
    pub(crate) fn add_line(&mut self, l: LineId, count: usize) {
        debug_assert_eq!(l.index(), self.of_line.len());
        let start = self.recs.len() as u32;
        self.recs.extend(std::iter::repeat_n(
            SpecialRec {
                line: l,
                place: Place::Unassigned,
            },
            count,
        ));
        self.of_line.push((start, self.recs.len() as u32));
    }

    /// The specials of line `l`, by increasing `m`.
    pub(crate) fn of_line(&self, l: LineId) -> impl Iterator<Item = SpecialId> + use<> {
        let (a, b) = self.of_line[l.index()];
        (a..b).map(SpecialId)
    }

    /// The specials of line `l` as a two-ended cursor.
    pub(crate) fn unplaced(&self, l: LineId) -> Unplaced {
        let (lo, hi) = self.of_line[l.index()];
        Unplaced { lo, hi }
    }

    /// The number of lines registered.
    pub(crate) fn line_count(&self) -> usize {
        self.of_line.len()
    }

    /// The number of specials.
    pub(crate) fn len(&self) -> usize {
        self.recs.len()
    }

    /// All specials with their records.
    pub(crate) fn iter(&self) -> impl Iterator<Item = (SpecialId, SpecialRec)> + '_ {
        self.recs
            .iter()
            .enumerate()
            .map(|(i, &r)| (SpecialId(i as u32), r))
    }

    /// The record of `s`.
    #[inline]
    pub(crate) fn get(&self, s: SpecialId) -> SpecialRec {
        self.recs[s.index()]
    }

    /// Sets the place of `s`.
    #[inline]
    pub(crate) fn set_place(&mut self, s: SpecialId, place: Place) {
        self.recs[s.index()].place = place;
    }

    /// Bytes reserved.
    pub(crate) fn capacity_bytes(&self) -> u64 {
        (self.recs.capacity() * std::mem::size_of::<SpecialRec>()
            + self.of_line.capacity() * std::mem::size_of::<(u32, u32)>()) as u64
    }
}
