//! The `hmdposer` command line: serve, client, replay, kinematics and eval, each a thin shell
//! over the library.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand};

use hmdposer::body::{BodyModel, NUM_BETAS, NUM_JOINTS};
use hmdposer::cli::{named_or, ModelArgs, NamedOr};
use hmdposer::convention::Convention;
use hmdposer::eval;
use hmdposer::features::{Scenario, FEATURE_LEN};
use hmdposer::kinematics::POSE6D_LEN;
use hmdposer::model::ModelAndBody;
use hmdposer::npy::{read_npy, write_npy, NdArray};
use hmdposer::pose::Pose;
use hmdposer::replay;
use hmdposer::session::{OutputSelection, ScenarioChoice, SessionConfig};

#[derive(Parser)]
#[command(
    name = "hmdposer",
    version,
    about = "Streaming full-body pose (HMD-Poser) for VR clients"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the streaming pose service (gRPC + WebSocket + metrics).
    Serve(Box<hmdposer::service::ServeArgs>),
    /// Stream a recording or a demo motion to a server and print the poses.
    Client(hmdposer::client::ClientArgs),
    /// Replay features or a recorded session offline through the serving path.
    Replay(ReplayArgs),
    /// Forward kinematics alone: local 6D pose + betas -> 22 joint positions.
    Kinematics(KinematicsArgs),
    /// The paper's accuracy metrics on held-out clips, streamed as the server runs them.
    Eval(EvalArgs),
    /// Print the built-in device profiles' offsets as JSON (tools/motion/device_profiles.json).
    Devices,
    /// Make a new API key: the key (for the tenant) on standard output, its `--api-keys` entry
    /// (which holds only the key's hash) on standard error.
    ApiKey(ApiKeyArgs),
    /// Turn an official HMD-Poser checkpoint (pretrained_model_protocol1.pt) into a model
    /// directory for the native runtimes, without PyTorch: weights.npz + manifest.json.
    ImportOfficial(ImportOfficialArgs),
}

#[derive(clap::Args)]
struct ImportOfficialArgs {
    /// The checkpoint, as torch.save wrote it ({'state_dict': ...} or a bare state_dict). Read
    /// by a restricted reader that executes nothing and accepts only what a state_dict holds.
    checkpoint: PathBuf,
    /// A new (or empty) directory for the model; serve it with `serve --model OUT_DIR` and the
    /// SMPL-H body model its betas are for (`--body-model`).
    out_dir: PathBuf,
    /// Attention heads: the one hyper-parameter the shapes do not show (the official 8).
    #[arg(long, default_value_t = hmdposer::checkpoint::OFFICIAL_NHEAD)]
    nhead: usize,
}

#[derive(clap::Args)]
struct ApiKeyArgs {
    /// The tenant's name, as logs and metrics show it.
    #[arg(long)]
    tenant: String,
    /// Most sessions the tenant may hold at once.
    #[arg(long, default_value_t = 64)]
    max_sessions: usize,
}

#[derive(clap::Args)]
#[command(group = clap::ArgGroup::new("input").required(true).args(["features", "frames", "recording"]))]
struct ReplayArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Feature-level replay: a T x 135 .npy of model inputs.
    #[arg(long)]
    features: Option<PathBuf>,
    /// Raw-frame replay: a recorded session, one JSON frame per line.
    #[arg(long)]
    frames: Option<PathBuf>,
    /// A session recorded by `serve --record-dir` (its directory): replayed with its start,
    /// calibrations and model-call chunks, so the poses are the served ones bit for bit. Needs
    /// the model and body model it was served with (meta.json names their sha256).
    #[arg(long)]
    recording: Option<PathBuf>,
    /// Scenario; features are masked to it. Frames infer it from their IMUs when omitted.
    #[arg(long, value_enum)]
    scenario: Option<Scenario>,
    /// Convention of the recorded frames.
    #[arg(long, value_enum, default_value_t = Convention::OpenXr)]
    convention: Convention,
    /// Output .npz (pose6d, betas, joints, local_quats, global_quats, root_position).
    #[arg(long)]
    out: PathBuf,
}

