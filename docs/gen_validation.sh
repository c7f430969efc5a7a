#!/bin/sh
# gen_validation.sh - run the validation scenarios and write docs/validation.md
# from docs/validation.md.in. Every number in validation.md comes from here:
# the runs' summary.json and timeseries.csv, read with awk (POSIX sh + awk
# only, nothing else needed on a fresh machine).
#
#   docs/gen_validation.sh            (or: make docs-validation)
#   LGSIM=path/to/lgsim docs/gen_validation.sh
#
# Runs from the repository root; the runs go to a temporary folder that is
# removed at the end (KEEP=1 keeps it and prints where it is).
set -eu

cd "$(dirname "$0")/.."
LGSIM=${LGSIM:-build/lgsim}
TEMPLATE=docs/validation.md.in
OUTPUT=docs/validation.md
[ -x "$LGSIM" ] || { echo "gen_validation: $LGSIM not found; run make first" >&2; exit 1; }
[ -r "$TEMPLATE" ] || { echo "gen_validation: $TEMPLATE not found" >&2; exit 1; }

TMP=$(mktemp -d "${TMPDIR:-/tmp}/lgsim_validation.XXXXXX")
if [ "${KEEP:-0}" = 1 ]; then
    trap 'echo "gen_validation: runs kept in $TMP" >&2' EXIT
else
    trap 'rm -rf "$TMP"' EXIT
fi
VALUES=$TMP/values.tsv
: >"$VALUES"

die() { echo "gen_validation: $*" >&2; exit 1; }

# ---- reading the outputs -------------------------------------------------

# Flatten a JSON file into "path<TAB>value" lines (gears.left_main.max_stroke_m
# 0.14; arrays as .0, .1, ...), whatever its layout or indentation.
json_flat() {
    awk '
    function emit(v,   p, d) {
        p = ""
        for (d = 1; d <= depth; d++)
            p = p (d > 1 ? "." : "") (type[d] == "o" ? key[d] : idx[d])
        print p "\t" v
    }
    { s = s $0 "\n" }
    END {
        n = length(s); i = 1; depth = 0
        while (i <= n) {
            c = substr(s, i, 1)
            if (c == "{" || c == "[") {
                depth++; type[depth] = (c == "{") ? "o" : "a"; idx[depth] = 0; want[depth] = 1; i++
            } else if (c == "}" || c == "]") {
                depth--; i++
            } else if (c == ",") {
                if (type[depth] == "o") want[depth] = 1; else idx[depth]++
                i++
            } else if (c == ":") {
                want[depth] = 0; i++
            } else if (c == "\"") {
                str = ""; i++
                while (i <= n) {
                    c = substr(s, i, 1)
                    if (c == "\\") { str = str substr(s, i + 1, 1); i += 2; continue }
                    if (c == "\"") { i++; break }
                    str = str c; i++
                }
                if (type[depth] == "o" && want[depth]) key[depth] = str; else emit(str)
            } else if (c ~ /[-0-9a-z.+]/) {
                tok = ""
                while (i <= n && substr(s, i, 1) ~ /[-0-9a-zA-Z.+]/) { tok = tok substr(s, i, 1); i++ }
                emit(tok)
            } else {
                i++
            }
        }
    }' "$1"
}

# Value of KEY in a run's summary.json ("null" for JSON null); dies when
# absent, except below a key that is null (belly_strike.point when there was
# no belly strike), which reads as null too.
sj() {
    awk -F'\t' -v k="$2" '
        $1 == k { print $2; found = 1; exit }
        { p = $1 "."; if ($2 == "null" && substr(k, 1, length(p)) == p) { print "null"; found = 1; exit } }
        END { if (!found) exit 1 }' "$TMP/$1/summary.flat" || die "$1/summary.json has no key $2"
}

# Statistic of a timeseries.csv channel over [T0, T1]:
#   ts RUN COLUMN at T | min|max|maxabs|spread|mean T0 T1
ts() {
    case $4 in null|n/a) echo null; return 0 ;; esac
    awk -F, -v col="$2" -v stat="$3" -v t0="$4" -v t1="${5:-$4}" -v file="$1" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i
              if (!c) { print "gen_validation: " file "/timeseries.csv has no column " col > "/dev/stderr"; exit 2 }
              next }
    stat == "at" { d = $1 - t0; if (d < 0) d = -d; if (best == "" || d < best) { best = d; v = $c }; next }
    $1 < t0 - 1e-9 || $1 > t1 + 1e-9 { next }
    { x = $c + 0; n++; sum += x; a = x < 0 ? -x : x
      if (n == 1 || x < lo) lo = x; if (n == 1 || x > hi) hi = x; if (n == 1 || a > am) am = a }
    END { if (c == 0) exit 2
          if (stat == "at") { print v; exit }
          if (n == 0) { print "gen_validation: " file ": no samples of " col " in [" t0 ", " t1 "]" > "/dev/stderr"; exit 2 }
          if (stat == "min") print lo; else if (stat == "max") print hi; else if (stat == "maxabs") print am
          else if (stat == "spread") print hi - lo; else if (stat == "mean") print sum / n }
    ' "$TMP/$1/timeseries.csv" || die "reading $1/timeseries.csv"
}

# ev FORMAT EXPRESSION [name=number]...: awk arithmetic on named numbers.
# A null value (a figure the run did not reach) gives "n/a".
ev() {
    fmt=$1 expr=$2; shift 2
    pre=""
    for kv in "$@"; do
        val=${kv#*=}
        case $val in
            null|n/a) echo "n/a"; return 0 ;;
            ''|*[!0-9.eE+-]*) die "ev: '$kv' is not a number (in $expr)" ;;
        esac
        pre="$pre ${kv%%=*} = $val;"
    done
    awk "function tan(x) { return sin(x) / cos(x) }
         function atan(x) { return atan2(x, 1) }
         function abs(x) { return x < 0 ? -x : x }
         function hypot(x, y) { return sqrt(x * x + y * y) }
         BEGIN { pi = atan2(0, -1); $pre printf \"$fmt\", ($expr) }"
}

# Record a template value: put NAME VALUE.
put() { printf '%s\t%s\n' "$1" "$2" >>"$VALUES"; }
# yesno EXPRESSION [name=number]...: "yes" when the criterion holds.
yesno() {
    e=$1; shift
    case $(ev '%d' "$e" "$@") in 1) echo yes ;; n/a) echo "n/a" ;; *) echo no ;; esac
}

# Run a scenario into $TMP/NAME (extra arguments: --set PATH=VALUE ...).
run() {
    name=$1 scenario=$2; shift 2
    echo "gen_validation: $name" >&2
    "$LGSIM" run "$scenario" --out "$TMP/$name" --quiet --no-plots "$@" || die "$name: $LGSIM run $scenario $* failed"
    json_flat "$TMP/$name/summary.json" >"$TMP/$name/summary.flat"
    sj "$name" end_reason >"$TMP/$name/end"
}

# Run a scenario that may end out of range after a gear folds: exit status 3,
# when the folded gear's tyre leaves its law's range. Such a run writes no
# summary.json, only timeseries.partial.csv and error.txt (docs/outputs.md);
# its figures then come from the partial series (max_angle and impact read
# it). Exit 0 or 3 are accepted, anything else is a failure.
# $TMP/NAME/end holds the end_reason, or "exit 3 (the reason)".
run_may_fold() {
    name=$1 scenario=$2; shift 2
    echo "gen_validation: $name" >&2
    if "$LGSIM" run "$scenario" --out "$TMP/$name" --quiet --no-plots "$@" 2>"$TMP/$name.stderr"; then
        json_flat "$TMP/$name/summary.json" >"$TMP/$name/summary.flat"
        sj "$name" end_reason >"$TMP/$name/end"
    else
        rc=$?
        [ "$rc" = 3 ] || { cat "$TMP/$name.stderr" >&2; die "$name: $LGSIM run $scenario $* failed (exit $rc)"; }
        [ -r "$TMP/$name/timeseries.partial.csv" ] || die "$name: exit 3 without timeseries.partial.csv"
        mv "$TMP/$name/timeseries.partial.csv" "$TMP/$name/timeseries.csv"
        : >"$TMP/$name/summary.flat"
        echo "exit 3 ($(head -n 1 "$TMP/$name/error.txt" | tr -d '\t|'))" >"$TMP/$name/end"
    fi
}

# max_angle RUN GEAR: the gear's largest strut angle, from summary.json or,
# for a run that ended out of range, from its (sampled) partial series.
max_angle() {
    if [ -s "$TMP/$1/summary.flat" ]; then sj "$1" "gears.$2.max_strut_angle_deg"
    else ts "$1" "$2.strut_angle_deg" max 0 1e9; fi
}

