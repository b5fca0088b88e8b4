#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the main job on the shipped default material: the viewer
# where there is a display, otherwise the scripted capture of screenshots/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x build/app/neumip-view ]; then
  exec build/app/neumip-view "$@"
fi
echo "No display: capturing screenshots/scene.json headless instead of opening the viewer."
exec build/app/neumip-capture screenshots/scene.json "$@"
