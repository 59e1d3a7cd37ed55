#!/usr/bin/env bash
# Regenerates docs/simulation.md and docs/figures/sim-*.svg: the paper's Table II experiment
# (36 arm moves from rest, tuned gains against K_D at 7.4%) for the rover and the planar model,
# each run with the step-convergence check (--check-step: halving the step changes the metrics
# by < 1%), and the same four again with the model-predictive planner (--planner mpc), twice: the
# arm's plans started where the last plan has it (the default) and at its measured state; without
# the step check, which would triple their cost. Needs jq. About 16 minutes on
# 2 busy cores, more than half of it the planner runs; TBB uses every core.
#
# Environment (defaults in brackets):
#   BUILD_DIR  [build]  a configured build directory (fbverify is built in it); the runs' JSON
#                       results are kept in BUILD_DIR/simulation-docs/
#   DURATION   [15]     simulated seconds per move
#   CHECK_STEP [1]      0: skip the rerun at half the step (a third of the time)
#   REUSE      [0]      1: only rewrite docs/simulation.md from the kept JSON results
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD_DIR=${BUILD_DIR:-build}
DURATION=${DURATION:-15}
CHECK_STEP=${CHECK_STEP:-1}
REUSE=${REUSE:-0}
OUT=docs/simulation.md
fbv="$BUILD_DIR/fbverify"
tmp="$BUILD_DIR/simulation-docs"
mkdir -p docs/figures "$tmp"
status=0
check_option=()
[ "$CHECK_STEP" = 1 ] && check_option=(--check-step)

# run NAME GAINS KD_FACTOR TITLE [OPTION...]: JSON in $tmp/NAME.json, figures docs/figures/sim-NAME-*.svg
run() {
  [ "$REUSE" = 1 ] && return
  echo "simulation-docs: $1" >&2
  local name=$1 gains=$2 kd=$3 title=$4
  shift 4
  local started=$SECONDS
  "$fbv" simulate "$gains" --duration "$DURATION" --detune "$kd" --json \
    --svg "docs/figures/sim-$name" --sample-period 0.05 --title "$title" "$@" >"$tmp/$name.json" || status=1
  echo "$((SECONDS - started))" >"$tmp/$name.seconds"
}
[ "$REUSE" = 1 ] || cmake --build "$BUILD_DIR" -j"$(nproc)" --target fbverify >/dev/null
run rover-tuned models/rover/gains-paper.yaml 1 "rover, tuned (eq. 62)" "${check_option[@]}"
run rover-not-tuned models/rover/gains-paper.yaml 0.074 "rover, not tuned (K_D at 7.4%)" "${check_option[@]}"
run planar-tuned models/planar/gains-paper.yaml 1 "planar, tuned (Table I)" "${check_option[@]}"
run planar-not-tuned models/planar/gains-paper.yaml 0.074 "planar, not tuned (K_D at 7.4%)" "${check_option[@]}"
run rover-tuned-mpc models/rover/gains-paper.yaml 1 "rover, tuned, planner" --planner mpc
run rover-not-tuned-mpc models/rover/gains-paper.yaml 0.074 "rover, not tuned, planner" --planner mpc
run planar-tuned-mpc models/planar/gains-paper.yaml 1 "planar, tuned, planner" --planner mpc
run planar-not-tuned-mpc models/planar/gains-paper.yaml 0.074 "planar, not tuned, planner" --planner mpc
run rover-tuned-mpc-measured models/rover/gains-paper.yaml 1 "rover, tuned, planner from the measured arm" \
  --planner mpc --mpc-arm-start measured
run rover-not-tuned-mpc-measured models/rover/gains-paper.yaml 0.074 "rover, not tuned, planner from the measured arm" \
  --planner mpc --mpc-arm-start measured
run planar-tuned-mpc-measured models/planar/gains-paper.yaml 1 "planar, tuned, planner from the measured arm" \
  --planner mpc --mpc-arm-start measured
