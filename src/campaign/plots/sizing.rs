//! `sizing.svg`: per sea state, the rail the current design needs for the
//! target share of the carriages that stop an aircraft (a landing's: the
//! *captured* landings', with the farthest stop of the empty carriages of
//! the landings not captured beside it; a take-off's: the attempted ones'),
//! the synchronisation window for the target share of the *attempted*
//! landings, and the share of the sea state's samples not attempted (over
//! the wind limit or refused by the aircraft model), which no rail or window
//! changes. Values from [`crate::campaign::results::Sizing`]. The points of
//! the sea states sharing an Hs are spread over the Hs axis in Tp order
//! ([`spread`]), one mark per sea state.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{e, Res};
use crate::campaign::results::{not_attempted_time_share, ConditionSummary, SizingStatus, Summary};
use crate::plot::PALETTE;

/// Colour of the "not reached" markers (an open triangle at the top of the
/// panel, or at the simulated window's end).
const NOT_REACHED: RGBColor = RGBColor(190, 0, 50);

/// Marker and colour of each operation's points.
fn op_colour(op: &str) -> RGBColor {
    if op == "takeoff" {
        PALETTE[3]
    } else {
        PALETTE[0]
    }
}

/// The operations present, landing first.
fn operations(s: &Summary) -> Vec<&'static str> {
    ["landing", "takeoff"]
        .into_iter()
        .filter(|op| s.conditions.iter().any(|c| c.operation == *op))
        .collect()
}

/// The figure: three panels over Hs (one point per sea state).
pub fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &Summary) -> Res
where
    DB::ErrorType: 'static,
{
    let target = s.target_success();
    let root = root
        .titled(
            &format!(
                "Rail and synchronisation window needed, per sea state — {}",
                s.scenario
            ),
            ("sans-serif", 18),
        )
        .map_err(e)?;
    let (w, _) = root.dim_in_pixel();
    let (left, rest) = root.split_horizontally(w * 2 / 5);
    let (middle, right) = rest.split_horizontally(w * 3 / 10);
    let hmax = s.conditions.iter().map(|c| c.hs_m).fold(0.0, f64::max) * 1.1 + 0.1;
    rail(&left, s, target, hmax)?;
    window(&middle, s, target, hmax)?;
    not_attempted(&right, s, hmax)
}

/// Whose carriages the rail is sized on: a landing's captured ones, a
/// take-off's attempted ones.
fn rail_noun(ops: &[&str]) -> &'static str {
    if ops.len() > 1 {
        "captured landings / attempted take-offs"
    } else if ops == ["takeoff"] {
        "attempted take-offs"
    } else {
        "captured landings"
    }
}

/// The offset of a sea state's point from its Hs [m]: the sea states of
/// `op` sharing that Hs, spread by Tp (shortest left) over ±0.2 m around it
/// (a bin is 0.5 m wide in the default grid), so every sea state has a mark
/// of its own.
fn spread(s: &Summary, c: &ConditionSummary) -> f64 {
    let same: Vec<f64> = s
        .conditions
        .iter()
        .filter(|o| o.operation == c.operation && o.hs_m == c.hs_m)
        .map(|o| o.tp_s)
        .collect();
    let rank = same.iter().filter(|&&t| t < c.tp_s).count() as f64;
    let n = same.len() as f64;
    if n < 2.0 {
        0.0
    } else {
        0.4 * (rank / (n - 1.0) - 0.5)
    }
}

/// The reference rail lengths drawn as lines [m]: the paper's L_l (L_t) and
/// this model's calm fixed-ground stop (the evaluator's, like for like with
/// the rail needed; a take-off: this model's fixed-ground L_t).
fn references(s: &Summary) -> Vec<(f64, String, RGBColor)> {
    let ops = operations(s);
    let mut refs = Vec::new();
    if ops.contains(&"landing") {
        refs.push((
            s.paper_rail_landing_m,
            format!("paper L_l = {:.1} m", s.paper_rail_landing_m),
            PALETTE[1],
        ));
        if let Some(x) = s.fixed_ground_stop_m {
            refs.push((
                x,
                format!("this model, calm fixed-ground landing stops at {x:.2} m"),
                PALETTE[2],
            ));
        }
    }
    if ops.contains(&"takeoff") {
        refs.push((
            s.paper_rail_takeoff_m,
            format!("paper L_t = {:.1} m", s.paper_rail_takeoff_m),
            PALETTE[4],
        ));
        refs.push((
            s.model_fixed_ground_takeoff_m,
            format!(
                "this model, fixed-ground L_t = {:.2} m",
                s.model_fixed_ground_takeoff_m
            ),
            PALETTE[5],
        ));
    }
    refs
}

