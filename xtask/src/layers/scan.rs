//! Reading a crate's module tree and the paths each module names, from its source text.
//!
//! A small lexer (identifiers, `::`, punctuation; comments, strings and character literals
//! dropped) is enough: the layering check needs which module names which, not types. Test
//! code (`#[cfg(test)]`, `#[cfg(any(test, ...))]`) is left out: a test may build its fixture
//! with a higher layer (the pipeline) without the module depending on it.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module path inside a crate, the root being empty (`["plot", "charts"]`).
pub type ModPath = Vec<String>;

/// One token of Rust source.
#[derive(Debug, Clone, PartialEq)]
enum Tok {
    /// An identifier or keyword (raw identifiers without their `r#`).
    Ident(String),
    /// `::`.
    PathSep,
    /// Any other punctuation character (numbers and literals are dropped).
    Punct(char),
}

/// A token with its 1-based line.
#[derive(Debug, Clone)]
struct Token {
    tok: Tok,
    line: usize,
}

/// The tokens of `src`, without comments, strings, character literals, lifetimes or numbers.
fn lex(src: &str) -> Vec<Token> {
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    let ident_char = |c: char| c.is_alphanumeric() || c == '_';
    // Skips a string body from just after its opening quote; `hashes` for raw strings.
    let skip_string = |i: &mut usize, line: &mut usize, raw: bool, hashes: usize| {
        while *i < chars.len() {
            let c = chars[*i];
            if c == '\n' {
                *line += 1;
            }
            if !raw && c == '\\' {
                *i += 2;
                continue;
            }
            *i += 1;
            if c == '"'
                && chars[*i..]
                    .iter()
                    .take(hashes)
                    .filter(|&&h| h == '#')
                    .count()
                    == hashes
            {
                *i += hashes;
                return;
            }
        }
    };
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        match c {
            '\n' => {
                line += 1;
                i += 1;
            }
            c if c.is_whitespace() => i += 1,
            '/' if next == Some('/') => {
                while i < chars.len() && chars[i] != '\n' {
                    i += 1;
                }
            }
            '/' if next == Some('*') => {
                // Block comments nest in Rust.
                let mut depth = 0;
                while i < chars.len() {
                    if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                        depth += 1;
                        i += 2;
                    } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        if chars[i] == '\n' {
                            line += 1;
                        }
                        i += 1;
                    }
                }
            }
            '"' => {
                i += 1;
                skip_string(&mut i, &mut line, false, 0);
            }
            '\'' => {
                // A character literal ('a', '\n', '\u{..}') or a lifetime ('a, 'static).
                if next == Some('\\') {
                    i += 2;
                    while i < chars.len() && chars[i] != '\'' {
                        i += 1;
                    }
                    i += 1;
                } else if chars.get(i + 2) == Some(&'\'') {
                    i += 3;
                } else {
                    i += 1;
                    while i < chars.len() && ident_char(chars[i]) {
                        i += 1;
                    }
                }
            }
            c if c.is_ascii_digit() => {
                while i < chars.len() && (ident_char(chars[i]) || chars[i] == '.') {
                    // `1..n` is a range, not a number's dot.
                    if chars[i] == '.' && chars.get(i + 1) == Some(&'.') {
                        break;
                    }
                    i += 1;
                }
            }
            c if ident_char(c) => {
                let start = i;
                while i < chars.len() && ident_char(chars[i]) {
                    i += 1;
                }
                let word: String = chars[start..i].iter().collect();
                let quote = chars.get(i).copied();
                let raw_prefix = matches!(word.as_str(), "r" | "br" | "cr");
                if matches!(word.as_str(), "b" | "c") && quote == Some('"') {
                    i += 1;
                    skip_string(&mut i, &mut line, false, 0);
                } else if word == "b" && quote == Some('\'') {
                    i += 1;
                    while i < chars.len() && chars[i] != '\'' {
                        i += if chars[i] == '\\' { 2 } else { 1 };
                    }
                    i += 1;
                } else if raw_prefix && (quote == Some('"') || quote == Some('#')) {
                    let hashes = chars[i..].iter().take_while(|&&h| h == '#').count();
                    if word == "r" && chars.get(i + hashes) != Some(&'"') {
                        // `r#ident`, a raw identifier.
                        i += 1;
                        let start = i;
                        while i < chars.len() && ident_char(chars[i]) {
                            i += 1;
                        }
                        let ident = chars[start..i].iter().collect();
                        out.push(Token {
                            tok: Tok::Ident(ident),
                            line,
                        });
                    } else {
                        i += hashes + 1;
                        skip_string(&mut i, &mut line, true, hashes);
                    }
                } else {
                    out.push(Token {
                        tok: Tok::Ident(word),
                        line,
                    });
                }
            }
            ':' if next == Some(':') => {
                out.push(Token {
                    tok: Tok::PathSep,
                    line,
                });
                i += 2;
            }
            c => {
                out.push(Token {
                    tok: Tok::Punct(c),
                    line,
                });
                i += 1;
            }
        }
    }
    out
}

