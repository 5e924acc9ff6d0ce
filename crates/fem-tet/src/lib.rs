//! fem-tet (in progress).
