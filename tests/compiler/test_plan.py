"""Planning decisions: update order, folding of fixed chains, sharing of sub-paths, paths through the
lowest common ancestor."""

from __future__ import annotations

from pathlib import Path

from compiler import pipeline
from compiler.emit.spell import Speller

_SPELL = Speller("w")


def text(statement) -> str:
    """A planned statement as C++, without its ';'."""
    return _SPELL.statement(statement)[0].rstrip(";")


def target(statement) -> str:
    return _SPELL.expr(statement.target)


def body(query) -> tuple[str, ...]:
    return tuple(_SPELL.statements(query.body))


def _plan(tmp_path: Path, text: str):
    path = tmp_path / "w.world"
    path.write_text(text)
    result, plan = pipeline.plan_world(str(path))
    assert plan is not None, [d.message for d in result.sink.diagnostics]
    return plan


CHAIN = """world chain
frame Mover : RootFrame
    position cartesian input
frame F1 : Mover
    position cartesian (1, 0, 0) m
frame F2 : F1
    orientation euler321 (90 deg, 0 deg, 0 deg)
frame F3 : F2
    position cartesian (0, 2, 0) m
frame Other : RootFrame
    orientation euler321 input
query a = pose of F3 relative_to RootFrame in RootFrame
query b = position of F2 relative_to RootFrame in RootFrame
query c = pose of F3 relative_to Other in Other
query d = orientation of F3 relative_to Mover
"""


def test_fixed_chains_fold_into_one_constant_per_path(tmp_path):
    plan = _plan(tmp_path, CHAIN)
    constants = {m.name: text(a) for m, a in zip(plan.constants, plan.constant_init)}
    assert constants["p_Mover_F3_"] == "worldc::compose_positions(p_Mover_F1_, R_F1_F2_, p_F2_F3_, p_Mover_F3_)"
    # Per step, F3 relative to the root costs one vector sum, however long the fixed chain below Mover
    # (a pure translation): its orientation is the constant R_F1_F2_ itself. F2, a pure rotation, has
    # the origin of F1: the sum that places it is named after F1, whose position it adds.
    updates = {target(a): text(a) for a in plan.composite_updates}
    assert updates == {"p_RootFrame_F3_": "worldc::add_vectors(p_RootFrame_Mover_, p_Mover_F3_, p_RootFrame_F3_)",
                       "p_RootFrame_F1_": "worldc::add_vectors(p_RootFrame_Mover_, p_Mover_F1_, p_RootFrame_F1_)"}
    # A query entirely inside a fixed chain is a constant: nothing per step.
    assert all("Mover" not in target(a) for a in plan.query_updates)


def test_each_moving_edge_once_and_parents_first(tmp_path):
    plan = _plan(tmp_path, CHAIN)
    assert [e.frame for e in plan.edge_updates] == ["Mover", "Other"]
    plan = _plan(tmp_path, "world w\nframe C : B\n    position cartesian input\nframe B : A\n    position cartesian input\nframe A : RootFrame\n    position cartesian input\n")
    assert [e.frame for e in plan.edge_updates] == ["A", "B", "C"]


def test_shared_sub_paths_are_computed_once(tmp_path):
    plan = _plan(tmp_path, CHAIN)
    values = [text(a) for a in plan.composite_updates] + [text(a) for a in plan.query_updates]
    assert len(values) == len(set(values))
    targets = [target(a) for a in plan.composite_updates]
    assert targets.count("p_RootFrame_F3_") == 1
    # Query c reuses the root-relative position of F3 computed for query a. The rotation between F2 and
    # Other is kept relative to the earlier frame of the file, F2, whichever query asks first.
    assert [text(a) for a in plan.query_updates] == [
        "worldc::rotate_back(R_RootFrame_Other_, p_RootFrame_F3_, p_Other_F3_)",
        "worldc::relative_rotation(R_F1_F2_, R_RootFrame_Other_, R_F2_Other_)"]


