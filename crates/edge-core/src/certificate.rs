//! The certificate of a worst line: everything needed to re-check the value from scratch.

use geom_predicates::Point;
use num_rational::BigRational;

/// Which side of the directed line `through[0] -> through[1]` a certificate counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// Counter-clockwise of the direction.
    Left,
    /// Clockwise of the direction.
    Right,
}

impl Side {
    /// `"left"` or `"right"`, as in the JSON output.
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// A line together with the claim `value = |area - count / n|` about it.
///
/// Invariants (checked by `edge-verify`, not assumed): `through[0] != through[1]`; `count` is the
/// number of the `n` points strictly on `side` of the directed line `through[0] -> through[1]`,
/// plus the points on the line when `counts_on_line`; `area` is the exact area of the unit square
/// strictly on `side`; `value` is reduced and equals `|area - count / n|`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Certificate {
    /// How many points the pattern has.
    pub n: usize,
    /// Two exact points on the line.
    pub through: [Point; 2],
    /// The side counted.
    pub side: Side,
    /// The points counted on that side.
    pub count: usize,
    /// Whether points on the line are among those counted.
    pub counts_on_line: bool,
    /// The exact area of the square on that side.
    pub area: BigRational,
    /// The exact discrepancy of this line.
    pub value: BigRational,
    /// What kind of candidate line it was.
    pub kind: CandidateKind,
}

/// What made a line a candidate; reported in certificates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CandidateKind {
    /// Through two distinct data points.
    PointPair,
    /// Through a data point and a corner of the square.
    PointCorner,
    /// Through two corners (an edge or a diagonal of the square).
    CornerPair,
    /// Through a data point with the chord inside the square bisected by it, the chord's ends on
    /// the two sides that meet at a corner: where the clipped corner triangle's area is extremal.
    SpecialSlope,
    /// A vertical line `x = c` through a data point or an edge (not a point of the dual plane).
    Vertical,
}

impl CandidateKind {
    /// The stable lower-case name used in JSON output.
    pub fn name(self) -> &'static str {
        match self {
            CandidateKind::PointPair => "point-pair",
            CandidateKind::PointCorner => "point-corner",
            CandidateKind::CornerPair => "corner-pair",
            CandidateKind::SpecialSlope => "special-slope",
            CandidateKind::Vertical => "vertical",
        }
    }

    /// The inverse of [`CandidateKind::name`].
    pub fn from_name(name: &str) -> Option<CandidateKind> {
        [
            CandidateKind::PointPair,
            CandidateKind::PointCorner,
            CandidateKind::CornerPair,
            CandidateKind::SpecialSlope,
            CandidateKind::Vertical,
        ]
        .into_iter()
        .find(|k| k.name() == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kind_names_round_trip() {
        for k in [
            CandidateKind::PointPair,
            CandidateKind::PointCorner,
            CandidateKind::CornerPair,
            CandidateKind::SpecialSlope,
            CandidateKind::Vertical,
        ] {
            assert_eq!(CandidateKind::from_name(k.name()), Some(k));
        }
        assert_eq!(CandidateKind::from_name("nope"), None);
    }
}
