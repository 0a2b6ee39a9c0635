#!/bin/bash
# facet shade onto a full file system: a tmpfs sized to hold about one and a half outputs.
# Checks that the frame whose write hits the limit fails with a message that says the device is
# full, that frames after it are not started, that every output left is whole and readable, and
# that no temporary file remains. Exit 77 (skipped, with the reason) where no tmpfs can be mounted.
#   tests/no_space.sh FACET_BINARY TEST_DATA_DIR
set -uo pipefail
facet="$1" data="$2"
command -v oiiotool > /dev/null || { echo "skipped: oiiotool is not installed (openimageio-tools)"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }

if [ -z "${FACET_NO_SPACE_INSIDE:-}" ]; then  # find a way to mount, then run the checks below
  if [ "$(id -u)" = 0 ]; then
    exec env FACET_NO_SPACE_INSIDE=1 unshare --mount --propagation private bash "$0" "$@"
  elif unshare --user --map-root-user --mount true 2> /dev/null; then
    exec env FACET_NO_SPACE_INSIDE=1 unshare --user --map-root-user --mount bash "$0" "$@"
  fi
  echo "skipped: not root, and no user namespace to mount a tmpfs in"
  exit 77
fi

work="$(mktemp -d /tmp/facet-nospace-XXXXXX)"
trap 'umount "$work/full" 2> /dev/null; rm -rf "$work"' EXIT
mkdir -p "$work/in" "$work/probe" "$work/full"
for f in 1 2 3 4 5 6; do cp "$data/blender/material_row.exr" "$work/in/g.000$f.exr"; done
scene="$data/blender/material_row.scene.json"
opts=(--scene "$scene" --float --aov --compression none --jobs 1 --json)
"$facet" shade "$work/in/g.0001.exr" "${opts[@]}" -o "$work/probe/o.exr" > /dev/null || fail "probe run"
size=$(stat -c %s "$work/probe/o.exr")
mount -t tmpfs -o size=$((size * 3 / 2)) tmpfs "$work/full" 2> /dev/null ||
  { echo "skipped: cannot mount a tmpfs here"; exit 77; }

"$facet" shade "$work/in/g.####.exr" "${opts[@]}" -o "$work/full/o.####.exr" > "$work/report.json" 2> "$work/err.txt"
rc=$?
[ $rc = 1 ] || fail "expected exit 1 on a full device, got $rc"
grep -q "no space left on the device of folder $work/full" "$work/report.json" || { cat "$work/report.json" "$work/err.txt"; fail "no 'no space left' message in the report"; }
python3 - "$work/report.json" << 'PY' || fail "report"
import json, os, sys
t = open(sys.argv[1]).read(); j = json.loads(t[t.index("{"):])
st = [f["status"] for f in j["frames"]]
# Encoding overlaps the next frame's shading, so two writes can share the device: either one may
# be the write that hits the limit. One output fits, so one of the first two frames is shaded.
assert "shaded" in st[:2], st
assert "failed" in st and any("no space left" in f.get("message", "") for f in j["frames"]), st
assert all(i > st.index("failed") for i, s in enumerate(st) if s == "not started"), st
assert st.count("not started") >= 1 and j["not_started"] == st.count("not started"), st
for f in j["frames"]:
    assert os.path.exists(f["output"]) == (f["status"] == "shaded"), (f["output"], f["status"])
    if f["status"] == "not started":
        assert "full" in f["message"], f["message"]
PY
for o in "$work"/full/o.*.exr; do
  oiiotool --fail 0 --failpercent 0 --hardfail 0 "$work/probe/o.exr" "$o" --diff > /dev/null 2>&1 ||
    fail "$o is not the whole image"
done
left=$(ls -A "$work/full" | grep -c facet-tmp)
[ "$left" = 0 ] || fail "$left temporary file(s) left in the full folder"
echo "ok: the write that hit the limit failed with its message, later frames were not started, no partial file"
