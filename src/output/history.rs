//! CSV histories: one row per committed increment, columns fixed at creation.

use std::fs::File;
use std::path::{Path, PathBuf};

use super::vtu::OutputError;

pub struct CsvHistory {
    path: PathBuf,
    writer: csv::Writer<File>,
    columns: usize,
}

impl CsvHistory {
    pub fn create(path: &Path, header: &[&str]) -> Result<Self, OutputError> {
        let err = |e: csv::Error| OutputError::Io { path: path.into(), source: std::io::Error::other(e) };
        let mut writer = csv::Writer::from_path(path).map_err(err)?;
        writer.write_record(header).map_err(err)?;
        Ok(CsvHistory { path: path.into(), writer, columns: header.len() })
    }

    pub fn push(&mut self, row: &[f64]) -> Result<(), OutputError> {
        assert_eq!(row.len(), self.columns, "CSV row width");
        let err = |e: csv::Error| OutputError::Io { path: self.path.clone(), source: std::io::Error::other(e) };
        // Display prints the shortest text that parses back to the same f64.
        self.writer.write_record(row.iter().map(|v| v.to_string())).map_err(err)?;
        self.writer.flush().map_err(|source| OutputError::Io { path: self.path.clone(), source })
    }
}
