"""Runs of a wear_runover scene, as the benchmark scripts start them."""
import csv
import json
import os
import subprocess


def mpirun(processes):
    """The launcher of @p processes MPI processes (Open MPI starts them as
    root only when told)."""
    return ["mpirun", "-np", str(processes)] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])


def summary_of(folder):
    """The summary.json of the run in @p folder; None if there is none (a
    run that was killed writes none)."""
    path = os.path.join(folder, "summary.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def completed(folder):
    """Whether the run in @p folder reached its target cycles (its
    summary.json says so)."""
    summary = summary_of(folder)
    return summary is not None and summary["completed"]


def run_scene(binary, scene, folder, settings, launcher=(), environment=None):
    """Runs @p scene into @p folder with no sheet VTU and the extra
    "subsection/name=value" @p settings, started by @p launcher (e.g.
    mpirun()) with the extra @p environment variables. Returns the summary
    (None if the run was killed), the rows of wear_history.csv (the
    passovers completed, also when the run stopped) and the error message
    up to where it names the (temporary) output folder."""
    args = list(launcher) + [binary, scene, "--output", folder, "--set", "output/sheet vtu every=0"]
    for setting in settings:
        args += ["--set", setting]
    env = dict(os.environ, **(environment or {}))
    completed = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, check=False,
                               env=env)
    summary = summary_of(folder)
    rows = []
    history = os.path.join(folder, "wear_history.csv")
    if os.path.exists(history):
        with open(history) as f:
            rows = list(csv.DictReader(f))
    return {"summary": summary, "history": rows,
            "error": completed.stderr.strip().removeprefix("wear_runover: error: ").split("; the ")[0]
            if completed.returncode else ""}


def run_first_passover(binary, scene, folder, settings, launcher=(), environment=None):
    """run_scene() for one passover; "passover" is its row of
    wear_history.csv (None if it failed)."""
    run = run_scene(binary, scene, folder, ["wear/max passovers=1"] + list(settings), launcher, environment)
    run["passover"] = run["history"][0] if run["history"] else None
    return run
