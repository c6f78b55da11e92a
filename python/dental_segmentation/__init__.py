"""Automatic tooth segmentation of dental scans: the CGAL Dental_segmentation package in Python.

    import dental_segmentation as ds
    vertices, faces, labels = ds.read_scan("scan.ply")   # numpy arrays; labels None when absent
    s = ds.segment_teeth(vertices, faces)                 # jaw=None, up=None, **named parameters
    s.face_labels                                         # per face: 0 = gingiva, 1..K = teeth
    [(t.label, t.fdi, t.tooth_class, t.area, t.confidence) for t in s.teeth]
    s.add_seed(point, 0); s.update()                      # a correction: this spot is gingiva
    ds.write_labeled_ply("out.ply", vertices, faces, s.face_labels)
    ds.teeth3ds_json(s, "out.json")

Errors are exceptions: ds.InputError (bad arrays or files, a scan that shows no dental arch) and
ds.ParameterError (a bad option), both subclasses of ValueError, with the library's messages.
The GIL is released while the method runs, so threads segment scans side by side. For whole
folders see dental_segmentation.batch (Dask).
"""
import json as _json
import os as _os

from ._dental_segmentation import (  # noqa: F401
    Error,
    InputError,
    ParameterError,
    Segmentation,
    Tooth,
    make_synthetic_jaw,
    read_scan,
    segment_teeth,
    write_labeled_ply,
)

__all__ = ["Error", "InputError", "ParameterError", "Segmentation", "Tooth", "make_synthetic_jaw",
           "read_scan", "segment_teeth", "write_labeled_ply", "teeth3ds_json", "segment_file"]


def teeth3ds_json(segmentation, path=None, id_patient=""):
    """The Teeth3DS labels of a segmentation as a dict (per vertex: "labels" FDI numbers, 0 =
    gingiva, and "instances"; "jaw", "id_patient"; and "review", what the check against the arch
    model changed, as `Segmentation.review`); written to `path` too (whole or not at all) when
    given: the same file as `segment_teeth SCAN --json` writes, but for the patient's id."""
    text = segmentation._teeth3ds_json(id_patient, "" if path is None else str(_os.fspath(path)))
    return _json.loads(text)


def segment_file(path, ply=None, json=None, jaw=None, up=None, **named_parameters):
    """Reads the scan `path`, segments it, writes the labelled PLY and the Teeth3DS JSON when
    asked, and returns the Segmentation."""
    vertices, faces, _ = read_scan(str(path))
    s = segment_teeth(vertices, faces, jaw=jaw, up=up, **named_parameters)
    if ply is not None:
        s.write_labeled_ply(str(ply))
    if json is not None:
        teeth3ds_json(s, json)
    return s
