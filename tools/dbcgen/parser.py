"""Line-oriented DBC parser (the subset coopnav uses, in standard Vector form).

Each statement must fit on one line (the project rule for CM_ comments too), so
every error can name the line it is on. Parsing only reads syntax; the checks
that need the whole file (overlaps, families, ranges) are in validate.py.
"""
from __future__ import annotations

import re

from .model import AttributeDef, Database, DbcError, Message, Signal

_TOKEN = re.compile(r'\s*(?:("(?:[^"\\]|\\.)*")|([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)'
                    r'|([A-Za-z_][A-Za-z0-9_]*)|([:;,|@()\[\]+\-]))')

_SG = re.compile(
    r'^SG_\s+(?P<name>[A-Za-z_][A-Za-z0-9_]*)\s*(?P<mux>[Mm]\d*M?)?\s*:\s*'
    r'(?P<start>\d+)\|(?P<length>\d+)@(?P<order>[01])(?P<sign>[+-])\s*'
    r'\(\s*(?P<factor>[^,\s()]+)\s*,\s*(?P<offset>[^,\s()]+)\s*\)\s*'
    r'\[\s*(?P<min>[^|\s\]]+)\s*\|\s*(?P<max>[^|\s\]]+)\s*\]\s*'
    r'"(?P<unit>[^"]*)"\s*(?P<receivers>[A-Za-z_][A-Za-z0-9_]*(?:\s*,\s*[A-Za-z_][A-Za-z0-9_]*)*)\s*$')

_SG_FORMAT = ('SG_ <Name> : <start>|<length>@1<+|-> (<factor>,<offset>) [<min>|<max>] '
              '"<unit>" <Receiver>[,<Receiver>...]')

_BO = re.compile(r'^BO_\s+(?P<id>\d+)\s+(?P<name>[A-Za-z_][A-Za-z0-9_]*)\s*:\s*(?P<dlc>\d+)\s+'
                 r'(?P<tx>[A-Za-z_][A-Za-z0-9_]*)\s*$')

# Statements accepted and not needed by the generator.
_IGNORED = {"BS_", "VAL_TABLE_", "BO_TX_BU_", "SIG_GROUP_", "BA_DEF_REL_", "BA_REL_",
            "BA_DEF_DEF_REL_", "BU_SG_REL_", "BU_BO_REL_"}
# Statements the coopnav codec cannot represent.
_UNSUPPORTED = {
    "SIG_VALTYPE_": "IEEE float signals (SIG_VALTYPE_) are not supported; use an integer signal with a factor",
    "SG_MUL_VAL_": "extended multiplexing (SG_MUL_VAL_) is not supported",
    "EV_": "environment variables (EV_) are not supported",
    "ENVVAR_DATA_": "environment variables (ENVVAR_DATA_) are not supported",
    "SGTYPE_": "signal types (SGTYPE_) are not supported",
}


class _Tokens:
    def __init__(self, path: str, lineno: int, text: str) -> None:
        self.path, self.lineno, self.items = path, lineno, []
        pos = 0
        text = text.rstrip()
        while pos < len(text):
            match = _TOKEN.match(text, pos)
            if not match or match.end() == pos:
                rest = text[pos:].lstrip()
                if rest.startswith('"'):
                    raise DbcError(path, lineno, "unterminated string: a quoted text must end on the "
                                   "same line (the project keeps every CM_ comment on one line)")
                raise DbcError(path, lineno, f"unexpected character {rest[:1]!r}")
            kind = next(i for i in range(1, 5) if match.group(i) is not None)
            value = match.group(kind)
            if kind == 1:
                value = value[1:-1].replace('\\"', '"').replace("\\\\", "\\")
            self.items.append((kind, value))
            pos = match.end()
        self.pos = 0

    def error(self, message: str) -> DbcError:
        return DbcError(self.path, self.lineno, message)

    def peek(self) -> str | None:
        return self.items[self.pos][1] if self.pos < len(self.items) else None

    def take(self, what: str) -> str:
        if self.pos >= len(self.items):
            raise self.error(f"expected {what} but the line ends")
        value = self.items[self.pos][1]
        self.pos += 1
        return value

    def take_kind(self, kind: int, what: str) -> str:
        if self.pos >= len(self.items) or self.items[self.pos][0] != kind:
            got = "end of line" if self.pos >= len(self.items) else repr(self.items[self.pos][1])
            raise self.error(f"expected {what}, got {got}")
        return self.take(what)

    def string(self, what: str) -> str:
        return self.take_kind(1, f"{what} (a quoted text)")

    def number(self, what: str) -> float:
        return float(self.take_kind(2, f"{what} (a number)"))

    def integer(self, what: str) -> int:
        text = self.take_kind(2, f"{what} (an integer)")
        try:
            return int(text)
        except ValueError:
            raise self.error(f"expected {what} (an integer), got {text!r}") from None

    def ident(self, what: str) -> str:
        return self.take_kind(3, f"{what} (a name)")

    def expect(self, punct: str) -> None:
        got = self.take(f"'{punct}'")
        if got != punct:
            raise self.error(f"expected '{punct}', got {got!r}")

    def end(self) -> None:
        self.expect(";")
        if self.pos != len(self.items):
            raise self.error(f"unexpected {self.items[self.pos][1]!r} after ';'")


