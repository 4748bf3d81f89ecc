//! One FMU instance: the call-sequence state machine of FMI 2.0 Co-Simulation or Model Exchange
//! (the importer chooses in fmi2Instantiate) around a model, and logging through the importer's
//! callback. Everything an instance uses lives in it: there is
//! no global mutable state, so instances in several threads do not interfere.

use std::ffi::{CStr, CString};
use std::sync::Arc;

use fmi_sys::fmi2 as sys;
use serde::{Deserialize, Serialize};

use super::model::{FmuModel, Kind, Phase, State, VarType, Variable};
use super::model_description::{self, LOG_CATEGORIES};
use super::serialize;

/// Status codes of fmi2Functions.h.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Status {
    pub fn code(self) -> sys::fmi2Status {
        match self {
            Status::Ok => sys::fmi2Status_fmi2OK,
            Status::Warning => sys::fmi2Status_fmi2Warning,
            Status::Discard => sys::fmi2Status_fmi2Discard,
            Status::Error => sys::fmi2Status_fmi2Error,
            Status::Fatal => sys::fmi2Status_fmi2Fatal,
        }
    }
}

/// The states of the FMI 2.0 call sequences: Co-Simulation's (asynchronous steps are not offered,
/// and a step never ends in fmi2Discard, so stepInProgress, stepCanceled and stepFailed do not
/// occur) and Model Exchange's (event mode and continuous-time mode instead of stepComplete).
/// docs/fmi.md has the tables of which function is allowed in which state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// Model Exchange only.
    EventMode,
    ContinuousTimeMode,
    Terminated,
    /// An fmi2Error from a step: only the getters, the FMU-state functions, reset, debug logging
    /// and free remain (FMI 2.0, 4.2.4).
    Error,
    Fatal,
}

use Mode::*;

// A Co-Simulation instance is never in event or continuous-time mode, a Model Exchange one never
// in stepComplete: one list serves both interfaces.
const ANY_BUT_FATAL: &[Mode] =
    &[Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode, Terminated, Error];
const READABLE: &[Mode] =
    &[InitializationMode, StepComplete, EventMode, ContinuousTimeMode, Terminated, Error];
const SETTABLE: &[Mode] = &[Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode];
/// fmi2Get*Status (the standard also has stepInProgress and stepFailed, which do not occur here).
const STATUS_READABLE: &[Mode] = &[StepComplete, Terminated];
const RUNNING: &[Mode] = &[StepComplete, EventMode, ContinuousTimeMode];
/// fmi2GetContinuousStates, fmi2GetDerivatives, fmi2GetEventIndicators.
const ME_READABLE: &[Mode] = &[InitializationMode, EventMode, ContinuousTimeMode, Terminated, Error];
const NOMINALS_READABLE: &[Mode] =
    &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated, Error];

/// What fmi2NewDiscreteStates reports.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
}

/// The model an instance runs, as far as its FMU states must match: a state of another model
/// (another variant, another described plant) would be misread.
#[derive(Debug, Default, PartialEq, Eq)]
pub struct Identity {
    guid: String,
    model_identifier: String,
    /// A state of the other interface has modes this one does not know.
    kind: Option<Kind>,
}

impl std::fmt::Display for Identity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} (GUID {}", self.model_identifier, self.guid)?;
        match self.kind {
            Some(k) => write!(f, ", {k:?})"),
            None => write!(f, ")"),
        }
    }
}

/// Whether an instance of interface `kind` can be in `mode`.
fn mode_of(kind: Kind, mode: Mode) -> bool {
    match kind {
        Kind::CoSimulation => !matches!(mode, EventMode | ContinuousTimeMode),
        Kind::ModelExchange => mode != StepComplete,
    }
}

/// What an FMU state (fmi2FMUstate) holds: everything needed to continue bit-identically.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    /// Whose state this is. Not in the byte form: its header carries the GUID, checked before the
    /// payload is read, and the deserializing instance puts its own identity in.
    #[serde(skip)]
    identity: Arc<Identity>,
    mode: Mode,
    start_time: f64,
    tolerance: Option<f64>,
    stop_time: Option<f64>,
    model: M,
}

