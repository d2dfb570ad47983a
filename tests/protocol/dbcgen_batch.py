#!/usr/bin/env python3
"""Runs tools/dbcgen.py's main() on many DBC files in one interpreter (test helper).

  dbcgen_batch.py DBCGEN FILE...

For each FILE prints one line: <basename> TAB <exit status of main([FILE, "--check"])>
TAB <its stderr, with newlines as \\n>. Used by test_protocol_dbcgen so that the bad-DBC
suite costs one Python start-up instead of one per file; the test still runs the real
command line on a few files to check true process exit codes.
"""
import contextlib
import importlib.util
import io
import os
import sys


def main(argv):
    spec = importlib.util.spec_from_file_location("dbcgen_cli", argv[0])
    cli = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cli)
    for path in argv[1:]:
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            try:
                status = cli.main([path, "--check"])
            except SystemExit as e:  # argparse usage errors
                status = e.code if isinstance(e.code, int) else 2
        text = err.getvalue().replace("\\", "\\\\").replace("\n", "\\n")
        print(f"{os.path.basename(path)}\t{status}\t{text}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
