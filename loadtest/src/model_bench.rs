//! `hmdposer-loadtest model`: the same network stepped through the project's runtimes (native
//! over weights.npz in fp32 and, where the CPU has AMX, in bf16; tract over the ONNX; state fed
//! back; native-int8 on each int8 kernel the CPU has) and through onnxruntime
//! (tools/model/bench_ort.py) on the same ONNX, side by side in one run.

use std::io::{Read, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use hmdposer::model::native::Kernel;
use hmdposer::model::{LstmState, Model, ModelDir, Runtime, StepRequest, FEATURE_LEN};
use serde::{Deserialize, Serialize};

use crate::error::LoadtestError;

/// Untimed calls before measuring (the first one optimises the plan for the batch size).
const WARM_UP_CALLS: usize = 3;
/// At least this many timed calls, however long they take.
const MIN_CALLS: usize = 3;

#[derive(Debug, Clone)]
pub struct ModelBenchSpec {
    pub model_dir: PathBuf,
    pub batches: Vec<usize>,
    pub frames_per_call: usize,
    /// onnxruntime intra-op threads; tract runs one thread per worker, as the server does.
    pub threads: usize,
    /// Timed seconds per batch size and runtime.
    pub seconds: f64,
    pub python: String,
    pub ort_script: PathBuf,
}

/// One batch size on one runtime.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BenchRow {
    pub batch: usize,
    pub frames_per_call: usize,
    pub calls: usize,
    pub ms_per_call: f64,
    pub frames_per_s: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct ModelBenchReport {
    pub model_dir: PathBuf,
    /// The CPU's model name and the SIMD features the kernels care about (Linux
    /// /proc/cpuinfo), and the kernel native fp32 ran with.
    pub cpu: String,
    pub native_kernel: String,
    pub frames_per_call: usize,
    pub ort_threads: usize,
    pub seconds_per_batch: f64,
    /// Empty when the directory has no weights.npz.
    pub native: Vec<BenchRow>,
    /// The native step on AMX bf16 tiles; empty when skipped.
    pub native_bf16: Vec<BenchRow>,
    /// Why native-bf16 was not measured (no weights.npz, no AMX-BF16).
    pub native_bf16_skipped: Option<String>,
    /// `native-int8` on its fastest kernel for this CPU (`native_int8_kernel`); empty where the
    /// CPU has no AVX2 or no weights.npz.
    pub native_int8: Vec<BenchRow>,
    pub native_int8_skipped: Option<String>,
    pub native_int8_kernel: Option<String>,
    /// The CPU's slower int8 kernels (AVX2 beside AVX-512 VNNI, say), for their ratio.
    pub int8_kernels: Vec<KernelRows>,
    pub tract: Vec<BenchRow>,
    pub ort: Vec<BenchRow>,
    /// Why onnxruntime was not measured (python3 or onnxruntime missing, script failed).
    pub ort_skipped: Option<String>,
    /// onnxruntime on the `quantize_dynamic` int8 model, and why not.
    pub ort_int8: Vec<BenchRow>,
    pub ort_int8_skipped: Option<String>,
}

/// One kernel's rows (`hmdposer::model::native::Kernel` names).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KernelRows {
    pub kernel: String,
    pub rows: Vec<BenchRow>,
}

/// Deterministic, bounded feature values: dense kernels take the same time whatever they hold,
/// but they must be finite for the runtime's output checks.
fn features(batch: usize, frames: usize) -> Vec<Vec<f32>> {
    (0..batch)
        .map(|b| {
            (0..frames * FEATURE_LEN)
                .map(|i| ((b * 7919 + i) as f32 * 0.013).sin() * 0.5)
                .collect()
        })
        .collect()
}

/// Times `worker.step` on `runtime` for each batch size with every session's state fed back.
pub fn bench_runtime(
    spec: &ModelBenchSpec,
    runtime: Runtime,
) -> Result<Vec<BenchRow>, LoadtestError> {
    bench_model(spec, &Model::load_with(&spec.model_dir, runtime)?)
}

