#!/usr/bin/env bash
# A single-node SLURM cluster on this machine, and the pipeline run through it.
#
#   sudo bash scripts/slurm-local.sh            # = install + start + run (quick paper pipeline)
#   bash scripts/slurm-local.sh install         # apt-get: slurm-wlm, slurmdbd, munge, mariadb-server
#   bash scripts/slurm-local.sh start           # write configs, start munged, mariadbd, slurmdbd,
#                                               # slurmctld, slurmd; register cluster/account/user
#   bash scripts/slurm-local.sh run [TARGET..]  # the same targets locally and through SLURM, in
#                                               # scratch copies; time both; compare results
#   bash scripts/slurm-local.sh status          # sinfo, squeue, recent sacct
#   bash scripts/slurm-local.sh stop            # stop the daemons this script started
#
# Every subcommand is idempotent and non-interactive. Needs root (apt-get, daemons, /etc/slurm).
# Opt-in: not part of .ci/run. See docs/cluster.md for what it writes and what was measured.
#
# Environment knobs (defaults in brackets):
#   SLURM_LOCAL_ACCOUNTING [slurmdbd]: slurmdbd = job accounting in MariaDB (the plugin's default
#       sacct status queries); none = no accounting daemons, jobs polled with squeue
#       (--slurm-status-command squeue) and submitted without an account
#   SLURM_LOCAL_CPUS [2]  SLURM_LOCAL_MEM_MB [4000]  SLURM_LOCAL_CLUSTER [nesrepro]
#   SLURM_LOCAL_ACCOUNT [nesrepro]  SLURM_LOCAL_PARTITION [local]
#   SLURM_LOCAL_WORKDIR [/tmp/nes-slurm-run]   (scratch copies and logs of `run`)
#   SLURM_LOCAL_PROFILE [profiles/slurm]  SLURM_LOCAL_WORKFLOW_PROFILE [profiles/slurm-quick]
#   SLURM_LOCAL_LOCAL_PROFILE [profiles/quick]  (the reference run)
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ACCOUNTING="${SLURM_LOCAL_ACCOUNTING:-slurmdbd}"
CPUS="${SLURM_LOCAL_CPUS:-2}"
MEM_MB="${SLURM_LOCAL_MEM_MB:-4000}"
CLUSTER="${SLURM_LOCAL_CLUSTER:-nesrepro}"
ACCOUNT="${SLURM_LOCAL_ACCOUNT:-nesrepro}"
PARTITION="${SLURM_LOCAL_PARTITION:-local}"
WORKDIR="${SLURM_LOCAL_WORKDIR:-/tmp/nes-slurm-run}"
SLURM_PROFILE="${SLURM_LOCAL_PROFILE:-profiles/slurm}"
WORKFLOW_PROFILE="${SLURM_LOCAL_WORKFLOW_PROFILE:-profiles/slurm-quick}"
LOCAL_PROFILE="${SLURM_LOCAL_LOCAL_PROFILE:-profiles/quick}"

NODE="$(hostname -s)"
ETC=/etc/slurm
STATE=/run/nes-slurm-local          # which daemons *this script* started (stop touches only those)
LOGDIR=/var/log/slurm
MARKER="# written by nes-repro scripts/slurm-local.sh"
DB_NAME=slurm_acct_db
DB_USER=slurm
DB_SOCK=/run/mysqld/mysqld.sock

log() { printf '[slurm-local %s] %s\n' "$(date -u +%H:%M:%S)" "$*" >&2; }
die() { log "ERROR: $*"; exit 1; }
case "$ACCOUNTING" in slurmdbd | none) ;; *) die "SLURM_LOCAL_ACCOUNTING=$ACCOUNTING: use slurmdbd or none" ;; esac
need_root() { [ "$(id -u)" -eq 0 ] || die "must run as root (apt-get, daemons, $ETC)"; }

# Wait up to $1 seconds for command "$2..." to succeed.
wait_for() {
    local t=$1
    shift
    for _ in $(seq 1 "$t"); do
        if "$@" >/dev/null 2>&1; then return 0; fi
        sleep 1
    done
    return 1
}

