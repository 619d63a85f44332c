//! Result files: ParaView VTU/PVD series and CSV histories.

pub mod history;
pub mod plot;
pub mod vtu;

pub use history::CsvHistory;
pub use vtu::{write_vtu, NodalField, OutputError, PvdSeries};
