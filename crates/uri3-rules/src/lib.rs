//! uri3-rules (in progress).
