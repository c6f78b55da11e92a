#!/usr/bin/env python3
"""Perturbed copies of labelled scans, to measure how stable the method's answers are.

A labelled scan moved by a few micrometres, or split into finer triangles on the same surface, is
the same jaw: its teeth, jaw and FDI numbers must not change. This script writes such copies of
every binary PLY of a folder (float or double coordinates, triangle faces, an optional per-face
`label`), keeping the folder's layout and each header's comments (so that `evaluate_segmentation`
still finds the originals' tooth positions):

  scripts/perturb_scans.py IN_DIR OUT_DIR [--noise MM] [--seed N] [--subdivide K]

  --noise MM     every distinct vertex position moves by a uniform offset in [-MM, MM] along each
                 axis (vertices at the same position, as in scans with unwelded duplicates, move
                 together, so that the surface stays connected); default 0
  --seed N       the offsets' random seed (default 1)
  --subdivide K  split every triangle into 4 at its edges' midpoints, K times (the same surface;
                 labels carried to the new faces); default 0. The faces are then no longer those of
                 the original, so FDI positions read from it do not apply

Then score the copies as the originals, for example (steps 1-2, and the whole method):

  scripts/perturb_scans.py ../shared/data/eval /tmp/eval_noise --noise 0.005 --seed 2
  build/examples/Dental_segmentation/evaluate_segmentation --seeds --gt-dir /tmp/eval_noise \\
      --positions-dir ../shared/data/real
  DENTAL_SEGMENTATION_POSITIONS_DIR=../shared/data/real scripts/evaluate_real_scans.sh /tmp/eval_noise

OUT_DIR must lie outside the repository: the scans' licences do not allow copies in it. Needs only
Python 3's standard library.
"""
import argparse
import os
import random
import struct
import subprocess
import sys

TYPES = {'char': 'b', 'int8': 'b', 'uchar': 'B', 'uint8': 'B', 'short': 'h', 'int16': 'h',
         'ushort': 'H', 'uint16': 'H', 'int': 'i', 'int32': 'i', 'uint': 'I', 'uint32': 'I',
         'float': 'f', 'float32': 'f', 'double': 'd', 'float64': 'd'}


def fail(message):
    sys.exit('perturb_scans: ' + message)


def read_ply(path):
    with open(path, 'rb') as f:
        data = f.read()
    end = data.find(b'end_header\n')
    if not data.startswith(b'ply') or end < 0:
        raise ValueError('not a PLY file')
    lines = data[:end].decode('ascii', 'replace').split('\n')
    body = end + len('end_header\n')
    comments, elements = [], []
    for line in lines[1:]:
        w = line.split()
        if not w:
            continue
        if w[0] == 'format' and w[1] != 'binary_little_endian':
            raise ValueError('only binary little-endian PLY is read (found %s)' % w[1])
        elif w[0] in ('comment', 'obj_info'):
            comments.append(line)
        elif w[0] == 'element':
            elements.append((w[1], int(w[2]), []))
        elif w[0] == 'property':
            elements[-1][2].append(w[1:])
    if [e[0] for e in elements[:2]] != ['vertex', 'face']:
        raise ValueError('expected a vertex then a face element')
    (_, nv, vprops), (_, nf, fprops) = elements[0], elements[1]
    if len(elements) > 2:
        raise ValueError('elements after the faces are not read')
    if [p[-1] for p in vprops[:3]] != ['x', 'y', 'z'] or any(p[0] == 'list' for p in vprops):
        raise ValueError('vertices must start with x, y, z and hold no list')
    vfmt = '<' + ''.join(TYPES[p[0]] for p in vprops)
    vsize = struct.calcsize(vfmt)
    vertices = [v[:3] for v in struct.iter_unpack(vfmt, data[body:body + vsize * nv])]
    offset = body + vsize * nv
    if not fprops or fprops[0][0] != 'list' or fprops[0][-1] not in ('vertex_indices', 'vertex_index'):
        raise ValueError('faces must start with their vertex list')
    rest = fprops[1:]
    if any(p[0] == 'list' for p in rest):
        raise ValueError('faces may hold one list only')
    label_at = [p[-1] for p in rest].index('label') if any(p[-1] == 'label' for p in rest) else -1
    # a triangle's whole record: its vertex count (3), its three indices, its other properties
    record = struct.Struct('<' + TYPES[fprops[0][1]] + 3 * TYPES[fprops[0][2]] + ''.join(TYPES[p[0]] for p in rest))
    faces, labels = [], []
    for _ in range(nf):
        r = record.unpack_from(data, offset)
        offset += record.size
        if r[0] != 3:
            raise ValueError('a face with %d vertices (triangles only)' % r[0])
        faces.append(r[1:4])
        labels.append(r[4 + label_at] if label_at >= 0 else None)
    if any(i < 0 or i >= nv for f in faces for i in f):
        raise ValueError('a face refers to a vertex that is not there')
    coordinate = vprops[0][0]
    return comments, coordinate, vertices, faces, labels if label_at >= 0 else None


