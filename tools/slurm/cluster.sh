#!/usr/bin/env bash
# cluster.sh — a real single-node Slurm cluster (Debian's slurmctld + slurmd + munge) on
# loopback, with everything (config, munge key and socket, state, spool, logs, pid files)
# under one STATE_DIR, for running faultline campaigns as job arrays and for the suite's tests.
#
# Usage:
#   tools/slurm/cluster.sh start  STATE_DIR   bring the cluster up and wait until the node is idle;
#                                             prints ONLY `export SLURM_CONF=STATE_DIR/slurm.conf`
#                                             on stdout (progress goes to stderr), so a caller does
#                                               eval "$(tools/slurm/cluster.sh start "$dir")"
#                                             The same line is in STATE_DIR/env.sh.
#   tools/slurm/cluster.sh stop   STATE_DIR [--clean]
#                                             cancel this cluster's jobs, end its daemons (and any
#                                             left-over slurmstepd with its job processes) by the
#                                             process ids recorded at start, wait for them to exit;
#                                             --clean then removes STATE_DIR.
#   tools/slurm/cluster.sh status STATE_DIR   print each daemon's pid/state and the node state.
#
#   Every Slurm client command (sbatch, squeue, sinfo, scontrol, scancel) must see
#   SLURM_CONF=STATE_DIR/slurm.conf; without it they read /etc/slurm/slurm.conf, which is not ours.
#
# Behaviour:
#   - start is idempotent: when all three daemons of STATE_DIR already run it says so, prints the
#     export line and exits 0; a half-running cluster (one daemon died) is stopped and restarted.
#     Each start regenerates slurm.conf (ports may change) and starts the daemons with -c (no job
#     state is recovered from an earlier run).
#   - stop when nothing runs is fine (exit 0). Processes are identified by the pid files in
#     STATE_DIR *and* an environment marker (FAULTLINE_SLURM_STATE_DIR=STATE_DIR) the daemons are
#     started with, so a reused pid or another cluster on the machine is never touched. Nothing is
#     ever killed by name.
#   - munged runs with its own key (created with mungekey), socket, pid, log and seed files under
#     STATE_DIR/munge; the system /etc/munge and /run/munge are not used (a system munged, if one
#     runs, is left alone). slurm.conf points Slurm at that socket with AuthInfo=socket=...
#     munged insists that every directory above its socket is searchable by all (o+x): start
#     does `chmod a+x STATE_DIR` and fails with a clear message when a parent is not (mktemp -d
#     makes 0700 dirs: chmod 0711 such a parent). The socket path must stay under 100 characters,
#     so keep STATE_DIR short (e.g. under /tmp).
#   - Ports: SlurmctldPort 6817 and SlurmdPort 6818 when free, else the next free ports above them
#     (checked with `ss`); FAULTLINE_SLURMCTLD_PORT / FAULTLINE_SLURMD_PORT force a port.
#     All traffic is addressed to 127.0.0.1 (SlurmctldHost=localhost(127.0.0.1),
#     NodeAddr=127.0.0.1). Note: Slurm has no bind-address setting, so the daemons listen on all
#     addresses of the machine; nothing is ever sent anywhere but loopback.
#   - Node: NodeName=localhost with CPUs/sockets/cores/threads/RealMemory from `slurmd -C`
#     (fallback nproc and /proc/meminfo); partition `debug` (default), select/cons_tres with
#     CR_CPU, proctrack/linuxproc, task/none (no cgroups), no accounting (no slurmdbd: sacct does
#     not work, detect failed array tasks from their own output, see array_task.sh).
#   - Must run as root (slurmd launches jobs as their owner; SlurmUser=root).
#   - Daemon output: STATE_DIR/log/{slurmctld,slurmd}.log, STATE_DIR/munge/munged.log, and what a
#     daemon printed before its log opened in STATE_DIR/log/*.out.
#   - Jobs: use tools/slurm/array_task.sh as the batch script: it writes a .done marker per
#     successful array task, lists the indices to resubmit, and waits for a job (bounded).
#   - Two clusters can run side by side (different STATE_DIRs get different free ports), but two
#     *starts* racing at the same instant may pick the same port; serialise starts (the ctest
#     test has RESOURCE_LOCK faultline_slurm_cluster).
#   - FAULTLINE_SLURM_START_TIMEOUT (seconds, default 60) bounds the wait for an idle node;
#     every other wait is bounded too (see the *_TIMEOUT values below).
#
# Exit codes:
#   0  success (start: running and idle; stop: nothing of STATE_DIR runs any more;
#      status: all three daemons run and the node is up)
#   1  failure (a daemon did not start, the node did not become idle in time, a process would not
#      exit; the daemons' log tails are printed on stderr)
#   2  usage error (bad command or arguments, STATE_DIR unusable, no free port)
#   3  status only: not running (no daemon of STATE_DIR runs); status exits 1 when partly running
#   4  prerequisites missing (Slurm/munge binaries not installed, not root)
set -euo pipefail

