//! Files the operator may replace while the server runs (TLS certificates, the API key file,
//! JWT keys): reread on SIGHUP and when a file's mtime changes. A bad new file is logged and the
//! previous contents stay in force, so a half-written rotation never locks clients out.

use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::{Duration, SystemTime};

/// How often the files are checked for a change.
pub const CHECK_INTERVAL: Duration = Duration::from_secs(30);

/// Something loaded from files that can be loaded again.
pub trait Reload: Send + Sync {
    /// For logs: what this is ("TLS grpc", "credentials").
    fn name(&self) -> String;
    /// The files it is read from.
    fn paths(&self) -> Vec<&Path>;
    /// Reads the files again and swaps the result in; Err leaves the old contents in force.
    fn load_again(&self) -> Result<(), String>;
}

/// A `Reload` with the mtimes it was last read at.
pub struct Watched {
    item: Arc<dyn Reload>,
    stamp: Mutex<Stamp>,
}

/// The files' modification times (None: unreadable).
type Stamp = Vec<Option<SystemTime>>;

fn stamp(item: &dyn Reload) -> Stamp {
    item.paths()
        .iter()
        .map(|path| std::fs::metadata(path).and_then(|m| m.modified()).ok())
        .collect()
}

impl Watched {
    /// `item` as just loaded.
    pub fn new(item: Arc<dyn Reload>) -> Watched {
        let stamp = Mutex::new(stamp(item.as_ref()));
        Watched { item, stamp }
    }

    /// Reloads when a file changed, or always with `force`; Ok(true) if it reloaded.
    pub fn check(&self, force: bool) -> Result<bool, String> {
        let now = stamp(self.item.as_ref());
        let mut last = self.stamp.lock().unwrap_or_else(|e| e.into_inner());
        if !force && *last == now {
            return Ok(false);
        }
        // A failed load is retried at the next change or signal, not every interval.
        *last = now;
        self.item.load_again().map(|()| true)
    }
}

/// Watches `items` until the process ends.
pub async fn watch(items: Vec<Watched>) {
    #[cfg(unix)]
    let mut hangup = match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::hangup()) {
        Ok(signal) => Some(signal),
        Err(error) => {
            tracing::warn!(%error, "no SIGHUP handler: files reload on change only");
            None
        }
    };
    let mut tick = tokio::time::interval(CHECK_INTERVAL);
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    loop {
        #[cfg(unix)]
        let force = tokio::select! {
            _ = tick.tick() => false,
            Some(()) = async { match hangup.as_mut() {
                Some(signal) => signal.recv().await,
                None => std::future::pending().await,
            } } => true,
        };
        #[cfg(not(unix))]
        let force = {
            tick.tick().await;
            false
        };
        for watched in &items {
            let name = watched.item.name();
            match watched.check(force) {
                Ok(true) => tracing::info!(%name, "reloaded"),
                Ok(false) => {}
                Err(error) => {
                    tracing::error!(%name, %error, "reload failed; the previous contents stay")
                }
            }
        }
    }
}
