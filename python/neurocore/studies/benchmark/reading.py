"""The benchmark's reading: plain sentences, every word chosen by the numbers."""

from __future__ import annotations

from typing import Dict, List, Sequence, Tuple

import numpy as np

from neurocore.studies.benchmark.setups import (
    CONDITIONS,
    LABELS,
    MODEL_BASED,
    PAPER,
    TUNING_CONDITION,
)


def _by(rows, arm: str, condition: str) -> Dict[str, Dict]:
    return {r["controller"]: r for r in rows if r["arm"] == arm and r["condition"] == condition}


def _rank_key(r: Dict) -> Tuple[bool, float]:
    return (bool(r["diverged"]) or not np.isfinite(r["rms"]), r["rms"])


def _err(r: Dict) -> str:
    return "diverged" if r["diverged"] or not np.isfinite(r["rms"]) else f"{r['rms']:.3g} rad"


def reading(rows: Sequence[Dict], arms: Sequence[str], conditions: Sequence[str] = CONDITIONS,
            paper: str = PAPER) -> List[str]:
    """The plain reading, one paragraph per arm, every word chosen by the numbers of ``rows``:
    where the paper's hybrid (``paper``) tracks best, where it loses and to whom, how it fares
    against PD + gravity with the exact model and under model error, and the model-free rule
    against the model-based one."""
    out = []
    hybrid = "the " + LABELS.get(paper, paper)  # which hybrid: two gain rules are in the table
    for arm in arms:
        words = [f"**{arm}**:"]
        for condition in conditions:
            by = _by(rows, arm, condition)
            if paper not in by:
                continue
            hy = by[paper]
            ranked = sorted(by.values(), key=_rank_key)
            better = [r for r in ranked if _rank_key(r) < _rank_key(hy)]
            if not better:
                nxt = ranked[1] if len(ranked) > 1 else None
                words.append(f"{condition}: {hybrid} tracks best ({_err(hy)}"
                             + (f"; next {nxt['label']}, {_err(nxt)})." if nxt else ")."))
            else:
                words.append(f"{condition}: {hybrid} ({_err(hy)}) loses to "
                             + ", ".join(f"{r['label']} ({_err(r)})" for r in better) + ".")
        exact = _by(rows, arm, TUNING_CONDITION)
        if paper in exact and "pd_gravity" in exact:
            hy, pg = exact[paper], exact["pd_gravity"]
            if _rank_key(pg) < _rank_key(hy):
                words.append(f"With an exact model PD + gravity tracks better than {hybrid} "
                             f"({_err(pg)} vs {_err(hy)}).")
            else:
                words.append(f"With an exact model {hybrid} tracks better than PD + gravity "
                             f"({_err(hy)} vs {_err(pg)}).")
            wins = [c for c in ("masses +20 %", "payload") if c in conditions
                    and {paper, "pd_gravity"} <= set(_by(rows, arm, c))
                    and _rank_key(_by(rows, arm, c)[paper])
                    < _rank_key(_by(rows, arm, c)["pd_gravity"])]
            words.append(("Under model error it beats PD + gravity with " + " and with ".join(
                f"{c} ({_err(_by(rows, arm, c)[paper])} vs "
                f"{_err(_by(rows, arm, c)['pd_gravity'])})" for c in wins) + ".") if wins
                else "Under model error (masses, payload) it does not beat PD + gravity.")
        words += _why(rows, arm, conditions, paper)
        if {"hybrid_model", "hybrid_free"} <= set(exact):
            m, f = exact["hybrid_model"], exact["hybrid_free"]
            verdict = ("better than" if _rank_key(f) < _rank_key(m) else "no better than")
            words.append(f"The model-free rule's hybrid is {verdict} the model rule's on the "
                         f"exact model ({_err(f)} vs {_err(m)}).")
        out.append(" ".join(words))
    return out


def _why(rows, arm: str, conditions, paper: str) -> List[str]:
    """Why the ranking moves: how much model error (masses, payload) multiplies the error of
    the model-based baseline that tracks best on the exact model, against the hybrid's."""
    exact = _by(rows, arm, TUNING_CONDITION)
    based = [exact[c] for c in MODEL_BASED if c in exact]
    errors = [c for c in ("masses +20 %", "payload") if c in conditions]
    if paper not in exact or not based or not errors:
        return []
    best = min(based, key=_rank_key)
    hybrid = "the " + LABELS.get(paper, paper)

    def growth(controller: str) -> str:
        parts = []
        for c in errors:
            r = _by(rows, arm, c).get(controller)
            if r is None or _rank_key(r)[0] or _rank_key(exact[controller])[0]:
                parts.append(f"{c}: diverged" if r is not None and r["diverged"] else
                             f"{c}: n/a")
            else:
                parts.append(f"{c}: x {r['rms'] / exact[controller]['rms']:.3g}")
        return ", ".join(parts)

    return [f"Model error multiplies the error of {best['label']} (the best model-based "
            f"controller on the exact model) by {growth(best['controller'])}; {hybrid}'s by "
            f"{growth(paper)}."]

