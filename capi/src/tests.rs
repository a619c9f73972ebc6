//! Bad use of the C API from Rust: each wrong call gets its documented
//! status and a message naming the problem, never a crash.
