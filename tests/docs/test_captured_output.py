"""The command output the integrator guide shows is what the commands print today.

The guide's broken cells (§5) and its worked example (§6) are rebuilt here from the case study
and from the guide's own XML, the commands are run in-process, and their output is compared,
line by line, with the guide's console blocks. Machine-dependent text is normalised: the
checkout's path, the reasoner's timing line, and whether the reasoning came from the cache.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kbservice.cli.main import main
from tests.conftest import ONTOLOGIES, REPO
from tests.docs.broken_cells import L, write_broken_cells

GUIDE = REPO / "docs" / "integrator-guide.md"
CHECKOUT = "/path/to/soho-cell"

pytestmark = pytest.mark.needs_java


def _blocks(text: str) -> list[list[str]]:
    blocks: list[list[str]] = []
    current: list[str] | None = None
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            if current is None:
                current = []
            else:
                blocks.append(current)
                current = None
        elif current is not None:
            current.append(line)
    return blocks


def _normalise(line: str) -> str:
    return line.replace(str(REPO), CHECKOUT).replace(" (cached)", "").rstrip()


def guide_output(command: str, *, occurrence: int = 0) -> list[str]:
    """Return the output lines the guide shows after `$ command` (its n-th occurrence)."""
    found = []
    for block in _blocks(GUIDE.read_text(encoding="utf-8")):
        for index, line in enumerate(block):
            if line.strip() == f"$ {command}":
                output = []
                for after in block[index + 1 :]:
                    if after.startswith("$ "):
                        break
                    output.append(_normalise(after))
                found.append(output)
    assert len(found) > occurrence, f"the guide shows no `$ {command}` (#{occurrence})"
    return found[occurrence]


def run(command: str, capsys: pytest.CaptureFixture[str]) -> tuple[int, list[str]]:
    """Run a `soho …` command line in-process; return its exit code and output lines."""
    code = main(command.split()[1:])
    captured = capsys.readouterr()
    lines = captured.err.splitlines() + captured.out.splitlines()
    return code, [_normalise(line) for line in lines]


def test_inspect_of_the_case_study_is_as_shown(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(REPO)
    for command in (
        "soho validate ontologies/lus_cell.owl",
        "soho inspect ontologies/lus_cell.owl",
    ):
        code, lines = run(command, capsys)
        assert code == 0
        shown = guide_output(command)
        # The first line of inspect says which Java ran and how long it took: machine-dependent.
        keep = [line for line in lines if not line.startswith("reasoner:")]
        assert keep == [line for line in shown if not line.startswith("reasoner:")]


@pytest.mark.slow
@pytest.mark.parametrize(
    ("command", "exit_code"),
    [
        ("soho validate malformed.owl", 2),
        ("soho validate typo_term.owl", 1),
        ("soho validate missing_capability.owl", 1),
        ("soho validate precedence_cycle.owl", 1),
        ("soho compile precedence_cycle.owl --goal 0218 --worker Anna -o cyc.json", 2),
        ("soho validate two_levels.owl", 2),
        ("soho validate missing_import.owl", 0),
    ],
)
def test_broken_cells_give_the_messages_shown(
    command: str,
    exit_code: int,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    write_broken_cells(tmp_path)
    monkeypatch.chdir(tmp_path)
    code, lines = run(command, capsys)
    assert code == exit_code, lines
    assert lines == guide_output(command)


def _worked_example(tmp_path: Path, *, fixed: bool) -> Path:
    """Build §6's my_cell.owl from the case study and the guide's own XML blocks."""
    blocks = _blocks(GUIDE.read_text(encoding="utf-8"))
    individuals = next(
        "\n".join(b)
        for b in blocks
        if any(f'rdf:about="{L}prec_0218_p1_screw_retighten"' in x for x in b)
    )
    instructions = next(
        "\n".join(b)
        for b in blocks
        if b and b[0].startswith("<soho:hasPlainInstruction") and "Re-tighten" in b[0]
    )
    source = (ONTOLOGIES / "lus_cell.owl").read_text(encoding="utf-8")
    start = source.index(f'<owl:NamedIndividual rdf:about="{L}process_0218_p1">')
    end = source.index("</owl:NamedIndividual>", start)
    task = source[start:end]
    task = task.replace(
        f'<DUL:hasConstituent rdf:resource="{L}finish_0218_p1"/>',
        f'<DUL:hasConstituent rdf:resource="{L}retighten_0218_p1"/>\n'
        f'<DUL:hasConstituent rdf:resource="{L}finish_0218_p1"/>',
    ).replace(
        f'<DUL:isDescribedBy rdf:resource="{L}prec_0218_p1_screw_finish"/>',
        f'<DUL:isDescribedBy rdf:resource="{L}prec_0218_p1_screw_retighten"/>\n'
        f'<DUL:isDescribedBy rdf:resource="{L}prec_0218_p1_retighten_finish"/>',
    )
    source = source[:start] + task + source[end:]
    if fixed:
        individuals = individuals.replace(
            '<soho:hasProcedureId rdf:datatype="http://www.w3.org/2001/XMLSchema#long">92'
            "</soho:hasProcedureId>",
            '<soho:hasProcedureId rdf:datatype="http://www.w3.org/2001/XMLSchema#long">92'
            "</soho:hasProcedureId>\n" + instructions,
        )
        norm = re.compile(
            rf'<owl:NamedIndividual rdf:about="{re.escape(L)}prec_0218_p1_screw_finish">.*?'
            r"</owl:NamedIndividual>",
            re.S,
        )
        source, count = norm.subn("", source)
        assert count == 1
    path = tmp_path / "my_cell.owl"
    path.write_text(source.replace("</rdf:RDF>", individuals + "\n</rdf:RDF>"), encoding="utf-8")
    return path


@pytest.mark.slow
def test_the_worked_example_validates_and_compiles_as_shown(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    validate = "soho validate my_cell.owl"
    _worked_example(tmp_path, fixed=False)
    code, lines = run(validate, capsys)
    assert code == 1
    assert lines == guide_output(validate, occurrence=0)

    _worked_example(tmp_path, fixed=True)
    code, lines = run(validate, capsys)
    assert code == 0
    assert lines == guide_output(validate, occurrence=1)

    compile_command = (
        "soho compile my_cell.owl --goal 0218 --worker Bruno -o bruno.json "
        "--problem bruno.problem.json --trace bruno.trace.json --verbose"
    )
    code, lines = run(compile_command, capsys)
    assert code == 0
    assert lines == guide_output(compile_command)
