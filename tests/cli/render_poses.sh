#!/usr/bin/env bash
# `render --poses FILE` draws many views of one scene in one process (the scene
# loaded once), each the same picture as `render --position --yaw` draws alone;
# a malformed line is refused with the file and line.
set -euo pipefail
F=$1; T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cd "$T"
# Two views in the first generated test house, where render stands by default: as it looks, and turned.
"$F" render gen:test/0 --width 64 --height 48 --out default > default.txt
read -r xyz yaw < <(sed -n 's/^pose \([^ ]*\) yaw \([^ ]*\) deg$/\1 \2/p' default.txt)
"$F" render gen:test/0 --width 64 --height 48 --position "$xyz" --yaw "$yaw" --out one > /dev/null
"$F" render gen:test/0 --width 64 --height 48 --position "$xyz" --yaw 90 --out two > /dev/null
printf '# start views\n%s %s\n%s 90 turned  # a comment\n\n' "$xyz" "$yaw" "$xyz" > poses.txt
"$F" render gen:test/0 --width 64 --height 48 --poses poses.txt --out many > many.txt
[ "$(grep -c '^wrote ' many.txt)" -eq 2 ] || { cat many.txt; exit 1; }
for part in rgb depth; do
  cmp one_$part.png many_000_$part.png || { echo "the first view differs from render alone ($part)"; exit 1; }
  cmp two_$part.png many_turned_$part.png || { echo "the named view differs from render alone ($part)"; exit 1; }
done
expect_refusal() {  # WHAT, then the text the error must hold, then the render options
  local what=$1 want=$2; shift 2
  if "$F" render gen:test/0 --width 64 --height 48 "$@" > /dev/null 2> err; then echo "$what: accepted"; exit 1; fi
  grep -qF -- "$want" err || { echo "$what:"; cat err; exit 1; }
}
printf '1,0,2 45\n1,0 30\n' > bad.txt
expect_refusal "a position without z" "bad.txt:2: '1,0' is not x,y,z" --poses bad.txt
printf '1,0,2\n' > noyaw.txt
expect_refusal "no yaw" "noyaw.txt:1: no yaw in degrees" --poses noyaw.txt
printf '1,0,2 45 ../up\n' > escape.txt
expect_refusal "a name with a slash" "escape.txt:1: the name '../up'" --poses escape.txt
expect_refusal "with --yaw" "not with --yaw" --poses poses.txt --yaw 10
echo "render --poses: 2 views in one process, each identical to render alone; bad lines refused with file:line"
