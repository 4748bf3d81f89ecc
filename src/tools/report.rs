//! The HTML report: one self-contained file (inline SVG, no network) with measured vs model per
//! channel, the residual with the failing windows shaded, the error by regime, the candidate
//! ranking and the error before and after.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use plotters::prelude::*;

use super::compare::{Comparison, Detail, PointError, RegimeError};
use super::curve::{display, Curve};
use super::diagnosis::{belongs_to, Candidate};
use super::experiment::{Experiment, Kind};
use super::format::{esc, g, quantity};
use super::metrics::Window;
use super::problem::{Channels, Prediction};

pub struct Section {
    pub heading: String,
    pub html: String,
}

#[derive(Default)]
pub struct Report {
    pub title: String,
    pub intro: String,
    pub sections: Vec<Section>,
}

/// Keeps at most `max` points, evenly spaced (the report stays small; shapes stay visible).
fn decimate(t: &[f64], y: &[f64], max: usize) -> Vec<(f64, f64)> {
    let step = (t.len() / max).max(1);
    t.iter().zip(y).step_by(step).map(|(a, b)| (*a, *b)).collect()
}

fn range(series: &[&[f64]]) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in series {
        for v in s.iter() {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
    }
    if hi > lo {
        let pad = 0.05 * (hi - lo);
        (lo - pad, hi + pad)
    } else {
        // A constant (or empty) signal still gets a visible band.
        let mid = if lo.is_finite() { lo } else { 0.0 };
        (mid - 1.0, mid + 1.0)
    }
}

