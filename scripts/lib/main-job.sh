#!/usr/bin/env bash
# The main job, run after a build: the lecture's toolbox session, command by command, with the
# toolbox line it replays shown above each.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
bin=build/bin
if [[ -t 1 && -z "${NO_COLOR:-}" ]]; then bold=$'\033[1m'; dim=$'\033[2m'; reset=$'\033[0m'; else bold= dim= reset=; fi
step() { printf '\n%s>> %s%s\n%s$ dynlab %s%s\n' "$bold" "$1" "$reset" "$dim" "${*:2}" "$reset"; "$bin/dynlab" "${@:2}"; }

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
echo "${bold}Lecture 14: the Robotics Toolbox session, replayed by dynlab${reset}"
step "Q = p560.rne(qn, qz, qz)" rne --robot puma560 --q qn --qd qz --qdd qz
step "Q = p560.rne(qn, qz, qz, 'gravity', [0 0 0])" rne --robot puma560 --q qn --qd qz --qdd qz --gravity 0,0,0
step "q = jtraj(qz, qr, 10)" jtraj --robot puma560 --from qz --to qr --steps 10
"$bin/dynlab" jtraj --robot puma560 --from qz --to qr --steps 10 --json 2>/dev/null > "$tmp/q.json"
step "Q = p560.rne(q, 0*q, 0*q)" rne --robot puma560 --q-file "$tmp/q.json"
step "p560.rne(qn, [1 0 0 0 0 0], qz, 'gravity', [0 0 0])" rne --robot puma560 --q qn --qd 1,0,0,0,0,0 --qdd qz --gravity 0,0,0
step "gravload = p560.gravload(qn)" gravload --robot puma560 --q qn
step "M = p560.inertia(qn)" inertia --robot puma560 --q qn
step "C = p560.coriolis(qn, [0 0 1 0 0 0])" coriolis --robot puma560 --q qn --qd 0,0,1,0,0,0
step "p560.links(1).dyn" show --robot puma560 --link 1
step "p560.payload(2.5, [0 0 0.1]); M_loaded = p560.inertia(qn)" inertia --robot puma560 --q qn --payload 2.5,0,0,0.1
step "[Q, Wb] = p560.rne(qn, qz, qz); Wb'   (after the payload)" rne --robot puma560 --q qn --base-wrench --payload 2.5,0,0,0.1
step "two-link arm holding 10 kg at θ1 = θ2 = 0: τ = Jᵀ [0 -98]" statics --robot twolink --q 0,0 --force 0,0,-98

echo
echo "${bold}The lessons (each runs with the lecture's defaults; --help on every one)${reset}"
for lesson in "$bin"/lesson-*; do
  name=$(basename "$lesson")
  "$lesson" > "$tmp/$name.txt" 2>/dev/null && printf '  %-36s ok   (%s lines; e.g. %s)\n' "$name" "$(wc -l < "$tmp/$name.txt")" "$bin/$name"
done
echo "  the Newton-Euler lesson's result:"
"$bin/lesson-newton-euler" 2>/dev/null | grep -A3 '^Result' | sed 's/^/  /'

echo
echo "${bold}The lecture's figures (build/figures-out/)${reset}"
"$bin/figures" --out build/figures-out 2>&1 | tail -1 | sed 's/^/  /'

if [[ -x "$bin/workbook" ]]; then
  echo
  echo "${bold}The workbook${reset}"
  # One run for both editions: each figure is built (and each 3D view rendered) once for both.
  "$bin/workbook" --both build/workbook | sed 's/^/  /'
fi

echo
echo "${bold}The autograder on the sample submissions (build/grade-samples/<sample>/report.html)${reset}"
"$bin/grade" --assignment newton-euler --solution --out build/grade-samples/solution | head -1 | sed 's/^/  solution: /'
for sample in build/samples/newton-euler/*/; do  # written by the build (make-samples)
  name=$(basename "$sample")
  summary=$("$bin/grade" --assignment newton-euler --submission "$sample" --wall 0.5 --cases visible \
              --out "build/grade-samples/$name" | head -1)
  printf '  %-18s %s\n' "$name:" "$summary"
done
if [[ -f build/dynlab-student.tar.gz ]]; then echo "  student bundle: build/dynlab-student.tar.gz"; fi
