"""Writing results for people: number formatting, markdown tables, CSV files and figures, shared
by the paper's reproduction (:mod:`neurocore.reproduce`) and the studies
(:mod:`neurocore.studies`)."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Dict, List, Sequence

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
    """The lines of a markdown table; cells that are not strings go through :func:`fmt`."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(v if isinstance(v, str) else fmt(v) for v in row) + " |"
              for row in rows]
    return lines


def prepare(out) -> Path:
    """The output folder, created if missing."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    return out


def save_figure(fig, path: Path, dpi: int = 110) -> Path:
    fig.savefig(path, dpi=dpi)
    return path


def write_csv(path: Path, rows: List[Dict[str, object]]) -> Path:
    """One line per row, the columns of the first row."""
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    return path


def write_markdown(path: Path, title: str, notes: Sequence[str], header: Sequence[str],
                   table: Sequence[Sequence[object]], figures: Sequence[Path]) -> Path:
    """A summary page: title, notes (one per line), one table, links to the figures."""
    lines = [f"# {title}", ""] + [f"{n}  " for n in notes] + [""]
    lines += markdown_table(header, table)
    lines += ["", "Figures: " + ", ".join(f"[{p.name}]({p.name})" for p in figures), ""]
    path.write_text("\n".join(lines))
    return path