def _number(path: str, lineno: int, text: str, what: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise DbcError(path, lineno, f"{what} {text!r} is not a number") from None


def _parse_signal(path: str, lineno: int, text: str) -> Signal:
    match = _SG.match(text)
    if not match:
        raise DbcError(path, lineno, f"bad SG_ syntax; expected {_SG_FORMAT}")
    if match.group("mux"):
        raise DbcError(path, lineno, f"signal {match.group('name')}: multiplexed signals "
                       f"('{match.group('mux')}') are not supported by the coopnav codec")
    return Signal(
        name=match.group("name"),
        start_bit=int(match.group("start")),
        length=int(match.group("length")),
        little_endian=match.group("order") == "1",
        is_signed=match.group("sign") == "-",
        factor=_number(path, lineno, match.group("factor"), "factor"),
        offset=_number(path, lineno, match.group("offset"), "offset"),
        minimum=_number(path, lineno, match.group("min"), "minimum"),
        maximum=_number(path, lineno, match.group("max"), "maximum"),
        unit=match.group("unit"),
        receivers=[r.strip() for r in match.group("receivers").split(",")],
        line=lineno)


class _Parser:
    def __init__(self, path: str) -> None:
        self.db = Database(path=path)
        self.path = path
        self.current: Message | None = None
        self.in_ns = False
        # (line, kind, payload) applied once every message is known
        self.pending: list[tuple[int, str, tuple]] = []

    def message_for(self, lineno: int, frame_id: int, what: str) -> Message:
        msg = self.db.message(frame_id)
        if msg is None:
            raise DbcError(self.path, lineno, f"{what} refers to message id {frame_id}, "
                           "which no BO_ defines")
        return msg

    def signal_for(self, lineno: int, frame_id: int, name: str, what: str) -> Signal:
        sig = self.message_for(lineno, frame_id, what).signal(name)
        if sig is None:
            raise DbcError(self.path, lineno, f"{what} refers to signal {name} of message "
                           f"{frame_id}, which has no such signal")
        return sig

    def line(self, lineno: int, raw: str) -> None:
        text = raw.strip()
        if not text or text.startswith("//"):
            return
        indented = raw[:1] in (" ", "\t")
        keyword = text.split(None, 1)[0].rstrip(":")
        if indented and self.in_ns and re.fullmatch(r"[A-Z_]+", text):
            return  # an entry of the NS_ list
        self.in_ns = False
        if keyword == "SG_":
            if self.current is None:
                raise DbcError(self.path, lineno, "SG_ outside a message: put it right under its BO_ line")
            self.current.signals.append(_parse_signal(self.path, lineno, text))
            return
        self.current = None
        if keyword == "NS_":
            self.in_ns = True
        elif keyword == "VERSION":
            tok = _Tokens(self.path, lineno, text)
            tok.take("VERSION")
            self.db.version = tok.string("the version")
        elif keyword == "BU_":
            self.db.nodes = text.split(":", 1)[1].split() if ":" in text else []
        elif keyword == "BO_":
            self.message(lineno, text)
        elif keyword == "CM_":
            self.comment(lineno, text)
        elif keyword == "BA_DEF_":
            self.attribute_def(lineno, text)
        elif keyword == "BA_DEF_DEF_":
            self.attribute_default(lineno, text)
        elif keyword == "BA_":
            self.pending.append((lineno, "BA_", (text,)))
        elif keyword == "VAL_":
            self.pending.append((lineno, "VAL_", (text,)))
        elif keyword in _IGNORED:
            return
        elif keyword in _UNSUPPORTED:
            raise DbcError(self.path, lineno, _UNSUPPORTED[keyword])
        else:
            raise DbcError(self.path, lineno, f"unknown statement {keyword!r}")

    def message(self, lineno: int, text: str) -> None:
        match = _BO.match(text)
        if not match:
            raise DbcError(self.path, lineno, "bad BO_ syntax; expected BO_ <id> <NAME>: <dlc> <Transmitter>")
        msg = Message(frame_id=int(match.group("id")), name=match.group("name"),
                      dlc=int(match.group("dlc")), transmitter=match.group("tx"), line=lineno)
        if msg.name == "VECTOR__INDEPENDENT_SIG_MSG":
            # CANdb++'s holder of signals that belong to no message: not a frame.
            self.current = Message(frame_id=-1, name=msg.name, dlc=msg.dlc, transmitter="", line=lineno)
            return
        self.db.messages.append(msg)
        self.current = msg

    def comment(self, lineno: int, text: str) -> None:
        body = text[text.find('"') + 1:text.rfind('"')] if text.count('"') >= 2 else ""
        if ";" in body or '\\"' in body:
            # candied 2.2 (the interop reference) deletes the first ';' and every '"' of a
            # comment; keep comments portable.
            raise DbcError(self.path, lineno, "a CM_ comment may not contain ';' or '\\\"' (DBC tools such as "
                           "candied mangle them); use ',' or '.' instead")
        tok = _Tokens(self.path, lineno, text)
        tok.take("CM_")
        target = tok.peek()
        if target == "BU_":
            tok.take("BU_")
            tok.ident("a node")
            tok.string("the comment")
        elif target == "BO_":
            tok.take("BO_")
            frame_id = tok.integer("a message id")
            body = tok.string("the comment")
            self.pending.append((lineno, "CM_BO", (frame_id, body)))
        elif target == "SG_":
            tok.take("SG_")
            frame_id = tok.integer("a message id")
            name = tok.ident("a signal")
            body = tok.string("the comment")
            self.pending.append((lineno, "CM_SG", (frame_id, name, body)))
        elif target == "EV_":
            raise tok.error("environment variables (EV_) are not supported")
        else:
            self.db.comment = tok.string("the comment")
        tok.end()

    def attribute_def(self, lineno: int, text: str) -> None:
        tok = _Tokens(self.path, lineno, text)
        tok.take("BA_DEF_")
        object_type = ""
        if tok.peek() in ("BU_", "BO_", "SG_", "EV_"):
            object_type = tok.take("an object type")
        name = tok.string("the attribute name")
        value_type = tok.ident("the value type")
        if value_type not in ("INT", "HEX", "FLOAT", "STRING", "ENUM"):
            raise tok.error(f"unknown attribute value type {value_type!r} (INT, HEX, FLOAT, STRING or ENUM)")
        while tok.peek() not in (";", None):
            tok.take("a value")
        tok.end()
        if name in self.db.attribute_defs:
            raise tok.error(f"attribute {name!r} is defined twice (first on line "
                            f"{self.db.attribute_defs[name].line})")
        self.db.attribute_defs[name] = AttributeDef(object_type, name, value_type, lineno)

    def attribute_default(self, lineno: int, text: str) -> None:
        tok = _Tokens(self.path, lineno, text)
        tok.take("BA_DEF_DEF_")
        name = tok.string("the attribute name")
        value = tok.take("the default value")
        tok.end()
        if name not in self.db.attribute_defs:
            raise tok.error(f"BA_DEF_DEF_ for attribute {name!r}, which no BA_DEF_ defines")
        self.db.attribute_defs[name].default = value

    def attribute(self, lineno: int, text: str) -> None:
        tok = _Tokens(self.path, lineno, text)
        tok.take("BA_")
        name = tok.string("the attribute name")
        definition = self.db.attribute_defs.get(name)
        if definition is None:
            raise tok.error(f"attribute {name!r} is used but no BA_DEF_ defines it")
        object_type = tok.peek() if tok.peek() in ("BU_", "BO_", "SG_", "EV_") else ""
        if object_type != definition.object_type:
            raise tok.error(f"attribute {name!r} is defined for {definition.object_type or 'the network'}"
                            f" (line {definition.line}) but set on {object_type or 'the network'}")
        if object_type:
            tok.take(object_type)
        target: object = None
        if object_type == "BU_":
            target = tok.ident("a node")
            if target not in self.db.nodes:
                raise tok.error(f"attribute {name!r} set on node {target}, which BU_ does not list")
        elif object_type == "BO_":
            target = self.message_for(lineno, tok.integer("a message id"), f"BA_ {name!r}")
        elif object_type == "SG_":
            frame_id = tok.integer("a message id")
            target = self.signal_for(lineno, frame_id, tok.ident("a signal"), f"BA_ {name!r}")
        if definition.value_type == "STRING":
            value: object = tok.string("the attribute value")
        else:
            value = tok.number("the attribute value")
        tok.end()
        self.apply_attribute(lineno, name, target, value)

    def apply_attribute(self, lineno: int, name: str, target: object, value: object) -> None:
        def need_int(v: object) -> int:
            if not isinstance(v, float) or v != int(v):
                raise DbcError(self.path, lineno, f"attribute {name!r} needs an integer, got {v!r}")
            return int(v)

        if name == "GenMsgCycleTime" and isinstance(target, Message):
            target.cycle_time_ms = need_int(value)
        elif name == "CoopnavFamily" and isinstance(target, Message):
            target.family, target.family_line = str(value), lineno
        elif name == "CoopnavEnum" and isinstance(target, Signal):
            target.enum_type = str(value)
        elif name == "CoopnavFlags" and isinstance(target, Signal):
            target.flags_type = str(value)
        elif name == "CoopnavNodeId" and isinstance(target, str):
            self.db.node_ids[target] = need_int(value)
            self.db.node_id_lines[target] = lineno
        elif name in ("CoopnavBootloaderIdMin", "CoopnavBootloaderIdMax") and target is None:
            self.db.bootloader_ids[name] = need_int(value)
            self.db.bootloader_line = lineno

    def values(self, lineno: int, text: str) -> None:
        tok = _Tokens(self.path, lineno, text)
        tok.take("VAL_")
        frame_id = tok.integer("a message id")
        sig = self.signal_for(lineno, frame_id, tok.ident("a signal"), "VAL_")
        if sig.values:
            raise tok.error(f"second VAL_ table for {sig.name} of message {frame_id} "
                            f"(first on line {sig.values_line})")
        while tok.peek() != ";":
            value = tok.integer("a raw value")
            desc = tok.string("the value's name")
            if value in sig.values:
                raise tok.error(f"VAL_ lists raw value {value} twice")
            sig.values[value] = desc
        tok.end()
        if not sig.values:
            raise tok.error("empty VAL_ table")
        sig.values_line = lineno

    def finish(self) -> Database:
        for lineno, kind, payload in self.pending:
            if kind == "VAL_":
                self.values(lineno, *payload)
        for lineno, kind, payload in self.pending:
            if kind == "BA_":
                self.attribute(lineno, *payload)
            elif kind == "CM_BO":
                self.message_for(lineno, payload[0], "CM_ BO_").comment = payload[1]
            elif kind == "CM_SG":
                self.signal_for(lineno, payload[0], payload[1], "CM_ SG_").comment = payload[2]
        return self.db


def parse(path: str, text: str) -> Database:
    """Parses DBC text; raises DbcError (file:line: message) on the first syntax error."""
    parser = _Parser(path)
    for lineno, raw in enumerate(text.splitlines(), start=1):
        parser.line(lineno, raw)
    return parser.finish()
