# Sourced by the viewer tests: headless Chromium, or a skip (77) where it is not installed, and
# the flags that make a page load repeatable (no network, no profile of the user's, a fixed clock).
# After `use_chromium PROFILE_DIR [WIDTH,HEIGHT]`: $browser and the array chromium_flags.
use_chromium() {
  browser=$(command -v chromium || command -v chromium-browser || true)
  if [ -z "$browser" ]; then echo "SKIPPED: headless Chromium is not installed"; exit 77; fi
  chromium_flags=(--headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-background-networking
                  --disable-component-update --disable-sync --no-first-run --disable-default-apps --disable-extensions
                  --user-data-dir="$1" --virtual-time-budget=4000)
  if [ -n "${2:-}" ]; then chromium_flags+=(--window-size="$2"); fi
}
