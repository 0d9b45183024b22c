"""Run an OWL 2 DL reasoner (HermiT, or Pellet on a new enough Java) over an N-Triples dump.

We drive the reasoners' command lines ourselves (with the jars owlready2 ships) rather than through
owlready2's `sync_reasoner_*`: that gives us a timeout, the raw output for diagnosis, and inferred
triples we can mark as inferred and cache, without going through owlready2's object layer.
"""

from __future__ import annotations

import re
import subprocess
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from soho.errors import ReasonerError
from soho.reasoning.java import JavaRuntime, pick_java

RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
RDFS_SUBCLASS_OF = "http://www.w3.org/2000/01/rdf-schema#subClassOf"
OWL_EQUIVALENT_CLASS = "http://www.w3.org/2002/07/owl#equivalentClass"
OWL_NOTHING = "http://www.w3.org/2002/07/owl#Nothing"
_OWL_PREFIX = "http://www.w3.org/2002/07/owl#"

#: Pellet as bundled with owlready2 needs a recent Java; below that we use HermiT.
PELLET_MINIMUM_JAVA = 25
HERMIT_MINIMUM_JAVA = 8
DEFAULT_TIMEOUT_S = 120.0
JAVA_HEAP_MB = 2000

_AXIOM = re.compile(r"^([A-Za-z]+)\( ((?:<[^>]+>\s*)+)\)$")
_PROPERTY_VALUES = re.compile(
    r"^<([^>]+)> \(known instances:\s*(.*?)(?:\s*\|\s*)possible instances:\s*(.*?)\s*\)$"
)


@dataclass(frozen=True, slots=True)
class DLResult:
    """What a DL reasoner run concluded: inferred triples (IRIs only) and unsatisfiable classes."""

    reasoner: str
    java: JavaRuntime
    triples: tuple[tuple[str, str, str], ...]
    unsatisfiable_classes: tuple[str, ...]
    seconds: float


class ReasonerInconsistencyError(Exception):
    """Raised inside this module when the reasoner reports an inconsistent ontology."""

    def __init__(self, output: str) -> None:
        super().__init__("inconsistent ontology")
        self.output = output


def choose_reasoner(preference: str = "hermit") -> tuple[str, JavaRuntime]:
    """Return (reasoner name, Java runtime) for "hermit" (the default) or "pellet".

    Pellet is only available where a Java ≥ 25 is found; asking for it elsewhere is an error that
    says so, rather than a silent switch to another reasoner.
    """
    if preference == "pellet":
        pellet_java = pick_java(PELLET_MINIMUM_JAVA)
        if pellet_java is None:
            raise ReasonerError(
                f"Pellet needs Java {PELLET_MINIMUM_JAVA} or newer and none was found",
                hint="use HermiT (the default), install a newer Java, or set SOHO_JAVA",
            )
        return "Pellet", pellet_java
    if preference != "hermit":
        raise ReasonerError(f"unknown reasoner {preference!r}", hint="use 'hermit' or 'pellet'")
    hermit_java = pick_java(HERMIT_MINIMUM_JAVA)
    if hermit_java is None:
        raise ReasonerError(
            "no Java runtime found: the OWL reasoner (HermiT) needs Java 8 or newer",
            hint="install Java 17 (apt-get install openjdk-17-jre-headless) or set SOHO_JAVA to a "
            "java executable; `soho doctor` shows what was found",
        )
    return "HermiT", hermit_java


def run_hermit(
    ntriples: bytes, java: JavaRuntime, *, timeout_s: float = DEFAULT_TIMEOUT_S
) -> DLResult:
    """Classify and realize with HermiT; raise ReasonerInconsistencyError if there is no model."""
    from owlready2 import reasoning  # heavy import kept off the cache-hit path

    start = time.perf_counter()
    output = _run_on_file(
        java,
        reasoning._HERMIT_CLASSPATH,
        ntriples,
        timeout_s,
        "HermiT",
        arguments=lambda source: [
            "org.semanticweb.HermiT.cli.CommandLine",
            "-c",
            "-O",
            "-D",
            "-I",
            source.as_uri(),
            "-Y",
            "--ignoreUnsupportedDatatypes",
        ],
    )
    triples, unsatisfiable = parse_hermit_output(output)
    return DLResult("HermiT", java, triples, unsatisfiable, time.perf_counter() - start)


def _run_on_file(
    java: JavaRuntime,
    classpath: str,
    ntriples: bytes,
    timeout_s: float,
    name: str,
    *,
    arguments: Callable[[Path], list[str]],
) -> str:
    """Write the N-Triples to a temporary file and run a reasoner's main class on it."""
    with tempfile.TemporaryDirectory(prefix=f"soho-{name.lower()}-") as folder:
        source = Path(folder) / "input.nt"
        source.write_bytes(ntriples)
        command = [java.executable, f"-Xmx{JAVA_HEAP_MB}M", "-cp", classpath, *arguments(source)]
        return _run(command, timeout_s, name)


