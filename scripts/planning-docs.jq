# Renders one block of docs/planning.md (scripts/planning-docs.sh passes $block and the runs' JSON
# as $all[0], {RUN: result}).
def run($name): $all[0][$name];
def sig($x): if $x == null then "—" else ($x * 1000 | round / 1000 | tostring) end;
def settle($s): "\(sig($s.mean)) s (\($s.settled) settled, \($s.not_settled) not)";
def max_over($r; $key; where): [$r.outcomes[] | select(where) | .[$key]] | max;

def cross_row($what; $r):
  "| \($what) | \($r.targets) | \($r.period) s | \($r.replay_time_step) s | \($r.scheduled) | **\($r.governed_outside)** (\(sig(max_over($r; "governed_max_W_over_level"; .scheduled)))) | \($r.steps_refused) | \($r.refused_steps_outside_at_start) | \($r.refused_steps_outside) | \($r.refused_steps_left_domain) | \($r.steps_admitted_outside) |";
def settling_row($what; $r):
  ([$r.outcomes[] | select(.scheduled) | .time_reached] | add / length) as $reach
  | "| \($what) | joints | \(settle($r.settling.governed)) (set point at the target after \(sig($reach)) s) | \(settle($r.settling.planned)) | \(settle($r.settling.step)) |",
    "| | base | \(settle($r.base_settling.governed)) | \(settle($r.base_settling.planned)) | \(settle($r.base_settling.step)) |";
def move_row($what; $r):
  ($r.fbverify) as $m
  | "| \($what) | \($r.joint_names | join(", ")) | \($r.points[-1].positions | map(tostring) | join(", ")) | \($r.points | length) | \(sig($m.time_reached)) s | \([$m.points[].W_upper_bound] | max / $m.level | . * 1e6 | floor / 1e6) |";

if $block == "cross-check" then
  "| model | targets | decision period | replay step | scheduled | governed moves leaving the region (max W / level) | plain steps refused | … W(0) > level | … W > level at some t | … leaving D | admitted plain steps with W > level |",
  "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
  cross_row("planar"; run("cross-planar")),
  cross_row("rover"; run("cross-rover"))
elif $block == "settling" then
  "| model | settling of | governed | planned (MPC) | plain step |",
  "|---|---|---:|---:|---:|",
  settling_row("planar"; run("cross-planar")),
  settling_row("rover"; run("cross-rover")),
  "",
  (run("cross-planar") | "A governed run ends \(.settle_time) s after the target's set point; the planned and plain runs last \(.step_duration) s.")
elif $block == "moves" then
  "| model | joints | target | set points | target's set point at | largest proven W bound / level |",
  "|---|---|---|---:|---:|---:|",
  move_row("planar"; run("move-planar")),
  move_row("rover"; run("move-rover"))
elif $block == "refusals" then
  ([run("cross-planar"), run("cross-rover")] | map(.outcomes[] | select(.scheduled | not) | .refused)) as $why
  | if ($why | length) == 0 then "None: every target of both models was scheduled." else $why[] | "- \(.)" end
else error("unknown block \($block)") end