/// How a path is written where it is named.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// In a `use` item that is not `pub` (nor `pub(...)`).
    Use,
    /// In a `pub use` (or `pub(crate) use`): a re-export.
    ReExport,
    /// In code: a type, a call, a macro argument.
    Code,
}

/// A path named in a module, as written (before any resolution).
#[derive(Debug, Clone)]
pub struct Named {
    /// The module it is named in.
    pub scope: ModPath,
    /// Its segments (`["crate", "plot", "fmt_num"]`, `["super", "raw", "draw"]`); a glob
    /// `use` ends in `*`.
    pub segments: Vec<String>,
    /// The name a `use` binds it to (its last segment, or the `as` name).
    pub alias: Option<String>,
    /// How it is written.
    pub kind: Kind,
    /// The line, for the report.
    pub line: usize,
}

/// A module: where it is written, what it declares and names.
#[derive(Debug, Default)]
pub struct Module {
    /// The file holding it, relative to the repository root.
    pub file: PathBuf,
    /// Its child modules outside test code (`mod x;` and `mod x { .. }`).
    pub children: BTreeSet<String>,
    /// Items it defines (functions, types, constants, macros), by name.
    pub defines: BTreeSet<String>,
}

/// A crate's modules outside test code and every path they name.
#[derive(Debug, Default)]
pub struct CrateSource {
    /// Every module, by path (the root is `[]`).
    pub modules: BTreeMap<ModPath, Module>,
    /// Every path named outside test code, in source order.
    pub named: Vec<Named>,
    /// Files of test modules (`#[cfg(test)] mod tests;`), which are not read.
    pub test_files: BTreeSet<PathBuf>,
    /// `#[macro_export]` macros, which sit at the crate root (`crate::name!`), by the module
    /// that defines them.
    pub exported_macros: BTreeMap<String, ModPath>,
}

/// Whether an attribute's tokens (inside `#[..]`) are a `cfg` that holds only under test:
/// `cfg(test)`, `cfg(any(test, feature = "testing"))`; not `cfg(not(test))`.
fn is_test_cfg(attr: &[Token]) -> bool {
    let idents: Vec<&str> = attr
        .iter()
        .filter_map(|t| match &t.tok {
            Tok::Ident(s) => Some(s.as_str()),
            _ => None,
        })
        .collect();
    idents.first() == Some(&"cfg") && idents.contains(&"test") && !idents.contains(&"not")
}

/// The index just past the bracket group opening at `open` (`(`, `[` or `{`).
fn skip_group(toks: &[Token], open: usize) -> usize {
    let mut depth = 0usize;
    let mut i = open;
    while i < toks.len() {
        match toks[i].tok {
            Tok::Punct('(' | '[' | '{') => depth += 1,
            Tok::Punct(')' | ']' | '}') => {
                depth -= 1;
                if depth == 0 {
                    return i + 1;
                }
            }
            _ => {}
        }
        i += 1;
    }
    toks.len()
}

