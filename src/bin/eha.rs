//! `eha`: compare an EHA FMU with measurements, see where it fails, learn which effect is missing,
//! fit it, and watch the error fall. Machine output (`--json`) goes to stdout alone; progress and
//! errors go to stderr. Nothing is written when a command fails.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use serde_json::{json, Value};

use eha::tools::compare::{compare, Comparison, Detail};
use eha::tools::curve::{display as curve_display, place_knots, Curve};
use eha::tools::data::Table;
use eha::tools::diagnosis::{belongs_to, diagnose, is_table, Diagnosis, Options};
use eha::tools::experiment::{parse_pairs, remap, Experiment, Options as BindOptions};
use eha::tools::fit::fit_named;
use eha::tools::fmu::{Fmu, InputSeries};
use eha::tools::fmu_info::{settings_json, FmuInfo, VarKind};
use eha::tools::format::{difference, esc, g, quantity};
use eha::tools::improve::{improve, Setup};
use eha::tools::plausible::{parse_range, Implausible};
use eha::tools::pool::default_workers;
use eha::tools::problem::{stated_ranges, Problem, Summary};
use eha::tools::report::Report;
use eha::tools::sensors::SensorName;
use eha::tools::settings::{set, set_all, Settings};
use eha::tools::{output::Pending, synth, write_fmu};

#[derive(Parser)]
#[command(
    name = "eha",
    version,
    about = "Compare an EHA FMU with measurements, diagnose the missing effect, fit it"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Args, Clone)]
struct Common {
    /// The FMU (FMI 2.0 Co-Simulation).
    #[arg(long)]
    fmu: PathBuf,
    /// Start value of the model as it stands, NAME=VALUE (repeatable; Booleans true/false).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Machine-readable output on stdout (nothing else is printed there).
    #[arg(long)]
    json: bool,
    /// Write a self-contained HTML report.
    #[arg(long, value_name = "R.html")]
    report: Option<PathBuf>,
    /// Communication step, s (default: the data's own sampling when uniform, else 1 ms).
    #[arg(long)]
    step: Option<f64>,
    /// Parallel FMU instances (default: the number of cores).
    #[arg(long)]
    workers: Option<usize>,
    /// Sensor noise (one sigma) of a measured column, COL=VALUE (repeatable; over the data's
    /// `# sigma:` comment and the estimate or assumption).
    #[arg(long = "sigma", value_name = "COL=VALUE")]
    sigma: Vec<String>,
    /// Steady-state experiments: the longest simulated time a point may take to settle, s.
    #[arg(long, default_value_t = 60.0)]
    settle_time: f64,
    /// A known sensor parameter, NAME=VALUE (repeatable): sensor.<CH>.offset|gain|tau or
    /// sensor.delay, @N for file N only; SI units. Over the data's `# sensor:` lines.
    #[arg(long = "sensor", value_name = "NAME=VALUE")]
    sensor: Vec<String>,
    /// One instrument for every data file (default: each file has its own sensors).
    #[arg(long)]
    shared_sensors: bool,
    /// The plausible range of a plant parameter, NAME=LO:HI in SI (repeatable; either side may
    /// be empty; over the data's `# plausible:` lines and the range by kind, docs/diagnosis.md).
    #[arg(long = "plausible", value_name = "NAME=LO:HI")]
    plausible: Vec<String>,
    /// A data column under its own name, FMU_NAME=COLUMN (repeatable; over `# columns:`).
    #[arg(long = "column", value_name = "FMU_NAME=COLUMN")]
    column: Vec<String>,
    /// The unit of a data column, COLUMN=UNIT (repeatable; over `# units:`): bar, mbar, kPa, MPa,
    /// psi, mm, um, mm/s, deg, rpm, l/min, kN, N m, degC, ms and the SI units.
    #[arg(long = "unit", value_name = "COLUMN=UNIT")]
    unit: Vec<String>,
}

