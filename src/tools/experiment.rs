//! A measurement bound to an FMU: a time series (its inputs resampled onto the communication grid)
//! or steady-state operating points (each row's inputs and parameters), and the measured output
//! channels with their noise. Bad data stops here, with the file, line and column.

use std::path::{Path, PathBuf};

use super::data::{DataError, Table};
use super::fmu::{Fmu, InputSeries};
use super::fmu_info::{FmuInfo, VarInfo, VarKind};
use super::metrics::noise_sigma;
use super::sensors::{Instrument, SensorName};
use super::settings::{set, Settings};
use super::settle::Settle;
use super::signal::interpolate;

#[derive(Clone, Debug)]
pub struct Channel {
    pub name: String,
    pub vr: u32,
    pub unit: String,
    /// Measured values at the measurement times, or at the operating points.
    pub measured: Vec<f64>,
    /// The sensor's noise (one sigma), and where that figure comes from.
    pub sigma: f64,
    pub sigma_basis: String,
}

#[derive(Clone, Debug)]
pub struct Experiment {
    pub file: PathBuf,
    pub channels: Vec<Channel>,
    pub kind: Kind,
    /// The instrument as the data file states it (`# sensor:` lines; ideal otherwise).
    pub instrument: Instrument,
    /// The sensor parameters the file states: known, so not diagnosis candidates.
    pub fixed_sensors: Vec<SensorName>,
    /// Plausible ranges the file states (`# plausible: NAME=LO:HI`, SI): (name, lo, hi, where).
    pub plausible: Vec<(String, f64, f64, String)>,
}

#[derive(Clone, Debug)]
pub enum Kind {
    Series(Series),
    Steady(Steady),
}

/// A time series: the measurement times and the FMU's inputs on the communication grid.
#[derive(Clone, Debug)]
pub struct Series {
    pub time: Vec<f64>,
    pub grid: InputSeries,
}

/// Operating points, each held from the initial state until steady.
#[derive(Clone, Debug)]
pub struct Steady {
    /// The FMU's inputs, in the order of `Point::inputs`.
    pub inputs: Vec<String>,
    pub points: Vec<Point>,
    pub settle: Settle,
}

#[derive(Clone, Debug)]
pub struct Point {
    /// The row's line in the file.
    pub line: usize,
    pub inputs: Vec<f64>,
    /// The row's parameter columns; they win over the model's start values.
    pub parameters: Settings,
}

/// How the data is bound to the FMU, from the command line.
#[derive(Clone, Debug)]
pub struct Options {
    /// Communication step, s (None: the data's own / the FMU's default).
    pub step: Option<f64>,
    /// Column map (`--column FMU_NAME=COLUMN`), over the data's `# columns:` comment.
    pub columns: Vec<(String, String)>,
    /// Units of columns (`--unit COLUMN=UNIT`), over the data's `# units:` comment.
    pub units: Vec<(String, String)>,
    /// Sensor noise per channel, over the data's `# sigma:` comment.
    pub sigma: Vec<(String, f64)>,
    /// Longest simulated time a steady-state point may take to settle, s.
    pub settle_time: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options { step: None, columns: Vec::new(), units: Vec::new(), sigma: Vec::new(), settle_time: 60.0 }
    }
}

/// The basis of a sigma that is estimated from the data (not given, not assumed).
pub const ESTIMATED: &str = "estimated from the data (MAD of second differences)";

/// The comment that marks a steady-state experiment.
pub const STEADY_MARKER: &str = "experiment: steady";
/// Settling: a chunk must change every output by less than this share of its largest measured
/// magnitude plus `SETTLE_NOISE` of its noise sigma.
pub const SETTLE_RTOL: f64 = 1e-6;
pub const SETTLE_NOISE: f64 = 1e-3;
pub const SETTLE_CHUNK: f64 = 1.0;
/// The communication step of a steady-state point unless `--step` says otherwise (or the FMU's
/// default step is longer): the inputs are held, so the step only sets how often the settling is
/// watched (100 times a chunk), and the solver's own steps may grow as the transient decays. At
/// the FMUs' 1 ms, hst's three thesis points took 5x longer to diagnose for the same values.
pub const STEADY_STEP: f64 = 0.01;
/// The noise assumed for a steady-state channel without a given sigma, as a share of its span.
pub const DEFAULT_SIGMA_SHARE: f64 = 0.005;

/// A `NAME=VALUE` item with the byte offset of the name, or the offset and what is wrong.
pub type Pair = Result<(String, f64, usize), (usize, String)>;

