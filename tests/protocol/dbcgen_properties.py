#!/usr/bin/env python3
"""Property tests of the DBC generator (tools/dbcgen.py, tools/dbcgen/) with Hypothesis.

  dbcgen_properties.py DBCGEN CXX SHARED_INCLUDE [--examples N] [--random]

Generated DBC text (messages, signals, attributes, value tables in the subset
protocols/coopnav.dbc uses, with random values, then sometimes one line
deleted, doubled or damaged) must either
  - give a header that compiles: CXX -std=c++20 -fsyntax-only with the
    project's warnings as errors and the firmware's -fno-exceptions -fno-rtti,
    included from a translation unit of its own; or
  - be refused with exit status 1 and exactly one stderr line
    "FILE:LINE: error: MESSAGE" whose LINE lies inside the file.
Any other outcome (a Python exception, another exit status, a header that
does not compile) fails, and Hypothesis prints the smallest DBC it found.
CTest runs it derandomized (the same examples every run, label property);
--random draws new ones (for a longer search by hand, with --examples).
Needs Debian's python3-hypothesis (tools/setup).
"""
from __future__ import annotations

import argparse
import contextlib
import importlib.util
import io
import os
import re
import subprocess
import sys
import tempfile

# Hypothesis keeps a cache folder (.hypothesis/) in the working directory; put it in /tmp instead.
os.environ.setdefault("HYPOTHESIS_STORAGE_DIRECTORY", os.path.join(tempfile.gettempdir(), "coopnav-hypothesis"))

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

ARGS = None
CLI = None

IDENT = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,10}", fullmatch=True)
NAMES = st.sampled_from(["HOST", "WHEEL_L", "WHEEL_R", "PAN_TILT", "NODE", "x", "_A1"])
SIGNAL_NAMES = st.one_of(st.sampled_from(["Value", "Counter", "State", "Flags", "Angle", "class", "int",
                                          "Value_", "VALUE", "k", "Reason"]), IDENT)
NUMBERS = st.one_of(st.sampled_from([0, 1, -1, 0.5, 0.001, 0.0001, 0.01, 255, 65535, -32768, 32767, 1e9, -1e9,
                                     1e-9, 3, 5, 8388607, -8388608, 2**63, 1.5708, -1.5708]),
                    st.integers(-70000, 70000), st.floats(-1e6, 1e6, allow_nan=False, width=32))


def fmt(x) -> str:
    return repr(x) if isinstance(x, float) else str(x)


@st.composite
def signal(draw, receivers):
    name = draw(SIGNAL_NAMES)
    start = draw(st.integers(0, 66))
    length = draw(st.one_of(st.sampled_from([1, 3, 5, 8, 16, 24, 32]), st.integers(0, 65)))
    order = draw(st.sampled_from(["1", "1", "1", "0"]))
    sign = draw(st.sampled_from(["+", "-"]))
    factor = draw(st.one_of(st.sampled_from([1, 1, 0.001, 0.01, 0.0001, 0.5, 2]), NUMBERS))
    offset = draw(st.one_of(st.just(0), NUMBERS))
    lo, hi = draw(NUMBERS), draw(NUMBERS)
    if draw(st.booleans()):
        lo, hi = min(lo, hi), max(lo, hi)
    unit = draw(st.sampled_from(["", "rad", "rad/s", "counts", "s", "%", "m/s^2"]))
    rx = ",".join(draw(st.lists(st.sampled_from(receivers), min_size=1, max_size=2, unique=True)))
    return name, f' SG_ {name} : {start}|{length}@{order}{sign} ({fmt(factor)},{fmt(offset)}) [{fmt(lo)}|{fmt(hi)}] "{unit}" {rx}'