/// The index just past the item starting at `start`: its `;` at depth 0, or its body `{..}`.
fn skip_item(toks: &[Token], start: usize) -> usize {
    let mut i = start;
    while i < toks.len() {
        match toks[i].tok {
            Tok::Punct(';') => return i + 1,
            Tok::Punct('{') => {
                let end = skip_group(toks, i);
                // `use a::{b, c};` goes on to its `;`.
                return match toks.get(end).map(|t| &t.tok) {
                    Some(Tok::Punct(';')) => end + 1,
                    _ => end,
                };
            }
            Tok::Punct('(' | '[') => i = skip_group(toks, i),
            _ => i += 1,
        }
    }
    toks.len()
}

/// The identifier at `i`, if that token is one.
fn ident(toks: &[Token], i: usize) -> Option<&str> {
    match toks.get(i).map(|t| &t.tok) {
        Some(Tok::Ident(s)) => Some(s),
        _ => None,
    }
}

/// Whether the token at `i` is the punctuation `c`.
fn punct(toks: &[Token], i: usize, c: char) -> bool {
    toks.get(i).map(|t| &t.tok) == Some(&Tok::Punct(c))
}

/// One path of a use tree and the name it binds (`None` for a glob).
type UsePath = (Vec<String>, Option<String>);

/// The paths of the use tree starting at `i`, each with its alias, and the index past it.
fn use_tree(toks: &[Token], mut i: usize, prefix: &[String]) -> (Vec<UsePath>, usize) {
    let mut path = prefix.to_vec();
    if toks.get(i).map(|t| &t.tok) == Some(&Tok::PathSep) {
        i += 1;
    }
    loop {
        if punct(toks, i, '{') {
            let mut out = Vec::new();
            i += 1;
            while i < toks.len() && !punct(toks, i, '}') {
                let (mut inner, end) = use_tree(toks, i, &path);
                out.append(&mut inner);
                i = end;
                if punct(toks, i, ',') {
                    i += 1;
                }
            }
            return (out, i + 1);
        }
        if punct(toks, i, '*') {
            path.push("*".into());
            return (vec![(path, None)], i + 1);
        }
        let Some(seg) = ident(toks, i) else {
            return (Vec::new(), i);
        };
        path.push(seg.to_string());
        i += 1;
        if toks.get(i).map(|t| &t.tok) == Some(&Tok::PathSep) {
            i += 1;
            continue;
        }
        let mut alias = path.last().cloned();
        if ident(toks, i) == Some("as") {
            alias = ident(toks, i + 1).map(str::to_string);
            i += 2;
        }
        if alias.as_deref() == Some("self") {
            // `use a::b::{self}` binds `b`.
            path.pop();
            alias = path.last().cloned();
        }
        return (vec![(path, alias)], i);
    }
}

/// Keywords that open an item whose name follows.
const ITEM_KEYWORDS: [&str; 8] = [
    "fn", "struct", "enum", "trait", "type", "const", "static", "union",
];

