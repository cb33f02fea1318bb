//! The module boundaries the build checks: every `crate::` (and `super::` reaching the crate
//! root) path in `src`, outside test modules and comments, is an edge from its file's top-level
//! module to another; the edges must be exactly those ARCHITECTURE.md's "Module dependencies"
//! table lists (none missing from the table, none in it that the code lacks), and the table
//! must have no cycle.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Source text with comments, string and character literals blanked and `#[cfg(test)]`
/// modules removed, so only code is left to scan.
fn code_of(text: &str) -> String {
    let bytes: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let next = bytes.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < bytes.len() && bytes[i] != '\n' {
                i += 1;
            }
            continue;
        }
        if c == '"' {
            i += 1;
            while i < bytes.len() && bytes[i] != '"' {
                if bytes[i] == '\\' {
                    i += 1;
                }
                i += 1;
            }
            i += 1;
            out.push_str("\"\"");
            continue;
        }
        if c == '\'' && bytes.get(i + 2) == Some(&'\'') {
            out.push_str("' '");
            i += 3;
            continue;
        }
        if c == '\'' && next == Some('\\') {
            // '\n', '\u{..}': skip to the closing quote.
            i += 2;
            while i < bytes.len() && bytes[i] != '\'' {
                i += 1;
            }
            i += 1;
            out.push_str("' '");
            continue;
        }
        out.push(c);
        i += 1;
    }
    strip_test_modules(&out)
}

/// `#[cfg(test)] mod NAME { … }` removed (braces balanced; literals are already blank).
fn strip_test_modules(code: &str) -> String {
    let mut out = String::new();
    let mut rest = code;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let after = &rest[at + "#[cfg(test)]".len()..];
        let trimmed = after.trim_start();
        if !trimmed.starts_with("mod ") {
            rest = after;
            continue;
        }
        let Some(open) = after.find('{') else {
            return out;
        };
        let mut depth = 0usize;
        let mut end = after.len();
        for (k, ch) in after[open..].char_indices() {
            match ch {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + k + 1;
                        break;
                    }
                }
                _ => {}
            }
        }
        rest = &after[end..];
    }
    out.push_str(rest);
    out
}

/// The module path of a source file: `src/io/design_file/read.rs` → `[io, design_file, read]`,
/// a `mod.rs` its folder's.
fn module_path(file: &Path) -> Vec<String> {
    let rel = file.strip_prefix("src").expect("under src");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts
}

/// The top-level modules a file's code names, other than its own.
fn edges_of(file: &Path, code: &str) -> BTreeSet<String> {
    let module = module_path(file);
    let own = module[0].clone();
    let mut out = BTreeSet::new();
    let word = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    for (at, _) in code.match_indices("crate::") {
        let before = code[..at].chars().next_back();
        if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_' || c == '$') {
            continue;
        }
        out.insert(word(&code[at + "crate::".len()..]));
    }
    // `super::…` chains that climb to the crate root name a top-level module too.
    for (at, _) in code.match_indices("super::") {
        let before = code[..at].chars().next_back();
        if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_' || c == ':') {
            continue;
        }
        let mut rest = &code[at..];
        let mut ups = 0;
        while let Some(r) = rest.strip_prefix("super::") {
            ups += 1;
            rest = r;
        }
        if ups == module.len() {
            out.insert(word(rest));
        }
    }
    out.remove(&own);
    out.remove("");
    out
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("reads src") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code's edges: top-level module → the modules it uses.
fn code_edges() -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(Path::new("src"), &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in files {
        let module = module_path(&file);
        if module.len() == 1 && (module[0] == "lib" || module[0] == "main") {
            continue;
        }
        let text = std::fs::read_to_string(&file).expect("reads");
        let edges = edges_of(&file, &code_of(&text));
        graph.entry(module[0].clone()).or_default().extend(edges);
    }
    graph
}

/// A table of ARCHITECTURE.md: `| \`module\` | a, b, c |` rows under the heading `heading`
/// (to the next heading of any level).
fn documented_edges(heading: &str) -> BTreeMap<String, BTreeSet<String>> {
    let text = std::fs::read_to_string("ARCHITECTURE.md").expect("ARCHITECTURE.md");
    let section = text
        .split(heading)
        .nth(1)
        .unwrap_or_else(|| panic!("a section {heading:?}"));
    let section = section.split("\n#").next().unwrap_or(section);
    let mut graph = BTreeMap::new();
    for line in section.lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells.len() < 4 || !cells[1].starts_with('`') {
            continue;
        }
        let module = cells[1].trim_matches('`').to_owned();
        let uses: BTreeSet<String> = cells[2]
            .split(',')
            .map(|u| u.trim().trim_matches('`').to_owned())
            .filter(|u| !u.is_empty() && u != "—")
            .collect();
        graph.insert(module, uses);
    }
    graph
}