/// A line chart as SVG: `lines` are (label, color, values at `t`); `shade` spans are drawn behind.
/// Lines over time of a quantity in SI unit `si`, drawn in the unit engineers read (bar, mm, ...);
/// `difference`: the lines are differences (residuals), shifted by no offset.
pub fn line_chart(
    title: &str,
    si: &str,
    difference: bool,
    t: &[f64],
    lines: &[(&str, RGBColor, &[f64])],
    shade: &[(f64, f64)],
) -> Result<String, String> {
    let shown = crate::meta::units::shown(si);
    let unit = if shown.unit.is_empty() { "1" } else { shown.unit };
    let converted: Vec<Vec<f64>> = lines
        .iter()
        .map(|l| l.2.iter().map(|&v| if difference { shown.difference(v) } else { shown.value(v) }).collect())
        .collect();
    let lines: Vec<(&str, RGBColor, &[f64])> =
        lines.iter().zip(&converted).map(|(l, v)| (l.0, l.1, v.as_slice())).collect();
    let lines = &lines[..];
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 260)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (lo, hi) = range(&lines.iter().map(|l| l.2).collect::<Vec<_>>());
        let (t0, t1) = (t[0], t[t.len() - 1]);
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{title} [{unit}]"), ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(28)
            .y_label_area_size(70)
            .build_cartesian_2d(t0..t1, lo..hi)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(|e| e.to_string())?;
        for (a, b) in shade {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(*a, lo), (*b, hi)],
                    RGBColor(255, 200, 120).mix(0.45).filled(),
                )))
                .map_err(|e| e.to_string())?;
        }
        for (label, color, y) in lines {
            let c = *color;
            chart
                .draw_series(LineSeries::new(decimate(t, y, 3000), c.stroke_width(1)))
                .map_err(|e| e.to_string())?
                .label(*label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// An identified curve as SVG, in the units engineers read: the curve, its 95 % band (shaded)
/// and the best parametric law beside it (points).
pub fn curve_chart(c: &Curve) -> Result<String, String> {
    let (fx, ux) = display(&c.x_unit);
    let (fy, uy) = display(&c.y_unit);
    let (fz, uz) = display(c.z_unit.as_deref().unwrap_or(""));
    let xs: Vec<f64> = c.points.iter().map(|p| p[0] * fx).collect();
    let ys: Vec<f64> = c.points.iter().map(|p| p[1] * fy).collect();
    let band: Vec<(f64, f64)> = c
        .points
        .iter()
        .filter(|p| p[2].is_finite() && p[3].is_finite())
        .map(|p| (p[2] * fy, p[3] * fy))
        .collect();
    let par: Vec<(f64, f64)> = c.parametric.iter().map(|q| (q[0] * fx, q[1] * fy)).collect();
    let mut all: Vec<f64> = ys.clone();
    all.extend(band.iter().flat_map(|b| [b.0, b.1]));
    all.extend(par.iter().map(|q| q.1));
    all.extend(c.slices.iter().flat_map(|s| s.points.iter().map(|p| p[1] * fy)));
    let (lo, hi) = range(&[&all]);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 320)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (x0, x1) = (xs[0], xs[xs.len() - 1]);
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{} over {} [{uy}]", c.y, c.x), ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(28)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, lo..hi)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(format!("{} [{ux}]", c.x))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(|e| e.to_string())?;
        let banded: Vec<(f64, (f64, f64))> = c
            .points
            .iter()
            .filter(|p| p[2].is_finite() && p[3].is_finite())
            .map(|p| (p[0] * fx, (p[2] * fy, p[3] * fy)))
            .collect();
        if banded.len() > 1 {
            let mut outline: Vec<(f64, f64)> = banded.iter().map(|(x, b)| (*x, b.1)).collect();
            outline.extend(banded.iter().rev().map(|(x, b)| (*x, b.0)));
            chart
                .draw_series(std::iter::once(Polygon::new(
                    outline,
                    RGBColor(90, 140, 220).mix(0.25).filled(),
                )))
                .map_err(|e| e.to_string())?
                .label("95 % band")
                .legend(|(x, y)| {
                    Rectangle::new([(x, y - 4), (x + 18, y + 4)], RGBColor(90, 140, 220).mix(0.25).filled())
                });
        }
        chart
            .draw_series(LineSeries::new(
                xs.iter().copied().zip(ys.iter().copied()),
                RGBColor(30, 80, 200).stroke_width(2),
            ))
            .map_err(|e| e.to_string())?
            .label(match (&c.z, c.z_value) {
                (Some(z), Some(v)) => {
                    format!("identified curve at {z} = {} {uz}", crate::tools::format::g(v * fz))
                }
                _ => "identified curve".to_string(),
            })
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], RGBColor(30, 80, 200).stroke_width(2))
            });
        // A curve of two quantities: the curves at the higher loads, darker as the load grows.
        for (i, sl) in c.slices.iter().enumerate() {
            let shade = (150.0 * (1.0 - (i + 1) as f64 / c.slices.len() as f64)) as u8;
            let colour = RGBColor(shade, shade, shade);
            chart
                .draw_series(LineSeries::new(
                    sl.points.iter().map(|p| (p[0] * fx, p[1] * fy)),
                    colour.stroke_width(2),
                ))
                .map_err(|e| e.to_string())?
                .label(format!(
                    "at {} = {} {uz}",
                    c.z.as_deref().unwrap_or(""),
                    crate::tools::format::g(sl.z * fz)
                ))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2)));
        }
        chart
            .draw_series(par.iter().map(|p| Circle::new(*p, 3, RGBColor(220, 90, 30).filled())))
            .map_err(|e| e.to_string())?
            .label(format!("best parametric law ({})", c.parametric_law))
            .legend(|(x, y)| Circle::new((x + 9, y), 3, RGBColor(220, 90, 30).filled()));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// Horizontal bars as SVG, for costs and explained fractions.
