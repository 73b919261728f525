//! SVG plots of a sweep: one labelled line per joint effort against the swept variable,
//! drawn with plotters' SVG backend (no system font library needed).

use crate::{Error, Result};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// Points kept per series: enough for a smooth figure, bounded whatever the sweep length.
pub const MAX_POINTS_PER_SERIES: u64 = 4000;

/// Distinct, print-friendly line colours (the "tableau 10" set).
const COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The figure's size on screen, in pixels, and the width kept for the legend on its right.
const WIDTH: u32 = 1280;
const HEIGHT: u32 = 800;
const LEGEND_WIDTH: u32 = 220;

/// Drawing units per screen pixel.
pub const SCALE: u32 = 4;

/// Dash and gap lengths in screen pixels, one pattern per series (the first solid): each
/// differs from every other, so two curves on top of each other show both colours.
const DASHES: [&[u32]; 8] = [
    &[],
    &[14, 6],
    &[4, 4],
    &[20, 5, 4, 5],
    &[9, 3],
    &[2, 5],
    &[14, 4, 2, 4, 2, 4],
    &[28, 8],
];

/// A polyline of (x, y) points.
type Segment = Vec<(f64, f64)>;

/// An SVG line plot of joint efforts against a swept variable, built point by point.
pub struct Plot {
    /// Title above the plot.
    pub title: String,
    /// Label of the horizontal axis, with its unit.
    pub x_label: String,
    /// Label of the vertical axis, with its unit.
    pub y_label: String,
    /// Per series: its name and its segments (a skipped point breaks the line).
    series: Vec<(String, Vec<Segment>)>,
    stride: u64,
    broken: bool,
    /// Effort limits to draw as thin lines: (series, lower, upper).
    limits: Vec<(usize, f64, f64)>,
}

impl Plot {
    /// A plot for a sweep of `count` points with one series per name; keeps every
    /// `count / MAX_POINTS_PER_SERIES`-th point (and always the last).
    pub fn new(title: String, x_label: String, y_label: String, names: Vec<String>, count: u64) -> Plot {
        Plot {
            title,
            x_label,
            y_label,
            series: names.into_iter().map(|n| (n, vec![Vec::new()])).collect(),
            stride: count.div_ceil(MAX_POINTS_PER_SERIES).max(1),
            broken: false,
            limits: Vec::new(),
        }
    }

    /// Also draws thin lines at each (series, lower, upper) effort limit, in the series'
    /// colour, and widens the vertical range to show them.
    pub fn with_limits(mut self, limits: Vec<(usize, f64, f64)>) -> Plot {
        self.limits = limits;
        self
    }

    /// Every how many points one is kept.
    pub fn stride(&self) -> u64 {
        self.stride
    }

    /// Records point `index` of the sweep (`ys` one value per series) if it is kept.
    pub fn add(&mut self, index: u64, last: bool, x: f64, ys: &[f64]) {
        if !index.is_multiple_of(self.stride) && !last {
            return;
        }
        let broken = std::mem::take(&mut self.broken);
        for ((_, segments), y) in self.series.iter_mut().zip(ys) {
            if broken && segments.last().is_some_and(|s| !s.is_empty()) {
                segments.push(Vec::new());
            }
            if let Some(seg) = segments.last_mut() {
                seg.push((x, *y));
            }
        }
    }

    /// A point that could not be computed: the lines break there.
    pub fn gap(&mut self) {
        self.broken = true;
    }

