//! Curves as candidates: when the verdict is an effect whose law is a function of one port
//! quantity (a rod's friction over its speed, a shaft's torque loss over its speed, a leak over
//! its pressure difference), its family's table (`physics::table`, the library's
//! `friction_table`, `torque_loss_table`, `leak_table`) is fitted in its place, with knots over
//! the range the measurement covers. The table starts as the best parametric law (a least-squares
//! fit of the table to that law as it acted in the run), so the fit can only gain; when it gains
//! significantly, the missing law is off the library and the curve shows its shape.
//! A pump's or motor's torque loss is a curve of two quantities, its speed and its pressure load
//! (`<component>.dp`): its table is fitted over both, and shown as curves over speed at several
//! loads across the range the measurement covers.

use serde::Serialize;

use super::experiment::Kind as DataKind;
use super::fit::{FitResult, Stop};
use super::fmu::Fmu;
use super::fmu_info::{value_of, FmuInfo};
use super::problem::{Free, Problem};
use super::settings::{set, Settings};
use super::stats::f_quantile;
use crate::physics::effects::{find, Kind, Site, LIBRARY, TABLE_KNOTS};
use crate::physics::table;

/// The families with a table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// A force over the rod's speed (`<component>.v`).
    RodFriction,
    /// A torque over the shaft's speed (`<component>.speed`).
    ShaftTorque,
    /// A flow over the pressure difference across the component (two node pressures `<node>.p`).
    Leak,
}

impl Family {
    /// The family of a library effect, and its table's name.
    pub fn of(effect: &str) -> Option<(Family, &'static str)> {
        let e = LIBRARY[find(effect)?];
        if crate::physics::effects::TABLES.contains(&e.name) {
            return None;
        }
        match e.kind {
            Kind::Friction if e.sites.contains(&Site::Rod) => Some((Family::RodFriction, "friction_table")),
            Kind::Friction if e.sites.contains(&Site::Rotary) || e.sites.contains(&Site::UnitFriction) => {
                Some((Family::ShaftTorque, "torque_loss_table"))
            }
            Kind::Leakage if e.sites.contains(&Site::UnitLeak) || e.sites.contains(&Site::PistonLeak) => {
                Some((Family::Leak, "leak_table"))
            }
            _ => None,
        }
    }

    /// The table's parameter of the span of its knots, and of its sign smoothing (none for a leak).
    fn span_param(self) -> &'static str {
        match self {
            Family::RodFriction => "v_span",
            Family::ShaftTorque => "w_span",
            Family::Leak => "dp_span",
        }
    }

    fn smoothing_param(self) -> Option<&'static str> {
        match self {
            Family::RodFriction => Some("v_c"),
            Family::ShaftTorque => Some("w_c"),
            Family::Leak => None,
        }
    }

    fn magnitude_param(self) -> &'static str {
        match self {
            Family::RodFriction => "F_0",
            Family::ShaftTorque => "T_0",
            Family::Leak => "K",
        }
    }

    /// The load's name of a torque table on `component`, when the FMU publishes the unit's
    /// pressure rise and the table has a load curve.
    fn load_of<'a>(self, info: &'a FmuInfo, component: &str, table: &str) -> Option<&'a str> {
        if self != Family::ShaftTorque || info.var(&format!("{component}.{table}.r0")).is_none() {
            return None;
        }
        info.var(&format!("{component}.dp")).map(|v| v.name.as_str())
    }

    /// The curve's value with magnitude 1 and shapes `s` at `x`.
    fn law(self, s: &[f64], span: f64, smoothing: f64, x: f64) -> f64 {
        match self {
            Family::Leak => table::leak(s, span, x),
            _ => table::friction(s, span, smoothing, x),
        }
    }
}

/// The identified curve: the port quantity `x`, the law's output `y` (FMI names, or for a leak
/// the difference of two node pressures), and points [x, y, lo95, hi95] in SI, with the best
/// parametric law at the same x ([x, y], where the run covered it).
#[derive(Clone, Debug, Serialize)]
pub struct Curve {
    pub x: String,
    pub y: String,
    pub x_unit: String,
    pub y_unit: String,
    pub points: Vec<[f64; 4]>,
    pub parametric: Vec<[f64; 2]>,
    /// The parametric law the curve was compared with (the verdict).
    pub parametric_law: String,
    /// A curve of two quantities (a unit's torque loss over its speed and its load): the second
    /// one, `points` at its value `z_value` (the lowest load the run covers), and the curves at
    /// higher loads up to the largest the run covers.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z_unit: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z_value: Option<f64>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub slices: Vec<Slice>,
}

