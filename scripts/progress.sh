# progress.sh: sourced by long-running scripts. `with_progress LOG CMD...` runs CMD with its
# output appended to LOG; on a terminal (stdout a tty) a status line shows the time so far and
# LOG's last line, and is cleared at the end; in a log (not a tty) nothing is added. Returns
# CMD's exit status.
with_progress() {
  local log=$1; shift
  if [ ! -t 1 ]; then
    "$@" >> "$log" 2>&1
    return
  fi
  "$@" >> "$log" 2>&1 &
  local pid=$! t0=$SECONDS last
  while kill -0 "$pid" 2> /dev/null; do
    last=$(tail -n 1 "$log" 2> /dev/null | tr -d '\r' | cut -c1-80)
    printf '\r  %dm%02ds  %s\033[K' $(((SECONDS - t0) / 60)) $(((SECONDS - t0) % 60)) "$last"
    sleep 1
  done
  printf '\r\033[K'
  wait "$pid"
}
