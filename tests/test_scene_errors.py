"""Bad scene files, split files and batches give errors that name the file, the field and the value.

Each test edits a copy of a committed scene (in ``tmp_path``) by string replacement; ``_edit``
insists that the text it replaces is there, so that a test cannot pass on an edit that did not
happen.
"""

from __future__ import annotations

import json
import pathlib
import re
import shutil

import numpy as np
import pytest

from lacma_mjx.scenes import catalog, generator, loader
from lacma_mjx.scenes import spec as sp
from lacma_mjx.scenes import topology as topo
from lacma_mjx.scenes.loader import SceneBatch, SceneError, load_scene, load_splits

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENE_DIR = ROOT / "scenes_xml"
BASE = "kitchen_000"


def _text(name: str = BASE) -> str:
    return (SCENE_DIR / f"{name}.xml").read_text()


def _edit(text: str, old: str, new: str, count: int = 1) -> str:
    assert text.count(old) == count, f"expected {count} x {old!r} in the scene text"
    return text.replace(old, new)


def _entry(text: str, index: int) -> str:
    """The ``<text name="lacma.entNN" .../>`` line of entity ``index``."""
    m = re.search(rf'<text name="lacma\.{topo.entity_name(index)}" data="[^"]*"/>', text)
    assert m, index
    return m.group(0)


def _set_entry(text: str, index: int, data: str) -> str:
    name = topo.entity_name(index)
    return _edit(text, _entry(text, index), f'<text name="lacma.{name}" data="{data}"/>')


def _write(tmp_path: pathlib.Path, text: str, name: str = BASE) -> pathlib.Path:
    path = tmp_path / f"{name}.xml"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def base():
    """The committed base scene, loaded."""
    return load_scene(SCENE_DIR / f"{BASE}.xml")


def _objects_on(spec: sp.SceneSpec) -> dict[int, list[int]]:
    out: dict[int, list[int]] = {}
    for i, e in sorted(spec.entities.items()):
        if i in topo.OBJECT_SLOTS and e.parent >= 0:
            out.setdefault(e.parent, []).append(i)
    return out


def test_committed_base_scene_loads(base):
    """The edits below start from a scene that loads cleanly."""
    assert base.spec.room_type == "kitchen" and base.name == BASE
    assert _objects_on(base.spec)


# ----------------------------------------------------------------------------- files

def test_missing_file_names_the_path(tmp_path):
    path = tmp_path / "nowhere" / "kitchen_123.xml"
    with pytest.raises(SceneError, match=r"kitchen_123\.xml: scene file does not exist"):
        load_scene(path)


