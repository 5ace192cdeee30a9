//! The error of [`Arrangement::validate`](crate::Arrangement::validate): what failed, and
//! which element.
//!
//! One variant per kind of element, each with the element's handle and a problem enum (or,
//! for a global count, which count, the value found and the one expected). `Display` gives one
//! sentence; the enums are `#[non_exhaustive]`, since new checks may come.

use crate::dcel::{FaceId, HalfEdgeId, LineId, VertexId};
use std::fmt;

/// A violated invariant of an [`Arrangement`](crate::Arrangement): what failed, and where. A violation is a bug of
/// this crate; [`Arrangement::validate`](crate::Arrangement::validate) reports the first one found.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum InvalidArrangement {
    /// A line's record or its walk along the line.
    Line {
        /// The line.
        line: LineId,
        /// What failed.
        problem: LineProblem,
    },
    /// A half-edge's record.
    HalfEdge {
        /// The half-edge.
        half_edge: HalfEdgeId,
        /// What failed.
        problem: HalfEdgeProblem,
    },
    /// A vertex's record or rotation.
    Vertex {
        /// The vertex.
        vertex: VertexId,
        /// What failed.
        problem: VertexProblem,
    },
    /// A face's cycle or level.
    Face {
        /// The face.
        face: FaceId,
        /// What failed.
        problem: FaceProblem,
    },
    /// A special slope of a line (the `index`-th of the line's, by increasing `m`).
    SpecialSlope {
        /// The line it belongs to.
        line: LineId,
        /// Its position among the line's special slopes.
        index: usize,
        /// What failed.
        problem: SpecialProblem,
    },
    /// A global count.
    Count {
        /// Which count.
        count: CountCheck,
        /// The value found.
        found: i64,
        /// The value required (a lower bound for [`CountCheck::Lines`] and
        /// [`CountCheck::VertexRecords`]).
        expected: i64,
    },
}

/// What failed for a line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum LineProblem {
    /// A boundary line that is not the dual of its corner.
    NotItsCorner,
    /// Another line has the same point.
    DuplicatePoint,
    /// A data line with multiplicity 0.
    NoPoint,
    /// Not inserted: an end is missing.
    NotInserted,
    /// The walk along the line does not come to an end.
    DoesNotEnd,
    /// The walk along the line ends elsewhere than at its right end.
    WrongRightEnd,
}

/// What failed for a half-edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum HalfEdgeProblem {
    /// `next` is not a half-edge of the arrangement.
    NextOutOfRange,
    /// The origin is not a vertex of the arrangement.
    OriginOutOfRange,
    /// The face is not a face of the arrangement (or was never labelled).
    FaceOutOfRange,
    /// It and its twin lie on different lines.
    TwinOnOtherLine,
    /// `next` does not start where it ends.
    NextNotAtDestination,
    /// `next` is in another face.
    NextInOtherFace,
    /// It starts and ends at the same vertex.
    Loop,
    /// It is the `next` of no half-edge or of several.
    NotOneNextOf,
    /// A frame edge whose inner half-edge is on the outer face.
    FrameWrongWay,
    /// A frame edge that does not separate the outer face from an inner one.
    FrameNotOuter,
    /// An edge of a line that borders the outer face.
    LineOnOuterFace,
    /// Walking a line rightward reached a leftward half-edge.
    LeftwardAlongLine,
    /// Walking a line, the vertices do not increase in `m` at this half-edge.
    NotIncreasingInM,
    /// The levels above and below this edge of a line differ by other than its multiplicity.
    LevelJump {
        /// The level of the face above.
        above: u32,
        /// The level of the face below.
        below: u32,
        /// The multiplicity of the line.
        mult: u32,
    },
}