#[derive(Subcommand)]
enum Command {
    /// Run the FMU on the inputs of a CSV and write its outputs.
    Simulate {
        #[command(flatten)]
        common: Common,
        /// CSV with `time` and the FMU's inputs (other columns are ignored).
        #[arg(long, alias = "data")]
        input: PathBuf,
        #[arg(long)]
        out: PathBuf,
    },
    /// Error per channel, by operating regime, and the windows where the model fails most.
    Compare {
        #[command(flatten)]
        common: Common,
        /// Measurement file (repeatable: the plant is shared, the sensors are per file unless
        /// --shared-sensors).
        #[arg(long, required = true)]
        data: Vec<PathBuf>,
    },
    /// Rank the candidate causes of the misfit and name the verdict.
    Diagnose {
        #[command(flatten)]
        common: Common,
        /// Measurement file (repeatable: the plant is shared, the sensors are per file unless
        /// --shared-sensors).
        #[arg(long, required = true)]
        data: Vec<PathBuf>,
    },
    /// Fit the parameters of effects and plant (bounded Levenberg-Marquardt).
    Fit {
        #[command(flatten)]
        common: Common,
        /// Measurement file (repeatable: the plant is shared, the sensors are per file unless
        /// --shared-sensors).
        #[arg(long, required = true)]
        data: Vec<PathBuf>,
        /// Effect to switch on; its parameters are estimated (repeatable).
        #[arg(long)]
        enable: Vec<String>,
        /// Plant or effect parameter to estimate (repeatable).
        #[arg(long)]
        free: Vec<String>,
        /// Write a new FMU whose start values are the fitted ones.
        #[arg(long, value_name = "OUT.fmu")]
        write_fmu: Option<PathBuf>,
    },
    /// Diagnose, fit the verdict, repeat until the verdict is none.
    Improve {
        #[command(flatten)]
        common: Common,
        /// Measurement file (repeatable: the plant is shared, the sensors are per file unless
        /// --shared-sensors).
        #[arg(long, required = true)]
        data: Vec<PathBuf>,
        #[arg(long, default_value_t = 4)]
        max_rounds: usize,
        #[arg(long, value_name = "OUT.fmu")]
        write_fmu: Option<PathBuf>,
    },
    /// Generate a synthetic measurement of any FMU: a truth, the user's cycle (--input) or an
    /// excitation of its own, white sensor noise (--sigma CH=VALUE; default by unit, see
    /// docs/diagnosis.md).
    Synth {
        #[command(flatten)]
        common: Common,
        /// The truth: start values on top of the FMU's defaults (NAME=VALUE, repeatable).
        #[arg(long = "truth", value_name = "NAME=VALUE")]
        truth: Vec<String>,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Length of the own excitation, s (default 20; not with --input).
        #[arg(long)]
        duration: Option<f64>,
        /// Replay this cycle: `time` and the FMU's inputs by name (an input without a column is
        /// held at its start value); its time grid is the measurement's.
        #[arg(long, value_name = "FILE")]
        input: Option<PathBuf>,
        /// An output to measure (repeatable; default: the rig's usual channels, see
        /// docs/diagnosis.md).
        #[arg(long = "measure", value_name = "OUTPUT")]
        measure: Vec<String>,
        /// The range an input of the own excitation moves in, INPUT=LO:HI, SI (repeatable).
        #[arg(long = "range", value_name = "INPUT=LO:HI")]
        range: Vec<String>,
        #[arg(long)]
        out: PathBuf,
    },
    /// Generate an FMU from a plant description (TOML), without compiling anything.
    Build {
        /// The plant description (see docs/descriptions.md).
        #[arg(long)]
        config: PathBuf,
        #[arg(long, value_name = "OUT.fmu")]
        out: PathBuf,
    },
}

/// Progress of long work, on stderr (stdout is kept for --json).
fn progress() -> impl Fn(&str) {
    |m: &str| eprintln!("{m}")
}

/// Parses NAME=VALUE against the FMU's variables.
fn parse_settings(info: &FmuInfo, items: &[String], flag: &str) -> Result<Settings, String> {
    let mut out = Settings::new();
    for item in items {
        let (name, value) =
            item.split_once('=').ok_or_else(|| format!("{flag} {item}: expected NAME=VALUE"))?;
        let (name, value) = (name.trim(), value.trim());
        let var =
            info.var(name).ok_or_else(|| format!("{flag} {name}: the FMU has no variable of that name"))?;
        if var.causality != "parameter" {
            return Err(format!("{flag} {name}: is an {}, only parameters can be set", var.causality));
        }
        let v = match var.kind {
            VarKind::Boolean => match value {
                "true" | "1" => 1.0,
                "false" | "0" => 0.0,
                _ => return Err(format!("{flag} {name}={value}: a Boolean is true or false")),
            },
            VarKind::Real => {
                let v: f64 = value.parse().map_err(|_| format!("{flag} {name}={value}: not a number"))?;
                if !v.is_finite() {
                    return Err(format!("{flag} {name}={value}: not a finite number"));
                }
                v
            }
        };
        if var.min.is_some_and(|m| v < m) || var.max.is_some_and(|m| v > m) {
            return Err(format!(
                "{flag} {name}={value}: outside the admissible range [{:?}, {:?}]",
                var.min, var.max
            ));
        }
        out = set(&out, name, v);
    }
    Ok(out)
}

struct Loaded {
    info: FmuInfo,
    base: Settings,
    experiments: Vec<Experiment>,
}

/// NAME=VALUE items of an option, as (name, value) text.
fn option_pairs(items: &[String], flag: &str) -> Result<Vec<(String, String)>, String> {
    items
        .iter()
        .map(|item| match item.split_once('=') {
            Some((a, b)) if !a.trim().is_empty() && !b.trim().is_empty() => {
                Ok((a.trim().to_string(), b.trim().to_string()))
            }
            _ => Err(format!("{flag} {item}: expected NAME=VALUE")),
        })
        .collect()
}

