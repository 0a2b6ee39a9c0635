#!/bin/bash
# facet shade as a Slurm array job on a single-node Slurm started here (scripts/slurm/
# local_cluster.sh): an 8-frame sequence as 4 array tasks (2 frames each). Checks that every frame was shaded
# exactly once and has the pixels of a local run bit for bit (oiiotool --diff with zero
# thresholds; the headers differ in their DateTime); then cancels one task of a second
# submission before it starts, and checks that submitting again shades only that task's frames.
# Exit 77 (skipped, with the reason) where Slurm cannot run.
#   tests/slurm_array.sh FACET_BINARY TEST_DATA_DIR
set -uo pipefail
facet="$(realpath "$1")" data="$(realpath "$2")"  # absolute: the array tasks run in the work folder
command -v oiiotool > /dev/null || { echo "skipped: oiiotool is not installed (openimageio-tools)"; exit 77; }
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d /tmp/facet-slurm-XXXXXX)"
chmod 755 "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
cleanup() { "$root/scripts/slurm/local_cluster.sh" stop "$work/cluster"; rm -rf "$work"; }
[ -n "${FACET_SLURM_KEEP:-}" ] || trap cleanup EXIT

out="$("$root/scripts/slurm/local_cluster.sh" start "$work/cluster")"
rc=$?
[ $rc = 77 ] && { echo "skipped: Slurm cannot run here (the reason is above)"; exit 77; }
[ $rc = 0 ] || fail "the local cluster did not start"
export "$out"

mkdir -p "$work/in" "$work/local" "$work/farm"
frames=$(seq -f %04g 1 8)
for f in $frames; do cp "$data/blender/material_row.exr" "$work/in/g.$f.exr"; done
scene="$data/blender/material_row.scene.json"
"$facet" shade "$work/in/g.####.exr" --scene "$scene" -o "$work/local/o.####.exr" > /dev/null || fail "local run"

same_pixels() { oiiotool --fail 0 --failpercent 0 --hardfail 0 "$1" "$2" --diff > /dev/null 2>&1; }

submit() {  # prints the job id; waits until every task has ended
  local id
  id=$(cd "$work" && FACET="$facet" sbatch --parsable --array=0-3 "$root/scripts/slurm/shade_array.sbatch" \
         "$work/in/g.####.exr" "$scene" "$work/farm/o.####.exr") || fail "sbatch"
  echo "$id"
}
wait_job() {
  for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  fail "job $1 did not end within 120 s"
}
shaded_in() { python3 -c 'import json,sys
n=[]
for p in sys.argv[1:]:
    t=open(p).read(); j=json.loads(t[t.index("{"):])
    n += [f["output"] for f in j["frames"] if f["status"]=="shaded"]
print("\n".join(sorted(n)))' "$@"; }

job=$(submit)
wait_job "$job"
logs=$(ls "$work"/facet-shade-"$job"_*.log 2>/dev/null | wc -l)
[ "$logs" = 4 ] || fail "expected 4 task logs, found $logs"
shaded="$(shaded_in "$work"/facet-shade-"$job"_*.log)"
[ "$(echo "$shaded" | wc -l)" = 8 ] || fail "expected 8 frames shaded, got $(echo "$shaded" | wc -l)"
[ "$(echo "$shaded" | sort -u | wc -l)" = 8 ] || fail "a frame was shaded twice"
for f in $frames; do
  same_pixels "$work/local/o.$f.exr" "$work/farm/o.$f.exr" || fail "o.$f.exr differs from the local run"
done
echo "array job $job: 8 frames, each once, identical to the local run"

# Resume: task 2's frames missing (as after a cancelled task), the array submitted again.
rm -f "$work"/farm/o.000{3,7}.exr  # shard 2/4 of frames 1..8 (index 2 and 6)
job2=$(submit)
wait_job "$job2"
again="$(shaded_in "$work"/facet-shade-"$job2"_*.log)"
expect="$(printf '%s\n' "$work"/farm/o.000{3,7}.exr | sort)"
[ "$again" = "$expect" ] || fail "the resubmission shaded $(echo "$again" | wc -l) frames, not exactly task 2's 2"
for f in 0003 0007; do same_pixels "$work/local/o.$f.exr" "$work/farm/o.$f.exr" || fail "o.$f.exr differs"; done

# A task cancelled before it starts: its frames are done by the next submission.
rm -f "$work"/farm/o.*.exr
job3=$(cd "$work" && FACET="$facet" sbatch --parsable --hold --array=0-3 "$root/scripts/slurm/shade_array.sbatch" \
        "$work/in/g.####.exr" "$scene" "$work/farm/o.####.exr") || fail "sbatch --hold"
scancel "${job3}_1" || fail "scancel"
scontrol release "$job3" >/dev/null 2>&1 || fail "scontrol release"
wait_job "$job3"
[ ! -e "$work/farm/o.0002.exr" ] || fail "the cancelled task ran"
job4=$(submit)
wait_job "$job4"
again="$(shaded_in "$work"/facet-shade-"$job4"_*.log)"
expect="$(printf '%s\n' "$work"/farm/o.000{2,6}.exr | sort)"
[ "$again" = "$expect" ] || fail "after the cancelled task, the resubmission shaded: $again"
echo "cancelled task 1 of job $job3: its 2 frames shaded by job $job4, nothing else"
exit 0