/// What failed for a vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum VertexProblem {
    /// Its `out` half-edge does not start at it.
    OutElsewhere,
    /// Turning around it leaves it.
    RotationLeaves,
    /// Turning around it does not come back.
    RotationDoesNotClose,
    /// An end whose `out` is not a frame edge.
    EndOutNotFrame,
    /// An end of degree other than 3, or a finite vertex of odd degree or below 4.
    Degree {
        /// The number of half-edges leaving it.
        degree: usize,
    },
    /// An end with other than one edge of a line.
    EndLineEdges {
        /// The number of line edges at it.
        count: usize,
    },
    /// An end not on the line it names.
    EndOffItsLine,
    /// An end whose line edge runs the wrong way.
    EndWrongWay,
    /// An end its line does not record as its end.
    EndNotRecorded,
    /// A finite vertex with a frame edge.
    FiniteOnFrame,
    /// The edges around it are not in counter-clockwise order.
    NotCounterClockwise,
    /// A line through it in one direction only.
    LineOneWay,
    /// Its defining lines are equal or not through it.
    BadDefiningLines,
    /// Its defining lines are parallel.
    ParallelDefiningLines,
    /// A line through it is not concurrent with its defining lines.
    NotConcurrent {
        /// The line.
        line: LineId,
    },
    /// Marked as on two lines, but on another number.
    SimpleOnOtherThanTwo {
        /// The number of lines through it.
        lines: u64,
    },
    /// A vertex on two lines whose `out` is not the rightward edge of the line of smaller `x`.
    SimpleOutWrong,
    /// Marked as on three or more lines, but on fewer.
    MultiOnFewerThanThree {
        /// The number of lines through it.
        lines: u64,
    },
    /// A vertex on three or more lines whose `out` is not rightward.
    MultiOutNotRightward,
    /// On the frame walk, a vertex that is not an end.
    FrameThroughFinite,
    /// On the frame walk, consecutive ends out of their cyclic order.
    EndsOutOfOrder,
}

/// What failed for a face.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum FaceProblem {
    /// Its cycle reaches a half-edge of another face.
    CycleLeavesFace,
    /// Its cycle does not come back.
    CycleDoesNotClose,
    /// The face above every line has a level other than 0.
    TopLevelNotZero {
        /// Its level.
        level: u32,
    },
    /// A level above the number of points.
    LevelAboveN {
        /// Its level.
        level: u32,
    },
}

/// What failed for a special slope.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum SpecialProblem {
    /// Filed under another line.
    WrongLine,
    /// Marked as at a vertex, but no vertex of its line has its slope.
    NotAtAVertex,
    /// On an edge not of its line (or on none).
    EdgeNotOfItsLine,
    /// Not strictly inside its edge.
    NotInsideItsEdge,
    /// Its chord misses its point.
    MissesItsPoint,
}

/// A global count of [`InvalidArrangement::Count`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum CountCheck {
    /// Lines (at least the four boundary lines).
    Lines,
    /// Line points against line records.
    LinePoints,
    /// Lines with a range of special slopes against line records.
    SpecialLines,
    /// Chords against special slopes.
    Chords,
    /// The multiplicities against the number of points.
    Multiplicities,
    /// Vertex records (at least two ends per line).
    VertexRecords,
    /// Half-edges covered by the face cycles.
    FaceCycles,
    /// Half-edges covered by the vertex rotations.
    Rotations,
    /// Pairs of lines met at vertices against the non-parallel pairs.
    VertexPairs,
    /// Ends on the frame walk before it closes.
    FrameEnds,
    /// Switches between left and right ends on the frame walk.
    FrameSides,
    /// The lines' edges summed against the edges.
    LineEdges,
    /// `V - E + F` (Euler's formula).
    Euler,
    /// Face records (at least the outer face).
    Faces,
}

impl fmt::Display for InvalidArrangement {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid arrangement: ")?;
        match self {
            InvalidArrangement::Line { line, problem } => {
                write!(f, "line {}: {problem}", line.index())
            }
            InvalidArrangement::HalfEdge { half_edge, problem } => {
                write!(f, "half-edge {}: {problem}", half_edge.index())
            }
            InvalidArrangement::Vertex { vertex, problem } => {
                write!(f, "vertex {}: {problem}", vertex.index())
            }
            InvalidArrangement::Face { face, problem } => {
                write!(f, "face {}: {problem}", face.index())
            }
            InvalidArrangement::SpecialSlope {
                line,
                index,
                problem,
            } => write!(
                f,
                "special slope {index} of line {}: {problem}",
                line.index()
            ),
            InvalidArrangement::Count {
                count,
                found,
                expected,
            } => write!(f, "count {count:?} is {found}, expected {expected}"),
        }
    }
}