/// The same for a model loaded by the caller (a native kernel named by hand).
fn bench_model(spec: &ModelBenchSpec, model: &Model) -> Result<Vec<BenchRow>, LoadtestError> {
    let mut worker = model.worker();
    let mut rows = Vec::new();
    for &batch in &spec.batches {
        let inputs = features(batch, spec.frames_per_call);
        let mut states = vec![LstmState::zeros(model.state_len()); batch];
        let mut step = |states: &mut [LstmState]| {
            let mut requests: Vec<StepRequest<'_>> = inputs
                .iter()
                .zip(states.iter_mut())
                .map(|(features, state)| StepRequest { features, state })
                .collect();
            worker.step(spec.frames_per_call, &mut requests).map(|_| ())
        };
        for _ in 0..WARM_UP_CALLS {
            step(&mut states)?;
        }
        let budget = Duration::from_secs_f64(spec.seconds);
        let began = Instant::now();
        let mut calls = 0;
        while calls < MIN_CALLS || began.elapsed() < budget {
            step(&mut states)?;
            calls += 1;
        }
        rows.push(row(batch, spec.frames_per_call, calls, began.elapsed()));
    }
    Ok(rows)
}

fn row(batch: usize, frames_per_call: usize, calls: usize, elapsed: Duration) -> BenchRow {
    let ms_per_call = elapsed.as_secs_f64() * 1e3 / calls as f64;
    BenchRow {
        batch,
        frames_per_call,
        calls,
        ms_per_call,
        frames_per_s: (batch * frames_per_call) as f64 / (ms_per_call / 1e3),
    }
}

/// Runs tools/model/bench_ort.py with the same sizes, on the model as it is (fp32) or with
/// `int8`: dynamically quantised the way a user would (`quantize_dynamic`, per-channel int8
/// weights); Err says why onnxruntime was skipped.
pub fn bench_ort(spec: &ModelBenchSpec, int8: bool) -> Result<Vec<BenchRow>, String> {
    let mut command = Command::new(&spec.python);
    if int8 {
        command.arg(&spec.ort_script).arg("--int8");
    } else {
        command.arg(&spec.ort_script);
    }
    command
        .arg(&spec.model_dir)
        .arg("--batch")
        .args(spec.batches.iter().map(|b| b.to_string()))
        .args(["--threads", &spec.threads.to_string()])
        .args(["--frames-per-call", &spec.frames_per_call.to_string()])
        .args(["--seconds", &spec.seconds.to_string()])
        .args(["--json", "-"])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let mut child = command
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", spec.python))?;
    // Drained on their own threads so a full pipe can never stall the child.
    let drain = |pipe: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            if let Some(mut pipe) = pipe {
                let _ = pipe.read_to_end(&mut bytes);
            }
            bytes
        })
    };
    let stdout = drain(
        child
            .stdout
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let stderr = drain(
        child
            .stderr
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    // Loading plus every batch size's budget, generously; a hung interpreter must not hang us.
    let patience = Duration::from_secs_f64(60.0 + 3.0 * spec.seconds * spec.batches.len() as f64);
    let began = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break status,
            Ok(None) if began.elapsed() > patience => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(format!("bench_ort.py took longer than {patience:?}"));
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(100)),
            Err(e) => return Err(format!("waiting for bench_ort.py: {e}")),
        }
    };
    let stdout = stdout.join().unwrap_or_default();
    let stderr = stderr.join().unwrap_or_default();
    if !status.success() {
        let stderr = String::from_utf8_lossy(&stderr);
        let last = stderr.lines().last().unwrap_or("no message").to_owned();
        return Err(format!("bench_ort.py failed ({status}): {last}"));
    }
    serde_json::from_slice(&stdout).map_err(|e| format!("bench_ort.py output: {e}"))
}

