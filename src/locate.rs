//! Where a field is in RON text, for errors found after parsing (a knob no stage reads, a scene
//! radius that is not positive): serde hands over values without their positions, so the text is
//! tokenized again and walked along the field's path. Comments, strings and nesting are
//! respected, so `blur : Box4x4`, one-line files and `params: (bias: 0.1)` are found, and a
//! `bias:` inside a comment or another struct is not.
//!
//! The walk is lenient: it only runs on text that ron has already parsed.
//!
//! Over 400 lines as one piece on purpose: the tokenizer and the walker share one token type
//! and one notion of position, and neither has another user.

/// A 1-based line and column (in characters), as ron reports them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pos {
    pub line: usize,
    pub col: usize,
}

/// One step of a field path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Seg<'a> {
    /// A struct field, or a map entry with this string key.
    Field(&'a str),
    /// An element of a list or tuple.
    Index(usize),
}

/// The position of `path` in `text`: of the field's name, or the element's first token. When
/// only a prefix of the path is written (the rest took its defaults), the position of the
/// deepest step that is, and `false`; `None` when not even the first step is.
pub fn locate(text: &str, path: &[Seg]) -> Option<(Pos, bool)> {
    let tokens = lex(text);
    let mut p = Parser { tokens: &tokens, i: 0 };
    p.skip_attributes();
    let mut node = p.value()?;
    let mut found = None;
    for (k, seg) in path.iter().enumerate() {
        match node.step(*seg) {
            Some((pos, next)) => {
                found = Some((pos, k + 1 == path.len()));
                node = next;
            }
            None => break,
        }
    }
    found
}

/// An error about the field at `path` in the RON file `file` (text `text`): `file:line:col:
/// a.b.0: message` at the deepest written step of the path, or `file: a.b.0: message`.
pub fn field_error(file: &std::path::Path, text: &str, path: &[Seg], message: String) -> crate::Error {
    let name: Vec<String> = path
        .iter()
        .map(|s| match s {
            Seg::Field(f) => f.to_string(),
            Seg::Index(i) => i.to_string(),
        })
        .collect();
    let message = format!("{}: {message}", name.join("."));
    match locate(text, path) {
        Some((p, _)) => crate::Error::Ron { path: file.to_owned(), line: p.line, col: p.col, message },
        None => crate::Error::Variant { path: file.to_owned(), message },
    }
}

/// The position of `path` only if all of it is written.
pub fn exact(text: &str, path: &[Seg]) -> Option<Pos> {
    locate(text, path).and_then(|(pos, all)| all.then_some(pos))
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Str(String),
    Punct(char),
    /// Numbers, chars, byte strings: values that are never a field name.
    Atom,
}

fn lex(text: &str) -> Vec<(Tok, Pos)> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line, mut col) = (0usize, 1usize, 1usize);
    // Advances over chars[i..j], keeping line and column.
    let advance = |i: &mut usize, j: usize, line: &mut usize, col: &mut usize| {
        while *i < j.min(chars.len()) {
            if chars[*i] == '\n' {
                *line += 1;
                *col = 1;
            } else {
                *col += 1;
            }
            *i += 1;
        }
    };
    let ident_char = |c: char| c.is_alphanumeric() || c == '_';
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        let pos = Pos { line, col };
        let mut j = i + 1;
        let tok = if c.is_whitespace() {
            None
        } else if c == '/' && next == Some('/') {
            while j < chars.len() && chars[j] != '\n' {
                j += 1;
            }
            None
        } else if c == '/' && next == Some('*') {
            // RON block comments nest.
            let mut depth = 1;
            j = i + 2;
            while j < chars.len() && depth > 0 {
                if chars[j] == '/' && chars.get(j + 1) == Some(&'*') {
                    depth += 1;
                    j += 2;
                } else if chars[j] == '*' && chars.get(j + 1) == Some(&'/') {
                    depth -= 1;
                    j += 2;
                } else {
                    j += 1;
                }
            }
            None
        } else if c == '"' || (c == 'b' && next == Some('"')) {
            j = if c == 'b' { i + 2 } else { i + 1 };
            let mut s = String::new();
            while j < chars.len() && chars[j] != '"' {
                if chars[j] == '\\' {
                    j += 1;
                }
                if let Some(&ch) = chars.get(j) {
                    s.push(ch);
                }
                j += 1;
            }
            j += 1;
            Some(if c == 'b' { Tok::Atom } else { Tok::Str(s) })
        } else if let Some(hashes) = raw_string_start(&chars, i) {
            // r"..", r#".."#, br#".."#: ends at a quote followed by as many hashes.
            let start = i + hashes.1;
            j = start;
            let close = |k: usize| chars[k] == '"' && (1..=hashes.0).all(|h| chars.get(k + h) == Some(&'#'));
            while j < chars.len() && !close(j) {
                j += 1;
            }
            let s: String = chars[start..j.min(chars.len())].iter().collect();
            j += 1 + hashes.0;
            Some(Tok::Str(s))
        } else if c == '\'' {
            // A char literal: 'x', '\n', '\''.
            j = i + 1;
            if chars.get(j) == Some(&'\\') {
                j += 1;
            }
            j += 1;
            while j < chars.len() && chars[j] != '\'' {
                j += 1;
            }
            j += 1;
            Some(Tok::Atom)
        } else if c == 'r' && next == Some('#') && chars.get(i + 2).is_some_and(|&c| ident_char(c)) {
            j = i + 2;
            while j < chars.len() && ident_char(chars[j]) {
                j += 1;
            }
            Some(Tok::Ident(chars[i + 2..j].iter().collect()))
        } else if c.is_ascii_digit() || (c == '.' && next.is_some_and(|n| n.is_ascii_digit())) {
            while j < chars.len()
                && (ident_char(chars[j])
                    || chars[j] == '.'
                    || (matches!(chars[j], '+' | '-') && matches!(chars[j - 1], 'e' | 'E')))
            {
                j += 1;
            }
            Some(Tok::Atom)
        } else if ident_char(c) {
            while j < chars.len() && ident_char(chars[j]) {
                j += 1;
            }
            Some(Tok::Ident(chars[i..j].iter().collect()))
        } else {
            Some(Tok::Punct(c))
        };
        if let Some(tok) = tok {
            out.push((tok, pos));
        }
        let end = j.max(i + 1);
        advance(&mut i, end, &mut line, &mut col);
    }
    out
}