@st.composite
def dbc_text(draw):
    nodes = draw(st.lists(NAMES, min_size=1, max_size=4, unique=True))
    lines = ['VERSION "prop"', "", "NS_ :", "\tCM_", "\tBA_DEF_", "\tBA_", "\tVAL_", "", "BS_:", "",
             "BU_: " + " ".join(nodes), ""]
    tail = ['BA_DEF_ BO_ "GenMsgCycleTime" INT 0 65535;', 'BA_DEF_ BO_ "CoopnavFamily" STRING ;',
            'BA_DEF_ SG_ "CoopnavEnum" STRING ;', 'BA_DEF_ SG_ "CoopnavFlags" STRING ;',
            'BA_DEF_ BU_ "CoopnavNodeId" INT 0 15;', 'BA_DEF_DEF_ "GenMsgCycleTime" 0;']
    for node_index, node in enumerate(nodes):
        if draw(st.booleans()):
            tail.append(f'BA_ "CoopnavNodeId" BU_ {node} {draw(st.integers(0, 17)) if node_index else 1};')
    message_count = draw(st.integers(1, 4))
    for m in range(message_count):
        frame_id = draw(st.one_of(st.sampled_from([1, 2, 16, 0x101, 0x102, 0x181, 0x182, 0x601, 0x602, 0x700]),
                                  st.integers(0, 0x900), st.just(0x80000001)))
        name = draw(st.one_of(st.sampled_from(["MSG_A", "MSG_B", "WHEEL_L_CMD", "WHEEL_R_CMD", "class"]), IDENT))
        dlc = draw(st.one_of(st.integers(0, 8), st.integers(9, 64)))
        tx = draw(st.one_of(st.sampled_from(nodes), NAMES))
        lines.append(f"BO_ {frame_id} {name}: {dlc} {tx}")
        sigs = draw(st.lists(signal(nodes), min_size=0, max_size=4))
        for sig_name, sig_line in sigs:
            lines.append(sig_line)
        lines.append("")
        if draw(st.booleans()):
            tail.append(f'BA_ "GenMsgCycleTime" BO_ {frame_id} {draw(st.integers(0, 70000))};')
        if draw(st.integers(0, 3)) == 0:
            tail.append(f'BA_ "CoopnavFamily" BO_ {frame_id} "{draw(st.sampled_from(["Family", "Cmd", "1x", name]))}";')
        if draw(st.booleans()):
            comment = draw(st.sampled_from(["A message.", "x;y", 'quote \\" in it', ""]))
            tail.append(f'CM_ BO_ {frame_id} "{comment}";')
        for sig_name, _ in sigs:
            kind = draw(st.integers(0, 5))
            if kind == 0:
                tail.append(f'BA_ "CoopnavEnum" SG_ {frame_id} {sig_name} "{draw(st.sampled_from(["State", "Mode", "x y"]))}";')
            elif kind == 1:
                tail.append(f'BA_ "CoopnavFlags" SG_ {frame_id} {sig_name} "{draw(st.sampled_from(["Bits", "Flags"]))}";')
            if kind in (0, 1) or draw(st.integers(0, 4)) == 0:
                pairs = draw(st.lists(st.tuples(st.sampled_from([0, 1, 2, 3, 4, 8, 16, 255, 256, -1]),
                                                st.sampled_from(["OFF", "ON", "IDLE", "RUN", "ON", "a b", "1X"])),
                                      min_size=0, max_size=4))
                tail.append(f"VAL_ {frame_id} {sig_name} " + " ".join(f'{v} "{n}"' for v, n in pairs) + " ;")
    lines += tail
    # Sometimes damage one line: delete it, double it, or change one character.
    damage = draw(st.integers(0, 5))
    if damage and len(lines) > 1:
        i = draw(st.integers(0, len(lines) - 1))
        if damage == 1:
            del lines[i]
        elif damage == 2:
            lines.insert(i, lines[i])
        elif damage == 3 and lines[i]:
            j = draw(st.integers(0, len(lines[i]) - 1))
            c = draw(st.sampled_from(list(' "|@:;,()[]-+.0123456789eAz_\t')))
            lines[i] = lines[i][:j] + c + lines[i][j + 1:]
    return "\n".join(lines) + "\n"


@st.composite
def valid_dbc_text(draw):
    """A DBC built to the rules (unique ids and names, signals laid out inside the DLC
    with ranges their bits hold), sometimes damaged in one line like dbc_text's."""
    nodes = ["HOST"] + draw(st.lists(st.sampled_from(["WHEEL_L", "WHEEL_R", "PAN_TILT"]), max_size=3, unique=True))
    lines = ['VERSION "prop"', "", "NS_ :", "\tCM_", "\tBA_DEF_", "\tBA_", "\tVAL_", "", "BS_:", "",
             "BU_: " + " ".join(nodes), ""]
    tail = ['BA_DEF_ BO_ "GenMsgCycleTime" INT 0 65535;', 'BA_DEF_ SG_ "CoopnavEnum" STRING ;',
            'BA_DEF_DEF_ "GenMsgCycleTime" 0;']
    ids = draw(st.lists(st.integers(0x100, 0x5FF), min_size=1, max_size=4, unique=True))
    for m, frame_id in enumerate(ids):
        dlc = draw(st.integers(1, 8))
        lines.append(f"BO_ {frame_id} MSG_{m}: {dlc} {draw(st.sampled_from(nodes))}")
        pos = 0
        for k in range(draw(st.integers(1, 4))):
            room = dlc * 8 - pos
            if room <= 0:
                break
            length = draw(st.integers(1, min(room, 32)))
            signed = draw(st.booleans()) and length > 1
            factor = draw(st.sampled_from([1, 1, 0.5, 0.01, 0.001, 0.0001]))
            raw_lo, raw_hi = (-(1 << (length - 1)), (1 << (length - 1)) - 1) if signed else (0, (1 << length) - 1)
            lo, hi = raw_lo * factor, raw_hi * factor
            if draw(st.booleans()):  # a narrower range
                lo, hi = lo / 2, hi / 2
            rx = draw(st.sampled_from(nodes))
            name = f"Sig{k}"
            lines.append(f' SG_ {name} : {pos}|{length}@1{"-" if signed else "+"} ({fmt(factor)},0) '
                         f'[{fmt(lo)}|{fmt(hi)}] "" {rx}')
            if not signed and factor == 1 and length <= 8 and draw(st.integers(0, 2)) == 0:
                values = sorted(draw(st.sets(st.integers(0, (1 << length) - 1), min_size=1, max_size=4)))
                tail.append(f'BA_ "CoopnavEnum" SG_ {frame_id} {name} "Mode{m}{k}";')
                tail.append(f"VAL_ {frame_id} {name} " + " ".join(f'{v} "V{v}"' for v in values) + " ;")
            pos += length + draw(st.integers(0, 3))
        lines.append("")
        if draw(st.booleans()):
            tail.append(f'BA_ "GenMsgCycleTime" BO_ {frame_id} {draw(st.integers(0, 1000))};')
    lines += tail
    if draw(st.integers(0, 3)) == 0 and len(lines) > 1:
        i = draw(st.integers(0, len(lines) - 1))
        if lines[i]:
            j = draw(st.integers(0, len(lines[i]) - 1))
            lines[i] = lines[i][:j] + draw(st.sampled_from(list(' "|@:;,()[]-+.09eAz_'))) + lines[i][j + 1:]
    return "\n".join(lines) + "\n"


