//! Assembly and factorisation benchmark (filled in below).
fn main() {}
