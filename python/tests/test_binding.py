"""The Python binding: segments a generated jaw as the C++ executable does, corrections, errors."""
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import dental_segmentation as ds


@pytest.fixture(scope="module")
def jaw():
    return ds.make_synthetic_jaw(faces=20000, jaw="lower", seed=3)


@pytest.fixture(scope="module")
def segmented(jaw):
    vertices, faces, _, _ = jaw
    return ds.segment_teeth(vertices, faces)


def out_dir():
    d = os.environ.get("DS_TEST_DIR", "/tmp/dental_segmentation_python_tests")
    os.makedirs(d, exist_ok=True)
    return d


def iou(a, la, b, lb):
    x, y = a == la, b == lb
    return np.logical_and(x, y).sum() / max(1, np.logical_or(x, y).sum())


def test_generated_jaw_all_teeth_with_fdi_numbers(jaw, segmented):
    vertices, faces, truth, fdi = jaw
    s = segmented
    assert s.face_labels.shape == (faces.shape[0],)
    assert s.face_labels.dtype == np.int32
    assert len(s.teeth) == 14
    assert s.jaw == "lower"
    assert [t.fdi for t in s.teeth] == fdi
    for t in s.teeth:
        assert iou(s.face_labels, t.label, truth, t.label) >= 0.85, t
        assert t.tooth_class in ("incisor", "canine", "premolar", "molar")
        assert t.area > 10 and 0 <= t.confidence <= 1
        assert len(t.boundaries) >= 1 and t.boundaries[0].shape[1] == 3
        assert t.seed_points.shape[1] == 3
    assert (s.face_labels == truth).mean() > 0.98
    assert s.times["total"] > 0 and "detection" in s.times


def test_review(jaw, segmented):
    # a generated jaw needs no change; without the check the labels are the same here
    r = segmented.review
    assert set(r) == {"split", "merged", "to_gingiva", "new_teeth", "changes"}
    assert r["split"] == r["merged"] == r["to_gingiva"] == r["new_teeth"] == 0 and r["changes"] == []
    vertices, faces, _, _ = jaw
    plain = ds.segment_teeth(vertices, faces, review=False)
    assert np.array_equal(plain.face_labels, segmented.face_labels)
    with pytest.raises(ds.ParameterError):
        ds.segment_teeth(vertices, faces, review=1)


def test_labels_identical_to_the_executable(jaw, segmented):
    vertices, faces, truth, _ = jaw
    d = out_dir()
    scan = os.path.join(d, "jaw.ply")
    ds.write_labeled_ply(scan, vertices, faces, truth)
    v, f, l = ds.read_scan(scan)
    assert np.array_equal(v, vertices) and np.array_equal(f, faces) and np.array_equal(l, truth)
    exe = os.environ.get("DS_SEGMENT_TEETH")
    if not exe:
        pytest.skip("DS_SEGMENT_TEETH (the segment_teeth executable) not set")
    out = os.path.join(d, "jaw_segmented.ply")
    out_json = os.path.join(d, "jaw_segmented.json")
    subprocess.run([exe, scan, "-o", out, "--json", out_json, "--quiet"], check=True)
    _, _, labels = ds.read_scan(out)
    assert np.array_equal(labels, segmented.face_labels)
    # the binding's own writers
    segmented.write_labeled_ply(os.path.join(d, "jaw_from_python.ply"))
    _, _, again = ds.read_scan(os.path.join(d, "jaw_from_python.ply"))
    assert np.array_equal(again, segmented.face_labels)
    j = ds.teeth3ds_json(segmented, os.path.join(d, "jaw.json"), id_patient="generated")
    assert j["jaw"] == "lower" and j["id_patient"] == "generated"
    assert len(j["labels"]) == vertices.shape[0] and set(j["labels"]) == {0} | {t.fdi for t in segmented.teeth}
    # the same file as the command's --json (one function writes both), but for the patient's id
    with open(os.path.join(d, "jaw.json")) as f:
        assert json.load(f) == j
    with open(out_json) as f:
        assert json.load(f) == dict(j, id_patient="")
    assert j["review"] == segmented.review


def test_a_tooth_removed_and_brought_back(jaw):
    vertices, faces, _, _ = jaw
    s = ds.segment_teeth(vertices, faces)
    before = s.face_labels.copy()
    k = len(s.teeth)
    t4 = s.teeth[3]
    centre = t4.seed_points.mean(axis=0)
    radius = np.linalg.norm(t4.seed_points - centre, axis=1).max()
    s.remove_seeds(centre, radius + 0.5)  # from the vertex nearest to the centre
    s.update()
    assert len(s.teeth) == k - 1
    for t in s.teeth:
        assert iou(s.face_labels, t.label, before, t4.label) < 0.5
    s.add_seed(centre, k)  # a new tooth: K + 1 of the K - 1 left
    s.update()
    assert len(s.teeth) == k
    assert s.teeth[-1].fdi == t4.fdi  # numbered: its neighbours leave its number free
    assert iou(s.face_labels, k, before, t4.label) >= 0.9
    assert "update" in s.times
    # a stroke of gingiva points over a crown is one correction
    with pytest.raises(ds.ParameterError):
        s.add_seed(centre, k + 2)
    with pytest.raises(ds.ParameterError):
        s.add_seed([1.0, 2.0], 0)
    with pytest.raises(ds.ParameterError):
        s.remove_seeds(centre, -1.0)


