//! Which classification loop runs: the portable scalar loop or a vector loop of the CPU, chosen
//! once by feature detection at run time (a binary built for baseline x86-64 still uses AVX2
//! where the CPU has it), or forced by the environment variable [`ENV`].
//!
//! Every kernel makes exactly the same decisions (the same float operations in the same order,
//! no fused multiply-add: see [`classify`](super)), so the value, the certificate and the work
//! counters do not depend on the kernel; only the time does.

use std::fmt;
use std::sync::OnceLock;

/// The environment variable that chooses the kernel: `auto` (the default: the widest the CPU
/// has), `scalar`, or `avx2`.
pub const ENV: &str = "EDISC_SIMD";

/// A classification loop; ordered narrowest first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Kernel {
    /// The portable loop, one point at a time.
    #[default]
    Scalar,
    /// Eight points at a time with AVX2 (and POPCNT, BMI1: every AVX2 CPU has them; x86-64
    /// only, [`Kernel::available`] says whether this CPU has them).
    Avx2,
}

/// An [`ENV`] value that names no kernel, or a kernel this CPU lacks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KernelError(pub String);

impl fmt::Display for KernelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for KernelError {}

impl Kernel {
    /// Every kernel, narrowest first.
    pub const ALL: [Kernel; 2] = [Kernel::Scalar, Kernel::Avx2];

    /// Its name, as [`ENV`] and the JSON's `search.kernel` spell it.
    pub fn name(self) -> &'static str {
        match self {
            Kernel::Scalar => "scalar",
            Kernel::Avx2 => "avx2",
        }
    }

    /// Whether this CPU can run it.
    pub fn available(self) -> bool {
        match self {
            Kernel::Scalar => true,
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => {
                std::arch::is_x86_feature_detected!("avx2")
                    && std::arch::is_x86_feature_detected!("popcnt")
                    && std::arch::is_x86_feature_detected!("bmi1")
            }
            #[cfg(not(target_arch = "x86_64"))]
            Kernel::Avx2 => false,
        }
    }

    /// This kernel if this CPU can run it, else the scalar loop.
    pub fn or_scalar(self) -> Kernel {
        if self.available() {
            self
        } else {
            Kernel::Scalar
        }
    }

    /// Every kernel this CPU can run, narrowest first (the scalar loop always).
    pub fn runnable() -> impl DoubleEndedIterator<Item = Kernel> {
        Kernel::ALL.into_iter().filter(|k| k.available())
    }

    /// The widest kernel this CPU can run.
    pub fn widest() -> Kernel {
        Kernel::runnable().next_back().unwrap_or(Kernel::Scalar)
    }

    /// The kernel of this [`name`](Kernel::name), whether or not this CPU can run it (a record
    /// written on another machine may name one it cannot).
    pub fn from_name(name: &str) -> Option<Kernel> {
        Kernel::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The kernel named by `value` (`auto`, `scalar`, `avx2`; surrounding space and case are
    /// ignored, an empty value is `auto`).
    ///
    /// # Errors
    /// An unknown name, or a kernel this CPU cannot run.
    pub fn parse(value: &str) -> Result<Kernel, KernelError> {
        let v = value.trim().to_ascii_lowercase();
        if v.is_empty() || v == "auto" {
            return Ok(Kernel::widest());
        }
        let Some(k) = Kernel::from_name(&v) else {
            return Err(KernelError(format!(
                "{ENV}={value:?} names no classification kernel: use auto, scalar or avx2"
            )));
        };
        if !k.available() {
            return Err(KernelError(format!(
                "{ENV}={value:?}: this CPU cannot run the {} kernel (auto picks the widest it has)",
                k.name()
            )));
        }
        Ok(k)
    }

    /// The kernel [`ENV`] asks for (unset: `auto`).
    ///
    /// # Errors
    /// As [`Kernel::parse`], or a value that is not Unicode.
    pub fn from_env() -> Result<Kernel, KernelError> {
        match std::env::var(ENV) {
            Ok(v) => Kernel::parse(&v),
            Err(std::env::VarError::NotPresent) => Ok(Kernel::widest()),
            Err(std::env::VarError::NotUnicode(v)) => Err(KernelError(format!(
                "{ENV}={v:?} is not Unicode: use auto, scalar or avx2"
            ))),
        }
    }

    /// The kernel of [`Options::default`](crate::Options): [`Kernel::from_env`], read once per
    /// process. A bad value falls back to the widest kernel here; the front ends refuse it
    /// with [`Kernel::from_env`]'s message before any run.
    pub fn configured() -> Kernel {
        static CONFIGURED: OnceLock<Kernel> = OnceLock::new();
        *CONFIGURED.get_or_init(|| Kernel::from_env().unwrap_or_else(|_| Kernel::widest()))
    }
}

impl fmt::Display for Kernel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_bad_names_are_refused() {
        assert_eq!(Kernel::parse("scalar"), Ok(Kernel::Scalar));
        assert_eq!(Kernel::parse(" Auto "), Ok(Kernel::widest()));
        assert_eq!(Kernel::parse(""), Ok(Kernel::widest()));
        for k in Kernel::ALL {
            assert_eq!(Kernel::parse(k.name()).is_ok(), k.available(), "{k}");
        }
        let e = Kernel::parse("sse9").unwrap_err().to_string();
        assert!(
            e.contains("EDISC_SIMD") && e.contains("auto, scalar or avx2"),
            "{e}"
        );
    }
}