def test_pure_rotations_and_translations_share_parts(tmp_path):
    plan = _plan(tmp_path, """world w
frame Ned : RootFrame
    position    cartesian input
    orientation euler321 input
frame Body : Ned
    orientation euler321 input
frame Hose : Body
    position cartesian (-20, 8, 1) m
frame Drogue : Hose
    position cartesian input
frame Probe : Ned
    position cartesian (3, 0, 0) m
query a = pose of Drogue relative_to Probe in Probe
query b = orientation of Body relative_to Probe
query c = position of Drogue relative_to RootFrame in RootFrame
""")
    steps = [text(a) for a in plan.composite_updates + plan.query_updates]
    # Body's edge is a rotation: Body keeps Ned's origin. Hose and Drogue are translations: they keep
    # Body's axes, so Drogue relative to Probe (which has Ned's axes) has Body's orientation, by no
    # product at all; their offsets add up in Body's axes, rotated once for each top that asks.
    # In the order of the frames they place (then of their references), each after what it reads.
    assert steps == [
        "worldc::compose_rotations(R_RootFrame_Ned_, R_Ned_Body_, R_RootFrame_Body_)",
        "worldc::add_vectors(p_Body_Hose_, p_Hose_Drogue_, p_Body_Drogue_)",
        "worldc::compose_positions(p_RootFrame_Ned_, R_RootFrame_Body_, p_Body_Drogue_, p_RootFrame_Drogue_)",
        "worldc::rotate(R_Ned_Body_, p_Body_Drogue_, p_Ned_Drogue_)",
        "worldc::subtract_vectors(p_Ned_Drogue_, p_Ned_Probe_, p_Probe_Drogue_)"]
    assert [body(q) for q in plan.queries][:2] == [
        ("// R_Ned_Body_: 'Drogue' has the axes of 'Body' and 'Probe' has the axes of 'Ned'",
         "return worldc::Pose<frame::Drogue, frame::Probe, frame::Probe>(worldc::Position<frame::Drogue, frame::Probe, frame::Probe>("
         "p_Probe_Drogue_), worldc::Orientation<frame::Drogue, frame::Probe>(R_Ned_Body_));",),
        ("// R_Ned_Body_: 'Probe' has the axes of 'Ned'", "return worldc::Orientation<frame::Body, frame::Probe>(R_Ned_Body_);")]


def test_relative_rotations_between_the_same_axes_are_computed_once(tmp_path):
    plan = _plan(tmp_path, """world w
frame A : RootFrame
    orientation euler321 input
frame A1 : A
    position cartesian (1, 0, 0) m
frame B : RootFrame
    orientation euler321 input
frame B1 : B
    position cartesian input
query x = pose of B relative_to A in A
query y = pose of B1 relative_to A1 in A1
""")
    rotations = [text(a) for a in plan.query_updates if "relative_rotation" in text(a)]
    assert rotations == ["worldc::relative_rotation(R_RootFrame_A_, R_RootFrame_B_, R_A_B_)"]


def test_two_forms_of_one_orientation_read_the_same_member(tmp_path):
    """dsl/REFERENCE.md §5: a second query of the same pair of frames `as` another form adds no member."""
    world = """world w
frame T : RootFrame
    orientation euler321 input
frame D : T
    orientation quaternion_wxyz input
query q = orientation of D relative_to RootFrame
"""
    one = _plan(tmp_path, world)
    two = _plan(tmp_path, world + "query m = orientation of D relative_to RootFrame as matrix\n")
    q, m = two.queries
    assert body(q) == body(one.queries[0]) and body(m) == body(q)
    assert [v.name for v in two.query_members] == [v.name for v in one.query_members]
    assert len(two.query_updates) == len(one.query_updates) and len(two.composite_updates) == len(one.composite_updates)


def test_path_goes_through_the_lowest_common_ancestor(tmp_path):
    plan = _plan(tmp_path, """world w
frame Top : RootFrame
    position cartesian input
frame A : Top
    position cartesian input
frame B : Top
    orientation euler321 input
query q = pose of A relative_to B in B
""")
    # Top's own edge cancels out: the relative pose uses only A's and B's edges; A's rotation relative
    # to B is B's transposed, no member.
    assert [text(a) for a in plan.query_updates] == ["worldc::rotate_back(R_Top_B_, p_Top_A_, p_B_A_)"]
    assert plan.composite_updates == ()
    assert "R_Top_B_.transpose()" in body(plan.queries[0])[-1]


def test_member_names_stay_unique_when_frame_names_collide(tmp_path):
    plan = _plan(tmp_path, """world w
frame a_b : RootFrame
    position cartesian input
frame c : a_b
    position cartesian (1, 0, 0) m
frame a : RootFrame
    position cartesian input
frame b_c : a
    position cartesian (1, 0, 0) m
query x = position of c relative_to RootFrame in RootFrame
query y = position of b_c relative_to RootFrame in RootFrame
""")
    names = [m.name for m in plan.constants + plan.edges + plan.composites + plan.query_members]
    assert len(names) == len(set(names))