impl fmt::Display for LineProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            LineProblem::NotItsCorner => "a boundary line that is not the dual of its corner",
            LineProblem::DuplicatePoint => "another line has the same point",
            LineProblem::NoPoint => "a data line with no point",
            LineProblem::NotInserted => "not inserted (an end is missing)",
            LineProblem::DoesNotEnd => "the walk along it does not end",
            LineProblem::WrongRightEnd => "the walk along it does not end at its right end",
        })
    }
}

impl fmt::Display for HalfEdgeProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use HalfEdgeProblem::*;
        match self {
            NextOutOfRange => f.write_str("next out of range"),
            OriginOutOfRange => f.write_str("origin out of range"),
            FaceOutOfRange => f.write_str("face out of range or unlabelled"),
            TwinOnOtherLine => f.write_str("it and its twin lie on different lines"),
            NextNotAtDestination => f.write_str("next does not start where it ends"),
            NextInOtherFace => f.write_str("next is in another face"),
            Loop => f.write_str("a loop"),
            NotOneNextOf => f.write_str("the next of no half-edge or of several"),
            FrameWrongWay => f.write_str("a frame edge running the wrong way"),
            FrameNotOuter => f.write_str("a frame edge not separating the outer face"),
            LineOnOuterFace => f.write_str("an edge of a line bordering the outer face"),
            LeftwardAlongLine => f.write_str("a leftward step on a rightward walk along a line"),
            NotIncreasingInM => f.write_str("vertices not increasing in m along the line"),
            LevelJump { above, below, mult } => write!(
                f,
                "levels {above} above and {below} below across a line of multiplicity {mult}"
            ),
        }
    }
}

impl fmt::Display for VertexProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use VertexProblem::*;
        match self {
            OutElsewhere => f.write_str("its out half-edge does not start at it"),
            RotationLeaves => f.write_str("turning around it leaves it"),
            RotationDoesNotClose => f.write_str("turning around it does not come back"),
            EndOutNotFrame => f.write_str("an end whose out is not a frame edge"),
            Degree { degree } => write!(f, "degree {degree}"),
            EndLineEdges { count } => write!(f, "an end with {count} line edges"),
            EndOffItsLine => f.write_str("an end not on its line"),
            EndWrongWay => f.write_str("an end whose line edge runs the wrong way"),
            EndNotRecorded => f.write_str("an end its line does not record"),
            FiniteOnFrame => f.write_str("a finite vertex on the frame"),
            NotCounterClockwise => f.write_str("edges not in counter-clockwise order"),
            LineOneWay => f.write_str("a line through it in one direction only"),
            BadDefiningLines => f.write_str("bad defining lines"),
            ParallelDefiningLines => f.write_str("parallel defining lines"),
            NotConcurrent { line } => write!(f, "line {} does not pass through it", line.index()),
            SimpleOnOtherThanTwo { lines } => write!(f, "marked simple but on {lines} lines"),
            SimpleOutWrong => f.write_str("out is not the rightward edge of the line of smaller x"),
            MultiOnFewerThanThree { lines } => write!(f, "marked multiple but on {lines} lines"),
            MultiOutNotRightward => f.write_str("out is not rightward"),
            FrameThroughFinite => f.write_str("the frame passes through a finite vertex"),
            EndsOutOfOrder => f.write_str("ends out of their cyclic order"),
        }
    }
}

impl fmt::Display for FaceProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FaceProblem::CycleLeavesFace => f.write_str("its cycle leaves the face"),
            FaceProblem::CycleDoesNotClose => f.write_str("its cycle does not close"),
            FaceProblem::TopLevelNotZero { level } => {
                write!(f, "the top face has level {level}, not 0")
            }
            FaceProblem::LevelAboveN { level } => write!(f, "level {level} above N"),
        }
    }
}

impl fmt::Display for SpecialProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            SpecialProblem::WrongLine => "filed under another line",
            SpecialProblem::NotAtAVertex => "marked at a vertex, but no vertex has its slope",
            SpecialProblem::EdgeNotOfItsLine => "on an edge not of its line, or on none",
            SpecialProblem::NotInsideItsEdge => "not strictly inside its edge",
            SpecialProblem::MissesItsPoint => "its chord misses its point",
        })
    }
}

impl std::error::Error for InvalidArrangement {}
