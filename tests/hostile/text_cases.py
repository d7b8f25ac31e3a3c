"""Hostile BVH, CSV and JSON files and command-line arguments for the harness.

``cases(folder)`` writes each crafted file into ``folder`` and returns ``(name, argv after
'quatkit', what the one-line error must name)``. Every case must end with exit status 2 and
one line naming the file (or the argument) and the place. Issue 12 measured most of these
as crashes, hangs, OOM kills or tracebacks before the fixes.
"""

from __future__ import annotations

from pathlib import Path

BVH_HEAD = (
    "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT knee\n  {\n    OFFSET 0 -1 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    End Site\n    {\n      OFFSET 0 -1 0\n    }\n  }\n}\n"
)
BVH_OK = (
    BVH_HEAD
    + "MOTION\nFrames: 3\nFrame Time: 0.0333333\n"
    + "\n".join(["0 0 0 0 0 0 0 0 0", "1 0 0 10 20 30 5 0 0", "2 0 0 20 40 60 10 0 0"])
    + "\n"
)

JSON_OK = (
    '{"format": "quatkit-keyframes", "version": 1, "tracks": [{"name": "lid", '
    '"times": [0, 1, 2], "rotation": {"type": "quat", "values": '
    "[[0, 0, 0, 1], [0, 0, 0.7071067811865476, 0.7071067811865476], [0, 0, 1, 0]]}}]}"
)
CSV_OK = "time,qx,qy,qz,qw\n0,0,0,0,1\n1,0,0,0.7071067811865476,0.7071067811865476\n2,0,0,1,0\n"


def _bvh_motion(frames: str, count: str = "3", frame_time: str = "0.0333333") -> str:
    return BVH_HEAD + f"MOTION\nFrames: {count}\nFrame Time: {frame_time}\n" + frames


FRAMES3 = "0 0 0 0 0 0 0 0 0\n1 0 0 10 20 30 5 0 0\n2 0 0 20 40 60 10 0 0\n"


def _json_track(**rotation) -> str:
    import json

    rot = {"type": "quat", "values": [[0, 0, 0, 1], [0, 0, 0, 1]]}
    rot.update(rotation)
    return json.dumps({"times": [0, 1], "rotation": rot})


def _deep_bvh(depth: int) -> str:
    parts = ["HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"]
    for k in range(1, depth):
        parts.append(f"JOINT j{k}\n{{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n")
    parts.append("}\n" * depth)
    parts.append("MOTION\nFrames: 1\nFrame Time: 0.1\n" + " ".join(["0"] * (3 * depth)) + "\n")
    return "".join(parts)


