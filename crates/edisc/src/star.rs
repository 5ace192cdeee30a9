//! The star discrepancies of a point set: the paper's section 3 (L2-star, the exact
//! L-infinity star over open and closed anchored boxes) and SciPy's centered, wrap-around and
//! mixture L2 discrepancies ([`box_discrepancy`]), every square exact.

use crate::certjson::rational_string;
use crate::error::{Error, Opt, OptionError, text};
use crate::hooks::{Hooks, Phase};
use box_discrepancy::{
    BoxKind, L2Discrepancy, L2Kind, L2Star, StarDiscrepancy, l2_discrepancy, l2_family, l2_star,
    star_discrepancy_with_progress,
};
use geom_predicates::Point;
use serde::Serialize;

/// One measure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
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
}

impl Measure {
    /// Every measure, in output order.
    pub const ALL: [Measure; 5] = [
        Measure::L2Star,
        Measure::LinfStar,
        Measure::Centered,
        Measure::Wraparound,
        Measure::Mixture,
    ];

    /// The measure's name, as both front ends spell it.
    pub fn name(self) -> &'static str {
        match self {
            Measure::L2Star => "l2-star",
            Measure::LinfStar => "linf-star",
            Measure::Centered => "centered",
            Measure::Wraparound => "wraparound",
            Measure::Mixture => "mixture",
        }
    }

    /// One line on what it is, for `--help`.
    pub fn summary(self) -> &'static str {
        match self {
            Measure::L2Star => "The L2-star discrepancy T (Warnock), SciPy's `L2-star`.",
            Measure::LinfStar => "The exact L-infinity star discrepancy D*, with the worst box.",
            Measure::Centered => {
                "The centered L2 discrepancy, SciPy's `CD` (which returns its square)."
            }
            Measure::Wraparound => {
                "The wrap-around L2 discrepancy, SciPy's `WD` (which returns its square)."
            }
            Measure::Mixture => {
                "The mixture L2 discrepancy, SciPy's `MD` (which returns its square)."
            }
        }
    }

    fn l2_kind(self) -> Option<L2Kind> {
        match self {
            Measure::Centered => Some(L2Kind::Centered),
            Measure::Wraparound => Some(L2Kind::WrapAround),
            Measure::Mixture => Some(L2Kind::Mixture),
            _ => None,
        }
    }
}

/// The measures asked for, by name: `all` (or nothing) is every measure; each measure once,
/// in the order asked.
///
/// ```
/// use edisc::star::{Measure, measures};
/// assert_eq!(measures(&["linf-star", "all"]).unwrap()[0], Measure::LinfStar);
/// assert_eq!(measures::<&str>(&[]).unwrap().len(), 5);
/// assert!(measures(&["l3"]).unwrap_err().to_string().contains("is not known"));
/// ```
///
/// # Errors
/// An [`OptionError`] naming an unknown measure.
pub fn measures<S: AsRef<str>>(names: &[S]) -> Result<Vec<Measure>, OptionError> {
    let mut out = Vec::new();
    let all = || Measure::ALL.to_vec();
    for name in names {
        let name = name.as_ref();
        let add = if name == "all" {
            all()
        } else {
            vec![
                Measure::ALL
                    .into_iter()
                    .find(|m| m.name() == name)
                    .ok_or_else(|| {
                        let names: Vec<&str> = Measure::ALL.iter().map(|m| m.name()).collect();
                        OptionError::about(Opt::Measure)
                            .given(Opt::Measure, text(name))
                            .text(format!(
                                " is not known; measures: {}, or all",
                                names.join(", ")
                            ))
                    })?,
            ]
        };
        for m in add {
            if !out.contains(&m) {
                out.push(m);
            }
        }
    }
    Ok(if out.is_empty() { all() } else { out })
}

/// Below this many points the L-infinity sweep reports no progress.
pub const PROGRESS_MIN: usize = 100_000;

/// The measures computed, each present when asked for.
#[derive(Clone, Debug, Default)]
pub struct StarReport {
    /// The points (with multiplicity).
    pub n: usize,
    /// The measures in the order asked.
    pub order: Vec<Measure>,
    /// The L2-star discrepancy.
    pub l2_star: Option<L2Star>,
    /// The exact L-infinity star discrepancy.
    pub linf_star: Option<StarDiscrepancy>,
    /// The L2-family measures asked for.
    pub family: Vec<L2Discrepancy>,
}

