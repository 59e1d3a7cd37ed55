# Renders one block of docs/paper-reproduction.md (scripts/paper-reproduction.sh passes
# $block, the runs' JSON as $all[0] ({NAME: result}), scripts/paper-values.json as $values, the gains runs and the
# budgets). The number formatting is scripts/format.jq's.
include "format";
def run($name): $all[0][$name];
def model_file($name): run($name).model_file // {
    "constants-planar": "models/planar/model.yaml",
    "constants-planar-pitch": "models/planar/model-pitch-1.4.yaml",
    "constants-rover-wrist": "models/rover/model-wrist.yaml" }[$name];
def short_path: sub("^.*/shared/"; "shared/");
# The constant of a row; k (42) is fbverify's derived enclosure (`constants --json`, `derived`).
def constant($row):
  if $row.constant == "k" then run($row.run).derived.k
  elif $row.constant == "total_mass" then run($row.run).estimates.total_mass
  else run($row.run).constants[$row.constant] end;
def lower_cell($c):
  if $c.sense == "value" then num($c.lower; "nearest")
  elif $c.status == "derived" then "\(num($c.lower; "down")) (from attained values)"
  elif $c.sense == "supremum" then "\(num($c.lower; "down")) (attained)"
  else "\(num($c.lower; "down")) (proven)" end;
def upper_cell($c):
  if $c.sense == "value" then "—"
  elif $c.status == "not_proven" then "not proven (\(num($c.upper; "up")))"
  elif $c.status == "derived" then "\(num($c.upper; "up")) (from proven bounds)"
  elif $c.sense == "supremum" then "\(num($c.upper; "up")) (proven)"
  else "\(num($c.upper; "up")) (attained)" end;
# fbverify's verdict on the paper's value (constants --compare), in the document's words.
def verdict($row; $c):
  if $row.paper == null then "—"
  else {
    "matches_value": "matches", "differs_from_value": "differs",
    "matches_attained": "matches the attained value",
    "under_estimate": "**below the attained value: an under-estimate**, not a bound",
    "over_estimate": "**above the attained value: an over-estimate**, not a bound",
    "no_proven_bound": "undecidable: fbverify proves no bound on this domain",
    "valid_bound": (if $c.sense == "supremum" then "above" else "below" end
                    | "\(.) the proven bound: conservative (a valid bound)"),
    "inside_enclosure": "inside the enclosure (undecided at this budget)"
  }[run($row.run).estimates[$row.constant].verdict] end;
def witness_text($w): $w | to_entries | map("\(.key) \(num(.value; "nearest"))") | join(", ");

def constants_table($table):
  [$values[0].rows[] | select(.table == $table)] as $rows
  | "| constant | paper value (source) | fbverify model | fbverify lower | fbverify upper | verdict on the paper value | explanation |",
    "|---|---|---|---|---|---|---|",
    ($rows[] | . as $row | constant($row) as $c
      | ($row.paper | if . == null then null else tonumber end) as $p
      | "| \($row.label) | \(if $p == null then "—" else round_to($p; 6; "nearest") | tostring end) (\($row.source)) | `\(model_file($row.run))` | \(lower_cell($c)) | \(upper_cell($c)) | \(verdict($row; $c)) | \($row.explanation) |"),
    "",
    "Witnesses (the states at which the attained values are reached):",
    "",
    ($rows[] | . as $row | constant($row) as $c | select($c.witness != null)
      | "- \($row.label), `\(model_file($row.run))`: \(witness_text($c.witness))");

def gains_rows: $gains_runs | split("\n") | map(split("|") | {name: .[0], label: .[3]});
def gains_table:
  "| gains file | model | α | verdict | (45) | (46) | (47) | (48) | (49) | (50) |",
  "|---|---|---|---|---|---|---|---|---|---|",
  (gains_rows[] | . as $g | run($g.name) as $r
    | ($r.conditions | map({(.id): .}) | add) as $cs
    | "| `\($r.gains_file | short_path)` (\($g.label)) | `\($r.model_file)` | \(num($r.alpha; "nearest"))\(if $r.alpha_chosen_by_fbverify then " (chosen by fbverify)" else "" end) | \(if $r.verdict == "certified" then "**certified**" else $r.verdict | gsub("_"; " ") end) | \(condition_cell($cs["45"])) | \(condition_cell($cs["46"])) | \(condition_cell($cs["47"])) | \(condition_cell($cs["48"])) | \(condition_cell($cs["49"])) | \(condition_cell($cs["50"])) |"),
  "",
  "Warnings of the gains linter (notes about ignored controllers left out):",
  "",
  ([gains_rows[] | . as $g | run($g.name) as $r
    | $r.lint[]? | select(.severity == "warning")
    | "- `\($r.gains_file | short_path)` line \(.line): \(.message)"] | unique | if length == 0 then ["- none"] else . end | .[]);

def alpha_cell($t): $t.alpha_range as $a
  | if $a.status == "proven" then "(\(num($a.lower[1]; "up")), \(num($a.upper[0]; "down")))"
    else $a.status end;
def alpha_outer($t): $t.alpha_range as $a
  | if $a.status == "proven" then "(\(num($a.lower[0]; "down")), \(num($a.upper[1]; "up")))" else "—" end;
def range_from_certify($name): run($name) as $r | ($r.conditions[] | select(.id == "50")) as $c
  | if $c.truth == "violated" then "none: (50) violated for sure"
    elif $c.truth == "undecided" then "undecided" else "exists" end;
def alpha_table:
  "| model | paper | fbverify: proven α range (50) | the exact range lies inside |",
  "|---|---|---|---|",
  "| `models/planar/model.yaml` (\\|q_R\\| ≤ π/2) | 0.016 < α < 1.664 (55) | \(range_from_certify("certify-planar-paper")) | — |",
  "| `models/planar/model-pitch-1.4.yaml` | 0.016 < α < 1.664 (55) | \(alpha_cell(run("tune-planar-pitch"))) | \(alpha_outer(run("tune-planar-pitch"))) |",
  "| `models/rover/model.yaml` (±0.5 rad) | α = 0.5 (62); the CSV (wrist active): 0.2763 < α < 1.5095 | \(range_from_certify("certify-rover-paper")) | — |",
  "| `models/rover/model-small-passive.yaml` | α = 0.5 (62) | \(alpha_cell(run("tune-rover-small"))) | \(alpha_outer(run("tune-rover-small"))) |";

if $block == "budgets" then
  "Budgets: `--time-limit 0 --max-boxes \($planar_boxes)` per constant for the planar model, `--max-boxes \($rover_boxes)` for the rover, the sweeps included (those of proofs/README.md, so the verdicts are the shipped certificates'), relative gap 1e-3."
elif $block == "planar-constants" then constants_table("planar")
elif $block == "rover-constants" then constants_table("rover")
elif $block == "gains" then gains_table
elif $block == "alpha" then alpha_table
elif $block == "payload" then sweep_table(run("sweep-payload"); "payload mass upper end (kg)")
elif $block == "domain" then sweep_table(run("sweep-domain"); "passive box scale s")
else error("unknown block \($block)") end
