//! Campaign figures (SVG): success probability over Hs × Tp with occurrence
//! contours, failure modes by sea state, margin distributions, and sizing.

use std::path::Path;

use plotters::prelude::*;

use super::results::{MarginHistograms, Summary};
use super::store::write_atomic;
use crate::plot::PALETTE;

mod sizing;

type Res = Result<(), crate::cli::verdict::CliError>;

fn e<E: std::fmt::Debug>(x: E) -> crate::cli::verdict::CliError {
    crate::cli::verdict::CliError::io(format!("plot: {x:?}"))
}

/// Red (0) → yellow (0.5) → green (1).
fn ramp(p: f64) -> RGBColor {
    let p = p.clamp(0.0, 1.0);
    if p < 0.5 {
        RGBColor(215, (48.0 + 2.0 * p * 207.0) as u8, 39)
    } else {
        RGBColor(
            (215.0 - (p - 0.5) * 2.0 * 189.0) as u8,
            (255.0 - (p - 0.5) * 2.0 * 103.0) as u8,
            39,
        )
    }
}

/// Draw figure `name` of the campaign into `path`.
pub fn draw(name: &str, path: &Path, s: &Summary, hist: &MarginHistograms) -> Res {
    let mut buf = String::new();
    {
        let (w, h) = (figure_width(name, s), 760u32);
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        match name {
            "success_map.svg" => success_map(&root, s)?,
            "failure_modes.svg" => failure_modes(&root, s)?,
            "margins.svg" => margins(&root, s, hist)?,
            "sizing.svg" => sizing::draw(&root, s)?,
            _ => return Err(format!("plot: unknown figure {name}").into()),
        }
        root.present().map_err(e)?;
    }
    write_atomic(path, buf.as_bytes())
}

fn ops(s: &Summary) -> Vec<String> {
    let mut v: Vec<String> = s.conditions.iter().map(|c| c.operation.clone()).collect();
    v.dedup();
    v
}

/// Cell rectangle of a condition: its bins, or a box around the point sized
/// by the grid spacing.
fn cell_box(s: &Summary, c: &super::results::ConditionSummary) -> ((f64, f64), (f64, f64)) {
    if let (Some(h), Some(t)) = (c.hs_bin_m, c.tp_bin_s) {
        return (t, h);
    }
    let spacing = |f: &dyn Fn(&super::results::ConditionSummary) -> f64| {
        let mut v: Vec<f64> = s.conditions.iter().map(f).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v.windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min)
    };
    let dt = spacing(&|c| c.tp_s).min(2.0);
    let dh = spacing(&|c| c.hs_m).min(1.0);
    let (dt, dh) = (
        if dt.is_finite() { dt } else { 1.0 },
        if dh.is_finite() { dh } else { 0.5 },
    );
    (
        (c.tp_s - 0.45 * dt, c.tp_s + 0.45 * dt),
        (c.hs_m - 0.45 * dh, c.hs_m + 0.45 * dh),
    )
}