# cfgval FILE KEY: the value of the first "KEY = VALUE;" in a libconfig file
# (comments skipped), or nothing when the key is absent.
cfgval() {
    awk -v k="$2" '
        { sub(/#.*/, "") }
        match($0, "(^|[^a-z_])" k "[ \t]*=[ \t]*[^;]*;") {
            v = substr($0, RSTART, RLENGTH); sub(/^[^=]*=[ \t]*/, "", v); sub(/[ \t]*;$/, "", v); print v; exit
        }' "$1"
}

# first_stroke RUN GEAR T0: over the gear's first stroke in the run's series
# (sampled at its output interval), from T0 (its touchdown) until the oleo
# extends again beyond 0.01 m of stroke (the rule of the summary's impact_*
# figures): prints "end_s max|bearing_x_n| max_vertical_n strut_angle_at_end_deg
# max_stroke_m max_bearing_force_n",
# max_vertical_n the largest vertical bearing component in the sense opposite
# to the one it had at touchdown (the preload's): the tyre's load through the
# hinge, whichever body the channel's sign refers to.
first_stroke() {
    awk -F, -v g="$2" -v t0="$3" '
    NR == 1 { for (i = 1; i <= NF; i++) {
                  if ($i == g ".stroke_m") s = i; if ($i == g ".stroke_rate_mps") r = i
                  if ($i == g ".bearing_x_n") bx = i; if ($i == g ".bearing_z_n") bz = i
                  if ($i == g ".strut_angle_deg") a = i; if ($i == g ".bearing_force_n") bf = i }
              if (!s || !r || !bx || !bz || !a || !bf) { bad = 1; exit }
              next }
    $1 < t0 - 1e-9 { next }
    { if (te == "") sz = $bz < 0 ? -1 : 1
      x = $bx < 0 ? -$bx : $bx; z = -sz * $bz
      if (x > mx) mx = x; if (z > mz) mz = z; te = $1; ae = $a
      if ($s > ms) ms = $s; if ($bf > mb) mb = $bf
      if ($r < 0 && $s > 0.01) exit }
    END { if (bad || te == "") exit 2; printf "%s %s %s %s %s %s\n", te, mx, mz, ae, ms, mb }' "$TMP/$1/timeseries.csv" ||
        die "$1: no first stroke of $2 from $3 s in timeseries.csv"
}

# series_touchdown RUN GEAR: the first sample with the gear's tyre loaded.
series_touchdown() {
    awk -F, -v col="$2.tyre_normal_n" '
        NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; if (!c) exit 2; next }
        $c + 0 > 0 { print $1; found = 1; exit }
        END { if (!found) print "null" }' "$TMP/$1/timeseries.csv" || die "$1: no column $2.tyre_normal_n"
}

# impact RUN GEAR stroke|bearing: the gear's impact figure (the first stroke's
# largest stroke or bearing load) from summary.json, or, for a run that ended
# out of range, from the partial series (sampled, so approximate), marked *.
impact() {
    if [ -s "$TMP/$1/summary.flat" ]; then
        case $3 in stroke) sj "$1" "gears.$2.impact_stroke_m" ;; *) sj "$1" "gears.$2.impact_bearing_force_n" ;; esac
    else
        t=$(series_touchdown "$1" "$2")
        if [ "$t" = null ]; then echo null; return 0; fi
        case $3 in stroke) field 5 $(first_stroke "$1" "$2" "$t") ;; *) field 6 $(first_stroke "$1" "$2" "$t") ;; esac
    fi
}

# field N WORDS...: the Nth of the words.
field() { n=$1; shift; eval "echo \${$n}"; }

# Peak loads of a landing against its first touchdown: prints "first_touchdown_s
# earliest_peak_s key" over every gear's peak_*_n above 1 kN (the actuator's
# excluded: a constant force has its "peak" at t = 0), ties broken by name.
peaks_vs_touchdown() {
    awk -F'\t' '
        $1 ~ /^gears\.[a-z_]+\.touchdown_s$/ && $2 != "null" { if (td == "" || $2 + 0 < td + 0) td = $2 }
        $1 ~ /^gears\.[a-z_]+\.peak_[a-z_]+_n$/ && $1 !~ /actuator/ { v[$1] = $2 }
        $1 ~ /^gears\.[a-z_]+\.peak_[a-z_]+_s$/ && $1 !~ /actuator/ { t[$1] = $2 }
        END { for (k in v) if (v[k] + 0 > 1000) {
                  s = k; sub(/_n$/, "_s", s)
                  if (e == "" || t[s] + 0 < e + 0 || (t[s] + 0 == e + 0 && k < ek)) { e = t[s]; ek = k } }
              printf "%s %s %s\n", td, e, ek }' "$TMP/$1/summary.flat"
}

# cfm_change BASE OTHER: the largest relative change of a peak load
# (gears.*.peak_*_n and impact_bearing_force_n, where the base run's peak is
# above 1 kN) from one run to the other: prints "change key".
cfm_change() {
    awk -F'\t' '
        FNR == NR { b[$1] = $2; next }
        $1 ~ /^gears\.[a-z_]+\.(peak_[a-z_]+_n|impact_bearing_force_n)$/ && ($1 in b) && b[$1] + 0 > 1000 {
            d = ($2 - b[$1]) / b[$1]; if (d < 0) d = -d
            if (k == "" || d > w || (d == w && $1 < k)) { w = d; k = $1 } }
        END { printf "%.6g %s\n", w, k }' "$TMP/$1/summary.flat" "$TMP/$2/summary.flat"
}

# ---- runs ------------------------------------------------------------------

TWO=scenarios/hl20_two_wheel.cfg OW10=scenarios/hl20_one_wheel_10kN.cfg OW100=scenarios/hl20_one_wheel_100kN.cfg
run two $TWO
run ow10 $OW10
run_may_fold ow10free $OW10 --set stop_on_collapse=false
run ow100 $OW100
# the touchdown roll rates of the sensitivity table (section 1); the template
# has one row per rate, in this order
RATES="0 -5 -10 -15 -20"
for r in $RATES; do
    run "rr100_${r#-}" $OW100 --set initial.roll_rate_dps="$r"
    run_may_fold "rr10_${r#-}" $OW10 --set initial.roll_rate_dps="$r" --set stop_on_collapse=false
done
# ODE's global constraint-force mixing ten times its default either way
# (solver.cfm, default 1e-9: docs/reference/scenario.md)
CFM0=1e-9
for c in two ow10 ow100; do
    case $c in two) s=$TWO ;; ow10) s=$OW10 ;; ow100) s=$OW100 ;; esac
    run "${c}_cfm_up" "$s" --set solver.cfm="$(ev '%g' 'x * 10' x=$CFM0)"
    run "${c}_cfm_down" "$s" --set solver.cfm="$(ev '%g' 'x / 10' x=$CFM0)"
done
run crab $TWO --set initial.crab_deg=8
run drop scenarios/drop_test.cfg
run drophard scenarios/drop_test.cfg --set initial.sink_rate_mps=4.5
run retract scenarios/hl20_gear_retraction.cfg
for c in two ow100 ow10 drop; do
    case $c in
        two) s=scenarios/hl20_two_wheel.cfg ;; ow100) s=scenarios/hl20_one_wheel_100kN.cfg ;;
        ow10) s=scenarios/hl20_one_wheel_10kN.cfg ;; drop) s=scenarios/drop_test.cfg ;;
    esac
    dt=$(sj $c dt_s)
    run "${c}_fine" "$s" --set dt_s="$(ev '%.9g' 'dt / 4' dt="$dt")" --set output_interval_s=0.002
done
run brake scenarios/hl20_braked_rollout.cfg
run locked scenarios/hl20_braked_rollout.cfg --set braking.anti_skid=false
run wet scenarios/hl20_braked_rollout.cfg --set environment.surface.friction=0.5
run patches scenarios/hl20_braked_rollout_patches.cfg
run slope scenarios/hl20_parked_slope.cfg
run released scenarios/hl20_parked_slope.cfg --set model.gears.left_main.brake.max_pressure_pa=1 \
    --set model.gears.right_main.brake.max_pressure_pa=1 --set duration_s=10
run side scenarios/hl20_parked_sideforce.cfg
run side45 scenarios/hl20_parked_sideforce.cfg --set environment.side_force_n=45000 --set duration_s=10
run taxi scenarios/hl20_taxi_turn.cfg
run castor scenarios/hl20_taxi_turn.cfg --set model.gears.nose.steering.mode=castoring \
    --set model.gears.nose.steering.trail_m=0.15 --set model.gears.nose.steering.damping_nmsprad=500 \
    --set initial.yaw_rate_dps=8 --set initial.speed_mps=8 --set duration_s=8
run bump10 scenarios/hl20_bump.cfg --set initial.speed_mps=10
run bump30 scenarios/hl20_bump.cfg --set initial.speed_mps=30
run ss5 scenarios/carrier_deck_ss5.cfg
run calm scenarios/carrier_deck_calm.cfg

# ---- 1. HL-20 landings against the paper -----------------------------------

# The one-wheel touchdown condition, read from the scenario (the 100 kN
# scenario must have the same one)
for k in roll_deg roll_rate_dps speed_mps sink_rate_mps pitch_deg gear_height_m roll_moment_nm; do
    [ "$(cfgval $OW10 $k)" = "$(cfgval $OW100 $k)" ] || die "$OW10 and $OW100 differ in $k"
done
put TD_ROLL "$(cfgval $OW10 roll_deg)"
put TD_ROLL_RATE "$(cfgval $OW10 roll_rate_dps)"
put TD_SPEED "$(cfgval $OW10 speed_mps)"
put TD_SINK "$(cfgval $OW10 sink_rate_mps)"
put TD_PITCH "$(cfgval $OW10 pitch_deg)"
gust=$(cfgval $OW10 roll_moment_nm)
if [ -z "$gust" ]; then put TD_GUST "no gust"; else put TD_GUST "a roll gust of $gust N m"; fi
[ -z "$(cfgval $TWO roll_deg)$(cfgval $TWO roll_rate_dps)" ] || die "$TWO is no longer wings level: update the text"