pub struct Instance<M: FmuModel> {
    name: CString,
    /// The model the GUID selected, kept for fmi2Reset.
    config: M::Config,
    identity: Arc<Identity>,
    /// As the importer passed it (read at instantiation only).
    #[allow(dead_code)]
    resource_location: Option<String>,
    callbacks: sys::fmi2CallbackFunctions,
    logging_on: bool,
    categories: [bool; LOG_CATEGORIES.len()],
    vars: Vec<Variable>,
    kind: Kind,
    /// Model Exchange: the continuous states and the number of event indicators.
    states: Vec<State>,
    n_indicators: usize,
    /// Model Exchange: a value was set in event mode since the last fmi2NewDiscreteStates (the
    /// states may have changed with it: a switch can add or remove one).
    set_in_event_mode: bool,
    /// Start values a tool wrote into the FMU's resources; they replace the built-in defaults.
    start_values: Vec<(usize, f64)>,
    s: Snapshot<M>,
}

/// The file a tool writes into `resources/` to give an FMU new start values (`name = value` lines).
pub const START_VALUES_FILE: &str = "start_values.txt";

/// The local path of a `file:` URI (as importers pass fmuResourceLocation), percent-decoded.
fn path_of_uri(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let rest = rest.strip_prefix("//localhost").or_else(|| rest.strip_prefix("//")).unwrap_or(rest);
    let mut bytes = Vec::with_capacity(rest.len());
    let raw = rest.as_bytes();
    let mut i = 0;
    while i < raw.len() {
        if raw[i] == b'%' && i + 2 < raw.len() {
            let hex = std::str::from_utf8(&raw[i + 1..i + 3]).ok()?;
            bytes.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            bytes.push(raw[i]);
            i += 1;
        }
    }
    let mut path = String::from_utf8(bytes).ok()?;
    // file:///C:/dir on Windows
    if path.len() > 2 && path.as_bytes()[0] == b'/' && path.as_bytes()[2] == b':' {
        path.remove(0);
    }
    Some(std::path::PathBuf::from(path))
}

/// Parses `start_values.txt`; every error names the file, the line and the variable.
fn read_start_values(file: &std::path::Path, vars: &[Variable]) -> Result<Vec<(usize, f64)>, String> {
    let text = match std::fs::read_to_string(file) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(format!("{}: {e}", file.display())),
    };
    let mut out = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let at = format!("{}:{}", file.display(), k + 1);
        let (name, value) = line.split_once('=').ok_or_else(|| format!("{at}: expected `name = value`"))?;
        let (name, value) = (name.trim(), value.trim());
        let i = vars
            .iter()
            .position(|v| v.name == name)
            .ok_or_else(|| format!("{at}: unknown variable {name}"))?;
        let v = match vars[i].var_type {
            VarType::Boolean => match value {
                "true" | "1" => 1.0,
                "false" | "0" => 0.0,
                _ => return Err(format!("{at}: {name} is a Boolean, not {value}")),
            },
            VarType::Real => {
                value.parse::<f64>().map_err(|_| format!("{at}: {name} = {value} is not a number"))?
            }
        };
        out.push((i, v));
    }
    Ok(out)
}

const CAT_WARNING: usize = 0;
const CAT_ERROR: usize = 1;
const CAT_FATAL: usize = 2;
const CAT_CALLS: usize = 3;
const CAT_SOLVER: usize = 4;

/// Why fmi2Instantiate refused; written to the logger when there is one.
pub struct InstantiateError(pub String);

/// Copies a C string argument, refusing NULL and invalid UTF-8.
///
/// # Safety
/// `p` must be NULL or point to a NUL-terminated string.
pub unsafe fn c_str(p: sys::fmi2String, what: &str) -> Result<String, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    CStr::from_ptr(p).to_str().map(str::to_owned).map_err(|_| format!("{what} is not valid UTF-8"))
}

