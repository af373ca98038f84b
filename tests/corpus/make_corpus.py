#!/usr/bin/env python3
"""Writes tests/corpus/{valid,invalid}/*.bvh and tests/corpus/manifest.json.

Every file is small and stands for one variant seen in real exporters (valid/) or one way a file
can be broken (invalid/). The manifest says what each must read as: for a valid file the joint,
end-site, channel and frame counts, the frame time, one chosen value and how many warnings; for an
invalid file the reader's error code and the 1-based line the error names.

The generated files are committed; run this again after editing it (python3 make_corpus.py).
Files that the fuzzers found (tests/corpus/invalid/crash-*, valid/crash-*) are not generated here:
they are listed in manifest_extra.json by hand and kept as found (minimised).
"""
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


class Joint:
    def __init__(self, name, offset, channels, children=(), end_site=None, end_name=None,
                 keyword="JOINT"):
        self.name, self.offset, self.channels = name, offset, list(channels)
        self.children, self.end_site, self.end_name = list(children), end_site, end_name
        self.keyword = keyword

    def count(self):
        """(joints, end sites, channels) of this subtree."""
        j, e, c = 1, 1 if self.end_site is not None else 0, len(self.channels)
        for child in self.children:
            cj, ce, cc = child.count()
            j, e, c = j + cj, e + ce, c + cc
        return j, e, c


def fmt_offset(offset):
    return " ".join(str(v) for v in offset)


def render_joint(joint, depth, indent, keyword):
    pad, pad1 = indent * depth, indent * (depth + 1)
    out = [f"{pad}{keyword} {joint.name}", f"{pad}{{", f"{pad1}OFFSET {fmt_offset(joint.offset)}"]
    if joint.channels is not None:
        out.append(f"{pad1}CHANNELS {len(joint.channels)}" +
                   "".join(" " + c for c in joint.channels))
    for child in joint.children:
        out += render_joint(child, depth + 1, indent, child.keyword)
    if joint.end_site is not None:
        name = f" {joint.end_name}" if joint.end_name else ""
        out += [f"{pad1}End Site{name}", f"{pad1}{{",
                f"{pad1}{indent}OFFSET {fmt_offset(joint.end_site)}", f"{pad1}}}"]
    out.append(f"{pad}}}")
    return out


def render(roots, rows, frame_time="0.0083333", frames=None, indent="\t", sep=" "):
    lines = ["HIERARCHY"]
    for root in roots:
        lines += render_joint(root, 0, indent, "ROOT")
    lines += ["MOTION", f"Frames: {len(rows) if frames is None else frames}",
              f"Frame Time: {frame_time}"]
    lines += [sep.join(str(v) for v in row) for row in rows]
    return "\n".join(lines) + "\n"


ROT_ZYX = ["Zrotation", "Yrotation", "Xrotation"]
POS = ["Xposition", "Yposition", "Zposition"]


def base_skeleton(root_name="Hips", spine="Spine", leg="LeftLeg", order=ROT_ZYX, end_name=None):
    """Root with 6 channels and two 3-channel children, each with an End Site: 12 channels."""
    return Joint(root_name, (0.0, 0.0, 0.0), POS + order, children=[
        Joint(spine, (0.0, 10.0, 0.0), order, end_site=(0.0, 5.0, 0.0), end_name=end_name),
        Joint(leg, (3.0, -2.0, 0.0), order, end_site=(0.0, -8.0, 0.0), end_name=end_name),
    ])


def rows_for(channels, frames, scale=1.0):
    """Deterministic, distinct values: frame f, channel c -> f * 10 + c * 0.5 (times scale)."""
    return [[round((f * 10 + c * 0.5) * scale, 6) for c in range(channels)] for f in range(frames)]


def line_of(text, needle, nth=1):
    """1-based line of the nth line that contains needle."""
    seen = 0
    for number, line in enumerate(text.splitlines(), start=1):
        if needle in line:
            seen += 1
            if seen == nth:
                return number
    raise ValueError(f"{needle!r} not in text")


def line_count(text):
    return len(text.splitlines())


valid = {}    # name -> (bytes, expectation)
invalid = {}  # name -> (bytes, code, line)


def add_valid(name, text, joints, end_sites, channels, frames, frame_time, value=None,
              warnings=(), raw=None):
    data = raw if raw is not None else text.encode("utf-8")
    expect = {"joints": joints, "end_sites": end_sites, "channels": channels, "frames": frames,
              "frame_time": frame_time, "warnings": list(warnings)}
    if value is not None:
        expect["value"] = {"frame": value[0], "channel": value[1], "is": value[2]}
    valid[name] = (data, expect)


def add_invalid(name, text, code, line, raw=None, limits=None):
    invalid[name] = (raw if raw is not None else text.encode("utf-8"), code, line, limits)


