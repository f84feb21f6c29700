#!/usr/bin/env python3
"""Open an sdnav model file with numpy alone, print it, and run the actor on a CSV of states.

    python3 tools/read_model.py MODEL.safetensors
    python3 tools/read_model.py MODEL.safetensors --input states.csv --output actions.csv

The file is safetensors (docs/model-format.md): an 8-byte little-endian header length, a UTF-8
JSON header, then little-endian float32 data. The network is rebuilt from the "network" metadata
entry alone, so this script is an independent check of `sdnav act` (tests/tools/read_model_*).
No safetensors, torch or sdnav package is needed.
"""
import argparse
import json
import os
import struct
import sys

import numpy as np

MAX_HEADER_BYTES = 100_000_000
CHECKSUM_KEY = "data_checksum"
METADATA_CHECKSUM_KEY = "metadata_checksum"
CHECKSUM_PREFIX = "fnv1a64:"
ACTION_NAMES = ["speed_change", "heading_change", "climb_rate_change"]


class ModelFileError(Exception):
    pass


def fnv1a64(data: bytes) -> int:
    """The checksum of the data buffer (FNV-1a, 64 bit); pure Python, about 1 s per 5 MB."""
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def no_duplicate_keys(pairs):
    keys = [k for k, _ in pairs]
    if len(keys) != len(set(keys)):
        dup = next(k for k in keys if keys.count(k) > 1)
        raise ModelFileError("duplicate name %r in header" % dup)
    return dict(pairs)


def read_header(data):
    """The safetensors header of the file's bytes, as JSON, and the data buffer after it."""
    if len(data) < 8:
        raise ModelFileError("file shorter than 8 bytes: %d bytes" % len(data))
    (n,) = struct.unpack("<Q", data[:8])
    if n > MAX_HEADER_BYTES:
        raise ModelFileError("header length %d exceeds the 100 MB limit" % n)
    if 8 + n > len(data):
        raise ModelFileError("header length %d runs past the end of the file (%d bytes)" % (n, len(data)))
    text = data[8:8 + n]
    if not text.startswith(b"{"):
        raise ModelFileError("header is not JSON starting with '{'")
    try:
        header = json.loads(text.decode("utf-8"), object_pairs_hook=no_duplicate_keys)
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ModelFileError("header is not valid UTF-8 JSON: %s" % e)
    return header, data[8 + n:]


