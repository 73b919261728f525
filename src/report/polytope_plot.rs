//! The force polytope as an SVG picture: for 2 components the polygon, its inscribed circle
//! and the limit-scaled ellipse, each edge labelled with the joint limit that bounds it; for
//! 3 components the three orthographic projections (xy, xz, yz) side by side, the faces seen
//! edge-on labelled. Axes are to scale, so a circle is round.

use crate::algo::polytope::{Bound, Polytope};
use crate::error::{Error, Result};
use crate::output::plot::{draw_mesh, font, px};
use plotters::prelude::*;

const PANEL: u32 = 760;
const FILL: RGBColor = RGBColor(31, 119, 180);
const CIRCLE: RGBColor = RGBColor(44, 160, 44);
const ELLIPSE: RGBColor = RGBColor(214, 39, 40);

/// A view: which two components go across and up.
struct View {
    across: usize,
    up: usize,
}

/// Convex hull of points, counter-clockwise (Andrew's monotone chain).
fn hull2(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let turn =
        |o: (f64, f64), a: (f64, f64), b: (f64, f64)| (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0);
    let mut out: Vec<(f64, f64)> = Vec::new();
    for pass in 0..2 {
        let start = out.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while out.len() >= start + 2 && turn(out[out.len() - 2], out[out.len() - 1], p) <= 0.0 {
                out.pop();
            }
            out.push(p);
        }
        out.pop();
    }
    out
}

/// Points around the ellipse `centre + axes` projected onto the view.
fn ellipse_points(p: &Polytope, v: &View) -> Option<Vec<(f64, f64)>> {
    let e = p.ellipsoid.as_ref()?;
    // The projection of {c + sum_k s_k u_k d_k : |u| <= 1} is {Pc + L w : |w| <= 1} with
    // L L^T = P A A^T P^T, A = [s_k d_k]: sampled along its boundary from that 2x2 matrix.
    let a = |row: usize, k: usize| e.axes[k].0 * e.axes[k].1[row];
    let m = e.axes.len();
    let s = |r1: usize, r2: usize| (0..m).map(|k| a(r1, k) * a(r2, k)).sum::<f64>();
    let (sxx, sxy, syy) = (s(v.across, v.across), s(v.across, v.up), s(v.up, v.up));
    let mean = 0.5 * (sxx + syy);
    let diff = (0.25 * (sxx - syy).powi(2) + sxy * sxy).sqrt();
    let (l1, l2) = ((mean + diff).max(0.0).sqrt(), (mean - diff).max(0.0).sqrt());
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let (c, sn) = (angle.cos(), angle.sin());
    Some(
        (0..=180)
            .map(|k| {
                let t = k as f64 * std::f64::consts::TAU / 180.0;
                let (x, y) = (l1 * t.cos(), l2 * t.sin());
                (
                    e.centre[v.across] + c * x - sn * y,
                    e.centre[v.up] + sn * x + c * y,
                )
            })
            .collect(),
    )
}

/// The label of a face: its joint (1-based) and bound.
fn face_label(joint: usize, bound: Bound) -> String {
    format!(
        "j{} {}",
        joint + 1,
        match bound {
            Bound::Upper => "upper",
            Bound::Lower => "lower",
        }
    )
}

/// Renders the picture; `title` goes above it, `names` label the components with units.
pub fn render(p: &Polytope, title: &str, names: &[String]) -> Result<String> {
    let dim = p.components.len();
    let views: Vec<View> = if dim == 2 {
        vec![View { across: 0, up: 1 }]
    } else {
        vec![
            View { across: 0, up: 1 },
            View { across: 0, up: 2 },
            View { across: 1, up: 2 },
        ]
    };
    let width = PANEL * views.len() as u32;
    let height = PANEL + 110;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (px(width), px(height))).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let root = root.margin(px(10), 0, 0, 0);
        let root = root.titled(title, font(18)).map_err(|e| fail(&e))?;
        let (panels_area, legend) = root.split_vertically(px(PANEL));
        let panels = panels_area.split_evenly((1, views.len()));
        // One scale for every panel and both axes: a square box around everything drawn.
        let mut reach = p.vertices.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
        if let Some(e) = &p.ellipsoid {
            let far = e.centre.iter().map(|c| c.abs()).fold(0.0, f64::max) + e.axes[0].0;
            reach = reach.max(far);
        }
        let half = 1.15 * reach.max(f64::MIN_POSITIVE);
        for (view, area) in views.iter().zip(panels.iter()) {
            draw_view(area, p, view, half, names)?;
        }
        draw_legend(&legend, p)?;
        root.present().map_err(|e| fail(&e))?;
    }
    let drawn = format!("width=\"{}\" height=\"{}\"", px(width), px(height));
    Ok(svg.replacen(&drawn, &format!("width=\"{width}\" height=\"{height}\""), 1))
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

