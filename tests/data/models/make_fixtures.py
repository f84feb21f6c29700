#!/usr/bin/env python3
"""Writes the model-file fixtures and the libFuzzer seed corpus of tests/data/models/.

Standard library only (struct, json): this is also the second, independent writer of the layout,
so the C++ reader's test of container_sample.safetensors checks the two implementations agree.
Run from anywhere: python3 tests/data/models/make_fixtures.py
"""
import json
import math
import random
import struct
from pathlib import Path

HERE = Path(__file__).resolve().parent
CORPUS = HERE / "fuzz_corpus"


def fnv1a64(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def f32(values):
    return struct.pack("<%df" % len(values), *values)


def metadata_checksum(metadata):
    """docs/model-format.md: FNV-1a 64 of every other entry but data_checksum, in key order, each as
    key, NUL, value, NUL; every sdnav model carries it."""
    covered = b"".join(k.encode() + b"\0" + v.encode() + b"\0" for k, v in sorted(metadata.items())
                       if k not in ("data_checksum", "metadata_checksum"))
    return "fnv1a64:%016x" % fnv1a64(covered)


def container(tensors, metadata, checksum=True):
    """tensors: list of (name, shape, values). Returns the bytes of a valid file; an sdnav model's
    metadata (format sdnav-model) gets its metadata_checksum."""
    header, buffer = {}, b""
    for name, shape, values in tensors:
        begin = len(buffer)
        buffer += f32(values)
        header[name] = {"dtype": "F32", "shape": shape, "data_offsets": [begin, len(buffer)]}
    metadata = dict(metadata)
    if metadata.get("format") == "sdnav-model":
        metadata["metadata_checksum"] = metadata_checksum(metadata)
    if checksum:
        metadata["data_checksum"] = "fnv1a64:%016x" % fnv1a64(buffer)
    header["__metadata__"] = metadata
    return raw(json.dumps(header, separators=(",", ":"), ensure_ascii=False), buffer)


def raw(header_text, buffer=b"", pad=True):
    text = header_text.encode("utf-8") if isinstance(header_text, str) else header_text
    if pad:
        text += b" " * ((8 - len(text) % 8) % 8)
    return struct.pack("<Q", len(text)) + text + buffer


def mlp_block(rng, name, sizes):
    """PyTorch nn.Linear default init, U(+-1/sqrt(in)), parameters named as nn.Sequential."""
    out = []
    for i in range(len(sizes) - 1):
        bound = 1.0 / math.sqrt(sizes[i])
        w = [rng.uniform(-bound, bound) for _ in range(sizes[i + 1] * sizes[i])]
        b = [rng.uniform(-bound, bound) for _ in range(sizes[i + 1])]
        out.append(("%s.%d.weight" % (name, 2 * i), [sizes[i + 1], sizes[i]], w))
        out.append(("%s.%d.bias" % (name, 2 * i), [sizes[i + 1]], b))
    return out


def tiny_actor():
    """An SDDPG-NAV actor with small hidden layers and the metadata of docs/model-format.md."""
    network = {"kind": "sddpg_actor", "inputs": [["obs", 20]], "output": "global", "blocks": [
        {"name": "sub_obstacle", "inputs": [{"from": "obs", "begin": 4, "end": 16}], "sizes": [12, 8, 4, 3],
         "hidden_activation": "relu", "output_activation": "tanh"},
        {"name": "sub_target", "inputs": [{"from": "obs", "begin": 16, "end": 20}], "sizes": [4, 8, 4, 3],
         "hidden_activation": "relu", "output_activation": "tanh"},
        {"name": "global", "inputs": [{"from": "sub_obstacle"}, {"from": "sub_target"}, {"from": "obs"}],
         "sizes": [26, 8, 8, 3], "hidden_activation": "relu", "output_activation": "tanh"}]}
    rng = random.Random(4)
    tensors = []
    for block in network["blocks"]:
        tensors += mlp_block(rng, block["name"], block["sizes"])
    metadata = {
        "format": "sdnav-model", "format_version": "1",
        "network": json.dumps(network, separators=(",", ":")),
        "observation_layout": json.dumps({"internal": [0, 4], "ranges": [4, 16], "target": [16, 20]}),
        "action_scale": json.dumps({"speed_change": 2.0, "heading_change": 0.785398, "climb_rate_change": 1.0}),
        "env": json.dumps({"note": "fixture, not a trained model"}),
        "algorithm": "none (random init)", "seed": "4", "episodes": "0",
        "source_revision": "tests/data/models/make_fixtures.py",
    }
    return container(tensors, metadata)


def tiny_model(kind, checksum):
    """A 2-unit MLP actor or critic: small seeds let the fuzzer reach the model checks quickly;
    without a data checksum, mutated weights get past the container too (the metadata checksum
    covers the metadata only)."""
    inputs = [["obs", 20]] if kind == "mlp_actor" else [["obs", 20], ["action", 3]]
    refs = [{"from": name} for name, _ in inputs]
    width = sum(w for _, w in inputs)
    out, act = (3, "tanh") if kind == "mlp_actor" else (1, "identity")
    network = {"kind": kind, "inputs": inputs, "output": "net", "blocks": [
        {"name": "net", "inputs": refs, "sizes": [width, 2, out], "hidden_activation": "relu",
         "output_activation": act}]}
    tensors = mlp_block(random.Random(5), "net", [width, 2, out])
    metadata = {"format": "sdnav-model", "format_version": "1",
                "network": json.dumps(network, separators=(",", ":")),
                "observation_layout": '{"internal":[0,4],"ranges":[4,16],"target":[16,20]}',
                "action_scale": "{}", "env": "{}", "algorithm": "none", "seed": "5", "episodes": "0",
                "source_revision": "fixture"}
    return container(tensors, metadata, checksum=checksum)


def broken_files():
    """One file per reader rule, named after it: the fuzzer starts next to every error path."""
    ok_entry = '"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}'
    two = f32([1.0, 2.0])
    meta = '"__metadata__":{"k":"v"}'
    return {
        "bad_short": b"\x01\x02\x03",
        "bad_header_too_long": struct.pack("<Q", 100_000_001) + b"{}",
        "bad_header_past_end": struct.pack("<Q", 64) + b"{}",
        "bad_not_brace": raw("[" + ok_entry + "]", two),
        "bad_not_utf8": raw(b'{"w\xff":{},' + meta.encode() + b"}", two),
        "bad_not_json": raw("{" + ok_entry + ",", two),
        "bad_unknown_dtype": raw('{"w":{"dtype":"F33","shape":[2],"data_offsets":[0,8]},' + meta + "}", two),
        "bad_unsupported_dtype": raw('{"w":{"dtype":"F16","shape":[4],"data_offsets":[0,8]},' + meta + "}", two),
        "bad_span": raw('{"w":{"dtype":"F32","shape":[3],"data_offsets":[0,8]},' + meta + "}", two),
        "bad_unsorted": raw('{"w":{"dtype":"F32","shape":[2],"data_offsets":[8,0]},' + meta + "}", two),
        "bad_overlap": raw('{"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},'
                           '"b":{"dtype":"F32","shape":[2],"data_offsets":[4,12]},' + meta + "}", f32([1, 2, 3])),
        "bad_hole": raw('{"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},'
                        '"b":{"dtype":"F32","shape":[1],"data_offsets":[8,12]},' + meta + "}", f32([1, 2, 3])),
        "bad_not_covering": raw("{" + ok_entry + "," + meta + "}", f32([1, 2, 3])),
        "bad_duplicate": raw('{"w":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},'
                             '"w":{"dtype":"F32","shape":[1],"data_offsets":[4,8]},' + meta + "}", two),
        "bad_metadata_missing": raw("{" + ok_entry + "}", two),
        "bad_metadata_value": raw("{" + ok_entry + ',"__metadata__":{"seed":7}}', two),
        "bad_nan": raw("{" + ok_entry + "," + meta + "}", f32([1.0, float("nan")])),
        "bad_negative_dim": raw('{"w":{"dtype":"F32","shape":[-2],"data_offsets":[0,8]},' + meta + "}", two),
        "bad_overflow_dim": raw('{"w":{"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,8]},'
                                + meta + "}", two),
        "bad_checksum": raw("{" + ok_entry + ',"__metadata__":{"data_checksum":"fnv1a64:0000000000000000"}}', two),
        "bad_deep": raw('{"__metadata__":{},"w":{"shape":[[[1]]]}}'),
    }


def main():
    CORPUS.mkdir(exist_ok=True)
    sample = container([("matrix", [2, 3], [0.0, 0.5, -1.0, 2.25, 1e-3, -3e4]), ("vector", [3], [1.0, 2.0, 3.0])],
                       {"written_by": "tests/data/models/make_fixtures.py", "note": "Δθ ✓"})
    (HERE / "container_sample.safetensors").write_bytes(sample)
    actor = tiny_actor()
    (HERE / "tiny_actor.safetensors").write_bytes(actor)
    (CORPUS / "valid_sample").write_bytes(sample)
    (CORPUS / "valid_actor").write_bytes(actor)
    (CORPUS / "valid_empty").write_bytes(container([], {}))
    (CORPUS / "valid_scalar_and_zero").write_bytes(container([("s", [], [3.5]), ("z", [0, 4], [])], {"a": "b"}))
    (CORPUS / "valid_model_mlp_tiny").write_bytes(tiny_model("mlp_actor", checksum=False))
    (CORPUS / "valid_model_critic_tiny").write_bytes(tiny_model("critic", checksum=True))
    for name, data in broken_files().items():
        (CORPUS / name).write_bytes(data)
    print("wrote", HERE)


if __name__ == "__main__":
    main()
