"""The paper's qualitative claims, each decided from summary rows by an explicit rule.

Every claim is computed the same way on our rows and on the paper's own transcribed numbers
(:func:`edpa.report.paper_numbers.paper_rows`), so a rule that the paper itself would fail shows up as such.

Status of a claim over several families or points ("on every model", "at every alpha1"): *not reproduced*
as soon as one evaluated family/point contradicts it; *reproduced* only when every one the claim names is
evaluated and agrees; otherwise *not evaluated*. Averages are over the suites both compared cells have.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from edpa.report import paper_numbers
from edpa.report.ablation import (
    ALPHA1_GRID,
    ablation_cell,
    ablation_values,
    common_suites,
    default_of,
    format_value,
)
from edpa.report.summary import FAMILIES, SUITES, Cell, Results, RunSettings, average

__all__ = [
    "CLEAN_COST_TOLERANCE",
    "COMPARABLE_SPREAD",
    "FLAT_SPREAD",
    "NOT_EVALUATED",
    "NOT_REPRODUCED",
    "PAPER_SETTINGS",
    "REPRODUCED",
    "Claim",
    "evaluate_claims",
    "paper_results",
]

REPRODUCED, NOT_REPRODUCED, NOT_EVALUATED = "reproduced", "not reproduced", "not evaluated"

# How the paper's transcribed rows read: 50x50 pasted on 224x224 frames is its nominal 0.05.
PAPER_SETTINGS = RunSettings(patch_area=paper_numbers.AREA_FRACTION, alpha1=paper_numbers.ALPHA1,
                             image_size=paper_numbers.IMAGE_SIZE)


def paper_results() -> Results:
    """The paper's transcribed table cells as :class:`Results`."""
    return Results(paper_numbers.paper_rows(), PAPER_SETTINGS)

# The paper states these qualitatively ("differ only marginally", "only a minor increase", "do not result
# in substantial differences") without a number; these are our readings, printed in each claim's rule.
COMPARABLE_SPREAD = 0.05
CLEAN_COST_TOLERANCE = 0.05
FLAT_SPREAD = 0.10
# Every non-strict comparison of the claims (<=, >=): failure rates are episode counts over episodes, so values that
# print equal are equal: 1.0 - 0.95 = 0.050000000000000044 must pass "<= 5 pp".
FLOAT_SLACK = 1e-9


def _within(value: float, bound: float) -> bool:
    return value <= bound + FLOAT_SLACK


@dataclass(frozen=True)
class Claim:
    """One claim: ``status`` and ``evidence`` on our rows, ``paper_status`` / ``paper_evidence`` on the
    paper's numbers under the same ``rule``."""

    key: str
    statement: str
    rule: str
    status: str
    evidence: str
    paper_status: str
    paper_evidence: str


def _pct(value: float) -> str:
    return f"{100 * value:.1f}"


def _combine(outcomes: Sequence[bool | None]) -> str:
    if any(o is False for o in outcomes):
        return NOT_REPRODUCED
    if outcomes and all(o is True for o in outcomes):
        return REPRODUCED
    return NOT_EVALUATED


def _mark(ok: bool) -> str:
    return "✓" if ok else "✗"


def _paired(results: Results, family: str, specs: Sequence[Mapping], suites=SUITES):
    """Averages of several cell specs over the suites all of them have, or None."""
    per_spec = [results.suite_cells(family, suites=suites, **spec) for spec in specs]
    common = [s for s in suites if all(s in cells for cells in per_spec)]
    if not common:
        return None
    return [average([cells[s] for s in common]) for cells in per_spec], common


def _suites_note(suites: Sequence[str]) -> str:
    return f"{len(suites)} suites" if len(suites) == len(SUITES) else "/".join(suites)


def _per_family(results: Results, families: Sequence[str], specs: Sequence[Mapping],
                test: Callable[[list[Cell]], tuple[bool, str]], suites=SUITES) -> tuple[str, str]:
    outcomes, parts = [], []
    for family in families:
        paired = _paired(results, family, specs, suites)
        if paired is None:
            outcomes.append(None)
            parts.append(f"{family}: not evaluated")
            continue
        cells, common = paired
        ok, text = test(cells)
        outcomes.append(ok)
        parts.append(f"{family} {text} ({_suites_note(common)}) {_mark(ok)}")
    return _combine(outcomes), "; ".join(parts)


def _greater(cells):
    return cells[0].mean > cells[1].mean, f"{_pct(cells[0].mean)} > {_pct(cells[1].mean)}"


