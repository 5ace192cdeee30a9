//! SVG pictures of a pattern and its worst line: the unit square, the points, the line with the
//! counted side shaded, the points on the line marked, and the exact value as a caption.
//!
//! Drawing is the only place where rounded geometry is fine: nothing is decided from it. Which
//! points are on the line, and which corners lie on the counted side, are still exact.

use crate::certjson::rational_string;
use edge_core::{Certificate, Side};
use geom_predicates::area::left_polygon_f64;
use geom_predicates::exact::to_f64;
use geom_predicates::{Orientation, Point, orient};
use std::fmt::Write as _;

const SIZE: f64 = 560.0;
const MARGIN: f64 = 40.0;

fn sx(x: f64) -> f64 {
    MARGIN + SIZE * x
}

fn sy(y: f64) -> f64 {
    MARGIN + SIZE * (1.0 - y)
}

/// The part of the line through `a`, `b` inside the square (Liang-Barsky), for drawing.
fn chord(a: Point, b: Point) -> ((f64, f64), (f64, f64)) {
    let (dx, dy) = (b.x() - a.x(), b.y() - a.y());
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for (d, lo, hi) in [(dx, -a.x(), 1.0 - a.x()), (dy, -a.y(), 1.0 - a.y())] {
        if d != 0.0 {
            let (u, v) = (lo / d, hi / d);
            t0 = t0.max(u.min(v));
            t1 = t1.min(u.max(v));
        }
    }
    let at = |t: f64| (a.x() + t * dx, a.y() + t * dy);
    (at(t0), at(t1))
}

/// Splits a long string into lines of at most `width` characters.
fn wrap(s: &str, width: usize) -> Vec<String> {
    s.as_bytes()
        .chunks(width)
        .map(|c| String::from_utf8_lossy(c).into_owned())
        .collect()
}

/// The picture of `points` with the certificate's line, as a standalone SVG document.
pub fn worst_line_svg(points: &[Point], cert: &Certificate, title: &str) -> String {
    let [a, b] = cert.through;
    let value = rational_string(&cert.value);
    let value_lines = wrap(&value, 86);
    let height = 2.0 * MARGIN + SIZE + 22.0 * (4 + value_lines.len()) as f64;
    let width = 2.0 * MARGIN + SIZE;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let side = match cert.side {
        Side::Left => left_polygon_f64(a, b),
        Side::Right => left_polygon_f64(b, a),
    };
    if side.len() >= 3 {
        let pts: Vec<String> = side
            .iter()
            .map(|&(x, y)| format!("{:.3},{:.3}", sx(x), sy(y)))
            .collect();
        let _ = writeln!(
            s,
            r##"<polygon points="{}" fill="#9ecae1" fill-opacity="0.55" stroke="none"/>"##,
            pts.join(" ")
        );
    }
    let _ = writeln!(
        s,
        r#"<rect x="{MARGIN}" y="{MARGIN}" width="{SIZE}" height="{SIZE}" fill="none" stroke="black" stroke-width="1.5"/>"#
    );
    let ((x0, y0), (x1, y1)) = chord(a, b);
    let _ = writeln!(
        s,
        r##"<line x1="{:.3}" y1="{:.3}" x2="{:.3}" y2="{:.3}" stroke="#d62728" stroke-width="2"/>"##,
        sx(x0),
        sy(y0),
        sx(x1),
        sy(y1)
    );
    let want = match cert.side {
        Side::Left => Orientation::CounterClockwise,
        Side::Right => Orientation::Clockwise,
    };
    let mut on_line = 0;
    for &p in points {
        let o = orient(a, b, p);
        let (cx, cy) = (sx(p.x()), sy(p.y()));
        if o == Orientation::Collinear {
            on_line += 1;
            let _ = writeln!(
                s,
                r##"<circle cx="{cx:.3}" cy="{cy:.3}" r="5" fill="{}" stroke="#d62728" stroke-width="2"/>"##,
                if cert.counts_on_line {
                    "#d62728"
                } else {
                    "white"
                }
            );
        } else {
            let fill = if o == want { "#08306b" } else { "#969696" };
            let _ = writeln!(
                s,
                r#"<circle cx="{cx:.3}" cy="{cy:.3}" r="3" fill="{fill}"/>"#
            );
        }
    }
    let mut y = MARGIN + SIZE + 26.0;
    let mut text = |s: &mut String, t: &str, size: u32| {
        let _ = writeln!(
            s,
            r#"<text x="{MARGIN}" y="{y:.1}" font-size="{size}">{t}</text>"#
        );
        y += 22.0;
    };
    text(&mut s, &escape(title), 16);
    text(
        &mut s,
        &format!(
            "D = {:.9}: {} of {} points counted on the shaded side ({} the line)",
            to_f64(&cert.value),
            cert.count,
            cert.n,
            if cert.counts_on_line {
                "with"
            } else {
                "without"
            },
        ),
        13,
    );
    text(
        &mut s,
        &format!(
            "{on_line} points on the line (red); shaded area {:.9}",
            to_f64(&cert.area)
        ),
        13,
    );
    text(&mut s, "exact D =", 13);
    for l in &value_lines {
        text(&mut s, l, 11);
    }
    s.push_str("</svg>\n");
    s
}

fn escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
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
        assert!(svg.contains("<line"));
        assert!(svg.contains(&rational_string(&r.certificate.value)));
        assert!(svg.contains("three points"));
    }
}
