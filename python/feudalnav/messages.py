"""FeudalNav's message types in Python, read from their IDL: typed objects and their XCDR2 bytes.

Every message type of a FeudalNav build is defined in IDL (framework/idl/, actors/idl/); this module
parses that text (the subset the project uses: modules, structs, primitives, fixed arrays, strings,
bounded and unbounded sequences of primitives) and makes, for each struct, a class with the IDL's
field names and a codec for XCDR2 (little-endian, final structs: what DDS and MCAP recordings carry).

    types = MessageTypes(schema_text)
    Waypoint = types["fn::Waypoint"]
    w = Waypoint(x=320.5, y=240.0, source=0)
    assert types.decode("fn::Waypoint", types.encode(w)) == w
"""
import re
import struct

__all__ = ["MessageTypes"]

# IDL primitive -> (struct format, size). XCDR2 aligns to min(size, 4).
_PRIMITIVES = {
    "boolean": ("?", 1), "octet": ("B", 1), "char": ("c", 1), "int8": ("b", 1), "uint8": ("B", 1),
    "int16": ("h", 2), "short": ("h", 2), "uint16": ("H", 2), "unsigned short": ("H", 2),
    "int32": ("i", 4), "long": ("i", 4), "uint32": ("I", 4), "unsigned long": ("I", 4),
    "int64": ("q", 8), "long long": ("q", 8), "uint64": ("Q", 8), "unsigned long long": ("Q", 8),
    "float": ("f", 4), "double": ("d", 8),
}
_TOKEN = re.compile(r"\s*(::|[A-Za-z_][A-Za-z0-9_]*|\d+|[{}<>\[\];,@()=])")


class _Reader:
    def __init__(self, data):
        self.data, self.at = memoryview(data), 0

    def align(self, n):
        self.at += (-self.at) % min(n, 4)

    def take(self, fmt, size):
        self.align(size)
        if self.at + size > len(self.data):
            raise ValueError("message bytes end early")
        v = struct.unpack_from("<" + fmt, self.data, self.at)[0]
        self.at += size
        return v

    def raw(self, n):
        if self.at + n > len(self.data):
            raise ValueError("message bytes end early")
        b = bytes(self.data[self.at:self.at + n])
        self.at += n
        return b


class _Writer:
    def __init__(self):
        self.out = bytearray()

    def align(self, n):
        self.out += b"\0" * ((-len(self.out)) % min(n, 4))

    def put(self, fmt, size, value):
        self.align(size)
        self.out += struct.pack("<" + fmt, value)


def _zero(kind):
    return False if kind[0] == "boolean" else 0.0 if kind[0] in ("float", "double") else 0


class _Field:
    """One member: kind is ("prim", name) | ("string",) | ("struct", type) with `array` (a length
    or None) and `sequence` (True for sequence<>)."""

    def __init__(self, name, base, array=None, sequence=False):
        self.name, self.base, self.array, self.sequence = name, base, array, sequence


