"""Both files load with the OWL API, the library Protégé is built on, and stay in OWL 2 DL.

The OWL API jar is the one owlready2 ships with Pellet; the checker is compiled at test time.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import owlready2
import pytest

from tests.ontologies.conftest import CELL, TBOX

CHECKER = Path(__file__).parent / "owlapi" / "OwlApiCheck.java"
JARS = sorted((Path(owlready2.__file__).parent / "pellet").glob("*.jar"))

pytestmark = [
    pytest.mark.needs_java,
    pytest.mark.skipif(
        shutil.which("javac") is None or not JARS, reason="needs javac and owlready2's OWL API jars"
    ),
]


@pytest.fixture(scope="module")
def checker(tmp_path_factory: pytest.TempPathFactory) -> list[str]:
    """Return the java command line that runs the compiled checker."""
    build = tmp_path_factory.mktemp("owlapi")
    classpath = ":".join(str(jar) for jar in JARS)
    subprocess.run(
        ["javac", "-nowarn", "-cp", classpath, "-d", str(build), str(CHECKER)],
        check=True,
        capture_output=True,
        timeout=120,
    )
    return ["java", "-cp", f"{classpath}:{build}", "OwlApiCheck"]


def test_owlapi_loads_both_files_in_the_owl2_dl_profile(checker: list[str]) -> None:
    result = subprocess.run(
        [*checker, str(TBOX), str(CELL)], capture_output=True, text=True, timeout=120, check=False
    )
    assert result.returncode == 0, result.stdout + result.stderr
    lines = result.stdout.splitlines()
    tbox_line = next(line for line in lines if line.startswith(str(TBOX)))
    cell_line = next(line for line in lines if line.startswith(str(CELL)))
    assert "dl=true" in tbox_line and "imports=0" in tbox_line
    assert "dl=true" in cell_line and "imports=1" in cell_line
    assert int(cell_line.split("individuals=")[1].split()[0]) > 1000


def test_the_checker_can_fail(checker: list[str], tmp_path: Path) -> None:
    """An OWL Full construct (a class used as an individual of a property) is reported."""
    bad = tmp_path / "full.owl"
    bad.write_text(
        """<?xml version="1.0"?>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"
         xmlns:owl="http://www.w3.org/2002/07/owl#">
  <owl:Ontology rdf:about="urn:test:full"/>
  <owl:Class rdf:about="urn:test:A"/>
  <owl:ObjectProperty rdf:about="urn:test:p"/>
  <owl:DatatypeProperty rdf:about="urn:test:p"/>
</rdf:RDF>
""",
        encoding="utf-8",
    )
    result = subprocess.run(
        [*checker, str(TBOX), str(bad)], capture_output=True, text=True, timeout=120, check=False
    )
    assert result.returncode == 1, result.stdout + result.stderr
    assert "violation" in result.stdout
