#!/usr/bin/env bash
# Builds the flash-size probe (Remus100<f32>::new plus one RK4 step, opt-level "s", fat LTO,
# panic = abort) for thumbv7em-none-eabihf and reports its flash size and soft-double helpers.
# Fails when the flash exceeds FLASH_BUDGET bytes or when f64 arithmetic shows up outside libm
# (see flash_size.py). Usage: tests/embedded/flash_size.sh   (or `make flash-size`)
set -euo pipefail
cd "$(dirname "$0")"
# The budget: measured 22412 B on rustc 1.95 / nalgebra 0.35 (see README "Embedded use");
# raise it only on purpose, with the new measurement in the CHANGELOG.
FLASH_BUDGET=${FLASH_BUDGET:-24576}
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-../../target/embedded-probe}
cargo build --release --target thumbv7em-none-eabihf --quiet
python3 flash_size.py --budget "$FLASH_BUDGET" \
  "$CARGO_TARGET_DIR/thumbv7em-none-eabihf/release/marine-flash-probe"
