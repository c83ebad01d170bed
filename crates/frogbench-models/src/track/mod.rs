//! Track models: the moving track of the vehicle-turnout simulation (`moving`) and the 2-D
//! finite-element track with per-sleeper supports (`fe`).

pub mod fe;
pub mod moving;
