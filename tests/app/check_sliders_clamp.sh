#!/usr/bin/env bash
# Every ranged ImGui slider and drag in the editor clamps what is typed into it (Ctrl+click turns
# a slider into a text field): each ImGui::Slider*/Drag* call passes ImGuiSliderFlags_AlwaysClamp.
# A source check, the same in every build.   check_sliders_clamp.sh SOURCE_DIR
set -euo pipefail
src=$1/src/app
[ -d "$src" ] || { echo "FAIL: no $src"; exit 1; }
calls=0 bad=0
for f in "$src"/*.cpp; do
  # Each call statement, from ImGui::SliderX( / ImGui::DragX( to its semicolon, on one line.
  while IFS= read -r call; do
    calls=$((calls + 1))
    case "$call" in
      *ImGuiSliderFlags_AlwaysClamp*) ;;
      *) echo "FAIL: $(basename "$f"): a slider or drag without ImGuiSliderFlags_AlwaysClamp: $call"; bad=$((bad + 1)) ;;
    esac
  done < <(tr '\n' ' ' < "$f" | grep -oE 'ImGui::(Slider|Drag)[A-Za-z0-9]*\([^;]*;' || true)
done
[ "$calls" -gt 0 ] || { echo "FAIL: no slider or drag found in $src (the check is looking in the wrong place)"; exit 1; }
echo "$calls sliders and drags, $bad without AlwaysClamp"
[ "$bad" -eq 0 ]
