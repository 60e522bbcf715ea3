#!/usr/bin/env bash
# Runs the fuzz targets one after the other (default: all), RUNS inputs each
# (default 1,000,000) or for SECONDS_EACH each when that is set, nice'd, in the
# foreground process, 2 s and 2 GiB per input; prints for each target the inputs run,
# the time, the CPU time per input, the peak memory and the findings. Logs go to
# fuzz/logs/<target>.log (not committed).
# Seeds: run fuzz/seed.sh first.
set -uo pipefail
cd "$(dirname "$0")"
runs=${RUNS:-1000000}
# SECONDS_EACH: a time budget per target as well (libFuzzer's -max_total_time).
# FUZZ_BIN: a folder of fuzz binaries built before (`cargo +nightly fuzz build -s none`,
# then copied out of target/): they are run as they are, so that editing the sources
# during a campaign rebuilds nothing. NICE: the niceness (default 5).
targets=${*:-ddl pdl plan platinum network shapes uppaal stnu}
mkdir -p logs
dict_of() {
    case $1 in
        platinum) echo dict/platinum.dict ;;
        network) echo dict/network.dict ;;
        uppaal) echo dict/uppaal.dict ;;
        stnu) echo dict/stnu.dict ;;
        *) echo dict/ddl.dict ;;
    esac
}
# The longest input: the largest seed's size rounded up to a power of two, at least
# 4096 bytes (MAX_LEN overrides it). Inputs grow to -max_len, and a larger input costs
# more to run; the seeds are the largest inputs the readers are written for.
max_len_of() {
    local biggest
    biggest=$(find "corpus/$1" -type f -printf '%s\n' | sort -n | tail -1)
    local n=4096
    while [ "$n" -lt "${biggest:-0}" ]; do n=$((n * 2)); done
    echo "${MAX_LEN:-$n}"
}
for t in $targets; do
    mkdir -p "corpus/$t" "artifacts/$t"
    if [ -n "${FUZZ_BIN:-}" ]; then run=("$FUZZ_BIN/$t" "corpus/$t"); else
        run=(cargo +nightly fuzz run "$t" -s none "corpus/$t" --); fi
    start=$(date +%s)
    /usr/bin/time -f '%U %S %M' -o "logs/$t.time" nice -n "${NICE:-5}" "${run[@]}" \
        -dict="$(dict_of "$t")" -runs="$runs" -timeout=2 \
        -rss_limit_mb=2048 -max_len="$(max_len_of "$t")" -entropic=0 -print_final_stats=1 \
        -artifact_prefix="artifacts/$t/" ${SECONDS_EACH:+-max_total_time=$SECONDS_EACH} ${EXTRA:-} \
        >"logs/$t.log" 2>&1
    status=$?
    done_line=$(grep -E '^Done [0-9]+ runs' "logs/$t.log" | tail -1)
    peak=$(grep -E 'stat::peak_rss_mb' "logs/$t.log" | tail -1 | awk '{print $2}')
    units=$(grep -E 'stat::number_of_executed_units' "logs/$t.log" | tail -1 | awk '{print $2}')
    speed=$(grep -E 'stat::average_exec_per_sec' "logs/$t.log" | tail -1 | awk '{print $2}')
    read -r user sys rss_kb < <(tail -1 "logs/$t.time")
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.1f", u + s }')
    per=$(awk -v c="$cpu" -v n="${units:-0}" 'BEGIN { if (n > 0) printf "%.2f", 1000 * c / n; else print "?" }')
    found() { find "artifacts/$t" -name "$1-*" | wc -l; }
    echo "$t: status $status; ${done_line:-stopped early}; inputs ${units:-?} in $(($(date +%s) - start)) s" \
        "(${speed:-?}/s); CPU $cpu s ($per ms/input); peak rss ${peak:-?} MB ($((${rss_kb:-0} / 1024)) MB max RSS); crashes $(found crash) timeouts $(found timeout)" \
        "ooms $(found oom) slow $(found slow-unit)"
done