def test_truncated_xml_names_the_path(tmp_path):
    text = _text()
    path = _write(tmp_path, text[: len(text) // 2], "truncated")
    with pytest.raises(SceneError, match=r"truncated\.xml: MuJoCo could not compile") as err:
        load_scene(path)
    assert str(tmp_path) in str(err.value)


def test_not_a_lacma_scene(tmp_path):
    path = _write(tmp_path, '<mujoco model="x"><worldbody/></mujoco>', "plain")
    with pytest.raises(SceneError,
                       match=r"plain\.xml: missing .*lacma\.room_type.*not a lacma_mjx"):
        load_scene(path)


# ----------------------------------------------------------------------------- header fields

def test_missing_room_type(tmp_path):
    text = _edit(_text(), '    <text name="lacma.room_type" data="kitchen"/>\n', "")
    with pytest.raises(SceneError, match=rf"{BASE}\.xml: missing .*lacma\.room_type"):
        load_scene(_write(tmp_path, text))


def test_unknown_room_type(tmp_path):
    text = _edit(_text(), 'data="kitchen"', 'data="garage"')
    with pytest.raises(SceneError, match=r"kitchen_000\.xml: lacma\.room_type: unknown room type "
                                         r"'garage'; expected one of kitchen"):
        load_scene(_write(tmp_path, text))


@pytest.mark.parametrize("value, match", [
    ("5.5", r"lacma\.size: expected 'width depth' in metres, got '5\.5'"),
    ("5.5 wide", r"lacma\.size: expected 'width depth' in metres, got '5\.5 wide'"),
    ("-5.5 6.5", r"lacma\.size: room extents must be positive, got '-5\.5 6\.5'"),
])
def test_malformed_room_size(tmp_path, base, value, match):
    old = f'name="lacma.size" data="{base.spec.width:g} {base.spec.depth:g}"'
    text = _edit(_text(), old, f'name="lacma.size" data="{value}"')
    with pytest.raises(SceneError, match=rf"{BASE}\.xml: {match}"):
        load_scene(_write(tmp_path, text))


def test_malformed_seed(tmp_path):
    text = _edit(_text(), 'name="lacma.seed" data="0"', 'name="lacma.seed" data="zero"')
    with pytest.raises(SceneError, match=r"lacma\.seed: expected an integer, got 'zero'"):
        load_scene(_write(tmp_path, text))


def test_room_too_small_for_its_furniture(tmp_path, base):
    old = f'name="lacma.size" data="{base.spec.width:g} {base.spec.depth:g}"'
    text = _edit(_text(), old, 'name="lacma.size" data="1 1"')
    with pytest.raises(SceneError, match=r"lacma\.ent\d\d: the \w+'s footprint .* is not inside "
                                         r"the 1 x 1 m room"):
        load_scene(_write(tmp_path, text))


def test_unknown_custom_field(tmp_path):
    text = _edit(_text(), '    <text name="lacma.seed"',
                 '    <text name="lacma.colour" data="red"/>\n    <text name="lacma.seed"')
    with pytest.raises(SceneError, match=r"unknown custom text field 'lacma\.colour'"):
        load_scene(_write(tmp_path, text))


def test_entity_index_out_of_range(tmp_path):
    text = _edit(_text(), '    <text name="lacma.seed"',
                 '    <text name="lacma.ent77" data="Apple on=ent00 spot=0"/>\n'
                 '    <text name="lacma.seed"')
    with pytest.raises(SceneError, match=r"lacma\.ent77: entity index out of range 0\.\.38"):
        load_scene(_write(tmp_path, text))


def test_missing_keyframe(tmp_path):
    text = re.sub(r"  <keyframe>.*</keyframe>\n", "", _text(), flags=re.S)
    assert "<keyframe>" not in text
    with pytest.raises(SceneError, match=r"kitchen_000\.xml: missing <keyframe>"):
        load_scene(_write(tmp_path, text))


def test_start_outside_the_room(tmp_path, base):
    text = re.sub(r'<key name="start" qpos="[-\d.]+ [-\d.]+ ', '<key name="start" qpos="-3 1 ',
                  _text())
    with pytest.raises(SceneError, match=r"keyframe start: agent start \(-3, 1\) is outside"):
        load_scene(_write(tmp_path, text))


# ----------------------------------------------------------------------------- categories and slots

def test_unknown_category_names_field_and_value(tmp_path, base):
    fridge = next(i for i, e in base.spec.entities.items() if e.category == "Fridge")
    text = _set_entry(_text(), fridge, "Fridgee")
    with pytest.raises(SceneError, match=rf"{BASE}\.xml: lacma\.{topo.entity_name(fridge)}: "
                                         r"unknown object category 'Fridgee'"):
        load_scene(_write(tmp_path, text))


def test_unknown_object_category(tmp_path, base):
    obj = min(_objects_on(base.spec)[next(iter(_objects_on(base.spec)))])
    e = base.spec.entities[obj]
    text = _set_entry(_text(), obj, f"Toaster on={topo.entity_name(e.parent)} spot={e.spot}")
    with pytest.raises(SceneError, match=rf"lacma\.{topo.entity_name(obj)}: unknown object "
                                         r"category 'Toaster'"):
        load_scene(_write(tmp_path, text))


def test_category_in_the_wrong_slot_kind(tmp_path):
    text = _set_entry(_text(), 0, "Fridge")
    with pytest.raises(SceneError, match=r"lacma\.ent00: category Fridge needs a hinged slot, but "
                                         r"ent00 is a furniture slot"):
        load_scene(_write(tmp_path, text))
    text = _set_entry(_text(), topo.OBJECT_SLOTS.start, "CounterTop on=ent00 spot=0")
    with pytest.raises(SceneError, match=rf"lacma\.ent{topo.OBJECT_SLOTS.start}: category "
                                         r"CounterTop needs a furniture slot, but .* object slot"):
        load_scene(_write(tmp_path, text))


def test_declared_slot_parked_below_the_floor(tmp_path, base):
    unused = next(i for i in topo.FURNITURE_SLOTS if i not in base.spec.entities)
    name = topo.entity_name(unused)
    text = _edit(_text(), '    <text name="lacma.ent10"',
                 f'    <text name="lacma.{name}" data="Shelf"/>\n    <text name="lacma.ent10"')
    with pytest.raises(SceneError, match=rf"lacma\.{name}: declares a Shelf, but body {name} is "
                                         r"parked below the floor"):
        load_scene(_write(tmp_path, text))


def test_undeclared_slot_standing_in_the_room(tmp_path, base):
    unused = next(i for i in topo.FURNITURE_SLOTS if i not in base.spec.entities)
    name = topo.entity_name(unused)
    text = _edit(_text(), f'<body name="{name}" pos="0 0 -50"', f'<body name="{name}" pos="1 1 0"')
    with pytest.raises(SceneError, match=rf"body {name} stands in the room .* no lacma\.{name} "
                                         r"entry"):
        load_scene(_write(tmp_path, text))


def test_object_geom_does_not_match_its_shape(tmp_path, base):
    """An Apple (round) whose slot shows the box geom: someone renamed a Bread."""
    apple = next(i for i, e in base.spec.entities.items() if e.category == "Apple")
    name = topo.entity_name(apple)
    text = re.sub(rf'(<geom name="{name}_ell" type="ellipsoid" pos=)"0 0 0"', r'\1"0 0 -50"',
                  _text())
    text = re.sub(rf'(<geom name="{name}_box" type="box" pos=)"0 0 -50"', r'\1"0 0 0"', text)
    with pytest.raises(SceneError, match=rf"lacma\.{name}: Apple is round, so geom {name}_ell must "
                                         r"be shown"):
        load_scene(_write(tmp_path, text))


# ----------------------------------------------------------------------------- object starts

@pytest.mark.parametrize("data, match", [
    ("Apple on ent03 spot=0", r"expected 'Category on=entNN\|world spot=K', got 'Apple on ent03 "
                              r"spot=0'"),
    ("Apple", r"expected 'Category on=entNN\|world spot=K', got 'Apple'"),
    ("Apple on=ent03 spot=-1", r"expected .*, got 'Apple on=ent03 spot=-1'"),
    ("Apple on=counter spot=0", r"expected .*, got 'Apple on=counter spot=0'"),
])
def test_malformed_object_entry(tmp_path, base, data, match):
    obj = topo.OBJECT_SLOTS.start
    text = _set_entry(_text(), obj, data)
    with pytest.raises(SceneError, match=rf"{BASE}\.xml: lacma\.{topo.entity_name(obj)}: {match}"):
        load_scene(_write(tmp_path, text))


def test_object_on_an_empty_slot(tmp_path, base):
    obj = min(i for i in topo.OBJECT_SLOTS if base.spec.entities.get(i) is not None
              and base.spec.entities[i].parent >= 0)
    e = base.spec.entities[obj]
    empty = next(i for i in topo.FURNITURE_SLOTS if i not in base.spec.entities)
    text = _set_entry(_text(), obj, f"{e.category} on={topo.entity_name(empty)} spot=0")
    with pytest.raises(SceneError, match=rf"lacma\.{topo.entity_name(obj)}: starts on "
                                         rf"{topo.entity_name(empty)}, an empty slot"):
        load_scene(_write(tmp_path, text))


def test_object_on_another_object(tmp_path, base):
    objs = sorted(i for i in base.spec.entities if i in topo.OBJECT_SLOTS)
    a, b = objs[0], objs[1]
    e = base.spec.entities[a]
    text = _set_entry(_text(), a, f"{e.category} on={topo.entity_name(b)} spot=0")
    with pytest.raises(SceneError, match=rf"lacma\.{topo.entity_name(a)}: starts on "
                                         rf"{topo.entity_name(b)} \(\w+\), which is not a furniture "
                                         r"receptacle"):
        load_scene(_write(tmp_path, text))


@pytest.mark.parametrize("spot", [6, 99])
def test_spot_out_of_range(tmp_path, base, spot):
    obj = min(i for i in base.spec.entities if i in topo.OBJECT_SLOTS
              and base.spec.entities[i].parent >= 0)
    e = base.spec.entities[obj]
    text = _set_entry(_text(), obj, f"{e.category} on={topo.entity_name(e.parent)} spot={spot}")
    with pytest.raises(SceneError, match=rf"lacma\.{topo.entity_name(obj)}: spot {spot} out of "
                                         r"range 0\.\.5"):
        load_scene(_write(tmp_path, text))


def test_object_on_a_receptacle_its_category_may_not_start_on(tmp_path, base):
    """Same shape, another category that may not start there: only the receptacle rule fails."""
    for i in sorted(base.spec.entities):
        e = base.spec.entities[i]
        if i not in topo.OBJECT_SLOTS or e.parent < 0:
            continue
        p = base.spec.entities[e.parent]
        others = [c for c in catalog.CATEGORIES if c.kind == catalog.KIND_OBJECT
                  and c.shape == e.cat.shape and p.category not in c.spawn_on
                  and "Floor" not in c.spawn_on]
        if others:
            break
    else:
        pytest.fail("no object to relabel")
    text = _set_entry(_text(), i, f"{others[0].name} on={topo.entity_name(e.parent)} spot={e.spot}")
    with pytest.raises(SceneError, match=rf"lacma\.{topo.entity_name(i)}: {others[0].name} may not "
                                         rf"start on {topo.entity_name(e.parent)} \({p.category}\)"):
        load_scene(_write(tmp_path, text))


def test_object_on_the_floor_that_may_not_stand_there(tmp_path, base):
    obj = min(i for i in base.spec.entities if i in topo.OBJECT_SLOTS
              and base.spec.entities[i].parent >= 0)
    e = base.spec.entities[obj]
    text = _set_entry(_text(), obj, f"{e.category} on=world spot=0")
    with pytest.raises(SceneError, match=rf"lacma\.{topo.entity_name(obj)}: {e.category} starts "
                                         r"on=world \(the floor\), but it may only start on"):
        load_scene(_write(tmp_path, text))


def test_two_objects_on_one_spot(tmp_path, base):
    pairs = [v for v in _objects_on(base.spec).values() if len(v) >= 2]
    a, b = pairs[0][:2]
    ea, eb = base.spec.entities[a], base.spec.entities[b]
    text = _set_entry(_text(), b, f"{eb.category} on={topo.entity_name(ea.parent)} spot={ea.spot}")
    with pytest.raises(SceneError, match=rf"lacma\.{topo.entity_name(b)}: spot {ea.spot} of "
                                         rf"{topo.entity_name(ea.parent)} \(\w+\) is already taken "
                                         rf"by {topo.entity_name(a)}"):
        load_scene(_write(tmp_path, text))


def test_object_entry_that_does_not_match_its_position(tmp_path, base):
    """The entry moves an object to another free, usable spot; the body stays where it was."""
    for i in sorted(base.spec.entities):
        e = base.spec.entities[i]
        if i not in topo.OBJECT_SLOTS or e.parent < 0:
            continue
        p = base.spec.entities[e.parent]
        taken = {base.spec.entities[j].spot for j in _objects_on(base.spec)[e.parent]}
        free = [s for s in np.nonzero(sp.spot_valid(base.spec, p))[0] if s not in taken]
        if free:
            break
    else:
        pytest.fail("no free spot")
    text = _set_entry(_text(), i, f"{e.category} on={topo.entity_name(e.parent)} spot={free[0]}")
    with pytest.raises(SceneError, match=rf"lacma\.{topo.entity_name(i)}: {e.category} at \(.*\) "
                                         rf"does not rest on spot {free[0]} of "
                                         rf"{topo.entity_name(e.parent)}"):
        load_scene(_write(tmp_path, text))


def test_object_on_a_spot_covered_by_the_microwave(tmp_path):
    """A counter spot under the microwave (or in its door's sweep) is not usable."""
    for name in (f"kitchen_{s:03d}" for s in range(50)):
        spec = load_scene(SCENE_DIR / f"{name}.xml").spec
        mw = next(e for e in spec.entities.values() if e.category == "Microwave")
        counter = next(e for e in spec.entities.values() if e.category == "CounterTop"
                       and sp._inside(mw.pos, sp.footprint(e), 0.0))
        blocked = np.nonzero(~sp.spot_valid(spec, counter))[0]
        objs = [i for i in _objects_on(spec).get(counter.index, [])
                if "CounterTop" in spec.entities[i].cat.spawn_on]
        if len(blocked) and objs:
            break
    else:
        pytest.fail("no kitchen with an object on the microwave's counter")
    assert not sp.spot_valid(spec, counter).all()
    e = spec.entities[objs[0]]
    text = _set_entry(_text(name), objs[0],
                      f"{e.category} on={topo.entity_name(counter.index)} spot={blocked[0]}")
    with pytest.raises(SceneError, match=rf"{name}\.xml: lacma\.{topo.entity_name(objs[0])}: spot "
                                         rf"{blocked[0]} of {topo.entity_name(counter.index)} "
                                         r"\(CounterTop\) is not usable"):
        load_scene(_write(tmp_path, text, name))


# ----------------------------------------------------------------------------- splits

def _split_dir(tmp_path: pathlib.Path, splits) -> pathlib.Path:
    for n in ("kitchen_000", "kitchen_001", "bathroom_000"):
        shutil.copy(SCENE_DIR / f"{n}.xml", tmp_path / f"{n}.xml")
    text = splits if isinstance(splits, str) else json.dumps(splits)
    (tmp_path / "splits.json").write_text(text)
    return tmp_path


def test_good_split_file_loads(tmp_path):
    d = _split_dir(tmp_path, {"train": ["kitchen_000", "kitchen_001"],
                              "valid_unseen": ["bathroom_000"], "_note": "x"})
    assert load_splits(d) == {"train": ["kitchen_000", "kitchen_001"],
                              "valid_unseen": ["bathroom_000"]}
    assert loader.scene_paths(d, "valid_unseen") == [d / "bathroom_000.xml"]


def test_split_names_a_missing_scene(tmp_path):
    d = _split_dir(tmp_path, {"train": ["kitchen_000", "kitchen_999"]})
    with pytest.raises(SceneError, match=r"splits\.json: split 'train' names scene 'kitchen_999', "
                                         r"but .*kitchen_999\.xml does not exist"):
        load_splits(d)


def test_scene_in_two_splits(tmp_path):
    d = _split_dir(tmp_path, {"train": ["kitchen_000", "kitchen_001"],
                              "valid_unseen": ["bathroom_000", "kitchen_001"]})
    with pytest.raises(SceneError, match=r"splits\.json: scene 'kitchen_001' is in both 'train' "
                                         r"and 'valid_unseen'"):
        load_splits(d)


def test_scene_twice_in_one_split(tmp_path):
    d = _split_dir(tmp_path, {"train": ["kitchen_000", "kitchen_000"]})
    with pytest.raises(SceneError, match=r"scene 'kitchen_000' is listed twice in 'train'"):
        load_splits(d)


def test_invalid_json(tmp_path):
    d = _split_dir(tmp_path, '{"train": ["kitchen_000",]}')
    with pytest.raises(SceneError, match=r"splits\.json: not valid JSON") as err:
        load_splits(d)
    assert str(tmp_path) in str(err.value)


@pytest.mark.parametrize("splits, match", [
    (["kitchen_000"], r"expected a JSON object mapping split names to scene lists, got a list"),
    ({"train": "kitchen_000"}, r"split 'train' must be a list of scene names"),
    ({"train": [3]}, r"split 'train' has 3, which is not a scene name"),
    ({"train": ["../kitchen_000"]}, r"split 'train' has '\.\./kitchen_000', which is not a scene"),
])
def test_malformed_split_file(tmp_path, splits, match):
    d = _split_dir(tmp_path, splits)
    with pytest.raises(SceneError, match=rf"splits\.json: {match}"):
        load_splits(d)


def test_missing_split_file_and_unknown_split(tmp_path):
    with pytest.raises(SceneError, match=r"splits\.json: split file does not exist"):
        load_splits(tmp_path)
    d = _split_dir(tmp_path, {"train": ["kitchen_000"]})
    with pytest.raises(SceneError, match=r"no split 'valid_seen'; has \['train'\]"):
        loader.scene_paths(d, "valid_seen")


# ----------------------------------------------------------------------------- batches

def test_batch_with_an_extra_geom(tmp_path):
    good = _write(tmp_path, _text("kitchen_001"), "kitchen_001")
    text = _edit(_text(), '<geom name="ent00_v1"',
                 '<geom name="ent00_extra" type="box" size="0.1 0.1 0.1"/>\n'
                 '      <geom name="ent00_v1"')
    bad = _write(tmp_path, text, "extra_geom")
    with pytest.raises(SceneError, match=r"extra_geom\.xml: model field 'ngeom' differs from "
                                         r".*kitchen_001\.xml \(\d+ here, \d+ there\)"):
        SceneBatch.from_files([good, bad])


def test_batch_with_a_different_geom_type(tmp_path):
    good = _write(tmp_path, _text("bathroom_000"), "bathroom_000")
    text = _edit(_text(), '<geom name="ent01_v1" type="box"',
                 '<geom name="ent01_v1" type="ellipsoid"')
    bad = _write(tmp_path, text, "odd_geom")
    with pytest.raises(SceneError, match=r"odd_geom\.xml: model field 'geom_type' differs from "
                                         r".*bathroom_000\.xml \(at index \d+ \(geom 'ent01_v1'\): "
                                         r"4 here, 6 there\)"):
        SceneBatch.from_files([good, bad])


def test_batch_with_different_contact_bits(tmp_path):
    good = _write(tmp_path, _text("kitchen_001"), "kitchen_001")
    text = _edit(_text(), 'name="ent02_col" type="box"', 'name="ent02_col" type="box" contype="2"')
    # the attribute now appears twice: MuJoCo refuses the file, naming it
    with pytest.raises(SceneError, match=r"kitchen_000\.xml: MuJoCo could not compile"):
        SceneBatch.from_files([good, _write(tmp_path, text)])
    text = re.sub(r'(name="ent02_col" type="box" [^>]*?)contype="0"', r'\1contype="2"', _text())
    assert text != _text()
    # (MJX keeps the per-body union of its geoms' bits too; that field comes first)
    with pytest.raises(SceneError, match=r"kitchen_000\.xml: model field 'body_contype' differs .*"
                                         r"\(body 'ent02'\): 2 here, 0 there"):
        SceneBatch.from_files([good, _write(tmp_path, text)])


def test_empty_batch():
    with pytest.raises(SceneError, match="at least one scene"):
        SceneBatch([])


def test_generate_scene_unknown_room_type():
    with pytest.raises(ValueError, match=r"unknown room type 'garage'; expected one of"):
        generator.generate_scene("garage", 3)
