#!/usr/bin/env python3
"""The four tables of docs/RESULTS.md's learned table, from the shards'
results.jsonl files (any subset, read as one by bench/results_so_far.py):
  1. success [Wilson 95 %] / SPL per graph, straight and curved averages, beside
     the paper's Gibson numbers;
  2. the paired comparisons the issue's targets rest on (McNemar p);
  3. how much each agent walks: forward moves as a share of its actions;
  4. the issue's targets, each with its figure and whether it is met (a paired
     "beats" needs the difference's sign and McNemar p < 0.05).
Graphs missing from the files are left out. Prints Markdown.
Usage: bench/results_tables.py results/learned-100/shard-*-of-10/results.jsonl [more results.jsonl ...]"""
import json, math, os, statistics, subprocess, sys

NAMES = {
    'feudalnav': 'FeudalNav (RGB-D + MPM)',
    'stacked_feudalnav': 'Stacked FeudalNav (3 x (RGB-D + MPM))',
    'waynet_rgbd': 'ablation: WayNet on RGB-D, no map',
    'waynet_rgbd3': 'ablation: WayNet on 3 x RGB-D, no map',
    'waynet_rgb': 'ablation: WayNet on RGB, no map',
    'hlm_every_1': 'ablation: high-level manager every tick',
    'hlm_every_4': 'ablation: high-level manager every 4 ticks',
    'paper_stop_rule': "ablation: the paper's stop rule",
    'keep_turn': 'worker: one turn direction on the spot',
    'keep_turn_circle': 'worker: one turn direction, forward after a circle',
    'dart': 'FeudalNav, WayNet trained on DART demonstrations',
    'glimpse': 'FeudalNav heading for glimpsed goals (>= 0.3)',
    'twin_glimpse': 'twin heading for glimpsed goals (>= 0.3)',
    'feudal_depth_twin': 'learning-free twin',
    'bc': 'behaviour cloning',
    'random': 'random',
    'oracle': 'shortest-path oracle',
}
PAPER = ["| *paper: FeudalNav (Gibson)* | *47.57 / 38.41* | *30.83 / 15.83* | |",
         "| *paper: Stacked FeudalNav (Gibson)* | *50.17 / 30.74* | *40.50 / 15.36* | |",
         "| *paper: NRNS, no noise (Gibson)* | *46.97 / 41.49* | *23.97 / 12.43* | |",
         "| *paper: DD-PPO RL, 100M steps (Gibson)* | *29.01 / 26.88* | *15.70 / 12.91* | |"]
PAIRS = [('feudalnav', 'feudal_depth_twin', "FeudalNav vs its learning-free twin"),
         ('stacked_feudalnav', 'feudal_depth_twin', "Stacked FeudalNav vs the twin"),
         ('feudalnav', 'waynet_rgbd', "FeudalNav vs RGB-D without the map"),
         ('stacked_feudalnav', 'waynet_rgbd3', "Stacked FeudalNav vs 3 x RGB-D without the map"),
         ('stacked_feudalnav', 'feudalnav', "Stacked FeudalNav vs FeudalNav"),
         ('feudalnav', 'bc', "FeudalNav vs behaviour cloning"),
         ('feudalnav', 'paper_stop_rule', "FeudalNav vs the paper's stop rule"),
         ('feudalnav', 'hlm_every_1', "FeudalNav (every 2 ticks) vs every tick"),
         ('feudalnav', 'hlm_every_4', "FeudalNav (every 2 ticks) vs every 4 ticks"),
         ('keep_turn', 'feudalnav', "one turn direction vs FeudalNav"),
         ('keep_turn_circle', 'feudalnav', "one direction + circle limit vs FeudalNav"),
         ('keep_turn', 'feudal_depth_twin', "one turn direction vs the twin"),
         ('dart', 'feudalnav', "DART WayNet vs FeudalNav"),
         ('dart', 'feudal_depth_twin', "DART WayNet vs the twin"),
         ('glimpse', 'feudalnav', "glimpse vs FeudalNav"),
         ('twin_glimpse', 'feudal_depth_twin', "twin with glimpse vs the twin"),
         ('glimpse', 'twin_glimpse', "glimpse: FeudalNav vs its twin")]
# The learned variants of the feudal agent, each against the learning-free twin.
LEARNED = ['feudalnav', 'stacked_feudalnav', 'waynet_rgbd', 'waynet_rgbd3', 'waynet_rgb', 'hlm_every_1',
           'hlm_every_4', 'paper_stop_rule']
# "With MPM beats without": each map variant against the same WayNet input without the map.
WITH_MAP = [('feudalnav', 'waynet_rgbd'), ('stacked_feudalnav', 'waynet_rgbd3')]
# FeudalNav's success targets (the paper's Gibson figures), straight and curved averages.
SUCCESS_TARGETS = [('straight', 1, 47.6), ('curved', 2, 30.8)]
SO_FAR = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'results_so_far.py')


def cells(line):
    return [x.strip() for x in line.strip().strip('|').split('|')]