def std_valid(name, root, rows, frame_time="0.0083333", value=None, warnings=(), **render_args):
    roots = root if isinstance(root, list) else [root]
    text = render(roots, rows, frame_time=frame_time, **render_args)
    j = sum(r.count()[0] for r in roots)
    e = sum(r.count()[1] for r in roots)
    c = sum(r.count()[2] for r in roots)
    if value is None and rows:
        value = (len(rows) - 1, c - 1, rows[-1][c - 1])
    add_valid(name, text, j, e, c, len(rows), float(frame_time), value, warnings=warnings)
    return text


# ---------------------------------------------------------------------------------------------
# valid/
# ---------------------------------------------------------------------------------------------
BASE_ROWS = rows_for(12, 3)
BASE = render([base_skeleton()], BASE_ROWS)

std_valid("cmu_style_zyx.bvh", base_skeleton(), BASE_ROWS)
std_valid("boxing_style_zxy_spaces.bvh", base_skeleton(order=["Zrotation", "Xrotation", "Yrotation"]),
          BASE_ROWS, frame_time="0.010000", indent="    ", sep="    ")
for order in ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]:
    chans = [a + "rotation" for a in order]
    std_valid(f"order_{order.lower()}.bvh", base_skeleton(order=chans), BASE_ROWS)

mixed_orders = Joint("Hips", (0, 0, 0), POS + ["Xrotation", "Yrotation", "Zrotation"], children=[
    Joint("A", (0, 1, 0), ["Xrotation", "Zrotation", "Yrotation"], children=[
        Joint("B", (0, 1, 0), ["Yrotation", "Xrotation", "Zrotation"], end_site=(0, 1, 0))]),
    Joint("C", (1, 0, 0), ["Yrotation", "Zrotation", "Xrotation"], children=[
        Joint("D", (1, 0, 0), ["Zrotation", "Xrotation", "Yrotation"], children=[
            Joint("E", (1, 0, 0), ROT_ZYX, end_site=(1, 0, 0))])]),
])
std_valid("mixed_orders_per_joint.bvh", mixed_orders, rows_for(21, 2))

six_everywhere = Joint("Hips", (0, 0, 0), POS + ROT_ZYX, children=[
    Joint("mixamorig:Spine", (0, 10, 0), POS + ROT_ZYX, children=[
        Joint("mixamorig:Head", (0, 10, 0), POS + ROT_ZYX, end_site=(0, 3, 0))])])
std_valid("six_channels_every_joint.bvh", six_everywhere, rows_for(18, 4))

mixed_counts = Joint("Root", (0, 0, 0), POS + ROT_ZYX, children=[
    Joint("Three", (0, 1, 0), ROT_ZYX, children=[
        Joint("Zero", (0, 1, 0), [], children=[
            Joint("One", (0, 1, 0), ["Yrotation"], children=[
                Joint("Two", (0, 1, 0), ["Xrotation", "Zrotation"], end_site=(0, 1, 0))])])]),
    Joint("SixAgain", (1, 0, 0), ["Zrotation", "Xrotation", "Yrotation"] + POS, end_site=(1, 0, 0)),
])
std_valid("mixed_channel_counts.bvh", mixed_counts, rows_for(3 + 3 + 0 + 1 + 2 + 6 + 3, 3))

zero_channels = Joint("Hips", (0, 0, 0), POS + ROT_ZYX, children=[
    Joint("Fixed", (0, 4, 0), [], end_site=(0, 1, 0))])
std_valid("channels_zero_on_joint.bvh", zero_channels, rows_for(6, 2))

std_valid("named_end_sites.bvh", base_skeleton(end_name="Head_End"), BASE_ROWS)

childless = Joint("Hips", (0, 0, 0), POS + ROT_ZYX, children=[
    Joint("LeafNoEndSite", (0, 5, 0), ROT_ZYX),
    Joint("Arm", (2, 0, 0), ROT_ZYX, children=[Joint("HandLeaf", (2, 0, 0), ROT_ZYX)])])
std_valid("childless_joints_without_end_site.bvh", childless, rows_for(15, 2))

std_valid("names_with_colons.bvh", base_skeleton("mixamorig:Hips", "mixamorig:Spine",
                                                 "mixamorig:LeftUpLeg"), BASE_ROWS)
std_valid("names_with_dots.bvh", base_skeleton("Bip01.Pelvis", "Bone.001", "Bone.002.L"), BASE_ROWS)
std_valid("names_with_spaces.bvh", base_skeleton("Bip01 Pelvis", "Bip01 Spine", "Bip01 L Thigh"),
          BASE_ROWS)
std_valid("names_non_ascii.bvh", base_skeleton("Hüfte", "Rücken", "左脚"), BASE_ROWS)
std_valid("names_punctuation.bvh", base_skeleton("Hips-1", "Spine_(upper)", "Leg#2|L"), BASE_ROWS)

