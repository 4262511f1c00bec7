"""A log.csv (docs/indices.md) as columns of floats, for the figure scripts
beside this file; text columns (solver status, reference source, marks)
are left out."""
import csv


def read_log(path):
    columns = {}
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            for key, value in row.items():
                columns.setdefault(key, []).append(value)
    numeric = {}
    for key, values in columns.items():
        try:
            numeric[key] = [float(v) for v in values]
        except (TypeError, ValueError):
            pass
    return numeric
