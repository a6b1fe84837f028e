#!/usr/bin/env bash
# Compile time of a crate that uses `crane_derive::model!` on a model file, against the same
# crate compiling the checked-in generated file, measured in one run (debug builds, after
# the dependencies are built; median of 3 rebuilds each).
#   bash build-tools/bench/compile_time.sh [model_id]     (default: the largest model)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
model=${1:-bifilar_crane_payload}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export CARGO_TARGET_DIR="$work/target"

make_crate() { # name, main.rs body
  mkdir -p "$work/$1/src"
  cp "$root/models/$model.toml" "$work/$1/$model.toml"
  cat > "$work/$1/Cargo.toml" <<TOML
[package]
name = "$1"
version = "0.0.0"
edition = "2024"
[dependencies]
crane-derive = { path = "$root/crane-derive" }
crane-models = { path = "$root/crane-models" }
nalgebra = "0.35"
[workspace]
TOML
  printf '%s\n' "$2" > "$work/$1/src/main.rs"
}
use_it='fn main() { use crane_models::LagrangianModel; let p = M::default_params(); println!("{:?}", M::mass_matrix(&p, &nalgebra::SVector::zeros())); }'
type_name=$(grep -m1 '^name' "$root/models/$model.toml" | sed 's/.*"\(.*\)".*/\1/')
make_crate with_macro "crane_derive::model!(\"$model.toml\"); use $model::$type_name as M; $use_it"
make_crate with_file "#[path = \"$root/crane-models/src/generated/$model.rs\"] mod $model; use $model::$type_name as M; $use_it"

seconds() { # crate
  local t0 t1
  touch "$work/$1/src/main.rs"
  t0=$(date +%s.%N)
  cargo build -q --manifest-path "$work/$1/Cargo.toml"
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}
median() { printf '%s\n' "$@" | sort -n | sed -n 2p; }
for c in with_macro with_file; do cargo build -q --manifest-path "$work/$c/Cargo.toml"; done
macro_runs=(); file_runs=()
for _ in 1 2 3; do
  macro_runs+=("$(seconds with_macro)")
  file_runs+=("$(seconds with_file)")
done
m=$(median "${macro_runs[@]}"); f=$(median "${file_runs[@]}")
printf '| %s | %.2f s | %.2f s | %.1f× |\n' "$model" "$m" "$f" "$(echo "$m / $f" | bc -l)"
