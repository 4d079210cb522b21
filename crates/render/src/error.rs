//! The error type of the mesh renderer, the path tracer, the comparison and the demo. Messages are
//! complete sentences naming the input and the problem, fit to print as they are.
use std::fmt;

/// A rendering failure: a bad option, a mismatch between inputs, or an error from a lower crate
/// (maps, geometry, transfer, glossy, SH), carried as its message.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderError(pub String);

impl RenderError {
    pub fn new(msg: impl Into<String>) -> Self {
        RenderError(msg.into())
    }
    /// The error of a call stopped by its caller (e.g. Ctrl-C in Python), see
    /// [`crate::pathtrace::path_trace_cancellable`].
    pub fn interrupted() -> Self {
        RenderError("interrupted".into())
    }
    /// Whether this is [`RenderError::interrupted`].
    pub fn is_interrupted(&self) -> bool {
        self.0 == "interrupted"
    }
    /// The same error with `what: ` in front (e.g. a file name or an option).
    pub fn context(self, what: impl fmt::Display) -> Self {
        RenderError(format!("{what}: {}", self.0))
    }
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for RenderError {}

macro_rules! from_error {
    ($($t:ty),*) => {$(
        impl From<$t> for RenderError {
            fn from(e: $t) -> Self {
                RenderError(e.to_string())
            }
        }
    )*};
}

from_error!(shlight_maps::MapError, shlight_geometry::GeometryError, shlight_transfer::TransferError, shlight_sh::ShError, shlight_glossy::GlossyError);

/// `Result` with [`RenderError`].
pub type Result<T> = std::result::Result<T, RenderError>;
