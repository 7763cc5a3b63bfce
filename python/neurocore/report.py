"""Writing results for people: number formatting, markdown tables, CSV files and figures, shared
by the paper's reproduction (:mod:`neurocore.reproduce`) and the studies
(:mod:`neurocore.studies`)."""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Dict, Iterator, List, Sequence, Tuple

import numpy as np


def fmt(v) -> str:
    """One table cell: 3 significant digits for floats, yes/no for bools, n/a for None or NaN."""
    if v is None or (isinstance(v, (float, np.floating)) and np.isnan(v)):
        return "n/a"
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (float, np.floating)):
        return f"{v:.3g}"
    if isinstance(v, (list, tuple)):  # a per-joint value
        return "(" + ", ".join(fmt(x) for x in v) + ")"
    return str(v)


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[object]]) -> List[str]:
    """The lines of a markdown table (pandas' ``to_markdown``, through tabulate); cells that
    are not strings go through :func:`fmt` first, and no cell is parsed back into a number."""
    import pandas as pd  # loaded on first use: import neurocore stays light

    cells = [[v if isinstance(v, str) else fmt(v) for v in row] for row in rows]
    table = pd.DataFrame(cells, columns=list(header), dtype=object)
    return table.to_markdown(index=False, tablefmt="pipe", disable_numparse=True).splitlines()


