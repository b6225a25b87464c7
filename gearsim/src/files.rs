//! Output folders and files of every subcommand: the folder created and proved writable up front (so an
//! unwritable `--out` fails before any computation), CSV through the `csv` crate with one number format, JSON and
//! text files.

use crate::cli_error::CliError;
use std::fs::File;
use std::path::{Path, PathBuf};

/// Creates `dir` (and parents) and proves it writable by creating and removing a probe file.
pub fn prepare_dir(dir: &Path) -> Result<PathBuf, CliError> {
    let unwritable = |e: std::io::Error| CliError::Unwritable {
        what: "output folder (--out)",
        path: dir.to_path_buf(),
        message: format!("{e}; --out must be a folder that can be created and written"),
    };
    std::fs::create_dir_all(dir).map_err(unwritable)?;
    let probe = dir.join(".gearsim-write-probe");
    File::create(&probe).map_err(unwritable)?;
    std::fs::remove_file(&probe).map_err(unwritable)?;
    Ok(dir.to_path_buf())
}

/// The number format of every CSV cell: the shortest text that reads back to the same `f64`, in plain decimals
/// for 1e-4 ≤ |v| < 1e15 (and 0), in scientific notation otherwise (so 1e-9 does not become nine zeros).
pub fn format_number(v: f64) -> String {
    let magnitude = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-4..1e15).contains(&magnitude) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A CSV file with a header record, written through the `csv` crate (quoting where a cell needs it).
pub struct CsvFile {
    path: PathBuf,
    writer: csv::Writer<File>,
}

impl CsvFile {
    /// Creates `path` and writes the `header` columns.
    pub fn create(path: &Path, header: &[&str]) -> Result<Self, CliError> {
        let writer = csv::Writer::from_path(path).map_err(|e| csv_error(path, e))?;
        let mut csv = Self {
            path: path.to_path_buf(),
            writer,
        };
        csv.record(header.iter().copied())?;
        Ok(csv)
    }

    /// Writes one row of numbers in [`format_number`]'s format.
    pub fn row(&mut self, values: &[f64]) -> Result<(), CliError> {
        self.record(values.iter().map(|v| format_number(*v)))
    }

    /// Writes one row of text cells (numbers among them formatted with [`format_number`]).
    pub fn record<I, T>(&mut self, cells: I) -> Result<(), CliError>
    where
        I: IntoIterator<Item = T>,
        T: AsRef<[u8]>,
    {
        self.writer
            .write_record(cells)
            .map_err(|e| csv_error(&self.path, e))
    }

    /// Flushes the file.
    pub fn finish(mut self) -> Result<PathBuf, CliError> {
        self.writer.flush().map_err(|e| io_error(&self.path, e))?;
        Ok(self.path)
    }
}

/// Writes `value` as pretty JSON to `path`.
pub fn write_json(path: &Path, value: &impl serde::Serialize) -> Result<(), CliError> {
    let text = serde_json::to_string_pretty(value).map_err(|e| CliError::Unwritable {
        what: "JSON file",
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    write_text(path, &(text + "\n"))
}

/// Writes `text` to `path`.
pub fn write_text(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text).map_err(|e| io_error(path, e))
}

fn io_error(path: &Path, e: impl std::fmt::Display) -> CliError {
    CliError::Unwritable {
        what: "file",
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

fn csv_error(path: &Path, e: csv::Error) -> CliError {
    io_error(path, e)
}
