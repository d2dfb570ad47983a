#!/usr/bin/env bash
# Test of tools/flash: --dry-run prints the exact openocd command; images that
# are missing or not ARM ELFs are refused; --help works.
# Usage: test_flash_tool.sh <repo> <scratch dir> <a host (x86) ELF>
set -euo pipefail
repo=$1; scratch=$2; host_elf=$3
mkdir -p "$scratch"
fail() { echo "FAIL: $*" >&2; exit 1; }

# A minimal 32-bit little-endian ARM ELF header (e_machine = 0x28).
arm="$scratch/board image.elf"
printf '\x7fELF\x01\x01\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x02\x00\x28\x00\x01\x00\x00\x00' > "$arm"

out=$("$repo/tools/flash" --dry-run "$arm")
# Compare after un-quoting both with the shell, so the test checks the words openocd gets.
eval "got_words=($out)"
want_words=(openocd -f interface/stlink.cfg -f target/stm32f1x.cfg -c "adapter speed 1000" -c "program {$arm} verify reset exit")
[[ ${#got_words[@]} -eq ${#want_words[@]} ]] || fail "word count: got '$out'"
for i in "${!want_words[@]}"; do
  [[ "${got_words[$i]}" == "${want_words[$i]}" ]] || fail "word $i: got '${got_words[$i]}', want '${want_words[$i]}'"
done
echo "ok: dry run prints: $out"

out=$("$repo/tools/flash" --dry-run --speed 4000 --interface interface/stlink-v2.cfg "$arm")
eval "got_words=($out)"
[[ "${got_words[2]}" == "interface/stlink-v2.cfg" && "${got_words[6]}" == "adapter speed 4000" ]] || fail "options not applied: $out"
echo "ok: options reach the command"

if "$repo/tools/flash" --dry-run "$host_elf" 2>"$scratch/err"; then fail "a host ELF was accepted"; fi
grep -q "not a 32-bit ARM ELF" "$scratch/err" || fail "wrong message for a host ELF: $(cat "$scratch/err")"
echo "ok: host ELF refused"

if "$repo/tools/flash" --dry-run "$scratch/missing.elf" 2>"$scratch/err"; then fail "a missing image was accepted"; fi
grep -q "does not exist" "$scratch/err" || fail "wrong message for a missing image"
echo "ok: missing image refused"

if "$repo/tools/flash" --dry-run --speed fast "$arm" 2>/dev/null; then fail "a bad --speed was accepted"; fi
"$repo/tools/flash" --help | grep -q -- "--dry-run" || fail "--help does not describe --dry-run"
echo "ok: usage errors and --help"
