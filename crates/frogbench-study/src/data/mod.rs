//! The data files a session names, read into the models' SI types: vehicle data
//! (`profiles/vehicles/*.toml`, [`vehicle`]), the moving track's data (`profiles/tracks/*.toml`,
//! [`track`]), the FE track cases with their tables ([`fe_case`]) and the session's track
//! irregularities with their measured files ([`alignment`]), with the shared steps of
//! reading them ([`file`]: the input primitive, deserialising with the key path, range checks
//! naming the file, the line and the key), and the FE track's results in the case's units
//! with the thesis' elasticity objective ([`fe_report`]). Field names carry their units (`mass_kg`,
//! `flangeway_mm`); each reader converts them once, through `units`, into the models' fields.

pub mod alignment;
pub mod fe_case;
pub mod fe_report;
pub mod file;
pub mod track;
pub mod vehicle;

#[cfg(test)]
mod tests;
