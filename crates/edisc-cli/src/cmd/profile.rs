//! `edisc profile`: the per-orientation error profile `D(theta)` of a point set
//! ([`primal_sweep::profile`]), as text, JSON or an SVG plot. The computation is in the library;
//! this module only formats it.

use super::Failure;
use edisc::certjson::rational_string;
use edisc::profile::kind_name;
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use plotters::prelude::*;
use primal_sweep::profile::Profile;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Options of `edisc profile`.
#[derive(Clone, Debug)]
pub struct ProfileOptions {
    /// Evenly spaced directions (and bins), at least 1.
    pub directions: usize,
    /// Worker threads (absent or 0: all cores).
    pub threads: Option<usize>,
    /// Progress on stderr.
    pub progress: bool,
    /// JSON instead of text.
    pub json: bool,
    /// Where to draw the plot.
    pub svg: Option<PathBuf>,
    /// The plot's title.
    pub title: String,
}

/// Computes and formats the profile.
pub fn run(points: &[Point], opts: &ProfileOptions) -> Result<String, Failure> {
    let bar = std::sync::Arc::new(crate::progress::Progress::bar(
        edisc::Phase::Profile.label(),
        edisc::Phase::Profile.unit(),
        0,
        opts.progress,
    ));
    let shown = std::sync::Arc::clone(&bar);
    let hooks = edisc::Hooks {
        progress: Some(std::sync::Arc::new(move |e| {
            if let edisc::Progress::Work { done, total, .. } = e {
                shown.set_length(total);
                shown.set(done);
            }
        })),
        // Adjustments are always said; the estimate of a long run goes with the progress.
        notes: Some({
            let all = super::flags::note_hook();
            let progress = opts.progress;
            std::sync::Arc::new(move |n: &edisc::Note| {
                if progress || n.option != edisc::Opt::Directions {
                    all(n);
                }
            })
        }),
        stop: None,
    };
    let p = edisc::profile::profile(
        points,
        &edisc::profile::ProfileOptions {
            directions: opts.directions,
            threads: opts.threads,
        },
        &hooks,
    );
    drop(hooks);
    drop(bar); // cleared
    let p = p?;
    if let Some(path) = &opts.svg {
        super::write_file(path, &svg(&p, &opts.title))?;
    }
    let w = &p.directions[p.worst];
    if opts.json {
        return Ok(edisc::certjson::to_text(&edisc::profile::to_json(
            &p,
            points.len(),
        )));
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "per-orientation profile of {} points: {} directions evaluated exactly",
        points.len(),
        p.directions.len()
    );
    let _ = writeln!(
        s,
        "  max D(theta) = {} ~ {:.6e} (the edge discrepancy), at theta = {:.4} deg",
        rational_string(&p.max),
        to_f64(&p.max),
        w.theta.to_degrees()
    );
    let mut order: Vec<usize> = (0..p.directions.len()).collect();
    order.sort_by(|&a, &b| p.directions[b].value.cmp(&p.directions[a].value));
    let _ = writeln!(s, "  worst directions (theta in degrees, D(theta)):");
    for &i in order.iter().take(10) {
        let d = &p.directions[i];
        let _ = writeln!(
            s,
            "    {:9.4}  {:.6e}  [{}]",
            d.theta.to_degrees(),
            to_f64(&d.value),
            kind_name(d.kind)
        );
    }
    let best = order.last().map(|&i| &p.directions[i]).expect("k >= 1");
    let _ = writeln!(
        s,
        "  best direction: {:.4} deg, D = {:.6e}",
        best.theta.to_degrees(),
        to_f64(&best.value)
    );
    Ok(s)
}

/// A Cartesian plot of `D(theta)` against `theta` in degrees, the worst direction marked. The
/// axes reach a little beyond `[0, 180]` degrees and below 0 so that a marker at theta = 0 or
/// at the edge of the range (the worst direction of a grid is often 0) is drawn whole.
pub fn svg(p: &Profile, title: &str) -> String {
    let pts: Vec<(f64, f64)> = p
        .directions
        .iter()
        .map(|d| (d.theta.to_degrees(), to_f64(&d.value)))
        .collect();
    let top = pts.iter().map(|q| q.1).fold(0.0, f64::max) * 1.1 + 1e-12;
    let w = pts[p.worst];
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (900, 520)).into_drawing_area();
        root.fill(&WHITE).expect("drawing to a string cannot fail");
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(-3.0..183.0, (-0.02 * top)..top)
            .expect("a valid range");
        chart
            .configure_mesh()
            .x_desc("theta: direction of the lines (degrees)")
            .y_desc("D(theta): largest error over lines of that direction")
            .draw()
            .expect("drawing to a string cannot fail");
        let blue = RGBColor(31, 119, 180);
        chart
            .draw_series(LineSeries::new(pts.clone(), blue.stroke_width(2)))
            .expect("drawing to a string cannot fail")
            .label("D(theta), exact at each marked direction")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], blue.stroke_width(2))
            });
        chart
            .draw_series(pts.iter().map(|&q| Circle::new(q, 2, blue.filled())))
            .expect("drawing to a string cannot fail");
        let red = RGBColor(214, 39, 40);
        chart
            .draw_series(std::iter::once(Circle::new(w, 6, red.filled())))
            .expect("drawing to a string cannot fail")
            .label(format!(
                "worst direction {:.2} deg: D = {:.5} (the edge discrepancy)",
                w.0, w.1
            ))
            .legend(move |(x, y)| Circle::new((x + 9, y), 5, red.filled()));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .expect("drawing to a string cannot fail");
        root.present().expect("drawing to a string cannot fail");
    }
    out
}
