"""Every erratum's computation supports its correction."""

import re
from pathlib import Path

import pytest

from derivation.arbiter.errata import EQUATION_NUMBERS, ERRATA, check


@pytest.mark.parametrize("entry", ERRATA, ids=[e["id"] for e in ERRATA])
def test_erratum_is_confirmed(entry):
    assert {"id", "where", "paper", "corrected", "check"} <= set(entry)
    evidence = check(entry)
    if entry["check"] is None:  # textual errata are reported as such, never as confirmed by a computation
        assert evidence["confirmed"] is None and evidence["kind"] == "textual"
    else:
        assert evidence["confirmed"] is True


# ------------------------------------------------------------------ the article's equation numbers, from the source

_TOKEN = re.compile(r"\\begin\{(mathletters|equation\*?|eqnarray\*?)\}|\\end\{(mathletters|equation\*?|eqnarray\*?)\}"
                    r"|(\\\\)|\\label\{([^}]*)\}|(\\nonumber)")


def equation_numbers(tex):
    """label -> number as LaTeX numbers a REVTeX source: one per equation and per eqnarray row without
    \\nonumber, a mathletters block one number with letters; a label in an unnumbered row gets the next numbered
    row's (LaTeX steps the counter before the row), a label of a mathletters block the block's number."""
    tex = re.sub(r"(?<!\\)%.*", "", tex)
    out, n, letter = {}, 0, None
    env, labels, numbered, block = None, [], True, []

    def end_row():
        nonlocal n, letter, labels, numbered
        if env is not None and not env.endswith("*") and numbered:
            if letter is None:
                n += 1
                num = str(n)
            else:
                letter += 1
                num = f"{n}{chr(ord('a') + letter - 1)}"
            for label in labels:
                out[label] = num
            labels = []
        numbered = True

    for m in _TOKEN.finditer(tex):
        begin, end, row_break, label, nonumber = m.groups()
        if begin == "mathletters":
            n, letter, block = n + 1, 0, []
        elif end == "mathletters":
            out.update(dict.fromkeys(block, str(n)))
            letter = None
        elif begin:
            env, labels, numbered = begin, [], True
        elif end:
            end_row()
            if not env.endswith("*"):  # labels of unnumbered last rows: the number LaTeX had stepped to
                out.update(dict.fromkeys(labels, str(n + 1)))
            env, labels = None, []
        elif row_break and env is not None and env.startswith("eqnarray"):
            end_row()
        elif label is not None:
            (labels if env is not None else block if letter is not None else []).append(label)
        elif nonumber:
            numbered = False
    return out


def test_the_numbering_follows_latex():
    tex = r"""
\begin{equation} a \label{one} \end{equation}
\begin{mathletters}\begin{eqnarray} b\\ c \label{twob} \end{eqnarray}\label{two}\end{mathletters}
\begin{eqnarray} \label{carried} d \nonumber\\ e \\ \label{after} f \end{eqnarray}
\begin{equation*} g \label{none} \end{equation*}
\begin{equation} h \label{five} \end{equation}  % \begin{equation} \label{comment} \end{equation}
"""
    assert equation_numbers(tex) == {"one": "1", "twob": "2b", "two": "2", "carried": "3", "after": "4", "five": "5"}


def test_the_article_numbers_are_the_sources():
    paper = Path(__file__).resolve().parents[3] / "shared" / "paper" / "000_e3fa44a0160dd279.txt"
    if not paper.exists():
        pytest.skip("the paper's LaTeX source is not beside the repository")
    assert equation_numbers(paper.read_text(encoding="utf-8")) == EQUATION_NUMBERS
    # every label an erratum names has its number
    for entry in ERRATA:
        for label in re.findall(r"\(([A-Za-z]\w*)\)", entry["where"]):
            assert label in EQUATION_NUMBERS, (entry["id"], label)
