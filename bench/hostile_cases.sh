#!/usr/bin/env bash
# The hardening tour's cases, each as a user would run it: the exit code, the wall time and the
# start of the message. Every case should be refused or answered in under 5 s.
#   bench/hostile_cases.sh [build/pericontact]
set -uo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
B="$(realpath "${1:-$src/build/pericontact}")"
E="$src/examples"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
/usr/bin/python3 - <<'PY'
import numpy as np
r = np.linspace(0, 1, 50)
open("fall.csv", "w").write("r,f\n" + "".join("%g,%g\n" % (a, -a * a / 2) for a in r))
r = np.linspace(0, 0.4, 60)
f = np.where(r < 0.1, r * r / 2, 0.005)
open("plateau.csv", "w").write("r,f\n" + "".join("%g,%g\n" % (a, b) for a, b in zip(r, f)))
r = np.linspace(0, 1, 200000)
open("long.csv", "w").write("r,f\n" + "".join("%.9g,%.9g\n" % (a, a * a / 2) for a in r))
PY
head="[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"hexagonal\"\npitch = 1.0\n"
printf "$head[indenter]\nshape = \"table\"\nfile = \"fall.csv\"\n[load]\nload_per_indenter = 0.005\n" > fall.toml
printf "$head[indenter]\nshape = \"table\"\nfile = \"plateau.csv\"\n[load]\ncontact_radius = 0.2\n" > plateau.toml
printf "$head[indenter]\nshape = \"table\"\nfile = \"long.csv\"\n[load]\nload_per_indenter = 0.005\n" > long.toml
sphere="$head[indenter]\nshape = \"sphere\"\nradius = 1.0\n"
printf "$sphere[load]\nnominal_pressure = 1e-300\n[solver]\nmethod = \"fft\"\n" > tiny.toml
printf "$sphere[load]\nnominal_pressure = 1e100\n[solver]\nmethod = \"fft\"\n" > huge.toml
mkdir -p foreign && echo mine > foreign/notes.txt
t() {
  local name=$1; shift
  local start end rc
  start=$(date +%s.%N); "$@" > out.txt 2> err.txt; rc=$?; end=$(date +%s.%N)
  printf "%-40s exit %3d %6.2f s  %s\n" "$name" "$rc" "$(echo "$end - $start" | bc)" \
    "$(head -c 70 err.txt | tr '\n' ' ')"
}
t "falling table" "$B" solve fall.toml -o o
t "falling table, stress" "$B" stress fall.toml -o o
t "plateau table (negative pressure)" "$B" solve plateau.toml -o o
t "fft nominal_pressure = 1e-300" "$B" solve tiny.toml -o o
t "fft nominal_pressure = 1e100" "$B" solve huge.toml -o o
t "max_iterations = 1" "$B" solve "$E/seed_fig4.toml" -o o --set solver.max_iterations=1 -q
t "folder with foreign files" "$B" solve "$E/seed_fig4.toml" -o foreign
t "1000 x 10000 nodes" "$B" solve "$E/seed_fig4.toml" -o o --set solver.radial_nodes=1000 \
  --set solver.angular_nodes=10000
t "--rings 2000000000" "$B" solve "$E/seed_fig4.toml" -o o --rings 2000000000
t "rings = 1000" "$B" solve "$E/seed_fig4.toml" -o o --set solver.rings=1000
t "rings = 100 (the largest allowed)" "$B" solve "$E/seed_fig4.toml" -q -o o1 --set solver.rings=100
t "fft points_per_radius = 1024" "$B" solve "$E/seed_fig4.toml" -q -o o2 --set solver.method=fft \
  --set solver.points_per_radius=1024
t "stress map_grid 4000 x 4000" "$B" stress "$E/stress_fig8.toml" -o o --set "stress.map_grid=[4000,4000]"
t "stress points = 100000" "$B" stress "$E/stress_fig8.toml" -q -o o3 --set stress.points=100000
t "compare hertz_isolated (automatic grid)" "$B" compare "$E/hertz_isolated.toml" -q -o o4
t "200 000-row profile table" "$B" solve long.toml -q -o o5
t "mistyped command" "$B" solv x
t "model limit given as P_prime" "$B" solve "$E/seed_fig4.toml" -o o --set load.P_prime=0.03
