//! `edisc star`: the paper's section 3 and SciPy's L2 family, discrepancies over boxes
//! anchored at the origin (L2-star, exact L-infinity star) and the centered, wrap-around and
//! mixture L2 discrepancies, every square exact.

use super::Failure;
use edisc::certjson::rational_string;
use edisc::star::{Measure, box_kind_name};
use geom_predicates::Point;

/// A measure as `edisc star --measure` takes it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeasureArg(pub Option<Measure>);

impl clap::ValueEnum for MeasureArg {
    fn value_variants<'a>() -> &'a [Self] {
        const ALL: [MeasureArg; 6] = [
            MeasureArg(Some(Measure::L2Star)),
            MeasureArg(Some(Measure::LinfStar)),
            MeasureArg(Some(Measure::Centered)),
            MeasureArg(Some(Measure::Wraparound)),
            MeasureArg(Some(Measure::Mixture)),
            MeasureArg(None),
        ];
        &ALL
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(match self.0 {
            Some(m) => clap::builder::PossibleValue::new(m.name()).help(m.summary()),
            None => clap::builder::PossibleValue::new("all").help("Every measure above."),
        })
    }
}

/// The requested discrepancies of the points (`measures` empty: all), as text or JSON.
pub fn star(
    points: &[Point],
    measures: &[MeasureArg],
    json: bool,
    progress: bool,
) -> Result<String, Failure> {
    let names: Vec<&str> = measures
        .iter()
        .map(|m| m.0.map_or("all", Measure::name))
        .collect();
    let measures = edisc::star::measures(&names)?;
    let long = measures.contains(&Measure::LinfStar) && points.len() >= edisc::star::PROGRESS_MIN;
    let bar = crate::progress::Progress::bar(
        "star sweep",
        "steps",
        2 * points.len() as u64,
        progress && long,
    );
    let hooks = edisc::Hooks {
        progress: Some(std::sync::Arc::new(move |e| {
            if let edisc::Progress::Work { done, total, .. } = e {
                bar.set_length(total);
                bar.set(done);
            }
        })),
        ..edisc::Hooks::default()
    };
    let r = edisc::star::star(points, &measures, &hooks);
    drop(hooks); // and the bar with it, cleared
    let r = r?;
    if json {
        return Ok(edisc::certjson::to_text(&r.to_json()));
    }
    let mut text = format!(
        "discrepancies of {} (boxes [0,x] x [0,y] anchored at the origin; squares exact)\n",
        edisc::plural(points.len(), "point")
    );
    if let Some(t) = &r.l2_star {
        let sq = rational_string(&t.squared);
        text += &format!("  L2-star     T   = {:.12e}   (T^2 exact: {sq})\n", t.value);
    }
    if let Some(d) = &r.linf_star {
        let w = &d.worst;
        text += &format!(
            "  L-inf star  D*  = {}\n              ~ {:.12e}\n  \
             worst box: {} with corner ({:?}, {:?}), {} of {} points, area {}\n",
            rational_string(&d.value),
            d.value_f64,
            box_kind_name(w.kind),
            w.x,
            w.y,
            w.count,
            points.len(),
            rational_string(&w.area),
        );
    }
    for (m, label) in [
        (Measure::Centered, "centered   CD"),
        (Measure::Wraparound, "wrap-around WD"),
        (Measure::Mixture, "mixture    MD"),
    ] {
        if let Some(d) = r.l2(m) {
            text += &format!(
                "  {label}  = {:.12e}   (square ~ {:.12e}, exact: {})\n",
                d.value,
                d.squared_f64,
                rational_string(&d.squared)
            );
        }
    }
    Ok(text)
}