fn fail(e: &dyn std::fmt::Display) -> Error {
    Error::input(format!("cannot draw the polytope: {e}"))
}

/// One panel: the projection's outline, the inscribed circle, the ellipse, the origin and
/// the labels of the faces seen edge-on.
fn draw_view(area: &Area<'_>, p: &Polytope, view: &View, half: f64, names: &[String]) -> Result<()> {
    let dim = p.components.len();
    let mut chart = ChartBuilder::on(area)
        .margin(px(14))
        .x_label_area_size(px(44))
        .y_label_area_size(px(64))
        .build_cartesian_2d(-half..half, -half..half)
        .map_err(|e| fail(&e))?;
    draw_mesh(
        &mut chart,
        names[view.across].as_str(),
        names[view.up].as_str(),
        13,
    )?;
    let outline = hull2(p.vertices.iter().map(|v| (v[view.across], v[view.up])).collect());
    chart
        .draw_series(std::iter::once(Polygon::new(
            outline.clone(),
            FILL.mix(0.18).filled(),
        )))
        .map_err(|e| fail(&e))?;
    let mut closed = outline.clone();
    closed.extend(outline.first().copied());
    chart
        .draw_series(LineSeries::new(closed, FILL.stroke_width(px(2))))
        .map_err(|e| fail(&e))?;
    if let Some(r) = p.inscribed_radius {
        let circle: Vec<(f64, f64)> = (0..=180)
            .map(|k| {
                let t = k as f64 * std::f64::consts::TAU / 180.0;
                (r * t.cos(), r * t.sin())
            })
            .collect();
        chart
            .draw_series(LineSeries::new(circle, CIRCLE.stroke_width(px(2))))
            .map_err(|e| fail(&e))?;
    }
    if let Some(pts) = ellipse_points(p, view) {
        chart
            .draw_series(LineSeries::new(pts, ELLIPSE.stroke_width(px(2))))
            .map_err(|e| fail(&e))?;
    }
    chart
        .draw_series(std::iter::once(Circle::new((0.0, 0.0), px(4), BLACK.filled())))
        .map_err(|e| fail(&e))?;
    // Faces seen edge-on (every face in 2-D): their label at the edge's middle, set
    // outward along the normal.
    let across_normal = |n: &[f64]| (0..dim).all(|k| k == view.across || k == view.up || n[k].abs() < 1e-9);
    for f in p.faces.iter().filter(|f| across_normal(&f.normal)) {
        let pts: Vec<(f64, f64)> = f
            .vertices
            .iter()
            .map(|&k| (p.vertices[k][view.across], p.vertices[k][view.up]))
            .collect();
        let mid = pts.iter().fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
        let mid = (mid.0 / pts.len() as f64, mid.1 / pts.len() as f64);
        let (nx, ny) = (f.normal[view.across], f.normal[view.up]);
        let out = 0.03 * half;
        let at = (mid.0 + out * nx, mid.1 + out * ny);
        // Anchored on the side facing the edge, so the text never crosses it.
        use plotters::style::text_anchor::{HPos, Pos, VPos};
        let h = match nx {
            x if x > 0.3 => HPos::Left,
            x if x < -0.3 => HPos::Right,
            _ => HPos::Center,
        };
        let v = match ny {
            y if y > 0.3 => VPos::Bottom,
            y if y < -0.3 => VPos::Top,
            _ => VPos::Center,
        };
        let style = TextStyle::from(font(13)).pos(Pos::new(h, v));
        chart
            .draw_series(std::iter::once(Text::new(
                face_label(f.joint, f.bound),
                at,
                style,
            )))
            .map_err(|e| fail(&e))?;
    }
    Ok(())
}

/// The key under the panels.
fn draw_legend(legend: &Area<'_>, p: &Polytope) -> Result<()> {
    let mut notes = vec![(
        FILL,
        "polytope: every wrench within the joints' limits".to_string(),
    )];
    if p.inscribed_radius.is_some() {
        notes.push((
            CIRCLE,
            "inscribed circle: what the tool exerts in every direction".into(),
        ));
    }
    notes.push(match p.ellipsoid {
        Some(_) => (ELLIPSE, "limit-scaled force ellipsoid".into()),
        None => (ELLIPSE, "limit-scaled force ellipsoid: empty here".into()),
    });
    for (i, (color, text)) in notes.iter().enumerate() {
        let x = px(70) as i32;
        let y = px(16 + 24 * i as u32) as i32;
        legend
            .draw(&PathElement::new(
                vec![(x, y), (x + px(30) as i32, y)],
                color.stroke_width(px(3)),
            ))
            .map_err(|e| fail(&e))?;
        legend
            .draw(&Text::new(
                text.as_str(),
                (x + px(38) as i32, y - px(7) as i32),
                font(13),
            ))
            .map_err(|e| fail(&e))?;
    }
    Ok(())
}