impl StarReport {
    /// The L2-family measure `m`, when computed.
    pub fn l2(&self, m: Measure) -> Option<&L2Discrepancy> {
        let kind = m.l2_kind()?;
        self.family.iter().find(|d| d.kind == kind)
    }

    /// The `edisc star --json` object (only the measures asked for).
    pub fn to_json(&self) -> StarJson {
        let mut out = StarJson {
            n: self.n,
            ..StarJson::default()
        };
        if let Some(t) = &self.l2_star {
            out.l2 = Some(t.value);
            out.l2_squared = Some(rational_string(&t.squared));
        }
        if let Some(d) = &self.linf_star {
            let w = &d.worst;
            out.linf = Some(rational_string(&d.value));
            out.linf_f64 = Some(d.value_f64);
            out.worst_box = Some(BoxJson {
                x: w.x,
                y: w.y,
                kind: box_kind_name(w.kind),
                count: w.count,
                area: rational_string(&w.area),
            });
        }
        for d in &self.family {
            let (value, square) = match d.kind {
                L2Kind::Centered => (&mut out.centered, &mut out.centered_squared),
                L2Kind::WrapAround => (&mut out.wraparound, &mut out.wraparound_squared),
                L2Kind::Mixture => (&mut out.mixture, &mut out.mixture_squared),
            };
            *value = Some(d.value);
            *square = Some(rational_string(&d.squared));
        }
        out
    }
}

/// `open` or `closed`.
pub fn box_kind_name(k: BoxKind) -> &'static str {
    match k {
        BoxKind::Open => "open",
        BoxKind::Closed => "closed",
    }
}

/// The worst anchored box in JSON.
#[derive(Clone, Debug, Serialize)]
pub struct BoxJson {
    /// Its corner's x.
    pub x: f64,
    /// Its corner's y.
    pub y: f64,
    /// `open` or `closed`.
    pub kind: &'static str,
    /// The points in it.
    pub count: usize,
    /// Its exact area, `p/q`.
    pub area: String,
}

/// The output of `edisc star --json`: only the measures asked for.
#[derive(Clone, Debug, Serialize, Default)]
#[allow(missing_docs)] // Each field is the measure of its name, or its exact square.
pub struct StarJson {
    pub n: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub l2: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub l2_squared: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub linf: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub linf_f64: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub worst_box: Option<BoxJson>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub centered: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub centered_squared: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wraparound: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wraparound_squared: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mixture: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mixture_squared: Option<String>,
}

/// Computes the `measures` of `points` (the L2 family shares its sums when more than one is
/// asked); the L-infinity sweep reports [`Phase::StarSteps`] from [`PROGRESS_MIN`] points on.
///
/// # Errors
/// [`Error::Input`] for an empty point set.
pub fn star(points: &[Point], measures: &[Measure], hooks: &Hooks) -> Result<StarReport, Error> {
    let bad = |e: box_discrepancy::BoxError| Error::Input(e.to_string());
    let mut report = StarReport {
        n: points.len(),
        order: measures.to_vec(),
        ..StarReport::default()
    };
    if measures.contains(&Measure::L2Star) {
        report.l2_star = Some(l2_star(points).map_err(bad)?);
    }
    if measures.contains(&Measure::LinfStar) {
        let total = 2 * points.len() as u64;
        let show = points.len() >= PROGRESS_MIN;
        report.linf_star = Some(
            star_discrepancy_with_progress(points, |k| {
                if show {
                    hooks.work(Phase::StarSteps, k as u64, total);
                }
            })
            .map_err(bad)?,
        );
    }
    let kinds: Vec<L2Kind> = Measure::ALL
        .into_iter()
        .filter(|m| measures.contains(m))
        .filter_map(Measure::l2_kind)
        .collect();
    report.family = if kinds.len() > 1 {
        l2_family(points)
            .map_err(bad)?
            .into_iter()
            .filter(|d| kinds.contains(&d.kind))
            .collect()
    } else {
        kinds
            .iter()
            .map(|&k| l2_discrepancy(points, k).map_err(bad))
            .collect::<Result<_, _>>()?
    };
    Ok(report)
}