# Line endings and white space: the same clip as cmu_style_zyx.bvh in other clothes.
add_valid("crlf.bvh", BASE.replace("\n", "\r\n"), 3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))
add_valid("cr_only.bvh", BASE.replace("\n", "\r"), 3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))
add_valid("tabs_between_values.bvh", render([base_skeleton()], BASE_ROWS, sep="\t"),
          3, 2, 12, 3, 0.0083333, (1, 5, BASE_ROWS[1][5]))
add_valid("runs_of_spaces_and_tabs.bvh",
          render([base_skeleton()], BASE_ROWS, sep=" \t  ").replace("OFFSET ", "OFFSET \t ")
          .replace("CHANNELS ", "CHANNELS  \t").replace("Frames: ", "Frames:\t\t"),
          3, 2, 12, 3, 0.0083333, (0, 3, BASE_ROWS[0][3]))
add_valid("trailing_spaces.bvh", BASE.replace("\n", "  \t \n"), 3, 2, 12, 3, 0.0083333,
          (2, 11, BASE_ROWS[2][11]))
add_valid("no_final_newline.bvh", BASE.rstrip("\n"), 3, 2, 12, 3, 0.0083333,
          (2, 11, BASE_ROWS[2][11]))
add_valid("crlf_no_final_newline.bvh", BASE.rstrip("\n").replace("\n", "\r\n"), 3, 2, 12, 3,
          0.0083333, (2, 11, BASE_ROWS[2][11]))
add_valid("trailing_blank_lines.bvh", BASE + "\n\n   \n", 3, 2, 12, 3, 0.0083333,
          (2, 11, BASE_ROWS[2][11]))
add_valid("blank_lines_in_hierarchy.bvh", BASE.replace("{\n", "{\n\n").replace("MOTION", "\nMOTION"),
          3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))
add_valid("mixed_indentation.bvh",
          "\n".join(("  \t" * (len(l) - len(l.lstrip("\t")))) + l.lstrip("\t")
                    for l in BASE.split("\n")),
          3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))
add_valid("no_indentation.bvh", "\n".join(l.lstrip("\t") for l in BASE.split("\n")),
          3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))
add_valid("mixed_line_endings.bvh",
          "".join(l + ("\r\n" if i % 3 == 0 else "\n" if i % 3 == 1 else "\r")
                  for i, l in enumerate(BASE.rstrip("\n").split("\n"))),
          3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))

# Keywords in any case.
lower = (BASE.replace("HIERARCHY", "hierarchy").replace("ROOT", "root").replace("JOINT", "joint")
         .replace("End Site", "end site").replace("OFFSET", "offset").replace("CHANNELS", "channels")
         .replace("MOTION", "motion").replace("Frames:", "frames:").replace("Frame Time:", "frame time:"))
add_valid("keywords_lowercase.bvh", lower, 3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))
upper = (BASE.replace("End Site", "END SITE").replace("Frames:", "FRAMES:")
         .replace("Frame Time:", "FRAME TIME:"))
add_valid("keywords_uppercase.bvh", upper, 3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))
add_valid("end_site_lowercase_site.bvh", BASE.replace("End Site", "End site"), 3, 2, 12, 3,
          0.0083333, (2, 11, BASE_ROWS[2][11]))

# Numbers.
sci_rows = [["1e-5", "1.5E+2", "-2.5e1", "3E0", "0.0", "4.25e-03", "1e2", "-1E-1", "7.0e+00",
             "1.0E1", "2e0", "-3.0e-2"]] * 2
add_valid("scientific_notation.bvh", render([base_skeleton()], sci_rows), 3, 2, 12, 2, 0.0083333,
          (1, 1, 150.0))
sub_rows = [["4.9e-324", "2.2250738585072e-310", "-1e-320", "0", "0", "0", "1e-310", "0", "0",
             "0", "0", "5e-324"]]
add_valid("subnormals.bvh", render([base_skeleton()], sub_rows), 3, 2, 12, 1, 0.0083333,
          (0, 0, 5e-324))
dot_rows = [[".5", "-.25", "0.", "-0.", "5.", ".0", "1", "2", "3", "-.75", ".125", "-1."]] * 2
add_valid("leading_and_trailing_dots.bvh", render([base_skeleton()], dot_rows), 3, 2, 12, 2,
          0.0083333, (1, 1, -0.25))
neg_zero_rows = [["-0.000000"] * 12, ["0.000000"] * 12]
add_valid("negative_zero.bvh", render([base_skeleton()], neg_zero_rows), 3, 2, 12, 2, 0.0083333,
          (0, 4, 0.0))
big_rows = [["1e300", "-1.7976931348623157e308", "123456789012345678", "0", "0", "0", "0", "0",
             "0", "0", "0", "0.1234567890123456789"]]
