#!/bin/bash
# Writes doc/parameters_<application>.md from each application's
# --print-parameters (every parameter, its default, pattern and
# documentation). Run after changing a parameter declaration:
#   bash contrib/write_parameter_docs.sh [build folder, default build]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
for application in asperity_shearing wear_runover ded_deposition; do
  {
    echo "# $application parameters"
    echo
    echo "Generated with \`build/bin/$application --print-parameters\` (every parameter, its default, pattern and documentation)."
    echo
    echo '```'
    # (command substitution drops the listing's trailing blank lines)
    printf '%s\n' "$("$build/bin/$application" --print-parameters)"
    echo '```'
  } > "$root/doc/parameters_$application.md"
done
