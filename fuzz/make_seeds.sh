#!/usr/bin/env bash
# Regenerates the seeds of fuzz_param_cache, fuzz_checkpoint and fuzz_vtp (make_seeds.lua) with a built
# pointshell:  fuzz/make_seeds.sh [build/app/pointshell]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/app/pointshell}
tmp=$(mktemp -d)
"$exe" --quiet fuzz/make_seeds.lua "$tmp"
cp "$tmp/plate.psparam" fuzz/corpus/fuzz_param_cache/plate.psparam
cp "$tmp/plate60.vtp" fuzz/corpus/fuzz_vtp/plate60.vtp
# A checkpoint body: after the magic line (22 bytes), the u32 version and the u64 size; before the u64
# checksum and the magic again (checkpoint.h).
for name in plate cracked; do
  size=$(stat -c %s "$tmp/$name.ckpt")
  tail -c +35 "$tmp/$name.ckpt" | head -c $((size - 34 - 30)) > "fuzz/corpus/fuzz_checkpoint/$name.body"
done
rm -rf "$tmp"