run planar-not-tuned-mpc-measured models/planar/gains-paper.yaml 0.074 "planar, not tuned, planner from the measured arm" \
  --planner mpc --mpc-arm-start measured

# The columns both tables begin with: the label, RMS error, settling time, overshoot and the mean
# peak passive excursions (f rounds to d decimals, "-" for none); the rest of a row follows it.
metrics='def f(n; d): if n == null then "-" else ((n * pow(10; d) | round) / pow(10; d) | tostring) end;
    .summary as $s | "| \($name) | \(f($s.rms_error; 3)) | \(f($s.settling_time; 2)) | \(f($s.overshoot_percent; 3)) | "
    + ([$s.mean_peak_passive | to_entries[] | "\(.key) \(f(.value; 4))"] | join(", "))'
# row NAME LABEL: one Table II row (averages over every move and active joint).
row() {
  jq -r --arg name "$2" "$metrics"' + " | \($s.unsettled)/\($s.responses) | \($s.left_domain) |"' "$tmp/$1.json"
}
# check NAME: the largest relative change of a metric when the step is halved.
check() {
  jq -r 'if .step_check then "\([.step_check[].relative_change] | max * 100 | . * 1000 | round / 1000)% (\(if .step_check_passed then "passed" else "FAILED" end))" else "not run (CHECK_STEP=0)" end' "$tmp/$1.json"
}
# planned NAME LABEL: a row of the step/planner comparison, with the base's settling.
planned() {
  jq -r --arg name "$2" "$metrics"' + " | \(f($s.base_settling_time; 2)) | \($s.base_unsettled)/\(.moves | length) | \($s.unsettled)/\($s.responses) |"' \
    "$tmp/$1.json"
}
# comparison MODEL TUNED_LABEL: the four rows of one model, steps and planner.
comparison() {
  echo "| gains, reference | RMS error (rad) | settling time (s) | overshoot (%) | mean peak passive excursion (m, rad) | base settling time (s) | bases not settled | joints not settled |"
  echo "|---|---|---|---|---|---|---|---|"
  planned "$1-not-tuned" 'not tuned, steps'
  planned "$1-not-tuned-mpc" 'not tuned, planner'
  planned "$1-not-tuned-mpc-measured" 'not tuned, planner from the measured arm'
  planned "$1-tuned" "$2, steps"
  planned "$1-tuned-mpc" "$2, planner"
  planned "$1-tuned-mpc-measured" "$2, planner from the measured arm"
}
seconds() { cat "$tmp/$1.seconds" 2>/dev/null || echo "?"; }
start() { jq -r '.moves[0].start | to_entries | map("\(.key) = \(.value * 10000 | round / 10000)") | join(", ")' "$tmp/$1.json"; }

{
  cat <<'TEXT'
# Closed-loop simulation in MuJoCo: the paper's Table II experiment

*Generated by `scripts/simulation-docs.sh`; do not edit by hand.*

A certificate is a proof about a model. `fbverify simulate` shows the certified controller
behave: it runs the paper's Section VI experiment (Table II, Fig. 6) in MuJoCo, an engine
independent of fbverify's own dynamics code (tests/model/mujoco_oracle_test.cpp checks that
MuJoCo's mass matrix and bias forces equal fbverify's to 1e-9 at random states).

## What is simulated

- **Plant.** `fbverify export-mjcf MODEL` (the rigid model: passive joints, active joints, locked
  joints merged, inertias, gravity; no geoms, contacts, limits or joint damping) loaded in MuJoCo
  2.2. MuJoCo computes ẍ = H⁻¹(τ − C(x,ẋ)ẋ − g(x)) with every force applied as a generalized
  force (`qfrc_applied`).
- **Suspension** (7), on the passive coordinates measured from the preloaded rest position:
  τ_p = −K_s(x_p)x_p − B_s(x_p)ẋ_p + w, where w is the constant weight the spring preload cancels
  (`RobotModel::cancelled_weight`; docs/method.md, "Preload"). Its equilibria are those of (32),
  g_p,eff(x_p*) = −K_s(x_p*)x_p*; the paper's x̃_p is x_p − x_p*.
