#!/usr/bin/env bash
# PrairieLearn's external grader runs this for every submission (written by
# `grade package --prairielearn @ASSIGNMENT@`): it grades /grade/student (the student's files, in
# any subfolder) on the visible and hidden cases into /grade/results/results.json, in
# PrairieLearn's format (score in 0-1, tests with points and max_points), with report.html beside.
# DYNLAB_GRADE_ROOT stands for /grade and DYNLAB_GRADER_BUILD for the image's build folder when
# this is tried out elsewhere (dynlab's own test does).
set -uo pipefail
root=${DYNLAB_GRADE_ROOT:-/grade}
build=${DYNLAB_GRADER_BUILD:-/autograder/source/build}
results="$root/results"
mkdir -p "$results"
known=()  # the known mistakes' outputs, computed by setup.sh at image build (none for some assignments)
[[ -f "$build/known-mistakes.json" ]] && known=(--variant-outputs "$build/known-mistakes.json")
"$build/bin/grade" --assignment @ASSIGNMENT@ --submission "$root/student" --cases all --out "$results" \
  --results-format prairielearn --quiet "${known[@]}"
status=$?
if [[ ! -s "$results/results.json" ]]; then  # the grader itself failed: say so, and do not count it
  printf '{"gradable": false, "score": 0, "message": "The grader could not grade this submission (grade exited with status %d). It does not count; please tell your instructor.", "tests": []}\n' \
    "$status" >"$results/results.json"
fi
exit 0
