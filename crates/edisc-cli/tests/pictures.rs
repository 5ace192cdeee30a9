//! Every kind of SVG the `edisc` binary writes, rendered to pixels (resvg, shapes only: the text
//! is not rendered): the worst line of `edge --svg` visible on top of 10^5 points in a file of
//! at most 2 MB, and on top of the discs of a small pattern; a counted side of zero area not
//! called shaded; the profile, speed-against-error, records and convergence plots with their
//! edge markers whole and their reference lines keyed apart; the spectrum drawn. The scaling plot
//! of `reproduce --table scaling` (minutes to compute) is the same log-log plot as the records
//! and convergence plots.
//!
//! With `EDISC_TEST_PNG_DIR` set, each raster is also saved there as PNG, to be looked at.

mod common;
use common::{edisc, text};

use resvg::{tiny_skia, usvg};
use std::path::{Path, PathBuf};

/// Where `edge --svg` draws the unit square (`crates/edisc-cli/src/svg/mod.rs`): pixels
/// (40, 40) to (600, 600), y upwards.
const MARGIN: f64 = 40.0;
const SIZE: f64 = 560.0;
/// The width of a log-log plot left of its key (`crates/edisc-cli/src/plot/mod.rs`).
const PLOT_WIDTH: u32 = 900;

type Rgb = [u8; 3];
const LINE_RED: Rgb = [214, 39, 40];
const BLUE: Rgb = [31, 119, 180];
const PURPLE: Rgb = [117, 40, 160];
const WHITE: Rgb = [255, 255, 255];

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("edisc-pictures-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `edisc ARGS` on `stdin` and returns its standard output; panics on failure.
fn run(args: &[&str], stdin: &str) -> String {
    let o = edisc(args, stdin);
    assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    text(&o.stdout)
}

/// The rendered SVG file `path`, saved as PNG under `EDISC_TEST_PNG_DIR` when that is set.
fn render(path: &Path) -> tiny_skia::Pixmap {
    let svg = std::fs::read_to_string(path).unwrap();
    let tree = usvg::Tree::from_str(&svg, &usvg::Options::default()).expect("the SVG parses");
    let size = tree.size().to_int_size();
    let mut pm = tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pm.as_mut());
    if let Some(dir) = std::env::var_os("EDISC_TEST_PNG_DIR") {
        let name = path.with_extension("png");
        pm.save_png(Path::new(&dir).join(name.file_name().unwrap()))
            .unwrap();
    }
    pm
}

/// The colour of pixel `(x, y)` (every picture has an opaque white background).
fn pixel(pm: &tiny_skia::Pixmap, x: u32, y: u32) -> Rgb {
    let c = pm.pixel(x, y).expect("inside the picture");
    [c.red(), c.green(), c.blue()]
}

/// Whether `c` is within `tol` of `want` in every channel.
fn near(c: Rgb, want: Rgb, tol: u8) -> bool {
    c.iter().zip(want).all(|(&a, b)| a.abs_diff(b) <= tol)
}

/// The pixels `(x, y)` in columns `xs` with colour near `want`.
fn find(pm: &tiny_skia::Pixmap, xs: std::ops::Range<u32>, want: Rgb) -> Vec<(u32, u32)> {
    let mut v = Vec::new();
    for y in 0..pm.height() {
        for x in xs.clone() {
            if near(pixel(pm, x, y), want, 30) {
                v.push((x, y));
            }
        }
    }
    v
}

