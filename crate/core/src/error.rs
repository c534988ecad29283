//! The one error type of the crate.
//!
//! Every error says what went wrong and where: a line and column for text input, a track or
//! signal name for data, a setting's name for options. The wasm shell turns it into a JS
//! `Error` whose message is this type's `Display`.

use std::fmt;

/// Everything that can go wrong between a file's text and a gait model.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// The text could not be read as a table: tokenising, a non-numeric cell, a ragged row.
    Parse {
        /// 1-based line in the file (after a BOM, counting every line).
        line: u64,
        /// 1-based column (field index), when one field is to blame.
        column: Option<u64>,
        /// What is wrong there.
        message: String,
    },
    /// The file is a table, but of no layout Gaitwave reads, or it carries no usable track.
    Layout {
        /// What was expected and what was found.
        message: String,
    },
    /// One track (a tracked point) or one signal is unusable.
    Track {
        /// The track's or signal's name as the file spells it.
        track: String,
        /// What is wrong with it.
        message: String,
    },
    /// A setting is out of range or of the wrong type.
    Setting {
        /// The setting's name as the API spells it (`fps`, `strideFrames`, ...).
        name: String,
        /// What is wrong with the value, and what is allowed.
        message: String,
    },
    /// The data as a whole cannot be analysed (too short for a stride, no periodicity, ...).
    Analysis {
        /// Why, in words a student can act on.
        message: String,
    },
}

impl Error {
    /// A parse error at a line, with an optional column.
    pub fn parse(line: u64, column: Option<u64>, message: impl Into<String>) -> Self {
        Error::Parse {
            line,
            column,
            message: message.into(),
        }
    }

    /// A layout error.
    pub fn layout(message: impl Into<String>) -> Self {
        Error::Layout {
            message: message.into(),
        }
    }

    /// An error about one named track or signal.
    pub fn track(track: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Track {
            track: track.into(),
            message: message.into(),
        }
    }

    /// An error about one setting.
    pub fn setting(name: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Setting {
            name: name.into(),
            message: message.into(),
        }
    }

    /// An error about the data as a whole.
    pub fn analysis(message: impl Into<String>) -> Self {
        Error::Analysis {
            message: message.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Parse {
                line,
                column: Some(column),
                message,
            } => write!(f, "line {line}, column {column}: {message}"),
            Error::Parse {
                line,
                column: None,
                message,
            } => write!(f, "line {line}: {message}"),
            Error::Layout { message } => write!(f, "unrecognised file layout: {message}"),
            Error::Track { track, message } => write!(f, "track \"{track}\": {message}"),
            Error::Setting { name, message } => write!(f, "setting {name}: {message}"),
            Error::Analysis { message } => write!(f, "{message}"),
        }
    }
}

impl std::error::Error for Error {}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, Error>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_the_position() {
        assert_eq!(
            Error::parse(4, Some(7), "not a number: \"abc\"").to_string(),
            "line 4, column 7: not a number: \"abc\""
        );
        assert_eq!(
            Error::parse(2, None, "row has 3 fields").to_string(),
            "line 2: row has 3 fields"
        );
        assert_eq!(
            Error::track("LeftKnee", "every likelihood below 0.6").to_string(),
            "track \"LeftKnee\": every likelihood below 0.6"
        );
        assert_eq!(
            Error::setting("fps", "must be > 0").to_string(),
            "setting fps: must be > 0"
        );
    }
}
