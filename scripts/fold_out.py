#!/usr/bin/env python3
"""Fold-out evaluation: how a value chosen by looking at scores does on scans it was not chosen on.

The labelled scans of the evaluation folder are split into folds by dataset and patient (each
dataset on its own; the wei546 scans by patient number into halves, 1-12 and 13-24, both jaws of a
patient in the same fold). For a set of candidate configurations (the defaults, and each value of
each --grid entry with the other terms at their defaults, or explicit --config combinations), every
configuration is run on every scan. Then, for each fold, the configuration that scores best on the
OTHER folds is chosen and scored on that fold. The fold-out table (the held-out scores together)
comes first, the all-scans table of the defaults beside it, then which configuration each fold chose.

  scripts/fold_out.py [--whole] [--grid NAME=V1,V2,...]... [--config "NAME=V ..."]... [--jobs N]
                      [--eval-dir DIR] [--copies DIR]... [--build-dir DIR] [--out DIR]

NAME is a threshold `evaluate_segmentation --seeds --set` (or `segment_teeth --set`) takes, e.g.
feature_depth or model.missing_cost, or env:VARIABLE for an environment variable. Without --whole
it scores steps 1-2 (evaluate_segmentation --seeds; objective: teeth that are not exactly one group
plus spurious groups, fewest first, then seed vertices on the gingiva); with --whole it runs
segment_teeth on every scan and scores the labels (objective: teeth found minus spurious teeth,
then mean IoU). Needs only Python 3's standard library.

--copies DIR (repeatable) names a folder of perturbed copies of the evaluation folder, made by
scripts/perturb_scans.py (the same relative paths; for example the scans moved by 5 micrometres,
with other seeds). Every configuration is run on each copy too, and a fold's choice is made on the
other folds of the scans and of every copy together: a value that wins on the exact files only,
by a tie that a few micrometres undo, is then not chosen. The fold-out table of each copy follows
the exact one.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)


def fold_of(scan):
    """The fold of a scan: its dataset, and for wei546 the half of its patient number."""
    dataset = scan.split('/')[0]
    if dataset.startswith('wei546'):
        m = re.match(r'(\d+)_', os.path.basename(scan))
        if m:
            return 'wei546 patients 1-12' if int(m.group(1)) <= 12 else 'wei546 patients 13-24'
    return dataset


def parse_config(text):
    """'a=1 b=2' -> [('a', '1'), ('b', '2')]"""
    out = []
    for item in text.split():
        if '=' not in item:
            raise SystemExit('fold_out: expected NAME=VALUE, got ' + item)
        name, value = item.split('=', 1)
        out.append((name, value))
    return out


def describe(config):
    return ' '.join('%s=%s' % kv for kv in config) or 'defaults'


def positions_of(args, eval_dir):
    """evaluate_segmentation's options for the tooth positions of the scans in `eval_dir`: a folder
    of copies has the originals' (evaluate_segmentation finds those of the evaluation folder itself)"""
    return [] if eval_dir == args.eval_dir else ['--positions-dir', os.path.join(args.eval_dir, '..', 'real')]


def run_seeds(config, args, out, eval_dir=None):
    """Steps 1-2 on every scan; returns {scan: row}."""
    eval_dir = eval_dir or args.eval_dir
    cmd = [os.path.join(args.build_dir, 'examples/Dental_segmentation/evaluate_segmentation'), '--seeds',
           '--gt-dir', eval_dir, '--json', out] + positions_of(args, eval_dir)
    env = dict(os.environ)
    for name, value in config:
        if name.startswith('env:'):
            env[name[4:]] = value
        else:
            cmd += ['--set', '%s=%s' % (name, value)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=env)
    with open(out) as f:
        scans = json.load(f)['scans']
    rows = {}
    for s in scans:
        fdi_checked = sum(1 for g in s['seed_groups'] if g.get('ground_truth_fdi', 0))
        fdi_right = sum(1 for g in s['seed_groups'] if g.get('ground_truth_fdi', 0) and g['fdi'] == g['ground_truth_fdi'])
        rows[s['scan']] = {
            'teeth': s['ground_truth_teeth'], 'correct': s['correct'], 'lost': s['lost'], 'split': s['split'],
            'merged': s['merged'], 'spurious': s['spurious'], 'seed_vertices': s['seed_vertices'],
            'on_gingiva': s['seeds_on_gingiva'], 'jaw_known': 1 if s['expected_jaw'] else 0,
            'jaw_right': 1 if s['expected_jaw'] and s['jaw'] == s['expected_jaw'] else 0,
            'fdi_checked': fdi_checked, 'fdi_right': fdi_right}
    return rows


