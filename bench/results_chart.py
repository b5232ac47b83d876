#!/usr/bin/env python3
"""A picture of docs/RESULTS.md's main table: success of each graph on straight
and curved episodes (the paper's averages of three difficulties) with the
Wilson 95 % interval of the pooled episodes, beside FeudalNav's targets (the
paper's Gibson figures, dashed). Reads the shards' results.jsonl files like
bench/results_tables.py (through bench/results_so_far.py --paper) and draws
with gnuplot.
Usage: bench/results_chart.py --out PNG results/learned-100/shard-*-of-10/results.jsonl"""
import os, re, subprocess, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_tables import NAMES, cells, so_far  # noqa: E402

TARGETS = {'straight': 47.6, 'curved': 30.8}  # FeudalNav on Gibson, the paper's Table 1
CELL = re.compile(r'([\d.]+) \[([\d.]+), ([\d.]+)\]')


def main(out, files):
    rows = {c[0]: c for c in map(cells, so_far(files, '--paper').splitlines()) if len(c) >= 4}
    data = []  # (label, straight (v, lo, hi), curved (v, lo, hi)), top to bottom
    for g, label in NAMES.items():
        if g in rows:
            parsed = [CELL.match(rows[g][k]) for k in (1, 2)]
            if all(parsed):
                data.append((label, *[tuple(float(x) for x in m.groups()) for m in parsed]))
    if not data:
        sys.exit('results_chart: no graph of docs/RESULTS.md in these files')
    episodes = rows[next(g for g in NAMES if g in rows)][3]
    n = len(data)
    colours = {'straight': 'steelblue', 'curved': 'dark-orange'}
    script = [f'set terminal pngcairo size 1000,{170 + 40 * n} font "Sans,10"',
              f'set output "{out}"',
              'set title "Success [Wilson 95 %], averages of easy, medium and hard; ' + episodes + ' episodes a graph\\n'
              'dashed: the paper\'s FeudalNav on Gibson, straight and curved"',
              f'set yrange [-0.7:{n - 0.3}]', 'set xrange [0:105]', 'set grid xtics', 'set xlabel "success, %"',
              'set style fill solid 0.7 border -1', 'set key outside below center horizontal',
              'set ytics (' + ', '.join(f'"{label}" {n - 1 - i}' for i, (label, _, _) in enumerate(data)) + ')']
    plots = []
    for k, kind, shift in ((1, 'straight', 0.19), (2, 'curved', -0.19)):
        script += [f'${kind} << EOD'] + [f'{n - 1 - i + shift} {row[k][0]} {row[k][1]} {row[k][2]}'
                                         for i, row in enumerate(data)] + ['EOD']
        script.append(f'set arrow from {TARGETS[kind]}, graph 0 to {TARGETS[kind]}, graph 1 nohead dt 2 lw 2 '
                      f'lc "{colours[kind]}"')
        plots += [f'${kind} using ($2/2):1:($2/2):(0.17) with boxxyerror lc "{colours[kind]}" '
                  f'title "{kind}"',
                  f'${kind} using 2:1:3:4 with xerrorbars lc "black" pt 7 ps 0.4 notitle']
    script.append('plot ' + ', '.join(plots))
    subprocess.run(['gnuplot'], input='\n'.join(script), text=True, check=True)
    print(f'results_chart: wrote {out} ({n} graphs)')


if __name__ == '__main__':
    args = sys.argv[1:]
    if '--out' not in args or args.index('--out') + 1 >= len(args) or len(args) < 3 or args[0] in ('-h', '--help'):
        sys.exit(__doc__)
    i = args.index('--out')
    out = args[i + 1]
    files = args[:i] + args[i + 2:]
    missing = [f for f in files if not os.path.isfile(f)]
    if missing:
        sys.exit(f"results_chart: no such file: {', '.join(missing)}")
    main(out, files)