def prepare(out) -> Path:
    """The output folder, created if missing."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    return out


def save_figure(fig, path: Path, dpi: int = 110) -> Path:
    fig.savefig(path, dpi=dpi)
    return path


def write_csv(path: Path, rows: List[Dict[str, object]]) -> Path:
    """One line per row, the columns of the first row (pandas' ``to_csv``)."""
    import pandas as pd

    pd.DataFrame(rows, columns=list(rows[0])).to_csv(path, index=False, na_rep="nan")
    return path


def write_markdown(path: Path, title: str, notes: Sequence[str], header: Sequence[str],
                   table: Sequence[Sequence[object]], figures: Sequence[Path]) -> Path:
    """A summary page: title, notes (one per line), one table, links to the figures."""
    lines = [f"# {title}", ""] + [f"{n}  " for n in notes] + [""]
    lines += markdown_table(header, table)
    lines += ["", "Figures: " + ", ".join(f"[{p.name}]({p.name})" for p in figures), ""]
    path.write_text("\n".join(lines))
    return path


#: the file that marks a folder as neurocore's output. It is also the manifest: one line per
#: file a run wrote, ``writer<TAB>relative/path``, so that a later run replaces its own files
#: only and never deletes what neurocore did not write (the user's notes, another study's
#: output)
OUTPUT_MARKER = ".neurocore-output"
_MANIFEST_HEADER = "# written by neurocore: the files of each run (writer, path); do not edit"
#: the first line of the marker of neurocore <= 0.x, which replaced the whole folder: the files
#: there with the names a run writes were that run's
_LEGACY_MARKER = "written by neurocore; replaced by the next run"
#: what a file name made from a user's text (a scenario name) may hold; the rest becomes "_"
_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")
_MAX_NAME = 100


def safe_file_name(name: str) -> str:
    """``name`` (a scenario's, say) as one safe file name: no folder separators, no ``..``, no
    leading dot, at most 100 characters of ``A-Za-z0-9._-`` (anything else becomes ``_``), so
    that a file named after it stays in the output folder. ValueError for a name with nothing
    usable left."""
    if not isinstance(name, str):
        raise TypeError(f"a file name must be a str, got {type(name).__name__}")
    safe = _UNSAFE.sub("_", name).lstrip(".")[:_MAX_NAME]
    if not safe.strip("._-"):
        raise ValueError(f"{name!r} gives no usable file name")
    return safe


def check_output_folder(out) -> Path:
    """Raises ValueError unless ``out`` can take a run's output: a new folder, an empty one,
    or one neurocore wrote into before (it holds :data:`OUTPUT_MARKER`; its other files are
    kept), so that a folder of other files is refused rather than written over."""
    if str(out) == "":
        raise ValueError("the output folder must not be empty ('')")
    out = Path(out)
    if out.exists():
        if not out.is_dir():
            raise ValueError(f"output folder {out} exists and is not a folder")
        if any(out.iterdir()) and not (out / OUTPUT_MARKER).is_file():
            raise ValueError(f"output folder {out} holds files neurocore did not write; give a "
                             "new or empty folder, or one neurocore wrote into")
    for parent in out.absolute().parents:  # the first one that exists must be a folder
        if parent.exists():
            if not parent.is_dir():
                raise ValueError(f"output folder {out}: {parent} is not a folder")
            break
    return out


def _inside(root: Path, relative: str) -> bool:
    """``relative`` names a path inside ``root``: not absolute, no ``..``, and no symlink on
    the way that leads out."""
    p = Path(relative)
    if p.is_absolute() or ".." in p.parts or not p.parts:
        return False
    try:
        (root / p).resolve().relative_to(root.resolve())
    except ValueError:
        return False
    return True


def read_manifest(out: Path) -> Tuple[List[Tuple[str, str]], bool]:
    """The (writer, relative path) entries of ``out``'s manifest, and whether the marker is the
    legacy one. Entries that name a path outside ``out`` are dropped: a run deletes only what
    its manifest lists, and an edited manifest must not point it elsewhere."""
    marker = out / OUTPUT_MARKER
    if not marker.is_file():
        return [], False
    lines = marker.read_text(encoding="utf-8", errors="replace").splitlines()
    legacy = bool(lines) and lines[0].strip() == _LEGACY_MARKER
    entries = []
    for line in lines:
        writer, tab, relative = line.partition("\t")
        if tab and not line.startswith("#") and _inside(out, relative):
            entries.append((writer, relative))
    return entries, legacy


def _staged_files(staging: Path) -> List[str]:
    """The files a run wrote into its staging folder, relative, in POSIX form. Links are
    refused: a run writes files, and a link could point a later step outside the folder."""
    found = []
    for folder, dirs, files in os.walk(staging):
        for name in dirs + files:
            path = Path(folder) / name
            if path.is_symlink():
                raise ValueError(f"{path.relative_to(staging)}: a run may write files, not links")
        for name in files:
            relative = (Path(folder) / name).relative_to(staging).as_posix()
            if relative != OUTPUT_MARKER:
                found.append(relative)
    return sorted(found)


def _commit(staging: Path, out: Path, writer: str) -> None:
    """Move the staged files into ``out``, replacing this writer's earlier files (those its
    manifest entries list, and no others), then update the manifest."""
    entries, legacy = read_manifest(out) if out.exists() else ([], False)
    owned = {relative for w, relative in entries}
    mine = {relative for w, relative in entries if w == writer}
    new = _staged_files(staging)
    for relative in new:  # every check before the first move
        if not _inside(out, relative):
            raise ValueError(f"{relative}: outside the output folder {out}")
        target = out / relative
        if target.is_dir() and not target.is_symlink():
            raise ValueError(f"{target} is a folder; the run writes a file there")
        if target.exists() and relative not in owned and not legacy:
            raise ValueError(f"{target} exists and neurocore did not write it: the run would "
                             "replace it (move it away, or give another output folder)")
    out.mkdir(parents=True, exist_ok=True)
    for relative in new:
        (out / relative).parent.mkdir(parents=True, exist_ok=True)
        os.replace(staging / relative, out / relative)
    for relative in sorted(mine - set(new)):  # this writer's files of its earlier run
        target = out / relative
        if target.is_file() or target.is_symlink():
            target.unlink()
        for parent in target.parents:  # the folders it leaves empty, up to out
            if parent == out or not parent.is_dir() or any(parent.iterdir()):
                break
            parent.rmdir()
    kept = [(w, r) for w, r in entries if w != writer and r not in new]
    lines = [_MANIFEST_HEADER] + [f"{w}\t{r}" for w, r in kept + [(writer, r) for r in new]]
    temporary = staging / OUTPUT_MARKER
    temporary.write_text("\n".join(lines) + "\n", encoding="utf-8")
    os.replace(temporary, out / OUTPUT_MARKER)


@contextmanager
def atomic_output(out, writer: str = "run") -> Iterator[Path]:
    """Yields a temporary folder beside ``out`` to write a run's files into. When the block
    ends normally its files move into ``out``: each replaces the file of that name (which a
    run of neurocore must have written, by the manifest), the files ``writer``'s previous run
    left there and this one did not write are removed, and everything else in ``out`` (the
    user's files, other writers' output: each study is a writer) stays. When the block raises,
    the temporary folder is removed and ``out`` is untouched."""
    out = check_output_folder(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{out.name}.new-", dir=out.parent))
    try:
        yield staging
        _commit(staging, out, writer)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def json_safe(value):
    """``value`` with every non-finite float (NaN, inf: a diverged run's metric) replaced by
    None, nested dicts and lists included: JSON has no NaN or Infinity, and Python's json
    module would write them as tokens other JSON readers refuse. A null in neurocore's JSON
    is a metric that has no finite value (docs/robustness.md)."""
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def json_text(value) -> str:
    """``value`` as indented JSON, non-finite floats as null (:func:`json_safe`); strict: a
    value JSON cannot hold raises instead of being written."""
    return json.dumps(json_safe(value), indent=2, allow_nan=False)
