"""Minimal, independent reader of scalar `.cuik` files (FORMATS.md section 1).

It understands exactly what the examples use: [CONSTANTS] with constant expressions,
variable blocks with `name : [lo, hi]` or `name ~ [-pi, pi]` ranges, scalar equations
(sums of monomials compared with `=`, `<=`, `>=`) in the equation sections, and a
[SEARCH] section (ignored). Matrix equations are rejected. The reader is deliberately
written from the format description, not from the C++ parser, so the two can cross-check.

Plain python3 standard library only.
"""

import math
import re

KEYWORDS = {
    "DEPTH", "FIRST", "BREADTH", "MIN", "INF", "PI", "SIN", "COS", "TAN", "COT", "ACOS",
    "ASIN", "ATAN", "ATAN2", "EXP", "PWP", "SQRT", "ABS", "DIFF", "PARAMETER", "PRINT",
    "TR", "TX", "TY", "TZ", "TV", "PA", "RX", "RY", "RZ", "DRX", "DRY", "DRZ", "DPA_U",
    "DPA_V", "DDRX", "DDRY", "DDRZ", "DDPA_UU", "DDPA_UV", "DDPA_VV", "ID", "ZE",
}

VAR_SECTIONS = {"SYSTEM VARS", "SECONDARY VARS", "DUMMY VARS", "CARTESIAN VARS",
                "NON DYNAMIC VARS"}
EQ_SECTIONS = {"SYSTEM EQS", "COORD EQS", "DUMMY EQS", "NON DYNAMIC EQS"}

_FUNCS1 = {
    "SIN": math.sin, "COS": math.cos, "TAN": math.tan, "COT": lambda v: 1.0 / math.tan(v),
    "ACOS": math.acos, "ASIN": math.asin, "ATAN": math.atan, "EXP": math.exp,
    "SQRT": math.sqrt, "ABS": abs, "PWP": lambda v: v * v if v < 0 else 0.0,
}

_TOKEN_RE = re.compile(r"""
    (?P<num>(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?) |
    (?P<id>[A-Za-z][A-Za-z0-9_]*) |
    (?P<op>:=|<=|>=|==|!=|\^-1|[-+*/^(),;:\[\]~=<>?])
""", re.VERBOSE)


class CuikError(Exception):
    """Input error with a line number."""


def _strip_comments(text):
    """Replaces comments by blanks, keeping line structure."""
    out = []
    i, n = 0, len(text)
    while i < n:
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join("\n" if c == "\n" else " " for c in text[i:j]))
            i = j
        elif text[i] in "%#" or text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def _tokenize(text, line0):
    """Tokens (kind, value, line) of a section body."""
    toks = []
    line = line0
    i = 0
    while i < len(text):
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
            continue
        if c.isspace():
            i += 1
            continue
        m = _TOKEN_RE.match(text, i)
        if not m:
            raise CuikError("line %d: unexpected character %r" % (line, c))
        kind = m.lastgroup
        toks.append((kind, m.group(kind), line))
        i = m.end()
    return toks


class _Stream:
    def __init__(self, toks):
        self.toks = toks
        self.i = 0

    def peek(self, k=0):
        j = self.i + k
        return self.toks[j] if j < len(self.toks) else (None, None, -1)

    def next(self):
        t = self.peek()
        self.i += 1
        return t

    def expect(self, value):
        t = self.next()
        if t[1] != value:
            raise CuikError("line %d: expected %r, got %r" % (t[2], value, t[1]))
        return t

    def done(self):
        return self.i >= len(self.toks)