for c in two ow10 ow100; do
    C=$(echo $c | tr a-z A-Z)
    put "${C}_END" "$(sj $c end_reason)"
    put "${C}_T" "$(ev '%.3f' x x="$(sj $c duration_s)")"
    for g in left_main right_main nose; do
        G=$(echo $g | sed 's/_main//' | tr a-z A-Z)
        put "${C}_${G}_TD" "$(ev '%.3f' x x="$(sj $c gears.$g.touchdown_s)")"
        put "${C}_${G}_SINK" "$(ev '%.2f' x x="$(sj $c gears.$g.touchdown_sink_mps)")"
        put "${C}_${G}_ANGLE" "$(ev '%.2f' x x="$(sj $c gears.$g.max_strut_angle_deg)")"
        put "${C}_${G}_ISTROKE" "$(ev '%.3f' x x="$(sj $c gears.$g.impact_stroke_m)")"
        put "${C}_${G}_IBEARING" "$(ev '%.1f' 'x / 1000' x="$(sj $c gears.$g.impact_bearing_force_n)")"
        put "${C}_${G}_MAXSTROKE" "$(ev '%.3f' x x="$(sj $c gears.$g.max_stroke_m)")"
        put "${C}_${G}_MAXSTROKE_S" "$(ev '%.2f' x x="$(sj $c gears.$g.max_stroke_s)")"
        put "${C}_${G}_BEARING" "$(ev '%.1f' 'x / 1000' x="$(sj $c gears.$g.peak_bearing_force_n)")"
        put "${C}_${G}_BEARING_S" "$(ev '%.3f' x x="$(sj $c gears.$g.peak_bearing_force_s)")"
        put "${C}_${G}_PRELOAD" "$(ev '%.1f' 'x / 1000' x="$(sj $c gears.$g.bearing_preload_n)")"
        if [ "$(sj $c gears.$g.collapsed)" = true ]; then put "${C}_${G}_STATE" folded; else put "${C}_${G}_STATE" held; fi
    done
    # the left main's first stroke, from the series
    fs=$(first_stroke $c left_main "$(sj $c gears.left_main.touchdown_s)")
    put "${C}_FS_END" "$(ev '%.3f' x x="$(field 1 $fs)")"
    put "${C}_FS_BX" "$(ev '%.1f' 'x / 1000' x="$(field 2 $fs)")"
    put "${C}_FS_BZ" "$(ev '%.1f' 'x / 1000' x="$(field 3 $fs)")"
    put "${C}_FS_ANGLE" "$(ev '%.1f' x x="$(field 4 $fs)")"
    put "${C}_FS_LEN" "$(ev '%.3f' 'e - t' e="$(field 1 $fs)" t="$(sj $c gears.left_main.touchdown_s)")"
done
for c in ow10 ow100; do
    C=$(echo $c | tr a-z A-Z)
    put "${C}_ALONE" "$(ev '%.3f' 'r - l' r="$(sj $c gears.right_main.touchdown_s)" l="$(sj $c gears.left_main.touchdown_s)")"
done
put ALONE_OK "$(yesno 'x > 0.02 && x < 0.1' x="$(ev '%.6g' 'r - l' r="$(sj ow10 gears.right_main.touchdown_s)" l="$(sj ow10 gears.left_main.touchdown_s)")")"
put OW10_COLLAPSE_S "$(ev '%.3f' x x="$(sj ow10 gears.left_main.collapse_s)")"
put OW10_STRIKE_POINT "$(sj ow10 belly_strike.point)"
put OW10_STRIKE_S "$(ev '%.3f' x x="$(sj ow10 belly_strike.t_s)")"
put KNEE_OFFSET "$(ev '%.1f' x x="$(sj ow10 gears.left_main.knee_offset_deg)")"
COLLAPSE_ANGLE=$(cfgval models/hl20.cfg collapse_angle_deg)
put COLLAPSE_ANGLE "$COLLAPSE_ANGLE"
free=$(max_angle ow10free left_main)
put FREE_END "$(cat "$TMP/ow10free/end")"
put FREE_ANGLE "$(ev '%.0f' x x="$free")"
put FREE_OK "$(yesno 'x > 90' x="$free")"
put OW100_MAXANGLE "$(ev '%.2f' 'a > b ? (a > c ? a : c) : (b > c ? b : c)' \
    a="$(sj ow100 gears.left_main.max_strut_angle_deg)" b="$(sj ow100 gears.right_main.max_strut_angle_deg)" \
    c="$(sj ow100 gears.nose.max_strut_angle_deg)")"

nose_delay=$(ev '%.3f' 'n - (l < r ? l : r)' n="$(sj two gears.nose.touchdown_s)" \
    l="$(sj two gears.left_main.touchdown_s)" r="$(sj two gears.right_main.touchdown_s)")
put NOSE_DELAY "$nose_delay"
put NOSE_DELAY_OK "$(yesno 'x > 0.3 && x < 0.7' x="$nose_delay")"
put MAIN_TD_GAP "$(ev '%.3f' 'abs(l - r)' l="$(sj two gears.left_main.touchdown_s)" r="$(sj two gears.right_main.touchdown_s)")"

# Impact peaks (the first stroke) against the two-wheel landing's. The
# paper: the failed (10 kN) landing compresses the left gear about 60% more
# and loads the main bearings 40-60% more; the held (100 kN) landing
# compresses more and loads the bearings more (no figure).
s2=$(sj two gears.left_main.impact_stroke_m) b2=$(sj two gears.left_main.impact_bearing_force_n)
for c in ow10 ow100; do
    C=$(echo $c | tr a-z A-Z)
    put "${C}_RSTROKE" "$(ev '%.2f' 's / s2' s="$(sj $c gears.left_main.impact_stroke_m)" s2="$s2")"
    put "${C}_RBEARING" "$(ev '%.2f' 'b / b2' b="$(sj $c gears.left_main.impact_bearing_force_n)" b2="$b2")"
done
put OW10_RSTROKE_OK "$(yesno 'x >= 1.5 && x <= 1.7' x="$(ev '%.6g' 's / s2' s="$(sj ow10 gears.left_main.impact_stroke_m)" s2="$s2")")"
put OW10_RBEARING_OK "$(yesno 'x >= 1.4 && x <= 1.6' x="$(ev '%.6g' 'b / b2' b="$(sj ow10 gears.left_main.impact_bearing_force_n)" b2="$b2")")"
put OW100_RSTROKE_OK "$(yesno 's > s2' s="$(sj ow100 gears.left_main.impact_stroke_m)" s2="$s2")"
put OW100_RBEARING_OK "$(yesno 'b > b2' b="$(sj ow100 gears.left_main.impact_bearing_force_n)" b2="$b2")"

# Sensitivity to the touchdown roll rate (the roll angle as the scenarios')
i=0
for r in $RATES; do
    i=$((i + 1))
    a="rr100_${r#-}" f="rr10_${r#-}"
    alone=$(ev '%.3f' 'r - l' r="$(sj $a gears.right_main.touchdown_s)" l="$(sj $a gears.left_main.touchdown_s)")
    rs100=$(ev '%.2f' 's / s2' s="$(sj $a gears.left_main.impact_stroke_m)" s2="$s2")
    rb100=$(ev '%.2f' 'b / b2' b="$(sj $a gears.left_main.impact_bearing_force_n)" b2="$b2")
    rs10=$(ev '%.2f' 's / s2' s="$(impact $f left_main stroke)" s2="$s2")
    rb10=$(ev '%.2f' 'b / b2' b="$(impact $f left_main bearing)" b2="$b2")
    if [ ! -s "$TMP/$f/summary.flat" ] && [ "$rs10" != n/a ]; then rs10="$rs10*" rb10="$rb10*"; fi
    ang=$(max_angle $f left_main)
    folds=$(yesno 'a > c' a="$ang" c="$COLLAPSE_ANGLE")
    label=$r
    [ "$r" = "$(cfgval $OW10 roll_rate_dps | sed 's/\.0*$//')" ] && label="$r (the scenarios')"
    put "SENS_ROW_$i" "| $label | $alone | $rs100 | $rb100 | $rs10 | $rb10 | $(ev '%.1f' x x="$ang") | $folds | $(cat "$TMP/$f/end") |"
    echo "$r $rs100 $rb100 $rs10 $rb10" >>"$TMP/sens.txt"
done
[ "$i" = 5 ] || die "the template's sensitivity table has 5 rows, RATES has $i"
# read across the table: the largest ratios, and whether the 100 kN stroke
# ratio grows as the roll rate grows (in magnitude, the order of RATES)
put SENS_SUMMARY "$(awk '
    function mx(a, b) { return (b != "n/a" && (a == "" || b + 0 > a + 0)) ? b : a }
    { s100 = mx(s100, $2); b100 = mx(b100, $3); s10 = mx(s10, $4); b10 = mx(b10, $5)
      if (NR > 1 && $2 + 0 <= prev + 0) mono = "no"; prev = $2 }
    END { if (mono == "") mono = "yes"
          printf "the largest ratios over the table are %s (stroke) and %s (bearing) with 10 kN, %s and %s with 100 kN; the 100 kN stroke ratio grows with the roll rate at every step: %s", s10, b10, s100, b100, mono }' "$TMP/sens.txt")"
put SENS_AGREES "$(awk '{ if ($4 != "n/a" && $4 + 0 >= 1.5 && $4 + 0 <= 1.7 && $5 + 0 >= 1.4 && $5 + 0 <= 1.6) n++ } END { print n ? "yes, at " n " of them" : "no" }' "$TMP/sens.txt")"

# ---- 2. the main gear's linkage: statics, solver, switch-on ----------------

