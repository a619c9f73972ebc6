#!/usr/bin/env bash
# Byte-identity harness for refactors: runs a fixed set of seeded runs through every path that
# produces results (CLI single run on one and two threads, the seeds-together batch for every
# reset method, the covariance analysis, the ship, the FMU pair through fmpy) and writes their
# outputs to OUT_DIR. Run it on two builds and compare:
#
#   scripts/identity.sh /tmp/before            # on the old commit
#   scripts/identity.sh /tmp/after             # on the new one
#   diff -r /tmp/before /tmp/after && echo byte-identical
#
# Needs a release build of `drins` (built here) and, for the FMU part, .venv with fmpy and the
# linux64 FMUs (rebuilt here with DRINS_FMU_PLATFORMS=linux64 cargo xtask fmu; skip with NO_FMU=1).
# About 2-4 min on a 2-core machine.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:?usage: scripts/identity.sh OUT_DIR}"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
cd "$REPO"
cargo build --release --quiet --bin drins
DRINS="$REPO/target/release/drins"
SC="$OUT/scenarios"
mkdir -p "$SC"

# 1. The §4.3 stationary scenario, 22 h (fixes at 17 h and 21 h), every reset method.
sed -e 's/^duration_h = 72.0/duration_h = 22.0/' examples/stationary_tpr/scenario.toml > "$SC/stationary.toml"
"$DRINS" run "$SC/stationary.toml" --out "$OUT/stationary_run.csv" --quiet > "$OUT/stationary_run.txt"
"$DRINS" covariance "$SC/stationary.toml" --out "$OUT/stationary_cov.csv" \
  --methods none,conventional,tpr,tpr_lag,tpr_ls,kalman > "$OUT/stationary_cov.txt"

# 2. Wuhan-Kaifeng, 5 h at 200 Hz, every noise effect on, TPR at 2 h and 3 h: one and two threads.
cat > "$SC/wk_noisy.toml" <<'T'
[run]
duration_h = 5.0
comm_step_s = 1.0
output_interval_s = 30.0
[truth]
kind = "wuhan_kaifeng"
duration_h = 5.0
seed = 3
[sim]
seed = 11
imu_rate_hz = 200.0
[sim.gyro]
gm_sigma_deg_per_h = 0.003
gm_tau_s = 600.0
scale_factor_ppm = [5.0, -3.0, 2.0]
[sim.accel]
gm_sigma_ug = 20.0
gm_tau_s = 300.0
[sim.damping]
height_noise_m = 0.5
[sim.damping.log]
noise_mps = 0.05
scale_factor_ppm = 200.0
[sim.reset]
method = "tpr"
fix_times_h = [2.0, 3.0]
fix_noise_m = 3.0
T
"$DRINS" run "$SC/wk_noisy.toml" --out "$OUT/wk_noisy_t1.csv" --quiet > "$OUT/wk_noisy_t1.txt"
"$DRINS" run "$SC/wk_noisy.toml" --out "$OUT/wk_noisy_t2.csv" --quiet --threads 2 > "$OUT/wk_noisy_t2.txt"
# the same at 20 Hz (every tick an Earth interval) and 50 Hz
for hz in 20 50; do
  sed -e "s/^imu_rate_hz = 200.0/imu_rate_hz = $hz.0/" "$SC/wk_noisy.toml" > "$SC/wk_noisy_$hz.toml"
  "$DRINS" run "$SC/wk_noisy_$hz.toml" --out "$OUT/wk_noisy_${hz}hz.csv" --quiet > "$OUT/wk_noisy_${hz}hz.txt"
done

# 3. The seeds-together batch: the main job's campaign file, 6 h, fixes at 3 h and 4 h, every method.
for m in none conventional tpr tpr_lag tpr_ls kalman; do
  sed -e 's/^duration_h = 133.0/duration_h = 6.0/' -e 's/^fix_times_h = .*/fix_times_h = [3.0, 4.0]/' \
      -e "s/^method = .*/method = \"$m\"/" examples/wuhan_kaifeng/montecarlo.toml > "$SC/mc_$m.toml"
  "$DRINS" montecarlo "$SC/mc_$m.toml" --runs 6 --threads 1 --out "$OUT/mc_$m.csv" > "$OUT/mc_$m.txt" 2>&1
done

# 4. The ship, 3 h at 50 Hz.
cat > "$SC/ship.toml" <<'T'
[run]
duration_h = 3.0
comm_step_s = 0.5
output_interval_s = 60.0
[truth]
kind = "ship"
duration_h = 3.0
seed = 2
[sim]
seed = 5
imu_rate_hz = 50.0
[sim.reset]
method = "conventional"
fix_times_h = [1.0, 2.0]
fix_noise_m = 5.0
T
"$DRINS" run "$SC/ship.toml" --out "$OUT/ship.csv" --quiet > "$OUT/ship.txt"

# 5. The FMU pair through fmpy (Trajectory.fmu -> two DualAxisINS.fmu), 2 h.
if [ "${NO_FMU:-0}" != 1 ]; then
  # always rebuilt (incremental), so a stale archive is never compared
  DRINS_FMU_PLATFORMS=linux64 cargo xtask fmu > /dev/null 2>&1
  .venv/bin/python examples/wuhan_kaifeng/run.py --quick --no-progress --record-every 30 \
    --out "$OUT/fmu_wk" > /dev/null
  # keep only what the FMUs computed (plots and timings differ run to run)
  find "$OUT/fmu_wk" -type f ! -name '*.csv' -delete
fi
# Wall times differ run to run, paths with OUT_DIR: drop the first, make the second relative.
sed -i -E -e "s#$OUT/##g" -e 's/ \([0-9.]+ s\)$//' \
  -e '/(took|elapsed|[0-9.]+ ?s wall|samples\/s|M\/s| in [0-9.]+ ?s)/d' "$OUT"/*.txt
rm -rf "$SC"
( cd "$OUT" && find . -type f | sort | xargs sha256sum ) > "$OUT.sha256"
echo "identity outputs in $OUT ($(find "$OUT" -type f | wc -l) files), digest $OUT.sha256"