add_valid("huge_values.bvh", render([base_skeleton()], big_rows), 3, 2, 12, 1, 0.0083333,
          (0, 0, 1e300))
add_valid("integers_only.bvh", render([base_skeleton()], [[i for i in range(12)]] * 2,
                                      frame_time="1"),
          3, 2, 12, 2, 1.0, (1, 7, 7.0))
add_valid("long_frame_time.bvh", render([base_skeleton()], BASE_ROWS,
                                        frame_time="0.0333333333333333333333333"),
          3, 2, 12, 3, 0.0333333333333333333333333, (2, 11, BASE_ROWS[2][11]))
add_valid("frame_time_scientific.bvh", render([base_skeleton()], BASE_ROWS, frame_time="8.3333e-3"),
          3, 2, 12, 3, 8.3333e-3, (2, 11, BASE_ROWS[2][11]))

# MOTION section variants.
add_valid("frames_zero.bvh", render([base_skeleton()], []), 3, 2, 12, 0, 0.0083333)
add_valid("frames_one.bvh", render([base_skeleton()], BASE_ROWS[:1]), 3, 2, 12, 1, 0.0083333,
          (0, 11, BASE_ROWS[0][11]))
add_valid("one_row_more_than_frames.bvh", render([base_skeleton()], BASE_ROWS, frames=2),
          3, 2, 12, 2, 0.0083333, (1, 11, BASE_ROWS[1][11]), warnings=["extra_frames"])
add_valid("no_space_after_colons.bvh", BASE.replace("Frames: ", "Frames:")
          .replace("Frame Time: ", "Frame Time:"), 3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))
tpose_rows = [[0.0, 35.0, 0.0] + [0.0] * 9] + rows_for(12, 3)[1:]
add_valid("tpose_frame0.bvh", render([base_skeleton()], tpose_rows), 3, 2, 12, 3, 0.0083333,
          (0, 1, 35.0))
add_valid("blender_style.bvh",
          render([base_skeleton("Hips", "Spine.001", "Thigh.L", order=["Xrotation", "Yrotation",
                                                                      "Zrotation"])],
                 rows_for(12, 4), frame_time="0.041667"),
          3, 2, 12, 4, 0.041667, (3, 11, rows_for(12, 4)[3][11]))

# Skeleton variants.
root_only = Joint("Hips", (0, 0, 0), POS + ROT_ZYX, end_site=(0, 1, 0))
std_valid("root_only.bvh", root_only, rows_for(6, 2))
root_rot_only = Joint("Hips", (0, 0, 0), ROT_ZYX, children=[
    Joint("Spine", (0, 1, 0), ROT_ZYX, end_site=(0, 1, 0))])
std_valid("root_rotation_only.bvh", root_rot_only, rows_for(6, 2))
rot_first = Joint("Hips", (0, 0, 0), ROT_ZYX + POS, children=[
    Joint("Spine", (0, 1, 0), ROT_ZYX, end_site=(0, 1, 0))])
std_valid("root_rotation_before_position.bvh", rot_first, rows_for(9, 2))
child_pos = Joint("Hips", (0, 0, 0), POS + ROT_ZYX, children=[
    Joint("Stretchy", (0, 1, 0), ["Yposition"] + ROT_ZYX, end_site=(0, 1, 0))])
std_valid("position_channel_on_child.bvh", child_pos, rows_for(10, 2))
one_channel = Joint("Hips", (0, 0, 0), ["Yrotation"], end_site=(0, 1, 0))
std_valid("single_channel_clip.bvh", one_channel, rows_for(1, 3))
no_channels_root = Joint("Hips", (0, 0, 0), [], children=[
    Joint("Spine", (0, 1, 0), ROT_ZYX, end_site=(0, 1, 0))])
std_valid("root_without_channels.bvh", no_channels_root, rows_for(3, 2))


def chain(depth, name="J"):
    joint = Joint(f"{name}{depth - 1}", (0, 1, 0), ROT_ZYX, end_site=(0, 1, 0))
    for d in range(depth - 2, -1, -1):
        joint = Joint(f"{name}{d}", (0, 1, 0), ROT_ZYX, children=[joint])
    return joint


std_valid("deep_chain_32.bvh", chain(32), rows_for(96, 2))
wide = Joint("Hips", (0, 0, 0), POS + ROT_ZYX,
             children=[Joint(f"Finger{i}", (i, 0, 0), ROT_ZYX, end_site=(0, 1, 0)) for i in range(40)])
std_valid("wide_40_children.bvh", wide, rows_for(126, 2))
std_valid("long_name_200.bvh", base_skeleton("H" * 200), BASE_ROWS)
# Lines after the Frames: rows are counted as extra rows and ignored, whatever they hold.
add_valid("text_after_rows.bvh", BASE + "END OF FILE\n", 3, 2, 12, 3, 0.0083333,
          (2, 11, BASE_ROWS[2][11]), warnings=["extra_frames"])