- **Controller** (6) in the form the paper analyses, (8)–(9), with x̃ = x − x_d (the paper's
  convention, Section II: a joint below its target has x̃ < 0):
  τ_a = −(K_P − K_I/α)x̃_a − K_D ẋ_a + K_I â, dâ/dt = −x̃_a − ẋ_a/α. Integrating (8),
  K_I â(t) = K_I â(0) − K_I ∫x̃_a − (K_I/α)(x̃_a(t) − x̃_a(0)): this is
  τ_a = −K_P x̃_a − K_D ẋ_a − K_I ∫x̃_a with the integral started at −(â(0) + x̃_a(0)/α)
  (tests/simulate/closed_loop_test.cpp checks the identity along a trajectory).
- **Moves.** The arm starts at rest at the centre of its domain, the base at rest at its
  equilibrium for that arm configuration (Newton's method on (32), residual < 1e-9 N; the test
  `BaseStartsAtItsEquilibrium` checks that nothing accelerates there when the arm is held), and
  â(0) = 0 as in Fig. 6. The 36 targets are a Latin hypercube over the active domain (seed 1):
  along every joint, each of 36 equal slices of its range holds one target. Each move is a step
  of the set point, simulated for DURATION_S s.
- **Metrics** per move and active joint, then averaged over all moves and joints (Table II's
  columns): RMS tracking error √(1/T ∫(x − x_d)² dt); settling time, the time after which
  |x − x_d| stays within 2% of the step (averaged over the responses that settle within the run);
  overshoot, the largest excursion past the target in percent of the step. Beyond Table II: the
  peak |x_p| of each passive coordinate (mean over the moves of each move's peak; compare with the
  domain D the certificate covers) and the number of moves that left D (a continuous joint's
  range is one period: every angle of it is in D).
- **Integrator.** Classical RK4 on the whole closed-loop state (x, ẋ, â), the forces evaluated at
  every stage (a continuous-time controller, as in the theorem: no zero-order hold), step 0.2 ms.
  MuJoCo's own `mj_step` would hold `qfrc_applied` over the step and cannot integrate â. The
  fastest mode of the closed loop is the damping of the lightest arm link, |eig(H⁻¹ diag(B_s, K_D))|
  up to ~8900 s⁻¹ on the rover (~5100 s⁻¹ planar, maxima over 20000 states of D): RK4 diverges at
  1 ms on both models and at 0.5 ms on the rover; 0.2 ms keeps h|λ| ≤ 1.8, inside RK4's stability
  limit 2.78, and the fast modes, which decay in well under 1 ms, decay in the simulation too.
  Every run below was repeated at 0.1 ms (`--check-step`); the largest relative change of a
  metric is in the last column (overshoot relative to max(overshoot, 1 point)).

## Table II: average over 36 moves and every active joint

TEXT
  echo "### Rover (models/rover/model.yaml, gains models/rover/gains-paper.yaml: α 0.5, K_I 25, K_P 70.4, K_D 13.5)"
  echo
  echo "Start: $(start rover-tuned)."
  echo
  echo "| gains | RMS error (rad) | settling time (s) | overshoot (%) | mean peak passive excursion (m, rad) | not settled | moves leaving D | halving the step |"
  echo "|---|---|---|---|---|---|---|---|"
  echo "$(row rover-not-tuned 'not tuned (K_D × 0.074)') $(check rover-not-tuned) |"
  echo "$(row rover-tuned 'tuned (eq. 62)') $(check rover-tuned) |"
  echo
  echo "The paper's Table II (Gazebo/ODE, desired trajectories from a model-predictive planner): not tuned 0.305 rad, 2.391 s, 32.799 %; tuned 0.184 rad, 2.047 s, 0.004 %."
  echo
  echo "### Planar model (models/planar/model.yaml, gains models/planar/gains-paper.yaml: α 0.8, K_I 45, K_P 161.3, K_D 47.3)"
  echo
  echo "Start: $(start planar-tuned)."
  echo
  echo "| gains | RMS error (rad) | settling time (s) | overshoot (%) | mean peak passive excursion (m, rad) | not settled | moves leaving D | halving the step |"
  echo "|---|---|---|---|---|---|---|---|"
  echo "$(row planar-not-tuned 'not tuned (K_D × 0.074)') $(check planar-not-tuned) |"
  echo "$(row planar-tuned 'tuned (Table I)') $(check planar-tuned) |"
  cat <<'TEXT'

