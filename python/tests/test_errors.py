"""Bad input raises ValueError with the command line's message, naming the field."""

import pytest

import allgrasp

POINT, NORMAL = [20.0, -68.0, 36.0], [0.6, 0.0, 0.8]


def test_a_contact_on_no_finger_names_the_field(ma1_hand):
    with pytest.raises(ValueError, match=r"Grasp: contacts\[1\]\.finger: no finger named 'pinky'"):
        allgrasp.Grasp(ma1_hand, contacts=[("ring", POINT, NORMAL), ("pinky", POINT, NORMAL)])


def test_a_malformed_contact_names_the_field(ma1_hand):
    with pytest.raises(ValueError, match=r"contacts\[0\]\.point"):
        allgrasp.Grasp(ma1_hand, contacts=[("ring", [1.0, 2.0], NORMAL)])
    with pytest.raises(ValueError, match=r"contacts\[0\]\.normal"):
        allgrasp.Grasp(ma1_hand, contacts=[("ring", POINT, [0.0, 0.0, 0.0])])
    with pytest.raises(ValueError, match=r"contacts\[0\]\.point\[1\]"):
        allgrasp.Grasp(ma1_hand, contacts=[("ring", [1.0, float("nan"), 2.0], NORMAL)])
    with pytest.raises(ValueError, match=r"contacts\[0\]: a contact is \(finger, point, normal\)"):
        allgrasp.Grasp(ma1_hand, contacts=[("ring", POINT)])
    with pytest.raises(ValueError, match=r"contacts\[1\]\.finger: finger 'ring' already has"):
        allgrasp.Grasp(ma1_hand, contacts=[("ring", POINT, NORMAL), ("ring", POINT, NORMAL)])


def test_a_bad_coupling_names_the_field(ma1_hand):
    with pytest.raises(ValueError, match=r"couplings\[0\]\[1\]: no joint named 'ring_phi9'"):
        allgrasp.Grasp(ma1_hand, contacts=[("ring", POINT, NORMAL)],
                       couplings=[("ring_phi3", "ring_phi9")])
    with pytest.raises(ValueError, match=r"couplings\[0\]\.finger: finger 'middle' has no contact"):
        allgrasp.Grasp(ma1_hand, contacts=[("ring", POINT, NORMAL)],
                       couplings=[{"finger": "middle", "joints": [3, 4]}])


def test_bad_units_name_the_field(ma1_hand):
    with pytest.raises(ValueError, match=r"units\.length: unknown length unit 'inch'"):
        allgrasp.Grasp(ma1_hand, contacts=[("ring", POINT, NORMAL)], units={"length": "inch"})


def test_files_name_themselves(ma1_dir, tmp_path):
    with pytest.raises(ValueError, match="cannot open the file"):
        allgrasp.load_hand(tmp_path / "missing.yaml")
    bad = tmp_path / "grasp.yaml"
    bad.write_text(f"hand: {ma1_dir / 'hand.yaml'}\ncontacts:\n  - {{finger: ring, point: [1, 2], normal: [1, 0, 0]}}\n")
    with pytest.raises(ValueError, match=rf"{bad}: contacts\[0\]\.point"):
        allgrasp.load_grasp(bad)


def test_search_settings_are_checked(ma1_hand):
    grasp = allgrasp.Grasp(ma1_hand, contacts=[("ring", POINT, NORMAL)])
    with pytest.raises(ValueError, match="sigma: must be positive"):
        allgrasp.solve_grasp(grasp, sigma=0)
    with pytest.raises(ValueError, match="threads: must be at least 1"):
        allgrasp.solve_grasp(grasp, threads=0)


def test_a_bad_system_names_the_line():
    with pytest.raises(ValueError, match=r"<system>:4: "):
        allgrasp.solve_system("Variables\n x in [0, 1];\nConstraints\n x = sin(x);\nend\n")
    with pytest.raises(ValueError, match="cannot open"):
        allgrasp.solve_system("no-such-file.mbx")