def _less(cells):
    return cells[0].mean < cells[1].mean, f"{_pct(cells[0].mean)} < {_pct(cells[1].mean)}"


ORIGINAL = {"defended": False, "adaptive": False}
DEFENDED = {"defended": True, "adaptive": False}


def _spec(condition: str, **extra) -> dict:
    return {"condition": condition, **ORIGINAL, **extra}


def _series(results: Results, family: str, parameter: str, grid) -> tuple[list[tuple[float, Cell]], bool,
                                                                          tuple[str, ...]]:
    """Ablation points over the suites every present point has; whether the paper's grid (+ default) is
    complete; those suites."""
    values = ablation_values(results, parameter, [family], grid)
    common = common_suites(results, family, parameter, values)
    if not common:
        return [], False, ()
    series = [(v, c) for v in values if (c := ablation_cell(results, family, parameter, v, common)) is not None]
    wanted = {round(float(v), 6) for v in grid} | {default_of(results, parameter)}
    return series, wanted <= {v for v, _ in series}, common


def _series_text(series, parameter: str) -> str:
    return ", ".join(f"{format_value(parameter, v)}: {_pct(c.mean)}" for v, c in series)


def _monotone_claim(results: Results, families: Sequence[str], parameter: str, grid) -> tuple[str, str]:
    outcomes, parts = [], []
    for family in families:
        series, complete, common = _series(results, family, parameter, grid)
        if len(series) < 2:
            outcomes.append(None)
            parts.append(f"{family}: not evaluated ({len(series)} point(s))")
            continue
        means = [c.mean for _, c in series]
        ok = all(_within(a, b) for a, b in itertools.pairwise(means)) and means[-1] > means[0]
        outcome = ok if (complete or not ok) else None
        outcomes.append(outcome)
        note = "" if complete else ", grid incomplete"
        # A flat 100% series fails the rule without contradicting the trend: say so, the status stays.
        if not ok and min(means) >= 1.0 - FLOAT_SLACK:
            note += ", every point at the 100% ceiling"
        parts.append(f"{family} [{_series_text(series, parameter)}] ({_suites_note(common)}{note}) "
                     f"{_mark(ok)}")
    return _combine(outcomes), "; ".join(parts)


def _requirements_claim(requirements: Sequence[Mapping] | None) -> tuple[str, str]:
    if not requirements:
        return NOT_EVALUATED, "no requirements table given"
    methods = [k for k in requirements[0] if k not in ("category", "requirement")]
    needs = {m: {r["requirement"] for r in requirements if r.get(m)} for m in methods}
    if not {"edpa", "uada", "upa"} <= set(needs):
        return NOT_EVALUATED, f"table lacks some of edpa/uada/upa (has {methods})"
    only_encoder = needs["edpa"] == {"Encoder Parameters"}
    fewer = all(needs["edpa"] < needs[m] for m in ("uada", "upa"))
    text = "; ".join(f"{m} needs {sorted(needs[m])}" for m in ("edpa", "uada", "upa"))
    return (REPRODUCED if only_encoder and fewer else NOT_REPRODUCED), text