/// The curve at another value `z` of its second quantity: points [x, y, lo95, hi95] in SI.
#[derive(Clone, Debug, Serialize)]
pub struct Slice {
    pub z: f64,
    pub points: Vec<[f64; 4]>,
}

/// A fitted table and what it is compared with.
pub struct TableFit {
    /// The table effect (`<component>.<table>`).
    pub name: String,
    pub fit: FitResult,
    pub free: Vec<Free>,
    pub curve: Curve,
    /// Whether it explains significantly more than the parametric law (F test, 0.999).
    pub significant: bool,
}

/// A run's samples of a curve: the port quantity's name and values x, the law's output y, and
/// for a curve of two quantities the second one's name and values.
struct Samples {
    x_name: String,
    x: Vec<f64>,
    y: Vec<f64>,
    load: Option<(String, Vec<f64>)>,
}

/// The pair (x(t), y(t)) of a run under `settings`, every time-series file: the port quantity of
/// the family and the output of the effect `effect` (with `load`, that variable too). None when
/// the FMU does not publish them.
fn samples(
    problem: &Problem,
    settings: &Settings,
    component: &str,
    family: Family,
    effect: &str,
    load: Option<&str>,
) -> Result<Option<Samples>, String> {
    let info = problem.info;
    // The effect's own output: its force, torque or flow (`<effect>.F`, `.T`, `.q`).
    let Some(out) = output_of(effect).and_then(|n| info.var(&n)) else { return Ok(None) };
    let xs = port_quantities(info, component, family);
    if xs.is_empty() || (family == Family::Leak && xs.len() < 2) {
        return Ok(None);
    }
    let fmu = Fmu::load(problem.fmu_path)?;
    let mut vrs: Vec<u32> = xs.iter().map(|n| info.var(n).expect("listed").vr).collect();
    vrs.push(out.vr);
    if let Some(l) = load {
        vrs.push(info.var(l).expect("checked by load_of").vr);
    }
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); vrs.len()];
    for e in problem.experiments {
        if let DataKind::Series(s) = &e.kind {
            for row in fmu.run(settings, &s.grid, &vrs)? {
                for (c, v) in cols.iter_mut().zip(row) {
                    c.push(v);
                }
            }
        }
    }
    let load = load.map(|l| (l.to_string(), cols.pop().expect("the load")));
    let y = cols.pop().expect("the effect's output");
    if y.is_empty() {
        return Ok(None);
    }
    if family != Family::Leak {
        return Ok(Some(Samples { x_name: xs[0].to_string(), x: cols.remove(0), y, load }));
    }
    // The pair whose difference the leak follows best (a leak is monotone in its pressure
    // difference), oriented so that the flow rises with it.
    let mut best: Option<(f64, usize, usize)> = None;
    for i in 0..cols.len() {
        for j in 0..cols.len() {
            if i == j {
                continue;
            }
            let d: Vec<f64> = cols[i].iter().zip(&cols[j]).map(|(a, b)| a - b).collect();
            let r = correlation(&d, &y);
            if r > best.map_or(0.0, |b| b.0) {
                best = Some((r, i, j));
            }
        }
    }
    Ok(best.map(|(_, i, j)| {
        let d = cols[i].iter().zip(&cols[j]).map(|(a, b)| a - b).collect();
        Samples { x_name: format!("{} - {}", xs[i], xs[j]), x: d, y, load: None }
    }))
}

/// The variables the family's port quantity comes from, those the FMU publishes: the rod's or
/// shaft's speed, or every node's pressure (a leak's is the difference of two of them).
fn port_quantities<'a>(info: &'a FmuInfo, component: &str, family: Family) -> Vec<&'a str> {
    let own = |n: String| info.var(&n).map(|v| vec![v.name.as_str()]).unwrap_or_default();
    match family {
        Family::RodFriction => own(format!("{component}.v")),
        Family::ShaftTorque => own(format!("{component}.speed")),
        Family::Leak => info
            .variables
            .iter()
            .filter(|v| v.unit == "Pa" && v.name.ends_with(".p") && v.causality != "parameter")
            .map(|v| v.name.as_str())
            .collect(),
    }
}

