//! JWTs signed by the operator's backend (jsonwebtoken): a shared HS256 secret, a PEM public
//! key (RSA, EC or Ed25519) or a JWKS picked by `kid`. The algorithm comes from the key, never
//! from the token alone, so a token cannot choose how it is checked.

use std::path::Path;

use jsonwebtoken::jwk::{AlgorithmParameters, EllipticCurve, Jwk, JwkSet};
use jsonwebtoken::{Algorithm, DecodingKey, Validation};
use serde::Deserialize;

use super::{AuthError, Refusal, Tenant};

/// Longest token verified: a bound on what an unauthenticated client makes the server parse.
const MAX_TOKEN_BYTES: usize = 8 * 1024;
/// Shortest HS256 secret accepted (RFC 7518 3.2: at least the hash size).
const MIN_SECRET_BYTES: usize = 32;
/// Tenant names go into logs and metrics: as restricted as `client_session_id`.
const MAX_TENANT_BYTES: usize = 64;

/// What the operator configured.
#[derive(Debug, Clone)]
pub struct JwtConfig {
    pub keys: JwtKeys,
    /// The `aud` every token must carry.
    pub audience: String,
    /// The `iss` every token must carry, if set.
    pub issuer: Option<String>,
    /// Quota of a tenant whose token has no `max_sessions` claim.
    pub default_max_sessions: usize,
}

impl JwtConfig {
    /// The file the keys are read from.
    pub fn path(&self) -> &Path {
        match &self.keys {
            JwtKeys::Secret(path) | JwtKeys::Public(path) => path,
        }
    }
}

/// Where the verification keys are.
#[derive(Debug, Clone)]
pub enum JwtKeys {
    /// A file holding the HS256 secret.
    Secret(std::path::PathBuf),
    /// A PEM public key or a JWKS (`{"keys": [...]}`).
    Public(std::path::PathBuf),
}

/// The claims read; the registered ones (`exp`, `nbf`, `aud`, `iss`) are checked by the
/// library.
#[derive(Debug, Deserialize)]
struct Claims {
    /// Required (the library checks); optional here so that its absence is reported as such.
    sub: Option<String>,
    /// The tenant whose quota the session counts against. Default: `sub`.
    tenant: Option<String>,
    max_sessions: Option<usize>,
}

/// Keys and rules, loaded once at start.
pub struct JwtVerifier {
    keys: Vec<VerifyingKey>,
    /// With a JWKS: tokens name their key.
    by_kid: bool,
    validation: Validation,
    default_max_sessions: usize,
}

impl std::fmt::Debug for JwtVerifier {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("JwtVerifier")
            .field("keys", &self.keys.len())
            .field("by_kid", &self.by_kid)
            .finish_non_exhaustive()
    }
}

struct VerifyingKey {
    kid: Option<String>,
    key: DecodingKey,
    algorithms: Vec<Algorithm>,
}

/// Whether `token` has a JWT's shape (three base64url parts), so that it is not an API key.
pub fn is_jwt_shaped(token: &str) -> bool {
    let parts: Vec<&str> = token.split('.').collect();
    parts.len() == 3
        && parts[..2].iter().all(|p| !p.is_empty())
        && token
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'-' | b'_' | b'.'))
}

impl JwtVerifier {
    pub fn load(config: &JwtConfig) -> Result<JwtVerifier, AuthError> {
        let (path, keys, by_kid) = match &config.keys {
            JwtKeys::Secret(path) => (path, vec![secret_key(path)?], false),
            JwtKeys::Public(path) => {
                let bytes = read(path)?;
                if bytes.trim_ascii_start().starts_with(b"{") {
                    (path, jwks_keys(path, &bytes)?, true)
                } else {
                    (path, vec![pem_key(path, &bytes)?], false)
                }
            }
        };
        if config.default_max_sessions == 0 {
            return Err(bad(path, "the default quota must be at least 1"));
        }
        // The algorithms are each key's; the list here only has to be non-empty.
        let mut validation = Validation::new(keys[0].algorithms[0]);
        validation.set_audience(&[&config.audience]);
        if let Some(issuer) = &config.issuer {
            validation.set_issuer(&[issuer]);
        }
        validation.set_required_spec_claims(&["exp", "aud", "sub"]);
        validation.validate_nbf = true;
        validation.leeway = 30;
        Ok(JwtVerifier {
            keys,
            by_kid,
            validation,
            default_max_sessions: config.default_max_sessions,
        })
    }

    /// The tenant a valid token names.
    pub fn tenant(&self, token: &str) -> Result<Tenant, Refusal> {
        if token.len() > MAX_TOKEN_BYTES {
            return Err(Refusal::Token("too long"));
        }
        let header = jsonwebtoken::decode_header(token).map_err(|_| Refusal::Token("malformed"))?;
        let key = if self.by_kid {
            let kid = header.kid.as_deref().ok_or(Refusal::Token("no kid"))?;
            self.keys
                .iter()
                .find(|k| k.kid.as_deref() == Some(kid))
                .ok_or(Refusal::Token("unknown kid"))?
        } else {
            &self.keys[0]
        };
        if !key.algorithms.contains(&header.alg) {
            return Err(Refusal::Token("algorithm not allowed for this key"));
        }
        let mut validation = self.validation.clone();
        validation.algorithms = key.algorithms.clone();
        let claims = jsonwebtoken::decode::<Claims>(token, &key.key, &validation)
            .map_err(|e| Refusal::Token(why(e.kind())))?
            .claims;
        let name = claims
            .tenant
            .or(claims.sub)
            .ok_or(Refusal::Token(MISSING_CLAIM))?;
        let printable = name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b".-_:@".contains(&b));
        if name.is_empty() || name.len() > MAX_TENANT_BYTES || !printable {
            return Err(Refusal::Token(
                "the tenant must be 1-64 characters of A-Z a-z 0-9 . _ : @ -",
            ));
        }
        Ok(Tenant {
            name,
            max_sessions: claims
                .max_sessions
                .unwrap_or(self.default_max_sessions)
                .max(1),
        })
    }
}

