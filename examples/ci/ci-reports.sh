#!/usr/bin/env bash
# The commands of the CI recipe (github-actions.yml, gitlab-ci.yml), in one script that both call and that
# tocert's own .ci/run runs on the shipped A320 case, so the recipe cannot rot.
#
#   examples/ci/ci-reports.sh OUT BASE [CASE...]
#
# OUT   folder receiving the report folders, junit.xml, summary.md and diffs/<case>/ (diff.json, diff.html)
# BASE  folder of the reference reports (e.g. the default branch's committed reports/); a case without a
#       reference report there is not diffed
# CASE  case files (default: every case of cases/ that is not a comparison file)
#
# Exit code: that of `tocert run --strict` (3: a requirement is not met), else 3 when a requirement changed
# status against BASE (`tocert diff --fail-on status`) or a report folder does not match its MANIFEST.json.
set -uo pipefail
out=${1:?usage: ci-reports.sh OUT BASE [CASE...]}
base=${2:?usage: ci-reports.sh OUT BASE [CASE...]}
shift 2
if [ $# -eq 0 ]; then
  for c in cases/*.yaml; do grep -q '^comparison:' "$c" || set -- "$@" "$c"; done
fi
mkdir -p "$out"
status=0
tocert run "$@" -o "$out" --junit "$out/junit.xml" --summary-md "$out/summary.md" --strict || status=$?
case "$status" in 0|3) ;; *) exit "$status" ;; esac   # 1 internal error, 2 bad input: nothing to diff
for c in "$@"; do
  stem=$(basename "$c" .yaml)
  # the diffs go beside the report folders, never into them (tocert verify would call them extra files)
  if [ -f "$base/$stem/summary.json" ]; then
    tocert diff "$base/$stem" "$out/$stem" -o "$out/diffs/$stem" --fail-on status || status=3
  else
    echo "no reference report $base/$stem: not diffed"
  fi
  tocert verify "$out/$stem" || status=3
done
exit "$status"
