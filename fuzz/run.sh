#!/usr/bin/env bash
# Runs one cargo-fuzz target for a while, seeding its corpus from the test fixtures first.
#
#   fuzz/run.sh [target] [seconds]     (default: csv_reader 60; from anywhere in the repository)
#
# Targets: csv_reader, analyze, link_decoder, link_show, exports, model_json (their bodies in
# fuzz/src/, wrapped for libFuzzer by fuzz/fuzz_targets/). The committed corpora need no
# nightly to be replayed: `cargo xtask test` runs fuzz/tests/replay.rs (by hand:
# `cargo test --manifest-path fuzz/Cargo.toml --no-default-features --test replay`).
# One job, one worker (the machine is shared). Needs the nightly toolchain and
# cargo-fuzz (`cargo install cargo-fuzz`). The corpus grows in fuzz/corpus/<target>/, crashes
# land in fuzz/artifacts/<target>/ (both untracked); the last lines printed give the
# executions ("#N ... DONE" / "Done N runs") and any crash.
set -euo pipefail
target="${1:-csv_reader}"
seconds="${2:-60}"
fuzz="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$fuzz")"
seeds="$fuzz/seeds/$target"
mkdir -p "$seeds" "$fuzz/corpus/$target"

# Seeds: the bad-input catalogue, small synthetic good files, and the first 40 frames of one
# horse clip cropped here (the horse data's licence allows no committed edited copy).
cp "$root"/tests/fixtures/bad/*.csv "$root"/tests/fixtures/bad/*.bin "$root"/tests/fixtures/bad/*.txt "$seeds"/
{
  echo "frame,Withers_x,Withers_y,LeftKnee_x,LeftKnee_y,LeftFrontFetlock_x,LeftFrontFetlock_y"
  for f in $(seq 0 59); do
    echo "$f,$((1800 - 12 * f)),480,$((1790 - 12 * f + (f % 24))),590,$((1780 - 12 * f + (f % 12))),700"
  done
} > "$seeds/good_positions.csv"
{
  echo "# signals"
  echo "time_s;knee_deg;hock_rad;root_y"
  for f in $(seq 0 47); do
    echo "$f,0;1$((f % 8)),5;0,$((f % 6));$((f % 12))"
  done
} > "$seeds/good_signals_semicolon.csv"
printf 'track,frame_idx,instance.score,nose.x,nose.y,nose.score\ntrack_0,0,0.9,1,2,0.9\ntrack_1,0,0.8,3,4,0.7\ntrack_0,1,0.9,1.5,2,0.9\n' \
  > "$seeds/good_sleap.csv"
horse="$(ls "$root"/tests/fixtures/data/niknejad-dlc-horse/*JONES*.csv 2>/dev/null | head -1 || true)"
if [ -n "$horse" ]; then
  head -n 43 "$horse" > "$seeds/horse_crop.csv"
fi

# The link decoder's seeds: real links of the horse clip (format 1 and, with its rig, 2),
# made through the built package when it is there (`cargo xtask build`).
if { [ "$target" = link_decoder ] || [ "$target" = link_show ] || [ "$target" = exports ]; } && [ -n "$horse" ] && [ -f "$root/www/pkg/gaitwave_bg.wasm" ]; then
  node --input-type=module -e '
    import { readFileSync, writeFileSync } from "node:fs";
    const [pkg, wasm, csv, out] = process.argv.slice(1);
    const g = await import(pkg);
    g.initSync({ module: readFileSync(wasm) });
    const s = new g.Session();
    const a = s.load(readFileSync(csv, "utf8"), { fps: 15 });
    writeFileSync(out + "/jones_v1.txt", g.encodeModel(a.model));
    writeFileSync(out + "/jones_v2.txt", g.encodeWalk(a.model, s.walker().rig()));
  ' "$root/www/pkg/gaitwave.js" "$root/www/pkg/gaitwave_bg.wasm" "$horse" "$seeds"
fi

# The model JSON reader's seeds: the JSON of a synthetic signals file's model, as exportJson
# writes it and as `JSON.stringify(result.model)` does (no horse data).
if [ "$target" = model_json ] && [ -f "$root/www/pkg/gaitwave_bg.wasm" ]; then
  node --input-type=module -e '
    import { readFileSync, writeFileSync } from "node:fs";
    const [pkg, wasm, out] = process.argv.slice(1);
    const g = await import(pkg);
    g.initSync({ module: readFileSync(wasm) });
    const rows = ["frame,knee_deg,hock_deg,root_y_px"];
    for (let f = 0; f < 96; f++) {
      const p = (2 * Math.PI * f) / 24;
      rows.push(`${f},${(160 + 20 * Math.cos(p)).toFixed(3)},${(140 + 9 * Math.sin(2 * p)).toFixed(3)},${(4 * Math.cos(p + 1)).toFixed(3)}`);
    }
    for (const k of [3, 40]) {
      const a = g.analyze(rows.join("\n") + "\n", { fps: 24, components: k });
      writeFileSync(`${out}/synthetic_k${k}.json`, g.exportJson(a.model));
      writeFileSync(`${out}/synthetic_k${k}_bare.json`, JSON.stringify(a.model));
    }
  ' "$root/www/pkg/gaitwave.js" "$root/www/pkg/gaitwave_bg.wasm" "$seeds"
fi

cd "$fuzz"
# With -jobs, libFuzzer writes the run's own lines to fuzz-0.log (untracked): shown after.
rm -f fuzz-0.log
status=0
# fuzz/corpora/<target>/ (committed): the corpus of the recorded runs, minimised
# (`cargo fuzz cmin`), with no input derived from the horse clip (docs/robustness.md).
mkdir -p "corpora/$target"
cargo +nightly fuzz run "$target" "corpus/$target" "seeds/$target" "corpora/$target" -- \
  -max_total_time="$seconds" -jobs=1 -workers=1 -timeout=20 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 || status=$?
tail -n 30 fuzz-0.log 2>/dev/null || true
exit "$status"