/// The certificate's line, `through` in `edge --json`, clipped to the square, in pixels.
fn chord_pixels(json: &str) -> ((f64, f64), (f64, f64)) {
    let v: serde_json::Value = serde_json::from_str(json).unwrap();
    let t = &v["certificate"]["through"];
    let p = |i: usize, j: usize| t[i][j].as_f64().unwrap();
    let (a, d) = ((p(0, 0), p(0, 1)), (p(1, 0) - p(0, 0), p(1, 1) - p(0, 1)));
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for (d, lo, hi) in [(d.0, -a.0, 1.0 - a.0), (d.1, -a.1, 1.0 - a.1)] {
        if d != 0.0 {
            let (u, w) = (lo / d, hi / d);
            t0 = t0.max(u.min(w));
            t1 = t1.min(u.max(w));
        }
    }
    let at = |t: f64| {
        let (x, y) = (a.0 + t * d.0, a.1 + t * d.1);
        (MARGIN + SIZE * x, MARGIN + SIZE * (1.0 - y))
    };
    (at(t0), at(t1))
}

/// Checks that the worst line of `json` is red at every one of 200 samples along its chord
/// (so nothing is drawn over it), and returns the fraction of samples 10 pixels off the line,
/// on either side and inside the square, where something other than the background (white, or
/// the counted side's shading) is drawn: where the points are, under the line.
fn line_on_top(pm: &tiny_skia::Pixmap, json: &str) -> f64 {
    let ((x0, y0), (x1, y1)) = chord_pixels(json);
    let len = (x1 - x0).hypot(y1 - y0);
    let normal = ((y0 - y1) / len, (x1 - x0) / len);
    let shade = [201, 226, 238];
    let (mut drawn, mut off) = (0, 0);
    for k in 0..=200 {
        let t = 0.02 + 0.96 * f64::from(k) / 200.0;
        let (x, y) = (x0 + t * (x1 - x0), y0 + t * (y1 - y0));
        let c = pixel(pm, x.round() as u32, y.round() as u32);
        assert!(
            near(c, LINE_RED, 40),
            "pixel ({x:.0}, {y:.0}) of the worst line is {c:?}, not red"
        );
        for s in [-10.0, 10.0] {
            let (u, w) = (x + s * normal.0, y + s * normal.1);
            if !(MARGIN + 2.0..MARGIN + SIZE - 2.0).contains(&u)
                || !(MARGIN + 2.0..MARGIN + SIZE - 2.0).contains(&w)
            {
                continue;
            }
            off += 1;
            let c = pixel(pm, u.round() as u32, w.round() as u32);
            if !near(c, WHITE, 20) && !near(c, shade, 20) {
                drawn += 1;
            }
        }
    }
    f64::from(drawn) / f64::from(off)
}

#[test]
fn the_worst_line_is_on_top_of_100000_points_in_a_small_file() {
    let dir = scratch("edge-1e5");
    let (pts, svg) = (dir.join("u.txt"), dir.join("edge-100000.svg"));
    let (pts_s, svg_s) = (pts.to_str().unwrap(), svg.to_str().unwrap());
    run(
        &["gen", "uniform", "-n", "100000", "--seed", "1", "-o", pts_s],
        "",
    );
    let json = run(&["edge", pts_s, "--json", "--svg", svg_s], "");
    let bytes = std::fs::metadata(&svg).unwrap().len();
    assert!(
        bytes <= 2_000_000,
        "the picture of 10^5 points is {bytes} bytes"
    );
    let pm = render(&svg);
    let under = line_on_top(&pm, &json);
    assert!(
        under > 0.9,
        "points drawn beside the line at {under} of the samples"
    );
}

#[test]
fn the_worst_line_is_on_top_of_the_discs_of_the_default_pattern() {
    let dir = scratch("edge-256");
    let svg = dir.join("edge-256.svg");
    let json = run(&["edge", "--json", "--svg", svg.to_str().unwrap()], "");
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(picture.matches("<circle").count() >= 256);
    // 256 small discs leave most samples beside the line empty: only the line is checked.
    line_on_top(&render(&svg), &json);
}

