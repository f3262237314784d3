#!/usr/bin/env python3
"""Seed means of the bed statistics per CFD-DEM fluid step (the runs of fluid_step.sh).

Per run: time means from output.average_from_s of timeseries.csv; per fluid step: the mean over
the seeds and its standard error (std over seeds / sqrt(n)); the wall time is the mean per run."""
import csv, glob, json, math, os, sys
from collections import defaultdict

KEYS = ['pressure_drop_Pa', 'bed_height_m', 'bubble_present', 'bubble_area_fraction', 'convection_index_m_per_s']


def run_means(d):
    s = json.load(open(os.path.join(d, 'summary.json')))
    t0 = s['averaging_window_s'][0]
    rows = [r for r in csv.DictReader(open(os.path.join(d, 'timeseries.csv'))) if float(r['time_s']) >= t0]
    m = {k: sum(float(r[k]) for r in rows) / len(rows) for k in KEYS}
    m.update(wall_s=s['wall_time_s'], fluid_dt_s=s['gas_fluid_dt_s'], first_void_s=s.get('first_void_time_s') or float('nan'))  # null: no void after the pour
    return m


def mean_err(v):
    v = [x for x in v if not math.isnan(x)]
    n = len(v)
    if n == 0:
        return float('nan'), float('nan')
    mu = sum(v) / n
    sd = math.sqrt(sum((x - mu) ** 2 for x in v) / (n - 1)) if n > 1 else float('nan')
    return mu, sd / math.sqrt(n)


groups = defaultdict(list)
for d in sorted(glob.glob(os.path.join(sys.argv[1] if len(sys.argv) > 1 else '.', 's*-f*/'))):
    if os.path.exists(os.path.join(d, 'summary.json')):
        m = run_means(d)
        groups[m['fluid_dt_s']].append(m)
cols = ['fluid_dt_s', 'seeds', 'wall_s'] + KEYS + ['first_void_s']
print(','.join(cols))
for f, runs in sorted(groups.items()):
    cells = ['%.4g' % f, str(len(runs)), '%.1f' % mean_err([r['wall_s'] for r in runs])[0]]
    for k in KEYS + ['first_void_s']:
        mu, e = mean_err([r[k] for r in runs])
        cells.append('%.5g+-%.2g' % (mu, e))
    print(','.join(cells))
