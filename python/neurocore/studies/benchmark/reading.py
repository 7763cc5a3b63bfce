"""The benchmark's reading: plain sentences, every word chosen by the numbers. A row's error
is the median over the draws of the arm with its interquartile range; one controller beats
another only where their ranges separate (its 75th percentile below the other's 25th), and
the two tie otherwise."""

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


def _gone(r: Dict) -> bool:
    return bool(r["diverged"]) or not np.isfinite(r["rms"])


def _rank_key(r: Dict) -> Tuple[bool, float]:
    return (_gone(r), r["rms"])


def _spread(r: Dict) -> Tuple[float, float]:
    """(25 %, 75 %) of a row's RMS error over the draws (its value twice for one run); a
    diverged row is infinite."""
    if _gone(r):
        return float("inf"), float("inf")
    return float(r.get("rms_q25", r["rms"])), float(r.get("rms_q75", r["rms"]))


def beats(a: Dict, b: Dict) -> bool:
    """Whether row ``a`` tracks better than row ``b`` beyond the spread of the draws: a's 75th
    percentile below b's 25th (a diverged row beats none and any finite row beats it)."""
    if _gone(a):
        return False
    return _spread(a)[1] < _spread(b)[0]


def _err(r: Dict) -> str:
    if _gone(r):
        return "diverged"
    q25, q75 = _spread(r)
    spread = f" [{q25:.3g}, {q75:.3g}]" if r.get("draws", 1) > 1 else ""
    return f"{r['rms']:.3g} rad{spread}"


def _versus(a: Dict, b: Dict, what: str) -> str:
    return f"{what} ({_err(a)} vs {_err(b)})"


def reading(rows: Sequence[Dict], arms: Sequence[str], conditions: Sequence[str] = CONDITIONS,
            paper: str = PAPER) -> List[str]:
    """The plain reading, one paragraph per arm, every word chosen by the numbers of ``rows``:
    where the paper's hybrid (``paper``) tracks best, where it loses and to whom, where it
    ties (overlapping spreads over the draws), how it fares against PD + gravity with the
    exact model and under model error, and the model-free rule against the model-based one.
    Errors are medians over the draws, [25 %, 75 %] after them."""
    out = []
    hybrid = "the " + LABELS.get(paper, paper)  # which hybrid: two gain rules are in the table
    for arm in arms:
        words = [f"**{arm}**:"]
        for condition in conditions:
            by = _by(rows, arm, condition)
            if paper not in by:
                continue
            hy = by[paper]
            others = sorted((r for c, r in by.items() if c != paper), key=_rank_key)
            lose = [r for r in others if beats(r, hy)]
            tie = [r for r in others if not beats(r, hy) and not beats(hy, r)]
            if not lose and not tie:
                nxt = others[0] if others else None
                words.append(f"{condition}: {hybrid} tracks best ({_err(hy)}"
                             + (f"; next {nxt['label']}, {_err(nxt)})." if nxt else ")."))
                continue
            parts = []
            if lose:
                parts.append("loses to " + ", ".join(f"{r['label']} ({_err(r)})" for r in lose))
            if tie:
                parts.append("ties with " + ", ".join(f"{r['label']} ({_err(r)})" for r in tie)
                             + " (spreads overlap)")
            words.append(f"{condition}: {hybrid} ({_err(hy)}) " + " and ".join(parts) + ".")
        exact = _by(rows, arm, TUNING_CONDITION)
        if paper in exact and "pd_gravity" in exact:
            hy, pg = exact[paper], exact["pd_gravity"]
            if beats(pg, hy):
                words.append("With an exact model " + _versus(
                    pg, hy, f"PD + gravity tracks better than {hybrid}") + ".")
            elif beats(hy, pg):
                words.append("With an exact model " + _versus(
                    hy, pg, f"{hybrid} tracks better than PD + gravity") + ".")
            else:
                words.append("With an exact model " + _versus(
                    hy, pg, f"{hybrid} and PD + gravity tie") + ".")
            errors = [c for c in ("masses +20 %", "payload") if c in conditions
                      and {paper, "pd_gravity"} <= set(_by(rows, arm, c))]
            wins = [c for c in errors
                    if beats(_by(rows, arm, c)[paper], _by(rows, arm, c)["pd_gravity"])]
            words.append(("Under model error it beats PD + gravity with " + " and with ".join(
                f"{c} ({_err(_by(rows, arm, c)[paper])} vs "
                f"{_err(_by(rows, arm, c)['pd_gravity'])})" for c in wins) + ".") if wins
                else "Under model error (masses, payload) it does not beat PD + gravity.")
        words += _why(rows, arm, conditions, paper)
        if {"hybrid_model", "hybrid_free"} <= set(exact):
            m, f = exact["hybrid_model"], exact["hybrid_free"]
            verdict = ("better than" if beats(f, m) else "worse than" if beats(m, f)
                       else "level with")
            words.append(f"The model-free rule's hybrid is {verdict} the model rule's on the "
                         f"exact model ({_err(f)} vs {_err(m)}).")
        out.append(" ".join(words))
    return out


def _why(rows, arm: str, conditions, paper: str) -> List[str]:
    """Why the ranking moves: the error of the model-based baseline that tracks best on the
    exact model, on the exact model and under model error (masses, payload), in absolute
    terms, against the hybrid's."""
    exact = _by(rows, arm, TUNING_CONDITION)
    based = [exact[c] for c in MODEL_BASED if c in exact]
    errors = [c for c in ("masses +20 %", "payload") if c in conditions]
    if paper not in exact or not based or not errors:
        return []
    best = min(based, key=_rank_key)
    hybrid = "the " + LABELS.get(paper, paper)

    def path(controller: str) -> str:
        parts = []
        for c in errors:
            r = _by(rows, arm, c).get(controller)
            parts.append(f"{_err(r) if r is not None else 'n/a'} ({c})")
        return f"from {_err(exact[controller])} to " + " and ".join(parts)

    return [f"Model error takes the error of {best['label']} (the best model-based "
            f"controller on the exact model) {path(best['controller'])}; {hybrid}'s "
            f"{path(paper)}."]