fn success_map<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    s: &Summary,
) -> Res
where
    DB::ErrorType: 'static,
{
    let root = root
        .titled(
            &format!("Success probability over Hs × Tp — {}", s.scenario),
            ("sans-serif", 20),
        )
        .map_err(e)?;
    let (main, bar) = root.split_horizontally(980);
    let ops = ops(s);
    let areas = main.split_evenly((1, ops.len().max(1)));
    let (mut t0, mut t1, mut h0, mut h1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for c in &s.conditions {
        let ((a, b), (lo, hi)) = cell_box(s, c);
        t0 = t0.min(a);
        t1 = t1.max(b);
        h0 = h0.min(lo);
        h1 = h1.max(hi);
    }
    for (area, op) in areas.iter().zip(&ops) {
        let mut ch = ChartBuilder::on(area)
            .caption(
                format!("{op}: colour = P(success); black lines = occurrence density contours"),
                ("sans-serif", 14),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(t0..t1, h0..h1)
            .map_err(e)?;
        ch.configure_mesh()
            .x_desc("peak period Tp [s]")
            .y_desc("significant wave height Hs [m]")
            .disable_mesh()
            .draw()
            .map_err(e)?;
        let cs: Vec<_> = s.conditions.iter().filter(|c| &c.operation == op).collect();
        ch.draw_series(cs.iter().map(|c| {
            let ((a, b), (lo, hi)) = cell_box(s, c);
            Rectangle::new([(a, lo), (b, hi)], ramp(c.success.p).filled())
        }))
        .map_err(e)?;
        ch.draw_series(cs.iter().map(|c| {
            Text::new(
                format!("{:.3}", c.success.p),
                (c.tp_s, c.hs_m),
                ("sans-serif", 11).into_font().color(&BLACK).pos(
                    plotters::style::text_anchor::Pos::new(
                        plotters::style::text_anchor::HPos::Center,
                        plotters::style::text_anchor::VPos::Center,
                    ),
                ),
            )
        }))
        .map_err(e)?;
        // occurrence-density contours (marching squares over the cell centres)
        let mut ts: Vec<f64> = cs
            .iter()
            .filter(|c| c.tp_bin_s.is_some())
            .map(|c| c.tp_s)
            .collect();
        let mut hs: Vec<f64> = cs
            .iter()
            .filter(|c| c.hs_bin_m.is_some())
            .map(|c| c.hs_m)
            .collect();
        ts.sort_by(f64::total_cmp);
        ts.dedup();
        hs.sort_by(f64::total_cmp);
        hs.dedup();
        if ts.len() >= 2 && hs.len() >= 2 {
            let dens = |it: usize, ih: usize| -> f64 {
                cs.iter()
                    .find(|c| c.tp_s == ts[it] && c.hs_m == hs[ih])
                    .and_then(|c| {
                        let (tb, hb) = (c.tp_bin_s?, c.hs_bin_m?);
                        Some(c.probability? / ((tb.1 - tb.0) * (hb.1 - hb.0)))
                    })
                    .unwrap_or(0.0)
            };
            let max = (0..ts.len())
                .flat_map(|i| (0..hs.len()).map(move |j| (i, j)))
                .map(|(i, j)| dens(i, j))
                .fold(0.0, f64::max);
            for (li, frac) in [0.5, 0.1, 0.01].iter().enumerate() {
                let lvl = frac * max;
                let mut segs = Vec::new();
                for i in 0..ts.len() - 1 {
                    for j in 0..hs.len() - 1 {
                        let v = [
                            dens(i, j),
                            dens(i + 1, j),
                            dens(i + 1, j + 1),
                            dens(i, j + 1),
                        ];
                        let p = [
                            (ts[i], hs[j]),
                            (ts[i + 1], hs[j]),
                            (ts[i + 1], hs[j + 1]),
                            (ts[i], hs[j + 1]),
                        ];
                        let mut pts = Vec::new();
                        for k in 0..4 {
                            let (a, b) = (v[k], v[(k + 1) % 4]);
                            if (a >= lvl) != (b >= lvl) {
                                let f = (lvl - a) / (b - a);
                                let (pa, pb) = (p[k], p[(k + 1) % 4]);
                                pts.push((pa.0 + f * (pb.0 - pa.0), pa.1 + f * (pb.1 - pa.1)));
                            }
                        }
                        for pair in pts.chunks(2) {
                            if pair.len() == 2 {
                                segs.push(vec![pair[0], pair[1]]);
                            }
                        }
                    }
                }
                let style = BLACK.stroke_width(3 - li as u32);
                let mut first = true;
                for sg in segs {
                    let a = ch
                        .draw_series(std::iter::once(PathElement::new(sg, style)))
                        .map_err(e)?;
                    if first {
                        a.label(format!("occurrence density {:.0} % of max", frac * 100.0))
                            .legend(move |(x, y)| {
                                PathElement::new(
                                    vec![(x, y), (x + 20, y)],
                                    BLACK.stroke_width(3 - li as u32),
                                )
                            });
                        first = false;
                    }
                }
            }
            ch.configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()
                .map_err(e)?;
        }
    }
    // colour bar
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(60)
        .margin_bottom(60)
        .y_label_area_size(45)
        .caption("P(success)", ("sans-serif", 13))
        .build_cartesian_2d(0.0..1.0, 0.0..1.0)
        .map_err(e)?;
    cb.configure_mesh()
        .disable_x_axis()
        .disable_mesh()
        .y_labels(6)
        .draw()
        .map_err(e)?;
    cb.draw_series((0..100).map(|i| {
        let p = i as f64 / 100.0;
        Rectangle::new([(0.0, p), (1.0, p + 0.01)], ramp(p + 0.005).filled())
    }))
    .map_err(e)?;
    Ok(())
}

/// 20 categorical colours for the failure modes: Kelly's (1965) "twenty-two
/// colours of maximum contrast" without white and black (K. L. Kelly, Color
/// Engineering 3(6)), ordered so that the landing's frequent modes (the wind
/// limit `w20_m_s` grey, `sink_rate_m_s` red, `dz_m` blue, `dpitch_rad`
/// light blue) differ most, and no reddish colour beside the red at the
/// 4th (`dvx_m_s`, yellow green) and 14th (e.g. `approach_wind`, yellowish
/// brown) places. A 21st and later mode repeats a colour with a black
/// outline.
pub const CATEGORICAL: [RGBColor; 20] = [
    RGBColor(0x84, 0x84, 0x82), // grey
    RGBColor(0xF3, 0xC3, 0x00), // yellow
    RGBColor(0x87, 0x56, 0x92), // purple
    RGBColor(0x8D, 0xB6, 0x00), // yellow green
    RGBColor(0xBE, 0x00, 0x32), // red
    RGBColor(0x00, 0x67, 0xA5), // blue
    RGBColor(0x00, 0x88, 0x56), // green
    RGBColor(0xA1, 0xCA, 0xF1), // light blue
    RGBColor(0xE6, 0x8F, 0xAC), // purplish pink
    RGBColor(0x88, 0x2D, 0x17), // reddish brown
    RGBColor(0xF3, 0x84, 0x00), // orange
    RGBColor(0x60, 0x4E, 0x97), // violet
    RGBColor(0xC2, 0xB2, 0x80), // buff
    RGBColor(0x65, 0x45, 0x22), // yellowish brown
    RGBColor(0xF6, 0xA6, 0x00), // orange yellow
    RGBColor(0xB3, 0x44, 0x6C), // purplish red
    RGBColor(0xDC, 0xD3, 0x00), // greenish yellow
    RGBColor(0xF9, 0x93, 0x79), // yellowish pink
    RGBColor(0xE2, 0x58, 0x22), // reddish orange
    RGBColor(0x2B, 0x3D, 0x26), // olive green
];

/// Width of a figure [px]: failure_modes.svg grows with the sea states
/// (about 20 px per bar beside its legend), sizing.svg has three panels
/// (1500 px), the others are 1100 px.
pub fn figure_width(name: &str, s: &Summary) -> u32 {
    match name {
        "failure_modes.svg" => (340 + 20 * s.conditions.len() as u32).clamp(1100, 3000),
        "sizing.svg" => 1500,
        _ => 1100,
    }
}

/// The failure modes to draw, in a fixed order (the criteria, then any other
/// first-failed name, e.g. `approach_wind`, sorted), each with its colour
/// index in [`CATEGORICAL`] by that order and its total count; modes that
/// never failed first are left out.
pub fn failure_mode_list(s: &Summary) -> Vec<(String, usize, u64)> {
    let mut names: Vec<String> = s.criteria.clone();
    let mut extra: Vec<String> = s
        .conditions
        .iter()
        .flat_map(|c| c.first_failed.keys())
        .filter(|k| !s.criteria.contains(k))
        .cloned()
        .collect();
    extra.sort();
    extra.dedup();
    names.extend(extra);
    names
        .into_iter()
        .enumerate()
        .filter_map(|(i, k)| {
            let n: u64 = s
                .conditions
                .iter()
                .map(|c| c.first_failed.get(&k).copied().unwrap_or(0))
                .sum();
            (n > 0).then_some((k, i, n))
        })
        .collect()
}

/// A legend of coloured bars drawn on `area` (outside any chart) from its
/// top-left corner (`x`, `y`) [px], one entry per `row_px`: colour, black
/// outline (a colour repeated past [`CATEGORICAL`]'s 20), text.
fn bar_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    (x, y): (i32, i32),
    row_px: i32,
    items: &[(RGBColor, bool, String)],
) -> Res
where
    DB::ErrorType: 'static,
{
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let font = ("sans-serif", 13).into_font().color(&BLACK);
    for (i, (c, outline, text)) in items.iter().enumerate() {
        let yc = y + row_px * i as i32 + row_px / 2;
        let r = [(x + 2, yc - 6), (x + 18, yc + 6)];
        area.draw(&Rectangle::new(r, c.filled())).map_err(e)?;
        if *outline {
            area.draw(&Rectangle::new(r, BLACK.stroke_width(2)))
                .map_err(e)?;
        }
        area.draw(&Text::new(
            text.clone(),
            (x + 28, yc),
            font.clone().pos(Pos::new(HPos::Left, VPos::Center)),
        ))
        .map_err(e)?;
    }
    Ok(())
}

fn failure_modes<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    s: &Summary,
) -> Res
where
    DB::ErrorType: 'static,
{
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let n = s.conditions.len();
    let max = s
        .conditions
        .iter()
        .map(|c| c.n - c.successes)
        .max()
        .unwrap_or(0)
        .max(1) as f64;
    let root = root
        .titled(
            &format!(
                "Failure modes by sea state (first failed criterion) — {}",
                s.scenario
            ),
            ("sans-serif", 18),
        )
        .map_err(e)?;
    let (w, _) = root.dim_in_pixel();
    let (chart_area, legend_area) = root.split_horizontally(w.saturating_sub(290));
    let labels: Vec<String> = s
        .conditions
        .iter()
        .map(|c| {
            format!(
                "{}{:.2}/{:.1}",
                if c.operation == "takeoff" { "T " } else { "" },
                c.hs_m,
                c.tp_s
            )
        })
        .collect();
    // the rotated labels' length (about 5 px per character at 12 px)
    let label_px = 8 + 5 * labels.iter().map(|l| l.len()).max().unwrap_or(4) as u32;
    let mut ch = ChartBuilder::on(&chart_area)
        .margin(15)
        .x_label_area_size(label_px + 18)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), 0.0..max * 1.05)
        .map_err(e)?;
    ch.configure_mesh()
        .x_desc("sea state (Hs [m] / Tp [s]; T = take-off)")
        .y_desc("failed samples [count]")
        // counts: whole-number ticks only (a fractional tick left blank)
        .y_label_formatter(&|v: &f64| {
            if (v - v.round()).abs() < 1e-9 {
                format!("{}", v.round() as i64)
            } else {
                String::new()
            }
        })
        .x_labels(0)
        .disable_x_mesh()
        .draw()
        .map_err(e)?;
    // every sea state's label, vertical (reading upwards), hanging from the axis
    let font = ("sans-serif", 12)
        .into_font()
        .transform(FontTransform::Rotate270)
        .color(&BLACK)
        .pos(Pos::new(HPos::Right, VPos::Center));
    let (ox, oy) = chart_area.get_base_pixel();
    for (i, l) in labels.iter().enumerate() {
        let (px, py) = ch.backend_coord(&(i as f64, 0.0));
        chart_area
            .draw(&Text::new(l.clone(), (px - ox, py - oy + 6), font.clone()))
            .map_err(e)?;
        chart_area
            .draw(&PathElement::new(
                vec![(px - ox, py - oy), (px - ox, py - oy + 4)],
                BLACK.stroke_width(1),
            ))
            .map_err(e)?;
    }
    let modes = failure_mode_list(s);
    let colour = |i: usize| (CATEGORICAL[i % CATEGORICAL.len()], i >= CATEGORICAL.len());
    let mut base = vec![0.0; n];
    for (crit, ci, _) in &modes {
        let (col, outline) = colour(*ci);
        let mut bars = Vec::new();
        for (i, c) in s.conditions.iter().enumerate() {
            let v = *c.first_failed.get(crit).unwrap_or(&0) as f64;
            if v > 0.0 {
                let r = [(i as f64 - 0.38, base[i]), (i as f64 + 0.38, base[i] + v)];
                bars.push(Rectangle::new(r, col.filled()));
                if outline {
                    bars.push(Rectangle::new(r, BLACK.stroke_width(1)));
                }
                base[i] += v;
            }
        }
        ch.draw_series(bars).map_err(e)?;
    }
    let not_attempted = |k: &str| super::offshore::not_attempted_reason(k).is_some();
    let mut items: Vec<(RGBColor, bool, String)> = vec![];
    // top of the stack first, as the bars read
    for (crit, ci, total) in modes.iter().rev() {
        let (col, outline) = colour(*ci);
        let why = if not_attempted(crit) {
            ", not attempted"
        } else {
            ""
        };
        items.push((col, outline, format!("{crit} ({total}{why})")));
    }
    legend_area
        .draw(&Text::new(
            "first failed (total count), top of the stack first",
            (0, 30),
            ("sans-serif", 13).into_font().color(&BLACK),
        ))
        .map_err(e)?;
    bar_legend(&legend_area, (0, 50), 22, &items)?;
    Ok(())
}

