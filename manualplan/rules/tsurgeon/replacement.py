"""Java's replacement-string syntax (`Matcher.replaceAll`), which a Tsurgeon relabel
`/regex/replacement/` uses: `$n` is group n, `\\x` is a literal x. Checked when the
operation is read (`replacement_problem`), expanded when it runs (`java_replace_all`).
"""

from __future__ import annotations

import re

from manualplan import limits
from manualplan.rules.tregex.regexes import timed_out


def replacement_problem(piece: str, groups: int) -> str | None:
    """What Java's Matcher.replaceAll would reject in `piece` of a replacement for a regex
    with `groups` groups (`$x`, `${name}`, `$9` with fewer groups), or None."""
    i = 0
    while i < len(piece):
        ch = piece[i]
        if ch == "\\":
            if i + 1 >= len(piece):
                # A backslash before `={node}` / `%{var}` escapes its first character.
                return None
            i += 2
            continue
        if ch == "$":
            if i + 1 < len(piece) and piece[i + 1] == "{":
                return ("named groups ${name} are not supported in a relabel replacement; "
                        "use $1, $2, ...")
            if i + 1 >= len(piece) or not piece[i + 1].isdigit():
                return ("'$' in a relabel replacement must be followed by a group number; "
                        "write \\$ for a dollar sign")
            if int(piece[i + 1]) > groups:
                return (f"the replacement uses group ${piece[i + 1]} but the regex has "
                        f"{groups} group(s)")
        i += 1
    return None


def java_replace_all(regex, subject: str, replacement: str) -> str:
    """Java's `Matcher.replaceAll(replacement)`: `$n` groups, `\\x` literal x. `regex` is
    a `regexes.compile_regex` pattern, run under the regex deadline."""
    try:
        return regex.sub(lambda m: _expand_java(replacement, m), subject,
                         timeout=limits.REGEX_SECONDS.value())
    except TimeoutError:
        raise timed_out(f"/{regex.pattern}/", subject) from None


def _expand_java(replacement: str, m: re.Match) -> str:
    out: list[str] = []
    i, n = 0, len(replacement)
    groups = m.re.groups
    while i < n:
        ch = replacement[i]
        if ch == "\\" and i + 1 < n:
            out.append(replacement[i + 1])
            i += 2
        elif ch == "$" and i + 1 < n and replacement[i + 1].isdigit():
            # Java reads the longest group number that exists: `$12` is group 12 if there is
            # one, else group 1 followed by "2".
            number = int(replacement[i + 1])
            i += 2
            while i < n and replacement[i].isdigit() and number * 10 + int(replacement[i]) <= groups:
                number = number * 10 + int(replacement[i])
                i += 1
            if number > groups:
                raise IndexError(f"no group {number}")
            out.append(m.group(number) or "")
        else:
            out.append(ch)
            i += 1
    return "".join(out)


def quote_java_replacement(text: str) -> str:
    """Java's `Matcher.quoteReplacement`: `\\` and `$` become literal."""
    return text.replace("\\", "\\\\").replace("$", "\\$")