# No channels at all: the frame count comes from Frames: alone (rows of nothing). A million frames
# read, extract and view in bounded memory (the CLI test extracts it); one past max_frames
# (10 million) is refused like any other frame count.
no_channels = Joint("Hips", (0, 0, 0), [], end_site=(0, 1, 0))
add_valid("no_channels_many_frames.bvh", render([no_channels], [], frames=1000000), 1, 1, 0,
          1000000, 0.0083333)
no_channels_past = render([no_channels], [], frames=10000001)
add_invalid("no_channels_frames_above_limit.bvh", no_channels_past, "invalid_frame_count",
            no_channels_past.split("\n").index("Frames: 10000001") + 1)
# Several ROOTs are all read, with a warning (see README, "The motion model").
std_valid("two_roots.bvh", [base_skeleton(), Joint("Prop", (50, 0, 0), POS, end_site=(0, 1, 0))],
          rows_for(15, 2), warnings=["multiple_roots"])
std_valid("duplicate_joint_names.bvh", base_skeleton("Hips", "Bone", "Bone"), BASE_ROWS,
          warnings=["duplicate_joint_name"])
offsets = (BASE.replace("OFFSET 0.0 10.0 0.0", "OFFSET -1.5e-1 1.0E+1 .5")
           .replace("OFFSET 3.0 -2.0 0.0", "OFFSET 3 -2 -0"))
add_valid("offsets_varied_numbers.bvh", offsets, 3, 2, 12, 3, 0.0083333, (2, 11, BASE_ROWS[2][11]))


# ---------------------------------------------------------------------------------------------
# invalid/  (codes are error_code_name() of keyscope::motion::BvhErrorCode; lines are 1-based)
# ---------------------------------------------------------------------------------------------
def inv(name, text, code, line, limits=None):
    add_invalid(name, text, code, line, limits=limits)


def replace_once(text, old, new):
    assert old in text, old
    return text.replace(old, new, 1)


B = BASE
last = line_count(B)
motion_line = line_of(B, "MOTION")
first_row = motion_line + 3
spine_line = line_of(B, "JOINT Spine")
spine_offset = line_of(B, "OFFSET 0.0 10.0 0.0")
spine_channels = line_of(B, "CHANNELS 3", 1)
end_offset = line_of(B, "OFFSET 0.0 5.0 0.0")
frames_line, time_line = motion_line + 1, motion_line + 2

# Structure.
inv("empty.bvh", "", "empty_input", 1)
# An error at the end of the input names the line after the last line end.
inv("only_whitespace.bvh", "  \n\t\n   \n", "empty_input", 4)
inv("missing_hierarchy.bvh", B.split("\n", 1)[1], "missing_hierarchy", 1)
inv("hierarchy_misspelt.bvh", replace_once(B, "HIERARCHY", "HIERACHY"), "missing_hierarchy", 1)
inv("missing_root.bvh", "HIERARCHY\nMOTION\nFrames: 1\nFrame Time: 0.01\n1 2 3\n",
    "missing_root", 2)
inv("missing_motion.bvh", B.split("MOTION")[0], "missing_motion", motion_line)
# After a ROOT's '}' comes another ROOT or MOTION; any other word is unexpected there.
inv("motion_misspelt.bvh", replace_once(B, "MOTION", "MOTON"), "unexpected_token", motion_line)
inv("text_after_hierarchy.bvh", replace_once(B, "MOTION", "garbage here\nMOTION"),
    "unexpected_token", motion_line)
inv("joint_at_top_level.bvh", replace_once(B, "MOTION", "JOINT Stray\n{\nOFFSET 0 0 0\n}\nMOTION"),
    "unexpected_token", motion_line)
inv("hierarchy_twice.bvh", replace_once(B, "MOTION", "HIERARCHY\nMOTION"), "unexpected_token",
    motion_line)
inv("truncated_in_hierarchy.bvh", "\n".join(B.split("\n")[:9]) + "\n", "unclosed_brace", 10)
inv("missing_closing_brace.bvh",
    "\n".join(l for i, l in enumerate(B.split("\n"), 1) if i != motion_line - 1),
    "unclosed_brace", motion_line - 1)
inv("extra_closing_brace.bvh", replace_once(B, "MOTION", "}\nMOTION"), "unmatched_close_brace",
    motion_line)
inv("missing_open_brace.bvh", replace_once(B, "ROOT Hips\n{\n", "ROOT Hips\n"),
    "missing_open_brace", 3)
inv("end_site_missing_brace.bvh", replace_once(B, "\t\tEnd Site\n\t\t{\n", "\t\tEnd Site\n"),
    "missing_open_brace", end_offset - 1)
