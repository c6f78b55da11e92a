"""The Python binding, step by step (the manual's "Python, and a Cluster with Dask"):

    PYTHONPATH=build/python python3 python/examples/segment_and_correct.py [SCAN] [OUT_DIR]

segments a scan (by default a generated jaw), prints its teeth, makes a correction as a user's
click would, and writes the labelled PLY and the Teeth3DS JSON."""
import os
import sys

import numpy as np

import dental_segmentation as ds

out_dir = sys.argv[2] if len(sys.argv) > 2 else "."
os.makedirs(out_dir, exist_ok=True)

# 1. a scan as numpy arrays: read from a file, or a generated jaw (with its true labels)
if len(sys.argv) > 1 and sys.argv[1]:
    vertices, faces, truth = ds.read_scan(sys.argv[1])
else:
    vertices, faces, truth, _ = ds.make_synthetic_jaw(faces=20000, jaw="upper", seed=7)
print("scan: %d vertices, %d faces" % (len(vertices), len(faces)))

# 2. segment it: the gingiva and one region per tooth, with FDI numbers
s = ds.segment_teeth(vertices, faces)
print("%s jaw, %d teeth in %.0f ms" % (s.jaw, len(s.teeth), 1e3 * s.times["total"]))
print("label  FDI  class     area_mm2  confidence")
for t in s.teeth:
    print("%5d  %3d  %-8s  %8.1f  %10.2f" % (t.label, t.fdi, t.tooth_class, t.area, t.confidence))
if truth is not None:
    print("faces labelled as in the file: %.3f" % np.mean(s.face_labels == truth))

# 3. a correction: take tooth 3 away (as if it were wrong), then bring it back with one click
#    at the middle of its crown, "new tooth" (label K + 1)
tooth = s.teeth[2]
centre = tooth.seed_points.mean(axis=0)
before = s.face_labels.copy()
s.remove_seeds(centre, np.linalg.norm(tooth.seed_points - centre, axis=1).max() + 0.5)
s.update()
print("after removing tooth %d: %d teeth (%.0f ms)" % (tooth.fdi, len(s.teeth), 1e3 * s.times["update"]))
s.add_seed(centre, len(s.teeth) + 1)
s.update()
back = s.teeth[-1]
overlap = np.logical_and(s.face_labels == back.label, before == tooth.label).sum() / \
    np.logical_or(s.face_labels == back.label, before == tooth.label).sum()
print("after one click: %d teeth, the new one overlaps the old region at IoU %.2f (%.0f ms)"
      % (len(s.teeth), overlap, 1e3 * s.times["update"]))

# 4. the results as files (each written whole or not at all)
s.write_labeled_ply(os.path.join(out_dir, "segmented.ply"))
j = ds.teeth3ds_json(s, os.path.join(out_dir, "segmented.json"))
print("wrote %s and %s (%d vertex labels)" % (os.path.join(out_dir, "segmented.ply"),
                                               os.path.join(out_dir, "segmented.json"), len(j["labels"])))
sys.exit(0 if overlap >= 0.9 else 1)
