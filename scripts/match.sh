#!/usr/bin/env bash
# Plays a full 11v11 match (Unison vs Solo) on the bundled unison-server and prints its statistics.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh"
missing=()
for bin in unison-server unison-player; do
  [ -x "$root/build/bin/$bin" ] || missing+=("build/bin/$bin")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "match: cannot play a match yet: ${missing[*]} not built (the server-mini and agent issues add them)." >&2
  exit 2
fi
exec "$root/scripts/run-match.sh" "$@"