inv("root_without_name.bvh", replace_once(B, "ROOT Hips", "ROOT"), "missing_name", 2)
inv("joint_without_name.bvh", replace_once(B, "JOINT Spine", "JOINT"), "missing_name", spine_line)
inv("unknown_hierarchy_keyword.bvh", replace_once(B, "\tJOINT Spine", "\tBONE Spine"),
    "unexpected_token", spine_line)
inv("root_inside_root.bvh", replace_once(B, "\tJOINT Spine", "\tROOT Spine"), "unexpected_token",
    spine_line)

# OFFSET.
# The hierarchy is read as words: the missing third number is noticed at the next word.
inv("offset_two_values.bvh", replace_once(B, "OFFSET 0.0 10.0 0.0", "OFFSET 0.0 10.0"),
    "expected_number", spine_offset + 1)
inv("offset_four_values.bvh", replace_once(B, "OFFSET 0.0 10.0 0.0", "OFFSET 0.0 10.0 0.0 1.0"),
    "unexpected_token", spine_offset)
inv("offset_not_number.bvh", replace_once(B, "OFFSET 0.0 10.0 0.0", "OFFSET 0.0 ten 0.0"),
    "expected_number", spine_offset)
inv("offset_nan.bvh", replace_once(B, "OFFSET 0.0 10.0 0.0", "OFFSET 0.0 nan 0.0"),
    "non_finite_number", spine_offset)
inv("offset_overflow.bvh", replace_once(B, "OFFSET 0.0 10.0 0.0", "OFFSET 0.0 1e999 0.0"),
    "non_finite_number", spine_offset)
# A missing OFFSET is noticed at the joint's '}'.
inv("missing_offset.bvh", replace_once(B, "\t\tOFFSET 0.0 10.0 0.0\n", ""), "missing_offset",
    B.split("\n").index("\t}") + 1 - 1)
inv("end_site_missing_offset.bvh", replace_once(B, "\t\t\tOFFSET 0.0 5.0 0.0\n", ""),
    "missing_offset", end_offset)
inv("duplicate_offset.bvh", replace_once(B, "\t\tOFFSET 0.0 10.0 0.0\n",
                                         "\t\tOFFSET 0.0 10.0 0.0\n\t\tOFFSET 0.0 10.0 0.0\n"),
    "duplicate_offset", spine_offset + 1)

# CHANNELS.
inv("channels_seven.bvh", replace_once(B, "CHANNELS 6 Xposition", "CHANNELS 7 Xposition"),
    "invalid_channel_count", 5)
inv("channels_negative.bvh", replace_once(B, "CHANNELS 3 Zrotation", "CHANNELS -1 Zrotation"),
    "invalid_channel_count", spine_channels)
inv("channels_not_integer.bvh", replace_once(B, "CHANNELS 3 Zrotation", "CHANNELS 3.0 Zrotation"),
    "invalid_channel_count", spine_channels)
inv("channels_word_count.bvh", replace_once(B, "CHANNELS 3 Zrotation", "CHANNELS three Zrotation"),
    "invalid_channel_count", spine_channels)
inv("channels_count_missing.bvh", replace_once(B, "CHANNELS 3 Zrotation", "CHANNELS Zrotation"),
    "invalid_channel_count", spine_channels)
inv("channels_count_huge.bvh", replace_once(B, "CHANNELS 3 Zrotation",
                                            "CHANNELS 4294967299 Zrotation"),
    "invalid_channel_count", spine_channels)
inv("channels_fewer_names.bvh", replace_once(B, "CHANNELS 3 Zrotation Yrotation Xrotation",
                                             "CHANNELS 3 Zrotation Yrotation"),
    "channel_count_mismatch", spine_channels)
inv("channels_more_names.bvh", replace_once(B, "CHANNELS 3 Zrotation Yrotation Xrotation",
                                            "CHANNELS 2 Zrotation Yrotation Xrotation"),
    "channel_count_mismatch", spine_channels)
inv("channels_unknown_name.bvh", replace_once(B, "CHANNELS 3 Zrotation Yrotation Xrotation",
                                              "CHANNELS 3 Zrotation Wrotation Xrotation"),
    "unknown_channel", spine_channels)
inv("channels_repeated_name.bvh", replace_once(B, "CHANNELS 3 Zrotation Yrotation Xrotation",
                                               "CHANNELS 3 Zrotation Zrotation Xrotation"),
    "duplicate_channel", spine_channels)
inv("channels_six_with_repeat.bvh",
    replace_once(B, "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation",
                 "CHANNELS 6 Xposition Yposition Xposition Zrotation Yrotation Xrotation"),
    "duplicate_channel", 5)
inv("channels_after_child_joint.bvh",
    replace_once(B, "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n", "")
    .replace("\t}\n}\nMOTION",
             "\t}\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n}\nMOTION"),
    "definition_after_child", motion_line - 2)
