//! SVG pictures of a pattern and its worst line: the unit square, the points, the line with the
//! counted side shaded, the points on the line marked, and the exact value as a caption.
//!
//! Layout: the square spans the pixels (40, 40) to (600, 600) of a 640 pixel wide picture, y
//! upwards; the caption is below it. Drawing order, bottom to top: the counted side's shading,
//! the square's outline, the points, the worst line (a red 3 px stroke on a 7 px white halo, so
//! it shows over any point colour), the points on the line (red), the caption.
//!
//! Up to [`DENSITY_ABOVE`] points are drawn as discs, smaller the more points there are; above
//! it as a density image of [`DENSITY_CELLS`]` x `[`DENSITY_CELLS`] cells (`density`), so the
//! file stays near 1 MB at any N instead of growing by about 90 bytes a point.
//!
//! Drawing is the only place where rounded geometry is fine: nothing is decided from it. Which
//! points are on the line, and which lie on the counted side, are still exact.

mod caption;
mod density;

use caption::PointsDrawn;
use edge_core::{Certificate, Side};
use edisc::certjson::rational_string;
use geom_predicates::area::left_polygon_f64;
use geom_predicates::{Orientation, Point, orient};
use num_traits::Zero;
use plotters::prelude::*;

/// Above this many points the points are drawn as a density image, not one disc each.
pub const DENSITY_ABOVE: usize = 20_000;
/// Cells per side of the density image (5 x 5 pixels each).
pub const DENSITY_CELLS: usize = 112;

const SIZE: f64 = 560.0;
const MARGIN: f64 = 40.0;
const LINE_RED: RGBColor = RGBColor(214, 39, 40);
const SHADE: RGBColor = RGBColor(158, 202, 225);
const COUNTED: RGBColor = RGBColor(8, 48, 107);
const OTHER: RGBColor = RGBColor(150, 150, 150);
const OK: &str = "drawing to a string cannot fail";

/// Pixel coordinates of a point of the square.
fn px((x, y): (f64, f64)) -> (i32, i32) {
    (
        (MARGIN + SIZE * x).round() as i32,
        (MARGIN + SIZE * (1.0 - y)).round() as i32,
    )
}

/// The part of the line through `a`, `b` inside the square, for drawing.
fn chord(a: Point, b: Point) -> ((f64, f64), (f64, f64)) {
    let d = (b.x() - a.x(), b.y() - a.y());
    // The line passes through `a`, a point of the square, so it meets the square.
    let (t0, t1) = crate::clip::clip_to_unit_square(a.to_pair(), d).unwrap_or((0.0, 1.0));
    let at = |t: f64| (a.x() + t * d.0, a.y() + t * d.1);
    (at(t0), at(t1))
}

/// Splits a long string into lines of at most `width` characters.
fn wrap(s: &str, width: usize) -> Vec<String> {
    s.as_bytes()
        .chunks(width)
        .map(|c| String::from_utf8_lossy(c).into_owned())
        .collect()
}

/// The radius in pixels of a point's disc: 3 for sparse patterns, down to 1 near
/// [`DENSITY_ABOVE`] points, about a third of the mean spacing between.
fn disc_radius(n: usize) -> u32 {
    let spacing = SIZE / (n.max(1) as f64).sqrt();
    (spacing / 3.5).round().clamp(1.0, 3.0) as u32
}