/// `NAME=VALUE` items separated by commas (values positive), with offsets into `text`.
pub fn parse_pairs(text: &str) -> Vec<Pair> {
    let mut out = Vec::new();
    let mut offset = 0;
    for item in text.split(',') {
        let at = offset + item.len() - item.trim_start().len();
        offset += item.len() + 1;
        if item.trim().is_empty() {
            continue;
        }
        out.push(match item.split_once('=') {
            None => Err((at, format!("\"{}\": expected NAME=VALUE", item.trim()))),
            Some((n, v)) => match v.trim().parse::<f64>() {
                Ok(x) if x.is_finite() && x > 0.0 => Ok((n.trim().to_string(), x, at)),
                _ => Err((at, format!("{}: \"{}\" is not a positive number", n.trim(), v.trim()))),
            },
        });
    }
    out
}

/// What a column of the data is to the FMU.
enum Role<'a> {
    Time,
    Input,
    Parameter(&'a VarInfo),
    Output(&'a VarInfo),
}

/// The noise of a channel without a given sigma, from its measured values and its column:
/// (sigma, where it comes from).
type NoiseDefault<'a> = dyn Fn(&[f64], usize) -> Result<(f64, String), DataError> + 'a;

struct Binder<'a> {
    file: &'a Path,
    table: &'a Table,
    fmu: &'a FmuInfo,
}

