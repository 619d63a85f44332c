//! The envelope of a serialized FMU state: magic number, format version and GUID, so that bytes
//! of another FMU or of another format version are refused.

const MAGIC: &[u8; 8] = b"WEARSIM\0";
pub const FORMAT_VERSION: u32 = 1;

pub fn write_envelope(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(16 + guid.len() + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(payload);
    out
}

/// The payload, if the envelope is ours, of this version and of the FMU with `guid`.
pub fn read_envelope<'a>(guid: &str, bytes: &'a [u8]) -> Result<&'a [u8], String> {
    if bytes.len() < 16 || &bytes[..8] != MAGIC {
        return Err("not a wearsim FMU state (bad magic number)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().unwrap());
    if version != FORMAT_VERSION {
        return Err(format!("FMU state format version {version}, this FMU reads version {FORMAT_VERSION}"));
    }
    let n = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let Some(g) = bytes.get(16..16 + n) else { return Err("truncated FMU state".into()) };
    if g != guid.as_bytes() {
        return Err(format!("FMU state of another FMU (GUID {}, expected {guid})", String::from_utf8_lossy(g)));
    }
    Ok(&bytes[16 + n..])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn envelope_round_trips_and_refuses_other_fmus_and_versions() {
        let b = write_envelope("{abc}", b"payload");
        assert_eq!(read_envelope("{abc}", &b).unwrap(), b"payload");
        assert!(read_envelope("{other}", &b).is_err());
        let mut v2 = b.clone();
        v2[8] = 2;
        assert!(read_envelope("{abc}", &v2).unwrap_err().contains("version"));
        assert!(read_envelope("{abc}", b"garbage").is_err());
    }
}