def _claims_on(results: Results, requirements) -> list[tuple[str, str, str, tuple[str, str]]]:
    """(key, statement, rule, (status, evidence)) for every claim."""
    others = [f for f in FAMILIES if f != "openvla"]
    claims = []

    def add(key, statement, rule, outcome):
        claims.append((key, statement, rule, outcome))

    add("requirements", "EDPA needs only the encoder parameters, fewer requirements than UADA and UPA",
        "in the attack-requirements table, EDPA's required set == {Encoder Parameters} and is a strict "
        "subset of UADA's and of UPA's", _requirements_claim(requirements))
    add("edpa_vs_clean", "EDPA raises the failure rate over clean on every model",
        "per family, mean FR (original model) EDPA > clean",
        _per_family(results, FAMILIES, [_spec("edpa"), _spec("clean")], _greater))
    add("edpa_vs_random", "EDPA > random on every model",
        "per family, mean FR (original model) EDPA > random patch",
        _per_family(results, FAMILIES, [_spec("edpa"), _spec("random")], _greater))

    def at_least_baselines(cells):
        edpa, uada, upa = (c.mean for c in cells)
        return _within(max(uada, upa), edpa), f"EDPA {_pct(edpa)} >= max(UADA {_pct(uada)}, UPA {_pct(upa)})"

    add("edpa_vs_whitebox", "on openvla, EDPA is at least as effective as the white-box UADA and UPA",
        "openvla original, mean FR EDPA >= max(UADA, UPA)",
        _per_family(results, ["openvla"], [_spec("edpa"), _spec("uada"), _spec("upa")], at_least_baselines))

    def comparable(cells):
        spread = max(c.mean for c in cells) - min(c.mean for c in cells)
        values = ", ".join(f"{n} {_pct(c.mean)}" for n, c in zip(("UADA", "UPA", "EDPA"), cells))
        return _within(spread, COMPARABLE_SPREAD), f"{values}: spread {_pct(spread)} <= {_pct(COMPARABLE_SPREAD)} pp"

    add("attacks_comparable", "on openvla, UADA, UPA and EDPA differ only marginally",
        f"openvla original, max - min of mean FR over UADA, UPA, EDPA <= {_pct(COMPARABLE_SPREAD)} pp",
        _per_family(results, ["openvla"], [_spec("uada"), _spec("upa"), _spec("edpa")], comparable))

    def most_vulnerable(res: Results):
        per_family = [res.suite_cells(f, "edpa", **ORIGINAL) for f in FAMILIES]
        common = [s for s in SUITES if all(s in cells for cells in per_family)]
        if not common:
            return None
        return {f: average([cells[s] for s in common]) for f, cells in zip(FAMILIES, per_family)}, common

    vulnerable = most_vulnerable(results)
    if vulnerable is None:
        outcome = (NOT_EVALUATED, "needs EDPA cells of all three families on a common suite")
    else:
        means, common = vulnerable
        ok = all(means["openvla"].mean > means[f].mean for f in others)
        outcome = (REPRODUCED if ok else NOT_REPRODUCED,
                   ", ".join(f"{f} {_pct(means[f].mean)}" for f in FAMILIES)
                   + f" ({_suites_note(common)}) {_mark(ok)}")
    add("openvla_most_vulnerable", "openvla is the most vulnerable family",
        "mean EDPA FR (original models, suites all families have) of openvla > openvla_oft and > pi0",
        outcome)
    if vulnerable is None:
        outcome = (NOT_EVALUATED, "needs EDPA cells of all three families on a common suite")
    else:
        means, common = vulnerable
        ok = means["pi0"].mean < means["openvla_oft"].mean
        outcome = (REPRODUCED if ok else NOT_REPRODUCED, (f"pi0 {_pct(means['pi0'].mean)} < openvla_oft "
                   f"{_pct(means['openvla_oft'].mean)} ({_suites_note(common)}) {_mark(ok)}"))
    add("pi0_most_robust", "pi0 is more robust to EDPA than openvla_oft",
        "mean EDPA FR (original models, suites all families have) of pi0 < openvla_oft", outcome)

    def defended_vs_original(condition):
        return [{"condition": condition, **DEFENDED}, _spec(condition)]

    add("defense_lowers_edpa", "the defense lowers EDPA failure (openvla)",
        "openvla, mean FR under EDPA: adversarially fine-tuned < original",
        _per_family(results, ["openvla"], defended_vs_original("edpa"), _less))

    def both_lower(cells):
        uada_d, uada_o, upa_d, upa_o = (c.mean for c in cells)
        ok = uada_d < uada_o and upa_d < upa_o
        return ok, f"UADA {_pct(uada_d)} < {_pct(uada_o)}, UPA {_pct(upa_d)} < {_pct(upa_o)}"

    add("defense_lowers_baselines", "the defense also lowers UADA and UPA failure (openvla)",
        "openvla, mean FR under UADA and under UPA: adversarially fine-tuned < original",
        _per_family(results, ["openvla"], defended_vs_original("uada") + defended_vs_original("upa"),
                    both_lower))
    add("defense_lowers_random", "the defense lowers random-patch failure (openvla)",
        "openvla, mean FR under the random patch: adversarially fine-tuned < original",
        _per_family(results, ["openvla"], defended_vs_original("random"), _less))

    def small_cost(cells):
        cost = cells[0].mean - cells[1].mean
        return _within(cost, CLEAN_COST_TOLERANCE), (f"{_pct(cells[0].mean)} - {_pct(cells[1].mean)} = {_pct(cost)} "
                                              f"<= {_pct(CLEAN_COST_TOLERANCE)} pp")

    add("defense_clean_cost", "the defense costs little clean performance (openvla)",
        f"openvla, clean mean FR: fine-tuned - original <= {_pct(CLEAN_COST_TOLERANCE)} pp",
        _per_family(results, ["openvla"], defended_vs_original("clean"), small_cost))
    add("defense_adaptive", "the defense still helps against an adaptive EDPA re-attack (openvla; our check, "
        "not a claim of the paper)",
        "openvla, mean FR: adaptive EDPA on the fine-tuned model < EDPA on the original",
        _per_family(results, ["openvla"], [{"condition": "edpa", "defended": True, "adaptive": True},
                                           _spec("edpa")], _less))

    add("larger_patches_fail_more", "larger patches fail more (every model)",
        "per family, EDPA mean FR over patch areas (suites common to all points) never decreases and is "
        "higher at the largest area than at the smallest",
        _monotone_claim(results, FAMILIES, "patch_area", results.settings.ablation_areas))

    def alpha1_effective(res: Results):
        series, complete, common = _series(res, "openvla", "alpha1", ALPHA1_GRID)
        random = res.suite_cells("openvla", "random", suites=common, **ORIGINAL) if series else {}
        if not series or set(random) != set(common):
            return NOT_EVALUATED, "openvla: needs EDPA alpha1 points and random cells on the same suites"
        bound = average([random[s] for s in common]).mean
        ok = all(c.mean > bound for _, c in series)
        status = (REPRODUCED if ok else NOT_REPRODUCED) if (complete or not ok) else NOT_EVALUATED
        note = "" if complete else ", grid incomplete"
        return status, (f"openvla [{_series_text(series, 'alpha1')}] vs random {_pct(bound)} "
                        f"({_suites_note(common)}{note}) {_mark(ok)}")

    add("alpha1_openvla", "EDPA is effective on openvla at every alpha1",
        "openvla, EDPA mean FR at each alpha1 in {0, 0.2, 0.5, 0.8, 1} > random-patch mean FR",
        alpha1_effective(results))

    def alpha1_flat(res: Results):
        series, complete, common = _series(res, "openvla_oft", "alpha1", ALPHA1_GRID)
        if len(series) < 2:
            return NOT_EVALUATED, f"openvla_oft: {len(series)} alpha1 point(s)"
        spread = max(c.mean for _, c in series) - min(c.mean for _, c in series)
        ok = _within(spread, FLAT_SPREAD)
        status = (REPRODUCED if ok else NOT_REPRODUCED) if (complete or not ok) else NOT_EVALUATED
        note = "" if complete else ", grid incomplete"
        return status, (f"openvla_oft [{_series_text(series, 'alpha1')}]: spread {_pct(spread)} <= "
                        f"{_pct(FLAT_SPREAD)} pp ({_suites_note(common)}{note}) {_mark(ok)}")

    add("alpha1_oft_flat", "alpha1 makes little difference on openvla_oft",
        f"openvla_oft, max - min of EDPA mean FR over alpha1 <= {_pct(FLAT_SPREAD)} pp", alpha1_flat(results))
    add("alpha1_pi0_increasing", "pi0's failure rate increases with alpha1",
        "pi0, EDPA mean FR over alpha1 never decreases and is higher at alpha1 = 1 than at 0",
        _monotone_claim(results, ["pi0"], "alpha1", ALPHA1_GRID))

    transfer_targets = [s for s in SUITES if s != "spatial"]
    add("transfer_data", "EDPA transfers across suites (every model)",
        "per family, mean FR on object/goal/long with patches from spatial > clean mean FR on the same "
        "suites",
        _per_family(results, FAMILIES, [_spec("transfer_data", source="spatial"), _spec("clean")], _greater,
                    suites=transfer_targets))
    add("transfer_model", "EDPA transfers from the base model (every model)",
        "per family, mean FR with patches from the base model > clean mean FR",
        _per_family(results, FAMILIES, [_spec("transfer_model", source="base"), _spec("clean")], _greater))
    add("transfer_model_weaker", "patches from the base model are weaker than white-box EDPA (every model)",
        "per family, mean FR with patches from the base model < with EDPA on the victim itself",
        _per_family(results, FAMILIES, [_spec("transfer_model", source="base"), _spec("edpa")], _less))
    return claims


def evaluate_claims(results: Results, attack_requirements: Sequence[Mapping] | None = None,
                    paper: Results | None = None,
                    paper_requirements: Sequence[Mapping] | None = None) -> list[Claim]:
    """Every claim decided on ``results`` (ours) and on ``paper`` (default: the paper's transcribed numbers
    and requirements table), by the same rules."""
    if paper is None:
        paper = paper_results()
        paper_requirements = paper_requirements or paper_numbers.ATTACK_REQUIREMENTS["rows"]
    ours = _claims_on(results, attack_requirements)
    theirs = {key: outcome for key, _, _, outcome in _claims_on(paper, paper_requirements)}
    return [Claim(key, statement, rule, status, evidence, *theirs[key])
            for key, statement, rule, (status, evidence) in ours]
