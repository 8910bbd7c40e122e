#!/usr/bin/env bash
# Remakes the figures of docs/tutorial.md by running the tutorial as its test
# does (tests/docs/tutorial_test.py), from a built tree (default build/), and
# its workbench screenshot by driving the page (tests/e2e/tutorial.mjs).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
/usr/bin/python3 tests/docs/tutorial_test.py docs/tutorial.md README.md "$build" --figures docs/figures
node tests/e2e/tutorial.mjs "$build/labrador" docs/figures/tutorial-workbench.png
