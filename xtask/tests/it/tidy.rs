//! The house rules, checked on every source file of the repository (rust-analyzer's `tidy.rs`
//! is the model): no module import cycle at any level of any crate, no source file over
//! [`MAX_FILE_LINES`] lines and no function over [`MAX_FN_LINES`] lines, tests aside (a file's
//! tests start at its first `#[cfg(test)]`; files under `tests/` are tests).
//!
//! Imports are read from the code with comments and string literals blanked: every `use` tree
//! and every inline path that starts with `crate`, `super` or `self`, resolved to the deepest
//! module it names, through the `pub use` re-exports of the module it lands in (so
//! `crate::BifurcationError` is an import of `error`). Among the children of every module, an
//! import by anything inside child A of anything inside child B is an edge A → B; a cycle among
//! siblings fails. Imports of a module's own ancestors or descendants are the module tree itself
//! and do not count.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A source file longer than this before its tests does more than one thing.
const MAX_FILE_LINES: usize = 600;
/// A function longer than this (its signature to its closing brace) does more than one thing.
const MAX_FN_LINES: usize = 120;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The source folders of the repository's crates: `crates/*/src`, `xtask/src`, and `benches`
/// (each file a crate of its own, so no module tree to check there).
fn source_dirs() -> Vec<PathBuf> {
    let root = root();
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root.join("crates"))
        .expect("crates/ lists")
        .map(|entry| entry.expect("crates/ entry").path().join("src"))
        .filter(|src| src.is_dir())
        .collect();
    dirs.push(root.join("xtask/src"));
    dirs.push(root.join("benches"));
    dirs.sort();
    dirs
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            if path
                .file_name()
                .is_some_and(|n| n != "tests" && n != "target")
            {
                rust_files(&path, out);
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code with comments and the contents of string and character literals replaced by
/// spaces, line breaks kept (so braces and paths can be counted, lines numbered).
fn blank_comments_and_literals(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let blank = |ch: char| if ch == '\n' { '\n' } else { ' ' };
    let ident = |ch: char| ch.is_alphanumeric() || ch == '_';
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(c[i]));
                    i += 1;
                }
            }
        } else if (c[i] == 'r' || (c[i] == 'b' && next == Some('r')))
            && (i == 0 || !ident(c[i - 1]))
            && raw_string_hashes(&c, i + if c[i] == 'b' { 2 } else { 1 }).is_some()
        {
            let start = i + if c[i] == 'b' { 2 } else { 1 };
            let hashes = raw_string_hashes(&c, start).expect("checked");
            let body = start + hashes + 1;
            out.extend(std::iter::repeat_n(' ', body - i));
            i = body;
            while i < c.len() {
                if c[i] == '"' && (1..=hashes).all(|k| c.get(i + k) == Some(&'#')) {
                    out.extend(std::iter::repeat_n(' ', hashes + 1));
                    i += hashes + 1;
                    break;
                }
                out.push(blank(c[i]));
                i += 1;
            }
        } else if c[i] == '"' {
            out.push(' ');
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    out.push(' ');
                    i += 1;
                }
                if i < c.len() {
                    out.push(blank(c[i]));
                    i += 1;
                }
            }
            out.push(' ');
            i += 1;
        } else if c[i] == '\'' && is_char_literal(&c, i) {
            out.push(' ');
            i += 1;
            while i < c.len() && c[i] != '\'' {
                if c[i] == '\\' {
                    out.push(' ');
                    i += 1;
                }
                out.push(' ');
                i += 1;
            }
            out.push(' ');
            i += 1;
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// `Some(n)` where `c[at..]` is `n` hashes and a quote: the opening of a raw string.
fn raw_string_hashes(c: &[char], at: usize) -> Option<usize> {
    let hashes = c[at.min(c.len())..]
        .iter()
        .take_while(|&&ch| ch == '#')
        .count();
    (c.get(at + hashes) == Some(&'"')).then_some(hashes)
}

/// A quote at `i` opens a character literal (`'a'`, `'\n'`, `'{'`), not a lifetime (`'a`).
fn is_char_literal(c: &[char], i: usize) -> bool {
    match c.get(i + 1) {
        Some('\\') => true,
        Some(_) => c.get(i + 2) == Some(&'\''),
        None => false,
    }
}

/// The code before the file's tests: up to its first `#[cfg(test)]` line.
fn before_tests(code: &str) -> &str {
    let mut offset = 0;
    for line in code.split_inclusive('\n') {
        if line.trim_start().starts_with("#[cfg(test)]") {
            return &code[..offset];
        }
        offset += line.len();
    }
    code
}

#[derive(Debug, Clone, PartialEq)]
enum Token {
    Ident(String),
    Path,
    Open,
    Close,
    Comma,
    Semi,
    Other(char),
}

fn tokens(code: &str) -> Vec<(Token, usize)> {
    let c: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let mut line = 1;
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch.is_whitespace() {
            i += 1;
        } else if ch.is_alphabetic() || ch == '_' {
            let start = i;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            let word: String = c[start..i].iter().collect();
            out.push((
                Token::Ident(word.trim_start_matches("r#").to_string()),
                line,
            ));
        } else if ch == ':' && c.get(i + 1) == Some(&':') {
            out.push((Token::Path, line));
            i += 2;
        } else {
            let token = match ch {
                '{' => Token::Open,
                '}' => Token::Close,
                ',' => Token::Comma,
                ';' => Token::Semi,
                other => Token::Other(other),
            };
            out.push((token, line));
            i += 1;
        }
    }
    out
}

