//! API keys of tenants, from a file the operator keeps (`--api-keys`). The file holds only
//! SHA-256 hashes of the keys; a key is never logged or echoed.

use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use super::{AuthError, Tenant};

/// Longest key accepted (and hashed): a bound on what an unauthenticated client makes the
/// server do.
const MAX_KEY_BYTES: usize = 256;

/// One entry of the file: a tenant and the hash of its key.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KeyEntry {
    pub name: String,
    /// SHA-256 of the key, hex (`hmdposer api-key` prints it with a new key).
    pub key_sha256: String,
    /// Most sessions the tenant may hold at once (beyond it: PERMISSION_DENIED).
    pub max_sessions: usize,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct KeysFile {
    tenants: Vec<KeyEntry>,
}

/// The API keys in force, by hash.
#[derive(Debug, Default)]
pub struct ApiKeys {
    by_hash: HashMap<[u8; 32], Arc<Tenant>>,
}

fn sha256(key: &str) -> [u8; 32] {
    Sha256::digest(key.as_bytes()).into()
}

/// Lower-case hex of `bytes`.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

impl ApiKeys {
    /// Reads `{"tenants": [...]}`; names and hashes must be unique, quotas at least 1.
    pub fn load(path: &Path) -> Result<ApiKeys, AuthError> {
        let label = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| AuthError::Io {
            path: label.clone(),
            source,
        })?;
        let file: KeysFile = serde_json::from_str(&text).map_err(|source| AuthError::KeysFile {
            path: label.clone(),
            source,
        })?;
        ApiKeys::new(file.tenants).map_err(|(tenant, problem)| AuthError::Tenant {
            path: label,
            tenant,
            problem,
        })
    }

    /// From tenants already read; Err names the tenant and the problem.
    pub fn new(entries: Vec<KeyEntry>) -> Result<ApiKeys, (String, String)> {
        let mut keys = ApiKeys::default();
        let mut names = std::collections::HashSet::new();
        for tenant in entries {
            let bad = |problem: &str| Err((tenant.name.clone(), problem.to_owned()));
            let hash = match parse_hash(&tenant.key_sha256) {
                Some(hash) => hash,
                None => return bad("key_sha256 must be 64 hex digits"),
            };
            if tenant.max_sessions == 0 {
                return bad("max_sessions must be at least 1");
            }
            if tenant.name.is_empty() || !names.insert(tenant.name.clone()) {
                return bad("names must be non-empty and unique");
            }
            let who = Tenant {
                name: tenant.name.clone(),
                max_sessions: tenant.max_sessions,
            };
            if keys.by_hash.insert(hash, Arc::new(who)).is_some() {
                return bad("another tenant has the same key");
            }
        }
        Ok(keys)
    }

    pub fn len(&self) -> usize {
        self.by_hash.len()
    }

    pub fn is_empty(&self) -> bool {
        self.by_hash.is_empty()
    }

    /// The tenant of `key`, if it is one of ours.
    pub fn tenant(&self, key: &str) -> Option<Arc<Tenant>> {
        if key.len() > MAX_KEY_BYTES {
            return None;
        }
        self.by_hash.get(&sha256(key)).cloned()
    }
}

fn parse_hash(hex_digits: &str) -> Option<[u8; 32]> {
    if hex_digits.len() != 64 {
        return None;
    }
    let mut out = [0u8; 32];
    for (i, byte) in out.iter_mut().enumerate() {
        *byte = u8::from_str_radix(hex_digits.get(2 * i..2 * i + 2)?, 16).ok()?;
    }
    Some(out)
}

/// A new random key (32 bytes from the OS, hex) and its tenant entry.
pub fn new_key(name: &str, max_sessions: usize) -> std::io::Result<(String, KeyEntry)> {
    use std::io::Read;
    let mut bytes = [0u8; 32];
    std::fs::File::open("/dev/urandom")?.read_exact(&mut bytes)?;
    let key = format!("hmdp_{}", hex(&bytes));
    let entry = KeyEntry {
        name: name.to_owned(),
        key_sha256: hex(&sha256(&key)),
        max_sessions,
    };
    Ok((key, entry))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tenant(name: &str, key: &str, max_sessions: usize) -> KeyEntry {
        KeyEntry {
            name: name.into(),
            key_sha256: hex(&sha256(key)),
            max_sessions,
        }
    }

    #[test]
    fn keys_are_found_by_their_hash_only() {
        let keys = ApiKeys::new(vec![tenant("a", "key-a", 3), tenant("b", "key-b", 1)]).unwrap();
        assert_eq!(keys.tenant("key-b").unwrap().name, "b");
        assert_eq!(keys.tenant("key-c"), None);
        assert_eq!(keys.tenant(&"k".repeat(10_000)), None);
    }

    #[test]
    fn a_bad_file_names_its_tenant() {
        for (tenants, words) in [
            (vec![tenant("a", "k", 0)], "max_sessions"),
            (vec![tenant("a", "k", 1), tenant("a", "j", 1)], "unique"),
            (vec![tenant("a", "k", 1), tenant("b", "k", 1)], "same key"),
            (
                vec![KeyEntry {
                    key_sha256: "abc".into(),
                    ..tenant("a", "k", 1)
                }],
                "64 hex",
            ),
        ] {
            let (_, problem) = ApiKeys::new(tenants).unwrap_err();
            assert!(problem.contains(words), "{problem}");
        }
    }

    #[test]
    fn a_new_key_matches_its_entry() {
        let (key, entry) = new_key("room", 8).unwrap();
        let keys = ApiKeys::new(vec![entry]).unwrap();
        assert_eq!(keys.tenant(&key).unwrap().name, "room");
        assert!(key.starts_with("hmdp_") && key.len() == 5 + 64);
    }
}