/// Reads the module in `file` (at `module`) and, through its `mod x;` declarations, every
/// module below it.
///
/// # Errors
///
/// A declared module whose file is missing, or a file that cannot be read.
pub fn read_module(
    root: &Path,
    file: &Path,
    module: ModPath,
    out: &mut CrateSource,
) -> Result<(), String> {
    let text = std::fs::read_to_string(root.join(file))
        .map_err(|e| format!("cannot read {}: {e}", file.display()))?;
    let toks = lex(&text);
    // Where a `mod x;` of this file looks for x: beside lib.rs / mod.rs, else in a folder
    // named after the file.
    let dir = {
        let parent = file.parent().unwrap_or(Path::new(""));
        let stem = file.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        if matches!(stem, "lib" | "mod" | "main") {
            parent.to_path_buf()
        } else {
            parent.join(stem)
        }
    };
    // Inline modules open here: (the brace depth inside them, their name).
    let mut scopes: Vec<(usize, String)> = Vec::new();
    let mut depth = 0usize;
    let mut public = false;
    let mut i = 0;
    let scope_path = |scopes: &[(usize, String)]| {
        let mut p = module.clone();
        p.extend(scopes.iter().map(|(_, n)| n.clone()));
        p
    };
    out.modules.entry(module.clone()).or_default().file = file.to_path_buf();
    while i < toks.len() {
        let line = toks[i].line;
        match &toks[i].tok {
            Tok::Punct('#') => {
                let inner = punct(&toks, i + 1, '!');
                let open = if inner { i + 2 } else { i + 1 };
                if !punct(&toks, open, '[') {
                    i += 1;
                    continue;
                }
                let end = skip_group(&toks, open);
                if is_test_cfg(&toks[open + 1..end.saturating_sub(1)]) {
                    if inner {
                        // `#![cfg(test)]`: the whole file is test code.
                        return Ok(());
                    }
                    let mut item = end;
                    // Further attributes of the same item.
                    while punct(&toks, item, '#') && punct(&toks, item + 1, '[') {
                        item = skip_group(&toks, item + 1);
                    }
                    let words: Vec<&str> =
                        (item..item + 6).filter_map(|j| ident(&toks, j)).collect();
                    if let Some(pos) = words.iter().position(|w| *w == "mod") {
                        if let Some(name) = words.get(pos + 1) {
                            for candidate in [
                                dir.join(format!("{name}.rs")),
                                dir.join(name).join("mod.rs"),
                            ] {
                                if root.join(&candidate).exists() {
                                    out.test_files.insert(candidate);
                                }
                            }
                        }
                    }
                    i = skip_item(&toks, item);
                } else {
                    i = end;
                }
                continue;
            }
            Tok::Punct('{') => depth += 1,
            Tok::Punct('}') => {
                if scopes.last().is_some_and(|(d, _)| *d == depth) {
                    scopes.pop();
                }
                depth = depth.saturating_sub(1);
            }
            Tok::Punct(';') => public = false,
            Tok::Ident(word) if word == "pub" => {
                public = true;
                i += 1;
                if punct(&toks, i, '(') {
                    i = skip_group(&toks, i);
                }
                continue;
            }
            Tok::Ident(word) if word == "mod" => {
                if let Some(name) = ident(&toks, i + 1) {
                    let here = scope_path(&scopes);
                    out.modules
                        .entry(here.clone())
                        .or_default()
                        .children
                        .insert(name.to_string());
                    let mut child = here;
                    child.push(name.to_string());
                    if punct(&toks, i + 2, ';') {
                        if !scopes.is_empty() {
                            return Err(format!(
                                "{}:{line}: `mod {name};` inside an inline module is not read",
                                file.display()
                            ));
                        }
                        let a = dir.join(format!("{name}.rs"));
                        let b = dir.join(name).join("mod.rs");
                        let found = if root.join(&a).exists() { a } else { b };
                        if !root.join(&found).exists() {
                            return Err(format!(
                                "{}:{line}: no file for `mod {name};`",
                                file.display()
                            ));
                        }
                        read_module(root, &found, child, out)?;
                        i += 3;
                        public = false;
                        continue;
                    }
                    if punct(&toks, i + 2, '{') {
                        out.modules.entry(child).or_default().file = file.to_path_buf();
                        depth += 1;
                        scopes.push((depth, name.to_string()));
                        i += 3;
                        public = false;
                        continue;
                    }
                }
            }
            Tok::Ident(word) if word == "use" => {
                let (paths, end) = use_tree(&toks, i + 1, &[]);
                let kind = if public { Kind::ReExport } else { Kind::Use };
                for (segments, alias) in paths {
                    out.named.push(Named {
                        scope: scope_path(&scopes),
                        segments,
                        alias,
                        kind,
                        line,
                    });
                }
                i = end;
                public = false;
                continue;
            }
            Tok::Ident(word) if word == "macro_rules" && punct(&toks, i + 1, '!') => {
                if let Some(name) = ident(&toks, i + 2) {
                    let here = scope_path(&scopes);
                    let exported = i >= 4
                        && punct(&toks, i - 4, '#')
                        && punct(&toks, i - 3, '[')
                        && ident(&toks, i - 2) == Some("macro_export");
                    if exported {
                        out.exported_macros.insert(name.to_string(), here.clone());
                    }
                    out.modules
                        .entry(here)
                        .or_default()
                        .defines
                        .insert(name.to_string());
                }
            }
            Tok::Ident(word) if ITEM_KEYWORDS.contains(&word.as_str()) => {
                if let Some(name) = ident(&toks, i + 1) {
                    let here = scope_path(&scopes);
                    out.modules
                        .entry(here)
                        .or_default()
                        .defines
                        .insert(name.to_string());
                }
                public = false;
            }
            Tok::Ident(word) => {
                // A path in code: `a::b::c` (not the tail of a longer path).
                let after_sep = i > 0 && toks[i - 1].tok == Tok::PathSep;
                if !after_sep && toks.get(i + 1).map(|t| &t.tok) == Some(&Tok::PathSep) {
                    let mut segments = vec![word.clone()];
                    let mut j = i + 1;
                    while toks.get(j).map(|t| &t.tok) == Some(&Tok::PathSep) {
                        match ident(&toks, j + 1) {
                            Some(seg) => segments.push(seg.to_string()),
                            None => break,
                        }
                        j += 2;
                    }
                    out.named.push(Named {
                        scope: scope_path(&scopes),
                        segments,
                        alias: None,
                        kind: Kind::Code,
                        line,
                    });
                    i = j;
                    continue;
                }
                public = false;
            }
            _ => {}
        }
        i += 1;
    }
    Ok(())
}

