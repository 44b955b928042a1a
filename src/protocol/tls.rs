//! What both ends of a TLS connection share: the crypto provider, the application protocols
//! (ALPN) each port speaks, and reading certificates and keys from PEM files.

use std::path::Path;
use std::sync::Arc;

use rustls::pki_types::pem::PemObject;
use rustls::pki_types::{CertificateDer, PrivateKeyDer};
use rustls::RootCertStore;

/// ALPN of the gRPC port: gRPC needs HTTP/2.
pub const ALPN_GRPC: &[u8] = b"h2";
/// ALPN of the HTTP port: WebSocket upgrades are HTTP/1.1 requests.
pub const ALPN_HTTP: &[u8] = b"http/1.1";

/// The crate's one rustls provider, *ring*, named explicitly so rustls never has to guess.
/// rustls 0.23.48 deprecated it for lacking post-quantum key exchange (aws-lc-rs has
/// X25519MLKEM768); aws-lc-rs would add a C library build of its own to every build of the
/// crate. docs/security.md states the trade-off.
#[allow(deprecated)]
pub fn provider() -> Arc<rustls::crypto::CryptoProvider> {
    Arc::new(rustls::crypto::ring::default_provider())
}

/// The certificates of a PEM file (a chain leaf first, or CAs); a file with none is an error.
pub fn pem_certificates(path: &Path) -> Result<Vec<CertificateDer<'static>>, String> {
    let failed = |e: rustls::pki_types::pem::Error| format!("{}: {e}", path.display());
    let certs = CertificateDer::pem_file_iter(path)
        .map_err(failed)?
        .collect::<Result<Vec<_>, _>>()
        .map_err(failed)?;
    if certs.is_empty() {
        return Err(format!("{}: holds no certificate", path.display()));
    }
    Ok(certs)
}

/// The private key of a PEM file (PKCS#8, PKCS#1 or SEC1).
pub fn pem_private_key(path: &Path) -> Result<PrivateKeyDer<'static>, String> {
    PrivateKeyDer::from_pem_file(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// A trust store of the CA certificates in a PEM file.
pub fn pem_roots(path: &Path) -> Result<RootCertStore, String> {
    let mut roots = RootCertStore::empty();
    for cert in pem_certificates(path)? {
        roots
            .add(cert)
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(roots)
}