/// The colour `share` of the way from [`OTHER`] to [`COUNTED`].
fn blend(share: f64) -> RGBColor {
    let mix = |o: u8, c: u8| (f64::from(o) + share * (f64::from(c) - f64::from(o))).round() as u8;
    RGBColor(
        mix(OTHER.0, COUNTED.0),
        mix(OTHER.1, COUNTED.1),
        mix(OTHER.2, COUNTED.2),
    )
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

/// The points off the line: discs, or the density image above [`DENSITY_ABOVE`] points.
/// `sides[i]` is the orientation of point `i` against the line, `want` the counted one.
fn draw_points(
    root: &Area<'_>,
    points: &[Point],
    sides: &[Orientation],
    want: Orientation,
) -> PointsDrawn {
    let off_line = || {
        points
            .iter()
            .zip(sides)
            .filter(|(_, o)| **o != Orientation::Collinear)
            .map(|(p, &o)| (p.to_pair(), o == want))
    };
    if points.len() <= DENSITY_ABOVE {
        let r = disc_radius(points.len());
        for (p, counted) in off_line() {
            let fill = if counted { COUNTED } else { OTHER };
            root.draw(&Circle::new(px(p), r, fill.filled())).expect(OK);
        }
        return PointsDrawn::Discs;
    }
    let mut h = density::Histogram::new(DENSITY_CELLS);
    for (p, counted) in off_line() {
        h.add(p, counted);
    }
    let cell = SIZE / DENSITY_CELLS as f64;
    let at = |k: usize| (MARGIN + cell * k as f64).round() as i32;
    for r in h.runs() {
        let colour = blend(f64::from(r.share) / f64::from(density::SHARE_STEPS));
        let alpha = f64::from(r.alpha) / f64::from(density::ALPHA_STEPS);
        root.draw(&Rectangle::new(
            [(at(r.col0), at(r.row)), (at(r.col1), at(r.row + 1))],
            colour.mix(alpha).filled(),
        ))
        .expect(OK);
    }
    PointsDrawn::Density {
        cells: DENSITY_CELLS,
    }
}

/// The picture of `points` with the certificate's line, as a standalone SVG document (drawn
/// with plotters' SVG backend, the same stack as the log-log plots).
pub fn worst_line_svg(points: &[Point], cert: &Certificate, title: &str) -> String {
    let [a, b] = cert.through;
    let value_lines = wrap(&rational_string(&cert.value), 72);
    let height = 2.0 * MARGIN + SIZE + 22.0 * (5 + value_lines.len()) as f64;
    let width = 2.0 * MARGIN + SIZE;
    let want = match cert.side {
        Side::Left => Orientation::CounterClockwise,
        Side::Right => Orientation::Clockwise,
    };
    let sides: Vec<Orientation> = points.iter().map(|&p| orient(a, b, p)).collect();
    let on_line: Vec<Point> = points
        .iter()
        .zip(&sides)
        .filter(|(_, o)| **o == Orientation::Collinear)
        .map(|(&p, _)| p)
        .collect();
    let mut out = String::new();
    {
        let root =
            SVGBackend::with_string(&mut out, (width as u32, height as u32)).into_drawing_area();
        root.fill(&WHITE).expect(OK);
        let side = match cert.side {
            Side::Left => left_polygon_f64(a, b),
            Side::Right => left_polygon_f64(b, a),
        };
        // A side of zero area (the line along an edge) has nothing to shade.
        if !cert.area.is_zero() && side.len() >= 3 {
            let poly: Vec<(i32, i32)> = side.iter().map(|&q| px(q)).collect();
            root.draw(&Polygon::new(poly, SHADE.mix(0.55).filled()))
                .expect(OK);
        }
        root.draw(&Rectangle::new(
            [px((0.0, 1.0)), px((1.0, 0.0))],
            BLACK.stroke_width(2),
        ))
        .expect(OK);
        let drawn = draw_points(&root, points, &sides, want);
        let (e, f) = chord(a, b);
        root.draw(&PathElement::new(vec![px(e), px(f)], WHITE.stroke_width(7)))
            .expect(OK);
        root.draw(&PathElement::new(
            vec![px(e), px(f)],
            LINE_RED.stroke_width(3),
        ))
        .expect(OK);
        for p in &on_line {
            // Counted: a red disc; not counted: a red ring.
            let style = if cert.counts_on_line {
                LINE_RED.filled()
            } else {
                LINE_RED.stroke_width(2)
            };
            root.draw(&Circle::new(px(p.to_pair()), 5, style))
                .expect(OK);
        }
        let mut y = MARGIN + SIZE + 16.0;
        let mut text = |t: &str, size: u32| {
            root.draw(&Text::new(
                t.to_string(),
                (MARGIN as i32, y as i32),
                ("sans-serif", size).into_font(),
            ))
            .expect(OK);
            y += 22.0;
        };
        text(title, 20);
        for l in caption::lines(cert, on_line.len(), drawn) {
            text(&l, 14);
        }
        text("exact D =", 14);
        for l in &value_lines {
            text(l, 14);
        }
        root.present().expect(OK);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chord_spans_the_square() {
        let p = |x, y| Point::new(x, y).unwrap();
        assert_eq!(chord(p(0.25, 0.25), p(0.5, 0.5)), ((0.0, 0.0), (1.0, 1.0)));
        assert_eq!(chord(p(0.3, 0.2), p(0.3, 0.9)), ((0.3, 0.0), (0.3, 1.0)));
    }

    #[test]
    fn picture_has_square_line_points_and_caption() {
        let p = |x, y| Point::new(x, y).unwrap();
        let pts = [p(0.25, 0.25), p(0.75, 0.75), p(0.2, 0.8)];
        let r = primal_sweep::sweep(&pts).unwrap();
        let svg = worst_line_svg(&pts, &r.certificate, "three points");
        assert!(svg.starts_with("<svg"));
        assert_eq!(svg.matches("<circle").count(), 3);
        assert!(svg.contains("<polyline") || svg.contains("<line"));
        assert!(svg.contains(&rational_string(&r.certificate.value)));
        assert!(svg.contains("three points"));
    }

    #[test]
    fn discs_shrink_with_n() {
        assert_eq!(disc_radius(256), 3);
        assert_eq!(disc_radius(5000), 2);
        assert_eq!(disc_radius(DENSITY_ABOVE), 1);
    }

    #[test]
    fn the_line_is_drawn_after_the_points() {
        let pts = sampling_patterns::random::uniform(2000, 3);
        let r = primal_sweep::sweep(&pts).unwrap();
        let svg = worst_line_svg(&pts, &r.certificate, "t");
        let last_disc = svg.rfind("fill=\"#08306B\"").unwrap();
        let red = svg.find("stroke=\"#D62728\"").unwrap();
        assert!(red > last_disc, "the worst line is drawn under a point");
    }

    /// A million points draw as the density image: the file stays about 1 MB and holds no disc
    /// but those of the points on the line.
    #[test]
    fn a_million_points_stay_small() {
        let pts = sampling_patterns::random::uniform(1_000_000, 5);
        let cert = primal_sweep::sweep(&pts[..3]).unwrap().certificate;
        let svg = worst_line_svg(&pts, &cert, "a million points");
        assert!(svg.len() < 2_000_000, "{} bytes", svg.len());
        assert!(svg.matches("<circle").count() <= 3);
        assert!(svg.matches("<rect").count() > 1000);
    }
}