## The planner (`--planner mpc`)

In the paper's runs the PID does not receive steps: a model-predictive motion planner feeds it
desired joint trajectories (Section VI, (63)). `fbverify simulate GAINS --planner mpc` does the
same (code: `include/fbv/simulate/mpc_planner.hpp`, `src/simulate/mpc_planner.cpp`; callers of
`run_scenarios` set `SimulationOptions::planner`).

- **Cost** (63): J = ∫₀^t_end ((x − x_ref)ᵀW(x − x_ref) + ẍ_a,dᵀRẍ_a,d) dt with the paper's
  W = 0.01 I, R = 3 I and t_end = 0.2 s (`--mpc-state-weight`, `--mpc-accel-weight`,
  `--mpc-horizon`). x is the positions of all n coordinates, no velocities: W is n × n in the
  paper. x_ref is the target with the base at its equilibrium x_p* there.
- **Simplified model**, the paper's perfect tracking: the active joints follow x_a,d(t) exactly
  and the base answers through the passive rows of Hẍ + Cẋ + g = τ,
  H_pp ẍ_p = τ_p − [H ẍ + C ẋ + g]_p at ẍ_p = 0, with τ_p the suspension force (7) and preload
  of the closed loop, by fbverify's RNEA and CRBA (not MuJoCo), RK4 at 10 ms over the horizon
  (`--mpc-model-step`).
- **Plan.** A plan starts at the measured x_a, ẋ_a and ends at the target at rest at t0 + t_end:
  the cubic Hermite curve between the two plus s²(1 − s)² Σ_k c_k s^k, s = (t − t0)/t_end, which
  keeps the four end conditions for every c, so that the least-squares problem is unconstrained;
  the default 2 coefficients per joint (`--mpc-shape-terms`) span every quintic with these end
  conditions. Few parameters, because each costs one run of the simplified model per numeric
  derivative; smooth, because R weighs the accelerations. The end at the target within the horizon
  is our choice, not the paper's text: with the paper's weights a plan free to end anywhere barely
  moves the arm, since the time scale of the trade between W and R, (r/w)^¼ ≈ 4 s, is twenty
  times the horizon, over which the position term is negligible against the acceleration term.
- **Solver.** Ceres' trust-region Levenberg–Marquardt (dense QR, at most 50 iterations,
  `--mpc-max-iterations`) on the residuals √(ω_k h w)(x − x_ref) and √(ω_k h r)ẍ_a,d at the RK4
  points (trapezoidal weights ω_k), whose sum of squares is the quadrature of J. Derivatives by
  Ceres' forward differences: the simplified model is written in double. Every plan starts from
  c = 0 (the cubic), so that plans depend only on the measured state: the same inputs give the
  same trajectory (test `MpcPlanner.IsDeterministic`).
