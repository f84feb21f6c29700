"""The checks of Python arguments before they reach C++, so that a user meets the exceptions Python
code raises: TypeError for a value of the wrong type, ValueError for a value out of range,
FileNotFoundError for a missing file, each in one line (pybind11 alone would convert 4.9 to 4 or
print its overload signatures). Also the seeding rule of Gymnasium's np_random."""
import errno
import os

import numpy as np

SEED_LIMIT = 2 ** 64  # seeds are unsigned 64-bit numbers, as in C++ (envs::kSeedRange)


def shown(value, limit=60):
    """repr(value) on one line and at most `limit` characters, for a message (a numpy array's repr
    spans lines)."""
    text = " ".join(repr(value).split())
    return text if len(text) <= limit else text[:limit - 3] + "..."


def whole_number(value, what, minimum, limit):
    """int(value) for an int, numpy integer or 0-d integer array in [minimum, limit); a bool, float
    (even 4.0), string or anything else is a TypeError."""
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iu":
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{what} must be a whole number (an int), got {shown(value)} of type {type(value).__name__}")
    value = int(value)
    if not minimum <= value < limit:
        raise ValueError(f"{what} must be in [{minimum}, {limit - 1}], got {value}")
    return value


def seed(value, what="seed"):
    return whole_number(value, what, 0, SEED_LIMIT)


def fresh_seed():
    """A seed of fresh entropy (the operating system's, through numpy's SeedSequence, as Gymnasium
    seeds np_random when no seed is given): what a world's first reset without a seed flies."""
    return int(np.random.SeedSequence().generate_state(1, np.uint64)[0])


def row_indices(rows, what, count=None):
    """The row indices that `rows` names, as a list of ints: a boolean mask (of length `count`, when
    given) or whole numbers; fractions, strings and the like are a TypeError, as for a seed."""
    array = np.asarray(rows)
    if array.dtype == bool:
        if array.ndim != 1 or (count is not None and array.shape[0] != count):
            raise ValueError(f"{what}: a boolean mask must have shape ({count if count is not None else 'n'},), "
                             f"got {array.shape}")
        return np.flatnonzero(array).tolist()
    if array.dtype.kind not in "iu" and not (array.size == 0 and array.dtype.kind == "f"):
        raise TypeError(f"{what} must be row indices (whole numbers) or a boolean mask, got {shown(rows)}")
    return array.astype(np.int64).ravel().tolist()


def existing_file(path):
    """os.fspath(path), or the FileNotFoundError (IsADirectoryError) open() would raise for it."""
    path = os.fspath(path)
    if os.path.isdir(path):
        raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), path)
    if not os.path.isfile(path):
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), path)
    return path


def existing_folder_of(path):
    """os.fspath(path) of a file to write, or the FileNotFoundError open(path, "w") would raise."""
    path = os.fspath(path)
    folder = os.path.dirname(path) or "."
    if not os.path.isdir(folder):
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), path)
    return path


def np_random(seed_value=None):
    """(generator, seed) as gymnasium.utils.seeding.np_random makes them: PCG64 on a SeedSequence of
    the seed (of fresh entropy when None), so env.np_random is the same with or without Gymnasium."""
    sequence = np.random.SeedSequence(seed_value)
    return np.random.Generator(np.random.PCG64(sequence)), sequence.entropy
