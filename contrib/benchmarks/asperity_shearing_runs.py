"""Runs of the asperity-shearing scene, as the benchmark scripts start them."""
import json
import os
import signal
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/asperity_shearing/asperity_shearing.prm")


def run_scene(binary, folder, settings, core=None, time_limit=None):
    """Runs asperity_shearing.prm into @p folder with the extra
    "subsection/name=value" @p settings, on one thread (pinned to @p core if
    given), without VTU files and timing table. A run that stops early (dt
    below the minimum) still writes summary.json; a run still going after
    @p time_limit seconds is stopped by SIGTERM and writes it too (stop
    reason SIGTERM). Returns the summary."""
    args = [binary, SCENE, "--output", folder, "--set", "output/vtu every=0",
            "--set", "output/print timing=false"]
    for setting in settings:
        args += ["--set", setting]
    if core is not None:
        args = ["taskset", "-c", str(core)] + args
    env = dict(os.environ, DEAL_II_NUM_THREADS="1", OMP_NUM_THREADS="1")
    process = subprocess.Popen(args, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        process.wait(timeout=time_limit)
    except subprocess.TimeoutExpired:
        # A run whose dt collapsed crawls on for hours.
        process.send_signal(signal.SIGTERM)
        process.wait()
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)
