#!/usr/bin/env bash
# The installed tree stands alone: `cmake --install` into a prefix, the tree moved elsewhere, its
# kao run from a third folder with no KAO_* or OCIO variable and the source tree hidden: it must
# render the installed demo face, and its binary must hold no path into the source or build tree.
# Usage: install_test.sh CMAKE BUILD_DIR SOURCE_DIR
set -euo pipefail
cmake=$1
build=$(cd "$2" && pwd -P)
source=$(cd "$3" && pwd -P)
work=$(mktemp -d "${TMPDIR:-/tmp}/kao-install-test.XXXXXX")
work=$(cd "$work" && pwd -P)
trap 'rm -rf "$work"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$work/prefix" >"$work/install.log" || { cat "$work/install.log" >&2; fail "cmake --install failed"; }
mv "$work/prefix" "$work/moved"  # nothing may remember where it was installed
kao=$work/moved/bin/kao
share=$work/moved/share/kao
[ -x "$kao" ] || fail "no bin/kao in the installed tree"
for f in ocio/config.ocio head-model/ict-face-light.glb head-model/kao-landmarks.json head-model/kao-chart.json \
         head-model/LICENSE head-model/README.md demo/face.json faces/lee/face.json faces/lee/README.md \
         faces/lee/scan/LICENSE.txt expressions/smile.json environments/studio.exr; do
  [ -f "$share/$f" ] || fail "share/kao/$f was not installed"
done

# What the binary loads (its debug information, which names the sources for a debugger, is not).
objcopy --strip-debug "$kao" "$work/kao-loaded"
for tree in "$source" "$build"; do
  if strings "$work/kao-loaded" | grep -F -- "$tree"; then fail "the binary names $tree (above)"; fi
done

# Run it from a third folder, environment scrubbed, the source (and build) tree out of reach.
mkdir "$work/elsewhere"
cd "$work/elsewhere"
scrub=(env -u OCIO)
for v in $(compgen -e); do case $v in KAO_*) scrub+=(-u "$v") ;; esac; done
render=("${scrub[@]}" "$kao" render "$share/demo/face.json" --frames 50 --resolution 64x36 --samples 1
        --out "$work/elsewhere/out/face.####.exr" --log-json "$work/elsewhere/log.jsonl")
hide=()
case $work/ in "$source"/* | "$build"/*) echo "install_test: the temporary folder is inside the tree; not hiding it" >&2 ;; *)
  if unshare -rm true 2>/dev/null; then
    # bash -c SCRIPT hide N DIR... COMMAND...: an empty tmpfs over each of the N folders, then COMMAND.
    hide=(unshare -rm bash -c 'for d in "${@:2:$1}"; do mount -t tmpfs kao-hidden "$d" || exit 97; done
                               shift $(($1 + 1)); exec "$@"' hide)
    dirs=("$source"); case $build/ in "$source"/*) ;; *) dirs+=("$build") ;; esac
    hide+=("${#dirs[@]}" "${dirs[@]}")
  else
    echo "install_test: cannot make a private mount namespace (unshare); the source tree stays visible" >&2
  fi ;;
esac
if [ ${#hide[@]} -gt 0 ]; then
  "${hide[@]}" ls -A "$source" | grep -q . && fail "the source tree is still visible inside the namespace"
fi
"${hide[@]}" "${render[@]}" >"$work/render.out" 2>"$work/render.err" || {
  cat "$work/render.out" "$work/render.err" >&2; fail "the installed kao did not render the demo"; }
exr=$work/elsewhere/out/face.0050.exr
[ -s "$exr" ] || fail "no $exr"
[ "$(head -c 4 "$exr" | od -An -tx1 | tr -d ' ')" = 762f3101 ] || fail "$exr is not an OpenEXR file"
grep -q '"status":"done"' "$work/elsewhere/log.jsonl" || fail "the log has no finished frame: $(cat "$work/elsewhere/log.jsonl")"
echo "install_test: the moved install rendered $exr"