/// (hash count, chars before the content) when a raw string starts at `i`.
fn raw_string_start(chars: &[char], i: usize) -> Option<(usize, usize)> {
    let mut j = i;
    if chars.get(j) == Some(&'b') {
        j += 1;
    }
    if chars.get(j) != Some(&'r') {
        return None;
    }
    j += 1;
    let mut hashes = 0;
    while chars.get(j) == Some(&'#') {
        hashes += 1;
        j += 1;
    }
    (chars.get(j) == Some(&'"')).then_some((hashes, j + 1 - i))
}

#[derive(Debug)]
struct Node {
    kind: Kind,
}

#[derive(Debug)]
enum Kind {
    /// `(a: 1, b: 2)` or `Name(a: 1)`: (name, its position, value).
    Fields(Vec<(String, Pos, Node)>),
    /// `[..]`, `(..)`, `Name(..)`.
    Seq(Vec<(Pos, Node)>),
    /// `{ key: value }`: (key text if a string, its position, value).
    Map(Vec<(Option<String>, Pos, Node)>),
    Atom,
}

impl Node {
    fn step(self, seg: Seg) -> Option<(Pos, Node)> {
        match (self.kind, seg) {
            (Kind::Fields(fields), Seg::Field(name)) => {
                fields.into_iter().find(|(n, _, _)| n == name).map(|(_, pos, v)| (pos, v))
            }
            (Kind::Map(entries), Seg::Field(name)) => {
                entries.into_iter().find(|(k, _, _)| k.as_deref() == Some(name)).map(|(_, pos, v)| (pos, v))
            }
            // `Some(..)` and other one-element wrappers: look inside.
            (Kind::Seq(mut items), Seg::Field(_)) if items.len() == 1 => items.pop().and_then(|(_, v)| v.step(seg)),
            (Kind::Seq(items), Seg::Index(i)) => items.into_iter().nth(i),
            _ => None,
        }
    }
}

struct Parser<'a> {
    tokens: &'a [(Tok, Pos)],
    i: usize,
}