impl Binder<'_> {
    fn err(&self, line: usize, column: usize, message: String) -> DataError {
        DataError { file: self.file.to_owned(), line, column, message }
    }

    /// The role of column `j`; a name the FMU does not have, or has but neither as an input,
    /// a parameter nor a Real output, is an error at the header.
    fn role(&self, j: usize) -> Result<Role<'_>, DataError> {
        let name = &self.table.columns[j];
        if name == "time" {
            return Ok(Role::Time);
        }
        match self.fmu.var(name) {
            Some(v) if v.causality == "input" => Ok(Role::Input),
            Some(v) if v.causality == "parameter" => Ok(Role::Parameter(v)),
            Some(v) if v.causality == "output" && v.kind == VarKind::Real => Ok(Role::Output(v)),
            Some(v) => Err(self.err(
                self.table.header_line,
                j + 1,
                format!(
                    "column \"{name}\" is a {} of the FMU, neither an input, a parameter nor an output",
                    v.causality
                ),
            )),
            None => Err(self.err(
                self.table.header_line,
                j + 1,
                format!("column \"{name}\" is not a variable of the FMU"),
            )),
        }
    }

    /// Every FMU input needs a column.
    fn require_inputs(&self) -> Result<Vec<String>, DataError> {
        let mut names = Vec::new();
        for i in self.fmu.inputs() {
            if self.table.column(&i.name).is_none() {
                return Err(self.err(
                    self.table.header_line,
                    0,
                    format!(
                        "the FMU's input \"{}\" [{}] has no column (columns: {})",
                        i.name,
                        i.unit,
                        self.table.columns.join(", ")
                    ),
                ));
            }
            names.push(i.name.clone());
        }
        Ok(names)
    }

    /// The `# experiment: steady` marker's line, if any; another kind is an error.
    fn steady_marker(&self) -> Result<Option<usize>, DataError> {
        let mut found = None;
        for c in &self.table.comments {
            let Some(kind) = c.text.strip_prefix("experiment:") else { continue };
            if kind.trim() != "steady" {
                return Err(self.err(
                    c.line,
                    c.column,
                    format!(
                        "unknown experiment kind \"{}\": the only marker is \"# {STEADY_MARKER}\" (a time series needs none)",
                        kind.trim()
                    ),
                ));
            }
            found = Some(c.line);
        }
        Ok(found)
    }

    /// The output columns as channels, with the noise given in `# sigma:` comments or `given`
    /// (which wins), else from `default` (the measured values, the column) as (sigma, basis).
    fn channels(&self, given: &[(String, f64)], default: &NoiseDefault) -> Result<Vec<Channel>, DataError> {
        let mut channels = Vec::new();
        let mut columns = Vec::new();
        for j in 0..self.table.columns.len() {
            if let Role::Output(v) = self.role(j)? {
                channels.push(Channel {
                    name: v.name.clone(),
                    vr: v.vr,
                    unit: v.unit.clone(),
                    measured: self.table.rows.iter().map(|r| r[j]).collect(),
                    sigma: f64::NAN,
                    sigma_basis: String::new(),
                });
                columns.push(j);
            }
        }
        if channels.is_empty() {
            return Err(self.err(
                self.table.header_line,
                0,
                "no measured output column (e.g. x_rod, p_A)".into(),
            ));
        }
        let measured: Vec<String> = channels.iter().map(|c| c.name.clone()).collect();
        let unknown = |name: &str| {
            format!("sigma of \"{name}\": not a measured output column (measured: {})", measured.join(", "))
        };
        let mut stated: Vec<(String, f64, String)> = Vec::new();
        for c in &self.table.comments {
            let Some(rest) = c.text.strip_prefix("sigma:") else { continue };
            let base = c.column + "sigma:".len() + (rest.len() - rest.trim_start().len());
            for item in parse_pairs(rest.trim_start()) {
                let (name, value, at) = item.map_err(|(at, m)| self.err(c.line, base + at, m))?;
                if !measured.contains(&name) {
                    return Err(self.err(c.line, base + at, unknown(&name)));
                }
                stated.push((name, value, format!("# sigma (line {})", c.line)));
            }
        }
        for (name, value) in given {
            if !measured.contains(name) {
                return Err(self.err(0, 0, format!("--sigma {name}: {}", unknown(name))));
            }
            stated.push((name.clone(), *value, "--sigma".into()));
        }
        for (c, j) in channels.iter_mut().zip(columns) {
            (c.sigma, c.sigma_basis) = match stated.iter().rev().find(|s| s.0 == c.name) {
                Some((_, v, basis)) => (*v, basis.clone()),
                None => default(&c.measured, j)?,
            };
        }
        Ok(channels)
    }

    fn series(&self, opts: &Options) -> Result<Experiment, DataError> {
        let table = self.table;
        let err = |line, column, message| self.err(line, column, message);
        let tcol = table.column("time").expect("a time series has a time column");
        let time: Vec<f64> = table.rows.iter().map(|r| r[tcol]).collect();
        for k in 1..time.len() {
            if time[k] <= time[k - 1] {
                let what = if time[k] == time[k - 1] { "duplicate" } else { "decreasing" };
                return Err(err(
                    table.row_lines[k],
                    tcol + 1,
                    format!("{what} time {} after {}", time[k], time[k - 1]),
                ));
            }
        }
        if time.len() < 2 {
            return Err(err(table.row_lines[0], 0, "needs at least two samples".into()));
        }
        let names = self.require_inputs()?;
        for j in 0..table.columns.len() {
            if let Role::Parameter(v) = self.role(j)? {
                return Err(err(
                    table.header_line,
                    j + 1,
                    format!(
                        "column \"{}\" is a parameter of the FMU, not an output (set parameters with --set; \
                         parameter columns belong to steady-state experiments)",
                        v.name
                    ),
                ));
            }
        }
        // A first figure: the problem replaces it by a noise model of the residual (noise_model).
        let estimated = |m: &[f64], _| Ok((noise_sigma(m), ESTIMATED.to_string()));
        let channels = self.channels(&opts.sigma, &estimated)?;
        let (t0, t_end) = (time[0], time[time.len() - 1]);
        let dts: Vec<f64> = time.windows(2).map(|w| w[1] - w[0]).collect();
        let dt = dts[dts.len() / 2];
        let uniform = dts.iter().all(|d| (d - dt).abs() <= 1e-6 * dt);
        let grid_times: Vec<f64> = match opts.step {
            None if uniform && dt <= 0.01 => time.clone(),
            _ => {
                let h = step_or(opts.step, 1e-3).map_err(|m| err(0, 0, m))?;
                let n = ((t_end - t0) / h).ceil() as usize;
                // The last step is cut short at the end of the data; never a repeated time.
                let mut times: Vec<f64> = (0..=n).map(|k| (t0 + k as f64 * h).min(t_end)).collect();
                times.dedup();
                times
            }
        };
        let columns: Vec<Vec<f64>> = names.iter().map(|n| table.values(n).expect("checked above")).collect();
        let values =
            grid_times.iter().map(|&t| columns.iter().map(|c| interpolate(&time, c, t)).collect()).collect();
        Ok(Experiment {
            file: self.file.to_owned(),
            channels,
            kind: Kind::Series(Series { time, grid: InputSeries { times: grid_times, names, values } }),
            instrument: Instrument::default(),
            fixed_sensors: Vec::new(),
            plausible: Vec::new(),
        })
    }

    fn steady(&self, opts: &Options) -> Result<Experiment, DataError> {
        let table = self.table;
        let inputs = self.require_inputs()?;
        let input_cols: Vec<usize> = inputs.iter().map(|n| table.column(n).expect("checked above")).collect();
        let mut parameters: Vec<(usize, &VarInfo)> = Vec::new();
        for j in 0..table.columns.len() {
            if let Role::Parameter(v) = self.role(j)? {
                parameters.push((j, v));
            }
        }
        let mut points = Vec::new();
        for (row, &line) in table.rows.iter().zip(&table.row_lines) {
            let mut set = Settings::new();
            for &(j, v) in &parameters {
                let x = row[j];
                let bad = match v.kind {
                    VarKind::Boolean if x != 0.0 && x != 1.0 => Some("a Boolean is 0 or 1".to_string()),
                    _ if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) => {
                        Some(format!("outside the admissible range [{:?}, {:?}]", v.min, v.max))
                    }
                    _ => None,
                };
                if let Some(why) = bad {
                    return Err(self.err(line, j + 1, format!("column \"{}\": {x}: {why}", v.name)));
                }
                set.push((v.name.clone(), x));
            }
            points.push(Point {
                line,
                inputs: input_cols.iter().map(|&j| row[j]).collect(),
                parameters: set,
            });
        }
        let assumed = |m: &[f64], j: usize| {
            let lo = m.iter().cloned().fold(f64::INFINITY, f64::min);
            let hi = m.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            let span = if hi > lo { hi - lo } else { hi.abs() };
            if span == 0.0 {
                return Err(self.err(
                    table.header_line,
                    j + 1,
                    format!(
                        "column \"{}\" measures 0 at every point: no scale to assume its noise from; \
                         give it with \"# sigma: {0}=VALUE\" or --sigma {0}=VALUE",
                        table.columns[j]
                    ),
                ));
            }
            Ok((
                DEFAULT_SIGMA_SHARE * span,
                format!("assumed: {} % of the measured span", 100.0 * DEFAULT_SIGMA_SHARE),
            ))
        };
        let channels = self.channels(&opts.sigma, &assumed)?;
        if !(opts.settle_time > 0.0 && opts.settle_time.is_finite()) {
            return Err(self.err(0, 0, format!("--settle-time {} must be > 0", opts.settle_time)));
        }
        let step = step_or(opts.step, STEADY_STEP.max(self.fmu.default_step.unwrap_or(0.0)))
            .map_err(|m| self.err(0, 0, m))?;
        let tol = channels
            .iter()
            .map(|c| {
                let scale = c.measured.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                SETTLE_RTOL * scale + SETTLE_NOISE * c.sigma
            })
            .collect();
        let settle = Settle {
            step,
            chunk: SETTLE_CHUNK.min(opts.settle_time).max(step),
            max_time: opts.settle_time,
            names: channels.iter().map(|c| c.name.clone()).collect(),
            tol,
        };
        Ok(Experiment {
            file: self.file.to_owned(),
            channels,
            kind: Kind::Steady(Steady { inputs, points, settle }),
            instrument: Instrument::default(),
            fixed_sensors: Vec::new(),
            plausible: Vec::new(),
        })
    }
}

