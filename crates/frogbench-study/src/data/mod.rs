//! The data files a session names, read into the models' SI types.

pub mod fe_case;