def read_tensors(header, buffer):
    """Every tensor of the header from the buffer, which they must cover exactly, in offset order."""
    entries = sorted(header.items(), key=lambda kv: tuple(kv[1]["data_offsets"]))
    cursor, tensors, table = 0, {}, []
    for name, info in entries:
        if info.get("dtype") != "F32":
            raise ModelFileError("tensor %r: dtype %r is not F32" % (name, info.get("dtype")))
        shape = info["shape"]
        begin, end = info["data_offsets"]
        if any((not isinstance(d, int)) or d < 0 for d in shape):
            raise ModelFileError("tensor %r: bad shape %r" % (name, shape))
        if begin != cursor or end < begin:
            raise ModelFileError("tensor %r: data_offsets %r leave a hole or overlap" % (name, [begin, end]))
        if end - begin != 4 * int(np.prod(shape, dtype=np.int64)):
            raise ModelFileError("span mismatch: tensor %r spans %d bytes for shape %r" % (name, end - begin, shape))
        values = np.frombuffer(buffer, dtype="<f4", count=(end - begin) // 4, offset=begin).reshape(shape)
        if not np.all(np.isfinite(values)):
            raise ModelFileError("non-finite value in tensor %r" % name)
        tensors[name] = values
        table.append((name, "F32", shape, [begin, end]))
        cursor = end
    if cursor != len(buffer):
        raise ModelFileError("offsets do not cover the buffer exactly: %d of %d bytes" % (cursor, len(buffer)))
    return tensors, table


def check_checksums(metadata, buffer):
    if CHECKSUM_KEY in metadata:
        actual = CHECKSUM_PREFIX + "%016x" % fnv1a64(buffer)
        if metadata[CHECKSUM_KEY] != actual:
            raise ModelFileError("checksum mismatch: metadata says %s, data buffer hashes to %s"
                                 % (metadata[CHECKSUM_KEY], actual))
    if METADATA_CHECKSUM_KEY in metadata:  # docs/model-format.md: every other entry, in key order
        covered = b"".join(k.encode() + b"\0" + v.encode() + b"\0" for k, v in sorted(metadata.items())
                           if k not in (CHECKSUM_KEY, METADATA_CHECKSUM_KEY))
        actual = CHECKSUM_PREFIX + "%016x" % fnv1a64(covered)
        if metadata[METADATA_CHECKSUM_KEY] != actual:
            raise ModelFileError("metadata checksum mismatch: metadata_checksum says %s, the metadata hashes to %s"
                                 % (metadata[METADATA_CHECKSUM_KEY], actual))


def read_safetensors(path):
    """Returns (metadata: dict of str, tensors: dict name -> float32 array, table: list of rows)."""
    with open(path, "rb") as f:
        data = f.read()
    header, buffer = read_header(data)
    metadata = header.pop("__metadata__", None)
    if not isinstance(metadata, dict) or not all(isinstance(v, str) for v in metadata.values()):
        raise ModelFileError("metadata missing or malformed: __metadata__ must map strings to strings")
    tensors, table = read_tensors(header, buffer)
    check_checksums(metadata, buffer)
    return metadata, tensors, table


ACTIVATIONS = {
    "relu": lambda x: np.maximum(x, 0.0),
    "tanh": np.tanh,
    "sigmoid": lambda x: 1.0 / (1.0 + np.exp(-x)),
    "identity": lambda x: x,
}


def block_layers(block):
    """A block's layers as nn.Sequential holds them (nets/agent/network.h, block_layers): (index, kind,
    activation word) for Linear, [LayerNorm,] activation, ..., the last Linear, the output activation."""
    layers, linears = [], len(block["sizes"]) - 1
    for i in range(linears):
        last = i == linears - 1
        layers.append((len(layers), "linear", None))
        if not last and block.get("hidden_norm", "none") == "layer_norm":
            layers.append((len(layers), "layer_norm", None))
        layers.append((len(layers), "activation", block["output_activation"] if last else block["hidden_activation"]))
    return layers


LAYER_NORM_EPS = 1e-5  # core/layer_norm.h, torch.nn.LayerNorm's default


def run_layer(kind, activation, params, x):
    if kind == "activation":
        return ACTIVATIONS[activation](x)
    w, b = (params(name).astype(np.float64) for name in ("weight", "bias"))
    if kind == "linear":
        return x @ w.T + b
    centred = x - x.mean(axis=1, keepdims=True)
    return centred / np.sqrt((centred * centred).mean(axis=1, keepdims=True) + LAYER_NORM_EPS) * w + b


def gru_cell(params, x, h):
    """One step of torch.nn.GRUCell (core/gru.h): the gates' rows stacked r, z, n."""
    w_ih, w_hh, b_ih, b_hh = (params(name).astype(np.float64) for name in ("weight_ih", "weight_hh", "bias_ih", "bias_hh"))
    gi, gh, hidden = x @ w_ih.T + b_ih, h @ w_hh.T + b_hh, h.shape[1]
    sigmoid = ACTIVATIONS["sigmoid"]
    r = sigmoid(gi[:, :hidden] + gh[:, :hidden])
    z = sigmoid(gi[:, hidden:2 * hidden] + gh[:, hidden:2 * hidden])
    n = np.tanh(gi[:, 2 * hidden:] + r * gh[:, 2 * hidden:])
    return (1.0 - z) * n + z * h


def forward_all(network, tensors, inputs):
    """network: the "network" metadata as a dict; inputs: name -> (batch, width) float arrays. Every
    block's output by name (a recurrent actor's next state is its "state" block's)."""
    outputs = dict(inputs)
    for block in network["blocks"]:
        parts = []
        for ref in block["inputs"]:
            x = outputs[ref["from"]]
            begin, end = ref.get("begin", -1), ref.get("end", -1)  # -1: from the first / to the last column
            parts.append(x[:, (0 if begin < 0 else begin):(x.shape[1] if end < 0 else end)])
        name = block["name"]
        if block.get("kind", "mlp") == "gru":  # the last input is the previous state
            outputs[name] = gru_cell(lambda p: tensors["%s.%s" % (name, p)], np.concatenate(parts[:-1], axis=1), parts[-1])
            continue
        x = np.concatenate(parts, axis=1)
        for index, kind, activation in block_layers(block):
            x = run_layer(kind, activation, lambda p: tensors["%s.%d.%s" % (name, index, p)], x)
        outputs[name] = x
    return outputs


def forward(network, tensors, inputs):
    return forward_all(network, tensors, inputs)[network["output"]]


def state_width(network):
    """A recurrent actor's state width (its "state" block's hidden size), 0 without one."""
    for block in network["blocks"]:
        if block["name"] == network.get("state"):
            return block["sizes"][-1]
    return 0


def actor_inputs(metadata, states):
    """What the actor sees of the states (nets/agent/observation_mapping.h): the goal distance, column
    16 (v/vmax, heading, climb, z, 12 ranges, then d^h), clipped at goal_distance_limit metres."""
    limit = float(metadata.get("goal_distance_limit", "0"))
    if limit <= 0:
        return states
    scale = json.loads(metadata.get("env", "{}")).get("target_distance_scale", 1800.0)
    states = states.copy()
    states[:, 16] = np.minimum(states[:, 16], np.float32(limit / scale))
    return states


OBSERVATION_SIZE = 20
ACTOR_MEMORY_WIDTHS = {"none": 0, "previous_action": 3}  # nets/memory/actor_memory.h


def actor_input_width(metadata, network_width, state=0):
    """The columns of a states row: the observation's, then those of the memory the file records
    (previous_action: the actor's output at the previous step, zeros at a mission's first step),
    then a recurrent actor's `state` columns."""
    memory = metadata.get("actor_memory", "none")
    if memory not in ACTOR_MEMORY_WIDTHS:
        raise ModelFileError("metadata 'actor_memory' is %r, a memory kind this reader does not know (it knows %s)"
                             % (memory, ", ".join(ACTOR_MEMORY_WIDTHS)))
    recorded = metadata.get("actor_memory_width")
    if recorded is not None and recorded != str(ACTOR_MEMORY_WIDTHS[memory]):
        raise ModelFileError("metadata 'actor_memory_width' is %s, but a '%s' memory is %d columns wide"
                             % (recorded, memory, ACTOR_MEMORY_WIDTHS[memory]))
    width = OBSERVATION_SIZE + ACTOR_MEMORY_WIDTHS[memory] + state
    if network_width != width:
        raise ModelFileError("the actor reads %d columns, but the observation, actor_memory %s and a state of %d make %d"
                             % (network_width, memory, state, width))
    return width


def to_world_actions(metadata, states, actions):
    """The world's actions for an actor's outputs (nets/agent/action_mapping.h): a "target" speed output
    names a speed in [min_speed, max_speed], a "stoppable_target" one a speed in [min_speed, the
    speed from which braking stops the UAV within the range finders' range]; either is sent as the
    change toward it from the observed speed."""
    actions = np.clip(actions, -1.0, 1.0)
    kind = metadata.get("speed_action", "change")
    if kind not in ("target", "stoppable_target"):
        return actions
    env = json.loads(metadata.get("env", "{}"))
    max_speed, min_speed = env.get("max_speed", 50.0), env.get("min_speed", 0.0)
    change = env.get("max_speed_change", 5.0)
    top = max_speed
    if kind == "stoppable_target":  # envs::stopping_speed of the range finders' range
        reach = env.get("range_finder_max_range", 100.0)
        top = min(max(0.5 * (np.sqrt(change * change + 8.0 * change * reach) - change), min_speed), max_speed)
    speed = states[:, 0] * max_speed  # observation column 0 is v / max_speed (envs/observation.h)
    target = min_speed + 0.5 * (actions[:, 0] + 1.0) * (top - min_speed)
    actions = actions.copy()
    actions[:, 0] = np.clip((target - speed) / change, -1.0, 1.0) if change > 0 else 0.0
    return actions


def read_states(path, width):
    """A CSV of `width` numbers per row; a first line that does not start with a number is a header."""
    rows = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, start=1):
            fields = [s.strip() for s in line.strip().split(",")]
            if fields == [""]:
                continue
            if number == 1 and not rows:
                try:
                    float(fields[0])
                except ValueError:
                    continue  # header line
            if len(fields) != width:
                raise ModelFileError("%s line %d: %d columns, expected %d" % (path, number, len(fields), width))
            try:
                rows.append([float(s) for s in fields])
            except ValueError as e:
                raise ModelFileError("%s line %d: %s" % (path, number, e))
    return np.array(rows, dtype=np.float64).reshape(len(rows), width)


