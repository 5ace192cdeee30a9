//! Log-log line plots as SVG (plotters' SVG backend, no system fonts needed): the scaling of
//! the edge discrepancy with N, and speed against error.
//!
//! The axis ranges are padded beyond the data by a twentieth of their span in decades (at least
//! a factor 1.3 in x, 1.5 in y) so that no marker at the extremes, such as the errors of 0 the
//! speed plot draws at 1e-17, is cut by the plot's edge. Each reference line has its own colour
//! and dash pattern, drawn the same way in the key, which stands right of the plotting area
//! (`legend`) so that it hides no point.

mod legend;

use legend::{Entry, Sample};
use plotters::prelude::*;

/// One named series of `(x, y)` points, all positive.
#[derive(Clone, Debug)]
pub struct Series {
    /// The legend label.
    pub name: String,
    /// The points, drawn in the given order.
    pub points: Vec<(f64, f64)>,
    /// Draw the points joined by a line (true) or as markers only.
    pub joined: bool,
}

/// A dashed reference line `y = c x^slope` through the point `through`; the `i`-th of a plot is
/// drawn in the `i`-th of [`REFERENCE_STYLES`].
#[derive(Clone, Debug)]
pub struct Reference {
    /// The legend label.
    pub name: String,
    /// The exponent.
    pub slope: f64,
    /// A point on the line.
    pub through: (f64, f64),
}

const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The colour, dash length and gap (pixels) of the reference lines, in order: black long dashes,
/// then purple short dashes, then these again.
pub const REFERENCE_STYLES: [(RGBColor, u32, u32); 2] =
    [(RGBColor(0, 0, 0), 10, 5), (RGBColor(117, 40, 160), 3, 3)];

/// The range `[lo, hi]` of positive values widened on a log scale by a twentieth of its span in
/// decades on each side, and at least by the factor `min`.
fn pad_log(lo: f64, hi: f64, min: f64) -> (f64, f64) {
    let f = (hi / lo).powf(0.05).max(min);
    (lo / f, hi * f)
}

/// A tick label: whole numbers as they are, others in short scientific form.
fn tick(v: f64) -> String {
    if (1.0..1e7).contains(&v) && v.fract() == 0.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.0e}")
    }
}

/// The width of the plot beside its key, in pixels.
const PLOT_WIDTH: u32 = 900;

/// A log-log plot of the series and reference lines with its key on the right, as an SVG
/// document.
pub fn loglog_svg(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    refs: &[Reference],
) -> String {
    let all: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|&(x, y)| x > 0.0 && y > 0.0 && x.is_finite() && y.is_finite())
        .collect();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in &all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if all.is_empty() {
        (x0, x1, y0, y1) = (1.0, 10.0, 1.0, 10.0);
    }
    let ((x0, x1), (y0, y1)) = (pad_log(x0, x1, 1.3), pad_log(y0, y1, 1.5));
    let mut key: Vec<Entry> = series
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let color = PALETTE[i % PALETTE.len()];
            Entry {
                label: s.name.clone(),
                sample: if s.joined {
                    Sample::Line(color)
                } else {
                    Sample::Marker(color)
                },
            }
        })
        .collect();
    key.extend(refs.iter().enumerate().map(|(i, r)| {
        let (color, dash, gap) = REFERENCE_STYLES[i % REFERENCE_STYLES.len()];
        Entry {
            label: r.name.clone(),
            sample: Sample::Dashed(color, dash, gap),
        }
    }));
    let ok = "drawing to a string cannot fail";
    let mut out = String::new();
    {
        let width = PLOT_WIDTH + legend::width(&key);
        let root = SVGBackend::with_string(&mut out, (width, 620)).into_drawing_area();
        root.fill(&WHITE).expect(ok);
        let (left, right) = root.split_horizontally(PLOT_WIDTH);
        let mut chart = ChartBuilder::on(&left)
            .caption(title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(70)
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
            .expect("a valid log range");
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .draw()
            .expect(ok);
        for (i, s) in series.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|&(x, y)| x > 0.0 && y > 0.0)
                .collect();
            let radius = if s.joined {
                chart
                    .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
                    .expect(ok);
                3
            } else {
                4
            };
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, radius, color.filled())))
                .expect(ok);
        }
        for (i, r) in refs.iter().enumerate() {
            let (px, py) = r.through;
            let c = py / px.powf(r.slope);
            let steps = 40;
            let line: Vec<(f64, f64)> = (0..=steps)
                .map(|k| {
                    let x = x0 * (x1 / x0).powf(k as f64 / steps as f64);
                    (x, c * x.powf(r.slope))
                })
                .filter(|&(_, y)| y >= y0 && y <= y1)
                .collect();
            let (color, dash, gap) = REFERENCE_STYLES[i % REFERENCE_STYLES.len()];
            chart
                .draw_series(DashedLineSeries::new(
                    line,
                    dash,
                    gap,
                    color.stroke_width(2),
                ))
                .expect(ok);
        }
        legend::draw(&right, &key, 60);
        root.present().expect(ok);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plot_contains_series_and_legend() {
        let s = Series {
            name: "demo".into(),
            points: vec![(16.0, 0.2), (256.0, 0.03), (1600.0, 0.01)],
            joined: true,
        };
        let r = Reference {
            name: "N^-1/2".into(),
            slope: -0.5,
            through: (16.0, 0.2),
        };
        let svg = loglog_svg("t", "N", "D", &[s], &[r]);
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains("demo") && svg.contains("N^-1/2"));
    }
}