- **Receding horizon.** Re-planned every 0.05 s (`--mpc-replan-period`, at most the horizon,
  rounded to whole 0.2 ms steps) from the measured base state. The first plan starts at the
  measured arm (at rest: x̃_a(0) = 0, as in the paper); the later ones start the arm where the
  last plan has it (`--mpc-arm-start reference`, the default), which is the simplified model's
  perfect-tracking assumption and keeps x_a,d continuous. `--mpc-arm-start measured` restarts
  the arm's plan at its measured state instead, so that x̃_a and its rate are reset to 0 at every
  re-plan: the planner then feeds the arm's state back around the PID, a loop the certificate
  does not cover (rows "from the measured arm" below). Once every joint is within 0.001 (rad, m) of its target and
  slower than 0.001 per s (`--mpc-arrival-tolerance`), planning stops and the PID holds the
  target. The controller is the same (8)–(9) with x̃_a = x_a − x_a,d(t) and the rate ẋ_a − ẋ_a,d(t)
  where K_D and 1/α act; with the target held it is the constant-target controller bit for bit
  (test `MpcPlanner.HeldTargetIsTheConstantTargetControllerBitForBit`).
- **Metrics** as for the steps, against the same targets, so that the rows compare. Added for
  both: the **base settling time**, the time after which every passive coordinate stays within
  0.001 (m, rad) of x_p* at the target, averaged over the moves whose base settled within the run
  ("bases not settled" counts the others). The band is absolute: a band relative to the excursion
  would tighten with the excursion the planner changes.

### Table II with and without the planner

Averages over the 36 moves and every active joint, as above; the planner rows are run without the
step check.

TEXT
  echo "**Rover** (paper, Gazebo, with its planner: not tuned 0.305 rad, 2.391 s, 32.799 %; tuned 0.184 rad, 2.047 s, 0.004 %; no base numbers published)"
  echo
  comparison rover 'tuned (eq. 62)'
  echo
  echo "**Planar model** (not in the paper's Table II)"
  echo
  comparison planar 'tuned (Table I)'
  echo
  echo "Wall time of the runs here (36 moves, ${DURATION} s each, all cores), rover not tuned, tuned, planar not tuned, tuned: planner $(seconds rover-not-tuned-mpc), $(seconds rover-tuned-mpc), $(seconds planar-not-tuned-mpc), $(seconds planar-tuned-mpc) s; planner from the measured arm $(seconds rover-not-tuned-mpc-measured), $(seconds rover-tuned-mpc-measured), $(seconds planar-not-tuned-mpc-measured), $(seconds planar-tuned-mpc-measured) s; steps, with their step check (three runs): $(seconds rover-not-tuned), $(seconds rover-tuned), $(seconds planar-not-tuned), $(seconds planar-tuned) s."
  cat <<'TEXT'

Reading these rows:

- **The suspension settles sooner with the planner**, the effect the paper reports, on both
  models and for both gains: on the rover every base coordinate is within 1 mm or 1 mrad of x_p*
  after about 0.7 s (tuned) and 1.3 s (not tuned) on average, against about 7 s after a step; on
  the planar model after about 7.3 s against 10 to 12 s, and there every base settles within the
  run, where 7 and 8 of 36 did not after steps. The joints settle sooner too (rover 1.3 s against
  9.4 s, tuned): the plans start at the arm's state, so the integral (9) does not get the kick
  −x̃_a(0)/α of a step, whose slow unwinding (≈ K_P/K_I) drags the arm, and with it the base's
  equilibrium, long after the move. How much of the effect is J's base term, rather than the
  smooth reference as such, these runs do not separate (W = 0.01 weighs the base lightly).
- **The base swings further with the planner**: the mean peak excursions are larger (rover tuned:
  pitch about 0.068 rad against 0.054 rad). A plan reaches the target within the 0.2 s horizon,
  a faster move than the PID's own response to a step: a larger, shorter swing of the base.
- **Tuned against not tuned, with the planner**, the paper's comparison: on the rover the tuned
  gains settle about 0.3 s sooner (1.30 s against 1.60 s; the paper: 2.047 s against 2.391 s) and
  overshoot far less (7.2% against 36.9%; the paper: 0.004% against 32.8%); the RMS errors are
  close (0.085 against 0.091 rad; the paper: 0.184 against 0.305). The ordering of all three
  columns is the paper's, the magnitudes are not: another plant (this rigid model, not the
  paper's Gazebo rover), another plan parameterisation, no actuator limits. Our tuned runs
  overshoot because a plan gets to the target in 0.2 s, faster than the arm can follow.