readonly MARKER_VAR=FAULTLINE_SLURM_STATE_DIR
readonly START_TIMEOUT=${FAULTLINE_SLURM_START_TIMEOUT:-60}
readonly MUNGE_TIMEOUT=15   # seconds for munged to come up and answer
readonly PIDFILE_TIMEOUT=20 # seconds for a slurm daemon to write its pid file
readonly TERM_TIMEOUT=15    # seconds between SIGTERM and SIGKILL for a daemon
readonly JOB_TERM_TIMEOUT=5 # the same for left-over slurmstepd and job processes
readonly KILL_TIMEOUT=5     # seconds after SIGKILL before giving up
readonly CANCEL_TIMEOUT=15  # seconds for cancelled jobs to leave the queue
readonly CLIENT_TIMEOUT=10  # seconds for any one Slurm client command

log() { echo "cluster.sh: $*" >&2; }
die() {
  local code=$1
  shift
  echo "cluster.sh: error: $*" >&2
  exit "$code"
}
usage() {
  sed -n '2,/^set -euo/p' "$0" | sed -e '/^set -euo/d' -e 's/^# \{0,1\}//' >&2
  exit 2
}

# ---- paths ------------------------------------------------------------------------------------
set_paths() {
  STATE=$1
  CONF=$STATE/slurm.conf
  MUNGE_DIR=$STATE/munge
  MUNGE_KEY=$MUNGE_DIR/munge.key
  MUNGE_SOCKET=$MUNGE_DIR/munge.socket
  MUNGE_PID=$MUNGE_DIR/munged.pid
  MUNGE_LOG=$MUNGE_DIR/munged.log
  MUNGE_SEED=$MUNGE_DIR/munged.seed
  RUN_DIR=$STATE/run
  LOG_DIR=$STATE/log
  CTLD_PID=$RUN_DIR/slurmctld.pid
  SLURMD_PID=$RUN_DIR/slurmd.pid
  CTLD_LOG=$LOG_DIR/slurmctld.log
  SLURMD_LOG=$LOG_DIR/slurmd.log
  STAMP=$STATE/.faultline-slurm-cluster
  export SLURM_CONF=$CONF
}

# STATE_DIR as an absolute path, without creating it (stop/status must not create it).
abs_path() {
  realpath -m -- "$1" || die 2 "cannot resolve STATE_DIR '$1'"
}

# ---- processes --------------------------------------------------------------------------------
# proc_field PID N: field N (1-based, counted after the "(comm)" field) of /proc/PID/stat:
# 1 = state, 2 = ppid. Uses builtins only (this runs for every process on the machine).
proc_field() {
  local line
  local -a f
  { IFS= read -r line <"/proc/$1/stat"; } 2>/dev/null || return 1
  read -r -a f <<<"${line##*) }"
  printf '%s\n' "${f[$(($2 - 1))]:-}"
}

# True when PID is alive (not a zombie; PID 1 here may not reap).
alive() {
  local state
  state=$(proc_field "$1" 1) || return 1
  [[ -n $state && $state != Z && $state != X ]]
}