#[derive(clap::Args)]
struct KinematicsArgs {
    /// Body model: SMPL-H model.npz or an open body .npz.
    #[arg(long)]
    body_model: PathBuf,
    /// Local rotations, T x 132 (22 joints x 6D, root first).
    #[arg(long)]
    pose: PathBuf,
    /// Betas, T x 16 or one row of 16 for all frames.
    #[arg(long)]
    betas: PathBuf,
    /// Output .npy, T x 22 x 3 joint positions (no head anchoring, no translation).
    #[arg(long)]
    out: PathBuf,
}

#[derive(clap::Args)]
struct EvalArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Held-out clips: hmdposer-dataset/1 .npz files (docs/datasets.md); all clips count.
    #[arg(long, required = true, num_args = 1..)]
    data: Vec<PathBuf>,
    /// Which sensor set to feed the network; all: each in turn.
    #[arg(long, default_value = "all", value_parser = named_or::<Scenario>("all"))]
    scenario: NamedOr<Scenario>,
    /// Also write the numbers as JSON (the layout of tests/fixtures/eval/golden.json).
    #[arg(long)]
    json: Option<PathBuf>,
    /// Also stream the clips as a headset's and controllers' poses (device profiles), read
    /// with and without their profile (docs/models.md, device-level table).
    #[arg(long)]
    devices: bool,
    /// Also score output smoothing (One Euro) with these knobs, MIN_CUTOFF_HZ,BETA (repeatable):
    /// jitter and velocity error against accuracy and the lag it adds (docs/avatar-outputs.md).
    #[arg(long)]
    smoothing: Vec<hmdposer::smoothing::Smoothing>,
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Serve(args) => Ok(runtime()?.block_on(hmdposer::service::serve(*args))?),
        Command::Client(args) => {
            runtime()?.block_on(hmdposer::client::run(args))?;
            Ok(())
        }
        Command::Replay(args) => run_replay(args),
        Command::Kinematics(args) => run_kinematics(args),
        Command::Eval(args) => run_eval(args),
        Command::ApiKey(args) => {
            let (key, entry) =
                hmdposer::service::auth::new_key(&args.tenant, args.max_sessions.max(1))?;
            eprintln!("{}", serde_json::to_string(&entry)?);
            println!("{key}");
            Ok(())
        }
        Command::ImportOfficial(args) => run_import_official(args),
        Command::Devices => {
            let table = hmdposer::device_profile::table_json();
            println!("{}", serde_json::to_string_pretty(&table)?);
            Ok(())
        }
    }
}

fn run_import_official(args: ImportOfficialArgs) -> Result<()> {
    let imported =
        hmdposer::checkpoint::import_official(&args.checkpoint, &args.out_dir, args.nhead)
            .map_err(|e| anyhow::anyhow!("{}: {e}", args.checkpoint.display()))?;
    let out = args.out_dir.display();
    let manifest = imported.dir.manifest().clone();
    // Packed and stepped once, so a directory that would not serve fails here.
    let model = hmdposer::model::Model::from_dir(imported.dir)
        .with_context(|| format!("loading the imported {out}"))?;
    let mut state = hmdposer::model::LstmState::zeros(model.state_len());
    let features = vec![0.0f32; FEATURE_LEN];
    let mut batch = [hmdposer::model::StepRequest {
        features: &features,
        state: &mut state,
    }];
    model
        .worker()
        .step(1, &mut batch)
        .context("stepping the imported model once")?;
    let c = &manifest.config;
    println!(
        "wrote {out} ({} tensors, hidden {}, {} transformer layers, feed-forward {}, heads {}; \
         weights sha256 {}); serve it with --model {out} --body-model <your SMPL-H model.npz>",
        imported.tensors,
        c.hidden_size,
        c.num_layers,
        c.dim_feedforward,
        c.nhead,
        manifest.model_sha256(),
    );
    Ok(())
}

