//! Expression strings → expression trees with file spans.
//!
//! In: the text of one expression string and where it starts in the model file.
//! Out: an [`Expr`] tree whose every node carries its span in the file, or an error at
//! the offending character.

use crate::diagnostic::Span;
use crate::symbolic::Coef;
use dashu_int::{IBig, UBig};

/// Deepest nesting of parentheses, brackets, calls, indexing, powers and unary signs
/// accepted; deeper input is rejected instead of risking the stack. Chains of `+ -` and
/// `* /` are flat nodes ([`ExprKind::Sum`], [`ExprKind::Product`]) of any length, so the
/// depth of every expression tree, and of every recursion over one, is bounded by this.
pub const MAX_DEPTH: usize = 64;

/// Largest decimal exponent of a number literal (`1e2000`): far past `f64`, well inside the
/// symbolic core's coefficient limit.
pub const MAX_DECIMAL_EXPONENT: i64 = 2000;

/// A parsed expression.
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    /// What the node is.
    pub kind: ExprKind,
    /// Where it is in the model file.
    pub span: Span,
}

/// Expression node kinds.
#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// An exact number.
    Number(Coef),
    /// A name.
    Name(String),
    /// Unary minus.
    Neg(Box<Expr>),
    /// `a + b - c ...`: two or more terms, each `true` when subtracted (the first never is).
    Sum(Vec<(bool, Expr)>),
    /// `a * b / c ...`: two or more factors, each `true` when divided by (the first never is).
    Product(Vec<(bool, Expr)>),
    /// `base ^ exponent`.
    Power(Box<Expr>, Box<Expr>),
    /// A function call `name(args)`.
    Call {
        /// Function name.
        name: String,
        /// Span of the name alone.
        name_span: Span,
        /// Arguments.
        args: Vec<Expr>,
    },
    /// `[a, b, c]`.
    List(Vec<Expr>),
    /// `v[i]`.
    Index(Box<Expr>, Box<Expr>),
}

/// A domain condition: a chain `e0 op e1 [op e2]` of `<`/`>` comparisons.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition {
    /// The compared expressions, in order.
    pub operands: Vec<Expr>,
    /// `true` for `<`/`<=`, `false` for `>`/`>=`, between consecutive operands.
    pub less: Vec<bool>,
    /// `true` for `<=`/`>=` (the bound belongs to the domain).
    pub inclusive: Vec<bool>,
}

/// A parse error at a span.
#[derive(Clone, Debug, PartialEq)]
pub struct ParseError {
    /// Where.
    pub span: Span,
    /// What is wrong.
    pub message: String,
}

/// Maps byte offsets inside an expression string to offsets in the file.
#[derive(Clone, Copy, Debug)]
pub enum Origin {
    /// The string's text stands verbatim in the file from this offset.
    Exact(usize),
    /// The string has escapes; every position maps to the whole string literal.
    Whole(Span),
}

impl Origin {
    fn span(self, start: usize, end: usize) -> Span {
        match self {
            Origin::Exact(base) => Span::new(base + start, base + end),
            Origin::Whole(span) => span,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(Coef),
    Ident(String),
    Sym(char),
    /// `<`, `<=`, `>`, `>=`
    Compare {
        less: bool,
        inclusive: bool,
    },
    End,
}

struct Lexer<'a> {
    text: &'a str,
    origin: Origin,
    tokens: Vec<(Tok, usize, usize)>,
}

fn lex(text: &str, origin: Origin) -> Result<Vec<(Tok, usize, usize)>, ParseError> {
    let mut lx = Lexer {
        text,
        origin,
        tokens: Vec::new(),
    };
    lx.run()?;
    Ok(lx.tokens)
}

impl Lexer<'_> {
    fn err(&self, start: usize, end: usize, message: impl Into<String>) -> ParseError {
        ParseError {
            span: self.origin.span(start, end),
            message: message.into(),
        }
    }