/// One file's place in its crate's module tree and what it names.
struct ModuleFile {
    module: Vec<String>,
    /// Every path the file names that starts with `crate`, `super` or `self`, made absolute.
    paths: Vec<Vec<String>>,
    /// `pub use` re-exports: the name it is known by here and the absolute path it names.
    reexports: Vec<(String, Vec<String>)>,
}

fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let relative = file.strip_prefix(src).expect("file under src");
    let mut parts: Vec<String> = relative
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let last = parts.pop().expect("a file name");
    let stem = last.trim_end_matches(".rs");
    let crate_root = parts.is_empty() && matches!(stem, "lib" | "main");
    if stem != "mod" && !crate_root {
        parts.push(stem.to_string());
    }
    parts
}

/// Expands the `use` tree starting at `tokens[*at]` (after `use`) into its paths, each with the
/// name it binds (its last segment, or `self`'s module).
fn use_tree(
    tokens: &[(Token, usize)],
    at: &mut usize,
    prefix: &[String],
    out: &mut Vec<Vec<String>>,
) {
    let mut path = prefix.to_vec();
    while *at < tokens.len() {
        match &tokens[*at].0 {
            Token::Ident(word) if word == "as" => {
                *at += 2;
            }
            Token::Ident(word) => {
                if word != "self" || path.is_empty() {
                    path.push(word.clone());
                }
                *at += 1;
            }
            Token::Path => *at += 1,
            Token::Open => {
                *at += 1;
                loop {
                    use_tree(tokens, at, &path, out);
                    match tokens.get(*at).map(|t| &t.0) {
                        Some(Token::Comma) => *at += 1,
                        Some(Token::Close) => {
                            *at += 1;
                            return;
                        }
                        _ => return,
                    }
                    if matches!(tokens.get(*at).map(|t| &t.0), Some(Token::Close)) {
                        *at += 1;
                        return;
                    }
                }
            }
            Token::Other('*') => {
                *at += 1;
            }
            _ => break,
        }
    }
    if !path.is_empty() {
        out.push(path);
    }
}

