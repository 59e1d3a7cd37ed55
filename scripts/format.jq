# Formatting shared by the renderers of generated documents (scripts/paper-reproduction.jq,
# scripts/payload-docs.jq): numbers to 6 significant digits, rounded outward (a lower end down,
# an upper end up) so that every printed bound is still a bound; condition cells; sweep tables.
def round_to($x; $digits; $mode):
  if $x == 0 then 0
  else ($digits - 1 - ($x | fabs | log10 | floor)) as $k
    | (if $k >= 0 then $x * pow(10; $k) else $x / pow(10; -$k) end) as $scaled
    | ($scaled | if $mode == "down" then floor elif $mode == "up" then ceil else round end) as $r
    | if $k >= 0 then $r / pow(10; $k) else $r * pow(10; -$k) end
  end;
def num($x; $mode): if $x == null then "—" else round_to($x; 6; $mode) | tostring end;
# An unbounded end (null in fbverify's JSON) is printed as -inf or +inf.
def interval($m):
  "[\(if $m[0] == null then "-inf" else num($m[0]; "down") end), \(if $m[1] == null then "+inf" else num($m[1]; "up") end)]";
def condition_cell($cond):
  if $cond == null then "—"
  else ({"holds": "✓", "violated": "✗", "undecided": "?"}[$cond.truth] // $cond.truth) as $mark
    | if $cond.margin[0] == null and $cond.margin[1] == null then "\($mark) \($cond.truth)"
      else "\($mark) \(interval($cond.margin))" end end;
def sweep_table($s; $what):
  "| \($what) | verdict | conditions that do not hold (midpoint margins) |",
    "|---|---|---|",
    ($s.steps[] | "| \(num(.value; "nearest")) | \(.verdict | gsub("_"; " ")) | \(if .limited_by == "" then "—" else .limited_by end) |"),
    "",
    (if $s.certified == null then "**No value certified** at this budget; the first failing value is \(num($s.first_failing; "nearest")) (\($s.limited_by))."
     elif $s.first_failing == null then "**Certified over the whole range searched**, up to \(num($s.certified; "nearest"))."
     else "**Largest certified: \(num($s.certified; "nearest"))**; not certified at this budget at \(num($s.first_failing; "nearest")): \($s.limited_by)." end);