    fn run(&mut self) -> Result<(), ParseError> {
        let bytes = self.text.as_bytes();
        let mut i = 0;
        while i < bytes.len() {
            let c = bytes[i];
            if c.is_ascii_whitespace() {
                i += 1;
            } else if c.is_ascii_digit()
                || (c == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
            {
                let start = i;
                let value = self.number(&mut i)?;
                self.tokens.push((Tok::Num(value), start, i));
            } else if c.is_ascii_alphabetic() || c == b'_' {
                let start = i;
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                self.tokens
                    .push((Tok::Ident(self.text[start..i].to_owned()), start, i));
            } else if c == b'<' || c == b'>' {
                let inclusive = bytes.get(i + 1) == Some(&b'=');
                let len = if inclusive { 2 } else { 1 };
                self.tokens.push((
                    Tok::Compare {
                        less: c == b'<',
                        inclusive,
                    },
                    i,
                    i + len,
                ));
                i += len;
            } else if b"+-*/^()[],".contains(&c) {
                self.tokens.push((Tok::Sym(c as char), i, i + 1));
                i += 1;
            } else {
                let ch = self.text[i..].chars().next().unwrap_or('?');
                let end = i + ch.len_utf8();
                return Err(self.err(i, end, format!("unexpected character `{ch}`")));
            }
        }
        self.tokens.push((Tok::End, bytes.len(), bytes.len()));
        Ok(())
    }

    /// Reads `digits[.digits][e[+-]digits]` as an exact rational.
    fn number(&self, i: &mut usize) -> Result<Coef, ParseError> {
        let bytes = self.text.as_bytes();
        let start = *i;
        let mut mantissa = String::new();
        let mut decimals: i64 = 0;
        while *i < bytes.len() && bytes[*i].is_ascii_digit() {
            mantissa.push(bytes[*i] as char);
            *i += 1;
        }
        if *i < bytes.len() && bytes[*i] == b'.' {
            *i += 1;
            while *i < bytes.len() && bytes[*i].is_ascii_digit() {
                mantissa.push(bytes[*i] as char);
                decimals += 1;
                *i += 1;
            }
        }
        let mut exponent: i64 = 0;
        if *i < bytes.len() && (bytes[*i] == b'e' || bytes[*i] == b'E') {
            let e_start = *i;
            *i += 1;
            let negative = match bytes.get(*i) {
                Some(b'-') => {
                    *i += 1;
                    true
                }
                Some(b'+') => {
                    *i += 1;
                    false
                }
                _ => false,
            };
            let digits_start = *i;
            while *i < bytes.len() && bytes[*i].is_ascii_digit() {
                *i += 1;
            }
            if *i == digits_start {
                return Err(self.err(e_start, *i, "exponent of a number needs digits"));
            }
            // exact numbers may go beyond f64 on the way; a constant that ends up in
            // generated code is checked against f64's range there
            exponent = self.text[digits_start..*i]
                .parse::<i64>()
                .ok()
                .filter(|e| *e <= MAX_DECIMAL_EXPONENT)
                .ok_or_else(|| {
                    self.err(
                        start,
                        *i,
                        format!(
                            "exponent of a number is too large (at most {MAX_DECIMAL_EXPONENT})"
                        ),
                    )
                })?;
            if negative {
                exponent = -exponent;
            }
        }
        if *i < bytes.len() && (bytes[*i].is_ascii_alphabetic() || bytes[*i] == b'_') {
            return Err(self.err(
                start,
                *i + 1,
                "a number must not run into a name (write `2*x`)",
            ));
        }
        if mantissa.len() > 60 {
            return Err(self.err(start, *i, "number has too many digits"));
        }
        let m: UBig = mantissa.parse().unwrap_or(UBig::ZERO);
        let scale = exponent - decimals;
        let ten = UBig::from(10u8);
        let value = if scale >= 0 {
            Coef::from_parts(IBig::from(m * ten.pow(scale as usize)), UBig::ONE)
        } else {
            Coef::from_parts(IBig::from(m), ten.pow((-scale) as usize))
        };
        Ok(value)
    }
}

struct Parser {
    tokens: Vec<(Tok, usize, usize)>,
    pos: usize,
    origin: Origin,
    depth: usize,
}

/// Parses one expression string.
pub(crate) fn parse_expr(text: &str, origin: Origin) -> Result<Expr, ParseError> {
    let mut p = Parser::new(text, origin)?;
    let e = p.expr()?;
    p.expect_end()?;
    Ok(e)
}

/// Parses a domain condition such as `abs(q) < pi/2` or `0 < q < 1`.
pub(crate) fn parse_condition(text: &str, origin: Origin) -> Result<Condition, ParseError> {
    let mut p = Parser::new(text, origin)?;
    let mut operands = vec![p.expr()?];
    let (mut less, mut inclusive) = (Vec::new(), Vec::new());
    while let Tok::Compare {
        less: l,
        inclusive: incl,
    } = p.peek().clone()
    {
        p.pos += 1;
        less.push(l);
        inclusive.push(incl);
        operands.push(p.expr()?);
    }
    p.expect_end()?;
    if less.is_empty() {
        let (_, s, e) = p.tokens[0].clone();
        return Err(p.err(
            s,
            e.max(s + 1),
            "a domain needs a comparison with `<` or `>`",
        ));
    }
    Ok(Condition {
        operands,
        less,
        inclusive,
    })
}

impl Parser {
    fn new(text: &str, origin: Origin) -> Result<Self, ParseError> {
        Ok(Parser {
            tokens: lex(text, origin)?,
            pos: 0,
            origin,
            depth: 0,
        })
    }

