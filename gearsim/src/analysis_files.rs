//! Output folders and files of the analysis subcommands: created up front so an unwritable folder fails before
//! any computation, and streamed CSV writing.

use crate::cli_error::CliError;
use std::fs::File;
use std::io::{BufWriter, Write};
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

/// A buffered CSV file with a header line.
pub struct CsvFile {
    path: PathBuf,
    writer: BufWriter<File>,
}

impl CsvFile {
    /// Creates `path` and writes the `header` columns.
    pub fn create(path: &Path, header: &[&str]) -> Result<Self, CliError> {
        let file = File::create(path).map_err(|e| io_error(path, e))?;
        let mut csv = Self {
            path: path.to_path_buf(),
            writer: BufWriter::new(file),
        };
        csv.line(&header.join(","))?;
        Ok(csv)
    }

    /// Writes one row of numbers (full precision, `{:e}`-free shortest round-trip form).
    pub fn row(&mut self, values: &[f64]) -> Result<(), CliError> {
        let text: Vec<String> = values.iter().map(|v| format!("{v}")).collect();
        self.line(&text.join(","))
    }

    /// Writes one preformatted line.
    pub fn line(&mut self, text: &str) -> Result<(), CliError> {
        writeln!(self.writer, "{text}").map_err(|e| io_error(&self.path, e))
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
    std::fs::write(path, text + "\n").map_err(|e| io_error(path, e))
}

/// Writes `text` to `path`.
pub fn write_text(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text).map_err(|e| io_error(path, e))
}

fn io_error(path: &Path, e: std::io::Error) -> CliError {
    CliError::Unwritable {
        what: "file",
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}