fn step_or(step: Option<f64>, default: f64) -> Result<f64, String> {
    let h = step.unwrap_or(default);
    if h > 0.0 && h.is_finite() {
        Ok(h)
    } else {
        Err(format!("communication step {h} must be > 0"))
    }
}

impl Experiment {
    /// Binds a table to the FMU: a steady-state experiment when a `# experiment: steady` comment
    /// precedes the header (then it has no time column), else a time series (then it needs one).
    /// For a time series the communication step is by default the data's own sampling interval
    /// when uniform and at most 10 ms, else 1 ms; for steady points the FMU's default step.
    /// Columns are first renamed and converted to SI by the column map and units (`--column`,
    /// `--unit`, `# columns:`, `# units:`); `# sensor:` lines state the instrument.
    pub fn bind(file: &Path, table: &Table, fmu: &FmuInfo, opts: &Options) -> Result<Experiment, DataError> {
        let mapped = remap(file, table, fmu, opts)?;
        let table = &mapped;
        let b = Binder { file, table, fmu };
        let mut e = b.bind(opts)?;
        (e.instrument, e.fixed_sensors) = b.sensors(&e.channels, matches!(e.kind, Kind::Series(_)))?;
        e.plausible = b.plausible()?;
        Ok(e)
    }

    pub fn output_vrs(&self) -> Vec<u32> {
        self.channels.iter().map(|c| c.vr).collect()
    }
}

