//! The caption under the worst-line picture: what was counted where, in words that are true of
//! every certificate. A counted side of zero area (the line along an edge of the square, or
//! touching it at a corner) has nothing shaded, and the caption says so instead of speaking of
//! a shaded side; a counted side that is the whole square is named as such.

use edge_core::Certificate;
use geom_predicates::exact::to_f64;
use num_traits::{One, Zero};

/// How the points are drawn, for the caption's key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointsDrawn {
    /// One disc per point.
    Discs,
    /// A density image of `cells x cells` cells.
    Density {
        /// Cells per side of the square.
        cells: usize,
    },
}

/// The caption's lines below the title, before the exact value: the value and where the counted
/// points are, the points on the line and the counted side's area, and the key to the colours.
/// `on_line` is the number of points on the line. Each line is at most about 88 characters.
pub fn lines(cert: &Certificate, on_line: usize, drawn: PointsDrawn) -> Vec<String> {
    let (side, area) = if cert.area.is_zero() {
        (
            "on a side of zero area (nothing to shade)",
            "the square lies on the other side of the line".to_string(),
        )
    } else if cert.area.is_one() {
        (
            "on the shaded side, the whole square",
            "shaded area 1".to_string(),
        )
    } else {
        (
            "on the shaded side",
            format!("shaded area {:.9}", to_f64(&cert.area)),
        )
    };
    let marks = match (on_line, cert.counts_on_line) {
        (0, _) => "",
        (_, true) => ", counted (red discs)",
        (_, false) => ", not counted (red rings)",
    };
    let key = match drawn {
        PointsDrawn::Discs => "points: blue counted, grey not counted".to_string(),
        PointsDrawn::Density { cells } => format!(
            "points as density in {cells} x {cells} cells, opaque at twice the mean: blue counted, grey not"
        ),
    };
    vec![
        format!(
            "D = {:.9}: {} of {} counted {side}",
            to_f64(&cert.value),
            cert.count,
            edisc::plural(cert.n, "point")
        ),
        format!(
            "{} on the line{marks}; {area}",
            edisc::plural(on_line, "point")
        ),
        key,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use edge_core::{CandidateKind, Side};
    use geom_predicates::Point;
    use num_rational::BigRational;

    fn cert(
        count: usize,
        counts_on_line: bool,
        area: (i64, i64),
        value: (i64, i64),
    ) -> Certificate {
        let p = |x, y| Point::new(x, y).unwrap();
        let r = |(a, b): (i64, i64)| BigRational::new(a.into(), b.into());
        Certificate {
            n: 6,
            through: [p(0.0, 1.0), p(0.25, 1.0)],
            side: Side::Left,
            count,
            counts_on_line,
            area: r(area),
            value: r(value),
            kind: CandidateKind::PointPair,
        }
    }

    #[test]
    fn a_zero_area_side_is_not_called_shaded() {
        let l = lines(&cert(5, true, (0, 1), (5, 6)), 5, PointsDrawn::Discs);
        assert!(l.iter().all(|s| !s.contains("shaded side")), "{l:?}");
        assert_eq!(
            l[0],
            "D = 0.833333333: 5 of 6 points counted on a side of zero area (nothing to shade)"
        );
        assert_eq!(
            l[1],
            "5 points on the line, counted (red discs); the square lies on the other side of the line"
        );
    }

    #[test]
    fn the_whole_square_is_named_and_a_part_has_its_area() {
        let whole = lines(&cert(1, false, (1, 1), (5, 6)), 5, PointsDrawn::Discs);
        assert!(whole[0].ends_with("1 of 6 points counted on the shaded side, the whole square"));
        assert_eq!(
            whole[1],
            "5 points on the line, not counted (red rings); shaded area 1"
        );
        let part = lines(
            &cert(3, false, (1, 4), (1, 4)),
            0,
            PointsDrawn::Density { cells: 112 },
        );
        assert_eq!(
            part[0],
            "D = 0.250000000: 3 of 6 points counted on the shaded side"
        );
        assert_eq!(part[1], "0 points on the line; shaded area 0.250000000");
        assert!(part[2].contains("112 x 112 cells"));
    }
}