fn load(common: &Common, data: &[PathBuf]) -> Result<Loaded, String> {
    let fmu = Fmu::load(&common.fmu)?;
    let base = parse_settings(&fmu.info, &common.set, "--set")?;
    let mut sigma = Vec::new();
    for item in &common.sigma {
        for pair in parse_pairs(item) {
            let (name, value, _) = pair.map_err(|(_, m)| format!("--sigma {item}: {m}"))?;
            sigma.push((name, value));
        }
    }
    let opts = BindOptions {
        step: common.step,
        columns: option_pairs(&common.column, "--column")?,
        units: option_pairs(&common.unit, "--unit")?,
        sigma,
        settle_time: common.settle_time,
    };
    let mut experiments = Vec::new();
    for path in data {
        let table = Table::read(path).map_err(|e| e.to_string())?;
        experiments.push(Experiment::bind(path, &table, &fmu.info, &opts).map_err(|e| e.to_string())?);
    }
    Ok(Loaded { info: fmu.info, base, experiments })
}

/// The files, for titles.
fn files_text(data: &[PathBuf]) -> String {
    data.iter().map(|d| d.display().to_string()).collect::<Vec<_>>().join(", ")
}

fn summary_json(s: &Summary) -> Value {
    serde_json::to_value(s).expect("serializable")
}

fn print_summary(label: &str, s: &Summary) {
    eprintln!("{label}: cost {} (1 = noise only)", g(s.cost));
    for (name, c) in &s.channels {
        eprintln!(
            "  {name:<14} RMSE {:<14} NRMSE {:<10} max {:<14} bias {}",
            difference(c.rmse, &c.unit),
            g(c.nrmse),
            difference(c.max_error, &c.unit),
            difference(c.bias, &c.unit)
        );
    }
}

fn emit(json: bool, value: &Value) {
    if json {
        println!("{}", serde_json::to_string_pretty(value).expect("serializable"));
    }
}

/// The options of the measurement model, refused where there is no measurement.
fn no_sensors(common: &Common, command: &str) -> Result<(), String> {
    if !common.sensor.is_empty() || common.shared_sensors {
        return Err(format!(
            "{command}: --sensor and --shared-sensors apply to compare, diagnose, fit and improve"
        ));
    }
    if !common.plausible.is_empty() {
        return Err(format!("{command}: --plausible applies to compare, diagnose, fit and improve"));
    }
    Ok(())
}

fn run_simulate(common: &Common, input: &Path, out: &Path) -> Result<(), String> {
    no_sensors(common, "simulate")?;
    let fmu = Fmu::load(&common.fmu)?;
    let settings = parse_settings(&fmu.info, &common.set, "--set")?;
    let table = Table::read(input).map_err(|e| e.to_string())?;
    // A DAQ's own column names and units, as for a measurement.
    let opts = BindOptions {
        columns: option_pairs(&common.column, "--column")?,
        units: option_pairs(&common.unit, "--unit")?,
        ..BindOptions::default()
    };
    let table = remap(input, &table, &fmu.info, &opts).map_err(|e| e.to_string())?;
    let tcol = table
        .column("time")
        .ok_or_else(|| format!("{}:{}:0: no \"time\" column", input.display(), table.header_line))?;
    let inputs = fmu.info.inputs();
    let mut names = Vec::new();
    let mut cols = Vec::new();
    for i in &inputs {
        let c = table.column(&i.name).ok_or_else(|| {
            format!(
                "{}:{}:0: the FMU's input \"{}\" has no column",
                input.display(),
                table.header_line,
                i.name
            )
        })?;
        names.push(i.name.clone());
        cols.push(c);
    }
    let times: Vec<f64> = table.rows.iter().map(|r| r[tcol]).collect();
    for k in 1..times.len() {
        if times[k] <= times[k - 1] {
            return Err(format!(
                "{}:{}:{}: time does not increase",
                input.display(),
                table.row_lines[k],
                tcol + 1
            ));
        }
    }
    let series = InputSeries {
        times: times.clone(),
        names,
        values: table.rows.iter().map(|r| cols.iter().map(|c| r[*c]).collect()).collect(),
    };
    let outputs: Vec<_> = fmu.info.outputs().into_iter().filter(|v| v.kind == VarKind::Real).collect();
    let vrs: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
    let y = fmu.run(&settings, &series, &vrs)?;
    let mut text = String::from("time");
    for n in series.names.iter().chain(outputs.iter().map(|v| &v.name)) {
        text += ",";
        text += n;
    }
    text.push('\n');
    for k in 0..times.len() {
        text += &format!("{:?}", times[k]);
        for v in series.values[k].iter().chain(&y[k]) {
            text += &format!(",{v:?}");
        }
        text.push('\n');
    }
    let mut pending = Pending::new();
    pending.stage(out, &encode_for(out, &text)?)?;
    if let Some(r) = &common.report {
        let mut rep = Report {
            title: format!("eha simulate: {}", input.display()),
            intro: format!("FMU {}", common.fmu.display()),
            ..Default::default()
        };
        let series: Vec<(String, String, Vec<f64>)> = outputs
            .iter()
            .enumerate()
            .take(8)
            .map(|(j, v)| (v.name.clone(), v.unit.clone(), y.iter().map(|r| r[j]).collect()))
            .collect();
        rep.add_series("Simulated outputs", "model", eha::tools::report::BEFORE, &times, &series)?;
        pending.stage(r, rep.html().as_bytes())?;
    }
    pending.commit()?;
    emit(
        common.json,
        &json!({"out": out, "rows": times.len(), "outputs": outputs.iter().map(|v| &v.name).collect::<Vec<_>>()}),
    );
    if !common.json {
        eprintln!("wrote {} rows of {} outputs to {}", times.len(), outputs.len(), out.display());
    }
    Ok(())
}