fn margins<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    s: &Summary,
    hist: &MarginHistograms,
) -> Res
where
    DB::ErrorType: 'static,
{
    let root = root
        .titled(&format!("Margin distributions, all samples: (tolerance − |value|)/tolerance, ≥ 0 holds — {}", s.scenario), ("sans-serif", 16))
        .map_err(e)?;
    let k = s.criteria.len().max(1);
    let cols = k.min(4);
    let areas = root.split_evenly((k.div_ceil(cols), cols));
    const NB: usize = super::results::MARGIN_BINS;
    for (j, (area, crit)) in areas.iter().zip(&s.criteria).enumerate() {
        let counts = hist.counts.get(j).copied().unwrap_or([0; NB]);
        let max = *counts.iter().max().unwrap_or(&1) as f64;
        let mut ch = ChartBuilder::on(area)
            .caption(crit, ("sans-serif", 13))
            .margin(8)
            .x_label_area_size(35)
            .y_label_area_size(50)
            .build_cartesian_2d(-1.0..1.0, 0.0..max.max(1.0) * 1.1)
            .map_err(e)?;
        ch.configure_mesh()
            .x_desc("margin [-] (clipped to ±1)")
            .y_desc("samples")
            .x_labels(5)
            .draw()
            .map_err(e)?;
        ch.draw_series(counts.iter().enumerate().map(|(b, &c)| {
            let x0 = -1.0 + 2.0 * b as f64 / NB as f64;
            let col = if x0 < 0.0 { PALETTE[1] } else { PALETTE[0] };
            Rectangle::new([(x0, 0.0), (x0 + 2.0 / NB as f64, c as f64)], col.filled())
        }))
        .map_err(e)?;
        ch.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (0.0, max * 1.1)],
            BLACK.stroke_width(1),
        )))
        .map_err(e)?;
    }
    Ok(())
}
