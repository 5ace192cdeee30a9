//! `edisc star`: the paper's section 3 and SciPy's L2 family, discrepancies over boxes
//! anchored at the origin (L2-star, exact L-infinity star) and the centered, wrap-around and
//! mixture L2 discrepancies, every square exact.

use super::Failure;
use crate::progress::Progress;
use box_discrepancy::{
    BoxKind, L2Discrepancy, L2Kind, StarDiscrepancy, l2_discrepancy, l2_family, l2_star,
    star_discrepancy_with_progress,
};
use edisc::certjson::rational_string;
use geom_predicates::Point;
use serde::Serialize;

/// One measure of `edisc star --measure`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Measure {
    /// The L2-star discrepancy T (Warnock), SciPy's `L2-star`.
    L2Star,
    /// The exact L-infinity star discrepancy D*, with the worst box.
    LinfStar,
    /// The centered L2 discrepancy, SciPy's `CD` (which returns its square).
    Centered,
    /// The wrap-around L2 discrepancy, SciPy's `WD` (which returns its square).
    Wraparound,
    /// The mixture L2 discrepancy, SciPy's `MD` (which returns its square).
    Mixture,
    /// Every measure above.
    All,
}

/// Below this many points no progress bar is drawn.
const PROGRESS_MIN: usize = 100_000;

/// The worst anchored box in JSON.
#[derive(Serialize)]
struct BoxJson {
    x: f64,
    y: f64,
    kind: &'static str,
    count: usize,
    area: String,
}

/// The output of `edisc star --json`: only the measures asked for.
#[derive(Serialize, Default)]
struct StarJson {
    n: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    l2: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    l2_squared: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    linf: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    linf_f64: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    worst_box: Option<BoxJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    centered: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    centered_squared: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    wraparound: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    wraparound_squared: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    mixture: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    mixture_squared: Option<String>,
}

fn kind_name(k: BoxKind) -> &'static str {
    match k {
        BoxKind::Open => "open",
        BoxKind::Closed => "closed",
    }
}

/// The L-infinity star discrepancy with a progress bar on long runs.
fn linf(points: &[Point], progress: bool) -> Result<StarDiscrepancy, Failure> {
    let total = 2 * points.len() as u64;
    let bar = Progress::bar(
        "star sweep",
        "steps",
        total,
        progress && points.len() >= PROGRESS_MIN,
    );
    let r = star_discrepancy_with_progress(points, |k| bar.set(k as u64))
        .map_err(|e| Failure::BadInput(e.to_string()));
    bar.finish();
    r
}

/// The asked-for L2-family measures, sharing their sums when more than one is asked.
fn family(points: &[Point], kinds: &[L2Kind]) -> Result<Vec<L2Discrepancy>, Failure> {
    let bad = |e: box_discrepancy::BoxError| Failure::BadInput(e.to_string());
    if kinds.len() > 1 {
        let all = l2_family(points).map_err(bad)?;
        Ok(all
            .into_iter()
            .filter(|d| kinds.contains(&d.kind))
            .collect())
    } else {
        kinds
            .iter()
            .map(|&k| l2_discrepancy(points, k).map_err(bad))
            .collect()
    }
}

/// The requested discrepancies of the points (`measures` empty: all), as text or JSON.
pub fn star(
    points: &[Point],
    measures: &[Measure],
    json: bool,
    progress: bool,
) -> Result<String, Failure> {
    let all = measures.is_empty() || measures.contains(&Measure::All);
    let want = |m: Measure| all || measures.contains(&m);
    let mut out = StarJson {
        n: points.len(),
        ..StarJson::default()
    };
    let mut text = format!(
        "discrepancies of {} points (boxes [0,x] x [0,y] anchored at the origin; squares exact)\n",
        points.len()
    );
    if want(Measure::L2Star) {
        let t = l2_star(points).map_err(|e| Failure::BadInput(e.to_string()))?;
        let sq = rational_string(&t.squared);
        text += &format!("  L2-star     T   = {:.12e}   (T^2 exact: {sq})\n", t.value);
        out.l2 = Some(t.value);
        out.l2_squared = Some(sq);
    }
    if want(Measure::LinfStar) {
        let d = linf(points, progress)?;
        let w = &d.worst;
        let kind = kind_name(w.kind);
        text += &format!(
            "  L-inf star  D*  = {}\n              ~ {:.12e}\n  \
             worst box: {kind} with corner ({:?}, {:?}), {} of {} points, area {}\n",
            rational_string(&d.value),
            d.value_f64,
            w.x,
            w.y,
            w.count,
            points.len(),
            rational_string(&w.area),
        );
        out.linf = Some(rational_string(&d.value));
        out.linf_f64 = Some(d.value_f64);
        out.worst_box = Some(BoxJson {
            x: w.x,
            y: w.y,
            kind,
            count: w.count,
            area: rational_string(&w.area),
        });
    }
    let kinds: Vec<L2Kind> = [
        (Measure::Centered, L2Kind::Centered),
        (Measure::Wraparound, L2Kind::WrapAround),
        (Measure::Mixture, L2Kind::Mixture),
    ]
    .into_iter()
    .filter(|&(m, _)| want(m))
    .map(|(_, k)| k)
    .collect();
    for d in family(points, &kinds)? {
        let sq = rational_string(&d.squared);
        let (label, value, square) = match d.kind {
            L2Kind::Centered => (
                "centered   CD",
                &mut out.centered,
                &mut out.centered_squared,
            ),
            L2Kind::WrapAround => (
                "wrap-around WD",
                &mut out.wraparound,
                &mut out.wraparound_squared,
            ),
            L2Kind::Mixture => ("mixture    MD", &mut out.mixture, &mut out.mixture_squared),
        };
        text += &format!(
            "  {label}  = {:.12e}   (square ~ {:.12e}, exact: {sq})\n",
            d.value, d.squared_f64
        );
        *value = Some(d.value);
        *square = Some(sq);
    }
    if json {
        return Ok(edisc::certjson::to_text(&out));
    }
    Ok(text)
}
