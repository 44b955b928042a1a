//! TLS for both ports (rustls, ring): the certificate chain and key from PEM files, optional
//! client certificates (mTLS), reloaded without a restart when the files change or on SIGHUP.

use std::path::{Path, PathBuf};
use std::sync::{Arc, RwLock};
use std::time::{Duration, SystemTime};

use rustls::pki_types::pem::PemObject;
use rustls::pki_types::{CertificateDer, PrivateKeyDer};
use rustls::server::WebPkiClientVerifier;
use rustls::{RootCertStore, ServerConfig};
use tokio_rustls::TlsAcceptor;

use crate::protocol::tls::{self, provider};

/// The files TLS is served from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TlsFiles {
    /// PEM certificate chain, leaf first.
    pub cert: PathBuf,
    /// PEM private key (PKCS#8, PKCS#1 or SEC1).
    pub key: PathBuf,
    /// PEM CA certificates; when set, every client must present a certificate they signed.
    pub client_ca: Option<PathBuf>,
}

#[derive(Debug, thiserror::Error)]
pub enum TlsError {
    #[error("TLS: reading {path}: {message}")]
    Read { path: PathBuf, message: String },
    #[error("TLS: {path} holds no certificate")]
    NoCertificate { path: PathBuf },
    #[error("TLS: {0}")]
    Rustls(#[from] rustls::Error),
    #[error("TLS: client CA: {0}")]
    ClientCa(String),
}

/// Which application protocol a port speaks over TLS (ALPN): gRPC needs HTTP/2, and the HTTP
/// port serves HTTP/1.1 only (WebSocket upgrades are HTTP/1.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Alpn {
    Grpc,
    Http,
}

impl Alpn {
    fn protocols(self) -> Vec<Vec<u8>> {
        match self {
            Alpn::Grpc => vec![tls::ALPN_GRPC.to_vec()],
            Alpn::Http => vec![tls::ALPN_HTTP.to_vec()],
        }
    }
}

/// The live TLS configuration of one port. Each new connection takes the current one, so a
/// reload applies to connections accepted after it; open ones keep theirs.
pub struct Tls {
    files: TlsFiles,
    alpn: Alpn,
    current: RwLock<Loaded>,
}

struct Loaded {
    config: Arc<ServerConfig>,
    stamp: Stamp,
}

/// The files' modification times, to notice a rotation (cert-manager, a mounted Secret).
type Stamp = Vec<Option<SystemTime>>;

impl Tls {
    /// Loads `files` for a port speaking `alpn`; any problem is an error at start-up.
    pub fn load(files: TlsFiles, alpn: Alpn) -> Result<Self, TlsError> {
        let stamp = stamp(&files);
        let config = Arc::new(server_config(&files, alpn)?);
        Ok(Tls {
            files,
            alpn,
            current: RwLock::new(Loaded { config, stamp }),
        })
    }

    /// An acceptor with the configuration loaded last.
    pub fn acceptor(&self) -> TlsAcceptor {
        let current = self.current.read().unwrap_or_else(|e| e.into_inner());
        TlsAcceptor::from(Arc::clone(&current.config))
    }

    /// Rereads the files. A bad new set (a half-written rotation) is an error and the previous
    /// configuration stays in force. `force` rereads even if no file's mtime changed.
    pub fn reload(&self, force: bool) -> Result<bool, TlsError> {
        let stamp = stamp(&self.files);
        {
            let current = self.current.read().unwrap_or_else(|e| e.into_inner());
            if !force && current.stamp == stamp {
                return Ok(false);
            }
        }
        let config = Arc::new(server_config(&self.files, self.alpn)?);
        *self.current.write().unwrap_or_else(|e| e.into_inner()) = Loaded { config, stamp };
        Ok(true)
    }
}

/// How often the files are checked for a rotation.
pub const RELOAD_CHECK: Duration = Duration::from_secs(30);

/// Reloads `ports` on SIGHUP and when their files change, until the process ends.
pub async fn watch(ports: Vec<Arc<Tls>>) {
    #[cfg(unix)]
    let mut hangup = match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::hangup()) {
        Ok(signal) => Some(signal),
        Err(error) => {
            tracing::warn!(%error, "no SIGHUP handler: TLS files reload on change only");
            None
        }
    };
    let mut tick = tokio::time::interval(RELOAD_CHECK);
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
        for port in &ports {
            match port.reload(force) {
                Ok(true) => tracing::info!(
                    cert = %port.files.cert.display(),
                    alpn = ?port.alpn,
                    "TLS reloaded"
                ),
                Ok(false) => {}
                Err(error) => {
                    tracing::error!(%error, "TLS reload failed; the previous certificate stays")
                }
            }
        }
    }
}

fn stamp(files: &TlsFiles) -> Stamp {
    std::iter::once(&files.cert)
        .chain(std::iter::once(&files.key))
        .chain(files.client_ca.as_ref())
        .map(|path| std::fs::metadata(path).and_then(|m| m.modified()).ok())
        .collect()
}

fn read_error(path: &Path, error: impl std::fmt::Display) -> TlsError {
    TlsError::Read {
        path: path.to_owned(),
        message: error.to_string(),
    }
}

fn certificates(path: &Path) -> Result<Vec<CertificateDer<'static>>, TlsError> {
    let certs = CertificateDer::pem_file_iter(path)
        .map_err(|e| read_error(path, e))?
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| read_error(path, e))?;
    if certs.is_empty() {
        return Err(TlsError::NoCertificate {
            path: path.to_owned(),
        });
    }
    Ok(certs)
}

fn server_config(files: &TlsFiles, alpn: Alpn) -> Result<ServerConfig, TlsError> {
    let chain = certificates(&files.cert)?;
    let key = PrivateKeyDer::from_pem_file(&files.key).map_err(|e| read_error(&files.key, e))?;
    let builder =
        ServerConfig::builder_with_provider(provider()).with_safe_default_protocol_versions()?;
    let builder = match &files.client_ca {
        Some(path) => {
            let mut roots = RootCertStore::empty();
            for cert in certificates(path)? {
                roots
                    .add(cert)
                    .map_err(|e| TlsError::ClientCa(e.to_string()))?;
            }
            let verifier = WebPkiClientVerifier::builder_with_provider(Arc::new(roots), provider())
                .build()
                .map_err(|e| TlsError::ClientCa(e.to_string()))?;
            builder.with_client_cert_verifier(verifier)
        }
        None => builder.with_no_client_auth(),
    };
    let mut config = builder.with_single_cert(chain, key)?;
    config.alpn_protocols = alpn.protocols();
    Ok(config)
}