def run_generator(path: str, header: str) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        try:
            status = CLI.main([path, "-o", header])
        except SystemExit as e:
            status = e.code if isinstance(e.code, int) else 2
    return status, err.getvalue()


def compiles(header_dir: str) -> tuple[bool, str]:
    tu = os.path.join(header_dir, "probe.cpp")
    with open(tu, "w", encoding="utf-8") as f:
        f.write('#include "coopnav/protocol.hpp"\nint main() { return 0; }\n')
    cmd = [ARGS.cxx, "-std=c++20", "-fsyntax-only", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow",
           "-Wdouble-promotion", "-Werror", "-fno-exceptions", "-fno-rtti", "-I", header_dir, "-I",
           ARGS.shared_include, tu]
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode == 0, r.stderr


def check(text: str) -> None:
    with tempfile.TemporaryDirectory(prefix="coopnav-dbc-prop-") as tmp:
        path = os.path.join(tmp, "prop.dbc")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        header = os.path.join(tmp, "coopnav", "protocol.hpp")
        status, err = run_generator(path, header)
        if status == 0:
            assert os.path.isfile(header), "exit 0 but no header written"
            ok, diagnostics = compiles(tmp)
            assert ok, f"accepted DBC whose header does not compile:\n{diagnostics[:4000]}"
            return
        assert status == 1, f"exit status {status} (0 or 1 expected); stderr: {err!r}"
        assert not os.path.exists(header), "refused, yet a header was written"
        lines = err.splitlines()
        assert len(lines) == 1, f"refused with {len(lines)} stderr lines, not one: {err!r}"
        m = re.fullmatch(re.escape(path) + r":(\d+): error: (.+)", lines[0])
        assert m, f"refusal not in the form FILE:LINE: error: MESSAGE: {lines[0]!r}"
        line = int(m.group(1))
        assert 1 <= line <= text.count("\n") + 1, f"line {line} outside the file: {lines[0]!r}"


def main(argv) -> int:
    global ARGS, CLI
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dbcgen")
    ap.add_argument("cxx")
    ap.add_argument("shared_include")
    ap.add_argument("--examples", type=int, default=60)
    ap.add_argument("--random", action="store_true", help="new examples (default: the same every run)")
    ARGS = ap.parse_args(argv)
    spec = importlib.util.spec_from_file_location("dbcgen_cli", ARGS.dbcgen)
    CLI = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(CLI)

    counts = {"compiled": 0, "refused": 0}

    @settings(max_examples=ARGS.examples, deadline=None, derandomize=not ARGS.random, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(st.one_of(valid_dbc_text(), dbc_text()))
    def property_header_compiles_or_refusal_names_a_line(text):
        check(text)
        with tempfile.TemporaryDirectory() as tmp:  # count the outcome (cheap: --check only)
            p = os.path.join(tmp, "p.dbc")
            with open(p, "w", encoding="utf-8") as f:
                f.write(text)
            with contextlib.redirect_stderr(io.StringIO()):
                counts["compiled" if CLI.main([p, "--check"]) == 0 else "refused"] += 1

    property_header_compiles_or_refusal_names_a_line()
    total = counts["compiled"] + counts["refused"]
    print(f"dbcgen properties: {total} generated DBC files: {counts['compiled']} headers compiled, "
          f"{counts['refused']} refused with FILE:LINE")
    if counts["compiled"] == 0 or counts["refused"] == 0:
        print("dbcgen properties: the generator never reached one of the two outcomes; widen the strategy",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
