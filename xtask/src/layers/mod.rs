//! The layering check: every module of the core (`crate/core/src`) and of the web package
//! (`crate/web/src`) may name only modules of a lower layer, and no files inside one folder
//! import each other in a circle.
//!
//! The edges are the paths each module names outside test code: `use crate::x::..`,
//! `crate::x::..`, `super::..` and `self::..` paths in code, a child module's `child::..`, and
//! in the web package `gaitwave::..` (the core, below all of it). Re-exports are followed to
//! the module that defines the item (`crate::Result` is `error`'s). A module inside a folder
//! (`plot/charts.rs`) counts as its folder's (`plot`) for the layers. Run by `cargo test -p
//! xtask` (so by `cargo xtask test`); `cargo test -p xtask print_module_graph -- --ignored
//! --nocapture` prints every edge, for choosing a layer for a new module.

mod scan;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use scan::{read_module, rust_files, CrateSource, Kind, ModPath};

/// A package whose modules are layered.
pub struct Package {
    /// The crate's name in paths (`gaitwave`, `gaitwave_web`).
    pub name: &'static str,
    /// Its `src` folder, relative to the repository root.
    pub src: &'static str,
    /// Its top-level modules by layer, lowest first; `lib` is the crate root.
    pub layers: &'static [&'static [&'static str]],
    /// A crate below every module of this one (the core, for the web package).
    pub below: Option<&'static str>,
}

/// The core's layers, lowest first: a module may name modules of lower layers only (never
/// its own layer's: modules of one layer are peers that do not know each other).
pub const CORE: Package = Package {
    name: "gaitwave",
    src: "crate/core/src",
    layers: &[
        &["error", "lanes", "sort", "fft"],
        &["limits", "chains", "resample", "spectrum"],
        &["track", "settings"],
        &["parse"],
        &["kinematics", "gait"],
        &["condition"],
        &["model"],
        &["harmonics", "synthesis", "blend", "validation"],
        &["rig"],
        &["retarget", "link", "analysis"],
        &["pipeline"],
        &["export", "plot", "study"],
        &["lib"],
    ],
    below: None,
};

/// The web package's layers, lowest first, all above the core.
pub const WEB: Package = Package {
    name: "gaitwave_web",
    src: "crate/web/src",
    layers: &[&["wire"], &["summary"], &["session"], &["wasm"], &["lib"]],
    below: Some("gaitwave"),
};

/// One module naming another.
#[derive(Debug, Clone)]
pub struct Edge {
    /// The file where the path is written.
    pub from_file: PathBuf,
    /// The module it is written in.
    pub from: ModPath,
    /// The module that defines what it names (`None`: the crate below).
    pub to: Option<ModPath>,
    /// The file of that module.
    pub to_file: Option<PathBuf>,
    /// The path as written.
    pub written: String,
    /// Its line.
    pub line: usize,
    /// How it is written.
    pub kind: Kind,
}

/// The module a top-level name stands for: its first segment, or `lib` for the root.
fn top(module: &[String]) -> &str {
    module.first().map_or("lib", String::as_str)
}

/// The module that defines the item at `path` (absolute, without `crate`), following
/// re-exports; the deepest module on the path when the item is unknown.
fn resolve(src: &CrateSource, reexports: &ReExports, path: &[String], depth: usize) -> ModPath {
    let mut cur: ModPath = Vec::new();
    for (i, seg) in path.iter().enumerate() {
        let Some(module) = src.modules.get(&cur) else {
            return cur;
        };
        if module.children.contains(seg) {
            cur.push(seg.clone());
            continue;
        }
        if let Some(home) = src.exported_macros.get(seg).filter(|_| cur.is_empty()) {
            return home.clone();
        }
        if depth < 16 {
            let rest = &path[i + 1..];
            if let Some(target) = reexports.named.get(&(cur.clone(), seg.clone())) {
                let mut p = target.clone();
                p.extend_from_slice(rest);
                return resolve(src, reexports, &p, depth + 1);
            }
            if !module.defines.contains(seg) {
                for glob in reexports.globs.get(&cur).into_iter().flatten() {
                    let mut p = glob.clone();
                    p.extend_from_slice(&path[i..]);
                    let found = resolve(src, reexports, &p, depth + 1);
                    if found != *glob {
                        return found;
                    }
                }
            }
        }
        return cur;
    }
    cur
}

/// The `pub use` items of each module: by (module, name) the absolute path named, and the
/// modules whose every item is re-exported (`pub use x::*`).
#[derive(Default)]
struct ReExports {
    named: BTreeMap<(ModPath, String), Vec<String>>,
    globs: BTreeMap<ModPath, Vec<Vec<String>>>,
}

/// `segments` as written in `scope`, made absolute (without `crate`), or `None` when they do
/// not start in this crate (std, a dependency, a local name, the crate below).
fn absolute(src: &CrateSource, scope: &ModPath, segments: &[String]) -> Option<Vec<String>> {
    let first = segments.first()?;
    match first.as_str() {
        "crate" => Some(segments[1..].to_vec()),
        "self" => Some(scope.iter().chain(&segments[1..]).cloned().collect()),
        "super" => {
            let ups = segments.iter().take_while(|s| *s == "super").count();
            let base = scope.len().checked_sub(ups)?;
            Some(
                scope[..base]
                    .iter()
                    .chain(&segments[ups..])
                    .cloned()
                    .collect(),
            )
        }
        _ if src.modules.get(scope)?.children.contains(first) => {
            Some(scope.iter().chain(segments).cloned().collect())
        }
        _ => None,
    }
}

/// A package's modules, and every edge from one of its modules to another module (of it or
/// of the crate below).
///
/// # Errors
///
/// A file that cannot be read, or a declared module without its file.
pub fn edges(root: &Path, package: &Package) -> Result<(CrateSource, Vec<Edge>), String> {
    let mut src = CrateSource::default();
    read_module(
        root,
        &Path::new(package.src).join("lib.rs"),
        Vec::new(),
        &mut src,
    )?;
    let mut reexports = ReExports::default();
    for named in src.named.iter().filter(|n| n.kind == Kind::ReExport) {
        let Some(abs) = absolute(&src, &named.scope, &named.segments) else {
            continue;
        };
        if abs.last().is_some_and(|s| s == "*") {
            let module = abs[..abs.len() - 1].to_vec();
            reexports
                .globs
                .entry(named.scope.clone())
                .or_default()
                .push(module);
        } else if let Some(alias) = &named.alias {
            reexports
                .named
                .insert((named.scope.clone(), alias.clone()), abs);
        }
    }
    let mut out = Vec::new();
    for named in &src.named {
        let from_file = src.modules[&named.scope].file.clone();
        let written = named.segments.join("::");
        let (to, to_file) = if package.below.is_some_and(|b| named.segments[0] == b) {
            (None, None)
        } else {
            let Some(abs) = absolute(&src, &named.scope, &named.segments) else {
                continue;
            };
            let abs: Vec<String> = abs.into_iter().filter(|s| s != "*").collect();
            let to = resolve(&src, &reexports, &abs, 0);
            let file = src.modules[&to].file.clone();
            (Some(to), Some(file))
        };
        out.push(Edge {
            from_file,
            from: named.scope.clone(),
            to,
            to_file,
            written,
            line: named.line,
            kind: named.kind,
        });
    }
    Ok((src, out))
}

/// Everything wrong with a package's layering: an edge to the same or a higher layer, a
/// top-level module in no layer (or a layer naming a module that is gone), a file that is
/// no module, and every circle of imports between files of one folder.
///
/// # Errors
///
/// As [`edges`].
pub fn problems(root: &Path, package: &Package) -> Result<Vec<String>, String> {
    let (src, edges) = edges(root, package)?;
    let mut out = Vec::new();
    let layer_of = |name: &str| package.layers.iter().position(|l| l.contains(&name));
    let tops: BTreeSet<&str> = src.modules.keys().map(|m| top(m)).collect();
    for name in &tops {
        if layer_of(name).is_none() {
            out.push(format!(
                "{}: module `{name}` is in no layer (add it to the table in xtask/src/layers/mod.rs)",
                package.src
            ));
        }
    }
    for name in package.layers.iter().flat_map(|l| l.iter()) {
        if !tops.contains(name) {
            out.push(format!(
                "{}: the layer table names `{name}`, which is no module",
                package.src
            ));
        }
    }
    let mut read: BTreeSet<PathBuf> = src.modules.values().map(|m| m.file.clone()).collect();
    read.extend(src.test_files.iter().cloned());
    for file in rust_files(root, Path::new(package.src))? {
        // Files below a test module (`tests/` beside `x.rs`) are its submodules.
        let under_test = src
            .test_files
            .iter()
            .any(|t| file.starts_with(t.with_extension("")));
        if !read.contains(&file) && !under_test {
            out.push(format!(
                "{}: no module of the crate reads this file",
                file.display()
            ));
        }
    }
    for edge in &edges {
        let Some(to) = &edge.to else {
            continue;
        };
        let (from_top, to_top) = (top(&edge.from), top(to));
        if from_top == to_top {
            continue;
        }
        let (Some(a), Some(b)) = (layer_of(from_top), layer_of(to_top)) else {
            continue;
        };
        if b >= a {
            let how = if b == a {
                "the same layer"
            } else {
                "a higher layer"
            };
            out.push(format!(
                "{}:{}: `{}` in `{from_top}` (layer {a}) names `{to_top}`, {how} ({b})",
                edge.from_file.display(),
                edge.line,
                edge.written,
            ));
        }
    }
    out.extend(file_cycles(&edges));
    Ok(out)
}

/// Every circle of imports between files of one top-level folder, as its files and the edges
/// that close it. Two kinds of edge are left out: a `pub use` (no import: the item is only
/// passed on), and a file naming an item of its own parent or another ancestor module (what
/// Rust's privacy is made for: `parse/dlc.rs` using `parse`'s `check_row_widths`, which
/// `parse/mod.rs`, dispatching to `dlc::read`, shares with its other readers). What is left
/// is a file naming a sibling, a child or a cousin, and a circle of those is a real knot.
fn file_cycles(edges: &[Edge]) -> Vec<String> {
    let mut graph: BTreeMap<&Path, BTreeMap<&Path, &Edge>> = BTreeMap::new();
    for edge in edges {
        let (Some(to), Some(to_file)) = (&edge.to, &edge.to_file) else {
            continue;
        };
        if edge.kind == Kind::ReExport
            || edge.from.is_empty()
            || top(&edge.from) != top(to)
            || edge.from_file == *to_file
            || edge.from.starts_with(to)
        {
            continue;
        }
        graph
            .entry(&edge.from_file)
            .or_default()
            .entry(to_file)
            .or_insert(edge);
    }
    let mut out = Vec::new();
    let mut reported: BTreeSet<BTreeSet<&Path>> = BTreeSet::new();
    for &start in graph.keys() {
        // The shortest way back to `start` (breadth first), if any.
        let mut came_from: BTreeMap<&Path, &Path> = BTreeMap::new();
        let mut queue = std::collections::VecDeque::from([start]);
        let mut closed = None;
        while let Some(node) = queue.pop_front() {
            for &next in graph.get(node).map(|m| m.keys()).into_iter().flatten() {
                if next == start {
                    closed = Some(node);
                    break;
                }
                if !came_from.contains_key(next) {
                    came_from.insert(next, node);
                    queue.push_back(next);
                }
            }
            if closed.is_some() {
                break;
            }
        }
        let Some(last) = closed else {
            continue;
        };
        let mut path = vec![last];
        while let Some(&prev) = came_from.get(path.last().unwrap()) {
            path.push(prev);
        }
        path.reverse();
        let members: BTreeSet<&Path> = path.iter().copied().collect();
        if !reported.insert(members) {
            continue;
        }
        let mut text = String::from("a circle of imports:");
        for (i, &from) in path.iter().enumerate() {
            let to = path.get(i + 1).copied().unwrap_or(start);
            let edge = graph[from][to];
            text += &format!(
                "\n  {}:{} `{}` -> {}",
                from.display(),
                edge.line,
                edge.written,
                to.display()
            );
        }
        out.push(text);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tools::repo_root;

    #[test]
    fn no_module_names_a_module_of_its_layer_or_above_and_no_folder_has_a_circle() {
        let root = repo_root();
        let mut all = Vec::new();
        for package in [CORE, WEB] {
            all.extend(problems(&root, &package).unwrap());
        }
        assert!(
            all.is_empty(),
            "{} layering problems:\n{}",
            all.len(),
            all.join("\n")
        );
    }

    /// The check finds what it is for, on a copy of a few core files with one upward arrow.
    #[test]
    fn an_arrow_up_is_reported() {
        let dir = std::env::temp_dir().join(format!("gaitwave-layers-{}", std::process::id()));
        let src = dir.join("src");
        std::fs::create_dir_all(src.join("plot")).unwrap();
        let write = |p: &str, s: &str| std::fs::write(src.join(p), s).unwrap();
        write(
            "lib.rs",
            "pub mod low;\npub mod high;\npub mod plot;\npub use low::Low;\n",
        );
        // `crate::Low` is the root's re-export of low's item; `high` is above `low`.
        write("low.rs", "pub struct Low;\npub fn f() { crate::high::g(); }\n#[cfg(test)]\nmod tests { use crate::plot::a; }\n");
        write("high.rs", "use crate::Low;\npub fn g() {}\n");
        write("plot/mod.rs", "pub mod a;\npub mod b;\n");
        write("plot/a.rs", "use super::b::B;\npub struct A;\n");
        write(
            "plot/b.rs",
            "pub struct B;\nfn f(_: crate::plot::a::A) {}\n",
        );
        let package = Package {
            name: "t",
            src: "src",
            layers: &[&["low"], &["high"], &["plot"], &["lib"]],
            below: None,
        };
        let found = problems(&dir, &package).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(found.len(), 2, "{found:#?}");
        assert!(
            found[0].starts_with("src/low.rs:2: `crate::high::g` in `low` (layer 0) names `high`"),
            "{}",
            found[0]
        );
        assert!(found[1].starts_with("a circle of imports:"), "{}", found[1]);
        assert!(found[1].contains("src/plot/a.rs:1 `super::b::B` -> src/plot/b.rs"));
        assert!(found[1].contains("src/plot/b.rs:2 `crate::plot::a::A` -> src/plot/a.rs"));
    }

    /// Prints every edge between top-level modules with a count and an example, for choosing
    /// a new module's layer (`cargo test -p xtask print_module_graph -- --ignored --nocapture`).
    #[test]
    #[ignore = "prints the graph; asserts nothing"]
    fn print_module_graph() {
        let root = repo_root();
        for package in [CORE, WEB] {
            let (_, edges) = edges(&root, &package).unwrap();
            let mut tally: BTreeMap<(String, String), (usize, String)> = BTreeMap::new();
            for e in &edges {
                let to =
                    e.to.as_ref()
                        .map_or(package.below.unwrap_or("?"), |t| top(t));
                if top(&e.from) == to {
                    continue;
                }
                let entry = tally
                    .entry((top(&e.from).to_string(), to.to_string()))
                    .or_insert((
                        0,
                        format!("{}:{} {}", e.from_file.display(), e.line, e.written),
                    ));
                entry.0 += 1;
            }
            println!("{}:", package.name);
            for ((from, to), (n, example)) in tally {
                println!("  {from} -> {to}: {n} ({example})");
            }
        }
    }
}