/// An absolute path for `path` named in `module`, or `None` for an external path. A `use`
/// path may also start with a child module's name (`use detect::Kind;` in `lib.rs`).
fn absolute(
    module: &[String],
    path: &[String],
    modules: &BTreeSet<Vec<String>>,
) -> Option<Vec<String>> {
    let mut here = module.to_vec();
    let mut rest = path;
    match rest.first().map(String::as_str) {
        Some("crate") => {
            here.clear();
            rest = &rest[1..];
        }
        Some("super") => {
            while rest.first().is_some_and(|s| s == "super") {
                here.pop()?;
                rest = &rest[1..];
            }
        }
        Some("self") => rest = &rest[1..],
        Some(first) => {
            let mut child = module.to_vec();
            child.push(first.to_string());
            if !modules.contains(&child) {
                return None;
            }
        }
        None => return None,
    }
    here.extend(rest.iter().cloned());
    Some(here)
}

fn read_module_file(src: &Path, path: &Path, modules: &BTreeSet<Vec<String>>) -> ModuleFile {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let code = blank_comments_and_literals(&text);
    let tokens = tokens(before_tests(&code));
    let module = module_of(src, path);
    let mut paths = Vec::new();
    let mut reexports = Vec::new();
    let mut i = 0;
    while i < tokens.len() {
        let is_pub = i > 0 && matches!(&tokens[i - 1].0, Token::Ident(w) if w == "pub")
            || i > 3
                && matches!(&tokens[i - 1].0, Token::Other(')'))
                && matches!(&tokens[i - 4].0, Token::Ident(w) if w == "pub");
        match &tokens[i].0 {
            Token::Ident(word) if word == "use" => {
                i += 1;
                let mut tree = Vec::new();
                use_tree(&tokens, &mut i, &[], &mut tree);
                for named in tree {
                    let Some(full) = absolute(&module, &named, modules) else {
                        continue;
                    };
                    if is_pub {
                        let name = full.last().cloned().unwrap_or_default();
                        reexports.push((name, full.clone()));
                    }
                    paths.push(full);
                }
            }
            Token::Ident(word)
                if matches!(word.as_str(), "crate" | "super" | "self")
                    && matches!(tokens.get(i + 1).map(|t| &t.0), Some(Token::Path))
                    && !(i > 0 && matches!(&tokens[i - 1].0, Token::Path)) =>
            {
                let mut named = vec![word.clone()];
                i += 1;
                while matches!(tokens.get(i).map(|t| &t.0), Some(Token::Path)) {
                    match tokens.get(i + 1).map(|t| &t.0) {
                        Some(Token::Ident(next)) => named.push(next.clone()),
                        _ => break,
                    }
                    i += 2;
                }
                paths.extend(absolute(&module, &named, modules));
            }
            _ => i += 1,
        }
    }
    ModuleFile {
        module,
        paths,
        reexports,
    }
}

/// The module a path lands in: its longest prefix that is a module, followed through the
/// re-exports of that module while the next segment is one of them.
fn resolve(
    path: &[String],
    files: &BTreeMap<Vec<String>, ModuleFile>,
    depth: usize,
) -> Vec<String> {
    let mut end = path.len();
    while end > 0 && !files.contains_key(&path[..end]) {
        end -= 1;
    }
    let module = path[..end].to_vec();
    if depth < 8
        && let Some(name) = path.get(end)
        && let Some((_, target)) = files[&module]
            .reexports
            .iter()
            .find(|(n, t)| n == name && t != path)
    {
        let mut next = target.clone();
        next.extend(path[end + 1..].iter().cloned());
        return resolve(&next, files, depth + 1);
    }
    module
}