#[test]
fn a_side_of_zero_area_is_not_called_shaded() {
    let dir = scratch("edge-zero");
    let svg = dir.join("edge-zero-area.svg");
    // Five points on the top edge: its line, counted with the side above it, of zero area.
    let pts = "0 1\n0.25 1\n0.5 1\n0.75 1\n1 1\n0.5 0.5\n";
    let json = run(
        &["edge", "-", "--json", "--svg", svg.to_str().unwrap()],
        pts,
    );
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["certificate"]["area"], "0/1");
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(picture.contains("counted on a side of zero area (nothing to shade)"));
    assert!(!picture.contains("shaded side"));
    assert!(
        !picture.contains("<polygon"),
        "a side of zero area is shaded"
    );
    line_on_top(&render(&svg), &json);
}

/// The longest vertical run of pixels near `want` in any one column of `xs`, and the lowest row
/// holding such a pixel.
fn tallest_column(pm: &tiny_skia::Pixmap, xs: std::ops::Range<u32>, want: Rgb) -> (u32, u32) {
    let px = find(pm, xs, want);
    let bottom = px.iter().map(|p| p.1).max().expect("the colour is drawn");
    let mut best = 0;
    for &(x, y) in &px {
        let run = (y..pm.height())
            .take_while(|&r| near(pixel(pm, x, r), want, 30))
            .count();
        best = best.max(run as u32);
    }
    (best, bottom)
}

/// Whether more than half of the `len` pixels of `line` (a row, or a column when `column`) are
/// dark: an axis, a 1 pixel line drawn half dark on the two rows (or columns) it lies between.
fn dark_line(pm: &tiny_skia::Pixmap, line: u32, len: u32, column: bool) -> bool {
    let dark = (0..len)
        .filter(|&k| {
            let (x, y) = if column { (line, k) } else { (k, line) };
            pixel(pm, x, y).iter().all(|&c| c < 170)
        })
        .count() as u32;
    dark > len / 2
}

/// The top row of the x axis: the lowest dark rows left of the key.
fn x_axis_row(pm: &tiny_skia::Pixmap) -> u32 {
    let dark = |y| dark_line(pm, y, PLOT_WIDTH, false);
    let bottom = (0..pm.height())
        .rev()
        .find(|&y| dark(y))
        .expect("the plot has an x axis");
    (0..=bottom).rev().take_while(|&y| dark(y)).last().unwrap()
}

/// The right column of the y axis: the leftmost dark columns.
fn y_axis_column(pm: &tiny_skia::Pixmap) -> u32 {
    let dark = |x| dark_line(pm, x, pm.height(), true);
    let left = (0..pm.width())
        .find(|&x| dark(x))
        .expect("the plot has a y axis");
    (left..pm.width()).take_while(|&x| dark(x)).last().unwrap()
}

#[test]
fn speed_plot_draws_its_errors_of_zero_whole_above_the_axis() {
    let dir = scratch("speed");
    let svg = dir.join("speed-error.svg");
    run(
        &[
            "bench",
            "speed-error",
            "--sizes",
            "64",
            "-q",
            "--plot",
            svg.to_str().unwrap(),
        ],
        "",
    );
    let pm = render(&svg);
    // The exact engines (blue, the first series) are all at error 0: the lowest markers. A
    // marker of radius 4 cut by the plot's edge would be about 5 pixels tall, not 9; a whole
    // one stands clear of the axis by at least its radius.
    let (tall, bottom) = tallest_column(&pm, 0..PLOT_WIDTH, BLUE);
    assert!(tall >= 8, "the markers at error 0 are {tall} pixels tall");
    let axis = x_axis_row(&pm);
    assert!(
        bottom + 4 < axis,
        "a marker at error 0 ends at row {bottom}, the axis at {axis}"
    );
}

