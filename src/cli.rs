//! Command-line pieces shared by the subcommands: the model arguments of `serve`, `replay` and
//! `eval`, and clap's `ValueEnum` for the core's named enums (so flags accept exactly the names
//! the wire uses, and the core stays free of clap).

use std::path::PathBuf;

use clap::builder::{PossibleValuesParser, TypedValueParser};

use crate::convention::{AccelerationInput, Convention};
use crate::device_profile::{ControllerPose, DeviceProfile};
use crate::features::Scenario;
use crate::model::{
    open_model_and_body, ModelAndBody, OpenError, Precision, PrecisionChoice, Runtime,
};
use crate::names::Named;
use crate::protocol::Encoding;
use crate::rig::Rig;
use crate::session::OutputPart;

crate::value_enum_from_names!(
    Scenario,
    Convention,
    AccelerationInput,
    Runtime,
    Encoding,
    OutputPart,
    DeviceProfile,
    ControllerPose,
    Rig
);

/// A flag value: one of `T`'s names, or a word standing for the default ("auto", "all"),
/// which is None.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NamedOr<T>(pub Option<T>);

impl<T> Default for NamedOr<T> {
    fn default() -> Self {
        NamedOr(None)
    }
}

/// Parses `word` or any of `T`'s names (`--help` lists them all, `word` first).
pub fn named_or<T: Named + Send + Sync>(
    word: &'static str,
) -> impl TypedValueParser<Value = NamedOr<T>> {
    PossibleValuesParser::new(std::iter::once(word).chain(T::ALL.iter().map(|v| v.name())))
        .map(|name| NamedOr(T::from_name(&name)))
}

/// `--runtime`: a runtime, or `auto` (None) to let the model directory decide.
pub type RuntimeChoice = NamedOr<Runtime>;

/// `--precision`: a precision, or `auto` (None): the fastest this CPU runs.
pub type PrecisionFlag = NamedOr<Precision>;

/// The network and the body its joints are computed on, as `serve`, `replay` and `eval` take
/// them.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ModelArgs {
    /// Model directory (manifest.json + model.onnx, weights.npz for the native runtime,
    /// optionally body.npz), for example one made by tools/model/import_official.py.
    /// Default: the open model embedded in this binary (models/default: open body + weights
    /// trained by the project).
    #[arg(long = "model", visible_alias = "model-dir", env = "HMDPOSER_MODEL")]
    pub model_dir: Option<PathBuf>,

    /// Engine that steps the network: native (hand-written kernels over the directory's
    /// weights.npz), native-bf16 (the same on Intel AMX tiles in bf16: faster, less exact;
    /// needs AMX-BF16), native-int8 (int8 products with AVX-512 VNNI, AVX-512BW or AVX2,
    /// whichever the CPU has: 1.5-4x faster on CPUs without AMX, less exact), tract (model.onnx through tract-onnx; binaries built with the
    /// `tract` feature), or auto: native when the directory has weights.npz, tract otherwise.
    #[arg(long, env = "HMDPOSER_RUNTIME", default_value = "auto",
          value_parser = named_or::<Runtime>("auto"))]
    pub runtime: RuntimeChoice,

    /// Arithmetic of the network's products when --runtime is auto: fp32 (the reference's
    /// numbers), bf16 (native-bf16, needs AMX-BF16), int8 (native-int8, needs AVX2), or auto:
    /// the fastest this CPU has (bf16 with AMX, else int8 with AVX2, else fp32). Lower
    /// precisions trade accuracy for speed (docs/performance.md). Default: the runtime's own,
    /// fp32 for auto; with a named --runtime it must agree.
    #[arg(long, env = "HMDPOSER_PRECISION", value_parser = named_or::<Precision>("auto"))]
    pub precision: Option<PrecisionFlag>,

    /// Body model file for forward kinematics (SMPL-H model.npz or an open body .npz).
    /// Default: the body model the model directory ships (the embedded model's open body).
    #[arg(long, env = "HMDPOSER_BODY_MODEL")]
    pub body_model: Option<PathBuf>,
}

impl ModelArgs {
    /// Loads the model and its body (parsing and packing take a while: call it off any async
    /// runtime).
    pub fn open(&self) -> Result<ModelAndBody, OpenError> {
        let precision = self.precision.as_ref().map(|flag| match flag.0 {
            Some(precision) => PrecisionChoice::Exactly(precision),
            None => PrecisionChoice::Fastest,
        });
        open_model_and_body(
            self.model_dir.as_deref(),
            (self.runtime.0, precision),
            self.body_model.as_deref(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::ValueEnum;

    #[derive(clap::Parser)]
    struct Flags {
        #[command(flatten)]
        model: ModelArgs,
    }

    #[test]
    fn runtime_is_auto_or_a_runtime_name() {
        use clap::{CommandFactory, Parser};
        let parse = |args: &[&str]| {
            Flags::try_parse_from(std::iter::once("x").chain(args.iter().copied()))
                .map(|f| f.model.runtime)
        };
        assert_eq!(parse(&[]).unwrap(), NamedOr(None));
        assert_eq!(parse(&["--runtime", "auto"]).unwrap(), NamedOr(None));
        for &r in Runtime::ALL {
            assert_eq!(parse(&["--runtime", r.name()]).unwrap(), NamedOr(Some(r)));
        }
        assert!(parse(&["--runtime", "onnx"]).is_err());
        let help = Flags::command().render_long_help().to_string();
        assert!(help.contains("native-bf16"), "{help}");
    }

    #[test]
    fn precision_is_unset_auto_or_a_precision_name() {
        use clap::Parser;
        let parse = |args: &[&str]| {
            Flags::try_parse_from(std::iter::once("x").chain(args.iter().copied()))
                .map(|f| f.model.precision)
        };
        assert_eq!(parse(&[]).unwrap(), None);
        assert_eq!(
            parse(&["--precision", "auto"]).unwrap(),
            Some(NamedOr(None))
        );
        for &p in Precision::ALL {
            let given = parse(&["--precision", p.name()]).unwrap();
            assert_eq!(given, Some(NamedOr(Some(p))));
        }
        assert!(parse(&["--precision", "fp16"]).is_err());
    }

    #[test]
    fn flags_accept_exactly_the_wire_names() {
        for &c in Convention::ALL {
            assert_eq!(Convention::from_str(c.name(), false), Ok(c));
        }
        assert!(Convention::from_str("OpenXr", false).is_err());
        assert_eq!(Scenario::from_str("hmd-2imu", false), Ok(Scenario::Hmd2Imu));
    }
}