# The HL-20 left main in its fold plane (y, z body axes), from models/hl20.cfg:
# strut hinge A, stay-strut joint C = A + strut_attach_m down the strut,
# stay-airframe ball B, link lengths (lower C-K, upper K-B), actuator's
# airframe point P; the knee K is the circles' intersection nearer A.
AY=-1.4 AZ=0.8 CATT=1.0 BY=-0.431 BZ=0.8 LLOW=0.707 LUP=0.707 PY=-0.896 PZ=0.75
statics=$(awk -v ay=$AY -v az=$AZ -v catt=$CATT -v by=$BY -v bz=$BZ -v ll=$LLOW -v lu=$LUP -v py=$PY -v pz=$PZ 'BEGIN {
    cy = ay; cz = az + catt
    dy = by - cy; dz = bz - cz; d = sqrt(dy * dy + dz * dz); uy = dy / d; uz = dz / d
    along = (ll * ll - lu * lu + d * d) / (2 * d); h = sqrt(ll * ll - along * along)
    my = cy + along * uy; mz = cz + along * uz
    k1y = my - h * uz; k1z = mz + h * uy; k2y = my + h * uz; k2z = mz - h * uy
    if ((k1y - ay) ^ 2 + (k1z - az) ^ 2 < (k2y - ay) ^ 2 + (k2z - az) ^ 2) { ky = k1y; kz = k1z } else { ky = k2y; kz = k2z }
    ey = ky - py; ez = kz - pz; e = sqrt(ey * ey + ez * ez); fy = ey / e; fz = ez / e
    mb = (ky - by) * fz - (kz - bz) * fy          # the unit actuator force moment about B, (r_BK x F)_x
    n = -mb / (cy - by)                            # the strut force on the stay along z, per (r_BC x z)_x
    printf "%.6f %.6f %.6f %.6f %.6f %.6f\n", ky, kz, atan2(h / ll, sqrt(1 - (h / ll) ^ 2)) * 45 / atan2(1, 1), mb, (n < 0 ? -n : n), cz }')
KY=$(field 1 $statics) KZ=$(field 2 $statics) OFFSET_HAND=$(field 3 $statics) MB=$(field 4 $statics) NRATIO=$(field 5 $statics) CZ=$(field 6 $statics)
put ST_B "($BY, $BZ)"
put ST_C "($AY, $(ev '%g' x x=$CZ))"
put ST_K "($(ev '%.3f' x x=$KY), $(ev '%.3f' x x=$KZ))"
put ST_P "($PY, $PZ)"
put ST_MB "$(ev '%.4f' x x=$MB)"
put ST_RBC "$(ev '%.3f' 'c - b' c=$AY b=$BY)"
put ST_RATIO "$(ev '%.3f' x x=$NRATIO)"
put ST_OFFSET_HAND "$(ev '%.2f' x x=$OFFSET_HAND)"
put ST_OFFSET_RUN "$(ev '%.2f' x x="$(sj ow100 gears.left_main.knee_offset_deg)")"
put ST_OFFSET_OK "$(yesno 'abs(a - b) < 0.01' a=$OFFSET_HAND b="$(sj ow100 gears.left_main.knee_offset_deg)")"
G0=9.80665
for c in ow10 ow100; do
    C=$(echo $c | tr a-z A-Z)
    F=$(cfgval models/hl20.cfg force_n)
    [ $c = ow100 ] && F=$(cfgval $OW100 force_n)
    pre=$(sj $c gears.left_main.bearing_preload_n)
    put "${C}_F_KN" "$(ev '%.0f' 'x / 1000' x="$F")"
    put "${C}_ST_HAND_KN" "$(ev '%.1f' 'r * f / 1000' r=$NRATIO f="$F")"
    put "${C}_ST_RUN_KN" "$(ev '%.1f' 'x / 1000' x="$pre")"
    put "${C}_ST_RUN_RATIO" "$(ev '%.3f' 'p / f' p="$pre" f="$F")"
    put "${C}_ST_WEIGHT_KG" "$(ev '%.0f' '(p - r * f) / g' p="$pre" r=$NRATIO f="$F" g=$G0)"
    put "${C}_ST_BOUND_OK" "$(yesno 'p < 0.6 * f' p="$pre" f="$F")"
done

# ODE's CFM x10 and /10: the largest change of any peak load
worst=0 worst_where=""
for c in two ow10 ow100; do
    C=$(echo $c | tr a-z A-Z)
    for d in up down; do
        ch=$(cfm_change $c "${c}_cfm_$d")
        v=$(field 1 $ch) k=$(field 2 $ch)
        D=$(echo $d | tr a-z A-Z)
        put "CFM_${C}_${D}" "$(ev '%.3f' '100 * x' x="$v")"
        put "CFM_${C}_${D}_KEY" "$k"
        if [ "$(ev '%d' 'a > b' a="$v" b="$worst")" = 1 ]; then
            worst=$v worst_where="$k, \`$(sj $c scenario)\` with solver.cfm = $(ev '%g' "x $([ $d = up ] && echo '*' || echo '/') 10" x=$CFM0)"
        fi
    done
done
put CFM0 "$CFM0"
put CFM_WORST "$(ev '%.3f' '100 * x' x="$worst")"
put CFM_WORST_WHERE "$worst_where"
put CFM_OK "$(yesno 'x < 0.01' x="$worst")"

# No load peak before the first touchdown
for c in two ow10 ow100; do
    C=$(echo $c | tr a-z A-Z)
    p=$(peaks_vs_touchdown $c)
    td=$(field 1 $p) e=$(field 2 $p)
    put "PK_${C}_TD" "$(ev '%.3f' x x="$td")"
    put "PK_${C}_BEARING_S" "$(ev '%.3f' x x="$(sj $c gears.left_main.peak_bearing_force_s)")"
    put "PK_${C}_EARLIEST" "$(ev '%.3f' x x="$e")"
    put "PK_${C}_EARLIEST_KEY" "$(field 3 $p)"
    put "PK_${C}_OK" "$(yesno 'e >= t && b >= t' e="$e" t="$td" b="$(sj $c gears.left_main.peak_bearing_force_s)")"
done

# ---- 3. side loads, spin-up and spring-back ---------------------------------

put CRAB_END "$(sj crab end_reason)"
for g in left_main right_main; do
    G=$(echo $g | sed 's/_main//' | tr a-z A-Z)
    lat=$(sj crab gears.$g.peak_tyre_lateral_n) nor=$(sj crab gears.$g.peak_tyre_normal_n)
    put "CRAB_${G}_LAT" "$(ev '%.1f' 'x / 1000' x="$lat")"
    put "CRAB_${G}_LAT_S" "$(ev '%.3f' x x="$(sj crab gears.$g.peak_tyre_lateral_s)")"
    put "CRAB_${G}_NORMAL" "$(ev '%.1f' 'x / 1000' x="$nor")"
    put "CRAB_${G}_RATIO" "$(ev '%.2f' 'a / b' a="$lat" b="$nor")"
    put "CRAB_${G}_OK" "$(yesno 'a >= 0.3 * b' a="$lat" b="$nor")"
    if [ "$(sj crab gears.$g.collapsed)" = true ]; then
        put "CRAB_${G}_STATE" "folded at $(ev '%.3f' x x="$(sj crab gears.$g.collapse_s)") s"
    else
        put "CRAB_${G}_STATE" "held"
    fi
    put "TWO_${G}_LAT" "$(ev '%.3g' x x="$(sj two gears.$g.peak_tyre_lateral_n)")"
done
for g in left_main nose; do
    G=$(echo $g | sed 's/_main//' | tr a-z A-Z)
    for k in drag_aft spring_back; do
        K=$(echo $k | tr a-z A-Z)
        a=$(sj two gears.$g.peak_${k}_n) b=$(sj two_fine gears.$g.peak_${k}_n)
        put "SU_${G}_${K}" "$(ev '%.1f' 'x / 1000' x="$a")"
        put "SU_${G}_${K}_S" "$(ev '%.3f' x x="$(sj two gears.$g.peak_${k}_s)")"
        put "SU_${G}_${K}_FINE" "$(ev '%.1f' 'x / 1000' x="$b")"
        put "SU_${G}_${K}_DIFF" "$(ev '%.2f' '100 * abs(a - b) / b' a="$a" b="$b")"
    done
    put "SU_${G}_TD" "$(ev '%.3f' x x="$(sj two gears.$g.touchdown_s)")"
    put "SU_${G}_OK" "$(yesno 'abs(a - b) / b < 0.03 && abs(c - d) / d < 0.03' \
        a="$(sj two gears.$g.peak_drag_aft_n)" b="$(sj two_fine gears.$g.peak_drag_aft_n)" \
        c="$(sj two gears.$g.peak_spring_back_n)" d="$(sj two_fine gears.$g.peak_spring_back_n)")"
done

# ---- 4. step-size convergence -----------------------------------------------

