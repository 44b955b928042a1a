//! The `hmdposer` command line: replay, kinematics, serve and client.

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "hmdposer", version, about = "Streaming full-body pose from a headset, two controllers and optional IMUs")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the streaming pose service (gRPC + WebSocket + metrics).
    Serve(hmdposer::service::ServeArgs),
    /// Stream a recording or a demo motion to a server and print the poses.
    Client(hmdposer::client::ClientArgs),
}

fn main() -> anyhow::Result<()> {
    match Cli::parse().command {
        Command::Serve(args) => runtime()?.block_on(hmdposer::service::serve(args))?,
        Command::Client(args) => {
            runtime()?.block_on(hmdposer::client::run(args))?;
        }
    }
    Ok(())
}

fn runtime() -> std::io::Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread().enable_all().build()
}