/// Inside `src/PARENT/`: each file's module → the sibling modules its code names
/// (`super::sibling` one level up, or `crate::PARENT::sibling`); `mod.rs` declares them all and
/// is left out.
fn code_edges_within(parent: &str) -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(&Path::new("src").join(parent), &mut files);
    let word = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in files {
        let module = module_path(&file);
        if module.len() != 2 {
            continue;
        }
        let code = code_of(&std::fs::read_to_string(&file).expect("reads"));
        let mut uses = BTreeSet::new();
        for (at, _) in code.match_indices("super::") {
            let before = code[..at].chars().next_back();
            if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_' || c == ':') {
                continue;
            }
            let rest = &code[at + "super::".len()..];
            if !rest.starts_with("super::") {
                uses.insert(word(rest));
            }
        }
        let absolute = format!("crate::{parent}::");
        for (at, _) in code.match_indices(&absolute) {
            uses.insert(word(&code[at + absolute.len()..]));
        }
        uses.remove(&module[1]);
        uses.remove("");
        graph.entry(module[1].clone()).or_default().extend(uses);
    }
    graph
}

/// The code's graph against the document's, both ways, and the document's has no cycle.
fn check(
    code: &BTreeMap<String, BTreeSet<String>>,
    documented: &BTreeMap<String, BTreeSet<String>>,
) {
    let mut problems = Vec::new();
    for (module, uses) in code {
        let Some(allowed) = documented.get(module) else {
            problems.push(format!("`{module}` is not in the table"));
            continue;
        };
        for u in uses.difference(allowed) {
            problems.push(format!("{module} → {u} is in the code, not in the table"));
        }
        for u in allowed.difference(uses) {
            problems.push(format!("{module} → {u} is in the table, not in the code"));
        }
    }
    for module in documented.keys() {
        if !code.contains_key(module) {
            problems.push(format!("`{module}` is in the table but not in src"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    // No cycle: a depth-first walk never meets a module on its own path.
    fn visit<'a>(
        m: &'a str,
        graph: &'a BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<&'a str>,
        done: &mut BTreeSet<&'a str>,
    ) -> Result<(), String> {
        if let Some(k) = path.iter().position(|p| *p == m) {
            return Err(format!("cycle: {} → {m}", path[k..].join(" → ")));
        }
        if done.contains(m) {
            return Ok(());
        }
        path.push(m);
        for next in graph.get(m).into_iter().flatten() {
            visit(next, graph, path, done)?;
        }
        path.pop();
        done.insert(m);
        Ok(())
    }
    let mut done = BTreeSet::new();
    for m in documented.keys() {
        visit(m, documented, &mut Vec::new(), &mut done).unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn every_module_uses_exactly_what_architecture_md_says_and_nothing_cycles() {
    check(&code_edges(), &documented_edges("## Module dependencies"));
}

#[test]
fn inside_kinematics_every_file_uses_exactly_what_architecture_md_says_and_nothing_cycles() {
    check(
        &code_edges_within("kinematics"),
        &documented_edges("### Inside `kinematics`"),
    );
}

#[test]
fn the_scanner_sees_code_and_not_comments_strings_or_tests() {
    let code = code_of(
        "use crate::a::X; // crate::b\nlet s = \"crate::c\";\n#[cfg(test)]\nmod tests { use crate::d; fn f() { if x { } } }\nfn g() { super::e::h(); }\n",
    );
    let edges = edges_of(Path::new("src/m.rs"), &code);
    assert_eq!(
        edges,
        ["a", "e"]
            .iter()
            .map(|s| s.to_string())
            .collect::<BTreeSet<_>>()
    );
    // From a file two levels down, `super::super::` is the top module itself, not the crate.
    let nested = edges_of(Path::new("src/io/x/y.rs"), "super::super::number::f()");
    assert!(nested.is_empty(), "{nested:?}");
    let climbs = edges_of(Path::new("src/io/y.rs"), "super::super::units::f()");
    assert!(climbs.contains("units"));
}
