//! A load diagram as robot makers draw it: the largest payload against the radial offset of
//! its centre of gravity, one curve per axial offset, the joint that limits it marked where
//! it takes over.

use super::tool_load::DiagramCell;
use crate::error::{Error, Result};
use crate::output::plot::{draw_mesh, font, px};
use plotters::prelude::*;

const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
];

fn fail(e: &dyn std::fmt::Display) -> Error {
    Error::input(format!("cannot draw the load diagram: {e}"))
}

/// The chart of `cells` (axial-major, radial-minor, as the report lists them).
pub fn render(robot: &str, radial: &[f64], axial: &[f64], cells: &[DiagramCell]) -> Result<String> {
    let (width, height) = (900, 640);
    let mm = |v: f64| v * 1000.0;
    let x0 = radial.iter().copied().fold(f64::INFINITY, f64::min);
    let x1 = radial.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (x0, x1) = (mm(x0), mm(x1).max(mm(x0) + 1e-6));
    let top = cells.iter().map(|c| c.max_payload).fold(0.0, f64::max).max(1e-6);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (px(width), px(height))).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let title =
            format!("Load diagram of {robot}: the largest payload, every joint within its effort range");
        let (plot, _) = root.split_vertically(px(height - 24));
        let mut chart = ChartBuilder::on(&plot)
            .margin(px(16))
            .x_label_area_size(px(46))
            .y_label_area_size(px(64))
            .caption(title, font(17))
            .build_cartesian_2d(x0..x1, 0.0..top * 1.12)
            .map_err(|e| fail(&e))?;
        draw_mesh(
            &mut chart,
            "radial offset of the payload's centre of gravity from the tool axis (mm)",
            "payload (kg), static",
            13,
        )?;
        for (i, z) in axial.iter().enumerate() {
            let row = &cells[i * radial.len()..(i + 1) * radial.len()];
            let colour = COLOURS[i % COLOURS.len()];
            chart
                .draw_series(LineSeries::new(
                    row.iter().map(|c| (mm(c.radial), c.max_payload)),
                    colour.stroke_width(px(2)),
                ))
                .map_err(|e| fail(&e))?
                .label(format!(
                    "z = {} mm",
                    crate::output::tidy((mm(*z) * 10.0).round() / 10.0)
                ))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + px(20) as i32, y)], colour.stroke_width(px(2)))
                });
            // Where a joint takes over as the limit: a dot and its name.
            let mut last = None;
            for c in row {
                if last != Some(c.joint) {
                    let at = (mm(c.radial), c.max_payload);
                    chart
                        .draw_series(std::iter::once(Circle::new(at, px(4), colour.filled())))
                        .map_err(|e| fail(&e))?;
                    chart
                        .draw_series(std::iter::once(Text::new(
                            format!(" j{}", c.joint + 1),
                            (at.0, at.1 + 0.03 * top),
                            font(12),
                        )))
                        .map_err(|e| fail(&e))?;
                    last = Some(c.joint);
                }
            }
        }
        chart
            .configure_series_labels()
            .label_font(font(13))
            .legend_area_size(px(30))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK.mix(0.3))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| fail(&e))?;
        root.draw(&Text::new(
            "static loads only (no accelerations): real limits lie below; jN marks the joint that limits the payload from there on",
            (px(80) as i32, px(height - 22) as i32),
            font(12),
        ))
        .map_err(|e| fail(&e))?;
        root.present().map_err(|e| fail(&e))?;
    }
    let drawn = format!("width=\"{}\" height=\"{}\"", px(width), px(height));
    Ok(svg.replacen(&drawn, &format!("width=\"{width}\" height=\"{height}\""), 1))
}