- **From the measured arm** (`--mpc-arm-start measured`): with the tuned gains it works too
  (the joints settle sooner and overshoot more; the rover's base settles a little later, the
  planar base sooner, in about 3.4 s); with K_D at 7.4% it fails: the rover
  overshoots about 490% and 25 of 36 bases never settle, the planar arm swings through whole
  turns (RMS 8.6 rad). Restarting the plan at the measured arm zeroes x̃_a and its rate every
  0.05 s, so the D term never acts on the arm's velocity across a re-plan, and the planner closes
  a loop around the PID that the certificate does not cover. Hence the default.
- **Cost.** A plan stops once the arm has arrived, so a move that settles late re-plans longer.
  The planner's share of a run's wall time is its difference to a third of the step run (which
  runs three times with its step check); both share the machine with whatever else runs.
TEXT
  cat <<'TEXT'

## Fig. 6: errors over time, all 36 moves overlaid

Active joint errors x_a − x_a,d and base angle errors x_p − x_p* (x_p* the base equilibrium at
the target; heights are left out, as in the paper's figure).

| | not tuned | tuned |
|---|---|---|
| rover, joints | ![](figures/sim-rover-not-tuned-joints.svg) | ![](figures/sim-rover-tuned-joints.svg) |
| rover, base | ![](figures/sim-rover-not-tuned-base.svg) | ![](figures/sim-rover-tuned-base.svg) |
| planar, joints | ![](figures/sim-planar-not-tuned-joints.svg) | ![](figures/sim-planar-tuned-joints.svg) |
| planar, base | ![](figures/sim-planar-not-tuned-base.svg) | ![](figures/sim-planar-tuned-base.svg) |
| rover, joints, planner | ![](figures/sim-rover-not-tuned-mpc-joints.svg) | ![](figures/sim-rover-tuned-mpc-joints.svg) |
| rover, base, planner | ![](figures/sim-rover-not-tuned-mpc-base.svg) | ![](figures/sim-rover-tuned-mpc-base.svg) |
| planar, joints, planner | ![](figures/sim-planar-not-tuned-mpc-joints.svg) | ![](figures/sim-planar-tuned-mpc-joints.svg) |
| planar, base, planner | ![](figures/sim-planar-not-tuned-mpc-base.svg) | ![](figures/sim-planar-tuned-mpc-base.svg) |
| rover, joints, planner from the measured arm | ![](figures/sim-rover-not-tuned-mpc-measured-joints.svg) | ![](figures/sim-rover-tuned-mpc-measured-joints.svg) |
| rover, base, planner from the measured arm | ![](figures/sim-rover-not-tuned-mpc-measured-base.svg) | ![](figures/sim-rover-tuned-mpc-measured-base.svg) |
| planar, joints, planner from the measured arm | ![](figures/sim-planar-not-tuned-mpc-measured-joints.svg) | ![](figures/sim-planar-tuned-mpc-measured-joints.svg) |
| planar, base, planner from the measured arm | ![](figures/sim-planar-not-tuned-mpc-measured-base.svg) | ![](figures/sim-planar-tuned-mpc-measured-base.svg) |

## Reading the comparison

- Our moves are steps of the set point from rest; the paper's desired trajectories came from a
  model-predictive planner that starts at the current state (so x̃_a(0) = 0 there, and â(0) = 0
  and a PID integral started at zero coincide). With a step and â(0) = 0 the arm first feels
  −(K_P − K_I/α)x̃_a, and the integral then unwinds with the slow time constant ≈ K_P/K_I
  (2.8 s for the rover, 3.6 s for the planar model), which dominates our settling times. The
  absolute numbers are therefore not the paper's; the comparison tuned against not tuned is.
  `fbverify simulate GAINS --integral-start pid` starts the PID integral (6) at zero instead,
  as a ROS controller does after a new set point.
- Read the settling column with the "not settled" one: it averages only the responses that
  settled within the run; that column counts the others. The RMS error over a
  fixed horizon favours a fast, overshooting response over a slow, monotone one, which is why
  it does not separate the two cases here the way it does in the paper.
- No torque limits, joint limits, contacts or sensor noise are modelled: the theorem has none.
- The rover's gains (eq. 62) are the paper's. fbverify certifies them on the full ±0.5 rad
  passive domain (`fbverify --certify models/rover/gains-paper.yaml`, about 4 minutes: README.md);
  the simulation shows how they behave on the model the certificate is about, which is not the
  real rover.

Regenerate with `scripts/simulation-docs.sh` (DURATION=DURATION_S; here CHECK_STEP=CHECK_STEP_VALUE).

## Region-of-attraction cross-check (`--from-region`)

`fbverify region` proves (docs/region.md) that every trajectory starting in
{ξ_sound(n) + (α/2)ãᵀK_Iã < level} keeps V (15) below its initial value and converges to the
equilibrium. `fbverify simulate GAINS --from-region N` puts that to the test on the model MuJoCo
integrates (code: `include/fbv/simulate/region_check.hpp`, `src/simulate/region_check.cpp`;
results on both models: [benchmarks/results/from-region.md](../benchmarks/results/from-region.md),
N = 1000 each inside the shipped proven regions `docs/figures/<case>-certified/region.json`, no
counterexample; `scripts/from-region.sh`).

```sh
fbverify region models/rover/gains-certified.yaml --out build/region
fbverify simulate models/rover/gains-certified.yaml --from-region 1000 --region-json build/region/region.json
fbverify simulate GAINS --from-region 100 --level 0.5   # region computed here; the sublevel set at 0.5
```

- **Which region.** `--region-json FILE` (the region.json of `region --out` or `region --json`),
  else computed in-process as `fbverify region` does (both slices; `--time-limit`, default 30 s
  per constant and per level search). A region that is **not guaranteed** is not sampled: the
  command prints `NOT GUARANTEED` with the reason and exits 2. `--level C` samples the sublevel
  set {ξ_sound + (α/2)ãᵀK_Iã < C} of the same coefficients anyway, with the same `inside_region`
  test, and says `NOT a proven region` unless the region is guaranteed and C ≤ its sound level. A
  counterexample there bounds the true region of attraction; it is not a soundness bug.
- **Target and equilibrium.** x_a,d is the centre of the active domain (0 for continuous joints),
  the point farthest from the active box's edges, so that x_a,d + x̃_a stays in D for the region's
  ‖x̃_a‖ extent (docs/region.md, "The domain D"); x_p* is the base equilibrium for it (Newton's
  method on (32), as for the step experiment).
- **Integral state.** ã(0) = 0, i.e. â(0) = K_I⁻¹g_a(x_d): the integrator preloaded with the
  gravity torque, the initial condition the level is stated for. (An integrator started at zero
  adds up to `integral_term_from_zero_integrator` to the initial V; not sampled here.)
- **Sampling.** The first ⌈N/2⌉ states on the active-rest slice (x̃_a = 0, ẋ_a = 0; x̃_p, ẋ_p
  perturbed), the others on passive-rest (x̃_p = 0, ẋ_p = 0; x̃_a, ẋ_a perturbed). The two norms
  are drawn uniformly in the slice's extent rectangle (`rectangle(...).extent`, which contains
  the slice), the directions uniformly on the spheres, and a state is kept when `inside_region`
  says it is inside (interval-enclosed ξ_sound < level, ‖x̃_p‖ ≤ passive reach, ‖x̃_a‖ ≤ active
  reach): uniform in the norms' part of the region, boundary included. mt19937_64 seeded by
  `--seed` (default 1) and no std:: distributions: the same states on every platform.
