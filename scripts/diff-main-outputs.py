#!/usr/bin/env python3
"""Diffs two output folders of the main job (scripts/run-main.sh's out/default/), file by file.

Compares every text output (.txt, .md, .json, .csv, .toml, .log, .html) present in either
folder, after masking what legitimately changes from run to run: wall-clock times (JSON keys,
CSV columns and table columns of seconds, durations in text), dates, process ids and the
absolute paths of the two trees. Numbers are compared as printed, digit for digit. Prints the
first differing line of each differing file and a summary; exits 1 if anything differs.
With --numbers, also says for each differing file how many of the old file's numbers (with a
decimal point or an exponent, timings masked) the new one still prints, and the first missing:
the check that a change of layout kept every value.
Usage: diff-main-outputs.py [--numbers] OLD NEW
"""
import json
import pathlib
import re
import sys

TEXT = {".txt", ".md", ".json", ".csv", ".toml", ".log", ".html"}
# JSON keys whose values are timings or run metadata.
TIMING_KEY = re.compile(r"^(timings?|seconds|elapsed|wall|duration|started|finished|date|pid|host(name)?)$|"
                        r"(_seconds|_time|_s|_date|_wall)$", re.I)


def mask_json(v):
    if isinstance(v, dict):
        return {k: ("<masked>" if TIMING_KEY.search(k) else mask_json(x)) for k, x in v.items()}
    if isinstance(v, list):
        return [mask_json(x) for x in v]
    return v


# A table column of times: "mesh [s]", "solve s", "time (s)".
TIMING_HEADER = re.compile(r"(\[s\]|\(s\)|^\w+ s$|seconds)")
LINE_MASKS = [
    (re.compile(r"\d+(\.\d+)?(e[-+]?\d+)?\s*(s|ms|us|min)\b"), "<t>"),  # durations: "1.1 s", "160 s", "12 ms"
    (re.compile(r"\d+ min \d+ s"), "<t>"),
    (re.compile(r"\d{4}-\d{2}-\d{2}[T ]\d{2}:\d{2}(:\d{2})?(\.\d+)?Z?"), "<date>"),
    (re.compile(r"\d+(\.\d+)? poses/s"), "<rate>"),
    (re.compile(r"eta \S+"), "eta <t>"),
    (re.compile(r"tmp\.\d+"), "tmp.<pid>"),
]


def normalise(path, roots):
    raw = path.read_text(encoding="utf-8", errors="replace")
    for r in roots:
        raw = raw.replace(r, "<root>")
    if path.suffix == ".json":
        try:
            return json.dumps(mask_json(json.loads(raw)), indent=1, sort_keys=True).splitlines()
        except json.JSONDecodeError:
            pass
    if path.suffix == ".csv":
        rows = [r.split(",") for r in raw.splitlines()]
        timed = {i for i, name in enumerate(rows[0]) if TIMING_KEY.search(name)} if rows else set()
        return [",".join("<masked>" if i in timed else c for i, c in enumerate(r)) for r in rows]
    lines = []
    timed = None  # timing columns of the table being read: (separator, indices, width)
    for line in raw.splitlines():
        cells, sep = (line.strip().strip("|").split("|"), "|") if line.lstrip().startswith("|") else (line.split(), " ")
        header = [c.strip() for c in (cells if sep == "|" else re.split(r"\s{2,}", line.strip()))]
        seconds = {i for i, c in enumerate(header) if TIMING_HEADER.search(c)}
        if seconds:
            timed = (sep, seconds, len(header))
        elif not line.strip():
            timed = None
        elif timed and timed[0] == sep and len(cells) == timed[2]:
            line = sep.join("<masked>" if i in timed[1] else c for i, c in enumerate(cells))
        for rx, rep in LINE_MASKS:
            line = rx.sub(rep, line)
        lines.append(line)
    return lines


NUMBER = re.compile(r"[-+]?\d+\.\d+(?:e[-+]?\d+)?|[-+]?\d+e[-+]?\d+")


def numbers(lines):
    return {x.lstrip("+") for line in lines for x in NUMBER.findall(line)}


def main():
    with_numbers = "--numbers" in sys.argv[1:]
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 2:
        sys.exit(__doc__)
    old, new = (pathlib.Path(a).resolve() for a in args)
    # The output folders and the source trees they sit in (out/default/ under the repository).
    roots = sorted({str(p) for d in (old, new) for p in (d, d.parent, d.parent.parent) if len(p.parts) > 2},
                   key=len, reverse=True)
    files = sorted({p.relative_to(old) for p in old.rglob("*") if p.suffix in TEXT and p.is_file()} |
                   {p.relative_to(new) for p in new.rglob("*") if p.suffix in TEXT and p.is_file()})
    differing = 0
    for rel in files:
        a, b = old / rel, new / rel
        if not a.exists() or not b.exists():
            differing += 1
            print(f"{rel}: only in {'new' if not a.exists() else 'old'}")
            continue
        la, lb = normalise(a, roots), normalise(b, roots)
        if la != lb:
            differing += 1
            k = next((i for i, (x, y) in enumerate(zip(la, lb)) if x != y), min(len(la), len(lb)))
            print(f"{rel}: line {k + 1} differs\n  old: {la[k] if k < len(la) else '<end>'}\n"
                  f"  new: {lb[k] if k < len(lb) else '<end>'}")
            if with_numbers:
                before, after = numbers(la), numbers(lb)
                missing = sorted(before - after)
                print(f"  numbers: {len(before) - len(missing)} of {len(before)} old ones printed again"
                      + (f"; missing {', '.join(missing[:8])}{' ...' if len(missing) > 8 else ''}" if missing else ""))
    print(f"diff-main-outputs: {len(files)} text files compared, {differing} differ")
    sys.exit(1 if differing else 0)


main()
