"""The checks of Python arguments before they reach C++, so that a user meets the exceptions Python
code raises: TypeError for a value of the wrong type, ValueError for a value out of range,
FileNotFoundError for a missing file, each in one line (pybind11 alone would convert 4.9 to 4 or
print its overload signatures). Also the seeding rule of Gymnasium's np_random."""
import errno
import os

import numpy as np

SEED_LIMIT = 2 ** 64  # seeds are unsigned 64-bit numbers, as in C++ (envs::kSeedRange)


def whole_number(value, what, minimum, limit):
    """int(value) for an int or numpy integer in [minimum, limit); a bool, float (even 4.0), string
    or anything else is a TypeError."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{what} must be a whole number (an int), got {value!r} of type {type(value).__name__}")
    value = int(value)
    if not minimum <= value < limit:
        raise ValueError(f"{what} must be in [{minimum}, {limit - 1}], got {value}")
    return value


def seed(value, what="seed"):
    return whole_number(value, what, 0, SEED_LIMIT)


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
