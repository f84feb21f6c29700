#!/usr/bin/env python3
"""Adds the metadata_checksum entry to sdnav model files written before the loader required it.

    python3 tools/add_metadata_checksum.py MODEL.safetensors [MODEL ...]

`sdnav` refuses a model file without the entry (docs/model-format.md, "metadata_checksum"); this
rewrites such a file in place (a temporary file, fsync, rename) with the entry added and nothing
else changed, then checks the rewrite: the data buffer is byte for byte the old one (the tensors
are bit-identical), every other metadata entry and tensor entry is unchanged, and the new file
passes tools/read_model.py's checks, both checksums included. A file that already has the entry
is left alone; a file that is no sdnav model, or fails any check, is refused and left as it was.
Only run it on files you trust: the entry vouches for the metadata as it is now.
"""
import json
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import read_model  # noqa: E402  (tools/read_model.py: the numpy reader and its checks)


def metadata_checksum(metadata):
    """docs/model-format.md: FNV-1a 64 of every entry but the two checksums, in byte order of the
    keys, each as key, NUL, value, NUL."""
    covered = b"".join(k.encode() + b"\0" + v.encode() + b"\0" for k, v in sorted(metadata.items())
                       if k not in (read_model.CHECKSUM_KEY, read_model.METADATA_CHECKSUM_KEY))
    return read_model.CHECKSUM_PREFIX + "%016x" % read_model.fnv1a64(covered)


def split(data):
    """(header dict, buffer bytes) of a safetensors file's bytes."""
    (n,) = struct.unpack("<Q", data[:8])
    return json.loads(data[8:8 + n].decode("utf-8")), data[8 + n:]


def with_checksum(data):
    """The bytes of the file with the entry added: the header as sdnav's writer lays it out (keys in
    byte order, no spaces, padded with spaces to a multiple of 8), the buffer unchanged."""
    header, buffer = split(data)
    header["__metadata__"][read_model.METADATA_CHECKSUM_KEY] = metadata_checksum(header["__metadata__"])
    text = json.dumps(header, separators=(",", ":"), sort_keys=True, ensure_ascii=False).encode("utf-8")
    text += b" " * ((8 - len(text) % 8) % 8)
    return struct.pack("<Q", len(text)) + text + buffer


def check_rewrite(old, new, path):
    old_header, old_buffer = split(old)
    new_header, new_buffer = split(new)
    if new_buffer != old_buffer:
        raise read_model.ModelFileError("the data buffer changed")
    old_meta, new_meta = old_header.pop("__metadata__"), new_header.pop("__metadata__")
    added = new_meta.pop(read_model.METADATA_CHECKSUM_KEY)
    if new_meta != old_meta or new_header != old_header or added != metadata_checksum(old_meta):
        raise read_model.ModelFileError("an entry other than metadata_checksum changed")
    metadata, _, _ = read_model.read_safetensors(path)  # both checksums verified
    if metadata[read_model.METADATA_CHECKSUM_KEY] != added:
        raise read_model.ModelFileError("the written file does not carry the new entry")


def add_checksum(path):
    """'added' or 'already there'; raises ModelFileError (file left as it was) or OSError."""
    metadata, _, _ = read_model.read_safetensors(path)
    if metadata.get("format") != "sdnav-model":
        raise read_model.ModelFileError("metadata 'format' is %r, not an sdnav model" % metadata.get("format"))
    if read_model.METADATA_CHECKSUM_KEY in metadata:
        return "already there"
    with open(path, "rb") as f:
        old = f.read()
    new = with_checksum(old)
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "wb") as f:
        f.write(new)
        f.flush()
        os.fsync(f.fileno())
    try:
        check_rewrite(old, new, tmp)
    except BaseException:
        os.remove(tmp)
        raise
    os.replace(tmp, path)
    return "added"


def main(argv):
    if not argv:
        print(__doc__.split("\n\n")[1].strip(), file=sys.stderr)
        return 2
    status = 0
    for path in argv:
        try:
            print("%s: %s" % (path, add_checksum(path)))
        except (read_model.ModelFileError, OSError, ValueError, KeyError) as e:
            print("add_metadata_checksum.py: error: %s: %s" % (path, e), file=sys.stderr)
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
