# SPDX-License-Identifier: GPL-3.0-or-later
"""Feeds every case of the bad-input corpus (corpus.py) to each of the four stages directly,
to the chain of all four and to the one-step Submap Mesh (a case made from a face: the
chain and Submap Mesh from that face), each case in a forked child process so that a crash
or a hang fails it without stopping the others. Checks, for every run: no crash, no hang,
at most one error per stage and an empty output with it (no points, cells or arrays); the
stage a case is meant for says the case's words (in the chain from its face too); in the
chain, the stages after the one that fails say only that their input is empty. Then compares docs/BAD_INPUT.md, the table of what each run
says, with what the runs said.

Run with pvpython, the build's python folder on PYTHONPATH:
    pvpython Testing/BadInput/test_bad_input.py [--write-doc]
--write-doc rewrites docs/BAD_INPUT.md from the runs instead of comparing."""
import argparse
import collections
import difflib
import multiprocessing
import os
import sys

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand

import corpus
from artgallerysubmap import vtkSubmapMesh

# A case still running after this long counts as hung (the slowest takes a few seconds): a
# watchdog against hangs, not a measure of speed.
HANG_LIMIT_SECONDS = 300
DOC = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir, "docs", "BAD_INPUT.md")
CHAIN = "chain"
ONE_STEP = "one step"
STAGE_LABELS = ("Concavity Marker", "Notch Diagram Builder", "Virtual Face Partitioner", "Submap TFI Mesher")


class Messages:
    """The errors and warnings an algorithm and its executive emit, without VTK's
    "ERROR: In file, line" preamble."""

    def __init__(self, algorithm):
        self.errors = []
        self.warnings = []
        for emitter in (algorithm, algorithm.GetExecutive()):
            emitter.AddObserver(vtkCommand.ErrorEvent, self.record_error)
            emitter.AddObserver(vtkCommand.WarningEvent, self.record_warning)

    @staticmethod
    def text(message):
        return " ".join(message.split("): ", 1)[-1].split())

    @calldata_type(VTK_STRING)
    def record_error(self, caller, event, message):
        self.errors.append(self.text(message))

    @calldata_type(VTK_STRING)
    def record_warning(self, caller, event, message):
        self.warnings.append(self.text(message))


def configured_stage(case, stage):
    """Stage `stage` (1-4) with the case's parameters for it, and its message log."""
    algorithm = corpus.STAGES[stage - 1]()
    for name, value in case.parameters.get(stage, {}).items():
        getattr(algorithm, "Set" + name)(value)
    return algorithm, Messages(algorithm)


def one_step_filter(case):
    """vtkSubmapMesh with those of the case's parameters it has (a later stage's win), and
    its message log."""
    algorithm = vtkSubmapMesh()
    for stage in range(1, 5):
        for name, value in case.parameters.get(stage, {}).items():
            if hasattr(algorithm, "Set" + name):
                getattr(algorithm, "Set" + name)(value)
    return algorithm, Messages(algorithm)


def outcome(algorithm, messages):
    """What a run said, and its output (port 0: the mesh or the stage's output; the arrays
    counted on every port)."""
    outputs = [algorithm.GetOutputDataObject(port) for port in range(algorithm.GetNumberOfOutputPorts())]
    arrays = sum(attributes.GetNumberOfArrays() for output in outputs
                 for attributes in (output.GetPointData(), output.GetCellData(), output.GetFieldData()))
    return {"errors": messages.errors, "warnings": messages.warnings, "points": outputs[0].GetNumberOfPoints(),
            "cells": outputs[0].GetNumberOfCells(), "arrays": arrays}


def run_case(case):
    """Every run of one case: {stage number: [outcome], CHAIN: [outcome per stage]}."""
    data = case.build()
    runs = {}
    for stage in range(1, 5):
        algorithm, messages = configured_stage(case, stage)
        algorithm.SetInputData(data)
        algorithm.Update()
        runs[stage] = [outcome(algorithm, messages)]
    # A case made from a face goes through the chain and Submap Mesh from that face.
    start = case.face() if case.face else data
    chain = [configured_stage(case, stage) for stage in range(1, 5)]
    chain[0][0].SetInputData(start)
    for (before, _), (after, _) in zip(chain, chain[1:]):
        after.SetInputConnection(before.GetOutputPort())
    chain[-1][0].Update()
    runs[CHAIN] = [outcome(algorithm, messages) for algorithm, messages in chain]
    algorithm, messages = one_step_filter(case)
    algorithm.SetInputData(start)
    algorithm.Update()
    runs[ONE_STEP] = [outcome(algorithm, messages)]
    return runs


