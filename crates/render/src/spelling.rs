//! How a front end names its options in messages.
//!
//! The checks and summaries of [`crate::job`] and [`crate::shrm_build`] are shared by the command
//! line (`--light-lmax 4`, `--glossy`, `--mode glossy`) and the Python package (`light_lmax=4`,
//! `glossy=True`, `mode='glossy'`). Their rules live once, in the library; only the words for an
//! option differ, and [`Spelling`] supplies them.

/// The words a front end uses for its options. Option names are given to the methods in their
/// Python form (`light_lmax`); the CLI spells them `--light-lmax`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spelling {
    /// `shlight …`: `--light-lmax`, `--glossy`, `--mode glossy`.
    Cli,
    /// The Python package: `light_lmax`, `glossy=True`, `mode 'glossy'`.
    Python,
}

impl Spelling {
    /// An option: `--light-lmax` (CLI) or `light_lmax` (Python). The Python name of the CLI's
    /// `--rotate` of `shrm build` is `rotation`.
    pub fn option(self, name: &str) -> String {
        match self {
            Spelling::Cli => format!("--{}", name.replace('_', "-")),
            Spelling::Python if name == "rotate" => "rotation".into(),
            Spelling::Python => name.to_string(),
        }
    }

    /// A switch turned on: `--glossy` (CLI) or `glossy=True` (Python).
    pub fn flag(self, name: &str) -> String {
        match self {
            Spelling::Cli => self.option(name),
            Spelling::Python => format!("{name}=True"),
        }
    }

    /// An option's value as it is written: `glossy` (CLI) or `'glossy'` (Python).
    pub fn value(self, v: &str) -> String {
        match self {
            Spelling::Cli => v.to_string(),
            Spelling::Python => format!("'{v}'"),
        }
    }

    /// A mode: `--mode glossy` (CLI) or `mode 'glossy'` (Python).
    pub fn mode(self, m: &str) -> String {
        format!("{} {}", self.option("mode"), self.value(m))
    }
}

#[cfg(test)]
mod tests {
    use super::Spelling;

    #[test]
    fn options_are_spelled_as_each_front_end_takes_them() {
        assert_eq!(Spelling::Cli.option("light_lmax"), "--light-lmax");
        assert_eq!(Spelling::Python.option("light_lmax"), "light_lmax");
        assert_eq!(Spelling::Python.option("rotate"), "rotation");
        assert_eq!(Spelling::Cli.flag("glossy"), "--glossy");
        assert_eq!(Spelling::Python.flag("glossy"), "glossy=True");
        assert_eq!(Spelling::Cli.mode("glossy"), "--mode glossy");
        assert_eq!(Spelling::Python.mode("glossy"), "mode 'glossy'");
    }
}
