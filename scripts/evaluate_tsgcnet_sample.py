#!/usr/bin/env python3
"""Scores segment_teeth on the public TSGCNet sample, a real scan that none of the package's values
was chosen on (it is not in the evaluation folder), as a check of how the method generalises.

  scripts/evaluate_tsgcnet_sample.py [SAMPLE_PLY] [--build-dir DIR] [--keep DIR]

SAMPLE_PLY defaults to $DENTAL_SEGMENTATION_REAL_DIR/tsgcnet_sample/01DKE9WR_l_14.ply, then
../shared/data/real/tsgcnet_sample/01DKE9WR_l_14.ply. Its faces carry a colour per tooth *type*
(white gingiva; the left and right tooth of a type share a colour). The script makes instances of
them (each type on each side of the midline half-way between the first molars), writes the
scan with those labels as a binary PLY in a temporary folder (never into the repository: the
sample's licence is unknown), runs segment_teeth on it, which scores itself against the labels of
its file, and prints that line together with the FDI numbers and the types they should be.
Needs Python 3 and NumPy (Debian python3-numpy).
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)

# TSGCNet's colours (its dataloader.py), by tooth type
TYPES = {(255, 255, 255): 'gingiva', (255, 0, 255): 'central incisor', (0, 0, 255): 'lateral incisor',
         (0, 255, 255): 'canine', (0, 255, 0): 'first premolar', (255, 255, 0): 'second premolar',
         (255, 125, 0): 'first molar', (255, 0, 0): 'second molar'}
POSITION = {'central incisor': 1, 'lateral incisor': 2, 'canine': 3, 'first premolar': 4,
            'second premolar': 5, 'first molar': 6, 'second molar': 7}


def read_ascii_ply(path):
    with open(path, 'rb') as f:
        header = []
        while True:
            line = f.readline()
            if not line:
                sys.exit('evaluate_tsgcnet_sample: %s: no end_header' % path)
            line = line.decode('ascii', 'replace').strip()
            header.append(line)
            if line == 'end_header':
                break
        if 'format ascii 1.0' not in header:
            sys.exit('evaluate_tsgcnet_sample: %s is not an ASCII PLY' % path)
        nv = int(next(h for h in header if h.startswith('element vertex')).split()[-1])
        nf = int(next(h for h in header if h.startswith('element face')).split()[-1])
        rows = f.read().decode('ascii').split('\n')
    points = np.array([[float(x) for x in rows[i].split()[:3]] for i in range(nv)])
    faces, colours = [], []
    for j in range(nf):
        p = rows[nv + j].split()
        n = int(p[0])
        if n != 3:
            sys.exit('evaluate_tsgcnet_sample: face %d is not a triangle' % j)
        faces.append([int(x) for x in p[1:4]])
        colours.append(tuple(int(x) for x in p[4:7]))
    return points, np.array(faces), colours


def instances(points, faces, colours):
    """One label per tooth type and side, 0 for the gingiva. The side is that of the arch's midline:
    the plane half-way between the two first molars (2-means of their faces), across the line
    joining them; a part of under 20 faces is left to the gingiva."""
    centroid = points[faces].mean(axis=1)
    kind = [TYPES.get(c, 'gingiva') for c in colours]
    molars = centroid[[k == 'first molar' for k in kind]]
    if len(molars) < 2:
        sys.exit('evaluate_tsgcnet_sample: no first molars in the labels: cannot tell left from right')
    # 2-means, from the two faces farthest apart along the molars' principal axis
    axis = np.linalg.svd(molars - molars.mean(axis=0), full_matrices=False)[2][0]
    t = (molars - molars.mean(axis=0)) @ axis
    a, b = molars[t.argmin()], molars[t.argmax()]
    for _ in range(20):
        near_a = np.linalg.norm(molars - a, axis=1) < np.linalg.norm(molars - b, axis=1)
        a, b = molars[near_a].mean(axis=0), molars[~near_a].mean(axis=0)
    across = (b - a) / np.linalg.norm(b - a)
    side = ((centroid - 0.5 * (a + b)) @ across > 0).astype(int)
    labels = np.zeros(len(faces), dtype=np.int32)
    kinds = {}
    for name in POSITION:
        for sd in (0, 1):
            members = [j for j in range(len(faces)) if kind[j] == name and side[j] == sd]
            if len(members) < 20:
                continue
            label = len(kinds) + 1
            labels[members] = label
            kinds[label] = name
    return labels, kinds


def write_binary_ply(path, points, faces, labels):
    with open(path, 'wb') as f:
        f.write(('ply\nformat binary_little_endian 1.0\ncomment the TSGCNet sample, tooth types made '
                 'instances by scripts/evaluate_tsgcnet_sample.py\nelement vertex %d\nproperty float x\n'
                 'property float y\nproperty float z\nelement face %d\nproperty list uchar int vertex_indices\n'
                 'property int label\nend_header\n' % (len(points), len(faces))).encode('ascii'))
        f.write(points.astype('<f4').tobytes())
        rec = np.zeros(len(faces), dtype=[('n', 'u1'), ('v', '<i4', 3), ('l', '<i4')])
        rec['n'] = 3
        rec['v'] = faces
        rec['l'] = labels
        f.write(rec.tobytes())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    real = os.environ.get('DENTAL_SEGMENTATION_REAL_DIR', os.path.join(TOP, '..', 'shared', 'data', 'real'))
    ap.add_argument('sample', nargs='?', default=os.path.join(real, 'tsgcnet_sample', '01DKE9WR_l_14.ply'))
    ap.add_argument('--build-dir', default=os.path.join(TOP, 'build'))
    ap.add_argument('--keep', help='write the labelled scan and the result into this folder instead of a temporary one')
    a = ap.parse_args()
    if not os.path.isfile(a.sample):
        print('evaluate_tsgcnet_sample: no sample at %s (set DENTAL_SEGMENTATION_REAL_DIR); nothing to do' % a.sample)
        return 0
    tool = os.path.join(a.build_dir, 'examples', 'Dental_segmentation', 'segment_teeth')
    if not os.access(tool, os.X_OK):
        sys.exit('evaluate_tsgcnet_sample: %s is missing: build the examples first' % tool)
    points, faces, colours = read_ascii_ply(a.sample)
    labels, kinds = instances(points, faces, colours)
    work = a.keep or tempfile.mkdtemp(prefix='tsgcnet_')
    os.makedirs(work, exist_ok=True)
    gt = os.path.join(work, 'sample_labelled.ply')
    write_binary_ply(gt, points, faces, labels)
    out = os.path.join(work, 'sample_segmented.ply')
    r = subprocess.run([tool, gt, '-o', out], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit('evaluate_tsgcnet_sample: segment_teeth failed (%d): %s' % (r.returncode, r.stderr.strip()))
    print('%s: %d faces, %d teeth in the labels (%s)' % (os.path.basename(a.sample), len(faces), len(kinds),
          ', '.join('%d %s' % (k, v) for k, v in sorted(kinds.items()))))
    for line in r.stdout.splitlines():
        if line.startswith('against the file') or 'teeth (' in line:
            print(line)
    # each predicted tooth's FDI position against the type of the labelled tooth it overlaps most
    with open(out, 'rb') as f:
        data = f.read()
    body = data.index(b'end_header\n') + len(b'end_header\n')
    nv, nf = len(points), len(faces)
    vertex = np.dtype([('x', '<f8'), ('y', '<f8'), ('z', '<f8'), ('l', '<i4'), ('r', 'u1'), ('g', 'u1'), ('b', 'u1')])
    face = np.dtype([('n', 'u1'), ('v', '<i4', 3), ('l', '<i4')])
    predicted = np.frombuffer(data, dtype=face, count=nf, offset=body + vertex.itemsize * nv)['l']
    fdi = {}
    for line in r.stdout.splitlines():
        p = line.split()
        if len(p) >= 3 and p[0].isdigit() and p[1].isdigit():
            fdi[int(p[0])] = int(p[1])
    right = 0
    for t in sorted(fdi):
        on = labels[predicted == t]
        on = on[on > 0]
        if len(on) == 0:
            print('  tooth %d (FDI %d): on the gingiva' % (t, fdi[t]))
            continue
        g = int(np.bincount(on).argmax())
        ok = POSITION[kinds[g]] == fdi[t] % 10
        right += ok
        print('  tooth %d (FDI %d) on the %s%s' % (t, fdi[t], kinds[g], '' if ok else '  <- another position'))
    print('positions right: %d of %d teeth (the side is not in the labels)' % (right, len(fdi)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
