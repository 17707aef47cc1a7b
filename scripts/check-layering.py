#!/usr/bin/env python3
"""The layering rule of docs/architecture.md, enforced.

Reads the two tables between the <!-- layering:... --> markers of docs/architecture.md:
  folders:     each library folder and the pkmfem folders it may include from;
  third-party: each third-party header prefix and the only paths that may include it (a file,
               a folder, or a glob such as casefile/*.cpp for a folder's own files).
A folder's detail/ headers are included only by that folder.
Then scans every .cpp/.hpp of the repository and fails (exit 1), naming file, line and
include, on any include the tables do not allow. Usage: check-layering.py [REPO_ROOT]
"""
import fnmatch
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
doc_path = root / "docs" / "architecture.md"
doc = doc_path.read_text(encoding="utf-8")


def table(name):
    m = re.search(rf"<!-- layering:{name} -->\n(.*?)<!-- /layering:{name} -->", doc, re.S)
    if not m:
        sys.exit(f"{doc_path}: no <!-- layering:{name} --> table")
    rows = []
    for line in m.group(1).splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 2 or set(cells[0]) <= set("-: ") or cells[0] in ("folder", "header"):
            continue
        rows.append(cells)
    return rows


def names(cell):
    return [n.strip().strip("`") for n in cell.split(",") if n.strip().strip("`") not in ("", "—")]


allowed = {}
for cells in table("folders"):
    folder = cells[0].strip("`")
    allowed[folder] = set(names(cells[-1])) | {folder}
third_party = [(cells[0].strip("`"), names(cells[1])) for cells in table("third-party")]

def place_matches(rel, place):
    """A place is a file, a folder (ending in /) or a glob ("casefile/*.cpp": that folder's own files)."""
    if "*" in place:
        return fnmatch.fnmatch(rel, place) and rel.count("/") == place.count("/")
    return rel == place or rel.startswith(place)


include_re = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
problems = []
checked = 0
for path in sorted(root.rglob("*")):
    if path.suffix not in (".cpp", ".hpp") or not path.is_file():
        continue
    rel = path.relative_to(root).as_posix()
    if rel.startswith(("build", ".git/")) or "/build" in rel.split("/")[0]:
        continue
    top = rel.split("/")[0]
    if top not in allowed and top not in ("tests", "bench"):
        problems.append(f"{rel}: folder {top}/ is not in the layering table of docs/architecture.md")
        continue
    checked += 1
    for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
        m = include_re.match(line)
        if not m:
            continue
        header = m.group(2)
        if "/detail/" in header and header.split("/")[0] in allowed and top != header.split("/")[0]:
            problems.append(f"{rel}:{number}: includes {header}: a folder's detail/ headers are "
                            f"included only by that folder ({header.split('/')[0]}/)")
        if m.group(1) == '"':
            target = header.split("/")[0]
            if "/" in header and target in allowed and top in allowed and target not in allowed[top]:
                problems.append(f"{rel}:{number}: includes \"{header}\": {top}/ may include only "
                                f"{', '.join(sorted(allowed[top]))}")
        for prefix, places in third_party:
            if header.startswith(prefix) and not any(place_matches(rel, p) for p in places):
                problems.append(f"{rel}:{number}: includes <{header}>, which belongs only in {', '.join(places)}")

for p in problems:
    print(p)
print(f"layering: {checked} files checked against docs/architecture.md, {len(problems)} violation(s)")
sys.exit(1 if problems else 0)
