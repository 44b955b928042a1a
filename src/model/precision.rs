//! The arithmetic of the network's products, and the runtime a choice of it picks on this CPU:
//! `--precision int8` asks for native-int8 without naming it, `auto` for the fastest lower
//! precision the CPU has. Lower precisions are opt-in; docs/performance.md has their accuracy.

use super::manifest::ModelDir;
use super::native::Kernel;
use super::runtime::Runtime;
use super::ModelError;

crate::named_enum! {
    /// The arithmetic of the LSTM gate and transformer products.
    pub enum Precision: "precision" {
        /// fp32 throughout: the reference's numbers (1e-6 against PyTorch).
        Fp32 = "fp32",
        /// bf16 factors, fp32 sums, on Intel AMX (native-bf16).
        Bf16 = "bf16",
        /// int8 weights and activations, exact integer sums, on AVX2 or AVX-512 (native-int8).
        Int8 = "int8",
    }
}

/// `--precision`: one precision, or the fastest this CPU runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PrecisionChoice {
    Exactly(Precision),
    /// bf16 where the CPU has AMX-BF16, else int8 where it has AVX2, else fp32.
    Fastest,
}

impl Runtime {
    /// The arithmetic this runtime computes in.
    pub fn precision(self) -> Precision {
        match self {
            Runtime::Native | Runtime::Tract => Precision::Fp32,
            Runtime::NativeBf16 => Precision::Bf16,
            Runtime::NativeInt8 => Precision::Int8,
        }
    }

    /// The runtime for `dir` from a runtime (None: the directory's preferred one) and a
    /// precision (None: the runtime's own). Both given must agree; a lower precision needs the
    /// directory's `weights.npz` (only the native runtimes have one).
    pub fn resolve(
        dir: &ModelDir,
        runtime: Option<Runtime>,
        precision: Option<PrecisionChoice>,
    ) -> Result<Runtime, ModelError> {
        let wanted = match (runtime, precision) {
            (Some(runtime), None) => return Ok(runtime),
            (Some(runtime), Some(PrecisionChoice::Exactly(p))) if runtime.precision() == p => {
                return Ok(runtime)
            }
            (Some(runtime), Some(choice)) => {
                return Err(ModelError::PrecisionChoice(format!(
                    "the {} runtime computes in {}, not {}: give a runtime or a precision, \
                     or both that agree",
                    runtime.name(),
                    runtime.precision().name(),
                    choice_name(choice)
                )))
            }
            (None, None) | (None, Some(PrecisionChoice::Exactly(Precision::Fp32))) => {
                return Ok(Runtime::preferred(dir))
            }
            (None, Some(choice)) => choice,
        };
        if !dir.has_weights() {
            return match wanted {
                // The fastest a directory without weights.npz has is tract, in fp32.
                PrecisionChoice::Fastest => Ok(Runtime::preferred(dir)),
                PrecisionChoice::Exactly(p) => Err(ModelError::PrecisionChoice(format!(
                    "{} needs the native runtime's weights.npz, which {} lacks \
                     (tools/model/add_weights.py)",
                    p.name(),
                    dir.label()
                ))),
            };
        }
        Ok(match wanted {
            PrecisionChoice::Exactly(p) => Runtime::native_in(p),
            PrecisionChoice::Fastest => Runtime::fastest_native(),
        })
    }

    fn native_in(precision: Precision) -> Runtime {
        match precision {
            Precision::Fp32 => Runtime::Native,
            Precision::Bf16 => Runtime::NativeBf16,
            Precision::Int8 => Runtime::NativeInt8,
        }
    }

    /// bf16 on AMX (about 2x fp32 there), else int8 on AVX2 or AVX-512 (1.5-4x), else fp32.
    fn fastest_native() -> Runtime {
        if Kernel::AmxBf16.runnable().is_ok() {
            Runtime::NativeBf16
        } else if Kernel::int8().runnable().is_ok() {
            Runtime::NativeInt8
        } else {
            Runtime::Native
        }
    }
}