for pair in two:left_main two:nose ow100:left_main ow10:left_main drop:left_main; do
    c=${pair%%:*} g=${pair#*:}
    K=$(echo "${c}_$g" | sed 's/_main//' | tr a-z A-Z)
    sc=$(sj $c gears.$g.max_stroke_m) sf=$(sj ${c}_fine gears.$g.max_stroke_m)
    bc=$(sj $c gears.$g.peak_bearing_force_n) bf=$(sj ${c}_fine gears.$g.peak_bearing_force_n)
    ic=$(sj $c gears.$g.impact_stroke_m) ifn=$(sj ${c}_fine gears.$g.impact_stroke_m)
    put "CONV_${K}_DT" "$(ev '%g' 'x * 1000' x="$(sj $c dt_s)")"
    put "CONV_${K}_I" "$(ev '%.4f' x x="$ic")"
    put "CONV_${K}_IF" "$(ev '%.4f' x x="$ifn")"
    put "CONV_${K}_IE" "$(ev '%.2f' '100 * abs(a - b) / b' a="$ic" b="$ifn")"
    put "CONV_${K}_S" "$(ev '%.4f' x x="$sc")"
    put "CONV_${K}_SF" "$(ev '%.4f' x x="$sf")"
    put "CONV_${K}_SE" "$(ev '%.2f' '100 * abs(a - b) / b' a="$sc" b="$sf")"
    put "CONV_${K}_B" "$(ev '%.1f' 'x / 1000' x="$bc")"
    put "CONV_${K}_BF" "$(ev '%.1f' 'x / 1000' x="$bf")"
    put "CONV_${K}_BE" "$(ev '%.2f' '100 * abs(a - b) / b' a="$bc" b="$bf")"
    put "CONV_${K}_OK" "$(yesno 'abs(a - b) / b < 0.03 && abs(c - d) / d < 0.03 && abs(e - f) / f < 0.03' \
        a="$sc" b="$sf" c="$bc" d="$bf" e="$ic" f="$ifn")"
done

# ---- 5. drop test -----------------------------------------------------------

# gear mass of the HL-20 left main (models/hl20.cfg): strut 1.0 m x 0.02 m^2 x
# 7500 kg/m^3, two stay links 0.707 m x 0.02 m^2 x 7500 kg/m^3, extension 240 kg,
# wheel 60 kg
GEAR_KG=$(ev '%.2f' '1.0 * 0.02 * 7500 + 2 * 0.707 * 0.02 * 7500 + 240 + 60')
carriage=$(sj drop drop_test.carriage_mass_kg) v=$(sj drop drop_test.sink_speed_mps)
hand=$(ev '%.0f' '0.5 * (m + g) * v * v' m="$carriage" g="$GEAR_KG" v="$v")
input=$(sj drop drop_test.input_energy_j) absorbed=$(sj drop drop_test.energy_absorbed_j)
put DROP_CARRIAGE "$(ev '%.0f' x x="$carriage")"
put DROP_GEAR_KG "$GEAR_KG"
put DROP_V "$v"
put DROP_HAND_KJ "$(ev '%.2f' 'x / 1000' x="$hand")"
put DROP_INPUT_KJ "$(ev '%.2f' 'x / 1000' x="$input")"
put DROP_INPUT_ERR "$(ev '%.2f' '100 * abs(a - b) / b' a="$input" b="$hand")"
put DROP_ABSORBED_KJ "$(ev '%.2f' 'x / 1000' x="$absorbed")"
put DROP_OLEO_KJ "$(ev '%.2f' 'x / 1000' x="$(sj drop drop_test.oleo_energy_j)")"
put DROP_TYRE_KJ "$(ev '%.2f' 'x / 1000' x="$(sj drop drop_test.tyre_energy_j)")"
put DROP_BALANCE "$(ev '%.3f' 'a / b' a="$absorbed" b="$input")"
put DROP_BALANCE_OK "$(yesno 'abs(a - b) / b < 0.03' a="$absorbed" b="$input")"
eff=$(sj drop drop_test.shock_absorber_efficiency)
put DROP_EFF "$(ev '%.2f' x x="$eff")"
put DROP_EFF_OK "$(yesno 'x >= 0.6 && x <= 0.95' x="$eff")"
put DROP_PEAK_KN "$(ev '%.1f' 'x / 1000' x="$(sj drop drop_test.peak_vertical_force_n)")"
put DROP_STROKE "$(ev '%.3f' x x="$(sj drop drop_test.max_stroke_m)")"
# tyre bottoming: the limit drop and a harder one
put BOTTOM_DEFL "$(cfgval models/hl20.cfg bottoming_deflection_m)"
for c in drop drophard; do
    C=$(echo $c | tr a-z A-Z)
    put "${C}_SINK" "$(sj $c drop_test.sink_speed_mps)"
    put "${C}_DEFL" "$(ev '%.4f' x x="$(sj $c gears.left_main.max_tyre_deflection_m)")"
    put "${C}_BOTTOMED" "$(sj $c gears.left_main.bottomed)"
    put "${C}_TYRE_KN" "$(ev '%.1f' 'x / 1000' x="$(sj $c gears.left_main.peak_tyre_normal_n)")"
    put "${C}_GSTROKE" "$(ev '%.3f' x x="$(sj $c gears.left_main.max_stroke_m)")"
done
ok=$(yesno 'a < d && b > d && b < d + 0.02' a="$(sj drop gears.left_main.max_tyre_deflection_m)" \
    b="$(sj drophard gears.left_main.max_tyre_deflection_m)" d="$(cfgval models/hl20.cfg bottoming_deflection_m)")
if [ "$(sj drop gears.left_main.bottomed)" != false ] || [ "$(sj drophard gears.left_main.bottomed)" != true ]; then ok=no; fi
put BOTTOM_OK "$ok"

# ---- 6. gear retraction and extension ----------------------------------------

put RT_END "$(sj retract end_reason)"
put RT_T "$(ev '%.1f' x x="$(sj retract duration_s)")"
put RT_COLLAPSED "$(sj retract collapsed)"
for g in left_main right_main; do
    G=$(echo $g | sed 's/_main//' | tr a-z A-Z)
    put "RT_${G}_STOWED" "$(sj retract gears.$g.retraction.stowed)"
    put "RT_${G}_STOWED_ANGLE" "$(ev '%.0f' x x="$(sj retract gears.$g.retraction.stowed_angle_deg)")"
    put "RT_${G}_RETRACT_S" "$(ev '%.2f' x x="$(sj retract gears.$g.retraction.retract_commanded_s)")"
    put "RT_${G}_TIME" "$(ev '%.3f' x x="$(sj retract gears.$g.retraction.retraction_time_s)")"
    put "RT_${G}_EXTEND_S" "$(ev '%.2f' x x="$(sj retract gears.$g.retraction.extend_commanded_s)")"
    put "RT_${G}_EXT_TIME" "$(ev '%.3f' x x="$(sj retract gears.$g.retraction.extension_time_s)")"
    put "RT_${G}_PEAK_MPA" "$(ev '%.2f' 'x / 1e6' x="$(sj retract gears.$g.jack.peak_pressure_pa)")"
    put "RT_${G}_HEAD_MPA" "$(ev '%.2f' 'x / 1e6' x="$(sj retract gears.$g.jack.peak_head_pressure_pa)")"
    put "RT_${G}_ANN_MPA" "$(ev '%.2f' 'x / 1e6' x="$(sj retract gears.$g.jack.peak_annulus_pressure_pa)")"
    put "RT_${G}_RELIEF" "$(sj retract gears.$g.jack.relief_opened)"
    put "RT_${G}_MINX" "$(ev '%.4f' x x="$(sj retract gears.$g.jack.min_extension_m)")"
    put "RT_${G}_MAXX" "$(ev '%.4f' x x="$(sj retract gears.$g.jack.max_extension_m)")"
    put "RT_${G}_LOCKED" "$(sj retract gears.$g.lock.locked_at_end)"
    put "RT_${G}_UNLOCKED_S" "$(ev '%.3f' x x="$(sj retract gears.$g.lock.unlocked_s)")"
done
put RT_SUPPLY_MPA "$(ev '%.2f' 'x / 1e6' x="$(cfgval models/hl20_retractable.cfg supply_pressure_pa)")"
put RT_RELIEF_MPA "$(ev '%.2f' 'x / 1e6' x="$(cfgval models/hl20_retractable.cfg relief_pressure_pa)")"
put RT_STROKE "$(cfgval models/hl20_retractable.cfg stroke_m)"
put RT_CUSHION_MM "$(ev '%.0f' '1000 * x' x="$(cfgval models/hl20_retractable.cfg cushion_length_m)")"
# when the left jack's annulus first reaches its (sampled) peak, and where the gear and the jack are then
pk=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "left_main.jack_annulus_pressure_pa") p = i
                          if ($i == "left_main.strut_angle_deg") a = i; if ($i == "left_main.jack_extension_m") x = i }
                        next }
              $p + 0 > best + 0 || NR == 2 { best = $p; t = $1; ang = $a; ext = $x }
              END { print t, best, ang, ext }' "$TMP/retract/timeseries.csv")
put RT_ANN_PEAK_S "$(ev '%.2f' x x="$(field 1 $pk)")"
put RT_ANN_PEAK_ANGLE "$(ev '%.1f' x x="$(field 3 $pk)")"
put RT_ANN_PEAK_TO_END_MM "$(ev '%.1f' '1000 * (s - x)' s="$(cfgval models/hl20_retractable.cfg stroke_m)" x="$(field 4 $pk)")"

# ---- 7. braked rollout against a hand calculation ---------------------------