/// What every problem of this command shares: the FMU, the data, the instruments as given.
fn setup<'a>(l: &'a Loaded, common: &'a Common) -> Result<Setup<'a>, String> {
    let mut given_sensors = Vec::new();
    for (name, value) in option_pairs(&common.sensor, "--sensor")? {
        let full = if name.starts_with("sensor.") { name.clone() } else { format!("sensor.{name}") };
        let s = SensorName::parse(&full).map_err(|e| format!("--sensor {e}"))?;
        let v: f64 = value
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| format!("--sensor {name}={value}: not a number"))?;
        given_sensors.push((s, v));
    }
    let mut plausible = stated_ranges(&l.info, &l.base, &l.experiments);
    for (name, value) in option_pairs(&common.plausible, "--plausible")? {
        match l.info.var(&name) {
            Some(v) if v.causality == "parameter" && v.kind == VarKind::Real => {}
            _ => {
                return Err(format!("--plausible {name}={value}: the FMU has no real parameter of that name"))
            }
        }
        let (lo, hi) = parse_range(&value).map_err(|m| format!("--plausible {name}={value}: {m}"))?;
        plausible.state(&l.info, &l.base, &name, lo, hi, "--plausible");
    }
    Ok(Setup {
        fmu_path: &common.fmu,
        info: &l.info,
        experiments: &l.experiments,
        workers: common.workers.unwrap_or_else(default_workers),
        shared_sensors: common.shared_sensors,
        given_sensors,
        plausible: Some(plausible),
    })
}

fn problem<'a>(l: &'a Loaded, common: &'a Common) -> Result<Problem<'a>, String> {
    setup(l, common)?.problem(&l.base, None)
}

fn run_compare(common: &Common, data: &[PathBuf]) -> Result<(), String> {
    let l = load(common, data)?;
    let p = problem(&l, common)?;
    let c = compare(&p, &l.base, &p.instruments)?;
    let mut pending = Pending::new();
    if let Some(r) = &common.report {
        let mut rep = Report {
            title: format!("eha compare: {}", files_text(data)),
            intro: format!("FMU {}", common.fmu.display()),
            ..Default::default()
        };
        rep.add_measurement(&l.experiments, &c.prediction, None, &c)?;
        pending.stage(r, rep.html().as_bytes())?;
    }
    pending.commit()?;
    emit(common.json, &serde_json::to_value(&c).expect("serializable"));
    if !common.json {
        print_comparison(&c);
    }
    Ok(())
}

fn print_comparison(c: &Comparison) {
    for (f, detail) in c.details.iter().enumerate() {
        if c.details.len() > 1 {
            let s = &c.summary.files[f];
            eprintln!("file {}: {} (cost {})", f + 1, s.file, g(s.cost));
        }
        print_detail(c, detail);
    }
}

fn print_detail(c: &Comparison, detail: &Detail) {
    match detail {
        Detail::Series { regimes, worst_windows } => {
            print_summary("model vs measurement", &c.summary);
            eprintln!("error by regime (cost, 1 = noise only):");
            for (n, r) in regimes {
                eprintln!("  {n:<18} {:>5.1} % of samples, cost {}", 100.0 * r.fraction, g(r.cost));
            }
            eprintln!("largest residual:");
            for w in worst_windows {
                eprintln!("  {:.3}-{:.3} s  score {}  ({})", w.start, w.end, g(w.score), w.channel);
            }
        }
        Detail::Steady { points } => {
            print_summary(
                &format!("model vs measurement at {} steady-state points", points.len()),
                &c.summary,
            );
            let unit = |n: &str| c.units.get(n).map_or("", String::as_str);
            eprintln!("noise (1 sigma):");
            for (n, s) in &c.noise {
                eprintln!(
                    "  {n:<14} {:<14} {}",
                    difference(*s, unit(n)),
                    c.noise_basis.get(n).map_or("", String::as_str)
                );
            }
            eprintln!("points (line, set values; measured, simulated, error = simulated - measured):");
            for p in points {
                let set: Vec<String> =
                    p.inputs.iter().map(|(n, v)| format!("{n}={}", quantity(*v, unit(n)))).collect();
                eprintln!("  line {:<5} {}", p.line, set.join(" "));
                for (n, m) in &p.measured {
                    eprintln!(
                        "    {n:<14} {:<14} {:<14} {}",
                        quantity(*m, unit(n)),
                        quantity(p.simulated[n], unit(n)),
                        difference(p.error[n], unit(n))
                    );
                }
            }
        }
    }
}

fn diagnosis_json(d: &Diagnosis) -> Value {
    serde_json::to_value(d).expect("serializable")
}

