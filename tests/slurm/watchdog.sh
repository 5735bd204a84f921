# Sourced by the Slurm tests. start_watchdog TAG SECONDS: at the deadline, TERM the
# calling script's children (the command it waits on) and then the script itself, so
# that its EXIT trap stops the daemons (bash runs a trap only once the foreground
# command has ended). The sleep has no inherited output, so nothing holds ctest's pipe
# open. The watchdog's pid is in $! when it returns.
start_watchdog() {
  local tag=$1 deadline=$2
  (
    sleep_pid=
    trap '[[ -n $sleep_pid ]] && kill "$sleep_pid" 2>/dev/null; exit 0' TERM
    sleep "$deadline" >/dev/null 2>&1 &
    sleep_pid=$!
    wait "$sleep_pid"
    echo "$tag FAIL: overall deadline of ${deadline}s reached; ending the test" >&2
    kids=()
    for d in /proc/[0-9]*; do
      { IFS= read -r line <"$d/stat"; } 2>/dev/null || continue
      read -r -a f <<<"${line##*) }"
      if [[ ${f[1]:-} == "$$" && ${d#/proc/} != "$BASHPID" ]]; then kids+=("${d#/proc/}"); fi
    done
    kill -TERM "${kids[@]}" "$$" 2>/dev/null
  ) &
}