# HL-20 (models/hl20.cfg): airframe.mass_kg is the whole vehicle's, gear included
M_HL20=$(cfgval models/hl20.cfg mass_kg)
A_N=3.5 A_M=0.6      # nose gear ahead of / mains behind the CG (hinge_m x), m
RHO=1.225            # environment.air_density_kgpm3 (default)
RR=0.02 G0=9.80665   # tyre.rolling_resistance (default); gravity (default)
# Magic-Formula shape of lg_tyre.c (B 10, C 1.9, E 0.97 by default) at slip s
mf() { ev '%.4f' 'sin(1.9 * atan(10 * s - 0.97 * (10 * s - atan(10 * s))))' s="$1"; }
F_TARGET=$(mf 0.12) F_LOCKED=$(mf 1)
put BR_MASS "$(ev '%.0f' x x="$M_HL20")"
put BR_F_TARGET "$F_TARGET"
put BR_F_LOCKED "$F_LOCKED"
t_b=$(sj brake brake_start_s) t_s=$(sj brake stop_s)
V0=$(ts brake airframe.u_mps at "$t_b")
H=$(ts brake airframe.height_m at "$t_b")
LIFT=$(ts brake airframe.lift_n mean "$t_b" "$t_s")
# the drag area of the model's aero data (CD S) at the brake start: drag / (rho V^2 / 2)
CDS=$(ev '%.4g' 'd / (0.5 * rho * v * v)' d="$(ts brake airframe.drag_n at "$t_b")" rho=$RHO \
    v="$(ts brake airframe.airspeed_mps at "$t_b")")