const MISSING_CLAIM: &str = "a required claim (exp, aud, sub) is missing";

fn why(kind: &jsonwebtoken::errors::ErrorKind) -> &'static str {
    use jsonwebtoken::errors::ErrorKind as K;
    match kind {
        K::ExpiredSignature => "expired",
        K::ImmatureSignature => "not valid yet (nbf)",
        K::InvalidAudience => "wrong audience",
        K::InvalidIssuer => "wrong issuer",
        K::InvalidSignature => "bad signature",
        K::MissingRequiredClaim(_) => MISSING_CLAIM,
        K::InvalidAlgorithm => "algorithm not allowed for this key",
        _ => "malformed",
    }
}

fn read(path: &Path) -> Result<Vec<u8>, AuthError> {
    std::fs::read(path).map_err(|source| AuthError::Io {
        path: path.display().to_string(),
        source,
    })
}

fn bad(path: &Path, problem: impl Into<String>) -> AuthError {
    AuthError::JwtKey {
        path: path.display().to_string(),
        problem: problem.into(),
    }
}

fn secret_key(path: &Path) -> Result<VerifyingKey, AuthError> {
    let bytes = read(path)?;
    let secret = bytes.trim_ascii();
    if secret.len() < MIN_SECRET_BYTES {
        return Err(bad(
            path,
            format!("an HS256 secret needs at least {MIN_SECRET_BYTES} bytes"),
        ));
    }
    Ok(VerifyingKey {
        kid: None,
        key: DecodingKey::from_secret(secret),
        algorithms: vec![Algorithm::HS256],
    })
}

fn pem_key(path: &Path, pem: &[u8]) -> Result<VerifyingKey, AuthError> {
    use Algorithm::*;
    let (key, algorithms) = if let Ok(key) = DecodingKey::from_rsa_pem(pem) {
        (key, vec![RS256, RS384, RS512, PS256, PS384, PS512])
    } else if let Ok(key) = DecodingKey::from_ec_pem(pem) {
        (key, vec![ES256, ES384])
    } else if let Ok(key) = DecodingKey::from_ed_pem(pem) {
        (key, vec![EdDSA])
    } else {
        return Err(bad(
            path,
            "not a PEM RSA, EC or Ed25519 public key, nor a JWKS",
        ));
    };
    Ok(VerifyingKey {
        kid: None,
        key,
        algorithms,
    })
}

fn jwks_keys(path: &Path, json: &[u8]) -> Result<Vec<VerifyingKey>, AuthError> {
    let set: JwkSet =
        serde_json::from_slice(json).map_err(|e| bad(path, format!("not a JWKS: {e}")))?;
    let keys = set
        .keys
        .iter()
        .map(|jwk| {
            let kid = jwk
                .common
                .key_id
                .clone()
                .ok_or_else(|| bad(path, "every key of a JWKS needs a kid"))?;
            let algorithm = algorithm_of(jwk)
                .ok_or_else(|| bad(path, format!("key {kid:?}: no usable algorithm")))?;
            let key =
                DecodingKey::from_jwk(jwk).map_err(|e| bad(path, format!("key {kid:?}: {e}")))?;
            Ok(VerifyingKey {
                kid: Some(kid),
                key,
                algorithms: vec![algorithm],
            })
        })
        .collect::<Result<Vec<_>, AuthError>>()?;
    if keys.is_empty() {
        return Err(bad(path, "the JWKS holds no keys"));
    }
    Ok(keys)
}

/// A JWK's algorithm: its `alg`, else the one its key type implies.
fn algorithm_of(jwk: &Jwk) -> Option<Algorithm> {
    // A symmetric key in a public key set would make every holder of the set a signer.
    if matches!(jwk.algorithm, AlgorithmParameters::OctetKey(_)) {
        return None;
    }
    if let Some(alg) = jwk.common.key_algorithm {
        // KeyAlgorithm names the JOSE algorithms; those we can verify parse as Algorithm.
        return alg.to_string().parse().ok();
    }
    match &jwk.algorithm {
        AlgorithmParameters::RSA(_) => Some(Algorithm::RS256),
        AlgorithmParameters::EllipticCurve(ec) => match ec.curve {
            EllipticCurve::P256 => Some(Algorithm::ES256),
            EllipticCurve::P384 => Some(Algorithm::ES384),
            _ => None,
        },
        AlgorithmParameters::OctetKeyPair(_) => Some(Algorithm::EdDSA),
        AlgorithmParameters::OctetKey(_) => None,
    }
}