pub fn bar_chart(title: &str, bars: &[(String, f64)], log: bool) -> Result<String, String> {
    let mut svg = String::new();
    {
        let h = 40 + 22 * bars.len() as u32;
        let root = SVGBackend::with_string(&mut svg, (900, h.max(120))).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let value = |v: f64| if log { v.max(1e-6).log10() } else { v };
        let lo = if log { bars.iter().map(|b| value(b.1)).fold(0.0f64, f64::min).floor() } else { 0.0 };
        let hi =
            bars.iter().map(|b| value(b.1)).fold(lo + 1e-9, f64::max) * 1.05 + if log { 0.2 } else { 0.0 };
        let n = bars.len();
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(26)
            .y_label_area_size(230)
            .build_cartesian_2d(lo..hi, (0..n).into_segmented())
            .map_err(|e| e.to_string())?;
        let labels: Vec<String> = bars.iter().map(|b| b.0.clone()).collect();
        chart
            .configure_mesh()
            .disable_y_mesh()
            .y_label_formatter(&|seg| match seg {
                SegmentValue::CenterOf(i) | SegmentValue::Exact(i) => {
                    labels.get(*i).cloned().unwrap_or_default()
                }
                _ => String::new(),
            })
            .x_label_formatter(&|v| if log { format!("1e{v:.0}") } else { format!("{v:.2}") })
            .draw()
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(bars.iter().enumerate().map(|(i, b)| {
                Rectangle::new(
                    [(lo, SegmentValue::Exact(i)), (value(b.1), SegmentValue::Exact(i + 1))],
                    RGBColor(70, 110, 180).filled(),
                )
            }))
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

pub const MEASURED: RGBColor = RGBColor(120, 120, 120);
pub const BEFORE: RGBColor = RGBColor(200, 40, 40);
pub const AFTER: RGBColor = RGBColor(30, 90, 200);

impl Report {
    pub fn section(&mut self, heading: &str, html: String) {
        self.sections.push(Section { heading: heading.into(), html });
    }

    /// One chart per series (name, unit, values at `t`), for runs without a measurement.
    pub fn add_series(
        &mut self,
        heading: &str,
        label: &str,
        color: RGBColor,
        t: &[f64],
        series: &[(String, String, Vec<f64>)],
    ) -> Result<(), String> {
        let mut html = String::new();
        for (name, unit, values) in series {
            html += &line_chart(name, unit, false, t, &[(label, color, values)], &[])?;
        }
        self.section(heading, html);
        Ok(())
    }

    /// Measured vs model for each channel, and the residuals with the failing windows shaded.
    pub fn add_traces(
        &mut self,
        exp: &Experiment,
        before: &Channels,
        after: Option<&Channels>,
        windows: &[Window],
        suffix: &str,
    ) -> Result<(), String> {
        let Kind::Series(series) = &exp.kind else { return Ok(()) };
        let time = &series.time;
        let mut html = String::new();
        let shade: Vec<(f64, f64)> = windows.iter().map(|w| (w.start, w.end)).collect();
        for (j, c) in exp.channels.iter().enumerate() {
            let mut lines: Vec<(&str, RGBColor, &[f64])> =
                vec![("measured", MEASURED, &c.measured), ("model", BEFORE, &before[j])];
            if let Some(a) = after {
                lines[1].0 = "model before";
                lines.push(("model after", AFTER, &a[j]));
            }
            html +=
                &line_chart(&format!("{}: measured and model", c.name), &c.unit, false, time, &lines, &[])?;
            let rb: Vec<f64> = c.measured.iter().zip(&before[j]).map(|(m, y)| m - y).collect();
            let ra: Option<Vec<f64>> =
                after.map(|a| c.measured.iter().zip(&a[j]).map(|(m, y)| m - y).collect());
            let mut res: Vec<(&str, RGBColor, &[f64])> = vec![("residual", BEFORE, &rb)];
            if let Some(ra) = &ra {
                res[0].0 = "residual before";
                res.push(("residual after", AFTER, ra));
            }
            html += &line_chart(
                &format!("{}: residual (measured - model), failing windows shaded", c.name),
                &c.unit,
                true,
                time,
                &res,
                &shade,
            )?;
        }
        let mut table = String::from("<table><tr><th>window</th><th>from [s]</th><th>to [s]</th><th>score (1 = noise)</th><th>channel</th></tr>");
        for (i, w) in windows.iter().enumerate() {
            let _ = write!(
                table,
                "<tr><td>{}</td><td>{:.3}</td><td>{:.3}</td><td>{}</td><td>{}</td></tr>",
                i + 1,
                w.start,
                w.end,
                g(w.score),
                esc(&w.channel)
            );
        }
        table += "</table>";
        self.section(&format!("Measured and model{suffix}"), html);
        self.section(&format!("Where it fails: the windows with the largest residual{suffix}"), table);
        Ok(())
    }

    /// Steady-state points: per channel a table of the points with measured and model values.
    pub fn add_points(
        &mut self,
        exp: &Experiment,
        before: &Channels,
        after: Option<&Channels>,
        points: &[PointError],
        suffix: &str,
    ) {
        let mut html = String::new();
        for (j, ch) in exp.channels.iter().enumerate() {
            let shown = crate::meta::units::shown(&ch.unit);
            let _ = write!(
                html,
                "<h3>{} [{}]</h3><table><tr><th>line</th><th>set</th><th>measured</th><th>model{}</th>{}</tr>",
                esc(&ch.name),
                esc(if shown.unit.is_empty() { "1" } else { shown.unit }),
                if after.is_some() { " before" } else { "" },
                if after.is_some() { "<th>model after</th>" } else { "" }
            );
            for (k, p) in points.iter().enumerate() {
                let set: Vec<String> =
                    p.inputs.iter().map(|(n, v)| format!("{}={}", esc(n), g(*v))).collect();
                let _ = write!(
                    html,
                    "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td>{}</tr>",
                    p.line,
                    set.join(" "),
                    g(shown.value(ch.measured[k])),
                    g(shown.value(before[j][k])),
                    after.map(|a| format!("<td>{}</td>", g(shown.value(a[j][k])))).unwrap_or_default()
                );
            }
            html += "</table>";
        }
        self.section(&format!("Measured and model at the steady-state points{suffix}"), html);
    }

    /// The measurements against the model: traces, residual windows and regimes for a time
    /// series, the point tables for steady-state points; a section of each per file (the file
    /// named in the heading when there are several).
    pub fn add_measurement(
        &mut self,
        exps: &[Experiment],
        before: &Prediction,
        after: Option<&Prediction>,
        c: &Comparison,
    ) -> Result<(), String> {
        for (f, (exp, detail)) in exps.iter().zip(&c.details).enumerate() {
            let suffix = if exps.len() > 1 {
                format!(" (file {}: {})", f + 1, exp.file.display())
            } else {
                String::new()
            };
            let (b, a) = (&before[f], after.map(|a| &a[f]));
            match detail {
                Detail::Series { regimes, worst_windows } => {
                    self.add_traces(exp, b, a, worst_windows, &suffix)?;
                    self.add_regimes(regimes, &suffix)?;
                }
                Detail::Steady { points } => self.add_points(exp, b, a, points, &suffix),
            }
        }
        Ok(())
    }

    pub fn add_regimes(
        &mut self,
        regimes: &BTreeMap<String, RegimeError>,
        suffix: &str,
    ) -> Result<(), String> {
        let channels: Vec<String> =
            regimes.values().next().map(|r| r.channels.keys().cloned().collect()).unwrap_or_default();
        let mut t = String::from("<table><tr><th>regime</th><th>share</th><th>cost (1 = noise)</th>");
        for c in &channels {
            let _ = write!(t, "<th>RMSE {}</th>", esc(c));
        }
        t += "</tr>";
        for (name, r) in regimes {
            let _ = write!(
                t,
                "<tr><td>{}</td><td>{:.1} %</td><td>{}</td>",
                esc(name),
                100.0 * r.fraction,
                g(r.cost)
            );
            for c in &channels {
                let _ = write!(t, "<td>{:.3e}</td>", r.channels.get(c).copied().unwrap_or(f64::NAN));
            }
            t += "</tr>";
        }
        t += "</table>";
        let bars: Vec<(String, f64)> = regimes.iter().map(|(n, r)| (n.clone(), r.cost)).collect();
        t += &bar_chart("error by regime (mean squared residual / noise variance, log scale)", &bars, true)?;
        self.section(&format!("Error by operating regime{suffix}"), t);
        Ok(())
    }

    pub fn add_candidates(
        &mut self,
        candidates: &[Candidate],
        verdict: &str,
        baseline_cost: f64,
        unit_of: &dyn Fn(&str) -> String,
    ) -> Result<(), String> {
        let mut t = format!(
            "<p>Verdict: <b class=\"verdict\">{}</b>{} (baseline cost {}; 1 = noise only).</p><table><tr><th>rank</th><th>candidate</th><th>kind</th><th>estimate</th><th>cost</th><th>explained</th><th>significant</th><th>cannot be told apart from</th><th>belongs to</th><th>outside its plausible range</th></tr>",
            esc(verdict),
            match candidates.iter().find(|c| c.name == verdict).map(|c| belongs_to(c.kind)) {
                Some(w) => format!(", a finding of the {w}"),
                None if verdict.contains(" | ") => {
                    ": a group of candidates the measured channels cannot tell apart".to_string()
                }
                None => String::new(),
            },
            g(baseline_cost)
        );
        for (i, c) in candidates.iter().enumerate() {
            let est: Vec<String> = c
                .estimate
                .iter()
                .map(|(k, v)| format!("{} = {}", esc(k), esc(&quantity(*v, &unit_of(k)))))
                .collect();
            let _ = write!(
                t,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.1} %</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                i + 1,
                esc(&c.name),
                c.kind,
                est.join(", "),
                g(c.cost),
                100.0 * c.explained,
                if c.significant { "yes" } else { "no" },
                esc(&c.confounded_with.join(", ")),
                belongs_to(c.kind),
                esc(&c.implausible.iter().map(|i| i.name.as_str()).collect::<Vec<_>>().join(", "))
            );
        }
        t += "</table>";
        // The verdict's own member (the first of a group) stands for it.
        let first = verdict.split(" | ").next().unwrap_or(verdict);
        if let Some(c) = candidates.iter().find(|c| c.name == first).filter(|c| !c.implausible.is_empty()) {
            t += "<p class=\"implausible\"><b>Implausible:</b> the verdict moves a parameter outside its \
                  plausible range, most likely compensating for something else (a law the library \
                  lacks, another cause); <code>eha improve</code> does not apply it.</p><ul>";
            for i in &c.implausible {
                let _ = write!(t, "<li>{}</li>", esc(&i.text()));
            }
            t += "</ul>";
        }
        let bars: Vec<(String, f64)> =
            candidates.iter().take(15).map(|c| (c.name.clone(), c.explained)).collect();
        t += &bar_chart("share of the residual above the noise each candidate explains", &bars, false)?;
        self.section("Candidate causes, best first", t);
        for c in candidates.iter().filter(|c| c.curve.is_some()) {
            let curve = c.curve.as_ref().expect("filtered");
            let mut h = format!(
                "<p>The curve <b>{}</b> over {}, fitted in place of {}: cost {} ({}).</p>",
                esc(&c.name),
                esc(&curve.x),
                esc(&curve.parametric_law),
                g(c.cost),
                if c.significant {
                    "it explains significantly more than the parametric law: the missing law is off the library"
                } else {
                    "not significantly better than the parametric law"
                }
            );
            h += &curve_chart(curve)?;
            self.section(&format!("Identified curve: {}", esc(&c.name)), h);
        }
        Ok(())
    }

    /// The error falling: cost per step, and per channel before and after.
    pub fn add_error_fall(
        &mut self,
        steps: &[(String, f64)],
        channels: &[(String, f64, f64)],
    ) -> Result<(), String> {
        let mut html = bar_chart("cost after each step (log scale; 1 = noise only)", steps, true)?;
        html += "<table><tr><th>channel</th><th>RMSE before</th><th>RMSE after</th><th>ratio</th></tr>";
        for (c, b, a) in channels {
            let _ = write!(
                html,
                "<tr><td>{}</td><td>{:.4e}</td><td>{:.4e}</td><td>{:.3}</td></tr>",
                esc(c),
                b,
                a,
                a / b
            );
        }
        html += "</table>";
        self.section("Error before and after", html);
        Ok(())
    }

    pub fn html(&self) -> String {
        let mut s = format!(
            "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title><style>body{{font-family:sans-serif;max-width:960px;margin:auto;padding:1em}}table{{border-collapse:collapse;margin:1em 0}}td,th{{border:1px solid #ccc;padding:3px 6px;font-size:13px}}h2{{border-bottom:1px solid #ddd}}svg{{display:block;margin:0.5em 0}}</style></head><body><h1>{}</h1><p>{}</p>",
            esc(&self.title),
            esc(&self.title),
            self.intro
        );
        for sec in &self.sections {
            let _ = write!(s, "<section><h2>{}</h2>{}</section>", esc(&sec.heading), sec.html);
        }
        s += "</body></html>\n";
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn charts_are_svg_with_their_labels() {
        let t: Vec<f64> = (0..100).map(|k| k as f64 * 0.01).collect();
        let y: Vec<f64> = t.iter().map(|v| v.sin()).collect();
        let svg = line_chart("p_A", "Pa", false, &t, &[("measured", MEASURED, &y)], &[(0.2, 0.3)]).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("measured") && svg.contains("p_A [bar]"),
            "{}",
            &svg[..200]
        );
        let bars = bar_chart("cost", &[("base".into(), 100.0), ("fit".into(), 1.0)], true).unwrap();
        assert!(bars.contains("<rect") && bars.contains("base"));
    }
}
