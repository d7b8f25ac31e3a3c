"""The file-format part of docs/BAD_INPUT.md: what each reader accepts and rejects, each
rejection backed by named cases of the hostile corpus (tests/test_hostile_files.py checks
that every named case exists and passes; tests/test_bad_input_audit.py writes the doc)."""

from __future__ import annotations

#: (format, what, how it is handled, hostile case names that show it)
ROWS: list[tuple[str, str, str, tuple[str, ...]]] = [
    (
        "all",
        "missing file, directory, non-UTF-8 text, unknown suffix",
        "error naming the file",
        ("arg_input_missing", "arg_input_is_directory", "bvh_not_utf8", "arg_input_secret"),
    ),
    (
        "all",
        "output: unknown suffix, a directory, a missing folder",
        "error before anything is written; the target is never touched",
        ("arg_output_secret", "arg_output_is_directory", "arg_output_missing_directory"),
    ),
    (
        "all",
        "`--fps` not a positive finite number; output above `--max-frames` (default "
        "1 000 000 per track)",
        "error naming the file and the option, before allocating",
        (
            "arg_fps_1e10",
            "arg_fps_1e308",
            "arg_fps_nan",
            "arg_fps_zero",
            "csv_interpolate_1e10_fps",
            "bvh_frame_time_1e300_at_60fps",
        ),
    ),
    (
        "BVH",
        "`Frames:` count that differs from the frame lines",
        "error naming the line and `--lenient`; with `--lenient`/`strict=False` the lines "
        "present are read and the fix reported on stderr",
        ("bvh_frames_1e8_one_line", "bvh_frames_count_too_small"),
    ),
    (
        "BVH",
        "declared counts larger than the file (`Frames: 100000000`, `CHANNELS 0`)",
        "checked against the values present, never allocated",
        (
            "bvh_frames_1e8_no_channels_86_bytes",
            "bvh_frames_1e8_lenient_no_lines",
            "bvh_frames_count_400_digits",
        ),
    ),
    (
        "BVH",
        "counts that are not ASCII integers (`-3`, `2.5`, `³`, `٣`), more than 6 channels",
        "error naming the line",
        (
            "bvh_frames_negative",
            "bvh_frames_fraction",
            "bvh_frames_superscript_digit",
            "bvh_channels_superscript_digit",
            "bvh_channels_arabic_indic_digit",
            "bvh_channels_count_huge",
        ),
    ),
    (
        "BVH",
        "joints nested deeper than 200",
        "error naming the line (no recursion limit hit)",
        ("bvh_nested_10000_deep", "bvh_nested_300_deep"),
    ),
    (
        "BVH",
        "`Frame Time` not positive and finite, or a duration that overflows",
        "error naming the line",
        (
            "bvh_frame_time_1e308",
            "bvh_frame_time_zero",
            "bvh_frame_time_negative",
            "bvh_frame_time_nan",
            "bvh_frame_time_inf",
        ),
    ),
    (
        "BVH",
        "unknown or repeated channel; NaN, inf, 1e999 or text among the values; short or "
        "long frame lines; missing MOTION; two ROOTs",
        "error naming the line and token",
        (
            "bvh_channel_unknown",
            "bvh_channel_repeated",
            "bvh_value_nan",
            "bvh_value_1e999",
            "bvh_value_text",
            "bvh_line_short",
            "bvh_line_long",
            "bvh_no_motion",
            "bvh_two_roots",
        ),
    ),
    (
        "CSV",
        "headers of any width",
        "read in one pass (100 000 columns: well under a second)",
        ("csv_header_20000_columns_no_rotation", "csv_header_100000_columns_duplicate"),
    ),
    (
        "CSV",
        "no `time`, no rotation or two rotations, incomplete Euler or translation columns, "
        "duplicate columns",
        "error naming line 1 and the column",
        (
            "csv_no_time",
            "csv_no_rotation",
            "csv_two_rotations",
            "csv_euler_incomplete",
            "csv_translation_partial",
        ),
    ),
    (
        "CSV",
        "text, NaN, inf, 1e999 in a cell; short rows; times not increasing; zero "
        "quaternions; bad Euler sequences",
        "error naming the line and the column or track",
        (
            "csv_value_text",
            "csv_value_nan",
            "csv_value_1e999",
            "csv_row_short",
            "csv_time_not_increasing",
            "csv_zero_quaternion",
            "csv_euler_bad_sequence",
        ),
    ),
    (
        "CSV",
        "unterminated quotes, NUL bytes, fields over 131 072 characters",
        "error naming the line",
        ("csv_unterminated_quote", "csv_nul_byte", "csv_field_over_limit"),
    ),
    (
        "JSON",
        "nesting deeper than the decoder takes (Python's recursion limit, ~1000 levels)",
        "error naming the line where the nesting passes 64 levels, not a RecursionError",
        ("json_nested_100000_deep", "json_nested_in_a_field"),
    ),
    (
        "JSON",
        'wrong-typed fields: `"degrees": "false"`, `"sequence": 123`, strings or '
        "booleans as numbers, an object as `name`, a list as `type`",
        "error naming the field's JSON path (nothing converted silently)",
        (
            "json_degrees_string_false",
            "json_sequence_integer",
            "json_values_strings",
            "json_values_booleans",
            "json_times_booleans",
            "json_name_object",
            "json_type_list",
        ),
    ),
    (
        "JSON",
        "integers beyond float range (400 digits), NaN/Infinity literals",
        "error naming the field and item",
        ("json_time_400_digit_integer", "json_time_infinity"),
    ),
    (
        "JSON",
        "wrong key counts or widths, unknown `type`, bad sequence, zero quaternion, "
        "times not increasing, another `format`",
        "error naming the field",
        (
            "json_values_wrong_width",
            "json_values_wrong_count",
            "json_type_unknown",
            "json_sequence_bad",
            "json_zero_quaternion",
            "json_times_not_increasing",
            "json_wrong_format",
            "json_matrix_bad_rows",
        ),
    ),
    (
        "glTF",
        "`byteStride` outside 4–252 or not a multiple of 4, negative or out-of-range "
        "offsets, counts beyond the view or the buffer's real length (1e12)",
        "error naming the accessor or buffer view, before any memory is read",
        (
            "gltf_stride_negative_2pow40",
            "gltf_stride_253",
            "gltf_stride_not_multiple_of_4",
            "gltf_view_offset_negative",
            "gltf_accessor_offset_negative",
            "gltf_accessor_count_1e12",
            "gltf_accessor_no_view_count_1e12",
        ),
    ),
    (
        "glTF",
        "component and accessor types the channel does not allow, normalized flags on "
        "floats, sparse accessors",
        "error naming the accessor",
        (
            "gltf_accessor_component_type_unknown",
            "gltf_accessor_normalized_float",
            "gltf_rotation_ints_not_normalized",
            "gltf_sparse_accessor",
        ),
    ),
    (
        "glTF",
        "buffer URIs: absolute paths, `../` (also percent-encoded), symlinks out, "
        "devices, FIFOs, directories, sizes that differ from `byteLength`, other schemes",
        "error naming the buffer; only `data:` URIs and regular files inside the input's folder "
        "are read; unreferenced buffers are never opened or copied",
        (
            "gltf_uri_absolute_secret",
            "gltf_uri_dotdot_secret",
            "gltf_uri_dotdot_percent_encoded",
            "gltf_uri_symlink_out",
            "gltf_uri_dev_zero",
            "gltf_uri_fifo",
            "gltf_uri_directory",
            "gltf_uri_short_file",
            "gltf_buffer_uri_http",
            "gltf_unreferenced_buffer_to_secret",
        ),
    ),
    (
        "glTF",
        "times not increasing or not finite, zero or NaN rotations, unknown "
        "interpolation, output counts that do not match the interpolation",
        "error naming the sampler or accessor",
        (
            "gltf_times_not_increasing",
            "gltf_times_nan",
            "gltf_rotation_zero",
            "gltf_sampler_interpolation_unknown",
            "gltf_sampler_cubicspline_with_linear_count",
        ),
    ),
    (
        "glTF",
        "references to objects that do not exist, wrong JSON types, JSON nested 100 000 "
        "deep, GLB headers and chunk lengths that disagree with the file",
        "error naming the object or the byte",
        (
            "gltf_target_node_missing",
            "gltf_channel_target_string",
            "gltf_json_nested_100000",
            "glb_length_larger_than_file",
            "glb_json_chunk_length_huge",
            "glb_truncated_header",
        ),
    ),
]


def case_names() -> set[str]:
    return {name for *_, names in ROWS for name in names}


def section() -> str:
    lines = [
        "",
        "## Keyframe files and the command line",
        "",
        "What each reader accepts and rejects. Every rejection is one line on stderr naming the",
        "file and the place (line, column, field, accessor), exit status 2, no traceback and",
        "no output file; the named cases of the hostile corpus (tests/hostile/, run by",
        "tests/test_hostile_files.py in subprocesses under a 1.5 GiB address-space limit)",
        "show each rule. Accepted: any channel order per BVH joint, rounded frame times",
        "(`0.0333333`), CRLF line ends, CSV columns in any order, `data:` and relative glTF",
        "URIs inside the input's folder.",
        "",
        "| format | input | handling | cases |",
        "|---|---|---|---|",
    ]
    for fmt, what, how, names in ROWS:
        shown = ", ".join(f"`{n}`" for n in names)
        lines.append(f"| {fmt} | {what} | {how} | {shown} |")
    return "\n".join(lines) + "\n"
