use std::fmt;
use std::path::{Path, PathBuf};

/// A baking, relighting, compression or file failure. The message names the file (when there is
/// one) and what was wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferError {
    pub file: Option<PathBuf>,
    pub message: String,
}

impl TransferError {
    pub fn new(message: impl Into<String>) -> Self {
        TransferError { file: None, message: message.into() }
    }
    pub fn in_file(file: &Path, message: impl Into<String>) -> Self {
        TransferError { file: Some(file.to_path_buf()), message: message.into() }
    }
    /// The error a bake returns when its [`crate::progress::Progress`] reports a cancellation.
    pub fn interrupted() -> Self {
        TransferError::new("interrupted")
    }
    /// Whether this is [`TransferError::interrupted`].
    pub fn is_interrupted(&self) -> bool {
        self.file.is_none() && self.message == "interrupted"
    }
    /// Attach a file name to an error that has none yet.
    pub fn with_file(mut self, file: &Path) -> Self {
        if self.file.is_none() {
            self.file = Some(file.to_path_buf());
        }
        self
    }
}

impl fmt::Display for TransferError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.file {
            Some(p) => write!(f, "{}: {}", p.display(), self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for TransferError {}

impl From<shlight_sh::ShError> for TransferError {
    fn from(e: shlight_sh::ShError) -> Self {
        TransferError::new(e.to_string())
    }
}

impl From<shlight_geometry::GeometryError> for TransferError {
    fn from(e: shlight_geometry::GeometryError) -> Self {
        TransferError { file: e.file.clone(), message: match e.line {
            Some(l) => format!("line {l}: {}", e.message),
            None => e.message,
        } }
    }
}
