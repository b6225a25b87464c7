//! The importer's logger, wrapped so that any message is safe: the callback always receives the format `"%s"` and
//! one pre-formatted argument, so a `%` in a message (a file name, a percentage) is never read as a directive.
//! Categories come from `<LogCategories>`; `fmi2SetDebugLogging` switches them. Errors and fatal errors are
//! logged even when debug logging is off, because they explain a failed call.
//!
//! An FMI 3.0 instance logs through `fmi3LogMessageCallback` (no instance name, no format string) instead; the
//! logger also says which standard its instance was created through, so that messages name that standard's
//! functions.

use crate::fmi3::sys::{fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3Status};
use crate::sys::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::ffi::CString;

/// The FMI standard whose functions created an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

/// The importer's callback.
#[derive(Clone, Copy)]
enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

/// Where the log messages of one instance go.
pub struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    /// The model's `<LogCategories>`.
    categories: &'static [&'static str],
    /// Per entry of `categories`: switched on by `fmi2SetDebugLogging`.
    enabled: Vec<bool>,
}

/// The category used for a message of a given status.
pub fn category_for(status: fmi2Status) -> &'static str {
    match status {
        fmi2Status::fmi2OK | fmi2Status::fmi2Pending => "logEvents",
        fmi2Status::fmi2Warning => "logStatusWarning",
        fmi2Status::fmi2Discard => "logStatusDiscard",
        fmi2Status::fmi2Error => "logStatusError",
        fmi2Status::fmi2Fatal => "logStatusFatal",
    }
}

/// A `CString` from any text: interior NUL bytes (which C cannot carry) are replaced by spaces.
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

impl Logger {
    /// A logger over the importer's callback (`None` = messages are dropped). Debug logging starts as requested by
    /// `fmi2Instantiate(..., loggingOn)`, with every one of `categories` enabled.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
        categories: &'static [&'static str],
    ) -> Self {
        Logger {
            callback: Callback::Fmi2(callback),
            environment,
            instance_name: c_string(instance_name),
            logging_on,
            categories,
            enabled: vec![true; categories.len()],
        }
    }

    /// A logger over an FMI 3.0 importer's `logMessage` callback, otherwise as [`Logger::new`].
    pub fn new_fmi3(
        callback: fmi3LogMessageCallback,
        environment: fmi3InstanceEnvironment,
        instance_name: &str,
        logging_on: bool,
        categories: &'static [&'static str],
    ) -> Self {
        Logger {
            callback: Callback::Fmi3(callback),
            ..Logger::new(None, environment, instance_name, logging_on, categories)
        }
    }

    /// The standard of the importer's callback.
    pub fn standard(&self) -> Standard {
        match self.callback {
            Callback::Fmi2(_) => Standard::Fmi2,
            Callback::Fmi3(_) => Standard::Fmi3,
        }
    }

    /// `fmi2SetDebugLogging` / `fmi3SetDebugLogging`: with no categories, switch all of them; otherwise switch the named ones.
    /// An unknown category name is an error that names it and lists the known ones (nothing is changed then).
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[String],
    ) -> Result<(), String> {
        let mut indices = Vec::with_capacity(categories.len());
        for name in categories {
            match self.categories.iter().position(|c| c == name) {
                Some(i) => indices.push(i),
                None => {
                    return Err(format!(
                        "{}: unknown log category \"{name}\" (known: {})",
                        match self.standard() {
                            Standard::Fmi2 => "fmi2SetDebugLogging",
                            Standard::Fmi3 => "fmi3SetDebugLogging",
                        },
                        self.categories.join(", ")
                    ));
                }
            }
        }
        self.logging_on = logging_on;
        if indices.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = logging_on);
        } else {
            indices
                .into_iter()
                .for_each(|i| self.enabled[i] = logging_on);
        }
        Ok(())
    }

    /// Would a message in this category reach the importer? Errors always do.
    pub fn is_enabled(&self, status: fmi2Status, category: &str) -> bool {
        let connected = match self.callback {
            Callback::Fmi2(callback) => callback.is_some(),
            Callback::Fmi3(callback) => callback.is_some(),
        };
        if !connected {
            return false;
        }
        if matches!(status, fmi2Status::fmi2Error | fmi2Status::fmi2Fatal) {
            return true;
        }
        self.logging_on
            && self
                .categories
                .iter()
                .position(|c| *c == category)
                .is_some_and(|i| self.enabled[i])
    }

    /// Send one message in the category that belongs to its status.
    pub fn log(&self, status: fmi2Status, message: &str) {
        self.log_in(status, category_for(status), message);
    }

    /// Send one message in an explicit category (e.g. `logCalls`).
    pub fn log_in(&self, status: fmi2Status, category: &str, message: &str) {
        if !self.is_enabled(status, category) {
            return;
        }
        let category = c_string(category);
        let message = c_string(message);
        // SAFETY: the importer gave us this callback and environment when it instantiated the FMU and guarantees
        // they stay valid for the lifetime of the instance; all strings are NUL-terminated and outlive the call.
        match self.callback {
            Callback::Fmi2(Some(callback)) => unsafe {
                callback(
                    self.environment,
                    self.instance_name.as_ptr(),
                    status,
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                );
            },
            Callback::Fmi3(Some(callback)) => unsafe {
                callback(
                    self.environment,
                    fmi3Status::from(status),
                    category.as_ptr(),
                    message.as_ptr(),
                );
            },
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }
}
