#!/usr/bin/env bash
# The workbench's screenshot (docs/workbench.png, shown in README.md), made
# by the workbench's browser test as it drives the page: the "Done when"
# 4-car leaf-patch comparison (Node and Debian's chromium, as tests/e2e needs
# them).
#
#   bash scripts/workbench-screenshot.sh [LABRADOR]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build/labrador}")
node tests/e2e/workbench.test.mjs "$exe" docs/workbench.png
