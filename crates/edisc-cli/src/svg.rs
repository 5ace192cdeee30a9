//! SVG pictures of a pattern and its worst line: the unit square, the points, the line with the
//! counted side shaded, the points on the line marked, and the exact value as a caption.
//!
//! Drawing is the only place where rounded geometry is fine: nothing is decided from it. Which
//! points are on the line, and which corners lie on the counted side, are still exact.

use edge_core::{Certificate, Side};
use edisc::certjson::rational_string;
use geom_predicates::area::left_polygon_f64;
use geom_predicates::exact::to_f64;
use geom_predicates::{Orientation, Point, orient};
use plotters::prelude::*;

const SIZE: f64 = 560.0;
const MARGIN: f64 = 40.0;
const LINE_RED: RGBColor = RGBColor(214, 39, 40);
const SHADE: RGBColor = RGBColor(158, 202, 225);
const COUNTED: RGBColor = RGBColor(8, 48, 107);
const OTHER: RGBColor = RGBColor(150, 150, 150);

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

/// The picture of `points` with the certificate's line, as a standalone SVG document (drawn
/// with plotters' SVG backend, the same stack as the log-log plots).
pub fn worst_line_svg(points: &[Point], cert: &Certificate, title: &str) -> String {
    let [a, b] = cert.through;
    let value = rational_string(&cert.value);
    let value_lines = wrap(&value, 86);
    let height = 2.0 * MARGIN + SIZE + 22.0 * (4 + value_lines.len()) as f64;
    let width = 2.0 * MARGIN + SIZE;
    let want = match cert.side {
        Side::Left => Orientation::CounterClockwise,
        Side::Right => Orientation::Clockwise,
    };
    let on_line = points
        .iter()
        .filter(|&&p| orient(a, b, p) == Orientation::Collinear)
        .count();
    let mut out = String::new();
    {
        let root =
            SVGBackend::with_string(&mut out, (width as u32, height as u32)).into_drawing_area();
        let ok = "drawing to a string cannot fail";
        root.fill(&WHITE).expect(ok);
        let side = match cert.side {
            Side::Left => left_polygon_f64(a, b),
            Side::Right => left_polygon_f64(b, a),
        };
        if side.len() >= 3 {
            let poly: Vec<(i32, i32)> = side.iter().map(|&q| px(q)).collect();
            root.draw(&Polygon::new(poly, SHADE.mix(0.55).filled()))
                .expect(ok);
        }
        root.draw(&Rectangle::new(
            [px((0.0, 1.0)), px((1.0, 0.0))],
            BLACK.stroke_width(2),
        ))
        .expect(ok);
        let (e, f) = chord(a, b);
        root.draw(&PathElement::new(
            vec![px(e), px(f)],
            LINE_RED.stroke_width(2),
        ))
        .expect(ok);
        for &p in points {
            let o = orient(a, b, p);
            let c = px(p.to_pair());
            if o == Orientation::Collinear {
                // Counted: a red disc; not counted: a red ring.
                let style = if cert.counts_on_line {
                    LINE_RED.filled()
                } else {
                    LINE_RED.stroke_width(2)
                };
                root.draw(&Circle::new(c, 5, style)).expect(ok);
            } else {
                let fill = if o == want { COUNTED } else { OTHER };
                root.draw(&Circle::new(c, 3, fill.filled())).expect(ok);
            }
        }
        let mut y = MARGIN + SIZE + 12.0;
        let mut text = |t: &str, size: u32| {
            root.draw(&Text::new(
                t.to_string(),
                (MARGIN as i32, y as i32),
                ("sans-serif", size).into_font(),
            ))
            .expect(ok);
            y += 22.0;
        };
        text(title, 20);
        text(
            &format!(
                "D = {:.9}: {} counted on the shaded side ({} the line)",
                to_f64(&cert.value),
                points_phrase(cert.count, cert.n),
                if cert.counts_on_line {
                    "with"
                } else {
                    "without"
                },
            ),
            16,
        );
        text(
            &format!(
                "{} on the line (red); shaded area {:.9}",
                edisc::plural(on_line, "point"),
                to_f64(&cert.area)
            ),
            16,
        );
        text("exact D =", 16);
        for l in &value_lines {
            text(l, 14);
        }
        root.present().expect(ok);
    }
    out
}

/// "k of n points", with the noun in the singular for one.
fn points_phrase(k: usize, n: usize) -> String {
    format!("{k} of {}", edisc::plural(n, "point"))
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
}
