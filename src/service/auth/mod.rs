//! Who may open sessions: tenants, proven by an API key from the operator's file
//! (`--api-keys`) or by a JWT the operator's backend signed (`--jwt-key`, `--jwt-secret`).
//! Clients send `authorization: Bearer TOKEN` (gRPC metadata, WebSocket header) or, from a
//! browser, which cannot set headers on a WebSocket, the subprotocol `hmdposer.bearer.TOKEN`.

pub mod api_keys;
pub mod jwt;

use std::sync::Arc;

pub use api_keys::{hex, new_key, ApiKeys, KeyEntry};
pub use jwt::{JwtConfig, JwtVerifier};

/// The subprotocol a browser offers with its token, and the one the server then selects.
pub const BEARER_SUBPROTOCOL_PREFIX: &str = "hmdposer.bearer.";
pub const SUBPROTOCOL: &str = "hmdposer.v1";

/// Who is in: a name for logs, metrics and quotas, and the quota.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Tenant {
    pub name: String,
    /// Most sessions the tenant may hold at once (beyond it: PERMISSION_DENIED).
    pub max_sessions: usize,
}

/// The operator's authentication files could not be used (at start).
#[derive(Debug, thiserror::Error)]
pub enum AuthError {
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}: not an API key file ({{\"tenants\": [{{\"name\", \"key_sha256\", \"max_sessions\"}}]}}): {source}")]
    KeysFile {
        path: String,
        source: serde_json::Error,
    },
    #[error("{path}: tenant {tenant:?}: {problem}")]
    Tenant {
        path: String,
        tenant: String,
        problem: String,
    },
    #[error("{path}: {problem}")]
    JwtKey { path: String, problem: String },
}

/// Why a request was not let in. The client is told this, never what it sent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum Refusal {
    #[error("no credentials: send `authorization: Bearer TOKEN`")]
    Missing,
    #[error("unknown API key")]
    Unknown,
    #[error("invalid token: {0}")]
    Token(&'static str),
}

/// Every way in the server accepts.
#[derive(Debug)]
pub struct Authenticator {
    keys: Option<ApiKeys>,
    jwt: Option<JwtVerifier>,
}

impl Authenticator {
    /// None when neither is configured: the server does not authenticate.
    pub fn new(keys: Option<ApiKeys>, jwt: Option<JwtVerifier>) -> Option<Authenticator> {
        (keys.is_some() || jwt.is_some()).then_some(Authenticator { keys, jwt })
    }

    /// The tenant `token` proves. A token shaped like a JWT goes to the JWT verifier when
    /// there is one; anything else is looked up as an API key.
    pub fn tenant(&self, token: Option<&str>) -> Result<Arc<Tenant>, Refusal> {
        let token = token.ok_or(Refusal::Missing)?;
        if let Some(jwt) = self.jwt.as_ref().filter(|_| jwt::is_jwt_shaped(token)) {
            return jwt.tenant(token).map(Arc::new);
        }
        match &self.keys {
            Some(keys) => keys.tenant(token).ok_or(Refusal::Unknown),
            None => Err(Refusal::Token("not a JWT")),
        }
    }

    /// For `ModelInfo.auth`: "api-key", "jwt" or "api-key+jwt".
    pub fn methods(&self) -> String {
        let names: Vec<&str> = [
            self.keys.as_ref().map(|_| "api-key"),
            self.jwt.as_ref().map(|_| "jwt"),
        ]
        .into_iter()
        .flatten()
        .collect();
        names.join("+")
    }

    /// Tenants with API keys (for the start-up log).
    pub fn key_tenants(&self) -> usize {
        self.keys.as_ref().map_or(0, ApiKeys::len)
    }
}

/// The token of an `authorization` header value (`Bearer TOKEN`, case-insensitive scheme).
pub fn bearer(value: &str) -> Option<&str> {
    let (scheme, token) = value.trim().split_once(' ')?;
    scheme.eq_ignore_ascii_case("bearer").then(|| token.trim())
}

/// The token a browser offers among its WebSocket subprotocols (`Sec-WebSocket-Protocol`).
pub fn bearer_subprotocol(protocols: &str) -> Option<&str> {
    protocols
        .split(',')
        .map(str::trim)
        .find_map(|p| p.strip_prefix(BEARER_SUBPROTOCOL_PREFIX))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_come_from_headers_and_subprotocols() {
        assert_eq!(bearer("Bearer abc"), Some("abc"));
        assert_eq!(bearer("bearer  abc "), Some("abc"));
        assert_eq!(bearer("Basic abc"), None);
        assert_eq!(
            bearer_subprotocol("hmdposer.v1, hmdposer.bearer.xyz"),
            Some("xyz")
        );
        assert_eq!(bearer_subprotocol("hmdposer.v1"), None);
    }

    #[test]
    fn keys_and_nothing_else_without_a_jwt_verifier() {
        let (key, entry) = new_key("room", 2).unwrap();
        let auth = Authenticator::new(Some(ApiKeys::new(vec![entry]).unwrap()), None).unwrap();
        assert_eq!(auth.tenant(Some(&key)).unwrap().name, "room");
        assert_eq!(auth.tenant(None), Err(Refusal::Missing));
        assert_eq!(auth.tenant(Some("a.b.c")), Err(Refusal::Unknown));
        assert_eq!(auth.methods(), "api-key");
        assert!(Authenticator::new(None, None).is_none());
    }
}
