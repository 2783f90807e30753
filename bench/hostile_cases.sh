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
# The second round: maps, custom lattices and folders.
/usr/bin/python3 - <<'PY'
import numpy as np
h = np.zeros((64, 64)); h[10, 20] = 1e200; np.save("spike.npy", h)
h = np.zeros((64, 64)); h[10, 20] = 0.5; np.save("pixel.npy", h)
x = (np.arange(64) + 0.5) / 64
np.save("wave.npy", 5 * np.cos(2 * np.pi * x)[:, None] * np.cos(2 * np.pi * x)[None, :])
PY
for m in spike pixel wave; do
  printf '[material]\ncontact_modulus = 1.0\n[surface]\nfile = "%s.npy"\nsize = [1.0, 1.0]\n[load]\nnominal_pressure = 0.01\n' $m > $m.toml
done
custom="[material]\ncontact_modulus = 1.0\n[lattice]\nkind = \"custom\"\n[indenter]\nshape = \"sphere\"\nradius = 1.0\n[load]\nnominal_pressure = 1e-6\n"
printf "${custom}" | sed 's/^kind = "custom"$/kind = "custom"\nvectors = [[1, 0], [0.5, 1e-6]]/' > thin6.toml
printf "${custom}" | sed 's/^kind = "custom"$/kind = "custom"\nvectors = [[1, 0], [0.5, 1e-4]]/' > thin4.toml
printf "${custom}" | sed 's/^kind = "custom"$/kind = "custom"\nvectors = [[1, 0], [0.5, 1e-3]]/' > thin3.toml
printf "${custom}" | sed 's/^kind = "custom"$/kind = "custom"\nvectors = [[1e300, 0], [0, 1e300]]/' > huge_vectors.toml
mkdir -p w precious && echo mine > precious/a.txt && cp "$E/seed_fig4.toml" w/case.toml
mkdir -p deep/er deep/victim && echo mine > deep/victim/v.txt && ln -s deep/er lnk
t() {
  local name=$1; shift
  local start end rc
  start=$(date +%s.%N); "$@" > out.txt 2> err.txt; rc=$?; end=$(date +%s.%N)
  printf "%-52s exit %3d %6.2f s  %s\n" "$name" "$rc" "$(echo "$end - $start" | bc)" \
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
t "--output nothere/../../w (from inside w)" sh -c "cd w && '$B' solve case.toml -o nothere/../../w -q"
t "--output nothere/../precious" "$B" solve w/case.toml -o nothere/../precious -q
t "--output lnk/../victim" "$B" solve w/case.toml -o lnk/../victim -q
for p in 1e-200 1e-170 1e154 1e200; do
  t "lattice.pitch = $p" "$B" solve "$E/seed_fig4.toml" -o o -q --set lattice.pitch=$p
done
t "lattice.pitch = 1e-200, three levels" "$B" solve "$E/seed_fig6.toml" -o o -q --set lattice.pitch=1e-200
t "vectors [[1, 0], [0.5, 1e-6]]" "$B" solve thin6.toml -o o -q
t "vectors [[1, 0], [0.5, 1e-4]]" "$B" solve thin4.toml -o o -q
t "vectors [[1, 0], [0.5, 1e-3]] (solved)" "$B" solve thin3.toml -o o -q
t "vectors of 1e300" "$B" solve huge_vectors.toml -o o -q
t "fft tolerance 1e-12 at 1024 x 1764" "$B" solve "$E/seed_fig4.toml" -o o -q --set solver.method=fft \
  --set "solver.grid=[1024, 1764]" --set solver.tolerance=1e-12
t "map with a spike of 1e200" "$B" solve spike.toml -o o -q
t "map with a one-pixel contact" "$B" solve pixel.toml -o o6 -q
t "bisinusoid of amplitude 5 (heights written)" "$B" solve wave.toml -o o7 -q
t "--set P_prime=0.01,0.02 --set pbar_prime=0.05" "$B" solve "$E/seed_fig4.toml" -o o -q \
  --set load.P_prime=0.01,0.02 --set load.pbar_prime=0.05
t "--set level[2].height=.. --set level[02].height=.." "$B" solve "$E/seed_fig6.toml" -o o -q \
  --set "level[2].height=-0.01,-0.02" --set "level[02].height=-0.03"
keys=(); for k in $(seq 1 64); do keys+=(--set "no.such_key$k=1,2"); done
t "64 x --set no.such_keyN=1,2" "$B" solve "$E/seed_fig4.toml" -o o6 -q "${keys[@]}"
t "level[1].height = 1e300, fft" "$B" solve "$E/seed_fig6.toml" -o o -q --set "level[1].height=1e300" \
  --set solver.method=fft
t "flat punch radius = l/2, fft" "$B" solve "$E/flat_punch.toml" -o o -q --set solver.method=fft \
  --set indenter.radius=0.5 --set lattice.pitch=1
t "family under ulimit -f 2048" sh -c "ulimit -f 2048; '$B' solve '$E/seed_fig4.toml' -o fam -q \
  --set solver.method=fft --set solver.error_estimate=false --set 'solver.grid=[32, 56],[256, 448]'"
t "family piped into head -c 10" sh -c "'$B' solve '$E/seed_fig4.toml' -o fam2 \
  --set lattice.pitch=1,0.5,0.25 | head -c 10 > /dev/null; test -f fam2/runs.json"
printf "%-52s %s\n" "staging folders left" "$(ls -a | grep -c '\.tmp-')"