impl Binder<'_> {
    fn bind(&self, opts: &Options) -> Result<Experiment, DataError> {
        let (b, table) = (self, self.table);
        match (b.steady_marker()?, table.column("time")) {
            (None, Some(_)) => b.series(opts),
            (Some(_), None) => b.steady(opts),
            (Some(line), Some(j)) => Err(b.err(
                table.header_line,
                j + 1,
                format!(
                    "a time column in a steady-state experiment (marked on line {line}): a steady-state \
                     experiment has one row per operating point and no time"
                ),
            )),
            (None, None) => Err(b.err(
                table.header_line,
                0,
                format!(
                    "no \"time\" column: a time series needs one; a steady-state experiment (one row per \
                     operating point) is marked by a \"# {STEADY_MARKER}\" line before the header"
                ),
            )),
        }
    }
}

impl Series {
    /// Columns of grid rows (one row per grid time) at the measurement times, one vector per column.
    pub fn at_measurement_times(&self, grid_rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let width = grid_rows.first().map_or(0, Vec::len);
        (0..width)
            .map(|c| self.column_at_measurement_times(grid_rows.iter().map(|r| r[c]).collect()))
            .collect()
    }

    /// The input `name` at the measurement times.
    pub fn input_at_measurement_times(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.grid.names.iter().position(|n| n == name)?;
        Some(self.column_at_measurement_times(self.grid.values.iter().map(|u| u[i]).collect()))
    }

    fn column_at_measurement_times(&self, on_grid: Vec<f64>) -> Vec<f64> {
        if self.grid.times.len() == self.time.len() {
            on_grid
        } else {
            self.time.iter().map(|&t| interpolate(&self.grid.times, &on_grid, t)).collect()
        }
    }
}

impl Steady {
    /// Runs point `k` under `settings` (its own parameter columns on top) to steady state: the
    /// outputs `outputs` then. Errors name the point's line in `file`.
    pub fn run_point(
        &self,
        fmu: &Fmu,
        file: &Path,
        k: usize,
        settings: &Settings,
        outputs: &[u32],
        tolerance: Option<f64>,
    ) -> Result<Vec<f64>, String> {
        let p = &self.points[k];
        let mut s = settings.clone();
        for (n, v) in &p.parameters {
            s = set(&s, n, *v);
        }
        fmu.settle(&s, &self.inputs, &p.inputs, outputs, tolerance, &self.settle)
            .map_err(|e| format!("{}:{}:0: operating point: {e}", file.display(), p.line))
    }
}

/// An `A=B` item with the byte offset of A, or the offset and what is wrong.
type TextPair = Result<(String, String, usize), (usize, String)>;

/// `A=B` items separated by commas, with the byte offset of each item into `text`.
fn text_pairs(text: &str) -> Vec<TextPair> {
    let mut out = Vec::new();
    let mut offset = 0;
    for item in text.split(',') {
        let at = offset + item.len() - item.trim_start().len();
        offset += item.len() + 1;
        if item.trim().is_empty() {
            continue;
        }
        out.push(match item.split_once('=') {
            Some((a, b)) if !a.trim().is_empty() && !b.trim().is_empty() => {
                Ok((a.trim().to_string(), b.trim().to_string(), at))
            }
            _ => Err((at, format!("\"{}\": expected NAME=VALUE", item.trim()))),
        });
    }
    out
}

/// Where an item was given: a comment line of the file (line, column) or an option (0, 0).
type Given = (String, String, usize, usize);

/// The items of every `# KEY:` comment, then of the option (which wins, being last).
fn given_items(
    file: &Path,
    table: &Table,
    key: &str,
    option: &[(String, String)],
) -> Result<Vec<Given>, DataError> {
    let err = |line, column, message| DataError { file: file.to_owned(), line, column, message };
    let mut out = Vec::new();
    for c in &table.comments {
        let Some(rest) = c.text.strip_prefix(key) else { continue };
        let base = c.column + key.len() + (rest.len() - rest.trim_start().len());
        for item in text_pairs(rest.trim_start()) {
            let (a, b, at) = item.map_err(|(at, m)| err(c.line, base + at, m))?;
            out.push((a, b, c.line, base + at));
        }
    }
    out.extend(option.iter().map(|(a, b)| (a.clone(), b.clone(), 0, 0)));
    Ok(out)
}

