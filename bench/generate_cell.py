"""Generate a synthetic cell as soho.CellKnowledge, of a given number of tasks, for benchmarks.

Shape (the case study's, scaled): every goal is a disjunctive task over two conjunctive variants
(work on position A or B of the goal), each a chain of `stages` precedence-ordered stages; each
stage is a disjunction of a worker and a robot simple task, each with one function that requires
the variant's position. Positions are laid out 0.8 m apart on a line; each goal has its own two.
Three workers (novice, intermediate, expert) have seeded performance statistics for most human
functions. The task count is |knowledge.tasks| (complex and simple tasks and functions):
3 + 10·stages per goal.
"""

from __future__ import annotations

import random

import soho

NS = "https://example.org/generated#"
_KIND = soho.AgentKind
_WORKERS = (
    ("novice", soho.Expertise.NOVICE, 1.5),
    ("intermediate", soho.Expertise.INTERMEDIATE, 1.05),
    ("expert", soho.Expertise.EXPERT, 0.8),
)


def generate(tasks: int, *, stages: int = 10, seed: int = 1) -> soho.CellKnowledge:
    """Return a cell with about `tasks` tasks (at least one goal)."""
    rng = random.Random(seed)
    per_goal = 3 + 10 * stages
    goals_n = max(1, round(tasks / per_goal))
    all_tasks: dict[str, soho.Task] = {}
    functions: dict[str, soho.Function] = {}
    norms: dict[str, soho.Norm] = {}
    goals, methods, locations = [], {}, []
    robot = NS + "robot"
    workers = [NS + name for name, _, _ in _WORKERS]
    for g in range(goals_n):
        process = f"{NS}process_{g}"
        variants = []
        for v, side in enumerate("ab"):
            place = f"{NS}pos_{g}{side}"
            x = 0.8 * (2 * g + v)
            locations.append(
                soho.Location(
                    place, place, f"p{g}{side}", 1, True, soho.Pose(soho.Vector3(x, 0, 0))
                )
            )
            variant = f"{NS}work_{g}{side}"
            chain = []
            for s in range(stages):
                stage = f"{NS}stage_{g}{side}_{s}"
                options = []
                for who, performer, kind in (
                    ("h", workers, _KIND.HUMAN),
                    ("r", [robot], _KIND.ROBOT),
                ):
                    function = f"{NS}f_{g}{side}_{s}_{who}"
                    nominal = round(rng.uniform(10, 40), 1)
                    functions[function] = soho.Function(
                        iri=function,
                        name=function,
                        procedure_name=f"f-{g}{side}-{s}-{who}",
                        description=None,
                        classes=(),
                        duration=nominal,
                        duration_uncertainty=round(nominal * 0.2, 1),
                        performers=tuple(
                            soho.Performer(a, kind, soho.Provenance.INFERRED) for a in performer
                        ),
                        location=place,
                    )
                    all_tasks[function] = soho.Task(function, function, soho.TaskKind.FUNCTION, ())
                    simple = f"{stage}_{who}"
                    all_tasks[simple] = soho.Task(
                        simple,
                        simple,
                        soho.TaskKind.SIMPLE,
                        (function,),
                        modality=soho.InteractionModality.INDEPENDENT,
                    )
                    options.append(simple)
                all_tasks[stage] = soho.Task(
                    stage, stage, soho.TaskKind.DISJUNCTIVE, tuple(options)
                )
                chain.append(stage)
            names = []
            for s in range(stages - 1):
                norm = f"{NS}prec_{g}{side}_{s}"
                norms[norm] = soho.Norm(
                    norm, soho.NormKind.PRECEDENCE, variant, (chain[s], chain[s + 1])
                )
                names.append(norm)
            all_tasks[variant] = soho.Task(
                variant,
                variant,
                soho.TaskKind.CONJUNCTIVE,
                tuple(sorted(chain)),
                norms=tuple(names),
            )
            variants.append(variant)
        all_tasks[process] = soho.Task(process, process, soho.TaskKind.DISJUNCTIVE, tuple(variants))
        method = f"{NS}method_{g}"
        methods[method] = soho.Method(method, method, f"{NS}goal_{g}", (process,))
        goals.append(soho.Goal(f"{NS}goal_{g}", f"goal {g}", f"G{g}", (method,)))
    profiles = []
    human = sorted(f for f, info in functions.items() if info.performers[0].kind is _KIND.HUMAN)
    for (name, level, factor), worker in zip(_WORKERS, workers, strict=True):
        stats = tuple(
            soho.FunctionStatistics(
                f,
                rng.randint(3, 6),
                functions[f].duration * factor * rng.uniform(0.9, 1.1),
                1.0,
                1.0,  # type: ignore[operator]
            )
            for f in human
            if rng.random() < 0.9
        )
        profiles.append(soho.WorkerProfile(worker, name, level, soho.Preferences(), (), stats))
    agents = (
        soho.Agent(robot, "robot", _KIND.ROBOT, (), ()),
        *(
            soho.Agent(w, n, _KIND.HUMAN, (), ())
            for (n, _, _), w in zip(_WORKERS, workers, strict=True)
        ),
    )
    return soho.CellKnowledge(
        goals=tuple(goals),
        methods=methods,
        tasks=all_tasks,
        functions=functions,
        norms=norms,
        agents=agents,
        workers=tuple(profiles),
        locations=tuple(locations),
        objects=(),
        instructions=(),
        reasoner=soho.ReasonerInfo("none", None, False, 0.0),
    )
