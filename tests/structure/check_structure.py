#!/usr/bin/env python3
"""The structure the project keeps (docs/architecture.md), checked on the source tree:
- no file in src/ over 700 lines, no function over 120 lines (from its opening brace to its
  closing one; a function is a brace block at namespace or class level whose head has a
  parameter list and is not a class, struct, enum, union or namespace);
- the module graph of src/*/CMakeLists.txt (sisph_module(NAME ... DEPENDS ... PRIVATE_DEPENDS
  ...)): `config` and the scene module below it do not reach `solver` nor PETSc, HDF5 or Zoltan,
  and only `ppe` and `solver` link PETSc.
Usage: check_structure.py SOURCE_DIR. Prints every violation; exit status 1 if any."""
import pathlib
import re
import sys

MAX_FILE, MAX_FUNCTION = 700, 120
root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
problems = []


def strip(text):
    """Comments, string and character literals blanked (line breaks kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


NOT_FUNCTION = re.compile(r"\b(class|struct|enum|union|namespace)\b|=\s*$|^\s*extern\s+\"")


def functions(text):
    """(head, first line, last line) of every outermost function body."""
    stack, head_start, found, line = [], 0, [], 1
    scope_kinds = []  # per open brace: 'scope' (namespace/class) or 'body'
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c in ";}":
            if c == "}" and stack:
                kind, start_line, head = stack.pop()
                if kind == "body" and not any(k == "body" for k, _, _ in stack):
                    found.append((head, start_line, line))
            head_start = i + 1
        elif c == "{":
            head = text[head_start:i].strip()
            inside_body = any(k == "body" for k, _, _ in stack)
            if inside_body:
                kind = "inner"
            elif ")" in head and not NOT_FUNCTION.search(head.split("(")[0]):
                kind = "body"
            else:
                kind = "scope"
            stack.append((kind, line, " ".join(head.split())[:80]))
            head_start = i + 1
    return found


for path in sorted(root.glob("src/**/*")):
    if path.suffix not in (".cpp", ".hpp", ".h") or not path.is_file():
        continue
    text = path.read_text()
    rel = path.relative_to(root)
    lines = text.count("\n")
    if lines > MAX_FILE:
        problems.append(f"{rel}: {lines} lines (at most {MAX_FILE})")
    for head, first, last in functions(strip(text)):
        if last - first + 1 > MAX_FUNCTION:
            problems.append(f"{rel}:{first}: function of {last - first + 1} lines "
                            f"(at most {MAX_FUNCTION}): {head}")

# The module graph.
deps = {}
for cm in sorted(root.glob("src/*/CMakeLists.txt")):
    text = cm.read_text()
    m = re.search(r"sisph_module\((\w+)(.*?)\)\s*$", text, re.S | re.M)
    if not m:
        continue
    words = re.sub(r"#.*", "", m.group(2)).split()
    deps[m.group(1)] = {w.replace("sisph::", "") for w in words
                        if w not in ("SOURCES", "DEPENDS", "PRIVATE_DEPENDS")
                        and not w.endswith(".cpp")}


def reach(module, seen=None):
    seen = set() if seen is None else seen
    for d in deps.get(module, ()):
        if d not in seen:
            seen.add(d)
            reach(d, seen)
    return seen


heavy = {"PkgConfig::PETSC", "PkgConfig::HDF5", "sisph_zoltan", "solver"}
for low in ("scene", "config"):
    if low not in deps:
        problems.append(f"src/{low}: no sisph_module({low} ...) found")
        continue
    bad = reach(low) & heavy
    if bad:
        problems.append(f"src/{low} reaches {', '.join(sorted(bad))}")
for module in deps:
    if "PkgConfig::PETSC" in deps[module] and module not in ("ppe", "solver"):
        problems.append(f"src/{module} links PETSc (only ppe and solver may)")

for p in problems:
    print("check_structure:", p)
if problems:
    sys.exit(1)
print(f"check_structure: {len(deps)} modules; files within {MAX_FILE} lines, "
      f"functions within {MAX_FUNCTION}")
