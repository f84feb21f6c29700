"""np_random and np_random_seed as Gymnasium's Env and VectorEnv have them, for both sdnav envs with
or without Gymnasium (the properties override Gymnasium's, with the same attributes behind them)."""
from ._arguments import np_random


class SeededRandom:
    """A numpy Generator seeded by reset(seed=s) (_seed_np_random), else lazily from fresh entropy.
    It is not the world's generator (the C++ world draws scenes from its own): it is for code that
    asks a Gymnasium env for env.np_random."""

    _np_random = None
    _np_random_seed = None

    def _seed_np_random(self, seed):
        self._np_random, self._np_random_seed = np_random(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self._seed_np_random(None)
        return self._np_random

    @np_random.setter
    def np_random(self, generator):
        self._np_random, self._np_random_seed = generator, -1  # Gymnasium's value for "unknown"

    @property
    def np_random_seed(self):
        if self._np_random_seed is None:
            self._seed_np_random(None)
        return self._np_random_seed
