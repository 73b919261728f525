//! SVG plots of a sweep: one labelled line per joint effort against the swept variable,
//! drawn with plotters' SVG backend (no system font library needed).

use crate::{Error, Result};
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
        }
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

    /// The corner of the plot area with the fewest points, where the legend hides least.
    fn legend_corner(&self, x0: f64, x1: f64, y0: f64, y1: f64) -> SeriesLabelPosition {
        let corners = [
            (SeriesLabelPosition::UpperLeft, false, true),
            (SeriesLabelPosition::UpperRight, true, true),
            (SeriesLabelPosition::LowerLeft, false, false),
            (SeriesLabelPosition::LowerRight, true, false),
        ];
        let crowd = |right: bool, upper: bool| {
            let points = self.series.iter().flat_map(|(_, s)| s.iter().flatten());
            points
                .filter(|(x, y)| {
                    let fx = (x - x0) / (x1 - x0);
                    let fy = (y - y0) / (y1 - y0);
                    (if right { fx > 0.65 } else { fx < 0.35 }) && (if upper { fy > 0.65 } else { fy < 0.35 })
                })
                .count()
        };
        corners
            .into_iter()
            .min_by_key(|(_, right, upper)| crowd(*right, *upper))
            .map_or(SeriesLabelPosition::UpperLeft, |(pos, _, _)| pos)
    }

    /// Renders the plot as SVG text.
    pub fn render(&self) -> Result<String> {
        let fail = |e: &dyn std::fmt::Display| Error::input(format!("cannot draw the plot: {e}"));
        let points = || self.series.iter().flat_map(|(_, s)| s.iter().flatten());
        let (mut x0, mut x1, mut y0, mut y1) =
            (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for &(x, y) in points() {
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
        let (y0, y1) = pad(y0, y1);
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (1280, 800)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| fail(&e))?;
            let mut chart = ChartBuilder::on(&root)
                .caption(&self.title, ("sans-serif", 22))
                .margin(16)
                .x_label_area_size(48)
                .y_label_area_size(72)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(|e| fail(&e))?;
            chart
                .configure_mesh()
                .x_desc(self.x_label.as_str())
                .y_desc(self.y_label.as_str())
                .label_style(("sans-serif", 15))
                .draw()
                .map_err(|e| fail(&e))?;
            for (i, (name, segments)) in self.series.iter().enumerate() {
                let color = COLORS[i % COLORS.len()];
                for (k, seg) in segments.iter().enumerate() {
                    let drawn = chart
                        .draw_series(LineSeries::new(seg.iter().copied(), color.stroke_width(2)))
                        .map_err(|e| fail(&e))?;
                    if k == 0 {
                        drawn.label(name.as_str()).legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(2))
                        });
                    }
                }
            }
            chart
                .configure_series_labels()
                .position(self.legend_corner(x0, x1, y0, y1))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .label_font(("sans-serif", 15))
                .draw()
                .map_err(|e| fail(&e))?;
            root.present().map_err(|e| fail(&e))?;
        }
        Ok(svg)
    }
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