/// The table as the FMU names it, in SI: columns renamed by the column map (FMU_NAME=COLUMN)
/// and converted by their units (COLUMN=UNIT, the column by its name in the file or the FMU's).
/// A mapped column that is missing or an unknown unit is an error where it was given.
pub fn remap(file: &Path, table: &Table, fmu: &FmuInfo, opts: &Options) -> Result<Table, DataError> {
    let err = |line, column, message| DataError { file: file.to_owned(), line, column, message };
    let map = given_items(file, table, "columns:", &opts.columns)?;
    let units = given_items(file, table, "units:", &opts.units)?;
    if map.is_empty() && units.is_empty() {
        return Ok(table.clone());
    }
    let mut t = table.clone();
    let original = table.columns.clone();
    let what = |line: usize, flag: &str| if line == 0 { format!("{flag} ") } else { String::new() };
    for (name, column, line, col) in &map {
        let j = original.iter().position(|c| c == column).ok_or_else(|| {
            err(
                *line,
                *col,
                format!(
                    "{}{name}={column}: the data has no column \"{column}\" (columns: {})",
                    what(*line, "--column"),
                    original.join(", ")
                ),
            )
        })?;
        if let Some(k) = t.columns.iter().position(|c| c == name).filter(|&k| k != j) {
            return Err(err(
                *line,
                *col,
                format!(
                    "{}{name}={column}: column \"{}\" is already {name}",
                    what(*line, "--column"),
                    original[k]
                ),
            ));
        }
        t.columns[j] = name.clone();
    }
    let mut converted: Vec<usize> = Vec::new();
    for (column, unit_name, line, col) in &units {
        let j =
            original.iter().position(|c| c == column).or_else(|| t.columns.iter().position(|c| c == column));
        let j = j.ok_or_else(|| {
            err(
                *line,
                *col,
                format!(
                    "{}{column}={unit_name}: the data has no column \"{column}\" (columns: {})",
                    what(*line, "--unit"),
                    original.join(", ")
                ),
            )
        })?;
        let u = super::units::unit(unit_name)
            .map_err(|m| err(*line, *col, format!("{}{column}={unit_name}: {m}", what(*line, "--unit"))))?;
        let name = &t.columns[j];
        let si = if name == "time" { Some("s") } else { fmu.var(name).map(|v| v.unit.as_str()) };
        if let Some(si) = si.filter(|si| *si != u.si) {
            return Err(err(
                *line,
                *col,
                format!(
                    "{}{column}={unit_name}: {unit_name} converts to {}, but {name} is in {si}",
                    what(*line, "--unit"),
                    u.si
                ),
            ));
        }
        // A later statement for the same column (the option over the comment) replaces the earlier.
        if converted.contains(&j) {
            for (r, row) in t.rows.iter_mut().enumerate() {
                row[j] = table.rows[r][j];
            }
        }
        for row in t.rows.iter_mut() {
            row[j] = u.to_si(row[j]);
        }
        converted.push(j);
    }
    Ok(t)
}