/// The cycles among siblings of one crate, each as the modules on it.
fn sibling_cycles(files: &BTreeMap<Vec<String>, ModuleFile>) -> Vec<String> {
    // edges[parent][a] = { b }: something inside parent::a imports something inside parent::b
    let mut edges: BTreeMap<Vec<String>, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
    for file in files.values() {
        for named in &file.paths {
            let target = resolve(named, files, 0);
            let common = file
                .module
                .iter()
                .zip(&target)
                .take_while(|(a, b)| a == b)
                .count();
            if common == file.module.len() || common == target.len() {
                continue; // an ancestor, a descendant or itself
            }
            edges
                .entry(file.module[..common].to_vec())
                .or_default()
                .entry(file.module[common].clone())
                .or_default()
                .insert(target[common].clone());
        }
    }
    let mut cycles = Vec::new();
    for (parent, graph) in &edges {
        for cycle in find_cycles(graph) {
            let at = if parent.is_empty() {
                "crate".to_string()
            } else {
                parent.join("::")
            };
            cycles.push(format!("in {at}: {}", cycle.join(" → ")));
        }
    }
    cycles
}

/// One cycle through each strongly connected component of more than one node (Tarjan's
/// algorithm would name the components; a depth-first search that reports the first back edge
/// it meets from each unvisited start is enough to fail and to show where).
fn find_cycles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        stack: &mut Vec<String>,
        done: &mut BTreeSet<String>,
        found: &mut Vec<Vec<String>>,
    ) {
        if let Some(at) = stack.iter().position(|n| n == node) {
            let mut cycle = stack[at..].to_vec();
            cycle.push(node.to_string());
            found.push(cycle);
            return;
        }
        if done.contains(node) {
            return;
        }
        stack.push(node.to_string());
        for next in graph.get(node).into_iter().flatten() {
            visit(next, graph, stack, done, found);
        }
        stack.pop();
        done.insert(node.to_string());
    }
    let mut done = BTreeSet::new();
    let mut found = Vec::new();
    for node in graph.keys() {
        visit(node, graph, &mut Vec::new(), &mut done, &mut found);
    }
    found
}

/// Every function of at least `MAX_FN_LINES + 1` lines in the code before the tests.
fn long_functions(code: &str) -> Vec<(String, usize, usize)> {
    let tokens = tokens(code);
    let mut long = Vec::new();
    for (i, (token, line)) in tokens.iter().enumerate() {
        let (Token::Ident(word), Some((Token::Ident(name), _))) = (token, tokens.get(i + 1)) else {
            continue;
        };
        if word != "fn" {
            continue;
        }
        // the body: the first `{` at the signature's own bracket depth, unless a `;` ends it
        let mut depth = 0i32;
        let mut j = i + 2;
        let mut body = None;
        while let Some((t, _)) = tokens.get(j) {
            match t {
                Token::Other('(' | '[' | '<') => depth += 1,
                Token::Other(')' | ']' | '>') => depth -= 1,
                Token::Semi if depth <= 0 => break,
                Token::Open if depth <= 0 => {
                    body = Some(j);
                    break;
                }
                _ => {}
            }
            j += 1;
        }
        let Some(open) = body else { continue };
        let mut braces = 0;
        for (t, end_line) in &tokens[open..] {
            match t {
                Token::Open => braces += 1,
                Token::Close => {
                    braces -= 1;
                    if braces == 0 {
                        let lines = end_line - line + 1;
                        if lines > MAX_FN_LINES {
                            long.push((name.clone(), *line, lines));
                        }
                        break;
                    }
                }
                _ => {}
            }
        }
    }
    long
}

fn relative(path: &Path) -> String {
    let root = root().canonicalize().expect("root");
    let path = path.canonicalize().expect("path");
    path.strip_prefix(&root)
        .unwrap_or(&path)
        .display()
        .to_string()
}

#[test]
fn no_module_imports_in_a_cycle() {
    let mut cycles = Vec::new();
    for src in source_dirs() {
        if src.ends_with("benches") {
            continue;
        }
        let mut paths = Vec::new();
        rust_files(&src, &mut paths);
        paths.retain(|p| !p.components().any(|c| c.as_os_str() == "bin"));
        let modules: BTreeSet<Vec<String>> = paths.iter().map(|p| module_of(&src, p)).collect();
        let files: BTreeMap<Vec<String>, ModuleFile> = paths
            .iter()
            .map(|p| read_module_file(&src, p, &modules))
            .map(|f| (f.module.clone(), f))
            .collect();
        if !files.contains_key(&Vec::new()) {
            continue;
        }
        for cycle in sibling_cycles(&files) {
            cycles.push(format!("{}: {cycle}", relative(&src)));
        }
    }
    assert!(
        cycles.is_empty(),
        "module imports in a cycle (make them go one way):\n{}",
        cycles.join("\n")
    );
}

