#!/usr/bin/python3
"""An independent reader of simchair's MAT v7.3 files (timeseries.mat): h5py
(Debian's python3-h5py), which knows nothing of matio. Prints, for the C++ test
to compare with timeseries.csv:

    # header: <the file's first 116 bytes: MATLAB's text header>
    # metadata.<field>: <value>            one line per field of the metadata struct
    <var>,<var>,...                        the column variables, in the file's order (sorted by name)
    <unit>,<unit>,...                      units.<var> of each
    <value>,<value>,...                    one line per row: repr() of the doubles (exact)

Usage: read_mat_with_h5py.py FILE.mat
"""
import sys

import h5py
import numpy as np


def char_text(dataset):
    """A MATLAB char array (uint16 or uint8 codes, MATLAB_class 'char') as text."""
    codes = np.asarray(dataset[()]).flatten()
    return "".join(chr(int(c)) for c in codes)


def main(path):
    with open(path, "rb") as raw:
        header = raw.read(116).decode("ascii", "replace").rstrip("\x00 ")
    print("# header: " + header)
    with h5py.File(path, "r") as f:
        for group in ("units", "metadata"):
            if group not in f or not isinstance(f[group], h5py.Group):
                sys.exit(f"{path}: no struct '{group}'")
        for field in f["metadata"]:
            print(f"# metadata.{field}: {char_text(f['metadata'][field])}")
        names = [n for n in f if n not in ("units", "metadata") and isinstance(f[n], h5py.Dataset)]
        columns = []
        for name in names:
            d = f[name]
            cls = d.attrs.get("MATLAB_class", b"").decode()
            if cls != "double":
                sys.exit(f"{path}: {name}: MATLAB_class {cls!r}, expected 'double'")
            # MATLAB stores column-major: a rows x 1 vector is a (1, rows) dataset.
            if d.ndim != 2 or d.shape[0] != 1:
                sys.exit(f"{path}: {name}: shape {d.shape}, expected (1, rows)")
            columns.append(np.asarray(d[()], dtype=np.float64)[0])
        print(",".join(names))
        print(",".join(char_text(f["units"][n]) for n in names))
        rows = {len(c) for c in columns}
        if len(rows) != 1:
            sys.exit(f"{path}: columns of different lengths {sorted(rows)}")
        for r in range(rows.pop()):
            print(",".join(repr(float(c[r])) for c in columns))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