class CuikSystem:
    """A parsed scalar system: constants, ordered variables, equations."""

    def __init__(self):
        self.constants = {}
        self.variables = []          # ordered names
        self.ranges = {}             # name -> (lo, hi)
        self.kinds = {}              # name -> section name
        self.circular = set()
        self.equations = []          # list of Equation

    # ---- constant expressions -------------------------------------------------------
    def _const_expr(self, s):
        v = self._const_add(s)
        return v

    def _const_add(self, s):
        v = self._const_mul(s)
        while s.peek()[1] in ("+", "-"):
            op = s.next()[1]
            w = self._const_mul(s)
            v = v + w if op == "+" else v - w
        return v

    def _const_mul(self, s):
        v = self._const_unary(s)
        while s.peek()[1] in ("*", "/"):
            op = s.next()[1]
            w = self._const_unary(s)
            v = v * w if op == "*" else v / w
        return v

    def _const_unary(self, s):
        if s.peek()[1] in ("+", "-"):
            op = s.next()[1]
            v = self._const_unary(s)
            return -v if op == "-" else v
        return self._const_pow(s)

    def _const_pow(self, s):
        v = self._const_atom(s)
        if s.peek()[1] == "^":
            s.next()
            w = self._const_unary(s)
            v = v ** w
        return v

    def _const_atom(self, s):
        kind, val, line = s.next()
        if kind == "num":
            return float(val)
        if val == "(":
            v = self._const_expr(s)
            s.expect(")")
            return v
        if kind == "id":
            up = val.upper()
            if up == "PI":
                return math.pi
            if up == "INF":
                return math.inf
            if up in _FUNCS1:
                s.expect("(")
                a = self._const_expr(s)
                s.expect(")")
                return _FUNCS1[up](a)
            if up == "ATAN2":
                s.expect("(")
                a = self._const_expr(s)
                s.expect(",")
                b = self._const_expr(s)
                s.expect(")")
                return math.atan2(a, b)
            if val in self.constants:
                return self.constants[val]
            if val in self.ranges:
                raise CuikError("line %d: No operation is allowed with variables" % line)
            raise CuikError("line %d: unknown constant %r" % (line, val))
        raise CuikError("line %d: unexpected token %r in expression" % (line, val))

    # ---- sections ---------------------------------------------------------------------
    def _check_name(self, name, line):
        if name.upper() in KEYWORDS:
            raise CuikError("line %d: %r is a reserved keyword" % (line, name))
        if name in self.constants or name in self.ranges:
            raise CuikError("line %d: %r redefined" % (line, name))

    def _parse_constants(self, s):
        while not s.done():
            kind, name, line = s.next()
            if kind == "id" and name.upper() == "PRINT":
                s.next()
                continue
            if kind != "id":
                raise CuikError("line %d: constant name expected" % line)
            self._check_name(name, line)
            s.expect(":=")
            self.constants[name] = self._const_expr(s)

    def _parse_vars(self, s, section):
        while not s.done():
            kind, name, line = s.next()
            if kind != "id":
                raise CuikError("line %d: variable name expected, got %r" % (line, name))
            self._check_name(name, line)
            sep = s.next()[1]
            if sep not in (":", "~"):
                raise CuikError("line %d: ':' or '~' expected after %s" % (line, name))
            s.expect("[")
            lo = self._const_expr(s)
            s.expect(",")
            hi = self._const_expr(s)
            s.expect("]")
            if not lo <= hi:
                raise CuikError("line %d: empty range for %s" % (line, name))
            if sep == "~":
                if abs(lo + math.pi) > 1e-12 or abs(hi - math.pi) > 1e-12:
                    raise CuikError("line %d: circular range must be [-pi,pi]" % line)
                self.circular.add(name)
            self.variables.append(name)
            self.ranges[name] = (lo, hi)
            self.kinds[name] = section

    def _parse_monomial_items(self, s, coef):
        """Parses item (* item)*; returns (coef, factors) with factors {key: power}."""
        factors = {}
        while True:
            kind, val, line = s.next()
            base_coef, key = 1.0, None
            if kind == "num":
                base_coef = float(val)
            elif kind == "id":
                up = val.upper()
                if up == "PI":
                    base_coef = math.pi
                elif up in ("SIN", "COS", "TAN", "EXP", "PWP"):
                    s.expect("(")
                    t = s.peek()
                    if t[0] == "id" and t[1] in self.ranges and s.peek(1)[1] == ")":
                        s.next()
                        key = (up, t[1])
                    else:
                        base_coef = _FUNCS1[up](self._const_expr(s))
                    s.expect(")")
                elif val in self.constants:
                    base_coef = self.constants[val]
                elif val in self.ranges:
                    key = ("VAR", val)
                else:
                    raise CuikError("line %d: unknown identifier %r" % (line, val))
            else:
                raise CuikError("line %d: unexpected %r in equation" % (line, val))
            power = 1
            if s.peek()[1] == "^":
                s.next()
                sign = 1
                if s.peek()[1] in ("-", "+"):
                    sign = -1 if s.next()[1] == "-" else 1
                k, pv, pl = s.next()
                if k != "num" or not re.fullmatch(r"\d+", pv):
                    raise CuikError("line %d: integer power expected" % pl)
                power = sign * int(pv)
            if key is None:
                coef *= base_coef ** power
            else:
                factors[key] = factors.get(key, 0) + power
            if s.peek()[1] != "*":
                return coef, factors
            s.next()

    def _parse_sum(self, s):
        monos = []
        while True:
            sign = 1.0
            if s.peek()[1] in ("+", "-"):
                sign = -1.0 if s.next()[1] == "-" else 1.0
            monos.append(self._parse_monomial_items(s, sign))
            if s.peek()[1] not in ("+", "-"):
                return monos

    def _parse_eqs(self, s, section):
        while not s.done():
            line = s.peek()[2]
            lhs = self._parse_sum(s)
            cmp_ = s.next()[1]
            if cmp_ not in ("=", "<=", ">="):
                raise CuikError("line %d: comparison expected (matrix equations unsupported)"
                                % line)
            rhs = self._parse_sum(s)
            s.expect(";")
            self.equations.append(Equation(lhs, rhs, cmp_, section, line))


