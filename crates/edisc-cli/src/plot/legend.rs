//! The key of a plot, drawn in its own column right of the plotting area, so that it hides no
//! data: one entry a line, each a sample drawn as its series is (a line, a marker, or dashes of
//! the series' colour and pattern) and its label.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// How an entry's series is drawn.
#[derive(Clone, Copy, Debug)]
pub enum Sample {
    /// A solid line with markers.
    Line(RGBColor),
    /// Markers only.
    Marker(RGBColor),
    /// A dashed line: colour, dash length and gap in pixels.
    Dashed(RGBColor, u32, u32),
}

/// One line of the key.
#[derive(Clone, Debug)]
pub struct Entry {
    /// The series' name.
    pub label: String,
    /// How the series is drawn.
    pub sample: Sample,
}

const FONT: u32 = 13;
const ROW: i32 = 20;
const PAD: i32 = 10;
const SAMPLE: i32 = 30;
/// A generous width of one character of the label font, in pixels.
const CHAR: f64 = 7.2;

/// The width in pixels the key of `entries` needs.
pub fn width(entries: &[Entry]) -> u32 {
    let chars = entries
        .iter()
        .map(|e| e.label.chars().count())
        .max()
        .unwrap_or(0);
    (3 * PAD + SAMPLE) as u32 + (chars as f64 * CHAR).ceil() as u32 + PAD as u32
}

/// Draws the key of `entries` on `area`, its box's top left corner at `(0, top)`.
pub fn draw(area: &DrawingArea<SVGBackend<'_>, Shift>, entries: &[Entry], top: i32) {
    let ok = "drawing to a string cannot fail";
    if entries.is_empty() {
        return;
    }
    let w = width(entries) as i32 - PAD;
    let h = 2 * PAD + ROW * entries.len() as i32 - (ROW - FONT as i32);
    area.draw(&Rectangle::new(
        [(0, top), (w, top + h)],
        BLACK.mix(0.4).stroke_width(1),
    ))
    .expect(ok);
    for (i, e) in entries.iter().enumerate() {
        let y = top + PAD + ROW * i as i32 + FONT as i32 / 2;
        let (x0, x1) = (PAD, PAD + SAMPLE);
        match e.sample {
            Sample::Line(c) => {
                area.draw(&PathElement::new(vec![(x0, y), (x1, y)], c.stroke_width(2)))
                    .expect(ok);
                area.draw(&Circle::new(((x0 + x1) / 2, y), 3, c.filled()))
                    .expect(ok);
            }
            Sample::Marker(c) => {
                area.draw(&Circle::new(((x0 + x1) / 2, y), 4, c.filled()))
                    .expect(ok);
            }
            Sample::Dashed(c, dash, gap) => {
                area.draw(&DashedPathElement::new(
                    vec![(x0, y), (x1, y)],
                    dash,
                    gap,
                    c.stroke_width(2),
                ))
                .expect(ok);
            }
        }
        area.draw(&Text::new(
            e.label.clone(),
            (x1 + PAD, y - FONT as i32 / 2),
            ("sans-serif", FONT).into_font(),
        ))
        .expect(ok);
    }
}