fn print_diagnosis(d: &Diagnosis, unit_of: &dyn Fn(&str) -> String) {
    eprintln!("baseline cost {} (1 = noise only); candidates, best first:", g(d.baseline.cost));
    for c in d.candidates.iter().take(8) {
        let est: Vec<String> =
            c.estimate.iter().map(|(k, v)| format!("{k}={}", quantity(*v, &unit_of(k)))).collect();
        eprintln!(
            "  {:<28} {:<10} cost {:<10} explained {:>5.1} %  {}  {}{}",
            c.name,
            belongs_to(c.kind),
            g(c.cost),
            100.0 * c.explained,
            if c.significant { "significant    " } else { "not significant" },
            est.join(" "),
            if c.confounded_with.is_empty() {
                String::new()
            } else {
                format!("  (confounded with {})", c.confounded_with.join(", "))
            }
        );
    }
    match d.verdict_belongs_to {
        "none" => eprintln!("verdict: none"),
        w if d.verdict_group.len() > 1 => eprintln!(
            "verdict: {} (a finding of the {w}; the measured channels cannot tell these apart, \
             {} stands for them in the fit)",
            d.verdict, d.verdict_fitted
        ),
        w => eprintln!("verdict: {} (a finding of the {w})", d.verdict),
    }
    print_implausible(&d.verdict_implausible, "the verdict", "improve does not apply it");
    for c in d.candidates.iter().filter(|c| c.curve.is_some()) {
        print_curve(c.curve.as_ref().expect("filtered"), c.significant, d.verdict == c.name);
    }
}

/// The identified curve beside the parametric law, on the positive side (the curve is odd), in
/// the units engineers read.
fn print_curve(c: &Curve, significant: bool, verdict: bool) {
    let (fx, ux) = curve_display(&c.x_unit);
    let (fy, uy) = curve_display(&c.y_unit);
    eprintln!(
        "curve {} over {} ({}; {}):",
        c.y,
        c.x,
        if significant {
            format!("explains significantly more than {}", c.parametric_law)
        } else {
            format!("not significantly better than {}", c.parametric_law)
        },
        if verdict { "the verdict" } else { "the verdict stays the parametric law" }
    );
    eprintln!(
        "  {:>12} {:>12} {:>25} {:>12}",
        format!("[{ux}]"),
        format!("[{uy}]"),
        "95 %",
        c.parametric_law.rsplit('.').next().unwrap_or("")
    );
    // A curve of two quantities: one table per load, the parametric law (as it acted over all
    // loads) beside the first.
    let (fz, uz) = curve_display(c.z_unit.as_deref().unwrap_or(""));
    let at = |z: f64| eprintln!("  at {} = {} {uz}:", c.z.as_deref().unwrap_or(""), g(z * fz));
    if let Some(z) = c.z_value {
        at(z);
    }
    for p in c.points.iter().filter(|p| p[0] >= 0.0) {
        let par = c.parametric.iter().find(|q| q[0] == p[0]).map_or(String::from("-"), |q| g(q[1] * fy));
        eprintln!(
            "  {:>12} {:>12} {:>12} .. {:<10} {:>12}",
            g(p[0] * fx),
            g(p[1] * fy),
            g(p[2] * fy),
            g(p[3] * fy),
            par
        );
    }
    for s in &c.slices {
        at(s.z);
        for p in s.points.iter().filter(|p| p[0] >= 0.0) {
            eprintln!(
                "  {:>12} {:>12} {:>12} .. {:<10}",
                g(p[0] * fx),
                g(p[1] * fy),
                g(p[2] * fy),
                g(p[3] * fy)
            );
        }
    }
}

/// The changes outside their plausible range, and what they most likely mean.
fn print_implausible(items: &[Implausible], what: &str, then: &str) {
    if items.is_empty() {
        return;
    }
    eprintln!(
        "implausible: {what} moves {} outside its plausible range, most likely compensating for \
         something else (a law the library lacks, another cause); {then}:",
        if items.len() == 1 { "a parameter" } else { "parameters" }
    );
    for i in items {
        eprintln!("  {}", i.text());
    }
}

fn run_diagnose(common: &Common, data: &[PathBuf]) -> Result<(), String> {
    let l = load(common, data)?;
    // The numerical error's reference run goes into diagnose's batch of probes.
    let mut p = setup(&l, common)?.problem_deferred(&l.base, None)?;
    let prog = progress();
    let d = diagnose(&mut p, &Options::default(), &prog)?;
    let mut pending = Pending::new();
    if let Some(r) = &common.report {
        let c = compare(&p, &l.base, &p.instruments)?;
        let mut rep = Report {
            title: format!("eha diagnose: {}", files_text(data)),
            intro: format!("FMU {}; verdict <b>{}</b>", common.fmu.display(), d.verdict),
            ..Default::default()
        };
        rep.add_measurement(&l.experiments, &d.baseline_prediction, d.verdict_prediction.as_ref(), &c)?;
        rep.add_candidates(&d.candidates, &d.verdict, d.baseline.cost, &|n| p.unit_of(n))?;
        if let Some(vp) = &d.verdict_prediction {
            let after = p.summary(vp);
            rep.add_error_fall(
                &[
                    ("model as it stands".into(), d.baseline.cost),
                    (format!("with {}", d.verdict), after.cost),
                ],
                &channel_pairs(&d.baseline, &after),
            )?;
        }
        pending.stage(r, rep.html().as_bytes())?;
    }
    pending.commit()?;
    emit(common.json, &diagnosis_json(&d));
    if !common.json {
        print_diagnosis(&d, &|n| p.unit_of(n));
    }
    Ok(())
}

