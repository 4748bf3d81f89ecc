//! Driving a shipped FMU through the FMI 2.0 API (the `fmi` crate), as a user's importer would:
//! what the tools measure is what users ship.

use std::path::Path;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;

use super::fmu_info::{FmuInfo, VarKind};
use super::format::g;
use super::settings::Settings;
use super::settle::{Settle, Settler};

/// Inputs on the communication grid: `values[k]` holds the inputs at `times[k]`, held over the
/// step from `times[k]` (as fmpy's simulate_fmu and SPEC's traces do).
#[derive(Clone, Debug)]
pub struct InputSeries {
    pub times: Vec<f64>,
    pub names: Vec<String>,
    pub values: Vec<Vec<f64>>,
}

/// A loaded (extracted) FMU. Not shared across threads: each worker loads its own.
pub struct Fmu {
    import: Fmi2Import,
    pub info: FmuInfo,
}

thread_local! {
    /// The last error the FMU logged on this thread, to put into the error of the failed call.
    static LAST_FMU_ERROR: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
}

/// Receives the FMU's log (the `fmi` crate forwards it to `log`): errors are kept for the message
/// of the call that failed; with EHA_LOG set, everything is also printed to stderr.
struct FmuLog;

impl log::Log for FmuLog {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= log::Level::Warn || std::env::var_os("EHA_LOG").is_some()
    }
    fn log(&self, r: &log::Record) {
        if r.level() == log::Level::Error {
            LAST_FMU_ERROR.with(|l| *l.borrow_mut() = r.args().to_string());
        }
        if std::env::var_os("EHA_LOG").is_some() {
            eprintln!("fmu {}: {}", r.level(), r.args());
        }
    }
    fn flush(&self) {}
}

/// Routes the FMU's log messages (call once, at start-up).
pub fn install_logger() {
    static LOGGER: FmuLog = FmuLog;
    if log::set_logger(&LOGGER).is_ok() {
        log::set_max_level(log::LevelFilter::Trace);
    }
}

fn fmi_err(what: &str, e: impl std::fmt::Display) -> String {
    let last = LAST_FMU_ERROR.with(|l| std::mem::take(&mut *l.borrow_mut()));
    if last.is_empty() {
        format!("{what} failed: {e}")
    } else {
        format!("{what} failed: {last}")
    }
}

impl Fmu {
    pub fn load(path: &Path) -> Result<Fmu, String> {
        let import: Fmi2Import = fmi::import::from_path(path)
            .map_err(|e| format!("{}: cannot load the FMU: {e}", path.display()))?;
        let xml = std::fs::read_to_string(import.archive_path().join("modelDescription.xml"))
            .map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?;
        let info = FmuInfo::parse(path, &xml)?;
        Ok(Fmu { import, info })
    }

    /// Checks that every setting names a parameter or input of this FMU, with an admissible value.
    pub fn check_settings(&self, settings: &Settings) -> Result<(), String> {
        for (name, value) in settings {
            let v = self
                .info
                .var(name)
                .ok_or_else(|| format!("--set {name}: the FMU has no variable of that name"))?;
            if v.causality != "parameter" && v.causality != "input" {
                return Err(format!("--set {name}: is an {} and cannot be set", v.causality));
            }
            if v.min.is_some_and(|m| *value < m) || v.max.is_some_and(|m| *value > m) {
                return Err(format!("--set {name} = {value}: outside [{:?}, {:?}]", v.min, v.max));
            }
        }
        Ok(())
    }

    /// Runs the FMU over the input series and returns the outputs `outputs` (value references of
    /// Real variables) at every grid time.
    pub fn run(
        &self,
        settings: &Settings,
        inputs: &InputSeries,
        outputs: &[u32],
    ) -> Result<Vec<Vec<f64>>, String> {
        self.run_with_tolerance(settings, inputs, outputs, None)
    }

    /// As `run`, with the relative tolerance passed to fmi2SetupExperiment (None: the FMU's own).
    pub fn run_with_tolerance(
        &self,
        settings: &Settings,
        inputs: &InputSeries,
        outputs: &[u32],
        tolerance: Option<f64>,
    ) -> Result<Vec<Vec<f64>>, String> {
        let (mut inst, input_vrs) =
            self.start(settings, &inputs.names, &inputs.values[0], inputs.times[0], tolerance)?;
        let mut out = Vec::with_capacity(inputs.times.len());
        let mut y = vec![0.0; outputs.len()];
        inst.get_real(outputs, &mut y).map_err(|e| fmi_err("fmi2GetReal", e))?;
        out.push(y.clone());
        for k in 1..inputs.times.len() {
            inst.set_real(&input_vrs, &inputs.values[k - 1]).map_err(|e| fmi_err("setting inputs", e))?;
            let (ta, tb) = (inputs.times[k - 1], inputs.times[k]);
            inst.do_step(ta, tb - ta, true).map_err(|e| fmi_err(&format!("fmi2DoStep at t = {ta}"), e))?;
            inst.get_real(outputs, &mut y).map_err(|e| fmi_err("fmi2GetReal", e))?;
            out.push(y.clone());
        }
        Ok(out)
    }