#[test]
fn no_source_file_or_function_too_long() {
    let mut problems = Vec::new();
    for src in source_dirs() {
        let mut paths = Vec::new();
        rust_files(&src, &mut paths);
        for path in paths {
            let text = std::fs::read_to_string(&path).expect("source reads");
            let code = blank_comments_and_literals(&text);
            let code = before_tests(&code);
            let lines = code.lines().count();
            if lines > MAX_FILE_LINES {
                problems.push(format!(
                    "{}: {lines} lines before its tests (at most {MAX_FILE_LINES})",
                    relative(&path)
                ));
            }
            for (name, line, length) in long_functions(code) {
                problems.push(format!(
                    "{}:{line}: fn {name} is {length} lines (at most {MAX_FN_LINES})",
                    relative(&path)
                ));
            }
        }
    }
    assert!(
        problems.is_empty(),
        "split by operation (../shared/STYLE.md):\n{}",
        problems.join("\n")
    );
}

/// The checks themselves, on code written to break each rule: a checker that finds nothing in
/// these could not fail on the repository either.
#[test]
fn the_checks_see_what_they_check() {
    let code = blank_comments_and_literals(
        "let s = \"{ fn x() {\"; // fn y() {\nlet c = '{'; fn f<'a>(x: &'a str) {}\n",
    );
    assert!(!code.contains("fn x") && !code.contains("fn y") && code.contains("fn f<'a>"));
    assert_eq!(code.matches('{').count(), 1, "{code}");
    let raw = blank_comments_and_literals("let r = r#\"a \" { b\"#; fn g() {}");
    assert_eq!(raw.matches('{').count(), 1, "{raw}");

    let long = format!(
        "fn short() {{}}\nfn long() {{\n{}}}\n",
        "    x();\n".repeat(MAX_FN_LINES)
    );
    let found = long_functions(&long);
    assert_eq!(found.len(), 1);
    assert_eq!(
        (found[0].0.as_str(), found[0].1, found[0].2),
        ("long", 2, MAX_FN_LINES + 2)
    );

    let mut tree = Vec::new();
    let use_tokens = tokens("crate::{a::{B, c as d}, e::*, self};");
    use_tree(&use_tokens, &mut 0, &[], &mut tree);
    let tree: Vec<String> = tree.iter().map(|p| p.join("::")).collect();
    assert_eq!(tree, ["crate::a::B", "crate::a::c", "crate::e", "crate"]);

    let module = |name: &str, paths: &[&str], reexports: &[(&str, &str)]| {
        let split = |p: &str| {
            p.split("::")
                .filter(|s| !s.is_empty())
                .map(String::from)
                .collect::<Vec<_>>()
        };
        let module = split(name);
        let file = ModuleFile {
            module: module.clone(),
            paths: paths.iter().map(|p| split(p)).collect(),
            reexports: reexports
                .iter()
                .map(|(n, p)| (n.to_string(), split(p)))
                .collect(),
        };
        (module, file)
    };
    // a → b directly, b → a through the root's re-export, c → its own parent (not an edge)
    let files: BTreeMap<_, _> = [
        module("", &[], &[("Thing", "a::Thing")]),
        module("a", &["b::f"], &[]),
        module("b", &["Thing"], &[]),
        module("b::c", &["b::g"], &[]),
    ]
    .into_iter()
    .collect();
    assert_eq!(sibling_cycles(&files), ["in crate: a → b → a"]);
    let files: BTreeMap<_, _> = [
        module("", &[], &[]),
        module("a", &["b::f"], &[]),
        module("b", &["b::c"], &[]),
        module("b::c", &[], &[]),
    ]
    .into_iter()
    .collect();
    assert!(sibling_cycles(&files).is_empty());
}

