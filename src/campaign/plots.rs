//! Campaign figures (SVG): success probability over Hs × Tp with occurrence
//! contours, failure modes by sea state, margin distributions, and sizing.

use std::path::Path;

use plotters::prelude::*;

use super::results::{MarginHistograms, Summary};
use super::store::write_atomic;
use crate::plot::PALETTE;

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
        let (w, h) = (1100u32, 760u32);
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        match name {
            "success_map.svg" => success_map(&root, s)?,
            "failure_modes.svg" => failure_modes(&root, s)?,
            "margins.svg" => margins(&root, s, hist)?,
            "sizing.svg" => sizing(&root, s)?,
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

fn failure_modes<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    s: &Summary,
) -> Res
where
    DB::ErrorType: 'static,
{
    let n = s.conditions.len();
    let max = s
        .conditions
        .iter()
        .map(|c| c.n - c.successes)
        .max()
        .unwrap_or(0)
        .max(1) as f64;
    let mut ch = ChartBuilder::on(root)
        .caption(
            format!(
                "Failure modes by sea state (first failed criterion) — {}",
                s.scenario
            ),
            ("sans-serif", 18),
        )
        .margin(15)
        .x_label_area_size(70)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), 0.0..max * 1.1)
        .map_err(e)?;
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
    ch.configure_mesh()
        .x_desc("sea state (Hs [m] / Tp [s]; T = take-off)")
        .y_desc("failed samples [count]")
        .x_labels(n.min(40))
        .x_label_formatter(&|x| {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < labels.len() {
                labels[i as usize].clone()
            } else {
                String::new()
            }
        })
        .disable_x_mesh()
        .draw()
        .map_err(e)?;
    let mut base = vec![0.0; n];
    for (k, crit) in s.criteria.iter().enumerate() {
        let col = PALETTE[k % PALETTE.len()];
        let bars: Vec<_> = s
            .conditions
            .iter()
            .enumerate()
            .filter_map(|(i, c)| {
                let v = *c.first_failed.get(crit).unwrap_or(&0) as f64;
                (v > 0.0).then(|| {
                    let r = Rectangle::new(
                        [(i as f64 - 0.35, base[i]), (i as f64 + 0.35, base[i] + v)],
                        col.filled(),
                    );
                    base[i] += v;
                    r
                })
            })
            .collect();
        ch.draw_series(bars)
            .map_err(e)?
            .label(crit.clone())
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], col.filled()));
    }
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(e)?;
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

fn sizing<DB: DrawingBackend>(root: &DrawingArea<DB, plotters::coord::Shift>, s: &Summary) -> Res
where
    DB::ErrorType: 'static,
{
    let target = s
        .conditions
        .first()
        .map(|c| c.sizing.target_success)
        .unwrap_or(0.99);
    let root = root
        .titled(
            &format!(
                "Offshore sizing for P(success) ≥ {target} per sea state — {}",
                s.scenario
            ),
            ("sans-serif", 18),
        )
        .map_err(e)?;
    let (left, right) = root.split_horizontally(550);
    let hmax = s.conditions.iter().map(|c| c.hs_m).fold(0.0, f64::max) * 1.1 + 0.1;
    let rails: Vec<f64> = s
        .conditions
        .iter()
        .filter_map(|c| c.sizing.rail_needed_m)
        .collect();
    let has = |op: &str| s.conditions.iter().any(|c| c.operation == op);
    let mut refs = Vec::new();
    if has("landing") {
        refs.push((s.paper_rail_landing_m, "paper L_l", PALETTE[1]));
        refs.push((
            s.model_fixed_ground_landing_m,
            "this model, fixed ground L_l",
            PALETTE[2],
        ));
    }
    if has("takeoff") {
        refs.push((s.paper_rail_takeoff_m, "paper L_t", PALETTE[4]));
        refs.push((
            s.model_fixed_ground_takeoff_m,
            "this model, fixed ground L_t",
            PALETTE[5],
        ));
    }
    let ymax = rails
        .iter()
        .copied()
        .chain(refs.iter().map(|r| r.0))
        .fold(0.0, f64::max)
        * 1.15;
    let mut ch = ChartBuilder::on(&left)
        .caption(
            "rail length needed (stop within the rail)",
            ("sans-serif", 14),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..hmax, 0.0..ymax)
        .map_err(e)?;
    ch.configure_mesh()
        .x_desc("significant wave height Hs [m]")
        .y_desc("rail length [m]")
        .draw()
        .map_err(e)?;
    for (op, col) in [("landing", PALETTE[0]), ("takeoff", PALETTE[3])] {
        if !has(op) {
            continue;
        }
        ch.draw_series(
            s.conditions
                .iter()
                .filter(|c| c.operation == op)
                .filter_map(|c| {
                    c.sizing
                        .rail_needed_m
                        .map(|r| Circle::new((c.hs_m, r), 4, col.filled()))
                }),
        )
        .map_err(e)?
        .label(format!("{op}: needed (one point per sea state)"))
        .legend(move |(x, y)| Circle::new((x + 10, y), 4, col.filled()));
    }
    for (v, name, col) in refs {
        ch.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, v), (hmax, v)],
            col.stroke_width(2),
        )))
        .map_err(e)?
        .label(format!("{name} ({v:.1} m)"))
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2)));
    }
    ch.configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(e)?;
    let wins: Vec<f64> = s
        .conditions
        .iter()
        .filter_map(|c| c.sizing.window_needed_s)
        .collect();
    let wmax = wins.iter().copied().fold(s.t_sync_s, f64::max) * 1.3;
    let mut ch = ChartBuilder::on(&right)
        .caption(
            "synchronisation window needed (from its opening)",
            ("sans-serif", 14),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..hmax, 0.0..wmax)
        .map_err(e)?;
    ch.configure_mesh()
        .x_desc("significant wave height Hs [m]")
        .y_desc("window [s]")
        .draw()
        .map_err(e)?;
    ch.draw_series(s.conditions.iter().filter_map(|c| {
        c.sizing
            .window_needed_s
            .map(|w| Circle::new((c.hs_m, w), 4, PALETTE[0].filled()))
    }))
    .map_err(e)?
    .label("needed (reached inside the simulated window)")
    .legend(|(x, y)| Circle::new((x + 10, y), 4, PALETTE[0].filled()));
    let t = s.t_sync_s;
    ch.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, t), (hmax, t)],
        PALETTE[1].stroke_width(2),
    )))
    .map_err(e)?
    .label(format!("simulated window t_sync = {t} s (paper 0.2 s)"))
    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], PALETTE[1].stroke_width(2)));
    ch.configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(e)?;
    Ok(())
}