def run_whole(config, args, out, eval_dir=None):
    """segment_teeth on every scan, then the label scores; returns {scan: row}."""
    eval_dir = eval_dir or args.eval_dir
    pred = out + '.pred'
    os.makedirs(pred, exist_ok=True)
    bin_dir = os.path.join(args.build_dir, 'examples/Dental_segmentation')
    env = dict(os.environ)
    sets = []
    for name, value in config:
        if name.startswith('env:'):
            env[name[4:]] = value
        else:
            sets += ['--set', '%s=%s' % (name, value)]
    for root, _, files in os.walk(eval_dir):
        for f in sorted(files):
            if not f.endswith('.ply'):
                continue
            rel = os.path.relpath(os.path.join(root, f), eval_dir)
            target = os.path.join(pred, rel)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            subprocess.run([os.path.join(bin_dir, 'segment_teeth'), os.path.join(root, f), '-o', target, '--json',
                            target[:-4] + '.json', '--quiet'] + sets, env=env, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
    subprocess.run([os.path.join(bin_dir, 'evaluate_segmentation'), '--gt-dir', eval_dir, '--pred-dir', pred,
                    '--json', out] + positions_of(args, eval_dir), check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        files = json.load(f)['files']
    rows = {}
    for s in files:
        rows[s['file']] = {
            'teeth': s['ground_truth_teeth'], 'found': s['found'], 'missed': s['missed'], 'spurious': s['spurious'],
            'tsa': s['tsa_binary'], 'iou': s['mean_iou'],
            'boundary': s['boundary_error_mm'] if s['boundary_error_mm'] is not None else float('nan'),
            'fdi_checked': s.get('fdi_checked', 0), 'fdi_right': s.get('fdi_correct', 0),
            'jaw_known': 1 if s.get('expected_jaw') else 0,
            'jaw_right': 1 if s.get('expected_jaw') and s.get('jaw') == s.get('expected_jaw') else 0}
    return rows


def total(rows):
    t = {}
    for r in rows:
        for k, v in r.items():
            t[k] = t.get(k, 0) + v
    t['scans'] = len(rows)
    return t


def objective(rows, whole):
    """Smaller is better."""
    t = total(rows)
    if not t:
        return (0,)
    if whole:
        return (-(t['found'] - t['spurious']), -t['iou'])
    return ((t['teeth'] - t['correct']) + t['spurious'], t['on_gingiva'],
            t['fdi_checked'] - t['fdi_right'])


def table(title, rows, whole):
    t = total(rows)
    n = max(1, t['scans'])
    if whole:
        import math
        b = [r['boundary'] for r in rows if not math.isnan(r['boundary'])]
        return ('%-34s %3d scans %4d teeth: found %4d (%.1f %%), missed %3d, spurious %3d; TSA %.3f, mIoU %.3f, '
                'boundary %.3f mm; FDI %d/%d (%.1f %%), jaw %d/%d' % (
                    title, t['scans'], t['teeth'], t['found'], 100. * t['found'] / max(1, t['teeth']), t['missed'],
                    t['spurious'], t['tsa'] / n, t['iou'] / n, sum(b) / max(1, len(b)), t['fdi_right'],
                    t['fdi_checked'], 100. * t['fdi_right'] / max(1, t['fdi_checked']), t['jaw_right'],
                    t['jaw_known']))
    return ('%-34s %3d scans %4d teeth: one group %4d (%.1f %%), lost %3d, split %2d, merged %2d, spurious %2d; '
            'seed vertices on the gingiva %3d of %5d (%.2f %%); FDI %d/%d (%.1f %%); jaw %d/%d' % (
                title, t['scans'], t['teeth'], t['correct'], 100. * t['correct'] / max(1, t['teeth']), t['lost'],
                t['split'], t['merged'], t['spurious'], t['on_gingiva'], t['seed_vertices'],
                100. * t['on_gingiva'] / max(1, t['seed_vertices']), t['fdi_right'], t['fdi_checked'],
                100. * t['fdi_right'] / max(1, t['fdi_checked']), t['jaw_right'], t['jaw_known']))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--whole', action='store_true', help='the whole method (segment_teeth) instead of steps 1-2')
    ap.add_argument('--grid', action='append', default=[], help='NAME=V1,V2,...: values tried one at a time')
    ap.add_argument('--config', action='append', default=[], help='"NAME=V NAME2=V2": a configuration tried as a whole')
    ap.add_argument('--jobs', type=int, default=2, help='configurations evaluated at a time (default 2)')
    ap.add_argument('--eval-dir', default=os.environ.get('DENTAL_SEGMENTATION_EVAL_DIR',
                                                         os.path.join(TOP, '..', 'shared', 'data', 'eval')))
    ap.add_argument('--copies', action='append', default=[],
                    help='a folder of perturbed copies of the evaluation folder (scripts/perturb_scans.py); repeatable')
    ap.add_argument('--build-dir', default=os.path.join(TOP, 'build'))
    ap.add_argument('--out', default=None, help='where the per-configuration scores go (default: a temporary folder)')
    args = ap.parse_args()
    if not os.path.isdir(args.eval_dir):
        print('fold_out: no evaluation folder at %s (set DENTAL_SEGMENTATION_EVAL_DIR); nothing to do' % args.eval_dir)
        return 0
    for c in args.copies:
        if not os.path.isdir(c):
            raise SystemExit('fold_out: --copies %s is not a folder' % c)
    configs = [[]]
    for g in args.grid:
        name, values = g.split('=', 1)
        for v in values.split(','):
            configs.append([(name, v)])
    for c in args.config:
        configs.append(parse_config(c))
    out_dir = args.out or tempfile.mkdtemp(prefix='fold_out_')
    os.makedirs(out_dir, exist_ok=True)
    runner = run_whole if args.whole else run_seeds
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(lambda ic: runner(ic[1], args, os.path.join(out_dir, 'config%d.json' % ic[0])),
                                enumerate(configs)))
        # copies[k][i]: configuration i on the k-th folder of copies
        copies = [list(pool.map(lambda ic: runner(ic[1], args, os.path.join(out_dir, 'copy%d_config%d.json' % (k, ic[0])),
                                                  d), enumerate(configs))) for k, d in enumerate(args.copies)]
    scans = sorted(results[0])
    for k, d in enumerate(args.copies):
        if sorted(copies[k][0]) != scans:
            raise SystemExit('fold_out: the copies in %s are not those of %s (other scans)' % (d, args.eval_dir))

    def rows_of(i, names):
        """configuration i's rows on the scans `names`, and on their copies"""
        return [results[i][s] for s in names] + [c[i][s] for c in copies for s in names]

    folds = sorted(set(fold_of(s) for s in scans))
    held_out, chosen = [], {}
    for f in folds:
        train = [s for s in scans if fold_of(s) != f]
        # the best on the other folds; ties keep the earlier configuration (the defaults first)
        best = min(range(len(configs)), key=lambda i: (objective(rows_of(i, train), args.whole), i))
        chosen[f] = best
        held_out += [results[best][s] for s in scans if fold_of(s) == f]
    best_all = min(range(len(configs)), key=lambda i: (objective(rows_of(i, scans), args.whole), i))
    print(table('fold-out (chosen on the other folds)', held_out, args.whole))
    print(table('all scans, defaults', [results[0][s] for s in scans], args.whole))
    for k, d in enumerate(args.copies):
        print(table('copies %s: fold-out' % os.path.basename(os.path.normpath(d))[:14],
                    [copies[k][chosen[fold_of(s)]][s] for s in scans], args.whole))
        print(table('copies %s: defaults' % os.path.basename(os.path.normpath(d))[:14],
                    [copies[k][0][s] for s in scans], args.whole))
    if best_all != 0:
        print(table('all scans, best on all: ' + describe(configs[best_all])[:20], [results[best_all][s] for s in scans],
                    args.whole))
    print('\nper fold (held out: the configuration the other folds chose, and the defaults):')
    for f in folds:
        rows = [s for s in scans if fold_of(s) == f]
        print('  %-26s chose %-32s' % (f, describe(configs[chosen[f]])))
        print('    ' + table('held out', [results[chosen[f]][s] for s in rows], args.whole))
        if chosen[f] != 0:
            print('    ' + table('defaults', [results[0][s] for s in rows], args.whole))
    if len(configs) > 1:
        print('\nall scans, each configuration:')
        for i, c in enumerate(configs):
            print('  ' + table(describe(c)[:34], [results[i][s] for s in scans], args.whole))
            for k in range(len(copies)):
                print('  ' + table('  on copies %d' % (k + 1), [copies[k][i][s] for s in scans], args.whole))
    return 0


if __name__ == '__main__':
    sys.exit(main())
