//! TLS for both ports (rustls, ring): the certificate chain and key from PEM files, optional
//! client certificates (mTLS), reloaded without a restart (`reload`).

use std::path::{Path, PathBuf};
use std::sync::{Arc, RwLock};

use rustls::pki_types::pem::PemObject;
use rustls::pki_types::{CertificateDer, PrivateKeyDer};
use rustls::server::WebPkiClientVerifier;
use rustls::{RootCertStore, ServerConfig};
use tokio_rustls::TlsAcceptor;

use crate::protocol::tls::{self, provider};
use crate::service::reload::Reload;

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
    current: RwLock<Arc<ServerConfig>>,
}

impl Tls {
    /// Loads `files` for a port speaking `alpn`; any problem is an error at start-up.
    pub fn load(files: TlsFiles, alpn: Alpn) -> Result<Self, TlsError> {
        let config = Arc::new(server_config(&files, alpn)?);
        Ok(Tls {
            files,
            alpn,
            current: RwLock::new(config),
        })
    }

    /// An acceptor with the configuration loaded last.
    pub fn acceptor(&self) -> TlsAcceptor {
        let current = self.current.read().unwrap_or_else(|e| e.into_inner());
        TlsAcceptor::from(Arc::clone(&current))
    }
}

impl Reload for Tls {
    fn name(&self) -> String {
        format!("TLS {:?} ({})", self.alpn, self.files.cert.display())
    }

    fn paths(&self) -> Vec<&Path> {
        std::iter::once(self.files.cert.as_path())
            .chain(std::iter::once(self.files.key.as_path()))
            .chain(self.files.client_ca.as_deref())
            .collect()
    }

    fn load_again(&self) -> Result<(), String> {
        let config = server_config(&self.files, self.alpn).map_err(|e| e.to_string())?;
        *self.current.write().unwrap_or_else(|e| e.into_inner()) = Arc::new(config);
        Ok(())
    }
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