impl Binder<'_> {
    /// The plausible ranges the file states in `# plausible: NAME=LO:HI, ...` lines (NAME a
    /// parameter of the FMU, LO and HI in SI; either may be empty: unbounded there).
    fn plausible(&self) -> Result<Vec<(String, f64, f64, String)>, DataError> {
        let mut out = Vec::new();
        for (name, value, line, col) in given_items(self.file, self.table, "plausible:", &[])? {
            match self.fmu.var(&name) {
                Some(v) if v.causality == "parameter" && v.kind == VarKind::Real => {}
                _ => {
                    return Err(self.err(
                        line,
                        col,
                        format!("{name}: the FMU has no real parameter of that name"),
                    ))
                }
            }
            let (lo, hi) = super::plausible::parse_range(&value)
                .map_err(|m| self.err(line, col, format!("{name}={value}: {m}")))?;
            out.push((name, lo, hi, format!("{}:{line}:{col}", self.file.display())));
        }
        Ok(out)
    }

    /// The instrument the file states in `# sensor: NAME=VALUE, ...` lines (NAME as
    /// `sensor.<CH>.offset|gain|tau` or `sensor.delay`, values in SI).
    fn sensors(
        &self,
        channels: &[Channel],
        series: bool,
    ) -> Result<(Instrument, Vec<SensorName>), DataError> {
        let mut ins = Instrument::default();
        let mut fixed = Vec::new();
        for (name, value, line, col) in given_items(self.file, self.table, "sensor:", &[])? {
            let full = if name.starts_with("sensor.") { name.clone() } else { format!("sensor.{name}") };
            let s = SensorName::parse(&full).map_err(|m| self.err(line, col, m))?;
            if s.file.is_some() {
                return Err(self.err(
                    line,
                    col,
                    format!("{name}: a file states its own sensors, without @N"),
                ));
            }
            let v: f64 = value
                .parse()
                .ok()
                .filter(|v: &f64| v.is_finite())
                .ok_or_else(|| self.err(line, col, format!("{name}: \"{value}\" is not a number")))?;
            let bad = match &s.target {
                super::sensors::Target::Channel(ch, p) => {
                    if !channels.iter().any(|c| &c.name == ch) {
                        Some(format!(
                            "\"{ch}\" is not a measured channel (measured: {})",
                            channels.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", ")
                        ))
                    } else {
                        match p {
                            super::sensors::Param::Gain if v <= 0.0 => Some("a gain is > 0".to_string()),
                            super::sensors::Param::Tau if !series => Some("steady points have no lag".into()),
                            super::sensors::Param::Tau if !(0.0..=super::sensors::MAX_TIME).contains(&v) => {
                                Some(format!("a lag is 0 .. {} s", super::sensors::MAX_TIME))
                            }
                            _ => None,
                        }
                    }
                }
                super::sensors::Target::Delay if !series => Some("steady points have no delay".into()),
                super::sensors::Target::Delay if !(0.0..=super::sensors::MAX_TIME).contains(&v) => {
                    Some(format!("a delay is 0 .. {} s", super::sensors::MAX_TIME))
                }
                _ => None,
            };
            if let Some(why) = bad {
                return Err(self.err(line, col, format!("{name}={value}: {why}")));
            }
            ins.set(&s.target, v);
            fixed.push(s);
        }
        Ok((ins, fixed))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn crane() -> FmuInfo {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/eha_crane.xml");
        FmuInfo::parse(Path::new(path), &std::fs::read_to_string(path).unwrap()).unwrap()
    }

    fn bind(text: &str, opts: &Options) -> Result<Experiment, DataError> {
        let table = Table::parse(Path::new("d.csv"), text)?;
        Experiment::bind(Path::new("d.csv"), &table, &crane(), opts)
    }

    fn steady(e: &Experiment) -> &Steady {
        match &e.kind {
            Kind::Steady(s) => s,
            Kind::Series(_) => panic!("not steady"),
        }
    }

    const STEADY: &str = "# experiment: steady\n# sigma: p_A=5e3\n\
                          motor_speed,load_force,K_leak_A,p_A,p_B\n0,1000,0,8e5,6e5\n\n0,3000,1e-12,1.5e6,6e5\n";

    #[test]
    fn a_steady_file_sets_inputs_and_parameters_per_row() {
        let e = bind(STEADY, &Options::default()).unwrap();
        let s = steady(&e);
        assert_eq!(s.inputs, ["motor_speed", "load_force"]);
        assert_eq!(s.points.iter().map(|p| p.line).collect::<Vec<_>>(), [4, 6]);
        assert_eq!(s.points[1].inputs, [0.0, 3000.0]);
        assert_eq!(s.points[1].parameters, [("K_leak_A".to_string(), 1e-12)]);
        let names: Vec<&str> = e.channels.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["p_A", "p_B"]);
        assert_eq!((e.channels[0].sigma, e.channels[0].sigma_basis.as_str()), (5e3, "# sigma (line 2)"));
        // p_B is the same at every point: its assumed noise is 0.5 % of its magnitude.
        assert_eq!(e.channels[1].sigma, 0.005 * 6e5);
        assert!(e.channels[1].sigma_basis.starts_with("assumed"));
        // STEADY_STEP (longer than the FMU's 1 ms default step), chunks of 1 s, and bands of 1e-6
        // of the largest magnitude plus 1e-3 of the noise.
        assert_eq!((s.settle.step, s.settle.chunk, s.settle.max_time), (STEADY_STEP, 1.0, 60.0));
        // --step wins.
        let e = bind(STEADY, &Options { step: Some(2e-3), ..Options::default() }).unwrap();
        assert_eq!(steady(&e).settle.step, 2e-3);
        assert!((s.settle.tol[0] - (1e-6 * 1.5e6 + 1e-3 * 5e3)).abs() < 1e-9);
        // --sigma wins over the comment.
        let opts = Options { sigma: vec![("p_A".into(), 7e3)], ..Options::default() };
        let e = bind(STEADY, &opts).unwrap();
        assert_eq!((e.channels[0].sigma, e.channels[0].sigma_basis.as_str()), (7e3, "--sigma"));
    }

    /// Binds `text` with the default options, expects an error at (line, column) whose message
    /// holds every word of `words`, and returns it.
    fn refused(text: &str, line: usize, column: usize, words: &[&str]) -> DataError {
        let e = bind(text, &Options::default()).unwrap_err();
        assert_eq!((e.line, e.column), (line, column), "{e}");
        assert!(words.iter().all(|w| e.message.contains(w)), "{e}");
        e
    }

    #[test]
    fn the_marker_and_the_time_column_must_agree() {
        refused(
            "motor_speed,load_force,p_A\n0,0,1e6\n",
            1,
            0,
            &["no \"time\" column", "# experiment: steady"],
        );
        refused(
            "# experiment: steady\nmotor_speed,time,load_force,p_A\n0,0,0,1e6\n",
            2,
            2,
            &["marked on line 1"],
        );
        refused(
            "#  experiment: stationary\ntime,motor_speed,load_force,p_A\n0,0,0,1e6\n",
            1,
            4,
            &["stationary"],
        );
    }

    #[test]
    fn unknown_columns_are_refused_alike_in_both_kinds() {
        let a = refused(
            "time,motor_speed,load_force,p_A,bogus\n0,0,0,1e6,1\n0.001,0,0,1e6,1\n",
            1,
            5,
            &["\"bogus\""],
        );
        let b = refused("# experiment: steady\nmotor_speed,load_force,p_A,bogus\n0,0,1e6,1\n", 2, 4, &[]);
        assert_eq!(a.message, b.message);
        // A parameter is a condition of a steady point, but not a column of a time series.
        refused("time,motor_speed,load_force,b_visc,p_A\n0,0,0,1,1\n1,0,0,1,1\n", 1, 4, &["parameter"]);
    }

    #[test]
    fn bad_steady_values_and_noise_name_line_and_column() {
        let head = "# experiment: steady\n";
        refused(
            &format!("{head}motor_speed,load_force,K_leak_A,p_A\n0,0,0,1e6\n0,0,-1,1e6\n"),
            4,
            3,
            &["K_leak_A"],
        );
        refused(
            &format!("{head}# sigma: p_A=1e3, x_rod=1e-5\nmotor_speed,load_force,p_A\n0,0,1e6\n"),
            2,
            19,
            &["x_rod"],
        );
        refused(
            &format!("{head}# sigma: p_A=-3\nmotor_speed,load_force,p_A\n0,0,1e6\n"),
            2,
            10,
            &["positive"],
        );
        refused(
            &format!("{head}motor_speed,load_force,p_A,v_rod\n0,0,1e6,0\n1,0,2e6,0\n"),
            2,
            4,
            &["v_rod", "--sigma"],
        );
        let opts = Options { sigma: vec![("x_rod".into(), 1e-5)], ..Options::default() };
        let e = bind(&format!("{head}motor_speed,load_force,p_A\n0,0,1e6\n"), &opts).unwrap_err();
        assert!(e.message.starts_with("--sigma x_rod:"), "{e}");
    }

    #[test]
    fn plausible_ranges_are_read_and_their_errors_named_at_line_and_column() {
        let head = "# experiment: steady\n";
        let rows = "motor_speed,load_force,p_A\n0,0,1e6\n";
        let e = bind(
            &format!("{head}# plausible: rv_set=2.9e6:3.1e6, d_piston=:0.07\n{rows}"),
            &Options::default(),
        )
        .unwrap();
        assert_eq!(e.plausible.len(), 2);
        assert_eq!((e.plausible[0].0.as_str(), e.plausible[0].1, e.plausible[0].2), ("rv_set", 2.9e6, 3.1e6));
        assert_eq!(e.plausible[0].3, "d.csv:2:14");
        assert_eq!((e.plausible[1].1, e.plausible[1].2), (f64::NEG_INFINITY, 0.07));
        refused(&format!("{head}# plausible: rv_set=2e6:3e6, nosuch=1:2\n{rows}"), 2, 30, &["nosuch"]);
        refused(&format!("{head}# plausible: rv_set=3e6:2e6\n{rows}"), 2, 14, &["rv_set", "LO is above HI"]);
        refused(&format!("{head}# plausible: rv_set=3e6\n{rows}"), 2, 14, &["LO:HI"]);
        // An output is no parameter.
        refused(&format!("{head}# plausible: p_A=0:1\n{rows}"), 2, 14, &["no real parameter"]);
    }

    #[test]
    fn interpolation_is_linear_and_clamped() {
        let xs = [0.0, 1.0, 2.0];
        let ys = [0.0, 10.0, 0.0];
        assert_eq!(interpolate(&xs, &ys, 0.5), 5.0);
        assert_eq!(interpolate(&xs, &ys, 1.5), 5.0);
        assert_eq!(interpolate(&xs, &ys, -1.0), 0.0);
        assert_eq!(interpolate(&xs, &ys, 3.0), 0.0);
        assert_eq!(interpolate(&xs, &ys, 1.0), 10.0);
    }
}
