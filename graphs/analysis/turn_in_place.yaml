# The goal matcher of graphs/feudalnav.yaml (its parameters, beta included, taken from there) on
# views rendered beforehand: tools/analysis/turn_in_place.py renders 24 headings at a pose, and
# each episode of this graph plays one such case (turn_views.py beside this file) and reports on
# how many headings the matcher saw and located the goal. The rest of FeudalNav is removed.
#   feudalnav run graphs/analysis/turn_in_place.yaml --episodes N --set views.manifest=CASES.json
extends: ../feudalnav.yaml
name: turn_in_place
remove: [sim, hlm, mlm, worker, judge]
actors:
  views: {type: "python:turn_views.Views"}
  count: {type: "python:turn_views.HeadingCount"}
connect:
  - views.rgb -> matcher.rgb
  - views.depth -> matcher.depth
  - views.goal -> matcher.goal
  - matcher.match -> count.match