/// The async runtime exists only for the network commands; replay and kinematics stay synchronous.
fn runtime() -> std::io::Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
}

fn run_replay(args: ReplayArgs) -> Result<()> {
    let ModelAndBody { model, body, .. } = args.model.open()?;
    let mut worker = model.worker();
    let scenario = args.scenario;
    if let Some(path) = &args.features {
        let features: NdArray<f32> = read_npy(path)?;
        if features.shape.len() != 2 || features.shape[1] != FEATURE_LEN {
            bail!(
                "{}: expected T x {FEATURE_LEN}, found {:?}",
                path.display(),
                features.shape
            );
        }
        let poses = replay::replay_features(&mut worker, &body, &features.data, scenario)?;
        replay::write_poses_npz(&args.out, &poses, None)?;
        eprintln!(
            "replayed {} feature rows -> {}",
            poses.len(),
            args.out.display()
        );
    } else if let Some(path) = &args.frames {
        let frames = replay::read_recording(path)?;
        let mut config = SessionConfig {
            scenario: scenario.map_or(ScenarioChoice::Infer, ScenarioChoice::Fixed),
            output: OutputSelection::everything_in_model_world(),
            ..SessionConfig::default()
        };
        config.input.convention = args.convention;
        let result = replay::replay_frames(&mut worker, &body, config, &frames)?;
        for r in &result.rejected {
            eprintln!("frame {}: rejected: {}", r.frame_index, r.error);
        }
        let times: Vec<f64> = result.poses.iter().map(|p| p.time_s).collect();
        let poses: Vec<_> = result.poses.into_iter().map(|p| p.pose).collect();
        replay::write_poses_npz(&args.out, &poses, Some(&times))?;
        eprintln!(
            "replayed {} frames ({} rejected) -> {} ticks -> {}",
            frames.len(),
            result.rejected.len(),
            poses.len(),
            args.out.display()
        );
    } else if let Some(dir) = &args.recording {
        let recording = hmdposer::protocol::recording::read(dir)?;
        let served = &recording.meta.model;
        if !served.is(model.manifest()) || served.body_sha256 != body.sha256() {
            bail!(
                "{}: recorded on model {} with body {}; this is model {} with body {} \
                 (pass the same --model-dir and --body-model for the same poses)",
                dir.display(),
                served.model_sha256(),
                served.body_sha256,
                model.manifest().model_sha256(),
                body.sha256()
            );
        }
        if !recording.meta.complete {
            eprintln!(
                "warning: the recording is incomplete (gaps {}, truncated {}, closed {:?}): \
                 poses after the missing part will differ from those served",
                recording.meta.gaps, recording.meta.truncated, recording.meta.close_reason
            );
        }
        let result = replay::replay_chunked(
            &mut worker,
            &body,
            recording.session_config(),
            &recording.messages,
            &recording.chunks,
        )?;
        let times: Vec<f64> = result.poses.iter().map(|p| p.time_s).collect();
        let poses: Vec<_> = result.poses.into_iter().map(|p| p.pose).collect();
        replay::write_poses_npz(&args.out, &poses, Some(&times))?;
        eprintln!(
            "replayed session {} ({} messages, {} model calls) -> {} ticks -> {}",
            recording.meta.session_id,
            recording.messages.len(),
            recording.chunks.len(),
            poses.len(),
            args.out.display()
        );
    }
    Ok(())
}