# True when PID is alive and carries our environment marker (guards against reused pids).
pid_is_ours() {
  local pid=$1
  [[ $pid =~ ^[0-9]+$ ]] || return 1
  alive "$pid" || return 1
  grep -qzxF -- "$MARKER_VAR=$STATE" "/proc/$pid/environ" 2>/dev/null
}

# The pid recorded in FILE if that process is alive and ours, else nothing.
live_pid() {
  local file=$1 pid
  [[ -r $file ]] || return 0
  pid=$(head -n1 "$file" 2>/dev/null | tr -dc '0-9')
  if [[ -n $pid ]] && pid_is_ours "$pid"; then
    printf '%s\n' "$pid"
  fi
}

# our_processes [EXCLUDED_PID...]: every live process carrying our marker (daemons, slurmscriptd,
# slurmstepd) and all of their descendants, leaving out the excluded pids and their descendants.
our_processes() {
  local -A parent_of=() seen=() excluded=()
  local -a marked=() roots=() f
  local d pid line changed=1
  for pid in "$@"; do excluded[$pid]=1; done
  while IFS= read -r d; do
    pid=${d#/proc/}
    pid=${pid%/environ}
    alive "$pid" && marked+=("$pid")
  done < <(grep -lzxF -- "$MARKER_VAR=$STATE" /proc/[0-9]*/environ 2>/dev/null || true)
  ((${#marked[@]})) || return 0
  for d in /proc/[0-9]*; do
    pid=${d#/proc/}
    { IFS= read -r line <"$d/stat"; } 2>/dev/null || continue
    read -r -a f <<<"${line##*) }"
    [[ ${f[0]:-Z} != Z ]] && parent_of[$pid]=${f[1]:-0}
  done
  for pid in "${marked[@]}"; do
    [[ -n ${excluded[$pid]:-} || -n ${excluded[${parent_of[$pid]:-0}]:-} ]] || roots+=("$pid")
  done
  ((${#roots[@]})) || return 0
  for pid in "${roots[@]}"; do seen[$pid]=1; done
  for d in /proc/[0-9]*; do
    pid=${d#/proc/}
    { IFS= read -r line <"$d/stat"; } 2>/dev/null || continue
    read -r -a f <<<"${line##*) }"
    [[ ${f[0]:-Z} != Z ]] && parent_of[$pid]=${f[1]:-0}
  done
  while ((changed)); do
    changed=0
    for pid in "${!parent_of[@]}"; do
      if [[ -z ${seen[$pid]:-} && -n ${seen[${parent_of[$pid]}]:-} ]]; then
        seen[$pid]=1
        changed=1
      fi
    done
  done
  for pid in "${!seen[@]}"; do
    [[ $pid == "$$" || $pid == "$BASHPID" ]] || printf '%s\n' "$pid"
  done
}

# term_and_wait WHAT SECONDS PID...: SIGTERM, wait up to SECONDS, then SIGKILL, wait KILL_TIMEOUT.
term_and_wait() {
  local what=$1 grace=$2 pid deadline
  local -a left=() still=()
  shift 2
  (($#)) || return 0
  kill -TERM "$@" 2>/dev/null || true
  deadline=$((SECONDS + grace))
  while ((SECONDS < deadline)); do
    left=()
    for pid in "$@"; do if alive "$pid"; then left+=("$pid"); fi; done
    ((${#left[@]})) || return 0
    sleep 0.2
  done
  log "$what (pid ${left[*]}) still running ${grace}s after SIGTERM; sending SIGKILL"
  kill -KILL "${left[@]}" 2>/dev/null || true
  deadline=$((SECONDS + KILL_TIMEOUT))
  while ((SECONDS < deadline)); do
    still=()
    for pid in "${left[@]}"; do if alive "$pid"; then still+=("$pid"); fi; done
    ((${#still[@]})) || return 0
    sleep 0.2
  done
  log "$what (pid ${still[*]}) did not exit even after SIGKILL"
  return 1
}

# ---- diagnostics ------------------------------------------------------------------------------
show_logs() {
  local f
  for f in "$MUNGE_LOG" "$LOG_DIR/munged.out" "$CTLD_LOG" "$LOG_DIR/slurmctld.out" \
    "$SLURMD_LOG" "$LOG_DIR/slurmd.out"; do
    if [[ -s $f ]]; then
      echo "----- last lines of $f -----" >&2
      tail -n 25 "$f" >&2 || true
    fi
  done
  echo "----- end of logs -----" >&2
}

# fail_start MESSAGE: print the logs, stop what was started, exit 1.
fail_start() {
  echo "cluster.sh: error: $*" >&2
  show_logs
  log "stopping what was started"
  do_stop || true
  exit 1
}

# ---- ports ------------------------------------------------------------------------------------
port_in_use() {
  local port=$1
  if command -v ss >/dev/null; then
    [[ -n $(ss -Htan exclude time-wait "( sport = :$port )" 2>/dev/null) ]]
  else
    # Fallback: something answers on loopback.
    timeout 2 bash -c "exec 3<>/dev/tcp/127.0.0.1/$port" 2>/dev/null
  fi
}

# pick_port FORCED DEFAULT AVOID: FORCED if set (must be free), else the first free port >= DEFAULT.
pick_port() {
  local forced=$1 port=$2 avoid=$3 tries=0
  if [[ -n $forced ]]; then
    [[ $forced =~ ^[0-9]+$ ]] || die 2 "port '$forced' is not a number"
    port_in_use "$forced" && die 2 "forced port $forced is already in use on this machine"
    printf '%s\n' "$forced"
    return
  fi
  while port_in_use "$port" || [[ $port == "$avoid" ]]; do
    port=$((port + 2))
    tries=$((tries + 1))
    ((tries < 200)) || die 2 "no free port found from $2 upwards (tried 200)"
  done
  printf '%s\n' "$port"
}

# ---- node hardware ----------------------------------------------------------------------------
node_hardware() {
  local line cpus mem
  line=$(env -u SLURM_CONF timeout "$CLIENT_TIMEOUT" slurmd -C 2>/dev/null | head -n1) || line=
  if [[ $line =~ CPUs=([0-9]+)\ Boards=([0-9]+)\ SocketsPerBoard=([0-9]+)\ CoresPerSocket=([0-9]+)\ ThreadsPerCore=([0-9]+)\ RealMemory=([0-9]+) ]]; then
    printf 'CPUs=%s Boards=%s SocketsPerBoard=%s CoresPerSocket=%s ThreadsPerCore=%s RealMemory=%s\n' \
      "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]}" "${BASH_REMATCH[3]}" "${BASH_REMATCH[4]}" \
      "${BASH_REMATCH[5]}" "${BASH_REMATCH[6]}"
    return
  fi
  log "could not parse 'slurmd -C' ('$line'); using nproc and /proc/meminfo"
  cpus=$(nproc)
  mem=$(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo)
  printf 'CPUs=%s RealMemory=%s\n' "$cpus" "$mem"
}

write_conf() {
  local ctld_port=$1 slurmd_port=$2 hw=$3 tmp=$CONF.tmp
  cat >"$tmp" <<EOF
# Generated by tools/slurm/cluster.sh on $(date -u +%Y-%m-%dT%H:%M:%SZ); regenerated at each start.
ClusterName=faultline
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
SlurmdParameters=config_overrides
StateSaveLocation=$STATE/state
SlurmdSpoolDir=$STATE/spool
SlurmctldPidFile=$CTLD_PID
SlurmdPidFile=$SLURMD_PID
SlurmctldLogFile=$CTLD_LOG
SlurmdLogFile=$SLURMD_LOG
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$STATE/plugstack.conf
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=300
KillWait=5
InactiveLimit=0
SlurmctldTimeout=30
SlurmdTimeout=60
MessageTimeout=10
MaxArraySize=100001
MaxJobCount=200000
NodeName=localhost NodeAddr=127.0.0.1 NodeHostname=localhost $hw State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  mv -f "$tmp" "$CONF"
  : >"$STATE/plugstack.conf"
}

# ---- status helpers ---------------------------------------------------------------------------
node_state() {
  timeout "$CLIENT_TIMEOUT" sinfo -h -N -n localhost -o %T 2>/dev/null | head -n1 || true
}

daemon_pids() {
  MUNGED=$(live_pid "$MUNGE_PID")
  CTLD=$(live_pid "$CTLD_PID")
  SLURMD=$(live_pid "$SLURMD_PID")
}

# ---- commands ---------------------------------------------------------------------------------
check_prereqs() {
  local missing=() b
  for b in munged mungekey munge unmunge slurmctld slurmd sinfo sbatch squeue scontrol scancel; do
    command -v "$b" >/dev/null || missing+=("$b")
  done
  ((${#missing[@]} == 0)) || die 4 "missing programs: ${missing[*]} (install Debian packages: slurmctld slurmd slurm-client munge)"
  [[ $(id -u) -eq 0 ]] || die 4 "must run as root (slurmd launches jobs as their owners; SlurmUser=root)"
}

do_start() {
  check_prereqs
  [[ $STATE != / ]] || die 2 "STATE_DIR must not be /"
  # munge's socket path must fit in sun_path (108 bytes).
  ((${#MUNGE_SOCKET} < 100)) || die 2 "STATE_DIR path too long for a unix socket: $MUNGE_SOCKET (${#MUNGE_SOCKET} chars, max 99)"

  daemon_pids
  if [[ -n $MUNGED && -n $CTLD && -n $SLURMD ]]; then
    log "already running for $STATE (munged $MUNGED, slurmctld $CTLD, slurmd $SLURMD; node $(node_state))"
    printf 'export SLURM_CONF=%q\n' "$CONF"
    return 0
  fi
  if [[ -n $MUNGED || -n $CTLD || -n $SLURMD ]]; then
    log "partly running for $STATE (munged '${MUNGED}', slurmctld '${CTLD}', slurmd '${SLURMD}'); stopping it before a fresh start"
    do_stop || die 1 "could not stop the partly running cluster in $STATE"
  fi

  mkdir -p "$STATE" || die 2 "cannot create STATE_DIR $STATE"
  [[ -w $STATE ]] || die 2 "STATE_DIR $STATE is not writable"
  : >"$STAMP"
  # munged refuses a socket directory writable by group/other, and wants every directory on the
  # socket's path searchable (x) by all; the key file itself is 0600.
  mkdir -p "$MUNGE_DIR" "$RUN_DIR" "$LOG_DIR" "$STATE/state" "$STATE/spool"
  chmod a+x "$STATE"
  chmod 0711 "$MUNGE_DIR"
  local d=$STATE
  while [[ $d != / && -n $d ]]; do
    d=${d%/*}
    [[ -n $d ]] || d=/
    # -perm -o+x: searchable by others
    [[ -n $(find "$d" -maxdepth 0 -perm -o+x 2>/dev/null) ]] ||
      die 2 "munged needs every directory above its socket searchable by all, but $d is not (chmod o+x it, or use another STATE_DIR)"
  done
  chmod 0700 "$RUN_DIR" "$STATE/state"
  chmod 0755 "$LOG_DIR" "$STATE/spool"
  rm -f "$MUNGE_PID" "$CTLD_PID" "$SLURMD_PID" "$MUNGE_SOCKET" "$MUNGE_SOCKET.lock"

  # -- config (before any daemon starts, so a bad port leaves nothing running) --
  local ctld_port slurmd_port hw
  ctld_port=$(pick_port "${FAULTLINE_SLURMCTLD_PORT:-}" 6817 "")
  slurmd_port=$(pick_port "${FAULTLINE_SLURMD_PORT:-}" 6818 "$ctld_port")
  [[ $ctld_port != "$slurmd_port" ]] || die 2 "slurmctld and slurmd ports must differ ($ctld_port)"
  hw=$(node_hardware)
  write_conf "$ctld_port" "$slurmd_port" "$hw"
  log "config $CONF (slurmctld 127.0.0.1:$ctld_port, slurmd 127.0.0.1:$slurmd_port, node $hw)"

  # -- munged --
  if [[ ! -s $MUNGE_KEY ]]; then
    mungekey --create --keyfile="$MUNGE_KEY" >/dev/null 2>"$LOG_DIR/mungekey.out" ||
      fail_start "mungekey could not create $MUNGE_KEY: $(cat "$LOG_DIR/mungekey.out")"
  fi
  chmod 0600 "$MUNGE_KEY"
  log "starting munged (socket $MUNGE_SOCKET)"
  env "$MARKER_VAR=$STATE" munged --socket="$MUNGE_SOCKET" --key-file="$MUNGE_KEY" \
    --pid-file="$MUNGE_PID" --log-file="$MUNGE_LOG" --seed-file="$MUNGE_SEED" \
    </dev/null >"$LOG_DIR/munged.out" 2>&1 || fail_start "munged failed to start"
  local deadline=$((SECONDS + MUNGE_TIMEOUT))
  until [[ -n $(live_pid "$MUNGE_PID") ]] &&
    timeout 5 munge --socket="$MUNGE_SOCKET" -n 2>/dev/null |
    timeout 5 unmunge --socket="$MUNGE_SOCKET" >/dev/null 2>&1; do
    ((SECONDS < deadline)) || fail_start "munged did not answer on $MUNGE_SOCKET within ${MUNGE_TIMEOUT}s"
    sleep 0.2
  done

  # -- slurmctld, slurmd (they fork into the background; -c: no state recovered) --
  log "starting slurmctld"
  env "$MARKER_VAR=$STATE" slurmctld -c -f "$CONF" \
    </dev/null >"$LOG_DIR/slurmctld.out" 2>&1 || fail_start "slurmctld failed to start"
  log "starting slurmd"
  env "$MARKER_VAR=$STATE" slurmd -c -f "$CONF" -N localhost \
    </dev/null >"$LOG_DIR/slurmd.out" 2>&1 || fail_start "slurmd failed to start"
  deadline=$((SECONDS + PIDFILE_TIMEOUT))
  until [[ -n $(live_pid "$CTLD_PID") && -n $(live_pid "$SLURMD_PID") ]]; do
    ((SECONDS < deadline)) || fail_start "slurmctld/slurmd did not write live pid files ($CTLD_PID, $SLURMD_PID) within ${PIDFILE_TIMEOUT}s"
    sleep 0.2
  done

  # -- wait for the node --
  log "waiting up to ${START_TIMEOUT}s for node localhost to be idle"
  local state=
  deadline=$((SECONDS + START_TIMEOUT))
  while :; do
    state=$(node_state)
    [[ $state == idle ]] && break
    daemon_pids
    [[ -n $MUNGED ]] || fail_start "munged died during start-up"
    [[ -n $CTLD ]] || fail_start "slurmctld died during start-up"
    [[ -n $SLURMD ]] || fail_start "slurmd died during start-up"
    ((SECONDS < deadline)) || fail_start "node localhost not idle after ${START_TIMEOUT}s (state '${state:-no answer from sinfo}')"
    sleep 0.5
  done
  daemon_pids
  log "running: munged $MUNGED, slurmctld $CTLD, slurmd $SLURMD; node localhost idle"
  printf 'export SLURM_CONF=%q\n' "$CONF" >"$STATE/env.sh"
  cat "$STATE/env.sh"
}

do_stop() {
  local rc=0 ids pids deadline
  daemon_pids
  if [[ -n $CTLD ]]; then
    ids=$(timeout "$CLIENT_TIMEOUT" squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ') || ids=
    if [[ -n ${ids// /} ]]; then
      log "cancelling jobs: $ids"
      # shellcheck disable=SC2086 # ids is a list of numbers
      timeout "$CLIENT_TIMEOUT" scancel $ids 2>/dev/null || log "scancel failed (continuing)"
      deadline=$((SECONDS + CANCEL_TIMEOUT))
      while [[ -n $(timeout "$CLIENT_TIMEOUT" squeue -h -o %A 2>/dev/null || true) ]]; do
        if ((SECONDS >= deadline)); then
          log "jobs still queued ${CANCEL_TIMEOUT}s after scancel (continuing; their processes are ended below)"
          break
        fi
        sleep 0.5
      done
    fi
  fi
  # slurmstepd and job processes first (not daemon pids), while the process tree is intact.
  # shellcheck disable=SC2086 # unquoted on purpose: an empty pid vanishes
  mapfile -t pids < <(our_processes $MUNGED $CTLD $SLURMD)
  if ((${#pids[@]})); then
    log "ending left-over job processes: ${pids[*]}"
    term_and_wait "job processes" "$JOB_TERM_TIMEOUT" "${pids[@]}" || rc=1
  fi
  if [[ -n $SLURMD ]]; then
    log "stopping slurmd ($SLURMD)"
    term_and_wait slurmd "$TERM_TIMEOUT" "$SLURMD" || rc=1
  fi
  if [[ -n $CTLD ]]; then
    log "stopping slurmctld ($CTLD)"
    term_and_wait slurmctld "$TERM_TIMEOUT" "$CTLD" || rc=1
  fi
  # shellcheck disable=SC2086
  mapfile -t pids < <(our_processes $MUNGED)
  if ((${#pids[@]})); then
    log "ending remaining processes of this cluster: ${pids[*]}"
    term_and_wait "remaining processes" "$JOB_TERM_TIMEOUT" "${pids[@]}" || rc=1
  fi
  if [[ -n $MUNGED ]]; then
    log "stopping munged ($MUNGED)"
    term_and_wait munged "$TERM_TIMEOUT" "$MUNGED" || rc=1
  fi
  if [[ -z $MUNGED && -z $CTLD && -z $SLURMD ]]; then
    log "not running for $STATE"
  fi
  if ((rc == 0)); then
    rm -f "$MUNGE_PID" "$CTLD_PID" "$SLURMD_PID" 2>/dev/null || true
  fi
  return "$rc"
}

do_status() {
  daemon_pids
  local n=0
  printf 'state_dir  %s\n' "$STATE"
  printf 'munged     %s\n' "${MUNGED:-not running}"
  printf 'slurmctld  %s\n' "${CTLD:-not running}"
  printf 'slurmd     %s\n' "${SLURMD:-not running}"
  [[ -n $MUNGED ]] && n=$((n + 1))
  [[ -n $CTLD ]] && n=$((n + 1))
  [[ -n $SLURMD ]] && n=$((n + 1))
  if ((n == 0)); then
    return 3
  fi
  local state=
  [[ -n $CTLD ]] && state=$(node_state)
  printf 'node       %s\n' "${state:-unknown}"
  printf 'export SLURM_CONF=%q\n' "$CONF"
  ((n == 3)) || return 1
  case $state in
    idle* | mixed* | alloc* | completing*) return 0 ;;
    *) return 1 ;;
  esac
}

main() {
  (($# >= 2)) || usage
  local cmd=$1 clean=0
  set_paths "$(abs_path "$2")"
  shift 2
  case $cmd in
    start)
      (($# == 0)) || usage
      do_start
      ;;
    stop)
      if (($# == 1)) && [[ $1 == --clean ]]; then
        clean=1
      elif (($#)); then
        usage
      fi
      do_stop || die 1 "some processes of the cluster in $STATE did not exit"
      if ((clean)) && [[ -d $STATE ]]; then
        # Remove only a directory this script set up (guards against a mistyped path).
        [[ -e $STAMP ]] || die 2 "refusing to remove $STATE: it is not a cluster state dir (no $STAMP)"
        rm -rf -- "$STATE" || die 1 "could not remove $STATE"
        log "removed $STATE"
      fi
      ;;
    status)
      (($# == 0)) || usage
      do_status
      ;;
    *) usage ;;
  esac
}

main "$@"