#[test]
fn profile_draws_a_worst_direction_at_0_degrees_whole() {
    let dir = scratch("profile");
    let svg = dir.join("profile-grid.svg");
    // The closed 9 x 9 grid: its worst lines are horizontal and vertical, theta = 0 and 90.
    let mut pts = String::new();
    for i in 0..9 {
        for j in 0..9 {
            pts.push_str(&format!("{} {}\n", f64::from(i) / 8.0, f64::from(j) / 8.0));
        }
    }
    run(
        &["profile", "-", "--quiet", "--svg", svg.to_str().unwrap()],
        &pts,
    );
    let pm = render(&svg);
    // The red marker of radius 6 at theta = 0, left of the key (lower right): 13 pixels wide
    // when whole, about 7 when the plot's left edge cuts it, and clear of the y axis by at
    // least its radius.
    let red = find(&pm, 0..300, LINE_RED);
    let (lo, hi) = (
        red.iter()
            .map(|p| p.0)
            .min()
            .expect("the worst direction is marked"),
        red.iter().map(|p| p.0).max().unwrap(),
    );
    assert!(
        hi - lo >= 11,
        "the marker at theta = 0 is {} pixels wide",
        hi - lo + 1
    );
    let axis = y_axis_column(&pm);
    assert!(
        lo > axis + 6,
        "the marker at theta = 0 starts at column {lo}, the axis at {axis}"
    );
}

/// Checks that the key right of the plot shows the two reference lines apart: black long
/// dashes and purple short ones, each broken into dashes.
fn references_keyed_apart(pm: &tiny_skia::Pixmap) {
    assert!(pm.width() > PLOT_WIDTH + 60, "no key right of the plot");
    for (colour, name) in [([0, 0, 0], "black"), (PURPLE, "purple")] {
        let px = find(pm, PLOT_WIDTH..PLOT_WIDTH + 60, colour);
        let row = px
            .first()
            .unwrap_or_else(|| panic!("no {name} key entry"))
            .1;
        let on: Vec<bool> = (PLOT_WIDTH..PLOT_WIDTH + 60)
            .map(|x| near(pixel(pm, x, row), colour, 60))
            .collect();
        let breaks = on.windows(2).filter(|w| w[0] != w[1]).count();
        assert!(breaks >= 4, "the {name} key entry is not dashed: {on:?}");
    }
}

#[test]
fn records_and_convergence_plots_key_their_reference_lines_apart() {
    let dir = scratch("loglog");
    let records = dir.join("records.svg");
    run(&["records", "--plot", records.to_str().unwrap()], "");
    references_keyed_apart(&render(&records));
    let conv = dir.join("convergence.svg");
    run(
        &[
            "convergence",
            "jittered",
            "--sizes",
            "16,64,256",
            "--trials",
            "2",
            "--svg",
            conv.to_str().unwrap(),
        ],
        "",
    );
    let pm = render(&conv);
    references_keyed_apart(&pm);
    // The curves are drawn left of the key, each in its colour (two may coincide at 2 trials).
    let palette: [Rgb; 8] = [
        BLUE,
        [255, 127, 14],
        [44, 160, 44],
        [214, 39, 40],
        [148, 103, 189],
        [140, 86, 75],
        [227, 119, 194],
        [127, 127, 127],
    ];
    let drawn = palette
        .iter()
        .filter(|&&c| !find(&pm, 0..PLOT_WIDTH, c).is_empty())
        .count();
    assert!(drawn >= 6, "{drawn} of the 8 curves' colours drawn");
}

#[test]
fn spectrum_draws_the_periodogram_and_the_curves() {
    let dir = scratch("spectrum");
    let svg = dir.join("spectrum.svg");
    run(
        &[
            "spectrum",
            "jittered",
            "-n",
            "256",
            "--trials",
            "2",
            "--svg",
            svg.to_str().unwrap(),
        ],
        "",
    );
    let pm = render(&svg);
    // The periodogram (left half) in many grey levels; the curves (right half) in blue.
    let mut greys = std::collections::BTreeSet::new();
    for y in (100..560).step_by(7) {
        for x in (80..560).step_by(7) {
            let c = pixel(&pm, x, y);
            if c[0] == c[1] && c[1] == c[2] {
                greys.insert(c[0]);
            }
        }
    }
    assert!(greys.len() > 20, "{} grey levels", greys.len());
    assert!(!find(&pm, 600..pm.width(), BLUE).is_empty());
}
