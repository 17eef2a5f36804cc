"""Installation.load/get/set/copy/save: set accepts and refuses as the TOML reader does, with its
message; a change moves exactly the input hashes of the stages that read the key."""
import subprocess

import pytest

import simchair
from conftest import BINARY, REFERENCE, REFERENCE_TABLES, reference_text, replace_once


def test_get_gives_the_files_values(reference):
    assert reference.get("hold_down_ring.insert_radius") == 2.498556
    assert reference.get("guide_ring.steel.feet") == 12
    assert reference.get("rope.speeds") == [1.4, 1.8, 2.2, 2.6, 2.8]
    assert reference.get("load_cases[5].id") == 6
    assert reference.get("hold_down_ring.rubber") == "hold_down_rubber"
    with pytest.raises(KeyError):
        reference.get("hold_down_ring.no_such_key")
    assert reference.load_case_ids == [1, 2, 3, 4, 5, 6] and reference.speed == 2.6


def test_set_changes_the_copy_only(reference):
    copy = reference.copy()
    copy.set("hold_down_ring.lead_in_angle_deg", 8.0)
    assert copy.get("hold_down_ring.lead_in_angle_deg") == 8.0 and copy.edited
    assert reference.get("hold_down_ring.lead_in_angle_deg") == 5.0 and not reference.edited


def test_save_reads_back_the_same_installation(reference, tmp_path):
    edited = reference.copy().set("guide_ring.steel.feet", 16)
    f = tmp_path / "elsewhere" / "saved.toml"
    f.parent.mkdir()
    edited.save(f)  # the pull-test paths made absolute: readable from another folder
    again = simchair.Installation.load(f)
    assert again.get("guide_ring.steel.feet") == 16
    assert simchair.input_hashes(again, REFERENCE_TABLES) == simchair.input_hashes(edited, REFERENCE_TABLES)
    check = subprocess.run([BINARY, "check", str(f)], capture_output=True, text=True)
    assert check.returncode == 0, check.stderr


# (key, value, the file's line as it is, the line refused): each value is one the reader refuses.
REFUSED = [
    ("hold_down_ring.insert_thickness", 0.0, "insert_thickness = 0.025", "insert_thickness = 0.0"),
    ("rope.tension", -1.0, "tension = 180.0e3", "tension = -1.0"),
    ("rope.speed", 0.0, "speed = 2.6 ", "speed = 0.0 "),
    ("guide_ring.steel.feet", 12.5, "feet = 12 ", "feet = 12.5 "),
    ("guide_ring.steel.ring_section", "CHS 114.3", 'ring_section = "CHS 114.3x5"', 'ring_section = "CHS 114.3"'),
    ("rubbers.hold_down_rubber.c10", -0.55e6, "c10 = 0.55e6", "c10 = -550000.0"),
    ("hold_down_ring.rubber", "no_such_rubber", 'rubber = "hold_down_rubber"', 'rubber = "no_such_rubber"'),
    ("load_cases[0].phi0_deg", 90.0, "phi0_deg = 0.10", "phi0_deg = 90.0"),
    ("load_cases[0].total_mass", 180.0, "total_mass = 173.13", "total_mass = 180.0"),
    ("hold_down_ring.insert_radiuss", 2.5, "insert_radius = 2.498556", "insert_radius = 2.498556\ninsert_radiuss = 2.5"),
]


@pytest.mark.parametrize("key,value,line,refused", REFUSED, ids=[c[0] for c in REFUSED])
def test_set_refuses_what_the_reader_refuses_with_its_message(reference, tmp_path, key, value, line, refused):
    f = tmp_path / "refused.toml"
    f.write_text(replace_once(reference_text(), line, refused))
    check = subprocess.run([BINARY, "check", str(f)], capture_output=True, text=True)
    assert check.returncode == 2
    cli_message = check.stderr.strip().split("error: ", 1)[1]
    inst = reference.copy()
    with pytest.raises(simchair.InputError) as refusal:
        inst.set(key, value)
    e = refusal.value
    assert str(e).replace(str(REFERENCE), str(f)) == cli_message
    assert str(e).startswith(str(REFERENCE) + ": ")
    assert e.key == key and e.value == value
    if " expected " in cli_message:
        assert e.expected.startswith("expected") and e.expected in cli_message
    assert not inst.edited and inst.get(key.replace("radiuss", "radius")) != value  # unchanged


def changed_stages(before, after):
    return sorted({name.split("/")[0] for name in before if before[name] != after[name]})


def stages_of(key):
    """(the stages that read the key, every stage a change of it reruns) as `simchair stages FILE
    --key KEY` says them: the others rerun because they read the readers' tables."""
    out = subprocess.run([BINARY, "stages", str(REFERENCE), "--key", key], capture_output=True, text=True, check=True)
    lines = out.stdout.splitlines()
    at = next(i for i, l in enumerate(lines) if l.startswith(key + " -> "))
    rerun = sorted(lines[at].split(" -> ", 1)[1].split())
    if at + 1 < len(lines) and lines[at + 1].strip().startswith("(read by "):
        return sorted(lines[at + 1].strip()[len("(read by "):].split(";")[0].split()), rerun
    return rerun, rerun


# Keys of each stage, with the stages whose hashes move: those whose inputs value holds the
# key and those that hash an upstream stage's hash (combine: ring's and rubber's). The simulate
# stage hashes its tables' contents (here the fixed reference tables), so a ring key moves it
# only through a new table, as in `simchair run`. Every reader moves and nothing moves that a
# change would not rerun.
HASH_KEYS = [
    ("guide_ring.steel.feet", 16, ["combine", "ring"]),
    ("rubbers.guide_ring_rubber.c10", 0.45e6, ["combine", "rubber"]),  # combine: the rubber's hash is in its
    ("rubbers.guide_ring_rubber.loss_factor", 0.08, ["simulate"]),
    ("rope.tension", 170.0e3, ["fit-liner"]),
    ("hold_down_ring.insert_radius", 2.5, ["combine", "simulate"]),
    ("hold_down_ring.lead_in_angle_deg", 8.0, ["simulate"]),
    ("load_cases[2].phi0_deg", 5.5, ["simulate"]),
    ("load_cases[0].description", "the empty chair", ["fatigue"]),
]


@pytest.mark.parametrize("key,value,expected", HASH_KEYS, ids=[c[0] for c in HASH_KEYS])
def test_a_change_moves_the_hashes_of_the_stages_that_read_it(reference, key, value, expected):
    before = simchair.input_hashes(reference, REFERENCE_TABLES)
    after = simchair.input_hashes(reference.copy().set(key, value), REFERENCE_TABLES)
    assert changed_stages(before, after) == expected
    if not key.startswith("load_cases"):  # `stages --key` names load cases by id
        readers, rerun = stages_of(key)
        assert set(readers) <= set(expected) <= set(rerun)
    if key.startswith("load_cases[2]"):  # one load case: its passages only
        assert [n for n in before if before[n] != after[n]] == ["simulate/lc3"]


def test_setting_the_same_value_moves_no_hash(reference):
    before = simchair.input_hashes(reference, REFERENCE_TABLES)
    same = reference.copy().set("hold_down_ring.insert_radius", 2.498556)
    assert simchair.input_hashes(same, REFERENCE_TABLES) == before
