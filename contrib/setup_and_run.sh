#!/usr/bin/env bash
# Command (a) of README: install what is missing, build, run the main job
# (both rubber-block benchmarks of thesis section 4.1.3, the elastoplastic Cook's membrane of
# section 4.5.1, the asperity shearing of section 4.5.2, and the wear runover of section 3.4.1 on the flat tool and, shortened to its first
# passover, on the 0 deg sinusoid), the deposition of chapter 5 (the one-element example of
# figure 5.2, and the elliptical stream of section 5.3.4 shortened to its impact) and plot the
# results.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/contrib/install_dependencies.sh"
bash "$root/contrib/build.sh"
cd "$root"
for scene in highly_constrained_block moderately_constrained_block cooks_membrane_thesis; do
  echo "=== $scene ==="
  # A scene that stops early (see doc/benchmarks.md) still leaves its output.
  if ! ./build/bin/asperity_shearing "parameter_files/asperity_shearing/$scene.prm" --output "output/$scene"; then
    echo "=== NOTE: $scene stopped before its end time (known limit, doc/benchmarks.md);"
    echo "===       its output up to there is in output/$scene"
  fi
  /usr/bin/python3 contrib/plotting/plot_history.py "output/$scene"
done
echo "=== asperity_shearing (contact closure, shear band, crack, separation of the chip, self-contact; about 2 minutes) ==="
./build/bin/asperity_shearing parameter_files/asperity_shearing/asperity_shearing.prm --output output/asperity_shearing
/usr/bin/python3 contrib/plotting/plot_history.py output/asperity_shearing
for scene in flat_tool_2d sinusoid_0deg_2d; do
  echo "=== wear_runover $scene ==="
  extra=()
  [ "$scene" = sinusoid_0deg_2d ] && extra=(--set "wear/max passovers=1")
  ./build/bin/wear_runover "parameter_files/wear_runover/$scene.prm" --output "output/$scene" "${extra[@]}"
  /usr/bin/python3 contrib/plotting/plot_wear.py "output/$scene"
done
echo "=== ded_deposition one_element ==="
./build/bin/ded_deposition parameter_files/ded_deposition/one_element.prm --output output/one_element
/usr/bin/python3 contrib/plotting/plot_deposition.py output/one_element
echo "=== ded_deposition elliptical_stream (to t = 0.125 ms of 2000 ms) ==="
./build/bin/ded_deposition parameter_files/ded_deposition/elliptical_stream.prm --output output/elliptical_stream \
  --set "time/end time=0.125"
/usr/bin/python3 contrib/plotting/plot_deposition.py output/elliptical_stream 0 0.8 -0.2 0.4
echo "Results: output/<scene>/ (solution.pvd for ParaView, history.csv, history.png, summary.json)"