fn channel_pairs(before: &Summary, after: &Summary) -> Vec<(String, f64, f64)> {
    before
        .channels
        .iter()
        .map(|(n, b)| (n.clone(), b.rmse, after.channels.get(n).map(|a| a.rmse).unwrap_or(f64::NAN)))
        .collect()
}

fn list_or_none(items: &[String]) -> String {
    if items.is_empty() {
        "none".into()
    } else {
        items.join(", ")
    }
}

fn booleans(info: &FmuInfo, s: &Settings) -> Vec<String> {
    s.iter()
        .filter(|(n, _)| info.var(n).is_some_and(|v| v.kind == VarKind::Boolean))
        .map(|(n, _)| n.clone())
        .collect()
}

fn run_fit(
    common: &Common,
    data: &[PathBuf],
    enable: &[String],
    free: &[String],
    out: Option<&Path>,
) -> Result<(), String> {
    let l = load(common, data)?;
    let p = problem(&l, common)?;
    let prog = progress();
    // A table's knots go over the range the measurement covers, unless given with --set.
    let mut start = l.base.clone();
    for e in enable.iter().filter(|e| is_table(e)) {
        start = place_knots(&p, &start, e)?;
    }
    let f = fit_named(&p, &start, &p.instruments, enable, free, &prog)?;
    let mut pending = Pending::new();
    if let Some(o) = out {
        pending.stage(
            o,
            &write_fmu::fmu_with_start_values(&common.fmu, &f.settings, &booleans(&l.info, &f.settings))?,
        )?;
    }
    if let Some(r) = &common.report {
        let c = compare(&p, &f.settings, &f.instruments)?;
        let mut rep = Report {
            title: format!("eha fit: {}", files_text(data)),
            intro: format!("FMU {}", common.fmu.display()),
            ..Default::default()
        };
        rep.add_measurement(&l.experiments, &f.before_prediction, Some(&f.after_prediction), &c)?;
        rep.add_error_fall(
            &[("before".into(), f.before.cost), ("after fit".into(), f.after.cost)],
            &channel_pairs(&f.before, &f.after),
        )?;
        pending.stage(r, rep.html().as_bytes())?;
    }
    pending.commit()?;
    // What the user asked to fit is fitted; a change outside its plausible range is said.
    let implausible = p.plausible.check(f.parameters.iter().map(|q| (&q.name, &q.value)));
    let value = json!({
        "before": summary_json(&f.before),
        "after": summary_json(&f.after),
        "noise": p.noise(),
        "noise_basis": p.noise_basis(),
        "parameters": f.parameters,
        "start_values": settings_json(&l.info, &f.settings),
        "sensors": p.sensors_json(&f.instruments),
        "implausible": implausible,
        "shooting": f.shooting,
    });
    emit(common.json, &value);
    if !common.json {
        print_summary("before", &f.before);
        if let Some(ms) = &f.shooting {
            eprintln!(
                "multiple shooting: the model restarted from the measured states in {} of {} segments \
                 (the others restart into an oscillation or an event their restart's noise decides); \
                 the whole record run once from its start has cost {:.4}",
                ms.compared, ms.segments, ms.single_shooting.cost
            );
            print_summary("after, over the compared segments", &f.after);
        } else {
            print_summary("after", &f.after);
        }
        for v in value["parameters"].as_array().into_iter().flatten() {
            let name = v["name"].as_str().unwrap_or("");
            let unit = p.unit_of(name);
            eprintln!(
                "  {:<10} {} = {}  (95 %: {} .. {})",
                if name.starts_with("sensor.") { "instrument" } else { "plant" },
                name,
                quantity(v["value"].as_f64().unwrap_or(f64::NAN), &unit),
                quantity(v["ci95"][0].as_f64().unwrap_or(f64::NAN), &unit),
                quantity(v["ci95"][1].as_f64().unwrap_or(f64::NAN), &unit)
            );
        }
        print_implausible(&implausible, "the fit", "fitted as asked, check it");
    }
    Ok(())
}

