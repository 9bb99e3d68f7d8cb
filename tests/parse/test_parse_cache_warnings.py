"""Parse-cache warnings a user can read."""

from __future__ import annotations

import pytest

from tests.support import run_cli as run


@pytest.mark.parametrize("cache_dir", ["a_file", "a_file/sub"])
def test_a_file_where_the_cache_directory_should_be_is_named(tmp_path, cache_dir):
    # Once "(File exists); ... (delete the file to rebuild it)", naming no file to delete.
    from manualplan.parse import ParseCache
    (tmp_path / "a_file").write_text("x")
    heard = []
    cache = ParseCache(tmp_path / cache_dir / "parses.sqlite3", warn=heard.append)
    assert cache.get("p", "m", ["a"]) is None and cache.disabled
    assert heard == [f"cannot use the parse cache directory {tmp_path / cache_dir} "
                     f"({tmp_path / 'a_file'} is a file, not a directory); parsing without it "
                     "(set MANUALPLAN_CACHE_DIR to a writable directory)"]


def test_cache_warnings_print_as_one_plain_line(tmp_path, capsys, monkeypatch):
    # Through Python's warnings they once printed ".../cache.py:133: ParseCacheWarning: ..."
    # followed by a line of our source code.
    (tmp_path / "cache").write_text("not a directory")
    monkeypatch.setenv("MANUALPLAN_CACHE_DIR", str(tmp_path / "cache"))
    manual = tmp_path / "manual.txt"
    manual.write_text("Press the key.\n", encoding="utf-8")
    code, out, err = run(["compile", manual], capsys)
    assert code == 0 and "press" in out
    assert err.splitlines() == [
        f"manualplan compile: warning: cannot use the parse cache directory {tmp_path / 'cache'} "
        f"({tmp_path / 'cache'} is a file, not a directory); parsing without it "
        "(set MANUALPLAN_CACHE_DIR to a writable directory)"]


def test_a_change_of_the_input_views_is_a_change_of_key(monkeypatch):
    # A parse cached before "Do NOT open" was read in lower case must not be found after.
    import manualplan.parse.cache as cache
    words = ["Do", "NOT", "open", "the", "lid", "."]
    before = cache.cache_key("pcfg", "m", words)
    monkeypatch.setattr(cache, "VIEWS_VERSION", cache.VIEWS_VERSION + 1)
    assert cache.cache_key("pcfg", "m", words) != before