- **V along the trajectory**, in double at every RK4 step (`--duration`, default 10 s; 0.2 ms):
  V − V(x_d) = ½sᵀHs + ½x̃ᵀKx̃ + [P_g(x) − P_g(x_d)] + (α/2)ãᵀK_Iã + (α/2)x̃ᵀBx̃ − (α²/2)x̃ᵀHx̃
  − x̃ᵀg(x_d), s = ẋ + αx̃, K and B of (10), (11) at the current x_p, H from fbverify's CRBA, P_g
  fbverify's potential energy minus the preload's wᵀx (so that ∂P_g/∂x is the effective g the
  simulated plant feels), the gains the simulated controller's. `tests/simulate/region_check_test.cpp`
  compares it with an evaluation through MuJoCo's kinetic and potential energies and bias forces
  (agreement ~1e-11 relative on both models).
- **The checks.** A trajectory is a **counterexample** when
  1. max over t > 0 of V(t) exceeds V(0) + 10⁻⁶|V(0)| + 10⁻⁹ J. Along the exact trajectory V̇ < 0
     away from the equilibrium, so V(t) < V(0) strictly; the tolerance only absorbs RK4's error
     (V falls at once: over the first 0.2 ms step it drops by 10⁻⁴…10⁻² of V(0) in the runs
     below, orders above RK4's local error) and the rounding of P_g(x) − P_g(x_d) (|P_g| ~ 10³ J
     times 10⁻¹⁶). A real increase is far larger: the destabilised test plant (K_D × −0.02)
     exceeds V(0) by more than 100% within 0.3 s;
  2. or it has not converged: V(T) > 0.01 V(0). Not a fixed distance, because the integral mode
     is slow (time constant ≈ K_P/K_I) and leaves, after T seconds, an error proportional to the
     initial one; V − V(x_d) ≥ ψ (docs/region.md) bounds every norm once λmin(H) > 0;
  3. or it diverged (a non-finite state).

  Also reported, not judged: the largest step-to-step increase of V relative to V(0) (tiny
  positive values, ~10⁻¹¹, appear only near the equilibrium, where V's differences reach
  rounding), ‖x̃(T)‖ and ‖ẋ(T)‖.