/// The output variable of an effect `<component>.<law>`: `<component>.<law>.<output>`.
fn output_of(effect: &str) -> Option<String> {
    let (_, law) = effect.rsplit_once('.')?;
    Some(format!("{effect}.{}", LIBRARY[find(law)?].output))
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += (x - ma) * (y - mb);
        aa += (x - ma) * (x - ma);
        bb += (y - mb) * (y - mb);
    }
    if aa > 0.0 && bb > 0.0 {
        ab / (aa * bb).sqrt()
    } else {
        0.0
    }
}

/// The table's basis at x: the curve of unit shape k and magnitude 1, k = 0 .. KNOTS - 1; with
/// a load (|dp| / dp_span), the load curve's after them (the same times the load).
fn basis(family: Family, span: f64, smoothing: f64, x: f64, load: Option<f64>) -> Vec<f64> {
    let mut b = vec![0.0; TABLE_KNOTS * if load.is_some() { 2 } else { 1 }];
    for k in 0..TABLE_KNOTS {
        let mut e = [0.0; TABLE_KNOTS];
        e[k] = 1.0;
        b[k] = family.law(&e, span, smoothing, x);
        if let Some(l) = load {
            b[TABLE_KNOTS + k] = b[k] * l;
        }
    }
    b
}

/// Least-squares shapes (times the magnitude) of the table through the samples (x, y) (and the
/// loads relative to their span, for a curve of two quantities); a leak's slopes and a load
/// curve at least 0.
fn least_squares(
    family: Family,
    span: f64,
    smoothing: f64,
    x: &[f64],
    y: &[f64],
    load: Option<&[f64]>,
) -> Vec<f64> {
    let n = TABLE_KNOTS * if load.is_some() { 2 } else { 1 };
    let mut a = nalgebra::DMatrix::<f64>::zeros(n, n);
    let mut r = nalgebra::DVector::<f64>::zeros(n);
    for (i, (xv, yv)) in x.iter().zip(y).enumerate() {
        let b = basis(family, span, smoothing, *xv, load.map(|l| l[i]));
        for i in 0..n {
            r[i] += b[i] * yv;
            for j in 0..n {
                a[(i, j)] += b[i] * b[j];
            }
        }
    }
    // A knot the run never reaches has no data: a light ridge towards its neighbours keeps it
    // finite (1e-6 of the mean diagonal).
    let ridge = 1e-6 * (0..n).map(|i| a[(i, i)]).sum::<f64>() / n as f64;
    for i in 0..n {
        a[(i, i)] += ridge.max(1e-300);
    }
    let c = a.lu().solve(&r).map(|c| c.iter().copied().collect()).unwrap_or_else(|| vec![0.0; n]);
    match family {
        Family::Leak => c.into_iter().map(|v: f64| v.max(0.0)).collect(),
        _ => c
            .into_iter()
            .enumerate()
            .map(|(k, v): (usize, f64)| if k < TABLE_KNOTS { v } else { v.max(0.0) })
            .collect(),
    }
}

