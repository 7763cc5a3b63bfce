"""The machine a benchmark ran on, for its summary."""

from __future__ import annotations

import os
import platform
from pathlib import Path


def machine() -> str:
    """The machine a run was on, for the summary: CPU model and core count."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def _load() -> str:
    """The load average at the end of the run (other work on the machine slows the study)."""
    try:
        return ", ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "n/a"