    fn err(&self, start: usize, end: usize, message: impl Into<String>) -> ParseError {
        ParseError {
            span: self.origin.span(start, end),
            message: message.into(),
        }
    }

    fn peek(&self) -> &Tok {
        &self.tokens[self.pos].0
    }

    fn here(&self) -> (usize, usize) {
        let (_, s, e) = &self.tokens[self.pos];
        (*s, *e)
    }

    fn unexpected(&self, wanted: &str) -> ParseError {
        let (s, e) = self.here();
        let found = match self.peek() {
            Tok::End => "end of expression".to_owned(),
            Tok::Num(_) => "a number".to_owned(),
            Tok::Ident(n) => format!("`{n}`"),
            Tok::Sym(c) => format!("`{c}`"),
            Tok::Compare { .. } => "a comparison".to_owned(),
        };
        self.err(s, e.max(s + 1), format!("expected {wanted}, found {found}"))
    }

    fn expect_end(&self) -> Result<(), ParseError> {
        if *self.peek() == Tok::End {
            Ok(())
        } else {
            Err(self.unexpected("an operator or the end of the expression"))
        }
    }

    fn eat(&mut self, c: char) -> bool {
        if *self.peek() == Tok::Sym(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn expect(&mut self, c: char) -> Result<(), ParseError> {
        if self.eat(c) {
            Ok(())
        } else {
            Err(self.unexpected(&format!("`{c}`")))
        }
    }

    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            let (s, e) = self.here();
            return Err(self.err(
                s,
                e,
                format!("expression nested more than {MAX_DEPTH} deep"),
            ));
        }
        Ok(())
    }

    fn node(&self, kind: ExprKind, start: usize, end: usize) -> Expr {
        Expr {
            kind,
            span: self.origin.span(start, end),
        }
    }

    fn expr(&mut self) -> Result<Expr, ParseError> {
        self.enter()?;
        let first = self.term()?;
        let mut terms = vec![(false, first)];
        loop {
            let minus = match self.peek() {
                Tok::Sym('+') => false,
                Tok::Sym('-') => true,
                _ => break,
            };
            self.pos += 1;
            terms.push((minus, self.term()?));
        }
        self.depth -= 1;
        Ok(chain(terms, ExprKind::Sum))
    }

    fn term(&mut self) -> Result<Expr, ParseError> {
        let first = self.unary()?;
        let mut factors = vec![(false, first)];
        loop {
            let divide = match self.peek() {
                Tok::Sym('*') => false,
                Tok::Sym('/') => true,
                _ => break,
            };
            self.pos += 1;
            factors.push((divide, self.unary()?));
        }
        Ok(chain(factors, ExprKind::Product))
    }

