//! What both ends of a TLS connection agree on: the crypto provider and the application
//! protocols (ALPN) each port speaks.

use std::sync::Arc;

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
