//! cfd-core (in progress).
