//! Who may open sessions: tenants, proven by an API key from the operator's file
//! (`--api-keys`) or by a JWT the operator's backend signed (`--jwt-key`, `--jwt-secret`).
//! Clients send `authorization: Bearer TOKEN` (gRPC metadata, WebSocket header) or, from a
//! browser, which cannot set headers on a WebSocket, the subprotocol `hmdposer.bearer.TOKEN`.
//! The files are reread on SIGHUP and when they change (`reload`).

pub mod api_keys;
pub mod jwt;

use std::path::{Path, PathBuf};
use std::sync::{Arc, RwLock};

use crate::service::reload::Reload;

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

/// Where the credentials are read from, to read them again on a reload.
#[derive(Debug, Clone, Default)]
pub struct CredentialFiles {
    pub api_keys: Option<PathBuf>,
    pub jwt: Option<JwtConfig>,
}

/// Every way in the server accepts, reloadable (`reload`): a rewritten key file or JWKS
/// applies to requests after the reload.
#[derive(Debug)]
pub struct Authenticator {
    current: RwLock<Methods>,
    files: CredentialFiles,
}

#[derive(Debug)]
struct Methods {
    keys: Option<ApiKeys>,
    jwt: Option<JwtVerifier>,
}

impl Methods {
    fn read(files: &CredentialFiles) -> Result<Methods, AuthError> {
        Ok(Methods {
            keys: files.api_keys.as_deref().map(ApiKeys::load).transpose()?,
            jwt: files.jwt.as_ref().map(JwtVerifier::load).transpose()?,
        })
    }
}

impl Authenticator {
    /// From credentials already loaded (nothing to reload); None when there are none.
    pub fn new(keys: Option<ApiKeys>, jwt: Option<JwtVerifier>) -> Option<Authenticator> {
        (keys.is_some() || jwt.is_some()).then(|| Authenticator {
            current: RwLock::new(Methods { keys, jwt }),
            files: CredentialFiles::default(),
        })
    }

    /// Reads `files`; None when they name nothing: the server does not authenticate.
    pub fn load(files: CredentialFiles) -> Result<Option<Authenticator>, AuthError> {
        if files.api_keys.is_none() && files.jwt.is_none() {
            return Ok(None);
        }
        Ok(Some(Authenticator {
            current: RwLock::new(Methods::read(&files)?),
            files,
        }))
    }

    fn methods(&self) -> std::sync::RwLockReadGuard<'_, Methods> {
        self.current.read().unwrap_or_else(|e| e.into_inner())
    }

    /// The tenant `token` proves. A token shaped like a JWT goes to the JWT verifier when
    /// there is one; anything else is looked up as an API key.
    pub fn tenant(&self, token: Option<&str>) -> Result<Arc<Tenant>, Refusal> {
        let token = token.ok_or(Refusal::Missing)?;
        let methods = self.methods();
        if let Some(jwt) = methods.jwt.as_ref().filter(|_| jwt::is_jwt_shaped(token)) {
            return jwt.tenant(token).map(Arc::new);
        }
        match &methods.keys {
            Some(keys) => keys.tenant(token).ok_or(Refusal::Unknown),
            None => Err(Refusal::Token("not a JWT")),
        }
    }

    /// For `ModelInfo.auth`: "api-key", "jwt" or "api-key+jwt".
    pub fn names(&self) -> String {
        let methods = self.methods();
        let names: Vec<&str> = [
            methods.keys.as_ref().map(|_| "api-key"),
            methods.jwt.as_ref().map(|_| "jwt"),
        ]
        .into_iter()
        .flatten()
        .collect();
        names.join("+")
    }

    /// Tenants with API keys (for the start-up log).
    pub fn key_tenants(&self) -> usize {
        self.methods().keys.as_ref().map_or(0, ApiKeys::len)
    }
}

impl Reload for Authenticator {
    fn name(&self) -> String {
        "credentials".to_owned()
    }

    fn paths(&self) -> Vec<&Path> {
        self.files
            .api_keys
            .as_deref()
            .into_iter()
            .chain(self.files.jwt.as_ref().map(JwtConfig::path))
            .collect()
    }

    fn load_again(&self) -> Result<(), String> {
        if self.paths().is_empty() {
            // Built from memory (`new`): there is nothing to read.
            return Ok(());
        }
        let methods = Methods::read(&self.files).map_err(|e| e.to_string())?;
        *self.current.write().unwrap_or_else(|e| e.into_inner()) = methods;
        Ok(())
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
        assert_eq!(auth.names(), "api-key");
        assert!(Authenticator::new(None, None).is_none());
    }

    /// Keys rotate without a restart: a rewritten file applies after the reload, a broken one
    /// leaves the keys in force.
    #[test]
    fn a_rewritten_key_file_applies_after_a_reload() {
        let path = std::env::temp_dir().join(format!("hmdposer-keys-{}.json", std::process::id()));
        let write = |entry: &KeyEntry| {
            let file = serde_json::json!({ "tenants": [entry] });
            std::fs::write(&path, file.to_string()).unwrap();
        };
        let (old_key, old_entry) = new_key("room", 2).unwrap();
        write(&old_entry);
        let files = CredentialFiles {
            api_keys: Some(path.clone()),
            jwt: None,
        };
        let auth = Arc::new(Authenticator::load(files).unwrap().unwrap());
        let watched = crate::service::reload::Watched::new(Arc::clone(&auth) as _);
        let (new_key_, new_entry) = new_key("room", 2).unwrap();
        write(&new_entry);
        assert!(watched.check(true).unwrap());
        assert_eq!(auth.tenant(Some(&old_key)), Err(Refusal::Unknown));
        assert_eq!(auth.tenant(Some(&new_key_)).unwrap().name, "room");
        std::fs::write(&path, "{\"tenants\": [").unwrap();
        assert!(watched.check(true).is_err());
        assert_eq!(auth.tenant(Some(&new_key_)).unwrap().name, "room");
        let _ = std::fs::remove_file(&path);
    }
}