/// Both halves; onnxruntime's absence is reported, not an error.
pub fn bench_models(spec: &ModelBenchSpec) -> Result<ModelBenchReport, LoadtestError> {
    let dir = ModelDir::open(&spec.model_dir)?;
    let has_weights = dir.has_weights();
    let native = if has_weights {
        bench_runtime(spec, Runtime::Native)?
    } else {
        Vec::new()
    };
    // The opt-in native runtimes, each skipped (with the reason) where this CPU lacks it.
    let optional = |runtime: Runtime| -> Result<(Vec<BenchRow>, Option<String>), LoadtestError> {
        if !has_weights {
            return Ok((
                Vec::new(),
                Some("the directory has no weights.npz".to_owned()),
            ));
        }
        match bench_runtime(spec, runtime) {
            Ok(rows) => Ok((rows, None)),
            Err(LoadtestError::Model(e @ hmdposer::model::ModelError::Unsupported { .. })) => {
                Ok((Vec::new(), Some(e.to_string())))
            }
            Err(e) => Err(e),
        }
    };
    let (native_bf16, native_bf16_skipped) = optional(Runtime::NativeBf16)?;
    let (native_int8, native_int8_skipped) = optional(Runtime::NativeInt8)?;
    let chosen = Kernel::int8();
    let mut int8_kernels = Vec::new();
    if native_int8_skipped.is_none() {
        for kernel in Kernel::INT8 {
            if kernel == chosen || kernel.runnable().is_err() {
                continue;
            }
            let rows = bench_model(spec, &Model::native_with_kernel(dir.clone(), kernel)?)?;
            int8_kernels.push(KernelRows {
                kernel: kernel.name().to_owned(),
                rows,
            });
        }
    }
    let tract = bench_runtime(spec, Runtime::Tract)?;
    let (ort, ort_skipped) = match bench_ort(spec, false) {
        Ok(rows) => (rows, None),
        Err(reason) => (Vec::new(), Some(reason)),
    };
    let (ort_int8, ort_int8_skipped) = match &ort_skipped {
        Some(reason) => (Vec::new(), Some(reason.clone())),
        None => match bench_ort(spec, true) {
            Ok(rows) => (rows, None),
            Err(reason) => (Vec::new(), Some(reason)),
        },
    };
    Ok(ModelBenchReport {
        model_dir: spec.model_dir.clone(),
        cpu: cpu_features(),
        native_kernel: hmdposer::model::native::Kernel::detect().name().to_owned(),
        frames_per_call: spec.frames_per_call,
        ort_threads: spec.threads,
        seconds_per_batch: spec.seconds,
        native,
        native_bf16,
        native_bf16_skipped,
        native_int8_kernel: native_int8_skipped
            .is_none()
            .then(|| chosen.name().to_owned()),
        native_int8,
        native_int8_skipped,
        int8_kernels,
        tract,
        ort,
        ort_skipped,
        ort_int8,
        ort_int8_skipped,
    })
}

/// "MODEL NAME; avx2 fma ...": the figures of one CPU class are only comparable with its own.
fn cpu_features() -> String {
    let Ok(info) = std::fs::read_to_string("/proc/cpuinfo") else {
        return "unknown (no /proc/cpuinfo)".to_owned();
    };
    let field = |name: &str| {
        info.lines()
            .find(|l| l.starts_with(name))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_owned())
            .unwrap_or_default()
    };
    let flags = field("flags");
    let simd: Vec<&str> = flags
        .split_whitespace()
        .filter(|f| {
            ["avx2", "fma", "avx_vnni", "f16c"].contains(f)
                || f.starts_with("avx512")
                || f.starts_with("amx")
        })
        .collect();
    format!("{}; {}", field("model name"), simd.join(" "))
}

