"""Hostile glTF files for the harness: strides, offsets, counts, component types, buffer
URIs (absolute, ``..``, symlinks out, devices, FIFOs, size mismatches), GLB chunks, JSON
types and nesting, sampler/channel indices, interpolation strings, bad times.

``cases(folder)`` writes each crafted file into ``folder`` and returns ``(name, argv after
'quatkit', the file the one-line error must name)``. The parent of ``folder`` holds
``secret.bin``, which no case may read. Issue 12 measured several of these as segfaults
(negative byteStride), silent wrong reads (negative byteOffset), disclosure (absolute and
``../`` buffer URIs embedded in the output) and OOM kills (/dev/zero, count 1e12).
"""

from __future__ import annotations

import base64
import copy
import json
import os
import struct
from pathlib import Path

import numpy as np

# A valid base: node 1 ("lid", child of node 0) rotates about z over 3 keys (LINEAR), node 0
# translates. Buffer: times (12 bytes) | rotations (48) | translations (36) = 96 bytes.
_TIMES = np.array([0.0, 0.5, 1.0], "<f4")
_HALF = np.deg2rad([0.0, 45.0, 90.0]) / 2
_ROT = np.stack([0 * _HALF, 0 * _HALF, np.sin(_HALF), np.cos(_HALF)], 1).astype("<f4")
_TRANS = np.array([[0, 0, 0], [0, 1, 0], [0, 2, 0]], "<f4")
BLOB = _TIMES.tobytes() + _ROT.tobytes() + _TRANS.tobytes()


def base_json(uri: str | None = "inline") -> dict:
    """The valid document; ``uri`` "inline" embeds the buffer as a data URI."""
    buffer = {"byteLength": len(BLOB)}
    if uri == "inline":
        buffer["uri"] = "data:application/octet-stream;base64," + base64.b64encode(BLOB).decode()
    elif uri is not None:
        buffer["uri"] = uri
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "base", "children": [1]}, {"name": "lid"}],
        "buffers": [buffer],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 12},
            {"buffer": 0, "byteOffset": 12, "byteLength": 48},
            {"buffer": 0, "byteOffset": 60, "byteLength": 36},
        ],
        "accessors": [
            {
                "bufferView": 0,
                "componentType": 5126,
                "count": 3,
                "type": "SCALAR",
                "min": [0.0],
                "max": [1.0],
            },
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC4"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"},
        ],  # fmt: skip
        "animations": [
            {
                "name": "open",
                "samplers": [
                    {"input": 0, "output": 1, "interpolation": "LINEAR"},
                    {"input": 0, "output": 2, "interpolation": "LINEAR"},
                ],
                "channels": [
                    {"sampler": 0, "target": {"node": 1, "path": "rotation"}},
                    {"sampler": 1, "target": {"node": 0, "path": "translation"}},
                ],
            }
        ],
    }


def glb_bytes(doc: dict, blob: bytes | None = BLOB) -> bytes:
    """A well-formed GLB of ``doc`` (its first buffer without uri) and ``blob``."""
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    if blob is not None:
        padded = blob + b"\0" * (-len(blob) % 4)
        body += struct.pack("<II", len(padded), 0x004E4942) + padded
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def _glb_doc() -> dict:
    doc = base_json(None)
    return doc


def _blob_with(floats_at: dict[int, list[float]]) -> str:
    """The base buffer with float32 values written at byte offsets, as a data URI."""
    blob = bytearray(BLOB)
    for offset, values in floats_at.items():
        raw = np.asarray(values, "<f4").tobytes()
        blob[offset : offset + len(raw)] = raw
    return "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()


def _zeros_accessor(count: int, accessor: int = 1):
    """An accessor (default the rotation output) without a bufferView (zeros by the
    specification) of ``count`` elements."""

    def change(doc):
        doc["accessors"][accessor].pop("bufferView")
        doc["accessors"][accessor]["count"] = count

    return change


