#!/usr/bin/env bash
# An MPI job of 2 ranks writes the files one process writes, byte for byte:
# a tune with its report, a sweep and a robustness run. A tune whose rank 1 is
# killed stops naming the rank and keeps every gathered evaluation in its
# checkpoint, from which one process resumes to the uninterrupted result; a
# run stopped early in one process resumes on 2 ranks to it as well.
# usage: same_files_test.sh TWBMR MPIEXEC SOURCE_DIR WORK_DIR
set -euo pipefail
twbmr=$1 mpiexec=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# CI runs as root, which Open MPI refuses unless told; 2 ranks may exceed the cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=("$mpiexec" --oversubscribe -np 2)
job=$src/tests/data/mpi_tune.yaml
fail() { echo "FAIL: $*" >&2; exit 1; }
same() {  # same DIR_A DIR_B FILE...
  local a=$1 b=$2; shift 2
  for f in "$@"; do cmp "$a/$f" "$b/$f" || fail "$a/$f and $b/$f differ"; done
}

echo "tune: 1 process x 2 threads, then 2 ranks x 1 thread"
# In folders of their own, under one name: the report quotes its --out.
mkdir a b
# Its short budget misses a requirement (exit 4): one process and two ranks alike.
tuned() { local status=0; "$@" >/dev/null 2>&1 || status=$?; [ "$status" -eq 0 ] || [ "$status" -eq 4 ] || fail "$* exited $status"; echo "$status"; }
one_status=$(cd a && tuned "$twbmr" tune "$job" --quiet --threads 2 --out tuned)
two_status=$(cd b && tuned "${mpi[@]}" "$twbmr" tune "$job" --quiet --threads 1 --out tuned)
[ "$one_status" = "$two_status" ] || fail "the tune exited $one_status in one process and $two_status on 2 ranks"
diff -r a/tuned b/tuned >/dev/null || fail "the 2-rank tune wrote other files: $(diff -rq a/tuned b/tuned)"
ln -s a/tuned one

echo "sweep: 3 points over 2 ranks"
sweep=(sweep "$src/tests/data/tune_small.yaml" --stage balancing --requirement overshoot_alpha --values 0.9,0.6,0.75 --quiet)
"$twbmr" "${sweep[@]}" --threads 1 --out sweep_one >sweep_one.txt
"${mpi[@]}" "$twbmr" "${sweep[@]}" --threads 1 --out sweep_two >sweep_two.txt
same sweep_one sweep_two sweep.csv
cmp sweep_one.txt sweep_two.txt || fail "the sweep printed other lines on 2 ranks"

echo "robustness: 60 samples over 2 ranks"
robust=(robustness "$src/tests/data/robust_small.yaml" --samples 60 --quiet)
# A third of its samples settle where 95 % are asked: the verdict is exit 1 on either.
one=0; "$twbmr" "${robust[@]}" --threads 2 --out robust_one >/dev/null 2>&1 || one=$?
two=0; "${mpi[@]}" "$twbmr" "${robust[@]}" --threads 1 --out robust_two >/dev/null 2>&1 || two=$?
[ "$one" -eq 1 ] && [ "$two" -eq 1 ] || fail "robustness exits 1 (a requirement not met) in one process and on 2 ranks; got $one and $two"
same robust_one robust_two samples.csv summary.csv report.md envelope_balance.csv envelope_track.csv

echo "a rank killed: the run stops naming it; the checkpoint resumes in one process"
"${mpi[@]}" "$twbmr" tune "$job" --quiet --threads 1 --out killed >killed.txt 2>&1 &
launcher=$!
for _ in $(seq 100); do  # until evaluations are on disk
  [ -f killed/checkpoint.csv ] && [ "$(wc -l <killed/checkpoint.csv)" -gt 500 ] && break
  sleep 0.1
done
rank1=$(pgrep -n -f -- "--out killed") || fail "no rank of the killed run found"
kill -KILL "$rank1"
status=0
wait "$launcher" || status=$?
[ "$status" -ne 0 ] || fail "the job whose rank died exited 0"
grep -q "rank 1" killed.txt || fail "the launcher did not name the dead rank: $(cat killed.txt)"
[ ! -f killed/gains.yaml ] || fail "a killed run wrote gains.yaml"
kept=$(($(wc -l <killed/checkpoint.csv) - 2))
[ "$kept" -gt 0 ] || fail "the killed run's checkpoint kept no evaluation"
"$twbmr" tune "$job" --quiet --threads 2 --resume killed >resumed.txt || [ $? -eq 4 ]
grep -q "replayed from the checkpoint" resumed.txt || fail "no evaluation was replayed"
same one killed gains.yaml history.csv checkpoint.csv
echo "  $kept evaluations kept and replayed"

echo "stopped in one process, resumed on 2 ranks"
status=0
"$twbmr" tune "$job" --quiet --threads 1 --stop-after 1500 --out cut >/dev/null || status=$?
[ "$status" -eq 130 ] || fail "--stop-after exited $status, not 130"
"${mpi[@]}" "$twbmr" tune "$job" --quiet --threads 1 --resume cut >/dev/null || [ $? -eq 4 ]
same one cut gains.yaml history.csv checkpoint.csv

echo "a command that does not use ranks is refused"
status=0
"${mpi[@]}" "$twbmr" simulate "$job" --out sim >refused.txt 2>&1 || status=$?
[ "$status" -eq 2 ] || fail "simulate under mpirun exited $status, not 2"
grep -q "runs in one process" refused.txt || fail "no reason given: $(cat refused.txt)"
[ ! -e sim ] || fail "the refused simulate wrote sim/"
echo "all equal"
