//! propeller-geom (in progress).