put BR_CDS "$(ev '%.2f' x x="$CDS")"
put BR_V0 "$(ev '%.1f' x x="$V0")"
put BR_H "$(ev '%.2f' x x="$H")"
put BR_LIFT_KN "$(ev '%.1f' 'x / 1000' x="$LIFT")"
put BR_TB "$(ev '%.3f' x x="$t_b")"
# s = m/(2k) ln(1 + k V0^2 / (m a0)), k = rho CdS / 2, a0 = (mu_eff N_m + rr N_n) / m,
# N_m = W' a_n / (a_n + a_m + mu_eff h) (braking moment moves load to the nose), W' = m g - lift
hand_stop() {
    ev '%.0f' 'm / (2 * k) * log(1 + k * v * v / (m * ((u * nm + rr * (w - nm)) / m)))' \
        m="$M_HL20" k="$(ev '%.6g' '0.5 * rho * cds' rho=$RHO cds=$CDS)" v="$V0" u="$1" rr=$RR \
        w="$(ev '%.6g' 'm * g - l' m="$M_HL20" g=$G0 l="$LIFT")" \
        nm="$(ev '%.6g' '(m * g - l) * an / (an + am + u * h)' m="$M_HL20" g=$G0 l="$LIFT" an=$A_N am=$A_M u="$1" h="$H")"
}
for case in brake:0.8:$F_TARGET locked:0.8:$F_LOCKED wet:0.5:$F_TARGET; do
    c=${case%%:*} rest=${case#*:}; mu=${rest%%:*} f=${rest#*:}
    C=$(echo $c | tr a-z A-Z)
    mu_eff=$(ev '%.3f' 'm * f' m="$mu" f="$f")
    sim=$(sj $c stopping_distance_m) h=$(hand_stop "$mu_eff")
    put "BR_${C}_MU" "$mu_eff"
    put "BR_${C}_SIM" "$(ev '%.0f' x x="$sim")"
    put "BR_${C}_HAND" "$h"
    put "BR_${C}_ERR" "$(ev '%+.1f' '100 * (a - b) / b' a="$sim" b="$h")"
    put "BR_${C}_BAND" "$(ev '%.0f' '100 * x' x="$(sj $c gears.left_main.slip_in_band_fraction)")"
    put "BR_${C}_END" "$(sj $c end_reason)"
done
put BR_PATCHES_SIM "$(ev '%.0f' x x="$(sj patches stopping_distance_m)")"
put BR_PATCHES_OK "$(yesno 'p > d && p < w' p="$(sj patches stopping_distance_m)" d="$(sj brake stopping_distance_m)" w="$(sj wet stopping_distance_m)")"
put BR_ORDER_OK "$(yesno 'a < l && a < w' a="$(sj brake stopping_distance_m)" l="$(sj locked stopping_distance_m)" w="$(sj wet stopping_distance_m)")"

# ---- 8. parked without drift ------------------------------------------------

for c in slope side; do
    C=$(echo $c | tr a-z A-Z)
    drift=$(ev '%.4g' '1000 * hypot(x1 - x0, y1 - y0)' x0="$(ts $c airframe.xe_m at 5)" y0="$(ts $c airframe.ye_m at 5)" \
        x1="$(ts $c airframe.xe_m at 65)" y1="$(ts $c airframe.ye_m at 65)")
    fx=$(ts $c left_main.tyre_longitudinal_n spread 55 65)
    fy=$(ts $c left_main.tyre_lateral_n spread 55 65)
    put "${C}_DRIFT_MM" "$drift"
    put "${C}_FX_SPREAD" "$(ev '%.2g' x x="$fx")"
    put "${C}_FY_SPREAD" "$(ev '%.2g' x x="$fy")"
    fz=$(ts $c left_main.tyre_normal_n at 65)
    put "${C}_FZ_KN" "$(ev '%.1f' 'x / 1000' x="$fz")"
    put "${C}_SPREAD_LIMIT" "$(ev '%.1f' '5e-4 * x' x="$fz")"
    put "${C}_OK" "$(yesno 'd < 1 && a < 5e-4 * z && b < 5e-4 * z' d="$drift" a="$fx" b="$fy" z="$fz")"
done
rel=$(sj released horizontal_displacement_m)
put RELEASED_M "$(ev '%.2f' x x="$rel")"
put RELEASED_OK "$(yesno 'x > 0.5' x="$rel")"
normal=$(ev '%.6g' 'a + b + c' a="$(ts side left_main.tyre_normal_n at 65)" b="$(ts side right_main.tyre_normal_n at 65)" \
    c="$(ts side nose.tyre_normal_n at 65)")
put SIDE_LIMIT_KN "$(ev '%.1f' '0.3 * x / 1000' x="$normal")"
put SIDE_WEIGHT_KN "$(ev '%.1f' 'x / 1000' x="$normal")"
y45=$(ts side45 airframe.ye_m at 10)
put SIDE45_M "$(ev '%.1f' 'x - y' x="$y45" y="$(ts side45 airframe.ye_m at 0)")"
put SIDE45_OK "$(yesno 'x > 1' x="$(ev '%.6g' 'x - y' x="$y45" y="$(ts side45 airframe.ye_m at 0)")")"

# ---- 9. taxi turn and castoring -----------------------------------------------

steer=$(ts taxi nose.steer_angle_deg at 8)
radius=$(ev '%.2f' 'hypot(u, v) / (r * pi / 180)' u="$(ts taxi airframe.vxe_mps at 8)" v="$(ts taxi airframe.vye_mps at 8)" \
    r="$(ts taxi airframe.r_dps at 8)")
ack=$(ev '%.2f' 'hypot((an + am) / tan(d * pi / 180), am)' an=$A_N am=$A_M d="$steer")
put TAXI_STEER "$(ev '%.2f' x x="$steer")"
put TAXI_R "$radius"
put TAXI_ACK "$ack"
put TAXI_ERR "$(ev '%+.1f' '100 * (a - b) / b' a="$radius" b="$ack")"
put TAXI_OK "$(yesno 'abs(a - b) / b < 0.10' a="$radius" b="$ack")"
early=$(ts castor nose.steer_angle_deg maxabs 0 1.999)
late=$(ts castor nose.steer_angle_deg maxabs 6.001 8)
put CASTOR_EARLY "$(ev '%.2f' x x="$early")"
put CASTOR_LATE "$(ev '%.3f' x x="$late")"
put CASTOR_OK "$(yesno 'l < 0.2 * e && l < 1' l="$late" e="$early")"

# ---- 10. bump ---------------------------------------------------------------

b10=$(sj bump10 gears.nose.peak_oleo_force_n) b30=$(sj bump30 gears.nose.peak_oleo_force_n)
put BUMP10_KN "$(ev '%.1f' 'x / 1000' x="$b10")"
put BUMP30_KN "$(ev '%.1f' 'x / 1000' x="$b30")"
put BUMP_STATIC_KN "$(ev '%.1f' 'x / 1000' x="$(ts bump10 nose.oleo_force_n mean 2 3.4)")"
put BUMP_OK "$(yesno 'b > 1.1 * a' a="$b10" b="$b30")"

# ---- 11. carrier arrested landing -------------------------------------------

# fighter (models/fighter.cfg): airframe.mass_kg is the whole vehicle's, gear included
M_FIGHTER=$(cfgval models/fighter.cfg mass_kg)
put FIGHTER_MASS "$(ev '%.0f' x x="$M_FIGHTER")"
P=$(awk '$1 == "plateau_n" { sub(/;.*/, "", $3); print $3; exit }' scenarios/carrier_deck_ss5.cfg)
RISE=$(awk '$1 == "rise_m" { sub(/;.*/, "", $3); print $3; exit }' scenarios/carrier_deck_ss5.cfg)
CDAMP=$(awk '$1 == "damping_nspm" { sub(/;.*/, "", $3); print $3; exit }' scenarios/carrier_deck_ss5.cfg)
LIMIT=$(awk '$1 == "max_runout_m" { sub(/;.*/, "", $3); print $3; exit }' scenarios/carrier_deck_ss5.cfg)
put ARREST_PLATEAU_KN "$(ev '%.0f' 'x / 1000' x="$P")"
put ARREST_RISE "$RISE"
put ARREST_DAMP "$CDAMP"
put ARREST_LIMIT "$LIMIT"
for c in calm ss5; do
    C=$(echo $c | tr a-z A-Z)
    td=$(sj $c gears.left_main.touchdown_s)
    put "${C}_TD" "$(ev '%.3f' x x="$td")"
    put "${C}_DECK_UP" "$(ev '%.2f' 'abs(x) < 0.005 ? 0 : x' x="$(ts $c deck.vertical_speed_mps at "$td")")"
    put "${C}_SINK" "$(ev '%.2f' x x="$(sj $c gears.left_main.touchdown_sink_mps)")"
    put "${C}_TYRE_KN" "$(ev '%.0f' 'x / 1000' x="$(sj $c gears.left_main.peak_tyre_normal_n)")"
    te=$(sj $c hook.engage_s)
    put "${C}_ENGAGE_S" "$(ev '%.3f' x x="$te")"
    ve=$(ts $c airframe.u_mps at "$te")
    put "${C}_VE" "$(ev '%.1f' x x="$ve")"
    runout=$(sj $c hook.max_runout_m)
    put "${C}_RUNOUT" "$(ev '%.1f' x x="$runout")"
    # engine alone: m v dv/dr = -(P + c v) from the engagement speed, plus the rise
    hand=$(ev '%.1f' 'm / c * (v - p / c * log(1 + c * v / p)) + rise / 2' m="$M_FIGHTER" c="$CDAMP" v="$ve" p="$P" rise="$RISE")
    put "${C}_RUNOUT_HAND" "$hand"
    put "${C}_RUNOUT_ERR" "$(ev '%+.1f' '100 * (a - b) / b' a="$runout" b="$hand")"
    put "${C}_END" "$(sj $c end_reason)"
    put "${C}_OK" "$(yesno 'r > 20 && r < lim' r="$runout" lim="$LIMIT")"
done
dsink=$(ev '%.6g' 'a - b' a="$(sj ss5 gears.left_main.touchdown_sink_mps)" b="$(sj calm gears.left_main.touchdown_sink_mps)")
up=$(ts ss5 deck.vertical_speed_mps at "$(sj ss5 gears.left_main.touchdown_s)")
put SINK_DIFF "$(ev '%.2f' x x="$dsink")"
put SINK_DIFF_OK "$(yesno 'abs(d - u) < 0.15 * u' d="$dsink" u="$up")"

# ---- 12. shimmy: the time simulation against the numerical linearisation ------

# lgsim shimmy on the scenario at a converged step (0.125 ms) with a small
# kick (linear), as tests/test_shimmy_study.c runs it: each speed's fit and,
# in the same table, the eigenvalues of the linearisation about that case's
# steady roll (five states: the swivel, the tyre's side force and the
# strut's lateral bending), first with the airframe held on the
# rolling-road rig (as the linearisation holds it), then free.
SHIMMY_SPEEDS="50,55,60,65,70"
SHIMMY_FINE="--kick-deg 0.1 --set dt_s=0.000125"
SHIMMY_RIG="--release-s 1.5 --set rolling_road.from_s=1.5"
put SHIMMY_SPEEDS "$SHIMMY_SPEEDS"
put SHIMMY_FINE "$SHIMMY_FINE"
put SHIMMY_RIG "$SHIMMY_RIG"
echo "gen_validation: shimmy on the rolling road" >&2
"$LGSIM" shimmy scenarios/hl20_shimmy.cfg --speed "$SHIMMY_SPEEDS" $SHIMMY_FINE $SHIMMY_RIG --set duration_s=4 --jobs 2 \
    --out "$TMP/shimmy_rig" >/dev/null || die "shimmy on the rolling road failed"
echo "gen_validation: shimmy" >&2
"$LGSIM" shimmy scenarios/hl20_shimmy.cfg --speed "$SHIMMY_SPEEDS" $SHIMMY_FINE --jobs 2 --out "$TMP/shimmy" >/dev/null ||
    die "shimmy: $LGSIM shimmy scenarios/hl20_shimmy.cfg --speed $SHIMMY_SPEEDS $SHIMMY_FINE failed"
# shimmy.csv's field by column name in data row R (1 = the first), of the
# study in $SHIMMY_DIR
sc() {
    awk -F, -v col="$1" -v row="$2" '
        NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
        NR == row + 1 { if (c && $c != "") print $c; else print "null"; found = 1; exit }
        END { if (!c || !found) exit 1 }' "$SHIMMY_DIR/shimmy.csv" || die "$SHIMMY_DIR/shimmy.csv has no $1 in row $2"
}
# where each damping ratio crosses 0 upward, linearly between the speeds
crossing() {
    awk -F, -v col="$1" '
        NR == 1 { for (i = 1; i <= NF; i++) { if ($i == col) c = i; if ($i == "speed_mps") s = i }; next }
        { if (NR > 2 && pz < 0 && $c >= 0) { printf "%.6g", pv + ($s - pv) * pz / (pz - $c); found = 1; exit }
          pv = $s; pz = $c }
        END { if (!found) print "null" }' "$SHIMMY_DIR/shimmy.csv"
}
for case in rig free; do
    if [ $case = rig ]; then SHIMMY_DIR="$TMP/shimmy_rig" tag=SHIMMY_RIGHELD; else SHIMMY_DIR="$TMP/shimmy" tag=SHIMMY; fi
    n_rows=$(awk 'END { print NR - 1 }' "$SHIMMY_DIR/shimmy.csv")
    [ "$n_rows" = 5 ] || die "shimmy.csv ($case): expected 5 speeds, got $n_rows"
    [ "$(sc lin_states 1)" = 5 ] || die "shimmy.csv ($case): the linearisation has no strut bending"
    fmax=0 dz=0
    for r in $(seq 1 "$n_rows"); do
        v=$(sc speed_mps $r) fs=$(sc frequency_hz $r) zs=$(sc damping_ratio $r)
        fl=$(sc lin_frequency_hz $r) zl=$(sc lin_damping_ratio $r) nn=$(sc tyre_normal_n $r)
        fb=$(sc lin_bending_frequency_hz $r) zb=$(sc lin_bending_damping_ratio $r) tr=$(sc lin_trail_m $r)
        put "${tag}_ROW$r" "| $(ev '%.0f' x x="$v") | $(ev '%.2f' x x="$fs") | $(ev '%.2f' x x="$fl") | $(ev '%+.4f' x x="$zs") | $(ev '%+.4f' x x="$zl") | $(ev '%.1f' x x="$fb") | $(ev '%.3f' x x="$zb") | $(ev '%.1f' 'x / 1000' x="$nn") | $(ev '%.1f' 'x * 1000' x="$tr") |"
        fmax=$(ev '%.6g' 'd > m ? d : m' d="$(ev '%.6g' '100 * abs(a - b) / a' a="$fs" b="$fl")" m="$fmax")
        [ "$r" -gt 1 ] && dz=$(ev '%.6g' 'd > m ? d : m' d="$(ev '%.6g' 'abs(a - b)' a="$zs" b="$zl")" m="$dz")
    done
    put "${tag}_LIN_FMAX" "$(ev '%.1f' x x="$fmax")"
    put "${tag}_DZ" "$(ev '%.4f' x x="$dz")"
    vb_sim=$(crossing damping_ratio) vb_lin=$(crossing lin_damping_ratio)
    put "${tag}_VB_SIM" "$(ev '%.1f' x x="$vb_sim")"
    put "${tag}_VB_LIN" "$(ev '%.1f' x x="$vb_lin")"
    put "${tag}_VB_DIFF" "$(ev '%.2f' 'abs(a - b)' a="$vb_sim" b="$vb_lin")"
done
put SHIMMY_PITCH "$(ev '%.1f' x x="$(SHIMMY_DIR="$TMP/shimmy"; sc pitch_deg 3)")"

# the time simulation's edge as the step shrinks, with the scenario's own kick
for q in 1 2 4; do
    dt=$(ev '%.6g' '0.0005 / q' q="$q")
    echo "gen_validation: shimmy at dt_s = $dt" >&2
    "$LGSIM" shimmy scenarios/hl20_shimmy.cfg --speed 50,55,60,65,70 --set dt_s="$dt" --jobs 2 \
        --out "$TMP/shimmy_dt$q" >/dev/null || die "shimmy at dt_s = $dt failed"
    SHIMMY_DIR="$TMP/shimmy_dt$q"
    put "SHIMMY_VB_DT$q" "$(ev '%.1f' x x="$(crossing damping_ratio)")"
done
put SHIMMY_DT2 "$(ev '%.3g' '0.5 / 2' )"
put SHIMMY_DT4 "$(ev '%.3g' '0.5 / 4' )"

# the rigid mount: the nose strut laterally rigid and the airframe held on
# the rolling road, a 0.1 deg kick, 0.125 ms; the linearisation's columns are
# then the rigid-mount model's (test_swivel_roll.c)
SHIMMY_RIGID_ARGS="--speed 45,50,55,60,65,70 --kick-deg 0.1 --set model.gears.nose.strut_bending.stiffness_nmprad=1e9 --set dt_s=0.000125 $SHIMMY_RIG --set duration_s=3.5"
put SHIMMY_RIGID_ARGS "$SHIMMY_RIGID_ARGS"
echo "gen_validation: shimmy, rigid strut" >&2
"$LGSIM" shimmy scenarios/hl20_shimmy.cfg $SHIMMY_RIGID_ARGS --jobs 2 --out "$TMP/shimmy_rigid" >/dev/null ||
    die "shimmy (rigid strut) failed"
SHIMMY_DIR="$TMP/shimmy_rigid"
dmin=1 dmax=-1 frig=0
for r in 1 2 3 4 5 6; do
    v=$(sc speed_mps $r) fs=$(sc frequency_hz $r) zs=$(sc damping_ratio $r)
    fl=$(sc lin_frequency_hz $r) zl=$(sc lin_damping_ratio $r) nn=$(sc tyre_normal_n $r)
    put "SHIMMY_RIGID_ROW$r" "| $(ev '%.0f' x x="$v") | $(ev '%.2f' x x="$fs") | $(ev '%.2f' x x="$fl") | $(ev '%+.3f' x x="$zs") | $(ev '%+.3f' x x="$zl") | $(ev '%.1f' 'x / 1000' x="$nn") |"
    d=$(ev '%.6g' 'a - b' a="$zs" b="$zl")
    dmin=$(ev '%.6g' 'd < m ? d : m' d="$d" m="$dmin") dmax=$(ev '%.6g' 'd > m ? d : m' d="$d" m="$dmax")
    frig=$(ev '%.6g' 'd > m ? d : m' d="$(ev '%.6g' '100 * abs(a - b) / a' a="$fs" b="$fl")" m="$frig")
done
put SHIMMY_RIGID_FMAX "$(ev '%.1f' x x="$frig")"
put SHIMMY_RIGID_DMIN "$(ev '%.4f' x x="$dmin")"
put SHIMMY_RIGID_DMAX "$(ev '%.4f' x x="$dmax")"

# free play and limit cycles: a centring torque link of 2e4 N m/rad without
# and with 1 deg of free play, 10 s runs (a limit cycle takes seconds to form)
LINK="model.gears.nose.steering.torsion_stiffness_nmprad=2e4"
for fp in 0 1; do
    echo "gen_validation: shimmy, torque link, free play $fp deg" >&2
    "$LGSIM" shimmy scenarios/hl20_shimmy.cfg --speed 10:80:8 --set "$LINK" --set model.gears.nose.steering.free_play_deg=$fp \
        --set duration_s=10 --jobs 2 --out "$TMP/shimmy_fp$fp" >/dev/null || die "shimmy with free play $fp failed"
done
zrow="| ζ, no free play |" arow="| amplitude at 10 s, no free play (deg) |"
zrow1="| ζ, 1° free play |" arow1="| amplitude at 10 s, 1° free play (deg) |" srow1="| sustained (a limit cycle), 1° free play |"
for r in 1 2 3 4 5 6 7 8; do
    SHIMMY_DIR="$TMP/shimmy_fp0"
    zrow="$zrow $(ev '%.3f' x x="$(sc damping_ratio $r)") |" arow="$arow $(ev '%.2g' x x="$(sc amplitude_deg $r)") |"
    SHIMMY_DIR="$TMP/shimmy_fp1"
    zrow1="$zrow1 $(ev '%.3f' x x="$(sc damping_ratio $r)") |" arow1="$arow1 $(ev '%.2g' x x="$(sc amplitude_deg $r)") |"
    srow1="$srow1 $(sc sustained $r) |"
done
put SHIMMY_FP_Z0 "$zrow"
put SHIMMY_FP_A0 "$arow"
put SHIMMY_FP_Z1 "$zrow1"
put SHIMMY_FP_A1 "$arow1"
put SHIMMY_FP_S1 "$srow1"

# gear walk: the stiff anti-skid on the soft leg, on the steel leg, and tuned
run walk scenarios/hl20_gear_walk.cfg
run walk_steel scenarios/hl20_gear_walk.cfg \
    --set model.gears.left_main.strut_bending.stiffness_nmprad=1.45e7 --set model.gears.left_main.strut_bending.damping_nmsprad=1e4 \
    --set model.gears.right_main.strut_bending.stiffness_nmprad=1.45e7 --set model.gears.right_main.strut_bending.damping_nmsprad=1e4
run walk_tuned scenarios/hl20_gear_walk_tuned.cfg
# the figure: the left main's axle fore-aft position, brake pressure and axle drag of the three runs
# (the folders' names are the legend's)
mkdir -p "$TMP/walk_fig"
ln -s "$TMP/walk" "$TMP/walk_fig/soft_leg"
ln -s "$TMP/walk_steel" "$TMP/walk_fig/steel_leg"
ln -s "$TMP/walk_tuned" "$TMP/walk_fig/tuned_gain"
"$LGSIM" plot "$TMP/walk_fig/soft_leg" "$TMP/walk_fig/steel_leg" "$TMP/walk_fig/tuned_gain" \
    --channels left_main.axle_fore_m,left_main.brake_pressure_pa,left_main.axle_drag_n \
    --out docs/figures/hl20_gear_walk.png >/dev/null || die "gear-walk figure failed"
for w in walk walk_steel walk_tuned; do
    k=gears.left_main.gear_walk
    c=$(sj $w $k.coupled)
    put "WALK_$(echo $w | tr a-z A-Z)" "| $(ev '%.1f' x x="$(sj $w $k.frequency_hz)") | $(ev '%.1f' 'x / 1000' x="$(sj $w $k.amplitude_n)") | $(ev '%.1f' x x="$(sj $w $k.leg_frequency_hz)") | $(ev '%.2f' 'x * 1000' x="$(sj $w $k.leg_amplitude_m)") | $(ev '%.1f' x x="$(sj $w $k.antiskid_frequency_hz)") | $(ev '%.1f' 'x / 1e6' x="$(sj $w $k.antiskid_amplitude_pa)") | $([ "$c" = true ] && echo yes || echo no) |"
done

# the map that docs/studies.md shows
echo "gen_validation: shimmy map figure" >&2
"$LGSIM" shimmy scenarios/hl20_shimmy.cfg --speed 5:80:16 --jobs 2 --out "$TMP/shimmy_map" >/dev/null ||
    die "shimmy map failed"
cp "$TMP/shimmy_map/shimmy.png" docs/figures/hl20_shimmy.png
SHIMMY_DIR="$TMP/shimmy_map"
n_map=$(awk 'END { print NR - 1 }' "$SHIMMY_DIR/shimmy.csv")
[ "$n_map" = 16 ] || die "shimmy map: expected 16 speeds, got $n_map"
vrow="| speed (m/s) |" frow="| f (Hz) |" zrow="| ζ |" arow="| amplitude at 3 s (deg) |" lrow="| ζ, linearisation |" hrow="|---|"
for r in $(seq 1 "$n_map"); do
    vrow="$vrow $(ev '%.0f' x x="$(sc speed_mps $r)") |" frow="$frow $(ev '%.2f' x x="$(sc frequency_hz $r)") |"
    zrow="$zrow $(ev '%.3f' x x="$(sc damping_ratio $r)") |" arow="$arow $(ev '%.2g' x x="$(sc amplitude_deg $r)") |"
    lrow="$lrow $(ev '%.3f' x x="$(sc lin_damping_ratio $r)") |" hrow="$hrow---|"
done
put SHIMMY_MAP_V "$vrow"
put SHIMMY_MAP_H "$hrow"
put SHIMMY_MAP_F "$frow"
put SHIMMY_MAP_Z "$zrow"
put SHIMMY_MAP_A "$arow"
put SHIMMY_MAP_L "$lrow"
# the unstable band: where the time simulation's damping ratio crosses 0 downward, then upward
band_down=$(awk -F, '
    NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "damping_ratio") c = i; if ($i == "speed_mps") s = i }; next }
    { if (NR > 2 && pz > 0 && $c <= 0) { printf "%.6g", pv + ($s - pv) * pz / (pz - $c); found = 1; exit }
      pv = $s; pz = $c }
    END { if (!found) print "null" }' "$SHIMMY_DIR/shimmy.csv")
