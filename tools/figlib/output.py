"""Atomic, reproducible output files: a temporary file in the target folder, then a rename.

Figures carry no creation date or software version (savefig metadata set to None), so the
same input gives byte-identical PNG and PDF files.
"""

import os
import tempfile

PNG_METADATA = {"Software": None}
PDF_METADATA = {"Creator": None, "Producer": None, "CreationDate": None}
FORMATS = (("png", PNG_METADATA), ("pdf", PDF_METADATA))
DPI = 300


def _write_atomically(path, write):
    """Calls write(binary file) on a temporary file beside `path`, then renames it to `path`."""
    folder = os.path.dirname(path) or "."
    base = os.path.basename(path)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix="." + base + ".", suffix=os.path.splitext(base)[1])
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
        os.chmod(tmp, 0o644)  # mkstemp creates 0600; outputs are ordinary readable files
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def save_figure(fig, folder, stem):
    """Writes FOLDER/STEM.png and FOLDER/STEM.pdf; returns their paths."""
    paths = []
    for ext, metadata in FORMATS:
        path = os.path.join(folder, f"{stem}.{ext}")
        _write_atomically(path, lambda f: fig.savefig(f, format=ext, dpi=DPI, metadata=metadata))
        paths.append(path)
    return paths


def write_text(path, text):
    """Writes a UTF-8 text file atomically."""
    _write_atomically(path, lambda f: f.write(text.encode("utf-8")))