def _run(command: list[str], timeout_s: float, name: str) -> str:
    try:
        result = subprocess.run(
            command, capture_output=True, text=True, timeout=timeout_s, check=False
        )
    except subprocess.TimeoutExpired as error:
        raise ReasonerError(
            f"{name} did not finish within {timeout_s:.0f} s",
            hint="the ontology may be very large or use expensive constructs (many cardinality "
            "restrictions, nominals); simplify it or raise the timeout",
        ) from error
    except OSError as error:
        raise ReasonerError(f"cannot start Java for {name}: {error.strerror}") from error
    combined = result.stdout + result.stderr
    if result.returncode != 0:
        if "Inconsistent ontology" in combined or "InconsistentOntologyException" in combined:
            raise ReasonerInconsistencyError(combined)
        tail = "\n".join(combined.strip().splitlines()[-5:])
        raise ReasonerError(f"{name} failed (exit code {result.returncode}):\n{tail}")
    return result.stdout


def parse_hermit_output(output: str) -> tuple[tuple[tuple[str, str, str], ...], tuple[str, ...]]:
    """Turn HermiT's command-line output into triples; also return unsatisfiable classes."""
    triples: list[tuple[str, str, str]] = []
    unsatisfiable: list[str] = []
    for raw_line in output.splitlines():
        line = raw_line.strip()
        axiom = _AXIOM.match(line)
        if axiom:
            kind, body = axiom.group(1), axiom.group(2)
            iris = re.findall(r"<([^>]+)>", body)
            if kind == "SubClassOf" and len(iris) == 2:
                sub, sup = iris
                if sup == OWL_NOTHING:
                    unsatisfiable.append(sub)
                elif not sub.startswith(_OWL_PREFIX) and not sup.startswith(_OWL_PREFIX):
                    triples.append((sub, RDFS_SUBCLASS_OF, sup))
            elif kind == "EquivalentClasses":
                if OWL_NOTHING in iris:
                    unsatisfiable.extend(i for i in iris if not i.startswith(_OWL_PREFIX))
                else:
                    named = [i for i in iris if not i.startswith(_OWL_PREFIX)]
                    triples.extend(
                        (a, OWL_EQUIVALENT_CLASS, b) for a in named for b in named if a != b
                    )
            elif kind == "Type" and len(iris) == 2:
                individual, cls = iris
                if not cls.startswith(_OWL_PREFIX):
                    triples.append((individual, RDF_TYPE, cls))
            continue
        values = _PROPERTY_VALUES.match(line)
        if values:
            prop, known = values.group(1), values.group(2)
            for a, b in re.findall(r"\(<([^>]+)>, <([^>]+)>\)", known):
                triples.append((a, prop, b))
    return tuple(dict.fromkeys(triples)), tuple(dict.fromkeys(unsatisfiable))


def run_pellet(world: Any, java: JavaRuntime) -> DLResult:
    """Realize the world with Pellet through owlready2 (only used where Java ≥ 25 is present).

    Pellet's text output is not a stable interface, so here we let owlready2 apply the results into
    a scratch ontology and read the triples back from it.
    """
    import owlready2

    start = time.perf_counter()
    scratch_iri = "urn:soho-cell:pellet-scratch"
    scratch = world.get_ontology(scratch_iri)
    previous = owlready2.JAVA_EXE
    owlready2.JAVA_EXE = java.executable  # owlready2 reads the executable from a module global
    try:
        with scratch:
            owlready2.sync_reasoner_pellet(world, infer_property_values=True, debug=0)
    except owlready2.OwlReadyInconsistentOntologyError as error:
        raise ReasonerInconsistencyError(str(error)) from error
    except owlready2.OwlReadyJavaError as error:
        raise ReasonerError(f"Pellet failed: {str(error)[-500:]}") from error
    finally:
        owlready2.JAVA_EXE = previous
    from soho.triples import iter_world_quads

    triples = tuple(
        (s, p, o)
        for graph, s, p, o in iter_world_quads(world)
        if graph.rstrip("/#") == scratch_iri and isinstance(o, str)
    )
    scratch.destroy()
    return DLResult("Pellet", java, triples, (), time.perf_counter() - start)


def pellet_explanation(ntriples: bytes, *, timeout_s: float = 60.0) -> tuple[str, ...]:
    """Return Pellet's justification of an inconsistency (axiom lines), or () without Java ≥ 25."""
    from owlready2 import reasoning

    java = pick_java(PELLET_MINIMUM_JAVA)
    if java is None:
        return ()
    try:
        output = _run_on_file(
            java,
            reasoning._PELLET_CLASSPATH,
            ntriples,
            timeout_s,
            "Pellet",
            arguments=lambda source: ["pellet.Pellet", "explain", "--ignore-imports", str(source)],
        )
    except (ReasonerError, ReasonerInconsistencyError):
        return ()
    lines = [re.sub(r"^\d+\)\s*", "", ln.strip()) for ln in output.splitlines()]
    skip = ("axiom", "explanation", "inconsisten")
    return tuple(ln for ln in lines if ln and not ln.lower().startswith(skip))[:40]