/// Fits the table of the verdict's family in place of the verdict `effect` (an effect that was
/// off, fitted to `verdict_cost` with `verdict_k` free parameters). None when the verdict has no
/// table family or the FMU carries no table for its component.
pub fn fit_table(
    problem: &Problem,
    effect: &str,
    verdict_settings: &Settings,
    verdict_cost: f64,
    verdict_k: usize,
    progress: &dyn Fn(&str),
) -> Result<Option<TableFit>, String> {
    let info: &FmuInfo = problem.info;
    let Some((component, law)) = effect.rsplit_once('.') else { return Ok(None) };
    let Some((family, table_name)) = Family::of(law) else { return Ok(None) };
    let name = format!("{component}.{table_name}");
    let Some(tab) = info.effects.iter().find(|e| e.name == name) else { return Ok(None) };
    let load_name = family.load_of(info, component, table_name);
    let Some(Samples { x_name, x: xs, y: ys, load }) =
        samples(problem, verdict_settings, component, family, effect, load_name)?
    else {
        return Ok(None);
    };
    // The knots over the range the run covers: the last at the largest |x|.
    let span = xs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if !(span > 0.0 && span.is_finite()) {
        return Ok(None);
    }
    let param = |p: &str| format!("{name}.{p}");
    let smoothing =
        family.smoothing_param().map_or(0.0, |p| value_of(info, &problem.base, &param(p)).unwrap_or(0.0));
    // A load's range: the loads relative to the largest the run covers, where the load curve
    // holds (a run at one load cannot tell the two curves apart: then the speed curve alone).
    let (lo_load, dp_span) = load.as_ref().map_or((0.0, 0.0), |(_, l)| {
        l.iter().fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(v.abs()), b.max(v.abs())))
    });
    let load = load.filter(|_| dp_span > 0.0 && dp_span.is_finite() && lo_load < 0.8 * dp_span);
    let rel: Option<Vec<f64>> = load.as_ref().map(|(_, l)| l.iter().map(|v| v.abs() / dp_span).collect());
    let n_shapes = TABLE_KNOTS * if load.is_some() { 2 } else { 1 };
    let c = least_squares(family, span, smoothing, &xs, &ys, rel.as_deref());
    let magnitude = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if !(magnitude > 0.0 && magnitude.is_finite()) {
        return Ok(None);
    }
    let shapes: Vec<f64> = c.iter().map(|v| (v / magnitude).max(0.0)).collect();
    let mut on = set(&problem.base, &tab.switch, 1.0);
    on = set(&on, &param(family.span_param()), span);
    on = set(&on, &param(family.magnitude_param()), magnitude);
    if load.is_some() {
        on = set(&on, &param("dp_span"), dp_span);
    }
    // The magnitude stays at its start: the shapes carry the curve (with it free too, the scale
    // would be had twice).
    let shape_names: Vec<String> = (0..TABLE_KNOTS)
        .map(|k| param(&format!("s{k}")))
        .chain((0..n_shapes - TABLE_KNOTS).map(|k| param(&format!("r{k}"))))
        .collect();
    let free: Vec<Free> = shape_names.iter().map(|n| problem.free(n)).collect::<Result<_, _>>()?;
    let over = match &load {
        Some((l, _)) => format!("{x_name} and {l}"),
        None => x_name.clone(),
    };
    progress(&format!("diagnose: fitting the curve {name} over {over} in place of {effect}"));
    let fit =
        problem.fit(&on, &problem.instruments, &free, &shapes, Stop { max_iter: 40, rel: 1e-6 }, None)?;

    // Significance against the parametric law: the extra parameters' F test with the degrees of
    // freedom there are (n over the residual's correlation time).
    let n = problem.flat_residual(&fit.prediction).len() as f64;
    let tau = problem.correlation_time(&fit.prediction);
    let k = n_shapes.saturating_sub(verdict_k).max(1) as f64;
    let dof = n / tau - n_shapes as f64;
    let significant = fit.cost < verdict_cost
        && (verdict_cost - fit.cost) / verdict_cost > 0.01
        && dof >= 1.0
        && ((verdict_cost - fit.cost) / k) / (fit.cost / dof) > f_quantile(0.999, k, dof);

    // The curve with its 95 % band from the shapes' Gauss-Newton covariance (as
    // `Problem::intervals`): y is linear in the shapes, so var y = g' C g with g the basis.
    let cov = fit.jtj.as_ref().filter(|_| dof >= 1.0).and_then(|j| j.clone().try_inverse()).map(|inv| {
        let s2 = fit.cost / (n - n_shapes as f64) * tau;
        inv * s2
    });
    let t = if dof >= 1.0 { f_quantile(0.95, 1.0, dof).sqrt() } else { f64::NAN };
    let mut grid: Vec<f64> = Vec::new();
    for k in 0..TABLE_KNOTS {
        let a = table::knot(k, TABLE_KNOTS, span);
        grid.push(a);
        if k + 1 < TABLE_KNOTS {
            grid.push(0.5 * (a + table::knot(k + 1, TABLE_KNOTS, span)));
        }
    }
    if family != Family::Leak {
        // Where the sign turns: a few smoothing lengths, inside the first segment.
        for m in [1.0, 3.0] {
            if m * smoothing < grid[1] {
                grid.push(m * smoothing);
            }
        }
    }
    grid.sort_by(f64::total_cmp);
    let x_all: Vec<f64> = grid.iter().rev().map(|x| -x).chain(grid.iter().copied().skip(1)).collect();
    let points_at = |l: Option<f64>| -> Vec<[f64; 4]> {
        x_all
            .iter()
            .map(|&x| {
                let b = basis(family, span, smoothing, x, l);
                let y: f64 = magnitude * b.iter().zip(&fit.values).map(|(b, s)| b * s).sum::<f64>();
                let half = cov.as_ref().map_or(f64::NAN, |c| {
                    let g = nalgebra::DVector::from_iterator(n_shapes, b.iter().map(|v| v * magnitude));
                    t * (g.transpose() * c * &g)[(0, 0)].max(0.0).sqrt()
                });
                [x, y, y - half, y + half]
            })
            .collect()
    };
    // Over two quantities: at four loads across the covered range, the lowest in `points`.
    let loads: Vec<f64> = match &load {
        Some(_) => (0..4).map(|i| lo_load + (dp_span - lo_load) * i as f64 / 3.0).collect(),
        None => Vec::new(),
    };
    let points = points_at(loads.first().map(|l| l / dp_span));
    let slices = loads.iter().skip(1).map(|&z| Slice { z, points: points_at(Some(z / dp_span)) }).collect();
    // The parametric law beside it: its mean output over the samples near each x.
    let width = 0.02 * span;
    let parametric = x_all
        .iter()
        .filter_map(|&x| {
            let near: Vec<f64> =
                xs.iter().zip(&ys).filter(|(xv, _)| (*xv - x).abs() <= width).map(|(_, y)| *y).collect();
            (!near.is_empty()).then(|| [x, near.iter().sum::<f64>() / near.len() as f64])
        })
        .collect();
    let y_name = output_of(&name).unwrap_or_else(|| name.clone());
    let y_unit = info.var(&y_name).map(|v| v.unit.clone()).unwrap_or_default();
    let x_unit = match family {
        Family::Leak => "Pa".to_string(),
        _ => info.var(&x_name).map(|v| v.unit.clone()).unwrap_or_default(),
    };
    let curve = Curve {
        x: x_name,
        y: y_name,
        x_unit,
        y_unit,
        points,
        parametric,
        parametric_law: effect.to_string(),
        z: load.as_ref().map(|(l, _)| l.clone()),
        z_unit: load.as_ref().map(|_| "Pa".to_string()),
        z_value: loads.first().copied(),
        slices,
    };
    Ok(Some(TableFit { name, fit, free, curve, significant }))
}

