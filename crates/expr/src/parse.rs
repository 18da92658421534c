//! Text to graph: a lexer and a recursive-descent parser with the usual precedence
//! (`^` binds tightest and to the right, then unary minus, then `* /`, then `+ -`), every error
//! at a line and column, the nesting bounded so that no input overflows the stack.

use crate::error::ParseError;
use crate::graph::{Cmp, Fun, Graph, NodeId};

/// The functions that are not of one argument (`min`, `max`, `atan2`, `if`), beside
/// [`Fun::ALL`].
pub const CALLS: [&str; 4] = ["min", "max", "atan2", "if"];

/// Whether `name` is the language's own: a function or the constant `pi` (not a name a user's
/// variable may take).
pub fn is_reserved(name: &str) -> bool {
    name == "pi" || CALLS.contains(&name) || Fun::ALL.iter().any(|(n, _)| *n == name)
}

/// The longest text parsed (bytes).
pub const MAX_TEXT: usize = 1 << 20;
/// The deepest nesting of parentheses, calls and unary signs.
pub const MAX_DEPTH: usize = 200;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Tok<'a> {
    Num(f64),
    Name(&'a str),
    Op(&'static str),
    End,
}

/// The tokens of `text` with their byte offsets.
fn lex(text: &str) -> Result<Vec<(Tok<'_>, usize)>, ParseError> {
    const OPS: [&str; 12] = ["<=", ">=", "+", "-", "*", "/", "^", "(", ")", ",", "<", ">"];
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(c) = text[i..].chars().next() {
        if c.is_whitespace() {
            i += c.len_utf8();
        } else if c.is_ascii_digit()
            || (c == '.' && text[i + 1..].starts_with(|d: char| d.is_ascii_digit()))
        {
            let len = number_length(&text[i..]);
            let s = &text[i..i + len];
            let v: f64 = s
                .parse()
                .map_err(|_| ParseError::at(text, i, format!("{s:?} is not a number")))?;
            if !v.is_finite() {
                return Err(ParseError::at(
                    text,
                    i,
                    format!("{s} is not a finite number"),
                ));
            }
            out.push((Tok::Num(v), i));
            i += len;
        } else if c.is_alphabetic() || c == '_' {
            let len = text[i..]
                .find(|d: char| !(d.is_alphanumeric() || d == '_'))
                .unwrap_or(text.len() - i);
            out.push((Tok::Name(&text[i..i + len]), i));
            i += len;
        } else if let Some(op) = OPS.iter().find(|op| text[i..].starts_with(**op)) {
            out.push((Tok::Op(op), i));
            i += op.len();
        } else {
            return Err(ParseError::at(
                text,
                i,
                format!("unexpected character {c:?}"),
            ));
        }
    }
    out.push((Tok::End, text.len()));
    Ok(out)
}

/// The length of the number at the start of `s`: digits, a point, digits, an exponent.
fn number_length(s: &str) -> usize {
    let b = s.as_bytes();
    let digits = |mut k: usize| {
        while k < b.len() && b[k].is_ascii_digit() {
            k += 1;
        }
        k
    };
    let mut k = digits(0);
    if k < b.len() && b[k] == b'.' {
        k = digits(k + 1);
    }
    if k < b.len() && (b[k] == b'e' || b[k] == b'E') {
        let mut j = k + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        if j < b.len() && b[j].is_ascii_digit() {
            k = digits(j);
        }
    }
    k
}

/// Parses `text` into `g`: a name is the variable of its index in `names`, `pi` is π, the
/// functions are those of [`Fun`] and `min`, `max`, `if`.
///
/// ```
/// use roadchaos_expr::{Graph, parse};
/// let mut g = Graph::new();
/// let e = parse("-delta*v - x + x^3", &["x", "v", "delta"], &mut g).unwrap();
/// assert_eq!(g.eval(e, &[2.0, 1.0, 0.5]), -0.5 - 2.0 + 8.0);
/// let err = parse("x +* v", &["x", "v"], &mut g).unwrap_err();
/// assert_eq!((err.line, err.column), (1, 4));
/// ```
pub fn parse(text: &str, names: &[&str], g: &mut Graph) -> Result<NodeId, ParseError> {
    if text.len() > MAX_TEXT {
        return Err(ParseError::at(
            text,
            0,
            format!(
                "the expression has {} bytes, more than {MAX_TEXT}",
                text.len()
            ),
        ));
    }
    let tokens = lex(text)?;
    let mut p = Parser {
        text,
        tokens,
        at: 0,
        names,
        depth: 0,
    };
    let e = p.sum(g)?;
    match p.peek() {
        Tok::End => Ok(e),
        t => Err(p.error(format!("unexpected {} after the expression", describe(t)))),
    }
}

struct Parser<'t, 'n> {
    text: &'t str,
    tokens: Vec<(Tok<'t>, usize)>,
    at: usize,
    names: &'n [&'n str],
    depth: usize,
}

fn describe(t: Tok<'_>) -> String {
    match t {
        Tok::Num(v) => format!("number {v}"),
        Tok::Name(n) => format!("name {n:?}"),
        Tok::Op(o) => format!("{o:?}"),
        Tok::End => "end of the expression".into(),
    }
}

impl<'t> Parser<'t, '_> {
    fn peek(&self) -> Tok<'t> {
        self.tokens[self.at].0
    }

    fn error(&self, message: String) -> ParseError {
        ParseError::at(self.text, self.tokens[self.at].1, message)
    }

    fn eat(&mut self, op: &'static str) -> bool {
        if self.peek() == Tok::Op(op) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    fn expect(&mut self, op: &'static str) -> Result<(), ParseError> {
        if self.eat(op) {
            Ok(())
        } else {
            Err(self.error(format!("expected {op:?}, found {}", describe(self.peek()))))
        }
    }

    /// One level deeper (every nested expression passes [`unary`](Self::unary): a sign, a
    /// parenthesis, an argument, an exponent), refused past [`MAX_DEPTH`].
    fn deeper(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.error(format!("nested more than {MAX_DEPTH} deep")));
        }
        Ok(())
    }

    /// `product (('+' | '-') product)*`.
    fn sum(&mut self, g: &mut Graph) -> Result<NodeId, ParseError> {
        let mut e = self.product(g)?;
        loop {
            if self.eat("+") {
                let r = self.product(g)?;
                e = g.add(e, r);
            } else if self.eat("-") {
                let r = self.product(g)?;
                e = g.sub(e, r);
            } else {
                return Ok(e);
            }
        }
    }

    /// `unary (('*' | '/') unary)*`.
    fn product(&mut self, g: &mut Graph) -> Result<NodeId, ParseError> {
        let mut e = self.unary(g)?;
        loop {
            if self.eat("*") {
                let r = self.unary(g)?;
                e = g.mul(e, r);
            } else if self.eat("/") {
                let r = self.unary(g)?;
                e = g.div(e, r);
            } else {
                return Ok(e);
            }
        }
    }

    /// `('-' | '+') unary | power`.
    fn unary(&mut self, g: &mut Graph) -> Result<NodeId, ParseError> {
        self.deeper()?;
        let e = if self.eat("-") {
            let a = self.unary(g)?;
            g.neg(a)
        } else if self.eat("+") {
            self.unary(g)?
        } else {
            self.power(g)?
        };
        self.depth -= 1;
        Ok(e)
    }

    /// `atom ('^' unary)?`, so that `-x^2 = -(x^2)` and `2^-1` reads.
    fn power(&mut self, g: &mut Graph) -> Result<NodeId, ParseError> {
        let base = self.atom(g)?;
        if self.eat("^") {
            let exponent = self.unary(g)?;
            return Ok(g.pow(base, exponent));
        }
        Ok(base)
    }

    /// A number, a name, a call or a parenthesised sum.
    fn atom(&mut self, g: &mut Graph) -> Result<NodeId, ParseError> {
        let (tok, offset) = self.tokens[self.at];
        match tok {
            Tok::Num(v) => {
                self.at += 1;
                Ok(g.num(v))
            }
            Tok::Op("(") => {
                self.at += 1;
                let e = self.sum(g)?;
                self.expect(")")?;
                Ok(e)
            }
            Tok::Name(name) => {
                self.at += 1;
                if self.peek() == Tok::Op("(") {
                    self.at += 1;
                    return self.call(g, name, offset);
                }
                self.name(g, name, offset)
            }
            t => Err(self.error(format!(
                "expected a number, a name or \"(\", found {}",
                describe(t)
            ))),
        }
    }

    /// A variable or `pi`.
    fn name(&mut self, g: &mut Graph, name: &str, offset: usize) -> Result<NodeId, ParseError> {
        if let Some(i) = self.names.iter().position(|n| *n == name) {
            return Ok(g.var(i as u32));
        }
        if name == "pi" {
            return Ok(g.num(std::f64::consts::PI));
        }
        let what = if is_reserved(name) {
            format!("{name:?} is a function: call it as {name}(...)")
        } else {
            let known: Vec<&str> = self
                .names
                .iter()
                .copied()
                .chain(["pi"])
                .chain(Fun::ALL.iter().map(|(n, _)| *n))
                .chain(CALLS)
                .collect();
            format!("unknown name {name:?}{}", hint(name, &known))
        };
        Err(ParseError::at(self.text, offset, what))
    }

    /// The arguments of a call after its `(`, and the call.
    fn call(&mut self, g: &mut Graph, name: &str, offset: usize) -> Result<NodeId, ParseError> {
        if name == "if" {
            let (cmp, l, r) = self.condition(g)?;
            self.expect(",")?;
            let then = self.sum(g)?;
            self.expect(",")?;
            let otherwise = self.sum(g)?;
            self.expect(")")?;
            return Ok(g.select(cmp, l, r, then, otherwise));
        }
        let mut args = vec![self.sum(g)?];
        while self.eat(",") {
            args.push(self.sum(g)?);
        }
        self.expect(")")?;
        let arity = |n: usize| {
            if args.len() == n {
                Ok(())
            } else {
                Err(ParseError::at(
                    self.text,
                    offset,
                    format!(
                        "{name} takes {n} argument{}, got {}",
                        if n == 1 { "" } else { "s" },
                        args.len()
                    ),
                ))
            }
        };
        if let Some((_, f)) = Fun::ALL.iter().find(|(n, _)| *n == name) {
            arity(1)?;
            return Ok(g.fun(*f, args[0]));
        }
        match name {
            "min" => arity(2).map(|()| g.min(args[0], args[1])),
            "max" => arity(2).map(|()| g.max(args[0], args[1])),
            "atan2" => arity(2).map(|()| g.atan2(args[0], args[1])),
            _ => {
                let known: Vec<&str> = Fun::ALL.iter().map(|(n, _)| *n).chain(CALLS).collect();
                Err(ParseError::at(
                    self.text,
                    offset,
                    format!("unknown function {name:?}{}", hint(name, &known)),
                ))
            }
        }
    }

    /// `sum cmp sum` of `if`, as `(cmp, l, r)` with `>` and `>=` turned around.
    fn condition(&mut self, g: &mut Graph) -> Result<(Cmp, NodeId, NodeId), ParseError> {
        let l = self.sum(g)?;
        let (cmp, swap) = match self.peek() {
            Tok::Op("<") => (Cmp::Lt, false),
            Tok::Op("<=") => (Cmp::Le, false),
            Tok::Op(">") => (Cmp::Lt, true),
            Tok::Op(">=") => (Cmp::Le, true),
            t => {
                return Err(self.error(format!(
                    "if(...) needs a comparison (<, <=, >, >=) first, found {}",
                    describe(t)
                )));
            }
        };
        self.at += 1;
        let r = self.sum(g)?;
        Ok(if swap { (cmp, r, l) } else { (cmp, l, r) })
    }
}

/// ` (did you mean "k"?)` for the known name `k` closest to `name`, if one is close.
fn hint(name: &str, known: &[&str]) -> String {
    closest(name, known)
        .map(|k| format!(" (did you mean {k:?}?)"))
        .unwrap_or_default()
}

/// The known name closest to `name` by edit distance, if it is close (about a third of its
/// length, at least 1, and less than all of it).
fn closest<'k>(name: &str, known: &[&'k str]) -> Option<&'k str> {
    let length = name.chars().count();
    let limit = length.div_ceil(3).max(1);
    known
        .iter()
        .map(|k| (edit_distance(name, k), *k))
        // not a name that shares nothing with it
        .filter(|(d, _)| *d <= limit && *d < length)
        .min_by_key(|(d, _)| *d)
        .map(|(_, k)| k)
}

/// Levenshtein's distance between `a` and `b`, in characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}