pub fn print_table(report: &ModelBenchReport, out: &mut impl Write) -> std::io::Result<()> {
    writeln!(
        out,
        "CPU: {}; native fp32 kernel: {}",
        report.cpu, report.native_kernel
    )?;
    writeln!(
        out,
        "{}: {} frame(s) per call; the native runtimes and tract 1 thread, onnxruntime {} thread(s)",
        report.model_dir.display(),
        report.frames_per_call,
        report.ort_threads
    )?;
    writeln!(
        out,
        "{:>6} {:>10} {:>9} {:>10} {:>9} {:>10} {:>9} {:>10} {:>9} {:>10} {:>9} {:>10} {:>9} {:>11} {:>9} {:>9} {:>10} {:>12}",
        "batch",
        "native ms",
        "fr/s",
        "bf16 ms",
        "fr/s",
        "int8 ms",
        "fr/s",
        "tract ms",
        "fr/s",
        "ORT ms",
        "fr/s",
        "ORT8 ms",
        "fr/s",
        "native/ORT",
        "bf16/ORT",
        "int8/ORT",
        "tract/ORT",
        "best/bestORT"
    )?;
    let find = |rows: &[BenchRow], batch: usize| rows.iter().find(|r| r.batch == batch).cloned();
    let cells = |r: &Option<BenchRow>| match r {
        Some(r) => (
            format!("{:.3}", r.ms_per_call),
            format!("{:.0}", r.frames_per_s),
        ),
        None => ("-".into(), "-".into()),
    };
    let ratio = |a: &Option<BenchRow>, b: &Option<BenchRow>| match (a, b) {
        (Some(a), Some(b)) => format!("{:.2}", a.frames_per_s / b.frames_per_s),
        _ => "-".into(),
    };
    for t in &report.tract {
        let native = find(&report.native, t.batch);
        let bf16 = find(&report.native_bf16, t.batch);
        let int8 = find(&report.native_int8, t.batch);
        let tract = Some(t.clone());
        let ort = find(&report.ort, t.batch);
        let ort8 = find(&report.ort_int8, t.batch);
        let (n_ms, n_fps) = cells(&native);
        let (b_ms, b_fps) = cells(&bf16);
        let (i_ms, i_fps) = cells(&int8);
        let (t_ms, t_fps) = cells(&tract);
        let (o_ms, o_fps) = cells(&ort);
        let (q_ms, q_fps) = cells(&ort8);
        // The yardstick: the project's fastest runtime against onnxruntime's fastest
        // configuration, at this batch size.
        let fastest = |rows: [&Option<BenchRow>; 4]| {
            rows.into_iter()
                .flatten()
                .max_by(|a, b| a.frames_per_s.total_cmp(&b.frames_per_s))
                .cloned()
        };
        let best = ratio(
            &fastest([&native, &bf16, &int8, &tract]),
            &fastest([&ort, &ort8, &None, &None]),
        );
        writeln!(
            out,
            "{:>6} {n_ms:>10} {n_fps:>9} {b_ms:>10} {b_fps:>9} {i_ms:>10} {i_fps:>9} {t_ms:>10} {t_fps:>9} {o_ms:>10} {o_fps:>9} {q_ms:>10} {q_fps:>9} {:>11} {:>9} {:>9} {:>10} {best:>12}",
            t.batch,
            ratio(&native, &ort),
            ratio(&bf16, &ort),
            ratio(&int8, &ort),
            ratio(&tract, &ort),
        )?;
    }
    if report.native.is_empty() {
        writeln!(out, "native skipped: the directory has no weights.npz")?;
    }
    if let Some(reason) = &report.native_bf16_skipped {
        writeln!(out, "native-bf16 skipped: {reason}")?;
    }
    if let Some(reason) = &report.native_int8_skipped {
        writeln!(out, "native-int8 skipped: {reason}")?;
    }
    if let Some(kernel) = &report.native_int8_kernel {
        writeln!(out, "native-int8 kernel: {kernel}")?;
    }
    for other in &report.int8_kernels {
        let cells: Vec<String> = other
            .rows
            .iter()
            .map(|r| {
                let ratio = find(&report.native_int8, r.batch).map_or("-".into(), |best| {
                    format!("{:.2}", best.frames_per_s / r.frames_per_s)
                });
                format!("B={} {:.0} fr/s (int8 {ratio}x)", r.batch, r.frames_per_s)
            })
            .collect();
        writeln!(out, "native-int8 on {}: {}", other.kernel, cells.join(", "))?;
    }
    if let Some(reason) = &report.ort_skipped {
        writeln!(out, "onnxruntime skipped: {reason}")?;
    } else if let Some(reason) = &report.ort_int8_skipped {
        writeln!(out, "onnxruntime int8 skipped: {reason}")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A report with every runtime skipped, for the tests to fill in.
    fn skipped_report() -> ModelBenchReport {
        ModelBenchReport {
            cpu: "test CPU".into(),
            native_kernel: "avx2".into(),
            model_dir: "m".into(),
            frames_per_call: 1,
            ort_threads: 1,
            seconds_per_batch: 1.0,
            native: vec![],
            native_bf16: vec![],
            native_bf16_skipped: Some("no AMX".into()),
            native_int8: vec![],
            native_int8_skipped: Some("no AVX2".into()),
            native_int8_kernel: None,
            int8_kernels: vec![],
            tract: vec![],
            ort: vec![],
            ort_skipped: Some("no onnxruntime".into()),
            ort_int8: vec![],
            ort_int8_skipped: Some("no onnxruntime".into()),
        }
    }

    #[test]
    fn rows_convert_time_to_throughput() {
        let r = row(8, 2, 10, Duration::from_millis(50));
        assert!((r.ms_per_call - 5.0).abs() < 1e-9);
        assert!((r.frames_per_s - 3200.0).abs() < 1e-6);
    }

    #[test]
    fn table_marks_a_skipped_runtime() {
        let report = ModelBenchReport {
            cpu: "test CPU; avx2 fma".into(),
            native: vec![row(1, 1, 5, Duration::from_millis(10))],
            tract: vec![row(1, 1, 10, Duration::from_millis(10))],
            ..skipped_report()
        };
        let mut out = Vec::new();
        print_table(&report, &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(
            text.contains("onnxruntime skipped: no onnxruntime"),
            "{text}"
        );
        assert!(text.contains("native-bf16 skipped: no AMX"), "{text}");
        assert!(
            text.starts_with("CPU: test CPU; avx2 fma; native fp32 kernel: avx2\n"),
            "{text}"
        );
        let first = text.lines().nth(3).unwrap();
        assert!(first.trim_start().starts_with('1'), "{text}");
        // native 2 ms/call next to tract 1 ms/call, no ORT column values.
        assert!(first.contains("2.000") && first.contains("1.000"), "{text}");
        assert!(first.trim_end().ends_with('-'), "{text}");
    }

    #[test]
    fn slower_int8_kernels_are_listed_with_the_chosen_ones_lead() {
        let ms = |ms: u64| Duration::from_millis(ms);
        let report = ModelBenchReport {
            native_kernel: "avx512".into(),
            native: vec![row(8, 1, 1, ms(40))],
            // 8 frames in 10 ms on VNNI, in 20 ms on AVX2.
            native_int8: vec![row(8, 1, 1, ms(10))],
            native_int8_skipped: None,
            native_int8_kernel: Some("int8-avx512vnni".into()),
            int8_kernels: vec![KernelRows {
                kernel: "int8-avx2".into(),
                rows: vec![row(8, 1, 1, ms(20))],
            }],
            tract: vec![row(8, 1, 1, ms(80))],
            ..skipped_report()
        };
        let mut out = Vec::new();
        print_table(&report, &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(
            text.contains("native-int8 kernel: int8-avx512vnni\n"),
            "{text}"
        );
        assert!(
            text.contains("native-int8 on int8-avx2: B=8 400 fr/s (int8 2.00x)\n"),
            "{text}"
        );
    }

    #[test]
    fn the_best_ratio_compares_the_fastest_of_each_side() {
        let ms = |ms: u64| Duration::from_millis(ms);
        let report = ModelBenchReport {
            // 1 frame in 10 ms: 100 fr/s native, 50 tract; onnxruntime 80 fp32, 125 int8.
            native: vec![row(1, 1, 1, ms(10))],
            tract: vec![row(1, 1, 1, ms(20))],
            ort: vec![row(1, 1, 1, Duration::from_micros(12_500))],
            ort_skipped: None,
            ort_int8: vec![row(1, 1, 1, ms(8))],
            ort_int8_skipped: None,
            ..skipped_report()
        };
        let mut out = Vec::new();
        print_table(&report, &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        let first = text.lines().nth(3).unwrap();
        // native 100 / int8 125 = 0.80; native / ORT fp32 = 1.25.
        assert!(first.trim_end().ends_with("0.80"), "{text}");
        assert!(first.contains(" 1.25 "), "{text}");
    }
}