class Equation:
    """sum(monomials) cmp rhs, with every monomial moved to the left."""

    def __init__(self, lhs, rhs, cmp_, section, line):
        self.cmp = cmp_
        self.section = section
        self.line = line
        self.monomials = []  # (coef, {key: power}) with at least one factor
        self.rhs = 0.0
        for sign, side in ((1.0, lhs), (-1.0, rhs)):
            for coef, factors in side:
                if factors:
                    self.monomials.append((sign * coef, factors))
                else:
                    self.rhs -= sign * coef

    def variables(self):
        return sorted({k[1] for _, f in self.monomials for k in f})

    def residual(self, point):
        """Left-hand value minus right-hand constant at a {var: value} point."""
        total = 0.0
        for coef, factors in self.monomials:
            term = coef
            for (fn, var), p in factors.items():
                term *= _eval_factor(fn, point[var]) ** p
            total += term
        return total - self.rhs

    def gradient(self, point):
        """{var: d residual / d var} at the point."""
        g = {}
        for coef, factors in self.monomials:
            vals = {k: _eval_factor(k[0], point[k[1]]) for k in factors}
            for k, p in factors.items():
                d = coef * p * vals[k] ** (p - 1) * _eval_dfactor(k[0], point[k[1]])
                for k2, p2 in factors.items():
                    if k2 != k:
                        d *= vals[k2] ** p2
                g[k[1]] = g.get(k[1], 0.0) + d
        return g

    def is_polynomial(self):
        return all(k[0] == "VAR" for _, f in self.monomials for k in f)

    def max_degree(self):
        return max((sum(f.values()) for _, f in self.monomials), default=0)


def _eval_factor(fn, v):
    if fn == "VAR":
        return v
    if fn == "PWP":
        return v * v if v < 0 else 0.0
    return _FUNCS1[fn](v)


def _eval_dfactor(fn, v):
    return {"VAR": 1.0, "SIN": math.cos(v), "COS": -math.sin(v),
            "TAN": 1.0 / math.cos(v) ** 2, "EXP": math.exp(v),
            "PWP": 2 * v if v < 0 else 0.0}[fn]


_SECTION_RE = re.compile(r"\[\s*([A-Za-z][A-Za-z ]*?)\s*\]")


def parse_text(text):
    """Parses `.cuik` text into a CuikSystem (raises CuikError)."""
    if "{" in text:
        raise CuikError("line %d: the character '{' is forbidden"
                        % (text[:text.index("{")].count("\n") + 1))
    clean = _strip_comments(text)
    system = CuikSystem()
    # Split at section headers. A '[' that starts a range follows ':' or '~', so only
    # brackets whose content is a known section name count as headers.
    known = VAR_SECTIONS | EQ_SECTIONS | {"CONSTANTS", "SEARCH", "VELOCITY VARS",
                                          "VELOCITY EQS"}
    pieces = []
    pos = 0
    current, start_line = None, 1
    for m in _SECTION_RE.finditer(clean):
        name = " ".join(m.group(1).upper().split())
        if name not in known:
            continue
        pieces.append((current, clean[pos:m.start()], start_line))
        current = name
        pos = m.end()
        start_line = clean[:pos].count("\n") + 1
    pieces.append((current, clean[pos:], start_line))
    for name, body, line in pieces:
        toks = _tokenize(body, line)
        s = _Stream(toks)
        if name is None:
            if toks:
                raise CuikError("line %d: text before the first section" % toks[0][2])
        elif name == "CONSTANTS":
            system._parse_constants(s)
        elif name in VAR_SECTIONS:
            system._parse_vars(s, name)
        elif name in EQ_SECTIONS:
            system._parse_eqs(s, name)
        elif name == "SEARCH":
            pass
        else:
            raise CuikError("section %s not supported by this checker" % name)
    return system


def parse_file(path):
    with open(path) as f:
        return parse_text(f.read())
