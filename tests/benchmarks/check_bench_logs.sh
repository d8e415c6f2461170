#!/usr/bin/env bash
# check_bench_logs.sh CGRASP OMPL_BENCHMARK_STATISTICS PLOT_SCRIPT WORKDIR OMPL_VERSION
# OMPL_VERSION is what the installed OMPL's CMake package says (not cgrasp's own text).
set -euo pipefail
cgrasp=$1 stats=$2 plot=$3 work=$4 version=$5
rm -rf "$work" && mkdir -p "$work"
"$cgrasp" generate --count 2 --seed 3 --obstacles 1-2 --out "$work/scenes" >/dev/null
scenes=(--scene "$work/scenes/scene_000.yaml" --scene "$work/scenes/scene_001.yaml")
for shard in 0 1; do
  "$cgrasp" bench "${scenes[@]}" --planners GraspConnect,RRTConnect --runs 3 --time 2 \
    --shard "$shard/2" --log "$work/logs$shard" >/dev/null
done
head -1 "$work/logs0/scene_000.log" | grep -qxF "OMPL version $version"
/usr/bin/python3 "$stats" "$work"/logs0/*.log "$work"/logs1/*.log -d "$work/results.db" >/dev/null
/usr/bin/python3 - "$work/results.db" "$version" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
versions = {v for (v,) in db.execute("SELECT version FROM experiments")}
assert versions == {"OMPL " + sys.argv[2]}, versions  # what Planner Arena filters on
columns = {c[1] for c in db.execute("PRAGMA table_info(runs)")}
for needed in ("grasp_case", "collision_checks", "path_cost", "simplified_path_cost", "time", "solved"):
    assert needed in columns, needed
exp_columns = {c[1] for c in db.execute("PRAGMA table_info(experiments)")}
for needed in ("arm", "scene", "obstacles", "freegraspcases", "shard"):
    assert needed in exp_columns, needed
runs = db.execute("SELECT COUNT(*), SUM(solved), MIN(grasp_case), MAX(grasp_case) FROM runs").fetchone()
# 2 scenes x 2 planners x 3 runs, split 2 + 1 over the shards.
assert runs[0] == 12, runs
assert runs[1] == 12 and 1 <= runs[2] <= runs[3] <= 10, runs
assert {a for (a,) in db.execute("SELECT DISTINCT arm FROM experiments")} == {"octarm"}
print("benchmark database ok:", runs[0], "runs")
PY
/usr/bin/python3 "$plot" "$work/results.db" "$work/plots" >/dev/null
test -s "$work/plots/success.png" && test -s "$work/plots/time.png" && test -s "$work/plots/cost.png"
echo "1 passed, 0 failed"
