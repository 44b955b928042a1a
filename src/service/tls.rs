//! TLS for both ports (rustls, ring): the certificate chain and key from PEM files, optional
//! client certificates (mTLS), reloaded without a restart (`reload`).

use std::path::{Path, PathBuf};
use std::sync::{Arc, RwLock};

use rustls::server::WebPkiClientVerifier;
use rustls::ServerConfig;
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
    /// A certificate, key or CA file that could not be read or parsed.
    #[error("TLS: {0}")]
    File(String),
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

/// The live TLS configuration of both ports, read from one set of files. Each new connection
/// takes the current one, so a reload applies to connections accepted after it; open ones keep
/// theirs.
pub struct Tls {
    files: TlsFiles,
    current: RwLock<PerPort>,
}

/// The same certificate and client policy, with each port's ALPN.
struct PerPort {
    grpc: Arc<ServerConfig>,
    http: Arc<ServerConfig>,
}

impl PerPort {
    fn read(files: &TlsFiles) -> Result<PerPort, TlsError> {
        let with_alpn = |mut config: ServerConfig, alpn: Alpn| {
            config.alpn_protocols = alpn.protocols();
            Arc::new(config)
        };
        let config = server_config(files)?;
        Ok(PerPort {
            grpc: with_alpn(config.clone(), Alpn::Grpc),
            http: with_alpn(config, Alpn::Http),
        })
    }
}

impl Tls {
    /// Loads `files`; any problem is an error at start-up.
    pub fn load(files: TlsFiles) -> Result<Self, TlsError> {
        let current = RwLock::new(PerPort::read(&files)?);
        Ok(Tls { files, current })
    }

    /// An acceptor for the port speaking `alpn`, with the configuration loaded last.
    pub fn acceptor(&self, alpn: Alpn) -> TlsAcceptor {
        let current = self.current.read().unwrap_or_else(|e| e.into_inner());
        TlsAcceptor::from(Arc::clone(match alpn {
            Alpn::Grpc => &current.grpc,
            Alpn::Http => &current.http,
        }))
    }
}

impl Reload for Tls {
    fn name(&self) -> String {
        format!("TLS ({})", self.files.cert.display())
    }

    fn paths(&self) -> Vec<&Path> {
        std::iter::once(self.files.cert.as_path())
            .chain(std::iter::once(self.files.key.as_path()))
            .chain(self.files.client_ca.as_deref())
            .collect()
    }

    fn load_again(&self) -> Result<(), String> {
        let configs = PerPort::read(&self.files).map_err(|e| e.to_string())?;
        *self.current.write().unwrap_or_else(|e| e.into_inner()) = configs;
        Ok(())
    }
}

fn server_config(files: &TlsFiles) -> Result<ServerConfig, TlsError> {
    let chain = tls::pem_certificates(&files.cert).map_err(TlsError::File)?;
    let key = tls::pem_private_key(&files.key).map_err(TlsError::File)?;
    let builder =
        ServerConfig::builder_with_provider(provider()).with_safe_default_protocol_versions()?;
    let builder = match &files.client_ca {
        Some(path) => {
            let roots = tls::pem_roots(path).map_err(TlsError::ClientCa)?;
            let verifier = WebPkiClientVerifier::builder_with_provider(Arc::new(roots), provider())
                .build()
                .map_err(|e| TlsError::ClientCa(e.to_string()))?;
            builder.with_client_cert_verifier(verifier)
        }
        None => builder.with_no_client_auth(),
    };
    Ok(builder.with_single_cert(chain, key)?)
}
