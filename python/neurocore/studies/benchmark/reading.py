"""The benchmark's reading: plain sentences, every word chosen by the numbers. A row's error
is the median over the draws of the arm with its interquartile range; one controller beats
another only where their ranges separate (its 75th percentile below the other's 25th), and
the two tie otherwise."""

from __future__ import annotations

from typing import Dict, List, Sequence, Tuple

import numpy as np

from neurocore.studies.benchmark.setups import (
    ACTUATOR_BANDWIDTH,
    CONDITIONS,
    CONTROL_EVERY,
    DT,
    ENCODER_COUNTS,
    EXACT,
    LABELS,
    MODEL_ERROR_CONDITIONS,
    PAPER,
    columns,
)


#: the numbers of a row that :func:`aggregate` takes the median of over the draws
_MEDIANS = ("peak_torque", "peak_torque_over_limit", "torque_variation_rate",
            "switching_frequency", "clipped_share")


def _quantiles(values: Sequence[float]) -> Tuple[float, float, float]:
    """(25 %, 50 %, 75 %) of ``values`` without interpolation (an infinite value, a
    diverged draw, stays one)."""
    q = np.percentile(np.asarray(values, float), [25, 50, 75], method="nearest")
    return float(q[0]), float(q[1]), float(q[2])


def aggregate(draw_rows: Sequence[Dict[str, object]]) -> List[Dict[str, object]]:
    """One row per (arm, condition, controller) from its rows of every draw: ``rms`` the
    median of the RMS errors (a diverged draw counts as infinite), ``rms_q25`` and
    ``rms_q75`` their quartiles, ``rms_draws`` each draw's, ``diverged`` whether the median
    diverged and ``diverged_draws`` how many did; the other numbers are medians."""
    groups: Dict[Tuple[str, str, str], List[Dict[str, object]]] = {}
    for r in draw_rows:
        groups.setdefault((r["arm"], r["condition"], r["controller"]), []).append(r)
    out = []
    for group in groups.values():
        first = group[0]
        rms = [float("inf") if r["diverged"] or not np.isfinite(r["rms"]) else float(r["rms"])
               for r in group]
        q25, q50, q75 = _quantiles(rms)
        row = {k: first[k] for k in ("arm", "condition", "controller", "label", "gains")}
        row.update(rms=q50 if np.isfinite(q50) else float("nan"), rms_q25=q25, rms_q75=q75,
                   rms_draws=[float(r["rms"]) for r in group],
                   diverged=not np.isfinite(q50),
                   diverged_draws=sum(bool(r["diverged"]) for r in group), draws=len(group))
        joints = [r["rms_per_joint"] for r in group if len(r["rms_per_joint"])]
        row["rms_per_joint"] = ([float(v) for v in np.median(np.array(joints), axis=0)]
                                if joints else [])
        for key in _MEDIANS:
            values = [float(r[key]) for r in group if np.isfinite(r[key])]
            row[key] = float(np.median(values)) if values else float("nan")
        out.append(row)
    return out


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
    for arm in arms:
        # which hybrid: two gain rules are in the table
        hybrid = "the " + next((r["label"] for r in rows if r["arm"] == arm
                                and r["controller"] == paper), LABELS.get(paper, paper))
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
        exact = _by(rows, arm, EXACT)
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
            errors = [c for c in MODEL_ERROR_CONDITIONS if c in conditions
                      and {paper, "pd_gravity"} <= set(_by(rows, arm, c))]
            wins = [c for c in errors
                    if beats(_by(rows, arm, c)[paper], _by(rows, arm, c)["pd_gravity"])]
            words.append(("Under model error it beats PD + gravity with " + " and with ".join(
                f"{c} ({_err(_by(rows, arm, c)[paper])} vs "
                f"{_err(_by(rows, arm, c)['pd_gravity'])})" for c in wins) + ".") if wins
                else f"Under model error ({', '.join(errors)}) it does not beat PD + gravity.")
        words += _why(rows, arm, conditions, paper)
        words += _ideal(rows, arm, conditions)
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
    exact model, on the exact model and under each model error of MODEL_ERROR_CONDITIONS run
    (masses, payload, friction, combined), in absolute terms, against the hybrid's."""
    exact = _by(rows, arm, EXACT)
    # in table order, not a set's: of two rows that rank alike (both diverged) the first is
    # named, the same in every process (a set of strings iterates in the hash seed's order)
    based = [exact[name] for name, c in columns().items() if c.model_based and name in exact]
    errors = [c for c in MODEL_ERROR_CONDITIONS if c in conditions]
    if paper not in exact or not based or not errors:
        return []
    best = min(based, key=_rank_key)
    hybrid = "the " + exact[paper]["label"]

    def path(controller: str) -> str:
        parts = []
        for c in errors:
            r = _by(rows, arm, c).get(controller)
            parts.append(f"{_err(r) if r is not None else 'n/a'} ({c})")
        return f"from {_err(exact[controller])} to " + " and ".join(parts)

    return [f"Model error takes the error of {best['label']} (the best model-based "
            f"controller on the exact model) {path(best['controller'])}; {hybrid}'s "
            f"{path(paper)}."]


#: the real actuator of the ``actuator`` condition, in words
ACTUATOR_WORDS = (f"{1 / (CONTROL_EVERY * DT):g} Hz control, a {ACTUATOR_BANDWIDTH:g} Hz torque "
                  f"lag, a {ENCODER_COUNTS.bit_length() - 1}-bit encoder")


def _ideal(rows, arm: str, conditions) -> List[str]:
    """Whether what tracks best on the ideal actuator (the exact condition) still does on the
    real one (the actuator condition): a controller that ties for best on the ideal actuator
    and loses on the real one "wins only on an ideal actuator"; those the real one loses."""
    if EXACT not in conditions or "actuator" not in conditions:
        return []
    ideal, real = _by(rows, arm, EXACT), _by(rows, arm, "actuator")
    common = [c for c in ideal if c in real]
    if not common:
        return []
    best_ideal = min((ideal[c] for c in common), key=_rank_key)
    best_real = min((real[c] for c in common), key=_rank_key)
    top = [c for c in common if not beats(best_ideal, ideal[c]) and not _gone(ideal[c])]
    only = [c for c in top if beats(best_real, real[c])]
    out = []
    if only:
        out.append("On the ideal actuator " + ", ".join(
            f"{ideal[c]['label']} ({_err(ideal[c])})" for c in only)
            + f" {'track' if len(only) > 1 else 'tracks'} best, but on a real one "
            f"({ACTUATOR_WORDS}) {'they lose' if len(only) > 1 else 'it loses'} to "
            f"{best_real['label']} ({_err(best_real)} vs "
            + ", ".join(_err(real[c]) for c in only) + "): "
            + ("they win" if len(only) > 1 else "it wins") + " only on an ideal actuator.")
    else:
        out.append(f"On a real actuator ({ACTUATOR_WORDS}) what tracks best on the ideal one "
                   f"still does: {best_real['label']} ({_err(best_real)}).")
    lost = [real[c]["label"] for c in common if _gone(real[c]) and not _gone(ideal[c])]
    if lost:
        out.append("Lost on the real actuator only: " + ", ".join(lost) + ".")
    return out