impl Parser<'_> {
    fn peek(&self, k: usize) -> Option<&Tok> {
        self.tokens.get(self.i + k).map(|(t, _)| t)
    }
    fn pos(&self) -> Option<Pos> {
        self.tokens.get(self.i).map(|(_, p)| *p)
    }
    fn punct(&self, k: usize, c: char) -> bool {
        self.peek(k) == Some(&Tok::Punct(c))
    }

    /// `#![enable(..)]` lines before the value.
    fn skip_attributes(&mut self) {
        while self.punct(0, '#') {
            self.i += 1;
            if self.punct(0, '!') {
                self.i += 1;
            }
            if self.punct(0, '[') {
                self.i += 1;
                let _ = self.items(']');
            }
        }
    }

    fn value(&mut self) -> Option<Node> {
        let tok = self.peek(0)?.clone();
        self.i += 1;
        let kind = match tok {
            Tok::Ident(_) if self.punct(0, '(') => {
                self.i += 1;
                self.paren()
            }
            Tok::Punct('(') => self.paren(),
            Tok::Punct('[') => Kind::Seq(self.items(']')),
            Tok::Punct('{') => self.map(),
            // A sign belongs to the number or `inf` after it.
            Tok::Punct('-' | '+') => {
                if !matches!(self.peek(0), Some(Tok::Punct(_)) | None) {
                    self.i += 1;
                }
                Kind::Atom
            }
            _ => Kind::Atom,
        };
        Some(Node { kind })
    }

    /// After `(`: fields when it starts with `name:`, else a tuple.
    fn paren(&mut self) -> Kind {
        let is_fields = matches!(self.peek(0), Some(Tok::Ident(_))) && self.punct(1, ':');
        if !is_fields {
            return Kind::Seq(self.items(')'));
        }
        let mut fields = Vec::new();
        while let Some(tok) = self.peek(0).cloned() {
            match tok {
                Tok::Punct(')') => {
                    self.i += 1;
                    break;
                }
                Tok::Punct(',') => self.i += 1,
                Tok::Ident(name) if self.punct(1, ':') => {
                    let pos = self.pos().expect("peeked");
                    self.i += 2;
                    match self.value() {
                        Some(v) => fields.push((name, pos, v)),
                        None => break,
                    }
                }
                _ => {
                    // Not what ron accepted; skip rather than guess.
                    if self.value().is_none() {
                        break;
                    }
                }
            }
        }
        Kind::Fields(fields)
    }

    fn items(&mut self, close: char) -> Vec<(Pos, Node)> {
        let mut items = Vec::new();
        while let Some(tok) = self.peek(0) {
            match tok {
                Tok::Punct(c) if *c == close => {
                    self.i += 1;
                    break;
                }
                Tok::Punct(',') => self.i += 1,
                Tok::Punct(')' | ']' | '}') => {
                    // A closer of another kind: unbalanced text, stop here.
                    self.i += 1;
                    break;
                }
                _ => {
                    let pos = self.pos().expect("peeked");
                    match self.value() {
                        Some(v) => items.push((pos, v)),
                        None => break,
                    }
                }
            }
        }
        items
    }

    fn map(&mut self) -> Kind {
        let mut entries = Vec::new();
        while let Some(tok) = self.peek(0).cloned() {
            match tok {
                Tok::Punct('}') => {
                    self.i += 1;
                    break;
                }
                Tok::Punct(',') => self.i += 1,
                Tok::Punct(')' | ']') => {
                    self.i += 1;
                    break;
                }
                _ => {
                    let pos = self.pos().expect("peeked");
                    let key = match &tok {
                        Tok::Str(s) => Some(s.clone()),
                        _ => None,
                    };
                    if self.value().is_none() {
                        break;
                    }
                    if self.punct(0, ':') {
                        self.i += 1;
                    }
                    match self.value() {
                        Some(v) => entries.push((key, pos, v)),
                        None => break,
                    }
                }
            }
        }
        Kind::Map(entries)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(text: &str, path: &[Seg]) -> Option<(usize, usize)> {
        exact(text, path).map(|p| (p.line, p.col))
    }

    #[test]
    fn fields_anywhere_on_a_line() {
        use Seg::*;
        let one = "(kernel: CrytekSphere, formula : Mendez, params: (bias: 0.1))";
        assert_eq!(at(one, &[Field("formula")]), Some((1, 24)));
        assert_eq!(at(one, &[Field("params"), Field("bias")]), Some((1, 51)));
        assert_eq!(at(one, &[Field("bias")]), None, "bias is not a top-level field");
        assert_eq!(at(one, &[Field("blur")]), None);
    }

    #[test]
    fn comments_and_strings_are_not_fields() {
        use Seg::*;
        let text = "// bias: 1\n(\n  /* formula: /* nested */ x */ name: \"formula: y\",\n  formula: Seed,\n)";
        assert_eq!(at(text, &[Field("formula")]), Some((4, 3)));
        assert_eq!(at(text, &[Field("bias")]), None);
    }

    #[test]
    fn lists_tuples_maps_and_wrappers() {
        use Seg::*;
        let text = "#![enable(implicit_some)]\n(\n size: (10,\n  9000),\n objects: [Plane(point: (0, 0, 0)), Sphere(center: (-1, 2, 3), radius: -1)],\n knobs: { \"radius\": 0 },\n degenerate: Some((near_depth_every: 3)),\n)";
        assert_eq!(at(text, &[Field("size"), Index(1)]), Some((4, 3)));
        assert_eq!(at(text, &[Field("objects"), Index(1), Field("radius")]), Some((5, 64)));
        assert_eq!(at(text, &[Field("knobs"), Field("radius")]), Some((6, 11)));
        assert_eq!(at(text, &[Field("degenerate"), Field("near_depth_every")]), Some((7, 20)));
        // A defaulted field: the deepest written step.
        let (pos, all) = locate(text, &[Field("objects"), Index(0), Field("albedo")]).unwrap();
        assert_eq!(((pos.line, pos.col), all), ((5, 12), false));
    }

    #[test]
    fn garbage_never_panics() {
        for text in ["", "(", ")", "(a:", "[}", "{ \"k\" }", "r#\"x", "'", "b\"", "(a: -, b: 1)", "/* ", "((((", "-"] {
            let _ = locate(text, &[Seg::Field("a"), Seg::Index(3)]);
        }
    }
}