/// Logs through a callback set before an instance exists (fmi2Instantiate's errors).
pub fn log_raw(
    callbacks: &sys::fmi2CallbackFunctions,
    name: &CStr,
    status: Status,
    category: &str,
    message: &str,
) {
    if let Some(logger) = callbacks.logger {
        let msg = CString::new(message.replace('\0', " ")).expect("NULs were replaced");
        let cat = CString::new(category).expect("category names have no NUL");
        // SAFETY: the importer gave this logger; "%s" makes the message safe from format codes.
        unsafe {
            logger(
                callbacks.componentEnvironment,
                name.as_ptr(),
                status.code(),
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}

impl<M: FmuModel> Instance<M> {
    pub fn new(
        name: String,
        kind: Kind,
        guid: String,
        resource_location: Option<String>,
        callbacks: sys::fmi2CallbackFunctions,
        logging_on: bool,
    ) -> Result<Self, InstantiateError> {
        let resources = resource_location.as_deref().and_then(path_of_uri);
        let config = Self::select(&guid, resources.as_deref())?;
        let name = CString::new(name).map_err(|_| InstantiateError("instance name contains NUL".into()))?;
        let vars = M::variables(&config);
        let start_values = match &resources {
            Some(dir) => read_start_values(&dir.join(START_VALUES_FILE), &vars)
                .map_err(|e| InstantiateError(format!("fmi2Instantiate: {e}")))?,
            None => Vec::new(),
        };
        let identity = Arc::new(Identity {
            model_identifier: M::variant(&config).model_identifier,
            guid,
            kind: Some(kind),
        });
        let (states, n_indicators) = (M::states(&config), M::event_indicators(&config));
        let s = Self::fresh(&identity, &config, &vars, &start_values)
            .map_err(|e| InstantiateError(format!("fmi2Instantiate: {e}")))?;
        Ok(Self {
            name,
            config,
            identity,
            resource_location,
            callbacks,
            logging_on,
            categories: [true; LOG_CATEGORIES.len()],
            vars,
            kind,
            states,
            n_indicators,
            set_in_event_mode: false,
            start_values,
            s,
        })
    }

    /// The model whose GUID is the importer's: the one the resources folder describes, if it
    /// does (it is this FMU's own, so it wins over a built-in model with the same interface), or a
    /// built-in one. When none matches, the message says why: the description could not be read,
    /// it (or the resources folder) is missing, or the files come from different builds.
    fn select(guid: &str, resources: Option<&std::path::Path>) -> Result<M::Config, InstantiateError> {
        let mut candidates = Vec::new();
        let mut resource_error = None;
        let folder_exists = resources.is_some_and(|dir| dir.is_dir());
        match resources.filter(|_| folder_exists).map(M::from_resources) {
            Some(Ok(Some(config))) => candidates.push((config, " (described by the resources)")),
            Some(Err(e)) => resource_error = Some(e),
            Some(Ok(None)) | None => {}
        }
        let described = !candidates.is_empty();
        candidates.extend(M::builtin().into_iter().map(|c| (c, "")));
        let mut known = Vec::with_capacity(candidates.len());
        for (config, origin) in candidates {
            let g = model_description::guid::<M>(&config);
            if g == guid {
                return Ok(config);
            }
            known.push(format!("{} {g}{origin}", M::variant(&config).model_identifier));
        }
        let known = known.join(", ");
        let file = M::description_file();
        let what = file.map_or("a model description".to_string(), |f| format!("the plant description {f}"));
        Err(InstantiateError(match (resource_error, resources, file) {
            // A description that cannot be read is the likely reason nothing matches: it comes first.
            (Some(e), _, _) => format!(
                "fmi2Instantiate: {e}; so GUID {guid} matches none of the models this binary implements ({known})"
            ),
            _ if described => format!(
                "fmi2Instantiate: GUID {guid} does not match this binary (it implements {known}); the modelDescription.xml, the resources' model description and the binary do not belong together"
            ),
            // No description was read: the GUID is presumably that of a described plant whose
            // description is missing; a mismatch of builds is the other possibility.
            (None, None, Some(_)) => format!(
                "fmi2Instantiate: GUID {guid} is none of the built-in models ({known}), and the importer gave no fmuResourceLocation (a file: URI) to read {what} from; if this is an FMU of a described plant, its resources/ are needed, else the modelDescription.xml and the binary come from different builds"
            ),
            (None, Some(dir), Some(f)) if !folder_exists => format!(
                "fmi2Instantiate: GUID {guid} is none of the built-in models ({known}), and the resources folder {} does not exist, so {what} was not found there; if this is an FMU of a described plant, its resources/{f} is missing, else the modelDescription.xml and the binary come from different builds",
                dir.display()
            ),
            (None, Some(dir), Some(f)) => format!(
                "fmi2Instantiate: GUID {guid} is none of the built-in models ({known}), and the resources folder {} holds no {f}; if this is an FMU of a described plant, its resources/{f} is missing, else the modelDescription.xml and the binary come from different builds",
                dir.display()
            ),
            (None, _, None) => format!(
                "fmi2Instantiate: GUID {guid} does not match this binary (it implements {known}); the modelDescription.xml and the binary come from different builds"
            ),
        }))
    }

    /// The model as instantiated: its own defaults, then the resource start values.
    fn fresh(
        identity: &Arc<Identity>,
        config: &M::Config,
        vars: &[Variable],
        start_values: &[(usize, f64)],
    ) -> Result<Snapshot<M>, String> {
        let mut model = M::new(config);
        for &(i, v) in start_values {
            match vars[i].var_type {
                VarType::Real => model.set_real(i, v),
                VarType::Boolean => model.set_boolean(i, v != 0.0),
            }
            .map_err(|e| format!("{START_VALUES_FILE}: {e}"))?;
        }
        Ok(Snapshot {
            identity: identity.clone(),
            mode: Instantiated,
            start_time: 0.0,
            tolerance: None,
            stop_time: None,
            model,
        })
    }

    pub fn model(&self) -> &M {
        &self.s.model
    }

    pub fn mode(&self) -> Mode {
        self.s.mode
    }

    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// Refuses a function of the other interface.
    pub fn require_kind(&self, function: &str, kind: Kind) -> Result<(), Status> {
        if self.kind == kind {
            Ok(())
        } else {
            Err(self.error(&format!(
                "{function}: a function of {kind:?}, but this instance was instantiated for {:?}",
                self.kind
            )))
        }
    }

    /// Errors and fatal errors are always reported; other messages follow fmi2SetDebugLogging.
    pub fn log(&self, status: Status, category: usize, message: &str) {
        let always = matches!(status, Status::Error | Status::Fatal);
        if always || (self.logging_on && self.categories[category]) {
            log_raw(&self.callbacks, &self.name, status, LOG_CATEGORIES[category].0, message);
        }
    }

    pub fn error(&self, message: &str) -> Status {
        self.log(Status::Error, CAT_ERROR, message);
        Status::Error
    }

    /// The logCalls line of a call, labelled with the status the call returns.
    pub fn log_call(&self, status: Status, message: impl FnOnce() -> String) {
        if self.logging_on && self.categories[CAT_CALLS] {
            log_raw(&self.callbacks, &self.name, status, LOG_CATEGORIES[CAT_CALLS].0, &message());
        }
    }

    /// A panic inside an entry point: the instance is unusable from now on.
    pub fn fatal(&mut self, function: &str, what: &str) -> Status {
        self.s.mode = Fatal;
        self.log(
            Status::Fatal,
            CAT_FATAL,
            &format!("{function}: internal error ({what}); the instance must be freed"),
        );
        Status::Fatal
    }

    /// Enforces the call sequence: an illegal call is refused and changes nothing.
    pub fn require(&self, function: &str, allowed: &[Mode]) -> Result<(), Status> {
        if allowed.contains(&self.s.mode) {
            Ok(())
        } else {
            Err(self.error(&format!(
                "{function}: illegal call sequence: not allowed in state {:?} (allowed in {:?})",
                self.s.mode, allowed
            )))
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        if let Err(s) = self.require("fmi2SetDebugLogging", ANY_BUT_FATAL) {
            return s;
        }
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                    return self.error(&format!(
                        "fmi2SetDebugLogging: unknown log category \"{c}\" (known: {known:?})"
                    ));
                }
            }
        }
        // FMI 2.0: with loggingOn and a list, only the listed categories are output; without a
        // list, loggingOn applies to all. Switching off a list turns off just those.
        if idx.is_empty() {
            self.categories = [on; LOG_CATEGORIES.len()];
        } else if on {
            self.categories = [false; LOG_CATEGORIES.len()];
            for i in idx {
                self.categories[i] = true;
            }
        } else {
            for i in idx {
                self.categories[i] = false;
            }
        }
        self.logging_on = on || self.categories.iter().any(|&c| c);
        Status::Ok
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        if let Err(s) = self.require("fmi2SetupExperiment", &[Instantiated]) {
            return s;
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0 && t < 1.0) {
                return self.error(&format!("fmi2SetupExperiment: tolerance = {t} must lie in (0, 1)"));
            }
        }
        if !start.is_finite() {
            return self.error(&format!("fmi2SetupExperiment: startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.error(&format!(
                    "fmi2SetupExperiment: stopTime = {stop} must be finite and >= startTime = {start}"
                ));
            }
        }
        self.s.tolerance = tolerance;
        self.s.start_time = start;
        self.s.stop_time = stop;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.require("fmi2EnterInitializationMode", &[Instantiated]) {
            return s;
        }
        self.s.mode = InitializationMode;
        // Outputs may be read during initialization: compute them now; the values are checked on exit.
        let _ = self.s.model.initialize(self.s.start_time, self.s.tolerance);
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.require("fmi2ExitInitializationMode", &[InitializationMode]) {
            return s;
        }
        if let Err(e) = self.s.model.initialize(self.s.start_time, self.s.tolerance) {
            return self.error(&format!("fmi2ExitInitializationMode: {e}"));
        }
        // Parameters that are each admissible can still overflow together (1e308 somewhere): the
        // initial state and every Real variable must be finite, or the run cannot start. Like an
        // inconsistent parameter, this keeps the instance in initialization mode to be repaired.
        if let Some(e) = self.non_finite() {
            return self.error(&format!(
                "fmi2ExitInitializationMode: {e}; the instance stays in initialization mode"
            ));
        }
        self.s.mode = match self.kind {
            Kind::CoSimulation => StepComplete,
            Kind::ModelExchange => EventMode,
        };
        Status::Ok
    }

    /// The first non-finite Real variable, or else the first non-finite number of the model's
    /// state, described for a message.
    fn non_finite(&self) -> Option<String> {
        for (i, v) in self.vars.iter().enumerate() {
            if v.var_type == VarType::Real {
                let x = self.s.model.get_real(i);
                if !x.is_finite() {
                    return Some(format!("{} = {x} is not finite", v.name));
                }
            }
        }
        serialize::first_non_finite(&self.s.model)
            .map(|(path, x)| format!("the model's state is not finite ({path} = {x})"))
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.require("fmi2Terminate", RUNNING) {
            return s;
        }
        self.s.mode = Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.require("fmi2Reset", ANY_BUT_FATAL) {
            return s;
        }
        match Self::fresh(&self.identity, &self.config, &self.vars, &self.start_values) {
            Ok(s) => {
                self.s = s;
                self.set_in_event_mode = false;
                Status::Ok
            }
            Err(e) => self.error(&format!("fmi2Reset: {e}")),
        }
    }

    fn variable(&self, function: &str, vr: u32, ty: VarType) -> Result<usize, Status> {
        match self.vars.get(vr as usize) {
            Some(v) if v.var_type == ty => Ok(vr as usize),
            Some(v) => Err(self.error(&format!(
                "{function}: value reference {vr} is {} of type {:?}, not {ty:?}",
                v.name, v.var_type
            ))),
            None => Err(self.error(&format!(
                "{function}: unknown value reference {vr} (this FMU has {})",
                self.vars.len()
            ))),
        }
    }

    pub fn get_real(&self, vrs: &[u32], out: &mut [f64]) -> Status {
        if let Err(s) = self.require("fmi2GetReal", READABLE) {
            return s;
        }
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match self.variable("fmi2GetReal", *vr, VarType::Real) {
                Ok(i) => {
                    *o = self.s.model.get_real(i);
                    // One comparison per value: an overflow is an error, never a value with OK.
                    if !o.is_finite() {
                        return self.error(&format!(
                            "fmi2GetReal: {} = {} is not finite at t = {} s: the model overflowed (a parameter or input too large for its physics?)",
                            self.vars[i].name,
                            *o,
                            self.s.model.time()
                        ));
                    }
                }
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    pub fn get_boolean(&self, vrs: &[u32], out: &mut [bool]) -> Status {
        if let Err(s) = self.require("fmi2GetBoolean", READABLE) {
            return s;
        }
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match self.variable("fmi2GetBoolean", *vr, VarType::Boolean) {
                Ok(i) => *o = self.s.model.get_boolean(i),
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    fn phase(&self) -> Phase {
        match self.s.mode {
            Instantiated => Phase::Instantiated,
            InitializationMode => Phase::Initialization,
            ContinuousTimeMode => Phase::ContinuousTime,
            _ => Phase::Stepping,
        }
    }

    /// Sets values all or nothing: every value is checked before the first one is set.
    fn set_values<T: Copy>(
        &mut self,
        function: &str,
        ty: VarType,
        vrs: &[u32],
        values: &[T],
        check: fn(&M, usize, T) -> Result<(), String>,
        set: fn(&mut M, usize, T) -> Result<(), String>,
    ) -> Status {
        if let Err(s) = self.require(function, SETTABLE) {
            return s;
        }
        let phase = self.phase();
        for (vr, v) in vrs.iter().zip(values) {
            let i = match self.variable(function, *vr, ty) {
                Ok(i) => i,
                Err(s) => return s,
            };
            let var = &self.vars[i];
            if !var.settable(phase) {
                let msg = format!(
                    "{function}: {} ({:?}, {:?}) cannot be set in state {:?}",
                    var.name, var.causality, var.variability, self.s.mode
                );
                return self.error(&msg);
            }
            if let Err(e) = check(&self.s.model, i, *v) {
                return self.error(&format!("{function}: {e}"));
            }
        }
        for (vr, v) in vrs.iter().zip(values) {
            if let Err(e) = set(&mut self.s.model, *vr as usize, *v) {
                // Checked above: a refusal here is a model bug, reported rather than hidden.
                return self.error(&format!("{function}: {e}"));
            }
        }
        if self.s.mode == InitializationMode {
            let _ = self.s.model.initialize(self.s.start_time, self.s.tolerance);
        }
        if self.s.mode == EventMode {
            self.set_in_event_mode = true;
        }
        Status::Ok
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        self.set_values("fmi2SetReal", VarType::Real, vrs, values, M::check_real, M::set_real)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        self.set_values("fmi2SetBoolean", VarType::Boolean, vrs, values, M::check_boolean, M::set_boolean)
    }

    /// This model has no Integer or String variables: any value reference is unknown.
    pub fn no_variables_of(&self, function: &str, vrs: &[u32], allowed: &[Mode]) -> Status {
        if let Err(s) = self.require(function, allowed) {
            return s;
        }
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => self.error(&format!(
                "{function}: unknown value reference {vr} (this FMU has no variables of that type)"
            )),
        }
    }

    pub fn readable_modes() -> &'static [Mode] {
        READABLE
    }

    pub fn settable_modes() -> &'static [Mode] {
        SETTABLE
    }

    /// The fmi2Get*Status functions are allowed after a step and after fmi2Terminate only.
    pub fn require_status_query(&self, function: &str) -> Result<(), Status> {
        self.require_kind(function, Kind::CoSimulation)?;
        self.require(function, STATUS_READABLE)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if let Err(s) = self.require_kind("fmi2DoStep", Kind::CoSimulation) {
            return s;
        }
        if let Err(s) = self.require("fmi2DoStep", &[StepComplete]) {
            return s;
        }
        let now = self.s.model.time();
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!("fmi2DoStep: communicationStepSize = {h} must be finite and > 0"));
        }
        if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
            return self.error(&format!(
                "fmi2DoStep: currentCommunicationPoint = {t} differs from the FMU's time {now}"
            ));
        }
        if let Some(stop) = self.s.stop_time {
            // FMI 2.0: no step past a defined stop time; the tolerance absorbs round-off of
            // communication points summed by the master.
            if now + h > stop + 1e-9 * stop.abs().max(h).max(1.0) {
                return self.error(&format!(
                    "fmi2DoStep: the step from t = {t} with h = {h} ends at {}, past the stopTime = {stop} given to fmi2SetupExperiment",
                    now + h
                ));
            }
        }
        match self.s.model.do_step(h) {
            Ok(()) => {
                if self.logging_on && self.categories[CAT_SOLVER] {
                    self.log(Status::Ok, CAT_SOLVER, &self.s.model.solver_summary());
                }
                let warnings = self.s.model.take_warnings();
                for w in &warnings {
                    self.warn(&format!("fmi2DoStep from t = {t} with h = {h}: {w}"));
                }
                if warnings.is_empty() {
                    Status::Ok
                } else {
                    Status::Warning
                }
            }
            Err(e) => {
                self.s.mode = Error;
                self.error(&format!("fmi2DoStep from t = {t} with h = {h}: {e}"))
            }
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.s.model.time()
    }

    pub fn get_state(&self) -> Result<Box<Snapshot<M>>, Status> {
        self.require("fmi2GetFMUstate", ANY_BUT_FATAL)?;
        Ok(Box::new(self.s.clone()))
    }

    pub fn store_state(&self, into: &mut Snapshot<M>) -> Status {
        if let Err(s) = self.require("fmi2GetFMUstate", ANY_BUT_FATAL) {
            return s;
        }
        into.clone_from(&self.s);
        Status::Ok
    }

    pub fn set_state(&mut self, from: &Snapshot<M>) -> Status {
        if let Err(s) = self.require("fmi2SetFMUstate", ANY_BUT_FATAL) {
            return s;
        }
        if !Arc::ptr_eq(&from.identity, &self.identity)
            && *from.identity != *self.identity
            && !self.same_model(&from.identity)
        {
            return self.error(&format!(
                "fmi2SetFMUstate: the FMU state belongs to the model {}, not to this instance's model {}; the instance is unchanged",
                from.identity, self.identity
            ));
        }
        if !mode_of(self.kind, from.mode) {
            return self.error(&format!(
                "fmi2SetFMUstate: the FMU state was taken in {:?}, a state of the other interface than this instance's {:?}; the instance is unchanged",
                from.mode, self.kind
            ));
        }
        self.s.clone_from(from);
        Status::Ok
    }

    /// Whether `other` is this instance's model (whatever the interface it was taken in).
    fn same_model(&self, other: &Identity) -> bool {
        other.guid == self.identity.guid && other.model_identifier == self.identity.model_identifier
    }

    /// Whether a state is this model's (for states that are overwritten in place).
    pub fn owns(&self, state: &Snapshot<M>) -> bool {
        self.same_model(&state.identity)
    }

    pub fn serialize(&self, state: &Snapshot<M>) -> Result<Vec<u8>, Status> {
        self.require("fmi2SerializeFMUstate", ANY_BUT_FATAL)?;
        if !self.owns(state) {
            return Err(self.error(&format!(
                "fmi2SerializeFMUstate: the FMU state belongs to the model {}, not to this instance's model {}",
                state.identity, self.identity
            )));
        }
        serialize::to_bytes(&self.identity.guid, state)
            .map_err(|e| self.error(&format!("fmi2SerializeFMUstate: {e}")))
    }

    /// The state in the bytes, if they are one of this model's: the header, the checksum, and
    /// then every number (a crafted payload with a correct checksum can hold NaN).
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, Status> {
        self.require("fmi2DeSerializeFMUstate", ANY_BUT_FATAL)?;
        let mut state: Snapshot<M> = serialize::from_bytes(&self.identity.guid, bytes)
            .map_err(|e| self.error(&format!("fmi2DeSerializeFMUstate: {e}")))?;
        if let Some((path, x)) = serialize::first_non_finite(&state) {
            return Err(self.error(&format!(
                "fmi2DeSerializeFMUstate: the serialized FMU state holds a non-finite number ({path} = {x}): it is no state this FMU can have written"
            )));
        }
        if !mode_of(self.kind, state.mode) {
            return Err(self.error(&format!(
                "fmi2DeSerializeFMUstate: the FMU state was taken in {:?}, which this {:?} instance cannot be in",
                state.mode, self.kind
            )));
        }
        state.identity = self.identity.clone();
        Ok(state)
    }

    pub fn warn(&self, message: &str) {
        self.log(Status::Warning, CAT_WARNING, message);
    }

    // Model Exchange (FMI 2.0, 3.2.3). Every function checks the interface and the mode, then
    // the sizes of the arrays; a refused call changes nothing.

    fn require_me(&self, function: &str, allowed: &[Mode]) -> Result<(), Status> {
        self.require_kind(function, Kind::ModelExchange)?;
        self.require(function, allowed)
    }

    fn require_len(&self, function: &str, what: &str, n: usize, expected: usize) -> Result<(), Status> {
        if n == expected {
            Ok(())
        } else {
            Err(self.error(&format!("{function}: {what} = {n}, but the model has {expected}")))
        }
    }

    pub fn n_states(&self) -> usize {
        self.states.len()
    }

    pub fn n_event_indicators(&self) -> usize {
        self.n_indicators
    }

    pub fn enter_event_mode(&mut self) -> Status {
        if let Err(s) = self.require_me("fmi2EnterEventMode", &[EventMode, ContinuousTimeMode]) {
            return s;
        }
        self.s.mode = EventMode;
        Status::Ok
    }

    /// Nothing in these models changes discretely by itself: the event iteration ends at once.
    /// A value set in event mode may have changed the states (a switch adds or removes one), so
    /// then the importer is told to read them and their nominals again.
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, Status> {
        self.require_me("fmi2NewDiscreteStates", &[EventMode])?;
        let changed = std::mem::take(&mut self.set_in_event_mode);
        Ok(EventInfo {
            new_discrete_states_needed: false,
            terminate_simulation: false,
            nominals_changed: changed,
            values_changed: changed,
        })
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        if let Err(s) = self.require_me("fmi2EnterContinuousTimeMode", &[EventMode]) {
            return s;
        }
        self.s.mode = ContinuousTimeMode;
        Status::Ok
    }

    /// Returns the status (a warning when the model found something at this point); the model
    /// never asks for an event or the end of the simulation here.
    pub fn completed_integrator_step(&mut self) -> Status {
        if let Err(s) = self.require_me("fmi2CompletedIntegratorStep", &[ContinuousTimeMode]) {
            return s;
        }
        self.s.model.completed_integrator_step();
        let warnings = self.s.model.take_warnings();
        let t = self.s.model.time();
        for w in &warnings {
            self.warn(&format!("fmi2CompletedIntegratorStep at t = {t}: {w}"));
        }
        if warnings.is_empty() {
            Status::Ok
        } else {
            Status::Warning
        }
    }

    pub fn set_time(&mut self, t: f64) -> Status {
        if let Err(s) = self.require_me("fmi2SetTime", &[EventMode, ContinuousTimeMode]) {
            return s;
        }
        // Not bounded by a defined stop time: an importer's integrator evaluates the derivatives
        // beyond its output points (CVODE steps past them and interpolates back).
        if !t.is_finite() {
            return self.error(&format!("fmi2SetTime: time = {t} is not finite"));
        }
        self.s.model.set_time(t);
        Status::Ok
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        if let Err(s) = self.require_me("fmi2SetContinuousStates", &[ContinuousTimeMode]) {
            return s;
        }
        if let Err(s) = self.require_len("fmi2SetContinuousStates", "nx", x.len(), self.states.len()) {
            return s;
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return self.error(&format!(
                "fmi2SetContinuousStates: x[{k}] ({}) = {} is not finite",
                self.vars[self.states[k].variable].name, x[k]
            ));
        }
        match self.s.model.set_states(x) {
            Ok(()) => Status::Ok,
            Err(e) => self.error(&format!("fmi2SetContinuousStates: {e}")),
        }
    }

    /// Checks that every value is finite (naming the variable) after `fill` wrote them.
    fn finite_or_error(&self, function: &str, values: &[f64], name: impl Fn(usize) -> String) -> Status {
        match values.iter().position(|v| !v.is_finite()) {
            None => Status::Ok,
            Some(k) => self.error(&format!(
                "{function}: {} = {} is not finite at t = {} s: the model overflowed (a parameter or input too large for its physics?)",
                name(k),
                values[k],
                self.s.model.time()
            )),
        }
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> Status {
        if let Err(s) = self.require_me("fmi2GetContinuousStates", ME_READABLE) {
            return s;
        }
        if let Err(s) = self.require_len("fmi2GetContinuousStates", "nx", x.len(), self.states.len()) {
            return s;
        }
        self.s.model.get_states(x);
        self.finite_or_error("fmi2GetContinuousStates", x, |k| {
            self.vars[self.states[k].variable].name.clone()
        })
    }

    pub fn get_derivatives(&self, dx: &mut [f64]) -> Status {
        if let Err(s) = self.require_me("fmi2GetDerivatives", ME_READABLE) {
            return s;
        }
        if let Err(s) = self.require_len("fmi2GetDerivatives", "nx", dx.len(), self.states.len()) {
            return s;
        }
        for (d, st) in dx.iter_mut().zip(&self.states) {
            *d = self.s.model.get_real(st.derivative);
        }
        self.finite_or_error("fmi2GetDerivatives", dx, |k| self.vars[self.states[k].derivative].name.clone())
    }

    pub fn get_event_indicators(&self, z: &mut [f64]) -> Status {
        if let Err(s) = self.require_me("fmi2GetEventIndicators", ME_READABLE) {
            return s;
        }
        if let Err(s) = self.require_len("fmi2GetEventIndicators", "ni", z.len(), self.n_indicators) {
            return s;
        }
        self.s.model.get_event_indicators(z);
        self.finite_or_error("fmi2GetEventIndicators", z, |k| format!("event indicator {k}"))
    }

    pub fn get_nominals(&self, out: &mut [f64]) -> Status {
        if let Err(s) = self.require_me("fmi2GetNominalsOfContinuousStates", NOMINALS_READABLE) {
            return s;
        }
        if let Err(s) =
            self.require_len("fmi2GetNominalsOfContinuousStates", "nx", out.len(), self.states.len())
        {
            return s;
        }
        self.s.model.nominals(out);
        Status::Ok
    }

    /// Both interfaces: from the model's Jacobian at the current state and inputs.
    pub fn get_directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        const F: &str = "fmi2GetDirectionalDerivative";
        if let Err(s) = self.require(F, READABLE) {
            return s;
        }
        let mut u = Vec::with_capacity(unknowns.len());
        for vr in unknowns {
            match self.variable(F, *vr, VarType::Real) {
                Ok(i) => u.push(i),
                Err(s) => return s,
            }
        }
        let mut k = Vec::with_capacity(knowns.len());
        for vr in knowns {
            match self.variable(F, *vr, VarType::Real) {
                Ok(i) => k.push(i),
                Err(s) => return s,
            }
        }
        if let Some(j) = seed.iter().position(|v| !v.is_finite()) {
            return self.error(&format!("{F}: dvKnown[{j}] = {} is not finite", seed[j]));
        }
        if let Err(e) = self.s.model.directional_derivative(&u, &k, seed, out) {
            return self.error(&format!("{F}: {e}"));
        }
        self.finite_or_error(F, out, |j| format!("the derivative of {}", self.vars[u[j]].name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_become_paths() {
        assert_eq!(
            path_of_uri("file:///tmp/a%20b/resources").unwrap(),
            std::path::PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(path_of_uri("file:/tmp/x").unwrap(), std::path::PathBuf::from("/tmp/x"));
        assert_eq!(path_of_uri("file://localhost/tmp/x").unwrap(), std::path::PathBuf::from("/tmp/x"));
        assert!(path_of_uri("http://host/x").is_none());
    }
}
