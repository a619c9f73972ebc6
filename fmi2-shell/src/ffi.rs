//! Pointer arguments of the C entry points: arrays (NULL only with a count
//! of 0), C strings, and the resource location URI.

use std::ffi::{c_char, CStr};
use std::path::PathBuf;

/// Checks an array argument: NULL is fine only with n == 0.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(format!(
            "{what} expected a non-NULL array but was NULL with nvr = {n}"
        ))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

/// [`slice`] for an output array.
pub(crate) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(format!(
            "{what} expected a non-NULL array but was NULL with nvr = {n}"
        ))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

/// A C string (lossy UTF-8), None for NULL.
pub(crate) unsafe fn cstr(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        Some(CStr::from_ptr(p).to_string_lossy().into_owned())
    }
}

/// Parses an FMI resource location (file:/, file:///, file://localhost/,
/// percent-encoded) into a path; None for NULL, empty or non-file URIs.
pub fn parse_resource_uri(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(r) = rest.strip_prefix("//localhost/") {
        format!("/{r}")
    } else if let Some(r) = rest.strip_prefix("///") {
        format!("/{r}")
    } else if rest.starts_with("//") {
        return None; // another host
    } else {
        rest.to_string()
    };
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3)?;
            let hex = std::str::from_utf8(hex).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(PathBuf::from(String::from_utf8(out).ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris() {
        assert_eq!(
            parse_resource_uri("file:///tmp/a%20b/resources")
                .unwrap()
                .to_str()
                .unwrap(),
            "/tmp/a b/resources"
        );
        assert_eq!(
            parse_resource_uri("file:/tmp/x").unwrap().to_str().unwrap(),
            "/tmp/x"
        );
        assert_eq!(
            parse_resource_uri("file://localhost/tmp/x")
                .unwrap()
                .to_str()
                .unwrap(),
            "/tmp/x"
        );
        assert!(parse_resource_uri("http://x/y").is_none());
        assert!(parse_resource_uri("file://host/x").is_none());
        assert!(parse_resource_uri("file:///a%2").is_none());
    }
}
