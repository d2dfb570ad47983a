#!/usr/bin/env python3
"""tools/dbcgen.py — generate the coopnav CAN codec from a DBC file.

  dbcgen.py protocols/coopnav.dbc -o build/x/generated/coopnav/protocol.hpp
  dbcgen.py protocols/coopnav.dbc --markdown docs/protocol-messages.md
  dbcgen.py protocols/coopnav.dbc --check

Exit status 0 on success; 1 with `file:line: error: message` on stderr when the
DBC breaks a rule (syntax, overlaps, DLC, ids, families, ...); 2 on usage errors.
"""
from __future__ import annotations

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from dbcgen import emit_cpp, emit_markdown  # noqa: E402
from dbcgen.model import DbcError  # noqa: E402
from dbcgen.parser import parse  # noqa: E402
from dbcgen.validate import validate  # noqa: E402


def _write(path: str, text: str) -> None:
    """Writes only when the content changes (keeps dependent objects up to date).

    '-' is stdout; an existing non-regular file (a pipe, /dev/null) is written in place.
    """
    if path == "-":
        sys.stdout.write(text)
        return
    if os.path.exists(path) and not os.path.isfile(path):
        with open(path, "w", encoding="utf-8") as out:
            out.write(text)
        return
    try:
        with open(path, encoding="utf-8") as existing:
            if existing.read() == text:
                return
    except OSError:
        pass
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as out:
        out.write(text)
    os.replace(tmp, path)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description="Generate coopnav/protocol.hpp from a DBC file.")
    ap.add_argument("dbc", help="the DBC file (protocols/coopnav.dbc)")
    ap.add_argument("-o", "--output", help="write the C++ header here ('-' = stdout)")
    ap.add_argument("--markdown", help="write the markdown message table here ('-' = stdout)")
    ap.add_argument("--check", action="store_true", help="only check the DBC")
    args = ap.parse_args(argv)
    if not (args.output or args.markdown or args.check):
        ap.error("nothing to do: give -o, --markdown or --check")
    try:
        with open(args.dbc, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        print(f"{args.dbc}: error: cannot read the DBC: {e.strerror}", file=sys.stderr)
        return 1
    except UnicodeDecodeError as e:
        print(f"{args.dbc}: error: not UTF-8/ASCII text ({e.reason} at byte {e.start})", file=sys.stderr)
        return 1
    try:
        db = validate(parse(args.dbc, text))
    except DbcError as e:
        print(f"{e.path}:{e.line}: error: {e.message}", file=sys.stderr)
        return 1
    name = os.path.basename(args.dbc)
    if args.output:
        _write(args.output, emit_cpp.generate(db, name))
    if args.markdown:
        _write(args.markdown, emit_markdown.generate(db, name))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