fn run_improve(
    common: &Common,
    data: &[PathBuf],
    max_rounds: usize,
    out: Option<&Path>,
) -> Result<(), String> {
    let l = load(common, data)?;
    let prog = progress();
    let r = improve(&setup(&l, common)?, &l.base, max_rounds, &prog)?;
    let found = r.verdicts();
    let mut pending = Pending::new();
    if let Some(o) = out {
        pending.stage(
            o,
            &write_fmu::fmu_with_start_values(&common.fmu, &r.settings, &booleans(&l.info, &r.settings))?,
        )?;
    }
    if let Some(rp) = &common.report {
        let p = problem(&l, common)?;
        let c = compare(&p, &l.base, &p.instruments)?;
        let mut rep = Report {
            title: format!("eha improve: {}", files_text(data)),
            intro: format!(
                "FMU {}; found in the plant: {}; found in the instruments: {}",
                common.fmu.display(),
                list_or_none(&r.effects.iter().chain(&r.parameters).cloned().collect::<Vec<_>>()),
                list_or_none(&r.sensors)
            ),
            ..Default::default()
        };
        rep.add_measurement(&l.experiments, &r.first_prediction, r.last_prediction.as_ref(), &c)?;
        if let Some(d) = r.diagnoses.first() {
            rep.add_candidates(&d.candidates, &d.verdict, d.baseline.cost, &|n| p.unit_of(n))?;
        }
        rep.add_error_fall(
            &r.costs,
            &channel_pairs(&r.first_summary, r.last_summary.as_ref().unwrap_or(&r.first_summary)),
        )?;
        pending.stage(rp, rep.html().as_bytes())?;
    }
    pending.commit()?;
    let value = json!({
        "steps": r.steps,
        "verdicts": found,
        "implausible": r.implausible,
        "start_values": settings_json(&l.info, &r.settings),
        "sensors": r.sensors_json,
    });
    emit(common.json, &value);
    if !common.json {
        for (label, cost) in &r.costs {
            eprintln!("{label:<40} cost {}", g(*cost));
        }
        let plant: Vec<String> = r.effects.iter().chain(&r.parameters).cloned().collect();
        eprintln!(
            "found in the plant: {}",
            if plant.is_empty() { "nothing".into() } else { plant.join(", ") }
        );
        eprintln!(
            "found in the instruments: {}",
            if r.sensors.is_empty() { "nothing".into() } else { r.sensors.join(", ") }
        );
        if let Some(last) = r.steps.last().filter(|s| !s.implausible.is_empty()) {
            print_implausible(
                &last.implausible,
                &format!("round {}'s verdict {}", last.round, last.verdict),
                "not applied",
            );
            eprintln!("improve stopped there");
        }
    }
    Ok(())
}

/// What `eha synth` is asked for, beside the common options.
struct SynthArgs<'a> {
    truth: &'a [String],
    seed: u64,
    duration: Option<f64>,
    input: Option<&'a Path>,
    measure: &'a [String],
    range: &'a [String],
    out: &'a Path,
}

/// `--range INPUT=LO:HI` items.
fn parse_ranges(items: &[String]) -> Result<synth::Ranges, String> {
    option_pairs(items, "--range")?
        .into_iter()
        .map(|(n, v)| {
            let bad = || format!("--range {n}={v}: expected LO:HI, two numbers");
            let (a, b) = v.split_once(':').ok_or_else(bad)?;
            let lo: f64 = a.trim().parse().map_err(|_| bad())?;
            let hi: f64 = b.trim().parse().map_err(|_| bad())?;
            Ok((n, (lo, hi)))
        })
        .collect()
}

