"""What every study returns: the data of its runs, and what it wrote of them."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List


@dataclass
class StudyData:
    """What a study's runs gave, before anything is written."""

    rows: List[Dict[str, object]]  # one per run, as in the CSV
    summary: Dict[str, object]  # the study's headline numbers (arrays for grids)
    settings: Dict[str, object] = field(default_factory=dict)  # what the runs used


@dataclass
class StudyResult:
    """What a study wrote and what it found."""

    name: str
    files: List[Path]
    rows: List[Dict[str, object]]  # one per run, as in the CSV
    summary: Dict[str, object]  # the study's headline numbers (arrays for grids)
    seconds: float = 0.0
    notes: List[str] = field(default_factory=list)
