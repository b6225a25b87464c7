//! The serialized FMU state: a versioned, pointer-free byte blob that can be written in one process and read in
//! another (`fmi2SerializeFMUstate` / `fmi2DeSerializeFMUstate`).
//!
//! Layout (all integers little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `FMI2STAT` |
//! | 4 | format version ([`FORMAT_VERSION`]) |
//! | 4 + n | GUID length and the GUID of the model description |
//! | 4 + m | length and JSON of the instance part (state machine, time, input/parameter values) |
//! | 4 + k | length and bytes of the model's snapshot ([`Model::snapshot_to_bytes`]; `k = 0`: no model yet) |
//! | 4 | CRC-32 of everything before it |
//!
//! Reading checks the magic, the version, every length against the bytes present, the checksum and the GUID, and
//! says which one failed; it never trusts a length before checking it.

use crate::experiment::Experiment;
use crate::instance::{ModelState, SavedState};
use crate::model::Model;
use crate::pending::Pending;
use crate::variables::{StoredValues, VariableStore};
use serde::{Deserialize, Serialize};

/// The first bytes of every serialized state.
pub const MAGIC: &[u8; 8] = b"FMI2STAT";
/// Incremented whenever the layout or the meaning of a field changes (2: the generic layer's framing, the
/// `tunables` flag of the pending changes; 3: the input derivatives of the store).
pub const FORMAT_VERSION: u32 = 3;

/// Why a blob was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StateFormatError {
    #[error(
        "serialized FMU state is truncated: {what} needs {needed} bytes at offset {offset}, only {available} present"
    )]
    Truncated {
        what: &'static str,
        offset: usize,
        needed: usize,
        available: usize,
    },
    #[error("serialized FMU state has a wrong magic number (not an FMU state of this FMI layer)")]
    BadMagic,
    #[error("serialized FMU state has format version {found}; this FMU reads version {expected}")]
    Version { found: u32, expected: u32 },
    #[error("serialized FMU state belongs to GUID {found}, this FMU has GUID {expected}")]
    Guid { found: String, expected: String },
    #[error("serialized FMU state is corrupted: checksum {found:#010x}, computed {computed:#010x}")]
    Checksum { found: u32, computed: u32 },
    #[error("serialized FMU state has {extra} unexpected trailing bytes")]
    Trailing { extra: usize },
    #[error("serialized FMU state: {0}")]
    Content(String),
}

/// The instance part of the blob.
#[derive(Serialize, Deserialize)]
struct InstancePart {
    state: ModelState,
    time: f64,
    last_successful_time: f64,
    experiment: Experiment,
    store: StoredValues,
    pending: Pending,
}

