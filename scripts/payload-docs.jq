# Renders one block of docs/payload.md (scripts/payload-docs.sh passes $block and the runs' JSON
# as $all[0], {RUN: result}). The number formatting is scripts/format.jq's.
include "format";
def run($name): $all[0][$name];

def enclosure_cell($c): "[\(num($c.lower; "down")), \(num($c.upper; "up"))]\(if $c.status == "not_proven" then " not proven" else "" end)";
def points_table:
  "| model | verdict | (46) | (47) | (48) | (49) | (50) | k_g | k_x |",
  "|---|---|---|---|---|---|---|---|---|",
  (["authors-1.2kg", "authors-2.4kg"][] | run(.) as $r
    | ($r.conditions | map({(.id): .}) | add) as $cs
    | "| `\($r.model_file)` | \($r.verdict | gsub("_"; " ")) | \(condition_cell($cs["46"])) | \(condition_cell($cs["47"])) | \(condition_cell($cs["48"])) | \(condition_cell($cs["49"])) | \(condition_cell($cs["50"])) | \(enclosure_cell($r.constants.k_g)) | \(enclosure_cell($r.constants.k_x)) |");

if $block == "payload-sweep" then sweep_table(run("sweep-payload"); "payload mass upper end (kg)")
elif $block == "payload-points" then points_table
elif $block == "domain-sweep" then sweep_table(run("sweep-domain"); "passive box scale s")
elif $block == "planar-sweep" then sweep_table(run("sweep-planar"); "passive box scale s")
else error("unknown block \($block)") end