put SHIMMY_MAP_LO "$(ev '%.0f' x x="$band_down")"
put SHIMMY_MAP_HI "$(ev '%.0f' x x="$(crossing damping_ratio)")"
put SHIMMY_MAP_LIN_HI "$(ev '%.0f' x x="$(crossing lin_damping_ratio)")"
put SHIMMY_MAP_Z5 "$(ev '%+.3f' x x="$(sc damping_ratio 1)")"
put SHIMMY_MAP_L5 "$(ev '%+.3f' x x="$(sc lin_damping_ratio 1)")"
# the lowest speed with the airframe held on the rolling road (6 s: the slow swing)
echo "gen_validation: shimmy at 5 m/s on the rolling road" >&2
"$LGSIM" shimmy scenarios/hl20_shimmy.cfg --speed 5 --set dt_s=0.000125 $SHIMMY_RIG --set duration_s=6 --jobs 1 \
    --out "$TMP/shimmy_rig5" >/dev/null || die "shimmy at 5 m/s on the rolling road failed"
SHIMMY_DIR="$TMP/shimmy_rig5"
put SHIMMY_RIG5_Z "$(ev '%+.3f' x x="$(sc damping_ratio 1)")"
put SHIMMY_RIG5_L "$(ev '%+.3f' x x="$(sc lin_damping_ratio 1)")"

# ---- write validation.md ------------------------------------------------------

awk -F'\t' -v out="$OUTPUT.tmp" '
    NR == FNR { val[$1] = $2; next }
    {
        line = $0
        while (match(line, /@[A-Z0-9_]+@/)) {
            name = substr(line, RSTART + 1, RLENGTH - 2)
            if (!(name in val)) { print "gen_validation: no value for @" name "@ (template line " FNR ")" > "/dev/stderr"; bad = 1; break }
            line = substr(line, 1, RSTART - 1) val[name] substr(line, RSTART + RLENGTH)
        }
        print line > out
    }
    END { exit bad }' "$VALUES" FS='\n' "$TEMPLATE" || { rm -f "$OUTPUT.tmp"; die "template not filled"; }
mv "$OUTPUT.tmp" "$OUTPUT"
echo "gen_validation: wrote $OUTPUT" >&2