# ---------------------------------------------------------------------------------------------
cmd_install() {
    need_root
    local pkgs=(slurm-wlm slurmdbd munge mariadb-server mariadb-client)
    local missing=()
    for p in "${pkgs[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if [ ${#missing[@]} -eq 0 ]; then
        log "packages already installed: ${pkgs[*]}"
        return 0
    fi
    log "apt-get install ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q
    apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# ---------------------------------------------------------------------------------------------
# Refuse to overwrite a slurm config this script did not write (a real cluster's, say).
write_conf() {
    local path=$1 mode=$2 owner=$3 tmp
    if [ -e "$path" ] && ! grep -qF "$MARKER" "$path"; then
        die "$path exists and was not written by this script; move it away first"
    fi
    tmp="$(mktemp "$path.XXXX")"
    cat >"$tmp"
    chmod "$mode" "$tmp"
    chown "$owner" "$tmp"
    if [ -e "$path" ] && cmp -s "$tmp" "$path"; then
        rm -f "$tmp"
    else
        mv -f "$tmp" "$path"
        CONF_CHANGED=1
    fi
}
CONF_CHANGED=0

db_password() {
    # Reuse the password already in slurmdbd.conf so re-runs keep the database user working.
    if [ -f "$ETC/slurmdbd.conf" ] && grep -q '^StoragePass=' "$ETC/slurmdbd.conf"; then
        sed -n 's/^StoragePass=//p' "$ETC/slurmdbd.conf"
    else
        head -c 18 /dev/urandom | base64 | tr -dc 'A-Za-z0-9' | head -c 20
    fi
}

accounting_conf() {
    if [ "$ACCOUNTING" = slurmdbd ]; then
        cat <<EOF
# Job accounting through slurmdbd (MariaDB): what the executor plugin's sacct queries need.
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=30
# Store the plugin's --comment (rule name) so sacct can show which rule each job ran.
AccountingStoreFlags=job_comment
EOF
    else
        cat <<EOF
# No job accounting: sacct has nothing to ask; the plugin must poll squeue instead.
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
EOF
    fi
}

write_configs() {
    mkdir -p "$ETC" "$LOGDIR" /var/spool/slurmctld /var/spool/slurmd /run/slurm /run/slurmdbd
    chown slurm:slurm "$LOGDIR" /var/spool/slurmctld /run/slurm /run/slurmdbd
    local pass
    pass="$(db_password)"
    write_conf "$ETC/slurm.conf" 644 root:root <<EOF
$MARKER
# Single node, ${CPUS} CPUs, ${MEM_MB} MB: enough for the pipeline's one-thread jobs side by side.
ClusterName=$CLUSTER
SlurmctldHost=$NODE
SlurmUser=slurm
AuthType=auth/munge
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=/run/slurm/slurmctld.pid
SlurmdPidFile=/run/slurm/slurmd.pid
SlurmctldLogFile=$LOGDIR/slurmctld.log
SlurmdLogFile=$LOGDIR/slurmd.log
# No cgroup plugins: this machine may run in a container without a writable cgroup tree.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
# The executor plugin polls sacct; keep finished jobs in slurmctld long enough for squeue too.
MinJobAge=300
JobCompType=jobcomp/none
$(accounting_conf)
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=$PARTITION Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
    write_conf "$ETC/slurmdbd.conf" 600 slurm:slurm <<EOF
$MARKER
AuthType=auth/munge
DbdHost=localhost
SlurmUser=slurm
PidFile=/run/slurmdbd/slurmdbd.pid
LogFile=$LOGDIR/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=localhost
StoragePort=3306
StorageLoc=$DB_NAME
StorageUser=$DB_USER
StoragePass=$pass
EOF
    log "wrote $ETC/slurm.conf and $ETC/slurmdbd.conf (accounting: $ACCOUNTING; changed: $CONF_CHANGED)"
}

# pid of a running daemon from its pid file, or nothing
pid_of() {
    local f=$1 pid
    [ -f "$f" ] || return 1
    pid="$(cat "$f")"
    [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null && echo "$pid"
}

mark_started() { mkdir -p "$STATE" && echo "$2" >"$STATE/$1.pidfile"; }

start_munge() {
    if munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
        log "munged already running"
        return 0
    fi
    mkdir -p /run/munge /var/log/munge /var/lib/munge
    chown munge:munge /run/munge /var/log/munge /var/lib/munge
    chmod 0755 /run/munge
    [ -s /etc/munge/munge.key ] || die "/etc/munge/munge.key missing (reinstall munge)"
    runuser -u munge -- /usr/sbin/munged
    wait_for 10 sh -c 'munge -n | unmunge' || die "munged did not start"
    mark_started munged /run/munge/munged.pid
    log "munged started"
}

mysql_root() { mariadb --protocol=socket -S "$DB_SOCK" -u root "$@"; }

start_mariadb() {
    if mysql_root -e 'select 1' >/dev/null 2>&1; then
        log "mariadb already running"
    else
        mkdir -p /run/mysqld
        chown mysql:mysql /run/mysqld
        setsid /usr/sbin/mariadbd --user=mysql --datadir=/var/lib/mysql --socket="$DB_SOCK" \
            --pid-file=/run/mysqld/nes-slurm-mariadb.pid --bind-address=127.0.0.1 --port=3306 \
            --log-error="$LOGDIR/mariadb.log" </dev/null >/dev/null 2>&1 &
        wait_for 60 mysql_root -e 'select 1' || die "mariadbd did not start; see $LOGDIR/mariadb.log"
        mark_started mariadbd /run/mysqld/nes-slurm-mariadb.pid
        log "mariadbd started"
    fi
    local pass
    pass="$(sed -n 's/^StoragePass=//p' "$ETC/slurmdbd.conf")"
    # slurmdbd connects over TCP to localhost, which MariaDB matches as 'localhost' (socket) or
    # '127.0.0.1'; create both so either resolution works.
    mysql_root <<EOF
CREATE DATABASE IF NOT EXISTS $DB_NAME;
CREATE USER IF NOT EXISTS '$DB_USER'@'localhost' IDENTIFIED BY '$pass';
CREATE USER IF NOT EXISTS '$DB_USER'@'127.0.0.1' IDENTIFIED BY '$pass';
ALTER USER '$DB_USER'@'localhost' IDENTIFIED BY '$pass';
ALTER USER '$DB_USER'@'127.0.0.1' IDENTIFIED BY '$pass';
GRANT ALL ON $DB_NAME.* TO '$DB_USER'@'localhost';
GRANT ALL ON $DB_NAME.* TO '$DB_USER'@'127.0.0.1';
FLUSH PRIVILEGES;
EOF
}

start_slurmdbd() {
    if pid_of /run/slurmdbd/slurmdbd.pid >/dev/null; then
        log "slurmdbd already running"
    else
        /usr/sbin/slurmdbd
        mark_started slurmdbd /run/slurmdbd/slurmdbd.pid
        log "slurmdbd started"
    fi
    wait_for 60 sacctmgr -n list cluster || die "slurmdbd does not answer; see $LOGDIR/slurmdbd.log"
    if ! sacctmgr -n -P list cluster format=cluster | grep -qx "$CLUSTER"; then
        sacctmgr -i add cluster "$CLUSTER" >/dev/null
        log "registered cluster $CLUSTER"
    fi
}

start_slurm() {
    if [ "$CONF_CHANGED" = 1 ]; then
        # Plugin types (accounting, select) change only on a restart, not on reconfigure.
        stop_daemon slurmd
        stop_daemon slurmctld
    fi
    if pid_of /run/slurm/slurmctld.pid >/dev/null; then
        log "slurmctld already running; reconfiguring"
        scontrol reconfigure || true
    else
        /usr/sbin/slurmctld
        mark_started slurmctld /run/slurm/slurmctld.pid
        log "slurmctld started"
    fi
    wait_for 30 scontrol ping || die "slurmctld does not answer; see $LOGDIR/slurmctld.log"
    if pid_of /run/slurm/slurmd.pid >/dev/null; then
        log "slurmd already running"
    else
        /usr/sbin/slurmd
        mark_started slurmd /run/slurm/slurmd.pid
        log "slurmd started"
    fi
    # A node left DOWN/DRAIN by an earlier stop comes back once slurmd registers.
    wait_for 30 sh -c "sinfo -h -n $NODE -o %T | grep -Eq '^(idle|mixed|allocated)'" ||
        scontrol update nodename="$NODE" state=resume 2>/dev/null || true
    wait_for 30 sh -c "sinfo -h -n $NODE -o %T | grep -Eq '^(idle|mixed|allocated)'" ||
        die "node $NODE not idle: $(sinfo -h -n "$NODE" -o '%T %E')"
}

register_account() {
    local user
    user="$(id -un)"
    if ! sacctmgr -n -P list account format=account | grep -qx "$ACCOUNT"; then
        sacctmgr -i add account "$ACCOUNT" cluster="$CLUSTER" description="nes-repro" >/dev/null
        log "added account $ACCOUNT"
    fi
    if ! sacctmgr -n -P list assoc user="$user" format=account | grep -qx "$ACCOUNT"; then
        sacctmgr -i add user "$user" account="$ACCOUNT" cluster="$CLUSTER" >/dev/null
        log "added user $user to account $ACCOUNT"
    fi
}

smoke_test() {
    local id acct=()
    [ "$ACCOUNTING" = slurmdbd ] && acct=(-A "$ACCOUNT")
    id="$(sbatch --parsable "${acct[@]}" -p "$PARTITION" -n 1 --mem=100 -t 1 -J nes-slurm-smoke \
        -o /dev/null --wrap 'hostname')"
    if [ "$ACCOUNTING" = slurmdbd ]; then
        wait_for 60 sh -c "sacct -n -X -P -j $id -o State | grep -qx COMPLETED" ||
            die "smoke job $id not COMPLETED in sacct: $(sacct -n -X -P -j "$id" -o State)"
        log "smoke job $id: sacct says COMPLETED"
    else
        wait_for 60 sh -c "squeue -h --states=all -j $id -o %T | grep -qx COMPLETED" ||
            die "smoke job $id not COMPLETED in squeue: $(squeue -h --states=all -j "$id" -o %T)"
        log "smoke job $id: squeue says COMPLETED"
    fi
}

cmd_start() {
    need_root
    command -v slurmctld >/dev/null || die "slurm not installed: run '$0 install'"
    write_configs
    start_munge
    if [ "$ACCOUNTING" = slurmdbd ]; then
        start_mariadb
        start_slurmdbd
    fi
    start_slurm
    if [ "$ACCOUNTING" = slurmdbd ]; then register_account; fi
    smoke_test
    sinfo
}

# ---------------------------------------------------------------------------------------------
# Stop one daemon, only if this script started it (its pid file is recorded under $STATE).
stop_daemon() {
    local name=$1 f="$STATE/$1.pidfile" pid
    [ -f "$f" ] || return 0
    if pid="$(pid_of "$(cat "$f")")"; then
        kill -TERM "$pid"
        for _ in $(seq 1 30); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 1
        done
        if kill -0 "$pid" 2>/dev/null; then
            log "$name ($pid) still running after 30 s; sending KILL"
            kill -KILL "$pid" || true
        fi
        log "stopped $name ($pid)"
    fi
    rm -f "$f"
}

cmd_stop() {
    need_root
    local name
    # Reverse start order.
    for name in slurmd slurmctld slurmdbd mariadbd munged; do
        stop_daemon "$name"
    done
    log "stopped (configs in $ETC and the accounting database kept; a later start reuses them)"
}

cmd_status() {
    sinfo || true
    squeue || true
    sacct -X -o JobID,JobName%30,State,Elapsed,ExitCode -S now-1hour 2>/dev/null | tail -40 || true
}

# ---------------------------------------------------------------------------------------------
# A clean copy of the repository's tracked + untracked-but-not-ignored files.
copy_repo() {
    local dst=$1
    rm -rf "$dst"
    mkdir -p "$dst"
    git -C "$REPO" ls-files -co --exclude-standard -z | (cd "$REPO" && xargs -0 cp --parents -t "$dst")
    # Outputs of someone's earlier run are not part of the experiment.
    rm -rf "$dst/results" "$dst/figures" "$dst/build" "$dst/.snakemake"
    git -C "$REPO" rev-parse HEAD >"$dst/.source_commit" 2>/dev/null || true
}

# Where the SLURM time went: rule run time (Snakemake benchmark files, same in both runs) against
# the SLURM jobs' elapsed time (sacct), whose difference is the per-job start-up overhead.
job_seconds() {
    python3 - "$1" <<'PY'
import csv, sys
from pathlib import Path

w = Path(sys.argv[1])

def bench(tree):
    return sum(float(next(csv.DictReader(f.open(), delimiter="\t"))["s"])
               for f in (w / tree / "benchmarks").rglob("*.tsv"))

def hms(t):
    parts = [float(x) for x in t.split("-")[-1].split(":")]
    days = int(t.split("-")[0]) if "-" in t else 0
    return days * 86400 + sum(v * 60 ** i for i, v in enumerate(reversed(parts)))

rows = list(csv.DictReader((w / "sacct.txt").open(), delimiter="|"))
el = sum(hms(r["Elapsed"]) for r in rows)
print(f"rule run time (benchmark files): local {bench('local'):.1f} s, SLURM {bench('slurm'):.1f} s")
print(f"SLURM job elapsed (sacct), summed over {len(rows)} jobs: {el:.0f} s")
PY
}

# Files scripts/compare_results.py does not cover (figure data CSVs, ...): byte for byte.
compare_other() {
    local a=$1 b=$2 la lb f n=0 bad=0
    la="$(cd "$a" && find results figures -type f ! -name '*.nc' ! -name '*.json' ! -name '*.pdf' | sort)"
    lb="$(cd "$b" && find results figures -type f ! -name '*.nc' ! -name '*.json' ! -name '*.pdf' | sort)"
    if [ "$la" != "$lb" ]; then
        echo "other files: different file sets:"
        diff <(echo "$la") <(echo "$lb") || true
        bad=1
    fi
    for f in $la; do
        n=$((n + 1))
        [ -f "$b/$f" ] && cmp -s "$a/$f" "$b/$f" || {
            echo "$f: bytes differ"
            bad=1
        }
    done
    echo "compared $n other files (CSV tables etc.) byte for byte: $([ $bad = 0 ] && echo identical || echo DIFFERENT)"
    return $bad
}

QUICK_OUT=build/quick

compare() {
    local a=$1 b=$2 rc=0
    [ -f "$a/scripts/compare_results.py" ] || die "scripts/compare_results.py missing in the copy"
    # the quick profile writes under its output root (config/quick.yaml: output_root)
    python3 "$a/scripts/compare_results.py" "$a/$QUICK_OUT" "$b/$QUICK_OUT" || rc=1
    compare_other "$a/$QUICK_OUT" "$b/$QUICK_OUT" || rc=1
    return $rc
}

cmd_run() {
    local targets=("$@")
    command -v snakemake >/dev/null || die "snakemake not on PATH (pip install -e .)"
    scontrol ping >/dev/null 2>&1 || die "slurmctld not running: run '$0 start'"
    mkdir -p "$WORKDIR"
    local base="$WORKDIR/base" t0 t1 t2 t3
    log "copying $REPO -> $WORKDIR/{local,slurm}"
    copy_repo "$base"
    rm -rf "$WORKDIR/local" "$WORKDIR/slurm"
    cp -a "$base" "$WORKDIR/local"
    cp -a "$base" "$WORKDIR/slurm"
    export NUMBA_NUM_THREADS=1
    # Other work on the machine slows both runs; record it next to the timings.
    local load0
    load0="$(cut -d' ' -f1-3 /proc/loadavg)"

    log "local run: snakemake --profile $LOCAL_PROFILE ${targets[*]}"
    t0=$(date +%s.%N)
    (cd "$WORKDIR/local" && PYTHONPATH="$WORKDIR/local/src" \
        snakemake --profile "$LOCAL_PROFILE" "${targets[@]}") >"$WORKDIR/local.log" 2>&1 ||
        die "local run failed: see $WORKDIR/local.log"
    t1=$(date +%s.%N)

    local extra=()
    if [ "$ACCOUNTING" = none ]; then
        # No accounting: poll squeue (finished jobs stay visible for MinJobAge = 300 s) and submit
        # without an account (the plugin would try to validate one with sacctmgr/sshare).
        extra=(--slurm-status-command squeue
            --default-resources "slurm_partition=$PARTITION" runtime=30 mem_mb=1500 cpus_per_task=1)
    fi
    log "SLURM run: snakemake --profile $SLURM_PROFILE --workflow-profile $WORKFLOW_PROFILE ${extra[*]} ${targets[*]}"
    t2=$(date +%s.%N)
    (cd "$WORKDIR/slurm" && PYTHONPATH="$WORKDIR/slurm/src" \
        snakemake "${targets[@]}" --profile "$SLURM_PROFILE" --workflow-profile "$WORKFLOW_PROFILE" \
            "${extra[@]}") \
        >"$WORKDIR/slurm.log" 2>&1 || die "SLURM run failed: see $WORKDIR/slurm.log"
    t3=$(date +%s.%N)

    local run_id n_sub
    run_id="$(sed -n 's/.*SLURM run ID: //p' "$WORKDIR/slurm.log" | head -1)"
    n_sub="$(grep -c 'with SLURM jobid' "$WORKDIR/slurm.log" || true)"
    {
        echo "targets: ${targets[*]:-(default)}; accounting: $ACCOUNTING"
        echo "load average before / after: $load0 / $(cut -d' ' -f1-3 /proc/loadavg)"
        echo "source commit: $(cat "$base/.source_commit" 2>/dev/null)"
        awk -v a="$t0" -v b="$t1" 'BEGIN { printf "local wall time: %.1f s\n", b - a }'
        awk -v a="$t2" -v b="$t3" 'BEGIN { printf "SLURM wall time: %.1f s\n", b - a }'
        echo "SLURM run ID: $run_id; jobs submitted: $n_sub"
        if [ "$ACCOUNTING" = slurmdbd ]; then
            echo "job states in sacct:"
            sacct -n -X -P --name "$run_id" -S now-1day -o State 2>/dev/null | sort | uniq -c
        fi
    } | tee "$WORKDIR/summary.txt"
    if [ "$ACCOUNTING" = slurmdbd ]; then
        sacct -X -P --name "$run_id" -S now-1day -o JobID,Comment,State,Submit,Start,End,Elapsed,NodeList \
            >"$WORKDIR/sacct.txt" 2>/dev/null || true
        job_seconds "$WORKDIR" | tee -a "$WORKDIR/summary.txt"
    fi
    log "comparing $WORKDIR/local and $WORKDIR/slurm"
    compare "$WORKDIR/local" "$WORKDIR/slurm" | tee -a "$WORKDIR/summary.txt"
}

# ---------------------------------------------------------------------------------------------
main() {
    local sub="${1:-all}"
    [ $# -gt 0 ] && shift
    case "$sub" in
        install) cmd_install ;;
        start) cmd_start ;;
        stop) cmd_stop ;;
        status) cmd_status ;;
        run) cmd_run "$@" ;;
        all) cmd_install && cmd_start && cmd_run "$@" ;;
        -h | --help | help) sed -n '2,22p' "${BASH_SOURCE[0]}" ;;
        *) die "unknown subcommand '$sub' (install|start|run|status|stop)" ;;
    esac
}

main "$@"