/// Every `.rs` file under `dir`, relative to `root`, sorted.
///
/// # Errors
///
/// A folder that cannot be read.
pub fn rust_files(root: &Path, dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = std::fs::read_dir(root.join(&d))
            .map_err(|e| format!("cannot read {}: {e}", d.display()))?;
        for entry in entries {
            let entry = entry.map_err(|e| e.to_string())?;
            let path = d.join(entry.file_name());
            if entry.path().is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|x| x == "rs") {
                out.push(path);
            }
        }
    }
    out.sort();
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tokens of `src` as text.
    fn words(src: &str) -> Vec<String> {
        lex(src)
            .into_iter()
            .map(|t| match t.tok {
                Tok::Ident(s) => s,
                Tok::PathSep => "::".into(),
                Tok::Punct(c) => c.to_string(),
            })
            .collect()
    }

    #[test]
    fn the_lexer_drops_comments_strings_and_lifetimes() {
        let src = "a /* x /* y */ crate::z */ b // crate::q\n\"crate::s\\\"\" r#\"crate::\"t\"# \
                   'c' '\\n' 'a: &'a x b'x' br\"crate::u\" r#type 1.5 0..n";
        assert_eq!(words(src), ["a", "b", ":", "&", "x", "type", ".", ".", "n"]);
    }

    #[test]
    fn use_trees_expand_with_their_aliases() {
        let toks = lex("crate::{a::{self, B as C}, d::*, e};");
        let (paths, _) = use_tree(&toks, 0, &[]);
        let shown: Vec<(String, Option<String>)> =
            paths.into_iter().map(|(p, a)| (p.join("::"), a)).collect();
        assert_eq!(
            shown,
            [
                ("crate::a".to_string(), Some("a".to_string())),
                ("crate::a::B".into(), Some("C".into())),
                ("crate::d::*".into(), None),
                ("crate::e".into(), Some("e".into())),
            ]
        );
    }

    #[test]
    fn test_cfgs_are_told_apart() {
        let cfg = |s: &str| is_test_cfg(&lex(s));
        assert!(cfg("cfg(test)"));
        assert!(cfg("cfg(any(test, feature = \"testing\"))"));
        assert!(!cfg("cfg(not(test))"));
        assert!(!cfg("cfg(target_arch = \"wasm32\")"));
        assert!(!cfg("allow(dead_code)"));
    }
}
