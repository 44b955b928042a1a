//! `hmdposer-loadtest`: runs a load (`run`), a ramp to the knee (`ramp`) or the model
//! benchmark (`model`) and prints the summary; `--json` / `--svg` save the details. `run` exits
//! with status 1 when a session was refused, missed ticks or saw errors.

use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

use anyhow::Context;
use clap::Parser;
use hmdposer_loadtest::cli::{Cli, Command, ModelArgs, RampArgs, RunArgs, Target};
use hmdposer_loadtest::model_bench::{bench_models, print_table};
use hmdposer_loadtest::ramp::run_ramp;
use hmdposer_loadtest::run::{print_run, run_load, RunReport};
use hmdposer_loadtest::svg::ramp_svg;

fn write_json(path: &Path, value: &impl serde::Serialize) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(value).context("serialising the report")?;
    std::fs::write(path, text + "\n").with_context(|| format!("writing {}", path.display()))?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

async fn finish(target: Target) -> anyhow::Result<()> {
    if let Some(server) = target.server {
        server
            .stop()
            .await
            .context("stopping the in-process server")?;
    }
    Ok(())
}

/// Whether every session streamed, got every tick and saw no error (the exit status says it).
fn clean(report: &RunReport) -> bool {
    let a = &report.aggregate;
    a.sessions_refused == 0 && a.missing_ticks == 0 && a.errors == 0
}

async fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
    args.check()?;
    let target = args.target.open().await?;
    let spec = args.load_spec(&target)?;
    let report = run_load(&spec).await;
    print_run(&report, &mut std::io::stdout().lock())?;
    if let Some(path) = &args.json {
        write_json(path, &report)?;
    }
    finish(target).await?;
    Ok(if clean(&report) {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

async fn ramp(args: RampArgs) -> anyhow::Result<ExitCode> {
    args.check()?;
    let target = args.target.open().await?;
    let spec = args.ramp_spec(&target)?;
    let report = run_ramp(&spec, |step| {
        let mut out = std::io::stdout().lock();
        let verdict = if step.met() {
            "met".to_owned()
        } else {
            format!("FAILED: {}", step.failures.join("; "))
        };
        let _ = print_run(&step.report, &mut out);
        let _ = writeln!(out, "step {} sessions: {verdict}\n", step.sessions);
    })
    .await;
    match report.knee {
        Some(knee) => println!(
            "knee: {knee} sessions met every criterion; stopped: {}",
            report.stopped
        ),
        None => println!(
            "knee: none (the first step failed); stopped: {}",
            report.stopped
        ),
    }
    if let Some(path) = &args.svg {
        let points: Vec<_> = report.steps.iter().map(|s| s.plot_point()).collect();
        let title = format!(
            "hmdposer ramp: {} at {} Hz, {} s per step",
            spec.load.transport(),
            spec.load.rate_hz,
            spec.load.duration.as_secs_f64()
        );
        let svg = ramp_svg(&points, report.min_rate_hz, report.budget_ms, &title);
        std::fs::write(path, svg).with_context(|| format!("writing {}", path.display()))?;
        eprintln!("wrote {}", path.display());
    }
    if let Some(path) = &args.json {
        write_json(path, &report)?;
    }
    finish(target).await?;
    // Finding the knee is the ramp's result, whichever step it is.
    Ok(ExitCode::SUCCESS)
}

/// Runs an async command on a fresh multi-threaded runtime.
fn block_on(
    command: impl std::future::Future<Output = anyhow::Result<ExitCode>>,
) -> anyhow::Result<ExitCode> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("starting the async runtime")?
        .block_on(command)
}

fn model(args: ModelArgs) -> anyhow::Result<ExitCode> {
    let spec = args.bench_spec()?;
    let report = bench_models(&spec)?;
    print_table(&report, &mut std::io::stdout().lock())?;
    if let Some(path) = &args.json {
        write_json(path, &report)?;
    }
    Ok(ExitCode::SUCCESS)
}

fn main() -> anyhow::Result<ExitCode> {
    match Cli::parse().command {
        Command::Run(args) => block_on(run(args)),
        Command::Ramp(args) => block_on(ramp(args)),
        Command::Model(args) => model(args),
    }
}
