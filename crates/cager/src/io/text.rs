//! Shared helpers of the text parsers: lines, tokens and numbers on raw bytes (no per-line
//! allocation, tolerant of `\r\n` and of non-UTF-8 comments).

/// Lines of `data` with their 1-based numbers, without the `\n` / `\r\n` terminator.
pub(super) struct Lines<'a> {
    data: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> Lines<'a> {
    pub(super) fn new(data: &'a [u8]) -> Self {
        Lines {
            data,
            pos: 0,
            line: 0,
        }
    }

    /// Byte offset of the start of the next line.
    pub(super) fn pos(&self) -> usize {
        self.pos
    }

    /// 1-based number of the line last returned (0 before the first).
    pub(super) fn line(&self) -> usize {
        self.line
    }

    /// The next line that still has a token once its `#` comment is removed.
    pub(super) fn next_content(&mut self) -> Option<(usize, &'a [u8])> {
        for (n, l) in self.by_ref() {
            let l = strip_comment(l);
            if tokens(l).next().is_some() {
                return Some((n, l));
            }
        }
        None
    }
}

impl<'a> Iterator for Lines<'a> {
    type Item = (usize, &'a [u8]);

    fn next(&mut self) -> Option<Self::Item> {
        let rest = self.data.get(self.pos..)?;
        if rest.is_empty() {
            return None;
        }
        let (mut line, advance) = match rest.iter().position(|&b| b == b'\n') {
            Some(i) => (&rest[..i], i + 1),
            None => (rest, rest.len()),
        };
        if let Some(stripped) = line.strip_suffix(b"\r") {
            line = stripped;
        }
        self.pos += advance;
        self.line += 1;
        Some((self.line, line))
    }
}

/// `line` up to its first `#`.
pub(super) fn strip_comment(line: &[u8]) -> &[u8] {
    match line.iter().position(|&b| b == b'#') {
        Some(i) => &line[..i],
        None => line,
    }
}

/// Whitespace-separated tokens of `line`.
pub(super) fn tokens(line: &[u8]) -> Tokens<'_> {
    Tokens { s: line, i: 0 }
}

/// Iterator over the whitespace-separated tokens of a line (hand-rolled: hot in OBJ parsing).
pub(super) struct Tokens<'a> {
    s: &'a [u8],
    i: usize,
}

impl<'a> Iterator for Tokens<'a> {
    type Item = &'a [u8];

    #[inline]
    fn next(&mut self) -> Option<&'a [u8]> {
        let s = self.s;
        let mut i = self.i;
        while i < s.len() && s[i].is_ascii_whitespace() {
            i += 1;
        }
        let start = i;
        while i < s.len() && !s[i].is_ascii_whitespace() {
            i += 1;
        }
        self.i = i;
        if i > start {
            s.get(start..i)
        } else {
            None
        }
    }
}

/// A decimal floating-point number (Rust syntax: `1`, `-2.5`, `1e-3`, `inf`, `nan`...).
#[inline]
pub(super) fn parse_f64(tok: &[u8]) -> Option<f64> {
    fast_decimal(tok).or_else(|| std::str::from_utf8(tok).ok()?.parse().ok())
}

/// Fast path for plain decimals `-?d*.d*` whose digits form an integer up to 2^53 with at most 22
/// fractional digits: mantissa and power of ten are then exact doubles, so one correctly rounded
/// division gives the correctly rounded value (Clinger). `None` hands over to the full parser.
#[inline]
fn fast_decimal(tok: &[u8]) -> Option<f64> {
    const POW10: [f64; 23] = [
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
        1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
    ];
    let (neg, digits) = match tok.split_first()? {
        (b'-', rest) => (true, rest),
        (b'+', rest) => (false, rest),
        _ => (false, tok),
    };
    let mut m: u64 = 0;
    let mut frac: Option<usize> = None;
    let mut nd = 0usize;
    for &c in digits {
        if c.is_ascii_digit() {
            if nd >= 19 {
                return None;
            }
            m = m * 10 + u64::from(c - b'0');
            nd += 1;
            if let Some(f) = frac.as_mut() {
                *f += 1;
            }
        } else if c == b'.' && frac.is_none() {
            frac = Some(0);
        } else {
            return None;
        }
    }
    if nd == 0 || m > (1u64 << 53) {
        return None;
    }
    let v = m as f64 / *POW10.get(frac.unwrap_or(0))?;
    Some(if neg { -v } else { v })
}