def child(case, connection):
    connection.send(run_case(case))
    connection.close()


def run_isolated(case):
    """The case's runs from a forked child, or a string saying how the child failed."""
    receiver, sender = multiprocessing.Pipe(duplex=False)
    process = multiprocessing.get_context("fork").Process(target=child, args=(case, sender))
    process.start()
    sender.close()
    try:
        if not receiver.poll(HANG_LIMIT_SECONDS):
            process.kill()
            process.join()
            return "hung: still running after %d s" % HANG_LIMIT_SECONDS
        return receiver.recv()
    except EOFError:
        process.join()
        return "crashed (exit code %s)" % process.exitcode
    finally:
        process.join()


def problems_of_run(outcomes, stage_of_error=None):
    """What is wrong with the outcomes of one run (one stage, or the chain's four)."""
    problems = []
    failed = None
    for stage, result in enumerate(outcomes, start=1 if stage_of_error is None else stage_of_error):
        if len(result["errors"]) > 1:
            problems.append("stage %d gives %d errors: %s" % (stage, len(result["errors"]), result["errors"]))
        if result["errors"] and (result["points"] or result["cells"] or result["arrays"]):
            problems.append("stage %d reports an error but its output is not empty" % stage)
        if not result["errors"] and result["points"] == 0:
            problems.append("stage %d gives an empty output without an error" % stage)
        if failed is not None and not all("input is empty" in e for e in result["errors"][:1] or [""]):
            problems.append("stage %d, after stage %d failed, says more than that its input is empty: %s"
                            % (stage, failed, result["errors"]))
        if result["errors"] and failed is None:
            failed = stage
    return problems


def problems_of_case(case, runs):
    if isinstance(runs, str):
        return [runs]
    problems = []
    for stage in range(1, 5):
        problems += ["fed to stage %d: %s" % (stage, p) for p in problems_of_run(runs[stage], stage)]
    problems += ["in the chain: " + p for p in problems_of_run(runs[CHAIN])]
    problems += ["in Submap Mesh: " + p for p in problems_of_run(runs[ONE_STEP], 1)]
    one_step = " ".join(runs[ONE_STEP][0]["errors"])
    settable = all(hasattr(vtkSubmapMesh, "Set" + name) for values in case.parameters.values() for name in values)
    if case.stage == 1 and not case.valid and settable:
        problems += ["Submap Mesh does not say %r: %s" % (w, one_step) for w in case.words if w not in one_step]
    problems += ["fed to stage %d: %s" % (case.stage, p) for p in problems_of_target(case, runs[case.stage][0])]
    if case.face:
        problems += ["in the chain from the face: %s" % p for p in problems_of_target(case, runs[CHAIN][case.stage - 1])]
    return problems


def problems_of_target(case, target):
    """What is wrong with what the stage the case is meant for says (fed directly, or in the
    chain from the case's face)."""
    problems = []
    if case.valid:
        if target["errors"]:
            problems.append("stage %d should accept it, but says: %s" % (case.stage, target["errors"][0]))
        if bool(case.words) != bool(target["warnings"]):
            problems.append("stage %d should warn %s, and warns %s" % (case.stage, bool(case.words), target["warnings"]))
        said = " ".join(target["warnings"])
    else:
        said = " ".join(target["errors"])
        if not said:
            problems.append("stage %d reports no error" % case.stage)
    problems += ["stage %d does not say %r: %s" % (case.stage, word, said) for word in case.words if word not in said]
    return problems


def said(result):
    """What one stage's run said, for the table."""
    if result["errors"]:
        text = "error: " + result["errors"][0]
    else:
        text = "valid: %d points, %d cells" % (result["points"], result["cells"])
    return "; ".join([text] + ["warning: " + w for w in result["warnings"]])


def chain_said(outcomes):
    for stage, result in enumerate(outcomes, start=1):
        if result["errors"]:
            return "stops at stage %d: %s" % (stage, said(result))
    warned = ["stage %d warning: %s" % (stage, w) for stage, r in enumerate(outcomes, start=1) for w in r["warnings"]]
    return "; ".join(["valid mesh: %d quads" % outcomes[-1]["cells"]] + warned)