/// `settings` with the knots of the table `table` (`<component>.<table>`, enabled by `fit
/// --enable`) spread over the range a run under them covers, unless its span is given there:
/// the rod's or shaft's largest speed, for a leak the largest difference between node pressures.
pub fn place_knots(problem: &Problem, settings: &Settings, table: &str) -> Result<Settings, String> {
    let Some((component, law)) = table.rsplit_once('.') else { return Ok(settings.clone()) };
    let family = match law {
        "friction_table" => Family::RodFriction,
        "torque_loss_table" => Family::ShaftTorque,
        "leak_table" => Family::Leak,
        _ => return Ok(settings.clone()),
    };
    let span_name = format!("{table}.{}", family.span_param());
    if settings.iter().any(|(n, _)| *n == span_name) || problem.info.var(&span_name).is_none() {
        return Ok(settings.clone());
    }
    let info = problem.info;
    let vrs: Vec<u32> =
        port_quantities(info, component, family).iter().filter_map(|n| info.var(n)).map(|v| v.vr).collect();
    if vrs.is_empty() {
        return Ok(settings.clone());
    }
    // A torque table's load curve holds at the largest load (a unit's pressure rise) too.
    let load_span = format!("{table}.dp_span");
    let load = family
        .load_of(info, component, law)
        .filter(|_| !settings.iter().any(|(n, _)| *n == load_span))
        .and_then(|l| info.var(l))
        .map(|v| v.vr);
    let fmu = Fmu::load(problem.fmu_path)?;
    let (mut span, mut dp_span) = (0.0f64, 0.0f64);
    let all: Vec<u32> = vrs.iter().copied().chain(load).collect();
    for e in problem.experiments {
        if let DataKind::Series(s) = &e.kind {
            for mut row in fmu.run(settings, &s.grid, &all)? {
                if load.is_some() {
                    dp_span = dp_span.max(row.pop().expect("the load").abs());
                }
                let (lo, hi) =
                    row.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
                span = span.max(if family == Family::Leak { hi - lo } else { lo.abs().max(hi.abs()) });
            }
        }
    }
    let mut out =
        if span > 0.0 && span.is_finite() { set(settings, &span_name, span) } else { settings.clone() };
    if dp_span > 0.0 && dp_span.is_finite() {
        out = set(&out, &load_span, dp_span);
    }
    Ok(out)
}

