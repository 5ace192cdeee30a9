//! The library half of the `edisc` command: the point-file format, the JSON certificate format
//! and the commands themselves, so that tests and fuzz targets exercise exactly what the binary
//! runs.

pub mod certjson;
mod clip;
pub mod cmd;
pub mod plot;
pub mod pointfile;
pub mod progress;
pub mod svg;