def so_far(files, *flags):
    return subprocess.run([sys.executable, SO_FAR, *files, *flags], capture_output=True, text=True,
                          check=True).stdout


def main(files):
    latest = {}  # (graph, episode) -> the latest ok line, as bench counts it
    for f in files:
        for line in open(f):
            try:
                r = json.loads(line)
            except ValueError:
                continue  # a torn last line of a running bench
            if r.get('status') == 'ok':
                latest[(r['graph'], r['episode'])] = r
    graphs = {g for g, _ in latest}

    rows = {c[0]: c for c in map(cells, so_far(files, '--paper').splitlines()) if len(c) >= 4}
    print('| graph | straight avg: success [95 %] / SPL | curved avg: success [95 %] / SPL | episodes |')
    print('|---|---|---|---|')
    for g, label in NAMES.items():
        if g in rows:
            print(f'| {label} | {rows[g][1]} | {rows[g][2]} | {rows[g][3]} |')
    print('\n'.join(PAPER))
    print()

    print('| A vs B | kind | A success | B success | difference [95 %] | only A / only B | McNemar p '
          '| SPL difference [95 %] |')
    print('|---|---|---|---|---|---|---|---|')
    for a, b, label in PAIRS:
        if a not in graphs or b not in graphs:
            continue
        first = True
        for c in map(cells, so_far(files, '--paired', a, b).splitlines()):
            if len(c) == 8 and c[0] in ('straight', 'curved', 'all'):
                print(f'| {label if first else ""} | {c[0]} ({c[1]}) | {c[2]} | {c[3]} | {c[4]} | {c[5]} '
                      f'| {c[6]} | {c[7]} |')
                first = False
    print()

    print('| graph | forward moves, % of actions (all episodes) | in failed episodes '
          '| median path of a failed episode |')
    print('|---|---|---|---|')

    def forward_share(rs):
        steps = sum(r['numbers']['path_length'] for r in rs) / 0.25
        return 100 * steps / max(1, sum(r['numbers']['actions'] for r in rs))

    for g, label in NAMES.items():
        runs = [r for (gg, _), r in latest.items() if gg == g]
        failed = [r for r in runs if r['numbers']['success'] == 0]
        if not runs or not failed or g == 'oracle':
            continue
        median = statistics.median(r['numbers']['path_length'] for r in failed)
        print(f'| {label} | {forward_share(runs):.1f} | {forward_share(failed):.1f} | {median:.1f} m |')

    print()
    targets(files, graphs, rows)


def first_number(text):
    return float(text.split()[0].replace('+', ''))


def verdict(diff, p):
    shown = 'p < 0.001' if p < 0.001 else f'p = {p:.3f}'
    if p < 0.05:
        return f'**met** ({shown})' if diff > 0 else f'**no**: the other is ahead ({shown})'
    return f'not shown ({shown})'


def mcnemar_p(discordant):
    """Exact two-sided McNemar p from the "only A / only B" cell, unrounded (the
    table prints 3 decimals; a verdict must not depend on the rounding)."""
    b, c = (int(x) for x in discordant.split('/'))
    n = b + c
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(min(b, c) + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def paired_all(files, a, b):
    for c in map(cells, so_far(files, '--paired', a, b).splitlines()):
        if len(c) == 8 and c[0] == 'all':
            return c
    return None


def targets(files, graphs, rows):
    lines = []
    if 'feudalnav' in rows:
        for kind, column, goal in SUCCESS_TARGETS:
            got = first_number(rows['feudalnav'][column])
            state = f'**met** (+{got - goal:.1f})' if got >= goal else f'missed by {goal - got:.1f} points'
            lines.append(f'| FeudalNav {kind} success >= {goal} % | {got:.1f} % | {state} |')
    for g in LEARNED:
        if g in graphs and 'feudal_depth_twin' in graphs:
            c = paired_all(files, g, 'feudal_depth_twin')
            if c:
                lines.append(f'| {NAMES[g]} beats the twin (all episodes) | {c[2]} vs {c[3]}: {c[4]}, {c[5]} '
                      f'| {verdict(first_number(c[4]), mcnemar_p(c[5]))} |')
    for a, b in WITH_MAP:
        if a in graphs and b in graphs:
            c = paired_all(files, a, b)
            if c:
                lines.append(f'| {NAMES[a]} beats {NAMES[b].replace("ablation: ", "")} | {c[2]} vs {c[3]}: {c[4]}, {c[5]} '
                      f'| {verdict(first_number(c[4]), mcnemar_p(c[5]))} |')
    if lines:
        print('| target | figure | met? |')
        print('|---|---|---|')
        print('\n'.join(lines))


if __name__ == '__main__':
    if len(sys.argv) < 2 or sys.argv[1] in ('-h', '--help'):
        sys.exit(__doc__)
    missing = [f for f in sys.argv[1:] if not os.path.isfile(f)]
    if missing:
        sys.exit(f"results_tables: no such file: {', '.join(missing)}")
    main(sys.argv[1:])
