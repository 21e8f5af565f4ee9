"""One first passover of a wear_runover scene, as the benchmark scripts run it."""
import csv
import json
import os
import subprocess


def run_first_passover(binary, scene, folder, settings, launcher=(), environment=None):
    """Runs @p scene into @p folder with one passover, no sheet VTU and the
    extra "subsection/name=value" @p settings, started by @p launcher (e.g.
    mpirun and its options) with the extra @p environment variables. Returns
    the summary, the row of the passover in wear_history.csv (None if it
    failed) and the error message up to where it names the (temporary) output
    folder."""
    args = list(launcher) + [binary, scene, "--output", folder, "--set", "wear/max passovers=1",
                             "--set", "output/sheet vtu every=0"]
    for setting in settings:
        args += ["--set", setting]
    env = dict(os.environ, **(environment or {}))
    completed = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, check=False,
                               env=env)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    rows = []
    history = os.path.join(folder, "wear_history.csv")
    if os.path.exists(history):
        with open(history) as f:
            rows = list(csv.DictReader(f))
    return {"summary": summary, "passover": rows[0] if rows else None,
            "error": completed.stderr.strip().removeprefix("wear_runover: error: ").split("; the ")[0]
            if completed.returncode else ""}
