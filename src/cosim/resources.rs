//! fmuResourceLocation URIs to paths: file:///abs, file:/abs, file://localhost/abs, with
//! percent-encoding, with or without a trailing slash.

use std::path::PathBuf;

pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file://localhost/")
        .map(|r| format!("/{r}"))
        .or_else(|| uri.strip_prefix("file:///").map(|r| format!("/{r}")))
        .or_else(|| uri.strip_prefix("file:/").filter(|r| !r.starts_with('/')).map(|r| format!("/{r}")))
        .ok_or_else(|| format!("unsupported resource location '{uri}' (expected a file: URI)"))?;
    Ok(PathBuf::from(percent_decode(&rest)?))
}

fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3).ok_or_else(|| format!("truncated percent-escape in '{s}'"))?;
            out.push(u8::from_str_radix(hex, 16).map_err(|_| format!("bad percent-escape '%{hex}' in '{s}'"))?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("resource location '{s}' is not UTF-8"))
}

/// Reads `file` from the resource folder named by `uri`.
pub fn read_resource(uri: &str, file: &str) -> Result<String, String> {
    let path = resource_dir(uri)?.join(file);
    std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_of_every_form_map_to_the_same_folder() {
        for uri in ["file:///tmp/a%20b/resources", "file:///tmp/a%20b/resources/", "file:/tmp/a%20b/resources", "file://localhost/tmp/a%20b/resources/"] {
            assert_eq!(resource_dir(uri).unwrap().join("x"), PathBuf::from("/tmp/a b/resources/x"), "{uri}");
        }
        assert!(resource_dir("http://host/r").is_err());
        assert!(resource_dir("file:///bad%zz").is_err());
    }
}