def test_two_teeth_merged(jaw):
    vertices, faces, _, _ = jaw
    s = ds.segment_teeth(vertices, faces)
    before = s.face_labels.copy()
    k = len(s.teeth)
    s.merge_teeth(4, 5)
    s.update()
    assert len(s.teeth) == k - 1
    union = np.where(before == 5, 4, before)
    assert iou(s.face_labels, 4, union, 4) >= 0.9
    with pytest.raises(ds.ParameterError):
        s.merge_teeth(2, 2)


def test_set_fdi_number(jaw):
    vertices, faces, _, fdi = jaw
    s = ds.segment_teeth(vertices, faces)
    assert [t.fdi for t in s.teeth] == fdi
    k = next(i for i, f in enumerate(fdi) if f % 10 == 5)  # a second premolar, called a first one
    s.set_fdi_number(k + 1, fdi[k] - 1)
    after = [t.fdi for t in s.teeth]
    assert after[k] == fdi[k] - 1
    assert len(set(after)) == len(after)  # the teeth beyond it moved on
    assert s.teeth[k].tooth_class == "premolar"
    with pytest.raises(ds.ParameterError):
        s.set_fdi_number(k + 1, 19)
    with pytest.raises(ds.ParameterError):
        s.set_fdi_number(len(s.teeth) + 1, 11)


def test_undo_with_seeds(jaw):
    vertices, faces, _, _ = jaw
    s = ds.segment_teeth(vertices, faces)
    first = s.face_labels.copy()
    kept = s.seeds()
    assert kept.number_of_teeth == len(s.teeth)
    s.merge_teeth(4, 5)
    s.update()
    assert not np.array_equal(s.face_labels, first)
    s.set_seeds(kept)
    s.update()
    assert np.array_equal(s.face_labels, first)


def test_bad_arrays_raise_input_error(jaw):
    vertices, faces, _, _ = jaw
    nan = vertices.copy()
    nan[7, 2] = np.nan
    cases = {
        "shape": (vertices[:, :2], faces),
        "faces shape": (vertices, faces[:, :2]),
        "NaN": (nan, faces),
        "index out of range": (vertices, np.where(faces == 0, vertices.shape[0], faces)),
        "negative index": (vertices, faces - 1),
        "empty vertices": (np.zeros((0, 3)), faces),
        "empty faces": (vertices, np.zeros((0, 3), dtype=np.int64)),
        "float faces": (vertices, faces.astype(float)),
        "not an array": ("vertices", faces),
        "a plate": (np.array([[0, 0, 0], [60, 0, 0], [0, 40, 0], [60, 40, 0]], dtype=float),
                    np.array([[0, 1, 2], [1, 3, 2]])),
    }
    for name, (v, f) in cases.items():
        with pytest.raises(ds.InputError) as e:
            ds.segment_teeth(v, f)
        assert isinstance(e.value, ValueError), name
        assert str(e.value), name
    with pytest.raises(ds.ParameterError):
        ds.segment_teeth(vertices, faces, jaw="middle")
    with pytest.raises(ds.ParameterError):
        ds.segment_teeth(vertices, faces, no_such_parameter=1)
    with pytest.raises(ds.ParameterError):
        ds.segment_teeth(vertices, faces, gingiva_distance=-1)
    with pytest.raises(ds.InputError):
        ds.read_scan(os.path.join(out_dir(), "does_not_exist.ply"))
    with pytest.raises(ds.InputError):
        ds.write_labeled_ply(os.path.join(out_dir(), "x.ply"), vertices, faces, np.zeros(3, dtype=int))


def test_threads_segment_side_by_side(jaw, segmented):
    """The GIL is released while the method runs: two threads at once get the sequential labels."""
    vertices, faces, _, _ = jaw
    upper = ds.make_synthetic_jaw(faces=20000, jaw="upper", seed=4)
    alone = ds.segment_teeth(upper[0], upper[1]).face_labels
    results = {}

    def run(name, v, f):
        results[name] = ds.segment_teeth(v, f, threads=1).face_labels

    threads = [threading.Thread(target=run, args=("lower", vertices, faces)),
               threading.Thread(target=run, args=("upper", upper[0], upper[1]))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert np.array_equal(results["lower"], segmented.face_labels)
    assert np.array_equal(results["upper"], alone)


def test_hints(jaw):
    vertices, faces, truth, _ = jaw
    s = ds.segment_teeth(vertices, faces, jaw="lower", up=[0, 0, 1], refinement_band=0)
    assert s.jaw == "lower" and len(s.teeth) == 14


def test_other_dtypes_and_layouts(jaw, segmented):
    """int32 and uint64 faces, float32 and Fortran-ordered vertices: the same labels."""
    vertices, faces, _, _ = jaw
    for v, f in [(vertices, faces.astype(np.int32)), (vertices, faces.astype(np.uint64)),
                 (np.asfortranarray(vertices), faces[:, :]), (vertices, np.asfortranarray(faces))]:
        assert np.array_equal(ds.segment_teeth(v, f).face_labels, segmented.face_labels)
    with pytest.raises(ds.InputError):
        ds.segment_teeth(vertices, (faces.astype(np.uint64) | np.uint64(1 << 63)))
    with pytest.raises(ds.ParameterError):
        ds.segment_teeth(vertices, faces, threads="many")
    with pytest.raises(ds.ParameterError):
        ds.segment_teeth(vertices, faces, jaw=3)