    /// Holds the inputs `values` (of the inputs `names`) from t = 0 until the outputs `outputs`
    /// are steady by `settle`, and returns them then.
    pub fn settle(
        &self,
        settings: &Settings,
        names: &[String],
        values: &[f64],
        outputs: &[u32],
        tolerance: Option<f64>,
        settle: &Settle,
    ) -> Result<Vec<f64>, String> {
        let (mut inst, _) = self.start(settings, names, values, 0.0, tolerance)?;
        let mut y = vec![0.0; outputs.len()];
        let mut settler = Settler::new(&settle.tol);
        let h = settle.step;
        let per_chunk = ((settle.chunk / h).round() as usize).max(1);
        let chunks = ((settle.max_time / (per_chunk as f64 * h)) - 1e-9).ceil().max(1.0) as usize;
        let mut k = 0usize;
        for _ in 0..chunks {
            for _ in 0..per_chunk {
                // Times as multiples of the step: no drift from summing steps.
                let t = k as f64 * h;
                inst.do_step(t, h, true).map_err(|e| fmi_err(&format!("fmi2DoStep at t = {t}"), e))?;
                inst.get_real(outputs, &mut y).map_err(|e| fmi_err("fmi2GetReal", e))?;
                settler.observe(&y);
                k += 1;
            }
            if let Err((c, spread)) = settler.end_chunk() {
                if k / per_chunk == chunks {
                    return Err(format!(
                        "not steady after {} s of simulated time: {} still changed by {spread:.3e} in the \
                         last {} s (steady: less than {:.3e}); raise --settle-time, or the point has no steady state",
                        g(k as f64 * h),
                        settle.names[c],
                        g(per_chunk as f64 * h),
                        settle.tol[c]
                    ));
                }
            } else {
                return Ok(y);
            }
        }
        unreachable!("the last chunk returns")
    }

    /// An instance initialized with `settings` (before initialization) and the inputs `names` at
    /// `values` (during it), at time `t0`; and the value references of those inputs.
    fn start(
        &self,
        settings: &Settings,
        names: &[String],
        values: &[f64],
        t0: f64,
        tolerance: Option<f64>,
    ) -> Result<(InstanceCS, Vec<u32>), String> {
        let mut inst = self
            .import
            .instantiate_cs("eha-tool", false, false)
            .map_err(|e| fmi_err("fmi2Instantiate", e))?;
        let mut reals: (Vec<u32>, Vec<f64>) = (Vec::new(), Vec::new());
        let mut bools: (Vec<u32>, Vec<i32>) = (Vec::new(), Vec::new());
        for (name, value) in settings {
            let v = self.info.var(name).ok_or_else(|| format!("no variable {name} in the FMU"))?;
            match v.kind {
                VarKind::Real => {
                    reals.0.push(v.vr);
                    reals.1.push(*value);
                }
                VarKind::Boolean => {
                    bools.0.push(v.vr);
                    bools.1.push((*value != 0.0) as i32);
                }
            }
        }
        let input_vrs: Vec<u32> = names
            .iter()
            .map(|n| self.info.var(n).map(|v| v.vr).ok_or_else(|| format!("no input {n} in the FMU")))
            .collect::<Result<_, _>>()?;
        inst.setup_experiment(tolerance, t0, None).map_err(|e| fmi_err("fmi2SetupExperiment", e))?;
        inst.set_real(&reals.0, &reals.1).map_err(|e| fmi_err("setting parameters", e))?;
        inst.set_boolean(&bools.0, &bools.1).map_err(|e| fmi_err("setting effect switches", e))?;
        Common::enter_initialization_mode(&mut inst)
            .map_err(|e| fmi_err("fmi2EnterInitializationMode", e))?;
        inst.set_real(&input_vrs, values).map_err(|e| fmi_err("setting inputs", e))?;
        Common::exit_initialization_mode(&mut inst).map_err(|e| fmi_err("fmi2ExitInitializationMode", e))?;
        Ok((inst, input_vrs))
    }
}
