#!/usr/bin/env python3
"""Matches node definitions against a node grammar with real engines: Python's `re` for the
regular expression and Lark (Debian's python3-lark, Earley parser) for the EBNF.

Reads a JSON file {"regex": str, "lark": str, "samples": [str, ...]} and prints one JSON object
{"regex": [bool, ...], "lark": [bool, ...], "lark_seconds": s, "regex_seconds": s} (whether each sample is in the
language). Used by tests/synth_client/grammar_test.cpp."""
import json
import re
import sys
import time

import lark


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        job = json.load(f)
    samples = job["samples"]
    t0 = time.monotonic()
    rx = re.compile(job["regex"])
    regex_ok = [rx.fullmatch(s) is not None for s in samples]
    regex_seconds = time.monotonic() - t0
    t0 = time.monotonic()
    parser = lark.Lark(job["lark"], start="start", parser="earley", lexer="dynamic")
    lark_ok = []
    for s in samples:
        try:
            parser.parse(s)
            lark_ok.append(True)
        except lark.exceptions.LarkError:
            lark_ok.append(False)
    json.dump({"regex": regex_ok, "lark": lark_ok, "lark_seconds": time.monotonic() - t0,
               "regex_seconds": regex_seconds},
              sys.stdout)


if __name__ == "__main__":
    main()