def subdivide(vertices, faces, labels):
    vertices = list(vertices)
    middle = {}

    def mid(a, b):
        key = (a, b) if a < b else (b, a)
        if key not in middle:
            p, q = vertices[a], vertices[b]
            vertices.append(tuple((p[i] + q[i]) / 2 for i in range(3)))
            middle[key] = len(vertices) - 1
        return middle[key]

    out_faces, out_labels = [], []
    for k, (a, b, c) in enumerate(faces):
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out_faces += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        if labels is not None:
            out_labels += [labels[k]] * 4
    return vertices, out_faces, out_labels if labels is not None else None


def write_ply(path, comments, coordinate, vertices, faces, labels, note):
    c = 'double' if coordinate in ('double', 'float64') else 'float'
    head = ['ply', 'format binary_little_endian 1.0'] + comments + ['comment ' + note,
            'element vertex %d' % len(vertices)] + ['property %s %s' % (c, a) for a in 'xyz'] + [
            'element face %d' % len(faces), 'property list uchar int vertex_indices']
    if labels is not None:
        head.append('property int label')
    head.append('end_header')
    vfmt = '<3' + ('d' if c == 'double' else 'f')
    parts = [('\n'.join(head) + '\n').encode('ascii'), b''.join(struct.pack(vfmt, *v) for v in vertices)]
    if labels is None:
        parts.append(b''.join(struct.pack('<B3i', 3, *f) for f in faces))
    else:
        parts.append(b''.join(struct.pack('<B3ii', 3, f[0], f[1], f[2], l) for f, l in zip(faces, labels)))
    os.makedirs(os.path.dirname(path) or '.', exist_ok=True)
    temporary = path + '.part'
    with open(temporary, 'wb') as f:
        for p in parts:
            f.write(p)
    os.replace(temporary, path)  # never a half-written file under the final name


def inside_repository(path):
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        top = subprocess.run(['git', '-C', here, 'rev-parse', '--show-toplevel'], capture_output=True,
                             text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        top = os.path.dirname(here)
    top, path = os.path.realpath(top), os.path.realpath(path)
    return path == top or path.startswith(top + os.sep)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('in_dir')
    ap.add_argument('out_dir')
    ap.add_argument('--noise', type=float, default=0.0, help='mm, the largest offset along each axis')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--subdivide', type=int, default=0, help='midpoint subdivisions (each: 4 times the faces)')
    a = ap.parse_args()
    if not os.path.isdir(a.in_dir):
        fail('%s is not a folder' % a.in_dir)
    if not (a.noise >= 0) or a.noise > 1:
        fail('--noise must be in [0, 1] mm')
    if not 0 <= a.subdivide <= 3:
        fail('--subdivide must be 0 to 3')
    if inside_repository(a.out_dir):
        fail('%s is inside the repository; the scans\' licences do not allow copies there' % a.out_dir)
    if os.path.realpath(a.out_dir) == os.path.realpath(a.in_dir):
        fail('OUT_DIR must differ from IN_DIR')
    files = sorted(os.path.relpath(os.path.join(d, f), a.in_dir) for d, _, fs in os.walk(a.in_dir)
                   for f in fs if f.lower().endswith('.ply'))
    if not files:
        fail('no PLY file in %s' % a.in_dir)
    note = 'perturb_scans: noise %g mm (seed %d), %d subdivision(s)' % (a.noise, a.seed, a.subdivide)
    written = 0
    for k, rel in enumerate(files):
        try:
            comments, coordinate, vertices, faces, labels = read_ply(os.path.join(a.in_dir, rel))
        except (ValueError, struct.error, OSError) as e:
            print('perturb_scans: %s skipped: %s' % (rel, e), file=sys.stderr)
            continue
        if a.noise > 0:
            # one generator per file, so that a file's copy does not depend on the others
            rng = random.Random('%d/%s' % (a.seed, rel))
            moved = {}
            for i, p in enumerate(vertices):
                if p not in moved:
                    moved[p] = tuple(x + rng.uniform(-a.noise, a.noise) for x in p)
                vertices[i] = moved[p]
        for _ in range(a.subdivide):
            vertices, faces, labels = subdivide(vertices, faces, labels)
        write_ply(os.path.join(a.out_dir, rel), comments, coordinate, vertices, faces, labels, note)
        written += 1
        print('\rperturb_scans: %d of %d' % (k + 1, len(files)), end='', file=sys.stderr, flush=True)
    print('\nperturb_scans: wrote %d scans to %s (%s)' % (written, a.out_dir, note), file=sys.stderr)
    return 0 if written else 1


if __name__ == '__main__':
    sys.exit(main())
