"""simchair.Installation: an installation file, read and edited key by key."""
import os

from . import _simchair


class Installation:
    """An installation (docs/installation-schema.md), as the TOML reader reads it.

    Keys are the file's dotted keys as written ("hold_down_ring.insert_radius",
    "hold_down_ring.insert_normal_deg", "rubbers.hold_down_rubber.c10",
    "load_cases[0].phi0_deg": an index counts the array's elements from 0), values
    in the file's units. set() reads the edited installation again with the same
    reader, so a value is refused exactly as in a file: InputError with the
    reader's message and .key, .value, .expected.
    """

    def __init__(self, handle):
        self._h = handle

    @classmethod
    def load(cls, path):
        return cls(_simchair._Installation.load(os.fspath(path)))

    def get(self, key):
        """The file's value at `key` (KeyError when the file does not give it)."""
        return self._h.get(key)

    def set(self, key, value):
        """Sets `key` (a new key in an existing table is added); InputError, unchanged, when refused."""
        self._h = self._h.with_value(key, value)
        return self

    def copy(self):
        """An independent copy (set() on one leaves the other as it is)."""
        return Installation(self._h)

    def save(self, path):
        """Writes the installation as TOML (atomically), its file paths made absolute."""
        self._h.save(os.fspath(path))

    def text(self):
        return self._h.text()

    @property
    def source(self):
        """The file it was loaded from; relative paths resolve from its folder."""
        return self._h.source

    @property
    def edited(self):
        return self._h.edited

    @property
    def name(self):
        return self._h.name

    @property
    def load_case_ids(self):
        return list(self._h.load_case_ids)

    @property
    def speeds(self):
        """rope.speeds in m/s."""
        return list(self._h.speeds)

    @property
    def speed(self):
        """rope.speed (the nominal speed) in m/s."""
        return self._h.speed

    @property
    def warnings(self):
        return list(self._h.warnings)

    def __repr__(self):
        return "<simchair.Installation %r from %s%s>" % (self.name, self.source, " (edited)" if self.edited else "")
