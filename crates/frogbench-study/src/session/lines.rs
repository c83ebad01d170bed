//! The line of a dotted key (`run.numerics.fine_step_us`, `run.irregularities[1].kind`) in a
//! session's TOML text, for the messages of range errors found after deserialising (the
//! lookup itself is [`crate::data::file::key_line`], shared with the data files).

use super::SessionError;
pub(crate) use crate::data::file::{key_line, line_at, line_suffix};

impl SessionError {
    /// The error with the line of its key in the session's TOML `text` (range errors are found
    /// after deserialising, where the lines are gone).
    pub(super) fn with_line(self, text: &str) -> SessionError {
        match self {
            SessionError::Invalid {
                path,
                line: 0,
                key,
                why,
            } => SessionError::Invalid {
                path,
                line: key_line(text, &key),
                key,
                why,
            },
            e => e,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::key_line;

    #[test]
    fn keys_are_found_in_tables_arrays_and_dotted_keys() {
        let text = "schema = 1\n\n[run]\nspeed_kmh = 0\nnumerics.fine_step_us = 3\n\n\
                    [[run.irregularities]]\nkind = \"dip\"\n\n[[run.irregularities]]\n\
                    kind = \"x\"\nw = [1, 2]\n";
        assert_eq!(key_line(text, "schema"), 1);
        assert_eq!(key_line(text, "run.speed_kmh"), 4);
        assert_eq!(key_line(text, "run.numerics.fine_step_us"), 5);
        assert_eq!(key_line(text, "run.irregularities[1].kind"), 11);
        assert_eq!(key_line(text, "run.irregularities[1].w"), 12);
        // A key left at its default: the line of its table.
        assert_eq!(key_line(text, "run.friction"), 3);
        assert_eq!(key_line(text, "vehicle.model"), 0);
    }
}
