//! The load test's error type: bad arguments name their flag; server, recording and model
//! failures keep their source.

#[derive(Debug, thiserror::Error)]
pub enum LoadtestError {
    #[error("--{flag}: {message}")]
    Arg { flag: &'static str, message: String },
    #[error(
        "--url {0:?} is not a loopback address; pass --allow-remote to load a remote server \
         (only ever one you operate)"
    )]
    Remote(String),
    #[error(transparent)]
    Recording(#[from] hmdposer::replay::ReplayError),
    #[error("starting the in-process server: {0}")]
    Serve(#[from] hmdposer::service::ServeError),
    #[error("the in-process server did not become ready within {seconds} s: {reason}")]
    NotReady { seconds: u64, reason: String },
    #[error(transparent)]
    Model(#[from] hmdposer::model::ModelError),
}

pub(crate) fn arg_error(flag: &'static str, message: impl Into<String>) -> LoadtestError {
    LoadtestError::Arg {
        flag,
        message: message.into(),
    }
}