class MessageTypes:
    """The message types of an IDL text, by IDL name ("fn::GoalMatch"): types[name] is its class."""

    def __init__(self, idl_text):
        self._structs = {}  # name -> [fields]
        self._classes = {}
        self._parse(idl_text)

    # --- parsing -----------------------------------------------------------------------------
    def _parse(self, text):
        text = re.sub(r"//[^\n]*", "", text)
        text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
        text = re.sub(r"^\s*#[^\n]*", "", text, flags=re.M)
        tokens = _TOKEN.findall(text)
        scope, i = [], 0

        def skip_annotation(j):
            j += 1  # '@' name
            j += 1
            if j < len(tokens) and tokens[j] == "(":
                while tokens[j] != ")":
                    j += 1
                j += 1
            return j

        while i < len(tokens):
            t = tokens[i]
            if t == "@":
                i = skip_annotation(i)
            elif t == "module":
                scope.append(tokens[i + 1])
                i += 3  # module name {
            elif t == "}":
                if scope:
                    scope.pop()
                i += 2 if i + 1 < len(tokens) and tokens[i + 1] == ";" else 1
            elif t == "struct":
                name = "::".join(scope + [tokens[i + 1]])
                i += 3  # struct Name {
                fields = []
                while tokens[i] != "}":
                    if tokens[i] == "@":
                        i = skip_annotation(i)
                        continue
                    base, sequence = [], False
                    if tokens[i] == "sequence":
                        sequence = True
                        i += 2  # sequence <
                        while tokens[i] not in (">", ","):
                            base.append(tokens[i])
                            i += 1
                        while tokens[i] != ">":
                            i += 1
                        i += 1
                    else:
                        while tokens[i + 1] not in (";", "["):
                            base.append(tokens[i])
                            i += 1
                    fname = tokens[i]
                    i += 1
                    array = None
                    if tokens[i] == "[":
                        array = int(tokens[i + 1])
                        i += 3
                    i += 1  # ;
                    fields.append(_Field(fname, self._resolve(" ".join(base).replace(" :: ", "::"), scope), array,
                                         sequence))
                self._structs[name] = fields
                i += 2  # } ;
            else:
                i += 1  # const, enum, typedef: not used by message types (an error if a struct needs one)

    def _resolve(self, base, scope):
        if base in _PRIMITIVES:
            return ("prim", base)
        if base == "string":
            return ("string",)
        base = base.lstrip(":")
        for k in range(len(scope), -1, -1):  # innermost scope first, as IDL looks names up
            candidate = "::".join(scope[:k] + [base])
            if candidate in self._structs:
                return ("struct", candidate)
        raise ValueError(f"IDL type '{base}' is not a primitive, string or earlier struct")

    # --- classes -----------------------------------------------------------------------------
    def names(self):
        return sorted(self._structs)

    def __contains__(self, name):
        return name in self._structs

    def __getitem__(self, name):
        if name not in self._classes:
            if name not in self._structs:
                raise KeyError(f"no message type '{name}' (known: {', '.join(self.names())})")
            self._classes[name] = self._make_class(name)
        return self._classes[name]

    def _default(self, f):
        if f.sequence:
            return b"" if f.base == ("prim", "uint8") or f.base == ("prim", "octet") else []
        one = (lambda: self[f.base[1]]()) if f.base[0] == "struct" else (lambda: "") if f.base[0] == "string" else (
            lambda: _zero(f.base[1:]))
        return [one() for _ in range(f.array)] if f.array else one()

    def _make_class(self, name):
        fields = self._structs[name]
        names = tuple(f.name for f in fields)
        types = self

        def __init__(self, **values):
            unknown = set(values) - set(names)
            if unknown:
                raise TypeError(f"{name} has no field {', '.join(sorted(unknown))} (fields: {', '.join(names)})")
            for f in fields:
                setattr(self, f.name, values[f.name] if f.name in values else types._default(f))

        def __repr__(self):
            return name.split("::")[-1] + "(" + ", ".join(f"{n}={getattr(self, n)!r}" for n in names) + ")"

        def __eq__(self, other):
            return type(other) is type(self) and all(getattr(self, n) == getattr(other, n) for n in names)

        cls = type(name.split("::")[-1], (), {"__slots__": names, "__init__": __init__, "__repr__": __repr__,
                                              "__eq__": __eq__, "__hash__": None, "idl_name": name,
                                              "fields": names, "__doc__": f"The IDL struct {name}."})
        return cls

    # --- XCDR2 -------------------------------------------------------------------------------
    def encode(self, message, name=None):
        """The XCDR2 bytes of `message` (an instance of one of these classes, or a dict for `name`)."""
        name = name or message.idl_name
        if isinstance(message, dict):
            message = self[name](**message)
        w = _Writer()
        self._write(w, name, message)
        return bytes(w.out)

    def decode(self, name, data):
        """The message of type `name` that the XCDR2 bytes `data` hold."""
        r = _Reader(data)
        return self._read(r, name)

    def _write_one(self, w, base, value, where):
        if base[0] == "prim":
            fmt, size = _PRIMITIVES[base[1]]
            try:
                w.put(fmt, size, value)
            except struct.error as e:
                raise TypeError(f"{where}: {value!r} is not a {base[1]} ({e})") from None
        elif base[0] == "string":
            b = str(value).encode("utf-8") + b"\0"
            w.put("I", 4, len(b))
            w.out += b
        else:
            self._write(w, base[1], value)

    def _write(self, w, name, message):
        for f in self._structs[name]:
            value = getattr(message, f.name) if not isinstance(message, dict) else message.get(f.name)
            where = f"{name}.{f.name}"
            if f.sequence or f.array:
                if f.base[0] != "prim":
                    raise TypeError(f"{where}: sequences and arrays of {f.base} are not supported in Python")
                fmt, size = _PRIMITIVES[f.base[1]]
                if isinstance(value, (bytes, bytearray, memoryview)) and size == 1:
                    items = bytes(value)
                else:
                    items = list(value)
                if f.array and len(items) != f.array:
                    raise TypeError(f"{where}: {len(items)} values for an array of {f.array}")
                if f.sequence:
                    w.put("I", 4, len(items))
                if isinstance(items, bytes):
                    w.out += items
                else:
                    w.align(size)
                    for v in items:
                        self._write_one(w, f.base, v, where)
            else:
                self._write_one(w, f.base, value, where)

    def _read_one(self, r, base):
        if base[0] == "prim":
            fmt, size = _PRIMITIVES[base[1]]
            return r.take(fmt, size)
        if base[0] == "string":
            n = r.take("I", 4)
            return r.raw(n)[:-1].decode("utf-8", "replace")
        return self._read(r, base[1])

    def _read(self, r, name):
        values = {}
        for f in self._structs[name]:
            if f.sequence or f.array:
                fmt, size = _PRIMITIVES[f.base[1]]
                n = r.take("I", 4) if f.sequence else f.array
                if size == 1 and f.base[1] in ("uint8", "octet") and f.sequence:
                    values[f.name] = r.raw(n)
                else:
                    values[f.name] = [self._read_one(r, f.base) for _ in range(n)]
            else:
                values[f.name] = self._read_one(r, f.base)
        return self[name](**values)
