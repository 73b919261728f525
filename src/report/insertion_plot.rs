//! An insertion as an SVG picture: the insertion force against depth beside the path of
//! (X, Y) over the jamming diagram of the deepest row.

use crate::algo::insertion::{Fit, State, Step};
use crate::error::{Error, Result};
use crate::output::plot::{draw_mesh, font, px};
use plotters::prelude::*;

const PANEL: u32 = 640;
const LINE: RGBColor = RGBColor(31, 119, 180);
const JAM: RGBColor = RGBColor(214, 39, 40);
const DIAGRAM: RGBColor = RGBColor(44, 160, 44);

fn fail(e: &dyn std::fmt::Display) -> Error {
    Error::input(format!("cannot draw the insertion: {e}"))
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

/// The picture of `rows`.
pub fn render(fit: &Fit, rows: &[Step]) -> Result<String> {
    let (width, height) = (2 * PANEL, PANEL + 40);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (px(width), px(height))).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let root = root.margin(px(10), 0, 0, 0);
        let title = format!(
            "Peg {} mm in a hole {} mm, friction {}",
            crate::output::tidy(fit.peg * 1000.0),
            crate::output::tidy(fit.hole * 1000.0),
            crate::output::tidy(fit.mu)
        );
        let root = root.titled(&title, font(18)).map_err(|e| fail(&e))?;
        let (left, right) = root.split_horizontally(px(PANEL));
        force_panel(&left, rows)?;
        diagram_panel(&right, fit, rows)?;
        root.present().map_err(|e| fail(&e))?;
    }
    let drawn = format!("width=\"{}\" height=\"{}\"", px(width), px(height));
    Ok(svg.replacen(&drawn, &format!("width=\"{width}\" height=\"{height}\""), 1))
}

/// Insertion force against depth (mm), jamming rows marked.
fn force_panel(area: &Area<'_>, rows: &[Step]) -> Result<()> {
    let depth_mm = |s: &Step| s.depth * 1000.0;
    let x1 = rows.iter().map(depth_mm).fold(0.0, f64::max).max(1e-6);
    let x0 = rows.iter().map(depth_mm).fold(x1, f64::min);
    let top = rows.iter().map(|s| s.insertion_force).fold(0.0, f64::max);
    let bottom = rows.iter().map(|s| s.insertion_force).fold(0.0, f64::min);
    let pad = 0.15 * (top - bottom).max(1e-9);
    let mut chart = ChartBuilder::on(area)
        .margin(px(14))
        .x_label_area_size(px(44))
        .y_label_area_size(px(64))
        .caption("insertion force (red: the peg wedges or jams there)", font(15))
        .build_cartesian_2d(x0..x1.max(x0 + 1e-9), (bottom - pad)..(top + pad))
        .map_err(|e| fail(&e))?;
    draw_mesh(
        &mut chart,
        "depth of the peg tip (mm)",
        "insertion force Fz (N)",
        13,
    )?;
    chart
        .draw_series(LineSeries::new(
            rows.iter().map(|s| (depth_mm(s), s.insertion_force)),
            LINE.stroke_width(px(2)),
        ))
        .map_err(|e| fail(&e))?;
    chart
        .draw_series(
            rows.iter()
                .filter(|s| s.jams || s.wedged)
                .map(|s| Circle::new((depth_mm(s), s.insertion_force), px(4), JAM.filled())),
        )
        .map_err(|e| fail(&e))?;
    // Where each contact state begins: a tick and its name, on one of three levels so that
    // names of states close together do not overlap.
    let mut last = None;
    let mut level = 0;
    for s in rows {
        if last != Some(s.state) {
            let y = top + pad * (0.6 - 0.45 * (level % 3) as f64);
            let tick = PathElement::new(
                vec![(depth_mm(s), bottom - pad), (depth_mm(s), y)],
                BLACK.mix(0.3).stroke_width(px(1)),
            );
            let label = Text::new(format!(" {}", s.state.name()), (depth_mm(s), y), font(11));
            chart.draw_series(std::iter::once(tick)).map_err(|e| fail(&e))?;
            chart.draw_series(std::iter::once(label)).map_err(|e| fail(&e))?;
            last = Some(s.state);
            level += 1;
        }
    }
    Ok(())
}

/// The path of (X, Y) over the diagram of the deepest row.
fn diagram_panel(area: &Area<'_>, fit: &Fit, rows: &[Step]) -> Result<()> {
    let deepest = rows.iter().map(|s| s.depth).fold(0.0, f64::max);
    let mut corners = fit.jamming_diagram(deepest).to_vec();
    let path: Vec<(f64, f64)> = rows
        .iter()
        .filter(|s| s.state != State::None && s.x.is_finite() && s.y.is_finite())
        .map(|s| (s.x, s.y))
        .collect();
    let reach_x = path.iter().map(|p| p.0.abs()).fold(1.5 / fit.mu, f64::max);
    let reach_y = path
        .iter()
        .map(|p| p.1.abs())
        .chain(corners.iter().map(|c| c[1].abs()))
        .fold(1.0, f64::max);
    let mut chart = ChartBuilder::on(area)
        .margin(px(14))
        .x_label_area_size(px(44))
        .y_label_area_size(px(64))
        .caption(
            format!(
                "(X, Y) by depth over the jamming diagram at {} mm (it grows with depth; outside it: jams)",
                crate::output::tidy((deepest * 1e4).round() / 10.0)
            ),
            font(15),
        )
        .build_cartesian_2d(-1.1 * reach_x..1.1 * reach_x, -1.1 * reach_y..1.1 * reach_y)
        .map_err(|e| fail(&e))?;
    draw_mesh(&mut chart, "X = Fx / Fz", "Y = M / (r Fz)", 13)?;
    corners.push(corners[0]);
    let outline: Vec<(f64, f64)> = corners.iter().map(|c| (c[0], c[1])).collect();
    chart
        .draw_series(std::iter::once(Polygon::new(
            outline.clone(),
            DIAGRAM.mix(0.15).filled(),
        )))
        .map_err(|e| fail(&e))?;
    chart
        .draw_series(LineSeries::new(outline, DIAGRAM.stroke_width(px(2))))
        .map_err(|e| fail(&e))?;
    chart
        .draw_series(LineSeries::new(path.iter().copied(), LINE.stroke_width(px(2))))
        .map_err(|e| fail(&e))?;
    let marks = rows
        .iter()
        .filter(|s| s.x.is_finite() && s.y.is_finite())
        .map(|s| {
            let color = if s.jams || s.wedged { JAM } else { LINE };
            Circle::new((s.x, s.y), px(3), color.filled())
        });
    chart.draw_series(marks).map_err(|e| fail(&e))?;
    Ok(())
}