def episode_actions(metadata, network, tensors, rows):
    """--episodes: rows of [episode number, observation...] in flight order. The memory and a
    recurrent actor's state are kept here as a flight keeps them (previous_action: the actor's output
    at the episode's previous row; the state: its "state" block's output there; zeros at its first),
    so a row holds neither; the world's actions, one row each."""
    name, _ = network["inputs"][0]
    width, hidden = ACTOR_MEMORY_WIDTHS[metadata.get("actor_memory", "none")], state_width(network)
    actions, previous, carried = [], np.zeros(width), np.zeros(hidden)
    for i, row in enumerate(rows):
        if i == 0 or row[0] != rows[i - 1][0]:
            previous, carried = np.zeros(width), np.zeros(hidden)  # a new episode
        state = np.concatenate([row[1:], previous, carried])[None, :]
        outputs = forward_all(network, tensors, {name: actor_inputs(metadata, state)})
        output = np.clip(outputs[network["output"]], -1.0, 1.0)
        previous = output[0, :width]
        if hidden:
            carried = outputs[network["state"]][0]
        actions.append(to_world_actions(metadata, state, output)[0])
    return np.array(actions)


def write_atomic(path, text):
    """Temporary file in the same folder, flushed and fsync'ed, then renamed over `path`."""
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def print_model(path, metadata, table):
    print("file:", path)
    print("metadata:")
    for key in sorted(metadata):
        print("  %-18s %s" % (key, metadata[key]))
    print("tensors:")
    print("  %-28s %-5s %-12s %s" % ("name", "dtype", "shape", "data_offsets"))
    for name, dtype, shape, offsets in table:
        print("  %-28s %-5s %-12s %s" % (name, dtype, "x".join(map(str, shape)) or "scalar", offsets))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model")
    parser.add_argument("--input", help="CSV of states, one row each; for a model with actor_memory "
                        "previous_action, the observation then the previous action (docs/model-format.md)")
    parser.add_argument("--output", help="CSV of actions to write (needs --input)")
    parser.add_argument("--episodes", action="store_true", help="the rows are missions' steps in order, each "
                        "first numbering its episode: the memory and a recurrent state are kept through an episode (as sdnav act --episodes)")
    parser.add_argument("--quiet", action="store_true", help="do not print the metadata and tensor table")
    args = parser.parse_args(argv)
    if args.output and not args.input:
        parser.error("--output needs --input")
    try:
        metadata, tensors, table = read_safetensors(args.model)
        if not args.quiet:
            print_model(args.model, metadata, table)
        if args.input:
            if metadata.get("format") != "sdnav-model":
                raise ModelFileError("metadata 'format' is %r, expected 'sdnav-model'" % metadata.get("format"))
            if METADATA_CHECKSUM_KEY not in metadata:  # as the C++ loader: every sdnav model carries it
                raise ModelFileError("missing metadata key %r" % METADATA_CHECKSUM_KEY)
            network = json.loads(metadata["network"])
            if len(network["inputs"]) != 1:
                raise ModelFileError("only single-input networks (actors) run on a states CSV")
            name, width = network["inputs"][0]
            width = actor_input_width(metadata, width, state_width(network))
            if args.episodes:
                actions = episode_actions(metadata, network, tensors, read_states(args.input, 1 + OBSERVATION_SIZE))
            else:
                states = read_states(args.input, width)
                actions = to_world_actions(metadata, states, forward(network, tensors, {name: actor_inputs(metadata, states)}))
            header = ",".join(ACTION_NAMES if actions.shape[1] == len(ACTION_NAMES)
                              else ["a%d" % i for i in range(actions.shape[1])])
            text = header + "\n" + "".join(",".join("%.9g" % v for v in row) + "\n" for row in actions)
            if args.output:
                write_atomic(args.output, text)
            else:
                sys.stdout.write(text)
    except (ModelFileError, OSError, KeyError, ValueError) as e:
        print("read_model.py: error: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
