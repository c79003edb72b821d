#!/usr/bin/env bash
# docs/world-format.md's parameter tables are `hydrolink parameters`' output, verbatim, between
# its two markers: the page cannot drift from the declarations in the code.
#
#   doc_parameters.sh HYDROLINK WORLD_FORMAT_MD
set -euo pipefail

hydrolink=$1
doc=$2
begin='<!-- hydrolink parameters: begin -->'
end='<!-- hydrolink parameters: end -->'
grep -qxF "$begin" "$doc" || { echo "$doc: no line '$begin'"; exit 1; }
grep -qxF "$end" "$doc" || { echo "$doc: no line '$end'"; exit 1; }
if ! diff -u <(sed -n "\\|^$begin\$|,\\|^$end\$|p" "$doc" | sed '1d;$d') <("$hydrolink" parameters); then
  echo "$doc differs from 'hydrolink parameters' (-: the page, +: the code); paste the output" \
       "between the markers"
  exit 1
fi
echo "the parameter tables of $doc match 'hydrolink parameters'"