/// The points (Hs [m] spread by Tp, [`spread`]; `pick`'s value) of the
/// conditions of `op` that `pick` maps to a value.
fn points<'a>(
    s: &'a Summary,
    op: &'a str,
    pick: impl Fn(&ConditionSummary) -> Option<f64> + 'a,
) -> impl Iterator<Item = (f64, f64)> + 'a {
    s.conditions
        .iter()
        .filter(move |c| c.operation == op)
        .filter_map(move |c| pick(c).map(|y| (c.hs_m + spread(s, c), y)))
}

fn rail<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &Summary,
    target: f64,
    hmax: f64,
) -> Res
where
    DB::ErrorType: 'static,
{
    let refs = references(s);
    let values: Vec<f64> = s
        .conditions
        .iter()
        .flat_map(|c| [c.sizing.rail_needed_m, c.sizing.uncaptured_stop_max_m])
        .flatten()
        .chain(refs.iter().map(|r| r.0))
        .collect();
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(0.0, f64::max);
    let (lo, hi) = if lo.is_finite() && hi > lo {
        let span = hi - lo;
        ((lo - 0.3 * span).max(0.0), hi + 0.45 * span)
    } else {
        (0.0, hi.max(1.0) * 1.2)
    };
    let mut ch = ChartBuilder::on(area)
        .caption(
            format!(
                "rail on which {:.1} % of the carriages of the {} stop",
                100.0 * target,
                rail_noun(&operations(s))
            ),
            ("sans-serif", 14),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..hmax, lo..hi)
        .map_err(e)?;
    ch.configure_mesh()
        .x_desc("significant wave height Hs [m] (same Hs: spread by Tp, shortest left)")
        .y_desc("rail length needed [m]")
        .draw()
        .map_err(e)?;
    for (v, name, col) in refs {
        ch.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, v), (hmax, v)],
            col.stroke_width(2),
        )))
        .map_err(e)?
        .label(name)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2)));
    }
    let top = hi - 0.04 * (hi - lo);
    for op in operations(s) {
        let col = op_colour(op);
        ch.draw_series(
            points(s, op, |c| c.sizing.rail_needed_m).map(|p| Circle::new(p, 4, col.filled())),
        )
        .map_err(e)?
        .label(format!("{op}: needed (one point per sea state)"))
        .legend(move |(x, y)| Circle::new((x + 10, y), 4, col.filled()));
        let empty: Vec<(f64, f64)> = points(s, op, |c| c.sizing.uncaptured_stop_max_m).collect();
        if !empty.is_empty() {
            ch.draw_series(
                empty
                    .into_iter()
                    .map(|p| Circle::new(p, 4, col.stroke_width(1))),
            )
            .map_err(e)?
            .label(format!(
                "{op}: farthest stop of an empty carriage (not captured; not in the rail)"
            ))
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, col.stroke_width(1)));
        }
        let marks = |status: SizingStatus| -> Vec<(f64, f64)> {
            points(s, op, |c| (c.sizing.rail_status() == status).then_some(top)).collect()
        };
        let unreached = marks(SizingStatus::NotReached);
        if !unreached.is_empty() {
            let n = unreached.len();
            ch.draw_series(
                unreached
                    .into_iter()
                    .map(|p| TriangleMarker::new(p, 7, NOT_REACHED.stroke_width(2))),
            )
            .map_err(e)?
            .label(format!(
                "{op}: not reached (over {:.1} % without a stop): {n} sea state(s)",
                100.0 * (1.0 - target)
            ))
            .legend(|(x, y)| TriangleMarker::new((x + 10, y), 7, NOT_REACHED.stroke_width(2)));
        }
        let none = marks(SizingStatus::NoneCaptured);
        if !none.is_empty() {
            let n = none.len();
            ch.draw_series(
                none.into_iter()
                    .map(|p| Cross::new(p, 6, NOT_REACHED.stroke_width(2))),
            )
            .map_err(e)?
            .label(format!("{op}: no rail, none captured: {n} sea state(s)"))
            .legend(|(x, y)| Cross::new((x + 10, y), 6, NOT_REACHED.stroke_width(2)));
        }
    }
    legend(&mut ch)
}

