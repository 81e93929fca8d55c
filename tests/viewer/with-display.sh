#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs a command with an X display: the one in $DISPLAY if there is one, else a private Xvfb.
set -euo pipefail
if [[ -n "${DISPLAY:-}" ]]; then
    exec "$@"
fi
if ! command -v xvfb-run >/dev/null; then
    echo "with-display: no DISPLAY and no xvfb-run; install xvfb (make deps)" >&2
    exit 1
fi
# -noreset: the server must not reset when one test's window closes and the next is opening.
exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"
