"""np_random and np_random_seed as Gymnasium's Env and VectorEnv have them, for both sdnav envs with
or without Gymnasium (the properties override Gymnasium's, with the same attributes behind them),
and their pickling: settings and random state, the C++ world made again."""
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


class RemadeWhenCopied:
    """Pickles (and copies) as its Python attributes plus the random state of its C++ world
    (self._world, which pickle cannot hold): unpickling makes the world again with _new_world()
    and restores the state, so the copy's streams go on where the original's are. The episode in
    flight is not carried: the copy is reset before it steps."""

    def __getstate__(self):
        state = self.__dict__.copy()
        state["_world"] = self._world.random_state()
        return state

    def __setstate__(self, state):
        random_state = state.pop("_world")
        self.__dict__.update(state)
        self._world = self._new_world()
        self._world.set_random_state(random_state)