    fn unary(&mut self) -> Result<Expr, ParseError> {
        let (s, _) = self.here();
        if self.eat('-') {
            self.enter()?;
            let inner = self.unary()?;
            self.depth -= 1;
            let span = self.origin.span(s, s).join(inner.span);
            return Ok(Expr {
                kind: ExprKind::Neg(Box::new(inner)),
                span,
            });
        }
        if self.eat('+') {
            self.enter()?;
            let inner = self.unary()?;
            self.depth -= 1;
            return Ok(inner);
        }
        self.power()
    }

    fn power(&mut self) -> Result<Expr, ParseError> {
        let base = self.postfix()?;
        if self.eat('^') {
            self.enter()?;
            // right-associative, and `x^-1` is allowed
            let exponent = self.unary()?;
            self.depth -= 1;
            let span = base.span.join(exponent.span);
            return Ok(Expr {
                kind: ExprKind::Power(Box::new(base), Box::new(exponent)),
                span,
            });
        }
        Ok(base)
    }

    fn postfix(&mut self) -> Result<Expr, ParseError> {
        let mut e = self.primary()?;
        // each index nests the tree one level deeper, so each one counts towards the depth
        let entered = self.depth;
        while *self.peek() == Tok::Sym('[') {
            self.pos += 1;
            self.enter()?;
            let index = self.expr()?;
            let (_, end) = self.here();
            self.expect(']')?;
            let span = e.span.join(self.origin.span(end - 1, end));
            e = Expr {
                kind: ExprKind::Index(Box::new(e), Box::new(index)),
                span,
            };
        }
        self.depth = entered;
        Ok(e)
    }

    fn primary(&mut self) -> Result<Expr, ParseError> {
        let (s, e) = self.here();
        match self.peek().clone() {
            Tok::Num(v) => {
                self.pos += 1;
                Ok(self.node(ExprKind::Number(v), s, e))
            }
            Tok::Ident(name) => {
                self.pos += 1;
                if self.eat('(') {
                    self.enter()?;
                    let mut args = Vec::new();
                    if !self.eat(')') {
                        loop {
                            args.push(self.expr()?);
                            if self.eat(')') {
                                break;
                            }
                            if !self.eat(',') {
                                return Err(self.unexpected("`,` or `)`"));
                            }
                        }
                    }
                    self.depth -= 1;
                    let end = self.tokens[self.pos - 1].2;
                    let name_span = self.origin.span(s, e);
                    Ok(self.node(
                        ExprKind::Call {
                            name,
                            name_span,
                            args,
                        },
                        s,
                        end,
                    ))
                } else {
                    Ok(self.node(ExprKind::Name(name), s, e))
                }
            }
            Tok::Sym('(') => {
                self.pos += 1;
                self.enter()?;
                let inner = self.expr()?;
                self.depth -= 1;
                self.expect(')')?;
                let end = self.tokens[self.pos - 1].2;
                Ok(Expr {
                    kind: inner.kind,
                    span: self.origin.span(s, end),
                })
            }
            Tok::Sym('[') => {
                self.pos += 1;
                self.enter()?;
                let mut items = Vec::new();
                if !self.eat(']') {
                    loop {
                        items.push(self.expr()?);
                        if self.eat(']') {
                            break;
                        }
                        if !self.eat(',') {
                            return Err(self.unexpected("`,` or `]`"));
                        }
                    }
                }
                self.depth -= 1;
                let end = self.tokens[self.pos - 1].2;
                Ok(self.node(ExprKind::List(items), s, end))
            }
            _ => Err(self.unexpected("a number, a name, `(` or `[`")),
        }
    }
}

/// One operand alone, or a flat chain of two or more with the span of all of them.
fn chain(mut operands: Vec<(bool, Expr)>, kind: fn(Vec<(bool, Expr)>) -> ExprKind) -> Expr {
    if operands.len() == 1 {
        return operands.pop().expect("one operand").1;
    }
    let span = operands[0].1.span.join(operands[operands.len() - 1].1.span);
    Expr {
        kind: kind(operands),
        span,
    }
}