- **Output.** Per slice: samples, converged, counterexamples, the largest (max_{t>0}V − V(0))/V(0)
  (negative: V never came back to V(0)), the largest step increase, the largest V(T)/V(0), the
  largest ‖x̃(T)‖; the worst case (largest V(t > 0) relative to V(0)) and every counterexample
  with its initial state (x, ẋ; â = K_I⁻¹g_a(x_d)). `--json`: keys `region` (`guaranteed`,
  `why_not`, `sound_level`, `sampled_level`, `proven`), `target`, `base_equilibrium`, `slices`,
  `worst`, `counterexamples`, `tolerance`. Exit codes: 0 no counterexample, 1 a counterexample,
  2 region not guaranteed and no `--level`, 3 bad input (e.g. a region.json for other gains: its α
  must be the gains').
- **What a counterexample inside a proven region would mean**: a soundness bug (a constant, the
  level search, the theorem's use of them) or a mismatch between the model the constants describe
  and the one MuJoCo integrates (the same MJCF export, suspension and controller as above). A gap this
  cross-check pointed at is now closed: V̇ (31) assumes symmetric K_s and B_s; with the
  suspension force −K_s x_p the skew parts leave the cross term ẋ_pᵀ(αB_skew − K_skew)x̃_p, which
  (26) omits (the rover's K_s is slightly non-symmetric: ‖K_skew‖ ≤ 2.63 on its domain).
  fbverify certifies `max_skew_K_s`, `max_skew_B_s` (max ‖(M − Mᵀ)/2‖_F/√2 ≥ ‖(M − Mᵀ)/2‖₂ over the passive domain)
  and adds max_skew_K_s + α max_skew_B_s to the coupling k_K k_x in (49), (50) and in ℓ.
TEXT
} | sed -e "s/DURATION_S/$DURATION/g" -e "s/CHECK_STEP_VALUE/$CHECK_STEP/g" >"$OUT"
echo "simulation-docs: wrote $OUT and docs/figures/sim-*.svg" >&2
exit $status