fn run_synth(common: &Common, a: &SynthArgs) -> Result<(), String> {
    no_sensors(common, "synth")?;
    let fmu = Fmu::load(&common.fmu)?;
    // The model as it stands (--set), then the truth on top of it.
    let base = parse_settings(&fmu.info, &common.set, "--set")?;
    let truth_settings = set_all(&base, &parse_settings(&fmu.info, a.truth, "--truth")?);
    let (series, held, source) = match a.input {
        Some(file) => {
            if a.duration.is_some() || common.step.is_some() || !a.range.is_empty() {
                return Err("synth --input: the file's times are the grid; --duration, --step and --range apply to the own excitation".into());
            }
            let table = Table::read(file).map_err(|e| e.to_string())?;
            let opts = BindOptions {
                columns: option_pairs(&common.column, "--column")?,
                units: option_pairs(&common.unit, "--unit")?,
                ..BindOptions::default()
            };
            let table = remap(file, &table, &fmu.info, &opts).map_err(|e| e.to_string())?;
            let (s, held) = synth::replay(file, &table, &fmu.info)?;
            (s, held, format!("the cycle of {}", file.display()))
        }
        None => {
            if !common.column.is_empty() || !common.unit.is_empty() {
                return Err("synth: --column and --unit apply to an --input file; synth writes SI".into());
            }
            let duration = a.duration.unwrap_or(20.0);
            let dt = common.step.unwrap_or(1e-3);
            if !(duration > 0.0 && duration.is_finite() && dt > 0.0 && dt < duration) {
                return Err(format!(
                    "--duration {duration} and --step {dt} must be positive, the step below the duration"
                ));
            }
            let s = synth::own_excitation(&fmu.info, a.seed, duration, dt, &parse_ranges(a.range)?)?;
            (s, Vec::new(), format!("excitation seed {}", a.seed))
        }
    };
    // The channels and their noise: --measure (else the defaults), --sigma (else by unit).
    let names: Vec<String> =
        if a.measure.is_empty() { synth::default_channels(&fmu.info) } else { a.measure.to_vec() };
    if names.is_empty() {
        return Err("the FMU has no output a rig would measure by default: name them with --measure".into());
    }
    let mut sigma: Vec<(String, f64)> = Vec::new();
    for (n, v) in option_pairs(&common.sigma, "--sigma")? {
        let x: f64 = v
            .parse()
            .ok()
            .filter(|x: &f64| x.is_finite() && *x >= 0.0)
            .ok_or_else(|| format!("--sigma {n}={v}: not a number >= 0"))?;
        if !names.contains(&n) {
            return Err(format!("--sigma {n}: not a measured channel (measured: {})", names.join(", ")));
        }
        sigma.push((n, x));
    }
    let mut channels = Vec::new();
    for n in &names {
        let unit = fmu.info.var(n).map(|v| v.unit.clone()).unwrap_or_default();
        let s = match sigma.iter().rev().find(|(m, _)| m == n) {
            Some((_, s)) => *s,
            None => synth::unit_noise(&unit).ok_or_else(|| {
                format!("{n} ({unit}): no default noise for that unit; give it with --sigma {n}=VALUE")
            })?,
        };
        channels.push((n.clone(), s));
    }
    let m = synth::measure(&fmu, &truth_settings, &series, &channels, a.measure.is_empty(), a.seed)?;
    let described: Vec<String> = truth_settings.iter().map(|(n, v)| format!("{n}={v}")).collect();
    let mut text = format!(
        "# synthetic measurement of {}: truth {}; {source}\n",
        common.fmu.display(),
        if described.is_empty() { "the FMU's defaults".to_string() } else { described.join(", ") }
    );
    text += &format!(
        "# sensor noise (1 sigma): {}\n",
        m.channels.iter().map(|(n, s)| format!("{n} {s}")).collect::<Vec<_>>().join(", ")
    );
    if !held.is_empty() {
        text += &format!("# held at their start values: {}\n", held.join(", "));
    }
    text += "time";
    for n in series.names.iter().chain(m.channels.iter().map(|(n, _)| n)) {
        text += ",";
        text += n;
    }
    text.push('\n');
    for r in &m.rows {
        text += &r.iter().map(|v| format!("{v:.9e}")).collect::<Vec<_>>().join(",");
        text.push('\n');
    }
    let mut pending = Pending::new();
    pending.stage(a.out, &encode_for(a.out, &text)?)?;
    if let Some(r) = &common.report {
        let mut rep = Report {
            title: format!("eha synth: {}", a.out.display()),
            intro: esc(&text.lines().next().unwrap_or("")[2..]),
            ..Default::default()
        };
        let first = 1 + series.names.len();
        let plotted: Vec<(String, String, Vec<f64>)> = m
            .channels
            .iter()
            .enumerate()
            .take(8)
            .map(|(j, (name, _))| {
                let unit = fmu.info.var(name).map(|v| v.unit.clone()).unwrap_or_default();
                (name.clone(), unit, m.rows.iter().map(|r| r[first + j]).collect())
            })
            .collect();
        rep.add_series(
            "Synthetic measurement",
            "measurement",
            eha::tools::report::MEASURED,
            &series.times,
            &plotted,
        )?;
        pending.stage(r, rep.html().as_bytes())?;
    }
    pending.commit()?;
    emit(
        common.json,
        &json!({
            "out": a.out,
            "rows": m.rows.len(),
            "truth": settings_json(&fmu.info, &truth_settings),
            "seed": a.seed,
            "inputs": series.names,
            "held": held,
            "channels": m.channels.iter().map(|(n, s)| json!({"name": n, "sigma": s})).collect::<Vec<_>>(),
        }),
    );
    if !common.json {
        if !held.is_empty() {
            eprintln!("inputs without a column, held at their start values: {}", held.join(", "));
        }
        eprintln!(
            "wrote {} samples of {} to {}",
            m.rows.len(),
            m.channels.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>().join(", "),
            a.out.display()
        );
    }
    Ok(())
}

/// The file's bytes: gzip for a `.gz` name, else the text itself.
fn encode_for(path: &Path, text: &str) -> Result<Vec<u8>, String> {
    if path.extension().is_some_and(|e| e == "gz") {
        use std::io::Write;
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
        gz.write_all(text.as_bytes()).map_err(|e| e.to_string())?;
        gz.finish().map_err(|e| e.to_string())
    } else {
        Ok(text.as_bytes().to_vec())
    }
}

fn run_build(config: &Path, out: &Path) -> Result<(), String> {
    let (bytes, built) = eha::tools::build_fmu::fmu_bytes(config)?;
    let mut pending = Pending::new();
    pending.stage(out, &bytes)?;
    pending.commit()?;
    println!(
        "{}: {} ({} variables, GUID {}, binaries {})",
        out.display(),
        built.model_identifier,
        built.variables,
        built.guid,
        built.platforms.join(" ")
    );
    Ok(())
}

fn main() -> ExitCode {
    eha::tools::fmu::install_logger();
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Simulate { common, input, out } => run_simulate(common, input, out),
        Command::Compare { common, data } => run_compare(common, data),
        Command::Diagnose { common, data } => run_diagnose(common, data),
        Command::Fit { common, data, enable, free, write_fmu } => {
            run_fit(common, data, enable, free, write_fmu.as_deref())
        }
        Command::Improve { common, data, max_rounds, write_fmu } => {
            run_improve(common, data, *max_rounds, write_fmu.as_deref())
        }
        Command::Synth { common, truth, seed, duration, input, measure, range, out } => run_synth(
            common,
            &SynthArgs {
                truth,
                seed: *seed,
                duration: *duration,
                input: input.as_deref(),
                measure,
                range,
                out,
            },
        ),
        Command::Build { config, out } => run_build(config, out),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("eha: error: {e}");
            ExitCode::from(2)
        }
    }
}
