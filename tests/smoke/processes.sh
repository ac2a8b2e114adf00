# Sourced by the smoke tests and the service benches (bash): a scratch directory $work, the
# array $pids of the processes a script starts (each killed with SIGKILL when the script exits,
# however it exits), and wait_for_port. A script that needs more cleaning defines extra_cleanup.
work=$(mktemp -d)
pids=()
extra_cleanup() { :; }
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  extra_cleanup
  rm -rf "$work"
}
trap cleanup EXIT
trap "exit 1" INT TERM

# wait_for_port FILE: waits up to 5 s for a coordinator started with --port-file FILE.
wait_for_port() {
  for _ in $(seq 100); do [ -s "$1" ] && break; sleep 0.05; done
}
