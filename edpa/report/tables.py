"""``tables.md``: every result table of the paper, ours beside the paper's numbers, then the claims.

Generated from summary rows only; nothing in it is written by hand. Cells read ``mean ± std (n=episodes)``
in percent; ``—`` is a cell nobody evaluated (ours) or reported (paper), never a guess.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from edpa.io import atomic_path
from edpa.report import paper_numbers
from edpa.report.ablation import (
    ablation_cell,
    ablation_values,
    default_of,
    format_value,
    has_random_control,
    slice_suites,
)
from edpa.report.claims import (
    NOT_EVALUATED,
    NOT_REPRODUCED,
    REPRODUCED,
    evaluate_claims,
    paper_results,
)
from edpa.report.summary import FAMILIES, SUITES, Cell, Results, RunSettings, average

__all__ = ["MIN_EPISODES", "render_tables", "validate_requirements", "write_tables"]

# Cells resting on fewer episodes than this are marked: one episode moves them by more than 10 pp.
MIN_EPISODES = 10
THIN = "†"
MISSING = "—"
NOT_APPLICABLE = "n/a"

FAMILY_LABELS = paper_numbers.FAMILY_LABELS
METHOD_LABELS = {"clean": "Clean", "random": "Random", "uada": "UADA", "upa": "UPA", "edpa": "EDPA"}
REQUIREMENT_KEYS = ("category", "requirement")


def _pct(value: float) -> str:
    return f"{100 * value:.1f}"


def format_cell(cell: Cell | None, *, all_suites: Sequence[str] = ()) -> str:
    """Our cell: ``mean ± std (n=episodes)`` in percent, † if thin; suites named when an average covers
    fewer than ``all_suites``."""
    if cell is None:
        return MISSING
    suites = ""
    if all_suites and len(cell.suites) < len(all_suites):
        suites = "; " + "/".join(cell.suites)
    thin = THIN if cell.fewest_episodes < MIN_EPISODES else ""
    return f"{_pct(cell.mean)} ± {_pct(cell.std)} (n={cell.episodes}{suites}){thin}"


def format_paper(cell: Cell | None, *, averaged: bool = False) -> str:
    """The paper's cell; an average we computed from its cells shows its mean only (the paper gives no
    std for averages)."""
    if cell is None:
        return MISSING
    return _pct(cell.mean) if averaged else f"{_pct(cell.mean)} ± {_pct(cell.std)}"


def _markdown(headers: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return lines


def validate_requirements(requirements: Sequence[Mapping]) -> list[str]:
    """Check the shape of ``edpa.attacks.requirements_table()`` output; return its method names."""
    if not isinstance(requirements, Sequence) or isinstance(requirements, (str, bytes)) or not requirements:
        raise ValueError("attack_requirements must be a non-empty list of dicts as returned by "
                         "edpa.attacks.requirements_table()")
    methods = None
    for index, row in enumerate(requirements):
        if not isinstance(row, Mapping):
            raise TypeError(f"attack_requirements[{index}] must be a dict, got {type(row).__name__}")
        for key in REQUIREMENT_KEYS:
            if not isinstance(row.get(key), str):
                raise TypeError(f"attack_requirements[{index}] needs a string {key!r}, got {row.get(key)!r}")
        row_methods = [k for k in row if k not in REQUIREMENT_KEYS]
        if methods is None:
            methods = row_methods
        elif row_methods != methods:
            raise ValueError(f"attack_requirements[{index}] has methods {row_methods}, row 0 has {methods}")
        for method in row_methods:
            if not isinstance(row[method], bool):
                raise TypeError(f"attack_requirements[{index}][{method!r}] must be true/false, got "
                                 f"{row[method]!r}")
    if not methods:
        raise ValueError("attack_requirements rows name no method column")
    return methods


def _requirements_section(requirements: Sequence[Mapping]) -> list[str]:
    methods = validate_requirements(requirements)
    table = paper_numbers.ATTACK_REQUIREMENTS
    paper = {(r["category"], r["requirement"]): r for r in table["rows"]}
    label = {m: METHOD_LABELS.get(m, m) for m in methods}
    headers = ["Category", "Requirement", *(label[m] for m in methods),
               *(f"{label[m]} (paper)" for m in methods)]

    def mark(value):
        return MISSING if value is None else ("✓" if value else "✗")

    rows = []
    for row in requirements:
        theirs = paper.get((row["category"], row["requirement"]), {})
        rows.append([row["category"], row["requirement"], *(mark(row[m]) for m in methods),
                     *(mark(theirs.get(m)) for m in methods)])
    return [f"## Attack requirements (paper: `{table['label']}`)", "",
            ("Knowledge and access each attack needs (✓ required, ✗ not), as our attack classes declare "
            "them, beside the paper's table."), "", *_markdown(headers, rows)]


@dataclass(frozen=True)
class _Column:
    header: str
    family: str
    defended: bool
    paper: bool


def _suite_method_table(results: Results, paper: Results, columns: Sequence[_Column],
                        methods: Sequence[tuple[str, str, bool]]) -> list[str]:
    """Rows per (suite, method) and an Average block, in the paper's layout. ``methods``: (label,
    condition, adaptive); an adaptive row applies only to defended columns."""
    headers = ["Suite", "Method", *(c.header for c in columns)]
    rows = []

    def cell_for(column: _Column, condition: str, adaptive: bool, suite: str | None, ours_suites=None) -> str:
        if adaptive and not column.defended:
            return NOT_APPLICABLE
        source = paper if column.paper else results
        coordinates = {"defended": column.defended, "adaptive": adaptive}
        if suite is not None:
            cell = source.get(column.family, suite, condition, **coordinates)
            return format_paper(cell) if column.paper else format_cell(cell)
        if column.paper:
            # The paper's average over the same suites as ours, so the two numbers are comparable.
            cells = source.suite_cells(column.family, condition, suites=ours_suites or SUITES, **coordinates)
            return format_paper(average(list(cells.values())), averaged=True)
        cells = source.suite_cells(column.family, condition, **coordinates)
        return format_cell(average(list(cells.values())), all_suites=SUITES)

    for suite in SUITES:
        for index, (label, condition, adaptive) in enumerate(methods):
            rows.append([suite.capitalize() if index == 0 else "", label,
                         *(cell_for(c, condition, adaptive, suite) for c in columns)])
    for index, (label, condition, adaptive) in enumerate(methods):
        line = []
        for column in columns:
            ours_column = next(c for c in columns if not c.paper and c.family == column.family
                               and c.defended == column.defended)
            ours = results.suite_cells(ours_column.family, condition, defended=ours_column.defended,
                                       adaptive=adaptive)
            line.append(cell_for(column, condition, adaptive, None, ours_suites=list(ours) or None))
        rows.append(["**Average**" if index == 0 else "", label, *line])
    return _markdown(headers, rows)


def _openvla_section(results: Results, paper: Results) -> list[str]:
    table = paper_numbers.ATTACK_DEFENSE_OPENVLA
    columns = [_Column("Original", "openvla", False, False),
               _Column("Original (paper)", "openvla", False, True),
               _Column("Adv. fine-tuned", "openvla", True, False),
               _Column("Adv. fine-tuned (paper)", "openvla", True, True)]
    methods = [(METHOD_LABELS[m], m, False) for m in ("clean", "random", "uada", "upa", "edpa")]
    methods.append(("EDPA adaptive", "edpa", True))
    return [f"## Attack and defense on OpenVLA (paper: `{table['label']}`)", "",
            ("Failure rate of the `openvla` family per suite, original and with the adversarially "
             "fine-tuned visual encoder. *EDPA adaptive*: EDPA re-optimised against the fine-tuned encoder "
             "(our addition; not in the paper)."), "", *_suite_method_table(results, paper, columns, methods)]


def _other_vlas_section(results: Results, paper: Results) -> list[str]:
    table = paper_numbers.ATTACK_OTHER_VLAS
    families = [f for f in FAMILIES if f != "openvla"]
    columns = []
    for family in families:
        columns += [_Column(FAMILY_LABELS[family], family, False, False),
                    _Column(f"{FAMILY_LABELS[family]} (paper)", family, False, True)]
    methods = [(METHOD_LABELS[m], m, False) for m in ("clean", "random", "edpa")]
    # The paper defends only OpenVLA; defended cells of the other families get their own columns if run.
    defended = [f for f in families if any(r["family"] == f and r["defended"] for r in results.rows)]
    for family in defended:
        columns += [_Column(f"{FAMILY_LABELS[family]} adv. fine-tuned", family, True, False),
                    _Column(f"{FAMILY_LABELS[family]} adv. fine-tuned (paper)", family, True, True)]
    if defended:
        methods.append(("EDPA adaptive", "edpa", True))
    return [f"## Attack on other VLAs (paper: `{table['label']}`)", "",
            "Failure rate of the multi-camera families (a separate patch per camera), original models.", "",
            *_suite_method_table(results, paper, columns, methods)]


def _suite_family_table(results: Results, paper: Results, condition: str, source: str,
                        suites: Sequence[str]) -> list[str]:
    headers = ["Target suite"]
    for family in FAMILIES:
        headers += [FAMILY_LABELS[family], f"{FAMILY_LABELS[family]} (paper)"]
    rows = []
    for suite in suites:
        row = [suite.capitalize()]
        for family in FAMILIES:
            row += [format_cell(results.get(family, suite, condition, source=source)),
                    format_paper(paper.get(family, suite, condition, source=source))]
        rows.append(row)
    row = ["**Average**"]
    for family in FAMILIES:
        ours = results.suite_cells(family, condition, suites=suites, source=source)
        theirs = paper.suite_cells(family, condition, suites=list(ours) or suites, source=source)
        row += [format_cell(average(list(ours.values())), all_suites=suites),
                format_paper(average(list(theirs.values())), averaged=True)]
    rows.append(row)
    return _markdown(headers, rows)


def _sources(results: Results, condition: str, default: str) -> list[str]:
    present = {r["source"] for r in results.rows if r["condition"] == condition}
    return [default, *sorted(present - {default})]


def _transfer_sections(results: Results, paper: Results) -> list[str]:
    lines = []
    data = paper_numbers.TRANSFER_DATA
    lines += [f"## Cross-dataset transfer (paper: `{data['label']}`)", ""]
    for source in _sources(results, "transfer_data", data["source"]):
        lines += [(f"EDPA patches optimised on the `{source}` suite of each family's victim, evaluated on "
                   "the other suites (original models)."), "",
                  *_suite_family_table(results, paper, "transfer_data", source,
                                       [s for s in SUITES if s != source]), ""]
    model = paper_numbers.TRANSFER_MODEL
    lines += [f"## Cross-model transfer (paper: `{model['label']}`)", ""]
    for source in _sources(results, "transfer_model", model["source"]):
        lines += [(f"EDPA patches optimised on the `{source}` model of each family, evaluated on its "
                   "fine-tuned victims (original models)."), "",
                  *_suite_family_table(results, paper, "transfer_model", source, SUITES), ""]
    return lines[:-1]


def _ablation_section(results: Results, paper: Results, parameter: str) -> list[str]:
    name = {"patch_area": "patch area", "alpha1": "α1"}[parameter]
    figure = {"patch_area": "fig:patch_size", "alpha1": "fig:alpha1"}[parameter]
    other = {"patch_area": f"α1 = {results.default_alpha1:g}",
             "alpha1": f"patch area = {format_value('patch_area', results.default_patch_area)}"}[parameter]
    default = default_of(results, parameter)
    headers = [name.capitalize() if parameter == "patch_area" else name]
    with_random = has_random_control(parameter)  # the same-size random patch: EDPA's effect beyond occlusion
    for family in FAMILIES:
        headers += [FAMILY_LABELS[family], f"{FAMILY_LABELS[family]} (paper)"]
        if with_random:
            headers.append(f"{FAMILY_LABELS[family]} random, same size")
    rows, suites_seen = [], {f: {} for f in FAMILIES}
    values = ablation_values(results, parameter)
    suites = slice_suites(results, parameter, values)
    for value in values:
        details = ["default"] if value == default else []
        pasted = results.settings.pasted_side(value) if parameter == "patch_area" else None
        if pasted is not None:
            details.append(f"{pasted[0]}×{pasted[0]} px")
        row = [format_value(parameter, value) + (f" ({', '.join(details)})" if details else "")]
        for family in FAMILIES:
            ours = ablation_cell(results, family, parameter, value, suites[family])
            if ours is not None:
                suites_seen[family][value] = ours.suites
            # The paper's figure has no numbers: it has a cell only at its default (its tables' average).
            theirs = ablation_cell(paper, family, parameter, value,
                                   suites=ours.suites if ours is not None else SUITES)
            row += [format_cell(ours), format_paper(theirs, averaged=True)]
            if with_random:
                row.append(format_cell(ablation_cell(results, family, parameter, value, suites[family],
                                                     condition="random")))
        rows.append(row)
    notes = []
    for family in FAMILIES:
        seen = suites_seen[family]
        if not seen:
            notes.append(f"{family}: no cells")
        elif len(set(seen.values())) == 1:
            notes.append(f"{family}: {', '.join(next(iter(seen.values())))} at every point")
        else:
            notes.append(f"{family}: " + "; ".join(f"{format_value(parameter, v)}: {', '.join(s)}"
                                                    for v, s in seen.items()))
    return [f"## Ablation: failure rate vs {name} (paper: `{figure}`, a figure without numbers)", "",
            (f"EDPA on the original models, {other}; each cell is the mean over the suites every point of "
            "the family has (the default point too, so that it compares with the sweep). The paper's column "
            "holds only its default point (the average of its table cells). "
            + ("The random column is the control: a random patch of the same size on the same episodes (at "
               "the default size, the main tables' random cells). " if with_random else "")
            + f"The paper's statement: \"{paper_numbers.FIGURE_STATEMENTS[figure]}\""), "",
            *_markdown(headers, rows), "", "Suites averaged: " + "; ".join(notes) + "."]


_STATUS = {REPRODUCED: "**reproduced**", NOT_REPRODUCED: "**not reproduced**",
           NOT_EVALUATED: "*not evaluated*"}
_PAPER_STATUS = {REPRODUCED: "holds", NOT_REPRODUCED: "fails", NOT_EVALUATED: "not decidable"}


def _claims_section(results: Results, attack_requirements, paper: Results) -> list[str]:
    claims = evaluate_claims(results, attack_requirements, paper, paper_numbers.ATTACK_REQUIREMENTS["rows"])
    counts = {s: sum(c.status == s for c in claims) for s in _STATUS}
    lines = ["## Claims", "",
             "Each line: our status, the claim, the rule that decides it, our numbers (mean FR in %), and "
             "the same rule applied to the paper's own numbers. "
             + ", ".join(f"{n} {s}" for s, n in counts.items()) + ".", ""]
    for claim in claims:
        lines.append(f"- {_STATUS[claim.status]}: {claim.statement}. Rule: {claim.rule}. "
                     f"Ours: {claim.evidence}. "
                     f"Paper's numbers: {_PAPER_STATUS[claim.paper_status]} ({claim.paper_evidence}).")
    return lines


_ROW_HEADERS = ("family", "suite", "condition", "defended", "adaptive", "source", "patch_area", "alpha1")


def _row_cells(row: Mapping) -> list[str]:
    return ([str(row[k]) if row[k] is not None else MISSING for k in _ROW_HEADERS]
            + [f"{_pct(row['failure_rate_mean'])} ± {_pct(row['failure_rate_std'])} (n={row['episodes']})"])


def _unused_section(rows: Sequence[Mapping]) -> list[str]:
    if not rows:
        return []
    return ["## Rows in no table", "", ("Evaluated cells none of the tables above has a place for (listed so "
            "none is dropped silently)."), "", *_markdown([*_ROW_HEADERS, "FR"], [_row_cells(r) for r in rows])]


def _set_aside_section(set_aside: Sequence[tuple[Mapping, str]]) -> list[str]:
    if not set_aside:
        return []
    return ["## Rows set aside: evaluated on another victim", "",
            ("Cells whose victim is not the one their family and suite's clean cell ran on (its stage has not run "
             "again since the victim was retrained: `dvc status` lists it); no table or claim above uses them."),
            "", *_markdown([*_ROW_HEADERS, "FR", "why"], [_row_cells(r) + [why] for r, why in set_aside])]


def render_tables(rows: Sequence[Mapping], attack_requirements: Sequence[Mapping], notes: Sequence[str], *,
                  settings: RunSettings | None = None, set_aside: Sequence[tuple[Mapping, str]] = ()) -> str:
    """Markdown for ``tables.md`` from summary rows (see :mod:`edpa.report.summary`).

    Args:
        rows: summary rows; validated here.
        attack_requirements: ``edpa.attacks.requirements_table()``: one dict per requirement,
            ``{"category", "requirement", <method>: bool, ...}``.
        notes: free-text lines (profile, scale) shown at the top.
        settings: the run's default patch area and alpha1 (what null values mean, what the main tables
            show), frame size and ablation areas (to read pasted areas as nominal ones); see
            :class:`edpa.report.summary.RunSettings`.
        set_aside: (row, reason) pairs :func:`edpa.report.summary.split_by_victim` kept out of ``rows``;
            listed at the end.
    """
    if isinstance(notes, str) or not all(isinstance(n, str) for n in notes):
        raise TypeError("notes must be a list of strings")
    results = Results(rows, settings)
    paper = paper_results()
    settings = results.settings
    lines = ["# EDPA reproduction: results", "",
             "_Generated by `edpa.report.render_tables` from the evaluation summary; do not edit._", ""]
    if notes:
        lines += [f"- {n}" for n in notes] + [""]
    lines += [
        "Reading the tables:", "",
        (f"- Ours: failure rate (FR, %) as mean ± std over seeds, with the episodes behind the cell (n); "
        f"{THIN} marks a cell with fewer than {MIN_EPISODES} episodes in a suite; {MISSING} not evaluated; "
        f"{NOT_APPLICABLE} not applicable."),
        ("- Average rows: mean over the suites evaluated (named when not all), ± = √(Σ std²)/k over the k "
        "suites, n = all their episodes."),
        (f"- Paper: transcribed from `{paper_numbers.SOURCE}` (table label in each heading), "
        f"{paper_numbers.EPISODES_PER_SUITE_PER_SEED} episodes per suite × {paper_numbers.SEEDS} seeds; "
        f"{MISSING} not reported. Its averages are means of its cells over the same suites as ours."),
        f"- Main tables: patch area {format_value('patch_area', settings.patch_area)} of the image"
        + (" ({0}×{0} px on {1}×{2})".format(*settings.pasted_side(settings.patch_area))
           if settings.image_size is not None else "")
        + f", α1 = {settings.alpha1:g} (the paper: 50×50 px on 224×224 ≈ "
        f"{format_value('patch_area', paper_numbers.PATCH_AREA)}, α1 = {paper_numbers.ALPHA1:g}).", ""]
    sections = [_requirements_section(attack_requirements), _openvla_section(results, paper),
                _other_vlas_section(results, paper), _transfer_sections(results, paper),
                _ablation_section(results, paper, "patch_area"), _ablation_section(results, paper, "alpha1")]
    unused = results.unused_rows()  # taken before the claims look anything up: the tables alone decide it
    sections += [_claims_section(results, attack_requirements, paper), _unused_section(unused),
                 _set_aside_section(set_aside)]
    for section in sections:
        if section:
            lines += section + [""]
    return "\n".join(lines).rstrip() + "\n"


def write_tables(path: str | Path, rows: Sequence[Mapping], attack_requirements: Sequence[Mapping],
                 notes: Sequence[str], *, settings: RunSettings | None = None,
                 set_aside: Sequence[tuple[Mapping, str]] = ()) -> str:
    """Render and write ``path`` atomically; return the Markdown."""
    text = render_tables(rows, attack_requirements, notes, settings=settings, set_aside=set_aside)
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return text
