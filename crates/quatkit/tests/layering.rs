//! The crate's layering (ARCHITECTURE.md, "Layers"): core math → curves → batch kernels →
//! bindings, with no arrow back up. Read from the source tree: a `use` or path naming a
//! higher layer's module from a lower layer's file fails this test, with the file and line.
//!
//! Layers, lowest first:
//! 0. neutral and core: everything at the top of `src/` (quaternions, vectors, matrices,
//!    Euler angles, dual quaternions, jets, eigen, polar, affine, the lane primitives, the
//!    thread setting, the row helpers, interop) and `src/quat/`;
//! 1. curves: `src/spline/`;
//! 2. batch kernels: `src/batch/` (may use curves: `interp.rs` evaluates Bézier curves);
//! 3. the bindings' entry points: `src/internal.rs` (may use every layer, nothing uses it).

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The layer of a source file, from its place in `src/`.
fn layer(src: &Path, file: &Path) -> usize {
    let rel = file.strip_prefix(src).unwrap();
    match rel.components().next().and_then(|c| c.as_os_str().to_str()) {
        Some("spline") => 1,
        Some("batch") => 2,
        Some("internal.rs") => 3,
        _ => 0,
    }
}

/// The code of a line with its comment cut off (doc comments may name any module).
fn code(line: &str) -> &str {
    line.find("//").map_or(line, |i| &line[..i])
}

#[test]
fn no_module_calls_up_into_a_higher_layer() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = vec![];
    rust_files(&src, &mut files);
    assert!(files.len() > 30, "found only {} source files under {}", files.len(), src.display());
    // the module paths of each layer, as other files would write them
    let higher: [(usize, &[&str]); 3] = [
        (1, &["crate::spline", "super::spline", "quatkit::spline"]),
        (2, &["crate::batch", "super::batch", "quatkit::batch"]),
        (3, &["crate::internal", "super::internal", "quatkit::internal"]),
    ];
    let mut found = vec![];
    for file in &files {
        let own = layer(&src, file);
        let text = std::fs::read_to_string(file).unwrap();
        let in_tests = text.find("#[cfg(test)]").unwrap_or(text.len());
        let mut offset = 0;
        for (n, line) in text.lines().enumerate() {
            let at = offset;
            offset += line.len() + 1;
            if at >= in_tests {
                break; // unit tests may use anything
            }
            for (level, paths) in higher {
                if level > own && paths.iter().any(|p| code(line).contains(p)) {
                    found.push(format!("{}:{}: {}", file.strip_prefix(&src).unwrap().display(), n + 1, line.trim()));
                }
            }
        }
    }
    assert!(found.is_empty(), "calls from a lower layer into a higher one:\n{}", found.join("\n"));
}

#[test]
fn the_check_sees_a_back_arrow() {
    // the rule applied to made-up lines, so that a mistake in `layer` or `code` cannot make
    // the test above pass vacuously
    let src = Path::new("/x/src");
    assert_eq!(layer(src, Path::new("/x/src/quat/conversion.rs")), 0);
    assert_eq!(layer(src, Path::new("/x/src/spline/piecewise.rs")), 1);
    assert_eq!(layer(src, Path::new("/x/src/batch/mod.rs")), 2);
    assert_eq!(layer(src, Path::new("/x/src/internal.rs")), 3);
    assert!(code("    let e = crate::batch::matrix_entries(x, y, z, w);").contains("crate::batch"));
    assert!(!code("    let e = f(); // see crate::batch::streaming").contains("crate::batch"));
}