fn choice_name(choice: PrecisionChoice) -> &'static str {
    match choice {
        PrecisionChoice::Exactly(p) => p.name(),
        PrecisionChoice::Fastest => "auto",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::default_model_dir;

    /// The tiny fixture as an older directory without weights.npz (tract only), in a fresh
    /// temporary directory.
    fn without_weights() -> ModelDir {
        let fixture =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/model-tiny");
        let dir = std::env::temp_dir().join(format!("hmdposer-no-weights-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::copy(fixture.join("model.onnx"), dir.join("model.onnx")).unwrap();
        let manifest = std::fs::read_to_string(fixture.join("manifest.json")).unwrap();
        let mut manifest: serde_json::Value = serde_json::from_str(&manifest).unwrap();
        manifest.as_object_mut().unwrap().remove("weights");
        std::fs::write(dir.join("manifest.json"), manifest.to_string()).unwrap();
        let opened = ModelDir::open(&dir).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        opened
    }

    #[test]
    fn a_runtime_alone_or_with_its_own_precision_stands() {
        let dir = default_model_dir().unwrap();
        for runtime in Runtime::ALL.iter().copied() {
            assert_eq!(
                Runtime::resolve(&dir, Some(runtime), None).unwrap(),
                runtime
            );
            let own = Some(PrecisionChoice::Exactly(runtime.precision()));
            assert_eq!(Runtime::resolve(&dir, Some(runtime), own).unwrap(), runtime);
        }
    }

    #[test]
    fn a_runtime_and_another_precision_disagree() {
        let dir = default_model_dir().unwrap();
        let int8 = Some(PrecisionChoice::Exactly(Precision::Int8));
        let error = Runtime::resolve(&dir, Some(Runtime::Native), int8).unwrap_err();
        let message = error.to_string();
        assert!(
            message.contains("native runtime computes in fp32, not int8"),
            "{message}"
        );
        let auto = Some(PrecisionChoice::Fastest);
        assert!(Runtime::resolve(&dir, Some(Runtime::NativeInt8), auto).is_err());
    }

    #[test]
    fn a_precision_alone_picks_the_native_runtime_in_it() {
        let dir = default_model_dir().unwrap();
        for precision in Precision::ALL.iter().copied() {
            let choice = Some(PrecisionChoice::Exactly(precision));
            let runtime = Runtime::resolve(&dir, None, choice).unwrap();
            assert_eq!(runtime.precision(), precision);
            assert_ne!(runtime, Runtime::Tract);
        }
        assert_eq!(Runtime::resolve(&dir, None, None).unwrap(), Runtime::Native);
    }

    #[test]
    fn auto_is_the_fastest_this_cpu_runs() {
        let dir = default_model_dir().unwrap();
        let runtime = Runtime::resolve(&dir, None, Some(PrecisionChoice::Fastest)).unwrap();
        let expected = if Kernel::AmxBf16.runnable().is_ok() {
            Runtime::NativeBf16
        } else if Kernel::int8().runnable().is_ok() {
            Runtime::NativeInt8
        } else {
            Runtime::Native
        };
        assert_eq!(runtime, expected);
    }

    #[test]
    fn without_weights_only_fp32_on_tract() {
        let dir = without_weights();
        assert_eq!(Runtime::resolve(&dir, None, None).unwrap(), Runtime::Tract);
        let auto = Some(PrecisionChoice::Fastest);
        assert_eq!(Runtime::resolve(&dir, None, auto).unwrap(), Runtime::Tract);
        let int8 = Some(PrecisionChoice::Exactly(Precision::Int8));
        let message = Runtime::resolve(&dir, None, int8).unwrap_err().to_string();
        assert!(
            message.contains("int8 needs the native runtime's weights.npz"),
            "{message}"
        );
    }
}