def _node_chain(n: int):
    """n nodes each the parent of the next, the last one the parent of the first."""

    def change(doc):
        doc["nodes"] += [{"children": [len(doc["nodes"]) + i + 1]} for i in range(n)]
        doc["nodes"][-1]["children"] = [2]

    return change


def _edits() -> list[tuple[str, object]]:
    """(name, change) pairs: change(doc) edits a copy of the base JSON in place."""

    def acc(i, **kw):
        return lambda d: d["accessors"][i].update(kw)

    def view(i, **kw):
        return lambda d: d["bufferViews"][i].update(kw)

    def sampler(i, **kw):
        return lambda d: d["animations"][0]["samplers"][i].update(kw)

    def channel(i, **kw):
        return lambda d: d["animations"][0]["channels"][i].update(kw)

    def target(i, **kw):
        return lambda d: d["animations"][0]["channels"][i]["target"].update(kw)

    def drop(container, key):
        return lambda d: container(d).pop(key)

    return [
        # buffer views: strides, offsets, lengths, buffer indices
        ("stride_negative_2pow40", view(1, byteStride=-(2**40))),
        ("stride_negative_16", view(1, byteStride=-16)),
        ("stride_huge", view(1, byteStride=2**40)),
        ("stride_253", view(1, byteStride=253)),
        ("stride_not_multiple_of_4", view(1, byteStride=18)),
        ("stride_2", view(1, byteStride=2)),
        ("stride_smaller_than_element", view(1, byteStride=8)),
        ("stride_as_string", view(1, byteStride="16")),
        ("stride_float", view(1, byteStride=16.0)),
        ("view_offset_negative", view(1, byteOffset=-12)),
        ("view_offset_past_buffer", view(1, byteOffset=1000)),
        ("view_length_past_buffer", view(2, byteLength=10**12)),
        ("view_length_zero", view(1, byteLength=0)),
        ("view_buffer_missing", view(1, buffer=3)),
        ("view_buffer_negative", view(1, buffer=-1)),
        ("view_buffer_bool", view(1, buffer=True)),
        # accessors: offsets, counts, component types, types
        ("accessor_offset_negative", acc(1, byteOffset=-12)),
        ("accessor_offset_misaligned", acc(1, byteOffset=2)),
        ("accessor_offset_past_view", acc(1, byteOffset=48)),
        ("accessor_count_past_view", acc(1, count=4)),
        ("accessor_count_1e12", acc(1, count=10**12)),
        ("accessor_count_zero", acc(1, count=0)),
        ("accessor_count_negative", acc(0, count=-3)),
        ("accessor_count_string", acc(0, count="3")),
        ("accessor_count_400_digits", acc(0, count=int("9" * 400))),
        ("accessor_no_view_count_1e12", _zeros_accessor(10**12)),
        ("input_no_view_count_1e9", _zeros_accessor(10**9, accessor=0)),
        ("accessor_view_missing", acc(1, bufferView=9)),
        ("accessor_view_negative", acc(1, bufferView=-1)),
        ("accessor_component_type_unknown", acc(1, componentType=5130)),
        ("accessor_component_type_double", acc(1, componentType=5130.0)),
        ("accessor_type_unknown", acc(1, type="VEC5")),
        ("accessor_type_list", acc(1, type=["VEC4"])),
        ("accessor_normalized_float", acc(1, normalized=True)),
        ("accessor_normalized_string", acc(1, normalized="false")),
        ("rotation_ints_not_normalized", acc(1, componentType=5122)),
        ("translation_normalized_shorts", acc(2, componentType=5122, normalized=True)),
        ("input_not_float", acc(0, componentType=5123, normalized=True)),
        ("input_vec2", acc(0, type="VEC2")),
        ("output_wrong_count", acc(1, count=2)),
        ("output_wrong_type", acc(1, type="VEC3")),
        (
            "sparse_accessor",
            acc(
                1,
                sparse={
                    "count": 1,
                    "indices": {"bufferView": 0, "componentType": 5123},
                    "values": {"bufferView": 1},
                },
            ),
        ),  # fmt: skip
        # times
        ("times_nan", lambda d: d["buffers"][0].update(uri=_blob_with({4: [float("nan")]}))),
        ("times_inf", lambda d: d["buffers"][0].update(uri=_blob_with({8: [float("inf")]}))),
        ("times_not_increasing", lambda d: d["buffers"][0].update(uri=_blob_with({4: [1.0]}))),
        ("times_decreasing", lambda d: d["buffers"][0].update(uri=_blob_with({0: [2.0]}))),
        ("rotation_nan", lambda d: d["buffers"][0].update(uri=_blob_with({12: [float("nan")]}))),
        ("rotation_zero", lambda d: d["buffers"][0].update(uri=_blob_with({12: [0, 0, 0, 0]}))),
        # samplers, channels, targets, interpolation
        ("sampler_input_missing", sampler(0, input=99)),
        ("sampler_output_negative", sampler(0, output=-1)),
        ("sampler_input_string", sampler(0, input="0")),
        ("sampler_interpolation_unknown", sampler(0, interpolation="CUBIC")),
        ("sampler_interpolation_lowercase", sampler(0, interpolation="linear")),
        ("sampler_interpolation_number", sampler(0, interpolation=1)),
        ("sampler_cubicspline_with_linear_count", sampler(0, interpolation="CUBICSPLINE")),
        ("channel_sampler_missing", channel(0, sampler=5)),
        ("channel_sampler_null", channel(0, sampler=None)),
        ("channel_target_string", channel(0, target="rotation")),
        ("target_node_missing", target(0, node=77)),
        ("target_node_negative", target(0, node=-1)),
        ("target_path_unknown", target(0, path="skew")),
        ("target_path_number", target(0, path=4)),
        ("animations_not_array", lambda d: d.update(animations={"open": 1})),
        ("channels_not_array", lambda d: d["animations"][0].update(channels=7)),
        ("samplers_item_string", lambda d: d["animations"][0].update(samplers=["x"])),
        # nodes and JSON types
        ("node_children_missing", lambda d: d["nodes"][0].update(children=[5])),
        ("node_children_string", lambda d: d["nodes"][0].update(children="1")),
        ("node_name_number", lambda d: d["nodes"][1].update(name=5)),
        ("node_cycle", lambda d: d["nodes"][1].update(children=[0])),
        ("node_own_child", lambda d: d["nodes"][1].update(children=[1])),
        ("node_two_parents", lambda d: d["nodes"].append({"children": [1]})),
        ("node_chain_100000_with_cycle", _node_chain(100_000)),
        ("accessors_not_array", lambda d: d.update(accessors={"0": 1})),
        ("asset_missing", drop(lambda d: d, "asset")),
        ("asset_version_1", lambda d: d["asset"].update(version="1.0")),
        ("asset_version_number", lambda d: d["asset"].update(version=2.0)),
        # buffers
        ("buffer_length_zero", lambda d: d["buffers"][0].update(byteLength=0)),
        ("buffer_length_larger_than_data", lambda d: d["buffers"][0].update(byteLength=200)),
        ("buffer_length_string", lambda d: d["buffers"][0].update(byteLength="96")),
        ("buffer_no_uri_in_gltf", drop(lambda d: d["buffers"][0], "uri")),
        ("buffer_data_uri_not_base64", lambda d: d["buffers"][0].update(uri="data:,abc")),
        (
            "buffer_data_uri_bad_base64",
            lambda d: d["buffers"][0].update(uri="data:application/octet-stream;base64,@@@@"),
        ),  # fmt: skip
        (
            "buffer_data_uri_huge",
            lambda d: d["buffers"][0].update(
                uri="data:application/octet-stream;base64," + "A" * 4_000_000
            ),
        ),  # fmt: skip
        ("buffer_uri_http", lambda d: d["buffers"][0].update(uri="http://127.0.0.1:9/x.bin")),
        ("buffer_uri_file_scheme", lambda d: d["buffers"][0].update(uri="file:///etc/passwd")),
        ("buffer_uri_number", lambda d: d["buffers"][0].update(uri=12)),
    ]


