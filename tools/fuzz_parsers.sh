#!/usr/bin/env bash
# Fuzzes the NatNet and VRPN parsers with libFuzzer (Debian's clang), with
# AddressSanitizer and UndefinedBehaviorSanitizer, seeded with the real Motive
# captures and synthesised packets, for a fixed number of runs each.
#   bash tools/fuzz_parsers.sh [--runs N] [--junit FILE]
# Exits non-zero on any crash, leak or undefined behaviour (the reproducer is
# kept in the work directory it prints).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=200000
junit=""
while (($#)); do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --junit) junit=$2; shift 2 ;;
    *) echo "fuzz_parsers: unknown option $1" >&2; exit 2 ;;
  esac
done
cxx=$(command -v clang++-14 || command -v clang++ || true)
if [[ -z $cxx ]]; then
  echo "fuzz_parsers: clang++ not found (tools/install_deps.sh installs clang-14)" >&2
  exit 1
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/prismbot_fuzz.XXXXXX")
flags=(-std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
       -I"$repo/include")
src="$repo/src/mocap"
common=("$src/natnet_parse.cpp" "$src/natnet_encode.cpp" "$src/natnet_client.cpp" "$src/net.cpp"
        "$src/body_pose.cpp" "$src/vrpn.cpp" "$src/vrpn_client.cpp")
"$cxx" "${flags[@]}" "$repo/test/fuzz/fuzz_natnet.cpp" "${common[@]}" -o "$work/fuzz_natnet" -lpthread
"$cxx" "${flags[@]}" "$repo/test/fuzz/fuzz_vrpn.cpp" "${common[@]}" -o "$work/fuzz_vrpn" -lpthread

# Seeds: the captures behind a version byte (5 = NatNet 3.0), and VRPN messages.
mkdir -p "$work/natnet" "$work/vrpn"
captures="$repo/test/data/natnet-3.0-motive-2.1"
for f in "$captures"/*.bin; do
  { printf '\x05'; cat "$f"; } > "$work/natnet/$(basename "$f")"
  { printf '\x00'; cat "$f"; } > "$work/natnet/learn_$(basename "$f")"
done
{ printf '\x00'; cat "$captures/serverinfo_packet_v3.bin" "$captures/modeldef_packet_v3.bin" \
    "$captures/mocapframe_packet_v3.bin"; } > "$work/natnet/session"
python3 - "$work/vrpn" <<'PY'
import struct, sys
out = sys.argv[1]
def msg(sender, typ, payload):
    pad = (-len(payload)) % 8
    return struct.pack(">IIIiiI", 24 + len(payload), 1700000000, 5, sender, typ, 0) + payload + b"\0" * pad
def desc(kind, ident, name):
    n = name.encode() + b"\0"
    return msg(ident, kind, struct.pack(">I", len(n)) + n)
pq = struct.pack(">ii7d", 0, 0, 0.5, 0.02, -0.1, 0, 0.7, 0, 0.7)
stream = desc(-1, 0, "robot1") + desc(-2, 3, "vrpn_Tracker Pos_Quat") + msg(0, 3, pq) * 3
open(out + "/stream", "wb").write(b"\x03" + stream)
open(out + "/pieces", "wb").write(b"\x1b" + stream)
PY

status=0
cases=""
for target in natnet vrpn; do
  log="$work/$target.log"
  if (cd "$work" && "./fuzz_$target" -runs="$runs" -max_len=65536 -seed=1 "$work/$target" \
        >"$log" 2>&1); then
    result=$(grep -E '^Done [0-9]+ runs' "$log" | tail -1)
    echo "fuzz_$target: $result, no crash"
    cases+="<testcase classname=\"fuzz\" name=\"$target\"/>"
  else
    status=1
    echo "fuzz_$target: FAILED, see $log"
    tail -30 "$log"
    cases+="<testcase classname=\"fuzz\" name=\"$target\"><failure message=\"crash\">see $log</failure></testcase>"
  fi
done
if [[ -n $junit ]]; then
  failures=$((status ? 1 : 0))
  echo "<?xml version=\"1.0\"?><testsuite name=\"fuzz\" tests=\"2\" failures=\"$failures\" errors=\"0\">$cases</testsuite>" >"$junit"
fi
[[ $status -eq 0 ]] && rm -rf "$work"
exit $status