/// Words of `text` outside fenced code blocks and table rows.
fn prose_words(text: &str) -> usize {
    let mut code = false;
    let mut words = 0;
    for line in text.lines() {
        if line.starts_with("```") {
            code = !code;
        } else if !code && !line.starts_with('|') {
            words += line.split_whitespace().count();
        }
    }
    words
}

/// The paths a map names: every backticked token that looks like a file or folder (`x.rs`,
/// `driver/`, `src/run.rs`) and every relative link target.
fn named_paths(line: &str) -> Vec<String> {
    let mut found = Vec::new();
    for (k, token) in line.split('`').enumerate() {
        let file = [".rs", ".md", ".py", ".sh", ".toml", ".svg"]
            .iter()
            .any(|e| token.ends_with(e));
        let folder = token.ends_with('/') && !token.contains(' ');
        if k % 2 == 1 && (file || folder) && !token.contains(['*', ' ', '{']) {
            found.push(token.to_string());
        }
    }
    for part in line.split("](").skip(1) {
        let target = part.split([')', '#']).next().unwrap_or_default();
        if !target.is_empty() && !target.contains("://") {
            found.push(target.to_string());
        }
    }
    found
}

/// docs/ARCHITECTURE.md is a short, true map: at most 2,500 words, and every file or folder it
/// names exists — relative to the repository, to `docs/`, to the crate of its section (`###
/// crates/ode`: `crates/ode/src`, `crates/ode`) or to a folder named earlier in that section.
#[test]
fn the_architecture_map_is_short_and_names_files_that_exist() {
    let root = root();
    let map = std::fs::read_to_string(root.join("docs/ARCHITECTURE.md")).expect("the map reads");
    let words = map.split_whitespace().count();
    assert!(
        words <= 2500,
        "docs/ARCHITECTURE.md has {words} words (at most 2,500)"
    );
    let mut bases = vec![root.clone(), root.join("docs")];
    let mut missing = Vec::new();
    for line in map.lines() {
        if let Some(section) = line.strip_prefix("### ") {
            let dir = section
                .split_whitespace()
                .next()
                .unwrap_or_default()
                .trim_end_matches(',');
            bases = vec![
                root.clone(),
                root.join("docs"),
                root.join(dir),
                root.join(dir).join("src"),
            ];
            continue;
        }
        for path in named_paths(line) {
            let found = bases.iter().find(|b| b.join(&path).exists()).cloned();
            match found {
                Some(base) if path.ends_with('/') => bases.push(base.join(&path)),
                Some(_) => {}
                None => missing.push(path),
            }
        }
    }
    assert!(
        missing.is_empty(),
        "docs/ARCHITECTURE.md names what does not exist: {missing:?}"
    );
    assert!(
        named_paths("`driver/` (`mod.rs`), [x](rqa.md#a), `cargo test`")
            == ["driver/", "mod.rs", "rqa.md"]
    );
}

/// The README: the two commands first, then short sections, at most 1,200 words outside tables
/// and code.
#[test]
fn the_readme_is_short_and_starts_with_the_two_commands() {
    let readme = std::fs::read_to_string(root().join("README.md")).expect("the README reads");
    let words = prose_words(&readme);
    assert!(
        words <= 1200,
        "README.md has {words} words outside tables and code (at most 1,200)"
    );
    let first = readme.find("```").expect("a code block");
    let block = &readme[first..];
    assert!(block.contains("cargo xtask reproduce") && block.contains("cargo test --workspace"));
    assert!(
        block.find("cargo xtask reproduce") < block.find("\n```\n"),
        "the two commands are the first code block"
    );
    assert_eq!(prose_words("a b\n```\nc d e\n```\n| f | g |\nh"), 3);
}