fn window<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &Summary,
    target: f64,
    hmax: f64,
) -> Res
where
    DB::ErrorType: 'static,
{
    let t = s.t_sync_s;
    let wmax = s
        .conditions
        .iter()
        .filter_map(|c| c.sizing.window_needed_s)
        .fold(t, f64::max)
        * 1.5;
    let mut ch = ChartBuilder::on(area)
        .caption(
            format!(
                "window capturing {:.1} % of the attempted landings",
                100.0 * target
            ),
            ("sans-serif", 14),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..hmax, 0.0..wmax)
        .map_err(e)?;
    ch.configure_mesh()
        .x_desc("significant wave height Hs [m] (same Hs: spread by Tp, shortest left)")
        .y_desc("synchronisation window needed, from its opening [s]")
        .draw()
        .map_err(e)?;
    ch.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, t), (hmax, t)],
        PALETTE[1].stroke_width(2),
    )))
    .map_err(e)?
    .label(format!("simulated window t_sync = {t} s (paper 0.2 s)"))
    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], PALETTE[1].stroke_width(2)));
    let col = op_colour("landing");
    ch.draw_series(
        points(s, "landing", |c| c.sizing.window_needed_s).map(|p| Circle::new(p, 4, col.filled())),
    )
    .map_err(e)?
    .label("needed (one point per sea state)")
    .legend(move |(x, y)| Circle::new((x + 10, y), 4, col.filled()));
    let unreached: Vec<(f64, f64)> = points(s, "landing", |c| {
        (c.sizing.window_status() == SizingStatus::NotReached).then_some(t)
    })
    .collect();
    if !unreached.is_empty() {
        let n = unreached.len();
        ch.draw_series(
            unreached
                .into_iter()
                .map(|p| TriangleMarker::new(p, 7, NOT_REACHED.stroke_width(2))),
        )
        .map_err(e)?
        .label(format!(
            "not reached within t_sync: {n} sea state(s), one mark each"
        ))
        .legend(|(x, y)| TriangleMarker::new((x + 10, y), 7, NOT_REACHED.stroke_width(2)));
    }
    legend(&mut ch)
}

fn not_attempted<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, s: &Summary, hmax: f64) -> Res
where
    DB::ErrorType: 'static,
{
    let most = s
        .conditions
        .iter()
        .map(|c| 100.0 * c.sizing.not_attempted_fraction)
        .fold(0.0, f64::max);
    let ymax = (most * 1.5).clamp(1.0, 110.0);
    let mut ch = ChartBuilder::on(area)
        .caption(
            "samples not attempted (wind limit, refused)",
            ("sans-serif", 14),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..hmax, 0.0..ymax)
        .map_err(e)?;
    ch.configure_mesh()
        .x_desc("significant wave height Hs [m] (same Hs: spread by Tp, shortest left)")
        .y_desc("share of the sea state's samples [%]")
        .draw()
        .map_err(e)?;
    for op in operations(s) {
        let col = op_colour(op);
        ch.draw_series(
            points(s, op, |c| Some(100.0 * c.sizing.not_attempted_fraction))
                .map(|p| Cross::new(p, 4, col.stroke_width(2))),
        )
        .map_err(e)?
        .label(format!("{op}: one point per sea state"))
        .legend(move |(x, y)| Cross::new((x + 10, y), 4, col.stroke_width(2)));
        if let Some(share) = not_attempted_time_share(s, op) {
            let v = 100.0 * share;
            ch.draw_series(std::iter::once(PathElement::new(
                vec![(0.0, v), (hmax, v)],
                col.stroke_width(1),
            )))
            .map_err(e)?
            .label(format!(
                "{op}: occurrence-weighted {v:.2} % of the simulated time"
            ))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(1)));
        }
    }
    legend(&mut ch)
}

/// A panel's legend: upper left, on a translucent white box with a border.
fn legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    ch: &mut ChartContext<'a, DB, CT>,
) -> Res
where
    DB::ErrorType: 'static,
{
    ch.configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(e)
}
