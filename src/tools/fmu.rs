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

/// Inputs on the communication grid: `values[k]` holds the inputs at `times[k]`, set before the
/// step from `times[k]` (as fmpy's simulate_fmu and SPEC's traces do) and held over it when the
/// step is at most `MAX_HOLD`; a longer step is cut into sub-steps of at most `MAX_HOLD`, each
/// starting from the inputs interpolated linearly between `values[k]` and `values[k + 1]`.
#[derive(Clone, Debug)]
pub struct InputSeries {
    pub times: Vec<f64>,
    pub names: Vec<String>,
    pub values: Vec<Vec<f64>>,
}

/// The longest time an input is held constant, s: SPEC's communication grid. Data sampled more
/// coarsely (a recorder's 5 ms) describe inputs that move between the samples (a set point that
/// ramps); held over a whole sample, a ramp becomes a staircase whose every stair kicks a stiff,
/// high-gain servo. On eha_vane's position servo (22 rad/s of speed set point per mm of position
/// error, 0.6 N m s/rad) a 5 ms stair of a ramp is a torque impulse of about 10 N m, and where the
/// shaft reverses through its Coulomb and bypass region a train of them makes the sampled torque
/// follow a 0.05 % change of the pump's leak by 1.4 N m: its cost (noise-free, 1 = noise) was a
/// needle, 10 at 0.1 % off, on a rugged plateau of 4 to 12 out to 2 %, where Levenberg-Marquardt
/// stalls in a pit. Held over at most 1 ms, it is a parabola: 0.001 at 0.1 %, 0.5 at 2 %.
pub const MAX_HOLD: f64 = 1e-3;

/// The sub-steps a communication step of length `h` is cut into, each at most `MAX_HOLD` (with a
/// relative margin, so that a 1 ms step of a 1 ms grid, a little over by rounding, stays one).
pub fn sub_steps(h: f64) -> usize {
    ((h / MAX_HOLD) * (1.0 - 1e-9)).ceil().max(1.0) as usize
}

/// The energy counters' switch (its value reference) when a run that reads `outputs` should
/// turn them off: the FMU's annotation names them, none of them is read, and `settings` do not
/// set the switch. They integrate at every evaluation (12 % of a run of ddh) and change no other
/// output.
fn counters_off(info: &FmuInfo, settings: &Settings, outputs: &[u32]) -> Option<u32> {
    let e = info.energy_counters.as_ref()?;
    let switch = info.var(&e.switch)?;
    let read = |name: &String| info.var(name).is_some_and(|v| outputs.contains(&v.vr));
    let set = settings.iter().any(|(n, _)| *n == e.switch);
    (switch.kind == VarKind::Boolean && !set && !e.outputs.iter().any(read)).then_some(switch.vr)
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
            self.start(settings, &inputs.names, &inputs.values[0], inputs.times[0], tolerance, outputs)?;
        let mut out = Vec::with_capacity(inputs.times.len());
        let mut y = vec![0.0; outputs.len()];
        inst.get_real(outputs, &mut y).map_err(|e| fmi_err("fmi2GetReal", e))?;
        out.push(y.clone());
        let mut u = vec![0.0; input_vrs.len()];
        for k in 1..inputs.times.len() {
            let (ta, tb) = (inputs.times[k - 1], inputs.times[k]);
            let (ua, ub) = (&inputs.values[k - 1], &inputs.values[k]);
            // Inputs that hold need no sub-steps: interpolated, they would be the same.
            let n = if ua == ub { 1 } else { sub_steps(tb - ta) };
            for j in 0..n {
                let s = j as f64 / n as f64;
                let t = if j == 0 { ta } else { ta + (tb - ta) * s };
                let t_next = if j + 1 == n { tb } else { ta + (tb - ta) * ((j + 1) as f64 / n as f64) };
                for ((v, a), b) in u.iter_mut().zip(ua).zip(ub) {
                    *v = if j == 0 { *a } else { a + (b - a) * s };
                }
                inst.set_real(&input_vrs, &u).map_err(|e| fmi_err("setting inputs", e))?;
                inst.do_step(t, t_next - t, true)
                    .map_err(|e| fmi_err(&format!("fmi2DoStep at t = {t}"), e))?;
            }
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
        let (mut inst, _) = self.start(settings, names, values, 0.0, tolerance, outputs)?;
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
    /// `values` (during it), at time `t0`, to read `outputs`; and the value references of those
    /// inputs.
    fn start(
        &self,
        settings: &Settings,
        names: &[String],
        values: &[f64],
        t0: f64,
        tolerance: Option<f64>,
        outputs: &[u32],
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
        if let Some(vr) = counters_off(&self.info, settings, outputs) {
            bools.0.push(vr);
            bools.1.push(0);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_counters_are_off_unless_one_is_read_or_the_switch_is_set() {
        let xml = r#"<fmiModelDescription guid="g"><CoSimulation modelIdentifier="m"/><ModelVariables>
            <ScalarVariable name="energy.enabled" valueReference="7" causality="parameter"><Boolean start="true"/></ScalarVariable>
            <ScalarVariable name="p" valueReference="1" causality="output"><Real unit="Pa"/></ScalarVariable>
            <ScalarVariable name="energy.E_loss" valueReference="2" causality="output"><Real unit="J"/></ScalarVariable>
            <ScalarVariable name="E_stored" valueReference="3" causality="output"><Real unit="J"/></ScalarVariable>
            </ModelVariables><VendorAnnotations><Tool name="eha"><Annotations>
            <EnergyCounters switch="energy.enabled" outputs="energy.E_loss E_stored"/>
            </Annotations></Tool></VendorAnnotations></fmiModelDescription>"#;
        let info = FmuInfo::parse(Path::new("m.fmu"), xml).unwrap();
        let none: Settings = Vec::new();
        assert_eq!(counters_off(&info, &none, &[1]), Some(7));
        assert_eq!(counters_off(&info, &none, &[]), Some(7));
        // A counter read, under either name, keeps them on.
        assert_eq!(counters_off(&info, &none, &[1, 2]), None);
        assert_eq!(counters_off(&info, &none, &[3]), None);
        // The user's own setting of the switch, either way, is kept.
        assert_eq!(counters_off(&info, &vec![("energy.enabled".to_string(), 1.0)], &[1]), None);
        assert_eq!(counters_off(&info, &vec![("energy.enabled".to_string(), 0.0)], &[1]), None);
        // An FMU without the annotation runs as it is.
        let bare = FmuInfo { energy_counters: None, ..info };
        assert_eq!(counters_off(&bare, &none, &[1]), None);
    }

    #[test]
    fn steps_longer_than_the_hold_are_cut_into_sub_steps_of_at_most_the_hold() {
        // SPEC's 1 ms grid, a little over or under by rounding, is one step, as before.
        assert_eq!(sub_steps(1e-3), 1);
        assert_eq!(sub_steps(1e-3 * (1.0 + 1e-12)), 1);
        assert_eq!(sub_steps(0.5e-3), 1);
        // A recorder's 5 ms: five holds of 1 ms; 10 ms: ten; 2.5 ms: three of 0.83 ms.
        assert_eq!(sub_steps(5e-3), 5);
        assert_eq!(sub_steps(0.01), 10);
        assert_eq!(sub_steps(2.5e-3), 3);
    }
}
