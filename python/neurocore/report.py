"""Writing results for people: number formatting, markdown tables, CSV files and figures, shared
by the paper's reproduction (:mod:`neurocore.reproduce`) and the studies
(:mod:`neurocore.studies`)."""

from __future__ import annotations

import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Dict, Iterator, List, Sequence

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


#: the file that marks a folder as neurocore's output, so that a later run may replace it
OUTPUT_MARKER = ".neurocore-output"


def check_output_folder(out) -> Path:
    """Raises ValueError unless ``out`` can take a run's output: a new folder, an empty one,
    or one a previous run wrote (it is replaced whole, so a folder of other files is refused
    rather than emptied)."""
    if str(out) == "":
        raise ValueError("the output folder must not be empty ('')")
    out = Path(out)
    if out.exists():
        if not out.is_dir():
            raise ValueError(f"output folder {out} exists and is not a folder")
        if any(out.iterdir()) and not (out / OUTPUT_MARKER).exists():
            raise ValueError(f"output folder {out} holds files neurocore did not write; give a "
                             "new or empty folder (each run replaces its output folder)")
    for parent in out.absolute().parents:  # the first one that exists must be a folder
        if parent.exists():
            if not parent.is_dir():
                raise ValueError(f"output folder {out}: {parent} is not a folder")
            break
    return out


@contextmanager
def atomic_output(out) -> Iterator[Path]:
    """Yields a temporary folder beside ``out`` to write a run's files into. When the block
    ends normally the folder replaces ``out``, which then holds this run's files only; when it
    raises, the temporary folder is removed and ``out`` keeps the previous results untouched."""
    out = check_output_folder(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{out.name}.new-", dir=out.parent))
    try:
        (staging / OUTPUT_MARKER).write_text("written by neurocore; replaced by the next run\n")
        yield staging
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    previous = None
    if out.exists():
        previous = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
        os.replace(out, previous / out.name)
    os.replace(staging, out)
    if previous is not None:
        shutil.rmtree(previous, ignore_errors=True)