def cell(text):
    return text.replace("|", "\\|")


def table(results):
    """docs/BAD_INPUT.md from the runs of every case."""
    lines = [
        "# Bad input: what each stage says",
        "",
        "<!-- Generated by `pvpython Testing/BadInput/test_bad_input.py --write-doc`; the ctest",
        "     test BadInput.Corpus fails when this file differs from what the stages say. -->",
        "",
        "Every case of the corpus [`Testing/BadInput/corpus.py`](../Testing/BadInput/corpus.py) is",
        "fed to each of the four stages directly, to the chain of all four and to the one-step",
        "Submap Mesh (with those of the case's parameters it has), in a child process",
        "of its own. Every run must end without a crash or a hang, with at most one error per stage",
        "and, with an error, an empty output (no points, cells or arrays; see",
        "[DATA_CONTRACT.md](DATA_CONTRACT.md#errors-and-warnings-every-stage)). In the chain the",
        "stages after the one that fails say only \"The input is empty\". A case made as a stage's",
        "output on a face (the parameter cases of stages 2 and 4, a face whose frozen counts no",
        "mesh meets) goes through the chain and Submap Mesh from that face, and the chain's stage",
        "must say what the stage fed directly says. Stage 1 gets ElementSize %g unless the case" % corpus.ELEMENT_SIZE,
        "says otherwise; Submap Mesh has one ElementSize, for stages 1 and 4.",
        "",
        "## What the stage a case is meant for says",
        "",
        "| case | input | stage | message | whole chain | Submap Mesh (one step) |",
        "|---|---|---|---|---|---|",
    ]
    for case in corpus.CASES:
        runs = results[case.name]
        target = said(runs[case.stage][0])
        chain = chain_said(runs[CHAIN])
        if chain == "stops at stage %d: %s" % (case.stage, target):
            chain = "stops at stage %d, the same" % case.stage
        one_step = said(runs[ONE_STEP][0])
        for stage, result in enumerate(runs[CHAIN], start=1):
            if result["errors"] and one_step == "error: %s: %s" % (STAGE_LABELS[stage - 1], result["errors"][0]):
                one_step = "stage %d's message of the chain, after \"%s: \"" % (stage, STAGE_LABELS[stage - 1])
        lines.append("| `%s` | %s | %d | %s | %s | %s |" % (case.name, cell(case.what), case.stage, cell(target),
                                                          cell(chain), cell(one_step)))
    lines += [
        "",
        "## What the other stages say to the cases not meant for them",
        "",
        "| stage | message | cases |",
        "|---|---|---|",
    ]
    for stage in range(1, 5):
        grouped = collections.OrderedDict()
        for case in corpus.CASES:
            if case.stage != stage:
                grouped.setdefault(said(results[case.name][stage][0]), []).append(case.name)
        for message, names in grouped.items():
            lines.append("| %d | %s | %s |" % (stage, cell(message), ", ".join("`%s`" % n for n in names)))
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--write-doc", action="store_true", help="rewrite docs/BAD_INPUT.md from the runs")
    arguments = parser.parse_args()
    names = [case.name for case in corpus.CASES]
    duplicated = sorted({n for n in names if names.count(n) > 1})
    failures = ["duplicate case names: %s" % duplicated] if duplicated else []
    results = {}
    for case in corpus.CASES:
        results[case.name] = run_isolated(case)
        problems = problems_of_case(case, results[case.name])
        print("%s %s" % ("FAIL" if problems else "ok  ", case.name), flush=True)
        failures += ["%s: %s" % (case.name, p) for p in problems]
    if any(isinstance(r, str) for r in results.values()):
        failures.append("docs/BAD_INPUT.md is not compared: some cases did not finish")
    else:
        written = table(results)
        if arguments.write_doc:
            with open(DOC, "w") as doc:
                doc.write(written)
        else:
            with open(DOC) as doc:
                current = doc.read()
            if current != written:
                failures.append("docs/BAD_INPUT.md differs from what the stages say (check the change, then "
                                "rerun with --write-doc):\n" + "".join(difflib.unified_diff(
                                    current.splitlines(True), written.splitlines(True), "docs/BAD_INPUT.md",
                                    "from the runs")))
    for failure in failures:
        print("FAIL " + failure)
    print("%d cases, %d failures" % (len(corpus.CASES), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