/// A decimal integer with an optional sign; `None` on overflow or any other character.
pub(super) fn parse_i64(tok: &[u8]) -> Option<i64> {
    let (neg, digits) = match tok.split_first()? {
        (b'-', rest) => (true, rest),
        (b'+', rest) => (false, rest),
        _ => (false, tok),
    };
    if digits.is_empty() {
        return None;
    }
    let mut v: i64 = 0;
    for &d in digits {
        if !d.is_ascii_digit() {
            return None;
        }
        let digit = i64::from(d - b'0');
        v = v.checked_mul(10)?;
        v = if neg {
            v.checked_sub(digit)?
        } else {
            v.checked_add(digit)?
        };
    }
    Some(v)
}

/// A token quoted for an error message (lossy, at most 40 characters).
pub(super) fn show(tok: &[u8]) -> String {
    let s = String::from_utf8_lossy(tok);
    if s.chars().count() > 40 {
        let cut: String = s.chars().take(40).collect();
        format!("'{cut}...'")
    } else {
        format!("'{s}'")
    }
}

/// A coordinate token: a finite number, or the message saying what is wrong with it.
pub(super) fn parse_coord(tok: &[u8]) -> std::result::Result<f64, String> {
    match parse_f64(tok) {
        Some(x) if x.is_finite() => Ok(x),
        Some(_) => Err(format!("non-finite coordinate {}", show(tok))),
        None => Err(format!("bad number {} (expected a coordinate)", show(tok))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_handle_crlf_and_missing_final_newline() {
        let v: Vec<_> = Lines::new(b"a\r\nb\n\nc").collect();
        assert_eq!(
            v,
            vec![
                (1, &b"a"[..]),
                (2, &b"b"[..]),
                (3, &b""[..]),
                (4, &b"c"[..])
            ]
        );
    }

    #[test]
    fn fast_path_agrees_with_std() {
        let cases = [
            "0",
            "-0",
            "1",
            "0.1",
            "-0.338578",
            "123456789.123456",
            "9007199254740992",
            "9007199254740993",
            "0.0000000000000000000001",
            "1.",
            ".5",
            "-.5",
            "+2.25",
            "3.14159265358979",
            "0.30000000000000004",
            "1e5",
            "1.5E-3",
            "inf",
            "-nan",
            "",
            ".",
            "-",
            "1.2.3",
            "12345678901234567890",
        ];
        for c in cases {
            let want: Option<f64> = c.parse().ok();
            let got = parse_f64(c.as_bytes());
            assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits), "{c}");
        }
        let mut x = 0x9E3779B97F4A7C15u64;
        for _ in 0..20000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let digits = (x % 16 + 1) as usize;
            let point = (x >> 8) as usize % (digits + 1);
            let mut s = String::new();
            for k in 0..digits {
                if k == point {
                    s.push('.');
                }
                s.push(char::from(b'0' + ((x >> (12 + 3 * k)) % 10) as u8));
            }
            let want: f64 = s.parse().unwrap();
            assert_eq!(
                parse_f64(s.as_bytes()).map(f64::to_bits),
                Some(want.to_bits()),
                "{s}"
            );
        }
    }

    #[test]
    fn integers() {
        assert_eq!(parse_i64(b"-12"), Some(-12));
        assert_eq!(parse_i64(b"+7"), Some(7));
        assert_eq!(parse_i64(b"-9223372036854775808"), Some(i64::MIN));
        assert_eq!(parse_i64(b"9223372036854775808"), None);
        assert_eq!(parse_i64(b"1.0"), None);
        assert_eq!(parse_i64(b"-"), None);
        assert_eq!(parse_i64(b""), None);
    }
}
