use std::path::PathBuf;

/// Why a model or shaft file was rejected: the file, the JSON path inside it, and the problem.
#[derive(Debug, thiserror::Error)]
pub enum SpecError {
    /// The file could not be read.
    #[error("{file}: cannot read: {source}")]
    Io {
        /// The file.
        file: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The text is not JSON, or not of the expected shape.
    #[error("{file}: {path}: {message} (line {line}, column {column})")]
    Syntax {
        /// The file.
        file: PathBuf,
        /// JSON path of the offending value, `$` for the document.
        path: String,
        /// What serde reported.
        message: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
    },
    /// The JSON is well formed but the model it describes is invalid or unphysical.
    #[error("{file}: {path}: {message}")]
    Invalid {
        /// The file.
        file: PathBuf,
        /// JSON path of the offending value.
        path: String,
        /// What is wrong and what would fix it.
        message: String,
    },
    /// A measured profile (CSV) is malformed, or the fit through it is refused.
    #[error("{file}: line {line}, column {column}: {message}")]
    Profile {
        /// The file.
        file: PathBuf,
        /// 1-based line of the offending row (the header's for a missing column).
        line: usize,
        /// The column, as its header names it.
        column: String,
        /// What is wrong and what would fix it.
        message: String,
    },
}

impl SpecError {
    /// The JSON path the error points at (`$` when it concerns the whole file); for a
    /// profile, the column.
    pub fn path(&self) -> &str {
        match self {
            SpecError::Io { .. } => "$",
            SpecError::Syntax { path, .. } | SpecError::Invalid { path, .. } => path,
            SpecError::Profile { column, .. } => column,
        }
    }
}
