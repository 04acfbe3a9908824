#!/usr/bin/env bash
# Regenerates the measured sections of docs/inverse.md: the calibration of the texture distance
# and the match judge, inverse generation on the photo development set, and optimize on the
# held-out materials (multimat inverse-report; about 30 minutes on 2 cores). The photos and the
# contact sheet stay in the cache (scripts/photos.sh); nothing of them is committed.
# Usage: scripts/inverse_report.sh [BUILD_DIR] [CACHE_DIR]   (SECTIONS=photos,... to choose)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build/release}
CACHE=${2:-${MM_PHOTOS:-$HOME/.cache/multimat/photos}}
[ -x "$BUILD/multimat" ] || { echo "inverse_report: $BUILD/multimat not found (build first)" >&2; exit 1; }
scripts/photos.sh "$CACHE"
"$BUILD/multimat" inverse-report "$CACHE/set" --doc docs/inverse.md \
  -o "$CACHE/inverse_sheet.png" ${SECTIONS:+--sections "$SECTIONS"}
echo "inverse_report: contact sheet $CACHE/inverse_sheet.png" >&2