    /// The ranges of x and y, padded so that no line runs along the frame.
    fn ranges(&self) -> Result<(f64, f64, f64, f64)> {
        let (mut x0, mut x1, mut y0, mut y1) =
            (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for &(x, y) in self.series.iter().flat_map(|(_, s)| s.iter().flatten()) {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !x0.is_finite() {
            return Err(Error::input(
                "cannot draw the plot: no point of the sweep could be computed",
            ));
        }
        let pad = |lo: f64, hi: f64| {
            let span = hi - lo;
            let p = if span > 0.0 {
                span * 0.05
            } else {
                lo.abs().max(1.0) * 0.05
            };
            (lo - p, hi + p)
        };
        let (x0, x1) = if x1 > x0 { (x0, x1) } else { pad(x0, x1) };
        for &(_, lo, hi) in &self.limits {
            y0 = y0.min(lo);
            y1 = y1.max(hi);
        }
        let (y0, y1) = pad(y0, y1);
        Ok((x0, x1, y0, y1))
    }

    /// Renders the plot as SVG text: drawn at four times its display size, so that
    /// the whole-pixel coordinates of the drawing are a quarter pixel on screen and lines
    /// are smooth; each series has its own colour and dash pattern ([`dash_pattern`]), so curves
    /// that coincide both show; the legend sits beside the plot, over no data.
    pub fn render(&self) -> Result<String> {
        let fail = |e: &dyn std::fmt::Display| Error::input(format!("cannot draw the plot: {e}"));
        let (x0, x1, y0, y1) = self.ranges()?;
        let px = px_of;
        let font = |size: u32| ("sans-serif", px(size));
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (px(WIDTH), px(HEIGHT))).into_drawing_area();
            root.fill(&WHITE).map_err(|e| fail(&e))?;
            let root = root.margin(px(12), 0, 0, 0);
            let root = root.titled(&self.title, font(20)).map_err(|e| fail(&e))?;
            let (left, right) = root.split_horizontally(px(WIDTH - LEGEND_WIDTH));
            let mut chart = ChartBuilder::on(&left)
                .margin(px(16))
                .x_label_area_size(px(48))
                .y_label_area_size(px(72))
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| fail(&e))?;
            chart
                .configure_mesh()
                .x_desc(self.x_label.as_str())
                .y_desc(self.y_label.as_str())
                .label_style(font(15))
                .axis_style(BLACK.stroke_width(px(1)))
                .bold_line_style(BLACK.mix(0.15).stroke_width(px(1)))
                .light_line_style(BLACK.mix(0.05).stroke_width(px(1)))
                .draw()
                .map_err(|e| fail(&e))?;
            for (i, (_, segments)) in self.series.iter().enumerate() {
                let color = COLORS[i % COLORS.len()];
                for seg in segments {
                    chart
                        .draw_series(LineSeries::new(seg.iter().copied(), color.stroke_width(px(2))))
                        .map_err(|e| fail(&e))?;
                }
            }
            for &(i, lo, hi) in &self.limits {
                let color = COLORS[i % COLORS.len()].mix(0.7).stroke_width(px(1));
                for level in [hi, lo] {
                    chart
                        .draw_series(LineSeries::new([(x0, level), (x1, level)], color))
                        .map_err(|e| fail(&e))?;
                }
            }
            if !self.limits.is_empty() {
                let y = px(60 + 28 * self.series.len() as u32 + 12) as i32;
                right
                    .draw(&Text::new(
                        "thin lines: tau_max, tau_min",
                        (px(12) as i32, y - px(8) as i32),
                        font(15),
                    ))
                    .map_err(|e| fail(&e))?;
            }
            for (i, (name, _)) in self.series.iter().enumerate() {
                let color = COLORS[i % COLORS.len()];
                let y = px(60 + 28 * i as u32) as i32;
                let x = px(12) as i32;
                right
                    .draw(&PathElement::new(
                        vec![(x, y), (x + px(40) as i32, y)],
                        color.stroke_width(px(2)),
                    ))
                    .map_err(|e| fail(&e))?;
                right
                    .draw(&Text::new(
                        name.as_str(),
                        (x + px(50) as i32, y - px(8) as i32),
                        font(15),
                    ))
                    .map_err(|e| fail(&e))?;
            }
            root.present().map_err(|e| fail(&e))?;
        }
        Ok(self.finish_svg(svg))
    }

    /// Shows the drawing at its display size and gives each series its dash pattern (the
    /// backend draws solid lines only): a series' lines and legend sample are the polylines
    /// of its colour.
    fn finish_svg(&self, svg: String) -> String {
        let drawn = format!("width=\"{}\" height=\"{}\"", px_of(WIDTH), px_of(HEIGHT));
        let mut svg = svg.replacen(&drawn, &format!("width=\"{WIDTH}\" height=\"{HEIGHT}\""), 1);
        for (i, RGBColor(r, g, b)) in COLORS.iter().enumerate().take(self.series.len()) {
            let pattern = dash_pattern(i);
            if pattern.is_empty() {
                continue;
            }
            let stroke = format!("stroke=\"#{r:02X}{g:02X}{b:02X}\"");
            svg = svg.replace(&stroke, &format!("{stroke} stroke-dasharray=\"{pattern}\""));
        }
        svg
    }
}

fn px_of(v: u32) -> u32 {
    v * SCALE
}

/// Drawing units for `v` screen pixels (every picture is drawn at [`SCALE`] times its
/// display size, so that whole-unit coordinates are smooth on screen).
pub fn px(v: u32) -> u32 {
    px_of(v)
}

/// The pictures' font at `size` screen pixels.
pub fn font(size: u32) -> (&'static str, u32) {
    ("sans-serif", px(size))
}

/// A chart of the pictures: f64 axes on an SVG drawing.
pub type SvgChart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Axes, grid and axis labels in the pictures' one style, labels at `size` pixels.
pub fn draw_mesh(chart: &mut SvgChart<'_, '_>, x_label: &str, y_label: &str, size: u32) -> Result<()> {
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style(font(size))
        .axis_style(BLACK.stroke_width(px(1)))
        .bold_line_style(BLACK.mix(0.12).stroke_width(px(1)))
        .light_line_style(BLACK.mix(0.04).stroke_width(px(1)))
        .draw()
        .map_err(|e| Error::input(format!("cannot draw the axes: {e}")))
}

/// The dash pattern of series `i` in drawing units (`""`: solid), as SVG's
/// `stroke-dasharray` writes it.
pub fn dash_pattern(i: usize) -> String {
    DASHES[i % DASHES.len()]
        .iter()
        .map(|d| (d * SCALE).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_sweeps_are_thinned_and_keep_the_last_point() {
        let mut p = Plot::new("t".into(), "x".into(), "y".into(), vec!["a".into()], 1_000_000);
        for i in 0..1_000_000u64 {
            p.add(i, i == 999_999, i as f64, &[1.0]);
        }
        let seg = &p.series[0].1[0];
        assert!(seg.len() as u64 <= MAX_POINTS_PER_SERIES + 1);
        assert_eq!(seg.last().map(|pt| pt.0), Some(999_999.0));
    }

    #[test]
    fn gaps_break_lines_and_svg_has_the_labels() {
        let mut p = Plot::new(
            "title".into(),
            "x (m)".into(),
            "tau".into(),
            vec!["tau1".into(), "tau2".into()],
            4,
        );
        p.add(0, false, 0.0, &[1.0, 2.0]);
        p.gap();
        p.add(2, false, 2.0, &[1.5, 2.5]);
        p.add(3, true, 3.0, &[1.7, 2.9]);
        assert_eq!(p.series[0].1.len(), 2);
        let svg = p.render().unwrap();
        assert!(svg.contains("tau1") && svg.contains("x (m)") && svg.contains("title"));
    }
}
