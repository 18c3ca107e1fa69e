#!/usr/bin/env bash
# tests/farm/slurm_farm_test.sh KAO: starts a one-node Slurm cluster on this host (its own munged,
# slurmctld and slurmd in a temp dir), renders demo frames through `tools/farm slurm-submit` as a
# job array, checks they match a local render pixel for pixel, and resubmits one chunk alone.
set -euo pipefail

[[ $# -eq 1 ]] || { echo "usage: $0 KAO_BINARY" >&2; exit 2; }
kao=$(readlink -f "$1")
repo=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")/../.." && pwd)
farm="$repo/tools/farm"
shot="$repo/scenes/demo/shot.json"
render_args="--samples 1 --resolution 96x54"
frames=(1 2 3 4 5 6)
started=$SECONDS

# slurmd runs jobs as their users, so the daemons need root: re-run under sudo when not root.
if ((EUID != 0)); then
    sudo -n true 2>/dev/null || { echo "slurm_farm_test: FAIL: needs root (or passwordless sudo) to run slurmd" >&2; exit 1; }
    exec sudo -n -E bash "$0" "$@"
fi

say() { echo "slurm_farm_test: $*"; }

tmp=$(mktemp -d /tmp/kao-slurm-test.XXXXXX)
declare -A daemon_pid=()  # name -> pid of the daemons this test started

# Prints the task logs, then the daemons', for a failure's reader.
dump_logs() {
    local f
    for f in "$tmp"/farm-logs/*.log "$tmp"/log/slurmd.* "$tmp"/log/slurmctld.* "$tmp"/log/munged.log; do
        [[ -s $f ]] || continue
        echo "----- $f (last 30 lines)" >&2
        tail -n 30 "$f" >&2
    done
}

fail() {
    echo "slurm_farm_test: FAIL: $*" >&2
    dump_logs
    exit 1
}

# Stops what this test started, newest first, then removes its files; keeps the exit code.
cleanup() {
    local rc=$? name pid i
    trap - EXIT
    if [[ -n ${daemon_pid[slurmctld]:-} ]]; then
        scancel --quiet --name=kao-farm-test 2>/dev/null || true
        for ((i = 0; i < 50; i++)); do  # up to 10 s for cancelled tasks to end
            [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
            sleep 0.2
        done
    fi
    for name in slurmd slurmctld munged; do
        pid=${daemon_pid[$name]:-}
        [[ -n $pid ]] || continue
        kill "$pid" 2>/dev/null || true
        for ((i = 0; i < 50; i++)); do  # up to 5 s to exit on SIGTERM
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.1
        done
        kill -KILL "$pid" 2>/dev/null || true
    done
    wait 2>/dev/null || true
    if [[ -z ${KAO_KEEP_TEST_DIR:-} ]]; then rm -rf "$tmp"; else say "kept $tmp (KAO_KEEP_TEST_DIR)"; fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM HUP  # so a CTest timeout's or a CI stop's SIGTERM still cleans up

# --- Slurm and MUNGE from Debian, when missing ------------------------------------------------

install_slurm() {
    local -a missing=()
    local p
    for p in slurmctld slurmd slurm-client munge; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    ((${#missing[@]})) || return 0
    say "installing slurm-wlm munge (missing: ${missing[*]})"
    # The packages' scripts would start system-wide daemons; a policy-rc.d of 101 stops that (as
    # in Docker images), removed again unless it was there before.
    local policy=/usr/sbin/policy-rc.d own_policy=0
    if [[ ! -e $policy ]]; then
        printf '#!/bin/sh\n# kao slurm_farm_test: no service starts during its apt-get install.\nexit 101\n' |
            cat >"$policy"
        chmod 755 "$policy"
        own_policy=1
    fi
    local -a apt=(env DEBIAN_FRONTEND=noninteractive apt-get -qq -y -o Dpkg::Use-Pty=0
        -o DPkg::Lock::Timeout=300)
    local ok=1
    if ! "${apt[@]}" install slurm-wlm munge >"$tmp/apt.log" 2>&1; then
        # A fresh machine has no package lists yet.
        "${apt[@]}" update >>"$tmp/apt.log" 2>&1 && "${apt[@]}" install slurm-wlm munge >>"$tmp/apt.log" 2>&1 || ok=0
    fi
    ((own_policy)) && rm -f "$policy"
    ((ok)) || { tail -n 30 "$tmp/apt.log" >&2; fail "apt-get install slurm-wlm munge failed"; }
}

# --- the cluster --------------------------------------------------------------------------------

# A TCP port nobody on this host listens on, from a range unlikely to be taken.
free_port() {
    local port
    for ((;;)); do
        port=$((20000 + RANDOM % 20000))
        ss -Hltn "sport = :$port" 2>/dev/null | grep -q . || { echo "$port"; return; }
    done
}

# wait_for SECONDS WHAT COMMAND...: runs COMMAND every 0.2 s until it succeeds; fails after SECONDS.
wait_for() {
    local seconds=$1 what=$2 i
    shift 2
    for ((i = 0; i < seconds * 5; i++)); do
        "$@" && return 0
        sleep 0.2
    done
    fail "timed out after ${seconds}s waiting for $what"
}

start_munge() {
    # The key in a private folder; the socket in one that clients can reach.
    mkdir -p "$tmp"/munge "$tmp"/munge-run "$tmp"/log
    chmod 755 "$tmp" "$tmp"/munge-run
    chmod 700 "$tmp"/munge
    dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
    chmod 400 "$tmp/munge/munge.key"
    munge_socket="$tmp/munge-run/munge.socket"
    # In the foreground munged logs to stderr.
    munged --foreground --key-file="$tmp/munge/munge.key" --socket="$munge_socket" \
        --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
        </dev/null >"$tmp/log/munged.log" 2>&1 &
    daemon_pid[munged]=$!
    wait_for 20 "munged to answer on $munge_socket" munge_works
}
munge_works() { munge -n --socket="$munge_socket" 2>/dev/null | unmunge --socket="$munge_socket" >/dev/null 2>&1; }

write_slurm_conf() {
    node=$(hostname -s)
    mkdir -p "$tmp"/slurm/state "$tmp"/slurm/spool
    export SLURM_CONF="$tmp/slurm/slurm.conf"
    # Own ports, so another cluster (or a second run of this test) on the host does not clash.
    local ctld_port slurmd_port
    ctld_port=$(free_port)
    slurmd_port=$(free_port)
    [[ $slurmd_port != "$ctld_port" ]] || slurmd_port=$((ctld_port + 1))
    # No cgroups anywhere (containers and VMs without them are common): processes are tracked by
    # their parents, tasks are not bound, no accounting database.
    cat >"$SLURM_CONF" <<EOF
# One-node Slurm cluster of kao's slurm_farm_test, in $tmp.
ClusterName=kaofarmtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
MpiDefault=none
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
StateSaveLocation=$tmp/slurm/state
SlurmdSpoolDir=$tmp/slurm/spool
SlurmctldPidFile=$tmp/slurm/slurmctld.pid
SlurmdPidFile=$tmp/slurm/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=256 State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start_slurm() {
    slurmctld -D -f "$SLURM_CONF" </dev/null >"$tmp/log/slurmctld.stderr" 2>&1 &
    daemon_pid[slurmctld]=$!
    wait_for 30 "slurmctld to answer (scontrol ping)" bash -c 'scontrol ping 2>/dev/null | grep -q UP'
    slurmd -D -N "$node" -f "$SLURM_CONF" </dev/null >"$tmp/log/slurmd.stderr" 2>&1 &
    daemon_pid[slurmd]=$!
    wait_for 60 "node $node to be idle (sinfo)" node_idle
}
node_idle() {
    local state
    kill -0 "${daemon_pid[slurmd]}" 2>/dev/null || fail "slurmd exited"
    kill -0 "${daemon_pid[slurmctld]}" 2>/dev/null || fail "slurmctld exited"
    state=$(sinfo -h -n "$node" -o %T 2>/dev/null) || return 1
    [[ $state == idle ]]
}

# --- the farm -----------------------------------------------------------------------------------

# Submits through tools/farm; prints the job id, checks that stdout held nothing else.
submit() {
    local out
    out=$("$farm" slurm-submit "$shot" --kao "$farm_kao" --job-name kao-farm-test --log-dir "$tmp/farm-logs" \
        --cpus 1 --render-args "$render_args --out $tmp/farm/demo.####.exr" "$@") ||
        fail "tools/farm slurm-submit $* exited $?"
    [[ $out =~ ^[0-9]+$ ]] || fail "tools/farm printed \"$out\" on stdout, expected only a job id"
    echo "$out"
}

# Waits until job ID leaves the queue, then checks every array task it ran completed with 0.
wait_job() {
    local id=$1 states
    wait_for 150 "job $id to finish (squeue)" job_gone "$id"
    # One "task I STATE EXIT:SIGNAL" per array task, from lines with ArrayTaskId=, JobState=, ExitCode=.
    states=$(scontrol -o show job "$id" 2>/dev/null |
        sed -E 's/.*ArrayTaskId=([0-9]+) .*JobState=([A-Z_]+) .*ExitCode=([0-9:]+).*/task \1 \2 \3/') || true
    [[ -n $states ]] || fail "scontrol knows no job $id"
    grep -qv ' COMPLETED 0:0$' <<<"$states" && fail "job $id did not complete: $(paste -sd, - <<<"$states")"
    return 0
}
job_gone() { [[ -z $(squeue -h -j "$1" -o %i 2>/dev/null) ]]; }

frame_file() { printf '%s/%s/demo.%04d.exr' "$tmp" "$1" "$2"; }

# Same pixels as the local render (idiff with zero tolerance); counts byte-identical files.
compare_frames() {
    local f same_bytes=0
    for f in "$@"; do
        [[ -f $(frame_file farm "$f") ]] || fail "frame $f did not land at $(frame_file farm "$f")"
        idiff -fail 0 -failpercent 0 -warn 0 "$(frame_file local "$f")" "$(frame_file farm "$f")" >"$tmp/idiff.txt" 2>&1 ||
            { cat "$tmp/idiff.txt" >&2; fail "frame $f from the farm differs from the local render"; }
        cmp -s "$(frame_file local "$f")" "$(frame_file farm "$f")" && same_bytes=$((same_bytes + 1))
    done
    say "frames $*: pixels identical to the local render; $same_bytes of $# files byte-identical"
}

# --- the test -----------------------------------------------------------------------------------

[[ -x $kao ]] || fail "no kao binary at $kao"
[[ -f $shot ]] || fail "no demo shot at $shot"

# The command line's refusals, before any daemon: bad ranges exit 2 with one line and no stdout.
for bad in "1-" "5-2" "1-9x0" "a-b" "1,3"; do
    rc=0
    "$farm" slurm-submit "$shot" --frames "$bad" --chunk 2 --kao "$kao" --log-dir "$tmp/farm-logs" \
        >"$tmp/out.txt" 2>"$tmp/err.txt" || rc=$?
    [[ $rc == 2 && ! -s $tmp/out.txt && $(wc -l <"$tmp/err.txt") == 1 ]] ||
        fail "--frames $bad: expected exit 2, one line on stderr, none on stdout; got $rc, $(cat "$tmp/err.txt")"
done
script=$("$farm" slurm-submit "$shot" --frames 1-10x3 --chunk 3 --kao "$kao" --log-dir "$tmp/farm-logs" --dry-run 2>/dev/null)
grep -qx 'chunks=( 1-7x3 10 )' <<<"$script" || fail "1-10x3 in chunks of 3: expected 1-7x3 and 10, got: $(grep chunks= <<<"$script")"

install_slurm

# kao without --resume yet (older builds): render through a wrapper that drops it.
farm_kao=$kao
resume=1
if ! "$kao" render --help 2>&1 | grep -q -- --resume; then
    resume=0
    farm_kao="$tmp/kao-without-resume"
    cat >"$farm_kao" <<EOF
#!/usr/bin/env bash
# Runs kao without --resume, which this build does not know yet.
args=()
for a in "\$@"; do [[ \$a == --resume ]] || args+=("\$a"); done
exec $(printf %q "$kao") "\${args[@]}"
EOF
    chmod +x "$farm_kao"
    say "NOTE: $kao has no --resume yet; tasks run it through a wrapper that drops it, resume is not checked"
fi

start_munge
write_slurm_conf
start_slurm
say "cluster up: node $node, $(nproc) CPUs, SLURM_CONF=$SLURM_CONF ($((SECONDS - started))s)"

# The reference: the same frames rendered here, in one process.
# shellcheck disable=SC2086  # render_args are words
"$kao" render "$shot" --frames 1-6 $render_args --out "$tmp/local/demo.####.exr" >"$tmp/log/local-render.log" 2>&1 ||
    { cat "$tmp/log/local-render.log" >&2; fail "local render failed"; }

job=$(submit --frames 1-6 --chunk 2)
say "submitted job array $job (frames 1-6, chunks of 2)"
wait_job "$job"
for i in 0 1 2; do
    [[ -s $tmp/farm-logs/kao-farm-test.${job}_$i.log ]] || fail "no log for task $i of job $job in $tmp/farm-logs"
done
compare_frames "${frames[@]}"

# A lost frame of chunk 1 (frames 3-4): resubmit that chunk alone.
rm "$(frame_file farm 3)"
kept_mtime=$(stat -c %y "$(frame_file farm 4)")
job2=$(submit --frames 1-6 --chunk 2 --only-chunk 1)
say "resubmitted chunk 1 as job $job2"
wait_job "$job2"
tasks=$(cd "$tmp/farm-logs" && ls "kao-farm-test.${job2}"_*.log)
[[ $tasks == "kao-farm-test.${job2}_1.log" ]] || fail "--only-chunk 1 ran tasks: $tasks"
compare_frames 3 4
if ((resume)); then
    [[ $(stat -c %y "$(frame_file farm 4)") == "$kept_mtime" ]] ||
        fail "frame 4 was rendered again though it was complete (--resume should skip it)"
    say "--resume: frame 3 rendered again, frame 4 left as it was"
else
    say "NOTE: --resume not checked (frame 4 was rendered again by the wrapper)"
fi

say "PASS in $((SECONDS - started))s"