def cases(folder: Path) -> list[tuple[str, list[str], Path]]:
    out: list[tuple[str, list[str], Path]] = []

    def add(name: str, filename: str, content, argv_tail: list[str], command="resample"):
        path = folder / filename
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content, encoding="utf-8")
        out.append((name, [command, str(path), *argv_tail], path))

    o_bvh = ["--fps", "60", "-o", str(folder / "out.bvh")]
    o_json = ["--fps", "60", "-o", str(folder / "out.json")]
    conv = ["--to", "euler", "-o", str(folder / "out.csv")]

    # --- BVH: sizes declared vs bytes present, nesting, numbers ---
    add(
        "bvh_frames_1e8_no_channels_86_bytes",
        "huge.bvh",
        "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\n"
        "Frames: 100000000\nFrame Time: 0.01\n",
        o_bvh,
    )
    add(
        "bvh_frames_1e8_one_line",
        "huge1.bvh",
        "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n}\nMOTION\n"
        "Frames: 100000000\nFrame Time: 0.01\n0\n",
        o_bvh,
    )
    add(
        "bvh_frames_1e8_lenient_no_lines",
        "huge2.bvh",
        "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n}\nMOTION\n"
        "Frames: 100000000\nFrame Time: 0.01\n",
        [*o_bvh, "--lenient"],
    )
    add("bvh_frames_count_too_small", "few.bvh", _bvh_motion(FRAMES3, "2"), o_bvh)
    add("bvh_frames_negative", "neg.bvh", _bvh_motion(FRAMES3, "-3"), o_bvh)
    add("bvh_frames_fraction", "frac.bvh", _bvh_motion(FRAMES3, "2.5"), o_bvh)
    add("bvh_frames_superscript_digit", "sup.bvh", _bvh_motion(FRAMES3, "\u00b3"), o_bvh)
    add("bvh_frames_count_400_digits", "digits.bvh", _bvh_motion(FRAMES3, "9" * 400), o_bvh)
    add("bvh_frames_count_5000_digits", "digits5k.bvh", _bvh_motion(FRAMES3, "9" * 5000), o_bvh)
    add(
        "bvh_channels_count_5000_digits",
        "ch5k.bvh",
        BVH_OK.replace("CHANNELS 3", "CHANNELS " + "9" * 5000),
        o_bvh,
    )
    add("bvh_token_of_1mb", "token.bvh", "HIERARCHY" + "X" * 1_000_000, o_bvh)
    add("bvh_nested_10000_deep", "deep.bvh", _deep_bvh(10_000), o_bvh)
    add("bvh_nested_300_deep", "deep300.bvh", _deep_bvh(300), o_bvh)
    add("bvh_frame_time_1e308", "ft308.bvh", _bvh_motion(FRAMES3, frame_time="1e308"), o_bvh)
    add(
        "bvh_frame_time_1e300_at_60fps",
        "ft300.bvh",
        _bvh_motion(FRAMES3, frame_time="1e300"),
        o_json,
    )
    add("bvh_frame_time_zero", "ft0.bvh", _bvh_motion(FRAMES3, frame_time="0"), o_bvh)
    add("bvh_frame_time_negative", "ftneg.bvh", _bvh_motion(FRAMES3, frame_time="-0.1"), o_bvh)
    add("bvh_frame_time_nan", "ftnan.bvh", _bvh_motion(FRAMES3, frame_time="nan"), o_bvh)
    add("bvh_frame_time_inf", "ftinf.bvh", _bvh_motion(FRAMES3, frame_time="inf"), o_bvh)
    add(
        "bvh_channels_superscript_digit",
        "chsup.bvh",
        BVH_OK.replace("CHANNELS 3", "CHANNELS \u00b3"),
        o_bvh,
    )
    add(
        "bvh_channels_arabic_indic_digit",
        "charab.bvh",
        BVH_OK.replace("CHANNELS 3", "CHANNELS \u0663"),
        o_bvh,
    )
    add(
        "bvh_channels_count_huge",
        "chhuge.bvh",
        BVH_OK.replace("CHANNELS 3", "CHANNELS 99999999999999999999"),
        o_bvh,
    )
    add("bvh_channel_unknown", "chunk.bvh", BVH_OK.replace("Xrotation\n", "Wrotation\n"), o_bvh)
    add(
        "bvh_channel_repeated",
        "chrep.bvh",
        BVH_OK.replace("Zrotation Yrotation Xrotation", "Zrotation Zrotation Xrotation"),
        o_bvh,
    )
    add("bvh_value_nan", "vnan.bvh", _bvh_motion(FRAMES3.replace("10 0 0\n", "nan 0 0\n")), o_bvh)
    add("bvh_value_1e999", "vbig.bvh", _bvh_motion(FRAMES3.replace("5 0 0", "1e999 0 0")), o_bvh)
    add("bvh_value_text", "vtext.bvh", _bvh_motion(FRAMES3.replace("20 40", "20 forty")), o_bvh)
    add("bvh_line_short", "short.bvh", _bvh_motion(FRAMES3.replace("5 0 0\n", "5 0\n")), o_bvh)
    add("bvh_line_long", "long.bvh", _bvh_motion(FRAMES3.replace("5 0 0\n", "5 0 0 0\n")), o_bvh)
    add("bvh_no_motion", "nomotion.bvh", BVH_HEAD, o_bvh)
    add("bvh_two_roots", "roots.bvh", BVH_HEAD + BVH_OK.replace("HIERARCHY\n", ""), o_bvh)
    add("bvh_empty", "empty.bvh", "", o_bvh)
    add("bvh_not_utf8", "latin.bvh", b"HIERARCHY\nROOT h\xe9\xff\n", o_bvh)
    add("bvh_offset_nan", "offnan.bvh", BVH_OK.replace("OFFSET 0 -1 0", "OFFSET 0 nan 0", 1), o_bvh)
    add("bvh_unclosed_brace", "brace.bvh", BVH_HEAD[:-2], o_bvh)
    add("bvh_nul_bytes", "nul.bvh", b"HIERARCHY\x00\x00ROOT\x00", o_bvh)
    add(
        "bvh_view_no_frames",
        "view0.bvh",
        _bvh_motion("", "0"),
        ["-o", str(folder / "v.html")],
        command="view",
    )
    add(
        "bvh_plot_frames_mismatch",
        "plot1.bvh",
        _bvh_motion(FRAMES3, "4"),
        ["-o", str(folder / "p.png")],
        command="plot",
    )

    # --- CSV ---
    wide = ",".join(f"c{k}" for k in range(20_000))
    add(
        "csv_header_20000_columns_no_rotation",
        "wide.csv",
        f"time,{wide}\n" + "0," * 20_000 + "0\n",
        conv,
        command="convert",
    )
    wider = ",".join(f"c{k}" for k in range(100_000))
    add(
        "csv_header_100000_columns_duplicate",
        "wider.csv",
        f"time,qx,qy,qz,qw,{wider},c7\n",
        conv,
        command="convert",
    )
    add("csv_no_time", "notime.csv", "qx,qy,qz,qw\n0,0,0,1\n", conv, command="convert")
    add("csv_no_rotation", "norot.csv", "time,a,b\n0,1,2\n", conv, command="convert")
    add(
        "csv_two_rotations",
        "tworot.csv",
        "time,qx,qy,qz,qw,rx,ry,rz\n0,0,0,0,1,0,0,0\n",
        conv,
        command="convert",
    )
    add(
        "csv_euler_incomplete",
        "eul.csv",
        "time,euler_ZYX_deg_1,euler_ZYX_deg_2\n0,1,2\n",
        conv,
        command="convert",
    )
    add(
        "csv_euler_bad_sequence",
        "eulseq.csv",
        "time,euler_XXY_deg_1,euler_XXY_deg_2,euler_XXY_deg_3\n0,1,2,3\n",
        conv,
        command="convert",
    )
    add(
        "csv_value_text",
        "text.csv",
        CSV_OK.replace("0.7071067811865476,0.7", "seven,0.7", 1),
        conv,
        command="convert",
    )
    add(
        "csv_value_nan",
        "nan.csv",
        CSV_OK.replace("2,0,0,1,0", "2,0,0,nan,0"),
        conv,
        command="convert",
    )
    add(
        "csv_value_1e999",
        "big.csv",
        CSV_OK.replace("2,0,0,1,0", "2,0,0,1e999,0"),
        conv,
        command="convert",
    )
    add(
        "csv_time_not_increasing",
        "dec.csv",
        CSV_OK.replace("\n2,", "\n0.5,"),
        conv,
        command="convert",
    )
    add(
        "csv_row_short",
        "rowshort.csv",
        CSV_OK.replace("2,0,0,1,0", "2,0,0,1"),
        conv,
        command="convert",
    )
    add(
        "csv_zero_quaternion",
        "zero.csv",
        CSV_OK.replace("2,0,0,1,0", "2,0,0,0,0"),
        conv,
        command="convert",
    )
    add(
        "csv_translation_partial",
        "tpart.csv",
        "time,qx,qy,qz,qw,tx\n0,0,0,0,1,5\n",
        conv,
        command="convert",
    )
    add("csv_header_only", "header.csv", "time,qx,qy,qz,qw\n", conv, command="convert")
    add("csv_empty", "empty.csv", "", conv, command="convert")
    add(
        "csv_unterminated_quote",
        "quote.csv",
        'time,qx,qy,qz,qw\n"0,0,0,0,1\n',
        conv,
        command="convert",
    )
    add(
        "csv_field_over_limit",
        "field.csv",
        "time,qx,qy,qz,qw\n" + "1" * 200_000 + ",0,0,0,1\n",
        conv,
        command="convert",
    )
    add("csv_nul_byte", "nulcsv.csv", "time,qx,qy,qz,qw\n0,0,0,0,1\x00\n", conv, command="convert")
    add(
        "csv_interpolate_1e10_fps",
        "fps.csv",
        CSV_OK,
        ["--fps", "1e10", "-o", str(folder / "dense.csv")],
        command="interpolate",
    )

    # --- JSON ---
    add(
        "json_time_400_digit_integer",
        "bigint.json",
        '{"times": [0, ' + "9" * 400 + '], "rotation": {"values": [[0,0,0,1],[0,0,0,1]]}}',
        conv,
        command="convert",
    )
    add(
        "json_time_5000_digit_integer",
        "bigint5k.json",
        '{"times": [0, ' + "9" * 5000 + '], "rotation": {"values": [[0,0,0,1],[0,0,0,1]]}}',
        conv,
        command="convert",
    )
    add(
        "csv_cell_of_100000_characters",
        "cell.csv",
        "time,qx,qy,qz,qw\n0,0,0,0," + "x" * 100_000 + "\n",
        conv,
        command="convert",
    )
    add(
        "json_nested_100000_deep",
        "deep.json",
        "[" * 100_000 + "]" * 100_000,
        conv,
        command="convert",
    )
    add(
        "json_nested_in_a_field",
        "deepfield.json",
        '{"times": [0], "rotation": {"values": ' + "[" * 5000 + "]" * 5000 + "}}",
        conv,
        command="convert",
    )
    add(
        "json_degrees_string_false",
        "degstr.json",
        _json_track(type="euler", sequence="ZYX", degrees="false", values=[[0, 0, 0], [1, 0, 0]]),
        conv,
        command="convert",
    )
    add(
        "json_sequence_integer",
        "seqint.json",
        _json_track(type="euler", sequence=123, values=[[0, 0, 0], [1, 0, 0]]),
        conv,
        command="convert",
    )
    add(
        "json_sequence_bad",
        "seqbad.json",
        _json_track(type="euler", sequence="ZZY", values=[[0, 0, 0], [1, 0, 0]]),
        conv,
        command="convert",
    )
    add(
        "json_values_strings",
        "valstr.json",
        _json_track(values=[["0", "0", "0", "1"]] * 2),
        conv,
        command="convert",
    )
    add(
        "json_values_booleans",
        "valbool.json",
        _json_track(values=[[0, 0, 0, True]] * 2),
        conv,
        command="convert",
    )
    add(
        "json_values_wrong_width",
        "valw.json",
        _json_track(values=[[0, 0, 1]] * 2),
        conv,
        command="convert",
    )
    add(
        "json_values_wrong_count",
        "valn.json",
        _json_track(values=[[0, 0, 0, 1]]),
        conv,
        command="convert",
    )
    add("json_type_unknown", "type.json", _json_track(type="quaternion"), conv, command="convert")
    add("json_type_list", "typelist.json", _json_track(type=["quat"]), conv, command="convert")
    add(
        "json_times_booleans",
        "tbool.json",
        '{"times": [false, true], "rotation": {"values": [[0,0,0,1],[0,0,0,1]]}}',
        conv,
        command="convert",
    )
    add(
        "json_times_not_increasing",
        "tdec.json",
        '{"times": [1, 0], "rotation": {"values": [[0,0,0,1],[0,0,0,1]]}}',
        conv,
        command="convert",
    )
    add(
        "json_time_infinity",
        "tinf.json",
        '{"times": [0, Infinity], "rotation": {"values": [[0,0,0,1],[0,0,0,1]]}}',
        conv,
        command="convert",
    )
    add(
        "json_name_object",
        "name.json",
        '{"name": {"x": 1}, "times": [0], "rotation": {"values": [[0,0,0,1]]}}',
        conv,
        command="convert",
    )
    add(
        "json_zero_quaternion",
        "zeroq.json",
        _json_track(values=[[0, 0, 0, 1], [0, 0, 0, 0]]),
        conv,
        command="convert",
    )
    add(
        "json_matrix_bad_rows",
        "mat.json",
        _json_track(type="matrix", values=[[[1, 0, 0], [0, 1, 0]], [[1, 0, 0], [0, 1, 0]]]),
        conv,
        command="convert",
    )
    add("json_top_level_list", "list.json", "[1, 2, 3]", conv, command="convert")
    add("json_tracks_empty", "tracks.json", '{"tracks": []}', conv, command="convert")
    add("json_invalid_syntax", "syntax.json", '{"times": [0,', conv, command="convert")
    add(
        "json_wrong_format",
        "format.json",
        JSON_OK.replace("quatkit-keyframes", "other"),
        conv,
        command="convert",
    )
    add(
        "json_translation_shape",
        "trans.json",
        '{"times": [0], "rotation": {"values": [[0,0,0,1]]}, "translation": [[1, 2]]}',
        conv,
        command="convert",
    )

    # --- command-line arguments (on valid files) ---
    ok_bvh = folder / "ok.bvh"
    ok_bvh.write_text(BVH_OK)
    ok_json = folder / "ok.json"
    ok_json.write_text(JSON_OK)
    ok_csv = folder / "ok.csv"
    ok_csv.write_text(CSV_OK)
    res = ["resample", str(ok_bvh)]
    out.append(("arg_fps_1e10", [*res, "--fps", "1e10", "-o", str(folder / "a.bvh")], ok_bvh))
    out.append(("arg_fps_1e308", [*res, "--fps", "1e308", "-o", str(folder / "b.bvh")], ok_bvh))
    out.append(("arg_fps_nan", [*res, "--fps", "nan", "-o", str(folder / "c.bvh")], ok_bvh))
    out.append(("arg_fps_inf", [*res, "--fps", "inf", "-o", str(folder / "d.bvh")], ok_bvh))
    out.append(("arg_fps_zero", [*res, "--fps", "0", "-o", str(folder / "e.bvh")], ok_bvh))
    out.append(("arg_fps_text", [*res, "--fps", "fast", "-o", str(folder / "f.bvh")], "--fps"))
    out.append(
        (
            "arg_max_frames_zero",
            [*res, "--fps", "30", "--max-frames", "0", "-o", str(folder / "g.bvh")],
            "--max-frames",
        )
    )
    out.append(
        (
            "arg_interpolate_fps_1e308",
            ["interpolate", str(ok_json), "--fps", "1e308", "-o", str(folder / "h.json")],
            ok_json,
        )
    )
    out.append(
        (
            "arg_method_unknown",
            [*res, "--fps", "30", "--method", "cubic", "-o", str(folder / "i.bvh")],
            "cubic",
        )
    )
    out.append(
        (
            "arg_output_secret",
            [*res, "--fps", "30", "-o", str(folder.parent / "secret.bin")],
            "secret.bin",
        )
    )
    out.append(
        ("arg_output_is_directory", [*res, "--fps", "30", "-o", str(folder / "sub.bvh")], "sub.bvh")
    )
    (folder / "sub.bvh").mkdir()
    out.append(
        (
            "arg_output_missing_directory",
            [*res, "--fps", "30", "-o", str(folder / "nowhere" / "x.bvh")],
            "nowhere",
        )
    )
    out.append(
        (
            "arg_input_missing",
            ["resample", str(folder / "absent.bvh"), "--fps", "30", "-o", str(folder / "j.bvh")],
            "absent.bvh",
        )
    )
    out.append(
        (
            "arg_input_secret",
            [
                "convert",
                str(folder.parent / "secret.bin"),
                "--to",
                "quat",
                "-o",
                str(folder / "k.json"),
            ],
            "secret.bin",
        )
    )
    out.append(
        (
            "arg_input_is_directory",
            ["convert", str(folder / "sub.bvh"), "--to", "quat", "-o", str(folder / "l.json")],
            "sub.bvh",
        )
    )
    out.append(
        (
            "arg_resample_json_input",
            ["resample", str(ok_json), "--fps", "30", "-o", str(folder / "m.json")],
            ok_json,
        )
    )
    out.append(
        (
            "arg_track_missing",
            ["view", str(ok_csv), "--track", "nope", "-o", str(folder / "n.html")],
            ok_csv,
        )
    )
    out.append(
        (
            "arg_methods_unknown",
            ["plot", str(ok_csv), "--methods", "slerp,warp", "-o", str(folder / "o.png")],
            "warp",
        )
    )
    out.append(
        (
            "arg_plot_image_format_unknown",
            ["plot", str(ok_csv), "--methods", "slerp", "-o", str(folder / "p.txt")],
            folder / "p.txt",
        )
    )
    out.append(
        ("arg_convert_value_count", ["convert", "1", "2", "3", "--to", "euler"], "--from quat")
    )
    return out