fn put_block(out: &mut Vec<u8>, bytes: &[u8]) {
    out.extend_from_slice(&(bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(bytes);
}

/// Serialize a saved state.
pub fn serialize<M: Model>(saved: &SavedState<M>) -> Vec<u8> {
    let guid = M::DESCRIPTION.guid;
    let instance = InstancePart {
        state: saved.state,
        time: saved.time,
        last_successful_time: saved.last_successful_time,
        experiment: saved.experiment,
        store: saved.store.stored(),
        pending: saved.pending,
    };
    // Serializing plain data (numbers, strings, enums) into JSON cannot fail.
    let instance = serde_json::to_vec(&instance).unwrap_or_default();
    let model = saved
        .model
        .as_ref()
        .map(M::snapshot_to_bytes)
        .unwrap_or_default();
    let mut out = Vec::with_capacity(32 + guid.len() + instance.len() + model.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    put_block(&mut out, guid.as_bytes());
    put_block(&mut out, &instance);
    put_block(&mut out, &model);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// A cursor that checks every length before it reads.
struct Reader<'a> {
    bytes: &'a [u8],
    offset: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, what: &'static str, n: usize) -> Result<&'a [u8], StateFormatError> {
        let available = self.bytes.len() - self.offset;
        if n > available {
            return Err(StateFormatError::Truncated {
                what,
                offset: self.offset,
                needed: n,
                available,
            });
        }
        let slice = &self.bytes[self.offset..self.offset + n];
        self.offset += n;
        Ok(slice)
    }

    fn u32(&mut self, what: &'static str) -> Result<u32, StateFormatError> {
        let b = self.take(what, 4)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }

    fn block(&mut self, what: &'static str) -> Result<&'a [u8], StateFormatError> {
        let n = self.u32(what)? as usize;
        self.take(what, n)
    }
}

/// Read a blob written by [`serialize`].
pub fn deserialize<M: Model>(bytes: &[u8]) -> Result<SavedState<M>, StateFormatError> {
    let expected_guid = M::DESCRIPTION.guid;
    let mut r = Reader { bytes, offset: 0 };
    if r.take("the magic number", MAGIC.len())? != MAGIC {
        return Err(StateFormatError::BadMagic);
    }
    let version = r.u32("the format version")?;
    if version != FORMAT_VERSION {
        return Err(StateFormatError::Version {
            found: version,
            expected: FORMAT_VERSION,
        });
    }
    let guid = r.block("the GUID")?;
    let instance = r.block("the instance part")?;
    let model = r.block("the model part")?;
    let body_end = r.offset;
    let found = r.u32("the checksum")?;
    if r.offset != bytes.len() {
        return Err(StateFormatError::Trailing {
            extra: bytes.len() - r.offset,
        });
    }
    let computed = crc32fast::hash(&bytes[..body_end]);
    if found != computed {
        return Err(StateFormatError::Checksum { found, computed });
    }
    if guid != expected_guid.as_bytes() {
        return Err(StateFormatError::Guid {
            found: String::from_utf8_lossy(guid).into_owned(),
            expected: expected_guid.to_string(),
        });
    }
    let instance: InstancePart = serde_json::from_slice(instance)
        .map_err(|e| StateFormatError::Content(format!("instance part: {e}")))?;
    let model = if model.is_empty() {
        None
    } else {
        Some(M::snapshot_from_bytes(model).map_err(StateFormatError::Content)?)
    };
    Ok(SavedState {
        state: instance.state,
        time: instance.time,
        last_successful_time: instance.last_successful_time,
        experiment: instance.experiment,
        store: VariableStore::from_stored(M::DESCRIPTION, instance.store)
            .map_err(|e| StateFormatError::Content(format!("instance part: {e}")))?,
        pending: instance.pending,
        model,
    })
}

/// The model part of a blob as versioned JSON (floats round-trip exactly), for models whose state is plain data.
pub fn json_snapshot_to_bytes<T: Serialize>(format: u32, snapshot: &T) -> Vec<u8> {
    // Plain data with finite numbers serializes; a non-finite state (never kept after a failure) would give an
    // empty blob, which the reader rejects.
    serde_json::to_vec(&(format, snapshot)).unwrap_or_default()
}

/// Read [`json_snapshot_to_bytes`] back, checking the format number.
pub fn json_snapshot_from_bytes<T: serde::de::DeserializeOwned>(
    format: u32,
    bytes: &[u8],
) -> Result<T, String> {
    let (found, snapshot): (u32, T) =
        serde_json::from_slice(bytes).map_err(|e| format!("cannot read the model state: {e}"))?;
    if found != format {
        return Err(format!(
            "model state format {found} is not the supported format {format}"
        ));
    }
    Ok(snapshot)
}

/// The four snapshot methods of a [`Model`] whose whole evolving state is the model value itself (`type Snapshot =
/// Self`, `Clone` and serde), kept as format-versioned JSON. Invoke it inside the `impl Model for …` block.
#[macro_export]
macro_rules! plain_data_snapshots {
    ($format:expr) => {
        fn snapshot(&self) -> Self {
            self.clone()
        }

        fn from_snapshot(snapshot: &Self) -> Self {
            snapshot.clone()
        }

        fn snapshot_to_bytes(snapshot: &Self) -> Vec<u8> {
            $crate::state::json_snapshot_to_bytes($format, snapshot)
        }

        fn snapshot_from_bytes(bytes: &[u8]) -> Result<Self, String> {
            $crate::state::json_snapshot_from_bytes($format, bytes)
        }
    };
}
