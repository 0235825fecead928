"""Reading the CSV files sisph writes (probes.csv, bodies.csv, sisph_bench's rows) for the scripts
in postprocess/: a missing file, a missing column or a value that is not a number ends the script
with status 1 and a message on stderr naming the file and the column, not with a traceback."""
import csv
import os
import sys


def fail(message):
    """Prints `SCRIPT: error: message` on stderr and exits with status 1."""
    print(f"{os.path.basename(sys.argv[0]) or 'python'}: error: {message}", file=sys.stderr)
    sys.exit(1)


def csv_path(path, name):
    """`path` itself if it is a file, else the file `name` in the folder `path` (a run's output
    folder); fails if that file does not exist."""
    file = path if os.path.isfile(path) else os.path.join(path, name)
    if not os.path.isfile(file):
        fail(f"{file} does not exist" + ("" if os.path.isdir(path) else f" ({path} is no folder)"))
    return file


def require(file, columns, required):
    """Fails naming every column of `required` that `columns` (the file's header) lacks."""
    missing = [c for c in required if c not in columns]
    if missing:
        names = ", ".join(f"'{c}'" for c in missing)
        fail(f"{file} has no column {names} (its columns: {', '.join(columns) or 'none'})")


def read_rows(file, required=()):
    """The header and the rows (dicts of strings) of a CSV file with the `required` columns."""
    if not os.path.isfile(file):
        fail(f"{file} does not exist")
    with open(file, newline="") as f:
        reader = csv.DictReader(f)
        columns = list(reader.fieldnames or [])
        rows = list(reader)
    require(file, columns, required)
    return columns, rows


def number(file, row, column, text):
    try:
        return float(text)
    except (TypeError, ValueError):
        fail(f"{file}, row {row}: column '{column}' holds '{text}', not a number")


def read_columns(file, required=()):
    """Every column of a CSV file of numbers as a numpy array, by name; the `required` columns
    must be there."""
    import numpy as np

    columns, rows = read_rows(file, required)
    return {c: np.array([number(file, i + 2, c, r[c]) for i, r in enumerate(rows)])
            for c in columns}
