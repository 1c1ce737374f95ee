"""Content hashes: the code fingerprint that keeps stale online results from being reused."""

from __future__ import annotations

import hashlib

from ipclab._hash import code_only, sha256_file, source_fingerprint

CODE = '''"""Module docstring."""
LIMIT = 2.0  # metres


def rule(x):
    """Say what it does."""
    return x > LIMIT
'''


def test_documentation_edits_keep_the_fingerprint():
    edited = CODE.replace("Say what it does.", "Say it better,\n    over two lines.").replace("# metres", "")
    assert code_only(edited) == code_only(CODE)
    assert code_only(CODE.replace('    """Say what it does."""\n', "")) == code_only(CODE)


def test_code_edits_change_the_fingerprint():
    assert code_only(CODE.replace("2.0", "2.5")) != code_only(CODE)
    assert code_only(CODE.replace("x > LIMIT", "x >= LIMIT")) != code_only(CODE)
    assert source_fingerprint(("ipclab.route.route_points",)) != source_fingerprint(("ipclab.control.pid",))
    assert source_fingerprint(("ipclab.route.route_points",
                               "ipclab.control.pid")) == source_fingerprint(("ipclab.route.route_points",
                                                                             "ipclab.control.pid"))


def test_sha256_file_matches_hashlib(tmp_path):
    path = tmp_path / "x.bin"
    path.write_bytes(b"ipclab" * 100_000)
    assert sha256_file(path) == hashlib.sha256(b"ipclab" * 100_000).hexdigest()
