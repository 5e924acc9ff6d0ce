//! dem-hertz (in progress).
