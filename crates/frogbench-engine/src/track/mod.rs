//! Track models: the moving track of the vehicle-turnout simulation (`moving`) and the 2-D
//! finite-element track with per-sleeper supports (`fe`).

// The FE track model is being reworked in parallel (its own branch); its casts are left to
// that change and not linted here yet. Its inputs are range-checked by its case reader.
#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
pub mod fe;
pub mod moving;