fn run_kinematics(args: KinematicsArgs) -> Result<()> {
    let body = BodyModel::load(&args.body_model)
        .with_context(|| format!("loading body model {}", args.body_model.display()))?;
    let pose: NdArray<f32> = read_npy(&args.pose)?;
    let betas: NdArray<f32> = read_npy(&args.betas)?;
    pose.expect_shape(&args.pose.display().to_string(), &[None, Some(POSE6D_LEN)])?;
    let frames = pose.shape[0];
    let per_frame_betas = match betas.shape.as_slice() {
        [NUM_BETAS] | [1, NUM_BETAS] => false,
        [t, NUM_BETAS] if *t == frames => true,
        other => bail!(
            "{}: expected {frames} x {NUM_BETAS} or {NUM_BETAS}, found {other:?}",
            args.betas.display()
        ),
    };
    let mut joints: Vec<f32> = Vec::with_capacity(frames * NUM_JOINTS * 3);
    for (t, pose6d) in pose.data.chunks_exact(POSE6D_LEN).enumerate() {
        let b0 = if per_frame_betas { t * NUM_BETAS } else { 0 };
        let betas = &betas.data[b0..b0 + NUM_BETAS];
        // Lengths and finiteness are the library's checks, as for a network output.
        let posed = Pose::from_model_output(&body, pose6d, betas, None)
            .with_context(|| format!("frame {t}"))?;
        joints.extend(posed.joints.iter().flatten());
    }
    write_npy(&args.out, &[frames, NUM_JOINTS, 3], &joints)?;
    eprintln!("{frames} frames -> {}", args.out.display());
    Ok(())
}

fn run_eval(args: EvalArgs) -> Result<()> {
    let ModelAndBody { model, body, .. } = args.model.open()?;
    let mut clips = Vec::new();
    for path in &args.data {
        clips.extend(eval::read_clips(path)?);
    }
    let mut worker = model.worker();
    let mut reports = Vec::new();
    let scenarios = args.scenario.0.map_or(Scenario::ALL.to_vec(), |s| vec![s]);
    for scenario in scenarios {
        reports.push(eval::evaluate(&mut worker, &body, &clips, scenario)?);
    }
    let frames: usize = clips.iter().map(|c| c.frames()).sum();
    println!(
        "{} on {} clip(s), {frames} frames (MPJRE deg; PE cm; MPJVE cm/s; jitter 10^2 m/s^3)",
        model.dir().label(),
        clips.len()
    );
    print!("{}", eval::table(&reports));
    if args.devices {
        let mut device_reports = Vec::new();
        for case in eval::DeviceCase::standard() {
            for report in &reports {
                device_reports.push(eval::evaluate_devices(
                    &mut worker,
                    &body,
                    &clips,
                    &case,
                    report.scenario,
                )?);
            }
        }
        println!("\ndevice level (PE cm; world: without head alignment; head-rot deg)");
        print!("{}", eval::device_table(&device_reports));
    }
    let mut smoothing_reports = Vec::new();
    if !args.smoothing.is_empty() {
        for report in &reports {
            smoothing_reports.extend(eval::evaluate_smoothing(
                &mut worker,
                &body,
                &clips,
                report.scenario,
                &args.smoothing,
            )?);
        }
        println!(
            "\nsmoothing (One Euro; PE cm, MPJRE deg, MPJVE cm/s, jitter 10^2 m/s^3, added lag ms)"
        );
        print!("{}", eval::smoothing_table(&smoothing_reports));
    }
    if let Some(path) = &args.json {
        let metrics: serde_json::Map<String, serde_json::Value> = reports
            .iter()
            .map(|r| {
                Ok((
                    r.scenario.name().to_string(),
                    serde_json::to_value(r.metrics)?,
                ))
            })
            .collect::<Result<_>>()?;
        let out = serde_json::json!({
            "model": model.dir().label(),
            "onnx_sha256": model.manifest().onnx_sha256,
            "weights_sha256": model.manifest().weights.as_ref().map(|w| &w.sha256),
            "data": args.data,
            "clips": clips.len(),
            "frames": frames,
            "metrics": metrics,
            "smoothing": smoothing_reports,
        });
        std::fs::write(path, serde_json::to_string_pretty(&out)? + "\n")
            .with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(())
}