/// The factor from SI to the unit engineers read, and its name, for a curve's axes (no curve's
/// axis has an offset: speeds, pressures, flows, forces and torques).
pub fn display(si: &str) -> (f64, &'static str) {
    let s = crate::meta::units::shown(si);
    (s.per_si, s.unit)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn families_of_the_library() {
        assert_eq!(Family::of("friction_coulomb"), Some((Family::RodFriction, "friction_table")));
        assert_eq!(Family::of("friction_pressure"), Some((Family::RodFriction, "friction_table")));
        assert_eq!(Family::of("torque_coulomb"), Some((Family::ShaftTorque, "torque_loss_table")));
        assert_eq!(Family::of("leak_laminar"), Some((Family::Leak, "leak_table")));
        assert_eq!(Family::of("leak_internal"), Some((Family::Leak, "leak_table")));
        // No table of their own: a rod seal's leak to the outside, a wall's compliance, a table.
        assert_eq!(Family::of("leak_rod_seal"), None);
        assert_eq!(Family::of("wall_compliance"), None);
        assert_eq!(Family::of("friction_table"), None);
        assert_eq!(Family::of("no_such_law"), None);
    }

    #[test]
    fn the_least_squares_start_reproduces_a_law_the_table_can_hold() {
        // A Coulomb friction of 300 N smoothed as the table smooths (v_c 1 mm/s) is the flat
        // table: every shape 300 N.
        let span = 0.05;
        let x: Vec<f64> = (-500..=500).map(|i| span * i as f64 / 500.0).collect();
        let y: Vec<f64> = x.iter().map(|v| 300.0 * (v / 1e-3).tanh()).collect();
        let c = least_squares(Family::RodFriction, span, 1e-3, &x, &y, None);
        // Within 2e-3 of the law: the light ridge of `least_squares` pulls a little (most at the
        // first knot, whose basis covers the fewest samples).
        assert!(c.iter().all(|v| (v - 300.0).abs() < 2e-3 * 300.0), "{c:?}");
        // A laminar leak is the table of equal slopes.
        let dp: Vec<f64> = (-200..=200).map(|i| 2e7 * i as f64 / 200.0).collect();
        let q: Vec<f64> = dp.iter().map(|p| 2e-12 * p).collect();
        let c = least_squares(Family::Leak, 2e7, 0.0, &dp, &q, None);
        assert!(c.iter().all(|v| (v - 2e-12).abs() < 2e-3 * 2e-12), "{c:?}");
        // A torque of 0.5 N m plus 0.02 N m per MPa of load at every speed: the speed curve flat
        // at 0.5, the load curve flat at 0.02 x 20 (its value at the 20 MPa span).
        let (mut w, mut load, mut t) = (Vec::new(), Vec::new(), Vec::new());
        for i in -100..=100 {
            for j in 0..=10 {
                let (wi, l) = (3.0 * i as f64, j as f64 / 10.0);
                w.push(wi);
                load.push(l);
                t.push((wi / 1.0).tanh() * (0.5 + 0.4 * l));
            }
        }
        let c = least_squares(Family::ShaftTorque, 300.0, 1.0, &w, &t, Some(&load));
        assert_eq!(c.len(), 2 * TABLE_KNOTS);
        assert!(c[..TABLE_KNOTS].iter().all(|v| (v - 0.5).abs() < 5e-3), "{c:?}");
        assert!(c[TABLE_KNOTS..].iter().all(|v| (v - 0.4).abs() < 5e-3), "{c:?}");
    }
}
