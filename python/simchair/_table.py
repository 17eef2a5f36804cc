"""simchair.Table: a stage's table, columns by name as NumPy arrays."""


class Table:
    """A simchair table (CSV with a unit in each column name, # metadata).

    t["phi_rad"] is a read-only float64 array that shares the table's memory (no
    copy; it stays valid after the Table and the call that made it are gone);
    t.columns the names in order, t.units {name: unit}, t.meta the metadata
    (producer, version, input_hash, ...), t.array() rows x columns (Fortran order,
    also shared), t.to_pandas() a DataFrame (copies; where pandas is installed).
    """

    def __init__(self, handle):
        self._h = handle

    @property
    def columns(self):
        return list(self._h.columns)

    @property
    def units(self):
        from . import _simchair
        return {c: _simchair.unit_of_column(c) for c in self._h.columns}

    @property
    def meta(self):
        return dict(self._h.metadata)

    @property
    def file(self):
        """The file it was read from (None: made in memory)."""
        f = str(self._h.file)
        return f if f and f != "." else None

    def __getitem__(self, name):
        return self._h.column(name)

    def __contains__(self, name):
        return name in self._h.columns

    def __len__(self):
        return self._h.rows

    def array(self):
        return self._h.matrix()

    def to_pandas(self):
        import pandas  # optional: python3-pandas
        return pandas.DataFrame({c: self._h.column(c) for c in self._h.columns})

    def __repr__(self):
        return "<simchair.Table %d rows x %d columns: %s>" % (len(self), len(self._h.columns),
                                                              ", ".join(self._h.columns))