inv("offset_after_child_joint.bvh",
    replace_once(B, "\tOFFSET 0.0 0.0 0.0\n", "").replace("\t}\n}\nMOTION",
                                                         "\t}\n\tOFFSET 0.0 0.0 0.0\n}\nMOTION"),
    "definition_after_child", motion_line - 2)
inv("channels_twice.bvh", replace_once(B, "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n",
                                       "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n"
                                       "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n"),
    "duplicate_channels", spine_channels + 1)
inv("end_site_with_channels.bvh",
    replace_once(B, "\t\t\tOFFSET 0.0 5.0 0.0\n", "\t\t\tOFFSET 0.0 5.0 0.0\n\t\t\tCHANNELS 1 Xrotation\n"),
    "invalid_end_site", end_offset + 1)
inv("end_site_with_joint.bvh",
    replace_once(B, "\t\t\tOFFSET 0.0 5.0 0.0\n",
                 "\t\t\tOFFSET 0.0 5.0 0.0\n\t\t\tJOINT X\n\t\t\t{\n\t\t\tOFFSET 0 0 0\n\t\t\t}\n"),
    "invalid_end_site", end_offset + 1)

# Frames: and Frame Time:
inv("frames_missing.bvh", replace_once(B, "Frames: 3\n", ""), "missing_frame_count", frames_line)
inv("frames_without_colon.bvh", replace_once(B, "Frames: 3", "Frames 3"), "missing_frame_count",
    frames_line)
inv("frame_time_before_frames.bvh",
    replace_once(B, "Frames: 3\nFrame Time: 0.0083333", "Frame Time: 0.0083333\nFrames: 3"),
    "missing_frame_count", frames_line)
inv("frames_negative.bvh", replace_once(B, "Frames: 3", "Frames: -3"), "invalid_frame_count",
    frames_line)
inv("frames_not_integer.bvh", replace_once(B, "Frames: 3", "Frames: 2.5"), "invalid_frame_count",
    frames_line)
inv("frames_word.bvh", replace_once(B, "Frames: 3", "Frames: many"), "invalid_frame_count",
    frames_line)
inv("frames_absurd.bvh", replace_once(B, "Frames: 3", "Frames: 99999999999999999999999"),
    "invalid_frame_count", frames_line)
inv("frames_above_limit.bvh", replace_once(B, "Frames: 3", "Frames: 10000001"),
    "invalid_frame_count", frames_line)
overflow = render([wide], rows_for(126, 1), frames=str(2 ** 62))
inv("frames_times_channels_overflow.bvh", overflow, "invalid_frame_count",
    line_of(overflow, "Frames:"))
too_large = render([wide], rows_for(126, 1), frames="10000000")
inv("motion_too_large.bvh", too_large, "motion_too_large", line_of(too_large, "Frames:"))
inv("frames_huge_few_rows.bvh", replace_once(B, "Frames: 3", "Frames: 5000000"),
    "too_few_frames", last + 1)
inv("frame_time_missing.bvh", replace_once(B, "Frame Time: 0.0083333\n", ""), "missing_frame_time",
    time_line)
inv("frame_time_misspelt.bvh", replace_once(B, "Frame Time: 0.0083333", "FrameTime: 0.0083333"),
    "missing_frame_time", time_line)
inv("frame_time_zero.bvh", replace_once(B, "Frame Time: 0.0083333", "Frame Time: 0"),
    "invalid_frame_time", time_line)
inv("frame_time_negative.bvh", replace_once(B, "Frame Time: 0.0083333", "Frame Time: -0.01"),
    "invalid_frame_time", time_line)
inv("frame_time_nan.bvh", replace_once(B, "Frame Time: 0.0083333", "Frame Time: nan"),
    "invalid_frame_time", time_line)
inv("frame_time_inf.bvh", replace_once(B, "Frame Time: 0.0083333", "Frame Time: inf"),
    "invalid_frame_time", time_line)
inv("frame_time_word.bvh", replace_once(B, "Frame Time: 0.0083333", "Frame Time: fast"),
    "invalid_frame_time", time_line)

# Motion rows.
rows = B.split("\n")


def with_row(index, new_row):
    lines = list(rows)
    lines[first_row - 1 + index] = new_row
    return "\n".join(lines)


row0 = rows[first_row - 1].split(" ")
row1 = rows[first_row].split(" ")
inv("row_too_few_values.bvh", with_row(1, " ".join(row1[:11])), "row_too_short", first_row + 1)
inv("row_too_many_values.bvh", with_row(1, rows[first_row] + " 1.0"), "row_too_long",
    first_row + 1)
inv("rows_fewer_than_frames.bvh", replace_once(B, "Frames: 3", "Frames: 5"), "too_few_frames",
    last + 1)
inv("rows_missing_entirely.bvh", "\n".join(rows[:first_row - 1]) + "\n", "too_few_frames",
    first_row)