def _write_json(path: Path, doc: dict) -> None:
    path.write_text(json.dumps(doc))


def cases(folder: Path) -> list[tuple[str, list[str], Path]]:
    """Write every crafted glTF file into ``folder``; return the harness cases."""
    out: list[tuple[str, list[str], Path]] = []
    secret = folder.parent / "secret.bin"

    def resample(name: str, path: Path, command: str = "resample"):
        if command == "resample":
            argv = ["resample", str(path), "--fps", "30", "-o", str(folder / "out.gltf")]
        elif command == "convert":
            argv = ["convert", str(path), "--to", "euler", "-o", str(folder / "out.json")]
        else:
            argv = ["resample", str(path), "--fps", "30", "-o", str(folder / "out.glb")]
        out.append((name, argv, path))

    for name, change in _edits():
        doc = base_json()
        change(doc)
        path = folder / f"{name}.gltf"
        _write_json(path, doc)
        resample(f"gltf_{name}", path)

    # A few through other commands (read_tracks) and to .glb output.
    for name, change in _edits()[:3]:
        doc = base_json()
        change(doc)
        path = folder / f"{name}_convert.gltf"
        _write_json(path, doc)
        resample(f"gltf_{name}_convert", path, "convert")

    # URIs that leave the folder or are not regular files of the right size.
    (folder / "good.bin").write_bytes(BLOB)
    (folder / "short.bin").write_bytes(BLOB[:50])
    (folder / "long.bin").write_bytes(BLOB + b"\0" * 64)
    (folder / "sub").mkdir()
    uris = {
        "uri_absolute_secret": str(secret),
        "uri_dotdot_secret": "../secret.bin",
        "uri_dotdot_percent_encoded": "%2E%2E/secret.bin",
        "uri_sub_dotdot_dotdot": "sub/../../secret.bin",
        "uri_dev_zero": "/dev/zero",
        "uri_dotdot_dev_zero": "../" * 12 + "dev/zero",
        "uri_missing_file": "nothere.bin",
        "uri_short_file": "short.bin",
        "uri_long_file": "long.bin",
        "uri_directory": "sub",
        "uri_backslash": "..\\secret.bin",
        "uri_nul": "good.bin\u0000x",
        "uri_symlink_out": "link.bin",
        "uri_symlink_dev_zero": "zero.bin",
    }
    try:
        os.symlink(secret, folder / "link.bin")
        os.symlink("/dev/zero", folder / "zero.bin")
    except OSError:  # no symlinks here: those two cases read missing files instead
        pass
    if hasattr(os, "mkfifo"):
        os.mkfifo(folder / "pipe.bin")
        uris["uri_fifo"] = "pipe.bin"
    for name, uri in uris.items():
        doc = base_json(uri)
        path = folder / f"{name}.gltf"
        _write_json(path, doc)
        resample(f"gltf_{name}", path)
    # An unreferenced second buffer pointing at the secret: never read, never copied. The
    # file is otherwise valid, so it is made invalid elsewhere (a bad stride) to end with
    # exit 2 after everything up to the buffer views has been looked at.
    doc = base_json()
    doc["buffers"].append({"uri": "../secret.bin", "byteLength": 8})
    doc["bufferViews"][2]["byteStride"] = 6
    path = folder / "unreferenced_secret_buffer.gltf"
    _write_json(path, doc)
    resample("gltf_unreferenced_buffer_to_secret", path)
    doc = base_json()
    doc["images"] = [{"uri": "../secret.bin"}]
    path = folder / "image_uri_secret.gltf"
    _write_json(path, doc)
    resample("gltf_image_uri_outside", path)

    # JSON nesting and non-JSON
    deep = "[" * 100_000 + "]" * 100_000
    (folder / "nested_100000.gltf").write_text(
        '{"asset": {"version": "2.0"}, "extras": ' + deep + "}"
    )
    resample("gltf_json_nested_100000", folder / "nested_100000.gltf")
    (folder / "nested_objects.gltf").write_text('{"a":' * 5000 + "1" + "}" * 5000)
    resample("gltf_json_nested_objects_5000", folder / "nested_objects.gltf")
    # An unterminated string of escaped quotes: a string scan that restarts at every quote
    # would be quadratic here.
    (folder / "escaped_quotes.gltf").write_text('{"asset": "' + '\\"' * 1_000_000)
    resample("gltf_json_unterminated_escaped_quotes", folder / "escaped_quotes.gltf")
    (folder / "not_json.gltf").write_text("{not json")
    resample("gltf_not_json", folder / "not_json.gltf")
    (folder / "array_top.gltf").write_text("[1, 2, 3]")
    resample("gltf_json_top_level_array", folder / "array_top.gltf")
    (folder / "nan_literal.gltf").write_text(json.dumps(base_json()).replace("1.0]", "NaN]", 1))
    resample("gltf_json_nan_literal", folder / "nan_literal.gltf")
    (folder / "latin1.gltf").write_bytes(json.dumps(base_json()).encode() + b"\xff\xfe")
    resample("gltf_not_utf8", folder / "latin1.gltf")
    (folder / "empty.gltf").write_bytes(b"")
    resample("gltf_empty_file", folder / "empty.gltf")

    # GLB containers
    good = glb_bytes(_glb_doc())
    glbs = {
        "glb_truncated_header": good[:10],
        "glb_length_larger_than_file": good[:8] + struct.pack("<I", len(good) + 100) + good[12:],
        "glb_length_smaller_than_file": good[:8] + struct.pack("<I", len(good) - 8) + good[12:],
        "glb_version_1": good[:4] + struct.pack("<I", 1) + good[8:],
        "glb_json_chunk_length_huge": good[:12] + struct.pack("<I", 2**31) + good[16:],
        "glb_bin_chunk_length_huge": _patch_bin_length(good, 2**31),
        "glb_first_chunk_bin": _swap_first_chunk_type(good),
        "glb_cut_in_bin_chunk": _with_length(good[:-20]),
        "glb_no_bin_chunk": glb_bytes(_glb_doc(), None),
        "glb_bin_chunk_short": glb_bytes(_glb_doc(), BLOB[:40]),
        "glb_json_garbage": _with_length(good[:20] + b"\xff" * 8 + good[28:]),
        "glb_magic_only": b"glTF",
        "glb_not_glb": b"PK\x03\x04 this is a zip",
    }
    stride_doc = _glb_doc()
    stride_doc["bufferViews"][1]["byteStride"] = -(2**40)
    glbs["glb_stride_negative"] = glb_bytes(stride_doc)
    for name, data in glbs.items():
        path = folder / f"{name}.glb"
        path.write_bytes(data)
        resample(name, path, "glb")
    return out


def _with_length(data: bytes) -> bytes:
    """``data`` with its GLB header's total length fixed to its real size."""
    return data[:8] + struct.pack("<I", len(data)) + data[12:]


def _patch_bin_length(good: bytes, length: int) -> bytes:
    json_len = struct.unpack_from("<I", good, 12)[0]
    at = 12 + 8 + json_len
    return good[:at] + struct.pack("<I", length) + good[at + 4 :]


def _swap_first_chunk_type(good: bytes) -> bytes:
    return good[:16] + struct.pack("<I", 0x004E4942) + good[20:]


def valid_cases(folder: Path) -> list[tuple[str, Path]]:
    """The valid base as .gltf (data URI and external .bin) and .glb, for sanity checks."""
    (folder / "base.bin").write_bytes(BLOB)
    files = []
    for name, doc in (
        ("base_inline.gltf", base_json()),
        ("base_external.gltf", base_json("base.bin")),
    ):
        _write_json(folder / name, copy.deepcopy(doc))
        files.append((name, folder / name))
    (folder / "base.glb").write_bytes(glb_bytes(_glb_doc()))
    files.append(("base.glb", folder / "base.glb"))
    return files
