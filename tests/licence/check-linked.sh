#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# check-linked.sh BINARY THIRD-PARTY.md: the shared libraries BINARY needs (its NEEDED entries)
# are exactly the sonames of THIRD-PARTY.md's table "Linked into the shadelab binary", and no
# licence in that table is copyleft (a GPL without the GCC runtime exception, AGPL, SSPL...).
set -euo pipefail
binary=$1
table=$2

needed=$(readelf -d "$binary" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | sort -u)
if [[ -z $needed ]]; then
    echo "check-linked: $binary: readelf found no NEEDED entries" >&2
    exit 1
fi
# The rows of the table: "| name | `soname` | licence | use |".
rows=$(awk '/^## Linked into the shadelab binary/{on=1; next} /^## /{on=0} on && /^\| .*`/' "$table")
listed=$(printf '%s\n' "$rows" | awk -F'|' '{print $3}' | tr -d ' `' | sort -u)

status=0
for lib in $needed; do
    if ! grep -qxF "$lib" <<<"$listed"; then
        echo "check-linked: $binary needs $lib, which $table does not list; add a row (library, soname, licence, use) to its table 'Linked into the shadelab binary'" >&2
        status=1
    fi
done
for lib in $listed; do
    if ! grep -qxF "$lib" <<<"$needed"; then
        echo "check-linked: $table lists $lib, which $binary no longer needs; remove its row" >&2
        status=1
    fi
done
while IFS='|' read -r _ name soname licence _; do
    licence=$(echo "$licence" | sed 's/^ *//; s/ *$//')
    stripped=${licence//GPL-3.0-or-later WITH GCC-exception-3.1/}
    stripped=${stripped//LGPL/}
    if grep -qE 'GPL|SSPL|EUPL|OSL|MPL' <<<"$stripped"; then
        echo "check-linked: $table:$(echo "$name" | xargs) ($(echo "$soname" | xargs)) is $licence, stronger than the project's MIT; the default build may not link it" >&2
        status=1
    fi
done <<<"$rows"
if ((status == 0)); then
    echo "check-linked: $(wc -w <<<"$needed") libraries, all listed and permissive"
fi
exit $status