inv("row_truncated_at_end.bvh", B[:B.rindex(" ")], "row_too_short", last)
inv("value_nan.bvh", with_row(0, " ".join(row0[:4] + ["nan"] + row0[5:])), "non_finite_number",
    first_row)
inv("value_inf.bvh", with_row(2, " ".join(["inf"] + row0[1:])), "non_finite_number", first_row + 2)
inv("value_minus_infinity.bvh", with_row(1, " ".join(row0[:11] + ["-infinity"])),
    "non_finite_number", first_row + 1)
inv("value_overflow.bvh", with_row(0, " ".join(row0[:9] + ["1e400"] + row0[10:])),
    "non_finite_number", first_row)
inv("value_hex_float.bvh", with_row(0, " ".join(row0[:3] + ["0x1p3"] + row0[4:])),
    "expected_number", first_row)
inv("value_glued_numbers.bvh", with_row(0, " ".join(row0[:7] + ["0.0-7.5"] + row0[8:])),
    "expected_number", first_row)
inv("value_comma_decimal.bvh", with_row(0, " ".join(row0[:2] + ["1,5"] + row0[3:])),
    "expected_number", first_row)
inv("value_incomplete_exponent.bvh", with_row(1, " ".join(row0[:5] + ["1e"] + row0[6:])),
    "expected_number", first_row + 1)
inv("value_double_minus.bvh", with_row(0, " ".join(["--1"] + row0[1:])), "expected_number",
    first_row)
inv("value_word.bvh", with_row(2, " ".join(row0[:6] + ["abc"] + row0[7:])), "expected_number",
    first_row + 2)

# Bytes that are not text.
add_invalid("utf8_bom.bvh", "", "byte_order_mark", 1, raw=b"\xef\xbb\xbf" + B.encode())
add_invalid("utf16_le_bom.bvh", "", "byte_order_mark", 1, raw=b"\xff\xfe" + B.encode("utf-16-le"))
add_invalid("nul_in_hierarchy.bvh", "", "invalid_byte", spine_line,
            raw=B.replace("JOINT Spine", "JOINT Sp\0ine", 1).encode())
add_invalid("nul_in_motion.bvh", "", "invalid_byte", first_row + 1,
            raw=with_row(1, rows[first_row].replace(" ", " \0", 1)).encode())
add_invalid("control_byte_in_offset.bvh", "", "invalid_byte", spine_offset,
            raw=B.replace("OFFSET 0.0 10.0", "OFFSET 0.0 \x0710.0", 1).encode())
add_invalid("binary_garbage.bvh", "", "invalid_byte", 1,
            raw=b"\x01" + bytes((i * 193 + 71) % 256 for i in range(511)))

# Stated limits (keyscope::motion::BvhLimits). Where the default is too big for a small file,
# the manifest lowers the limit for that file; tests/corpus/test_limits.cpp tests the defaults.
deep = chain(257, "D")
deep_text = render([deep], [[0] * (3 * 257)], indent="")
inv("depth_over_limit.bvh", deep_text, "nesting_too_deep", line_of(deep_text, "JOINT D256"))
many = Joint("Hips", (0, 0, 0), [], children=[Joint(f"J{i}", (0, 0, 0), []) for i in range(20)])
many_text = render([many], [[]])
inv("joints_over_limit.bvh", many_text, "too_many_joints", line_of(many_text, "JOINT J15"),
    limits={"max_joints": 16})
inv("name_over_limit.bvh", replace_once(B, "JOINT Spine", "JOINT " + "N" * 1025),
    "name_too_long", spine_line)
# A limit on the whole input has no line: line 0.
inv("input_over_limit.bvh", B, "input_too_large", 0, limits={"max_input_bytes": 256})


# ---------------------------------------------------------------------------------------------
def write_all():
    for folder in ("valid", "invalid"):
        os.makedirs(os.path.join(HERE, folder), exist_ok=True)
        for entry in os.listdir(os.path.join(HERE, folder)):
            if entry.endswith(".bvh") and not entry.startswith("crash-"):
                os.remove(os.path.join(HERE, folder, entry))
    manifest = {"valid": {}, "invalid": {}}
    for name, (data, expect) in sorted(valid.items()):
        with open(os.path.join(HERE, "valid", name), "wb") as f:
            f.write(data)
        manifest["valid"][name] = expect
    for name, (data, code, line, limits) in sorted(invalid.items()):
        with open(os.path.join(HERE, "invalid", name), "wb") as f:
            f.write(data)
        manifest["invalid"][name] = {"code": code, "line": line}
        if limits:
            manifest["invalid"][name]["limits"] = limits
    with open(os.path.join(HERE, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=1, sort_keys=True, ensure_ascii=False)
        f.write("\n")
    print(f"valid: {len(valid)} files, invalid: {len(invalid)} files")


if __name__ == "__main__":
    write_all()
